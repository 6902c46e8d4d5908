"""The ocean current model's cost per step against the uniform current's, side by side.

Case 1 (the paper vehicle, dt = 0.01 s, recording every step) run on past its last waypoint to
N steps under three currents: the uniform Gauss-Markov current of case1-current (held over each
step), the gridded NetCDF field of case1-tidal-field (trilinear in space, linear in time, sampled
at each RK4 stage with its gradient and rate) and a 100-component short-crested JONSWAP sea
(the ocean model with waves only). The three are timed in turn, A B C C B A, and the best of
each kept, so that a change in the machine's load hits all three. Must hold: gridded <= 1.3 x
and the sea <= 2 x the uniform current's time per step. The last line printed is JSON.

    python benchmarks/ocean.py [N]
"""

import json
import sys
import tempfile
import time
from pathlib import Path

import yaml

import auvguide.missions
from auvguide.missions import load_mission
from auvguide.sim import allocate, run_kernel

DT = 0.01
SEA = {
    "spectrum": "jonswap",
    "significant_height_m": 1.88,
    "peak_period_s": 8.8,
    "direction_deg": 45.0,
    "spreading": 2.0,
    "components": 100,
    "seed": 4,
}


def mission(name, n_steps, folder, change=None):
    """The built-in mission name, run on to n_steps and recording every step (change: edits
    of its data), written to folder and loaded."""
    source = Path(auvguide.missions.__file__).parent / f"{name}.yaml"
    data = yaml.safe_load(source.read_text())
    data["simulation"].update(stop_when_done=False, time_limit_s=n_steps * DT, record_every=1)
    if "current_field" in data:
        data["current_field"]["file"] = str(source.parent / data["current_field"]["file"])
    if change:
        change(data)
    path = Path(folder) / f"{name}-{len(list(Path(folder).iterdir()))}.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_mission(path)


def waves_only(data):
    data["current"] = {"model": "ocean"}
    data["waves"] = dict(SEA)


def main(n_steps=100_000, rounds=2):
    with tempfile.TemporaryDirectory() as folder:
        runs = {
            "uniform": mission("case1-current", n_steps, folder),
            "gridded": mission("case1-tidal-field", n_steps, folder),
            "sea_100": mission("case1-current", n_steps, folder, waves_only),
        }
        prepared = {}
        for key, m in runs.items():
            rec, out = allocate(m)
            run_kernel(m, rec, out)  # warm-up: compile or load the cache
            prepared[key] = (m, rec, out)
        best = dict.fromkeys(runs, float("inf"))
        order = list(runs) + list(runs)[::-1]
        for _ in range(rounds):
            for key in order:
                m, rec, out = prepared[key]
                start = time.perf_counter()
                _, steps, _ = run_kernel(m, rec, out)
                best[key] = min(best[key], (time.perf_counter() - start) / steps)
    for key, s in best.items():
        print(f"  {key:8s}: {s * 1e9:8.1f} ns/step ({s / best['uniform']:.2f} x the uniform current's)")
    print(
        json.dumps(
            {
                "steps": n_steps,
                "ns_per_step": {k: s * 1e9 for k, s in best.items()},
                "gridded_vs_uniform": best["gridded"] / best["uniform"],
                "sea_100_vs_uniform": best["sea_100"] / best["uniform"],
            }
        )
    )


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:2]))
