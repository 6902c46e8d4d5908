"""An animation of a run (GIF or MP4): the vehicle with its attitude moving along its path.

The 3-D scene of the report, as a movie for a slide (16:9): the path drawn faint, the start
and the waypoints numbered from 1 (hit ones red, missed ones black crosses; labels placed so
that none covers another), a trail behind the vehicle, the vehicle as a body enlarged to be
seen with its body-fixed axes (x forward red, y starboard green, z down blue: roll, pitch and
yaw can be read from them) and the simulated time. With ``follow=True`` the camera follows the
vehicle (a window of FOLLOW_WINDOW of the scene around it, the vehicle drawn at half the size).

Timing: frame k shows simulated time min(t_0 + k * speed / fps, t_end), so the end of the run
is always the last frame: ``frames = ceil((t_end - t_0) * fps / speed) + 1``, lasting
``frames / fps`` s in all. A GIF stores frame durations in hundredths of a second, so at a rate
that does not divide 100 (15 fps: 66.7 ms) the durations alternate (70, 70, 60 ms, ...) such that
frame k starts at round(100 k / fps) hundredths: the whole lasts frames / fps s to the
hundredth, as the command says. A GIF takes at most GIF_MAX_FPS (50) frames per second: browsers show a
10 ms frame for 100 ms.

Memory: the GIF is written frame by frame with Pillow (each frame reduced to one 256-colour
palette, taken from the first and last frames, and encoded as soon as it is drawn), so no list of
frames is kept; MP4 goes to the ffmpeg that the imageio-ffmpeg package ships
(``pip install auvguide[video]``) through matplotlib's writer, which streams as well.
"""

import os
from dataclasses import dataclass
from math import ceil
from pathlib import Path

import numpy as np

from .core import rotation_matrix
from .errors import InputError
from .plots.decimation import stride_indices
from .plots.task import height_label
from .report.run import body_mesh, scene_span

DPI = 100
SIZE_IN = (9.6, 5.4)  # 960 x 540 px, 16:9
TARGET_S = 15.0  # default length of the animation, s
MAX_FRAMES = 3000
PATH_POINTS = 2000  # samples of the drawn path and trail
SUFFIXES = (".gif", ".mp4")
GIF_MAX_FPS = 50  # a GIF frame of 10 ms is shown for 100 ms by browsers
BODY_SCALE = 0.12  # drawn body length / largest extent of the scene
FOLLOW_WINDOW = 0.3  # follow camera: the window's side / largest extent of the scene
LABEL_OFFSETS_PT = ((6, 6), (6, -12), (-14, 6), (-14, -12), (10, -3), (-20, -3), (-3, 10), (-3, -16))
"""Where a waypoint's number may go relative to it (points), tried in turn until it covers no
other label."""


@dataclass(frozen=True)
class Animation:
    path: Path
    frames: int
    fps: int
    speed: float  # simulated seconds per second of animation
    duration_s: float  # frames / fps


def frame_count(t0, t1, speed, fps):
    """Number of frames, ceil((t1 - t0) fps / speed) + 1; InputError (naming --speed) unless speed is
    a positive number giving at most MAX_FRAMES frames."""
    if not (np.isfinite(speed) and speed > 0):
        raise InputError("--speed", "", f"must be positive and finite, got {speed}")
    n = (t1 - t0) * fps / speed
    if not np.isfinite(n) or n + 1 > MAX_FRAMES:
        raise InputError("--speed", "", f"{n + 1:.6g} frames at {speed:g}x; more than {MAX_FRAMES}: raise the speed")
    return int(ceil(n - 1e-9)) + 1


def frame_times(t0, t1, speed, fps):
    """Simulated time of every frame: min(t0 + k * speed / fps, t1), k = 0 .. ceil((t1 - t0) fps / speed)."""
    return np.minimum(t0 + np.arange(frame_count(t0, t1, speed, fps)) * (speed / fps), t1)


def _finite_samples(result):
    """(t, x) of the samples whose time and state are finite (a diverged run's end left out)."""
    t = np.asarray(result.t, dtype=float)
    x = np.asarray(result.x, dtype=float)
    ok = np.isfinite(x).all(axis=1) & np.isfinite(t)
    return t[ok], x[ok]


def _speed(t, speed):
    return max((float(t[-1]) - float(t[0])) / TARGET_S, 1e-9) if speed is None else speed


def planned_frames(result, speed=None, fps=15):
    """The number of frames ``animate`` will draw (for a progress bar's total before it starts);
    0 when the run has no finite sample."""
    t, _ = _finite_samples(result)
    return frame_count(float(t[0]), float(t[-1]), _speed(t, speed), fps) if len(t) else 0


def gif_durations_ms(frames, fps):
    """Each GIF frame's duration (ms, multiples of 10: GIF counts hundredths of a second) such that
    frame k starts at round(100 k / fps) hundredths; they add up to round(100 frames / fps) * 10 ms."""
    starts = np.round(100.0 * np.arange(frames + 1) / fps).astype(np.int64)
    return (10 * np.diff(starts)).tolist()


def _check_format(path, fps):
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise InputError(path, "", f"unknown animation format '{suffix}' (use .gif or .mp4)")
    if suffix == ".gif" and fps > GIF_MAX_FPS:
        raise InputError(
            "--fps",
            "",
            f"a GIF shows at most {GIF_MAX_FPS} frames per second (browsers stretch frames shorter than "
            f"20 ms to 100 ms), got {fps}: lower --fps or write an .mp4",
        )
    if suffix == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise InputError(
                path, "", "MP4 needs the imageio-ffmpeg package (pip install auvguide[video]); or write a .gif"
            ) from None
    return suffix


class _GifStream:
    """Frames appended to an open GIF file one by one (Pillow's frame encoder), one global palette."""

    def __init__(self, f, palette_source, first):
        from PIL import GifImagePlugin, Image

        self._gif, self._image, self._f = GifImagePlugin, Image, f
        self._palette = palette_source.quantize(colors=256, method=Image.Quantize.MEDIANCUT)
        header, _ = GifImagePlugin.getheader(self._frame(first), info={"loop": 0})
        for chunk in header:
            f.write(chunk)

    def _frame(self, rgb):
        return self._image.fromarray(rgb).quantize(palette=self._palette, dither=self._image.Dither.NONE)

    def add(self, rgb, duration_ms):
        for chunk in self._gif.getdata(self._frame(rgb), duration=duration_ms, disposal=1):
            self._f.write(chunk)

    def close(self):
        self._f.write(b";")


def _scene(result, x):
    """(waypoints, span, lower and upper corners of the whole scene) in NED."""
    wp = np.asarray(result.waypoints, dtype=float).reshape(-1, 3)
    span = scene_span(result) or 25.0
    pts = np.vstack([x[:, :3], wp]) if len(wp) else x[:, :3]
    lo = pts.min(axis=0) - 0.08 * span
    hi = pts.max(axis=0) + 0.08 * span
    return wp, span, lo, hi


def _label_groups(wp, tol):
    """[(position, text)]: waypoints closer than tol share one label ("2, 6"); at most ~12 numbered."""
    every = 1 if len(wp) <= 12 else ceil(len(wp) / 10)
    groups = []
    for k, p in enumerate(wp):
        if not (k % every == 0 or k == len(wp) - 1):
            continue
        for g in groups:
            if np.linalg.norm(g[0] - p) <= tol:
                g[1].append(k + 1)
                break
        else:
            groups.append((p, [k + 1]))
    return [(p, ", ".join(map(str, ks))) for p, ks in groups]


def _area(box, others):
    """Area (px^2) box shares with the boxes `others`."""
    return sum(
        max(0.0, min(box.x1, b.x1) - max(box.x0, b.x0)) * max(0.0, min(box.y1, b.y1) - max(box.y0, b.y0))
        for b in others
    )


def place_labels(fig, ax, labels, points3d, markers3d=(), marker_px=5.0):
    """Move the 2-D annotations `labels` next to their 3-D points (NED; display coordinates of the
    current view), each to the first offset of LABEL_OFFSETS_PT where it covers no label placed
    before it and no marker (the points `markers3d`, each a square of 2 marker_px), failing all
    to the offset that covers least. Returns the labels' boxes (px)."""
    from matplotlib.transforms import Bbox
    from mpl_toolkits.mplot3d import proj3d

    renderer = fig.canvas.get_renderer()
    proj = ax.get_proj()

    def projected(p):
        x2, y2, _ = proj3d.proj_transform(p[0], p[1], -p[2], proj)
        return x2, y2

    marks = []
    for p in markers3d:
        cx, cy = ax.transData.transform(projected(p))
        marks.append(Bbox([[cx - marker_px, cy - marker_px], [cx + marker_px, cy + marker_px]]))
    placed = []
    for text, p in zip(labels, points3d):
        text.xy = projected(p)
        best, best_overlap = None, None
        for off in LABEL_OFFSETS_PT:
            text.set_position(off)
            box = text.get_window_extent(renderer).expanded(1.08, 1.15)
            overlap = _area(box, placed) + _area(box, marks)
            if best_overlap is None or overlap < best_overlap:
                best, best_overlap = off, overlap
            if overlap == 0.0:
                break
        text.set_position(best)
        placed.append(text.get_window_extent(renderer))
    return placed


def _build(result, t, x, follow):
    """The figure and the artists a frame changes; (fig, ax, update(k, i, time))."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    wp, span, lo, hi = _scene(result, x)
    length = (0.5 if follow else 1.0) * BODY_SCALE * span
    verts, tris = body_mesh(length)
    up = lambda z: -np.asarray(z)  # drawn: the height -z, as in the figures and the report
    fig = Figure(figsize=SIZE_IN, dpi=DPI)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0.0, 0.0, 0.94, 0.9), projection="3d")
    drawn = stride_indices(len(t), PATH_POINTS)  # the path and trail, decimated for drawing
    ax.plot(x[drawn, 0], x[drawn, 1], up(x[drawn, 2]), color="0.72", lw=0.9, label="path", axlim_clip=follow)
    if len(wp):
        legs = np.vstack([x[:1, :3], wp])
        ax.plot(legs[:, 0], legs[:, 1], up(legs[:, 2]), color="0.55", lw=0.7, ls="--", label="legs", axlim_clip=follow)
    hit = np.asarray(result.hit, dtype=bool)
    ax.scatter(
        wp[hit, 0],
        wp[hit, 1],
        up(wp[hit, 2]),
        color="tab:red",
        s=22,
        depthshade=False,
        label="waypoint hit",
        axlim_clip=follow,
    )
    if (~hit).any():
        ax.scatter(
            wp[~hit, 0], wp[~hit, 1], up(wp[~hit, 2]), color="k", marker="x", s=34, depthshade=False, axlim_clip=follow
        )
    ax.scatter(
        [x[0, 0]], [x[0, 1]], up([x[0, 2]]), color="tab:green", marker="^", s=40, depthshade=False, axlim_clip=follow
    )
    groups = _label_groups(wp, 0.02 * span)
    labels = [
        ax.annotate(
            text, (0, 0), xytext=(6, 6), textcoords="offset points", fontsize=9, color="darkred", annotation_clip=False
        )
        for _, text in groups
    ]
    box = np.maximum(hi - lo, 0.15 * span)  # true proportions, no side flatter than 15 %
    if follow:
        half = 0.5 * FOLLOW_WINDOW * span
        box = np.array([1.0, 1.0, 0.6])
    ax.set_box_aspect(tuple(box), zoom=1.0 if follow else 1.3 - 0.3 * box[2] / box.max())
    ax.set_xlabel("x (m, north)", fontsize=9, labelpad=6)
    ax.set_ylabel("y (m, east)", fontsize=9, labelpad=6)
    ax.set_zlabel(height_label(result), fontsize=9, labelpad=4)
    ax.tick_params(labelsize=7)
    ax.view_init(elev=26, azim=-58)

    def limits(centre):
        if follow:
            ax.set_xlim(centre[0] - half, centre[0] + half)
            ax.set_ylim(centre[1] - half, centre[1] + half)
            ax.set_zlim(-centre[2] - 0.6 * half, -centre[2] + 0.6 * half)
        else:
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            ax.set_zlim(-hi[2], -lo[2])

    limits(x[0, :3])
    (trail,) = ax.plot([], [], [], color="tab:purple", lw=1.8, axlim_clip=follow)  # blue: the body z axis
    body = Poly3DCollection([], facecolor="darkorange", edgecolor="k", linewidths=0.2, axlim_clip=follow)
    ax.add_collection3d(body)
    triad = [
        ax.plot([], [], [], color=c, lw=2.2, solid_capstyle="round", axlim_clip=follow)[0]
        for c in ("tab:red", "tab:green", "tab:blue")
    ]
    stamp = fig.text(0.02, 0.95, "", fontsize=12, family="monospace")
    fig.text(
        0.98,
        0.95,
        f"{result.mission}: body axes x (fwd) red, y (stbd) green, z (down) blue",
        fontsize=9,
        ha="right",
    )
    fig.text(0.98, 0.91, f"vehicle drawn {length:.3g} m long", fontsize=8, ha="right", color="0.4")
    # A 3-D axes keeps a square box inside the figure; the scene (zoomed) reaches beyond it, so
    # nothing is clipped to that box (the figure's edge clips). The follow camera's window clips
    # at the axis limits instead (axlim_clip).
    for artist in [*ax.collections, *ax.get_lines()]:
        artist.set_clip_on(False)
    fig.canvas.draw()
    marks = np.vstack([wp, x[:1, :3]])  # the waypoints and the start
    place_labels(fig, ax, labels, [p for p, _ in groups], marks)

    def update(i, time):
        if follow:
            limits(x[i, :3])
            fig.canvas.draw()  # the projection the labels are placed in
            place_labels(fig, ax, labels, [p for p, _ in groups], marks)
            lo3 = np.array([ax.get_xlim()[0], ax.get_ylim()[0], -ax.get_zlim()[1]])
            hi3 = np.array([ax.get_xlim()[1], ax.get_ylim()[1], -ax.get_zlim()[0]])
            for text, (p, _) in zip(labels, groups):  # only the waypoints in the window
                text.set_visible(bool(np.all((p >= lo3) & (p <= hi3))))
        behind = np.append(drawn[: np.searchsorted(drawn, i)], i)
        trail.set_data_3d(x[behind, 0], x[behind, 1], up(x[behind, 2]))
        R = rotation_matrix(*x[i, 3:6])
        hull = x[i, :3] + verts @ R.T
        hull[:, 2] *= -1.0
        body.set_verts(hull[tris])
        for axis, line in enumerate(triad):
            tip = x[i, :3] + 0.75 * length * R[:, axis]
            line.set_data_3d(np.array([x[i, 0], tip[0]]), np.array([x[i, 1], tip[1]]), np.array([-x[i, 2], -tip[2]]))
        stamp.set_text(f"t = {time:7.1f} s")

    return fig, ax, labels, update


def animate(result, path, speed=None, fps=15, progress=None, follow=False):
    """Write the animation of result to path (.gif or .mp4); returns an Animation.

    Parameters
    ----------
    result : Result
        A run with its time series.
    path : str or Path
        The file; .gif or .mp4.
    speed : float, optional
        Simulated seconds per second of animation (default: the run in about 15 s).
    fps : int
        Frames per second.
    progress : callable, optional
        progress(done, total) is called once before the first frame (done = 0) and after each.
    follow : bool
        The camera follows the vehicle (default: the whole scene, fixed).
    """
    path = Path(path)
    suffix = _check_format(path, fps)
    t, x = _finite_samples(result)
    if len(t) < 1:
        raise InputError(path, "", "the run has no finite sample to animate")
    t0, t1 = float(t[0]), float(t[-1])
    speed = _speed(t, speed)
    times = frame_times(t0, t1, speed, fps)
    samples = np.clip(np.searchsorted(t, times), 0, len(t) - 1)
    if progress is not None:
        progress(0, len(times))
    fig, _, _, update = _build(result, t, x, follow)

    # written beside the target under a temporary name (same suffix: ffmpeg picks the
    # container by it) and renamed into place when complete
    part = path.with_name(f".{path.name}.{os.getpid()}.part{path.suffix}")
    try:
        if suffix == ".gif":
            _write_gif(fig, update, times, samples, fps, part, progress)
        else:
            _write_mp4(fig, update, times, samples, fps, part, progress)
        os.replace(part, path)
    finally:
        part.unlink(missing_ok=True)
    return Animation(path, len(times), fps, speed, len(times) / fps)


def _rgb(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()


def _write_gif(fig, update, times, samples, fps, part, progress):
    from PIL import Image

    update(samples[-1], times[-1])
    last = _rgb(fig)
    update(samples[0], times[0])
    first = _rgb(fig)
    durations = gif_durations_ms(len(times), fps)
    with open(part, "wb") as f:
        stream = _GifStream(f, Image.fromarray(np.concatenate([first, last], axis=1)), first)
        for k, (time, i) in enumerate(zip(times, samples)):
            if k:
                update(i, time)
                first = _rgb(fig)
            stream.add(first, durations[k])
            if progress is not None:
                progress(k + 1, len(times))
        stream.close()


def _write_mp4(fig, update, times, samples, fps, part, progress):
    import imageio_ffmpeg
    import matplotlib
    from matplotlib import animation

    matplotlib.rcParams["animation.ffmpeg_path"] = imageio_ffmpeg.get_ffmpeg_exe()
    writer = animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    with writer.saving(fig, str(part), dpi=DPI):
        for k, (time, i) in enumerate(zip(times, samples)):
            update(i, time)
            writer.grab_frame()
            if progress is not None:
                progress(k + 1, len(times))
