//! Temporary: `cargo run --example simulate -- SCENARIO.toml --out DIR [--json]` until the
//! CLI wires `quadplan simulate`.
use clap::Parser;

#[derive(Parser)]
struct Cli {
    #[command(flatten)]
    args: quadplan::sim::cmd::SimulateArgs,
}

fn main() {
    let cli = Cli::parse();
    std::process::exit(quadplan::sim::cmd::run(&cli.args));
}
