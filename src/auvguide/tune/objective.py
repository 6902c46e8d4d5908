"""The tuning objective: one number from the campaign rows of a trial (docs/benchmark.md §2).

    score(run) = metric(run)       if the run succeeded (finished, every waypoint hit)
               = failure_value     otherwise (diverged, stopped, invalid, or metric missing)
    J = statistic_{runs}(score) + effort_weight * mean_{successful runs}(control_effort_N_s)

statistic is the mean, the median, the 95th percentile (numpy's linear interpolation) or the
maximum. A failure counts as a large score, so under p95 more than 5 % of failed runs
dominates J whatever the other runs do.
"""

import math

import numpy as np

PERCENTILE = {"median": 50.0, "p95": 95.0, "max": 100.0}


def _number(value):
    if value is None:
        return math.nan
    value = float(value)
    return value if math.isfinite(value) else math.nan


def run_scores(rows, objective):
    """(scores, efforts of the successful runs) of a list of campaign rows."""
    scores, efforts = [], []
    for row in rows:
        value = _number(row.get(objective.metric))
        ok = bool(row.get("success")) and math.isfinite(value)
        scores.append(value if ok else objective.failure_value)
        if ok:
            effort = _number(row.get("control_effort_N_s"))
            efforts.append(effort if math.isfinite(effort) else 0.0)
    return scores, efforts


def objective_value(rows, objective):
    """J of the rows (see the module docstring); NaN for no rows."""
    scores, efforts = run_scores(rows, objective)
    if not scores:
        return math.nan
    if objective.statistic == "mean":
        stat = float(np.mean(scores))
    else:
        stat = float(np.percentile(scores, PERCENTILE[objective.statistic]))
    effort = float(np.mean(efforts)) if efforts else 0.0
    return stat + objective.effort_weight * effort


def failed_fraction(rows, objective):
    """The fraction of the rows that scored as failures."""
    scores, efforts = run_scores(rows, objective)
    return 1.0 - len(efforts) / len(scores) if scores else math.nan
