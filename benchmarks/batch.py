"""Batch throughput: vehicle-steps per second over N Case 1 variants on all cores.

Variants of case1-current (Gauss-Markov current, dt = 0.01 s) with different current
seeds and controller mass errors, run by auvguide.batch.run_batch (one thread per core; the
kernel releases the GIL; missions with lane kernels run eight to a block in SIMD lanes,
docs/scale.md), without time series. Warm-up first; then the best of ``--repeats`` timed
batches (their mean too). The last line printed is JSON. Only the public API is used, so
the script runs against any installed auvguide (``batch_side_by_side.py`` runs it in two
trees).

    python benchmarks/batch.py [--runs 16] [--time-limit-s 1500] [--repeats 2]
"""

import argparse
import json
import os
import time

from auvguide.batch import run_batch, variant


def variants(n, time_limit_s):
    """n variants of case1-current: current seeds, controller mass errors (and the time limit)."""
    changes = lambda seed: {
        "current.seed": seed,
        "controller.mass_scale": 0.9 + 0.2 * (seed % 3) / 2,
        "simulation.time_limit_s": time_limit_s,
    }
    return [variant("case1-current", changes(seed)) for seed in range(n)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=16)
    parser.add_argument("--time-limit-s", type=float, default=1500.0)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    missions = variants(args.runs, args.time_limit_s)
    run_batch(variants(8, 5.0))  # warm-up: compile or load the cache
    times, steps, results = [], 0, []
    for _ in range(args.repeats):
        start = time.perf_counter()
        results = run_batch(missions)
        times.append(time.perf_counter() - start)
        steps = sum(r.steps for r in results)
    best, mean = min(times), sum(times) / len(times)
    hit = sum(r.all_hit for r in results)
    cores = os.cpu_count()
    print(
        f"{args.runs} variants of case1-current on {cores} threads: {steps:,d} vehicle-steps "
        f"in {best:.3f} s -> {steps / best:,.0f} vehicle-steps/s; {hit}/{args.runs} hit every waypoint"
    )
    print(
        json.dumps(
            {
                "batch_vehicle_steps_per_s": steps / best,
                "mean_vehicle_steps_per_s": steps / mean,
                "runs": args.runs,
                "threads": cores,
                "vehicle_steps": steps,
                "seconds": best,
                "all_seconds": times,
            }
        )
    )


if __name__ == "__main__":
    main()
