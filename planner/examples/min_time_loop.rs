//! Profiling aid: plan the Table I missions many times.
fn main() {
    let d = match std::env::args().nth(1).as_deref() {
        Some("3-7") => planner::Degrees::D3_7,
        _ => planner::Degrees::D5_9,
    };
    let m = planner::Mission::table_i(d);
    let mut acc = 0.0;
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    for _ in 0..n {
        acc += planner::plan_min_time(std::hint::black_box(&m)).unwrap().tf;
    }
    println!("{acc}");
}
