//! Print the t_f sweep's iterates for the Table I missions: `cargo run -p planner --example trace --features trace`.
fn main() {
    for d in [planner::Degrees::D5_9, planner::Degrees::D3_7] {
        let p = planner::plan_min_time(&planner::Mission::table_i(d)).unwrap();
        println!("{:?}: t_f = {}", d, p.tf);
    }
}
