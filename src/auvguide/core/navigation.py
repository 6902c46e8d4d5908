"""The loop on the estimate: the sensor and the estimator stages composed (docs/model.md §10.9).

A mission that navigates on an estimate hands the loop a ``Navigation`` (else None: the loop on
the truth, compiled without any of this). Per step k (t = k dt), before guidance:

    sensor_step(...)                     (the sensors due at k sample the truth x_k; the IMU
                                          its means over the step that ends at t, from the
                                          truth at the step's ends; at k = 0 the body
                                          acceleration, not known before the first step, is 0)
    estimator_update(...) -> x_hat_k     (what guidance and control read)

the metrics on the truth (the law's error at the true state at each control sample, the true
distance to a waypoint at its release), and after guidance, the true distance to the active
waypoint, whose least value while that waypoint is active is the true miss distance (the
waypoint manager judges its acceptance on the estimate, as a real vehicle does).
"""

from collections import namedtuple

import numpy as np

from .estimation.stage import estimator_columns_into, estimator_start, estimator_update
from .jit import kernel
from .sensors.stage import sensor_columns_into, sensor_init, sensor_step

Navigation = namedtuple(
    "Navigation",
    ["sensors", "sensors_state", "estimator", "estimator_state", "meas", "rng", "state", "true_closest"],
)
Navigation.__doc__ = """One run's navigation: the sensor model's settings and state, the
estimator's settings and state, the Measurements record they share, the sensors' own numpy
Generator, a NavigationState record and the true closest approach to each waypoint (n_wp, m;
inf until it is active)."""

NavigationState = np.dtype(
    [
        ("x_hat", "f8", (12,)),
        ("x0_hat", "f8", (12,)),
        ("nu_dot", "f8", (6,)),
        ("e_true", "f8", (6,)),
        ("n_estimator_columns", "i8"),
    ]
)
"""The estimate (12), the initial estimate, the body acceleration the sensors are given (0),
the law's error at the true state (for the metrics), and how many recorded columns the
estimator has (the sensors' follow)."""

__all__ = [
    "Navigation",
    "NavigationState",
    "navigation_init",
    "navigation_record",
    "navigation_release_distance",
    "navigation_step",
    "navigation_truth",
]


@kernel(inline="always")
def navigation_init(nav, x0):
    """Ready the sensors and the estimator for a run from the true x0 and the initial estimate."""
    st = nav.state
    sensor_init(nav.sensors, nav.sensors_state, x0)
    estimator_start(nav.estimator, nav.estimator_state, st.x0_hat)
    for i in range(12):
        st.x_hat[i] = st.x0_hat[i]
    for i in range(6):
        st.nu_dot[i] = 0.0
    for i in range(nav.true_closest.shape[0]):
        nav.true_closest[i] = np.inf


@kernel(inline="always")
def navigation_step(nav, t, dt, x, v_c):
    """The sensors sample the truth x (and the current v_c) at t, the estimator updates: x_hat at t."""
    st = nav.state
    sensor_step(nav.sensors, nav.sensors_state, nav.rng, t, x, st.nu_dot, v_c, nav.meas)
    estimator_update(nav.estimator, nav.estimator_state, nav.meas, t, dt, st.x_hat)


@kernel(inline="always")
def navigation_truth(nav, x, waypoints, active):
    """The true distance to the active waypoint, kept at its least while it is active."""
    a = active[0]
    if a < waypoints.shape[0]:
        d = np.sqrt((x[0] - waypoints[a, 0]) ** 2 + (x[1] - waypoints[a, 1]) ** 2 + (x[2] - waypoints[a, 2]) ** 2)
        if d < nav.true_closest[a]:
            nav.true_closest[a] = d


@kernel(inline="always")
def navigation_release_distance(nav, x, waypoints, active):
    """The true distance to the waypoint just released (the one before the active one), also
    its true closest approach if closer (a waypoint released at the step it became active)."""
    a = max(active[0] - 1, 0)
    d = np.sqrt((x[0] - waypoints[a, 0]) ** 2 + (x[1] - waypoints[a, 1]) ** 2 + (x[2] - waypoints[a, 2]) ** 2)
    if d < nav.true_closest[a]:
        nav.true_closest[a] = d
    return d


@kernel(inline="always")
def navigation_record(nav, row):
    """x_hat (12), then the estimator's columns, then the sensors'."""
    st = nav.state
    for i in range(12):
        row[i] = st.x_hat[i]
    m = st.n_estimator_columns
    estimator_columns_into(nav.estimator, nav.estimator_state, row[12 : 12 + m])
    sensor_columns_into(nav.sensors, nav.meas, row[12 + m :])
