//! Profiling aid: plan the Table I missions under the small-angle model (5) many times
//! (`sa_loop 5-9|3-7 [n]`), or `n` varied missions around them (`sa_loop mix [n]`: goals,
//! moving starts and margins varied deterministically, both degree pairs).
use planner::{plan_min_time, Degrees, Mission, Model};

fn mixed(k: usize) -> Mission {
    let d = if k.is_multiple_of(2) {
        Degrees::D5_9
    } else {
        Degrees::D3_7
    };
    let mut m = Mission {
        model: Model::SmallAngle,
        ..Mission::table_i(d)
    };
    let f = |a: usize, b: usize| ((k * a + b) % 17) as f64 / 16.0 - 0.5;
    m.goal.x[0] += 20.0 * f(3, 1);
    m.goal.y[0] += 20.0 * f(5, 2);
    m.goal.z[0] += 6.0 * f(7, 3);
    m.start.x[1] = 2.0 * f(11, 4);
    m.start.y[1] = 2.0 * f(13, 5);
    m.start.z[1] = 0.8 * f(2, 6);
    m.limits.margin = 0.1 * (f(9, 7) + 0.5);
    m
}

fn main() {
    let arg = std::env::args().nth(1);
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|v| v.parse().ok())
        .unwrap_or(100_000);
    let missions: Vec<Mission> = match arg.as_deref() {
        Some("mix") => (0..64).map(mixed).collect(),
        Some(one) if one.starts_with('m') => vec![mixed(one[1..].parse().unwrap())],
        Some("3-7") => vec![Mission {
            model: Model::SmallAngle,
            ..Mission::table_i(Degrees::D3_7)
        }],
        _ => vec![Mission {
            model: Model::SmallAngle,
            ..Mission::table_i(Degrees::D5_9)
        }],
    };
    let (mut acc, mut failed) = (0.0, 0);
    for k in 0..n {
        match plan_min_time(std::hint::black_box(&missions[k % missions.len()])) {
            Ok(p) => acc += p.tf,
            Err(e) => {
                if n <= 64 {
                    eprintln!("mission {k}: {e}");
                }
                failed += 1
            }
        }
    }
    println!("{acc} ({failed} refused)");
}
