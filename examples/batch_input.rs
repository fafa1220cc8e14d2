//! Writes `n` (default 200 000) mixed random missions, one JSON object per line, as
//! `benches/batch.rs` feeds them to `quadplan plan --jsonl` (`quadplan validate`'s generator,
//! seed 1): `cargo run --release --example batch_input -- 200000 > missions.jsonl`.
use quadplan::cli::validate::random_mission;
use quadplan::mission_file::to_file;
use std::io::Write;

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200_000);
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    for i in 0..n {
        let file = to_file(&random_mission(1, i));
        serde_json::to_writer(&mut out, &file).expect("mission as JSON");
        out.write_all(b"\n").expect("stdout");
    }
}
