"""The aided INS (docs/model.md §10.6) and its offline driver (§10.7): exactness without noise,
second-order convergence of the mechanisation, consistency (NEES, NIS) over a Monte Carlo,
latent fixes, DVL-aided dead-reckoning drift, and bad inputs."""

import dataclasses

import numpy as np
import pytest
from scipy.stats import chi2

from auvguide.core.dynamics.kinematics import jacobian, rotation_matrix
from auvguide.core.estimation.ins_ekf import N, make_filter
from auvguide.core.records import replace_record
from auvguide.core.sensors.depth import make_depth
from auvguide.core.sensors.dvl import make_dvl
from auvguide.core.sensors.heading import make_heading
from auvguide.core.sensors.imu import make_imu
from auvguide.core.sensors.position_fix import make_gnss, make_usbl
from auvguide.core.sensors.suite import make_suite
from auvguide.missions.loader import load_mission
from auvguide.navigation import body_acceleration, navigate, navigate_result
from auvguide.sensors import build_suite
from auvguide.sim import simulate

P0 = np.array([0.5, 0.5, 0.5])  # m
V0 = np.array([0.05, 0.05, 0.05])  # m/s
A0 = np.array([0.01, 0.01, 0.02])  # rad


def helix(dt, n, speed=1.5, sink=0.1, turn=0.05, z0=20.0):
    """A steady descending turn: constant nu = [U, 0, W, 0, 0, r], level, psi = r t; nu_dot = 0
    (so the IMU's rate and specific force are constant)."""
    t = np.arange(n) * dt
    x = np.zeros((n, 12))
    x[:, 0] = speed / turn * np.sin(turn * t)
    x[:, 1] = speed / turn * (1.0 - np.cos(turn * t))
    x[:, 2] = z0 + sink * t
    x[:, 5] = turn * t
    x[:, 6], x[:, 8], x[:, 11] = speed, sink, turn
    return t, x, np.zeros((n, 6))


def _nu(t):
    nu = np.array(
        [
            1.0 + 0.2 * np.sin(0.1 * t),
            0.1 * np.sin(0.2 * t),
            0.05 * np.cos(0.15 * t),
            0.05 * np.sin(0.3 * t),
            0.04 * np.cos(0.25 * t),
            0.03 + 0.02 * np.sin(0.05 * t),
        ]
    )
    nu_dot = np.array(
        [
            0.02 * np.cos(0.1 * t),
            0.02 * np.cos(0.2 * t),
            -0.0075 * np.sin(0.15 * t),
            0.015 * np.cos(0.3 * t),
            -0.01 * np.sin(0.25 * t),
            0.001 * np.cos(0.05 * t),
        ]
    )
    return nu, nu_dot


def manoeuvre(dt, n, sub=4, z0=20.0):
    """A rolling, pitching, turning run: nu(t) analytic (so nu_dot is exact), eta integrated by
    eta_dot = J(eta) nu with RK4 at dt / sub."""
    t = np.arange(n) * dt
    x, nu_dot = np.zeros((n, 12)), np.zeros((n, 6))
    eta = np.array([0.0, 0.0, z0, 0.0, 0.0, 0.0])
    h = dt / sub

    def rate(s, e):
        return jacobian(e) @ _nu(s)[0]

    for k in range(n):
        x[k, :6] = eta
        x[k, 6:], nu_dot[k] = _nu(t[k])
        for j in range(sub):
            s = t[k] + j * h
            k1 = rate(s, eta)
            k2 = rate(s + h / 2, eta + h / 2 * k1)
            k3 = rate(s + h / 2, eta + h / 2 * k2)
            k4 = rate(s + h, eta + h * k3)
            eta = eta + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return t, x, nu_dot


def suite(
    dt,
    noise=1.0,
    dvl=5.0,
    depth=10.0,
    heading=10.0,
    usbl=1.0,
    latency=0.5,
    usbl_noise=0.1,
    heading_bias=0.0,
    outliers=0.0,
    gnss=0.0,
    seabed_depth=60.0,
):
    """A MEMS-grade suite (MTi-1 densities and bias instabilities, no scale-factor error) with
    every noise scaled by `noise`."""
    k = noise
    return make_suite(
        dt,
        make_imu(100.0, dt, k * 1.22e-4, k * 4.85e-5, 300.0, 0.0, k * 1.18e-3, k * 2.94e-4, 300.0, 0.0),
        make_dvl(dvl, dt, k * 0.01, k * 0.001, 0.1, 80.0),
        make_depth(depth, dt, 300.0, k * 1e-4),
        make_heading(heading, dt, k * 0.01, heading_bias),
        make_usbl(usbl, dt, (0.0, 0.0, 0.0), k * 0.005, k * usbl_noise, latency, outliers, 10.0),
        make_gnss(gnss, dt, 2.0, 0.3),
        seabed_depth=seabed_depth,
    )


def noisy_filter(dt, **options):
    return make_filter(suite(dt, **options), P0, V0, A0)


def perturbed_start(x0, rng, p0=P0, v0=V0, a0=A0):
    """x0_hat with an initial error drawn from the filter's P0: p_hat = p - dp, v_hat = v - dv (NED),
    R_hat = R Exp(-dtheta)."""
    dp, dv, dth = rng.standard_normal(3) * p0, rng.standard_normal(3) * v0, rng.standard_normal(3) * a0
    rot = rotation_matrix(*x0[3:6])
    angle = np.linalg.norm(dth)
    axis = dth / angle
    skew = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    exp_minus = np.eye(3) - np.sin(angle) * skew + (1 - np.cos(angle)) * skew @ skew
    rot_hat = rot @ exp_minus
    x0_hat = x0.copy()
    x0_hat[:3] = x0[:3] - dp
    x0_hat[3] = np.arctan2(rot_hat[2, 1], rot_hat[2, 2])
    x0_hat[4] = -np.arcsin(rot_hat[2, 0])
    x0_hat[5] = np.arctan2(rot_hat[1, 0], rot_hat[0, 0])
    x0_hat[6:9] = rot_hat.T @ (rot @ x0[6:9] - dv)
    return x0_hat


def test_without_noise_the_filter_reproduces_the_truth_to_round_off():
    """With perfect sensors and a perfect start, the mechanisation is exact for a constant rate
    and specific force (the steady turn: every IMU output is the same), every innovation is
    zero, and the estimate equals the truth to round-off over 60 s (6000 steps, a 4.3 km/h
    turn through 172 deg), with the filter tuned for realistic noise."""
    dt = 0.01
    t, x, nu_dot = helix(dt, 6000)
    nav = navigate(t, x, suite(dt, noise=0.0), noisy_filter(dt), nu_dot=nu_dot)
    scale = np.max(np.abs(x), axis=0) + 1.0
    assert np.max(np.abs(nav.x_hat - x) / scale) < 1e-12
    assert np.max(np.abs(nav.error[:, 9:])) < 1e-14  # no bias is invented


@pytest.mark.slow
def test_mechanisation_converges_at_second_order():
    """Without noise on a rolling, pitching, turning run the only error left is the
    mechanisation's (the mean of two IMU outputs held over each step): halving dt divides the
    final error by about 4 (second order)."""
    errors = []
    for dt in (0.02, 0.01):
        n = int(round(40.0 / dt)) + 1
        t, x, nu_dot = manoeuvre(dt, n)
        sensors = suite(dt, noise=0.0, dvl=0.0, depth=0.0, heading=0.0, usbl=0.0)  # the INS alone
        nav = navigate(t, x, sensors, noisy_filter(dt), nu_dot=nu_dot)
        errors.append(np.linalg.norm(nav.error[-1, :3]))
    assert errors[1] < 5e-3  # m, after 40 s of the INS alone at dt = 0.01 s
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.15)


@pytest.mark.slow
def test_finite_difference_body_acceleration_is_second_order():
    """body_acceleration on the analytic run: central differences, error O(dt^2)."""
    errors = []
    for dt in (0.02, 0.01):
        t, x, nu_dot = manoeuvre(dt, int(round(20.0 / dt)))
        errors.append(np.max(np.abs(body_acceleration(t, x)[1:-1] - nu_dot[1:-1])))
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)


@pytest.mark.slow
def test_nees_within_the_chi_square_bounds_over_a_monte_carlo():
    """50 seeded runs of 30 s on the manoeuvre with the MEMS suite (DVL, depth, heading, USBL
    with latency), each from an initial error drawn from P0: the average NEES over the runs,
    at each whole second, of the 15 error states that are random here (the suite has no
    heading bias and no scale-factor errors), lies in the chi-square 95 % interval
    chi2(0.025 / 0.975, 15 x 50) / 50 at (about) 95 % of the instants, and so do the
    position, velocity and attitude blocks (3 states); the time-averaged ANEES is within
    the bounds of all the samples."""
    dt, runs = 0.01, 50
    t, x, nu_dot = manoeuvre(dt, 3001)
    sensors, filt = suite(dt), noisy_filter(dt)
    every = slice(100, None, 100)
    nees = []
    for seed in range(runs):
        x0_hat = perturbed_start(x[0], np.random.default_rng(10_000 + seed))
        nav = navigate(t, x, sensors, filt, seed=seed, nu_dot=nu_dot, x0_hat=x0_hat)
        nees.append(nav.nees[every])
    nees = np.array(nees)  # (runs, instants, 4)
    anees = nees.mean(axis=0)
    dims = nav.nees_dof[every][0]
    np.testing.assert_array_equal(dims, (3, 3, 3, N - 10))  # no heading bias, scale errors, current here
    for block, dim in enumerate(dims):
        lo, hi = chi2.ppf([0.025, 0.975], dim * runs) / runs
        inside = np.mean((anees[:, block] >= lo) & (anees[:, block] <= hi))
        assert inside >= 0.85, (block, inside, anees[:, block])
        assert lo <= anees[:, block].mean() <= hi


@pytest.mark.slow
def test_nis_of_every_aid_is_consistent():
    """NIS / dof averages 1 for each aid, and about 95 % of the NIS values lie in their
    chi-square 95 % interval (one 120 s run)."""
    dt = 0.01
    t, x, nu_dot = manoeuvre(dt, 12001)
    nav = navigate(t, x, suite(dt), noisy_filter(dt), seed=3, nu_dot=nu_dot)
    m = nav.metrics
    for aid, updates in (("depth", 1200), ("heading", 1200), ("dvl", 600), ("usbl", 120)):
        assert m[f"nis_{aid}_updates"] in (updates, updates + 1)
        spread = 4 * np.sqrt(2.0 / (3 if aid in ("dvl", "usbl") else 1) / updates)
        assert m[f"nis_{aid}_mean_per_dof"] == pytest.approx(1.0, abs=spread)
        assert m[f"nis_{aid}_inside_95"] == pytest.approx(0.95, abs=4 * np.sqrt(0.05 * 0.95 / updates))


@pytest.mark.slow
def test_a_latent_fix_is_applied_at_its_time_of_validity():
    """USBL fixes of 5 cm noise delivered 2 s late while the vehicle moves at about 1.2 m/s:
    used at their time of validity (from the estimate history) their NIS stays consistent and
    the position error stays at the fixes' level; were they taken as current, each would be
    about 2.4 m off (NIS in the thousands)."""
    dt = 0.01
    t, x, nu_dot = manoeuvre(dt, 6001)
    options = dict(latency=2.0, usbl=0.5, usbl_noise=0.05, dvl=0.0, heading=0.0)
    sensors = suite(dt, **options)
    sensors.usbl.range_fraction = 0.0
    filt = make_filter(sensors, P0, V0, A0)
    nav = navigate(t, x, sensors, filt, seed=2, nu_dot=nu_dot)
    assert nav.metrics["nis_usbl_mean_per_dof"] == pytest.approx(1.0, abs=0.5)
    late = t > 20.0
    assert np.sqrt(np.mean(np.sum(nav.error[late, :3] ** 2, axis=1))) < 0.2
    fixes = np.flatnonzero(nav.valid[:, 4])
    assert np.all(t[fixes[0]] >= 2.0)


@pytest.mark.slow
def test_usbl_outliers_are_gated():
    """With 20 % of the fixes hit by 10 m outliers the NIS gate rejects them and the position
    error stays at the ungated, outlier-free level."""
    dt = 0.01
    t, x, nu_dot = manoeuvre(dt, 6001)
    clean = navigate(t, x, suite(dt), noisy_filter(dt), seed=8, nu_dot=nu_dot)
    hit = suite(dt, outliers=0.2)
    nav = navigate(t, x, hit, make_filter(hit, P0, V0, A0), seed=8, nu_dot=nu_dot)
    ungated = navigate(t, x, hit, make_filter(hit, P0, V0, A0, usbl_gate=0.0), seed=8, nu_dot=nu_dot)
    assert nav.metrics["position_error_rms"] < 1.5 * clean.metrics["position_error_rms"]
    assert ungated.metrics["position_error_rms"] > 2.0 * nav.metrics["position_error_rms"]


@pytest.mark.slow
def test_dvl_aided_dead_reckoning_drift_is_of_the_datasheet_order():
    """A straight 1 km run at 1.5 m/s with the FOG IMU, the 600 kHz DVL and the FOG gyrocompass,
    no position fix, from an alignment whose heading error has the gyrocompass's accuracy,
    0.1 deg (the filter's P0). The heading sensor measures psi + b (b its constant bias, std
    0.1 deg), so the yaw error settles at the posterior std 0.1 deg / sqrt(2), and the cross-track
    drift per distance travelled is that angle (the DVL's white noise and the FOG's drift add
    little over 11 min): its RMS over 8 seeds is within a factor 2 of 0.1 deg / sqrt(2) =
    0.12 %, and below the datasheet sum 0.1 deg + 0.2 % = 0.37 % for every seed but one."""
    dt, speed, distance = 0.05, 1.5, 1000.0
    n = int(round(distance / speed / dt)) + 1
    t = np.arange(n) * dt
    x = np.zeros((n, 12))
    x[:, 0], x[:, 2], x[:, 6] = speed * t, 30.0, speed
    sensors = build_suite(dt, 80.0, "kvh-1775", "teledyne-whn600", "survey-pressure", "fog-gyrocompass")
    heading = np.radians(0.1)
    p0, v0, a0 = np.zeros(3), np.full(3, 0.01), np.array([0.001, 0.001, heading])
    filt = make_filter(sensors, p0, v0, a0)
    drifts = []
    for seed in range(8):
        x0_hat = perturbed_start(x[0], np.random.default_rng(500 + seed), p0, v0, a0)
        nav = navigate(t, x, sensors, filt, seed=seed, nu_dot=np.zeros((n, 6)), x0_hat=x0_hat)
        drifts.append(nav.metrics["drift_per_distance"])
    drifts = np.array(drifts)
    predicted = heading / np.sqrt(2.0)
    rms = np.sqrt(np.mean(drifts**2))
    assert predicted / 2 < rms < predicted * 2
    assert np.sum(drifts > heading + 0.002) <= 1


def test_bad_inputs():
    dt = 0.01
    t, x, nu_dot = helix(dt, 10)
    sensors = suite(dt)
    with pytest.raises(ValueError, match="p0_sigma must be 3 values"):
        make_filter(sensors, [-1.0, 0, 0], V0, A0)
    with pytest.raises(ValueError, match="sampled every dt = 0.01 s"):
        navigate(t * 2, x, sensors, noisy_filter(dt))
    with pytest.raises(ValueError, match="x must be"):
        navigate(t, x[:, :6], sensors, noisy_filter(dt))
    long = suite(dt, latency=0.0)
    long.usbl.latency, long.usbl.latency_steps = 20.0, 2000
    with pytest.raises(ValueError, match="more than the filter's history"):
        make_filter(long, P0, V0, A0)


def test_on_a_recorded_mission_the_mems_solution_is_consistent():
    """Case 1 flown by the closed loop, recorded at every step, and the BlueROV2-class suite
    (MTi-1, DVL A50, Bar30, magnetic heading, USBL with outliers) over it with nu_dot by finite
    differences (navigate_result): every aid's NIS per degree of freedom and the position,
    velocity and attitude NEES per state are about 1 (one run: within 35 %), the position error
    stays below a metre, and fixes gated as outliers are about the preset's 2 %."""
    mission = load_mission("case1")
    mission = dataclasses.replace(
        mission, stages=mission.stages._replace(loop=replace_record(mission.stages.loop, record_every=1))
    )
    result = simulate(mission)
    sensors = build_suite(result.dt, 60.0, "xsens-mti-1", "waterlinked-a50", "bar30", "ahrs-magnetic", "usbl")
    nav = navigate_result(result, sensors, make_filter(sensors, P0, V0, A0), seed=1)
    m = nav.metrics
    for aid in ("depth", "heading", "dvl", "usbl"):
        assert m[f"nis_{aid}_mean_per_dof"] == pytest.approx(1.0, abs=0.35), aid
    for block in ("position", "velocity", "attitude"):
        assert m[f"nees_{block}_mean"] / 3 == pytest.approx(1.0, abs=0.35), block
    assert m["position_error_max"] < 1.0
    delivered = int(nav.valid[:, 4].sum())
    assert delivered - m["nis_usbl_updates"] <= 0.02 * delivered + 4 * np.sqrt(0.02 * delivered)
