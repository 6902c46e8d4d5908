"""auvguide animate: the frame count and duration asked for, GIF and MP4, and bad input."""

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

import auvguide as ag
from auvguide.animate import frame_times
from auvguide.cli import app


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    m = ag.Mission.builtin("case1").with_changes(
        {"waypoints_m": [[0, 0, 0], [20, 20, -30]], "simulation.record_every": 20}
    )
    result = ag.simulate(m)
    folder = result.save(tmp_path_factory.mktemp("run"))
    return result, folder


def invoke(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def test_frame_times():
    t = frame_times(0.0, 10.0, speed=4.0, fps=2)  # every 2 s of simulated time
    np.testing.assert_allclose(t, [0, 2, 4, 6, 8, 10])
    t = frame_times(1.0, 10.0, speed=4.0, fps=2)  # 9 s: 0..8 then the end
    np.testing.assert_allclose(t, [1, 3, 5, 7, 9, 10])
    assert len(frame_times(0.0, 0.0, 1.0, 10)) == 1


def gif_frames(path):
    with Image.open(path) as im:
        durations, frames = [], []
        for k in range(im.n_frames):
            im.seek(k)
            durations.append(im.info["duration"])
            frames.append(np.asarray(im.convert("RGB"), dtype=float))
    return frames, durations


@pytest.mark.slow
def test_gif_has_the_frames_and_duration_asked_for(run_dir):
    result, folder = run_dir
    speed, fps = 10.0, 10
    r = invoke("animate", folder, "--speed", speed, "--fps", fps)
    assert r.exit_code == 0, r.output
    n = int(np.ceil((result.t[-1] - result.t[0]) * fps / speed)) + 1
    frames, durations = gif_frames(folder / "animation.gif")
    assert len(frames) == n
    assert durations == [1000 // fps] * n  # n / fps seconds in all
    assert f"{n} frames" in r.stdout and f"{n / fps:.1f} s" in r.stdout
    assert frames[0].shape == (540, 960, 3)  # 16:9, for a slide
    # the vehicle moves and the clock runs: consecutive frames differ
    assert all(np.abs(a - b).mean() > 0.01 for a, b in zip(frames[:-1], frames[1:]))


@pytest.mark.slow
def test_mp4(run_dir, tmp_path):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    result, folder = run_dir
    out = tmp_path / "a.mp4"
    r = invoke("animate", folder, "--out", out, "--speed", 20, "--fps", 12)
    assert r.exit_code == 0, r.output
    n = int(np.ceil((result.t[-1] - result.t[0]) * 12 / 20)) + 1
    frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert frames == n
    assert seconds == pytest.approx(n / 12, abs=1.0 / 12)


@pytest.mark.parametrize(
    "args, problem",
    [
        (["--out", "x.avi"], "unknown animation format"),
        (["--speed", "0"], "must be positive"),
        (["--speed", "0.001"], "raise the speed"),
    ],
)
def test_bad_input_is_one_line(run_dir, tmp_path, args, problem):
    _, folder = run_dir
    r = invoke("animate", folder, *args)
    assert r.exit_code == 2 and problem in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.output


def test_not_a_run_folder(tmp_path):
    r = invoke("animate", tmp_path)
    assert r.exit_code == 2 and "not a run folder" in r.stderr


@pytest.mark.slow
def test_a_diverged_run_animates_up_to_its_last_finite_state(run_dir, tmp_path):
    import dataclasses

    from auvguide.animate import animate

    result, _ = run_dir
    x = result.x.copy()
    half = len(x) // 2
    x[half:] = np.nan
    movie = animate(dataclasses.replace(result, x=x), tmp_path / "d.gif", speed=20.0, fps=10)
    assert movie.frames == int(np.ceil((result.t[half - 1] - result.t[0]) * 10 / 20.0)) + 1
    assert gif_frames(tmp_path / "d.gif")[0].__len__() == movie.frames
    assert [p.name for p in tmp_path.iterdir()] == ["d.gif"]  # no temporary file left
