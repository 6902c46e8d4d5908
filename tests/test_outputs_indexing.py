"""One numbering: what a user types or reads counts from 1, as the waypoint tables do."""

import numpy as np
import pytest

import auvguide as ag
from auvguide.missions import paths

CASE1 = ag.Mission.builtin("case1")


def test_a_waypoint_path_names_the_waypoint_the_tables_number():
    changed = CASE1.with_changes({"waypoints_m[2]": [25.0, 20.0, -30.0]})
    assert changed.spec.waypoints_m[1] == (25.0, 20.0, -30.0)  # waypoint 2 (Python's position 1)
    assert changed.spec.waypoints_m[0] == CASE1.spec.waypoints_m[0]
    assert changed.waypoints_table().loc[2, "north_m"] == 25.0


def test_a_waypoints_coordinate_is_its_own_path():
    changed = CASE1.with_changes({"waypoints_m[2][3]": -31.0, "gains.natural_frequency_rad_s[1]": 0.5})
    assert changed.spec.waypoints_m[1] == (20.0, 20.0, -31.0)
    assert changed.spec.gains.natural_frequency_rad_s[:2] == (0.5, 0.15)
    assert paths.get(changed.to_dict(), "waypoints_m.2.3") == -31.0


@pytest.mark.parametrize(
    "path, words",
    [
        ("gains.natural_frequency_rad_s[0]", "numbered from 1"),
        ("gains.natural_frequency_rad_s[7]", "component 7 is out of range"),
        ("waypoints_m[2][4]", "component 4 is out of range: waypoints_m[2] has 3"),
        ("waypoints_m[7]", "waypoints_m has 6"),
    ],
)
def test_numbers_out_of_range_are_refused_in_the_same_count(path, words):
    with pytest.raises(ag.InputError) as err:
        CASE1.with_changes({path: 1.0})
    assert err.value.field == path and words in err.value.problem


def test_a_bad_waypoint_in_a_dict_is_named_as_the_tables_name_it():
    data = CASE1.to_dict()
    data["waypoints_m"] = [list(w) for w in data["waypoints_m"]]
    data["waypoints_m"][1] = [20.0, 20.0]
    with pytest.raises(ag.InputError) as err:
        ag.Mission.from_dict(data)
    assert err.value.field == "waypoints_m[2]"
    assert err.value.problem == "waypoint 2: has 2 components, needs at least 3"
    data["waypoints_m"][1] = [20.0, 20.0, float("nan")]
    with pytest.raises(ag.InputError) as err:
        ag.Mission.from_dict(data)
    assert err.value.field == "waypoints_m[2][3]" and err.value.problem.startswith("waypoint 2: ")


def test_batch_runs_are_numbered_from_1():
    short = CASE1.with_changes({"simulation.time_limit_s": 2.0})
    runs = ag.run_batch([short, short.with_changes({"gains.natural_frequency_rad_s[1]": 0.3})])
    df = runs.to_dataframe(fields=["gains.natural_frequency_rad_s[1]"])
    assert list(df.index) == [1, 2] and df.loc[2, "gains.natural_frequency_rad_s[1]"] == 0.3
    assert np.array_equal(runs[1].waypoints, CASE1.waypoints)
