"""The nonlinear PD (computed-torque) guidance law, DESIGN.md §3.

    a     = eta_d_ddot + K_d (eta_d_dot - eta_dot) + K_p (eta_d - eta) + K_i int(eta_d - eta)
    tau   = M J^-1 (a - J_dot nu) + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) - M_A nu_c_dot

which equals J^T (M_eta a + C_eta eta_dot + D_eta eta_dot + g_eta) (``earth_frame``),
and, with a perfect model, no current and K_i = 0, gives e_ddot + K_d e_dot + K_p e = 0
(the paper's eq. 23). The model is the controller's own (it may differ from the
plant); nu_r uses the current the controller is told of (zero by default).
"""

from collections import namedtuple

import numpy as np
from numba import njit

from .kinematics import jacobian_dot_into, jacobian_inverse_into, rotation_into, wrap_angle
from .kinetics import hydro_forces_into
from .plant import current_in_body_into
from .workspace import make_workspace

Gains = namedtuple("Gains", ["Kp", "Kd", "Ki", "integral_limit"])
Gains.__doc__ = """Per-axis gains on eta = [x, y, z, phi, theta, psi]: K_p = (alpha_2, alpha_4, ...),
K_d = (alpha_1, alpha_3, ...), K_i (1/s^3, 0 for the paper's PD), and the bound on each
component of the error integral (anti-windup), all shape (6,)."""


@njit(cache=True, nogil=True)
def tracking_error_into(eta, eta_d, e):
    """e = eta - eta_d (the paper's eq. 10), angle components wrapped to (-pi, pi]."""
    for i in range(3):
        e[i] = eta[i] - eta_d[i]
    for i in range(3, 6):
        e[i] = wrap_angle(eta[i] - eta_d[i])


@njit(cache=True, nogil=True)
def pd_acceleration_into(e, eta_dot, eta_d_dot, eta_d_ddot, integral, gains, a):
    """a = eta_d_ddot + K_d (eta_d_dot - eta_dot) - K_p e - K_i int(e) (the paper's eq. 16-22)."""
    for i in range(6):
        a[i] = (eta_d_ddot[i] + gains.Kd[i] * (eta_d_dot[i] - eta_dot[i])
                - gains.Kp[i] * e[i] - gains.Ki[i] * integral[i])


@njit(cache=True, nogil=True)
def computed_torque_into(model, eta, nu, a, v_c_n_known, ws, tau):
    """Body-frame law: tau = M J^-1 (a - J_dot nu) + f(nu, nu_r) - M_A nu_c_dot."""
    jinv, jdot, rot, nu_c, nu_c_dot, nu_r, tmp = (
        ws.jinv, ws.jdot, ws.rot, ws.nu_c, ws.nu_c_dot, ws.nu_r, ws.tmp6)
    jacobian_inverse_into(eta, jinv)
    jacobian_dot_into(eta, nu, jdot)
    # tmp = a - J_dot nu
    for i in range(6):
        acc = a[i]
        for j in range(6):
            acc -= jdot[i, j] * nu[j]
        tmp[i] = acc
    # nu_dot_desired = J^-1 tmp, stored in nu_r for the moment
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += jinv[i, j] * tmp[j]
        nu_r[i] = acc
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += model.M[i, j] * nu_r[j]
        tau[i] = acc
    rotation_into(eta[3], eta[4], eta[5], rot)
    current_in_body_into(rot, v_c_n_known, nu[3:], nu_c, nu_c_dot)
    for i in range(6):
        nu_r[i] = nu[i] - nu_c[i]
    hydro_forces_into(model, eta, nu, nu_r, tmp)
    for i in range(6):
        acc = tau[i] + tmp[i]
        for j in range(3):
            acc -= model.M_A[i, j] * nu_c_dot[j]
        tau[i] = acc


@njit(cache=True, nogil=True)
def computed_torque(model, eta, nu, a):
    """Body-frame law with no current known to the controller; returns tau (6)."""
    ws = make_workspace()
    tau = np.empty(6)
    computed_torque_into(model, eta, nu, a, np.zeros(3), ws, tau)
    return tau
