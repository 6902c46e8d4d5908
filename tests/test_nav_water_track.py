"""The DVL's water-track fallback (docs/model.md §10.2, §10.6): the velocity through the water
beyond bottom-lock range, the filter's water current states, and the navigation it keeps when
the bottom is lost."""

from pathlib import Path

import numpy as np
import pytest

from auvguide.core.dynamics.kinematics import rotation_matrix
from auvguide.core.estimation.ins_ekf import make_filter
from auvguide.core.sensors.depth import make_depth
from auvguide.core.sensors.dvl import make_dvl
from auvguide.core.sensors.heading import make_heading
from auvguide.core.sensors.imu import make_imu
from auvguide.core.sensors.position_fix import make_gnss, make_usbl
from auvguide.core.sensors.suite import make_measurements, make_suite, make_suite_state, sensors_init, sensors_step
from auvguide.errors import InputError
from auvguide.navigation import navigate
from auvguide.sensors import load_sensor
from test_ins import A0, P0, V0, helix
from test_sensors import quiet_suite, run_stage


def water_dvl(dt, water=True, k=0.002, floor=0.001):
    return make_dvl(5.0, dt, k, floor, 0.5, 80.0, water_track=water, water_noise_fraction=k, water_noise_floor=floor)


def sample_once(suite, x, current):
    """One step of the sensor stage at x with the current (NED) set in its state."""
    sstate = make_suite_state()
    sensors_init(suite, sstate, x)
    sstate.current = current
    meas = make_measurements()
    sensors_step(suite, sstate, np.random.default_rng(0), 0.0, np.asarray(x, float), np.zeros(6), meas)
    return meas


def test_water_track_is_the_velocity_through_the_water_with_or_without_bottom_lock():
    """Noiseless: beyond the range, no bottom lock but y_w = v_b - R^T v_c; in range, both."""
    dt = 0.01
    x = np.array([0, 0, 10.0, 0.1, -0.05, 0.7, 1.2, 0.1, 0.05, 0, 0, 0])
    current = np.array([0.3, -0.2, 0.05])
    body_current = rotation_matrix(*x[3:6]).T @ current
    for seabed, lock in ((50.0, True), (200.0, False)):
        suite = quiet_suite(dt, dvl=water_dvl(dt, k=0.0, floor=0.0), seabed_depth=seabed)
        d = sample_once(suite, x, current).dvl
        assert bool(d.valid) is lock and bool(d.lock) is lock
        assert d.water_valid
        np.testing.assert_allclose(d.water_velocity, x[6:9] - body_current, atol=1e-14)
        if lock:
            np.testing.assert_allclose(d.velocity, x[6:9], atol=1e-14)


def test_without_water_track_beyond_range_is_a_dropout():
    dt = 0.01
    x = np.zeros(12)
    x[2], x[6] = 10.0, 1.0
    out, _ = run_stage(quiet_suite(dt, dvl=water_dvl(dt, water=False), seabed_depth=200.0), x, 1)
    assert not out["dvl"][0]["valid"] and not out["dvl"][0]["water_valid"]


def suite_with(dt, dvl, seabed_depth):
    k = 1.0
    return make_suite(
        dt,
        make_imu(100.0, dt, k * 1.22e-4, k * 4.85e-5, 300.0, 0.0, k * 1.18e-3, k * 2.94e-4, 300.0, 0.0),
        dvl,
        make_depth(10.0, dt, 300.0, 1e-4),
        make_heading(10.0, dt, 0.01, 0.0),
        make_usbl(0.0, dt, (0.0, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0, 0.0),
        make_gnss(0.0, dt, 0.0, 0.0),
        seabed_depth=seabed_depth,
    )


def test_the_water_track_keeps_the_navigation_when_the_bottom_is_lost():
    """A steady turn rising from 60 m to 20 m depth over 200 s above a seabed 120 m deep, in a
    0.36 m/s current: bottom lock (80 m range) for the first 100 s, then none. With water track
    the filter learns the current while both are valid and, the bottom lost, navigates on the
    velocity through the water: its position error grows far less than with the bottom track
    alone (a dropout), and the error stays within 4 sigma of the filter's own."""
    dt = 0.01
    t, x, nu_dot = helix(dt, 20001, speed=1.5, sink=-0.2, turn=0.02, z0=60.0)
    current = (0.3, 0.2, 0.0)
    final = {}
    for water in (True, False):
        suite = suite_with(dt, water_dvl(dt, water=water), 120.0)
        nav = navigate(t, x, suite, make_filter(suite, P0, V0, A0), seed=4, nu_dot=nu_dot, current=current)
        lost = x[:, 2] < 40.0
        assert nav.valid[lost, 1].sum() == 0  # no bottom track once the bottom is out of range
        err = np.linalg.norm(nav.error[:, :2], axis=1)
        final[water] = err[-1]
        if water:
            c_error = np.abs(nav.error[~lost, 22:25][-1])
            assert np.all(c_error[:2] < 0.01), c_error  # the current learned, to 1 cm/s
            sigma = np.linalg.norm(nav.sigma[:, :2], axis=1)
            ok = np.isfinite(sigma)
            assert np.all(err[ok] < 4.0 * sigma[ok] + 0.05)
    assert final[True] < 0.2 * final[False], final


def test_a_preset_with_half_a_water_track_is_refused(tmp_path):
    text = Path(load_sensor("teledyne-whn600").path).read_text()
    cut = text.split("  water_track_noise_floor:")[0]
    path = tmp_path / "dvl.yaml"
    path.write_text(cut)
    with pytest.raises(InputError, match="water_track_noise_floor"):
        load_sensor(path)
