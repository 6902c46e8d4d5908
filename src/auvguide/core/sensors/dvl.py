"""Doppler velocity log in bottom lock (docs/model.md §10.2).

The DVL (at CO, axes along {b}) measures the velocity over ground in {b}, v_b = x[6:9], at its
own rate. Each axis has independent white noise proportional to the speed plus a floor,

    y = v_b + n,    std(n_i) = k |v_b| + sigma_0,

(k: the datasheet's accuracy as a fraction of speed, sigma_0 its floor). Bottom lock needs
an altitude within the unit's range: with the seabed at a constant depth d_s (the suite's),
the altitude is a = d_s - z; outside min_altitude <= a <= max_altitude the sample is a
dropout (valid false, lock false).

Water track (a unit that has it, ``water_track``): every ping above the minimum altitude also
measures the velocity through the water, relative to a water layer below the transducer,

    y_w = v_b - R^T v_c + n_w,    std(n_w,i) = k_w |v_b - R^T v_c| + sigma_w,

(v_c the current in {n} the suite is given), with or without bottom lock: the filter learns the
current while both are valid and navigates on the water track when the bottom is out of range.
"""

import numpy as np

from ..jit import kernel
from .timing import period_steps

DvlSettings = np.dtype(
    [
        ("rate_hz", "f8"),
        ("period_steps", "i8"),
        ("noise_fraction", "f8"),
        ("noise_floor", "f8"),
        ("min_altitude", "f8"),
        ("max_altitude", "f8"),
        ("water_track", "?"),
        ("water_noise_fraction", "f8"),
        ("water_noise_floor", "f8"),
    ]
)
"""rate (Hz, 0: off), its period in loop steps, noise fraction of speed (-), floor (m/s),
bottom-lock altitude range (m), whether it water-tracks, and the water track's noise fraction
(-) and floor (m/s)."""

DvlMeasurement = np.dtype(
    [
        ("velocity", "f8", (3,)),
        ("altitude", "f8"),
        ("lock", "?"),
        ("valid", "?"),
        ("water_velocity", "f8", (3,)),
        ("water_valid", "?"),
    ]
)
"""Velocity over ground in {b} (m/s), the altitude (m; true altitude, for the record), bottom
lock, valid (a sample with lock at this step), the velocity through the water in {b} (m/s) and
water_valid (a water-track sample at this step)."""


def make_dvl(
    rate_hz,
    dt,
    noise_fraction,
    noise_floor,
    min_altitude,
    max_altitude,
    water_track=False,
    water_noise_fraction=0.0,
    water_noise_floor=0.0,
):
    """A DvlSettings record (SI units) for loop step dt.

    Parameters
    ----------
    rate_hz : float
        Ping rate; its period a whole number of loop steps (0: no DVL).
    dt : float
        Loop step (s).
    noise_fraction : float
        Noise std per axis as a fraction of speed (-).
    noise_floor : float
        Noise std floor per axis (m/s).
    min_altitude, max_altitude : float
        Bottom-lock range (m), 0 <= min < max.
    water_track : bool
        Whether each ping above min_altitude also measures the velocity through the water.
    water_noise_fraction, water_noise_floor : float
        The water track's noise std per axis: fraction of the speed through the water (-) and
        floor (m/s).

    Raises
    ------
    ValueError
        If the rate does not fit dt, a noise is negative or the range is empty.
    """
    n = period_steps("dvl.rate_hz", rate_hz, dt)
    for name, value in (
        ("noise_fraction", noise_fraction),
        ("noise_floor", noise_floor),
        ("min_altitude", min_altitude),
        ("water_noise_fraction", water_noise_fraction),
        ("water_noise_floor", water_noise_floor),
    ):
        if not value >= 0.0:
            raise ValueError(f"dvl.{name} must not be negative, got {value}")
    if not max_altitude > min_altitude:
        raise ValueError(
            f"dvl.max_altitude must exceed min_altitude ({min_altitude:g} m): the DVL has no range, got {max_altitude}"
        )
    rec = np.zeros(1, DvlSettings).view(np.recarray)[0]
    rec.rate_hz, rec.period_steps = rate_hz, n
    rec.noise_fraction, rec.noise_floor = noise_fraction, noise_floor
    rec.min_altitude, rec.max_altitude = min_altitude, max_altitude
    rec.water_track = bool(water_track)
    rec.water_noise_fraction, rec.water_noise_floor = water_noise_fraction, water_noise_floor
    return rec


@kernel(inline="always")
def dvl_noise_std(s, speed):
    """std of each axis' noise at a speed (m/s): k |v| + sigma_0."""
    return s.noise_fraction * speed + s.noise_floor


@kernel(inline="always")
def dvl_sample(s, rng, x, seabed_depth, c0, c1, c2, out):
    """A ping at x into out (DvlMeasurement): a noisy velocity if in bottom lock, else a dropout;
    with water track, above min_altitude, also the velocity through the water, (c0, c1, c2) the
    current in {b}."""
    altitude = seabed_depth - x[2]
    out.altitude = altitude
    out.lock = s.min_altitude <= altitude <= s.max_altitude
    out.valid = out.lock
    if out.lock:
        std = dvl_noise_std(s, np.sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8]))
        for i in range(3):
            out.velocity[i] = x[6 + i] + std * rng.standard_normal()
    out.water_valid = s.water_track and altitude > s.min_altitude
    if out.water_valid:
        r0, r1, r2 = x[6] - c0, x[7] - c1, x[8] - c2
        std = s.water_noise_fraction * np.sqrt(r0 * r0 + r1 * r1 + r2 * r2) + s.water_noise_floor
        out.water_velocity[0] = r0 + std * rng.standard_normal()
        out.water_velocity[1] = r1 + std * rng.standard_normal()
        out.water_velocity[2] = r2 + std * rng.standard_normal()
