//! The missions the firmware plans, shared word for word by the firmware (app/) and the host
//! comparison (host/): the two Table I missions, then 50 drawn by a fixed generator (moving
//! starts and goals, rotor faults (47), both degree pairs, and every model and objective).

use planner::{Degrees, FlatState, Mission, Model, Objective};

/// The planner feature (planner/Cargo.toml) mission `m` needs, `None` for minimal time under
/// the hover model (always compiled in).
#[allow(dead_code)] // used by the host only
pub fn needs(m: &Mission) -> Option<&'static str> {
    if m.model == Model::SmallAngle {
        Some("small-angle")
    } else if m.limits.pitch_max.is_some() || m.limits.roll_max.is_some() {
        Some("angles")
    } else if m.objective != Objective::Time {
        Some("energy")
    } else {
        None
    }
}

/// Number of missions: Table I (3/7, 5/9) and 50 drawn ones.
pub const COUNT: usize = 52;

/// A small deterministic generator (xorshift64*), the same on every target.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in `[lo, hi)`, from the top 53 bits.
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        lo + (hi - lo) * u
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// Mission `i` of [`COUNT`].
pub fn mission(i: usize) -> Mission {
    match i {
        0 => Mission::table_i(Degrees::D3_7),
        1 => Mission::table_i(Degrees::D5_9),
        _ => drawn(i as u64),
    }
}

fn drawn(i: u64) -> Mission {
    let mut d = Draw(0x9e37_79b9_7f4a_7c15 ^ i.wrapping_mul(0x1000_0000_01b3));
    let degrees = if d.below(2) == 0 {
        Degrees::D3_7
    } else {
        Degrees::D5_9
    };
    let mut m = Mission::table_i(degrees);
    m.goal = FlatState::at_rest(
        d.uniform(-30.0, 30.0),
        d.uniform(-30.0, 30.0),
        d.uniform(-5.0, 5.0),
        d.uniform(-1.0, 1.0),
    );
    // Moving starts: a velocity (and under 5/9 an acceleration) along x and y.
    if d.below(2) == 0 {
        m.start.x[1] = d.uniform(-2.0, 2.0);
        m.start.y[1] = d.uniform(-2.0, 2.0);
        if degrees == Degrees::D5_9 {
            m.start.x[2] = d.uniform(-0.5, 0.5);
        }
    }
    // A fault on one rotor (47).
    if d.below(3) == 0 {
        let rotor = d.below(4) as usize;
        m.limits.loss[rotor] = d.uniform(0.0, 0.25);
    }
    m.limits.margin = d.uniform(0.05, 0.15);
    // Models and objectives in turn.
    match i % 5 {
        0 => m.model = Model::SmallAngle,
        1 => m.objective = Objective::Energy,
        2 => m.objective = Objective::Weighted(d.uniform(0.2, 0.8)),
        3 => m.limits.pitch_max = Some(d.uniform(0.2, 0.5)),
        _ => {}
    }
    m
}
