//! `include/quadplan.h` is what cbindgen makes of `src/lib.rs` today: a stale committed
//! header fails here. `QUADPLAN_BLESS=1 cargo test -p planner-ffi --test header` rewrites it.

use std::path::Path;

#[test]
fn header_is_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut fresh = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut fresh);
    let fresh = String::from_utf8(fresh).expect("UTF-8 header");
    let path = dir.join("include/quadplan.h");
    if std::env::var_os("QUADPLAN_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("write include/quadplan.h");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == fresh,
        "planner-ffi/include/quadplan.h is stale: run QUADPLAN_BLESS=1 cargo test -p planner-ffi --test header"
    );
}
