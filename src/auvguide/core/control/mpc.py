"""Model predictive control of a thruster vehicle on the pose task (docs/baselines.md §9).

Behind the LOS-based references of the pose task (``smooth``: the LOS heading and pitch toward
the active waypoint, a speed profile along the leg), at each control sample the kernel forms
the pose error e, its rate e_dot = J nu - eta_d_dot and the force tau_0 the computed-torque
split gives at zero acceleration (``computed_torque_into`` with a = 0: Coriolis, damping,
restoring forces and -M J^-1 J_dot nu of the controller's model), then calls out of numba
(``numba.objmode``) to the QP of ``mpc_qp``: the thrust sequence over the horizon minimising
the tracking cost, every thrust within its limits, solved by OSQP. The first move f_0 is
applied as tau = B f_0: a force the thrusters can deliver, so the allocation reproduces it.

The MPC's prediction step is the control period (``simulation.control_period_s``, required):
the solve runs once per control sample and its force is held over it, as every sampled law's.
The integral of the error that the stage keeps is not used (the law has no integral action).
"""

from itertools import count

import numba
import numpy as np

from ...errors import InputError
from ...fields import PositiveFloat, PositiveInt, Strict
from ..dynamics.kinematics import attitude_trig_into, eta_dot_from_trig, pose_error_into, rotation_from_trig
from ..jit import kernel
from ..records import make_record
from . import mpc_qp
from .computed_torque import computed_torque_into
from .stage import LAWS, STAGE_FIELDS, ForceLaw, stage_values

MPCSettings = np.dtype(STAGE_FIELDS + [("mpc_key", "i8")])
"""The stage's fields, then the key of the mission's QP in ``mpc_qp.PROBLEMS`` (the QP's data
stay on the Python side, where OSQP runs)."""

_KEYS = count(1)


class MPC(Strict):
    """The mission file's ``mpc`` section: horizon (steps of the control period), the weights on
    the pose error and its rate (six each, x y z phi theta psi) and on each thrust."""

    horizon_steps: PositiveInt = 10
    position_weight: tuple[PositiveFloat, ...] = (100.0, 100.0, 100.0, 100.0, 100.0, 100.0)
    velocity_weight: tuple[PositiveFloat, ...] = (10.0, 10.0, 10.0, 10.0, 10.0, 10.0)
    force_weight: PositiveFloat = 1.0e-3


@kernel()
def mpc_law(c, model, z, x, ref, v_c_known, ws, e, tau):
    """The law in the control stage's calling shape: e, e_dot, tau_0 here, the QP through objmode."""
    eta, nu = x[:6], x[6:]
    attitude_trig_into(eta, ws.trig)
    rotation_from_trig(ws.trig, ws.rot)
    eta_dot_from_trig(ws.trig, ws.rot, nu, ws.eta_dot)
    pose_error_into(eta, ref[0], e)
    for i in range(6):
        ws.a[i] = 0.0
    computed_torque_into(model, ws.trig, ws.rot, nu, ws.a, v_c_known, ws, tau)  # tau_0 (its scratch: ws)
    for i in range(6):
        ws.tmp6[i] = ws.eta_dot[i] - ref[1, i]
    key = c.mpc_key
    e_dot, eta_d_ddot = ws.tmp6, ref[2]
    with numba.objmode():
        mpc_qp.solve_into(key, eta, e, e_dot, eta_d_ddot, tau)


def thrust_bounds(thrusters):
    """(lower, upper) thrust of each thruster (N): its limits, narrowed to its thrust curve's range."""
    lower = -np.asarray(thrusters.reverse, float)
    upper = np.asarray(thrusters.forward, float).copy()
    for i, curve in enumerate(thrusters.curves):
        if curve is not None:
            lower[i] = max(lower[i], float(np.min(curve.thrust)))
            upper[i] = min(upper[i], float(np.max(curve.thrust)))
    return lower, upper


def _build(spec, context):
    vehicle = context.controller_vehicle
    thrusters = getattr(vehicle, "thrusters", None)
    if thrusters is None or len(thrusters) == 0:
        raise InputError(
            context.path, "controller.law", f"mpc needs a vehicle with thrusters; '{vehicle.name}' has none"
        )
    period = spec.simulation.control_period_s
    if period is None:
        raise InputError(
            context.path, "simulation.control_period_s", "mpc needs a control period (its prediction step), e.g. 0.1"
        )
    section = spec.mpc if spec.mpc is not None else MPC()
    for name in ("position_weight", "velocity_weight"):
        if len(getattr(section, name)) != 6:
            raise InputError(context.path, f"mpc.{name}", "needs 6 values (x, y, z, phi, theta, psi)")
    lower, upper = thrust_bounds(thrusters)
    key = next(_KEYS)
    mpc_qp.add_problem(
        key,
        mpc_qp.ThrusterMPC(
            np.asarray(context.controller_model["M_inv"], float),
            thrusters.configuration_matrix,
            lower,
            upper,
            section.horizon_steps,
            period,
            np.asarray(section.position_weight, float),
            np.asarray(section.velocity_weight, float),
            section.force_weight,
        ),
    )
    return make_record(
        MPCSettings,
        **stage_values(context.task, None, spec.saturation, context.tau_limits, spec.controller.feedforward_current),
        mpc_key=key,
    )


def problem_of(mission) -> "mpc_qp.ThrusterMPC":
    """The QP (and its solve-time statistics) of a built mission whose law is mpc."""
    return mpc_qp.PROBLEMS[int(mission.stages.control["mpc_key"])]


ENTRY = LAWS.register(
    ForceLaw(
        name="mpc",
        summary="linear MPC on the pose task, thruster limits as constraints, solved by OSQP (objmode call-out)",
        dtype=MPCSettings,
        law=mpc_law,
        build=_build,
        sections={"mpc": MPC},
        uses=("mpc.*",),
        tasks=("pose",),
        continuous=False,
    ),
    builtin=True,
)
