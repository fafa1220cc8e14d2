//! What the tests that link the C library share.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Builds the static library with the profile the tests run under (`cargo test` or `cargo
/// test --release`), into the target directory the tests run from, or into `own` (a target
/// directory of its own, built with `rustflags`); returns its path.
pub fn static_library(own: Option<(&Path, &str)>) -> PathBuf {
    // The test binary is target/<profile dir>/deps/<test>-*: the library is beside deps/.
    let exe = std::env::current_exe().expect("test executable");
    let dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target profile directory")
        .to_path_buf();
    // The profile whose output directory that is ("debug" is the test profile's).
    let dir_name = dir.file_name().and_then(|n| n.to_str()).unwrap_or("debug");
    let profile = if dir_name == "debug" {
        "test"
    } else {
        dir_name
    };
    let target = match own {
        Some((target, _)) => target.to_path_buf(),
        None => dir.parent().expect("target directory").to_path_buf(),
    };
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(cargo);
    build
        .args(["build", "--profile", profile, "-p", "planner-ffi", "--lib"])
        .arg("--target-dir")
        .arg(&target);
    if let Some((_, rustflags)) = own {
        // `CARGO_ENCODED_RUSTFLAGS` (set when the tests' own build had flags) would win.
        build
            .env("RUSTFLAGS", rustflags)
            .env_remove("CARGO_ENCODED_RUSTFLAGS");
    }
    let status = build.status().expect("run cargo build");
    assert!(status.success(), "cargo build of the static library failed");
    target.join(dir_name).join("libplanner_ffi.a")
}
