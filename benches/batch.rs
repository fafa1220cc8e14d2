//! Speed beyond one mission: `random/{5-9,3-7}` plans 1 000 random missions of each degree
//! pair (moving starts, rotor faults, random goals; hover model, minimal time) and reports the
//! time per mission, `random/small-angle-{5-9,3-7}` the same missions under model (5); `batch/jsonl` runs 200 000 mixed random missions (`quadplan validate`'s
//! generator: both degrees and models, every objective, angle bounds, faults, moving starts)
//! through the CLI's `--jsonl` path, parsing and output included, on every core.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use planner::{Degrees, Mission, Model};
use quadplan::cli::batch::batch;
use quadplan::cli::validate::random_mission;
use quadplan::mission_file::to_file;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// 1 000 missions of `degrees`: random goal within 30 m, a moving start (velocity and, where
/// the degree carries it, acceleration) in half of them, a fault on a random rotor in a third.
fn random_missions(degrees: Degrees, seed: u64) -> Vec<Mission> {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    (0..1000)
        .map(|_| {
            let mut m = Mission::table_i(degrees);
            m.goal.x[0] = r.gen_range(-30.0..30.0);
            m.goal.y[0] = r.gen_range(-30.0..30.0);
            m.goal.z[0] = r.gen_range(-5.0..5.0);
            if r.gen_bool(0.5) {
                m.start.x[1] = r.gen_range(-2.0..2.0);
                m.start.y[1] = r.gen_range(-2.0..2.0);
                m.start.x[2] = r.gen_range(-0.5..0.5);
            }
            if r.gen_bool(1.0 / 3.0) {
                m.limits.loss[r.gen_range(0..4)] = r.gen_range(0.0..0.25);
            }
            m
        })
        .collect()
}

fn random(c: &mut Criterion) {
    let mut g = c.benchmark_group("random");
    for (id, d, model) in [
        ("5-9", Degrees::D5_9, Model::Hover),
        ("3-7", Degrees::D3_7, Model::Hover),
        ("small-angle-5-9", Degrees::D5_9, Model::SmallAngle),
        ("small-angle-3-7", Degrees::D3_7, Model::SmallAngle),
    ] {
        let missions: Vec<Mission> = random_missions(d, 7)
            .into_iter()
            .map(|m| Mission { model, ..m })
            .collect();
        // Per mission: criterion divides by the element count.
        g.throughput(Throughput::Elements(missions.len() as u64));
        g.bench_function(id, |b| {
            b.iter(|| {
                missions
                    .iter()
                    .map(|m| planner::plan(black_box(m)).map_or(0.0, |p| p.tf))
                    .sum::<f64>()
            })
        });
    }
    g.finish();
}

fn jsonl(c: &mut Criterion) {
    let n = 200_000;
    let mut input = String::new();
    for i in 0..n {
        let file = to_file(&random_mission(1, i));
        input.push_str(&serde_json::to_string(&file).expect("mission as JSON"));
        input.push('\n');
    }
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    g.throughput(Throughput::Elements(n));
    g.bench_function("jsonl", |b| {
        b.iter(|| batch(black_box(input.as_bytes()), std::io::sink()).expect("batch"))
    });
    g.finish();
}

criterion_group!(benches, random, jsonl);
criterion_main!(benches);
