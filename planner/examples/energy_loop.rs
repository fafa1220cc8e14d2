//! Profiling aid: plan the Table I mission (5/9) many times with the energy objective (39)
//! (`energy`, the default) or for minimal time under |pitch|, |roll| <= 0.1 rad (`angles`).
fn main() {
    let mut m = planner::Mission::table_i(planner::Degrees::D5_9);
    match std::env::args().nth(1).as_deref() {
        Some("angles") => {
            m.limits.pitch_max = Some(0.1);
            m.limits.roll_max = Some(0.1);
        }
        _ => m.objective = planner::Objective::Energy,
    }
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let mut acc = 0.0;
    for _ in 0..n {
        acc += planner::plan(std::hint::black_box(&m)).unwrap().tf;
    }
    println!("{acc}");
}
