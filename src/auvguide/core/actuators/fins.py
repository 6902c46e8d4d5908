"""Tail rudder, stern planes and propeller of a hull-and-fins vehicle (REMUS 100, docs/remus100.md).

Actuator state a = [delta_r (rad), delta_s (rad), n (rpm)]. Each channel follows the held
command c, clipped to its range, as a first-order lag with an optional rate limit:

    a_dot = sat((c - a) / T, -R, R),   c = sat(c_cmd, lo, hi)

(MSS SIMremus100.m rate-limits the propeller; the MSS Python Vehicle Simulator,
remus100.py, gives the first-order lags of fins and propeller). ``fins_step`` integrates this exactly over dt:
the rate-limited ramp until |c - a| = R T, then the exponential approach
c - (c - a) exp(-t / T). T = 0 means no lag (only the rate limit, if any);
R = inf means no rate limit.

Timing, as for the thrusters (``thrusters.py``): over the step [t, t + dt] a lagged channel
(T > 0) gives the plant the exact mean of a(s) over the step (``_lag_mean``), and the record
holds a(t), the state at the step's start. A channel without lag (T = 0) is a discrete rate
limiter: its output, a(t) moved towards c by at most R dt, is held over the step and recorded
at t (MSS SIMremus100.m's convention, which the REMUS benchmark follows).
"""

import numpy as np

from ...errors import InputError
from ..jit import kernel
from ..records import make_record, replace_record, state_record
from ..registry import Entry
from .stage import ACTUATORS

FinSettings = np.dtype(
    [
        ("lo", "f8", (3,)),
        ("hi", "f8", (3,)),
        ("T", "f8", (3,)),
        ("rate_max", "f8", (3,)),
        ("u0", "f8", (3,)),
    ]
)
"""Per channel [rudder, stern planes, propeller]: range [lo, hi] (rad, rad, rpm), time
constant T (s), rate limit rate_max (rad/s, rad/s, rpm/s; inf for none), and the state at
t = 0, u0 (rad, rad, rpm)."""


def make_fin_settings(
    fin_angle_max,
    fin_time_constant,
    propeller_speed_min,
    propeller_speed_max,
    propeller_time_constant,
    propeller_rate_max=np.inf,
    fin_rate_max=np.inf,
    u0=(0.0, 0.0, 0.0),
):
    """A FinSettings record: fins in [-fin_angle_max, fin_angle_max] (rad), propeller in rpm,
    starting at u0 = [delta_r (rad), delta_s (rad), n (rpm)]."""
    return make_record(
        FinSettings,
        lo=[-fin_angle_max, -fin_angle_max, propeller_speed_min],
        hi=[fin_angle_max, fin_angle_max, propeller_speed_max],
        T=[fin_time_constant, fin_time_constant, propeller_time_constant],
        rate_max=[fin_rate_max, fin_rate_max, propeller_rate_max],
        u0=u0,
    )


@kernel(inline="always")
def _lag_rate_limited(a, c, T, rate, dt):
    """a after dt of a_dot = sat((c - a) / T, -rate, rate) with c held (exact solution)."""
    e = c - a
    if e == 0.0:
        return a
    sign = 1.0 if e > 0.0 else -1.0
    ramp = abs(e) - rate * T  # the part of the gap covered at the rate limit
    if ramp > 0.0:
        t_ramp = ramp / rate
        if dt <= t_ramp:
            return a + sign * rate * dt
        if T == 0.0:
            return c
        return c - sign * rate * T * np.exp(-(dt - t_ramp) / T)
    if T == 0.0:
        return c
    return c - e * np.exp(-dt / T)


@kernel(inline="always")
def _lag_mean(a, c, T, rate, dt):
    """The mean of a(s) over [0, dt] for a_dot = sat((c - a) / T, -rate, rate), a(0) = a, c held,
    T > 0 (the integral of the exact solution of ``_lag_rate_limited``, divided by dt)."""
    e = c - a
    if e == 0.0:
        return a
    sign = 1.0 if e > 0.0 else -1.0
    ramp = abs(e) - rate * T
    if ramp > 0.0:
        t_ramp = ramp / rate
        if dt <= t_ramp:
            return a + 0.5 * sign * rate * dt
        tail = dt - t_ramp  # the exponential approach from c - sign rate T
        integral = a * t_ramp + 0.5 * sign * rate * t_ramp * t_ramp + c * tail
        integral += sign * rate * T * T * np.expm1(-tail / T)
        return integral / dt
    return c + e * (T / dt) * np.expm1(-dt / T)


@kernel()
def fins_step(a, astate, u_cmd, dt, u_actual):
    """u_actual = actuator state after dt from astate under the held command u_cmd.

    a: FinSettings; astate, u_cmd, u_actual: [delta_r (rad), delta_s (rad), n (rpm)]
    (u_actual may be astate itself). The command is clipped to the channel's range first.
    """
    for i in range(3):
        c = min(max(u_cmd[i], a.lo[i]), a.hi[i])
        x = min(max(astate[i], a.lo[i]), a.hi[i])
        u_actual[i] = _lag_rate_limited(x, c, a.T[i], a.rate_max[i], dt)


@kernel(inline="always")
def fins_actuator_step(a, astate, u_cmd, dt, out, out_sat, sat, u):
    """The stage's calling shape: out = [commands, actual values at t] (a lagged channel's state
    at the step's start; a channel without lag: its output over the step); the plant receives
    [delta_r, delta_s, n] over the step (the lag's exact mean, or the held output) and u[3:6] = 0.
    astate advances from t to t + dt."""
    state = astate.values
    for i in range(3):
        out[i] = u_cmd[i]
        out[3 + i] = min(max(state[i], a.lo[i]), a.hi[i])  # a(t)
    fins_step(a, state, u_cmd, dt, state)
    for i in range(3):
        if a.T[i] > 0.0:
            c = min(max(u_cmd[i], a.lo[i]), a.hi[i])
            u[i] = _lag_mean(out[3 + i], c, a.T[i], a.rate_max[i], dt)
        else:
            out[3 + i] = state[i]
            u[i] = state[i]
        u[3 + i] = 0.0
        out_sat[i] = 1 if (out[3 + i] <= a.lo[i] + 1e-12 or out[3 + i] >= a.hi[i] - 1e-12) else 0
    return 0.0


def _make_state(a):
    state = state_record(6)
    state.values[:3] = a.u0
    return state


COLUMNS = ["delta_r_cmd_rad", "delta_s_cmd_rad", "n_cmd_rpm", "delta_r_rad", "delta_s_rad", "n_rpm"]


def _build(spec, context):
    vehicle = context.plant_vehicle
    if not hasattr(vehicle, "fin_settings"):
        raise InputError(context.path, "actuators.model", f"vehicle '{vehicle.name}' has no fins and propeller")
    a = vehicle.fin_settings()
    if not spec.actuators.lags:  # limits and rate limits only (MSS SIMremus100.m)
        a = replace_record(a, T=np.zeros(3))
    initial = spec.actuators.initial
    if initial is None:
        return a
    return replace_record(a, u0=np.array([np.deg2rad(initial[0]), np.deg2rad(initial[1]), initial[2]]))


ENTRY = ACTUATORS.register(
    Entry(
        name="fins",
        summary="rudder, stern planes and propeller with limits, rate limits and first-order lags",
        dtype=FinSettings,
        kernels={"step": fins_actuator_step},
        build=_build,
        uses=("actuators.initial", "actuators.lags"),
        make_state=_make_state,
        columns=lambda a: list(COLUMNS),
        traits={
            "commands": "fins",
            "delivers": "fins",
            "actuates": "actuates only surge, pitch and yaw (propeller, stern planes, rudder), not sway, heave or roll",
            "channels": lambda a: ["rudder", "stern_planes", "propeller"],
            "limits": lambda a: {},
        },
    ),
    builtin=True,
)
