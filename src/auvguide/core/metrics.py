"""The run metrics, defined once (docs/model.md §7).

Each metric is one entry of a table: its name (with its unit, as it appears in summary.json,
the campaign database and reports), its unit, how it accumulates, its one-line meaning, and
which runs a campaign report describes it over. The kernel accumulates into plain arrays
(``run``: one slot a run metric; ``legs``: one row a waypoint, one column a leg metric) with
the kernels below; ``finalize`` turns the accumulators into values. Everything above the
kernel (Result, summary.json, the campaign's columns and report, ``run --from-campaign``)
reads these tables.

Adding a metric: one entry in RUN or LEGS, its index constant, and its accumulation in
``accumulate_step`` (or at the event that defines it). The loop calls this stage at three
moments: ``metrics_release`` when a waypoint is released, ``metrics_control_sample`` at each
control sample, ``metrics_step`` after each plant step; ``MetricSettings`` tells it the task.

Accumulation kinds: SUM (integral of the value over time), MAX, RMS (root mean square over
the time it accumulated), MEAN (time average; ``steady_offset_m`` over the settled
samples of the last leg, ``Outcome.arrival``), QUANTILE (a quantile of the time
distribution of a value, from a histogram the kernel fills: ``HISTOGRAM_BINS``), RESULT
(computed from the result after the run, not by the kernel).
"""

from collections import namedtuple

import numpy as np

from .guidance.waypoints import leg_ends
from .jit import kernel

SUM, MAX, RMS, MEAN, RESULT, QUANTILE = range(6)
Metric = namedtuple("Metric", ["name", "label", "unit", "kind", "meaning", "population"])
Metric.__doc__ = """name (unit in the name), short label, unit, kind (SUM, MAX, RMS, MEAN,
QUANTILE, RESULT), one-line meaning, population: "all" runs or only "successful" ones in a
campaign report."""

RUN = (
    Metric(
        "max_error_at_hits_m",
        "max error at hits",
        "m",
        MAX,
        "largest distance to a waypoint at the step it was hit and released",
        "all",
    ),
    Metric(
        "max_tracking_error_m",
        "max tracking error",
        "m",
        MAX,
        "largest ||p - p_d|| at the control samples (paper mode: p_d is the waypoint)",
        "all",
    ),
    Metric(
        "max_settled_tracking_error_m",
        "max settled tracking error",
        "m",
        MAX,
        "largest ||p - p_d|| at the control samples once the reference has rested at the active "
        "waypoint as long as the law's nominal error takes to settle within 2 % (0: every waypoint hit sooner)",
        "all",
    ),
    Metric(
        "steady_offset_m",
        "steady offset",
        "m",
        MEAN,
        "mean ||p - p_d|| over the settled control samples of the last leg the run was on "
        "(the offset a stalled run holds; NaN: every waypoint was hit, or that leg never settled)",
        "all",
    ),
    Metric(
        "rms_cross_track_m",
        "RMS cross-track",
        "m",
        RMS,
        "RMS distance from the straight leg between the previous and the active waypoint",
        "all",
    ),
    Metric(
        "max_cross_track_m",
        "max cross-track",
        "m",
        MAX,
        "largest distance from the straight leg between the previous and the active waypoint",
        "all",
    ),
    Metric(
        "p50_cross_track_m",
        "median cross-track",
        "m",
        QUANTILE,
        "median over time of the distance from the leg's straight line (log histogram, within 6 %)",
        "all",
    ),
    Metric(
        "p95_cross_track_m",
        "95th percentile cross-track",
        "m",
        QUANTILE,
        "95th percentile over time of the distance from the leg's straight line (log histogram, within 6 %)",
        "all",
    ),
    Metric(
        "rms_cross_track_y_e_m",
        "RMS cross-track y_e",
        "m",
        RMS,
        "RMS horizontal cross-track error y_e of the leg's path-tangential frame (path following's)",
        "all",
    ),
    Metric(
        "max_cross_track_y_e_m",
        "max |cross-track y_e|",
        "m",
        MAX,
        "largest |y_e|, the horizontal cross-track error of the leg's path-tangential frame",
        "all",
    ),
    Metric(
        "rms_vertical_track_z_e_m",
        "RMS vertical-track z_e",
        "m",
        RMS,
        "RMS vertical-track error z_e of the leg's path-tangential frame (path following's)",
        "all",
    ),
    Metric(
        "max_vertical_track_z_e_m",
        "max |vertical-track z_e|",
        "m",
        MAX,
        "largest |z_e|, the vertical-track error of the leg's path-tangential frame",
        "all",
    ),
    Metric(
        "max_along_track_past_end_m",
        "max along-track past the leg's end",
        "m",
        MAX,
        "largest x_e - L: how far along the leg past its end the vehicle went before the leg switched (0: never)",
        "all",
    ),
    Metric("mean_speed_m_s", "mean speed", "m/s", MEAN, "mean speed over ground while a waypoint is active", "all"),
    Metric(
        "control_effort_N_s",
        "control effort",
        "N s",
        SUM,
        "integral of ||tau|| dt of the body force applied",
        "successful",
    ),
    Metric(
        "max_allocation_error_N_Nm",
        "max allocation error",
        "N, N m",
        MAX,
        "largest ||B f - tau|| of the thruster allocation against the demand (0: no allocation)",
        "all",
    ),
    Metric(
        "rms_allocation_error_N_Nm",
        "RMS allocation error",
        "N, N m",
        RMS,
        "RMS ||B f - tau|| of the thruster allocation against the demand while a waypoint is active",
        "all",
    ),
    Metric(
        "completion_time_s",
        "completion time",
        "s",
        RESULT,
        "time at which the last waypoint was hit (successful runs)",
        "successful",
    ),
)
LEGS = (
    Metric("time_s", "leg time", "s", SUM, "time with this waypoint active", "all"),
    Metric("rms_cross_track_m", "RMS cross-track", "m", RMS, "RMS distance from this leg's straight line", "all"),
    Metric("max_cross_track_m", "max cross-track", "m", MAX, "largest distance from this leg's straight line", "all"),
    Metric("mean_speed_m_s", "mean speed", "m/s", MEAN, "mean speed over ground on this leg", "all"),
)
(
    MAX_ERROR_AT_HITS,
    MAX_TRACKING_ERROR,
    MAX_SETTLED_TRACKING_ERROR,
    STEADY_OFFSET,
    RMS_CROSS_TRACK,
    MAX_CROSS_TRACK,
    P50_CROSS_TRACK,
    P95_CROSS_TRACK,
    RMS_Y_E,
    MAX_Y_E,
    RMS_Z_E,
    MAX_Z_E,
    MAX_PAST_END,
    MEAN_SPEED,
    CONTROL_EFFORT,
    MAX_ALLOCATION_ERROR,
    RMS_ALLOCATION_ERROR,
) = range(17)
QUANTILES = {P50_CROSS_TRACK: 0.5, P95_CROSS_TRACK: 0.95}
HISTOGRAM_LOW = 1e-6  # m: bin 0 holds every distance below it
HISTOGRAM_PER_DECADE = 20  # bins a factor of 10: each bin spans 12 %, its geometric middle within 6 %
HISTOGRAM_BINS = 10 * HISTOGRAM_PER_DECADE + 2  # 1e-6 m .. 1e4 m, and one bin above
"""The cross-track histogram (``Outcome.histogram``): time spent at each distance, log-spaced
bins; bin b > 0 holds [LOW 10^((b-1)/PER_DECADE), LOW 10^(b/PER_DECADE))."""
LEG_TIME, LEG_RMS_CROSS_TRACK, LEG_MAX_CROSS_TRACK, LEG_MEAN_SPEED = range(4)
RUN_KINDS = np.array([m.kind for m in RUN if m.kind != RESULT], dtype=np.int64)
LEG_KINDS = np.array([m.kind for m in LEGS], dtype=np.int64)
N_RUN = RUN_KINDS.shape[0]
N_LEG = LEG_KINDS.shape[0]


@kernel(inline="always")
def accumulate(acc, i, kind, value, dt):
    """Fold one sample value (held for dt) into accumulator acc[i] of the given kind."""
    if kind == MAX:
        acc[i] = max(acc[i], value)
    elif kind == RMS:
        acc[i] += value * value * dt
    else:  # SUM, MEAN
        acc[i] += value * dt


@kernel(inline="always")
def accumulate_leg(legs, leg, j, kind, value, dt):
    """accumulate() into legs[leg, j]."""
    if kind == MAX:
        legs[leg, j] = max(legs[leg, j], value)
    elif kind == RMS:
        legs[leg, j] += value * value * dt
    else:  # SUM, MEAN
        legs[leg, j] += value * dt


@kernel(inline="always")
def cross_track_distance(p, start, end):
    """Distance of p from the straight line through start and end (from start when they coincide)."""
    d0, d1, d2 = end[0] - start[0], end[1] - start[1], end[2] - start[2]
    r0, r1, r2 = p[0] - start[0], p[1] - start[1], p[2] - start[2]
    length2 = d0 * d0 + d1 * d1 + d2 * d2
    if length2 > 0.0:
        s = (r0 * d0 + r1 * d1 + r2 * d2) / length2
        r0, r1, r2 = r0 - s * d0, r1 - s * d1, r2 - s * d2
    return np.sqrt(r0 * r0 + r1 * r1 + r2 * r2)


@kernel(inline="always")
def track_errors(p, start, end):
    """(x_e - L, y_e, z_e): the along-track error past the leg's end, the cross-track and the
    vertical-track errors of p in the leg's path-tangential frame, [x_e, y_e, z_e] =
    R_y(pi_v)^T R_z(pi_h)^T (p - start) with pi_h, pi_v the leg's azimuth and elevation
    (Fossen 2021, eq. 10.129; core/guidance/alos.py), written with the leg's direction
    cosines instead of its angles."""
    dx, dy, dz = end[0] - start[0], end[1] - start[1], end[2] - start[2]
    horizontal = np.sqrt(dx * dx + dy * dy)
    length = np.sqrt(horizontal * horizontal + dz * dz)
    ch, sh = (dx / horizontal, dy / horizontal) if horizontal > 0.0 else (1.0, 0.0)
    cv, sv = (horizontal / length, -dz / length) if length > 0.0 else (1.0, 0.0)
    px, py, pz = p[0] - start[0], p[1] - start[1], p[2] - start[2]
    a = ch * px + sh * py
    return cv * a - sv * pz - length, -sh * px + ch * py, sv * a + cv * pz


@kernel(inline="always")
def histogram_bin(value):
    """The cross-track histogram's bin of a distance (HISTOGRAM_BINS)."""
    if not value >= HISTOGRAM_LOW:  # NaN too
        return 0
    b = int(HISTOGRAM_PER_DECADE * np.log10(value / HISTOGRAM_LOW)) + 1
    return min(b, HISTOGRAM_BINS - 1)


@kernel(inline="always")
def accumulate_step(run, legs, histogram, leg, on_leg, x, tau, start, end, allocation_error, dt):
    """The per-step metrics of state x under body force tau over one step dt; on_leg: a
    waypoint is active (leg is its index, start/end its straight leg); allocation_error:
    ||B f - tau|| of the actuators' allocation in this step; histogram: the cross-track one."""
    norm = 0.0
    for i in range(6):
        norm += tau[i] * tau[i]
    accumulate(run, CONTROL_EFFORT, SUM, np.sqrt(norm), dt)
    accumulate(run, MAX_ALLOCATION_ERROR, MAX, allocation_error, dt)
    if not on_leg:
        return
    accumulate(run, RMS_ALLOCATION_ERROR, RMS, allocation_error, dt)
    xtrack = cross_track_distance(x, start, end)
    speed = np.sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8])
    past_end, y_e, z_e = track_errors(x, start, end)
    accumulate(run, RMS_CROSS_TRACK, RMS, xtrack, dt)
    accumulate(run, MAX_CROSS_TRACK, MAX, xtrack, dt)
    histogram[histogram_bin(xtrack)] += dt
    accumulate(run, RMS_Y_E, RMS, y_e, dt)
    accumulate(run, MAX_Y_E, MAX, abs(y_e), dt)
    accumulate(run, RMS_Z_E, RMS, z_e, dt)
    accumulate(run, MAX_Z_E, MAX, abs(z_e), dt)
    accumulate(run, MAX_PAST_END, MAX, past_end, dt)
    accumulate(run, MEAN_SPEED, MEAN, speed, dt)
    accumulate_leg(legs, leg, LEG_TIME, SUM, 1.0, dt)
    accumulate_leg(legs, leg, LEG_RMS_CROSS_TRACK, RMS, xtrack, dt)
    accumulate_leg(legs, leg, LEG_MAX_CROSS_TRACK, MAX, xtrack, dt)
    accumulate_leg(legs, leg, LEG_MEAN_SPEED, MEAN, speed, dt)


def quantile(histogram, q):
    """The q-quantile of the time distribution the histogram holds (NaN if it holds no time):
    the bin where the cumulative time crosses q, interpolated geometrically within it."""
    total = float(histogram.sum())
    if not total > 0.0:
        return float("nan")
    cumulative = np.cumsum(histogram) / total
    b = int(np.searchsorted(cumulative, q))
    if b == 0:
        return HISTOGRAM_LOW
    below = cumulative[b - 1]
    share = (q - below) / (cumulative[b] - below) if cumulative[b] > below else 0.5
    return float(HISTOGRAM_LOW * 10.0 ** ((b - 1 + share) / HISTOGRAM_PER_DECADE))


def _final(kind, value, seconds):
    if kind == RMS:
        return float(np.sqrt(value / seconds)) if seconds > 0 else float("nan")
    if kind == MEAN:
        return float(value / seconds) if seconds > 0 else float("nan")
    return float(value)


def finalize(out, pose_task=True):
    """(run metrics {name: value}, leg metrics {name: array over waypoints}) from an Outcome's
    accumulators. RESULT metrics are left out (the result computes them); the pose task's
    tracking errors are None for path following (pose_task False), whose error is no position error."""
    run, legs = out.run, out.legs
    leg_time = legs[:, LEG_TIME]
    total = float(leg_time.sum())
    run_values = {m.name: _final(m.kind, run[i], total) for i, m in enumerate(RUN) if m.kind != RESULT}
    for i, q in QUANTILES.items():
        run_values[RUN[i].name] = quantile(out.histogram, q)
    settled = out.arrival[3]
    run_values[RUN[STEADY_OFFSET].name] = float(out.arrival[2] / settled) if settled > 0 else float("nan")
    if not pose_task:
        for i in (MAX_TRACKING_ERROR, MAX_SETTLED_TRACKING_ERROR, STEADY_OFFSET):
            run_values[RUN[i].name] = None
    leg_values = {
        m.name: np.array([_final(m.kind, legs[k, j], leg_time[k]) for k in range(legs.shape[0])])
        for j, m in enumerate(LEGS)
    }
    return run_values, leg_values


MetricSettings = np.dtype([("pose_task", "?"), ("settle_time", "f8")])
"""What the metrics stage needs to know of the mission: whether the task is the pose task
(the tracking error ||p - p_d|| applies) or path following (it does not), and the law's
settling time (s) after which the settled tracking error counts (:func:`settling_time`)."""


SETTLED = 0.02
"""The settled tracking error counts once the nominal error would be within this share of its step."""


def nominal_step_error(t, natural_frequency, damping_ratio):
    """e(t) / e(0) of e'' + 2 zeta omega_n e' + omega_n^2 e = 0 from rest (e'(0) = 0): the PD law's
    error on an exact model after a step of the reference (Chen & Lu eq. 13)."""
    w, z = float(natural_frequency), float(damping_ratio)
    t = np.asarray(t, dtype=float)
    if z < 1.0:
        wd = w * np.sqrt(1.0 - z * z)
        return np.exp(-z * w * t) * (np.cos(wd * t) + z * w / wd * np.sin(wd * t))
    if z == 1.0:
        return (1.0 + w * t) * np.exp(-w * t)
    root = np.sqrt(z * z - 1.0)
    r1, r2 = -w * (z - root), -w * (z + root)
    return (r2 * np.exp(r1 * t) - r1 * np.exp(r2 * t)) / (r2 - r1)


def settling_time(natural_frequency, damping_ratio):
    """The time after which the nominal error of every position axis stays within SETTLED (2 %) of
    its step (s; :func:`nominal_step_error`, to 0.1 % of the time). What error is left after it
    is the work of what the law does not model: a current, model errors, saturation."""
    worst = 0.0
    for w, z in zip(np.asarray(natural_frequency, dtype=float)[:3], np.asarray(damping_ratio, dtype=float)[:3]):
        slow = z * w if z <= 1.0 else w * (z - np.sqrt(z * z - 1.0))
        t = np.linspace(0.0, 12.0 / slow, 12001)
        outside = np.flatnonzero(np.abs(nominal_step_error(t, w, z)) > SETTLED)
        worst = max(worst, float(t[outside[-1] + 1]) if outside.size else 0.0)
    return worst


Outcome = namedtuple(
    "Outcome",
    [
        "hit_time",
        "closest",
        "saturated_steps",
        "actuator_saturated_steps",
        "run",
        "legs",
        "progress",
        "histogram",
        "arrival",
    ],
)
Outcome.__doc__ = """Filled by the run: hit_time, closest (n_waypoints); saturated_steps (12, int64):
steps with each axis of the body force saturated [0:6] and each integral at its limit [6:12];
actuator_saturated_steps (CHANNELS_MAX, int64): steps each actuator channel was at a limit;
the metric accumulators run (N_RUN) and legs (n_waypoints, N_LEG); progress (1, int64): steps
done so far, updated as the run goes; histogram (HISTOGRAM_BINS): time at each cross-track
distance; arrival (4): the time the reference came to rest at the active waypoint (NaN: not
at rest), that waypoint's index, and the integral of ||p - p_d|| dt and the time over the
leg's settled control samples (``steady_offset_m``)."""


def make_outcome(n_waypoints, channels):
    """A zeroed Outcome for a mission of n_waypoints and an actuator model of channels channels."""
    return Outcome(
        np.full(n_waypoints, np.nan),
        np.full(n_waypoints, np.inf),
        np.zeros(12, np.int64),
        np.zeros(channels, np.int64),
        np.zeros(N_RUN),
        np.zeros((n_waypoints, N_LEG)),
        np.zeros(1, np.int64),
        np.zeros(HISTOGRAM_BINS),
        np.full(4, np.nan),
    )


@kernel(inline="always")
def clear_outcome(out):
    """The Outcome before a run: nothing hit, no approach yet, nothing accumulated."""
    out.hit_time[:] = np.nan
    out.closest[:] = np.inf
    out.saturated_steps[:] = 0
    out.actuator_saturated_steps[:] = 0
    out.run[:] = 0.0
    out.legs[:] = 0.0
    out.histogram[:] = 0.0
    out.arrival[:] = np.nan


@kernel(inline="always")
def metrics_release(m, out, distance, dt):
    """A waypoint was released at this distance from the vehicle (its leg's settled samples are
    dropped: the steady offset is the unreleased leg's)."""
    accumulate(out.run, MAX_ERROR_AT_HITS, MAX, distance, dt)
    out.arrival[:] = np.nan


REST = 1e-9  # m, m/s: the reference is at rest at a waypoint within this


@kernel(inline="always")
def metrics_control_sample(m, out, e, ref, waypoints, active, t, dt):
    """A control sample at time t with the law's error e against the reference ref (3, 6): the
    pose task's tracking error ||e[0:3]||, and the settled one once the reference has rested at
    the active waypoint for the settling time."""
    if not m.pose_task:
        return
    error = np.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
    accumulate(out.run, MAX_TRACKING_ERROR, MAX, error, dt)
    k = active[0]
    if k >= waypoints.shape[0]:
        return
    at_rest = True
    for i in range(3):
        if abs(ref[0, i] - waypoints[k, i]) > REST * (1.0 + abs(waypoints[k, i])) or abs(ref[1, i]) > REST:
            at_rest = False
    if out.arrival[1] != k:  # a new leg: its own settled samples
        out.arrival[1] = k
        out.arrival[0] = np.nan
        out.arrival[2] = 0.0
        out.arrival[3] = 0.0
    if not at_rest:
        out.arrival[0] = np.nan
    elif not out.arrival[0] <= t:  # came to rest now
        out.arrival[0] = t
    elif t - out.arrival[0] >= m.settle_time:
        accumulate(out.run, MAX_SETTLED_TRACKING_ERROR, MAX, error, dt)
        out.arrival[2] += error * dt
        out.arrival[3] += dt


@kernel(inline="always")
def metrics_step(m, out, sat, actuator_sat, waypoints, x0, active, start, end, x, force, allocation_error, dt):
    """The step just taken from state x under the body force the plant received (force): the
    saturation counts and the per-step metrics of the active leg (start, end: scratch (3))."""
    for i in range(12):
        out.saturated_steps[i] += sat[i]
    for i in range(actuator_sat.shape[0]):
        out.actuator_saturated_steps[i] += actuator_sat[i]
    on_leg = leg_ends(waypoints, x0, active, start, end)
    accumulate_step(out.run, out.legs, out.histogram, active[0], on_leg, x, force, start, end, allocation_error, dt)
