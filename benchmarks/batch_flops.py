"""Where a lane step's time goes: floating-point operations per vehicle-step counted from the
generated code of the lane kernels, their achieved fraction of the core's peak, and a per-stage
profile of one closed-loop vehicle-step in lanes (docs/scale.md).

Flops are counted in the x86 assembly of an uncached copy of each lane kernel (compiled with the
kernel decorator's options): a packed add, subtract, multiply, divide or square root on ymm
counts 4 double-precision flops (xmm 2, zmm 8, a fused multiply-add twice as many), a scalar
one 1; abs, negation, min/max, rounding and moves count nothing. The count is exact for a
kernel whose code has no loop left (every loop fully unrolled), which is checked and printed:
then the static count is what one call executes. Peak: the CPU model and clock from
/proc/cpuinfo, with the assumption stated in the output (two 256-bit FMA units per core: 16
double-precision flops per cycle with AVX2, the vectors LLVM emits here).

Per-stage profile: the plant's RK4 step in lanes and the law in lanes are timed alone (best of
several calls on one block); the rest of a vehicle-step (the scalar stages: guidance, metrics,
actuators, current, and the copies between the layouts) is the closed loop's time per
vehicle-step in a run_lanes batch of 64 case1-current variants on one thread, minus those two.
The last line printed is JSON.

    python benchmarks/batch_flops.py
"""

import json
import re
import time

import numpy as np
from numba import njit

from auvguide.batch import variant
from auvguide.batch_lanes import run_lanes
from auvguide.core.lanes import computed_torque, fossen
from auvguide.core.lanes.block import WIDTH, make_blocks
from auvguide.vehicles import load_vehicle

PACKED = {"xmm": 2, "ymm": 4, "zmm": 8}
ARITHMETIC = re.compile(r"^\s*v(add|sub|mul|div|sqrt|fmadd\w*|fmsub\w*|fnmadd\w*|fnmsub\w*)(pd|sd)\s+(.*)$")
ASSUMED_FLOPS_PER_CYCLE = 16  # two 256-bit FMA units x 4 doubles x 2 (multiply and add)


def count_flops(asm):
    """(flops, has_loop) of one call of the function whose assembly is asm."""
    flops = 0
    for line in asm.splitlines():
        m = ARITHMETIC.match(line)
        if not m:
            continue
        op, kind, operands = m.groups()
        width = 1 if kind == "sd" else PACKED[re.search(r"%([xyz]mm)", operands).group(1)]
        flops += width * (2 if op.startswith(("fmadd", "fmsub", "fnmadd", "fnmsub")) else 1)
    labels = {m.group(1): i for i, m in ((i, re.match(r"^(\.\w+):", l)) for i, l in enumerate(asm.splitlines())) if m}
    has_loop = any(
        labels.get(m.group(1), 1 << 60) < i
        for i, m in ((i, re.search(r"\tj\w+\s+(\.\w+)", l)) for i, l in enumerate(asm.splitlines()))
        if m
    )
    return flops, has_loop


def uncached(function):
    return njit(nogil=True, error_model="numpy")(function.py_func)


def best_time(call, repeats=7, calls=2000):
    call()
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        call(calls)
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def cpu():
    text = open("/proc/cpuinfo").read()
    model = re.search(r"model name\s*:\s*(.*)", text).group(1).strip()
    mhz = float(re.search(r"cpu MHz\s*:\s*([\d.]+)", text).group(1))
    return model, mhz


def main():
    model_record = load_vehicle("paper").model()
    b = make_blocks(WIDTH)[0]
    for lane in range(WIDTH):
        fossen.pack(b, lane, model_record)
    b.dt[:] = 0.01
    b.x[6] = 1.0
    b.integral_limit[:] = 10.0
    b.tau_max[:] = np.inf
    plant, law = uncached(fossen.rk4_lanes), uncached(computed_torque.step_lanes)
    plant(b, None, True)
    law(b, 0.01, None, True)

    @njit(nogil=True, error_model="numpy")
    def plant_loop(b, n):
        for _ in range(n):
            plant(b, None, True)

    @njit(nogil=True, error_model="numpy")
    def law_loop(b, n):
        for _ in range(n):
            law(b, 0.01, None, True)

    report = {}
    for name, function, loop in (("plant_rk4", plant, plant_loop), ("law", law, law_loop)):
        flops, has_loop = count_flops("\n".join(function.inspect_asm().values()))
        seconds = best_time(lambda n=1, loop=loop: loop(b, n))
        report[name] = {
            "flops_per_vehicle_step": flops / WIDTH,
            "straight_line": not has_loop,
            "ns_per_vehicle_step": seconds / WIDTH * 1e9,
            "gflop_s": flops / seconds / 1e9,
        }
    missions = [variant("case1-current", {"current.seed": s, "simulation.time_limit_s": 60.0}) for s in range(64)]
    run_lanes(missions[:WIDTH], workers=1)
    start = time.perf_counter()
    results = run_lanes(missions, workers=1)
    loop_ns = (time.perf_counter() - start) / sum(r.steps for r in results) * 1e9
    rest = loop_ns - report["plant_rk4"]["ns_per_vehicle_step"] - report["law"]["ns_per_vehicle_step"]
    model, mhz = cpu()
    peak = mhz * 1e6 * ASSUMED_FLOPS_PER_CYCLE / 1e9
    print(
        f"CPU: {model} at {mhz:.0f} MHz; assumed peak {peak:.1f} GFLOP/s per core "
        f"({ASSUMED_FLOPS_PER_CYCLE} double-precision flops per cycle: two 256-bit FMA units)"
    )
    for name, r in report.items():
        print(
            f"{name}: {r['flops_per_vehicle_step']:.0f} flops per vehicle-step "
            f"({'straight-line code: exact' if r['straight_line'] else 'code with loops: a lower bound'}), "
            f"{r['ns_per_vehicle_step']:.1f} ns, {r['gflop_s']:.2f} GFLOP/s = {100 * r['gflop_s'] / peak:.1f} % of peak"
        )
    print(
        f"closed loop in lanes: {loop_ns:.0f} ns per vehicle-step = "
        f"plant {report['plant_rk4']['ns_per_vehicle_step']:.0f} + law {report['law']['ns_per_vehicle_step']:.0f}"
        f" + scalar stages and copies {rest:.0f}"
    )
    print(
        json.dumps(
            {
                "cpu": model,
                "mhz": mhz,
                "assumed_peak_gflop_s": peak,
                "kernels": report,
                "loop_ns_per_vehicle_step": loop_ns,
                "scalar_stages_ns_per_vehicle_step": rest,
            }
        )
    )


if __name__ == "__main__":
    main()
