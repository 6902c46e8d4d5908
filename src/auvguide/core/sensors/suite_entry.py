"""The sensor suite (``suite.py``) as the sensor stage's entry ``suite`` (``stage.SENSOR_MODELS``).

Its recorded columns are the last sample of each sensor that is on (held between samples, 0
before the first): the DVL's velocity in {b} and bottom lock (and its water track), the depth, the heading, the USBL
fix and the GNSS fix.
"""

import numpy as np

from ..jit import kernel
from ..registry import Entry
from .stage import SENSOR_MODELS
from .suite import SuiteSettings, make_suite_state, sensors_init, sensors_step


@kernel(inline="always")
def suite_step(s, sstate, rng, t, x, nu_dot, v_c, meas):
    """``suite.sensors_step`` with the loop's current v_c (NED) for the DVL's water track."""
    for i in range(3):
        sstate.current[i] = v_c[i]
    sensors_step(s, sstate, rng, t, x, nu_dot, meas)


DVL_COLUMNS = ["dvl_u_m_s", "dvl_v_m_s", "dvl_w_m_s", "dvl_lock"]
WATER_COLUMNS = ["dvl_water_u_m_s", "dvl_water_v_m_s", "dvl_water_w_m_s"]
DEPTH_COLUMNS = ["depth_sensor_m"]
HEADING_COLUMNS = ["heading_sensor_rad"]
USBL_COLUMNS = ["usbl_x_m", "usbl_y_m", "usbl_z_m"]
GNSS_COLUMNS = ["gnss_x_m", "gnss_y_m"]


def suite_columns(s) -> list:
    """The recorded columns' names of a SuiteSettings record (the sensors that are on)."""
    names = []
    for on, group in (
        (s.dvl.period_steps > 0, DVL_COLUMNS),
        (s.dvl.period_steps > 0 and s.dvl.water_track, WATER_COLUMNS),
        (s.depth.period_steps > 0, DEPTH_COLUMNS),
        (s.heading.period_steps > 0, HEADING_COLUMNS),
        (s.usbl.period_steps > 0, USBL_COLUMNS),
        (s.gnss.period_steps > 0, GNSS_COLUMNS),
    ):
        if on:
            names += group
    return names


@kernel(inline="always")
def suite_columns_into(s, meas, row):
    """The held samples of the sensors that are on, in the order of ``suite_columns``."""
    j = 0
    if s.dvl.period_steps > 0:
        for i in range(3):
            row[j + i] = meas.dvl.velocity[i]
        row[j + 3] = 1.0 if meas.dvl.lock else 0.0
        j += 4
        if s.dvl.water_track:
            for i in range(3):
                row[j + i] = meas.dvl.water_velocity[i]
            j += 3
    if s.depth.period_steps > 0:
        row[j] = meas.depth.depth
        j += 1
    if s.heading.period_steps > 0:
        row[j] = meas.heading.heading
        j += 1
    if s.usbl.period_steps > 0:
        for i in range(3):
            row[j + i] = meas.usbl.position[i]
        j += 3
    if s.gnss.period_steps > 0:
        row[j] = meas.gnss.position[0]
        row[j + 1] = meas.gnss.position[1]


SENSOR_MODELS.register(
    Entry(
        name="suite",
        summary="IMU, DVL, depth, heading, USBL and GNSS from datasheet presets (docs/model.md §10)",
        dtype=np.dtype(SuiteSettings),
        kernels={"init": sensors_init, "step": suite_step, "columns": suite_columns_into},
        make_state=lambda s: make_suite_state(),
        columns=suite_columns,
    ),
    builtin=True,
)
