"""Peak memory and time of `auvguide animate` on one run folder, for one or more source trees side
by side (their own .venv), alternating A B A B.

The run folder is Case 1 (`auvguide run case1 --no-figures`, written once by the first tree);
each animation is a fresh process, measured alone: its peak resident set size (``os.wait4``'s
``ru_maxrss``), wall and CPU time. The last line is JSON.

    python benchmarks/animate_memory.py TREE [TREE ...] [--repeats 1] [--mission case1]
"""

import argparse
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path


def measured(command):
    """(peak RSS MB, wall s, CPU s, return code) of one child process."""
    start = time.perf_counter()
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    proc.stderr.close()
    return usage.ru_maxrss / 1024.0, wall, usage.ru_utime + usage.ru_stime, proc.returncode


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("trees", nargs="+")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--mission", default="case1")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="auvguide-animate-"))
    try:
        folder = work / args.mission
        first = Path(args.trees[0]) / ".venv/bin/auvguide"
        subprocess.run([str(first), "run", args.mission, "--no-figures", "--out", str(folder)], capture_output=True)
        if not (folder / "summary.json").is_file():
            raise SystemExit(f"auvguide run {args.mission} wrote no run folder")
        results = {tree: [] for tree in args.trees}
        for k in range(args.repeats):
            for tree in args.trees:
                exe = str(Path(tree) / ".venv/bin/auvguide")
                rss, wall, cpu, code = measured([exe, "animate", str(folder), "--out", str(work / f"{k}.gif")])
                if code != 0:
                    raise SystemExit(f"{tree}: auvguide animate failed ({code})")
                row = {"peak_rss_MB": round(rss, 1), "wall_s": round(wall, 1), "cpu_s": round(cpu, 1)}
                results[tree].append(row)
                print(tree, row, flush=True)
        print(json.dumps(results))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
