"""Batch throughput of this tree against another checkout, side by side in one run.

Runs ``benchmarks/batch.py`` (public API only) under each tree's own virtual environment,
alternating A B B A so that a change in the machine's load falls on both, for 16 full Case 1
(case1-current) variants and for 1,024 variants cut at a time limit; reports, per size, the
ratio of the best runs and of the means (this tree over the other). The last line is JSON.

    python benchmarks/batch_side_by_side.py --base /path/to/other/checkout
        [--sizes 16:1500 1024:100] [--repeats 1]
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent


def measure(tree, runs, time_limit_s, repeats):
    """One batch.py run under tree's .venv: its JSON line."""
    python = Path(tree) / ".venv" / "bin" / "python"
    command = [str(python), str(HERE / "benchmarks" / "batch.py"), "--runs", str(runs)]
    command += ["--time-limit-s", str(time_limit_s), "--repeats", str(repeats)]
    out = subprocess.run(command, check=True, capture_output=True, text=True, cwd=tree).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--base", required=True, help="the other checkout (with its own .venv)")
    parser.add_argument("--sizes", nargs="+", default=["16:1500", "1024:100"], help="runs:time_limit_s")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    trees = {"A": str(HERE), "B": str(Path(args.base).resolve())}
    report = {}
    for size in args.sizes:
        runs, limit = size.split(":")
        rates = {"A": [], "B": []}
        for which in "ABBA":
            rate = measure(trees[which], int(runs), float(limit), args.repeats)["batch_vehicle_steps_per_s"]
            rates[which].append(rate)
            print(f"{runs} variants, {limit} s limit, tree {which}: {rate:,.0f} vehicle-steps/s", flush=True)
        best = max(rates["A"]) / max(rates["B"])
        mean = (sum(rates["A"]) / 2) / (sum(rates["B"]) / 2)
        print(f"  -> ratio A/B: best {best:.2f}, mean {mean:.2f}", flush=True)
        report[runs] = {"time_limit_s": float(limit), "A": rates["A"], "B": rates["B"], "best": best, "mean": mean}
    print(json.dumps({"this_tree": trees["A"], "base": trees["B"], "sizes": report}))


if __name__ == "__main__":
    sys.exit(main())
