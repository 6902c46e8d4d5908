"""Command-line and notebook manners: version, -h, usage errors that point to the help, output
as wide as its lines into a pipe, progress totals that match the work, short reprs."""

import os
import subprocess

import pytest

import auvguide as ag
from auvguide.cli import failure_line
from auvguide.missions.duration import expected_time, grown_total
from test_cli import console_script, invoke, run_script


def test_version_and_short_help():
    r = invoke("--version")
    assert r.exit_code == 0 and r.stdout.strip() == f"auvguide {ag.__version__}"
    for args in (["-h"], ["run", "-h"], ["campaign", "-h"]):
        r = invoke(*args)
        assert r.exit_code == 0 and "Usage" in r.stdout, args


def test_a_usage_error_points_to_the_commands_help():
    r = run_script("run", "case1", "--frobnicate")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].endswith("try 'auvguide run --help'"), r.stderr


def test_piped_output_is_not_wrapped_at_80_columns():
    env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}  # a pipe, no width asked for
    r = subprocess.run([console_script(), "missions"], capture_output=True, text=True, env=env, timeout=300)
    lines = [line for line in r.stdout.splitlines() if line.strip()]
    assert r.returncode == 0 and len(lines) == len(ag.builtin_missions()) + 1
    assert max(map(len, lines)) > 80


@pytest.mark.parametrize("name", ["case1", "case1-smooth", "remus100-alos"])
def test_the_run_bar_counts_to_the_expected_completion(name):
    m = ag.Mission.builtin(name)
    r = ag.simulate(m, notice=None)
    limit = m.loop.n_steps_max * m.loop.dt
    assert expected_time(m) <= limit
    assert expected_time(m) == pytest.approx(r.final_time, rel=0.1)


def test_simulate_reports_progress_against_the_expected_completion():
    m = ag.Mission.builtin("case1")
    calls = []
    r = ag.simulate(m, progress=lambda done, total, hits: calls.append((done, total)), notice=None)
    assert calls[-1] == (r.steps, r.steps)
    totals = [t for _, t in calls]
    assert totals[0] == pytest.approx(r.steps, rel=0.1) and max(totals) < m.loop.n_steps_max
    assert all(done <= total for done, total in calls)


def test_a_bar_past_its_estimate_grows_toward_the_limit():
    assert grown_total(100, 50, 1000) == 100
    assert grown_total(100, 120, 1000) == 150
    assert grown_total(100, 900, 1000) == 1000


def test_short_reprs_and_notebook_tables():
    m = ag.Mission.builtin("case1")
    text = repr(m)
    assert "\n" not in text and len(text) < 200 and "6 waypoints" in text and "omega_n" in text
    html = m._repr_html_()
    assert "natural frequency" in html and "<th>6</th>" in html and "<th>0</th>" not in html
    r = ag.simulate(m.with_changes({"simulation.time_limit_s": 5.0}), notice=None)
    text = repr(r)
    assert "\n" not in text and len(text) < 200 and "1/6 waypoints hit" in text
    html = r._repr_html_()
    assert "max settled tracking error (m)" in html and "closest_m" in html
    runs = ag.run_batch([m.with_changes({"simulation.time_limit_s": 5.0})])
    assert repr(runs).startswith("<Runs: 1 runs") and "status_label" in runs._repr_html_()


def test_the_failure_line_carries_the_diagnosis():
    m = ag.Mission.builtin("case1-current").with_changes(
        {"gains.integral_gain": [0.0] * 6, "simulation.time_limit_s": 300.0}
    )
    line = failure_line(ag.simulate(m, notice=None))
    assert "stuck on waypoint 2" in line and "remedy: integral action" in line


def test_campaign_numbers_are_not_truncated_in_a_narrow_terminal():
    from rich.console import Console

    from auvguide.commands.campaign import report_table
    from auvguide.core import metrics

    values = {"count": 10, "p5": 0.88123, "p50": 1234.5678, "p95": 0.000123456, "max": 278.63048}
    report = {
        "success_rate": 0.88,
        "success_rate_95ci": (0.8, 0.93),
        "campaign": "c",
        "stored": 10,
        "runs": 10,
        "metrics": {m.name: values for m in metrics.RUN},
    }
    console = Console(width=60, record=True)
    console.print(report_table(report))
    text = console.export_text()
    assert "…" not in text
    for number in ("0.8812", "1235", "0.000123", "278.6"):
        assert text.count(number) == len(metrics.RUN)
