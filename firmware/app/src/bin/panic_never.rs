//! The proof that no panic path is reachable from the planner: this image plans every
//! mission with nothing else around it (no formatting, no peripherals), and its panic
//! handler calls a function that does not exist. It links only if the optimiser removed every
//! panic path, i.e. none is reachable from `planner::plan`. Built by `firmware/run.sh`.
#![no_std]
#![no_main]

#[path = "../../../src/missions.rs"]
mod missions;

use core::sync::atomic::{AtomicU32, Ordering};

use cortex_m_rt::entry;
use cortex_m_semihosting::debug;

/// Where each t_f goes, so that planning is not optimised away.
static SINK: AtomicU32 = AtomicU32::new(0);

#[entry]
fn main() -> ! {
    for i in 0..missions::COUNT {
        let bits = match planner::plan(&missions::mission(i)) {
            Ok(p) => p.tf.to_bits(),
            Err(_) => u64::MAX,
        };
        SINK.fetch_xor((bits ^ (bits >> 32)) as u32, Ordering::Relaxed);
    }
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "Rust" {
        #[link_name = "a panic path is reachable from the planner"]
        fn panic_is_reachable() -> !;
    }
    // SAFETY: the symbol does not exist; a reachable panic makes this image fail to link.
    unsafe { panic_is_reachable() }
}
