//! Table I of the paper (§VI): the computing time of 100 runs of each planning approach on
//! the same minimal-time problem, one criterion id per cell,
//! `table_i/{model5-sampled,model6-sampled,model6-algebraic,model6-numeric-roots,model5-algebraic}/{3-7,5-9}`.
//! Each iteration is one batch of 100 runs ([`Batch::run`], as `quadplan table1` times it).
//!
//! `cargo bench --bench table_i` (briefly: `-- --warm-up-time 1 --measurement-time 3`).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use quadplan::baselines::table1::{degrees_id, Approach, Batch, Config, DEGREES};

fn table_i(c: &mut Criterion) {
    let config = Config::default();
    let mut group = c.benchmark_group("table_i");
    group.sample_size(10);
    for approach in Approach::ALL {
        for degrees in DEGREES {
            match Batch::new(approach, degrees, &config) {
                Ok(batch) => {
                    group.bench_function(
                        BenchmarkId::new(approach.id(), degrees_id(degrees)),
                        |b| b.iter(|| batch.run()),
                    );
                }
                Err(e) => eprintln!(
                    "table_i/{}/{}: not measured: {e}",
                    approach.id(),
                    degrees_id(degrees)
                ),
            }
        }
    }
    group.finish();
}

criterion_group!(benches, table_i);
criterion_main!(benches);
