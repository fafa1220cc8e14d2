#!/usr/bin/env bash
# Builds the planner's firmware image for two flight-controller cores, runs it under QEMU and
# checks every planned t_f against the host planner's to 1e-12 relative:
#   mps2-an386  Cortex-M4F (single-precision FPU; f64 in software)
#   mps2-an500  Cortex-M7 with its double-precision FPU (-C target-cpu=cortex-m7)
# Then links the panic-never image (its panic handler cannot be linked, so it links only if no
# panic path is reachable from the planner) and prints the table of the README's "Embed the
# planner": flash (text), deepest stack of a plan, instructions per plan (QEMU -icount shift=0,
# SysTick). Exits non-zero on any difference, a failed run, or a reachable panic.
set -euo pipefail
cd "$(dirname "$0")"

TARGET=thumbv7em-none-eabihf
if ! rustup target list --installed 2>/dev/null | grep -qx "$TARGET"; then
    rustup target add "$TARGET"
fi
if ! command -v qemu-system-arm >/dev/null; then
    (apt-get update && apt-get install -y qemu-system-arm) >/dev/null
fi
SIZE=$(command -v arm-none-eabi-size || true)
if [ -z "$SIZE" ]; then
    (apt-get update && apt-get install -y binutils-arm-none-eabi) >/dev/null
    SIZE=arm-none-eabi-size
fi

out=target/run
mkdir -p "$out"

echo "== host planner"
cargo run --release -q -p quadplan-firmware-host > "$out/host.txt"

status=0
table="| core (QEMU board) | text (flash) | deepest stack of a plan | instructions per plan: 3/7, 5/9 (Table I) | median over the $(grep -c '^mission' "$out/host.txt") missions |"$'\n'"|---|---|---|---|---|"

# build_and_run NAME BOARD RUSTFLAGS
build_and_run() {
    local name=$1 board=$2 flags=$3
    echo "== $name ($board)"
    RUSTFLAGS="$flags" CARGO_TARGET_DIR="target/$name" \
        cargo build --release -q -p quadplan-firmware --bin quadplan-firmware --target "$TARGET"
    local elf="target/$name/$TARGET/release/quadplan-firmware"
    local text
    text=$("$SIZE" "$elf" | awk 'NR == 2 { print $1 }')
    if ! timeout 600 qemu-system-arm -machine "$board" -nographic -monitor none \
        -semihosting-config enable=on,target=native -icount shift=0 \
        -kernel "$elf" > "$out/$name.txt"; then
        echo "FAIL: $name did not run to completion under QEMU"
        cat "$out/$name.txt"
        status=1
        return
    fi
    # Every mission: same outcome, and the same t_f to 1e-12 relative.
    if ! awk '
        NR == FNR { if ($1 == "mission") host[$2] = $0; next }
        $1 == "mission" {
            seen++
            split(host[$2], h, " ")
            if (!($2 in host)) { print "FAIL: mission " $2 " is not in the host run"; bad++; next }
            if ($3 != h[3]) { print "FAIL: mission " $2 ": firmware says " $3 ", host " h[3]; bad++; next }
            if ($3 == "tf") {
                d = $4 - h[4]; if (d < 0) d = -d
                if (d > 1e-12 * h[4]) { print "FAIL: mission " $2 " t_f " $4 " vs host " h[4]; bad++ }
            }
        }
        END {
            n = 0; for (k in host) n++
            if (seen != n) { print "FAIL: " seen " missions planned on the firmware, " n " on the host"; bad++ }
            exit bad > 0
        }' "$out/host.txt" "$out/$name.txt"; then
        status=1
    fi
    local stack i37 i59 median
    stack=$(awk '$1 == "stack" { print $2 }' "$out/$name.txt")
    i37=$(awk '$1 == "mission" && $2 == 0 { print $NF }' "$out/$name.txt")
    i59=$(awk '$1 == "mission" && $2 == 1 { print $NF }' "$out/$name.txt")
    median=$(awk '$1 == "mission" { print $NF }' "$out/$name.txt" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
    echo "$name: text $text B, stack $stack B, instructions 3/7 $i37, 5/9 $i59, median $median; t_f agree with the host"
    table+=$'\n'"| $name ($board) | $((text / 1024)) KB | $stack B | $i37, $i59 | $median |"
}

build_and_run cortex-m4f mps2-an386 ""
build_and_run cortex-m7 mps2-an500 "-C target-cpu=cortex-m7"

echo "== panic-never image"
if cargo build --release -q -p quadplan-firmware --bin panic_never --target "$TARGET" 2> "$out/panic_never.txt"; then
    timeout 600 qemu-system-arm -machine mps2-an386 -nographic -monitor none \
        -semihosting-config enable=on,target=native -kernel "target/$TARGET/release/panic_never"
    echo "panic-never: links and runs: no panic path is reachable from the planner"
else
    grep -E "undefined symbol|referenced by" "$out/panic_never.txt" | head -5
    echo "FAIL: a panic path is reachable from the planner"
    status=1
fi

echo
echo "$table"
exit $status
