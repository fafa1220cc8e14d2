"""Speed of the Python package (figures for the README's "Python" section).

    python python/benches/bench.py            # about a minute on 2 cores
    python python/benches/bench.py --quick    # smaller sizes, fewer repeats

1. plan_many throughput on 10^5 random mixed missions (quadplan.testing.random_missions,
   5 % bad), given as dicts and as Mission objects, on every core and on one thread;
2. the per-call overhead of quadplan.plan for one mission (Table I, 5/9) above the Rust
   planner's own time for it (measured in the same extension, in a Rust loop);
3. Plan.sample on 10^6 points.

Medians of repeated runs, wall and CPU time (on a machine shared with other jobs the CPU
time per mission is the steadier figure); nothing here is asserted.
"""

import argparse
import os
import statistics
import time

import numpy as np

import quadplan
from quadplan import _quadplan
from quadplan.testing import random_missions


def median_time(f, repeats):
    return median_times(f, repeats)[0]


def median_times(f, repeats):
    """Median wall time and median CPU time (all threads of the process) of f()."""
    wall, cpu = [], []
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        f()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    n = 20_000 if args.quick else 100_000
    repeats = 3 if args.quick else 7
    cores = os.cpu_count()
    print(f"quadplan {quadplan.__version__}, {cores} cores, load average {os.getloadavg()[0]:.1f}")

    # 1. plan_many
    for mix, title in ((False, "hover model, minimal time"), (True, "mixed models and objectives")):
        dicts = random_missions(n, seed=1, bad=0.05, mix=mix)
        objects = [quadplan.Mission(m) for m in random_missions(n, seed=1, bad=0.0, mix=mix)]
        results = quadplan.plan_many(dicts)
        ok = sum(isinstance(r, quadplan.Plan) for r in results)
        print(f"\nplan_many on {n} random missions, {title} ({ok} plans, {n - ok} errors):")
        for label, batch in (("dicts", dicts), ("Mission objects", objects)):
            for threads in (None, 1):
                t, c = median_times(lambda: quadplan.plan_many(batch, threads=threads), repeats)
                name = "every core" if threads is None else "1 thread"
                print(
                    f"  {label:16s} {name:11s} {n / t:>10,.0f} missions/s  "
                    f"({t * 1e6 / n:5.2f} us wall, {c * 1e6 / n:5.2f} us CPU each)"
                )
    good = random_missions(20000, seed=1, mix=True)
    t_decode = median_time(lambda: [quadplan.Mission(m) for m in good], repeats)
    print(f"  decoding a dict into a Mission: {t_decode / len(good) * 1e6:.2f} us")

    # 2. per-call overhead
    m = quadplan.Mission.table_i("5/9")
    d = {"goal": {"x": [20.0], "y": [30.0], "z": [4.0]}}
    calls = 20_000 if args.quick else 100_000
    plan = quadplan.plan

    def loop(arg):
        for _ in range(calls):
            plan(arg)

    rust_wall, rust_cpu = median_times(lambda: _quadplan._time_planner(m, calls), repeats)
    obj_wall, obj_cpu = median_times(lambda: loop(m), repeats)
    dict_wall, dict_cpu = median_times(lambda: loop(d), repeats)
    print(f"\nper call, Table I 5/9 ({calls} calls, median of {repeats}; wall / CPU):")
    print(f"  Rust planner::plan      {rust_wall / calls * 1e6:6.2f} / {rust_cpu / calls * 1e6:6.2f} us")
    for label, wall, cpu in (("Mission", obj_wall, obj_cpu), ("dict", dict_wall, dict_cpu)):
        print(
            f"  quadplan.plan({label + ')':8s} {wall / calls * 1e6:6.2f} / {cpu / calls * 1e6:6.2f} us"
            f"  (overhead {(wall - rust_wall) / calls * 1e6:.2f} / {(cpu - rust_cpu) / calls * 1e6:.2f} us)"
        )

    # 3. sample
    p = quadplan.plan(m)
    points = 100_000 if args.quick else 1_000_000
    t = np.linspace(0.0, p.tf, points)
    ts, cs = median_times(lambda: p.sample(t), repeats)
    print(
        f"\nPlan.sample on {points} points: {ts * 1e3:.1f} ms wall, {cs * 1e3:.1f} ms CPU "
        f"({ts / points * 1e9:.0f} ns a point, 25 columns, every core)"
    )


if __name__ == "__main__":
    main()
