#!/usr/bin/env bash
# Where the instructions of a plan go on the Cortex-M4F (f64 in software): builds the firmware
# image (default: the minimal configuration; `profile.sh all` for every feature), runs it under
# QEMU one instruction per translation block with every executed block logged, attributes each
# executed instruction to the function holding it, and prints the share of the plans spent in the
# software floating point (compiler-builtins' __adddf3, __muldf3, ... and libm's sqrt, cbrt),
# with the number of calls of each routine. Not run by CI (about a minute); needs what
# firmware/run.sh installs (qemu-system-arm, binutils-arm-none-eabi, the target) and python3.
set -euo pipefail
cd "$(dirname "$0")"

TARGET=thumbv7em-none-eabihf
config=${1:-minimal}
features=()
[ "$config" = all ] && features=(--features all)
out=target/profile
mkdir -p "$out"
CARGO_TARGET_DIR=target/cortex-m4f \
    cargo build --release -q -p quadplan-firmware --bin quadplan-firmware --target "$TARGET" "${features[@]}"
elf=target/cortex-m4f/$TARGET/release/quadplan-firmware

arm-none-eabi-nm -n -S -C "$elf" | awk '$3 ~ /^[tTwW]$/' > "$out/symbols.txt"
# QEMU logs every executed block (one instruction each) into the fifo; the script below reads
# it as it comes and counts only what runs inside `plan` (from its entry until control is back
# in `main`), so the harness (calibration, stack painting, printing) is left out.
fifo="$out/exec.fifo"
rm -f "$fifo"
mkfifo "$fifo"
python3 - "$out" "$fifo" <<'PY' &
import bisect, collections, sys

out, fifo = sys.argv[1], sys.argv[2]
syms = []
for line in open(f"{out}/symbols.txt"):
    p = line.split(None, 3)
    if len(p) == 4:
        syms.append((int(p[0], 16) & ~1, int(p[1], 16), p[3].strip()))
syms.sort()
starts = [s[0] for s in syms]
by_name = {name: (a, n) for a, n, name in syms}
plan_at = by_name["quadplan_firmware::plan"][0]
main_lo, main_n = by_name["quadplan_firmware::__cortex_m_rt_main"]

# Executions per program counter while a plan runs.
counts = collections.Counter()
inside = False
with open(fifo) as log:
    for line in log:
        if not line.startswith("Trace"):
            continue
        pc = int(line.split("/", 2)[1], 16)
        if pc == plan_at:
            inside = True
        elif main_lo <= pc < main_lo + main_n:
            inside = False
        if inside:
            counts[pc] += 1

per_fn, entries = collections.Counter(), collections.Counter()
for pc, n in counts.items():
    i = bisect.bisect_right(starts, pc) - 1
    name = syms[i][2] if i >= 0 and pc < syms[i][0] + max(syms[i][1], 1) else "?"
    per_fn[name] += n
    if i >= 0 and pc == syms[i][0]:
        entries[name] += n
plans = sum(per_fn.values())
planned = sum(1 for l in open(f"{out}/run.txt") if l.startswith("mission ") and " tf " in l)
missions = sum(1 for l in open(f"{out}/run.txt") if l.startswith("mission "))

def group(name):
    if "compiler_builtins::float::add" in name or name in ("__aeabi_dadd", "__aeabi_dsub"):
        return "add, sub"
    if "compiler_builtins::float::mul" in name or name == "__aeabi_dmul":
        return "mul"
    if "compiler_builtins::float::div" in name or name == "__aeabi_ddiv":
        return "div"
    if name.startswith("__aeabi_dcmp"):
        return "compare"
    if name.startswith("__aeabi_") and ("2d" in name or "d2" in name):
        return "conversion"
    if name.startswith("libm::"):
        return "libm " + name.split("::")[2]
    return None

soft = collections.Counter()
for name, n in per_fn.items():
    g = group(name)
    if g:
        soft[g] += n
total = sum(soft.values())
print(f"{missions} missions ({planned} planned): {plans} instructions inside plan()")
print(f"software f64: {total} instructions, {100 * total / plans:.1f} %")
for g, n in soft.most_common():
    print(f"  {g:22s} {n:9d}  {100 * n / plans:5.1f} %")
print("calls:")
for name in ("__adddf3", "__muldf3", "__divdf3", "sqrt", "cbrt"):
    n = sum(v for k, v in entries.items() if k.endswith("::" + name))
    print(f"  {name:10s} {n:8d}")
print("the rest, by function (instructions; the largest eight):")
rest = [(name, n) for name, n in per_fn.most_common() if not group(name)]
for name, n in rest[:8]:
    print(f"  {n:9d}  {100 * n / plans:5.1f} %  {name[:100]}")
PY
counter=$!
timeout 1800 qemu-system-arm -machine mps2-an386 -nographic -monitor none \
    -semihosting-config enable=on,target=native -icount shift=0 -singlestep \
    -d exec,nochain -D "$fifo" -kernel "$elf" > "$out/run.txt"
wait "$counter"
rm -f "$fifo"
