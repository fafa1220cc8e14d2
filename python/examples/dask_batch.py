"""Plan a million random missions on a dask.distributed LocalCluster and print the throughput.

    python python/examples/dask_batch.py                      # 10^6 missions, 2 workers
    python python/examples/dask_batch.py --missions 4000 --chunk 1000

Each task makes its own missions (quadplan.testing.random_missions from a seed, so only
seeds travel to the workers) and plans them with quadplan.plan_many, which runs on the
worker's threads with the GIL released; the task returns counts and its longest Plan (a
Plan pickles, so it travels back). Outgrowing one machine is then a matter of pointing the
Client at a real cluster: the tasks stay the same.
"""

import argparse
import time

from dask.distributed import Client, LocalCluster

import quadplan
from quadplan.testing import random_missions


def plan_chunk(seed, n, bad, threads):
    """Plan `n` random missions from `seed`; counts, CPU times and the longest plan."""
    t0 = time.process_time()
    missions = random_missions(n, seed=seed, bad=bad)
    t1 = time.process_time()
    results = quadplan.plan_many(missions, threads=threads)
    t2 = time.process_time()
    plans = [r for r in results if isinstance(r, quadplan.Plan)]
    return {
        "missions": n,
        "plans": len(plans),
        "input_errors": sum(isinstance(r, quadplan.InputError) for r in results),
        "no_plan": sum(isinstance(r, quadplan.NoPlanError) for r in results),
        "make_seconds": t1 - t0,
        "plan_seconds": t2 - t1,
        "longest": max(plans, key=lambda p: p.tf) if plans else None,
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--missions", type=int, default=1_000_000)
    ap.add_argument("--chunk", type=int, default=25_000, help="missions per task")
    ap.add_argument("--workers", type=int, default=2, help="worker processes")
    ap.add_argument("--threads", type=int, default=1, help="threads per worker")
    ap.add_argument("--bad", type=float, default=0.05, help="fraction of bad missions")
    args = ap.parse_args(argv)

    with LocalCluster(
        n_workers=args.workers,
        threads_per_worker=args.threads,
        processes=True,
        dashboard_address=None,
    ) as cluster, Client(cluster) as client:
        sizes = [min(args.chunk, args.missions - i) for i in range(0, args.missions, args.chunk)]
        start = time.perf_counter()
        futures = [
            client.submit(plan_chunk, seed, n, args.bad, args.threads, pure=False)
            for seed, n in enumerate(sizes)
        ]
        parts = client.gather(futures)
        wall = time.perf_counter() - start

    total = sum(p["missions"] for p in parts)
    plans = sum(p["plans"] for p in parts)
    plan_cpu = sum(p["plan_seconds"] for p in parts)
    make_cpu = sum(p["make_seconds"] for p in parts)
    longest = max((p["longest"] for p in parts if p["longest"]), key=lambda p: p.tf)
    print(f"{total} missions in {len(parts)} tasks on {args.workers} workers x {args.threads} threads")
    print(
        f"  {plans} plans, {sum(p['input_errors'] for p in parts)} input errors, "
        f"{sum(p['no_plan'] for p in parts)} without a plan"
    )
    print(f"  wall time {wall:.2f} s: {total / wall:,.0f} missions/s end to end")
    print(
        f"  CPU time in the tasks: making the dicts {make_cpu:.2f} s, plan_many {plan_cpu:.2f} s "
        f"({plan_cpu / total * 1e6:.2f} us a mission)"
    )
    print(f"  longest plan: {longest!r}")
    return {"missions": total, "plans": plans, "wall": wall, "longest": longest}


if __name__ == "__main__":
    main()
