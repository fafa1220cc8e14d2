//! The generated code is committed (`planner-gen/snapshot/generated.rs`, as prost-build's
//! `_expected` fixtures): this test fails when the generator's output differs from it, so
//! every change to generated code shows in review. Regenerate with
//!
//! ```sh
//! cargo run -p planner-gen -- --out planner-gen/snapshot
//! ```

#[test]
fn generated_code_matches_the_committed_snapshot() {
    let text = planner_gen::generate().unwrap();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("snapshot")
        .join(planner_gen::FILE_NAME);
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if text != committed {
        let line = text
            .lines()
            .zip(committed.lines())
            .position(|(a, b)| a != b)
            .unwrap_or_else(|| text.lines().count().min(committed.lines().count()));
        panic!(
            "the generated code differs from {} from line {} on ({} vs {} lines); review the \
             change and regenerate: cargo run -p planner-gen -- --out planner-gen/snapshot",
            path.display(),
            line + 1,
            text.lines().count(),
            committed.lines().count()
        );
    }
}
