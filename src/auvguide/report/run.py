"""The interactive report of one run: ``report.html``, one self-contained file.

A rotatable 3-D trajectory (the start and the waypoints numbered 1-based, the spheres of
their hit radius: the acceptance radius of the pose task, the switching radius of path
following; the legs and the reference eta_d), framed so that the whole path, the start and
every waypoint are in view; a time slider and a play button that move the vehicle (a body
drawn with its attitude, enlarged to be seen) and its trail along the path; linked time plots
(zoom one and all follow; a cursor marks the slider's time; a click on them moves the
slider): the position error (pose task) or the cross- and vertical-track errors (path
following: chosen by the guidance mode's task, ``plots.task``), the attitude wrapped to
+-180 deg, forces, moments and, for a thruster run, each thruster's force (named as in the
vehicle file) against its limits; the waypoint table and the summary. Vertical axis of the
3-D view: the height -z (a dive goes down the plot), as in the PNG trajectory.

Sizes: the embedded series are decimated (min/max envelope per time bucket for the
time plots, evenly spaced samples for the path and the vehicle's motion), so a long
run's report is about as large as a short one's: Plotly's ~4.8 MB of JavaScript plus
a few hundred kB of data.
"""

import html
import json
from pathlib import Path

import numpy as np

from ..core import metrics, rotation_matrix
from ..plots.decimation import envelope_indices, stride_indices
from ..plots.task import PATH, height_label, radius_label, run_task
from .page import grid, numbers, table, write_page

PATH_POINTS = 2000  # samples of the drawn path
MOTION_POINTS = 1500  # samples the slider steps through
SERIES_POINTS = 1600  # points per time series (min/max envelope)
VEHICLE_SCALE = 0.06  # drawn body length / largest extent of the scene
FOVY = np.pi / 4.0  # the 3-D view's vertical field of view (Plotly's, gl-plot3d's default)
MIN_ASPECT = 0.2  # flattest side of the 3-D box, relative to its longest
VIEWPORT_ASPECT = 1.3  # width / height of the 3-D view (at least; the page is wider)
VIEW_DIRECTION = np.array([-1.5, -2.0, 1.3])  # where the camera looks from (scene box units)

_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c")
_THRUSTER_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22")


def body_mesh(length):
    """A streamlined body in {b} (FRD, m): nose, hull rings, tail and a fin on top.

    Returns (vertices (n, 3), triangles (m, 3)). The fin stands on -z (up) so the
    roll angle can be read from it.
    """
    radius, k = length / 9.0, 8
    ang = np.linspace(0.0, 2.0 * np.pi, k, endpoint=False)
    ring = lambda x, r: np.column_stack([np.full(k, x), r * np.cos(ang), r * np.sin(ang)])
    verts = [
        np.array([[0.5 * length, 0.0, 0.0]]),
        ring(0.3 * length, radius),
        ring(-0.35 * length, radius),
        np.array([[-0.5 * length, 0.0, 0.0]]),
        np.array([[-0.25 * length, 0.0, -radius], [-0.48 * length, 0.0, -2.6 * radius], [-0.5 * length, 0.0, -radius]]),
    ]
    v = np.vstack(verts)
    nose, tail, fin = 0, 2 * k + 1, 2 * k + 2
    tris = []
    for j in range(k):
        a, b = 1 + j, 1 + (j + 1) % k
        c, d = a + k, b + k
        tris += [(nose, a, b), (a, c, d), (a, d, b), (tail, d, c)]
    tris += [(fin, fin + 1, fin + 2)]
    return v, np.array(tris)


def scene_span(result):
    """Largest extent (m) of the finite path and the waypoints; 0 for a point."""
    pos = np.asarray(result.x[:, :3], dtype=float)
    pts = np.vstack([pos[np.isfinite(pos).all(axis=1)], np.asarray(result.waypoints, dtype=float).reshape(-1, 3)])
    return float(np.max(np.ptp(pts, axis=0))) if len(pts) else 0.0


def _spheres(centres, radius, n_lat=7, n_lon=12):
    """One mesh of a sphere of `radius` around each centre (display coordinates)."""
    lat = np.linspace(-np.pi / 2, np.pi / 2, n_lat)
    lon = np.linspace(0.0, 2.0 * np.pi, n_lon, endpoint=False)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    unit = np.column_stack([(np.cos(la) * np.cos(lo)).ravel(), (np.cos(la) * np.sin(lo)).ravel(), np.sin(la).ravel()])
    tri = []
    for a in range(n_lat - 1):
        for b in range(n_lon):
            p, q = a * n_lon + b, a * n_lon + (b + 1) % n_lon
            tri += [(p, q, q + n_lon), (p, q + n_lon, p + n_lon)]
    tri = np.array(tri)
    m = len(unit)
    verts = np.vstack([c + radius * unit for c in centres])
    faces = np.vstack([tri + i * m for i in range(len(centres))])
    return verts, faces


def _display(ned):
    """NED positions -> the 3-D view's (north, east, -depth)."""
    ned = np.asarray(ned, dtype=float).reshape(-1, 3)
    return ned * np.array([1.0, 1.0, -1.0])


def _line3d(pts, name, **style):
    p = _display(pts)
    return dict(
        type="scatter3d",
        mode="lines",
        name=name,
        x=numbers(p[:, 0], 3),
        y=numbers(p[:, 1], 3),
        z=numbers(p[:, 2], 3),
        **style,
    )


def view_fits(eye, aspect, fovy=FOVY, viewport=VIEWPORT_ASPECT, fill=0.92):
    """Whether every corner of the scene box (+-aspect/2 about the origin) is in view of a camera
    at eye looking at the origin, z up, with vertical field of view fovy, the viewport `viewport`
    times as wide as high, the corners within `fill` of the half-widths."""
    eye = np.asarray(eye, dtype=float)
    forward = -eye / np.linalg.norm(eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    half = 0.5 * np.asarray(aspect, dtype=float)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half - eye
    depth = corners @ forward
    if (depth <= 0).any():
        return False
    tan = np.tan(fovy / 2.0) * fill
    return bool(
        (np.abs(corners @ up) / depth <= tan).all() and (np.abs(corners @ right) / depth <= tan * viewport).all()
    )


def scene_frame(points, margin=0.06):
    """(axis ranges, aspect ratio, camera eye) of a 3-D view that shows every point.

    points: (n, 3) in display coordinates (north, east, height). The ranges are the points'
    bounds plus a margin; the box keeps the true proportions except that no side is flatter
    than MIN_ASPECT of the longest. The scene box spans +-aspect/2 around the centre the camera
    looks at; the eye is put along VIEW_DIRECTION at the nearest distance (to 2 %) from which
    every corner of the box is in view (``view_fits``).
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    p = p[np.isfinite(p).all(axis=1)]
    if not len(p):
        p = np.zeros((1, 3))
    lo, hi = p.min(axis=0), p.max(axis=0)
    size = max(float(np.max(hi - lo)), 1.0)
    pad = margin * size
    lo, hi = lo - pad, hi + pad
    side = np.maximum(hi - lo, MIN_ASPECT * (size + 2 * pad))
    centre = 0.5 * (lo + hi)
    lo, hi = centre - side / 2, centre + side / 2
    aspect = side / side.max()
    direction = VIEW_DIRECTION / np.linalg.norm(VIEW_DIRECTION)
    distance = 0.5
    while not view_fits(direction * distance, aspect) and distance < 50.0:
        distance *= 1.02
    eye = direction * distance
    ranges = [[float(a), float(b)] for a, b in zip(lo, hi)]
    return ranges, [float(a) for a in aspect], [float(e) for e in eye]


def trajectory_figure(result, verts, tris):
    """Plotly JSON of the 3-D scene; returns (figure, index of the trail, index of the vehicle).

    verts, tris: the vehicle's body mesh in {b}; it is drawn at the first sample.
    """
    pos = np.asarray(result.x[:, :3], dtype=float)
    x0 = np.nan_to_num(np.asarray(result.x[0], dtype=float)) if len(result.t) else np.zeros(12)
    hull = _display(x0[:3] + verts @ rotation_matrix(*x0[3:6]).T)
    length = float(np.ptp(verts[:, 0]))
    wp = np.asarray(result.waypoints, dtype=float).reshape(-1, 3)
    i = stride_indices(len(pos), PATH_POINTS)
    radius = float(result.hit_radius_m)
    hit = np.asarray(result.hit)
    sv, sf = _spheres(_display(wp), radius if np.isfinite(radius) else 0.0)
    w = _display(wp)
    finite = pos[np.isfinite(pos).all(axis=1)]
    start = finite[0] if len(finite) else (wp[0] if len(wp) else np.zeros(3))
    legs = np.vstack([start, wp])
    what = "switching spheres" if run_task(result) == PATH else "acceptance spheres"
    traces = [
        _line3d(legs, "legs (start, waypoints)", line=dict(color="#888", width=2, dash="dash")),
        _line3d(
            np.asarray(result.eta_d[:, :3])[i],
            "reference \u03b7<sub>d</sub>",
            line=dict(color="#ff7f0e", width=2),
            visible="legendonly",
        ),
        _line3d(pos[i], "AUV path", line=dict(color="#1f77b4", width=4)),
        dict(
            type="mesh3d",
            name=f"{what} (r = {radius:g} m)",
            showlegend=True,
            x=numbers(sv[:, 0], 4),
            y=numbers(sv[:, 1], 4),
            z=numbers(sv[:, 2], 4),
            i=sf[:, 0].tolist(),
            j=sf[:, 1].tolist(),
            k=sf[:, 2].tolist(),
            color="#2ca02c",
            opacity=0.35,
            hoverinfo="skip",
        ),
        dict(
            type="scatter3d",
            mode="markers+text",
            name="waypoints",
            x=numbers(w[:, 0], 3),
            y=numbers(w[:, 1], 3),
            z=numbers(w[:, 2], 3),
            text=[str(k + 1) for k in range(len(wp))],
            textposition="top center",
            marker=dict(
                size=4, color=["#d62728" if h else "#000" for h in hit], symbol=["circle" if h else "x" for h in hit]
            ),
            hovertext=[
                f"waypoint {k + 1}: " + (f"hit at {result.hit_time[k]:.2f} s" if hit[k] else "missed")
                for k in range(len(wp))
            ],
            hoverinfo="text",
        ),
        dict(
            type="scatter3d",
            mode="markers+text",
            name="start",
            x=[round(float(start[0]), 3)],
            y=[round(float(start[1]), 3)],
            z=[round(float(-start[2]), 3)],
            text=["start"],
            textposition="bottom center",
            marker=dict(size=5, color="#2ca02c", symbol="diamond"),
            hovertext=[f"start ({start[0]:.2f}, {start[1]:.2f}, {start[2]:.2f}) m NED"],
            hoverinfo="text",
        ),
        dict(type="scatter3d", mode="lines", name="trail", x=[], y=[], z=[], line=dict(color="#d62728", width=6)),
        dict(
            type="mesh3d",
            name=f"vehicle (drawn {length:.3g} m long)",
            showlegend=True,
            x=numbers(hull[:, 0], 3),
            y=numbers(hull[:, 1], 3),
            z=numbers(hull[:, 2], 3),
            i=tris[:, 0].tolist(),
            j=tris[:, 1].tolist(),
            k=tris[:, 2].tolist(),
            color="#fdd835",
            opacity=1.0,
            flatshading=True,
            hoverinfo="skip",
        ),
    ]
    ranges, aspect, eye = scene_frame(np.vstack([_display(finite), _display(legs)]))
    layout = dict(
        height=620,
        margin=dict(l=0, r=0, t=30, b=0),
        legend=dict(x=0, y=1, bgcolor="rgba(255,255,255,0.6)"),
        title=dict(text="3-D trajectory (drag to rotate, scroll to zoom)", font=dict(size=14)),
        scene=dict(
            domain=dict(x=[0.18, 1.0], y=[0.0, 1.0]),  # the legend on the left, beside the scene
            aspectmode="manual",
            aspectratio=dict(zip("xyz", aspect)),
            xaxis=dict(title=dict(text="x (m, north)"), range=ranges[0]),
            yaxis=dict(title=dict(text="y (m, east)"), range=ranges[1]),
            zaxis=dict(title=dict(text=height_label(result)), range=ranges[2]),
            camera=dict(eye=dict(zip("xyz", eye)), center=dict(x=0, y=0, z=0)),
        ),
        uirevision="keep",
    )
    return dict(data=traces, layout=layout), len(traces) - 2, len(traces) - 1


def _series_trace(t, y, name, row, color, dash=None, decimals=4):
    k = envelope_indices(y, SERIES_POINTS)
    line = dict(color=color, width=1.4)
    if dash:
        line["dash"] = dash
    return dict(
        type="scattergl",
        mode="lines",
        name=name,
        x=numbers(t[k], 3),
        y=numbers(y[k], decimals),
        xaxis="x",
        yaxis=f"y{row if row > 1 else ''}",
        line=line,
        legendgroup=str(row),
    )


def _thruster_forces(result):
    """[(actual force of thruster i, its name in the vehicle file)] of a thruster run (empty
    otherwise)."""
    from ..plots.run import thruster_count, thruster_names

    n = thruster_count(result)
    if not n:
        return []
    column = {name: k for k, name in enumerate(result.actuator_columns)}
    data = np.asarray(result.actuators, dtype=float)
    return [(data[:, column[f"f{i + 1}_N"]], name) for i, name in enumerate(thruster_names(result))]


def _wrapped_deg(angle):
    """Angle (rad) in deg wrapped to (-180, 180], NaN (a break in the line) at the sample after
    each wrap, so a line never crosses the panel."""
    a = np.degrees(np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2.0 * np.pi))
    jumps = np.flatnonzero(np.abs(np.diff(a)) > 180.0) + 1
    a[jumps] = np.nan
    return a


def _guidance_column(result, name):
    return np.asarray(result.guidance[:, list(result.guidance_columns).index(name)], dtype=float)


def series_figure(result):
    """Plotly JSON of the linked time plots: four panels on one time axis, and a fifth with
    each thruster's actual force and the thrust limits (dotted) for a thruster run."""
    t = np.asarray(result.t, dtype=float)
    e = np.asarray(result.e, dtype=float)
    ang = np.column_stack([_wrapped_deg(result.x[:, 3 + k]) for k in range(3)])
    des = np.column_stack([_wrapped_deg(result.eta_d[:, 3 + k]) for k in range(3)])
    tau = np.asarray(result.tau_eta, dtype=float)
    if run_task(result) == PATH:
        errors = (  # the along-track x_e is the progress along the leg, not an error: left out
            "track error of the active leg (m)",
            [
                (_guidance_column(result, f"{a}_e_m"), f"{a}<sub>e</sub> ({what}-track)", None)
                for a, what in zip("yz", ("cross", "vertical"))
            ],
        )
    else:
        errors = ("position error e (m)", [(e[:, k], f"e<sub>{a}</sub>", None) for k, a in enumerate("xyz")])
    panels = [
        errors,
        (
            "attitude (deg, ±180)",
            [(ang[:, k], a, None) for k, a in enumerate(("\u03c6", "\u03b8", "\u03c8"))]
            + [(des[:, k], a + "<sub>d</sub>", "dash") for k, a in enumerate(("\u03c6", "\u03b8", "\u03c8"))],
        ),
        ("force, earth frame (N)", [(tau[:, k], f"F<sub>{a}</sub>", None) for k, a in enumerate("xyz")]),
        (
            "moment (N m)",
            [(tau[:, 3 + k], f"\u03c4<sub>{a}</sub>", None) for k, a in enumerate(("\u03c6", "\u03b8", "\u03c8"))],
        ),
    ]
    thrusters = _thruster_forces(result)
    if thrusters:
        panels.append(("thruster force (N)", [(f, name, None) for f, name in thrusters]))
    traces, layout = (
        [],
        dict(
            height=225 * len(panels),
            margin=dict(l=70, r=20, t=30, b=40),
            hovermode="closest",
            legend=dict(tracegroupgap=150),
            uirevision="keep",
            title=dict(text="time series (zoom one panel: all follow; click: move the slider)", font=dict(size=14)),
        ),
    )
    n = len(panels)
    cells = grid(n, 1, gap_y=0.04)
    for row, (label, series) in enumerate(panels, start=1):
        for k, (y, name, dash) in enumerate(series):
            colors = _THRUSTER_COLORS if row == 5 else _COLORS
            traces.append(_series_trace(t, y, name, row, colors[k % len(colors)], dash, 3 if row > 2 else 5))
        layout[f"yaxis{row if row > 1 else ''}"] = dict(domain=cells[row - 1][1], title=dict(text=label), zeroline=True)
    layout["yaxis2"].update(range=[-190, 190], tickvals=[-180, -90, 0, 90, 180])
    layout["xaxis"] = dict(title=dict(text="time t (s)"), anchor=f"y{n}")
    hits = np.asarray(result.hit_time, dtype=float)
    cursor = dict(type="line", xref="x", yref="paper", x0=0, x1=0, y0=0, y1=1, line=dict(color="#d62728", width=1.5))
    marks = [
        dict(type="line", xref="x", yref="paper", x0=h, x1=h, y0=0, y1=1, line=dict(color="#bbb", width=1, dash="dot"))
        for h in hits[np.isfinite(hits)]
    ]
    limits = sorted({b for bounds in result.actuator_limits.values() for b in bounds}) if thrusters else []
    bounds = [
        dict(
            type="line",
            xref="x domain",
            yref="y5",
            x0=0,
            x1=1,
            y0=b,
            y1=b,
            line=dict(color="#d62728", width=1, dash="dot"),
        )
        for b in limits
    ]
    layout["shapes"] = [cursor] + marks + bounds
    layout["annotations"] = [
        dict(
            xref="x domain",
            yref="y5",
            x=1.0,
            y=b,
            xanchor="right",
            yanchor="bottom",
            text=f"limit {b:+.4g} N",
            showarrow=False,
            font=dict(size=10, color="#d62728"),
        )
        for b in limits
    ]
    return dict(data=traces, layout=layout)


def _fmt(v, spec):
    return "-" if v is None or not np.isfinite(v) else format(v, spec)


def _tables(result):
    rows, classes = [], []
    for k, p in enumerate(np.asarray(result.waypoints, dtype=float).reshape(-1, 3)):
        hit = bool(result.hit[k])
        rows.append(
            [
                k + 1,
                f"{p[0]:.2f}",
                f"{p[1]:.2f}",
                f"{p[2]:.2f}",
                _fmt(result.hit_time[k], ".2f"),
                _fmt(result.closest[k], ".4f"),
                "hit" if hit else "missed",
            ]
        )
        classes.append("ok" if hit else "bad")
    waypoints = table(["#", "north (m)", "east (m)", "down (m)", "hit time (s)", "closest (m)", ""], rows, classes)
    s = result.summary()
    sat = ", ".join(f"{k.split('_')[0]} {100 * v:.1f} %" for k, v in s["saturated_fraction"].items() if v)
    summary = table(
        ["", "value"],
        [
            ["mission", s["mission"]],
            ["vehicle", s["vehicle"]],
            ["current", s["current_model"]],
            ["status", s["status"]],
            ["waypoints hit", f"{int(result.hit.sum())} / {len(result.waypoints)}"],
            ["final time (s)", f"{s['final_time_s']:.2f}"],
            ["steps", s["steps"]],
            *[[f"{m.label} ({m.unit})", _fmt(s[m.name], ".5g")] for m in metrics.RUN],
            ["saturated", sat or "never"],
            ["auvguide", s["package_version"]],
        ],
    )
    settings = html.escape(json.dumps(s["settings"], indent=1, default=str))
    return waypoints, summary, settings


_SCRIPT = r"""
const A = DATA.motion, N = A.t.length, B = DATA.body;   // B: the body's vertices in {b} (FRD)
const slider = document.getElementById('time'), label = document.getElementById('time-label');
const play = document.getElementById('play'), speed = document.getElementById('speed');
function rotation(phi, theta, psi) {   // R(Theta) = Rz(psi) Ry(theta) Rx(phi), Fossen (2021) eq. 2.18
  const cf = Math.cos(phi), sf = Math.sin(phi), ct = Math.cos(theta), st = Math.sin(theta);
  const cp = Math.cos(psi), sp = Math.sin(psi);
  return [[cp*ct, -sp*cf + cp*st*sf, sp*sf + cp*cf*st],
          [sp*ct, cp*cf + sf*st*sp, -cp*sf + st*sp*cf],
          [-st, ct*sf, ct*cf]];
}
let current = 0, lastCursor = 0;
function show(k, cursor) {
  current = k;
  const R = rotation(A.phi[k], A.theta[k], A.psi[k]);
  const X = [], Y = [], Z = [];
  for (let m = 0; m < B.x.length; m++) {
    const bx = B.x[m], by = B.y[m], bz = B.z[m];
    X.push(A.n[k] + R[0][0]*bx + R[0][1]*by + R[0][2]*bz);
    Y.push(A.e[k] + R[1][0]*bx + R[1][1]*by + R[1][2]*bz);
    Z.push(-(A.d[k] + R[2][0]*bx + R[2][1]*by + R[2][2]*bz));
  }
  Plotly.restyle('trajectory', {x: [X, A.n.slice(0, k + 1)], y: [Y, A.e.slice(0, k + 1)],
                                z: [Z, A.d.slice(0, k + 1).map(v => v === null ? null : -v)]},
                 [DATA.vehicle, DATA.trail]);
  const now = performance.now();
  if (cursor || now - lastCursor > 150) {
    lastCursor = now;
    Plotly.relayout('series', {'shapes[0].x0': A.t[k], 'shapes[0].x1': A.t[k]});
  }
  label.textContent = 't = ' + A.t[k].toFixed(1) + ' s';
  slider.value = k;
}
function nearest(t) {
  let lo = 0, hi = N - 1;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (A.t[mid] < t) lo = mid + 1; else hi = mid; }
  return (lo > 0 && t - A.t[lo - 1] < A.t[lo] - t) ? lo - 1 : lo;
}
let playing = false, simTime = 0, lastFrame = 0;
function step(now) {
  if (!playing) return;
  simTime += (now - lastFrame) / 1000 * parseFloat(speed.value);
  lastFrame = now;
  if (simTime >= A.t[N - 1]) { simTime = A.t[N - 1]; playing = false; play.textContent = '\u25b6 play'; }
  show(nearest(simTime), !playing);
  if (playing) requestAnimationFrame(step);
}
play.addEventListener('click', () => {
  playing = !playing;
  play.textContent = playing ? '\u275a\u275a pause' : '\u25b6 play';
  if (playing) {
    simTime = current >= N - 1 ? A.t[0] : A.t[current];
    lastFrame = performance.now();
    requestAnimationFrame(step);
  } else show(current, true);
});
slider.max = N - 1;
slider.addEventListener('input', () => show(parseInt(slider.value), true));
Promise.all([
  Plotly.newPlot('trajectory', DATA.trajectory.data, DATA.trajectory.layout, {responsive: true}),
  Plotly.newPlot('series', DATA.series.data, DATA.series.layout, {responsive: true}),
]).then(() => {
  document.getElementById('series').on('plotly_click', ev => show(nearest(ev.points[0].x), true));
  show(0, true);
  document.body.dataset.ready = '1';
});
"""


def write_report(result, folder):
    """Write folder/report.html for result (folder created if needed); return its Path.

    Parameters
    ----------
    result : Result
        A run with its time series.
    folder : str or Path
        Where report.html goes.
    """
    result.require_series("write_report")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    length = VEHICLE_SCALE * (scene_span(result) or 25.0)
    verts, tris = body_mesh(length)
    trajectory, trail, vehicle = trajectory_figure(result, verts, tris)
    i = stride_indices(len(result.t), MOTION_POINTS)
    x = np.asarray(result.x, dtype=float)[i]
    data = {
        "trajectory": trajectory,
        "series": series_figure(result),
        "trail": trail,
        "vehicle": vehicle,
        "motion": {
            "t": numbers(np.asarray(result.t)[i], 3),
            "n": numbers(x[:, 0], 3),
            "e": numbers(x[:, 1], 3),
            "d": numbers(x[:, 2], 3),
            "phi": numbers(x[:, 3], 5),
            "theta": numbers(x[:, 4], 5),
            "psi": numbers(x[:, 5], 5),
        },
        "body": {"x": numbers(verts[:, 0], 4), "y": numbers(verts[:, 1], 4), "z": numbers(verts[:, 2], 4)},
    }
    waypoints, summary, settings = _tables(result)
    status = "all waypoints hit" if result.ok else f"{result.message}; missed: {result.missed() or 'none'}"
    name = html.escape(f"{result.mission} on {result.vehicle}")
    body = f"""
<h1>{name}</h1>
<div class="note {"ok" if result.ok else "bad"}">{html.escape(status)}</div>
<div id="trajectory"></div>
<div class="controls"><button id="play">\u25b6 play</button>
<label>speed <select id="speed"><option value="1">1\u00d7</option><option value="10">10\u00d7</option>
<option value="30" selected>30\u00d7</option><option value="100">100\u00d7</option></select></label>
<input id="time" type="range" min="0" max="0" value="0" step="1"><span id="time-label"></span></div>
<div class="note">The vehicle is drawn {length:.3g} m long so it can be seen; its position and attitude
are the simulated ones. Waypoints are numbered from 1; the spheres around them show the
{html.escape(radius_label(result))}.</div>
<div id="series"></div>
<div class="row"><div><h2>Waypoints</h2>{waypoints}</div><div><h2>Summary</h2>{summary}</div></div>
<details><summary>mission settings</summary><pre>{settings}</pre></details>
"""
    return write_page(folder / "report.html", f"auvguide: {result.mission}", body, data, _SCRIPT)
