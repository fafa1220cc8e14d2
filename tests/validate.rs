//! `quadplan validate`: the counts of a run (what CI checks: 10^4 random missions, every plan
//! certified, every "no plan" confirmed, nothing else tolerated).

use std::process::Command;

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_quadplan");

fn validate(missions: u64, seed: u64) -> (i32, Value) {
    let out = Command::new(BIN)
        .args([
            "validate",
            "--missions",
            &missions.to_string(),
            "--seed",
            &seed.to_string(),
            "--json",
        ])
        .output()
        .expect("run quadplan");
    let v: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    (out.status.code().expect("exit code"), v)
}

#[test]
fn validate_json_has_the_documented_counts() {
    let (code, v) = validate(200, 7);
    for key in [
        "missions",
        "planned",
        "no_plan",
        "violations",
        "not_minimal",
        "not_converged",
        "unverified",
        "wrong_no_plan",
        "refused",
        "wrong_energy",
        "seconds",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    assert_eq!(v["missions"], 200);
    let n = |k: &str| v[k].as_u64().unwrap();
    assert_eq!(
        n("planned") + n("no_plan") + n("not_converged") + n("refused"),
        200
    );
    let bad = n("violations") + n("not_minimal") + n("not_converged") + n("unverified");
    let bad = bad + n("wrong_no_plan") + n("refused") + n("wrong_energy");
    assert_eq!(code == 0, bad == 0, "exit status {code} with {v}");
}

/// Missions of seed 0 whose minimality is not yet shown, all under model (5): the planner's
/// own dense evaluation shows each infeasible at t_f (1 - 1e-7) (by 2e-8 for mission 5027),
/// but the verifier's interval witness for model (5) does not prove it. Open (issue 13): the
/// list may only shrink.
const KNOWN_NOT_MINIMAL: [u64; 3] = [2626, 5027, 9135];

/// The CI run: 10^4 missions, nothing tolerated but the known, listed cases above.
#[test]
fn validate_ten_thousand_missions_finds_nothing_wrong() {
    let (code, v) = validate(10_000, 0);
    let failures = &v["failures"];
    for k in [
        "violations",
        "not_converged",
        "unverified",
        "wrong_no_plan",
        "refused",
        "wrong_energy",
    ] {
        assert_eq!(v[k], 0, "{k} in {v:#}\nfailures: {failures:#}");
    }
    let listed = failures.as_array().unwrap();
    let not_minimal: Vec<&Value> = listed
        .iter()
        .filter(|f| f["kind"] == "not_minimal")
        .collect();
    assert_eq!(
        v["not_minimal"].as_u64().unwrap() as usize,
        not_minimal.len()
    );
    for f in not_minimal {
        let index = f["index"].as_u64().unwrap();
        assert!(
            KNOWN_NOT_MINIMAL.contains(&index) && f["mission"]["model"] == "small-angle",
            "a new not-minimal plan: {f:#}"
        );
    }
    // The exit status still says that something is open.
    assert_eq!(code == 0, v["not_minimal"] == 0);
}

/// `validate --jsonl`: the missions of stdin, as mission lines or as the failure records of
/// `--json` (the reproducers of a run can be re-checked as they are); a bad line is refused
/// with its line number.
#[test]
fn validate_jsonl_certifies_the_missions_of_stdin() {
    use std::io::Write;
    use std::process::Stdio;
    let run = |input: &str| {
        let mut child = Command::new(BIN)
            .args(["validate", "--jsonl", "--json"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("run quadplan");
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
        child.wait_with_output().unwrap()
    };
    let mission = r#"{"goal": {"x": [20], "z": [4]}}"#;
    let record = format!(r#"{{"kind": "not_minimal", "index": 3, "mission": {mission}}}"#);
    let out = run(&format!("{mission}\n\n{record}\n"));
    let v: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["missions"], 2, "{v}");
    assert_eq!(v["planned"], 2, "{v}");
    assert!(v.get("seed").is_none(), "{v}");
    assert_eq!(out.status.code(), Some(0), "{v}");
    let out = run(&format!("{mission}\n{{\"goal\": 3}}\n"));
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 2"), "{err}");
}
