"""Unit-quaternion attitude: kinematics and 13-state plants without the theta = +-90 deg singularity.

q = [eta, eps1, eps2, eps3], eta the real part, |q| = 1 (Fossen 2021, §2.2.2, eq. 2.72 ff.):

    R(q) = I + 2 eta S(eps) + 2 S(eps)^2,      q_dot = T(q) omega,
    T(q) = 1/2 [-eps^T; eta I + S(eps)]

State x = [p_n (3), q (4), nu (6)] (13): NED position, attitude, body velocity as in the Euler
state [eta, nu]. Kinetics are those of the Euler plants; only g(eta) changes form: it is
taken from R(q) (kinetics.add_restoring_rotation). The RK4 steps renormalise q after every
step (the integrator does not keep |q| = 1 by itself).
"""

import numpy as np

from ..jit import kernel
from .current_seen import add_froude_krylov
from .kinematics import pitch_is_singular, rotate
from .kinetics import add_restoring_rotation, motion_forces_into
from .plant import body_acceleration_into, relative_velocity_into
from .remus100 import remus100_nu_dot_into


@kernel(inline="always")
def euler_to_quaternion_into(phi, theta, psi, q):
    """q (4) of the zyx Euler angles: the product q_z(psi) q_y(theta) q_x(phi) of the elementary rotations, eta >= 0."""
    cf, sf = np.cos(0.5 * phi), np.sin(0.5 * phi)
    ct, st = np.cos(0.5 * theta), np.sin(0.5 * theta)
    cp, sp = np.cos(0.5 * psi), np.sin(0.5 * psi)
    q[0] = cp * ct * cf + sp * st * sf
    q[1] = cp * ct * sf - sp * st * cf
    q[2] = cp * st * cf + sp * ct * sf
    q[3] = sp * ct * cf - cp * st * sf
    if q[0] < 0.0:
        for i in range(4):
            q[i] = -q[i]


@kernel()
def euler_to_quaternion(phi, theta, psi):
    """q of the zyx Euler angles (euler_to_quaternion_into)."""
    q = np.empty(4)
    euler_to_quaternion_into(phi, theta, psi, q)
    return q


@kernel(inline="always")
def quaternion_rotation_into(q, out):
    """R(q) = I + 2 eta S(eps) + 2 S(eps)^2, {b} to {n} (Fossen 2021, eq. 2.72)."""
    e, x, y, z = q[0], q[1], q[2], q[3]
    out[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    out[0, 1] = 2.0 * (x * y - z * e)
    out[0, 2] = 2.0 * (x * z + y * e)
    out[1, 0] = 2.0 * (x * y + z * e)
    out[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    out[1, 2] = 2.0 * (y * z - x * e)
    out[2, 0] = 2.0 * (x * z - y * e)
    out[2, 1] = 2.0 * (y * z + x * e)
    out[2, 2] = 1.0 - 2.0 * (x * x + y * y)


@kernel()
def quaternion_rotation(q):
    """R(q), 3x3."""
    out = np.empty((3, 3))
    quaternion_rotation_into(q, out)
    return out


@kernel(inline="always")
def euler_from_rotation(rot):
    """(phi, theta, psi) of R: phi = atan2(R32, R33), theta = atan2(-R31, sqrt(R11^2 + R21^2))
    (= -asin(R31), well conditioned near +-90 deg), psi = atan2(R21, R11)."""
    return (
        np.arctan2(rot[2, 1], rot[2, 2]),
        np.arctan2(-rot[2, 0], np.sqrt(rot[0, 0] ** 2 + rot[1, 0] ** 2)),
        np.arctan2(rot[1, 0], rot[0, 0]),
    )


@kernel()
def quaternion_to_euler(q):
    """(phi, theta, psi) of q, from R(q) (euler_from_rotation)."""
    return euler_from_rotation(quaternion_rotation(q))


@kernel(inline="always")
def quaternion_rates_into(q, omega, out):
    """q_dot = T(q) omega, T(q) = 1/2 [-eps^T; eta I + S(eps)] (Fossen 2021, §2.2.2)."""
    e, x, y, z = q[0], q[1], q[2], q[3]
    p, r_q, r = omega[0], omega[1], omega[2]
    out[0] = 0.5 * (-x * p - y * r_q - z * r)
    out[1] = 0.5 * (e * p - z * r_q + y * r)
    out[2] = 0.5 * (z * p + e * r_q - x * r)
    out[3] = 0.5 * (-y * p + x * r_q + e * r)


@kernel(inline="always")
def _position_attitude_rates(x, rot, xdot):
    """xdot[0:7] = [R nu_1, T(q) omega]; rot = R(q) is written first."""
    quaternion_rotation_into(x[3:7], rot)
    xdot[0], xdot[1], xdot[2] = rotate(rot, x[7], x[8], x[9])
    quaternion_rates_into(x[3:7], x[10:13], xdot[3:7])


@kernel()
def plant_quaternion_derivative(model, x, tau, v_c_n, ws, xdot):
    """xdot (13) of the generic VehicleModel plant (plant.plant_derivative) in quaternion form."""
    rot = ws.rot
    _position_attitude_rates(x, rot, xdot)
    nu = x[7:]
    relative_velocity_into(rot, v_c_n, nu, ws)
    motion_forces_into(model, nu, ws.nu_r, ws.rhs)
    add_restoring_rotation(rot, model.W, model.B, model.r_g, model.r_b, ws.rhs)  # g from R
    add_froude_krylov(-1.0, model.B, model.r_b, rot, v_c_n, ws.rhs)
    body_acceleration_into(model, tau, ws, xdot[7:])


@kernel()
def remus100_quaternion_derivative(p, x, u_act, v_c_n, ws, xdot):
    """xdot (13) of the REMUS 100 (remus100.remus100_derivative_into) in quaternion form."""
    _position_attitude_rates(x, ws.rot, xdot)
    remus100_nu_dot_into(p, ws.rot, x[7:], u_act, v_c_n, ws, xdot[7:])


def euler_state_to_quaternion(x12):
    """[eta, nu] (12) -> [p_n, q, nu] (13)."""
    x12 = np.asarray(x12, dtype=float)
    return np.concatenate([x12[:3], euler_to_quaternion(*x12[3:6]), x12[6:]])


def quaternion_state_to_euler(x13):
    """[p_n, q, nu] (13) -> [eta, nu] (12), Euler angles from R(q)."""
    x13 = np.asarray(x13, dtype=float)
    return np.concatenate([x13[:3], quaternion_to_euler(np.ascontiguousarray(x13[3:7])), x13[7:]])


def run_steps(step, params, x0, u, v_c_n, dt, n_steps, ws):
    """States of n_steps calls of step(params, x, u, v_c_n, dt, ws, x_next) from x0, held input u.

    For the tests and small studies of either plant (12-state Euler or 13-state quaternion
    steps). Returns (t, X) with X[0] = x0; a 12-state run stops early at the first state
    with theta within 1 deg of +-90 deg (kinematics.pitch_is_singular), its last row.
    """
    x = np.array(x0, dtype=float)
    u = np.asarray(u, dtype=float)
    v_c_n = np.asarray(v_c_n, dtype=float)
    out = [x.copy()]
    x_next = np.empty_like(x)
    for _ in range(n_steps):
        if x.shape[0] == 12 and pitch_is_singular(x[4]):
            break
        step(params, x, u, v_c_n, dt, ws, x_next)
        x[:] = x_next
        out.append(x.copy())
    X = np.array(out)
    return np.arange(len(X)) * dt, X
