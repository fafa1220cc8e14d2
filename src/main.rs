fn main() {
    std::process::exit(quadplan::cli::main());
}
