"""The recording stage: one sample of the time series every ``record_every`` steps.

A Record holds, preallocated by the caller: t (n), x (n, 12), eta_d, e, tau, tau_eta (n, 6),
v_c (n, 3), the active waypoint index (n, int64), the actuator model's columns (n, k), the
guidance mode's columns (n, k_g) (their names: the entries' ``columns``) and the navigation's
columns (n, k_n; none on the truth; written by ``core/navigation.py: navigation_record``). eta_d is the
reference of the last control sample (held); e is the law's error at the recorded step
against it; tau is the body force the plant's input produces (``rates.plant_input_force``:
the input itself for a body-force plant) and tau_eta = J^-T tau = [R tau_lin; T^-T tau_ang]
the same force in the earth-fixed frame of the paper's eq. 13.
"""

from collections import namedtuple

import numpy as np

from .control.stage import control_error
from .dynamics.kinematics import attitude_trig_into, inverse_attitude_transpose, rotate, rotation_from_trig
from .dynamics.rates import plant_input_force
from .guidance.stage import guidance_columns_into
from .jit import kernel

Record = namedtuple(
    "Record", ["t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active", "actuators", "guidance", "navigation"]
)
Record.__doc__ = __doc__

__all__ = ["Record", "empty_record", "record_sample"]


@kernel()
def empty_record(n, n_actuator_columns, n_guidance_columns, n_navigation_columns=0):
    """A Record of n samples (n may be 0 when nothing is recorded)."""
    return Record(
        np.empty(n),
        np.empty((n, 12)),
        np.empty((n, 6)),
        np.empty((n, 6)),
        np.empty((n, 6)),
        np.empty((n, 6)),
        np.empty((n, 3)),
        np.empty(n, np.int64),
        np.empty((n, n_actuator_columns)),
        np.empty((n, n_guidance_columns)),
        np.empty((n, n_navigation_columns)),
    )


@kernel(inline="always")
def record_sample(rec, n, t, x, ref, u, v_c, active, s, cstate, gstate, actuator_out, ws):
    """Store sample n at time t: the state, the held reference, the law's error, the body force
    of the plant input u, the current, the active waypoint and the stages' columns."""
    rec.t[n] = t
    for i in range(12):
        rec.x[n, i] = x[i]
    for i in range(6):
        rec.eta_d[n, i] = ref[0, i]
    control_error(s.control, cstate, x, ref, ws, rec.e[n])
    plant_input_force(s.plant, x, u, v_c, ws, rec.tau[n])
    tau = rec.tau[n]
    for j in range(rec.actuators.shape[1]):
        rec.actuators[n, j] = actuator_out[j]
    guidance_columns_into(s.guidance, gstate, rec.guidance[n])
    attitude_trig_into(x[:6], ws.trig)
    rotation_from_trig(ws.trig, ws.rot)
    row = rec.tau_eta[n]
    row[0], row[1], row[2] = rotate(ws.rot, tau[0], tau[1], tau[2])
    row[3], row[4], row[5] = inverse_attitude_transpose(ws.trig, tau[3], tau[4], tau[5])
    for i in range(3):
        rec.v_c[n, i] = v_c[i]
    rec.active[n] = active
