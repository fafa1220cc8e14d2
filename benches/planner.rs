//! The planner's own speed: `min_time/{5-9,3-7}` (the Table I mission, rest to rest to
//! (20, 30, 4), rho = 0.1), `extrema/5-9` (all four rotors' exact extrema at one t_f),
//! `min_energy/5-9`, `min_time_angles/5-9`, and the small-angle model (5) benches.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use planner::{plan_min_time, Degrees, Mission, Model, ThrustConstraints};

fn min_time(c: &mut Criterion) {
    let mut g = c.benchmark_group("min_time");
    for (id, d) in [("5-9", Degrees::D5_9), ("3-7", Degrees::D3_7)] {
        let m = Mission::table_i(d);
        g.bench_function(id, |b| b.iter(|| plan_min_time(black_box(&m)).unwrap().tf));
    }
    g.finish();
}

fn extrema(c: &mut Criterion) {
    let mut g = c.benchmark_group("extrema");
    let k = ThrustConstraints::new(&Mission::table_i(Degrees::D5_9)).unwrap();
    g.bench_function("5-9", |b| b.iter(|| k.extrema_at(black_box(6.9622))));
    g.finish();
}

/// `min_energy/5-9`: the Table I mission (rho = 0.1) with the energy objective (39);
/// `min_time_angles/5-9`: the same mission for minimal time with |pitch|, |roll| <= 0.1 rad (32).
fn energy_and_angles(c: &mut Criterion) {
    let mut g = c.benchmark_group("min_energy");
    let mut m = Mission::table_i(Degrees::D5_9);
    m.objective = planner::Objective::Energy;
    g.bench_function("5-9", |b| {
        b.iter(|| planner::plan(black_box(&m)).unwrap().tf)
    });
    g.finish();
    let mut g = c.benchmark_group("min_time_angles");
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.pitch_max = Some(0.1);
    m.limits.roll_max = Some(0.1);
    g.bench_function("5-9", |b| {
        b.iter(|| plan_min_time(black_box(&m)).unwrap().tf)
    });
    g.finish();
}

/// `min_time_small_angle/{5-9,3-7}`: the Table I mission planned under the small-angle model
/// (5) with exact extrema (the paper's model (5) needed 604 ms per plan), and
/// `extrema_small_angle/5-9`: all four rotors' exact extrema at one t_f under (5).
fn min_time_small_angle(c: &mut Criterion) {
    let mut g = c.benchmark_group("min_time_small_angle");
    for (id, d) in [("5-9", Degrees::D5_9), ("3-7", Degrees::D3_7)] {
        let m = Mission {
            model: Model::SmallAngle,
            ..Mission::table_i(d)
        };
        g.bench_function(id, |b| b.iter(|| plan_min_time(black_box(&m)).unwrap().tf));
    }
    g.finish();
    let mut g = c.benchmark_group("extrema_small_angle");
    let m = Mission {
        model: Model::SmallAngle,
        ..Mission::table_i(Degrees::D5_9)
    };
    let k = ThrustConstraints::new(&m).unwrap();
    g.bench_function("5-9", |b| b.iter(|| k.extrema_at(black_box(6.8820))));
    g.finish();
}

criterion_group!(
    benches,
    min_time,
    extrema,
    energy_and_angles,
    min_time_small_angle
);
criterion_main!(benches);
