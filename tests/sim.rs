//! Closed-loop simulation: controller poles, convergence, fault model, replanning hand-off,
//! and the paper's §V scenarios.

use std::path::Path;

use nalgebra::DMatrix;
use planner::FlatSample;
use quadplan::sim::{
    Accommodation, Actuators, DesignModel, Fault, FlatnessController, Integrator, Plant, Pole,
    Poles, Reference, Scenario, SimConfig, SimVehicle, Simulator, State,
};

/// Hover at a fixed point: the simplest reference of one's own.
struct HoverAt([f64; 3]);
impl Reference for HoverAt {
    fn flat(&self, _t: f64) -> FlatSample {
        let p = self.0;
        FlatSample {
            x: [p[0], 0.0, 0.0, 0.0, 0.0],
            y: [p[1], 0.0, 0.0, 0.0, 0.0],
            z: [p[2], 0.0, 0.0, 0.0, 0.0],
            yaw: [0.0; 5],
        }
    }
    fn end_time(&self) -> f64 {
        0.0
    }
}

fn distinct_poles() -> Poles {
    Poles {
        z: vec![Pole::Real(-1.5), Pole::Real(-2.5)],
        xy: vec![
            Pole::Real(-1.0),
            Pole::Real(-2.0),
            Pole::Real(-3.0),
            Pole::Real(-4.0),
        ],
        yaw: vec![Pole::Pair { re: -2.0, im: 1.0 }],
    }
}

/// Closed-loop Jacobian at hover by central differences, continuous time.
fn closed_loop_jacobian(
    plant: Plant,
    ctrl: &FlatnessController,
    at: State,
    r: &FlatSample,
) -> DMatrix<f64> {
    let v = ctrl.vehicle;
    let f = |s: &State| {
        let u = ctrl.control(s, r).u;
        plant.derivative(&v, s, &u).to_array()
    };
    let x0 = at.to_array();
    let mut j = DMatrix::zeros(12, 12);
    let h = 1e-6;
    for c in 0..12 {
        let (mut a, mut b) = (x0, x0);
        a[c] += h;
        b[c] -= h;
        let (fa, fb) = (f(&State::from_array(&a)), f(&State::from_array(&b)));
        for r in 0..12 {
            j[(r, c)] = (fa[r] - fb[r]) / (2.0 * h);
        }
    }
    j
}

fn sorted_eigs(j: DMatrix<f64>) -> Vec<(f64, f64)> {
    let mut e: Vec<(f64, f64)> = j
        .complex_eigenvalues()
        .iter()
        .map(|c| (c.re, c.im.abs()))
        .collect();
    e.sort_by(|a, b| a.partial_cmp(b).unwrap());
    e
}

#[test]
fn closed_loop_poles_are_where_configured() {
    let mut want = vec![(-1.5, 0.0), (-2.5, 0.0), (-2.0, 1.0), (-2.0, 1.0)];
    for _ in 0..2 {
        want.extend([(-1.0, 0.0), (-2.0, 0.0), (-3.0, 0.0), (-4.0, 0.0)]);
    }
    want.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let gains = distinct_poles().gains().unwrap();
    let hover = State::at_rest(1.0, 2.0, 5.0, 0.0);
    let r = HoverAt([1.0, 2.0, 5.0]).flat(0.0);
    for (plant, design) in [
        (Plant::Linear, DesignModel::Hover),
        (Plant::Nonlinear, DesignModel::SmallAngle),
    ] {
        let ctrl = FlatnessController::new(SimVehicle::default(), design, gains);
        let mut got = sorted_eigs(closed_loop_jacobian(plant, &ctrl, hover, &r));
        assert_eq!(got.len(), 12);
        // Match each configured pole to the nearest unused eigenvalue.
        for w in &want {
            let (i, d) = got
                .iter()
                .enumerate()
                .map(|(i, g)| (i, (g.0 - w.0).hypot(g.1 - w.1)))
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            assert!(d < 1e-4, "{plant:?}: pole {w:?} not found in {got:?}");
            got.remove(i);
        }
    }
}

#[test]
fn gains_are_the_characteristic_polynomial() {
    // (s+1)(s+2)(s+3)(s+4) = s^4 + 10 s^3 + 35 s^2 + 50 s + 24
    let g = distinct_poles().gains().unwrap();
    assert_eq!(g.x, [10.0, 35.0, 50.0, 24.0]);
    assert_eq!(g.z, [4.0, 3.75]);
    assert_eq!(g.yaw, [4.0, 5.0]); // s^2 + 4 s + 5
    assert!(Poles {
        z: vec![Pole::Real(1.0); 2],
        ..Poles::default()
    }
    .gains()
    .unwrap_err()
    .0
    .contains("poles_z[0]"));
    assert!(Poles {
        xy: vec![Pole::Real(-1.0); 3],
        ..Poles::default()
    }
    .gains()
    .unwrap_err()
    .0
    .contains("3 poles"));
}

/// The x error of the linear plant from an offset follows e'''' + 10 e''' + 35 e'' + 50 e' + 24 e = 0,
/// e(0) = -offset, derivatives 0: e(t) = -d (-1/6 e^{-4t} + 2 e^{-3t} - 3 e^{-2t} + 4/3... ) computed here
/// by integrating the companion form finely.
#[test]
fn linear_model_converges_from_an_offset_at_the_configured_rate() {
    let ctrl = FlatnessController::new(
        SimVehicle::default(),
        DesignModel::Hover,
        distinct_poles().gains().unwrap(),
    );
    let d = [0.5, -0.4, 0.3];
    let mut cfg = SimConfig::new(ctrl, 8.0, State::at_rest(d[0], d[1], 5.0 + d[2], 0.0));
    cfg.plant = Plant::Linear;
    cfg.integrator = Integrator::Rk4;
    let run = Simulator::new(cfg)
        .unwrap()
        .run(&HoverAt([0.0, 0.0, 5.0]), |_, _| {})
        .unwrap();
    // Reference solution of the x error channel.
    let k = [10.0, 35.0, 50.0, 24.0];
    let mut e = [-d[0], 0.0, 0.0, 0.0]; // e, e', e'', e'''
    let h = 1e-4;
    let mut t = 0.0;
    for rec in run.records.iter().step_by(50) {
        while t < rec.t - 1e-12 {
            let e4 = -(k[0] * e[3] + k[1] * e[2] + k[2] * e[1] + k[3] * e[0]);
            e = [
                e[0] + h * e[1],
                e[1] + h * e[2],
                e[2] + h * e[3],
                e[3] + h * e4,
            ];
            t += h;
        }
        let sim_e = 0.0 - rec.state.pos[0];
        assert!(
            (sim_e - e[0]).abs() < 0.01 * d[0],
            "t = {}: {} vs {}",
            rec.t,
            sim_e,
            e[0]
        );
    }
    let last = run.records.last().unwrap();
    assert!(last.state.pos[0].abs() < 2e-3 && last.state.pos[1].abs() < 2e-3);
    assert!((last.state.pos[2] - 5.0).abs() < 1e-4);
    assert!(run
        .records
        .iter()
        .all(|r| r.rotors.thrust.iter().all(|t| (0.0..=1.0).contains(t))));
}

#[test]
fn fault_model_loss_saturation_and_accommodation() {
    let v = SimVehicle::default();
    let mut a = Actuators {
        faults: vec![Fault {
            rotor: 3,
            loss: 0.25,
            time: 2.0,
        }],
        accommodation: None,
    };
    let want = [0.5, 0.6, 0.7, 0.8];
    let before = a.apply(&v, 1.99, &want);
    assert_eq!(before.thrust, want);
    let after = a.apply(&v, 2.0, &want);
    let close = |a: [f64; 4], b: [f64; 4]| a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12);
    assert!(close(after.thrust, [0.5, 0.6, 0.7, 0.6])); // (41): 0.75 * 0.8
    assert_eq!(a.loss_at(2.5), [0.0, 0.0, 0.0, 0.25]);
    // Saturation to [0, (1 - delta) T_max].
    let sat = a.apply(&v, 3.0, &[-0.2, 1.3, 0.5, 1.2]);
    assert!(close(sat.thrust, [0.0, 1.0, 0.5, 0.75]));
    assert_eq!(sat.saturated, [true, true, false, true]);
    // (2): u1 = sum T / m.
    assert!((sat.u[0] - (2.25 * 8.0) / 2.0).abs() < 1e-12);
    // Accommodation: command scaled by 1 / (1 - 0.25), exact compensation below saturation.
    a.accommodation = Some(Accommodation {
        time: 2.0,
        loss: [0.0, 0.0, 0.0, 0.25],
    });
    let acc = a.apply(&v, 3.0, &want);
    assert!((acc.command[3] - 0.8 / 0.75).abs() < 1e-12);
    assert!(acc.saturated[3]);
    let acc = a.apply(&v, 3.0, &[0.5, 0.6, 0.7, 0.7]);
    assert!((acc.thrust[3] - 0.7).abs() < 1e-12 && !acc.saturated[3]);
}

fn scenario(name: &str) -> Scenario {
    Scenario::from_path(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name),
    )
    .unwrap()
}

#[test]
fn v_d_linear_tracks_within_5_cm_with_thrusts_in_bounds() {
    let s = scenario("v-d-linear.toml");
    assert!((s.reference.end_time() - 6.8155).abs() < 1e-3);
    let out = s.run(|_, _| {}).unwrap();
    let sum = &out.summary;
    assert!(sum.final_position_error < 0.05, "{}", sum.text());
    assert!(sum.goal_reached);
    assert!(sum.thrust_min >= 0.0 && sum.thrust_max <= 1.0);
    assert!(sum.rotors.iter().all(|r| r.saturated_steps == 0));
    // Planned with rho = 0.1: the linear plant keeps within [rho, 1 - rho] up to the feedback.
    assert!(
        sum.thrust_min > 0.1 - 0.02 && sum.thrust_max < 0.9 + 0.02,
        "{}",
        sum.text()
    );
}

#[test]
fn v_e_without_accommodation_saturates_and_misses_the_goal() {
    let out = scenario("v-e-fault.toml").run(|_, _| {}).unwrap();
    let sum = &out.summary;
    assert!(!sum.goal_reached, "{}", sum.text());
    assert!(sum.final_position_error > 0.1);
    assert!(sum.rotors[3].saturated_steps > 0 && sum.rotors[3].command_max > 1.0);
    // Delivered thrust of rotor 4 never above 1 - delta_4 after the fault (42).
    for r in out.run.records.iter().filter(|r| r.t >= 2.0) {
        assert!(r.rotors.thrust[3] <= 0.75 + 1e-12);
    }
}

#[test]
fn v_e_with_accommodation_and_replanning_reaches_the_goal() {
    let out = scenario("v-e-fault-replan.toml").run(|_, _| {}).unwrap();
    let sum = &out.summary;
    assert!(sum.goal_reached, "{}", sum.text());
    let rp = sum.replan.as_ref().unwrap();
    let tf = rp.tf.expect("replanning found a plan");
    // Longer than what was left of the fault-free plan (6.8155 - 2.5 s), as in the paper.
    assert!(tf > 6.8155 - 2.5 && tf < 20.0, "{tf}");
    assert!((rp.time - 2.5).abs() < 1e-9 && rp.margin == 0.0 && rp.loss[3] == 0.25);
    for r in out.run.records.iter().filter(|r| r.t >= 2.5) {
        assert!(r.rotors.thrust.iter().all(|t| (0.0..=1.0).contains(t)));
        assert!(r.rotors.thrust[3] <= 0.75 + 1e-12);
    }
}

#[test]
fn replanning_hand_off_is_continuous() {
    let out = scenario("v-e-fault-replan.toml").run(|_, _| {}).unwrap();
    let recs = &out.run.records;
    let k = recs.iter().position(|r| r.t >= 2.5 - 1e-9).unwrap();
    let (before, at) = (&recs[k - 1], &recs[k]);
    // The new reference starts at the vehicle's flat state: zero error in position and velocity.
    let s = at.state;
    let r = at.reference;
    for (got, want) in [
        (r.x[0], s.pos[0]),
        (r.y[0], s.pos[1]),
        (r.z[0], s.pos[2]),
        (r.x[1], s.vel[0]),
        (r.y[1], s.vel[1]),
    ] {
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
    // x'' and x''' of the new reference are those of the vehicle through model (6).
    let g = 9.8;
    assert!((r.x[2] - g * s.att[0]).abs() < 1e-9 && (r.x[3] - g * s.rate[0]).abs() < 1e-9);
    // The reference and the thrusts do not jump: the change across the hand-off is of the
    // size of an ordinary step's change.
    let typical = recs[k - 20..k - 1]
        .windows(2)
        .map(|w| {
            (0..4)
                .map(|i| (w[1].rotors.command[i] - w[0].rotors.command[i]).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    let jump = (0..4)
        .map(|i| (at.rotors.command[i] - before.rotors.command[i]).abs())
        .fold(0.0, f64::max);
    assert!(
        jump < 3.0 * typical + 1e-3,
        "hand-off jump {jump}, typical step {typical}"
    );
    assert!((at.reference.x[0] - before.reference.x[0]).abs() < 0.1);
}

#[test]
fn nonlinear_runs_reach_their_goals() {
    for name in ["v-b-3d.toml", "v-d-nonlinear.toml", "v-a-waypoints.toml"] {
        let out = scenario(name).run(|_, _| {}).unwrap();
        let sum = &out.summary;
        assert!(sum.goal_reached, "{name}: {}", sum.text());
        assert!(sum.thrust_min >= 0.0 && sum.thrust_max <= 1.0);
    }
    // §V-B: above 1 - rho = 0.8 (model mismatch), below 1 (Fig. 4).
    let s = scenario("v-b-3d.toml").run(|_, _| {}).unwrap().summary;
    assert!(s.thrust_max > 0.8 && s.thrust_max < 1.0, "{}", s.text());
    assert!(s.rotors.iter().all(|r| r.saturated_steps == 0));
}

#[test]
fn euler_and_rk4_agree_at_0_01_s() {
    let mut s = scenario("v-d-linear.toml");
    let a = s.run(|_, _| {}).unwrap().run.records;
    s.config.integrator = Integrator::Rk4;
    let b = s.run(|_, _| {}).unwrap().run.records;
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p.state.pos[1] - q.state.pos[1]).abs())
        .fold(0.0, f64::max);
    assert!(worst > 0.0 && worst < 0.05, "{worst}");
}

#[test]
fn noise_is_seeded() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/v-d-linear.toml"),
    )
    .unwrap();
    let noisy = format!("{text}\n[noise]\nseed = 7\nposition = 0.01\nvelocity = 0.01\nangle = 0.001\nrate = 0.001\n");
    let s = Scenario::from_toml(&noisy, "noisy").unwrap();
    let a = s.run(|_, _| {}).unwrap();
    let b = s.run(|_, _| {}).unwrap();
    assert_eq!(
        a.run.records.last().unwrap().state,
        b.run.records.last().unwrap().state
    );
    let clean = Scenario::from_toml(&text, "clean")
        .unwrap()
        .run(|_, _| {})
        .unwrap();
    assert_ne!(
        a.run.records.last().unwrap().state,
        clean.run.records.last().unwrap().state
    );
    assert!(a.summary.final_position_error < 0.05);
}

#[test]
fn bad_scenarios_name_the_field() {
    let cases = [
        ("[trajectory]\nwaypoints = []\n", "trajectory (line 1, column 1): missing field `goal`"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[[fault]]\nrotor = 5\nloss = 0.1\ntime = 1.0\n", "fault[0].rotor = 5"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[[fault]]\nrotor = 1\nloss = 1.5\ntime = 1.0\n", "fault[0].loss = 1.5"),
        ("step = -1.0\n[trajectory]\ngoal = { x = [1.0] }\n", "step = -1"),
        ("plant = \"quantum\"\n[trajectory]\ngoal = { x = [1.0] }\n", "plant (line 1, column 9): unknown variant `quantum`"),
        ("[trajectory]\nlimits = { margin = 0.7 }\ngoal = { x = [1.0] }\n", "limits.margin = 0.7"),
        ("[trajectory]\ngoal = { x = [1.0], duration = -2.0 }\n", "leg 1 (start -> goal): invalid duration = -2"),
        ("[trajectory]\nwaypoints = [{ x = [1.0], duration = -2.0 }]\ngoal = { x = [1.0] }\n", "leg 1 (start -> waypoint 1): invalid duration = -2"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[controller]\npoles_xy = [-1.0, 2.0, -1.0, -1.0]\n", "controller.poles_xy[1]"),
        ("[trajectory]\ngoal = { x = [1.0], q = 2.0 }\n", "trajectory.goal.q (line 2, column 21): unknown field `q`"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[vehicle]\nmass = 0.0\n", "vehicle.mass = 0"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[vehicle]\ndrag = [0.0]\n", "vehicle.drag must have 6 entries, got 1"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[trajectory.vehicle]\nmass = 2.0\n", "trajectory.vehicle is not allowed"),
        ("[trajectory]\nstart = { x = [1.0], duration = 1.0 }\ngoal = { x = [1.0] }\n", "trajectory.start.duration is not allowed"),
        ("[trajectory]\ngoal = { x = [1.0] }\n[controller]\nmodel = \"pid\"\n", "controller.model (line 4, column 9): unknown variant `pid`"),
    ];
    for (text, want) in cases {
        let e = Scenario::from_toml(text, "bad").unwrap_err().0;
        assert!(e.contains(want), "{e:?} should name {want:?}");
        assert!(!e.contains('\n'));
    }
}

#[test]
fn csv_and_figures_are_written() {
    let dir = std::env::temp_dir().join(format!("quadplan-sim-test-{}", std::process::id()));
    let args = quadplan::cli::simulate::SimulateArgs {
        scenario: Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/v-e-fault-replan.toml"),
        out: dir.clone(),
        json: true,
        integrator: None,
        quiet: true,
    };
    assert_eq!(quadplan::cli::simulate::run(&args), 0);
    let csv = std::fs::read_to_string(dir.join("log.csv")).unwrap();
    assert!(csv.starts_with(quadplan::sim::CSV_HEADER));
    assert!(csv.lines().count() > 1000);
    let thrusts = std::fs::read_to_string(dir.join("thrusts.svg")).unwrap();
    assert!(
        thrusts.contains("rotor 4")
            && thrusts.contains("1 - delta_i - rho")
            && thrusts.contains("replanned")
    );
    let flat = std::fs::read_to_string(dir.join("flat_outputs.svg")).unwrap();
    assert!(flat.contains("F2 = x") && flat.contains("F3 = y") && flat.contains("reference"));
    let path = std::fs::read_to_string(dir.join("path.svg")).unwrap();
    assert!(path.contains("x-y plane") && path.contains("3D"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["goal_reached"], true);
    assert!(summary["replan"]["tf"].as_f64().unwrap() > 4.0);
    std::fs::remove_dir_all(&dir).ok();
    // A missing file is one error line and exit code 2 (bad input, as the README says).
    let bad = quadplan::cli::simulate::SimulateArgs {
        scenario: "does/not/exist.toml".into(),
        ..args
    };
    assert_eq!(quadplan::cli::simulate::run(&bad), 2);
}

#[test]
fn report_section_gives_the_replanned_tf_beside_the_papers() {
    let dir = std::env::temp_dir().join(format!("quadplan-sim-report-{}", std::process::id()));
    let (title, body) = quadplan::cli::simulate::report_section_in(&dir);
    assert!(title.contains("V-E"));
    assert!(
        body.contains("replanned t_f = ") && body.contains("paper: 10.06 s"),
        "{body}"
    );
    assert!(body.contains("goal reached"), "{body}");
    assert!(body.contains(&dir.display().to_string()));
    assert!(dir.join("thrusts.svg").exists() && dir.join("flat_outputs.svg").exists());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_planned_multi_leg_mission_file_is_flown_as_it_is() {
    // The mission file, unchanged, as the scenario's [trajectory].
    let mission: toml::Table = toml::from_str(
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("missions/v_a_waypoints.toml"),
        )
        .unwrap(),
    )
    .unwrap();
    let mut scenario: toml::Table =
        toml::from_str("plant = \"linear\"\n[controller]\nmodel = \"hover\"\n").unwrap();
    scenario.insert("trajectory".into(), toml::Value::Table(mission));
    let s = Scenario::from_toml(&toml::to_string(&scenario).unwrap(), "v-a minimal").unwrap();
    let planned = quadplan::trajectory::Trajectory::plan(
        quadplan::mission_file::parse_route_toml(
            &std::fs::read_to_string(
                Path::new(env!("CARGO_MANIFEST_DIR")).join("missions/v_a_waypoints.toml"),
            )
            .unwrap(),
        )
        .unwrap(),
    )
    .unwrap();
    let legs: Vec<(f64, f64)> = s.reference.segments().map(|(t0, p)| (t0, p.tf)).collect();
    let want: Vec<(f64, f64)> = planned.legs.iter().map(|l| (l.t0, l.plan.tf)).collect();
    assert_eq!(legs, want, "the scenario flies the plan of `quadplan plan`");
    let out = s.run(|_, _| {}).unwrap();
    assert!(
        out.summary.final_position_error < 0.05,
        "{}",
        out.summary.final_position_error
    );
}

// ---- issue 13 item 7: bounded runs, exit codes, messages, crashes ----

const FLIGHT: &str = "[trajectory]\nstart = { x = [0.0], y = [0.0], z = [5.0] }\ngoal = { x = [20.0], y = [30.0], z = [5.0] }\n";

fn scenario_error(text: &str) -> String {
    match quadplan::sim::Scenario::from_toml(text, "t") {
        Ok(_) => panic!("accepted {text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn simulate_step_count_limit_refused() {
    let e = scenario_error(&format!("step = 1e-7\n{FLIGHT}"));
    assert!(
        e.contains("steps, more than the limit of 200000 steps per run"),
        "{e}"
    );
    assert_eq!(quadplan::sim::MAX_STEPS, 200_000);
    // At the limit it is accepted, beyond it not.
    let ok =
        quadplan::sim::Scenario::from_toml(&format!("step = 5e-3\nduration = 1000\n{FLIGHT}"), "t");
    assert!(ok.is_ok(), "{:?}", ok.err());
    let e = scenario_error(&format!("step = 5e-3\nduration = 1000.01\n{FLIGHT}"));
    assert!(e.contains("200002 steps"), "{e}");
}

#[test]
fn simulate_bad_scenario_exits_2() {
    let dir = std::env::temp_dir().join(format!("quadplan-sim-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in [
        ("steps.toml", format!("step = 1e-7\n{FLIGHT}")),
        ("value.toml", format!("step = -1\n{FLIGHT}")),
        ("syntax.toml", "step = [\n".to_string()),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let args = quadplan::cli::simulate::SimulateArgs {
            scenario: path,
            out: dir.join("out"),
            json: false,
            integrator: None,
            quiet: true,
        };
        assert_eq!(quadplan::cli::simulate::run(&args), 2, "{name}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn simulate_messages_name_the_values_written() {
    // A waypoint duration of 1e6 s: the message names the reference's end and the hold, not
    // a derived "duration".
    let e = scenario_error(
        "[trajectory]\nstart = { z = [5.0] }\ngoal = { x = [20.0], z = [5.0], duration = 1e6 }\n",
    );
    assert!(
        e.contains("the reference ends at") && !e.starts_with("invalid duration"),
        "{e}"
    );
    // Accommodation defaulting to a fault's loss of 1.
    let e = scenario_error(&format!(
        "{FLIGHT}[[fault]]\nrotor = 1\nloss = 1.0\ntime = 1.0\n[accommodation]\ntime = 1.5\n"
    ));
    assert!(
        e.contains("accommodation.loss is not given") && e.contains("rotor 1 entirely"),
        "{e}"
    );
}

#[test]
fn simulate_crash_reported_below_ground() {
    let mut text = format!("duration = 8.0\n{FLIGHT}");
    for rotor in 1..=4 {
        text += &format!("[[fault]]\nrotor = {rotor}\nloss = 1.0\ntime = 1.0\n");
    }
    let s = quadplan::sim::Scenario::from_toml(&text, "fall").unwrap();
    let out = s.run(|_, _| {}).unwrap();
    let t = out.summary.crash_time.expect("a crash");
    assert!(t > 1.0 && t < 8.0, "{t}");
    assert!(!out.summary.goal_reached);
    assert!(out.summary.text().contains("CRASHED"));
    // The nominal flight does not crash.
    let s = quadplan::sim::Scenario::from_toml(FLIGHT, "fly").unwrap();
    let out = s.run(|_, _| {}).unwrap();
    assert_eq!(out.summary.crash_time, None);
    assert_eq!(out.summary.ground, 0.0);
}

#[test]
fn simulate_memory_bounded_streams_the_log() {
    let s = quadplan::sim::Scenario::from_toml(quadplan::cli::simulate::V_E_REPLAN_TOML, "v-e")
        .unwrap();
    let full = s.run(|_, _| {}).unwrap();
    let mut rows = 0usize;
    let mut last_t = f64::NEG_INFINITY;
    let mut sink = |r: &quadplan::sim::Record| {
        assert!(r.t > last_t);
        last_t = r.t;
        rows += 1;
        Ok(())
    };
    let streamed = s.run_streaming(|_, _| {}, &mut sink, 100).unwrap();
    // Every step reaches the log, at most 2 x 100 (+ the last) stay in memory, and the
    // summary is the same as from every record.
    assert_eq!(rows, full.run.records.len());
    assert!(
        streamed.run.records.len() <= 201,
        "{}",
        streamed.run.records.len()
    );
    assert!(streamed.run.records.len() >= 100);
    assert_eq!(streamed.summary, full.summary);
    assert_eq!(
        streamed.run.records.last().unwrap().t,
        full.run.records.last().unwrap().t
    );
}
