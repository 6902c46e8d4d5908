"""An animation worth a slide: GIF frame timing as the command says it (also at 15 fps, which
a GIF's hundredths of a second cannot hold frame by frame), a progress total from the start, the
vehicle large with its body axes drawn, a follow camera, waypoint labels that avoid each other,
a z-axis title in the picture."""

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

import auvguide as ag
from auvguide import animate as anim
from auvguide.cli import app
from auvguide.plots import task as plots_task
from runs_for_figures import pose_run


@pytest.fixture(scope="module")
def run():
    return pose_run()


def durations(path):
    with Image.open(path) as im:
        out = []
        for k in range(im.n_frames):
            im.seek(k)
            out.append(im.info["duration"])
    return out


def test_gif_lasts_what_the_command_says_at_15_fps(run, tmp_path):
    folder = run.save(tmp_path / "run")
    r = CliRunner().invoke(app, ["animate", str(folder), "--fps", "15", "--speed", "20"])
    assert r.exit_code == 0, r.output
    n = int(np.ceil((run.t[-1] - run.t[0]) * 15 / 20)) + 1
    d = durations(folder / "animation.gif")
    assert len(d) == n
    assert abs(sum(d) - 1000 * n / 15) <= 5  # the whole to the hundredth of a second
    assert set(d) <= {60, 70}
    starts = np.concatenate([[0], np.cumsum(d)[:-1]])
    assert np.abs(starts - 1000 * np.arange(n) / 15).max() <= 5  # every frame on time
    assert f"{n} frames, {n / 15:.1f} s at 15 fps" in r.stdout
    assert anim.gif_durations_ms(3, 10) == [100, 100, 100]
    # faster than 50 fps a GIF would hold 10 ms frames, which browsers show for 100 ms: refused
    fast = CliRunner().invoke(app, ["animate", str(folder), "--fps", "60"])
    assert fast.exit_code == 2 and "--fps" in fast.stderr and len(fast.stderr.strip().splitlines()) == 1


def test_progress_total_from_the_first_call(run, tmp_path):
    calls = []
    movie = anim.animate(run, tmp_path / "a.gif", speed=40.0, fps=5, progress=lambda d, n: calls.append((d, n)))
    assert calls[0] == (0, movie.frames) and calls[-1] == (movie.frames, movie.frames)
    assert anim.planned_frames(run, 40.0, 5) == movie.frames  # the command line's bar total, before drawing
    assert anim.planned_frames(run, None, 2) == anim.animate(run, tmp_path / "b.gif", fps=2).frames
    assert [d for d, _ in calls] == list(range(movie.frames + 1))


def test_the_scene_is_readable(run):
    t, x = np.asarray(run.t), np.asarray(run.x)
    fig, ax, labels, update = anim._build(run, t, x, follow=False)
    update(len(t) // 2, float(t[len(t) // 2]))
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    figure_box = fig.bbox
    # the z axis has a title, inside the picture
    z = ax.zaxis.label
    assert z.get_text() == plots_task.height_label(run) and "paper frame" in z.get_text()  # case1: z up
    zb = z.get_window_extent(renderer)
    assert zb.x0 >= 0 and zb.x1 <= figure_box.x1 and zb.y0 >= 0 and zb.y1 <= figure_box.y1
    # the vehicle is large: its hull spans tens of pixels
    body = [c for c in ax.collections if c.__class__.__name__ == "Poly3DCollection"][0]
    hull = np.vstack([p for p in body.get_paths() for p in [p.vertices]])
    hull_px = ax.transData.transform(hull)
    assert np.ptp(hull_px[:, 0]) > 40 or np.ptp(hull_px[:, 1]) > 40
    # the body axes: three lines from the vehicle's position, along the columns of R(Theta)
    i = len(t) // 2
    R = ag.core.rotation_matrix(*x[i, 3:6])
    tips = []
    for line in ax.get_lines()[-3:]:
        xs, ys, zs = line.get_data_3d()
        np.testing.assert_allclose([xs[0], ys[0], -zs[0]], x[i, :3])
        tips.append(np.array([xs[1], ys[1], -zs[1]]) - x[i, :3])
    tips = np.array(tips).T
    np.testing.assert_allclose(tips / np.linalg.norm(tips, axis=0), R, atol=1e-9)
    # the waypoint labels cover no other ("1", "2", "3" of a short case 1, 1 and 2 close together)
    boxes = [lab.get_window_extent(renderer) for lab in labels]
    assert len(boxes) == 3
    for a in range(len(boxes)):
        for b in range(a + 1, len(boxes)):
            assert not boxes[a].overlaps(boxes[b]), (labels[a].get_text(), labels[b].get_text())


def test_follow_camera(run, tmp_path):
    movie = anim.animate(run, tmp_path / "f.gif", speed=40.0, fps=5, follow=True)
    t, x = np.asarray(run.t), np.asarray(run.x)
    fig, ax, _, update = anim._build(run, t, x, follow=True)
    i = len(t) - 1
    update(i, float(t[i]))
    for lim, c in zip((ax.get_xlim(), ax.get_ylim(), ax.get_zlim()), (x[i, 0], x[i, 1], -x[i, 2])):
        assert lim[0] < c < lim[1] and abs(0.5 * (lim[0] + lim[1]) - c) < 1e-6
    assert len(durations(tmp_path / "f.gif")) == movie.frames
    r = CliRunner().invoke(app, ["animate", str(run.save(tmp_path / "run")), "--follow", "--speed", "40"])
    assert r.exit_code == 0, r.output


def test_the_vehicle_is_drawn_wherever_it_is(run):
    """Everywhere along the path (the scene's corners too) the body shows: its orange pixels are
    in the frame, none clipped away by the 3-D axes' square box. The path: Case 1's square of
    waypoints, gone through at even speed."""
    import dataclasses

    wp = np.array([[0, 0, 0], [20, 20, 30], [120, 280, 30], [280, 280, 30], [280, 20, 30], [20, 20, 30]], float)
    n = len(run.t)
    s = np.linspace(0.0, len(wp) - 1, n)
    x = run.x.copy()
    for k in range(3):
        x[:, k] = np.interp(s, np.arange(len(wp)), wp[:, k])
    square = dataclasses.replace(
        run, x=x, waypoints=wp, hit_time=np.linspace(0, run.t[-1], len(wp)), closest=np.zeros(len(wp))
    )
    t = np.asarray(run.t)
    fig, ax, labels, update = anim._build(square, t, x, follow=False)
    for corner in range(len(wp)):
        i = int(np.argmin(np.abs(s - corner)))
        update(i, float(t[i]))
        rgb = anim._rgb(fig).astype(int)
        orange = np.all(np.abs(rgb - [255, 140, 0]) < 40, axis=2)  # darkorange, the body's faces
        assert orange.sum() > 60, (corner, orange.sum())
    assert [lab.get_text() for lab in labels] == ["1", "2, 6", "3", "4", "5"]
    # no number covers another, nor a waypoint's marker or the start's
    from matplotlib.transforms import Bbox
    from mpl_toolkits.mplot3d import proj3d

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [lab.get_window_extent(renderer) for lab in labels]
    for a in range(len(boxes)):
        for b in range(a + 1, len(boxes)):
            assert not boxes[a].overlaps(boxes[b]), (labels[a].get_text(), labels[b].get_text())
    for p in np.vstack([wp, x[:1, :3]]):
        x2, y2, _ = proj3d.proj_transform(p[0], p[1], -p[2], ax.get_proj())
        cx, cy = ax.transData.transform((x2, y2))
        marker = Bbox([[cx - 4, cy - 4], [cx + 4, cy + 4]])
        assert not any(box.overlaps(marker) for box in boxes), p
