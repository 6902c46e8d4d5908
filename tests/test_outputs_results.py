"""Results as data: batch runs that keep their series, series-less results that say so, long-format
tables to overlay, angles in degrees, status as code and label, units in every metric name."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import auvguide as ag
from auvguide.batch import Runs, series_bytes
from auvguide.core import metrics

SHORT = {"simulation.time_limit_s": 12.0, "simulation.record_every": 10}


@pytest.fixture(scope="module")
def base():
    return ag.Mission.builtin("case1").with_changes(SHORT)


@pytest.fixture(scope="module")
def sweep(base):
    omegas = (0.15, 0.3)
    axes = [f"gains.natural_frequency_rad_s[{i}]" for i in (1, 2, 3)]
    return ag.run_batch([base.with_changes({a: w for a in axes}, name=f"omega-{w}") for w in omegas], record=True)


def test_record_true_keeps_the_series_of_a_single_run(base, sweep):
    single = ag.simulate(base.with_changes({f"gains.natural_frequency_rad_s[{i}]": 0.15 for i in (1, 2, 3)}))
    kept = sweep[0]
    assert kept.has_series and len(kept.t) == len(single.t) > 1
    for name in ("t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active"):
        np.testing.assert_array_equal(getattr(kept, name), getattr(single, name), err_msg=name)
    assert kept.to_dataframe().equals(single.to_dataframe())


def test_record_every_n_samples_every_n_steps(base):
    (run,) = ag.run_batch([base], record="every 100")
    steps = np.round(run.t / base.loop.dt).astype(int)
    assert np.all(steps[:-1] % 100 == 0) and steps[-1] == run.steps
    assert run.settings["simulation"]["record_every"] == 100


@pytest.mark.parametrize("record", ["every 0", "every", "sometimes", 3])
def test_record_refuses_what_it_cannot_read(base, record):
    with pytest.raises(ag.InputError, match="record"):
        ag.run_batch([base], record=record)


def test_recording_batch_is_bounded_before_it_runs(base):
    long = base.with_changes({"simulation.time_limit_s": 1000.0, "simulation.record_every": 1})
    assert series_bytes(long) > 8 * 41 * 100_000
    with pytest.raises(ag.InputError, match=r"max_memory_mb.*every N"):
        ag.run_batch([long] * 10, record=True, max_memory_mb=10)


@pytest.mark.parametrize("method", ["to_dataframe", "table", "plot", "to_mcap", "save"])
def test_a_series_less_result_says_so_in_one_line(base, tmp_path, method):
    (run,) = ag.run_batch([base])
    assert not run.has_series
    args = {"to_mcap": (tmp_path / "r.mcap",), "save": (tmp_path / "r",)}.get(method, ())
    with pytest.raises(ag.InputError) as err:
        getattr(run, method)(*args)
    assert "no time series" in str(err.value) and "record=True" in str(err.value)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "r").exists()
    with pytest.raises(ag.InputError, match="no time series"):
        Runs([run]).timeseries()


@pytest.mark.parametrize("writer", ["report.write_report", "plots.save_figures"])
def test_no_report_or_figures_from_a_series_less_result(base, tmp_path, writer):
    (run,) = ag.run_batch([base])
    package, name = writer.split(".")
    with pytest.raises(ag.InputError, match="no time series"):
        getattr(getattr(ag, package), name)(run, tmp_path / "r")
    assert not (tmp_path / "r").exists()


def test_long_format_table_for_overlaying(sweep):
    df = sweep.timeseries()
    assert list(df.columns[:4]) == ["run", "mission", "t_s", "x_m"]
    assert sorted(df["run"].unique()) == [1, 2]
    for k, result in enumerate(sweep, start=1):
        part = df[df["run"] == k]
        np.testing.assert_array_equal(part["t_s"], result.t)
        np.testing.assert_array_equal(part["y_m"], result.x[:, 1])
        assert set(part["mission"]) == {result.mission}


def test_runs_plot_overlays_every_trajectory(sweep):
    fig = sweep.plot()
    plan, depth = fig.axes
    assert len(plan.lines) == len(depth.lines) == len(sweep)
    np.testing.assert_array_equal(plan.lines[1].get_xdata(), sweep[1].x[:, 1])
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert texts == ["run 1: omega-0.15", "run 2: omega-0.3"]


def test_angles_in_degrees(sweep):
    rad, deg = sweep[0].to_dataframe(), sweep[0].to_dataframe(angles="deg")
    assert not [c for c in deg.columns if "_rad" in c]
    np.testing.assert_allclose(deg["psi_deg"], np.rad2deg(rad["psi_rad"]))
    np.testing.assert_allclose(deg["q_deg_s"], np.rad2deg(rad["q_rad_s"]))
    np.testing.assert_array_equal(deg["x_m"], rad["x_m"])
    assert "psi_deg" in sweep.timeseries(angles="deg")
    with pytest.raises(ag.InputError, match="angles"):
        sweep[0].to_dataframe(angles="grad")


def test_status_is_a_code_and_a_label_with_real_wall_times(sweep):
    df = sweep.to_dataframe()
    assert df.index.name == "run" and list(df.index) == [1, 2]
    for k, result in zip(df.index, sweep):
        assert df.loc[k, "status"] == result.status and isinstance(result.status, int)
        assert df.loc[k, "status_label"] == result.message == result.status_label
        assert df.loc[k, "wall_time_s"] == result.wall_time_s > 0.0


UNITS = {"m": "_m", "m/s": "_m_s", "s": "_s", "N s": "_N_s", "N, N m": "_N_Nm"}


def test_every_metric_name_carries_its_unit():
    for m in metrics.RUN + metrics.LEGS:
        assert m.name.endswith(UNITS[m.unit]), m.name


def test_stored_campaign_runs_come_back_with_their_series(tmp_path):
    from auvguide.campaign import load_campaign, run_row
    from auvguide.campaign.store import Store

    campaign = load_campaign("case1-robustness", runs=2)
    rows = [run_row(campaign, i) for i in range(2)]
    store = Store.open(campaign, tmp_path)
    store.insert(rows)
    store.close()
    runs = ag.rerun_campaign(tmp_path, [1, 0], record="every 100")
    assert runs.ids == [1, 0] and list(runs.to_dataframe().index) == [1, 0]
    for result, row in zip(runs, reversed(rows)):
        assert result.has_series and result.metrics["max_tracking_error_m"] == row["max_tracking_error_m"]
        assert result.steps == row["steps"]
    df = runs.timeseries()
    assert list(df["run"].unique()) == [1, 0]
    assert len(runs.plot().axes[0].lines) == 2
