"""3-D adaptive LOS (core/guidance/alos.py, docs/baselines.md §1) on a kinematic vehicle.

The vehicle moves at constant speed U through the water along its heading and pitch,
which follow the commands through first-order lags, and is carried by a constant current:

    p_dot = U [cos psi cos theta, sin psi cos theta, -sin theta] + v_c,
    psi_dot = wrap(psi_d - psi) / T_psi,   theta_dot = (theta_d - theta) / T_theta.

On a straight leg with tangent t the steady state moves along t, so U d + v_c = s t with
|d| = 1: s = t.v_c + sqrt((t.v_c)^2 - |v_c|^2 + U^2), d = (s t - v_c) / U. The guidance law
then needs psi = pi_h - beta, theta = pi_v + alpha: the crab angles beta = pi_h - psi_ss,
alpha = theta_ss - pi_v. ALOS must estimate them with zero track error; plain LOS must sit
where its LOS angle equals the crab angle, atan(y_e / Delta_h) = beta, atan(z_e / Delta_v) = alpha.
"""

import numpy as np
import pytest

from auvguide.core import rotation_matrix, wrap_angle
from auvguide.core.guidance import alos
from auvguide.core.records import make_record
from auvguide.core.workspace import make_workspace

U = 1.5
T_PSI = 2.0
T_THETA = 1.5
DT = 0.1


def settings(delta_h=10.0, delta_v=10.0, gamma_h=0.004, gamma_v=0.004, max_crab=0.6, radius=5.0):
    return make_record(
        alos.ALOSSettings,
        alos_delta_h=delta_h,
        alos_delta_v=delta_v,
        alos_gamma_h=gamma_h,
        alos_gamma_v=gamma_v,
        alos_max_crab=max_crab,
        alos_switch_radius=radius,
    )


def fly(g, waypoints, p0, psi0, theta0=0.0, v_c=(0.0, 0.0, 0.0), t_end=600.0, dt=DT):
    """Kinematic vehicle under ALOS; returns positions (n, 3), headings (n) and the outputs (n, OUT_SIZE)."""
    waypoints = np.asarray(waypoints, float)
    v_c = np.asarray(v_c, float)
    n = int(round(t_end / dt))
    x = np.zeros(12)
    x[:3] = p0
    x[4], x[5] = theta0, psi0
    gstate = np.zeros(alos.GSTATE_SIZE)
    out, ws = np.zeros(alos.OUT_SIZE), make_workspace()
    alos.alos_init(g, gstate, x, waypoints)
    ps, psis, outs = np.empty((n, 3)), np.empty(n), np.empty((n, alos.OUT_SIZE))
    for k in range(n):
        psi, theta = x[5], x[4]
        p_dot = U * np.array([np.cos(psi) * np.cos(theta), np.sin(psi) * np.cos(theta), -np.sin(theta)]) + v_c
        x[6:9] = rotation_matrix(0.0, theta, psi).T @ p_dot  # body velocity over ground
        alos.alos_step(g, gstate, waypoints, x, dt, ws, out)
        ps[k], psis[k], outs[k] = x[:3], psi, out
        x[:3] += dt * p_dot
        x[5] = wrap_angle(psi + dt * wrap_angle(out[alos.PSI_D] - psi) / T_PSI)
        x[4] = theta + dt * (out[alos.THETA_D] - theta) / T_THETA
    return ps, psis, outs


def steady_crab_angles(start, end, v_c):
    """(beta, alpha, pi_h, pi_v) the leg start -> end needs under current v_c at speed U."""
    t = np.asarray(end, float) - start
    t /= np.linalg.norm(t)
    v_c = np.asarray(v_c, float)
    tv = t @ v_c
    s = tv + np.sqrt(tv * tv - v_c @ v_c + U * U)
    d = (s * t - v_c) / U
    psi, theta = np.arctan2(d[1], d[0]), -np.arcsin(d[2])
    pi_h, pi_v = np.arctan2(t[1], t[0]), np.arctan2(-t[2], np.hypot(t[0], t[1]))
    return wrap_angle(pi_h - psi), theta - pi_v, pi_h, pi_v


LEG = (np.array([0.0, 0.0, 20.0]), np.array([1600.0, 600.0, 80.0]))  # descending, heading NNE-ish
CURRENT = np.array([0.15, -0.35, 0.08])  # across and under the leg


def test_alos_estimates_converge_to_the_crab_angles():
    start, end = LEG
    beta, alpha, pi_h, pi_v = steady_crab_angles(start, end, CURRENT)
    assert abs(beta) > 0.1 and abs(alpha) > 0.02  # a real cross and vertical current
    _, _, outs = fly(settings(), [start, end], start, psi0=pi_h + 0.4, v_c=CURRENT)
    final = outs[-1]
    assert final[alos.LEG] == 1  # still on the long leg
    assert final[alos.BETA_HAT_OUT] == pytest.approx(beta, abs=1e-3)
    assert final[alos.ALPHA_HAT_OUT] == pytest.approx(alpha, abs=1e-3)
    assert abs(final[alos.Y_E]) < 0.01 and abs(final[alos.Z_E]) < 0.01
    assert final[alos.PI_H] == pytest.approx(pi_h, abs=1e-12)
    assert final[alos.PI_V] == pytest.approx(pi_v, abs=1e-12)


def test_plain_los_keeps_the_predicted_offset():
    start, end = LEG
    beta, alpha, _, _ = steady_crab_angles(start, end, CURRENT)
    g = settings(delta_h=12.0, delta_v=8.0, gamma_h=0.0, gamma_v=0.0)
    _, _, outs = fly(g, [start, end], start, psi0=0.3, v_c=CURRENT)
    final = outs[-1]
    assert final[alos.BETA_HAT_OUT] == 0.0 and final[alos.ALPHA_HAT_OUT] == 0.0
    assert final[alos.Y_E] == pytest.approx(12.0 * np.tan(beta), rel=1e-3)
    assert final[alos.Z_E] == pytest.approx(8.0 * np.tan(alpha), rel=1e-3)
    # the sign, spelled out: the current pushes to port of this leg (beta < 0), the vehicle sits there
    assert beta < 0 and final[alos.Y_E] < 0


def test_estimates_stay_inside_the_projection_bound():
    start, end = LEG
    beta, _, pi_h, _ = steady_crab_angles(start, end, CURRENT)
    bound = 0.5 * abs(beta)
    _, _, outs = fly(settings(max_crab=bound), [start, end], start, psi0=pi_h, v_c=CURRENT, t_end=300.0)
    limit = bound + alos.PROJECTION_MARGIN
    assert np.max(np.abs(outs[:, alos.BETA_HAT_OUT])) <= limit + 1e-9
    assert np.max(np.abs(outs[:, alos.BETA_HAT_OUT])) > bound  # the bound was reached


@pytest.mark.slow
def test_command_rates_are_the_time_derivatives():
    start, end = LEG
    dt = 0.01
    _, _, outs = fly(settings(), [start, end], start, psi0=0.2, v_c=CURRENT, t_end=60.0, dt=dt)
    for angle, rate in ((alos.PSI_D, alos.PSI_D_DOT), (alos.THETA_D, alos.THETA_D_DOT)):
        fd = np.diff(outs[:, angle]) / dt  # forward difference of the Euler-stepped motion
        mid = outs[:-1, rate]
        scale = np.max(np.abs(mid[10:]))
        assert scale > 1e-3
        assert np.max(np.abs(fd[10:] - mid[10:])) < 2e-3 * scale


def _switch_steps(outs):
    return np.flatnonzero(outs[:, alos.SWITCHED] == 1.0)


UTURN = np.array([[0.0, 0.0, 10.0], [200.0, 0.0, 10.0], [200.0, 40.0, 10.0], [0.0, 40.0, 10.0]])


@pytest.mark.parametrize("radius", [5.0, 0.0])
def test_u_turn_switches_on_the_circle_or_on_passing_the_end(radius):
    ps, _, outs = fly(settings(gamma_h=0.0, gamma_v=0.0, radius=radius), UTURN, UTURN[0], psi0=0.0, t_end=400.0)
    steps = _switch_steps(outs)
    legs = outs[steps, alos.LEG]
    assert list(legs) == [1, 2, 3, 4]  # the degenerate first leg, then in order
    assert steps[0] == 0
    for k, leg in zip(steps[1:], legs[1:]):
        start, end = UTURN[int(leg) - 2], UTURN[int(leg) - 1]
        t = (end - start) / np.linalg.norm(end - start)
        length = np.linalg.norm(end - start)
        along = (ps[k] - start) @ t, (ps[k - 1] - start) @ t
        dist = np.linalg.norm(ps[k] - end), np.linalg.norm(ps[k - 1] - end)
        inside = dist[0] < radius <= dist[1]
        passed = along[0] >= length > along[1]
        assert inside or passed
        if radius == 0.0:
            assert passed
    # on the way back along y = 40 the cross-track error has died out
    back = outs[steps[3] - 1]
    assert abs(back[alos.Y_E]) < 0.05


def test_leg_shorter_than_the_look_ahead_is_passed():
    wps = np.array([[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [104.0, 3.0, 0.0], [200.0, 3.0, 0.0]])
    g = settings(delta_h=10.0, gamma_h=0.0, gamma_v=0.0, radius=1.0)
    assert np.linalg.norm(wps[2] - wps[1]) < g.alos_delta_h
    ps, psis, outs = fly(g, wps, wps[0], psi0=0.0, t_end=200.0)
    steps = _switch_steps(outs)
    assert list(outs[steps, alos.LEG]) == [1, 2, 3, 4]
    path_length = np.sum(np.linalg.norm(np.diff(wps, axis=0), axis=1))
    assert steps[-1] * DT < 1.1 * path_length / U  # no detour, no circling
    assert np.max(np.abs(np.unwrap(psis) - psis[0])) < np.pi / 2


def test_path_reference_layout():
    out = np.arange(alos.OUT_SIZE, dtype=float) + 1.0
    ref = np.full((3, 6), 7.0)
    alos.alos_path_reference_into(out, 1.25, ref)
    expected = np.zeros((3, 6))
    expected[0] = [1.25, 0.0, 0.0, 0.0, out[alos.THETA_D], out[alos.PSI_D]]
    expected[1, 4:] = out[alos.THETA_D_DOT], out[alos.PSI_D_DOT]
    assert np.array_equal(ref, expected)
