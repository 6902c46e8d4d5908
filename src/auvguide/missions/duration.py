"""How long a run is expected to take (simulated s): the total ``simulate``'s progress reports count
to (the ``run`` command's bar).

Each leg (from the start for the first) is estimated by the way its task moves along it:
path following at its surge speed; the smooth reference's trapezoid (cruise speed,
acceleration limit) followed by the law's settling to the acceptance radius; the paper
mode's step, settled to the acceptance radius by the nominal PD error dynamics
(:func:`auvguide.core.metrics.nominal_step_error`). The estimate is capped at the time
limit; a run that takes longer moves the bar's total on (:func:`grown_total`).
"""

import numpy as np

from ..core.metrics import nominal_step_error
from .stages import nominal_gains


def _settle_to(ratio, natural_frequency, damping_ratio):
    """The time the nominal error takes to fall below ratio of its step (s)."""
    w, z = float(natural_frequency), float(damping_ratio)
    slow = z * w if z <= 1.0 else w * (z - np.sqrt(z * z - 1.0))
    t = np.linspace(0.0, 40.0 / slow, 40001)
    outside = np.flatnonzero(np.abs(nominal_step_error(t, w, z)) > ratio)
    return float(t[outside[-1] + 1]) if outside.size else 0.0


def expected_time(mission):
    """The simulated time (s) the mission is expected to take to hit its last waypoint, at most
    its time limit.

    Parameters
    ----------
    mission : Mission
        The mission.
    """
    spec = mission.spec
    points = np.vstack([mission.x0[:3], mission.waypoints])
    legs = np.linalg.norm(np.diff(points, axis=0), axis=1)
    limit = mission.loop.n_steps_max * mission.loop.dt
    ref, gains = spec.reference, nominal_gains(spec)
    radius = float(mission.entries.mode.trait("hit_radius")(spec))
    if mission.follows_path or gains is None:
        speed = ref.surge_speed_m_s if mission.follows_path else ref.cruise_speed_m_s
        return float(min(limit, legs.sum() / speed))
    w, z = gains[0][0], gains[1][0]
    total = 0.0
    for length in legs[legs > radius]:
        if ref.mode == "smooth":
            v, a = ref.cruise_speed_m_s, ref.max_acceleration_m_s2
            v_peak = min(v, np.sqrt(length * a))
            total += length / v_peak + v_peak / a + _settle_to(0.5, w, z)
        else:
            total += _settle_to(radius / length, w, z)
    return float(min(limit, total))


def expected_steps(mission):
    """:func:`expected_time` in plant steps (at least 1)."""
    return max(1, round(expected_time(mission) / mission.loop.dt))


def grown_total(total, done, limit):
    """The total once done has passed the estimate: a quarter more, at most the limit."""
    return total if done < total else min(limit, max(total, round(1.25 * done)))
