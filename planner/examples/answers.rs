//! Regression aid: `answers [n]` plans `n` deterministic varied missions (both degree pairs,
//! both models, every objective, angle bounds, faults, moving starts, small and large moves)
//! and prints each answer's bits (t_f, energy, thrust extrema, binding) or its error, one line
//! per mission: two builds whose outputs are equal gave bit-for-bit the same answers.
use planner::{Degrees, Mission, Model, Objective};

fn mission(k: u64) -> Mission {
    // A small deterministic generator (splitmix64).
    let mut z = k.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut next = || {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut x = z;
        x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((x ^ (x >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let d = if next() < 0.5 {
        Degrees::D5_9
    } else {
        Degrees::D3_7
    };
    let mut m = Mission::table_i(d);
    let scale = [0.01, 1.0, 10.0, 100.0][(next() * 4.0) as usize];
    m.goal.x[0] = scale * (next() * 60.0 - 30.0);
    m.goal.y[0] = scale * (next() * 60.0 - 30.0);
    m.goal.z[0] = scale * (next() * 10.0 - 5.0);
    m.goal.yaw[0] = next() * 2.0 - 1.0;
    if next() < 0.5 {
        m.start.x[1] = next() * 4.0 - 2.0;
        m.start.y[1] = next() * 4.0 - 2.0;
        m.start.z[1] = next() - 0.5;
        m.start.x[2] = next() - 0.5;
    }
    if next() < 0.3 {
        m.limits.loss[(next() * 4.0) as usize] = next() * 0.3;
    }
    if next() < 0.2 {
        m.limits.pitch_max = Some(0.05 + next() * 0.3);
        m.limits.roll_max = Some(0.05 + next() * 0.3);
    }
    m.limits.margin = next() * 0.2;
    let o = next();
    m.objective = if o < 0.6 {
        Objective::Time
    } else if o < 0.8 {
        Objective::Energy
    } else {
        Objective::Weighted(next())
    };
    if next() < 0.15 {
        m.model = Model::SmallAngle;
    }
    m
}

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    for k in 0..n {
        match planner::plan(&mission(k)) {
            Ok(p) => {
                let mut line = format!("{k} {:x} {:x}", p.tf.to_bits(), p.energy.to_bits());
                for e in &p.extrema {
                    for v in [e.min, e.t_min, e.max, e.t_max] {
                        line.push_str(&format!(" {:x}", v.to_bits()));
                    }
                }
                let b = &p.binding;
                line.push_str(&format!(
                    " {:?} {:x} {:x}",
                    b.constraint,
                    b.time.to_bits(),
                    b.value.to_bits()
                ));
                println!("{line}");
            }
            Err(e) => println!("{k} {e}"),
        }
    }
}
