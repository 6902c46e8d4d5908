"""The estimator stage of the loop on the estimate (docs/model.md §10.9).

Calling shape:

    estimator_start(f, fstate, x0_hat)
    estimator_update(f, fstate, meas, t, dt, x_hat)
    estimator_columns_into(f, fstate, row)

f: the estimator's settings record; fstate: its state (``Entry.make_state``); x0_hat (12): the
initial estimate; meas: the sensor stage's Measurements of this step; t (s), dt (s): the
step's time and length; x_hat (12) out: the estimate guidance and control read; row out: the
estimator's recorded columns (``Entry.columns``).

Every estimator is one entry of ``ESTIMATORS``, chosen by the type of its settings record when
the loop is compiled.
"""

from numba.extending import overload

from ..registry import Registry, kernel_of

ESTIMATORS = Registry("estimator", roles=("init", "step", "columns"))
"""The estimators, by name (``navigation.estimator`` in a mission file)."""

__all__ = ["ESTIMATORS", "estimator_columns_into", "estimator_start", "estimator_update"]


def estimator_start(f, fstate, x0_hat):
    """Ready the estimator for a run from the initial estimate x0_hat."""


@overload(estimator_start)
def _estimator_start(f, fstate, x0_hat):
    init = kernel_of(ESTIMATORS, f, "init")
    return lambda f, fstate, x0_hat: init(f, fstate, x0_hat)


def estimator_update(f, fstate, meas, t, dt, x_hat):
    """Advance the estimate to t with this step's measurements; write x_hat."""


@overload(estimator_update)
def _estimator_update(f, fstate, meas, t, dt, x_hat):
    step = kernel_of(ESTIMATORS, f, "step")
    return lambda f, fstate, meas, t, dt, x_hat: step(f, fstate, meas, t, dt, x_hat)


def estimator_columns_into(f, fstate, row):
    """The estimator's recorded columns into row."""


@overload(estimator_columns_into)
def _estimator_columns_into(f, fstate, row):
    columns = kernel_of(ESTIMATORS, f, "columns")
    return lambda f, fstate, row: columns(f, fstate, row)
