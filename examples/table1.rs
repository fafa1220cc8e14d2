//! Table I of the paper measured on this machine, until `quadplan table1` is wired in:
//! `cargo run --release --example table1 -- [--json] [--seed N] [--grid-step S] [--time-per-cell S]`.

use clap::Parser;
use quadplan::cli::table1::Table1Args;

#[derive(Parser)]
#[command(about = "Reproduce Table I of Chamseddine et al. (2012) on this machine")]
struct Cli {
    #[command(flatten)]
    args: Table1Args,
}

fn main() {
    std::process::exit(quadplan::cli::table1::run(&Cli::parse().args));
}
