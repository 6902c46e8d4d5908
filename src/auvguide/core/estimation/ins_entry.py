"""The aided INS (``ins_ekf.py``) as the estimator stage's entry ``ins_ekf``
(``stage.ESTIMATORS``).

Its recorded columns are the filter's standard deviations of the position (m, NED) and of the
attitude error (rad, about {b}): sqrt of the diagonal of P, as of its last covariance step.
"""

import numpy as np

from ..jit import kernel
from ..registry import Entry
from .ins_ekf import TH, FilterSettings, estimator_init, estimator_step, make_filter_state
from .ins_ekf import P as P_BLOCK
from .stage import ESTIMATORS

COLUMNS = ["sigma_x_m", "sigma_y_m", "sigma_z_m", "sigma_roll_rad", "sigma_pitch_rad", "sigma_yaw_rad"]


@kernel(inline="always")
def ins_columns_into(f, fstate, row):
    """sqrt(P_ii) of the position and the attitude error, in the order of COLUMNS."""
    for i in range(3):
        row[i] = np.sqrt(max(fstate.P[P_BLOCK + i, P_BLOCK + i], 0.0))
        row[3 + i] = np.sqrt(max(fstate.P[TH + i, TH + i], 0.0))


ESTIMATORS.register(
    Entry(
        name="ins_ekf",
        summary="error-state Kalman filter on a strapdown INS, aided by DVL, depth, heading, USBL, GNSS",
        dtype=np.dtype(FilterSettings),
        kernels={"init": estimator_init, "step": estimator_step, "columns": ins_columns_into},
        make_state=lambda f: make_filter_state(),
        columns=lambda f: list(COLUMNS),
    ),
    builtin=True,
)
