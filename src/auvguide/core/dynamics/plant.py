"""The plant derivative of the 6-DOF vehicle model (docs/model.md §2).

Current formulation: the state holds the absolute body velocity nu; the
hydrodynamic terms see nu_r = nu - nu_c, nu_c = [R^T v_c; 0]. With v_c constant
in {n} over a step (the Gauss-Markov current is advanced between steps and held
within one), d(R^T v_c)/dt = -omega x (R^T v_c), so

    M nu_dot = tau - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta) + M_A nu_c_dot

which is exact for a constant irrotational current (Fossen 2021, §8.1).
"""

from ..jit import kernel
from .current_seen import add_froude_krylov, current_seen_into
from .kinematics import attitude_trig_into, eta_dot_from_trig, rotation_from_trig
from .kinetics import hydro_forces_into


@kernel()
def plant_derivative(model, x, tau, v_c_n, ws, xdot):
    """xdot = [J(eta) nu; nu_dot] for state x = [eta, nu] under body force tau."""
    eta = x[:6]
    nu = x[6:]
    rot, trig = ws.rot, ws.trig
    attitude_trig_into(eta, trig)
    rotation_from_trig(trig, rot)
    eta_dot_from_trig(trig, rot, nu, xdot[:6])
    relative_velocity_into(rot, v_c_n, nu, ws)
    hydro_forces_into(model, trig, nu, ws.nu_r, ws.rhs)
    add_froude_krylov(-1.0, model.B, model.r_b, rot, v_c_n, ws.rhs)
    body_acceleration_into(model, tau, ws, xdot[6:])


@kernel(inline="always")
def relative_velocity_into(rot, v_c_n, nu, ws):
    """ws.nu_c, ws.nu_c_dot of the current, held or sampled (current_seen), and ws.nu_r = nu - nu_c."""
    nu_c, nu_r = ws.nu_c, ws.nu_r
    current_seen_into(rot, v_c_n, nu, nu_c, ws.nu_c_dot)
    for i in range(6):
        nu_r[i] = nu[i] - nu_c[i]


@kernel(inline="always")
def body_acceleration_into(model, tau, ws, nu_dot):
    """nu_dot = M^-1 (tau - f + M_A nu_c_dot), with the model forces f already in ws.rhs
    (overwritten) and the current's ws.nu_c_dot (relative_velocity_into)."""
    rhs, nu_c_dot = ws.rhs, ws.nu_c_dot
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
        nu_dot[i] = acc
