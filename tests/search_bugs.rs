//! The wrong answers the verifier's random validation found (`/work/notes/search-bugs.md`,
//! issue 13): each mission of `tests/data/search_bugs.jsonl` plans, keeps its bounds and its
//! boundary states, and no shorter duration does.

#[path = "../planner/tests/common/mod.rs"]
mod common;
#[path = "../planner/tests/common/missions.rs"]
mod missions;

use planner::{evaluate_at, plan, Plan};

fn violation(p: &Plan) -> f64 {
    common::dense_violation(p, 20000).max(missions::dense_angle_violation(p, 20000))
}

/// The largest miss of a boundary derivative (order >= 1) at the start and the goal,
/// relative to its scale.
fn boundary_miss(p: &Plan) -> f64 {
    let m = &p.mission;
    let mut worst: f64 = 0.0;
    for (t, state) in [(0.0, &m.start), (p.tf, &m.goal)] {
        let f = p.flat(t);
        let axes: [(&[f64], &[f64; 5]); 4] = [
            (&state.x, &f.x),
            (&state.y, &f.y),
            (&state.z, &f.z),
            (&state.yaw, &f.yaw),
        ];
        for (want, got) in axes {
            let kept = if want.len() == 5 {
                m.degrees.k_xy()
            } else {
                m.degrees.k_z()
            };
            for r in 0..=kept {
                let scale = if r == 0 {
                    1.0 + want[0].abs()
                } else {
                    1.0 + want[r].abs()
                };
                worst = worst.max((got[r] - want[r]).abs() / scale);
            }
        }
    }
    worst
}

#[test]
fn missions_found_wrong_by_the_verifier_are_planned_right() {
    let text = include_str!("data/search_bugs.jsonl");
    for (k, line) in text.lines().enumerate() {
        let m = quadplan::mission_file::parse_json(line).unwrap();
        let p = plan(&m).unwrap_or_else(|e| panic!("line {}: {e}", k + 1));
        let v = violation(&p);
        assert!(
            v <= 1e-12,
            "line {}: t_f {} violates a bound by {v:e}",
            k + 1,
            p.tf
        );
        let miss = boundary_miss(&p);
        assert!(
            miss <= 1e-9,
            "line {}: boundary state missed by {miss:e}",
            k + 1
        );
        if m.objective == planner::Objective::Time {
            let shorter = evaluate_at(&m, p.tf * (1.0 - 1e-7)).unwrap();
            let v = violation(&shorter);
            assert!(
                v > 0.0,
                "line {}: t_f {} is not minimal ({v:e})",
                k + 1,
                p.tf
            );
        }
        eprintln!("line {}: t_f {} violation {v:e} miss {miss:e}", k + 1, p.tf);
    }
}
