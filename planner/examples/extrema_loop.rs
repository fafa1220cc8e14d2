//! Profiling aid: evaluate the Table I mission's thrust extrema many times.
fn main() {
    let c = planner::ThrustConstraints::new(&planner::Mission::table_i(planner::Degrees::D5_9))
        .unwrap();
    let mut acc = 0.0;
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    for k in 0..n {
        let e = c.extrema_at(6.9 + 1e-7 * k as f64);
        acc += e[0].max + e[1].max;
    }
    println!("{acc}");
}
