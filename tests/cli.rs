//! The `quadplan` binary: `plan` (text, --json, --jsonl), the paper report, exit codes, and
//! every planner error reached through a mission file.

mod common;
use common::{quadplan, BIN};
use std::io::Write;
use std::process::{Command, Stdio};

use serde_json::Value;

const GOAL: &str = "[goal]\nx = [20.0]\ny = [30.0]\nz = [4.0]\n";

/// `quadplan plan -` with the TOML mission on stdin; asserts the failure's exit code and
/// that stderr is the one line `error: <stdin>: <start>...` (every refusal names the file).
fn plan_fails(toml: &str, code: i32, start: &str) -> String {
    let out = quadplan(&["plan", "-"], toml);
    assert_eq!(out.code, code, "stderr: {}", out.stderr);
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    let start = match start.strip_prefix("<stdin>: ") {
        Some(rest) => format!("<stdin>: {rest}"),
        None => format!("<stdin>: {start}"),
    };
    assert!(
        out.stderr.starts_with(&format!("error: {start}")),
        "expected `error: {start}...`, got {}",
        out.stderr
    );
    out.stderr
}

fn plan_json(file: &str) -> Value {
    let out = quadplan(&["plan", file, "--json"], "");
    assert_eq!(out.code, 0, "stderr: {}", out.stderr);
    assert_eq!(out.stdout.lines().count(), 1);
    serde_json::from_str(&out.stdout).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn arr4(v: &Value, key: &str) -> [f64; 4] {
    let a = v[key].as_array().unwrap_or_else(|| panic!("{key}: {v}"));
    assert_eq!(a.len(), 4, "{key}");
    [f(&a[0]), f(&a[1]), f(&a[2]), f(&a[3])]
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

// ---- plan: --json ----

#[test]
fn json_of_table_i_5_9() {
    let v = plan_json("missions/table_i_5_9.toml");
    let tf = f(&v["tf"]);
    assert!(close(tf, 6.9622, 1e-4), "tf {tf}");
    assert_eq!(v["degrees"], "5/9");
    assert_eq!(v["model"], "hover");
    assert_eq!(v["objective"], "time");
    assert!(f(&v["energy"]).is_finite() && f(&v["energy"]) > 0.0);
    let (lo, hi) = (arr4(&v, "thrust_min"), arr4(&v, "thrust_max"));
    let (tlo, thi) = (arr4(&v, "t_thrust_min"), arr4(&v, "t_thrust_max"));
    assert_eq!(arr4(&v, "thrust_lower"), [0.1; 4]);
    assert_eq!(arr4(&v, "thrust_upper"), [0.9; 4]);
    for i in 0..4 {
        assert!(
            lo[i] >= 0.1 - 1e-9 && hi[i] <= 0.9 + 1e-9,
            "rotor {}",
            i + 1
        );
        assert!(lo[i] <= hi[i]);
        assert!((0.0..=tf).contains(&tlo[i]) && (0.0..=tf).contains(&thi[i]));
    }
    // All four rotors checked: rotor 2's upper bound decides t_f (paper-numbers.md).
    let b = &v["binding"];
    assert_eq!(b["constraint"], "thrust");
    assert_eq!(b["rotor"], 2);
    assert_eq!(b["side"], "upper");
    assert!(close(f(&b["bound"]), 0.9, 1e-12));
    assert!(close(f(&b["value"]), 0.9, 1e-9));
    assert!(close(hi[1], 0.9, 1e-9));
    assert!(close(f(&b["time"]), thi[1], 1e-6));
}

#[test]
fn json_of_the_other_papers_cases() {
    for (file, tf) in [
        ("missions/table_i_3_7.toml", 7.5253),
        ("missions/v_b_rho02.toml", 7.7872),
        ("missions/v_d_xy_plane.toml", 6.8155),
    ] {
        let v = plan_json(file);
        assert!(close(f(&v["tf"]), tf, 1e-4), "{file}: {}", v["tf"]);
    }
    let v = plan_json("missions/table_i_3_7.toml");
    assert_eq!(v["degrees"], "3/7");
}

#[test]
fn every_example_mission_plans() {
    let dir = format!("{}/missions", env!("CARGO_MANIFEST_DIR"));
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let v = plan_json(path.to_str().unwrap());
            assert!(f(&v["tf"]) > 0.0, "{}", path.display());
            n += 1;
        }
    }
    assert!(n >= 7);
}

#[test]
fn ignore_upper_shows_as_null_bound_and_reproduces_the_paper() {
    let out = quadplan(
        &["plan", "-", "--json"],
        &format!("{GOAL}[limits]\nmargin = 0.2\nignore_upper = [2]\n"),
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: Value = serde_json::from_str(&out.stdout).unwrap();
    assert!(close(f(&v["tf"]), 7.3907, 1e-4), "{}", v["tf"]);
    assert!(v["thrust_upper"][1].is_null());
    assert!(close(f(&v["thrust_upper"][3]), 0.8, 1e-12));
}

// ---- plan: text ----

#[test]
fn text_for_a_person() {
    let out = quadplan(&["plan", "missions/table_i_5_9.toml"], "");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let t = &out.stdout;
    assert!(t.starts_with("t_f       6.962"), "{t}");
    assert!(
        t.contains("binding   rotor 2 upper thrust bound at t = "),
        "{t}"
    );
    assert!(t.contains("energy    J = "), "{t}");
    assert!(
        t.contains("degrees 5/9, hover, model (6), minimal time (29), margin 0.1"),
        "{t}"
    );
    for r in 1..=4 {
        assert!(
            t.lines()
                .any(|l| l.starts_with(&format!("{r}  ")) && l.ends_with("[0.1000, 0.9000]")),
            "rotor {r}: {t}"
        );
    }
    assert!(out.stderr.is_empty());
}

// ---- plan: --jsonl ----

#[test]
fn jsonl_batch_survives_bad_lines() {
    let good = r#"{"goal": {"x": [20], "y": [30], "z": [4]}}"#;
    let good_37 = r#"{"degrees": "3/7", "goal": {"x": [20], "y": [30], "z": [4]}}"#;
    let bad_json = r#"{"goal": {"x": [20], "#;
    let bad_field = r#"{"goal": {"x": [20]}, "limits": {"rho": 0.1}}"#;
    let failing = r#"{"goal": {"x": [20]}, "limits": {"loss": [0, 0, 0, 0.5]}}"#;
    let input = format!("{good}\n\n{bad_json}\n{bad_field}\n   \n{failing}\n{good_37}");
    let out = quadplan(&["plan", "--jsonl"], &input);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let lines: Vec<Value> = out
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 5, "{}", out.stdout);
    assert!(close(f(&lines[0]["tf"]), 6.9622, 1e-4));
    assert_eq!(lines[0]["binding"]["rotor"], 2);
    let e = lines[1]["error"].as_str().unwrap();
    assert!(e.starts_with("malformed JSON at line 1"), "{e}");
    assert_eq!(lines[1]["kind"], "input");
    assert_eq!(lines[1]["line"], 3);
    let e = lines[2]["error"].as_str().unwrap();
    assert!(e.starts_with("limits.rho (line 1, column "), "{e}");
    assert!(e.contains("unknown field `rho`"), "{e}");
    let e = lines[3]["error"].as_str().unwrap();
    assert!(e.starts_with("hover impossible: rotor 4"), "{e}");
    assert_eq!(lines[3]["kind"], "plan");
    assert_eq!(lines[3]["line"], 6);
    assert!(close(f(&lines[4]["tf"]), 7.5253, 1e-4));
    assert_eq!(lines[4]["degrees"], "3/7");
    assert!(out.stderr.is_empty());
}

#[test]
fn jsonl_input_errors_are_labelled_input() {
    let input = "{\"vehicle\": {\"mass\": -1}, \"goal\": {\"x\": [1]}}\nnot json\n";
    let out = quadplan(&["plan", "--jsonl"], input);
    assert_eq!(out.code, 0);
    let lines: Vec<Value> = out
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert!(lines[0]["error"]
        .as_str()
        .unwrap()
        .starts_with("invalid vehicle.mass = -1"));
    assert_eq!(lines[0]["kind"], "input");
    assert_eq!(lines[1]["kind"], "input");
}

#[test]
fn jsonl_line_that_is_not_utf8() {
    let mut child = Command::new(BIN)
        .args(["plan", "--jsonl"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"{\"goal\": {\"x\": [\xff]}}\n{\"goal\": {\"x\": [20]}}\n")
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2, "{text}");
    assert!(lines[0]["error"]
        .as_str()
        .unwrap()
        .starts_with("line is not UTF-8"));
    assert!(f(&lines[1]["tf"]) > 0.0);
}

#[test]
fn jsonl_answers_each_line_before_the_input_ends() {
    use std::io::{BufRead, BufReader};
    use std::sync::mpsc;
    use std::time::Duration;

    let mut child = Command::new(BIN)
        .args(["plan", "--jsonl"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = mpsc::channel();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            if tx.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    // A caller that writes one mission and waits for its answer must get it while stdin
    // is still open.
    for goal in [20, 25] {
        writeln!(
            stdin,
            "{{\"goal\": {{\"x\": [{goal}], \"y\": [30], \"z\": [4]}}}}"
        )
        .unwrap();
        stdin.flush().unwrap();
        match rx.recv_timeout(Duration::from_secs(20)) {
            Ok(line) => assert!(line.starts_with("{\"tf\":"), "{line}"),
            Err(e) => {
                let _ = child.kill();
                panic!("no answer while stdin is open: {e}");
            }
        }
    }
    drop(stdin);
    assert_eq!(child.wait().unwrap().code(), Some(0));
    reader.join().unwrap();
}

#[test]
fn jsonl_empty_input_gives_no_output() {
    let out = quadplan(&["plan", "--jsonl"], "\n\n");
    assert_eq!((out.code, out.stdout.as_str()), (0, ""));
}

#[test]
fn jsonl_many_lines_keep_their_order() {
    let mut input = String::new();
    for i in 0..500 {
        input.push_str(&format!(
            "{{\"goal\": {{\"x\": [{}], \"y\": [30], \"z\": [4]}}}}\n",
            10 + i % 20
        ));
    }
    let out = quadplan(&["plan", "--jsonl"], &input);
    assert_eq!(out.code, 0);
    let tfs: Vec<f64> = out
        .stdout
        .lines()
        .map(|l| f(&serde_json::from_str::<Value>(l).unwrap()["tf"]))
        .collect();
    assert_eq!(tfs.len(), 500);
    // Same goal, same answer; a farther goal takes longer.
    assert_eq!(tfs[0], tfs[20]);
    assert!(tfs[1] > tfs[0]);
}

// ---- planner errors through the CLI ----

#[test]
fn invalid_input_exits_2() {
    plan_fails(
        &format!("{GOAL}[vehicle]\nmass = -1\n"),
        2,
        "invalid vehicle.mass = -1: must be ",
    );
    plan_fails(
        &format!("{GOAL}[vehicle]\nmass = nan\n"),
        2,
        "invalid vehicle.mass = NaN: must be ",
    );
    plan_fails(
        &format!("{GOAL}[limits]\nmargin = 0.5\n"),
        2,
        "invalid limits.margin = 0.5",
    );
    plan_fails("[goal]\nx = [inf]\n", 2, "invalid goal.x");
}

#[test]
fn too_many_derivatives_exits_2() {
    plan_fails(
        "degrees = \"3/7\"\n[goal]\nx = [20, 0, 0, 0, 1]\n",
        2,
        "goal.x gives derivative 4, but degrees 3/7 carry at most derivative 3 for it",
    );
    plan_fails(
        "degrees = \"3/7\"\n[start]\nz = [0, 0, 1]\n[goal]\nz = [4]\n",
        2,
        "start.z gives derivative 2, but degrees 3/7 carry at most derivative 1 for it",
    );
}

#[test]
fn hover_impossible_exits_1() {
    plan_fails(
        &format!("{GOAL}[limits]\nloss = [0, 0, 0, 0.5]\n"),
        1,
        "hover impossible: rotor 4 with loss 0.5 and margin 0.1",
    );
}

#[test]
fn boundary_violation_exits_1() {
    plan_fails(
        &format!("[start]\nz = [0, 0, 50]\n{GOAL}"),
        1,
        "the start state already violates rotor ",
    );
}

#[test]
fn boundary_angle_violation_exits_1() {
    plan_fails(
        &format!("[start]\nx = [0, 0, 5]\n{GOAL}[limits]\npitch_max = 0.1\n"),
        1,
        "the start state already violates the ",
    );
}

#[test]
fn no_feasible_tf_exits_1() {
    plan_fails(
        &format!("horizon = 1\n{GOAL}"),
        1,
        "no feasible t_f up to the horizon 1 s: at the horizon the ",
    );
}

#[test]
fn no_motion_exits_1() {
    plan_fails(
        "[start]\nx = [1]\ny = [2]\nz = [3]\n[goal]\nx = [1]\ny = [2]\nz = [3]\n",
        1,
        "start and goal are the same state at rest",
    );
}

// ---- mission file and command-line errors ----

#[test]
fn mission_file_errors_exit_2_naming_the_file() {
    plan_fails(
        "[goal]\nx = [1, 2, 3, 4, 5, 6]\n",
        2,
        "<stdin>: goal.x has 6 entries, but degrees 5/9 carry x up to derivative 4 (5 entries)",
    );
    plan_fails("[goal\n", 2, "<stdin>: malformed TOML at line 1");
    plan_fails(
        "degrees = \"5/9\"\n",
        2,
        "<stdin>: mission: missing field `goal`",
    );
    let out = quadplan(&["plan", "missions/does_not_exist.toml"], "");
    assert_eq!(out.code, 2);
    assert!(
        out.stderr
            .starts_with("error: cannot read missions/does_not_exist.toml: "),
        "{}",
        out.stderr
    );
    assert_eq!(out.stderr.lines().count(), 1);
}

#[test]
fn bad_command_lines_exit_2() {
    for args in [
        &["plan"][..],
        &["plan", "--jsonl", "missions/table_i_5_9.toml"],
        &["plan", "--json", "--jsonl"],
        &["fly"],
        &["plan", "--fast", "missions/table_i_5_9.toml"],
    ] {
        let out = quadplan(args, "");
        assert_eq!(out.code, 2, "{args:?}");
        assert!(
            out.stderr.starts_with("error: "),
            "{args:?}: {}",
            out.stderr
        );
    }
    let out = quadplan(&["--help"], "");
    assert_eq!(out.code, 0);
    assert!(out.stdout.contains("plan"));
}

// ---- the paper report ----

/// The report line of `case`.
fn report_line<'a>(report: &'a str, case: &str) -> &'a str {
    report
        .lines()
        .find(|l| l.starts_with(case))
        .unwrap_or_else(|| panic!("no line {case:?} in\n{report}"))
}

#[test]
fn report_without_arguments() {
    let out = quadplan(&[], "");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let r = &out.stdout;
    for (case, paper, ours) in [
        ("Table I, 3/7, model (6)", "7.52 s", "7.5253 s"),
        ("Table I, 5/9, model (6), rho = 0.1 ", "6.67 s", "6.9622 s"),
        ("V-B, 5/9, model (6), rho = 0.2", "7.39 s", "7.7872 s"),
        ("V-D, xy-plane", "6.81 s", "6.8155 s"),
        (
            "V-E, largest loss keeping hover (46), planner",
            "0.3875",
            "0.3875     +0.0000",
        ),
        // Rotor 2's upper bound left out: the paper's numbers.
        (
            "Table I, 5/9, model (6), rotor 2's upper bound left out",
            "6.67 s",
            "6.6744 s",
        ),
        (
            "V-B, rho = 0.2, rotor 2's upper bound left out",
            "7.39 s",
            "7.3907 s",
        ),
        // The peaks at the paper's 7.39 s.
        ("V-B: rotor 2's peak at the paper's 7.39 s", "-", "0.8414"),
        ("V-B: rotor 4's peak at the paper's 7.39 s", "-", "0.8001"),
    ] {
        let line = report_line(r, case);
        assert!(line.contains(paper) && line.contains(ours), "{line}");
    }
    // Model (5): the paper's 7.44 s and 6.88 s, planned or pending.
    let l = report_line(r, "Table I, 3/7, model (5)");
    assert!(l.contains("7.4484 s") || l.contains("pending"), "{l}");
    let l = report_line(r, "Table I, 5/9, model (5)");
    assert!(l.contains("6.8820 s") || l.contains("pending"), "{l}");
    assert!(r.contains("rotor 2 peaks at 0.8414, above 0.8"), "{r}");
    // `quadplan report` is the same report; the Table I section times itself, so only the
    // sections before it must agree to the letter.
    let deterministic = |t: &str| {
        t.split("Table I: computing time")
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(
        deterministic(&quadplan(&["report"], "").stdout),
        deterministic(r)
    );
    assert!(r.contains("Table I: computing time"), "{r}");
    assert!(r.contains("replanned t_f = "), "{r}");
}

#[test]
fn unconstrained_energy_query_names_the_violated_bound() {
    let out = quadplan(&["plan", "-", "--unconstrained-energy"], GOAL);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains("t_f = 5.9637 s, J = 10.2393"),
        "{}",
        out.stdout
    );
    assert!(
        out.stdout
            .contains("rotor 2 upper thrust bound is exceeded by 0.2348"),
        "{}",
        out.stdout
    );
    let out = quadplan(&["plan", "-", "--unconstrained-energy", "--json"], GOAL);
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert!((v["tf"].as_f64().unwrap() - 5.9637).abs() < 1e-4);
    assert_eq!(v["feasible"], false);
    assert_eq!(v["violation"]["constraint"]["rotor"], 2);
}

#[test]
fn energy_and_small_angle_missions_through_the_cli() {
    let out = quadplan(
        &["plan", "-", "--json"],
        &format!("objective = \"energy\"\n{GOAL}[limits]\nmargin = 0.2\n"),
    );
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert!((v["tf"].as_f64().unwrap() - 7.7872).abs() < 1e-4, "{v}");
    assert_eq!(v["objective"], "energy");
    let out = quadplan(
        &["plan", "-", "--json"],
        &format!("model = \"small-angle\"\n{GOAL}"),
    );
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert!((v["tf"].as_f64().unwrap() - 6.8820).abs() < 1e-4, "{v}");
}

/// Issue 13 item 6: `margin = -0.0` is the margin 0 and never prints as `-0`.
#[test]
fn margin_minus_zero_prints_as_zero() {
    let dir = std::env::temp_dir().join(format!("quadplan-minus-zero-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("m.toml");
    std::fs::write(&path, format!("{GOAL}[limits]\nmargin = -0.0\n")).unwrap();
    let p = path.to_str().unwrap();
    let text = quadplan(&["plan", p], "");
    assert_eq!(text.code, 0, "{}", text.stderr);
    assert!(text.stdout.contains("margin 0,"), "{}", text.stdout);
    assert!(!text.stdout.contains("-0"), "{}", text.stdout);
    let json = quadplan(&["plan", p, "--json"], "");
    assert!(
        json.stdout.contains("\"thrust_lower\":[0.0,0.0,0.0,0.0]"),
        "{}",
        json.stdout
    );
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- issue 13 item 6: input strictness and limits ----

fn jsonl(input: &str) -> Vec<Value> {
    let out = quadplan(&["plan", "--jsonl"], input);
    assert_eq!(out.code, 0, "{}", out.stderr);
    out.stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn json_refuses_arrays_in_place_of_objects() {
    let lines = jsonl(concat!(
        "[null, null, null, null, null, null, {\"x\": [20]}]\n",
        "{\"goal\": {\"x\": [20]}, \"limits\": [0.2]}\n",
        "{\"goal\": [[20]]}\n",
        "{\"goal\": {\"x\": [20]}, \"waypoints\": [[1]]}\n",
    ));
    let fields = ["mission", "limits", "goal", "waypoints[0]"];
    for (l, field) in lines.iter().zip(fields) {
        assert_eq!(l["kind"], "input", "{l}");
        let e = l["error"].as_str().unwrap();
        assert!(e.starts_with(&format!("{field}: expected a table")), "{e}");
    }
    plan_fails(
        &format!("vehicle = [2.0, 0.2]\n{GOAL}"),
        2,
        "vehicle: expected a table (a TOML table), found a list",
    );
}

#[test]
fn mission_size_limit_per_file_and_per_jsonl_line() {
    // A line beyond 1 MiB is refused by itself; the batch goes on.
    let long = format!("{{\"goal\": {{\"x\": [{}1]}}}}\n", "1,".repeat(600_000));
    let lines = jsonl(&format!("{long}{{\"goal\": {{\"x\": [20]}}}}\n"));
    assert_eq!(lines.len(), 2);
    let e = lines[0]["error"].as_str().unwrap();
    assert!(
        e.contains("more than the limit of 1048576 bytes (1 MiB)"),
        "{e}"
    );
    assert!(lines[1]["tf"].as_f64().is_some(), "{}", lines[1]);
    // A file beyond 1 MiB (stdin here), and a device that never ends.
    plan_fails(
        &format!("# {}\n{GOAL}", "x".repeat(1 << 20)),
        2,
        "<stdin>: the mission is more than 1048576 bytes (1 MiB), the limit",
    );
    if std::path::Path::new("/dev/zero").exists() {
        let out = quadplan(&["plan", "/dev/zero"], "");
        assert_eq!(out.code, 2);
        assert!(
            out.stderr
                .starts_with("error: /dev/zero: the mission is more than"),
            "{}",
            out.stderr
        );
    }
}

#[test]
fn unknown_key_inside_objective_is_named() {
    let lines =
        jsonl("{\"goal\": {\"x\": [20]}, \"objective\": {\"weighted\": 0.5, \"alpha\": 1}}\n");
    let e = lines[0]["error"].as_str().unwrap();
    assert!(e.starts_with("objective: unknown key `alpha`"), "{e}");
    plan_fails(
        &format!("objective = {{ weightd = 0.5 }}\n{GOAL}"),
        2,
        "objective (line 1, column 15): unknown variant `weightd`",
    );
}

#[test]
fn byte_order_mark_accepted_in_toml_and_jsonl() {
    let out = quadplan(&["plan", "-", "--json"], &format!("\u{feff}{GOAL}"));
    assert_eq!(out.code, 0, "{}", out.stderr);
    let lines = jsonl("\u{feff}{\"goal\": {\"x\": [20], \"y\": [30], \"z\": [4]}}\n");
    let v: Value = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(lines[0]["tf"], v["tf"]);
}

#[test]
fn single_file_refusal_names_the_file() {
    let out = quadplan(
        &[
            "plan",
            "missions/table_i_5_9.toml",
            "--unconstrained-energy",
        ],
        "",
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    let dir = std::env::temp_dir().join(format!("quadplan-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("far.toml");
    std::fs::write(&path, "[goal]\nx = [1e300]\n").unwrap();
    let p = path.to_str().unwrap();
    for args in [
        vec!["plan", p],
        vec!["plan", p, "--unconstrained-energy", "--json"],
    ] {
        let out = quadplan(&args, "");
        assert_eq!(out.code, 2, "{}", out.stderr);
        assert!(
            out.stderr.starts_with(&format!(
                "error: {p}: invalid goal.x[0] = 1e300: must be in [-1e6, 1e6]"
            )),
            "{}",
            out.stderr
        );
        assert!(out.stdout.is_empty(), "{}", out.stdout);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
