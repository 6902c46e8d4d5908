"""The environment stage: the ocean current the plant sees, advanced once per step.

Calling shape (docs/model.md §9):
    environment_init(env, estate, dt, v_c)
    environment_step(env, estate, rng, t, v_c)
env: the model's settings record; estate: its state (``Entry.make_state``); v_c (3) out: the
current in {n}, held over the next step; t (s): the time at the start of the step the current
is advanced over.

A model whose current varies in space brings two more kernels: ``sample`` (the current at the
vehicle, for the law and the record) and ``at_stage`` (the current the plant samples at each
RK4 stage, docs/model.md §2.2); a model without them is held over the step, as before.

Every model is one entry of ``CURRENTS``, chosen by the type of its settings record when the
loop is compiled.
"""

from numba import types
from numba.extending import overload

from ..dynamics.integrator import STAGE_TIME, current_into
from ..registry import Registry, kernel_of

CURRENTS = Registry("current model", roles=("init", "step"))
"""The current models, by name (``current.model`` in a mission file)."""

__all__ = ["CURRENTS", "environment_init", "environment_step", "environment_sample"]


def environment_init(env, estate, dt, v_c):
    """The current at t = 0 and whatever the model precomputes for the step dt."""


@overload(environment_init)
def _environment_init(env, estate, dt, v_c):
    init = kernel_of(CURRENTS, env, "init")
    return lambda env, estate, dt, v_c: init(env, estate, dt, v_c)


def environment_step(env, estate, rng, t, v_c):
    """Advance the current over the step from t."""


@overload(environment_step)
def _environment_step(env, estate, rng, t, v_c):
    step = kernel_of(CURRENTS, env, "step")
    return lambda env, estate, rng, t, v_c: step(env, estate, rng, t, v_c)


@overload(current_into)
def _current_of_stage(cur, stage, x, n, dt):
    """The current the plant sees at an RK4 stage, handed over by the loop as the tuple
    (env, estate, v_c, t): v_c itself (held) for a model without an ``at_stage`` kernel, else
    that kernel's sample ((5, 3): the current, its rate and gradient, docs/model.md §2.2) at the
    stage's position and time. Chosen by the record type when the integrator compiles."""
    if not (isinstance(cur, types.BaseTuple) and len(cur) == 4 and isinstance(cur[0], types.Record)):
        return None
    at = CURRENTS.for_type(cur[0]).kernels.get("at_stage")
    if at is None:
        return lambda cur, stage, x, n, dt: cur[2]
    return lambda cur, stage, x, n, dt: at(cur[0], cur[1], cur[3] + 0.5 * dt * STAGE_TIME[stage], x)


def environment_sample(env, estate, x, t, v_c):
    """v_c (3) out: the current at the vehicle's position x[:3] at time t, for a model whose
    current varies in space (its ``sample`` kernel); nothing for a uniform one."""


@overload(environment_sample)
def _environment_sample(env, estate, x, t, v_c):
    sample = CURRENTS.for_type(env).kernels.get("sample")
    if sample is None:
        return lambda env, estate, x, t, v_c: None
    return lambda env, estate, x, t, v_c: sample(env, estate, x, t, v_c)
