"""The closed loop over a block of vehicles (docs/scale.md): the plant step and, when its record
has a lane kernel, the law in SIMD lanes; every other stage through its scalar kernel, vehicle
by vehicle, in the order of ``core/loop.py``.

Per plant step k, for each live lane: guidance (waypoints, then at a control sample the
reference), control, actuators and the stop test exactly as the scalar loop does them; then
one RK4 step of the whole block in lanes (``registry.lanes_plant_step``); then, per live
lane, the plant's input force, metrics, the finiteness test and the current. A lane whose run
stops is masked: its rows keep their last (finite) values and its results are no longer read.
The per-vehicle records (settings, states, loop states, workspaces, the ``Lane`` record of
outcome arrays) are fields of structured arrays: their views carry no reference count.
"""

import numpy as np

from ..actuators.stage import actuator_step
from ..control.stage import control_reset, control_step
from ..dynamics.integrator import all_finite
from ..dynamics.kinematics import pitch_is_singular, pose_error_into
from ..dynamics.rates import plant_input_force
from ..environment.stage import environment_init, environment_step
from ..guidance.stage import guidance_init, guidance_reference, guidance_waypoints
from ..jit import kernel
from ..loop import stop_status
from ..metrics import HISTOGRAM_BINS, clear_outcome, metrics_control_sample, metrics_release, metrics_step
from ..status import NON_FINITE, PITCH_SINGULAR
from .block import WIDTH
from .registry import lanes_law_reset, lanes_law_step, lanes_plant_step


def lane_dtype(n_waypoints, n_run, n_leg, n_channels):
    """The per-vehicle record of what a run reads and fills besides its stages: x0, the
    waypoints, the fields of an Outcome (``metrics.Outcome``: the metrics kernels take the
    record in its place), and the run's status and steps."""
    return np.dtype(
        [
            ("x0", "f8", (12,)),
            ("waypoints", "f8", (n_waypoints, 3)),
            ("hit_time", "f8", (n_waypoints,)),
            ("closest", "f8", (n_waypoints,)),
            ("saturated_steps", "i8", (12,)),
            ("actuator_saturated_steps", "i8", (n_channels,)),
            ("run", "f8", (n_run,)),
            ("legs", "f8", (n_waypoints, n_leg)),
            ("progress", "i8", (1,)),
            ("histogram", "f8", (HISTOGRAM_BINS,)),
            ("arrival", "f8", (4,)),
            ("status", "i8"),
            ("steps", "i8"),
        ]
    )


@kernel()
def run_block(
    b, i0, n_live, P, CM, C, G, A, E, MS, LOOP, GS, CS, AS, ES, RUNS, LS, WS, WSC, rngs, flags, law_flags, law_lanes
):
    """Run vehicles i0 .. i0 + n_live - 1 (lanes 0 .. n_live - 1 of block b) to their stops.

    P, CM, C, G, A, E, MS, LOOP: per-vehicle settings (plant, controller model, law, guidance,
    actuators, current, metrics, loop); GS, CS, AS, ES: stage states; RUNS: ``lane_dtype``
    records; LS: LoopState records; WS, WSC: the plant's and the controller's workspaces;
    rngs: each vehicle's generator; flags, law_flags: the plant's and the law's shared flags
    (``registry``); law_lanes: True to run the law in lanes, None for its scalar kernel (a None
    argument: the other form is pruned when compiled). Every vehicle's control period is
    LOOP[i0].control_every. Each run's status and steps go to RUNS[i].status, .steps."""
    alive = np.zeros(WIDTH, np.bool_)
    for lane in range(n_live):
        i = i0 + lane
        r, ls = RUNS[i], LS[i]
        for j in range(12):
            ls.x[j] = r.x0[j]
        clear_outcome(r)
        guidance_init(G[i], GS[i], r.x0, r.waypoints)
        environment_init(E[i], ES[i], LOOP[i].dt, ls.v_c)
        for j in range(12):  # idle lanes hold a finite state
            b.x[j, lane] = ls.x[j]
        b.dt[0, lane] = LOOP[i].dt
        alive[lane] = True
    live, k = n_live, 0
    control_every = LOOP[i0].control_every
    while live > 0:
        sample = k % control_every == 0
        for lane in range(n_live):  # guidance (and the law's inputs)
            if not alive[lane]:
                continue
            i = i0 + lane
            r, ls, loop = RUNS[i], LS[i], LOOP[i]
            dt = loop.dt
            t = k * dt
            released = guidance_waypoints(
                G[i], GS[i], r.waypoints, ls.x, t, dt, WS[i], ls.active, r.hit_time, r.closest
            )
            if released >= 0.0:
                metrics_release(MS[i], r, released, dt)
                if law_lanes is None:
                    control_reset(C[i], CS[i])
                else:
                    lanes_law_reset(C[i], b, lane)
            if sample:
                guidance_reference(G[i], GS[i], r.waypoints, ls.x, t, dt * control_every, ls.active, ls.ref)
                if law_lanes is not None:
                    pose_error_into(ls.x, ls.ref[0], ls.e)
                    for j in range(12):
                        b.x[j, lane] = ls.x[j]
                        b.sat[j, lane] = ls.sat[j]
                    for j in range(6):
                        b.e[j, lane] = ls.e[j]
                        for row in range(3):
                            b.ref[6 * row + j, lane] = ls.ref[row, j]
                    for j in range(3):
                        b.v_c[j, lane] = ls.v_c[j]
        if law_lanes is not None and sample:
            lanes_law_step(C[i0], b, LOOP[i0].dt * control_every, law_flags[0], law_flags[1])
        for lane in range(n_live):  # control, actuators, the stop test
            if not alive[lane]:
                continue
            i = i0 + lane
            r, ls, loop = RUNS[i], LS[i], LOOP[i]
            dt = loop.dt
            if sample:
                if law_lanes is None:
                    dt_c = dt * control_every
                    control_step(C[i], CM[i], CS[i], ls.x, ls.ref, ls.v_c, dt_c, WSC[i], ls.e, ls.tau_cmd, ls.sat)
                else:
                    for j in range(6):
                        ls.tau_cmd[j] = b.tau_cmd[j, lane]
                    for j in range(12):
                        ls.sat[j] = np.int64(b.sat[j, lane])
                metrics_control_sample(MS[i], r, ls.e, ls.ref, r.waypoints, ls.active, k * dt, dt)
            b.allocation_error[0, lane] = actuator_step(
                A[i], AS[i], ls.tau_cmd, dt, ls.actuator_out, ls.actuator_sat, ls.sat, ls.tau
            )
            status = stop_status(loop, k, ls.active[0] >= r.waypoints.shape[0])
            if status < 0 and pitch_is_singular(ls.x[4]):
                status = PITCH_SINGULAR
            if status >= 0:
                r.status, r.steps, r.progress[0] = status, k, k
                alive[lane] = False
                live -= 1
                continue
            for j in range(12):
                b.x[j, lane] = ls.x[j]
            for j in range(6):
                b.tau[j, lane] = ls.tau[j]
            for j in range(3):
                b.v_c[j, lane] = ls.v_c[j]
        if live == 0:
            break
        lanes_plant_step(P[i0], b, flags[0], flags[1])
        for lane in range(n_live):  # metrics, the finiteness test, the current
            if not alive[lane]:
                continue
            i = i0 + lane
            r, ls, loop = RUNS[i], LS[i], LOOP[i]
            allocation_error = b.allocation_error[0, lane]
            for j in range(12):
                ls.x_next[j] = b.x_next[j, lane]
            plant_input_force(P[i], ls.x, ls.tau, ls.v_c, WS[i], ls.force)
            metrics_step(
                MS[i],
                r,
                ls.sat,
                ls.actuator_sat,
                r.waypoints,
                r.x0,
                ls.active,
                ls.start,
                ls.end,
                ls.x,
                ls.force,
                allocation_error,
                loop.dt,
            )
            if not all_finite(ls.x_next):
                r.status, r.steps, r.progress[0] = NON_FINITE, k, k
                alive[lane] = False
                live -= 1
                continue
            for j in range(12):
                ls.x[j] = ls.x_next[j]
            environment_step(E[i], ES[i], rngs[i], k * loop.dt, ls.v_c)
        k += 1
