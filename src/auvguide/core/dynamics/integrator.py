"""Fixed-step classical RK4 for the plant, and the finiteness check of its state (docs/model.md §6).

Attitude: the state x = [eta, nu] always carries zyx Euler angles, but a plant record with
``quaternion`` set integrates the attitude as a unit quaternion (Fossen 2021, §2.2.2): each
step converts the Euler angles to q, takes the RK4 step of the 13-state form
x_q = [p_n, q, nu] (``quaternion``), normalises q and reads the Euler angles back from R(q).
That is exactly the quaternion integration, not an approximation of it: the dynamics use only
R (and the body rates), and the round trip q -> (phi, theta, psi) -> q reproduces R(q) (q up
to sign, which the RK4 step of q_dot = T(q) omega, linear in q, carries through unchanged).
So the Euler angles are a read-out, and theta may pass +-90 deg, where the read-out of phi
and psi alone is degenerate (their round-off there is ~1e-16 / cos(theta)). The read-out's
phi and psi are unwrapped against the previous state's, so they stay continuous like the
Euler plant's. The Euler plant's T(Theta) is singular at theta = +-90 deg: the loop stops it
there (``kinematics.pitch_is_singular``, checked only when the loop runs the Euler form).
"""

import numpy as np
from numba import types
from numba.extending import overload

from ..jit import kernel
from .kinematics import wrap_angle
from .quaternion import euler_from_rotation, euler_to_quaternion_into, quaternion_rotation_into
from .rates import plant_quaternion_rate, plant_rate

STAGE_TIME = (0, 1, 1, 2)  # the input row of each RK4 stage: at t, t + dt/2, t + dt/2, t + dt


def input_into(inp, stage, x, n, ws, u):
    """The plant input u (6) at RK4 stage ``stage`` (0..3) and stage state x (n = 12: [eta, nu];
    n = 13: [p_n, q, nu]).

    inp is the input's provider, chosen by its type when the integrator compiles: a (6,) array
    is held over the step, a (3, 6) array holds the input at t, t + dt/2 and t + dt; other
    providers (``control.continuous``: the law at every stage) register their own overload."""


@overload(input_into, inline="always")
def _input_rows(inp, stage, x, n, ws, u):
    if isinstance(inp, types.Array) and inp.ndim == 1:  # one input held over the step

        def held(inp, stage, x, n, ws, u):
            for i in range(min(inp.shape[0], 6)):
                u[i] = inp[i]

        return held
    if isinstance(inp, types.Array) and inp.ndim == 2:

        def rows(inp, stage, x, n, ws, u):
            row = STAGE_TIME[stage]
            for i in range(min(inp.shape[1], 6)):
                u[i] = inp[row, i]

        return rows
    return None


def current_into(cur, stage, x, n, dt):
    """The current the plant sees at RK4 stage ``stage`` (0..3) and stage state x: a (3,) array is
    held over the step (returned as is); other providers (``environment.ocean``: the current
    at the stage's position and time) register their own overload (``current_seen``)."""


@overload(current_into, inline="always")
def _current_held(cur, stage, x, n, dt):
    if isinstance(cur, types.Array) and cur.ndim == 1:
        return lambda cur, stage, x, n, dt: cur
    return None


@kernel(inline="always")
def _state_rate(model, x, u, v_c_n, ws, xdot, n):
    """xdot of the 12-state Euler form or of the 13-state quaternion form (n, a constant)."""
    if n == 13:
        plant_quaternion_rate(model, x, u, v_c_n, ws, xdot)
    else:
        plant_rate(model, x, u, v_c_n, ws, xdot)


@kernel(inline="always")
def _rk4(model, x, inp, v_c_n, dt, ws, k1, k2, k3, k4, xs, x_next, n):
    """Classical RK4 of the n-state form (n is passed as a constant, so the loops unroll); the
    input of each stage from its provider (``input_into``)."""
    u = ws.u_stage
    input_into(inp, 0, x, n, ws, u)
    _state_rate(model, x, u, current_into(v_c_n, 0, x, n, dt), ws, k1, n)
    for i in range(n):
        xs[i] = x[i] + 0.5 * dt * k1[i]
    input_into(inp, 1, xs, n, ws, u)
    _state_rate(model, xs, u, current_into(v_c_n, 1, xs, n, dt), ws, k2, n)
    for i in range(n):
        xs[i] = x[i] + 0.5 * dt * k2[i]
    input_into(inp, 2, xs, n, ws, u)
    _state_rate(model, xs, u, current_into(v_c_n, 2, xs, n, dt), ws, k3, n)
    for i in range(n):
        xs[i] = x[i] + dt * k3[i]
    input_into(inp, 3, xs, n, ws, u)
    _state_rate(model, xs, u, current_into(v_c_n, 3, xs, n, dt), ws, k4, n)
    for i in range(n):
        x_next[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@kernel()
def rk4_step(model, x, inp, v_c_n, dt, ws, x_next):
    """Classical RK4 over one step of any plant (``rates``) in the Euler form; inp: the input's
    provider (``input_into``: e.g. a (3, 6) array of the input at t, t + dt/2, t + dt)."""
    _rk4(model, x, inp, v_c_n, dt, ws, ws.k1, ws.k2, ws.k3, ws.k4, ws.xs, x_next, 12)


@kernel()
def quaternion_state_step(model, x13, inp, v_c_n, dt, ws, x_next):
    """RK4 over one step of the 13-state quaternion form [p_n, q, nu], q renormalised after it."""
    _rk4(model, x13, inp, v_c_n, dt, ws, ws.qk1, ws.qk2, ws.qk3, ws.qk4, ws.qxs, x_next, 13)
    s = 1.0 / np.sqrt(x_next[3] ** 2 + x_next[4] ** 2 + x_next[5] ** 2 + x_next[6] ** 2)
    for i in range(3, 7):
        x_next[i] *= s


@kernel()
def quaternion_rk4_step(model, x, inp, v_c_n, dt, ws, x_next):
    """The same RK4 step with the attitude integrated as a unit quaternion (module docstring)."""
    qx, qn = ws.qx, ws.qx_next
    for i in range(3):
        qx[i] = x[i]
    euler_to_quaternion_into(x[3], x[4], x[5], qx[3:7])
    for i in range(6):
        qx[7 + i] = x[6 + i]
    quaternion_state_step(model, qx, inp, v_c_n, dt, ws, qn)
    quaternion_rotation_into(qn[3:7], ws.rot)
    phi, theta, psi = euler_from_rotation(ws.rot)
    for i in range(3):
        x_next[i] = qn[i]
    x_next[3] = x[3] + wrap_angle(phi - x[3])
    x_next[4] = theta
    x_next[5] = x[5] + wrap_angle(psi - x[5])
    for i in range(6):
        x_next[6 + i] = qn[7 + i]


@kernel()
def all_finite(x):
    """True when no component of x is NaN or infinite."""
    for i in range(x.shape[0]):
        if not np.isfinite(x[i]):
            return False
    return True


@kernel(inline="always")
def plant_step(model, x, inp, v_c_n, dt, ws, x_next):
    """One RK4 step with the plant input from its provider inp (``input_into``) and the current
    v_c_n held over the step, in the Euler or (``model.quaternion``) the quaternion form."""
    if model.quaternion:
        quaternion_rk4_step(model, x, inp, v_c_n, dt, ws, x_next)
    else:
        rk4_step(model, x, inp, v_c_n, dt, ws, x_next)


@kernel(inline="always")
def held_input_into(tau, ws):
    """The (3, 6) input rows of an input tau (6) held over the step (ws.tau_stages)."""
    for s in range(3):
        for i in range(min(tau.shape[0], 6)):
            ws.tau_stages[s, i] = tau[i]
    return ws.tau_stages
