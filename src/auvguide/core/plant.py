"""The plant derivative and one fixed RK4 step (DESIGN.md §2, §5).

Current formulation: the state holds the absolute body velocity nu; the
hydrodynamic terms see nu_r = nu - nu_c, nu_c = [R^T v_c; 0]. With v_c constant
in {n} over a step (the Gauss-Markov current is advanced between steps and held
within one), d(R^T v_c)/dt = -omega x (R^T v_c), so

    M nu_dot = tau - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta) + M_A nu_c_dot

which is exact for a constant irrotational current (Fossen 2021, §8.1).
"""

import numpy as np
from .jit import kernel

from .kinematics import attitude_trig_into, euler_rates_from_trig, rotation_from_trig
from .kinetics import hydro_forces_into


@kernel()
def current_in_body_into(rot, v_c_n, omega, nu_c, nu_c_dot):
    """nu_c = [R^T v_c; 0] and its derivative [-omega x R^T v_c; 0]."""
    for i in range(3):
        nu_c[i] = rot[0, i] * v_c_n[0] + rot[1, i] * v_c_n[1] + rot[2, i] * v_c_n[2]
        nu_c[3 + i] = 0.0
        nu_c_dot[3 + i] = 0.0
    p, q, r = omega[0], omega[1], omega[2]
    nu_c_dot[0] = -(q * nu_c[2] - r * nu_c[1])
    nu_c_dot[1] = -(r * nu_c[0] - p * nu_c[2])
    nu_c_dot[2] = -(p * nu_c[1] - q * nu_c[0])


@kernel()
def plant_derivative(model, x, tau, v_c_n, ws, xdot):
    """xdot = [J(eta) nu; nu_dot] for state x = [eta, nu] under body force tau."""
    eta = x[:6]
    nu = x[6:]
    rot, trig = ws.rot, ws.trig
    attitude_trig_into(eta, trig)
    rotation_from_trig(trig, rot)
    # eta_dot = J nu = [R v; T omega]
    for i in range(3):
        xdot[i] = rot[i, 0] * nu[0] + rot[i, 1] * nu[1] + rot[i, 2] * nu[2]
    euler_rates_from_trig(trig, nu[3:], xdot[3:6])
    # nu_dot = M^-1 (tau - f(nu, nu_r) + M_A nu_c_dot)
    nu_c, nu_c_dot, nu_r, rhs = ws.nu_c, ws.nu_c_dot, ws.nu_r, ws.rhs
    current_in_body_into(rot, v_c_n, nu[3:], nu_c, nu_c_dot)
    for i in range(6):
        nu_r[i] = nu[i] - nu_c[i]
    hydro_forces_into(model, trig, nu, nu_r, rhs)
    for i in range(6):
        acc = tau[i] - rhs[i]
        if model.has_added_mass:
            for j in range(3):
                acc += model.M_A[i, j] * nu_c_dot[j]
        rhs[i] = acc
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += model.M_inv[i, j] * rhs[j]
        xdot[6 + i] = acc


@kernel()
def rk4_step(model, x, tau_stages, v_c_n, dt, ws, x_next):
    """Classical RK4 over one step; tau_stages[0..2] is tau at t, t + dt/2, t + dt."""
    k1, k2, k3, k4, xs = ws.k1, ws.k2, ws.k3, ws.k4, ws.xs
    plant_derivative(model, x, tau_stages[0], v_c_n, ws, k1)
    for i in range(12):
        xs[i] = x[i] + 0.5 * dt * k1[i]
    plant_derivative(model, xs, tau_stages[1], v_c_n, ws, k2)
    for i in range(12):
        xs[i] = x[i] + 0.5 * dt * k2[i]
    plant_derivative(model, xs, tau_stages[1], v_c_n, ws, k3)
    for i in range(12):
        xs[i] = x[i] + dt * k3[i]
    plant_derivative(model, xs, tau_stages[2], v_c_n, ws, k4)
    for i in range(12):
        x_next[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@kernel()
def all_finite(x):
    """True when no component of x is NaN or infinite."""
    for i in range(x.shape[0]):
        if not np.isfinite(x[i]):
            return False
    return True
