"""Figures of one run (matplotlib, no pyplot): the paper's figure set and a plan view.

``run_figures(result)`` returns them by name; ``save_figures(result, folder)`` writes:

====================  ==========================================  ===================
file                  content                                     paper (Case 1 / 2)
====================  ==========================================  ===================
trajectory_3d.png     3-D path, waypoints numbered (1-based)      Fig. 2 / Fig. 18
plan_view.png         north vs east (extra, not in the paper)     --
position_errors.png   e_x, e_y, e_z; log distance vs 0.1 m        Figs. 3-5 / 19-21
                      (pose task only)
track_errors.png      along-track position, cross- and            --
                      vertical-track errors (m); log distance
                      vs the switching radius (path following
                      only, in place of the above)
attitude.png          phi, theta, psi (deg, wrapped to +-180),    Figs. 6-8 / 22-24
                      eta_d dashed
forces.png            F_x, F_y, F_z (earth frame, N)              Figs. 9-11 / 25-27
moments.png           tau_phi, tau_theta, tau_psi (N m)           Figs. 12-14 / 28-30
current.png           v_c north/east/down (m/s); only with one    Figs. 15-17
thrusters.png         each thruster's commanded and actual force  --
                      against its limits (N); only with thrusters
crab_angles.png       ALOS's crab-angle estimates, true ones      --
fins.png              speed, rudder and stern planes, propeller   --
====================  ==========================================  ===================

Which set a run gets is chosen by its task (``.task``: the guidance mode's registry trait):
path following (alos, los) shows the track errors of the active leg and the crab angles, the
pose task the position errors e = eta - eta_d; the fins come with a fin-steered vehicle (as
MSS SIMremus100.m's figures), the thrusters with a thruster run. The true crab angles are
those of the current on the active leg (``auvguide.path_following``).

For a paper: ``FigureSet.save(folder, formats=("pdf", "svg", "png"), dpi=300, titles=False)``
writes every figure in each format, without the title lines above the panels (the page cropped
to the panels). Titles never cite the paper's figure numbers unless asked (``paper_refs=True``).

Each builder returns a ``matplotlib.figure.Figure`` (no global figure state). Long
series are drawn decimated (see :mod:`.decimation`); the data are untouched.

Frames: the time series are plotted as stored (NED, z down; e = eta - eta_d, the
paper's eq. 10); angles are drawn wrapped to (-180, 180] deg, the line broken where it
wraps. ``paper_frame`` only concerns the vertical axis of the 3-D trajectory: with
``paper_frame=True`` it is the height -z (up, as the paper draws it: a dive goes down the
plot), otherwise the NED z (depth) on an inverted axis; the axis label says which, in the
mission file's frame (``frame: paper``: its z, up; ``ned``: the height -z of NED).

The README's Case 1 figure (docs/case1_trajectory.png) is regenerated with::

    python -c "import auvguide as ag; from auvguide.plots import save, trajectory_figure; \
save(trajectory_figure(ag.simulate('case1')), 'docs/case1_trajectory.png')"
"""

import gc
from math import ceil
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import NullLocator
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the "3d" projection)

from .decimation import envelope, finite, stride_indices
from .style import COLORS, DPI, check_formats, save, scaled, stacked
from .task import PATH, height_label, radius_label, run_task

MAX_WP_LABELS = 12  # number at most this many waypoints, else every k-th

# Paper figure numbers per case, by file.
_PAPER_FIGS = {
    "case1": {
        "trajectory": "Fig. 2",
        "errors": "Figs. 3-5",
        "attitude": "Figs. 6-8",
        "forces": "Figs. 9-11",
        "moments": "Figs. 12-14",
        "current": "Figs. 15-17",
    },
    "case2": {
        "trajectory": "Fig. 18",
        "errors": "Figs. 19-21",
        "attitude": "Figs. 22-24",
        "forces": "Figs. 25-27",
        "moments": "Figs. 28-30",
    },
}

_HIT_STYLE = dict(colors="0.72", linestyles="-", linewidths=0.6, zorder=0)
_C = ("tab:blue", "tab:orange", "tab:green")


def _wrap(a):
    """Angle(s) wrapped to (-pi, pi]."""
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


def _case(result):
    name = str(result.mission).lower()
    for key in _PAPER_FIGS:
        if name == key or name.startswith((key + "-", key + "_")):
            return key
    return None


def _title(result, what, key, paper_refs=False):
    """The figure's title: mission, content, how the run ended; the paper's figure numbers only
    with paper_refs (for a reproduction of the paper's cases)."""
    ref = _PAPER_FIGS.get(_case(result), {}).get(key) if paper_refs else None
    title = f"{result.mission}: {what}" + (f" (cf. paper {ref})" if ref else "")
    notes = []
    if getattr(result, "message", "finished") != "finished":
        notes.append(f"stopped: {result.message}")
    missed = result.missed()
    if missed:
        notes.append("missed waypoints: " + _number_list(missed))
    return title + ("\n" + "; ".join(notes) if notes else "")


def _number_list(numbers, limit=12):
    numbers = list(map(str, numbers))
    return ", ".join(numbers if len(numbers) <= limit else numbers[:limit] + ["..."])


def _label_every(n):
    return 1 if n <= MAX_WP_LABELS else int(ceil(n / 10.0))


def _labelled(n):
    """0-based waypoint indices that get a number: all, or every k-th plus first and last."""
    k = _label_every(n)
    return sorted(set(range(0, n, k)) | ({n - 1} if n else set()))


def _hit_times(result):
    h = np.asarray(result.hit_time, dtype=float)
    idx = np.flatnonzero(np.isfinite(h))
    return idx, h[idx]


def _mark_hits(axes, result, label_top=True):
    """Thin grey vertical lines at the waypoint hit times; numbers above the top panel."""
    idx, times = _hit_times(result)
    if len(times) == 0:
        return
    style = dict(_HIT_STYLE, colors="0.84") if len(times) > 20 else _HIT_STYLE
    for ax in axes:
        ax.vlines(times, 0, 1, transform=ax.get_xaxis_transform(), **style)
    if label_top:
        ax = axes[0]
        show = set(_labelled(len(result.waypoints)))
        tr = ax.get_xaxis_transform()
        for i, t in zip(idx, times):
            if i in show:
                ax.text(
                    t, 1.01, str(i + 1), transform=tr, ha="center", va="bottom", fontsize=7, color="0.35", clip_on=False
                )


def _time_limits(axes, t):
    if len(t) > 1 and np.isfinite(t[[0, -1]]).all() and t[-1] > t[0]:
        axes[-1].set_xlim(t[0], t[-1])


def _hit_note(result):
    n_wp = len(result.waypoints)
    k = _label_every(n_wp)
    every = "" if k == 1 else f", every {k}th numbered"
    return f"grey lines: waypoint hits ({int(result.hit.sum())}/{n_wp}{every})"


# ---------------------------------------------------------------------------- figures


def _distance_panel(ax, result, t, fallback=None):
    """The distance to the active waypoint (log) against the hit radius of the run's task: what
    the hit test uses, invisible on a linear axis spanning hundreds of metres."""
    floor = 1e-6
    wp = np.asarray(result.waypoints, dtype=float)
    active = np.clip(np.asarray(result.active, dtype=np.int64), 0, max(len(wp) - 1, 0))
    if len(wp) and len(active) == len(t):
        diff = np.asarray(result.x[:, :3], dtype=float) - wp[active]
    elif fallback is not None:
        diff = np.asarray(fallback, dtype=float)
    else:
        diff = np.full((len(t), 3), np.nan)
    dist = np.sqrt(np.einsum("ij,ij->i", diff, diff))
    ax.plot(*envelope(t, np.maximum(dist, floor)), lw=1.0, color="tab:purple", label="distance to active waypoint")
    ax.set_yscale("log")
    ax.yaxis.set_minor_locator(NullLocator())  # 8 minor ticks a decade cost more than they tell
    radius = float(result.hit_radius_m)
    ax.axhline(radius, color="tab:green", lw=1.0, ls="--", label=radius_label(result))
    idx, times = _hit_times(result)
    closest = np.asarray(result.closest, dtype=float)[idx]
    if len(times):
        # At the hit sample the record already refers to the next waypoint, so mark the
        # closest approach to the waypoint that was hit (just under the radius).
        ax.plot(
            times,
            np.maximum(np.where(np.isfinite(closest), closest, radius), floor),
            ls="none",
            marker="v",
            ms=4,
            color="tab:red",
            label="hit (closest approach)",
        )
    good = np.concatenate([dist, closest])
    good = good[np.isfinite(good) & (good > 0)]
    if len(good):
        lo = max(floor, min(good.min(), radius) / 3.0)
        ax.set_ylim(lo, max(good.max(), radius) * 40.0)  # headroom for the legend
        ax.axhspan(lo, radius, color="tab:green", alpha=0.12, lw=0)
    ax.set_ylabel("distance (m, log)")
    ax.legend(loc="upper right", fontsize=8, ncol=3)


def _vertical(z_ned, paper_frame, result=None):
    """(values, label) for the vertical position axis: upward (-z, labelled in the mission
    file's frame, ``task.height_label``) or the NED z (depth, down)."""
    z_ned = np.asarray(z_ned, dtype=float)
    if paper_frame:
        return -z_ned, height_label(result, tex=True)
    return z_ned, "z (m, NED: depth, down)"


def _waypoint_labels(pts, tol=1e-3):
    """[(index, text)] for the waypoints to number; ones closer than tol share a label ("2, 6").

    pts: (n, k) positions as drawn (3-D, or north/east for the plan view).
    """
    groups = []  # [(position, [indices])]
    for j in _labelled(len(pts)):
        for p, js in groups:
            if np.linalg.norm(pts[j] - p) <= tol:
                js.append(j)
                break
        else:
            groups.append((pts[j], [j]))
    return [(js[0], ", ".join(str(j + 1) for j in js)) for _, js in groups]


def _span(pts):
    pts = np.asarray(pts, dtype=float)
    if not len(pts) or not np.isfinite(pts).all():
        return 1.0
    return float(np.max(np.ptp(pts, axis=0))) or 1.0


def _path(result):
    """Decimated positions (NED) for drawing a path, and the first and last finite ones."""
    pos = np.asarray(result.x[:, :3], dtype=float)
    ok = np.isfinite(pos).all(axis=1)
    good = np.flatnonzero(ok)
    ends = (pos[good[0]], pos[good[-1]]) if len(good) else (None, None)
    i = stride_indices(len(pos))
    return finite(pos[i]), ends


def trajectory_figure(result, paper_frame=True, paper_refs=False):
    """The 3-D trajectory (paper Figs. 2 and 18).

    paper_frame=True: vertical axis the height -z (the paper's sign); otherwise NED z (depth)
    on an inverted axis. Either way a dive goes down the plot. paper_refs: cite the paper's
    figure number in the title (Case 1 and 2).
    """
    pos, (first, last) = _path(result)
    z, zlabel = _vertical(pos[:, 2], paper_frame, result)
    wp = np.asarray(result.waypoints, dtype=float)
    wz, _ = _vertical(wp[:, 2], paper_frame)
    hit = result.hit

    fig = Figure(figsize=(8.0, 6.6), dpi=DPI)
    ax = fig.add_axes((0.0, 0.0, 0.93, 0.9), projection="3d")
    ax.plot(wp[:, 0], wp[:, 1], wz, ls="--", lw=0.8, color="0.55", label="waypoint legs")
    ax.plot(pos[:, 0], pos[:, 1], z, lw=1.4, color="tab:blue", label="AUV path")
    ax.scatter(
        wp[hit, 0],
        wp[hit, 1],
        wz[hit],
        s=28,
        marker="o",
        color="tab:red",
        depthshade=False,
        label=f"waypoint (hit; {radius_label(result)})",
    )
    if (~hit).any():
        ax.scatter(
            wp[~hit, 0], wp[~hit, 1], wz[~hit], s=50, marker="x", color="k", depthshade=False, label="waypoint (missed)"
        )
    for j, text in _waypoint_labels(wp, tol=1e-3 * _span(wp)):
        ax.text(wp[j, 0], wp[j, 1], wz[j], "  " + text, fontsize=9, color="darkred")
    if first is not None:
        for p, kw in (
            (first, dict(s=70, marker="^", color="tab:green", label="start")),
            (last, dict(s=45, marker="s", color="k", label="end")),
        ):
            pz, _ = _vertical(p[2:3], paper_frame)
            ax.scatter([p[0]], [p[1]], pz, depthshade=False, **kw)
    ax.set_xlabel("x (m, north)")
    ax.set_ylabel("y (m, east)")
    ax.set_zlabel(zlabel)
    if not paper_frame:
        ax.invert_zaxis()
    ax.set_box_aspect((1.0, 1.0, 0.7), zoom=0.95)
    ax.view_init(elev=22, azim=-60)
    ax.legend(loc="upper left", fontsize=8, bbox_to_anchor=(0.02, 0.98))
    n = len(wp)
    k = _label_every(n)
    sub = f"{n} waypoints" + ("" if k == 1 else f", every {k}th numbered")
    fig.suptitle(_title(result, f"3-D trajectory ({sub})", "trajectory", paper_refs), fontsize=11, y=0.98, va="top")
    return fig


def plan_view_figure(result, paper_refs=False):
    """North vs east (north up, east right), waypoints numbered."""
    pos, (first, last) = _path(result)
    wp = np.asarray(result.waypoints, dtype=float)
    hit = result.hit
    fig = Figure(figsize=(7.0, 7.0), dpi=DPI)
    fig.subplots_adjust(left=0.12, right=0.96, bottom=0.08, top=0.9)
    ax = fig.add_subplot()
    ax.plot(wp[:, 1], wp[:, 0], ls="--", lw=0.8, color="0.55", label="waypoint legs")
    ax.plot(pos[:, 1], pos[:, 0], lw=1.3, color="tab:blue", label="AUV path")
    ax.scatter(wp[hit, 1], wp[hit, 0], s=28, color="tab:red", zorder=5, label=f"waypoint (hit; {radius_label(result)})")
    if (~hit).any():
        ax.scatter(wp[~hit, 1], wp[~hit, 0], s=50, marker="x", color="k", zorder=5, label="waypoint (missed)")
    for j, text in _waypoint_labels(wp[:, :2], tol=0.04 * _span(wp[:, :2])):
        ax.annotate(text, (wp[j, 1], wp[j, 0]), xytext=(4, 4), textcoords="offset points", fontsize=9, color="darkred")
    if first is not None:
        ax.scatter([first[1]], [first[0]], s=70, marker="^", color="tab:green", zorder=6, label="start")
        ax.scatter([last[1]], [last[0]], s=45, marker="s", color="k", zorder=6, label="end")
    ax.set_xlabel("y (m, east)")
    ax.set_ylabel("x (m, north)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(
        loc="lower center",
        bbox_to_anchor=(0.5, 1.0),
        fontsize=8,
        ncol=5,
        frameon=False,
        handlelength=1.6,
        columnspacing=1.0,
    )
    fig.suptitle(_title(result, "plan view (north up)", "plan", paper_refs), fontsize=11, y=0.99, va="top")
    return fig


def position_errors_figure(result, paper_refs=False):
    """e_x, e_y, e_z (m) vs time, and the distance to the active waypoint on a log scale.

    e = eta - eta_d as recorded (the paper's eq. 10). The linear panels read like the
    paper's Figs. 3-5. The bottom panel shows what the hit test uses, the distance to
    the active waypoint, against the acceptance radius (0.1 m in the paper), which is
    invisible on a linear axis spanning hundreds of metres. In paper mode eta_d is the
    waypoint, so that distance is ||e_p||; in smooth mode it is not (e is the error to
    the moving reference).
    """
    t = np.asarray(result.t, dtype=float)
    e = np.asarray(result.e[:, :3], dtype=float)
    fig, axes = stacked(4, height=1.9)
    for k, (ax, name) in enumerate(zip(axes[:3], ("x", "y", "z"))):
        tk, yk = envelope(t, e[:, k])
        f, prefix = scaled(yk)
        ax.plot(tk, yk * f, lw=1.1, color=COLORS[k])
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(f"$e_{name}$ ({prefix}m)")
    _distance_panel(axes[3], result, t, e)
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(
        _title(result, r"position errors $e = \eta - \eta_d$ (NED)", "errors", paper_refs) + "\n" + _hit_note(result),
        fontsize=11,
        y=0.99,
        va="top",
    )
    return fig


def wrapped_deg(t, angle):
    """(t, angle in deg wrapped to (-180, 180]) with a NaN sample inserted wherever the wrapped
    angle jumps by more than 180 deg, so a drawn line breaks there instead of crossing the panel.

    angle: rad, as recorded (unwrapped or not); t: the times of its samples.
    """
    t = np.asarray(t, dtype=float)
    a = np.degrees(_wrap(np.asarray(angle, dtype=float)))
    jumps = np.flatnonzero(np.abs(np.diff(a)) > 180.0) + 1
    if not len(jumps):
        return t, a
    return np.insert(t, jumps, np.nan), np.insert(a, jumps, np.nan)


def attitude_figure(result, paper_refs=False):
    """phi, theta, psi (deg) vs time, the desired values (eta_d) dashed.

    Every angle is drawn wrapped to (-180, 180] deg (``wrapped_deg``), so a vehicle that circles
    (Case 2) keeps roll and pitch readable instead of a yaw drifting to thousands of degrees.
    """
    t = np.asarray(result.t, dtype=float)
    ang = np.array(result.x[:, 3:6], dtype=float)
    des = np.array(result.eta_d[:, 3:6], dtype=float)
    psi = ang[:, 2]
    ok = np.isfinite(psi)
    psi[ok] = np.unwrap(psi[ok])  # continuous for the decimation; wrapped again when drawn
    des[:, 2] = psi + _wrap(des[:, 2] - psi)
    names = (r"roll $\phi$ ({}deg)", r"pitch $\theta$ ({}deg, + nose up)", r"yaw $\psi$ ({}deg)")
    fig, axes = stacked(3)
    for k, ax in enumerate(axes):
        (ta, a), (td, d) = (wrapped_deg(*envelope(t, y[:, k])) for y in (ang, des))
        f, prefix = scaled(a, d) if k < 2 else (1.0, "")
        ax.plot(ta, a * f, lw=1.2, color=COLORS[k])
        ax.plot(td, d * f, lw=1.0, ls="--", color="k")
        ax.set_ylabel(names[k].format(prefix))
    axes[2].set_ylim(-190.0, 190.0)
    axes[2].set_yticks([-180, -90, 0, 90, 180])
    # One legend for all panels, above them (loc="best" is slow on long lines and may
    # still cover data).
    fig.legend(
        handles=[
            Line2D([], [], color="0.3", lw=1.2, label="actual (solid)"),
            Line2D([], [], color="k", lw=1.0, ls="--", label=r"desired $\eta_d$"),
        ],
        loc="upper right",
        bbox_to_anchor=(0.975, 0.995),
        fontsize=8,
        ncol=1,
    )
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(
        _title(result, "attitude (wrapped to \u00b1180\u00b0)", "attitude", paper_refs) + "\n" + _hit_note(result),
        fontsize=11,
        y=0.99,
        va="top",
    )
    return fig


def _three(result, data, labels, what, key, paper_refs=False):
    t = np.asarray(result.t, dtype=float)
    data = np.asarray(data, dtype=float)
    fig, axes = stacked(3)
    for k, ax in enumerate(axes):
        tk, yk = envelope(t, data[:, k])
        f, prefix = scaled(yk)
        ax.plot(tk, yk * f, lw=1.1, color=COLORS[k])
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(labels[k].format(prefix))
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(_title(result, what, key, paper_refs) + "\n" + _hit_note(result), fontsize=11, y=0.99, va="top")
    return fig


def forces_figure(result, paper_refs=False):
    """F_x, F_y, F_z (N, earth frame: tau_eta[:, :3]) vs time."""
    return _three(
        result,
        result.tau_eta[:, :3],
        ("$F_x$ ({}N, north)", "$F_y$ ({}N, east)", "$F_z$ ({}N, down)"),
        "control forces, earth frame (NED)",
        "forces",
        paper_refs,
    )


def moments_figure(result, paper_refs=False):
    """tau_phi, tau_theta, tau_psi (N m, tau_eta[:, 3:]) vs time."""
    return _three(
        result,
        result.tau_eta[:, 3:],
        (r"$\tau_\phi$ ({}N m)", r"$\tau_\theta$ ({}N m)", r"$\tau_\psi$ ({}N m)"),
        "applied moments, earth frame (NED)",
        "moments",
        paper_refs,
    )


def current_figure(result, paper_refs=False):
    """Current velocity components in {n} (m/s) vs time."""
    return _three(
        result,
        result.v_c,
        ("$v_c$ north ({}m/s)", "$v_c$ east ({}m/s)", "$v_c$ down ({}m/s)"),
        f"ocean current ({result.current_model})",
        "current",
        paper_refs,
    )


def thruster_count(result):
    """Number of thrusters whose forces the run recorded (0 for other actuator models)."""
    names = set(result.actuator_columns)
    n = 0
    while f"f{n + 1}_cmd_N" in names and f"f{n + 1}_N" in names:
        n += 1
    return n


def thruster_names(result):
    """The thrusters' names as the vehicle file gives them (``thrusters[k].name``, e.g. RexROV 2's
    thruster_0 .. thruster_5), in the recorded order; "thruster k" (1-based) when the vehicle
    file cannot be read here (a run folder from elsewhere)."""
    from ..errors import InputError
    from ..vehicles.loader import load_vehicle

    n = thruster_count(result)
    settings = getattr(result, "settings", None) or {}
    try:
        vehicle = load_vehicle(settings.get("vehicle") or result.vehicle)
        names = [str(name) for name in vehicle.thrusters.names]
    except (InputError, OSError, AttributeError, TypeError):
        names = []
    return names if len(names) == n else [f"thruster {i + 1}" for i in range(n)]


def saturated_intervals(t, force, bounds, tol=1e-6, gap=None):
    """[(start, end)] of the times a thruster's actual force was at one of its limits (within
    tol relative to the limit), intervals closer than gap merged (default: 1/2000 of the run)."""
    t = np.asarray(t, dtype=float)
    f = np.asarray(force, dtype=float)
    lo, hi = bounds
    at = np.zeros(len(f), dtype=bool)
    for b in (lo, hi):
        if b is not None and np.isfinite(b) and b != 0.0:
            at |= np.abs(f - b) <= tol * abs(b)
    if not at.any():
        return []
    edges = np.flatnonzero(np.diff(np.concatenate([[0], at.astype(np.int8), [0]])))
    starts, ends = edges[::2], edges[1::2] - 1
    if gap is None:
        gap = (t[-1] - t[0]) / 2000.0 if len(t) > 1 else 0.0
    out = []
    for a, b in zip(t[starts], t[ends]):
        if out and a - out[-1][1] <= gap:
            out[-1] = (out[-1][0], b)
        else:
            out.append((a, b))
    return out


def thrusters_figure(result, paper_refs=False):
    """Each thruster's commanded (black, dashed, drawn on top) and actual (colour) force, N, vs
    time, one panel per thruster named as in the vehicle file; its reverse and forward limits
    dotted and labelled with their values, the intervals at a limit shaded."""
    n = thruster_count(result)
    if n == 0:
        raise ValueError(f"{result.mission}: the run recorded no thruster forces (actuator model not thrusters)")
    t = np.asarray(result.t, dtype=float)
    column = {name: k for k, name in enumerate(result.actuator_columns)}
    data = np.asarray(result.actuators, dtype=float)
    names = thruster_names(result)
    fig, axes = stacked(n, height=1.3)
    fig.subplots_adjust(right=1 - 0.95 / 8.0)  # room for the limits' values on the right
    shaded = False
    for i, ax in enumerate(axes):
        actual = data[:, column[f"f{i + 1}_N"]]
        (tc, fc), (ta, fa) = envelope(t, data[:, column[f"f{i + 1}_cmd_N"]]), envelope(t, actual)
        ax.plot(ta, fa, lw=1.6, color=COLORS[i % len(COLORS)], zorder=2)
        ax.plot(tc, fc, lw=0.9, ls="--", color="k", zorder=3)
        bounds = result.actuator_limits.get(f"thruster_{i + 1}")
        if bounds is not None:
            for b in bounds:
                if b is None or not np.isfinite(b):
                    continue
                ax.axhline(b, color="tab:red", lw=0.8, ls=":", zorder=1)
                ax.annotate(
                    f"{b:+.4g} N",
                    (1.0, b),
                    xycoords=("axes fraction", "data"),
                    xytext=(3, 0),
                    textcoords="offset points",
                    va="center",
                    fontsize=7,
                    color="tab:red",
                    annotation_clip=False,
                )
            finite_bounds = [b for b in bounds if b is not None and np.isfinite(b)]
            if finite_bounds:
                top, bottom = (
                    max(finite_bounds + [np.nanmax(fa, initial=0.0)]),
                    min(finite_bounds + [np.nanmin(fa, initial=0.0)]),
                )
                pad = 0.12 * (top - bottom or 1.0)
                ax.set_ylim(bottom - pad, top + pad)
            for a, b in saturated_intervals(t, actual, bounds):
                ax.axvspan(a, b, color="tab:red", alpha=0.15, lw=0, zorder=0)
                shaded = True
        ax.set_ylabel(f"{names[i]}\n(N)", fontsize=8)
        ax.tick_params(labelsize=7)
    handles = [
        Line2D([], [], color="0.3", lw=1.6, label="actual"),
        Line2D([], [], color="k", lw=0.9, ls="--", label="commanded"),
        Line2D([], [], color="tab:red", lw=0.8, ls=":", label="limits"),
    ]
    if shaded:
        from matplotlib.patches import Patch

        handles.append(Patch(color="tab:red", alpha=0.15, lw=0, label="at a limit"))
    fig.legend(handles=handles, loc="upper right", bbox_to_anchor=(0.975, 0.995), fontsize=7, ncol=2)
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(
        _title(result, "thruster forces", "thrusters", paper_refs) + "\n" + _hit_note(result),
        fontsize=11,
        y=0.99,
        va="top",
    )
    return fig


def _guidance(result, name):
    return np.asarray(result.guidance[:, list(result.guidance_columns).index(name)], dtype=float)


def _actuator(result, name):
    return np.asarray(result.actuators[:, list(result.actuator_columns).index(name)], dtype=float)


def _panels(result, series, labels, what, legend=True, paper_refs=False, axes_hook=None):
    """Stacked panels; series[k] is a list of (y, label, style) drawn over t."""
    t = np.asarray(result.t, dtype=float)
    fig, axes = stacked(len(series))
    for ax, lines, ylabel in zip(axes, series, labels):
        for k, (y, label, style) in enumerate(lines):
            tk, yk = envelope(t, np.asarray(y, dtype=float))
            ax.plot(tk, yk, lw=1.1, color=COLORS[k % len(COLORS)], label=label, **style)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(ylabel)
        if legend and len(lines) > 1:
            ax.legend(loc="upper right", fontsize=8)
    if axes_hook is not None:
        axes_hook(axes)
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(_title(result, what, None, paper_refs) + "\n" + _hit_note(result), fontsize=11, y=0.99, va="top")
    return fig


def track_errors_figure(result, paper_refs=False):
    """Along-track position x_e (from the leg's start) and cross- and vertical-track errors y_e,
    z_e (m) of the active leg, as the path-following guidance records them
    (core/guidance/alos.py), and the distance to the active waypoint on a log scale against the
    switching radius (path following: ALOS, LOS)."""
    t = np.asarray(result.t, dtype=float)
    names = (
        ("x_e_m", "along-track $x_e$\n"),  # the progress along the leg, from its start
        ("y_e_m", "cross-track $y_e$\n"),
        ("z_e_m", "vertical-track $z_e$\n"),
    )
    fig, axes = stacked(4, height=1.9)
    for k, (ax, (column, label)) in enumerate(zip(axes[:3], names)):
        tk, yk = envelope(t, _guidance(result, column))
        f, prefix = scaled(yk)
        ax.plot(tk, yk * f, lw=1.1, color=COLORS[k])
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(f"{label} ({prefix}m)")
    _distance_panel(axes[3], result, t)
    _mark_hits(axes, result)
    _time_limits(axes, t)
    fig.suptitle(
        _title(result, "path-following errors of the active leg", "errors", paper_refs) + "\n" + _hit_note(result),
        fontsize=11,
        y=0.99,
        va="top",
    )
    return fig


def crab_angles_figure(result, paper_refs=False):
    """ALOS's crab-angle estimates against the true crab angles of the current (deg)."""
    from ..path_following import true_crab_angles

    true = np.degrees(true_crab_angles(result))
    dashed = {"ls": "--"}
    return _panels(
        result,
        [
            [
                (np.degrees(_guidance(result, "alpha_c_hat_rad")), r"$\hat\alpha_c$ (ALOS)", {}),
                (true[:, 0], r"$\alpha_c$ of the current", dashed),
            ],
            [
                (np.degrees(_guidance(result, "beta_c_hat_rad")), r"$\hat\beta_c$ (ALOS)", {}),
                (true[:, 1], r"$\beta_c$ of the current", dashed),
            ],
        ],
        ("vertical crab angle (deg)", "horizontal crab angle (deg)"),
        "crab angles",
        paper_refs=paper_refs,
    )


def fins_figure(result, paper_refs=False):
    """Speed over ground and through the water, rudder and stern-plane angles (deg), propeller (rpm)."""
    from ..core import rotation_matrix

    x = np.asarray(result.x, dtype=float)
    ground = np.linalg.norm(x[:, 6:9], axis=1)
    water = np.array(
        [
            np.linalg.norm(xk[6:9] - rotation_matrix(*xk[3:6]).T @ v) if np.isfinite(xk).all() else np.nan
            for xk, v in zip(x, np.asarray(result.v_c, dtype=float))
        ]
    )
    dashed = {"ls": "--"}
    return _panels(
        result,
        [
            [(ground, "over ground", {}), (water, "through the water", dashed)],
            [
                (np.degrees(_actuator(result, "delta_r_rad")), r"$\delta_r$", {}),
                (np.degrees(_actuator(result, "delta_r_cmd_rad")), "command", dashed),
            ],
            [
                (np.degrees(_actuator(result, "delta_s_rad")), r"$\delta_s$", {}),
                (np.degrees(_actuator(result, "delta_s_cmd_rad")), "command", dashed),
            ],
            [(_actuator(result, "n_rpm"), "$n$", {}), (_actuator(result, "n_cmd_rpm"), "command", dashed)],
        ],
        ("speed (m/s)", "rudder (deg)", "stern planes (deg)", "propeller (rpm)"),
        "speed, fins and propeller",
        paper_refs=paper_refs,
    )


FILES = {
    "trajectory_3d": trajectory_figure,
    "plan_view": plan_view_figure,
    "position_errors": position_errors_figure,
    "track_errors": track_errors_figure,
    "attitude": attitude_figure,
    "forces": forces_figure,
    "moments": moments_figure,
    "current": current_figure,
    "thrusters": thrusters_figure,
    "crab_angles": crab_angles_figure,
    "fins": fins_figure,
}


_PATH_ONLY = ("track_errors", "crab_angles")
_POSE_ONLY = ("position_errors",)


def _applies(name, result):
    """Whether the figure name applies to the run (the module docstring's table): the error
    figures by the run's task (``task.run_task``), the others by what the run had."""
    if name in _PATH_ONLY or name in _POSE_ONLY:
        return (run_task(result) == PATH) == (name in _PATH_ONLY)
    if name == "current":
        return result.current_model != "none"
    if name == "fins":
        return "delta_r_rad" in list(result.actuator_columns)
    if name == "thrusters":
        return thruster_count(result) > 0
    return True


class FigureSet(dict):
    """Figures by name (file stem). In a notebook the set shows as the images themselves."""

    def save(self, folder, formats=("png",), dpi=DPI, titles=True):
        """Write every figure as folder/<name>.<format> for each format (folder created if needed).

        Parameters
        ----------
        folder : str or Path
            Where the files go.
        formats : sequence of str or str
            Any of "png", "pdf", "svg" (or one comma-separated string, "pdf,svg").
        dpi : float
            Resolution of the PNGs (and of raster parts of the vector files), dots per inch.
        titles : bool
            False leaves out the title lines above the panels (a paper's caption says it) and
            crops the page to what is drawn.

        Returns
        -------
        list of Path
            The written files, figure by figure, in the order of formats.
        """
        formats = check_formats(formats)
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        written = []
        for name, fig in self.items():
            title = getattr(fig, "_suptitle", None)
            shown = title.get_visible() if title is not None else False
            if title is not None and not titles:
                title.set_visible(False)
            try:
                for fmt in formats:
                    written.append(save(fig, folder / f"{name}.{fmt}", dpi, tight=not titles))
            finally:
                if title is not None:
                    title.set_visible(shown)
        return written

    def _repr_html_(self):
        import base64
        import io

        parts = []
        for name, fig in self.items():
            buf = io.BytesIO()
            fig.savefig(buf, format="png", dpi=80)
            data = base64.b64encode(buf.getvalue()).decode("ascii")
            parts.append(
                f'<figure><img alt="{name}" src="data:image/png;base64,{data}"/>'
                f"<figcaption>{name}</figcaption></figure>"
            )
        return "".join(parts)


def run_figures(result, paper_frame=True, names=None, paper_refs=False):
    """The run's figures as a FigureSet, name -> Figure, in the order of the table above.

    Parameters
    ----------
    result : Result
        A run with its time series.
    paper_frame : bool
        The 3-D trajectory's vertical axis: the height -z (True) or NED z (see trajectory_figure).
    names : list of str, optional
        A subset of FILES' keys (default: those that apply: chosen by the run's task, path
        following or pose; "current" only when the run had a current, "thrusters" only when it
        recorded thruster forces, the fin figure only for a fin-steered run).
    paper_refs : bool
        Cite the paper's figure numbers in the titles of Case 1 and 2 (default: no).
    """
    result.require_series("run_figures")
    if names is None:
        names = [n for n in FILES if _applies(n, result)]
    unknown = [n for n in names if n not in FILES]
    if unknown:
        raise ValueError(f"unknown figure {unknown[0]!r} (known: {', '.join(FILES)})")
    # Matplotlib makes tens of thousands of small objects per figure; with numba's
    # compiled modules in the heap, the cyclic collector's full passes cost 10-20 % of
    # the run. Pause it here (the figures' cycles are collected afterwards).
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return FigureSet(
            (
                n,
                FILES[n](result, paper_frame=paper_frame, paper_refs=paper_refs)
                if n == "trajectory_3d"
                else FILES[n](result, paper_refs=paper_refs),
            )
            for n in names
        )
    finally:
        if was_enabled:
            gc.enable()


def save_figures(result, folder, paper_frame=True, formats=("png",), dpi=DPI, titles=True, paper_refs=False):
    """Write the run's figures into folder (created if needed); return their Paths.

    Parameters
    ----------
    result : Result
        A run with its time series.
    folder : str or Path
        Where the files go.
    paper_frame, paper_refs : bool
        As in run_figures.
    formats, dpi, titles
        As in FigureSet.save.
    """
    result.require_series("save_figures")
    folder = Path(folder)
    formats = check_formats(formats)
    folder.mkdir(parents=True, exist_ok=True)
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return run_figures(result, paper_frame, paper_refs=paper_refs).save(folder, formats, dpi, titles)
    finally:
        if was_enabled:
            gc.enable()
