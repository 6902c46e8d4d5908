"""Several runs' trajectories in one figure (a batch's sweep, re-run campaign runs): ``Runs.plot()``."""

import numpy as np
from matplotlib.figure import Figure

from .style import DPI


def overlay_figure(results, labels=None):
    """The plan view (north against east) and the depth over time of every run, one colour a run,
    with the waypoints of each distinct waypoint set numbered from 1.

    Parameters
    ----------
    results : sequence of Result
        Runs with their time series (NED, m).
    labels : sequence of str, optional
        One legend entry a run (default: ``run k: mission``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    labels = list(labels) if labels is not None else [f"run {k}: {r.mission}" for k, r in enumerate(results, 1)]
    fig = Figure(figsize=(11.0, 5.0), dpi=DPI)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.11, top=0.8, wspace=0.25)
    plan, depth = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.3]})
    drawn = []
    for k, (result, label) in enumerate(zip(results, labels)):
        x = np.asarray(result.x, dtype=float)
        color = f"C{k % 10}"
        plan.plot(x[:, 1], x[:, 0], lw=1.2, color=color, label=label)
        depth.plot(result.t, x[:, 2], lw=1.2, color=color)
        wp = np.asarray(result.waypoints, dtype=float).reshape(-1, 3)
        if not any(wp.shape == w.shape and np.array_equal(wp, w) for w in drawn):
            drawn.append(wp)
            plan.scatter(wp[:, 1], wp[:, 0], s=24, color="k", zorder=5)
            for j, point in enumerate(wp, start=1):
                plan.annotate(str(j), (point[1], point[0]), xytext=(4, 4), textcoords="offset points", fontsize=8)
    plan.set_xlabel("east y (m)")
    plan.set_ylabel("north x (m)")
    plan.set_aspect("equal", adjustable="datalim")
    depth.set_xlabel("time t (s)")
    depth.set_ylabel("depth z (m, down)")
    depth.invert_yaxis()
    for ax in (plan, depth):
        ax.grid(True, lw=0.4, alpha=0.5)
    fig.legend(loc="upper center", ncol=min(4, max(len(labels), 1)), fontsize=8, frameon=False)
    return fig
