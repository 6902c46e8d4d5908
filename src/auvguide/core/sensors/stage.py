"""The sensor stage of the loop on the estimate (docs/model.md §10.9).

Calling shape:

    sensor_init(s, sstate, x0)
    sensor_step(s, sstate, rng, t, x, nu_dot, v_c, meas)
    sensor_columns_into(s, meas, row)

s: the sensor model's settings record; sstate: its state (``Entry.make_state``); rng: the
navigation's own numpy Generator (seeded by ``navigation.seed``, apart from the current's);
t: time (s) of the step; x: the true state (12); nu_dot (6): the true body acceleration over
the step that ended at t; v_c (3): the current in {n} over the step (a DVL's water track
measures the velocity through the water); meas: the Measurements record the estimator reads; row out: the
model's recorded columns (``Entry.columns``), the last sample of each sensor (held).

Every model is one entry of ``SENSOR_MODELS``, chosen by the type of its settings record when
the loop is compiled.
"""

from numba.extending import overload

from ..registry import Registry, kernel_of

SENSOR_MODELS = Registry("sensor model", roles=("init", "step", "columns"))
"""The sensor models, by name (``navigation.sensor_model`` in a mission file)."""

__all__ = ["SENSOR_MODELS", "sensor_columns_into", "sensor_init", "sensor_step"]


def sensor_init(s, sstate, x0):
    """Ready the sensors for a run from x0."""


@overload(sensor_init)
def _sensor_init(s, sstate, x0):
    init = kernel_of(SENSOR_MODELS, s, "init")
    return lambda s, sstate, x0: init(s, sstate, x0)


def sensor_step(s, sstate, rng, t, x, nu_dot, v_c, meas):
    """Sample every sensor due at this step from the true state into meas."""


@overload(sensor_step)
def _sensor_step(s, sstate, rng, t, x, nu_dot, v_c, meas):
    step = kernel_of(SENSOR_MODELS, s, "step")
    return lambda s, sstate, rng, t, x, nu_dot, v_c, meas: step(s, sstate, rng, t, x, nu_dot, v_c, meas)


def sensor_columns_into(s, meas, row):
    """The model's recorded columns into row."""


@overload(sensor_columns_into)
def _sensor_columns_into(s, meas, row):
    columns = kernel_of(SENSOR_MODELS, s, "columns")
    return lambda s, meas, row: columns(s, meas, row)
