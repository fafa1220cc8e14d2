//! `planner-gen --out DIR`: write the planner's generated constraint code into DIR for reading.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = match args.as_slice() {
        [flag, dir] if flag == "--out" => PathBuf::from(dir),
        [flag] if flag == "--help" || flag == "-h" => {
            println!("usage: planner-gen --out DIR\n\nWrites the planner's generated constraint code to DIR/{}.", planner_gen::FILE_NAME);
            return ExitCode::SUCCESS;
        }
        _ => {
            eprintln!("error: usage: planner-gen --out DIR");
            return ExitCode::from(2);
        }
    };
    match planner_gen::write_to(&dir) {
        Ok(p) => {
            println!("wrote {}", p.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
