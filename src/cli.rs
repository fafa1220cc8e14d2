//! The command-line interface (to be written).

/// Entry point; returns the process exit code.
pub fn main() -> i32 {
    0
}
