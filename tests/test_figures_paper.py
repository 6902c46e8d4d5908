"""Figures for a paper: PDF, SVG and PNG at a chosen resolution, without titles; labels in the
frame the run used; angles wrapped; the figure set chosen by the task; a readable thrusters.png;
the same from the command line."""

import dataclasses

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import yaml
from PIL import Image
from typer.testing import CliRunner

from auvguide import plots
from auvguide.cli import app
from auvguide.plots.run import saturated_intervals
from runs_for_figures import circling, path_run, pose_run, thruster_run


@pytest.fixture(scope="module")
def pose():
    return pose_run()


def test_save_writes_each_format_at_the_resolution_asked_for(pose, tmp_path):
    figs = plots.run_figures(pose, names=["attitude", "trajectory_3d"])
    written = figs.save(tmp_path, formats=("pdf", "svg", "png"), dpi=300, titles=False)
    assert [p.name for p in written] == [
        "attitude.pdf",
        "attitude.svg",
        "attitude.png",
        "trajectory_3d.pdf",
        "trajectory_3d.svg",
        "trajectory_3d.png",
    ]
    assert (tmp_path / "attitude.pdf").read_bytes()[:5] == b"%PDF-"
    assert b"<svg" in (tmp_path / "attitude.svg").read_bytes()[:2000]
    with Image.open(tmp_path / "attitude.png") as im:
        dpi = im.info["dpi"][0]
        width = im.size[0]
    assert dpi == pytest.approx(300, abs=1)
    # cropped to the panels (no title) but still at 300 dpi: far more pixels than at 120 dpi
    assert width > 0.85 * 8.0 * 300
    assert [p.name for p in plots.run_figures(pose, names=["attitude"]).save(tmp_path / "one", "pdf,svg")] == [
        "attitude.pdf",
        "attitude.svg",
    ]
    with pytest.raises(ValueError, match="unknown figure format 'jpg'"):
        figs.save(tmp_path, formats=("jpg",))


def test_titles_can_be_left_out_and_never_cite_the_paper_unless_asked(pose, tmp_path):
    figs = plots.run_figures(pose, names=["attitude"])
    title = figs["attitude"]._suptitle.get_text()
    assert "cf. paper" not in title and title.startswith("case1: attitude")
    figs.save(tmp_path / "with", formats="svg", titles=True)
    figs.save(tmp_path / "without", formats="svg", titles=False)
    assert "case1: attitude" in (tmp_path / "with" / "attitude.svg").read_text()
    assert "case1: attitude" not in (tmp_path / "without" / "attitude.svg").read_text()
    assert figs["attitude"]._suptitle.get_visible()  # the figure itself is left as it was
    cited = plots.run_figures(pose, names=["attitude"], paper_refs=True)["attitude"]._suptitle.get_text()
    assert "(cf. paper Figs. 6-8)" in cited


def test_yaw_is_drawn_wrapped(pose):
    """Case 2's vehicle circles: an unwrapped yaw reaches -1600 deg and flattens roll and pitch."""
    fig = plots.attitude_figure(circling(pose))
    yaw = fig.axes[2]
    for line in yaw.get_lines():
        y = np.asarray(line.get_ydata(), dtype=float)
        y = y[np.isfinite(y)]
        assert len(y) and y.min() >= -180.0 - 1e-9 and y.max() <= 180.0 + 1e-9
    lo, hi = yaw.get_ylim()
    assert lo >= -200 and hi <= 200
    # the line breaks where it wraps instead of drawing a vertical stroke across the panel
    actual = np.asarray(yaw.get_lines()[0].get_ydata(), dtype=float)
    assert np.isnan(actual).sum() >= 4
    step = np.abs(np.diff(actual))
    assert np.nanmax(step) < 180.0


def test_path_following_gets_its_own_figure_set():
    run = path_run()
    names = list(plots.run_figures(run))
    assert "track_errors" in names and "crab_angles" in names and "position_errors" not in names
    fig = plots.run_figures(run, names=["track_errors"])["track_errors"]
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert any("cross-track" in s for s in labels) and any("along-track" in s for s in labels)
    cross = np.asarray(fig.axes[1].get_lines()[0].get_ydata(), dtype=float)
    assert np.nanmax(np.abs(cross)) > 1e-3  # data, not a flat zero
    legend = [t.get_text() for t in fig.axes[3].get_legend().get_texts()]
    assert f"switching radius {run.hit_radius_m:g} m" in legend and run.hit_radius_m == 5.0
    traj = plots.trajectory_figure(run).axes[0].get_legend().get_texts()
    assert "waypoint (hit; switching radius 5 m)" in [t.get_text() for t in traj]
    # chosen by the task of the mode (its registry trait), not by the columns the run recorded
    as_pose = dataclasses.replace(run, settings={**run.settings, "reference": {**run.settings["reference"]}})
    as_pose.settings["reference"]["mode"] = "paper"
    names = list(plots.run_figures(as_pose))
    assert "position_errors" in names and "track_errors" not in names


def test_thrusters_png_is_readable():
    run = thruster_run()
    fig = plots.thrusters_figure(run)
    assert [ax.get_ylabel().split("\n")[0] for ax in fig.axes] == [f"thruster_{k}" for k in range(6)]
    for k, ax in enumerate(fig.axes):
        actual, commanded = ax.get_lines()[:2]
        assert commanded.get_linestyle() == "--" and commanded.get_zorder() > actual.get_zorder()
        lower, upper = run.actuator_limits[f"thruster_{k + 1}"]
        texts = [t.get_text() for t in ax.texts]
        assert f"{upper:+.4g} N" in texts and f"{lower:+.4g} N" in texts
        lo, hi = ax.get_ylim()
        assert lo < lower and hi > upper  # the limits are in view


def test_saturation_is_shaded(pose):
    run = thruster_run()
    n = len(run.t)
    data = run.actuators.copy()
    column = list(run.actuator_columns).index("f1_N")
    lower, upper = run.actuator_limits["thruster_1"]
    data[:, column] = 0.0
    data[n // 4 : n // 2, column] = upper  # at its forward limit for a quarter of the run
    fig = plots.thrusters_figure(dataclasses.replace(run, actuators=data))
    spans = [p for p in fig.axes[0].patches]
    assert len(spans) == 1
    x0, x1 = spans[0].get_x(), spans[0].get_x() + spans[0].get_width()
    assert x0 == pytest.approx(run.t[n // 4]) and x1 == pytest.approx(run.t[n // 2 - 1])
    assert fig.axes[1].patches == [] or all(p.get_width() > 0 for p in fig.axes[1].patches)
    t = np.arange(10.0)
    assert saturated_intervals(t, [0, 5, 5, 0, 0, -5, -5, -5, 0, 0], (-5.0, 5.0), gap=0.5) == [(1.0, 2.0), (5.0, 7.0)]
    assert saturated_intervals(t, np.zeros(10), (-5.0, 5.0)) == []


def _short_mission_file(tmp_path):
    import auvguide as ag

    mission = ag.Mission.builtin("case1").with_changes(
        {"waypoints_m": [[0, 0, 0], [20, 20, -30]], "simulation.record_every": 20}
    )
    path = tmp_path / "short.yaml"
    path.write_text(yaml.safe_dump(mission.to_dict()))
    return path


def test_command_line_writes_paper_figures(tmp_path):
    mission = _short_mission_file(tmp_path)
    out = tmp_path / "run"
    r = CliRunner().invoke(
        app, ["run", str(mission), "--out", str(out), "--formats", "pdf,svg", "--dpi", "300", "--no-titles"]
    )
    assert r.exit_code == 0, r.output
    assert (out / "attitude.pdf").read_bytes()[:5] == b"%PDF-"
    assert ": attitude" not in (out / "attitude.svg").read_text()  # no title line
    assert not (out / "attitude.png").exists()
    bad = CliRunner().invoke(app, ["run", str(mission), "--out", str(tmp_path / "bad"), "--formats", "jpg"])
    assert bad.exit_code == 2 and "--formats" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "bad").exists()


def test_compare_box_plot_marks_an_entry_that_failed_every_seed():
    from auvguide.compare.spec import load_comparison
    from auvguide.plots.compare import BOX_METRICS, box_figure
    from test_report_kinds import _rows

    comparison = load_comparison("baselines", seeds=3)
    rows = _rows(comparison, failing="pid")
    for r in rows:
        if r["entry"] == "pid":
            r["rms_cross_track_m"] = None  # no value at all for the failing entry in one panel
    fig = box_figure(comparison, rows, comparison.missions[0], "exact")
    j = list(comparison.spec.entries).index("pid") + 1
    names = [m for m, _ in BOX_METRICS]
    for ax, metric in zip(fig.axes, names):
        crosses = [
            ln for ln in ax.get_lines() if ln.get_marker() == "x" and list(ln.get_xdata()) == [j] * len(ln.get_xdata())
        ]
        assert crosses, metric  # a marker for the failed entry in every panel
        if metric == "rms_cross_track_m":
            assert any(t.get_text() == "no value (3/3 failed)" for t in ax.texts)


def test_vertical_axis_is_labelled_in_the_missions_frame(pose):
    """case1's file is in the paper frame (z up); remus100-alos's in NED (z down): its 3-D views
    say height -z of NED, never "paper frame"."""
    from auvguide.report.run import body_mesh, trajectory_figure

    ned = path_run()
    assert pose.settings["frame"] == "paper" and ned.settings["frame"] == "ned"
    z = plots.trajectory_figure(ned).axes[0].get_zlabel()
    assert "paper" not in z and "height" in z and "NED" in z
    assert "paper frame" in plots.trajectory_figure(pose).axes[0].get_zlabel()
    v, f = body_mesh(1.0)
    title = trajectory_figure(ned, v, f)[0]["layout"]["scene"]["zaxis"]["title"]["text"]
    assert "paper" not in title and "height" in title
