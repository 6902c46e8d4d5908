"""The closed loop: guidance, the law, the current and the RK4 plant, one kernel.

Per plant step k (t = k dt):
 1. waypoint logic: the active waypoint is *hit* the first time ||p - p_wp|| < R;
    the next one becomes active then (smooth mode: once the reference has also
    arrived at it); the integral of the law is reset on each switch;
 2. every ``control_every`` steps: reference, law, optional saturation; the body
    force is then held (zero-order hold) until the next control sample. With
    ``continuous`` the law is evaluated at every RK4 stage instead (validation);
 3. record every ``record_every``-th step (0: none), stop when done or diverged;
 4. one RK4 step, then the current is advanced by dt (held within the step).
"""

from collections import namedtuple

import numpy as np
from numba import njit

from .current import advance_current, current_velocity_into, init_current
from .guidance import SMOOTH, init_reference, leg_arrived, start_leg, update_reference, REF_STATE_SIZE
from .kinematics import eta_dot_into, jacobian_inverse_into, pitch_is_singular
from .law import computed_torque_into, pd_acceleration_into, tracking_error_into
from .plant import plant_derivative, rk4_step
from .status import FINISHED, NON_FINITE, PITCH_SINGULAR, TIME_LIMIT
from .workspace import make_workspace

LoopSettings = namedtuple(
    "LoopSettings",
    ["dt", "n_steps_max", "control_every", "continuous", "record_every",
     "saturate", "tau_max", "feedforward_current", "stop_when_done"],
)

Record = namedtuple("Record", ["t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active"])
Record.__doc__ = """Recorded series, preallocated by the caller: t (n), x (n, 12), eta_d, e, tau,
tau_eta (n, 6), v_c (n, 3), active waypoint index (n, int64)."""

Outcome = namedtuple("Outcome", ["hit_time", "closest", "saturated_steps", "totals", "progress"])
Outcome.__doc__ = """Filled by the run: hit_time, closest (n_waypoints), saturated_steps (6, int64),
totals (2): [control effort integral of ||tau|| dt (N s), max ||e_p|| when a waypoint is
released (m)], progress (1, int64): steps done so far, updated as the run goes."""


@njit(cache=True, nogil=True)
def empty_record(n):
    """A Record of n samples (n may be 0 when nothing is recorded)."""
    return Record(np.empty(n), np.empty((n, 12)), np.empty((n, 6)), np.empty((n, 6)),
                  np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 3)), np.empty(n, np.int64))


@njit(cache=True, nogil=True)
def _law(ctrl, gains, loop, x, eta_d, eta_d_dot, eta_d_ddot, integral, v_c, wsc, sat, tau):
    """tau from the law at state x, saturated when asked (sat[i] = 1 where clipped)."""
    eta = x[:6]
    nu = x[6:]
    eta_dot_into(eta, nu, wsc.xs[:6])
    tracking_error_into(eta, eta_d, wsc.e)
    pd_acceleration_into(wsc.e, wsc.xs[:6], eta_d_dot, eta_d_ddot, integral, gains, wsc.a)
    known = wsc.xs[6:9]
    for i in range(3):
        known[i] = v_c[i] if loop.feedforward_current else 0.0
    computed_torque_into(ctrl, eta, nu, wsc.a, known, wsc, tau)
    for i in range(6):
        sat[i] = 0
        if loop.saturate and abs(tau[i]) > loop.tau_max[i]:
            tau[i] = loop.tau_max[i] if tau[i] > 0.0 else -loop.tau_max[i]
            sat[i] = 1


@njit(cache=True, nogil=True)
def _rk4_continuous(plant, ctrl, gains, loop, x, eta_d, eta_d_dot, eta_d_ddot, integral,
                    v_c, ws, wsc, sat, tau_stage, x_next):
    """One RK4 step with the law evaluated at every stage (no zero-order hold)."""
    dt = loop.dt
    ks = (ws.k1, ws.k2, ws.k3, ws.k4)
    weights = (0.5, 0.5, 1.0)
    xs = ws.xs
    xs[:] = x
    for stage in range(4):
        _law(ctrl, gains, loop, xs, eta_d, eta_d_dot, eta_d_ddot, integral, v_c, wsc, sat, tau_stage)
        plant_derivative(plant, xs, tau_stage, v_c, ws, ks[stage])
        if stage < 3:
            for i in range(12):
                xs[i] = x[i] + weights[stage] * dt * ks[stage][i]
    for i in range(12):
        x_next[i] = x[i] + dt / 6.0 * (ws.k1[i] + 2.0 * ws.k2[i] + 2.0 * ws.k3[i] + ws.k4[i])


@njit(cache=True, nogil=True)
def _record(rec, n, t, x, eta_d, e, tau, v_c, active, jinv):
    """Store one sample; tau_eta = J^-T tau."""
    rec.t[n] = t
    rec.x[n, :] = x
    rec.eta_d[n, :] = eta_d
    rec.e[n, :] = e
    rec.tau[n, :] = tau
    jacobian_inverse_into(x[:6], jinv)
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += jinv[j, i] * tau[j]
        rec.tau_eta[n, i] = acc
    rec.v_c[n, :] = v_c
    rec.active[n] = active


@njit(cache=True, nogil=True)
def run_closed_loop(plant, ctrl, gains, guide, waypoints, current, rng, loop, x0, rec, out):
    """Run one mission. Returns (status, steps_done, samples_recorded)."""
    ws = make_workspace()
    wsc = make_workspace()
    x = x0.copy()
    x_next = np.empty(12)
    eta_d = np.zeros(6)
    eta_d_dot = np.zeros(6)
    eta_d_ddot = np.zeros(6)
    e = np.zeros(6)
    integral = np.zeros(6)
    tau = np.zeros(6)
    tau_stage = np.zeros(6)
    sat = np.zeros(6, np.int64)
    ref = np.zeros(REF_STATE_SIZE)
    cur = np.zeros(3)
    v_c = np.zeros(3)
    n_wp = waypoints.shape[0]
    dt = loop.dt
    dt_c = dt * loop.control_every

    out.hit_time[:] = np.nan
    out.closest[:] = np.inf
    out.saturated_steps[:] = 0
    out.totals[:] = 0.0
    init_reference(ref, x0, waypoints[0])
    init_current(current, cur)
    current_velocity_into(cur, v_c)

    active = 0
    n_rec = 0
    status = TIME_LIMIT
    k = 0
    while True:
        t = k * dt
        # 1. waypoint logic
        while active < n_wp:
            wp = waypoints[active]
            d = np.sqrt((x[0] - wp[0]) ** 2 + (x[1] - wp[1]) ** 2 + (x[2] - wp[2]) ** 2)
            if d < out.closest[active]:
                out.closest[active] = d
            if d < guide.acceptance_radius and np.isnan(out.hit_time[active]):
                out.hit_time[active] = t
            if np.isnan(out.hit_time[active]):
                break
            if guide.mode == SMOOTH and not leg_arrived(guide, ref, t):
                break
            out.totals[1] = max(out.totals[1], d)
            active += 1
            integral[:] = 0.0
            if active < n_wp:
                start_leg(ref, waypoints[active - 1], waypoints[active], t)
        done = active >= n_wp
        target = waypoints[min(active, n_wp - 1)]
        # 2. control sample
        if k % loop.control_every == 0:
            update_reference(guide, ref, x[:3], target, t, dt_c, eta_d, eta_d_dot, eta_d_ddot)
            _law(ctrl, gains, loop, x, eta_d, eta_d_dot, eta_d_ddot, integral, v_c, wsc, sat, tau)
            tracking_error_into(x[:6], eta_d, e)
            for i in range(6):
                integral[i] = min(max(integral[i] + e[i] * dt_c, -gains.integral_limit[i]),
                                  gains.integral_limit[i])
        # 3. record, stop
        if loop.record_every > 0 and k % loop.record_every == 0:
            _record(rec, n_rec, t, x, eta_d, e, tau, v_c, min(active, n_wp - 1), ws.jinv)
            n_rec += 1
        if done and loop.stop_when_done:
            status = FINISHED
            break
        if k >= loop.n_steps_max:
            status = FINISHED if done else TIME_LIMIT
            break
        if pitch_is_singular(x[4]):
            status = PITCH_SINGULAR
            break
        # 4. plant step
        if loop.continuous:
            _rk4_continuous(plant, ctrl, gains, loop, x, eta_d, eta_d_dot, eta_d_ddot, integral,
                            v_c, ws, wsc, sat, tau_stage, x_next)
        else:
            for s in range(3):
                ws.tau_stages[s, :] = tau
            rk4_step(plant, x, ws.tau_stages, v_c, dt, ws, x_next)
        norm = 0.0
        for i in range(6):
            norm += tau[i] * tau[i]
            out.saturated_steps[i] += sat[i]
        out.totals[0] += np.sqrt(norm) * dt
        finite = True
        for i in range(12):
            if not np.isfinite(x_next[i]):
                finite = False
        if not finite:
            status = NON_FINITE
            break
        x[:] = x_next
        advance_current(current, cur, dt, rng)
        current_velocity_into(cur, v_c)
        k += 1
        if (k & 4095) == 0:
            out.progress[0] = k
    out.progress[0] = k
    return status, k, n_rec
