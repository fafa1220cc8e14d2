//! Table I (§VI): the planning approaches agree with the expected minimal t_f, the numeric
//! root finder agrees with dense evaluation, the experiment is set up as documented.

use planner::{Constraint, Degrees, FlatState, Mission, PlanError, Side};
use quadplan::baselines::table1::{Approach, Batch, Config, GUESS_INTERVAL};
use quadplan::baselines::table1_report::Table1;
use quadplan::baselines::{Baseline, Model5Sampled, Model6NumericRoots, Model6Sampled, PAPER_STEP};

/// paper-numbers.md, exact values (4 decimals).
const MODEL5: [(Degrees, f64); 2] = [(Degrees::D3_7, 7.4484), (Degrees::D5_9, 6.8820)];
const MODEL6: [(Degrees, f64); 2] = [(Degrees::D3_7, 7.5253), (Degrees::D5_9, 6.9622)];

fn near4(tf: f64, want: f64) -> bool {
    (tf - want).abs() <= 5e-5
}

#[test]
fn model6_numeric_roots_minimal_time() {
    for (d, want) in MODEL6 {
        let p = Model6NumericRoots::new(&Mission::table_i(d)).unwrap();
        for guess in [4.0, 7.0, 11.0] {
            let s = p.solve(guess).unwrap();
            assert!(near4(s.tf, want), "{d:?} from {guess}: {}", s.tf);
            assert!(s.violation <= 0.0);
            // Minimal: a hair shorter is infeasible.
            assert!(p.violation(s.tf * (1.0 - 1e-8)).unwrap().value > 0.0);
        }
    }
}

#[test]
fn model6_sampled_minimal_time_and_the_grid() {
    for (d, want) in MODEL6 {
        let m = Mission::table_i(d);
        let sampled = Model6Sampled::new(&m, PAPER_STEP)
            .unwrap()
            .solve(9.0)
            .unwrap();
        let exact = Model6NumericRoots::new(&m).unwrap().solve(9.0).unwrap();
        assert!(near4(sampled.tf, want), "{d:?}: {}", sampled.tf);
        // A grid sees at most the true extremum: its t_f is never longer.
        assert!(sampled.tf <= exact.tf * (1.0 + 2e-9), "{d:?}");
        match d {
            // 3/7: the binding extremum is rotor 4 at t = 0, a grid point of every grid,
            // so even a coarse grid gives the exact t_f.
            Degrees::D3_7 => {
                let coarse = Model6Sampled::new(&m, 0.5).unwrap().solve(9.0).unwrap();
                assert!((coarse.tf - exact.tf).abs() < 1e-7 * exact.tf);
                assert!((sampled.tf - exact.tf).abs() < 1e-7 * exact.tf);
                assert_eq!(
                    exact.binding,
                    Constraint::Thrust {
                        rotor: 3,
                        side: Side::Upper
                    }
                );
            }
            // 5/9: an interior peak (rotor 2), which the 0.01 s grid misses by < 5 ms.
            Degrees::D5_9 => {
                let gap = exact.tf - sampled.tf;
                assert!(gap > 0.0 && gap < 1e-5, "{gap}");
                assert_eq!(
                    exact.binding,
                    Constraint::Thrust {
                        rotor: 1,
                        side: Side::Upper
                    }
                );
                let coarse = Model6Sampled::new(&m, 0.1).unwrap().solve(9.0).unwrap();
                assert!(exact.tf - coarse.tf > gap);
            }
        }
    }
}

#[test]
fn model5_sampled_minimal_time() {
    for (d, want) in MODEL5 {
        let m = Mission::table_i(d);
        let s = Model5Sampled::new(&m, PAPER_STEP)
            .unwrap()
            .solve(9.0)
            .unwrap();
        assert!(near4(s.tf, want), "{d:?}: {}", s.tf);
        // A 100 times finer grid moves it by less than 1e-6 s, never down.
        let fine = Model5Sampled::new(&m, PAPER_STEP / 100.0)
            .unwrap()
            .solve(9.0)
            .unwrap();
        assert!(
            fine.tf >= s.tf * (1.0 - 2e-9) && fine.tf - s.tf < 1e-6,
            "{d:?}: {} {}",
            s.tf,
            fine.tf
        );
    }
}

#[test]
fn paper_figure_without_rotor_2_upper_bound() {
    // paper-numbers.md: the paper's 6.67 s is the 5/9 model (6) minimum without rotor 2's
    // upper bound (6.6744 s).
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.skip_upper[1] = true;
    let s = Model6NumericRoots::new(&m).unwrap().solve(7.0).unwrap();
    assert!(near4(s.tf, 6.6744), "{}", s.tf);
    let g = Model6Sampled::new(&m, PAPER_STEP)
        .unwrap()
        .solve(7.0)
        .unwrap();
    assert!((g.tf - 6.67).abs() < 0.005);
}

fn general_missions() -> Vec<Mission> {
    let mut out = Vec::new();
    for d in [Degrees::D3_7, Degrees::D5_9] {
        let mut a = Mission::rest_to_rest(FlatState::at_rest(-5.0, 12.0, -3.0, 1.0));
        a.degrees = d;
        a.start.x[1] = 1.5;
        a.start.y[2] = -0.4;
        a.goal.z[1] = 0.3;
        a.start.yaw[1] = 0.2;
        a.limits.loss = [0.0, 0.1, 0.0, 0.05];
        a.limits.pitch_max = Some(0.3);
        a.limits.roll_max = Some(0.25);
        a.vehicle.mass = 1.6;
        out.push(a);
        let mut b = Mission::table_i(d);
        b.goal.x[1] = 2.0;
        b.goal.y[1] = -1.0;
        if d == Degrees::D5_9 {
            b.start.x[3] = 0.3;
            b.goal.y[4] = -0.2;
            b.start.z[2] = 0.5;
        }
        out.push(b);
    }
    out
}

#[test]
fn numeric_roots_equal_dense_evaluation() {
    for m in general_missions() {
        let roots = Model6NumericRoots::new(&m).unwrap();
        for tf in [3.0, 6.3, 11.0] {
            let dense = Model6Sampled::new(&m, tf / 200_000.0).unwrap().extrema(tf);
            let exact = roots.extrema(tf).unwrap();
            for i in 0..4 {
                // Exact extrema bound the sampled ones, and the dense grid comes within
                // its curvature error (step tf/200000).
                assert!(
                    exact.thrust_max[i] >= dense.thrust_max[i] - 1e-12,
                    "{m:?} {tf} {i}"
                );
                assert!(exact.thrust_min[i] <= dense.thrust_min[i] + 1e-12);
                assert!(
                    exact.thrust_max[i] - dense.thrust_max[i]
                        < 1e-9 * (1.0 + exact.thrust_max[i].abs())
                );
                assert!(
                    dense.thrust_min[i] - exact.thrust_min[i]
                        < 1e-9 * (1.0 + exact.thrust_min[i].abs())
                );
            }
            let bounded = [m.limits.pitch_max.is_some(), m.limits.roll_max.is_some()];
            for a in (0..2).filter(|&a| bounded[a]) {
                assert!(exact.angle_max[a] >= dense.angle_max[a] - 1e-12);
                assert!(exact.angle_max[a] - dense.angle_max[a] < 1e-9);
                assert!(dense.angle_min[a] - exact.angle_min[a] < 1e-9);
            }
        }
        // Both planners agree up to the grid's error on the minimal t_f.
        let e = roots.solve(8.0).unwrap();
        let s = Model6Sampled::new(&m, e.tf / 40_000.0)
            .unwrap()
            .solve(8.0)
            .unwrap();
        assert!(
            s.tf <= e.tf * (1.0 + 2e-9) && e.tf - s.tf < 1e-5 * e.tf,
            "{} {}",
            s.tf,
            e.tf
        );
    }
}

#[test]
fn model5_with_general_missions() {
    for m in general_missions() {
        let p = Model5Sampled::new(&m, PAPER_STEP).unwrap();
        let s = p.solve(8.0).unwrap();
        assert!(s.violation <= 0.0 && s.tf > 0.5 && s.tf < 50.0, "{s:?}");
        assert!(p.violation(s.tf * 0.999).unwrap().value > 0.0);
    }
    // Model (5) is singular where F1'' + g <= 0: a violent descent, far too short.
    let m = Mission::rest_to_rest(FlatState::at_rest(0.0, 0.0, -40.0, 0.0));
    let p = Model5Sampled::new(&m, PAPER_STEP).unwrap();
    assert!(matches!(p.violation(1.0), Err(v) if v <= 0.0));
    let s = p.solve(1.0).unwrap();
    assert!(p.violation(s.tf).unwrap().value <= 0.0);
}

#[test]
fn bad_input_is_refused_with_the_field() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.vehicle.thrust_max = f64::NAN;
    let e = Model6Sampled::new(&m, PAPER_STEP).unwrap_err();
    assert!(e.to_string().contains("vehicle.thrust_max"), "{e}");
    let m = Mission::table_i(Degrees::D5_9);
    let e = Model5Sampled::new(&m, 0.0).unwrap_err();
    assert!(e.to_string().contains("grid_step"), "{e}");
    let p = Model6NumericRoots::new(&m).unwrap();
    let e = p.solve(-1.0).unwrap_err();
    assert!(e.to_string().contains("initial_guess"), "{e}");
    let mut m = Mission::table_i(Degrees::D3_7);
    m.goal.z[2] = 1.0;
    assert!(matches!(
        Model6NumericRoots::new(&m),
        Err(PlanError::TooManyDerivatives {
            field: "goal.z",
            order: 2,
            max_order: 1,
            ..
        })
    ));
    let mut m = Mission::table_i(Degrees::D3_7);
    m.horizon = 5.0;
    assert!(matches!(
        Model6NumericRoots::new(&m).unwrap().solve(2.0),
        Err(PlanError::NoFeasibleTime { horizon, .. }) if horizon == 5.0
    ));
}

#[test]
fn batches_are_seeded_around_the_cell_optimum() {
    let config = Config::default();
    for a in [
        Approach::Model5Sampled,
        Approach::Model6Sampled,
        Approach::Model6NumericRoots,
    ] {
        let b = Batch::new(a, Degrees::D5_9, &config).unwrap();
        assert_eq!(b.guesses.len(), 100);
        let (lo, hi) = GUESS_INTERVAL;
        assert!(b
            .guesses
            .iter()
            .all(|&g| g >= lo * b.optimum && g < hi * b.optimum));
        assert_eq!(
            b.guesses,
            Batch::new(a, Degrees::D5_9, &config).unwrap().guesses
        );
        for r in b.runs().unwrap() {
            assert!((r.tf - b.optimum).abs() < 2e-9 * b.optimum, "{a:?}");
            assert!(r.evaluations > 2 && r.evaluations < 40);
        }
        let sum = b.run().unwrap();
        assert!((sum / 100.0 - b.optimum).abs() < 1e-8);
    }
    let other = Batch::new(
        Approach::Model6Sampled,
        Degrees::D3_7,
        &Config { seed: 7, ..config },
    )
    .unwrap();
    let first = Batch::new(Approach::Model6Sampled, Degrees::D3_7, &config).unwrap();
    assert_ne!(other.guesses, first.guesses);
}

#[test]
fn json_has_every_cell_keyed_as_the_bench() {
    let t = Table1::measure(
        &Config {
            runs: 3,
            ..Config::default()
        },
        std::time::Duration::from_millis(1),
    );
    assert!(t.complete());
    let j = t.json();
    for a in [
        "model5-sampled",
        "model6-sampled",
        "model6-algebraic",
        "model6-numeric-roots",
        "model5-algebraic",
    ] {
        for d in ["3-7", "5-9"] {
            let c = &j["cells"][format!("table_i/{a}/{d}")];
            assert!(c.is_object(), "{a}/{d}");
            assert!(c["time_s"].as_f64().unwrap() > 0.0, "{a}/{d}");
            assert!(c["tf_s"].as_f64().unwrap() > 6.8);
            assert!(c["time_per_run_s"].as_f64().unwrap() > 0.0);
        }
    }
    assert_eq!(
        j["ratios"]["model6-sampled/model6-algebraic"]["3-7"]["paper"]
            .as_f64()
            .map(|r| r.round()),
        Some(86.0)
    );
    assert!(
        j["ratios"]["model5-sampled/model6-algebraic"]["5-9"]["ours"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let text = t.text();
    assert!(text.contains("Model (5) (no algebraic constraints)") && text.contains("23.67 s"));
}

#[test]
fn generated_planner_minimal_time() {
    for (d, want) in MODEL6 {
        let plan = planner::plan_min_time(&Mission::table_i(d)).unwrap();
        assert!(near4(plan.tf, want), "{d:?}: {}", plan.tf);
    }
}

#[test]
fn numeric_roots_agree_with_the_generated_planner() {
    let mut missions: Vec<Mission> = MODEL6.iter().map(|&(d, _)| Mission::table_i(d)).collect();
    missions.extend(general_missions());
    for mut m in missions {
        // Pitch/roll bounds (32) left out: plan_min_time does not enforce them (yet).
        m.limits.pitch_max = None;
        m.limits.roll_max = None;
        let exact = Model6NumericRoots::new(&m).unwrap().solve(8.0);
        let plan = planner::plan_min_time(&m);
        match (exact, plan) {
            (Ok(e), Ok(p)) => assert!(
                (e.tf - p.tf).abs() < 1e-8 * p.tf,
                "{} vs {} for {m:?}",
                e.tf,
                p.tf
            ),
            (e, p) => panic!("{m:?}: numeric roots {e:?}, planner {p:?}"),
        }
    }
}

#[test]
fn command_arguments() {
    use clap::Parser;
    use quadplan::cli::table1::Table1Args;
    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: Table1Args,
    }
    let a = Cli::try_parse_from(["t", "--json", "--seed", "5", "--grid-step", "0.02"])
        .unwrap()
        .args;
    assert!(a.json && a.seed == 5 && a.grid_step == 0.02);
    assert_eq!(
        Cli::try_parse_from(["t"]).unwrap().args,
        Table1Args::default()
    );
    let bad = Table1Args {
        grid_step: -1.0,
        ..Table1Args::default()
    };
    assert_eq!(quadplan::cli::table1::run(&bad), 2);
    let bad = Table1Args {
        time_per_cell: f64::INFINITY,
        ..Table1Args::default()
    };
    assert_eq!(quadplan::cli::table1::run(&bad), 2);
}

#[test]
fn model5_algebraic_row_plans_the_papers_model_5_figures() {
    let config = Config::default();
    for (d, want) in [(Degrees::D3_7, 7.4484), (Degrees::D5_9, 6.8820)] {
        let b = Batch::new(Approach::Model5Algebraic, d, &config).unwrap();
        assert!((b.optimum - want).abs() < 1e-4, "{d:?}: {}", b.optimum);
        // The exact row agrees with the sampled model (5) row to the grid's resolution.
        let sampled = Batch::new(Approach::Model5Sampled, d, &config).unwrap();
        assert!((sampled.optimum - b.optimum).abs() < 1e-3);
    }
}
