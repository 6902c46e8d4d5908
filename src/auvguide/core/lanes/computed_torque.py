"""The computed-torque law with its control stage (saturation, the integral with conditional
integration) on a block of vehicles, for the pose task (docs/scale.md).

The operations are those of ``control/computed_torque.py: computed_torque_law`` (POSE) and
``control/stage.py: _step``, in the same order; the pose error e is the scalar kernel's
(``kinematics.pose_error_into``, written into b.e by the loop before the call), so a lane
equals the scalar law but for sin and cos (``trig``), within round-off. The integral z lives
in b.z; ``reset`` zeroes one lane's at a waypoint's release.
"""

import numpy as np

from ..control.computed_torque import ComputedTorqueSettings
from ..control.tasks import POSE
from ..jit import kernel
from ..registry import Entry
from .block import WIDTH
from .fossen import model_forces, rotation
from .registry import LANE_LAWS
from .trig import sincos


@kernel(inline="always")
def _pd(b, i, lane, eta_dot):
    """a_i of one lane (computed_torque.pd_acceleration_into)."""
    return (
        b.ref[12 + i, lane]
        + b.Kd[i, lane] * (b.ref[6 + i, lane] - eta_dot)
        - b.Kp[i, lane] * b.e[i, lane]
        - b.Ki[i, lane] * b.z[i, lane]
    )


@kernel(inline="always")
def _axis(b, i, lane, nd, f, n0, n1, n2, dt_c, saturate, added):
    """Axis i of one lane: tau_i = (M nu_dot_d)_i + f_i - (M_A nu_c_dot)_i, then the stage's
    saturation and conditional integration (control/stage.py: _force, _step)."""
    t = 0.0
    for j in range(6):
        t += b.c_M[6 * i + j, lane] * nd[j]
    t = t + f
    if added is not None:
        t -= b.c_M_A[6 * i, lane] * n0
        t -= b.c_M_A[6 * i + 1, lane] * n1
        t -= b.c_M_A[6 * i + 2, lane] * n2
    was = b.sat[i, lane]
    limit_tau = b.tau_max[i, lane]
    clipped = saturate and abs(t) > limit_tau
    if clipped:
        t = limit_tau if t > 0.0 else -limit_tau
    b.tau_cmd[i, lane] = t
    b.sat[i, lane] = 1.0 if clipped else 0.0
    z = b.z[i, lane]
    limit = b.integral_limit[i, lane]
    if not clipped and was == 0.0:
        z = min(max(z + b.e[i, lane] * dt_c, -limit), limit)
    b.z[i, lane] = z
    b.sat[6 + i, lane] = 1.0 if abs(z) >= limit else 0.0


@kernel()
def step_lanes(b, dt_c, added, diagonal):
    """One control sample of every lane of b: b.tau_cmd and b.sat from b.x, b.ref, b.e, b.z,
    b.v_c and the sat flags of the last step (b.sat on entry); b.z advanced. added, diagonal:
    the controller model's flags (one value for the batch)."""
    for lane in range(WIDTH):
        feedforward = b.law_flags[1, lane] != 0.0
        phi, theta, psi = b.x[3, lane], b.x[4, lane], b.x[5, lane]
        u, v, w, p, q, r = b.x[6, lane], b.x[7, lane], b.x[8, lane], b.x[9, lane], b.x[10, lane], b.x[11, lane]
        sphi, cphi = sincos(phi)
        sth, cth = sincos(theta)
        spsi, cpsi = sincos(psi)
        R00, R01, R02, R10, R11, R12, R20, R21, R22 = rotation(cphi, sphi, cth, sth, cpsi, spsi)
        qs = q * sphi + r * cphi
        ed = (
            R00 * u + R01 * v + R02 * w,
            R10 * u + R11 * v + R12 * w,
            R20 * u + R21 * v + R22 * w,
            p + qs * sth / cth,
            q * cphi - r * sphi,
            qs / cth,
        )
        # a = eta_d_ddot + K_d (eta_d_dot - eta_dot) - K_p e - K_i int(e)  (pd_acceleration_into)
        a0 = _pd(b, 0, lane, ed[0])
        a1 = _pd(b, 1, lane, ed[1])
        a2 = _pd(b, 2, lane, ed[2])
        a3 = _pd(b, 3, lane, ed[3])
        a4 = _pd(b, 4, lane, ed[4])
        a5 = _pd(b, 5, lane, ed[5])
        # nu_dot_d = J^-1 (a - J_dot nu)  (desired_body_acceleration_into)
        l0 = R00 * a0 + R10 * a1 + R20 * a2
        l1 = R01 * a0 + R11 * a1 + R21 * a2
        l2 = R02 * a0 + R12 * a1 + R22 * a2
        x0, x1, x2 = q * w - r * v, r * u - p * w, p * v - q * u
        phi_dot, theta_dot = ed[3], ed[4]
        tth = sth / cth
        sec2 = 1.0 / (cth * cth)
        d0 = (cphi * tth * phi_dot + sphi * sec2 * theta_dot) * q + (
            -sphi * tth * phi_dot + cphi * sec2 * theta_dot
        ) * r
        d1 = -sphi * phi_dot * q - cphi * phi_dot * r
        d2 = ((cphi * phi_dot + sphi * tth * theta_dot) * q + (-sphi * phi_dot + cphi * tth * theta_dot) * r) / cth
        b0, b1, b2 = a3 - d0, a4 - d1, a5 - d2
        nd = (l0 - x0, l1 - x1, l2 - x2, b0 - sth * b2, cphi * b1 + cth * sphi * b2, -sphi * b1 + cth * cphi * b2)
        # tau = M nu_dot_d + f(nu, nu_r) - M_A nu_c_dot  (computed_torque_into)
        vk0 = b.v_c[0, lane] if feedforward else 0.0
        vk1 = b.v_c[1, lane] if feedforward else 0.0
        vk2 = b.v_c[2, lane] if feedforward else 0.0
        c0 = R00 * vk0 + R10 * vk1 + R20 * vk2
        c1 = R01 * vk0 + R11 * vk1 + R21 * vk2
        c2 = R02 * vk0 + R12 * vk1 + R22 * vk2
        n0, n1, n2 = -(q * c2 - r * c1), -(r * c0 - p * c2), -(p * c1 - q * c0)
        nr = (u - c0, v - c1, w - c2, p - 0.0, q - 0.0, r - 0.0)
        f = model_forces(
            b.c_M_RB,
            b.c_M_A,
            b.c_D_lin,
            b.c_D_quad,
            b.c_WB,
            b.c_r_g,
            b.c_r_b,
            lane,
            cphi,
            sphi,
            cth,
            sth,
            u,
            v,
            w,
            p,
            q,
            r,
            nr,
            added,
            diagonal,
        )
        saturate = b.law_flags[0, lane] != 0.0
        _axis(b, 0, lane, nd, f[0], n0, n1, n2, dt_c, saturate, added)
        _axis(b, 1, lane, nd, f[1], n0, n1, n2, dt_c, saturate, added)
        _axis(b, 2, lane, nd, f[2], n0, n1, n2, dt_c, saturate, added)
        _axis(b, 3, lane, nd, f[3], n0, n1, n2, dt_c, saturate, added)
        _axis(b, 4, lane, nd, f[4], n0, n1, n2, dt_c, saturate, added)
        _axis(b, 5, lane, nd, f[5], n0, n1, n2, dt_c, saturate, added)


@kernel(inline="always")
def reset_lane(b, lane):
    """A waypoint was released: lane's integral starts again from zero (control/stage.py: _reset)."""
    for i in range(6):
        b.z[i, lane] = 0.0


def pack(b, lane, c, model):
    """Write a ComputedTorqueSettings record c and the controller's VehicleModel into lane
    ``lane`` of block b."""
    for name in ("M", "M_RB", "M_A", "D_lin", "D_quad"):
        b["c_" + name][:, lane] = np.asarray(model[name]).reshape(36)
    b.c_WB[:, lane] = (model.W, model.B)
    b.c_r_g[:, lane] = model.r_g
    b.c_r_b[:, lane] = model.r_b
    for name in ("Kp", "Kd", "Ki", "tau_max", "integral_limit"):
        b[name][:, lane] = c[name]
    b.law_flags[:, lane] = (float(c.saturate), float(c.feedforward_current))


def ready(c, model):
    """True when the record runs in lanes (the pose task); the batch's shared flags otherwise
    come from ``batch_flags``."""
    return int(c.task) == POSE


def batch_flags(c, model):
    """What one batch shares: the controller model's (has_added_mass, diagonal_damping), True or None."""
    return (True if model.has_added_mass else None), (True if model.diagonal_damping else None)


ENTRY = LANE_LAWS.register(
    Entry(
        name="computed_torque",
        summary="the computed-torque law and its control stage on the pose task, in SIMD lanes",
        dtype=ComputedTorqueSettings,
        kernels={"step": step_lanes, "pack": pack, "reset": reset_lane},
        traits={"ready": ready, "flags": batch_flags},
    ),
    builtin=True,
)
