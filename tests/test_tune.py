"""``auvguide tune`` (src/auvguide/tune/, docs/benchmark.md §2): Optuna finds a known optimum
through the campaign machinery, and a tuning killed with SIGKILL resumes with no trial lost or
asked twice.

The problem with an analytic optimum: a vehicle with no damping and no restoring moment at
rest (the paper vehicle with its centre of gravity under the centre of buoyancy and the damping
set to zero) steps d = 5 m in surge to a fixed waypoint under the computed-torque law with the
exact model, critically damped (zeta = 1) at the tuned omega. The error then obeys
e_ddot + 2 omega e_dot + omega^2 e = 0 from rest, e(t) = d (1 + omega t) exp(-omega t): the
waypoint (radius r) is hit at t_c = s_c / omega, (1 + s_c) exp(-s_c) = r / d, and the plant
input is tau = M[:, 0] e_ddot, so the effort to t_c is

    int |tau| dt = |M[:, 0]| d omega int_0^{s_c} |s - 1| exp(-s) ds = |M[:, 0]| d omega (2/e - s_c exp(-s_c)).

The objective J = completion time + w * effort = A / omega + B omega has its minimum at
omega* = sqrt(A / B).
"""

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.optimize import brentq

from auvguide.errors import InputError
from auvguide.tune import load_tuning, run_tuning
from auvguide.tune.objective import objective_value
from auvguide.tune.spec import Objective
from auvguide.tune.study import open_study, trial_rows

pytestmark = [pytest.mark.dask]

SRC = Path(__file__).resolve().parents[1] / "src" / "auvguide"
D, RADIUS, WEIGHT = 5.0, 0.1, 0.01


def write_problem(folder, trials=24, sampler="tpe"):
    """The vehicle, the mission and the tuning file of the module docstring, in folder."""
    folder = Path(folder)
    vehicle = yaml.safe_load((SRC / "vehicles" / "paper.yaml").read_text())
    p = vehicle["parameters"]
    vehicle["name"] = "undamped"
    p["center_of_gravity"] = {**p["center_of_gravity"], "value": [0.0, 0.0, 0.10]}
    p["linear_damping"] = {**p["linear_damping"], "value": [0.0] * 6}
    p["quadratic_damping"] = {**p["quadratic_damping"], "value": [0.0] * 6}
    p["force_limits"] = {**p["force_limits"], "value": [1.0e6] * 3}
    p["moment_limits"] = {**p["moment_limits"], "value": [1.0e6] * 3}
    (folder / "undamped.yaml").write_text(yaml.safe_dump(vehicle, sort_keys=False))
    mission = {
        "name": "step",
        "vehicle": "undamped.yaml",
        "initial_state": {"position_m": [0.0, 0.0, 30.0]},
        "waypoints_m": [[D, 0.0, 30.0]],
        "acceptance_radius_m": RADIUS,
        "reference": {"mode": "fixed"},
        "gains": {"natural_frequency_rad_s": [1.0] * 6, "damping_ratio": [1.0] * 6},
        "simulation": {"dt_s": 0.01, "record_every": 10, "time_limit_s": 60.0},
    }
    (folder / "step.yaml").write_text(yaml.safe_dump(mission, sort_keys=False))
    tuning = {
        "name": "step-omega",
        "seed": 1,
        "seeds": 1,
        "missions": {"step.yaml": {}},
        "entry": {"label": "computed torque", "overrides": {"controller.law": "computed_torque"}},
        "parameters": {"omega": {"paths": ["gains.natural_frequency_rad_s[1]"], "low": 0.2, "high": 5.0, "log": True}},
        "objective": {
            "metric": "completion_time_s",
            "statistic": "mean",
            "failure_value": 100.0,
            "effort_weight": WEIGHT,
        },
        "optimiser": {"sampler": sampler, "seed": 3, "trials": trials, "startup_trials": 6},
    }
    path = folder / "tuning.yaml"
    path.write_text(yaml.safe_dump(tuning, sort_keys=False))
    return path


def analytic(mission):
    """(omega*, J(omega)) of the module docstring for the mission's vehicle."""
    s_c = brentq(lambda s: (1.0 + s) * math.exp(-s) - RADIUS / D, 1.0, 50.0)
    m_col = np.linalg.norm(np.asarray(mission.stages.controller_model["M"])[:, 0])
    a = s_c
    b = WEIGHT * m_col * D * (2.0 / math.e - s_c * math.exp(-s_c))
    return math.sqrt(a / b), lambda w: a / w + b * w


def test_finds_the_analytic_optimum(tmp_path):
    from auvguide.missions import load_mission

    tuning = load_tuning(write_problem(tmp_path, trials=24))
    omega_star, cost = analytic(load_mission(str(tmp_path / "step.yaml")))
    assert 0.5 < omega_star < 2.0  # inside the range, away from its ends
    outcome = run_tuning(tuning, tmp_path / "out", workers=1)
    assert outcome.finished == 24 and not outcome.interrupted
    rows = [r for r in trial_rows(open_study(tuning, tmp_path / "out", resume=True)) if r.state == "complete"]
    best = min(rows, key=lambda r: r.value)
    assert best.params["omega"] == pytest.approx(omega_star, rel=0.08)
    # the simulated objective is the analytic one (the control held over each 0.01 s step)
    assert best.value == pytest.approx(cost(best.params["omega"]), rel=0.01)
    assert best.value <= cost(omega_star) * 1.01


def test_objective_counts_failures_as_the_failure_value():
    objective = Objective(metric="rms_cross_track_m", statistic="p95", failure_value=10.0, effort_weight=0.5)
    ok = {"success": 1, "rms_cross_track_m": 1.0, "control_effort_N_s": 4.0}
    rows = [ok] * 19 + [{"success": 0, "rms_cross_track_m": 0.1}]
    assert objective_value(rows, objective) == pytest.approx(np.percentile([1.0] * 19 + [10.0], 95) + 0.5 * 4.0)
    assert objective_value([ok] * 20, objective) == pytest.approx(1.0 + 2.0)


def _tune(args, **kw):
    return subprocess.Popen(
        [str(Path(sys.executable).parent / "auvguide"), "tune", *args],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
        **kw,
    )


def _trials(path):
    import sqlite3

    if not path.exists():
        return 0
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=5)
        try:
            return con.execute("SELECT COUNT(*) FROM trials WHERE state = 'COMPLETE' OR state = 'PRUNED'").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:
        return 0


def test_resume_after_sigkill_loses_and_repeats_no_trial(tmp_path):
    """Killed (SIGKILL, the whole process group: the Dask workers too) after a few trials, then
    resumed: the study holds exactly the budget, every trial finished once, with the same values
    and objectives as an uninterrupted tuning of the same file."""
    trials = 8
    path = write_problem(tmp_path, trials=trials)
    tuning = load_tuning(path)
    reference = tmp_path / "reference"
    assert run_tuning(tuning, reference, workers=1).finished == trials

    killed = tmp_path / "killed"
    proc = _tune([str(path), "--out", str(killed), "--workers", "1"], cwd=tmp_path)
    deadline = time.monotonic() + 600
    while _trials(killed / "study.sqlite") < 3 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    assert proc.poll() is None, "the tuning ended before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = _trials(killed / "study.sqlite")
    assert 3 <= before < trials
    resumed = _tune([str(path), "--out", str(killed), "--workers", "1", "--resume"], cwd=tmp_path)
    assert resumed.wait(timeout=900) == 0

    ref_rows = trial_rows(open_study(tuning, reference, resume=True))
    rows = trial_rows(open_study(tuning, killed, resume=True))
    assert [r.number for r in rows] == list(range(trials))
    assert all(r.state in ("complete", "pruned") for r in rows)
    assert [(r.state, r.params, r.value) for r in rows] == [(r.state, r.params, r.value) for r in ref_rows]
    assert (killed / "trials.csv").exists() and (killed / "best.yaml").exists()


def test_a_second_tuning_into_the_same_folder_needs_resume_and_the_same_file(tmp_path):
    path = write_problem(tmp_path, trials=2)
    tuning = load_tuning(path)
    run_tuning(tuning, tmp_path / "out", workers=1)
    with pytest.raises(InputError, match="--resume"):
        run_tuning(tuning, tmp_path / "out", workers=1)
    data = yaml.safe_load(path.read_text())
    data["objective"]["effort_weight"] = 0.02
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match="different tuning file"):
        run_tuning(load_tuning(path), tmp_path / "out", resume=True, workers=1)


def test_bad_tuning_files_are_one_line(tmp_path):
    path = write_problem(tmp_path)
    data = yaml.safe_load(path.read_text())
    bad = dict(data, parameters={"omega": {"paths": ["gains.no_such_field"], "low": 0.2, "high": 5.0}})
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(InputError, match="parameters"):
        load_tuning(path)
    bad = dict(data, entry={"overrides": {"controller.law": "no_such_law"}})
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(InputError, match="entry.overrides.controller.law"):
        load_tuning(path)
    assert not (tmp_path / "out").exists()


def test_damping_margin_prunes_a_trial_before_it_runs(tmp_path):
    """On the BlueROV2 under a current up to 0.3 m/s, omega in surge below the margin
    (m K_d > 2 d_q u_c: K_d = 2 omega > 2 * 141 * 0.3 / 19.86, omega > 2.13 rad/s) is pruned
    with the reason, without a run; above it the trial runs."""
    tuning = {
        "name": "margin",
        "seed": 1,
        "seeds": 1,
        "missions": {"bluerov2-inspection-current": {"simulation.time_limit_s": 5.0}},
        "entry": {
            "overrides": {
                "controller.law": "computed_torque",
                "gains": {"natural_frequency_rad_s": [3.5] * 6, "damping_ratio": [1.0] * 6},
            }
        },
        "parameters": {"omega_surge": {"paths": ["gains.natural_frequency_rad_s[1]"], "low": 0.5, "high": 4.0}},
        "objective": {"metric": "max_cross_track_m"},
        "constraints": ["damping_margin"],
        "optimiser": {"trials": 6, "startup_trials": 6, "seed": 0},
    }
    path = tmp_path / "margin.yaml"
    path.write_text(yaml.safe_dump(tuning))
    t = load_tuning(path)
    run_tuning(t, tmp_path / "out", workers=1)
    rows = trial_rows(open_study(t, tmp_path / "out", resume=True))
    limit = 141.0 * 0.3 / 19.86
    assert len(rows) == 6
    for r in rows:
        if r.params["omega_surge"] < limit:
            assert r.state == "pruned" and "damping_margin" in r.note and "surge" in r.note and r.runs == 0
        else:
            assert r.state == "complete"
    assert {r.state for r in rows} == {"pruned", "complete"}


@pytest.mark.parametrize("command", ["tune", "bench"])
def test_a_missing_file_is_one_line_and_exit_2(tmp_path, command):
    from typer.testing import CliRunner

    from auvguide.cli import app

    result = CliRunner().invoke(app, [command, str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2, result.output
    assert "nope.yaml" in result.output and len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_damping_margin_checks_the_computed_torque_law_only():
    """The PID does not cancel the damping: the same low gains fail the margin under the
    computed-torque law and are not checked under the PID."""
    from auvguide.batch import variant
    from auvguide.missions import load_mission
    from auvguide.tune.constraints import damping_margin

    low = {"gains": {"natural_frequency_rad_s": [0.5] * 6, "damping_ratio": [1.0] * 6}}
    base = load_mission("bluerov2-inspection-current")
    assert "surge" in damping_margin(variant(base, {**low, "controller.law": "computed_torque"}))
    assert damping_margin(variant(base, {**low, "controller.law": "pid"})) is None
