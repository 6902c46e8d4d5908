"""Unit-quaternion attitude: conversions, R(q), T(q), g from R, and the 13-state plants against the Euler ones."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from auvguide.core.dynamics.integrator import plant_step, quaternion_state_step, rk4_step
from auvguide.core.dynamics.kinematics import attitude_transform, pitch_is_singular, rotation_matrix
from auvguide.core.dynamics.kinetics import add_restoring_rotation, add_restoring_trig, rigid_body_mass
from auvguide.core.dynamics.quaternion import (
    euler_state_to_quaternion,
    euler_to_quaternion,
    quaternion_rates_into,
    quaternion_rotation,
    quaternion_state_to_euler,
    quaternion_to_euler,
    run_steps,
)
from auvguide.core.workspace import make_workspace
from auvguide.vehicles import load_vehicle

RNG = np.random.default_rng(7)
ANGLES = [(RNG.uniform(-np.pi, np.pi), RNG.uniform(-1.4, 1.4), RNG.uniform(-np.pi, np.pi)) for _ in range(20)]


@pytest.mark.parametrize("phi, theta, psi", ANGLES[:8])
def test_conversions_and_rotation(phi, theta, psi):
    q = euler_to_quaternion(phi, theta, psi)
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15) and q[0] >= 0
    np.testing.assert_allclose(quaternion_rotation(q), rotation_matrix(phi, theta, psi), atol=1e-14)
    # scipy's scalar-last quaternion of the same zyx rotation, up to sign
    ref = Rotation.from_euler("ZYX", [psi, theta, phi]).as_quat()
    ref = np.r_[ref[3], ref[:3]]
    np.testing.assert_allclose(q, ref * np.sign(ref[0]), atol=1e-14)
    np.testing.assert_allclose(quaternion_to_euler(q), (phi, theta, psi), atol=1e-12)


@pytest.mark.parametrize("phi, theta, psi", ANGLES[8:14])
def test_quaternion_rates_match_euler_rates(phi, theta, psi):
    """q_dot = T(q) omega is d/dt q(Theta(t)) with Theta_dot = T(Theta) omega (central difference)."""
    omega = RNG.normal(size=3)
    theta_dot = attitude_transform(phi, theta) @ omega
    h = 1e-6
    q_plus = euler_to_quaternion(*(np.array([phi, theta, psi]) + h * theta_dot))
    q_minus = euler_to_quaternion(*(np.array([phi, theta, psi]) - h * theta_dot))
    q_dot = np.empty(4)
    quaternion_rates_into(euler_to_quaternion(phi, theta, psi), omega, q_dot)
    np.testing.assert_allclose(q_dot, (q_plus - q_minus) / (2 * h), atol=1e-8)


@pytest.mark.parametrize("phi, theta, psi", ANGLES[14:])
def test_restoring_and_hydro_forces_from_rotation(paper_model, phi, theta, psi):
    """g from R(q) equals g(eta) of the Euler kernels (the other model forces are the same kernel)."""
    m = paper_model
    trig = np.array([np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)])
    rot = quaternion_rotation(euler_to_quaternion(phi, theta, psi))
    g_euler, g_rot = np.zeros(6), np.zeros(6)
    add_restoring_trig(trig, m.W, 0.9 * m.B, m.r_g, np.array([0.01, -0.02, 0.03]), g_euler)
    add_restoring_rotation(rot, m.W, 0.9 * m.B, m.r_g, np.array([0.01, -0.02, 0.03]), g_rot)
    np.testing.assert_allclose(g_rot, g_euler, rtol=1e-12, atol=1e-9)


def _rotations_12(X):
    return np.array([rotation_matrix(*x[3:6]) for x in X])


def _rotations_13(X):
    return np.array([quaternion_rotation(np.ascontiguousarray(x[3:7])) for x in X])


def _compare(X12, X13, tol):
    assert len(X12) == len(X13)
    np.testing.assert_allclose(X13[:, :3], X12[:, :3], rtol=0, atol=tol * max(1.0, np.abs(X12[:, :3]).max()))
    np.testing.assert_allclose(X13[:, 7:], X12[:, 6:], rtol=0, atol=tol)
    np.testing.assert_allclose(_rotations_13(X13), _rotations_12(X12), rtol=0, atol=tol)


@pytest.mark.slow
def test_paper_vehicle_euler_and_quaternion_agree_over_100_s(paper_model):
    """A 100 s manoeuvre in a current (theta within +-60 deg): the two plants agree to 1e-9."""
    x0 = np.r_[0, 0, 5, 0.1, -0.1, 0.3, 1.0, 0, 0, 0, 0, 0]
    tau = np.broadcast_to([100.0, 20.0, -10.0, 5.0, -30.0, 15.0], (3, 6)).copy()
    v_c = np.array([0.2, -0.1, 0.05])
    dt, n = 0.01, 10_000
    _, X12 = run_steps(rk4_step, paper_model, x0, tau, v_c, dt, n, make_workspace())
    _, X13 = run_steps(
        quaternion_state_step, paper_model, euler_state_to_quaternion(x0), tau, v_c, dt, n, make_workspace()
    )
    assert np.abs(X12[:, 4]).max() < np.deg2rad(60) and np.abs(X12[:, 5]).max() > 1.0  # it turns
    _compare(X12, X13, 1e-9)
    np.testing.assert_allclose(np.linalg.norm(X13[:, 3:7], axis=1), 1.0, atol=1e-14)


@pytest.mark.slow
def test_remus100_euler_and_quaternion_agree_over_100_s():
    """REMUS 100, rudder and stern planes deflected, in a current: the two plants agree to 1e-9."""
    p = load_vehicle("remus100").plant_record()
    x0 = np.r_[0, 0, 5, 0, 0, 0, 1.5, 0, 0, 0, 0, 0]
    u_act = np.array([np.deg2rad(8.0), np.deg2rad(-3.0), 1300.0])
    v_c = np.array([0.3, 0.2, 0.02])
    dt, n = 0.01, 10_000
    _, X12 = run_steps(plant_step, p, x0, u_act, v_c, dt, n, make_workspace())
    u_stages = np.tile(np.r_[u_act, 0.0, 0.0, 0.0], (3, 1))  # the input held at the three RK4 times
    _, X13 = run_steps(quaternion_state_step, p, euler_state_to_quaternion(x0), u_stages, v_c, dt, n, make_workspace())
    assert np.abs(X12[:, 5]).max() > 2.0  # a turn
    _compare(X12, X13, 1e-9)


def test_vertical_loop_through_90_deg_pitch(paper, paper_model, variant):
    """A nose-down pitch moment loops the paper vehicle (CG moved to the centreline) through
    theta = -90 deg, a motion in the vertical plane only.

    The Euler plant stops at the singularity; the quaternion plant runs through it. Away
    from it (|theta| < 75 deg, where the Euler RK4 is as accurate as the quaternion one) the
    two agree, before the vertical and, after it, for an Euler run restarted from the
    quaternion state (phi = psi = 180 deg: the nose now points south)."""
    r_g = np.array([0.0, 0.0, 0.1])
    model = variant(paper_model, M_RB=rigid_body_mass(paper.mass, r_g, paper.inertia), r_g=r_g)
    x0 = np.r_[0, 0, 10, 0, 0, 0, 1.0, 0, 0, 0, 0, 0]
    tau = np.broadcast_to([50.0, 0, 0, 0, -500.0, 0], (3, 6)).copy()
    dt, n = 0.01, 600
    _, X12 = run_steps(rk4_step, model, x0, tau, np.zeros(3), dt, n, make_workspace())
    assert len(X12) < n + 1 and pitch_is_singular(X12[-1, 4])  # stopped at the singularity
    _, X13 = run_steps(
        quaternion_state_step, model, euler_state_to_quaternion(x0), tau, np.zeros(3), dt, n, make_workspace()
    )
    assert np.all(np.isfinite(X13))
    rot = _rotations_13(X13)
    nose = rot[:, :, 0]  # body x-axis in {n}
    np.testing.assert_allclose(nose[:, 1], 0.0, atol=1e-12)  # stays in the north-down plane
    k_vertical = np.argmax(nose[:, 2])
    assert nose[k_vertical, 2] > np.sin(np.deg2rad(89.5))  # inside the band where the Euler plant stops
    assert nose[k_vertical - 10, 0] > 0.05 and nose[k_vertical + 10, 0] < -0.05  # through it
    elevation = np.arcsin(np.clip(nose[:, 2], -1, 1))
    steep = np.abs(elevation) > np.deg2rad(75.0)
    k_before = np.argmax(steep)
    assert k_before > 100
    _compare(X12[:k_before], X13[:k_before], 1e-9)
    k_after = k_vertical + np.argmax(~steep[k_vertical:])
    x_restart = quaternion_state_to_euler(X13[k_after])
    np.testing.assert_allclose(np.abs(x_restart[[3, 5]]), np.pi, atol=1e-9)
    m = np.argmax(steep[k_after:]) - 1  # until the next steep stretch
    assert m > 50
    _, X12b = run_steps(rk4_step, model, x_restart, tau, np.zeros(3), dt, m, make_workspace())
    _compare(X12b, X13[k_after : k_after + m + 1], 1e-9)
