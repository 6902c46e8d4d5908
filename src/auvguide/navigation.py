"""Navigation offline: the sensors and the aided INS over a recorded true trajectory, and how
well the estimate follows the truth (docs/model.md §10.7).

``navigate(t, x, suite, filt)`` runs the sensor stage and the filter at every sample of a
trajectory sampled every ``suite.dt`` (a Result's t and x recorded at every step, or a
synthetic one) and returns a ``Navigation``: the estimate, the error state, the filter's
standard deviations, NEES and NIS per step, and the summary metrics.
"""

from dataclasses import dataclass, field

import numpy as np

from .core.estimation.ins_ekf import AIDS, N, estimator_init, make_filter_state
from .core.estimation.offline import run_navigation
from .core.sensors.suite import make_measurements, make_suite_state, sensors_init

SENSORS = ("imu", "dvl", "depth", "heading", "usbl", "gnss")
NEES_BLOCKS = (("position", 3), ("velocity", 3), ("attitude", 3), ("all", N))


@dataclass
class Navigation:
    """The estimate over a trajectory. Arrays are (n, k), SI, NED, radians.

    x_hat: the estimate (n, 12) in the loop's layout; error: the error state (n, 22)
    [position, velocity (NED), attitude (about {b}), accelerometer bias, gyro bias, heading
    bias, gyro and accelerometer scale factors]; sigma: sqrt(diag P) (n, 22); nees: (n, 4) over NEES_BLOCKS
    (both NaN at the steps between covariance steps, where P is not current), nees_dof (n, 4)
    its degrees of freedom (the block's states of positive variance; a bias the sensors do
    not have is left out); nis, nis_dof: (n, 6) per aid of AIDS (NaN / 0 where that aid had
    no update); valid: (n, 6) which sensors of SENSORS
    delivered; metrics: the summary (``navigation_metrics``)."""

    t: np.ndarray
    x_hat: np.ndarray = field(repr=False)
    error: np.ndarray = field(repr=False)
    sigma: np.ndarray = field(repr=False)
    nees: np.ndarray = field(repr=False)
    nees_dof: np.ndarray = field(repr=False)
    nis: np.ndarray = field(repr=False)
    nis_dof: np.ndarray = field(repr=False)
    valid: np.ndarray = field(repr=False)
    metrics: dict = field(default_factory=dict)


def body_acceleration(t, x):
    """nu_dot (n, 6) of a sampled trajectory by second-order finite differences of nu = x[:, 6:12]
    (central inside, one-sided at the ends).

    Parameters
    ----------
    t : numpy.ndarray
        Times (n,), s, n >= 3.
    x : numpy.ndarray
        States (n, 12).
    """
    return np.gradient(np.asarray(x, float)[:, 6:12], np.asarray(t, float), axis=0, edge_order=2)


def navigate(t, x, suite, filt, seed=0, nu_dot=None, x0_hat=None, current=None):
    """Run the sensors and the filter over a true trajectory.

    Parameters
    ----------
    t : numpy.ndarray
        Times (n,), s, every suite.dt from t[0].
    x : numpy.ndarray
        True states (n, 12) [eta, nu].
    suite : numpy.record
        SuiteSettings (``core/sensors/suite.py: make_suite``).
    filt : numpy.record
        FilterSettings (``core/estimation/ins_ekf.py: make_filter``).
    seed : int
        Seed of the sensors' noise.
    nu_dot : numpy.ndarray, optional
        True body accelerations (n, 6); by default ``body_acceleration(t, x)``.
    x0_hat : numpy.ndarray, optional
        Initial estimate (12); by default the true x[0].
    current : sequence of 3 float, optional
        A constant water current (m/s, NED) the DVL's water track sees (default: none).

    Returns
    -------
    Navigation

    Raises
    ------
    ValueError
        If the arrays' shapes disagree or t is not sampled every suite.dt.
    """
    t = np.ascontiguousarray(t, dtype=float)
    x = np.ascontiguousarray(x, dtype=float)
    n = t.shape[0]
    if x.shape != (n, 12) or n < 3:
        raise ValueError(f"x must be (n, 12) with n = len(t) >= 3, got {x.shape} for {n} times")
    if np.max(np.abs(np.diff(t) - suite.dt)) > 1e-9 * max(1.0, abs(t[-1])):
        raise ValueError(f"t must be sampled every dt = {suite.dt:g} s (the sensors' loop step)")
    nu_dot = body_acceleration(t, x) if nu_dot is None else np.ascontiguousarray(nu_dot, dtype=float)
    if nu_dot.shape != (n, 6):
        raise ValueError(f"nu_dot must be (n, 6), got {nu_dot.shape}")
    x0_hat = x[0].copy() if x0_hat is None else np.asarray(x0_hat, dtype=float)
    sstate, fstate, meas = make_suite_state(), make_filter_state(), make_measurements()
    sensors_init(suite, sstate, x[0])
    if current is not None:
        sstate.current = current
    estimator_init(filt, fstate, x0_hat)
    x_hat, error, sigma = np.empty((n, 12)), np.empty((n, N)), np.empty((n, N))
    nees, nis, nees_dof = np.empty((n, 4)), np.empty((n, 6)), np.zeros((n, 4), dtype=np.int64)
    nis_dof, valid = np.zeros((n, 6), dtype=np.int64), np.zeros((n, 6), dtype=np.bool_)
    run_navigation(
        suite,
        sstate,
        filt,
        fstate,
        np.random.default_rng(seed),
        t,
        x,
        nu_dot,
        meas,
        np.empty((3, 3)),
        np.empty((3, 3)),
        np.empty((N, N)),
        np.empty(N),
        np.empty(N, dtype=np.int64),
        x_hat,
        error,
        sigma,
        nees,
        nees_dof,
        nis,
        nis_dof,
        valid,
    )
    nav = Navigation(
        t=t, x_hat=x_hat, error=error, sigma=sigma, nees=nees, nees_dof=nees_dof, nis=nis, nis_dof=nis_dof, valid=valid
    )
    nav.metrics = navigation_metrics(nav, x)
    return nav


def navigate_result(result, suite, filt, seed=0, x0_hat=None):
    """``navigate`` over a Result's recorded t and x (nu_dot by finite differences).

    The samples are every result.dt x record_every seconds (a final sample off that grid, the
    run's last step, is left out); the suite and the filter must be built for that interval.

    Parameters
    ----------
    result : auvguide.results.Result
        A run recorded on a uniform grid.
    suite, filt : numpy.record
        SuiteSettings and FilterSettings for the recording interval.
    seed : int
        Seed of the sensors' noise.
    x0_hat : numpy.ndarray, optional
        Initial estimate (12); by default the true first state.

    Returns
    -------
    Navigation

    Raises
    ------
    ValueError
        If the recording interval is not suite.dt.
    """
    t, x = np.asarray(result.t, float), np.asarray(result.x, float)
    if len(t) > 2 and abs((t[-1] - t[-2]) - (t[1] - t[0])) > 1e-9 * max(1.0, t[-1]):
        t, x = t[:-1], x[:-1]
    interval = t[1] - t[0]
    if abs(interval - suite.dt) > 1e-9 * max(1.0, interval):
        raise ValueError(
            f"the run is recorded every {interval:g} s; build the sensor suite and the filter for "
            f"dt = {interval:g} s (they are built for {suite.dt:g} s)"
        )
    return navigate(t, x, suite, filt, seed=seed, x0_hat=x0_hat)


def _rms(a):
    return float(np.sqrt(np.mean(a * a))) if a.size else float("nan")


def navigation_metrics(nav, x):
    """The summary of a Navigation against its true states x (n, 12).

    position / velocity / attitude error: RMS and max of the error vector's norm (m, m/s, rad);
    distance_m: the true path length; drift_per_distance: the final horizontal position error over
    the distance travelled (-); max_drift_per_distance: the largest horizontal error over the
    distance travelled until then, after the first 1 % of the path; mean NEES per block (expected:
    nees_<block>_dof, its states of positive variance); mean NIS per aid over its updates, divided
    by its degrees of freedom (expected: 1), and the fraction of NIS values inside the chi-square
    95 % interval (expected: 0.95).
    """
    e = nav.error
    from scipy.stats import chi2  # here: a run on the estimate (sim.py) does not load scipy

    out = {}
    for name, lo in (("position", 0), ("velocity", 3), ("attitude", 6)):
        norm = np.linalg.norm(e[:, lo : lo + 3], axis=1)
        out[f"{name}_error_rms"] = _rms(norm)
        out[f"{name}_error_max"] = float(np.max(norm))
    steps = np.linalg.norm(np.diff(x[:, :3], axis=0), axis=1)
    travelled = np.concatenate([[0.0], np.cumsum(steps)])
    horizontal = np.linalg.norm(e[:, :2], axis=1)
    out["distance_m"] = float(travelled[-1])
    out["drift_per_distance"] = float(horizontal[-1] / travelled[-1]) if travelled[-1] > 0 else float("nan")
    far = travelled > 0.01 * travelled[-1]
    out["max_drift_per_distance"] = float(np.max(horizontal[far] / travelled[far])) if far.any() else float("nan")
    for b, (name, _) in enumerate(NEES_BLOCKS):
        fresh = nav.nees_dof[:, b] > 0
        if fresh.any():
            out[f"nees_{name}_mean"] = float(np.nanmean(nav.nees[fresh, b]))
            out[f"nees_{name}_dof"] = int(np.median(nav.nees_dof[fresh, b]))
    for i, aid in enumerate(AIDS):
        updated = nav.nis_dof[:, i] > 0
        if not updated.any():
            continue
        dof = nav.nis_dof[updated, i]
        values = nav.nis[updated, i]
        out[f"nis_{aid}_mean_per_dof"] = float(np.mean(values / dof))
        inside = (values >= chi2.ppf(0.025, dof)) & (values <= chi2.ppf(0.975, dof))
        out[f"nis_{aid}_inside_95"] = float(np.mean(inside))
        out[f"nis_{aid}_updates"] = int(updated.sum())
    return out


def loop_navigation_summary(t, x, x_hat, true_closest, closest):
    """The navigation figures of a run on the estimate, from its recorded truth x and estimate
    x_hat (n, 12): position error (|p - p_hat|, m) RMS, max and final; horizontal drift per
    distance travelled at the end (-); attitude error RMS (rad; the Euler angles' differences,
    yaw wrapped) and velocity error RMS (m/s, {b}); and per waypoint the true miss distance (the
    true closest approach while it was active, m) beside the believed one (the estimate's,
    judged by the waypoint manager).

    Parameters
    ----------
    t : numpy.ndarray
        Recorded times (n,), s.
    x, x_hat : numpy.ndarray
        Recorded true states and estimates (n, 12).
    true_closest, closest : numpy.ndarray
        True and believed closest approach per waypoint (n_wp,), m (inf: never active).
    """
    dp = x[:, :3] - x_hat[:, :3]
    norm = np.linalg.norm(dp, axis=1)
    datt = x[:, 3:6] - x_hat[:, 3:6]
    datt[:, 2] = (datt[:, 2] + np.pi) % (2.0 * np.pi) - np.pi
    travelled = float(np.sum(np.linalg.norm(np.diff(x[:, :3], axis=0), axis=1))) if len(t) > 1 else 0.0
    finite = lambda a: [float(v) if np.isfinite(v) else None for v in a]
    return {
        "position_error_rms_m": _rms(norm),
        "position_error_max_m": float(np.max(norm)) if norm.size else float("nan"),
        "position_error_final_m": float(norm[-1]) if norm.size else float("nan"),
        "distance_m": travelled,
        "drift_per_distance": float(np.linalg.norm(dp[-1, :2]) / travelled) if travelled > 0 else float("nan"),
        "attitude_error_rms_rad": _rms(np.linalg.norm(datt, axis=1)),
        "velocity_error_rms_m_s": _rms(np.linalg.norm(x[:, 6:9] - x_hat[:, 6:9], axis=1)),
        "true_miss_m": finite(true_closest),
        "believed_miss_m": finite(closest),
    }


def navigation_fields(mission, rec, n, navigation, closest):
    """The Result fields of a run's navigation (none on the truth): the recorded columns and
    the summary (``loop_navigation_summary``; closest: the believed closest approaches)."""
    if navigation is None or mission.navigation is None:
        return {}
    columns = mission.navigation.columns
    table = rec.navigation[:n]
    summary = {}
    if n > 0 and table.shape[1] == len(columns):
        summary = loop_navigation_summary(rec.t[:n], rec.x[:n], table[:, :12], navigation.true_closest, closest)
    return {"navigation": table, "navigation_columns": list(columns), "navigation_summary": summary}
