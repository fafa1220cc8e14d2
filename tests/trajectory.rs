//! The trajectory out of `quadplan plan` (design.md §4b): `--json` segments, `--samples`
//! CSV, `--export crazyflie`, `--svg`, multi-leg missions, and every new error path.

use std::path::{Path, PathBuf};

mod common;
use common::quadplan;

use planner::route_sample;
use quadplan::mission_file::parse_route_toml;
use quadplan::trajectory::{Trajectory, CRAZYFLIE_HEADER, SAMPLE_HEADER};
use serde_json::Value;

fn ok(args: &[&str], stdin: &str) -> String {
    let out = quadplan(args, stdin);
    assert_eq!(out.code, 0, "{args:?}: {}", out.stderr);
    out.stdout
}

/// Asserts exit code `code` and the one-line stderr `error: ...` containing `want`.
fn fails(args: &[&str], stdin: &str, code: i32, want: &str) {
    let out = quadplan(args, stdin);
    assert_eq!(out.code, code, "{args:?}: {}", out.stderr);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    assert!(out.stderr.starts_with("error: "), "{}", out.stderr);
    assert!(
        out.stderr.contains(want),
        "{:?} should contain {want:?}",
        out.stderr
    );
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadplan-traj-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The §V-A waypoints at 3/7, pitch bounded, the middle leg fixed.
const ROUTE_3_7: &str =
    "degrees = \"3/7\"\n[limits]\nmargin = 0.1\npitch_max = 0.3\nroll_max = 0.3\n\
[[waypoints]]\nx = [5.0]\ny = [5.0]\nz = [5.0]\n\
[[waypoints]]\nx = [10.0, 1.0]\ny = [0.0]\nz = [5.0]\nduration = 9.0\n\
[goal]\nx = [0.0]\ny = [0.0]\nz = [0.0]\n";

fn route_file(dir: &Path) -> PathBuf {
    let f = dir.join("route_3_7.toml");
    std::fs::write(&f, ROUTE_3_7).unwrap();
    f
}

fn poly(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &cj| acc * t + cj)
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect::<Vec<_>>();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect::<Vec<Vec<f64>>>();
    (header, rows)
}

#[test]
fn json_segments_are_the_plan_and_join_up() {
    let json: Value =
        serde_json::from_str(&ok(&["plan", "missions/v_a_waypoints.toml", "--json"], "")).unwrap();
    let segs = json["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 3);
    let route =
        parse_route_toml(&std::fs::read_to_string("missions/v_a_waypoints.toml").unwrap()).unwrap();
    let t = Trajectory::plan(route).unwrap();
    let mut t0 = 0.0;
    for (s, leg) in segs.iter().zip(&t.legs) {
        let keys: Vec<&str> = s.as_object().unwrap().keys().map(String::as_str).collect();
        for k in [
            "t0",
            "duration",
            "x",
            "y",
            "z",
            "yaw",
            "binding",
            "thrust_min",
            "thrust_max",
        ] {
            assert!(keys.contains(&k), "segment lacks {k}");
        }
        assert_eq!(s["t0"].as_f64().unwrap(), t0);
        let d = s["duration"].as_f64().unwrap();
        assert_eq!(d, leg.plan.tf, "round-trip digits");
        assert_eq!(floats(&s["x"]).len(), 10);
        assert_eq!(floats(&s["z"]).len(), 6);
        // The coefficients in t - t0 evaluate to the plan.
        for i in 0..=50 {
            let tl = d * i as f64 / 50.0;
            let f = leg.plan.flat(tl);
            for (axis, want) in [
                ("x", f.x[0]),
                ("y", f.y[0]),
                ("z", f.z[0]),
                ("yaw", f.yaw[0]),
            ] {
                let got = poly(&floats(&s[axis]), tl);
                assert!((got - want).abs() <= 1e-9 * (1.0 + want.abs()), "{axis}");
            }
        }
        t0 += d;
    }
    assert_eq!(json["tf"].as_f64().unwrap(), t0);
    // Junctions: the next segment starts where the previous ends.
    for w in segs.windows(2) {
        let d = w[0]["duration"].as_f64().unwrap();
        for axis in ["x", "y", "z"] {
            let a = poly(&floats(&w[0][axis]), d);
            let b = floats(&w[1][axis])[0];
            assert!((a - b).abs() < 1e-9, "{axis}: {a} vs {b}");
        }
    }
    // A single-leg mission has one segment starting at 0.
    let one: Value =
        serde_json::from_str(&ok(&["plan", "missions/table_i_5_9.toml", "--json"], "")).unwrap();
    let segs = one["segments"].as_array().unwrap();
    assert_eq!(segs.len(), 1);
    assert_eq!(segs[0]["t0"].as_f64(), Some(0.0));
    assert_eq!(segs[0]["duration"], one["tf"]);
    assert_eq!(segs[0]["binding"], one["binding"]);
}

#[test]
fn jsonl_answers_carry_segments() {
    let line = r#"{"waypoints": [{"x": [5.0], "y": [5.0], "z": [5.0]}], "goal": {"x": [10.0], "z": [5.0]}}"#;
    let out = ok(
        &["plan", "--jsonl"],
        &format!("{line}\n{{\"goal\": {{\"x\": [3.0]}}}}\n"),
    );
    let lines: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines[0]["segments"].as_array().unwrap().len(), 2);
    assert_eq!(lines[1]["segments"].as_array().unwrap().len(), 1);
    let bad = r#"{"waypoints": [{"x": [0.0]}], "goal": {"x": [3.0]}}"#;
    let out = ok(&["plan", "--jsonl"], &format!("{bad}\n"));
    let v: Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["kind"], "plan");
    assert!(v["error"]
        .as_str()
        .unwrap()
        .starts_with("leg 1 (start -> waypoint 1): start and goal are the same"));
}

#[test]
fn samples_csv_parses_back_within_bounds() {
    let dir = temp("samples");
    let mission = route_file(&dir);
    let csv = dir.join("s.csv");
    let text = ok(
        &[
            "plan",
            mission.to_str().unwrap(),
            "--samples",
            "0.05",
            "--out",
            csv.to_str().unwrap(),
        ],
        "",
    );
    assert!(text.starts_with("t_f "), "the summary still goes to stdout");
    let (header, rows) = parse_csv(&std::fs::read_to_string(&csv).unwrap());
    assert_eq!(header.join(","), SAMPLE_HEADER);
    assert_eq!(header.len(), 25);
    let route = parse_route_toml(ROUTE_3_7).unwrap();
    let t = Trajectory::plan(route).unwrap();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows.last().unwrap()[0], t.duration());
    let m = &t.route.mission;
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 25);
        if i + 1 < rows.len() {
            assert_eq!(r[0], i as f64 * 0.05);
        }
        for k in 0..4 {
            let v = r[col(&format!("thrust{}", k + 1))];
            let (lo, hi) = m.limits.thrust_bounds(k);
            assert!(
                v >= lo - 1e-9 && v <= hi + 1e-9,
                "t = {}: thrust {} = {v}",
                r[0],
                k + 1
            );
        }
        assert!(r[col("pitch")].abs() <= 0.3 + 1e-9);
        assert!(r[col("roll")].abs() <= 0.3 + 1e-9);
        // 3/7: z of degree 3 carries no 4th derivative, yaw none beyond the 3rd.
        assert_eq!(r[col("z4")], 0.0);
        // The row is the library's sample, to the last digit.
        let s = route_sample(&t.legs, r[0]).unwrap();
        assert_eq!(r[col("x")], s.x[0]);
        assert_eq!(r[col("y2")], s.y[2]);
        assert_eq!(r[col("thrust3")], s.thrust[2]);
    }
    // On stdout without --out, and nothing else there.
    let out = ok(&["plan", "missions/table_i_5_9.toml", "--samples", "1"], "");
    let (h, rows) = parse_csv(&out);
    assert_eq!(h.join(","), SAMPLE_HEADER);
    assert_eq!(rows.len(), 8); // t_f = 6.96 s: 0, 1, ..., 6 and t_f
}

#[test]
fn crazyflie_csv_evaluates_to_the_plan() {
    let dir = temp("cf");
    let mission = route_file(&dir);
    let out = ok(
        &["plan", mission.to_str().unwrap(), "--export", "crazyflie"],
        "",
    );
    let (header, rows) = parse_csv(&out);
    assert_eq!(header.join(","), CRAZYFLIE_HEADER);
    assert_eq!(header.len(), 33);
    let t = Trajectory::plan(parse_route_toml(ROUTE_3_7).unwrap()).unwrap();
    assert_eq!(rows.len(), t.legs.len());
    // The test's own evaluator: find the row, evaluate its four polynomials in t - t0.
    let eval = |time: f64| -> [f64; 4] {
        let mut t0 = 0.0;
        let mut k = 0;
        while k + 1 < rows.len() && time >= t0 + rows[k][0] {
            t0 += rows[k][0];
            k += 1;
        }
        let r = &rows[k];
        core::array::from_fn(|a| poly(&r[1 + 8 * a..9 + 8 * a], time - t0))
    };
    let end = t.duration();
    for i in 0..=2000 {
        let time = end * i as f64 / 2000.0;
        let s = route_sample(&t.legs, time).unwrap();
        let got = eval(time);
        for (a, want) in [s.x[0], s.y[0], s.z[0], s.yaw[0]].into_iter().enumerate() {
            assert!(
                (got[a] - want).abs() <= 1e-9 * (1.0 + want.abs()),
                "t = {time}, axis {a}: {} vs {want}",
                got[a]
            );
        }
    }
    // Durations sum to t_f; z and yaw (degree 3) padded with zeros.
    let total: f64 = rows.iter().map(|r| r[0]).sum();
    assert!((total - end).abs() < 1e-12 * end);
    assert!(rows.iter().all(|r| r[21..25].iter().all(|&c| c == 0.0)));
    // Into a file.
    let f = dir.join("cf.csv");
    ok(
        &[
            "plan",
            mission.to_str().unwrap(),
            "--export",
            "crazyflie",
            "--out",
            f.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(std::fs::read_to_string(&f).unwrap(), out);
}

fn svg_texts(path: &Path) -> (Vec<String>, usize) {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("valid XML");
    let texts = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(String::from))
        .collect();
    let lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") || n.has_tag_name("path"))
        .count();
    (texts, lines)
}

#[test]
fn svg_figures_parse_and_hold_their_series() {
    let dir = temp("svg");
    let mission = route_file(&dir);
    let figs = dir.join("figs");
    ok(
        &[
            "plan",
            mission.to_str().unwrap(),
            "--svg",
            figs.to_str().unwrap(),
        ],
        "",
    );
    let (texts, lines) = svg_texts(&figs.join("thrusts.svg"));
    let has = |t: &[String], s: &str| t.iter().any(|x| x.contains(s));
    for s in [
        "route_3_7",
        "rotor 1",
        "rotor 2",
        "rotor 3",
        "rotor 4",
        "binding constraint",
        "t (s)",
        "lower bound rho",
    ] {
        assert!(has(&texts, s), "thrusts.svg lacks {s:?}: {texts:?}");
    }
    assert!(lines >= 9, "{lines} lines");
    let (texts, _) = svg_texts(&figs.join("path.svg"));
    for s in [
        "route_3_7",
        "x (m)",
        "y (m)",
        "z (m)",
        "planned path",
        "start, waypoints, goal",
    ] {
        assert!(has(&texts, s), "path.svg lacks {s:?}");
    }
    let (texts, _) = svg_texts(&figs.join("angles.svg"));
    for s in ["pitch theta*", "roll phi*", "angle (rad)"] {
        assert!(has(&texts, s), "angles.svg lacks {s:?}");
    }
    // Without angle bounds, no angles.svg.
    let figs2 = dir.join("figs2");
    ok(
        &[
            "plan",
            "missions/table_i_5_9.toml",
            "--svg",
            figs2.to_str().unwrap(),
        ],
        "",
    );
    assert!(figs2.join("thrusts.svg").exists());
    assert!(!figs2.join("angles.svg").exists());
}

#[test]
fn new_errors_are_one_line_with_their_exit_code() {
    let m = "missions/table_i_5_9.toml";
    fails(
        &["plan", m, "--samples", "0"],
        "",
        2,
        "invalid --samples = 0: must be finite and > 0 s",
    );
    fails(
        &["plan", m, "--samples", "-1"],
        "",
        2,
        "invalid --samples = -1",
    );
    fails(
        &["plan", m, "--samples", "nan"],
        "",
        2,
        "invalid --samples = NaN",
    );
    fails(
        &["plan", m, "--samples", "inf"],
        "",
        2,
        "invalid --samples = inf",
    );
    fails(
        &["plan", m, "--samples", "1e-7"],
        "",
        2,
        "more than the limit of 1e7",
    );
    fails(
        &["plan", m, "--export", "crazyflie"],
        "",
        2,
        "plan with degrees = \"3/7\"",
    );
    fails(
        &["plan", m, "--out", "x.csv"],
        "",
        2,
        "--out names the file of --samples or --export",
    );
    fails(
        &["plan", m, "--json", "--samples", "1"],
        "",
        2,
        "write the CSV with --out FILE",
    );
    let wp = "[[waypoints]]\nx = [5.0]\nduration = 0.5\n[goal]\nx = [10.0]\n";
    fails(
        &["plan", "-"],
        wp,
        1,
        "leg 1 (start -> waypoint 1): duration = 0.5 s violates the rotor",
    );
    let wp = "[[waypoints]]\nx = [5.0]\n[[waypoints]]\nx = [5.0]\n[goal]\nx = [10.0]\n";
    fails(
        &["plan", "-"],
        wp,
        1,
        "leg 2 (waypoint 1 -> waypoint 2): start and goal are the same",
    );
    let wp = "[[waypoints]]\nx = [5.0]\nduration = -1.0\n[goal]\nx = [10.0]\n";
    fails(
        &["plan", "-"],
        wp,
        2,
        "leg 1 (start -> waypoint 1): invalid duration = -1",
    );
    let wp = "[goal]\nx = [10.0]\nduration = 1.0\n";
    fails(
        &["plan", "-"],
        wp,
        1,
        "leg 1 (start -> goal): duration = 1 s violates",
    );
    fails(
        &["plan", "-"],
        "[start]\nduration = 1.0\n[goal]\nx = [1.0]\n",
        2,
        "start.duration is not allowed",
    );
    fails(
        &["plan", "-"],
        "[vehicle]\ndrag = [0, 0, 0, 0, 0, 0]\n[goal]\nx = [1.0]\n",
        2,
        "vehicle.drag is not allowed",
    );
    fails(
        &["plan", "-"],
        "[[waypoints]]\nx = [1, 2, 3, 4, 5, 6]\n[goal]\nx = [1.0]\n",
        2,
        "waypoints[0].x has 6 entries",
    );
    fails(
        &["plan", "-"],
        "[[waypoints]]\nvx = [1]\n[goal]\nx = [1.0]\n",
        2,
        "waypoints[0].vx",
    );
    fails(
        &["plan", "-"],
        "degrees = \"3/7\"\n[[waypoints]]\nx = [1, 0, 0, 0, 1]\n[goal]\nx = [2.0]\n",
        2,
        "leg 1 (start -> waypoint 1): goal.x gives derivative 4",
    );
    fails(
        &["plan", "-", "--unconstrained-energy"],
        "[[waypoints]]\nx = [1.0]\n[goal]\nx = [2.0]\n",
        2,
        "--unconstrained-energy plans one free leg",
    );
    let dir = temp("badout");
    fails(
        &[
            "plan",
            m,
            "--samples",
            "1",
            "--out",
            dir.join("no/such/dir/x.csv").to_str().unwrap(),
        ],
        "",
        2,
        "cannot create",
    );
}

#[test]
fn the_multi_leg_example_is_the_papers_v_a_at_minimal_time() {
    let route =
        parse_route_toml(&std::fs::read_to_string("missions/v_a_waypoints.toml").unwrap()).unwrap();
    assert_eq!(route.waypoints.len(), 2);
    let t = Trajectory::plan(route).unwrap();
    for leg in &t.legs {
        assert!(!leg.fixed);
        let e = &leg.plan.binding;
        assert!((e.value - e.bound).abs() < 1e-9, "every leg binds");
    }
}
