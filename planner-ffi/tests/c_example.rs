//! The C and C++ examples compiled with the system compilers against the static library
//! (`-Wall -Wextra -Werror`, C99 pedantic) and run: their t_f are the Rust planner's.

mod common;

use std::path::Path;
use std::process::Command;

use planner::{plan, Degrees, Mission};

fn compile_and_run(compiler: &str, flags: &[&str], source: &str) -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = common::static_library(None);
    let exe = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{source}.bin"));
    let out = Command::new(compiler)
        .args(flags)
        .args(["-Wall", "-Wextra", "-Werror", "-I"])
        .arg(dir.join("include"))
        .arg(dir.join("examples").join(source))
        .arg(&lib)
        .args(["-lm", "-lpthread", "-ldl", "-o"])
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("run {compiler}: {e}"));
    assert!(
        out.status.success(),
        "{compiler} {source} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe).output().expect("run the example");
    let stdout = String::from_utf8_lossy(&run.stdout).into_owned();
    assert!(
        run.status.success(),
        "{source} exited with {}:\n{stdout}",
        run.status
    );
    stdout
}

#[test]
fn c_example_plans_table_i_as_the_library_does() {
    let out = compile_and_run("cc", &["-std=c99", "-pedantic"], "table_i.c");
    for (degrees, name) in [(Degrees::D5_9, "5/9"), (Degrees::D3_7, "3/7")] {
        let tf = plan(&Mission::table_i(degrees)).unwrap().tf;
        let line = format!("Table I {name}: tf {tf:.12} s");
        assert!(out.contains(&line), "missing `{line}` in:\n{out}");
    }
    assert!(out.contains("moving start, rotor 4 fault: tf"), "{out}");
    assert!(
        out.contains("bad mass: status 1, field vehicle.mass, value -2: invalid vehicle.mass = -2"),
        "{out}"
    );
}

#[test]
fn cpp_example_compiles_and_runs() {
    let out = compile_and_run("c++", &["-std=c++11", "-pedantic"], "table_i.cpp");
    let tf = plan(&Mission::table_i(Degrees::D5_9)).unwrap().tf;
    assert!(
        out.contains(&format!("Table I 5/9 from C++: tf {tf:.12} s")),
        "{out}"
    );
}
