#!/usr/bin/env bash
# Builds the planner's firmware image for two flight-controller cores and two configurations,
# runs each under QEMU and checks every planned t_f against the host planner's to 1e-12
# relative:
#   mps2-an386  Cortex-M4F (single-precision FPU; f64 in software)
#   mps2-an500  Cortex-M7 with its double-precision FPU (-C target-cpu=cortex-m7)
#   minimal     the planner without its optional features (minimal time under the hover
#               model): the other missions must be refused as disabled; text <= 64 KB on both
#               cores (issue 11's target)
#   all         every feature (angles, energy, small-angle): all missions; text <= 256 KB on
#               both cores
# (opt-level "s", LTO, and LLVM's machine outliner: BASE below.)
# Then links the panic-never image in both configurations (its panic handler cannot be
# linked, so it links only if no panic path is reachable from the planner) and prints the
# table of the README's "Embed the planner": flash (text), deepest stack of a plan,
# instructions per plan (QEMU -icount shift=0, SysTick). Exits non-zero on any difference, a
# failed run, an image over its flash budget, or a reachable panic.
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
table="| core (QEMU board) | planner features | text (flash) | deepest stack of a plan | instructions per plan: 3/7, 5/9 (Table I) | median over the missions planned |"$'\n'"|---|---|---|---|---|---|"

# build_and_run NAME BOARD RUSTFLAGS CONFIG (minimal | all) TEXT_BUDGET_BYTES
build_and_run() {
    local name=$1 board=$2 flags=$3 config=$4 budget=$5
    local features=()
    [ "$config" = all ] && features=(--features all)
    echo "== $name, $config ($board)"
    RUSTFLAGS="$flags" CARGO_TARGET_DIR="target/$name" \
        cargo build --release -q -p quadplan-firmware --bin quadplan-firmware --target "$TARGET" "${features[@]}"
    local elf="target/$name/$TARGET/release/quadplan-firmware"
    local run="$out/$name-$config.txt"
    local text
    text=$("$SIZE" "$elf" | awk 'NR == 2 { print $1 }')
    if [ "$text" -gt "$budget" ]; then
        echo "FAIL: $name $config: text $text B is over its budget of $budget B"
        arm-none-eabi-nm --size-sort -S -C "$elf" 2>/dev/null | tail -5 || true
        status=1
    fi
    if ! timeout 600 qemu-system-arm -machine "$board" -nographic -monitor none \
        -semihosting-config enable=on,target=native -icount shift=0 \
        -kernel "$elf" > "$run.bits"; then
        echo "FAIL: $name $config did not run to completion under QEMU"
        cat "$run.bits"
        status=1
        return
    fi
    # The image prints each t_f as its IEEE-754 bits: decoded here, every digit kept.
    perl -pe 's/\btf 0x([0-9a-f]{16})\b/sprintf("tf %.17g", unpack("d", pack("Q", hex($1))))/e' \
        "$run.bits" > "$run"
    # Every mission: same outcome, and the same t_f to 1e-12 relative; without features, a
    # mission that needs one is refused naming it (and only such a mission).
    if ! awk -v minimal=$([ "$config" = minimal ] && echo 1 || echo 0) '
        NR == FNR { if ($1 == "mission") host[$2] = $0; next }
        $1 == "mission" {
            seen++
            if (!($2 in host)) { print "FAIL: mission " $2 " is not in the host run"; bad++; next }
            split(host[$2], h, " ")
            needs = h[length(h)]
            if (minimal && needs != "-") {
                if ($3 != "disabled" || $4 != needs) { print "FAIL: mission " $2 " needs " needs ", but the minimal firmware says " $3 " " $4; bad++ }
                next
            }
            if ($3 != h[3]) { print "FAIL: mission " $2 ": firmware says " $3 ", host " h[3]; bad++; next }
            if ($3 == "tf") {
                d = $4 - h[4]; if (d < 0) d = -d
                if (d > 1e-12 * h[4]) { print "FAIL: mission " $2 " t_f " $4 " vs host " h[4]; bad++ }
            }
        }
        END {
            n = 0; for (k in host) n++
            if (seen != n) { print "FAIL: " seen " missions on the firmware, " n " on the host"; bad++ }
            exit bad > 0
        }' "$out/host.txt" "$run"; then
        status=1
    fi
    local stack i37 i59 median planned
    stack=$(awk '$1 == "stack" { print $2 }' "$run")
    i37=$(awk '$1 == "mission" && $2 == 0 { print $NF }' "$run")
    i59=$(awk '$1 == "mission" && $2 == 1 { print $NF }' "$run")
    planned=$(awk '$1 == "mission" && $3 == "tf"' "$run" | wc -l)
    median=$(awk '$1 == "mission" && $3 == "tf" { print $NF }' "$run" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
    echo "$name $config: text $text B (budget $budget B), stack $stack B, instructions 3/7 $i37, 5/9 $i59, median $median over $planned planned missions; t_f agree with the host"
    # The deepest stack by the feature a mission needs ("-": minimal time under the hover model).
    awk 'NR == FNR { if ($1 == "mission") needs[$2] = $NF; next }
        $1 == "mission" && $3 == "tf" { k = needs[$2]; if ($6 > d[k]) d[k] = $6 }
        END { printf "  deepest stack by feature:"; for (k in d) printf " %s %d B,", k, d[k]; print "" }' \
        "$out/host.txt" "$run"
    table+=$'\n'"| $name ($board) | $config | $((text / 1024)) KB ($text B) | $stack B | $i37, $i59 | $median ($planned missions) |"
}

# Budgets: issue 11's targets on both cores, 64 KB without features and 256 KB with all.
# The Cortex-M4F (f64 in software, every operation a library call) is the tight one: 65 016 B
# (520 B to spare) and 203 524 B when these budgets were set. Stack (printed, not a budget):
# the goal is 8 KB; model (5) needs 8 588 B on the M4F (8 016 B on the M7), every other plan
# at most 7 720 B.
KB=1024
# Every image is built with LLVM's machine outliner (as .cargo/config.toml does for a build by
# hand; RUSTFLAGS replaces that file's flags, so they are repeated here): repeated instruction
# sequences, such as the moves around each software f64 operation, become shared functions.
# It changes no value (every t_f is checked below) and takes about 10 % off the M4F's text.
BASE="-C llvm-args=-enable-machine-outliner=always"
build_and_run cortex-m4f mps2-an386 "$BASE" minimal $((64 * KB))
build_and_run cortex-m7 mps2-an500 "$BASE -C target-cpu=cortex-m7" minimal $((64 * KB))
build_and_run cortex-m4f mps2-an386 "$BASE" all $((256 * KB))
build_and_run cortex-m7 mps2-an500 "$BASE -C target-cpu=cortex-m7" all $((256 * KB))

for config in minimal all; do
    echo "== panic-never image, $config"
    features=()
    [ "$config" = all ] && features=(--features all)
    if RUSTFLAGS="$BASE" CARGO_TARGET_DIR=target/cortex-m4f cargo build --release -q -p quadplan-firmware \
        --bin panic_never --target "$TARGET" "${features[@]}" 2> "$out/panic_never-$config.txt"; then
        timeout 600 qemu-system-arm -machine mps2-an386 -nographic -monitor none \
            -semihosting-config enable=on,target=native \
            -kernel "target/cortex-m4f/$TARGET/release/panic_never"
        echo "panic-never ($config): links and runs: no panic path is reachable from the planner"
    else
        grep -E "undefined symbol|referenced by" "$out/panic_never-$config.txt" | head -5
        echo "FAIL: a panic path is reachable from the planner ($config)"
        status=1
    fi
done

echo
echo "$table"
exit $status
