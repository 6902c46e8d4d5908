"""The comparison's figures: per mission and model error, the seed-0 run of every entry re-run
with its time series and overlaid (plan view, 3-D path, cross-track error against time), and
box plots of the per-seed metrics where a mission has more than one seed."""

import numpy as np
from matplotlib.figure import Figure

from ..batch import variant
from ..campaign.sampling import draw
from ..compare.table import DIVERGED
from ..core import metrics
from ..sim import simulate
from .decimation import stride_indices
from .style import DPI, save
from .task import height_label

BOX_METRICS = tuple(
    (m.name, f"{m.label} ({m.unit})")
    for m in metrics.RUN
    if m.name in ("rms_cross_track_m", "max_cross_track_m", "completion_time_s", "control_effort_N_s")
)
"""The metrics the box plots show, labelled from the one metrics table (core/metrics.py)."""


def seed0_mission(cell):
    """The mission of the cell's seed-0 run, exactly as the campaign ran it."""
    return variant(cell.campaign.base, draw(cell.campaign, 0).overrides)


def seed0_results(comparison, between=None):
    """{cell key: Result with time series} of every cell's seed-0 run; between() is called before
    each run (the command's safe point to stop at)."""
    results = {}
    for cell in comparison.cells:
        if between is not None:
            between()
        results[cell.key] = simulate(seed0_mission(cell), notice=None)
    return results


def saturation(result):
    """Largest fraction of steps any force axis or actuator channel was at its limit."""
    values = list(np.asarray(result.saturated_fraction, dtype=float))
    values += [float(v) for v in result.actuator_saturated_fraction.values()]
    return max(values) if values else 0.0


def cross_track(result):
    """Distance from the straight leg (previous waypoint or start -> active waypoint) per sample."""
    pos = np.asarray(result.x[:, :3], dtype=float)
    wp = np.asarray(result.waypoints, dtype=float)
    active = np.clip(np.asarray(result.active, dtype=int), 0, len(wp) - 1)
    end = wp[active]
    start = np.where((active > 0)[:, None], wp[np.maximum(active - 1, 0)], pos[:1])
    d = end - start
    r = pos - start
    length2 = (d * d).sum(axis=1)
    s = np.where(length2 > 0, (r * d).sum(axis=1) / np.where(length2 > 0, length2, 1.0), 0.0)
    return np.linalg.norm(r - s[:, None] * d, axis=1)


def _finite_path(result):
    pos = np.asarray(result.x[:, :3], dtype=float)
    pos = pos[np.isfinite(pos).all(axis=1)]
    return pos[stride_indices(len(pos))] if len(pos) else pos


def _label(comparison, entry, result):
    """The entry's label, with how the run ended unless it hit every waypoint."""
    if result.ok:
        return comparison.label(entry)
    return f"{comparison.label(entry)} ({'diverged' if result.message in DIVERGED else 'missed waypoints'})"


def _colors(n):
    from matplotlib import colormaps

    cmap = colormaps["tab10"]
    return [cmap(i % 10) for i in range(n)]


def _within(ax, wp, pad=0.25):
    """Keep the axes on the waypoints (plus a margin), so a diverged run does not hide the others."""
    lo, hi = wp.min(axis=0), wp.max(axis=0)
    span = np.maximum(hi - lo, 1.0)
    return lo - pad * span, hi + pad * span


def overlay_figures(comparison, results, mission, setting):
    """(plan view, 3-D path, cross-track against time) of the seed-0 runs of every entry;
    pose-task entries drawn solid, path-following entries dashed."""
    entries = [e for e in comparison.spec.entries if (e, mission, setting) in results]
    colors = _colors(len(entries))
    styles = {e: "--" if comparison.cell(e, mission, setting).campaign.base.follows_path else "-" for e in entries}
    any_result = results[(entries[0], mission, setting)]
    wp = np.asarray(any_result.waypoints, dtype=float)
    start = np.asarray(any_result.x[0, :3], dtype=float)
    legs = np.vstack([start, wp])
    title = f"{mission}, model error {setting}: seed 0"

    plan = Figure(figsize=(7.5, 7.0), dpi=DPI)
    ax = plan.add_subplot()
    ax.plot(legs[:, 1], legs[:, 0], ls="--", lw=0.8, color="0.5", label="waypoint legs")
    ax.scatter(wp[:, 1], wp[:, 0], s=20, color="k", zorder=5)
    for entry, color in zip(entries, colors):
        result = results[(entry, mission, setting)]
        pos = _finite_path(result)
        ax.plot(pos[:, 1], pos[:, 0], lw=1.1, ls=styles[entry], color=color, label=_label(comparison, entry, result))
        if not result.ok and len(pos):
            ax.scatter([pos[-1, 1]], [pos[-1, 0]], marker="x", s=60, color=color, zorder=6)
    lo, hi = _within(ax, legs)
    ax.set_xlim(lo[1], hi[1])
    ax.set_ylim(lo[0], hi[0])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("y (m, east)")
    ax.set_ylabel("x (m, north)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(fontsize=7, loc="best")
    ax.set_title(f"plan view, {title}", fontsize=10)

    path3d = Figure(figsize=(8.0, 6.6), dpi=DPI)
    ax3 = path3d.add_subplot(projection="3d")
    ax3.plot(legs[:, 0], legs[:, 1], -legs[:, 2], ls="--", lw=0.8, color="0.5", label="waypoint legs")
    for entry, color in zip(entries, colors):
        result = results[(entry, mission, setting)]
        pos = _finite_path(result)
        ax3.plot(
            pos[:, 0],
            pos[:, 1],
            -pos[:, 2],
            lw=1.0,
            ls=styles[entry],
            color=color,
            label=_label(comparison, entry, result),
        )
    ax3.set_xlim(lo[0], hi[0])
    ax3.set_ylim(lo[1], hi[1])
    ax3.set_zlim(-hi[2], -lo[2])
    ax3.set_xlabel("x (m, north)")
    ax3.set_ylabel("y (m, east)")
    ax3.set_zlabel(height_label(any_result, tex=True))
    ax3.legend(fontsize=7, loc="upper left")
    ax3.set_title(f"3-D path, {title}", fontsize=10)

    xt = Figure(figsize=(8.0, 4.0), dpi=DPI)
    axt = xt.add_subplot()
    for entry, color in zip(entries, colors):
        result = results[(entry, mission, setting)]
        y = cross_track(result)
        i = stride_indices(len(y))
        axt.plot(result.t[i], y[i], lw=1.0, ls=styles[entry], color=color, label=_label(comparison, entry, result))
    axt.set_yscale("symlog", linthresh=1e-3)
    axt.set_xlabel("t (s)")
    axt.set_ylabel("cross-track error (m)")
    axt.grid(True, lw=0.4, alpha=0.5)
    axt.legend(fontsize=7, loc="best")
    axt.set_title(f"cross-track error, {title}", fontsize=10)
    xt.tight_layout()
    return plan, path3d, xt


def _mark_failures(ax, rows, entries, metric):
    """Red crosses at the failed runs' values over an entry's box; an entry with no finite value
    gets a red cross at the panel's foot and "no value (k/n failed)", so an entry that failed
    every seed is never a blank column."""
    from matplotlib.transforms import blended_transform_factory

    foot = blended_transform_factory(ax.transData, ax.transAxes)
    for j, entry in enumerate(entries, start=1):
        runs = [r for r in rows if r["entry"] == entry]
        values = [r[metric] for r in runs if r[metric] is not None and np.isfinite(r[metric])]
        bad = [r[metric] for r in runs if not r["success"] and r[metric] is not None and np.isfinite(r[metric])]
        if bad:
            ax.plot([j] * len(bad), bad, ls="none", marker="x", ms=7, color="tab:red", zorder=4)
        if not values:
            failed = sum(not r["success"] for r in runs)
            ax.plot([j], [0.08], transform=foot, ls="none", marker="x", ms=9, color="tab:red", zorder=4)
            ax.text(
                j,
                0.16,
                f"no value ({failed}/{len(runs)} failed)" if failed else "no value",
                transform=foot,
                ha="center",
                fontsize=7,
                color="tab:red",
            )


def box_figure(comparison, rows, mission, setting):
    """Box plots over the seeds of the table's metrics, one box per entry (None with one seed)."""
    mine = [r for r in rows if r["mission"] == mission and r["setting"] == setting]
    entries = [e for e in comparison.spec.entries if any(r["entry"] == e for r in mine)]
    if max((sum(r["entry"] == e for r in mine) for e in entries), default=0) < 2:
        return None
    fig = Figure(figsize=(11.0, 3.2 * len(BOX_METRICS)), dpi=DPI)
    for k, (metric, label) in enumerate(BOX_METRICS):
        ax = fig.add_subplot(len(BOX_METRICS), 1, k + 1)
        data = [
            [r[metric] for r in mine if r["entry"] == e and r[metric] is not None and np.isfinite(r[metric])]
            for e in entries
        ]
        ax.boxplot([d if d else [np.nan] for d in data], tick_labels=[comparison.label(e) for e in entries])
        _mark_failures(ax, mine, entries, metric)
        ax.set_ylabel(label, fontsize=8)
        ax.tick_params(axis="x", labelsize=7, rotation=15)
        ax.grid(True, axis="y", lw=0.4, alpha=0.5)
    fig.suptitle(f"{mission}, model error {setting}: over {len(mine) // len(entries)} current seeds", fontsize=10)
    fig.tight_layout()
    return fig


def write_figures(comparison, rows, results, folder, between=None):
    """Every figure as PNG into folder/figures; the written paths. between() is called before each
    mission's figures (the command's safe point to stop at)."""
    out = folder / "figures"
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for mission in comparison.missions:
        for setting in comparison.spec.model_errors:
            if not any(k[1:] == (mission, setting) for k in results):
                continue
            if between is not None:
                between()
            names = ("plan", "path3d", "cross_track")
            for name, fig in zip(names, overlay_figures(comparison, results, mission, setting)):
                written.append(save(fig, out / f"{mission}.{setting}.{name}.png"))
            box = box_figure(comparison, rows, mission, setting)
            if box is not None:
                written.append(save(box, out / f"{mission}.{setting}.box.png"))
    return written
