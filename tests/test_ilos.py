"""3-D integral LOS (core/guidance/ilos.py, docs/baselines.md §8).

On the kinematic vehicle of tests/test_alos.py (constant speed U through the water along its
heading and pitch, first-order attitude lags, a constant current v_c) the steady state on a
straight leg with tangent t moves along t: U d + v_c = s t, |d| = 1, so
s = t.v_c + sqrt((t.v_c)^2 - |v_c|^2 + U^2), d = (s t - v_c) / U, psi_ss = atan2(d_y, d_x),
theta_ss = -asin(d_z). With y_e = z_e = 0 the ILOS commands are pi_h - atan(kappa_h y_int /
Delta_h) and pi_v + atan(kappa_v z_int / Delta_v); the lags have no steady-state error, so the
integral states must settle at

    y_int* = Delta_h / kappa_h tan(pi_h - psi_ss),   z_int* = Delta_v / kappa_v tan(theta_ss - pi_v).

Then the same through the real loop: a mission in ``ilos`` mode under a constant current.
"""

import numpy as np
import pytest

from auvguide.batch import variant
from auvguide.core import rotation_matrix, wrap_angle
from auvguide.core.guidance import MODES, ilos
from auvguide.core.records import make_record
from auvguide.core.workspace import make_workspace
from auvguide.errors import InputError
from auvguide.missions import load_mission
from auvguide.sim import simulate

U = 1.5
T_PSI = 2.0
T_THETA = 1.5


def settings(delta_h=10.0, delta_v=10.0, kappa_h=0.3, kappa_v=0.3, radius=5.0):
    return make_record(
        ilos.ILOSSettings,
        alos_delta_h=delta_h,
        alos_delta_v=delta_v,
        alos_switch_radius=radius,
        ilos_kappa_h=kappa_h,
        ilos_kappa_v=kappa_v,
        surge_speed=U,
    )


def fly(g, waypoints, p0, psi0, theta0=0.0, v_c=(0.0, 0.0, 0.0), t_end=800.0, dt=0.1, planar=False):
    """Kinematic vehicle under ILOS; returns the outputs (n, OUT_SIZE). planar: pitch held at 0."""
    waypoints = np.asarray(waypoints, float)
    v_c = np.asarray(v_c, float)
    n = int(round(t_end / dt))
    x = np.zeros(12)
    x[:3] = p0
    x[4], x[5] = theta0, psi0
    gstate = np.zeros(ilos.GSTATE_SIZE)
    out, ws = np.zeros(ilos.OUT_SIZE), make_workspace()
    ilos.ilos_init(g, gstate, x, waypoints)
    outs = np.empty((n, ilos.OUT_SIZE))
    for k in range(n):
        psi, theta = x[5], x[4]
        p_dot = U * np.array([np.cos(psi) * np.cos(theta), np.sin(psi) * np.cos(theta), -np.sin(theta)]) + v_c
        x[6:9] = rotation_matrix(0.0, theta, psi).T @ p_dot
        ilos.ilos_step(g, gstate, waypoints, x, dt, ws, out)
        outs[k] = out
        x[:3] += dt * p_dot
        x[5] = wrap_angle(psi + dt * wrap_angle(out[ilos.PSI_D] - psi) / T_PSI)
        if not planar:
            x[4] = theta + dt * (out[ilos.THETA_D] - theta) / T_THETA
    return outs


def steady_attitude(start, end, v_c):
    """(psi_ss, theta_ss, pi_h, pi_v) of the leg start -> end under current v_c at speed U."""
    t = np.asarray(end, float) - start
    t /= np.linalg.norm(t)
    v_c = np.asarray(v_c, float)
    tv = t @ v_c
    s = tv + np.sqrt(tv * tv - v_c @ v_c + U * U)
    d = (s * t - v_c) / U
    return np.arctan2(d[1], d[0]), -np.arcsin(d[2]), np.arctan2(t[1], t[0]), np.arctan2(-t[2], np.hypot(t[0], t[1]))


def test_2d_integral_state_cancels_a_cross_track_current():
    start, end = np.array([0.0, 0.0, 10.0]), np.array([1500.0, 866.0, 10.0])  # horizontal, pi_h = 30 deg
    current = np.array([0.25, -0.3, 0.0])
    psi_ss, _, pi_h, _ = steady_attitude(start, end, current)
    g = settings(delta_h=12.0, kappa_h=0.4)
    outs = fly(g, [start, end], start, psi0=pi_h + 0.3, v_c=current, planar=True)
    final = outs[-1]
    expected = 12.0 / 0.4 * np.tan(wrap_angle(pi_h - psi_ss))
    assert abs(expected) > 5.0  # a real cross current: the state has somewhere to go
    assert final[ilos.LEG] == 1
    assert final[ilos.Y_INT_OUT] == pytest.approx(expected, rel=1e-3)
    assert abs(final[ilos.Y_E]) < 1e-3
    assert final[ilos.Z_INT_OUT] == 0.0 and final[ilos.Z_E] == 0.0
    # the sign, spelled out: the current pushes to port of this leg, so the vehicle heads to starboard of it
    assert wrap_angle(psi_ss - pi_h) > 0 and expected < 0


def test_3d_integral_states_cancel_a_current_across_and_under_the_leg():
    start, end = np.array([0.0, 0.0, 20.0]), np.array([1600.0, 600.0, 80.0])  # descending
    current = np.array([0.15, -0.35, 0.08])
    psi_ss, theta_ss, pi_h, pi_v = steady_attitude(start, end, current)
    g = settings(delta_h=10.0, delta_v=8.0, kappa_h=0.3, kappa_v=0.25)
    outs = fly(g, [start, end], start, psi0=pi_h + 0.4, v_c=current)
    final = outs[-1]
    assert final[ilos.LEG] == 1
    y_star = 10.0 / 0.3 * np.tan(wrap_angle(pi_h - psi_ss))
    z_star = 8.0 / 0.25 * np.tan(theta_ss - pi_v)
    assert abs(y_star) > 5.0 and abs(z_star) > 1.0
    assert final[ilos.Y_INT_OUT] == pytest.approx(y_star, rel=1e-3)
    assert final[ilos.Z_INT_OUT] == pytest.approx(z_star, rel=1e-3)
    assert abs(final[ilos.Y_E]) < 1e-3 and abs(final[ilos.Z_E]) < 1e-3


def test_without_current_the_integral_states_stay_small_and_the_errors_vanish():
    start, end = np.array([0.0, 0.0, 20.0]), np.array([1600.0, 600.0, 80.0])
    outs = fly(settings(), [start, end], start + np.array([0.0, 15.0, -5.0]), psi0=0.0, t_end=400.0)
    final = outs[-1]
    assert abs(final[ilos.Y_E]) < 1e-3 and abs(final[ilos.Z_E]) < 1e-3
    assert abs(final[ilos.Y_INT_OUT]) * 0.3 / 10.0 < 1e-3  # the commanded crab angle is zero
    assert abs(final[ilos.Z_INT_OUT]) * 0.3 / 10.0 < 1e-3


def test_command_rates_are_the_time_derivatives():
    start, end = np.array([0.0, 0.0, 20.0]), np.array([1600.0, 600.0, 80.0])
    dt = 0.01
    outs = fly(settings(), [start, end], start, psi0=0.2, v_c=(0.15, -0.35, 0.08), t_end=60.0, dt=dt)
    for angle, rate in ((ilos.PSI_D, ilos.PSI_D_DOT), (ilos.THETA_D, ilos.THETA_D_DOT)):
        fd = np.diff(outs[:, angle]) / dt
        mid = outs[:-1, rate]
        scale = np.max(np.abs(mid[10:]))
        assert scale > 1e-3
        assert np.max(np.abs(fd[10:] - mid[10:])) < 2e-3 * scale


def test_registered_as_a_path_mode():
    entry = MODES["ilos"]
    assert entry.trait("task") == "path" and "ilos" in entry.sections


ILOS_REFERENCE = {"mode": "ilos", "look_ahead_m": [20.0, 20.0], "switch_radius_m": 5.0}
STRAIGHT_LEG = {
    "waypoints_m": [[0.0, 0.0, 30.0], [2000.0, 0.0, 30.0]],
    "initial_state.position_m": [0.0, 0.0, 30.0],
    "initial_state.attitude_deg": [0.0, 0.0, 0.0],
    "initial_state.velocity_m_s": [1.5, 0.0, 0.0],
    "current": {"model": "constant", "speed_m_s": 0.3, "direction_deg": 90.0},
    "simulation.time_limit_s": 600.0,
}


@pytest.fixture(scope="module")
def runs():
    """The REMUS 100 (rudder and stern planes: it cannot push sideways, so it must crab) on one
    2 km leg north at 30 m depth, a constant 0.3 m/s current toward the east; ILOS and plain LOS."""
    base = load_mission("remus100-alos")
    ilos_run = simulate(
        variant(base, {**STRAIGHT_LEG, "reference": ILOS_REFERENCE, "ilos": {"integral_gain_m_s": [0.4, 0.4]}})
    )
    los_run = simulate(variant(base, {**STRAIGHT_LEG, "reference": {**ILOS_REFERENCE, "mode": "los"}}))
    return ilos_run, los_run


def column(result, name):
    return result.guidance[:, result.guidance_columns.index(name)]


def test_closed_loop_cancels_the_cross_current_that_plain_los_does_not(runs):
    """Through the real loop: under a steady cross current ILOS takes the cross-track error to zero
    where plain LOS keeps an offset, and the integral state settles where its commanded crab angle
    atan(kappa_h y_int / Delta_h) is the heading the vehicle holds off the leg."""
    ilos_run, los_run = runs
    late = slice(int(0.8 * len(ilos_run.t)), None)
    y_e, y_int, psi = column(ilos_run, "y_e_m"), column(ilos_run, "y_int_s"), ilos_run.x[:, 5]
    assert np.max(np.abs(y_e[late])) < 0.05
    assert abs(np.mean(column(los_run, "y_e_m")[late])) > 1.0
    crab = np.arctan(0.4 * y_int[-1] / 20.0)
    assert crab > 0.1  # the current pushes east, to starboard of a leg north: the vehicle heads to port
    assert crab == pytest.approx(-np.mean(psi[late]), abs=5e-3)
    assert np.std(y_int[late]) < 1e-2 * abs(y_int[-1])


def test_ilos_section_without_ilos_mode_is_refused():
    base = load_mission("remus100-alos")
    with pytest.raises(InputError, match="ilos"):
        variant(
            base,
            {**STRAIGHT_LEG, "reference": {**ILOS_REFERENCE, "mode": "los"}, "ilos": {"integral_gain_m_s": [0.4, 0.4]}},
        )
