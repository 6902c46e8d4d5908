"""A campaign whose chunks run in lanes, killed with SIGKILL (its whole process group, cluster
included) and resumed: every run id is stored exactly once, and the rows are those of an
uninterrupted campaign, to round-off (the resumed chunks group the runs otherwise).
benchmarks/campaign_scale.py does the same at 10^4 runs and more."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest
import yaml

from auvguide.campaign.spec import resolve_campaign

pytestmark = [pytest.mark.faults, pytest.mark.dask, pytest.mark.slow]

RUNS = 160  # with 2 workers: chunks of 16, two blocks of lanes each
CHILD = """
import sys
from auvguide.campaign import load_campaign, run_campaign
run_campaign(load_campaign(sys.argv[1]), sys.argv[2], resume=sys.argv[3] == "resume", workers=2)
"""


def _spec(folder):
    data = yaml.safe_load(resolve_campaign("case1-robustness").read_text())
    data.update(name="scale-faults", runs=RUNS)
    data["overrides"].update({"waypoints_m": [[0.0, 0.0, 0.0], [20.0, 20.0, -30.0]], "simulation.time_limit_s": 20.0})
    path = folder / "spec.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _rows(folder):
    path = folder / "campaign.sqlite"
    if not path.is_file():
        return []
    try:
        with sqlite3.connect(path, timeout=30) as con:
            return con.execute("SELECT run_id, steps, max_tracking_error_m FROM runs ORDER BY run_id").fetchall()
    except sqlite3.OperationalError:
        return []


def _run(spec, folder, mode, **popen):
    return subprocess.Popen([sys.executable, "-c", CHILD, str(spec), str(folder), mode], **popen)


def test_sigkill_then_resume_loses_and_repeats_nothing(tmp_path):
    spec = _spec(tmp_path)
    killed = tmp_path / "killed"
    first = _run(spec, killed, "new", start_new_session=True)
    deadline = time.monotonic() + 300
    while len(_rows(killed)) < 16 and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    os.killpg(first.pid, signal.SIGKILL)
    first.wait()
    at_kill = len(_rows(killed))
    assert 0 < at_kill < RUNS
    assert _run(spec, killed, "resume").wait() == 0
    whole = tmp_path / "whole"
    assert _run(spec, whole, "new").wait() == 0
    rows = _rows(killed)
    assert [r[0] for r in rows] == list(range(RUNS))  # nothing lost, nothing repeated
    for a, b in zip(rows, _rows(whole), strict=True):  # chunked otherwise: equal to round-off
        assert a[:2] == b[:2] and a[2] == pytest.approx(b[2], rel=1e-9)
