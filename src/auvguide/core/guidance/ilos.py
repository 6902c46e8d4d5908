"""3-D integral line-of-sight (ILOS) path following along straight legs (docs/baselines.md §8).

Børhaug, Pavlov & Pettersen (2008), "Integral LOS control for path following of underactuated
marine surface vessels in the presence of constant ocean currents", IEEE CDC; in 3-D for
AUVs (a horizontal and a vertical integral LOS) Caharija, Pettersen, Gravdahl & Børhaug
(2012), "Path following of underactuated autonomous underwater vehicles in the presence of
ocean currents", IEEE CDC, and Caharija et al. (2016), IEEE Trans. Control Syst. Technol.
24(5); the horizontal law is MSS ``GNC/ILOSpsi.m``. On the active leg (azimuth pi_h,
elevation pi_v, track errors x_e, y_e, z_e as in ``alos``; y_e > 0 starboard, z_e > 0 below)

    psi_d   = pi_h - atan((y_e + kappa_h y_int) / Delta_h)
    theta_d = pi_v + atan((z_e + kappa_v z_int) / Delta_v)

    y_int_dot = Delta_h y_e / (Delta_h^2 + (y_e + kappa_h y_int)^2)
    z_int_dot = Delta_v z_e / (Delta_v^2 + (z_e + kappa_v z_int)^2)

(kappa in m/s, the integral states in s; forward Euler over dt, the commands use the states
before the update). The integrator's rate falls as |kappa y_int| grows, which limits wind-up.
At a steady state on the leg y_e = z_e = 0, so the commands are pi_h - atan(kappa_h y_int /
Delta_h) and pi_v + atan(kappa_v z_int / Delta_v): the integral states settle where the
commanded heading and pitch are the ones whose motion through the water, plus the current,
runs along the leg (tests/test_ilos.py). Leg switching and the zero-length legs are ALOS's
(``alos._switch``); the integral states are kept across a switch.
"""

import numpy as np

from ...fields import PositiveFloat, Strict
from ..dynamics.kinematics import attitude_trig_into, rotate, rotation_from_trig, wrap_angle
from ..jit import kernel
from ..records import make_record
from ..registry import Entry
from . import alos
from .stage import MODES
from .waypoints import switch_to_leg

FIELDS = [
    ("alos_delta_h", "f8"),
    ("alos_delta_v", "f8"),
    ("alos_switch_radius", "f8"),
    ("ilos_kappa_h", "f8"),
    ("ilos_kappa_v", "f8"),
    ("surge_speed", "f8"),
]
"""Settings: the leg geometry's fields shared with ALOS (look-ahead distances Delta_h, Delta_v,
radius of the circle of acceptance, m; ``alos._switch`` reads them), the integral gains
kappa_h, kappa_v (m/s) and the desired surge speed (m/s)."""
ILOSSettings = np.dtype(FIELDS)

# guidance state (float64 array of GSTATE_SIZE)
ACTIVE = 0  # index of the active waypoint; n_wp once past the last
START = 1  # 3: start of the active leg
Y_INT = 4
Z_INT = 5
GSTATE_SIZE = 6

# output (float64 array of OUT_SIZE), written by ilos_step
THETA_D = 0
PSI_D = 1
THETA_D_DOT = 2  # time derivatives of the commands along the motion (within a leg)
PSI_D_DOT = 3
X_E = 4
Y_E = 5
Z_E = 6
Y_INT_OUT = 7
Z_INT_OUT = 8
LEG = 9  # the active waypoint index after this step's switching (float)
SWITCHED = 10
OUT_SIZE = 11

ILOSState = np.dtype([("filter", "f8", (GSTATE_SIZE,)), ("out", "f8", (OUT_SIZE,))])
"""The guidance state (active leg, integral states) and the output of its last step."""

COLUMNS = ["x_e_m", "y_e_m", "z_e_m", "y_int_s", "z_int_s"]
"""The recorded columns: the track errors of the active leg and the two integral states."""


@kernel()
def ilos_init(g, gstate, x0, waypoints):
    """Guidance state at t = 0: first leg from x0[:3] to waypoints[0], integral states 0."""
    gstate[ACTIVE] = 0.0
    for i in range(3):
        gstate[START + i] = x0[i]
    gstate[Y_INT] = 0.0
    gstate[Z_INT] = 0.0


@kernel()
def ilos_step(g, gstate, waypoints, x, dt, ws, out):
    """The ILOS commands and errors for state x on the active leg, then the switch (in force
    from the next step, as in ``alos.alos_step``); the integral states advance by dt.

    The command rates are the derivatives of the commands along the motion,
    d/dt atan(s / Delta) = Delta s_dot / (Delta^2 + s^2) with s = y_e + kappa y_int."""
    n_wp = waypoints.shape[0]
    start = gstate[START : START + 3]
    active, skipped = alos._switch(g, start, waypoints, x, int(gstate[ACTIVE]), n_wp, True)
    end = waypoints[min(active, n_wp - 1)]
    pi_h, pi_v, _, x_e, y_e, z_e = alos._leg_errors(start, end, x)
    active, switched = alos._switch(g, start, waypoints, x, active, n_wp, False)
    gstate[ACTIVE] = active

    y_int, z_int = gstate[Y_INT], gstate[Z_INT]
    dh, dv = g.alos_delta_h, g.alos_delta_v
    s_h = y_e + g.ilos_kappa_h * y_int
    s_v = z_e + g.ilos_kappa_v * z_int
    out[PSI_D] = wrap_angle(pi_h - np.arctan(s_h / dh))
    out[THETA_D] = pi_v + np.arctan(s_v / dv)
    y_int_rate = dh * y_e / (dh * dh + s_h * s_h)
    z_int_rate = dv * z_e / (dv * dv + s_v * s_v)

    attitude_trig_into(x, ws.trig)
    rotation_from_trig(ws.trig, ws.rot)
    vn, ve, vd = rotate(ws.rot, x[6], x[7], x[8])
    ch, sh, cv, sv = np.cos(pi_h), np.sin(pi_h), np.cos(pi_v), np.sin(pi_v)
    s_h_dot = -sh * vn + ch * ve + g.ilos_kappa_h * y_int_rate
    s_v_dot = sv * (ch * vn + sh * ve) + cv * vd + g.ilos_kappa_v * z_int_rate
    out[PSI_D_DOT] = -dh * s_h_dot / (dh * dh + s_h * s_h)
    out[THETA_D_DOT] = dv * s_v_dot / (dv * dv + s_v * s_v)

    out[X_E] = x_e
    out[Y_E] = y_e
    out[Z_E] = z_e
    out[Y_INT_OUT] = y_int
    out[Z_INT_OUT] = z_int
    out[LEG] = active
    out[SWITCHED] = 1.0 if (switched or skipped) else 0.0
    gstate[Y_INT] = y_int + dt * y_int_rate
    gstate[Z_INT] = z_int + dt * z_int_rate


@kernel(inline="always")
def _init(g, gstate, x0, waypoints):
    ilos_init(g, gstate.filter, x0, waypoints)


@kernel(inline="always")
def _waypoints(g, gstate, waypoints, x, t, dt, ws, active, hit_time, closest):
    """ILOS over one step; waypoints it switches past are released now (hit if the vehicle came
    within the circle of acceptance, as in ``path_following``)."""
    out = gstate.out
    ilos_step(g, gstate.filter, waypoints, x, dt, ws, out)
    return switch_to_leg(int(out[LEG]), g.alos_switch_radius, x, waypoints, t, active, hit_time, closest)


@kernel(inline="always")
def _reference(g, gstate, waypoints, x, t, dt_c, active, ref):
    """The PATH-task reference: ref[0] = [u_d, 0, 0, 0, theta_d, psi_d], ref[1] their rates."""
    out = gstate.out
    for k in range(3):
        for j in range(6):
            ref[k, j] = 0.0
    ref[0, 0] = g.surge_speed
    ref[0, 4] = out[THETA_D]
    ref[0, 5] = out[PSI_D]
    ref[1, 4] = out[THETA_D_DOT]
    ref[1, 5] = out[PSI_D_DOT]


@kernel(inline="always")
def _columns_into(g, gstate, row):
    for j in range(row.shape[0]):
        row[j] = gstate.out[X_E + j]


def _make_state(g):
    return np.zeros(1, ILOSState).view(np.recarray)[0]


class ILOS(Strict):
    """The mission file's ``ilos`` section: the integral gains kappa_h, kappa_v (m/s)."""

    integral_gain_m_s: tuple[PositiveFloat, PositiveFloat] = (0.2, 0.2)


def _build(spec, context):
    r = spec.reference
    section = spec.ilos if spec.ilos is not None else ILOS()
    return make_record(
        ILOSSettings,
        alos_delta_h=r.look_ahead_m[0],
        alos_delta_v=r.look_ahead_m[1],
        alos_switch_radius=r.switch_radius_m,
        ilos_kappa_h=section.integral_gain_m_s[0],
        ilos_kappa_v=section.integral_gain_m_s[1],
        surge_speed=r.surge_speed_m_s,
    )


MODES.register(
    Entry(
        name="ilos",
        summary="3-D integral line of sight along the legs (Børhaug et al. 2008, Caharija et al. 2016)",
        dtype=ILOSSettings,
        kernels={"init": _init, "waypoints": _waypoints, "reference": _reference, "columns_into": _columns_into},
        build=_build,
        uses=("reference.surge_speed_m_s", "reference.look_ahead_m", "reference.switch_radius_m", "ilos.*"),
        sections={"ilos": ILOS},
        make_state=_make_state,
        columns=lambda g: list(COLUMNS),
        traits={"task": "path", "hit_radius": lambda spec: spec.reference.switch_radius_m},
    ),
    builtin=True,
)
