//! Built for AVX2 (`-C target-cpu=x86-64-v3`), the planner's machine code holds no legacy-SSE
//! floating-point instruction: such an instruction (inline assembly: libm's `sqrtsd` was one)
//! stalls on the vector registers' upper halves among AVX code, which made the native build
//! of the C library plan Table I 2.1 times slower than its SSE2 build (README "Speed", tenth
//! pass). Needs `objdump` (binutils, beside the C compiler `c_example` uses).
#![cfg(target_arch = "x86_64")]

mod common;

use std::path::Path;
use std::process::Command;

/// `(function, mnemonic)` of every floating-point arithmetic instruction of the planner's
/// functions in `objdump -d` output, and how many of them are VEX-encoded.
fn planner_float_ops(disassembly: &str) -> (Vec<(String, String)>, usize) {
    const OPS: [&str; 8] = ["sqrt", "add", "sub", "mul", "div", "max", "min", "cmp"];
    let (mut legacy, mut vex) = (Vec::new(), 0);
    let mut in_planner = false;
    let mut name = String::new();
    for line in disassembly.lines() {
        if let Some(sym) = line.strip_suffix(">:") {
            name = sym.rsplit('<').next().unwrap_or("").to_string();
            // Legacy (`_ZN7planner`) and v0 (`_RN...7planner`) mangling.
            in_planner = name.contains("7planner");
            continue;
        }
        if !in_planner {
            continue;
        }
        // "  1a2b:\tsqrtsd %xmm1,%xmm1"
        let Some(mnemonic) = line
            .split('\t')
            .nth(1)
            .and_then(|i| i.split_whitespace().next())
        else {
            continue;
        };
        let (bare, is_vex) = match mnemonic.strip_prefix('v') {
            Some(rest) => (rest, true),
            None => (mnemonic, false),
        };
        let float = OPS.iter().any(|op| {
            bare.strip_prefix(op)
                .is_some_and(|rest| matches!(rest, "sd" | "pd" | "ss" | "ps"))
        });
        if float {
            if is_vex {
                vex += 1;
            } else {
                legacy.push((name.clone(), mnemonic.to_string()));
            }
        }
    }
    (legacy, vex)
}

#[test]
fn the_avx2_build_has_no_legacy_sse_arithmetic() {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("x86-64-v3");
    let lib = common::static_library(Some((&target, "-C target-cpu=x86-64-v3")));
    let out = Command::new("objdump")
        .args(["-d", "--no-show-raw-insn"])
        .arg(&lib)
        .output()
        .expect("run objdump (binutils)");
    assert!(out.status.success(), "objdump failed");
    let text = String::from_utf8_lossy(&out.stdout);
    let (legacy, vex) = planner_float_ops(&text);
    // The planner's arithmetic was found (the test is not vacuous)...
    assert!(
        vex > 1000,
        "only {vex} VEX floating-point instructions found"
    );
    // ...and none of it in the legacy encoding.
    assert!(
        legacy.is_empty(),
        "{} legacy-SSE instructions, the first: {:?}",
        legacy.len(),
        &legacy[..legacy.len().min(5)]
    );
}

/// The parser on a few lines of `objdump` output: a legacy `sqrtsd` in a planner function is
/// found, the VEX ones are counted, other functions are left alone.
#[test]
fn the_parser_finds_legacy_instructions() {
    let text = "0000000000000000 <_ZN7planner4poly5roots4cbrt17h0E>:\n\
                \x20  0:\tvmulsd %xmm1,%xmm0,%xmm0\n\
                \x20  4:\tsqrtsd %xmm1,%xmm1\n\
                \x20  8:\tvaddpd %ymm1,%ymm0,%ymm0\n\
                \x20  c:\tmovsd  %xmm1,%xmm0\n\
                0000000000000010 <_ZN4core3fmt5float17h1E>:\n\
                \x20 10:\tmulsd %xmm1,%xmm0\n";
    let (legacy, vex) = planner_float_ops(text);
    assert_eq!(vex, 2);
    assert_eq!(
        legacy,
        [(
            "_ZN7planner4poly5roots4cbrt17h0E".to_string(),
            "sqrtsd".to_string()
        )]
    );
}
