"""Sensor models (docs/model.md §10): each noise model's statistics over long seeded runs against
its formula, the sample schedules, and bad inputs."""

import numpy as np
import pytest
from numba import njit

from auvguide.core.sensors.depth import make_depth
from auvguide.core.sensors.dvl import make_dvl
from auvguide.core.sensors.heading import make_heading
from auvguide.core.sensors.imu import make_imu
from auvguide.core.sensors.position_fix import make_gnss, make_usbl
from auvguide.core.sensors.suite import Measurements, make_suite, make_suite_state, sensors_init, sensors_step
from auvguide.errors import InputError
from auvguide.sensors import build_suite, builtin_sensors, load_sensor


def quiet_suite(dt, imu=None, dvl=None, depth=None, heading=None, usbl=None, gnss=None, seabed_depth=100.0):
    """A suite with every sensor not given off (the IMU noiseless unless given)."""
    return make_suite(
        dt,
        imu if imu is not None else make_imu(1.0 / dt, dt, 0, 0, 1, 0, 0, 0, 1, 0),
        dvl if dvl is not None else make_dvl(0.0, dt, 0, 0, 0, 1),
        depth if depth is not None else make_depth(0.0, dt, 1, 0),
        heading if heading is not None else make_heading(0.0, dt, 0, 0),
        usbl if usbl is not None else make_usbl(0.0, dt, (0, 0, 0), 0, 0, 0, 0, 0),
        gnss if gnss is not None else make_gnss(0.0, dt, 0, 0),
        seabed_depth=seabed_depth,
    )


@njit
def _run_stage(suite, sstate, rng, x, nu_dot, out):
    for k in range(out.shape[0]):
        sensors_step(suite, sstate, rng, k * suite.dt, x, nu_dot, out[k])


def run_stage(suite, x, n, seed=0, nu_dot=None):
    """The stage over n steps at the constant true state x: the measurements (n,) and the state."""
    sstate = make_suite_state()
    sensors_init(suite, sstate, x)
    out = np.zeros(n, Measurements)
    _run_stage(
        suite,
        sstate,
        np.random.default_rng(seed),
        np.asarray(x, float),
        np.zeros(6) if nu_dot is None else np.asarray(nu_dot, float),
        out,
    )
    return out, sstate


def delivered(out, group):
    """The steps at which a group is valid and its records there."""
    steps = np.flatnonzero(out[group]["valid"])
    return steps, out[group][steps]


def allan_deviation(y, h, taus):
    """Non-overlapping Allan deviation of samples y (n,) at interval h for cluster times taus."""
    out = []
    for tau in taus:
        m = int(round(tau / h))
        k = len(y) // m
        means = y[: k * m].reshape(k, m).mean(axis=1)
        out.append(np.sqrt(0.5 * np.mean(np.diff(means) ** 2)))
    return np.array(out)


def imu_record(preset, dt):
    v = load_sensor(preset, "imu").values
    return make_imu(
        v["rate"],
        dt,
        v["gyro_noise_density"],
        v["gyro_bias_instability"],
        v["gyro_bias_time_constant"],
        v["gyro_scale_factor"],
        v["accel_noise_density"],
        v["accel_bias_instability"],
        v["accel_bias_time_constant"],
        v["accel_scale_factor"],
    ), v


def static_imu_series(imu, dt, seconds, seed):
    """Gyro and accel outputs (n, 3) each of a vehicle at rest, level, at 20 m depth."""
    x = np.zeros(12)
    x[2] = 20.0
    out, _ = run_stage(quiet_suite(dt, imu=imu), x, int(round(seconds / dt)), seed)
    return out["imu"]["gyro"], out["imu"]["accel"]


@pytest.mark.slow
@pytest.mark.parametrize("preset", builtin_sensors("imu"))
@pytest.mark.parametrize("loop_rate_ratio", [1, 5])
def test_imu_allan_deviation_matches_the_noise_density(preset, loop_rate_ratio):
    """White noise of density N has Allan deviation N / sqrt(tau): slope -1/2 in log-log and the
    value N at tau = 1 s, whether the loop runs at the IMU rate or m = 5 samples are averaged
    per loop step (docs/model.md §10.1). 600 s at rest: 600 clusters at tau = 1 s, so the
    estimate's relative std is about 1 / sqrt(2 x 599) = 3 %; the tolerance is 10 %."""
    rate = load_sensor(preset).values["rate"]
    dt = loop_rate_ratio / rate
    imu, v = imu_record(preset, dt)
    gyro, accel = static_imu_series(imu, dt, 600.0, seed=11)
    taus = np.array([0.1, 1.0]) if dt <= 0.05 else np.array([0.25, 1.0])
    for series, density in ((gyro, v["gyro_noise_density"]), (accel, v["accel_noise_density"])):
        for axis in range(3):
            adev = allan_deviation(series[:, axis], dt, taus)
            assert adev[1] == pytest.approx(density, rel=0.10)
            slope = np.log(adev[1] / adev[0]) / np.log(taus[1] / taus[0])
            assert slope == pytest.approx(-0.5, abs=0.06)


def test_imu_measures_the_specific_force_and_the_rates():
    """Noiseless, the IMU outputs omega and f_b = nu_dot[0:3] + omega x v - R^T [0, 0, g]
    (here at roll 30 deg, pitch -10 deg, with a turn)."""
    dt = 0.01
    suite = quiet_suite(dt)
    x = np.array([0, 0, 5, np.radians(30), np.radians(-10), 1.0, 1.2, 0.1, -0.05, 0.02, -0.03, 0.1])
    nu_dot = np.array([0.1, -0.2, 0.05, 0, 0, 0])
    out, _ = run_stage(suite, x, 1, nu_dot=nu_dot)
    meas = out["imu"][0]
    phi, theta = x[3], x[4]
    gravity_body = 9.81 * np.array([-np.sin(theta), np.cos(theta) * np.sin(phi), np.cos(theta) * np.cos(phi)])
    expected = nu_dot[:3] + np.cross(x[9:12], x[6:9]) - gravity_body
    np.testing.assert_allclose(meas["accel"], expected, atol=1e-14)
    np.testing.assert_allclose(meas["gyro"], x[9:12], atol=1e-15)


def test_imu_bias_is_a_stationary_gauss_markov_process():
    """Across seeds the turn-on bias has the stationary std sigma_b, and the one-step
    correlation exp(-h / tau) keeps that std over a run (noise densities zero)."""
    dt, sigma, tau = 0.01, 1e-3, 5.0
    imu = make_imu(100.0, dt, 0.0, sigma, tau, 0.0, 0.0, 0.0, 1.0, 0.0)
    first, late = [], []
    for seed in range(400):
        gyro, _ = static_imu_series(imu, dt, 10.0, seed)
        first.append(gyro[0])
        late.append(gyro[-1])
    first, late = np.array(first), np.array(late)
    # 1200 samples: relative std of the std estimate about 2 %
    assert np.std(first) == pytest.approx(sigma, rel=0.08)
    assert np.std(late) == pytest.approx(sigma, rel=0.08)
    corr = np.mean(first * late) / sigma**2
    assert corr == pytest.approx(np.exp(-10.0 / tau), abs=0.08)


@pytest.mark.parametrize("speed", [0.5, 2.0])
def test_dvl_noise_is_a_fraction_of_speed_plus_a_floor(speed):
    """std of each axis = k |v| + sigma_0, zero mean, one ping per period (here k = 1 %,
    sigma_0 = 1 cm/s at 5 Hz; 20 000 pings: the std estimate's relative std is 0.5 %)."""
    dt = 0.01
    dvl = make_dvl(5.0, dt, 0.01, 0.01, 0.5, 50.0)
    suite = quiet_suite(dt, dvl=dvl, seabed_depth=40.0)
    direction = np.array([0.8, 0.6, 0.0])
    x = np.zeros(12)
    x[2] = 20.0
    x[6:9] = speed * direction
    out, _ = run_stage(suite, x, 20 * 20000)
    steps, pings = delivered(out, "dvl")
    np.testing.assert_array_equal(np.diff(steps), 20)
    velocity = pings["velocity"]
    expected = 0.01 * speed + 0.01
    np.testing.assert_allclose(velocity.std(axis=0), expected, rtol=0.03)
    np.testing.assert_allclose(velocity.mean(axis=0), x[6:9], atol=4 * expected / np.sqrt(len(velocity)))
    assert pings["lock"].all() and np.allclose(pings["altitude"], 20.0)


@pytest.mark.parametrize("depth, lock", [(20.0, True), (39.6, False), (-30.0, False)])
def test_dvl_bottom_lock_depends_on_altitude(depth, lock):
    """Bottom lock only for min_altitude <= seabed depth - z <= max_altitude (here 0.5-50 m with
    the seabed at 40 m: locked at 20 m altitude, lost at 0.4 m and at 70 m)."""
    dt = 0.01
    suite = quiet_suite(dt, dvl=make_dvl(5.0, dt, 0.01, 0.001, 0.5, 50.0), seabed_depth=40.0)
    x = np.zeros(12)
    x[2], x[6] = depth, 1.0
    out, _ = run_stage(suite, x, 1)
    ping = out["dvl"][0]
    assert ping["lock"] == lock and ping["valid"] == lock
    assert ping["altitude"] == pytest.approx(40.0 - depth)


def test_depth_noise_is_a_fraction_of_full_scale():
    """std = k_FS z_FS about z + offset (Bar30: 0.2 mbar of 30 bar), at its rate."""
    dt = 0.01
    v = load_sensor("bar30").values
    depth = make_depth(v["rate"], dt, v["full_scale"], v["noise"], 0.05)
    suite = quiet_suite(dt, depth=depth)
    x = np.zeros(12)
    x[2] = 12.0
    out, _ = run_stage(suite, x, 10 * 20000)
    z = delivered(out, "depth")[1]["depth"]
    assert len(z) == 20000
    expected = v["noise"] * v["full_scale"]
    assert expected == pytest.approx(0.2e2 / (1025 * 9.80665), rel=1e-3)  # 0.2 mbar of seawater, m (3 digits)
    assert z.std() == pytest.approx(expected, rel=0.03)
    assert z.mean() == pytest.approx(12.05, abs=4 * expected / np.sqrt(len(z)))


def test_heading_noise_and_per_run_bias():
    """Within a run the heading scatters with std sigma_psi about psi + b (b constant); across
    runs b has std sigma_b. The measurement is wrapped to (-pi, pi]."""
    dt = 0.1
    heading = make_heading(10.0, dt, np.radians(0.5), np.radians(2.0))
    suite = quiet_suite(dt, imu=make_imu(10.0, dt, 0, 0, 1, 0, 0, 0, 1, 0), heading=heading)
    x = np.zeros(12)
    x[5] = np.pi - 0.01 + 2 * np.pi  # near +-pi, one turn on
    out, sstate = run_stage(suite, x, 20000, seed=4)
    psi = delivered(out, "heading")[1]["heading"]
    assert np.all((psi > -np.pi) & (psi <= np.pi))
    error = np.angle(np.exp(1j * (psi - x[5])))
    assert np.std(error) == pytest.approx(np.radians(0.5), rel=0.03)
    assert np.mean(error) == pytest.approx(sstate.heading.bias, abs=4 * np.radians(0.5) / np.sqrt(len(psi)))
    biases = [run_stage(suite, x, 1, seed=s)[1].heading.bias for s in range(1500)]
    assert np.std(biases) == pytest.approx(np.radians(2.0), rel=0.06)


@pytest.mark.slow
def test_usbl_noise_grows_with_slant_range_and_fixes_arrive_late():
    """std per axis = k rho + sigma_0; each fix is delivered `latency` after its time of validity,
    once per period; outliers at their probability."""
    dt = 0.01
    usbl = make_usbl(1.0, dt, (0.0, 0.0, 0.0), 0.01, 0.05, 0.5, 0.0, 0.0)
    for rho in (20.0, 200.0):
        x = np.zeros(12)
        x[0], x[2] = rho * 0.6, rho * 0.8
        out, _ = run_stage(quiet_suite(dt, usbl=usbl), x, 100 * 5000)
        steps, fixes = delivered(out, "usbl")
        valid_time = fixes["time_of_validity"]
        np.testing.assert_allclose(steps * dt - valid_time, 0.5, atol=1e-9)
        np.testing.assert_allclose(np.diff(valid_time), 1.0, atol=1e-9)
        position = fixes["position"]
        np.testing.assert_allclose(position.std(axis=0), 0.01 * rho + 0.05, rtol=0.05)
    outliers = make_usbl(1.0, dt, (0.0, 0.0, 0.0), 0.0, 0.05, 0.0, 0.1, 10.0)
    out, _ = run_stage(quiet_suite(dt, usbl=outliers), np.zeros(12), 100 * 5000)
    fixes = delivered(out, "usbl")[1]
    flagged = fixes["outlier"]
    assert flagged.mean() == pytest.approx(0.1, abs=4 * np.sqrt(0.09 / 5000))
    position = fixes["position"]
    assert position[flagged].std() == pytest.approx(np.hypot(10.0, 0.05), rel=0.1)


def test_gnss_only_at_the_surface():
    """A GNSS fix (horizontal noise sigma) while z <= surface_depth, none below."""
    dt = 0.1
    gnss = make_gnss(1.0, dt, 2.0, 0.3)
    suite = quiet_suite(dt, imu=make_imu(10.0, dt, 0, 0, 1, 0, 0, 0, 1, 0), gnss=gnss)
    x = np.zeros(12)
    x[2] = 0.2
    out, _ = run_stage(suite, x, 10 * 5000)
    position = delivered(out, "gnss")[1]["position"]
    assert len(position) == 5000
    np.testing.assert_allclose(position.std(axis=0), 2.0, rtol=0.05)
    x[2] = 0.5
    out, _ = run_stage(suite, x, 100)
    assert not out["gnss"]["valid"].any()


def test_same_seed_same_samples():
    """The stage is reproducible from its seed."""
    dt = 0.01
    suite = build_suite(dt, 60.0, "xsens-mti-1", "waterlinked-a50", "bar30", "ahrs-magnetic", "usbl", "gnss")
    x = np.zeros(12)
    x[2], x[6] = 10.0, 1.0
    a, _ = run_stage(suite, x, 300, seed=5)
    b, _ = run_stage(suite, x, 300, seed=5)
    c, _ = run_stage(suite, x, 300, seed=6)
    assert a.tobytes() == b.tobytes() and a.tobytes() != c.tobytes()


# ---------------------------------------------------------------- schedules and bad inputs


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: make_dvl(3.0, 0.01, 0.01, 0.001, 0.1, 50.0), "dvl.rate_hz: 3 Hz does not fit"),
        (lambda: make_imu(150.0, 0.01, 1e-4, 0, 1, 0, 1e-3, 0, 1, 0), "imu.rate_hz: 150 Hz does not fit"),
        (lambda: make_imu(50.0, 0.01, 1e-4, 0, 1, 0, 1e-3, 0, 1, 0), "whole multiple of the loop rate 100 Hz"),
        (lambda: make_depth(7.0, 0.01, 300.0, 1e-4), "depth.rate_hz: 7 Hz"),
        (lambda: make_usbl(1.0, 0.01, (0, 0, 0), 0.01, 0.1, 0.123, 0, 0), "not a whole number of loop steps"),
        (lambda: make_usbl(1.0, 0.01, (0, 0, 0), 0.01, 0.1, 9.0, 0, 0), "more than 8 fixes in flight"),
        (lambda: make_dvl(5.0, 0.01, -0.01, 0.001, 0.1, 50.0), "dvl.noise_fraction must not be negative"),
        (lambda: make_dvl(5.0, 0.01, 0.01, 0.001, 10.0, 10.0), "the DVL has no range"),
        (lambda: make_heading(10.0, 0.01, -0.1, 0.0), "heading.noise must not be negative"),
    ],
)
def test_builders_refuse_schedules_that_do_not_fit_and_bad_values(build, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        build()


def test_every_rate_fits_the_built_in_loop_steps():
    """Every built-in preset builds for the missions' steps (0.01 s and 0.05 s)."""
    for dt in (0.01, 0.05):
        build_suite(dt, 100.0, "xsens-mti-1", "waterlinked-a50", "bar30", "ahrs-magnetic", "usbl", "gnss")
        build_suite(dt, 100.0, "kvh-1775", "nortek-dvl1000", "survey-pressure", "fog-gyrocompass", "usbl", "gnss")
        build_suite(dt, 100.0, "kvh-1775", "teledyne-whn600", "survey-pressure", "fog-gyrocompass")


def test_built_in_presets_carry_unit_and_source_and_convert_to_si():
    """Datasheet units are converted once: 0.012 deg/sqrt(h) = 0.012 pi / 180 / 60 rad/s/sqrt(Hz),
    120 ug/sqrt(Hz) = 120e-6 g0 m/s^2/sqrt(Hz), 30 bar = 3e6 / (1025 g0) m of seawater."""
    assert load_sensor("kvh-1775").values["gyro_noise_density"] == pytest.approx(0.012 * np.pi / 180 / 60)
    assert load_sensor("xsens-mti-1").values["accel_noise_density"] == pytest.approx(120e-6 * 9.80665)
    assert load_sensor("bar30").values["full_scale"] == pytest.approx(3e6 / (1025 * 9.80665))
    for name in builtin_sensors():
        preset = load_sensor(name)
        for p in preset.parameters.values():
            assert p.unit and p.source.strip()
    assert {load_sensor(n).vehicle for n in builtin_sensors("dvl")} == {"bluerov2-heavy", "remus100", "rexrov2"}


def _write(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


DVL_FILE = """name: bad
kind: dvl
parameters:
  rate: {value: 5, unit: Hz, source: datasheet}
  noise_fraction: {value: 0.2, unit: "%", source: datasheet}
  noise_floor: {value: 0.1, unit: cm/s, source: datasheet}
  min_altitude: {value: 0.5, unit: m, source: datasheet}
  max_altitude: {value: 90, unit: m, source: datasheet}
"""


@pytest.mark.parametrize(
    "old, new, field, problem",
    [
        ("value: 0.1, unit: cm/s", "value: -0.1, unit: cm/s", "parameters.noise_floor.value", "must not be negative"),
        ("value: 90, unit: m", "value: 0.5, unit: m", "parameters.max_altitude", "the DVL has no bottom-lock range"),
        ("max_altitude: {value: 90, unit: m, source: datasheet}\n", "", "parameters.max_altitude", "Field required"),
        ("{value: 5, unit: Hz, source: datasheet}", "{value: 5, unit: Hz}", "parameters.rate.source", "Field required"),
        (
            "{value: 5, unit: Hz, source: datasheet}",
            "{value: 5, unit: Hz, source: ' '}",
            "parameters.rate.source",
            "every value needs its source",
        ),
        ("unit: cm/s", "unit: knots", "parameters.noise_floor.unit", "unit must be one of m/s, cm/s, mm/s"),
        ("value: 5, unit: Hz", "value: 0, unit: Hz", "parameters.rate.value", "must be positive"),
        ("kind: dvl", "kind: sonar", "kind", "Input should be"),
        ("  rate:", "  ping_rate: {value: 5, unit: Hz, source: x}\n  rate:", "parameters.ping_rate", "unknown field"),
    ],
)
def test_bad_preset_files_name_the_file_and_field(tmp_path, old, new, field, problem):
    assert old in DVL_FILE
    path = _write(tmp_path, DVL_FILE.replace(old, new))
    with pytest.raises(InputError) as err:
        load_sensor(path)
    assert err.value.source == str(path)
    assert err.value.field == field
    assert problem in err.value.problem


def test_a_rate_that_does_not_fit_the_step_names_the_preset_file(tmp_path):
    path = _write(tmp_path, DVL_FILE.replace("value: 5, unit: Hz", "value: 3, unit: Hz"))
    with pytest.raises(InputError) as err:
        build_suite(0.01, 100.0, "xsens-mti-1", dvl=path)
    assert err.value.source == str(path) and err.value.field == "parameters.rate"
    assert "does not fit the loop step" in err.value.problem
    with pytest.raises(InputError, match="expected a imu preset|expected a dvl preset"):
        build_suite(0.01, 100.0, "xsens-mti-1", dvl="bar30")
