//! Runs planner-gen: writes the generated constraint code into OUT_DIR, where `src/generated.rs`
//! includes it. The build script is rebuilt, and so rerun, whenever planner-gen changes.
//!
//! It also tells the crate whether the target does f64 arithmetic in software
//! (`cfg(soft_f64)`, see `src/poly/ops.rs`).

fn main() {
    let out = std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR");
    if let Err(e) = planner_gen::write_to(std::path::Path::new(&out)) {
        panic!("planner-gen failed: {e}");
    }
    println!("cargo:rustc-check-cfg=cfg(soft_f64)");
    if soft_f64() {
        println!("cargo:rustc-cfg=soft_f64");
    }
    println!("cargo:rerun-if-changed=build.rs");
}

/// Whether f64 arithmetic is a library call on the target: a bare-metal ARM core (Cortex-M)
/// unless the flags name one with a double-precision FPU (`-C target-cpu=cortex-m7`, `-m55`,
/// `-m85`, or a target feature `+fp64` / `+fp-armv8d16` / `+vfp*d16`, ...). Stable Rust does
/// not expose ARM's target features to `cfg`, so the flags are read here. An A-class ARM
/// (`target_os` not `none`) has a double-precision FPU. Only code size and speed depend on it,
/// never a value (`src/poly/ops.rs`).
fn soft_f64() -> bool {
    let var = |k: &str| std::env::var(k).unwrap_or_default();
    if var("CARGO_CFG_TARGET_ARCH") != "arm" || var("CARGO_CFG_TARGET_OS") != "none" {
        return false;
    }
    let flags = var("CARGO_ENCODED_RUSTFLAGS").replace('\x1f', " ");
    let dp_cpu = ["cortex-m7", "cortex-m55", "cortex-m85"]
        .iter()
        .any(|c| flags.contains(&format!("target-cpu={c}")));
    let dp_feature = flags.split([' ', ',', '=']).any(|f| {
        f.starts_with('+')
            && (f == "+fp64" || f.starts_with("+fp-armv8") || f.starts_with("+vfp"))
            && !f.ends_with("sp")
    });
    !(dp_cpu || dp_feature)
}
