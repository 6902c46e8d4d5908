"""What the MPC law costs: the objmode call-out, the QP's build and solve, and a run against the
computed-torque law.

1. The call-out alone: a compiled loop that enters ``numba.objmode`` and calls a Python function
   that does nothing, against the same loop without it (per call, best of 5 of 20,000 calls).
2. The QP of the BlueROV2 Heavy (eight thrusters, horizon 10): the build of P and q (numpy) and
   OSQP's solve, per sample, on 200 states along a run (best of 3).
3. bluerov2-inspection-current, 120 s, control at 10 Hz: wall time per plant step with the MPC
   and with the computed-torque law (the loop compiled or loaded from the cache first), and the
   MPC's solve-time statistics over the run.

The last line printed is JSON.

    python benchmarks/mpc_callout.py
"""

import json
import time

import numba
import numpy as np
from numba import njit

from auvguide.batch import variant
from auvguide.core.control import mpc_qp
from auvguide.core.control.mpc import problem_of
from auvguide.missions import load_mission
from auvguide.sim import simulate

CALLS = 20_000


def nothing():
    pass


@njit(nogil=True)
def with_callout(n, x):
    acc = 0.0
    for i in range(n):
        acc += x[i % x.size]
        with numba.objmode():
            nothing()
    return acc


@njit(nogil=True)
def without_callout(n, x):
    acc = 0.0
    for i in range(n):
        acc += x[i % x.size]
    return acc


def best(f, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    x = np.arange(10.0)
    with_callout(10, x)
    without_callout(10, x)
    callout_s = (best(lambda: with_callout(CALLS, x)) - best(lambda: without_callout(CALLS, x))) / CALLS

    base = load_mission("bluerov2-inspection-current")
    mpc = {"controller.law": "mpc", "gains": None, "simulation.control_period_s": 0.1, "simulation.time_limit_s": 120.0}
    ct = {"controller.law": "computed_torque", "simulation.control_period_s": 0.1, "simulation.time_limit_s": 120.0}
    simulate(variant(base, {**mpc, "simulation.time_limit_s": 1.0}))  # compile or load
    simulate(variant(base, {**ct, "simulation.time_limit_s": 1.0}))
    m = variant(base, mpc)
    result = simulate(m)
    stats = problem_of(m).stats()
    ct_result = simulate(variant(base, ct))

    problem = problem_of(m)
    states = result.x[:: max(1, len(result.x) // 200)][:200]
    rng = np.random.default_rng(0)
    samples = [
        (s[:6], 0.05 * rng.standard_normal(6), 0.02 * rng.standard_normal(6), np.zeros(6), rng.standard_normal(6))
        for s in states
    ]

    def builds():  # with BLAS on one thread, as the law runs it
        with mpc_qp._blas_controller().limit(limits=1, user_api="blas"):
            for eta, e, ed, dd, t0 in samples:
                problem.matrices(eta, e, ed, dd, t0)

    def solves():
        for eta, e, ed, dd, t0 in samples:
            problem.solve(eta, e, ed, dd, t0)

    build_s = best(builds, 3) / len(samples)
    solve_total_s = best(solves, 3) / len(samples)
    out = {
        "objmode_callout_us": callout_s * 1e6,
        "qp_build_ms": build_s * 1e3,
        "qp_build_and_solve_ms": solve_total_s * 1e3,
        "mpc_run_wall_s": result.wall_time_s,
        "ct_run_wall_s": ct_result.wall_time_s,
        "steps": result.steps,
        "mpc_us_per_step": result.wall_time_s / result.steps * 1e6,
        "ct_us_per_step": ct_result.wall_time_s / ct_result.steps * 1e6,
        "mpc_solve_stats_ms": {k: (v * 1e3 if k.endswith("_s") else v) for k, v in stats.items()},
    }
    for k, v in out.items():
        print(f"{k}: {v}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
