"""Campaigns at scale: Case 1's first leg at 10^4 and 10^5 runs on the local Dask cluster, and a
resume after SIGKILL with nothing lost or repeated.

Each size is a real campaign (``run_campaign``, the embedded LocalCluster, SQLite store) in its
own process, which reports its wall time, runs/s, vehicle-steps/s and peak resident memory
(its own and its worker processes', ``getrusage``). The resume check starts a campaign, kills
its whole process group with SIGKILL once some chunks are committed, resumes it, and checks
that the store then holds every run id exactly once (run_id is the table's primary key, so a
repeat would fail the commit). The mission is ``benchmarks/campaign.py``'s: case1-current cut
to its first leg, case1-robustness distributions. The last line printed is JSON.

    python benchmarks/campaign_scale.py [--sizes 10000 100000] [--resume-runs 10000]
"""

import argparse
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from auvguide.campaign.spec import resolve_campaign

FIRST_LEG = [[0.0, 0.0, 0.0], [20.0, 20.0, -30.0]]  # Case 1 in the paper's frame (z = -depth)

CHILD = """
import json, resource, sys, time
from auvguide.campaign import load_campaign, run_campaign
campaign = load_campaign(sys.argv[1])
marks = {}
start = time.perf_counter()
out = run_campaign(campaign, sys.argv[2], resume=sys.argv[3] == "resume",
                   on_start=lambda d, n: marks.setdefault("up", time.perf_counter()))
end = time.perf_counter()
own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
workers = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
print(json.dumps({"runs": campaign.runs, "computed": out.computed, "seconds": end - marks["up"],
                  "total_s": end - start, "workers": out.workers, "peak_rss_main_mib": own,
                  "peak_rss_worker_mib": workers, "complete": out.complete}))
"""


def spec_file(folder, runs):
    data = yaml.safe_load(resolve_campaign("case1-robustness").read_text())
    data.update(name=f"scale-first-leg-{runs}", runs=runs)
    data.setdefault("overrides", {})["waypoints_m"] = FIRST_LEG
    path = Path(folder) / f"first-leg-{runs}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def child(spec, folder, mode="new", **popen):
    return subprocess.Popen(
        [sys.executable, "-c", CHILD, str(spec), str(folder), mode], stdout=subprocess.PIPE, text=True, **popen
    )


def stored(folder):
    """(count, distinct run ids, smallest, largest) in the campaign's store."""
    path = Path(folder) / "campaign.sqlite"
    if not path.is_file():
        return 0, 0, None, None
    with sqlite3.connect(path, timeout=30) as con:
        try:
            return con.execute("SELECT COUNT(*), COUNT(DISTINCT run_id), MIN(run_id), MAX(run_id) FROM runs").fetchone()
        except sqlite3.OperationalError:  # the table is not made yet
            return 0, 0, None, None


def measure(tmp, runs):
    folder = Path(tmp) / f"size-{runs}"
    out, _ = child(spec_file(tmp, runs), folder).communicate()
    result = json.loads(out.strip().splitlines()[-1])
    count, distinct, _, _ = stored(folder)
    result.update(runs_per_s=runs / result["seconds"], stored=count, distinct=distinct)
    return result


def resume_check(tmp, runs, kill_after_rows):
    spec, folder = spec_file(tmp, runs), Path(tmp) / f"resume-{runs}"
    first = child(spec, folder, start_new_session=True)
    while stored(folder)[0] < kill_after_rows and first.poll() is None:
        time.sleep(0.5)
    before = stored(folder)[0]
    os.killpg(first.pid, signal.SIGKILL)  # the campaign and its cluster, at once
    first.wait()
    out, _ = child(spec, folder, "resume").communicate()
    again = json.loads(out.strip().splitlines()[-1])
    count, distinct, low, high = stored(folder)
    return {
        "runs": runs,
        "stored_at_kill": before,
        "computed_on_resume": again["computed"],
        "stored": count,
        "distinct": distinct,
        "ok": count == distinct == runs and low == 0 and high == runs - 1 and before + again["computed"] == runs,
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", type=int, nargs="*", default=[10_000, 100_000])
    parser.add_argument("--resume-runs", type=int, default=10_000)
    args = parser.parse_args()
    report = {"sizes": {}}
    with tempfile.TemporaryDirectory() as tmp:
        if args.resume_runs:
            check = resume_check(tmp, args.resume_runs, args.resume_runs // 4)
            print(
                f"resume after SIGKILL at {check['stored_at_kill']:,d} of {check['runs']:,d} stored runs: "
                f"{check['computed_on_resume']:,d} computed on resume, {check['stored']:,d} stored, "
                f"{check['distinct']:,d} distinct -> {'ok' if check['ok'] else 'FAILED'}",
                flush=True,
            )
            report["resume"] = check
        for runs in args.sizes:
            r = measure(tmp, runs)
            print(
                f"{runs:,d} runs of Case 1's first leg on {r['workers']} workers: {r['seconds']:.1f} s, "
                f"{r['runs_per_s']:,.1f} runs/s; peak RSS {r['peak_rss_main_mib']:.0f} MiB (main), "
                f"{r['peak_rss_worker_mib']:.0f} MiB (largest worker); {r['stored']:,d} stored",
                flush=True,
            )
            report["sizes"][runs] = r
    print(json.dumps(report))


if __name__ == "__main__":
    main()
