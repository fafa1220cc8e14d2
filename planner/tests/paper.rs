//! The paper's planning figures (paper-numbers.md), to 1e-4 s.

use planner::{evaluate_at, plan_min_time, Degrees, FlatState, Mission, Vehicle};

fn tf(m: &Mission) -> f64 {
    plan_min_time(m)
        .expect("the paper's missions are feasible")
        .tf
}

#[test]
fn table_i_model_6() {
    assert!((tf(&Mission::table_i(Degrees::D3_7)) - 7.5253).abs() < 1e-4);
    assert!((tf(&Mission::table_i(Degrees::D5_9)) - 6.9622).abs() < 1e-4);
}

#[test]
fn section_v_b_rho_02() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.margin = 0.2;
    assert!((tf(&m) - 7.7872).abs() < 1e-4);
}

#[test]
fn section_v_d_xy_plane() {
    // z constant (any height: under (6) only z'' enters), goal (20, 30).
    let mut m = Mission::rest_to_rest(FlatState::at_rest(20.0, 30.0, 2.0, 0.0));
    m.start = FlatState::at_rest(0.0, 0.0, 2.0, 0.0);
    assert!((tf(&m) - 6.8155).abs() < 1e-4);
}

#[test]
fn hover_limit_46() {
    assert!((Vehicle::default().max_loss() - 0.3875).abs() < 1e-12);
}

#[test]
fn paper_figures_without_rotor_2_upper_bound() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.skip_upper[1] = true;
    assert!((tf(&m) - 6.6744).abs() < 1e-4);
    m.limits.margin = 0.2;
    assert!((tf(&m) - 7.3907).abs() < 1e-4);
}

#[test]
fn rotor_2_exceeds_its_bound_at_the_papers_7_39() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.margin = 0.2;
    let p = evaluate_at(&m, 7.39).unwrap();
    assert!(
        (p.extrema[1].max - 0.8414).abs() < 1e-4,
        "{:?}",
        p.extrema[1]
    );
    assert!(
        (p.extrema[3].max - 0.8001).abs() < 1e-4,
        "{:?}",
        p.extrema[3]
    );
}

#[test]
fn yaw_goal_changes_the_thrusts() {
    let m0 = Mission::table_i(Degrees::D5_9);
    let mut m1 = m0;
    m1.goal.yaw[0] = 3.0;
    let (p0, p1) = (plan_min_time(&m0).unwrap(), plan_min_time(&m1).unwrap());
    assert!((p1.tf - p0.tf).abs() > 1e-3, "{} vs {}", p1.tf, p0.tf);
    let t = 0.3 * p1.tf;
    let (a, b) = (p1.thrust(t), evaluate_at(&m0, p1.tf).unwrap().thrust(t));
    assert!((a[0] - b[0]).abs() > 1e-6);
}
