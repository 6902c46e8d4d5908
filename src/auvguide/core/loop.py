"""The closed loop: one stage of each kind per step, composed and nothing else (docs/model.md §9).

Per plant step k (t = k dt):
 0. navigation, on the estimate only (``core/navigation.py``): the sensors sample the truth and
    the estimator updates x_hat, which guidance and control then read in place of x;
 1. guidance: the waypoint manager (hit, release, closest approach; a release resets the
    controller's integral), then, at a control sample, the reference of the active waypoint;
 2. control, at a control sample (every ``control_every`` steps): the law, saturation and
    the integral; the command is held until the next sample (zero-order hold);
 3. actuators: the command becomes what the plant receives over the step;
 4. recording every ``record_every``-th step and the final one; stop when done or diverged;
 5. plant: one RK4 step, Euler or quaternion attitude, its input held over the step or, with
    ``continuous``, the law at every RK4 stage (``control.continuous``); the stop on the
    pitch singularity is the plant's to call;
 6. metrics over the step, on the body force the plant's input makes; environment: the
    current advances by dt from t (held within a step).

Each stage is chosen by the type of its settings record (the entries of the stage's
registry), so the kernel compiled for a mission holds only the implementations it uses.
"""

from collections import namedtuple

import numpy as np
from numba import njit

from .actuators.stage import CHANNELS_MAX, COLUMNS_MAX, actuator_step
from .control.continuous import ContinuousInput
from .control.stage import control_error, control_reset, control_step
from .dynamics.integrator import all_finite, held_input_into, quaternion_rk4_step, rk4_step
from .dynamics.kinematics import pitch_is_singular
from .dynamics.rates import plant_input_force
from .environment.stage import environment_init, environment_sample, environment_step
from .guidance.stage import guidance_init, guidance_reference, guidance_waypoints
from .jit import kernel
from .metrics import clear_outcome, metrics_control_sample, metrics_release, metrics_step
from .navigation import (
    navigation_init,
    navigation_record,
    navigation_release_distance,
    navigation_step,
    navigation_truth,
)
from .recording import record_sample
from .status import FINISHED, NON_FINITE, PITCH_SINGULAR, TIME_LIMIT

LoopSettings = np.dtype(
    [
        ("dt", "f8"),
        ("n_steps_max", "i8"),
        ("control_every", "i8"),
        ("continuous", "?"),
        ("record_every", "i8"),
        ("stop_when_done", "?"),
    ]
)
"""Loop settings: step dt (s), the step budget, the control period in steps, continuous
control (the law at every RK4 stage), the recording period in steps (0: none), and whether
to stop once every waypoint is hit."""

Stages = namedtuple(
    "Stages",
    ["plant", "controller_model", "control", "guidance", "waypoints", "actuators", "environment", "metrics", "loop"],
)
Stages.__doc__ = """Every settings record the kernel takes, built once when a mission is loaded: the
plant's and the controller's model records, the law's, the guidance mode's, the waypoints
(n, 3), the actuator model's, the current model's, MetricSettings and LoopSettings."""

States = namedtuple("States", ["guidance", "control", "actuators", "environment"])
States.__doc__ = """Each stage's state for one run (its entry's ``make_state``)."""

V6 = ("f8", (6,))
LoopState = np.dtype(
    [
        ("x", "f8", (12,)),
        ("x_next", "f8", (12,)),
        ("ref", "f8", (3, 6)),
        ("e", *V6),
        ("tau_cmd", *V6),
        ("tau", *V6),
        ("force", *V6),
        ("v_c", "f8", (3,)),
        ("sat", "i8", (12,)),
        ("active", "i8", (1,)),
        ("start", "f8", (3,)),
        ("end", "f8", (3,)),
        ("actuator_out", "f8", (COLUMNS_MAX,)),
        ("actuator_sat", "i8", (CHANNELS_MAX,)),
    ]
)
"""The arrays passed between the stages: the state and the next one, the reference (3, 6),
the law's error, the controller's command, what the plant receives and the body force that
makes (``plant_input_force``), the current, the saturation flags (the control stage's
calling shape), the active waypoint, the active leg's ends, and the actuators' recorded
columns and channel saturation flags. One record made by the caller (``make_loop_state``):
views into it carry no reference count, so the hot loop does no atomic reference counting."""


def make_loop_state():
    """A zeroed LoopState record."""
    return np.zeros(1, dtype=LoopState).view(np.recarray)[0]


@kernel(inline="always")
def stop_status(loop, k, done):
    """Why the run stops at step k, or -1 to go on (the attitude's own stop: in the loop)."""
    if done and loop.stop_when_done:
        return FINISHED
    if k >= loop.n_steps_max:
        return FINISHED if done else TIME_LIMIT
    return -1


@kernel(inline="always")
def _copy(source, target):
    for i in range(source.shape[0]):
        target[i] = source[i]


def _closed_loop(s, states, rng, x0, rec, out, ws, wsc, ls, continuous, quaternion, navigation=None):
    """Run one mission of stages s (a Stages) from x0 with the stages' states (a States). ws,
    wsc: the plant's and the controller's workspaces; ls: the loop's own state
    (make_loop_state); rec: a Record (``recording``), out: an Outcome (``metrics``);
    continuous: None (the plant input is held over each step) or True (continuous control: the
    law at every RK4 stage, ``continuous_input``); quaternion: None (the
    Euler attitude) or True (the unit quaternion, ``plant_attitude``). None is a type of its own,
    so a mission compiles only the input and attitude forms it uses. navigation: None (guidance
    and control read the true state) or a Navigation (``core/navigation.py``: they read the
    estimate x_hat; the metrics, the recording's state and the stops stay on the truth).
    Returns (status, steps_done, samples_recorded)."""
    x, x_next, ref, e, tau_cmd, tau, v_c, sat, active = (
        ls.x,
        ls.x_next,
        ls.ref,
        ls.e,
        ls.tau_cmd,
        ls.tau,
        ls.v_c,
        ls.sat,
        ls.active,
    )
    gstate, cstate, astate, estate = states.guidance, states.control, states.actuators, states.environment
    waypoints, loop, n_wp = s.waypoints, s.loop, s.waypoints.shape[0]
    dt, dt_c = loop.dt, loop.dt * loop.control_every
    law = ContinuousInput(s.control, s.controller_model, cstate, ref, v_c, wsc, e, sat)  # used if continuous
    _copy(x0, x)
    clear_outcome(out)
    xg = x  # the state guidance and control read: the truth, or the estimate
    if navigation is not None:
        xg = navigation.state.x_hat
        navigation_init(navigation, x0)
    guidance_init(s.guidance, gstate, x0, waypoints)
    environment_init(s.environment, estate, dt, v_c)
    environment_sample(s.environment, estate, x, 0.0, v_c)
    n_rec, k, recorded = 0, 0, False
    while True:
        t = k * dt
        if navigation is not None:
            navigation_step(navigation, t, dt, x, v_c)
        released = guidance_waypoints(s.guidance, gstate, waypoints, xg, t, dt, ws, active, out.hit_time, out.closest)
        if released >= 0.0:
            if navigation is not None:  # the metric on the truth: the true distance at the release
                released = navigation_release_distance(navigation, x, waypoints, active)
            metrics_release(s.metrics, out, released, dt)
            control_reset(s.control, cstate)
        if navigation is not None:
            navigation_truth(navigation, x, waypoints, active)
        if k % loop.control_every == 0:
            guidance_reference(s.guidance, gstate, waypoints, xg, t, dt_c, active, ref)
            control_step(s.control, s.controller_model, cstate, xg, ref, v_c, dt_c, wsc, e, tau_cmd, sat)
            if navigation is None:
                metrics_control_sample(s.metrics, out, e, ref, waypoints, active, t, dt)
            else:  # the metric on the truth: the law's error at the true state
                control_error(s.control, cstate, x, ref, ws, navigation.state.e_true)
                metrics_control_sample(s.metrics, out, navigation.state.e_true, ref, waypoints, active, t, dt)
        allocation_error = actuator_step(s.actuators, astate, tau_cmd, dt, ls.actuator_out, ls.actuator_sat, sat, tau)
        recorded = loop.record_every > 0 and k % loop.record_every == 0
        if recorded:
            record_sample(
                rec, n_rec, t, x, ref, tau, v_c, min(active[0], n_wp - 1), s, cstate, gstate, ls.actuator_out, ws
            )
            if navigation is not None:
                navigation_record(navigation, rec.navigation[n_rec])
            n_rec += 1
        status = stop_status(loop, k, active[0] >= n_wp)
        if quaternion is None:  # the Euler form's singularity (a None argument: pruned when compiled)
            if status < 0 and pitch_is_singular(x[4]):
                status = PITCH_SINGULAR
        if status >= 0:
            break
        # each choice tests a None-or-not argument, so numba prunes the forms a mission does not use
        c_seen = (s.environment, estate, v_c, t)  # the current at each RK4 stage (environment.stage)
        if continuous is None:
            if quaternion is None:
                rk4_step(s.plant, x, held_input_into(tau, ws), c_seen, dt, ws, x_next)
            else:
                quaternion_rk4_step(s.plant, x, held_input_into(tau, ws), c_seen, dt, ws, x_next)
        else:
            if quaternion is None:
                rk4_step(s.plant, x, law, c_seen, dt, ws, x_next)
            else:
                quaternion_rk4_step(s.plant, x, law, c_seen, dt, ws, x_next)
        plant_input_force(s.plant, x, tau, v_c, ws, ls.force)
        metrics_step(
            s.metrics,
            out,
            sat,
            ls.actuator_sat,
            waypoints,
            x0,
            active,
            ls.start,
            ls.end,
            x,
            ls.force,
            allocation_error,
            dt,
        )
        if not all_finite(x_next):
            status = NON_FINITE
            break
        _copy(x_next, x)
        environment_step(s.environment, estate, rng, t, v_c)
        environment_sample(s.environment, estate, x, t + dt, v_c)
        k += 1
        if (k & 4095) == 0:
            out.progress[0] = k
    if loop.record_every > 0 and not recorded:  # the final state is always kept
        record_sample(
            rec, n_rec, k * dt, x, ref, tau, v_c, min(active[0], n_wp - 1), s, cstate, gstate, ls.actuator_out, ws
        )
        if navigation is not None:
            navigation_record(navigation, rec.navigation[n_rec])
        n_rec += 1
    out.progress[0] = k
    return status, k, n_rec


def continuous_input(s):
    """The loop's ``continuous`` argument for stages s: True for continuous control (the law at
    every RK4 stage), None when the mission samples its control."""
    return True if s.loop.continuous else None


def plant_attitude(s):
    """The loop's ``quaternion`` argument for stages s: None for the Euler attitude, True for the
    unit quaternion (the plant record's ``quaternion`` field)."""
    return True if s.plant.quaternion else None


run_closed_loop = kernel()(_closed_loop)
"""The closed loop, compiled once per combination of stage record types and cached on disk."""

run_closed_loop_uncached = njit(nogil=True, error_model="numpy")(_closed_loop)
"""The same loop without numba's file cache: for stages registered from outside the package,
whose source the cache's keys do not cover."""
