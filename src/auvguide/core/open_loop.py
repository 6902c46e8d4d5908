"""Open-loop RK4 runs: a vehicle under a prescribed body force tau(t)."""

import numpy as np
from .jit import kernel

from .kinematics import pitch_is_singular
from .plant import rk4_step
from .status import FINISHED, NON_FINITE, PITCH_SINGULAR


@kernel()
def run_open_loop(model, x0, tau_stages, v_c_n, dt, n_steps, record_every, t_out, x_out, ws):
    """Integrate n_steps of RK4 from x0.

    tau_stages has shape (n, 3, 6): tau at t, t + dt/2, t + dt for step k
    (n == 1: the same for every step). Every record_every-th state, the first
    included, goes to t_out / x_out; ws is a workspace.make_workspace() record.
    Returns (status, steps_done, n_recorded).
    """
    x = x0.copy()
    x_next = np.empty(12)
    n_rec = 0
    constant = tau_stages.shape[0] == 1
    for k in range(n_steps + 1):
        if k % record_every == 0:
            t_out[n_rec] = k * dt
            x_out[n_rec, :] = x
            n_rec += 1
        if k == n_steps:
            break
        if pitch_is_singular(x[4]):
            return PITCH_SINGULAR, k, n_rec
        rk4_step(model, x, tau_stages[0 if constant else k], v_c_n, dt, ws, x_next)
        for i in range(12):
            if not np.isfinite(x_next[i]):
                return NON_FINITE, k, n_rec
        x[:] = x_next
    return FINISHED, n_steps, n_rec
