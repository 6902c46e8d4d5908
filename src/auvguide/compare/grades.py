"""Sensor grade against tracking: a mission flown on the truth and on each sensor suite's
estimate, its navigation and tracking figures side by side (docs/navigation.md)."""

import numpy as np

from ..sim import simulate

GRADE_COLUMNS = (
    "suite",
    "position_error_rms_m",
    "position_error_max_m",
    "drift_per_distance",
    "attitude_error_rms_rad",
    "max_tracking_error_m",
    "max_true_miss_m",
    "max_believed_miss_m",
    "waypoints_hit",
)


def grade_rows(mission, suites, seeds=(0,), simulate_run=None):
    """Each sensor suite on one mission: navigation error and tracking error, by suite.

    Parameters
    ----------
    mission : Mission
        A mission (its ``navigation`` section is replaced: mode estimate, the suite, the seed).
    suites : sequence of str
        Sensor-suite presets (``sensors/suites/``), or "truth" for the loop on the true state.
    seeds : sequence of int
        Sensor-noise seeds; each figure is the mean over them.
    simulate_run : callable, optional
        ``simulate_run(mission) -> Result`` (default: ``simulate`` without notices).

    Returns
    -------
    list of dict
        One row per suite with the keys of GRADE_COLUMNS (max_tracking_error_m: the law's
        error at the true state; the misses: the worst true and believed closest approach over
        the waypoints, m; waypoints_hit: as judged on the estimate).
    """
    if simulate_run is None:
        simulate_run = lambda m: simulate(m, notice=None)
    rows = []
    for suite in suites:
        values = []
        for seed in seeds:
            if suite == "truth":
                m = mission.with_changes({"navigation": None})
            else:
                nav = dict(mission.spec.navigation.model_dump()) if mission.spec.navigation else {}
                nav.update(mode="estimate", suite=suite, seed=int(seed))
                m = mission.with_changes({"navigation": nav})
            r = simulate_run(m)
            s = r.navigation_summary or {}
            values.append(
                [
                    s.get("position_error_rms_m", 0.0),
                    s.get("position_error_max_m", 0.0),
                    s.get("drift_per_distance", 0.0),
                    s.get("attitude_error_rms_rad", 0.0),
                    r.run_metrics["max_tracking_error_m"],
                    _worst(s, "true_miss_m") if s else float(np.max(r.closest)),
                    _worst(s, "believed_miss_m") if s else float(np.max(r.closest)),
                    int(np.sum(r.hit)),
                ]
            )
        mean = np.mean(np.array(values, dtype=float), axis=0)
        rows.append(dict(zip(GRADE_COLUMNS, [suite, *mean[:-1].tolist(), float(mean[-1])])))
    return rows


def _worst(summary, key):
    return max((v for v in summary.get(key, []) if v is not None), default=float("nan"))


def grade_table(rows) -> str:
    """The rows of ``grade_rows`` as a Markdown table."""
    head = "| " + " | ".join(GRADE_COLUMNS) + " |"
    rule = "|" + "---|" * len(GRADE_COLUMNS)
    body = ["| " + " | ".join(str(r[c]) if c == "suite" else f"{r[c]:.4g}" for c in GRADE_COLUMNS) + " |" for r in rows]
    return "\n".join([head, rule, *body])
