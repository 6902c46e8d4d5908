"""The closed loop on the estimate (docs/navigation.md): the mission's ``navigation`` section,
the sensor and estimator stages in the loop, what is recorded and reported, and bad inputs.
The loop on the truth is checked unchanged against today's results in the report of the
change (``cmp`` of timeseries.csv); here, that a ``navigation: {mode: truth}`` section is the
mission without it."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.compare.grades import grade_rows, grade_table
from auvguide.core.estimation import ESTIMATORS
from auvguide.core.sensors import SENSOR_MODELS
from auvguide.errors import InputError
from auvguide.missions import Mission
from auvguide.results import load_result
from auvguide.sensors.setup import X_HAT_COLUMNS, builtin_suites, load_suite
from auvguide.sim import simulate

SHORT = {"simulation.time_limit_s": 30.0}


def short_nav(**changes):
    return Mission.builtin("bluerov2-inspection-nav").with_changes({**SHORT, **changes})


@pytest.fixture(scope="module")
def nav_result():
    return simulate(short_nav(), notice=None)


def test_the_built_in_entries_are_registered():
    assert SENSOR_MODELS.names() == ("suite",)
    assert ESTIMATORS.names() == ("ins_ekf",)
    for name in builtin_suites():
        chosen, _ = load_suite(name)
        assert chosen["imu"] is not None, name


def test_a_truth_section_is_the_mission_without_it():
    base = Mission.builtin("case1").with_changes({"simulation.time_limit_s": 20.0})
    truth = base.with_changes({"navigation.mode": "truth"})
    assert base.navigation is None and truth.navigation is None
    a, b = simulate(base, notice=None), simulate(truth, notice=None)
    assert a.navigation_columns == [] and np.array_equal(a.table(), b.table())


def test_the_estimate_is_recorded_beside_the_truth(nav_result):
    r = nav_result
    names = r.navigation_columns
    assert names[:12] == X_HAT_COLUMNS and "sigma_x_m" in names and "dvl_u_m_s" in names
    assert r.navigation.shape == (len(r.t), len(names))
    assert r.columns[-len(names) :] == names
    x_hat = r.navigation[:, :12]
    err = np.linalg.norm(r.x[:, :3] - x_hat[:, :3], axis=1)
    # the estimate is not the truth (the sensors are noisy) but follows it within the filter's 4 sigma
    assert err.max() > 0.0
    sigma = np.linalg.norm(r.navigation[:, 12:15], axis=1)
    assert np.all(err[10:] < 4.0 * sigma[10:] + 0.02)
    s = r.navigation_summary
    assert s["position_error_rms_m"] == pytest.approx(np.sqrt(np.mean(err**2)))
    assert len(s["true_miss_m"]) == len(r.waypoints) and s["true_miss_m"][0] is not None


def test_guidance_reads_the_estimate_and_the_record_the_truth(nav_result):
    """The vehicle steered by its estimate flies another path than the one steered by the truth,
    off by about its navigation error; the recorded law error is against the truth; the
    believed miss distance of each waypoint is the estimate's, the true one beside it."""
    r = nav_result
    truth = simulate(Mission.builtin("bluerov2-inspection").with_changes(SHORT), notice=None)
    gap = np.linalg.norm(r.x[:, :3] - truth.x[:, :3], axis=1)
    nav_error = np.linalg.norm(r.x[:, :3] - r.navigation[:, :3], axis=1)
    assert gap.max() > 0.2 * nav_error.max() and gap.max() < 5.0 * nav_error.max() + 0.01
    e_truth = truth.e[:, :3]
    assert np.allclose(truth.e[:, :3], r.e[:, :3], atol=5.0 * nav_error.max() + 0.01)
    assert not np.allclose(e_truth, r.e[:, :3], atol=1e-9)
    s = r.navigation_summary
    hit = r.hit
    assert np.all(np.array(s["believed_miss_m"])[hit] <= r.hit_radius_m)
    assert np.array_equal(np.array(s["believed_miss_m"], dtype=float)[hit], r.closest[hit])
    assert all(s["true_miss_m"][i] is not None for i in np.flatnonzero(hit))


def test_a_waypoint_hit_at_the_start_has_its_true_miss():
    """Case 1's first waypoint is the start: released at step 0, its true miss is the distance then."""
    r = simulate(Mission.builtin("case1-nav").with_changes({"simulation.time_limit_s": 5.0}), notice=None)
    assert r.hit[0] and r.navigation_summary["true_miss_m"][0] == pytest.approx(0.0, abs=1e-12)


def test_a_run_is_reproducible_and_the_sensor_seed_is_its_own(nav_result):
    again = simulate(short_nav(), notice=None)
    assert np.array_equal(again.table(), nav_result.table())
    other = simulate(short_nav(**{"navigation.seed": 7}), notice=None)
    assert not np.array_equal(other.navigation[:, :3], nav_result.navigation[:, :3])


def test_the_run_folder_keeps_the_navigation(nav_result, tmp_path):
    nav_result.save(tmp_path)
    back = load_result(tmp_path)
    assert back.navigation_columns == nav_result.navigation_columns
    assert np.allclose(back.navigation, nav_result.navigation, rtol=1e-9, atol=1e-12)
    assert back.navigation_summary["true_miss_m"] == pytest.approx(nav_result.navigation_summary["true_miss_m"])


def _preset(path, kind, **values):
    units = {"rate": "Hz"}
    params = {k: {"value": v, "unit": units.get(k, u), "source": "test"} for k, (v, u) in values.items()}
    path.write_text(yaml.safe_dump({"name": path.stem, "kind": kind, "parameters": params}))
    return str(path)


def test_near_perfect_sensors_steer_the_vehicle_as_the_truth_does(tmp_path):
    """With sensors of almost no noise, bias or scale error, the loop on the estimate flies the
    truth loop's path: the IMU outputs its means over each step (``imu.step_means``), on which
    the mechanisation lands on the true attitude and velocity at the step's end; what is left
    is the position's (the held specific force against the plant's RK4) and the sensors' 1e-9
    noise: about 10 micrometres over 30 s (with the IMU sampled at the step's start instead,
    2 mm)."""
    imu = _preset(
        tmp_path / "imu.yaml",
        "imu",
        rate=(100, "Hz"),
        gyro_noise_density=(1e-9, "rad/s/sqrt(Hz)"),
        gyro_bias_instability=(0.0, "rad/s"),
        gyro_bias_time_constant=(100.0, "s"),
        gyro_scale_factor=(0.0, "-"),
        accel_noise_density=(1e-9, "m/s^2/sqrt(Hz)"),
        accel_bias_instability=(0.0, "m/s^2"),
        accel_bias_time_constant=(100.0, "s"),
        accel_scale_factor=(0.0, "-"),
    )
    dvl = _preset(
        tmp_path / "dvl.yaml",
        "dvl",
        rate=(10, "Hz"),
        noise_fraction=(0.0, "-"),
        noise_floor=(1e-6, "m/s"),
        min_altitude=(0.0, "m"),
        max_altitude=(100.0, "m"),
    )
    depth = _preset(tmp_path / "depth.yaml", "depth", rate=(10, "Hz"), full_scale=(100.0, "m"), noise=(1e-7, "%FS"))
    heading = _preset(tmp_path / "heading.yaml", "heading", rate=(10, "Hz"), noise=(1e-6, "rad"), bias=(0.0, "rad"))
    truth = Mission.builtin("bluerov2-inspection").with_changes(SHORT)
    data = truth.to_dict()
    data["navigation"] = {
        "mode": "estimate",
        "sensors": {"imu": imu, "dvl": dvl, "depth": depth, "heading": heading},
        "seabed_depth_m": 50.0,
        "filter": {
            "initial_position_sigma_m": [1e-6] * 3,
            "initial_velocity_sigma_m_s": [1e-6] * 3,
            "initial_attitude_sigma_deg": [1e-6] * 3,
        },
    }
    estimate = Mission.from_dict(data)
    a, b = simulate(truth, notice=None), simulate(estimate, notice=None)
    gap = np.linalg.norm(a.x[:, :3] - b.x[:, :3], axis=1)
    nav_error = np.linalg.norm(b.x[:, :3] - b.navigation[:, :3], axis=1)
    assert gap.max() < 1e-4, gap.max()
    assert nav_error.max() < 1e-4, nav_error.max()
    assert np.abs(a.x[:, 3:6] - b.x[:, 3:6]).max() < 2e-5


def _refusal(changes):
    with pytest.raises(InputError) as err:
        Mission.builtin("bluerov2-inspection").with_changes({**SHORT, **changes})
    return err.value


@pytest.mark.parametrize(
    "changes, field",
    [
        ({"navigation.mode": "estimate"}, "navigation.sensors.imu"),
        ({"navigation.mode": "estimate", "navigation.suite": "no-such-suite"}, "navigation.suite"),
        ({"navigation.mode": "estimate", "navigation.suite": "rov-mems", "navigation.estimator": "x"}, "estimator"),
        ({"navigation.mode": "estimate", "navigation.suite": "rov-mems", "navigation.sensor_model": "x"}, "sensor"),
        ({"navigation.mode": "sometimes"}, "navigation.mode"),
        ({"navigation.filter.initial_position_sigma_m": [-1.0, 0.0, 0.0]}, "initial_position_sigma_m"),
    ],
)
def test_a_bad_navigation_section_is_one_line(changes, field):
    err = _refusal(changes)
    assert field in str(err) and "\n" not in str(err)


def test_continuous_control_cannot_read_an_estimate():
    m = Mission.builtin("case1").to_dict()
    m["simulation"]["control"] = "continuous"
    m["navigation"] = {"mode": "estimate", "suite": "auv-tactical"}
    with pytest.raises(InputError, match="simulation.control"):
        Mission.from_dict(m)


def test_a_rate_that_does_not_fit_the_step_exits_2(tmp_path):
    data = Mission.builtin("bluerov2-inspection-nav").to_dict()
    data["simulation"]["dt_s"] = 0.03  # the 100 Hz IMU is not a whole multiple of 33.3 Hz
    path = Path(tmp_path) / "m.yaml"
    path.write_text(yaml.safe_dump(data))
    res = CliRunner().invoke(app, ["run", str(path), "--no-figures", "--out", str(tmp_path / "out")])
    assert res.exit_code == 2
    assert "rate" in res.output and not (tmp_path / "out").exists()


def test_grade_rows_compare_the_truth_and_a_grade():
    m = short_nav()
    rows = grade_rows(m, ["truth", "rov-mems"], seeds=(1,))
    assert [r["suite"] for r in rows] == ["truth", "rov-mems"]
    truth, mems = rows
    assert truth["position_error_rms_m"] == 0.0 and mems["position_error_rms_m"] > 0.0
    assert mems["max_true_miss_m"] != mems["max_believed_miss_m"]
    assert "| rov-mems |" in grade_table(rows)
