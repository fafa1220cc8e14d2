//! Runs planner-gen: writes the generated constraint code into OUT_DIR, where `src/generated.rs`
//! includes it. The build script is rebuilt, and so rerun, whenever planner-gen changes.

fn main() {
    let out = std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR");
    if let Err(e) = planner_gen::write_to(std::path::Path::new(&out)) {
        panic!("planner-gen failed: {e}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
