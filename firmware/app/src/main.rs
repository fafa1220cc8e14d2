//! quadplan on a Cortex-M flight controller, under QEMU (mps2-an386: Cortex-M4F;
//! mps2-an500: Cortex-M7). Plans the missions of `missions.rs`, prints each t_f exactly (its
//! IEEE-754 bits in hex, decoded by `run.sh`: the image holds no float formatting, as a flight
//! controller would not) and the instructions it took, then the stack high-water mark, over
//! semihosting. The lines are put together by hand ([`Line`]), without `core::fmt`, whose
//! machinery would take about 4 KB of the flash the planner is measured in.
//! Built without the feature `all` (the planner's minimal-time hover planner only), it
//! prints `disabled FEATURE` for a mission that needs a part left out.
//!
//! Instructions per plan: QEMU runs with `-icount shift=0` (one instruction per ns of
//! virtual time) and SysTick counts the core clock; a calibration loop of known length gives
//! instructions per tick, so the figure does not depend on the board's clock.
#![no_std]
#![no_main]

#[path = "../../src/missions.rs"]
mod missions;

use core::sync::atomic::{AtomicU32, Ordering};

use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::{debug, hio};

/// One line of output, put together without `core::fmt`.
struct Line {
    buf: [u8; 120],
    len: usize,
}

impl Line {
    fn new() -> Self {
        Line {
            buf: [0; 120],
            len: 0,
        }
    }
    fn byte(&mut self, b: u8) -> &mut Self {
        if let Some(x) = self.buf.get_mut(self.len) {
            *x = b;
            self.len += 1;
        }
        self
    }
    fn str(&mut self, s: &str) -> &mut Self {
        for &b in s.as_bytes() {
            self.byte(b);
        }
        self
    }
    /// `v` in decimal.
    fn dec(&mut self, v: u32) -> &mut Self {
        let mut digits = [0u8; 10];
        let (mut v, mut n) = (v, 0);
        loop {
            digits[n % 10] = b'0' + (v % 10) as u8;
            n += 1;
            v /= 10;
            if v == 0 || n == 10 {
                break;
            }
        }
        for k in (0..n).rev() {
            self.byte(digits[k % 10]);
        }
        self
    }
    /// `0x` and the 16 hex digits of `v`.
    fn hex64(&mut self, v: u64) -> &mut Self {
        self.str("0x");
        for k in (0..16).rev() {
            let d = ((v >> (4 * k)) & 0xf) as u8;
            self.byte(if d < 10 { b'0' + d } else { b'a' + d - 10 });
        }
        self
    }
    /// Writes the line and a newline to the host, and empties it.
    fn put(&mut self, out: &mut hio::HostStream) {
        self.byte(b'\n');
        let n = self.len.min(self.buf.len());
        let _ = out.write_all(&self.buf[..n]);
        self.len = 0;
    }
}

/// A count in the line's `u32` (saturated).
fn sat(v: u64) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

/// SysTick reload: the 24-bit counter's full range.
const RELOAD: u32 = 0x00FF_FFFF;
/// SysTick wraps counted by the exception handler.
static WRAPS: AtomicU32 = AtomicU32::new(0);

#[exception]
fn SysTick() {
    WRAPS.fetch_add(1, Ordering::Relaxed);
}

/// Ticks since the counter started (SysTick counts down).
fn ticks() -> u64 {
    loop {
        let w = WRAPS.load(Ordering::Relaxed);
        let v = SYST::get_current();
        if WRAPS.load(Ordering::Relaxed) == w {
            return u64::from(w) * u64::from(RELOAD + 1) + u64::from(RELOAD - v);
        }
    }
}

/// Runs exactly `2 n` instructions (a `subs` and a taken `bne` per iteration).
fn known_loop(n: u32) {
    // SAFETY: a register-only countdown loop; touches no memory.
    unsafe {
        core::arch::asm!("1:", "subs {0}, #1", "bne 1b", inout(reg) n => _, options(nomem, nostack));
    }
}

/// The stack is painted with this word below the current frame; the high-water mark is the
/// lowest address that no longer holds it.
const PAINT: u32 = 0xC0FF_EE00;
/// How much of the stack is painted and watched, bytes.
const WATCHED: usize = 64 * 1024;

extern "C" {
    static _stack_start: u32;
}

fn stack_top() -> usize {
    core::ptr::addr_of!(_stack_start) as usize
}

/// Paints `WATCHED` bytes below the stack pointer (minus a guard for this frame).
#[inline(never)]
fn paint_stack() {
    let sp = cortex_m::register::msp::read() as usize - 256;
    let lo = stack_top() - WATCHED;
    let mut a = lo;
    while a < sp {
        // SAFETY: [lo, sp) is unused stack inside RAM, below every live frame.
        unsafe { core::ptr::write_volatile(a as *mut u32, PAINT) };
        a += 4;
    }
}

/// Deepest stack use since `paint_stack`, bytes below the stack's top.
fn stack_used() -> usize {
    let lo = stack_top() - WATCHED;
    let mut a = lo;
    // SAFETY: reads of the painted, word-aligned stack region.
    while a < stack_top() && unsafe { core::ptr::read_volatile(a as *const u32) } == PAINT {
        a += 4;
    }
    stack_top() - a
}

/// `planner::plan` in a frame of its own: never inlined into `main`, so that every frame of a
/// plan lies below the painted stack and counts in the high-water mark.
#[inline(never)]
fn plan(m: &planner::Mission) -> Result<planner::Plan, planner::PlanError> {
    planner::plan(m)
}

#[entry]
fn main() -> ! {
    let (Some(mut cp), Ok(mut out)) = (cortex_m::Peripherals::take(), hio::hstdout()) else {
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    let mut line = Line::new();
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_interrupt();
    cp.SYST.enable_counter();
    // The counter reads 0 until its first reload.
    while SYST::get_current() == 0 {}

    // Calibration: instructions per SysTick tick.
    let n = 1_000_000;
    let t0 = ticks();
    known_loop(n);
    let calib_ticks = ticks() - t0;
    line.str("calibration ")
        .dec(2 * n)
        .str(" instructions ")
        .dec(sat(calib_ticks))
        .str(" ticks")
        .put(&mut out);
    let calib = calib_ticks.max(1) as f64;

    let mut deepest = 0;
    for i in 0..missions::COUNT {
        let m = missions::mission(i);
        paint_stack();
        let base = stack_used();
        let t0 = ticks();
        let r = plan(&m);
        let dt = ticks() - t0;
        let stack = stack_used() - base;
        deepest = deepest.max(stack);
        // In f64: `dt * 2 n` is an integer below 2^53 (exact), and the quotient truncates to
        // the exact integer part (no 64-bit division routine in the image).
        let instr = (dt as f64 * f64::from(2 * n) / calib) as u64;
        line.str("mission ").dec(i as u32);
        match r {
            Ok(p) => line.str(" tf ").hex64(p.tf.to_bits()),
            Err(planner::PlanError::FeatureDisabled { feature, .. }) => {
                line.str(" disabled ").str(feature)
            }
            Err(_) => line.str(" error"),
        };
        line.str(" stack ")
            .dec(stack as u32)
            .str(" instructions ")
            .dec(sat(instr))
            .put(&mut out);
    }
    line.str("stack ")
        .dec(deepest as u32)
        .str(" bytes (deepest plan)")
        .put(&mut out);
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    if let Ok(mut out) = hio::hstdout() {
        let _ = out.write_all(b"panic\n");
    }
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}
