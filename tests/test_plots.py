"""Figures: the expected files, valid PNGs, atomic writes, decimation, no pyplot leaks."""

import dataclasses

import matplotlib

matplotlib.use("Agg")

import matplotlib.image as mpimg
import numpy as np
import pytest
from matplotlib.figure import Figure

from auvguide import plots
from auvguide.sim import simulate
from conftest import full_rate

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
BASE = ["trajectory_3d.png", "plan_view.png", "position_errors.png", "attitude.png", "forces.png", "moments.png"]


@pytest.fixture(scope="module")
def case1():
    return simulate(full_rate("case1"))


def leftovers(folder):
    """Temporary files of atomic_file (".<name>.<random>.part") left in folder."""
    return [p.name for p in folder.iterdir() if p.name.endswith(".part")]


def assert_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, path.name
    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 300, (path.name, img.shape)
    assert img.std() > 0.01, f"{path.name} looks blank"
    return img


@pytest.mark.slow
def test_save_figures_writes_the_figure_set(case1, tmp_path):
    assert case1.current_model == "none"
    out = tmp_path / "run"  # created by save_figures
    written = plots.save_figures(case1, out)
    assert [p.name for p in written] == BASE
    assert sorted(p.name for p in out.iterdir()) == sorted(BASE)  # no current.png, no temp files
    for p in written:
        assert p.parent == out and p.stat().st_size > 10_000
        assert_png(p)
        assert p.stat().st_size < 600_000, f"{p.name} is {p.stat().st_size} bytes"
    assert leftovers(out) == []


@pytest.mark.slow
def test_current_png_only_when_there_is_a_current(case1, tmp_path):
    n = len(case1.t)
    v_c = np.column_stack([0.3 + 0.05 * np.sin(case1.t / 30.0), np.full(n, 0.2), np.zeros(n)])
    with_current = dataclasses.replace(case1, current_model="constant", v_c=v_c)
    written = plots.save_figures(with_current, tmp_path)
    names = [p.name for p in written]
    assert names == BASE + ["current.png"]
    assert_png(tmp_path / "current.png")
    assert leftovers(tmp_path) == []

    again = tmp_path / "none"
    plots.save_figures(case1, again)
    assert not (again / "current.png").exists()


@pytest.mark.slow
def test_trajectory_figure_both_frames(case1, tmp_path):
    for paper_frame in (True, False):
        path = tmp_path / f"traj_{paper_frame}.png"
        assert plots.save(plots.trajectory_figure(case1, paper_frame=paper_frame), path) == path
        assert_png(path)
    assert leftovers(tmp_path) == []


def test_paper_frame_puts_the_dive_downward(case1):
    figs = {
        "paper.png": plots.trajectory_figure(case1, paper_frame=True),
        "ned.png": plots.trajectory_figure(case1, paper_frame=False),
    }
    # upward: -z, so the 30 m deep waypoints sit at -30 on a normal axis; case1's file is in the
    # paper frame (z up), and the label says so
    ax = figs["paper.png"].axes[0]
    assert "paper frame: up" in ax.get_zlabel()
    lo, hi = ax.get_zlim3d()
    assert lo < -29 and hi > -1 and lo < hi
    path_line = [line for line in ax.get_lines() if line.get_label() == "AUV path"][0]
    z = np.asarray(path_line.get_data_3d()[2])
    assert z.min() == pytest.approx(-case1.x[:, 2].max(), abs=0.1) and z[0] == pytest.approx(0.0, abs=1e-9)
    # NED frame: depth on an inverted axis (increasing downward)
    ax = figs["ned.png"].axes[0]
    assert "NED" in ax.get_zlabel() and "depth" in ax.get_zlabel()
    lo, hi = ax.get_zlim3d()
    assert lo > hi and lo > 29


@pytest.mark.slow
def test_run_figures_are_the_saved_set_and_show_in_a_notebook(case1):
    figs = plots.run_figures(case1)
    assert [f"{name}.png" for name in figs] == BASE
    assert all(isinstance(f, Figure) for f in figs.values())
    html = figs._repr_html_()
    assert html.count("data:image/png;base64,") == len(BASE)
    one = plots.run_figures(case1, names=["attitude"])
    assert list(one) == ["attitude"]
    with pytest.raises(ValueError, match="unknown figure"):
        plots.run_figures(case1, names=["nope"])


@pytest.mark.slow
def test_no_pyplot_figures_are_left_open(case1, tmp_path):
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    plots.save_figures(case1, tmp_path)
    assert plt.get_fignums() == before


def test_failed_write_leaves_no_file(case1, monkeypatch, tmp_path):
    def broken(self, *args, **kwargs):
        raise RuntimeError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken)
    with pytest.raises(RuntimeError):
        plots.save_figures(case1, tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_envelope_keeps_spikes_and_ends():
    rng = np.random.default_rng(1)
    n = 250_003
    y = rng.normal(0.0, 1.0, n)
    spikes = [17, 123_457, n - 2]
    y[spikes] = [50.0, -80.0, 60.0]
    y[1000:1200] = np.nan
    i = plots.envelope_indices(y)
    assert len(i) <= plots.MAX_POINTS + 4
    assert np.all(np.diff(i) > 0) and i[0] == 0 and i[-1] == n - 1
    assert set(spikes) <= set(i.tolist())
    assert np.isfinite(y[i[(i < 1000) | (i >= 1200)]]).all()
    short = np.arange(10.0)
    assert plots.envelope_indices(short).tolist() == list(range(10))
    assert plots.envelope_indices(np.array([])).tolist() == []


@pytest.mark.slow
def test_long_runs_are_decimated(case1):
    # Eight copies of Case 1 back to back: about 260 000 samples.
    k = 8
    n = len(case1.t)
    long = dataclasses.replace(
        case1,
        t=np.arange(n * k) * case1.dt,
        **{name: np.tile(getattr(case1, name), (k, 1)) for name in ("x", "eta_d", "e", "tau", "tau_eta", "v_c")},
        active=np.tile(case1.active, k),
        current_model="gauss_markov",
    )
    assert len(long.t) > 250_000
    figs = plots.run_figures(long)
    assert len(figs) == 7
    for name, fig in figs.items():
        for ax in fig.axes:
            for line in ax.get_lines():
                assert len(line.get_xdata()) <= max(plots.MAX_POINTS, plots.MAX_PATH_POINTS) + 4, name


@pytest.mark.slow
def test_degenerate_runs_still_plot(case1, tmp_path):
    # A run stopped early with waypoints missed, and one with a single sample.
    hit_time = case1.hit_time.copy()
    hit_time[3:] = np.nan
    m = np.searchsorted(case1.t, 150.0)
    stopped = dataclasses.replace(
        case1,
        status=1,
        message="time limit reached before every waypoint was hit",
        hit_time=hit_time,
        steps=m,
        t=case1.t[:m],
        x=case1.x[:m],
        eta_d=case1.eta_d[:m],
        e=case1.e[:m],
        tau=case1.tau[:m],
        tau_eta=case1.tau_eta[:m],
        v_c=case1.v_c[:m],
        active=case1.active[:m],
    )
    assert stopped.missed() == [4, 5, 6]
    for p in plots.save_figures(stopped, tmp_path / "stopped"):
        assert_png(p)
    one = dataclasses.replace(
        stopped,
        t=case1.t[:1],
        x=case1.x[:1],
        eta_d=case1.eta_d[:1],
        e=case1.e[:1],
        tau=case1.tau[:1],
        tau_eta=case1.tau_eta[:1],
        v_c=case1.v_c[:1],
        active=case1.active[:1],
    )
    written = plots.save_figures(one, tmp_path / "one")
    assert [p.name for p in written] == BASE
    assert leftovers(tmp_path / "one") == []
