"""Cost of the loop on the estimate against the loop on the truth, per plant step.

Case 1 (the paper vehicle, computed torque, ideal actuators: the cheapest loop, so the largest
ratio) and the BlueROV2 inspection (eight thrusters, constrained allocation), each run on past
its last waypoint to 1e5 steps at dt = 0.01 s, recording every 10th step: the mission as built
in (``navigation`` absent: the truth) and its navigation variant (``case1-nav``,
``bluerov2-inspection-nav``: the IMU at 100 Hz, the aids at their rates, the aided INS at every
step). The two are timed alternately, truth, estimate, estimate, truth, ... (best of each, by
this process's CPU time), so that a change in the machine's load hits both; compile first. The
last line printed is JSON.

    python benchmarks/navigation_loop.py
"""

import json
import time

from auvguide.batch import variant
from auvguide.sim import allocate, run_kernel

DT = 0.01
STEPS = 100_000
PAIRS = (("case1", "case1-nav"), ("bluerov2-inspection", "bluerov2-inspection-nav"))


def prepared(name):
    m = variant(
        name,
        {"simulation.stop_when_done": False, "simulation.time_limit_s": STEPS * DT, "simulation.record_every": 10},
    )
    rec, out = allocate(m)
    run_kernel(m, rec, out)  # compile or load the cache
    return m, rec, out


def seconds_per_step(m, rec, out):
    start = time.process_time()
    _, steps, _ = run_kernel(m, rec, out)
    return (time.process_time() - start) / steps


def main(repeats=3):
    result = {"dt_s": DT, "steps": STEPS}
    for truth_name, nav_name in PAIRS:
        runs = {"truth": prepared(truth_name), "estimate": prepared(nav_name)}
        best = dict.fromkeys(runs, float("inf"))
        for i in range(repeats):
            order = ("truth", "estimate") if i % 2 == 0 else ("estimate", "truth")
            for key in order:
                best[key] = min(best[key], seconds_per_step(*runs[key]))
        result[f"{truth_name}_truth_us_per_step"] = round(best["truth"] * 1e6, 3)
        result[f"{truth_name}_estimate_us_per_step"] = round(best["estimate"] * 1e6, 3)
        result[f"{truth_name}_estimate_over_truth"] = round(best["estimate"] / best["truth"], 2)
    for key, value in result.items():
        print(f"{key:42s} {value}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
