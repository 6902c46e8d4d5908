"""Monte Carlo campaigns: files, sampling, Dask runs, SQLite rows, interruption and resume, report.

The campaigns here use a short variant of case1-current (three waypoints, ~45 s simulated,
a few ms per run) so that a 200-run campaign takes a few seconds on two workers. Dask
clusters are started sparingly: two module-scoped reference campaigns (2 and 1 workers),
then one per interruption scenario."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvguide.batch import run_one, variant
from auvguide.campaign import draw, load_campaign, run_campaign
from auvguide.campaign.runner import result_row
from auvguide.campaign.sampling import derived_current_seed
from auvguide.campaign.store import DB_NAME
from auvguide.cli import app
from auvguide.errors import InputError
from auvguide.missions import load_mission
from auvguide.report import write_campaign_outputs as write_report
from auvguide.results import load_summary

pytestmark = [pytest.mark.dask]

RUNS = 200
FIXED = {
    "waypoints_m": [[0, 0, 0], [5, 5, -3], [10, 5, -3]],
    "simulation.time_limit_s": 200.0,
}
PARAMETERS = {
    "controller.mass_scale": {"uniform": [0.8, 1.2]},
    "controller.damping_scale": {"uniform": {"low": 0.8, "high": 1.2}},
    "current.speed_m_s.mean": {"normal": {"mean": 0.4, "std": 0.05, "min": 0.3, "max": 0.5}},
    "current.direction_deg.mean": {"normal": {"mean": 45.0, "std": 10.0}},
    "initial_state.position_m": {"normal": {"mean": 0.0, "std": [0.2, 0.2, 0.05]}, "apply": "offset"},
    "initial_state.attitude_deg.3": {"uniform": [-10.0, 10.0]},
    "gains.natural_frequency_rad_s": {"uniform": [0.9, 1.1], "apply": "scale"},
    "reference.cruise_speed_m_s": {"grid": [1.0, 1.5]},
    # about 1 run in 10 gets too little time and fails: the report must count failures
    "simulation.time_limit_s": {"choice": {"values": [200.0, 20.0], "weights": [0.9, 0.1]}},
}


def campaign_data(**changes):
    data = {
        "name": "short",
        "mission": "case1-current",
        "runs": RUNS,
        "seed": 11,
        "chunk_size": 5,
        "overrides": dict(FIXED),
        "parameters": json.loads(json.dumps(PARAMETERS)),
    }
    data.update(changes)
    return data


def write_yaml(path, data):
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def table(db, name="runs"):
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    con.row_factory = sqlite3.Row
    try:
        order = {"waypoints": "run_id, waypoint", "chunks": "id"}.get(name, "run_id")
        return [dict(r) for r in con.execute(f"SELECT * FROM {name} ORDER BY {order}")]
    finally:
        con.close()


def count_rows(db):
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1)
        try:
            return con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:  # not created yet
        return 0


CLI = "import sys; from auvguide.cli import main; sys.argv[0] = 'auvguide'; main()"


class CliProcess:
    """`auvguide ...` as its own process (and process group), as a user starts it; output to files."""

    def __init__(self, folder, *args):
        folder.mkdir(parents=True, exist_ok=True)
        self.out, self.err = folder / "stdout.txt", folder / "stderr.txt"
        with open(self.out, "w") as o, open(self.err, "w") as e:
            self.proc = subprocess.Popen(
                [sys.executable, "-c", CLI, *map(str, args)], stdout=o, stderr=e, text=True, start_new_session=True
            )
        self.pid = self.proc.pid

    def poll(self):
        return self.proc.poll()

    @property
    def returncode(self):
        return self.proc.returncode

    def wait(self, timeout):
        self.proc.wait(timeout=timeout)
        return self.out.read_text(), self.err.read_text()


def cli_process(logs, *args):
    return CliProcess(logs, *args)


def invoke(*args):
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


# ----------------------------------------------------------------------------- fixtures


@pytest.fixture(scope="module")
def spec_file(tmp_path_factory):
    return write_yaml(tmp_path_factory.mktemp("spec") / "short.yaml", campaign_data())


@pytest.fixture(scope="module")
def campaign(spec_file):
    return load_campaign(spec_file)


@pytest.fixture(scope="module")
def two_workers(campaign, tmp_path_factory):
    """The reference: the campaign uninterrupted on a 2-worker local cluster."""
    folder = tmp_path_factory.mktemp("two")
    outcome = run_campaign(campaign, folder, workers=2)
    assert outcome.complete and outcome.computed == RUNS and not outcome.failures
    assert outcome.workers == 2
    return folder / DB_NAME


@pytest.fixture(scope="module")
def one_worker(campaign, tmp_path_factory):
    folder = tmp_path_factory.mktemp("one")
    outcome = run_campaign(campaign, folder, workers=1, chunk_size=7)  # other chunks, too
    assert outcome.complete and outcome.workers == 1
    return folder / DB_NAME


# ----------------------------------------------------------------------------- sampling


def test_draws_depend_only_on_seed_and_run_id(campaign):
    forward = [draw(campaign, i) for i in range(30)]
    backward = [draw(campaign, i) for i in reversed(range(30))][::-1]
    assert forward == backward
    assert len({json.dumps(d.overrides, sort_keys=True) for d in forward}) == 30
    other = load_campaign_data(campaign, seed=12)
    assert draw(other, 0).overrides["controller.mass_scale"] != forward[0].overrides["controller.mass_scale"]
    assert forward[3].current_seed == derived_current_seed(11, 3) == forward[3].overrides["current.seed"]


def load_campaign_data(campaign, **changes):
    path = Path(campaign.path).with_name(f"changed-{abs(hash(json.dumps(changes, sort_keys=True)))}.yaml")
    data = campaign_data(**changes)
    return load_campaign(write_yaml(path, data))


def test_adding_a_parameter_keeps_the_other_draws(campaign):
    params = json.loads(json.dumps(PARAMETERS))
    params["controller.inertia_scale"] = {"uniform": [0.8, 1.2]}
    more = load_campaign_data(campaign, parameters=params)
    for i in range(10):
        a, b = draw(campaign, i).samples, draw(more, i).samples
        assert {k: v for k, v in b.items() if k in a} == a
        assert "controller.inertia_scale" in b


def test_distributions(campaign):
    base = load_mission("case1-current").spec
    draws = [draw(campaign, i) for i in range(RUNS)]
    mass = np.array([d.samples["controller.mass_scale"] for d in draws])
    assert mass.min() >= 0.8 and mass.max() <= 1.2 and mass.std() > 0.08  # uniform: sd 0.4/sqrt(12)
    speed = np.array([d.samples["current.speed_m_s.mean"] for d in draws])
    assert speed.min() >= 0.3 and speed.max() <= 0.5 and abs(speed.mean() - 0.4) < 0.01
    direction = np.array([d.samples["current.direction_deg.mean"] for d in draws])
    assert abs(direction.std() - 10.0) < 1.5 and abs(direction.mean() - 45.0) < 2.0
    # offset: the drawn offsets are added to the base start (the paper frame's origin)
    for d in draws[:5]:
        assert d.overrides["initial_state.position_m"] == pytest.approx(
            np.add(base.initial_state.position_m, d.samples["initial_state.position_m"]).tolist()
        )
        # a component: only psi changes
        att = d.overrides["initial_state.attitude_deg"]
        assert att[:2] == [0.0, 0.0] and att[2] == d.samples["initial_state.attitude_deg.3"]
        # scale: the whole gain vector by one factor
        f = d.samples["gains.natural_frequency_rad_s"]
        assert d.overrides["gains.natural_frequency_rad_s"] == pytest.approx(
            [f * w for w in base.gains.natural_frequency_rad_s]
        )
    # grid: enumerated by run index, whatever the random draws
    assert [d.samples["reference.cruise_speed_m_s"] for d in draws[:4]] == [1.0, 1.5, 1.0, 1.5]
    limits = [d.samples["simulation.time_limit_s"] for d in draws]
    assert set(limits) == {200.0, 20.0} and 5 <= limits.count(20.0) <= 40


def test_builtin_campaign():
    c = load_campaign("case1-robustness")
    assert c.runs == 1000 and c.base.name == "case1-current"
    for k in ("mass", "inertia", "damping"):
        d = c.spec.parameters[f"controller.{k}_scale"]
        assert (d.kind, d.low, d.high) == ("uniform", 0.8, 1.2)
    assert {
        "current.speed_m_s.mean",
        "current.direction_deg.mean",
        "initial_state.position_m",
        "initial_state.attitude_deg",
    } <= set(c.spec.parameters)
    assert load_campaign("case1-robustness", runs=7).runs == 7
    assert load_campaign("case1-robustness", runs=7).digest == c.digest  # the count is not part of it


# ----------------------------------------------------------------------------- runs on Dask


def single_run_row(campaign, run_id, base=None):
    """Run run_id alone, outside Dask, from an independently built base mission."""
    base = base or variant(load_mission("case1-current"), FIXED)
    d = draw(campaign, run_id)
    return result_row(d, run_one(variant(base, d.overrides)), list(campaign.spec.parameters))


def test_two_worker_rows_equal_single_runs(campaign, two_workers):
    rows = table(two_workers)
    assert [r["run_id"] for r in rows] == list(range(RUNS))
    base = variant(load_mission("case1-current"), FIXED)
    for r in rows[::5] + [r for r in rows if not r["success"]][:5]:
        assert r == single_run_row(campaign, r["run_id"], base), r["run_id"]
    assert 0 < sum(not r["success"] for r in rows) < RUNS // 4  # the 20 s runs fail
    assert {r["status"] for r in rows if not r["success"]} == {"time limit reached before every waypoint was hit"}
    assert all(r["completion_time_s"] is None for r in rows if not r["success"])
    # per-waypoint numbers, also in long form
    wp = table(two_workers, "waypoints")
    assert len(wp) == 3 * RUNS
    r = rows[0]
    assert [w["hit_time_s"] for w in wp[:3]] == json.loads(r["hit_times_s"])
    assert [w["closest_m"] for w in wp[:3]] == json.loads(r["closest_m"])


def test_one_and_two_workers_give_identical_rows(two_workers, one_worker):
    assert table(one_worker) == table(two_workers)
    assert table(one_worker, "waypoints") == table(two_workers, "waypoints")
    chunks1, chunks2 = table(one_worker, "chunks"), table(two_workers, "chunks")
    assert {c["n_runs"] for c in chunks1} == {7, RUNS % 7} and {c["n_runs"] for c in chunks2} == {5}
    assert len({c["worker"] for c in chunks2}) == 2  # both workers did work


def _wait_for_rows(db, proc, low, high, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        n = count_rows(db)
        if n >= low:
            return n
        if proc.poll() is not None:
            pytest.fail(f"campaign ended early ({proc.returncode}): {proc.err.read_text()}")
        time.sleep(0.01)
    pytest.fail(f"no {low} rows after {timeout} s")


def _gone(pgid, timeout=20):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.1)
    return False


def test_sigkill_midway_then_resume(spec_file, two_workers, tmp_path):
    out = tmp_path / "killed"
    db = out / DB_NAME
    proc = cli_process(tmp_path / "logs1", "campaign", spec_file, "--out", out, "--workers", 2, "--no-figures")
    _wait_for_rows(db, proc, 20, RUNS)
    os.killpg(proc.pid, signal.SIGKILL)  # the process and its worker processes, a real signal
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert _gone(proc.pid), "worker processes survived the kill"
    at_kill = count_rows(db)
    assert 0 < at_kill < RUNS, "the kill came too late to test anything"
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    con.close()
    # without --resume: refused, nothing touched
    r = invoke("campaign", spec_file, "--out", out)
    assert r.exit_code == 2 and "--resume" in r.output and count_rows(db) == at_kill
    # resume: only the missing runs are computed
    proc = cli_process(
        tmp_path / "logs2", "campaign", spec_file, "--out", out, "--resume", "--workers", 2, "--no-figures"
    )
    stdout, stderr = proc.wait(timeout=300)
    assert proc.returncode == 0, stderr
    assert f"{RUNS - at_kill} runs computed" in " ".join(stdout.split())
    rows = table(db)
    assert [r["run_id"] for r in rows] == list(range(RUNS))  # each run exactly once
    assert rows == table(two_workers)  # = the uninterrupted campaign
    assert table(db, "waypoints") == table(two_workers, "waypoints")
    # every stored chunk's runs were computed once: no run was recomputed
    assert sum(c["n_runs"] for c in table(db, "chunks")) == RUNS


def test_ctrl_c_then_resume_in_process(campaign, spec_file, two_workers, tmp_path):
    out = tmp_path / "interrupted"
    db = out / DB_NAME
    proc = cli_process(tmp_path / "logs", "campaign", spec_file, "--out", out, "--workers", 2, "--no-figures")
    _wait_for_rows(db, proc, 20, RUNS)
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole foreground group
    stdout, stderr = proc.wait(timeout=60)
    assert proc.returncode == 130, stderr
    text = " ".join(stderr.split())
    assert "interrupted" in text and "--resume" in text and "Traceback" not in stderr
    at_stop = count_rows(db)
    assert 0 < at_stop < RUNS
    assert json.loads((out / "report.json").read_text())["stored"] == at_stop  # report of what is there
    assert _gone(proc.pid)
    outcome = run_campaign(campaign, out, resume=True, workers=2)
    assert outcome.stored_before == at_stop and outcome.computed == RUNS - at_stop
    assert table(db) == table(two_workers)


def test_killed_worker_is_survived(campaign, two_workers, tmp_path):
    """SIGKILL one worker process mid-campaign: Dask reruns its chunk elsewhere; rows unchanged."""
    if not Path("/proc").is_dir():
        pytest.skip("needs /proc to find the worker processes")
    killed = []

    def workers_of_this_process():
        """Worker processes: forked by this process's fork server (or spawned by this process)."""
        me = str(os.getpid())
        parent, cmdline = {}, {}
        for p in Path("/proc").iterdir():
            if p.name.isdigit():
                try:
                    parent[p.name] = (p / "stat").read_text().rsplit(")", 1)[1].split()[1]
                    cmdline[p.name] = (p / "cmdline").read_bytes()
                except OSError:
                    continue
        servers = {pid for pid, ppid in parent.items() if ppid == me and b"forkserver" in cmdline[pid]}
        return [
            int(pid)
            for pid, ppid in parent.items()
            if ppid in servers or (ppid == me and b"spawn_main" in cmdline[pid])
        ]

    def progress(stored, total):
        if stored >= 10 and not killed:
            pids = workers_of_this_process()
            assert pids, "no worker processes found"
            os.kill(pids[0], signal.SIGKILL)
            killed.append(pids[0])

    outcome = run_campaign(campaign, tmp_path / "w", workers=2, progress=progress)
    assert killed and outcome.complete and not outcome.failures
    assert table(tmp_path / "w" / DB_NAME) == table(two_workers)


# ----------------------------------------------------------------------------- CLI, report, re-runs


def test_complete_campaign_resumes_without_work(spec_file, two_workers, tmp_path):
    out = tmp_path / "copy"
    out.mkdir()
    (out / DB_NAME).write_bytes(two_workers.read_bytes())
    start = time.perf_counter()
    r = invoke("campaign", spec_file, "--out", out, "--resume", "--no-figures")
    assert r.exit_code == 0, r.output
    assert time.perf_counter() - start < 20
    assert "computed" not in r.stdout  # nothing ran
    assert f"{RUNS}/{RUNS} runs" in r.stdout
    assert table(out / DB_NAME) == table(two_workers)


def test_resume_refuses_another_spec_or_seed(spec_file, two_workers, tmp_path):
    out = tmp_path / "copy"
    out.mkdir()
    (out / DB_NAME).write_bytes(two_workers.read_bytes())
    other_seed = write_yaml(tmp_path / "seed.yaml", campaign_data(seed=12))
    r = invoke("campaign", other_seed, "--out", out, "--resume")
    assert r.exit_code == 2 and "master seed is 11" in r.output and "another --out" in r.output
    params = json.loads(json.dumps(PARAMETERS))
    params["controller.mass_scale"] = {"uniform": [0.7, 1.3]}
    other_spec = write_yaml(tmp_path / "spec.yaml", campaign_data(parameters=params))
    r = invoke("campaign", other_spec, "--out", out, "--resume")
    assert r.exit_code == 2 and "different campaign spec" in r.output
    assert table(out / DB_NAME) == table(two_workers)


def test_more_runs_on_resume_extend_the_campaign(campaign, two_workers, tmp_path):
    """--runs is not part of the campaign's identity: a resume with more runs adds the new ids only."""
    out = tmp_path / "extend"
    out.mkdir()
    (out / DB_NAME).write_bytes(two_workers.read_bytes())
    more = load_campaign(campaign.path, runs=RUNS + 6)
    outcome = run_campaign(more, out, resume=True, workers=1)
    assert outcome.computed == 6
    rows = table(out / DB_NAME)
    assert rows[:RUNS] == table(two_workers)
    assert rows[RUNS:] == [single_run_row(campaign, i) for i in range(RUNS, RUNS + 6)]


def test_report(two_workers, tmp_path):
    report, written = write_report(two_workers, folder=tmp_path)
    rows = table(two_workers)
    ok = [r for r in rows if r["success"]]
    assert report["stored"] == RUNS and report["successes"] == len(ok)
    assert report["success_rate"] == pytest.approx(len(ok) / RUNS)
    lo, hi = report["success_rate_95ci"]
    assert lo < len(ok) / RUNS < hi
    err = np.array([r["max_tracking_error_m"] for r in rows])
    m = report["metrics"]["max_tracking_error_m"]
    assert [m["p5"], m["p50"], m["p95"]] == pytest.approx(np.percentile(err, [5, 50, 95]).tolist())
    t = report["metrics"]["completion_time_s"]
    assert t["count"] == len(ok) and t["p50"] == pytest.approx(np.median([r["completion_time_s"] for r in ok]))
    worst = report["worst_runs"]
    assert len(worst) == 10
    assert [w["success"] for w in worst[: RUNS - len(ok)]] == [False] * min(10, RUNS - len(ok))
    assert json.loads((tmp_path / "report.json").read_text()) == report
    names = {p.name for p in written}
    assert {"report.json", "report.html", "histograms.png", "cdfs.png", "sensitivity.png"} <= names
    for name in names - {"report.json", "report.html"}:
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "report.html").read_text().startswith("<!DOCTYPE html>")
    assert not list(tmp_path.glob(".*.part"))


@pytest.mark.parametrize("run_id", [3, None])
def test_run_from_campaign_reproduces_the_row(two_workers, tmp_path, run_id):
    rows = table(two_workers)
    if run_id is None:  # a failed run, too
        run_id = next(r["run_id"] for r in rows if not r["success"])
    row = rows[run_id]
    out = tmp_path / "rerun"
    r = invoke("run", "--from-campaign", two_workers, run_id, "--out", out, "--no-figures")
    assert r.exit_code == (0 if row["success"] else 1), r.output
    assert "reproduces the stored row exactly" in " ".join(r.stdout.split())
    s = load_summary(out)
    assert s["all_hit"] == bool(row["success"])
    assert s["max_tracking_error_m"] == row["max_tracking_error_m"]
    assert s["max_error_at_hits_m"] == row["max_error_at_hits_m"]
    assert s["control_effort_N_s"] == row["control_effort_N_s"]
    assert s["steps"] == row["steps"] and s["status"] == row["status"]
    assert [w["hit_time_s"] for w in s["waypoints"]] == json.loads(row["hit_times_s"])
    assert [w["closest_distance_m"] for w in s["waypoints"]] == json.loads(row["closest_m"])
    assert s["settings"]["current"]["seed"] == row["current_seed"]
    assert (out / "timeseries.csv").stat().st_size > 1000


def test_run_from_campaign_default_folder_and_bad_ids(two_workers):
    r = invoke("run", "--from-campaign", two_workers, RUNS + 5)
    assert r.exit_code == 2 and f"run {RUNS + 5}: not in the database" in r.output
    r = invoke("run", "--from-campaign", two_workers.parent / "nope.sqlite", 1)
    assert r.exit_code == 2 and "no such campaign database" in r.output
    r = invoke("run")
    assert r.exit_code == 2 and "--from-campaign" in r.output
    r = invoke("run", "--from-campaign", two_workers, 0, "--no-figures")
    assert r.exit_code == 0, r.output
    assert (two_workers.parent / "run-0" / "summary.json").is_file()


# ----------------------------------------------------------------------------- bad campaign files


def _set(path, value):
    def f(d):
        keys = path.split("/")
        node = d
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value

    return f


BAD = [
    ("unknown-key", _set("repetitions", 3), "repetitions", "unknown field"),
    (
        "unknown-distribution",
        _set("parameters/controller.mass_scale", {"gaussian": [1, 0.1]}),
        "parameters.controller.mass_scale",
        "unknown distribution 'gaussian'",
    ),
    (
        "uniform-low-above-high",
        _set("parameters/controller.mass_scale", {"uniform": [1.2, 0.8]}),
        "parameters.controller.mass_scale",
        "need low <= high",
    ),
    ("runs-zero", _set("runs", 0), "runs", "greater than 0"),
    ("runs-negative", _set("runs", -5), "runs", "greater than 0"),
    ("unknown-mission", _set("mission", "case9"), "mission", "no such mission file or built-in mission"),
    (
        "unknown-path",
        _set("parameters/controller.mass_scal", {"uniform": [0.8, 1.2]}),
        "parameters.controller.mass_scal",
        "'mass_scal' is not a field of controller",
    ),
    (
        "unknown-section",
        _set("parameters/controler.mass_scale", {"uniform": [0.8, 1.2]}),
        "parameters.controler.mass_scale",
        "'controler' is not a field of the mission file",
    ),
    (
        "nan",
        _set("parameters/controller.mass_scale", {"uniform": [0.8, float("nan")]}),
        "parameters.controller.mass_scale",
        "expected a finite number",
    ),
    ("nan-seed", _set("seed", float("nan")), "seed", "valid integer"),
    (
        "negative-std",
        _set("parameters/current.speed_m_s.mean", {"normal": {"mean": 0.4, "std": -1}}),
        "parameters.current.speed_m_s.mean",
        "std must not be negative",
    ),
    (
        "out-of-range-values",
        _set("parameters/controller.mass_scale", {"uniform": [-0.5, 1.2]}),
        "parameters.controller.mass_scale",
        "uniform low (-0.5) is invalid: Input should be greater than 0",
    ),
    (
        "component-out-of-range",
        _set("parameters/initial_state.attitude_deg.4", {"uniform": [0, 1]}),
        "parameters.initial_state.attitude_deg.4",
        "out of range",
    ),
    (
        "vector-length",
        _set("parameters/initial_state.position_m", {"uniform": [[0, 0], [1, 1]]}),
        "parameters.initial_state.position_m",
        "uniform low ([0.0, 0.0]) is invalid: ",
    ),
    (
        "fixed-value-in-parameters",
        _set("parameters/controller.mass_scale", 1.1),
        "parameters.controller.mass_scale",
        "expected a distribution mapping",
    ),
    (
        "choice-weights",
        _set("parameters/controller.mass_scale", {"choice": {"values": [1, 2], "weights": [1]}}),
        "parameters.controller.mass_scale",
        "one weight per value",
    ),
    ("bad-override", _set("overrides/simulation.dt_s", -0.01), "overrides.simulation.dt_s", "greater than 0"),
    (
        "bad-apply",
        _set("parameters/controller.mass_scale", {"uniform": [0.9, 1.1], "apply": "times"}),
        "parameters.controller.mass_scale",
        "apply: expected one of value, scale, offset",
    ),
]


@pytest.mark.parametrize("case_id, mutate, field, problem", BAD, ids=[b[0] for b in BAD])
def test_bad_campaign_file(tmp_path, case_id, mutate, field, problem):
    data = campaign_data()
    mutate(data)
    path = write_yaml(tmp_path / "bad.yaml", data)
    out = tmp_path / "out"
    r = invoke("campaign", path, "--out", out)
    assert r.exit_code == 2, r.output
    lines = r.output.strip().splitlines()
    assert len(lines) == 1, r.output
    assert lines[0].startswith(f"error: {path}: {field}: "), lines[0]
    assert problem in lines[0]
    assert "Traceback" not in r.output
    assert not out.exists()
    with pytest.raises(InputError):
        load_campaign(path)


def test_bad_campaign_file_via_console_script(tmp_path):
    data = campaign_data()
    data["parameters"]["controller.mass_scale"] = {"uniform": [1.2, 0.8]}
    path = write_yaml(tmp_path / "bad.yaml", data)
    p = subprocess.run(
        [sys.executable, "-c", CLI, "campaign", str(path), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 2
    assert p.stderr.strip() == (
        f"error: {path}: parameters.controller.mass_scale: uniform: need low <= high, got low 1.2 > high 0.8"
    )
    assert not (tmp_path / "out").exists()


def test_missing_campaign_file_and_bad_cli_values(tmp_path):
    r = invoke("campaign", tmp_path / "nope.yaml", "--out", tmp_path / "out")
    assert r.exit_code == 2 and "file not found" in r.output
    r = invoke("campaign", "case1-robustness", "--runs", 0, "--out", tmp_path / "out")
    assert r.exit_code == 2
    r = invoke(
        "campaign", "case1-robustness", "--scheduler", "tcp://127.0.0.1:1", "--workers", 2, "--out", tmp_path / "out"
    )
    assert r.exit_code == 2 and "--workers" in r.output
    assert not (tmp_path / "out").exists()


def test_unreachable_scheduler(spec_file, tmp_path):
    import dask

    with dask.config.set({"distributed.comm.timeouts.connect": "2s"}):
        r = invoke("campaign", spec_file, "--scheduler", "tcp://127.0.0.1:9", "--out", tmp_path / "out")
    assert r.exit_code == 2 and "cannot connect to the Dask scheduler" in r.output
    assert not (tmp_path / "out").exists()


def test_invalid_draw_is_stored_as_such(tmp_path):
    """An untruncated normal can leave a field's range: that run is stored as an invalid variant."""
    data = campaign_data(runs=40)
    data["parameters"] = {"controller.mass_scale": {"normal": {"mean": 0.3, "std": 0.3}}}
    campaign = load_campaign(write_yaml(tmp_path / "c.yaml", data))  # the mean is valid
    from auvguide.campaign import run_row

    rows = [run_row(campaign, i) for i in range(40)]
    bad = [r for r in rows if r["status"] == "invalid variant"]
    assert bad and len(bad) < 40
    for r in bad:
        assert r["success"] == 0 and r["controller.mass_scale"] <= 0
        assert r["error"].startswith("controller.mass_scale: ") and r["max_tracking_error_m"] is None
    assert all(r["controller.mass_scale"] > 0 for r in rows if r["status"] != "invalid variant")


def test_existing_cluster_by_address(spec_file, two_workers, tmp_path):
    """--scheduler: the campaign runs on a cluster it did not start (here a separate LocalCluster)."""
    import logging

    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=logging.ERROR
    ) as cluster:
        r = invoke(
            "campaign",
            spec_file,
            "--out",
            tmp_path / "remote",
            "--scheduler",
            cluster.scheduler_address,
            "--no-figures",
        )
        assert r.exit_code == 0, r.output
        assert f"Dask scheduler {cluster.scheduler_address}: 2 workers" in " ".join(r.output.split())
        assert len(cluster.workers) == 2  # the campaign leaves the cluster running
    assert table(tmp_path / "remote" / DB_NAME) == table(two_workers)


def test_resume_warns_about_another_package_version(spec_file, two_workers, tmp_path):
    out = tmp_path / "old"
    out.mkdir()
    (out / DB_NAME).write_bytes(two_workers.read_bytes())
    con = sqlite3.connect(out / DB_NAME)
    con.execute("UPDATE meta SET value = '0.0.1' WHERE key = 'package_version'")
    con.commit()
    con.close()
    r = invoke("campaign", spec_file, "--out", out, "--resume", "--no-figures")
    assert r.exit_code == 0, r.output
    assert "started with auvguide 0.0.1" in " ".join(r.stderr.split())
