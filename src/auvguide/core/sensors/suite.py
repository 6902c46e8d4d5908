"""The sensor stage: every sensor of a vehicle sampled from the true state, once per loop step
(docs/model.md §10).

Calling shape:

    sensors_init(s, sstate, x0)
    sensors_step(s, sstate, rng, t, x, nu_dot, meas)

s: SuiteSettings (``make_suite``); sstate: SuiteState (``make_suite_state``; the run's IMU
biases and scale factors, heading bias, the step count that schedules the samples, the USBL
fixes in flight); rng: the run's numpy Generator; t: time (s) at the start of the step, a
multiple of s.dt; x: the true state (12) [x, y, z, phi, theta, psi, u, v, w, p, q, r] (NED, zyx
Euler, FRD); nu_dot (6): the true body acceleration (the plant derivative's last 6 entries),
read at the first step only (from the second on, the IMU outputs the means over the step from
the true states at its ends, ``imu.step_means``); meas: a Measurements record
(``make_measurements``), written: one group per sensor (imu, dvl, depth, heading, usbl, gnss),
each with its values and ``valid``, true at the steps that sensor delivers a sample (usbl also
carries the fix's ``time_of_validity``). The IMU is valid at every step. ``sensors_init``
readies the state for a run from x0 (the first ``sensors_step`` draws the run's biases from
rng, so that a run is reproducible from its seed); x0 is not needed by the current models.

The step count starts at 0 in ``sensors_init``: sensor i samples at steps k with
k mod period_i = 0 (its first sample at t = 0).
"""

import numpy as np

from ..dynamics.kinematics import attitude_trig_into, rotation_from_trig
from ..jit import kernel
from .depth import DepthMeasurement, DepthSettings, depth_sample
from .dvl import DvlMeasurement, DvlSettings, dvl_sample
from .heading import HeadingMeasurement, HeadingSettings, HeadingState, heading_sample, heading_start
from .imu import ImuMeasurement, ImuSettings, ImuState, imu_sample, imu_start, specific_force, step_means
from .position_fix import (
    GnssMeasurement,
    GnssSettings,
    UsblMeasurement,
    UsblSettings,
    UsblState,
    gnss_sample,
    usbl_deliver,
    usbl_reset,
    usbl_take,
)

GRAVITY = 9.81  # m/s^2, the default g the accelerometers sense (pass the vehicle's own to make_suite)

SuiteSettings = np.dtype(
    [
        ("dt", "f8"),
        ("gravity", "f8"),
        ("seabed_depth", "f8"),
        ("imu", ImuSettings),
        ("dvl", DvlSettings),
        ("depth", DepthSettings),
        ("heading", HeadingSettings),
        ("usbl", UsblSettings),
        ("gnss", GnssSettings),
    ]
)
"""The loop step dt (s), gravity g (m/s^2), the constant seabed depth (m, NED z of the bottom;
the DVL's altitude is seabed_depth - z), and each sensor's settings."""

SuiteState = np.dtype(
    [
        ("step", "i8"),
        ("started", "?"),
        ("trig", "f8", (6,)),
        ("rot", "f8", (3, 3)),
        ("x_prev", "f8", (12,)),
        ("rot_prev", "f8", (3, 3)),
        ("m3", "f8", (3, 3)),
        ("w", "f8", (3,)),
        ("f", "f8", (3,)),
        ("current", "f8", (3,)),
        ("imu", ImuState),
        ("heading", HeadingState),
        ("usbl", UsblState),
    ]
)
"""The step count, whether the run's random constants are drawn, scratch (trig, R), the true
state and rotation of the last step (the IMU's means over the step), scratch (a 3x3, the
true mean rate and specific force of the step), the current in {n} the DVL's water track
sees (m/s; 0 unless the caller sets it: the loop's sensor stage does), and the sensors' states."""

Measurements = np.dtype(
    [
        ("imu", ImuMeasurement),
        ("dvl", DvlMeasurement),
        ("depth", DepthMeasurement),
        ("heading", HeadingMeasurement),
        ("usbl", UsblMeasurement),
        ("gnss", GnssMeasurement),
    ]
)
"""One group per sensor: imu.gyro (3, rad/s), imu.accel (3, m/s^2), dvl.velocity (3, m/s in
{b}), dvl.altitude (m), dvl.lock, depth.depth (m), heading.heading (rad), usbl.position (3, m
NED), usbl.time_of_validity (s), usbl.outlier, gnss.position (2, m); each with valid."""


def make_suite(dt, imu, dvl, depth, heading, usbl, gnss, seabed_depth, gravity=GRAVITY):
    """A SuiteSettings record from the sensors' records (``make_imu``, ``make_dvl``, ...).

    Parameters
    ----------
    dt : float
        Loop step (s); each sensor record must have been made for it.
    imu, dvl, depth, heading, usbl, gnss : numpy.record
        The sensors' settings (a rate of 0 turns a sensor off; the IMU is always on).
    seabed_depth : float
        Constant seabed depth (m, NED z of the bottom).
    gravity : float
        g (m/s^2).

    Raises
    ------
    ValueError
        If dt or gravity is not positive.
    """
    if not dt > 0.0:
        raise ValueError(f"dt must be positive, got {dt}")
    if not gravity > 0.0:
        raise ValueError(f"gravity must be positive, got {gravity}")
    rec = np.zeros(1, SuiteSettings).view(np.recarray)[0]
    rec.dt, rec.gravity, rec.seabed_depth = dt, gravity, seabed_depth
    for name, value in (
        ("imu", imu),
        ("dvl", dvl),
        ("depth", depth),
        ("heading", heading),
        ("usbl", usbl),
        ("gnss", gnss),
    ):
        rec[name] = value
    return rec


def make_suite_state():
    """A zeroed SuiteState record."""
    return np.zeros(1, SuiteState).view(np.recarray)[0]


def make_measurements():
    """A zeroed Measurements record."""
    return np.zeros(1, Measurements).view(np.recarray)[0]


@kernel(inline="always")
def _due(period, step):
    return period > 0 and step % period == 0


@kernel()
def sensors_init(s, sstate, x0):
    """Ready sstate for a run starting at x0: step 0, no fix in flight, constants not drawn."""
    sstate.step = 0
    sstate.started = False
    usbl_reset(sstate.usbl)


@kernel()
def sensors_step(s, sstate, rng, t, x, nu_dot, meas):
    """Sample every sensor due at this step from the true state x (and nu_dot) into meas."""
    if not sstate.started:
        imu_start(s.imu, sstate.imu, rng)
        heading_start(s.heading, sstate.heading, rng)
        sstate.started = True
    k = sstate.step
    attitude_trig_into(x, sstate.trig)
    rotation_from_trig(sstate.trig, sstate.rot)
    if k == 0:  # the instantaneous rate and specific force
        f0, f1, f2 = specific_force(x, nu_dot, sstate.rot, s.gravity)
        sstate.f[0], sstate.f[1], sstate.f[2] = f0, f1, f2
        for i in range(3):
            sstate.w[i] = x[9 + i]
    else:  # their means over the step that ends here
        step_means(sstate.x_prev, x, sstate.rot_prev, sstate.rot, s.gravity, s.dt, sstate.m3, sstate.w, sstate.f)
    imu_sample(s.imu, sstate.imu, rng, sstate.w, sstate.f, s.dt, meas.imu)
    for i in range(12):
        sstate.x_prev[i] = x[i]
    for i in range(3):
        for j in range(3):
            sstate.rot_prev[i, j] = sstate.rot[i, j]
    meas.dvl.valid = False
    meas.dvl.lock = False
    meas.dvl.water_valid = False
    if _due(s.dvl.period_steps, k):
        rot, c = sstate.rot, sstate.current
        dvl_sample(
            s.dvl,
            rng,
            x,
            s.seabed_depth,
            rot[0, 0] * c[0] + rot[1, 0] * c[1] + rot[2, 0] * c[2],
            rot[0, 1] * c[0] + rot[1, 1] * c[1] + rot[2, 1] * c[2],
            rot[0, 2] * c[0] + rot[1, 2] * c[1] + rot[2, 2] * c[2],
            meas.dvl,
        )
    meas.depth.valid = False
    if _due(s.depth.period_steps, k):
        depth_sample(s.depth, rng, x, meas.depth)
    meas.heading.valid = False
    if _due(s.heading.period_steps, k):
        heading_sample(s.heading, sstate.heading, rng, x, meas.heading)
    meas.gnss.valid = False
    if _due(s.gnss.period_steps, k):
        gnss_sample(s.gnss, rng, x, meas.gnss)
    if _due(s.usbl.period_steps, k):
        usbl_take(s.usbl, sstate.usbl, rng, x, t, k)
    usbl_deliver(sstate.usbl, k, meas.usbl)
    sstate.step = k + 1
