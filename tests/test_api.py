"""The Python API a notebook uses: missions in code, results as data, batch and campaign tables."""

import dataclasses
import re

import numpy as np
import pandas as pd
import pytest

import auvguide as ag
from auvguide.core.status import MESSAGES
from auvguide.errors import InputError
from auvguide.results import COLUMNS
from test_cli import BAD_MISSIONS, CASE1, case1_data, write_yaml


def assert_same_mission(a, b):
    """Field for field: the validated spec, the arrays and the kernel's records."""
    assert a.spec == b.spec
    for name in ("waypoints", "x0"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    for name in ("plant", "controller_model", "control", "guidance", "actuators", "environment", "loop"):
        ra, rb = getattr(a.stages, name), getattr(b.stages, name)
        assert ra.dtype == rb.dtype
        for f in ra.dtype.names:
            np.testing.assert_array_equal(ra[f], rb[f], err_msg=f"{name}.{f}")
    assert a.vehicle.name == b.vehicle.name
    for f in a.vehicle.model().dtype.names:
        np.testing.assert_array_equal(a.controller_vehicle.model()[f], b.controller_vehicle.model()[f])


# ----------------------------------------------------------------------------- missions in code


def test_mission_from_dict_equals_the_file():
    from_file = ag.Mission.from_file(CASE1)
    assert_same_mission(ag.Mission.from_dict(case1_data()), from_file)
    assert ag.Mission.from_dict(case1_data()) == from_file
    assert from_file.with_changes({"acceptance_radius_m": 0.2}) != from_file
    assert_same_mission(ag.Mission.builtin("case1"), from_file)
    assert_same_mission(ag.load_mission("case1"), from_file)
    assert_same_mission(ag.Mission.from_dict(from_file.to_dict()), from_file)


@pytest.mark.parametrize("case_id, mutate, field, problem", BAD_MISSIONS, ids=[c[0] for c in BAD_MISSIONS])
def test_bad_dict_gives_the_file_message(tmp_path, case_id, mutate, field, problem):
    data = case1_data()
    mutate(data)
    path = write_yaml(tmp_path / f"{case_id}.yaml", data)
    with pytest.raises(InputError) as from_file:
        ag.Mission.from_file(path)
    with pytest.raises(InputError) as from_dict:
        ag.Mission.from_dict(data, source="my mission")
    # a file looks for a vehicle file beside itself and says where it tried; a dict, from the
    # working folder: that part of the message may differ, nothing else
    untried = lambda text: re.sub(r"tried [^;]*; ", "", text)
    assert from_dict.value.field == from_file.value.field
    assert untried(from_dict.value.problem) == untried(from_file.value.problem)
    assert untried(str(from_dict.value)) == untried(str(from_file.value)).replace(str(path), "my mission")
    assert problem.lower() in from_dict.value.problem.lower()
    assert "\n" not in str(from_dict.value)


def test_not_a_mapping_and_unknown_builtin():
    with pytest.raises(InputError, match="mapping"):
        ag.Mission.from_dict([1, 2, 3])
    with pytest.raises(InputError, match="no such built-in mission"):
        ag.Mission.builtin("case9")


def test_missions_are_immutable():
    m = ag.Mission.builtin("case1")
    with pytest.raises(AttributeError, match="with_changes"):
        m.spec.reference.cruise_speed_m_s = 2.0
    with pytest.raises(AttributeError, match="with_changes"):
        m.spec.name = "other"
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.name = "other"
    assert m.spec.reference.cruise_speed_m_s == ag.Mission.builtin("case1").spec.reference.cruise_speed_m_s


def test_with_changes_returns_a_new_validated_mission():
    m = ag.Mission.builtin("case1-smooth")  # a mode in which the cruise speed counts
    before = m.to_dict()
    c = m.with_changes({"reference.cruise_speed_m_s": 2.0, "gains.natural_frequency_rad_s[1]": 0.6}, name="tuned")
    assert m.to_dict() == before  # the original is untouched
    assert c.name == "tuned" and c.spec.reference.cruise_speed_m_s == 2.0
    w = np.array(before["gains"]["natural_frequency_rad_s"])
    w[0] = 0.6
    assert c.spec.gains.natural_frequency_rad_s == tuple(w)
    assert c.stages.control.Kp[0] == pytest.approx(0.36) and c.stages.control.Kp[1] == pytest.approx(w[1] ** 2)
    assert c.stages.guidance.cruise_speed == 2.0
    # the [i] and the campaign's .i forms are one path
    assert (
        c.spec
        == m.with_changes(
            {"reference.cruise_speed_m_s": 2.0, "gains.natural_frequency_rad_s.1": 0.6}, name="tuned"
        ).spec
    )


def test_with_changes_on_a_component_equals_the_campaigns_override(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(
        "name: one-component\nmission: case1\nruns: 1\nseed: 1\n"
        "overrides:\n  gains.natural_frequency_rad_s.1: 0.6\n  initial_state.attitude_deg.3: 10.0\n"
    )
    from auvguide.campaign import load_campaign

    campaign = load_campaign(path)
    mine = ag.Mission.builtin("case1").with_changes(
        {"gains.natural_frequency_rad_s[1]": 0.6, "initial_state.attitude_deg[3]": 10.0}
    )
    assert_same_mission(mine, campaign.base)


@pytest.mark.parametrize(
    "changes, field, problem",
    [
        ({"gains.natural_frequency_rad_s[7]": 1.0}, "gains.natural_frequency_rad_s[7]", "out of range"),
        ({"gains.natural_frequency_rad_s[0]": 1.0}, "gains.natural_frequency_rad_s[0]", "numbered from 1"),
        ({"gains.nope": 1.0}, "gains.nope", "not a field"),
        ({"reference.cruise_speed_m_s": -1.0}, "reference.cruise_speed_m_s", "greater than 0"),
        ({"waypoints_m": []}, "waypoints_m", "at least 1"),
    ],
)
def test_with_changes_rejects_bad_changes_in_one_line(changes, field, problem):
    with pytest.raises(InputError) as err:
        ag.Mission.builtin("case1").with_changes(changes)
    assert err.value.field == field and problem in err.value.problem
    assert "\n" not in str(err.value)


# ----------------------------------------------------------------------------- results as data


@pytest.fixture(scope="module")
def short():
    """Case 1's first two legs, recording every 20th step."""
    m = ag.Mission.builtin("case1").with_changes(
        {"waypoints_m": [[0, 0, 0], [20, 20, -30], [60, 120, -30]], "simulation.record_every": 20}
    )
    return ag.simulate(m)


def test_to_dataframe_equals_the_csv(short, tmp_path):
    folder = short.save(tmp_path / "run")
    csv = pd.read_csv(folder / "timeseries.csv", index_col="t_s")
    df = short.to_dataframe()
    assert df.index.name == "t_s" and list(df.columns) == COLUMNS[1:] == list(csv.columns)
    assert df.shape == csv.shape
    np.testing.assert_allclose(df.index, csv.index, rtol=1e-9, atol=0)
    np.testing.assert_allclose(df.to_numpy(), csv.to_numpy(), rtol=1e-9, atol=1e-300)  # %.10g in the CSV
    assert df["waypoint"].dtype.kind == "i"  # 1-based numbers, as in the CSV: waypoint 1 (the
    assert df["waypoint"].tolist()[0] == 2 and df["waypoint"].max() == 3  # start) is hit at t = 0
    np.testing.assert_array_equal(df["waypoint"], short.waypoint)


def test_waypoints_table_is_one_based(short):
    wt = short.waypoints_table()
    assert list(wt.index) == [1, 2, 3] and wt.index.name == "waypoint"
    np.testing.assert_array_equal(wt[["north_m", "east_m", "down_m"]].to_numpy(), short.waypoints)
    assert wt["hit"].tolist() == short.hit.tolist()
    np.testing.assert_array_equal(wt["hit_time_s"], short.hit_time)
    s = short.summary()
    assert [w["index"] for w in s["waypoints"]] == list(wt.index)


def test_load_result_round_trips(short, tmp_path):
    back = ag.load_result(short.save(tmp_path / "run"))
    assert back.summary() == short.summary()
    assert (back.ok, back.status, back.message, back.missed()) == (
        short.ok,
        short.status,
        short.message,
        short.missed(),
    )
    for name in ("t", "x", "eta_d", "e", "tau", "tau_eta", "v_c"):
        np.testing.assert_allclose(getattr(back, name), getattr(short, name), rtol=1e-9, atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(back.active, short.active)
    pd.testing.assert_frame_equal(back.to_dataframe(), short.to_dataframe(), rtol=1e-9)


def test_load_result_of_an_unfinished_run(tmp_path):
    r = ag.simulate(
        ag.Mission.builtin("case1").with_changes({"simulation.time_limit_s": 30.0, "simulation.record_every": 50})
    )
    back = ag.load_result(r.save(tmp_path / "run"))
    assert not back.ok and back.missed() == r.missed() == [2, 3, 4, 5, 6]  # 30 s: waypoint 2 not reached
    assert np.isnan(back.hit_time[1]) and np.isfinite(back.closest[1])  # active, closest approach kept
    assert np.isnan(back.closest[2])  # never active: null -> NaN
    assert back.summary() == r.summary()


def test_load_result_of_a_folder_that_is_not_a_run(tmp_path):
    with pytest.raises(InputError, match="not a run folder"):
        ag.load_result(tmp_path)


def test_batch_table_has_one_row_per_run():
    base = ag.Mission.builtin("case1").with_changes({"waypoints_m": [[0, 0, 0], [10, 10, -5]]})
    omegas = [0.1, 0.2, 0.4]
    runs = ag.run_batch(base.with_changes({"gains.natural_frequency_rad_s[1]": w}) for w in omegas)
    df = runs.to_dataframe(fields=["gains.natural_frequency_rad_s[1]", "reference.mode"])
    assert len(df) == 3 and df.index.name == "run"
    assert df["gains.natural_frequency_rad_s[1]"].tolist() == omegas
    assert (df["reference.mode"] == "paper").all()
    for k, r in enumerate(runs, start=1):  # runs are numbered from 1, as waypoints
        assert df.loc[k, "max_tracking_error_m"] == r.metrics["max_tracking_error_m"]
        assert df.loc[k, "waypoints_hit"] == int(r.hit.sum())
        assert df.loc[k, "success"] == r.ok


@pytest.mark.slow
def test_campaign_table_has_one_row_per_run(tmp_path):
    from auvguide.campaign import load_campaign, run_row, runs_dataframe
    from auvguide.campaign.store import Store

    campaign = load_campaign("case1-robustness", runs=3)
    rows = [run_row(campaign, i) for i in range(3)]
    store = Store.open(campaign, tmp_path)
    store.insert(rows)
    store.close()
    df = runs_dataframe(tmp_path)
    assert list(df.index) == [0, 1, 2] and df.index.name == "run_id"
    for row in rows:
        got = df.loc[row["run_id"]]
        assert got["status_label"] == row["status"] and got["success"] == bool(row["success"])
        assert got["status"] == next(c for c, text in MESSAGES.items() if text == row["status"])
        assert got["max_tracking_error_m"] == row["max_tracking_error_m"]
        assert isinstance(got["hit_times_s"], list) and isinstance(got["samples"], dict)


def test_public_names():
    for name in (
        "Mission",
        "simulate",
        "load_mission",
        "load_result",
        "run_batch",
        "variant",
        "write_report",
        "InputError",
        "builtin_missions",
        "Result",
    ):
        assert name in dir(ag) and getattr(ag, name) is not None
    assert ag.plots.save_figures is ag.plots.run.save_figures
    assert ag.InputError is InputError
    with pytest.raises(AttributeError):
        ag.no_such_name  # noqa: B018  (the attribute access is what is tested)
