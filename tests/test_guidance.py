"""Reference eta_d(t): LOS angles, angle wrapping, the trapezoidal leg profile, smooth mode
(docs/model.md §1, §4.1). NED: z down, so a waypoint below the vehicle (dz > 0) is nose down
(theta_d < 0)."""

import itertools
import math

import numpy as np
import pytest

from auvguide.core import wrap_angle
from auvguide.core.dynamics.kinematics import pose_error_into
from auvguide.core.guidance.los import los_angles
from auvguide.core.guidance.reference import trapezoid_profile
from auvguide.sim import simulate
from conftest import full_rate

HOLD = 1.0
MAX_PITCH = np.deg2rad(80.0)


def los(p, wp, theta_prev=0.123, psi_prev=-0.456, hold=HOLD, max_pitch=MAX_PITCH):
    return los_angles(np.asarray(p, float), np.asarray(wp, float), hold, max_pitch, theta_prev, psi_prev)


# ----------------------------------------------------------------------------- LOS geometry


@pytest.mark.parametrize("sx, sy, sz", list(itertools.product((1, -1), repeat=3)))
def test_los_angles_in_every_octant(sx, sy, sz):
    p = np.array([10.0, -20.0, 30.0])
    d = np.array([3.0 * sx, 4.0 * sy, 2.0 * sz])
    theta, psi = los(p, p + d)
    assert psi == pytest.approx(math.atan2(d[1], d[0]), abs=1e-12)
    assert theta == pytest.approx(-math.atan2(d[2], 5.0), abs=1e-12)
    # signs, spelled out: the quadrant of psi follows (dx, dy); a waypoint below is nose down
    assert (0 < psi < math.pi / 2) == (sx > 0 and sy > 0)
    assert (psi > math.pi / 2) == (sx < 0 and sy > 0)
    assert (psi < -math.pi / 2) == (sx < 0 and sy < 0)
    assert (-math.pi / 2 < psi < 0) == (sx > 0 and sy < 0)
    assert (theta < 0) == (sz > 0)


def test_los_angles_known_values():
    # north-east and 45 deg down along the horizontal diagonal
    theta, psi = los([0, 0, 0], [10, 10, 10 * math.sqrt(2)])
    assert psi == pytest.approx(math.pi / 4)
    assert theta == pytest.approx(-math.pi / 4)
    # due east, level
    theta, psi = los([0, 0, 0], [0, 7, 0])
    assert (theta, psi) == (pytest.approx(0.0), pytest.approx(math.pi / 2))
    # due south, above (climb, nose up) at 30 deg
    theta, psi = los([0, 0, 0], [-math.sqrt(3), 0, -1.0])
    assert psi == pytest.approx(math.pi)
    assert theta == pytest.approx(math.pi / 6)


def test_los_yaw_either_side_of_south():
    """Just west or east of due south the LOS yaw is near +pi or near -pi; both are fine, the
    yaw error is wrapped: a vehicle at 179 deg steering to -179 deg has 2 deg to turn."""
    _, psi_a = los([0, 0, 0], [-10.0, 1e-3, 0.0])
    _, psi_b = los([0, 0, 0], [-10.0, -1e-3, 0.0])
    assert psi_a == pytest.approx(math.pi, abs=1e-3) and psi_a < math.pi
    assert psi_b == pytest.approx(-math.pi, abs=1e-3) and psi_b > -math.pi
    assert abs(wrap_angle(psi_a - psi_b)) < 1e-3


def test_yaw_error_wraps_across_pi():
    e = np.empty(6)
    eta = np.array([1.0, 2.0, 3.0, 0.0, 0.0, np.deg2rad(179.0)])
    eta_d = np.array([1.0, 2.0, 3.0, 0.0, 0.0, np.deg2rad(-179.0)])
    pose_error_into(eta, eta_d, e)
    # e = eta - eta_d = 358 deg, i.e. -2 deg: turn +2 deg (through 180) to reach -179 deg
    assert e[5] == pytest.approx(np.deg2rad(-2.0), abs=1e-12)
    pose_error_into(eta_d, eta, e)
    assert e[5] == pytest.approx(np.deg2rad(2.0), abs=1e-12)
    # all three angles wrap, positions do not
    eta = np.array([400.0, 0.0, 0.0, np.deg2rad(170.0), np.deg2rad(-175.0), np.deg2rad(-90.0)])
    eta_d = np.array([-400.0, 0.0, 0.0, np.deg2rad(-170.0), np.deg2rad(175.0), np.deg2rad(270.0)])
    pose_error_into(eta, eta_d, e)
    np.testing.assert_allclose(e, [800.0, 0, 0, np.deg2rad(-20.0), np.deg2rad(10.0), 0.0], atol=1e-12)


def test_wrap_angle_is_smallest_signed_angle():
    for a in np.linspace(-20.0, 20.0, 4001):
        w = wrap_angle(a)
        assert -math.pi < w <= math.pi
        k = (a - w) / (2 * math.pi)
        assert k == pytest.approx(round(k), abs=1e-9)
    assert wrap_angle(math.pi) == math.pi
    assert wrap_angle(-math.pi) == math.pi
    assert wrap_angle(3 * math.pi) == pytest.approx(math.pi)


def test_los_held_inside_hold_radius():
    theta_prev, psi_prev = 0.2, -2.5
    # 3-D distance below the hold radius: both angles held
    theta, psi = los([5, 5, 5], [5.3, 5.4, 5.2], theta_prev, psi_prev)
    assert (theta, psi) == (theta_prev, psi_prev)
    # horizontally inside, vertically far: yaw held (undefined), pitch from the LOS (bounded)
    theta, psi = los([5, 5, 5], [5.3, 5.4, 25.0], theta_prev, psi_prev)
    assert psi == psi_prev
    assert theta == pytest.approx(max(-math.atan2(20.0, 0.5), -MAX_PITCH))
    # just outside: nothing held
    theta, psi = los([0, 0, 0], [1.01, 0.0, 0.0], theta_prev, psi_prev)
    assert (theta, psi) == (pytest.approx(0.0), pytest.approx(0.0))


@pytest.mark.parametrize("dz, sign", [(50.0, -1.0), (-50.0, 1.0)])
def test_pitch_bounded_straight_below_and_above(dz, sign):
    for max_pitch_deg in (80.0, 60.0):
        mp = np.deg2rad(max_pitch_deg)
        theta, _ = los([0, 0, 0], [0, 0, dz], max_pitch=mp)
        assert theta == pytest.approx(sign * mp, abs=1e-15)
        # steep but not vertical, beyond the bound: clipped too
        theta, _ = los([0, 0, 0], [2.0, 0, dz], max_pitch=mp)
        assert theta == pytest.approx(sign * mp, abs=1e-15)


# ----------------------------------------------------------------------------- trapezoid profile


def profile(length, v_max, a_max, t):
    out = np.array([trapezoid_profile(length, v_max, a_max, ti) for ti in t], dtype=float)
    return out[:, 0], out[:, 1], out[:, 2], out[:, 3].astype(bool)


# (length m, v_max m/s, a_max m/s^2): long legs (cruise phase) and short ones (triangular)
LEGS = [(280.0, 1.5, 0.1), (42.4, 1.5, 0.1), (30.0, 2.0, 0.5), (15.0, 1.5, 0.1), (0.5, 1.5, 0.1)]


@pytest.mark.slow
@pytest.mark.parametrize("length, v_max, a_max", LEGS)
def test_trapezoid_consistent_bounded_ends_at_rest(length, v_max, a_max):
    short = length < v_max**2 / a_max
    v_peak = math.sqrt(length * a_max) if short else v_max
    t_total = 2 * v_peak / a_max + (0.0 if short else (length - v_max**2 / a_max) / v_max)
    h = 1e-3
    t = np.arange(0.0, t_total + 5.0, h)
    s, s_dot, s_ddot, arrived = profile(length, v_max, a_max, t)

    # limits
    assert s_dot.max() <= v_max * (1 + 1e-12)
    assert np.abs(s_ddot).max() <= a_max * (1 + 1e-12)
    assert s_dot.min() >= 0.0
    assert np.all(np.diff(s) >= -1e-12)
    assert s.max() <= length * (1 + 1e-12)
    assert s_dot.max() == pytest.approx(v_peak, rel=1e-3)
    if short:  # triangular: never cruises, the peak is below the cruise speed
        assert v_peak < v_max
        assert not np.any((s_ddot == 0.0) & (t > 0) & (t < t_total - h))

    # consistency: s_dot is the derivative of s, s_ddot the derivative of s_dot
    np.testing.assert_allclose(np.gradient(s, h)[1:-1], s_dot[1:-1], atol=a_max * h)
    smooth = np.ones_like(t, dtype=bool)
    for t_switch in (v_peak / a_max, t_total - v_peak / a_max, t_total):  # s_ddot jumps there
        smooth &= np.abs(t - t_switch) > 2 * h
    smooth[[0, -1]] = False
    assert np.abs(np.gradient(s_dot, h) - s_ddot)[smooth].max() < 1e-9
    # integrating the acceleration gives the speed, integrating the speed gives the arc
    v_int = np.concatenate([[0.0], np.cumsum(0.5 * (s_ddot[1:] + s_ddot[:-1]) * h)])
    s_int = np.concatenate([[0.0], np.cumsum(0.5 * (s_dot[1:] + s_dot[:-1]) * h)])
    assert np.abs(v_int - s_dot).max() < 2 * a_max * h
    assert np.abs(s_int - s).max() < 2 * v_peak * h

    # arrival: at rest, exactly at the leg's end, flagged only then
    end = t >= t_total + 1e-9
    assert np.all(s[end] == length)
    assert np.all(s_dot[end] == 0.0) and np.all(s_ddot[end] == 0.0)
    assert np.all(arrived[end])
    assert not np.any(arrived[t < t_total - 1e-9])
    s_end, v_end, a_end, done = trapezoid_profile(length, v_max, a_max, t_total + 1e-6)
    assert (s_end, v_end, a_end, done) == (length, 0.0, 0.0, True)


def test_trapezoid_before_start_and_empty_leg():
    assert trapezoid_profile(10.0, 1.5, 0.1, -1.0)[:3] == (0.0, 0.0, 0.0)
    assert not trapezoid_profile(10.0, 1.5, 0.1, -1.0)[3]
    assert trapezoid_profile(0.0, 1.5, 0.1, 3.0) == (0.0, 0.0, 0.0, True)


# ----------------------------------------------------------------------------- smooth mode


@pytest.fixture(scope="module")
def case1_smooth():
    return simulate(full_rate("case1-smooth"))


def test_smooth_reference_is_continuous_and_speed_bounded(case1_smooth):
    r = case1_smooth
    ref = r.settings["reference"]
    v_max, a_max = ref["cruise_speed_m_s"], ref["max_acceleration_m_s2"]
    dt = np.diff(r.t)
    assert np.allclose(dt, r.dt)
    assert np.all(np.isfinite(r.eta_d))

    # position: a secant slope never exceeds the bound (mean value theorem)
    speed = np.linalg.norm(np.diff(r.eta_d[:, :3], axis=0), axis=1) / r.dt
    assert speed.max() <= v_max * (1 + 1e-9) + 1e-9
    assert speed.max() == pytest.approx(v_max, rel=1e-6)  # and it does cruise
    accel = np.linalg.norm(np.diff(r.eta_d[:, :3], 2, axis=0), axis=1) / r.dt**2
    assert accel.max() <= a_max * (1 + 1e-6) + 1e-6

    # the position reference starts at the vehicle and comes to rest on every waypoint
    np.testing.assert_allclose(r.eta_d[0, :3], r.x[0, :3], atol=1e-12)
    for wp in r.waypoints:
        assert np.linalg.norm(r.eta_d[:, :3] - wp, axis=1).min() < 1e-9

    # attitude: roll 0, pitch and yaw filtered (continuous, bounded rate, no jumps at +-pi)
    assert np.all(r.eta_d[:, 3] == 0.0)
    rates = np.abs(np.vectorize(wrap_angle)(np.diff(r.eta_d[:, 4:], axis=0))) / r.dt
    omega = ref["attitude_bandwidth_rad_s"]
    # a critically damped 2nd-order filter following a step of at most pi peaks at pi omega / e
    assert rates.max() <= math.pi * omega / math.e * 1.05
    assert np.abs(r.eta_d[:, 4]).max() <= np.deg2rad(ref["max_pitch_deg"]) + 1e-9


def test_paper_mode_reference_steps_to_waypoints():
    """Paper mode for contrast: eta_d is always the active waypoint, and jumps between them."""
    r = simulate("case1")
    # always exactly the active waypoint (Case 1 visits (20, 20, 30) twice: compare by index)
    np.testing.assert_array_equal(r.eta_d[:, :3], r.waypoints[r.active])
    assert np.all(np.diff(r.active) >= 0)
    jumps = np.linalg.norm(np.diff(r.eta_d[:, :3], axis=0), axis=1)
    assert np.count_nonzero(jumps) == len(np.unique(r.active)) - 1
