"""Metrics that tell laws apart: the settled tracking error, cross-track percentiles, the
path-tangential track errors, and the diagnosis of a run that stalls under a current."""

import numpy as np
import pytest

import auvguide as ag
from auvguide.core import metrics
from auvguide.core.guidance.alos import _leg_errors


@pytest.fixture(scope="module")
def stalled():
    """Case 1 under its current with the integral action taken out: a PD law that the current's
    drag holds off waypoint 2 (docs/model.md §7)."""
    m = ag.Mission.builtin("case1-current").with_changes(
        {"gains.integral_gain": [0.0] * 6, "simulation.time_limit_s": 300.0}
    )
    return ag.simulate(m, notice=None)


def test_the_stalled_pd_law_is_diagnosed(stalled):
    assert stalled.message.startswith("time limit") and stalled.stuck_on == 2
    offset = stalled.metrics["steady_offset_m"]
    e = np.linalg.norm(stalled.x[:, :3] - stalled.waypoints[1], axis=1)
    late = e[stalled.t > stalled.t[-1] - 100.0]
    assert offset == pytest.approx(0.49, abs=0.02) and late.min() < offset < late.max()
    line = stalled.diagnosis()
    assert line.startswith("stalled at waypoint 2: a steady offset of 0.49 m against the 0.1 m acceptance radius")
    assert "constant force the law does not model" in line and "current" in line
    assert "integral action" in line and "\n" not in line
    assert stalled.summary()["diagnosis"] == line and stalled.row()["diagnosis"] == line


def test_the_raw_maximum_is_kept_beside_the_settled_one(stalled):
    m = stalled.metrics
    assert m["max_tracking_error_m"] >= m["max_settled_tracking_error_m"] >= m["steady_offset_m"] > 0.1


def test_a_finished_run_has_no_diagnosis():
    r = ag.simulate("case1", notice=None)
    assert r.ok and r.diagnosis() is None and r.summary()["diagnosis"] is None


def test_the_settled_error_is_what_the_law_does_not_promise():
    """The tutorial's sweep in the paper mode: the raw maximum is the step to the next waypoint
    (107.77 m) whatever the gains; once settled, an exact model leaves 2 % of it; the
    cross-track percentiles grow with the gains."""
    base = ag.Mission.from_dict(
        {
            "name": "dive-and-turn",
            "waypoints_m": [[0, 0, 0], [20, 20, 30], [60, 120, 30]],
            "acceptance_radius_m": 0.1,
            "gains": {"natural_frequency_rad_s": [0.15] * 3 + [1.0] * 3, "damping_ratio": [1.0] * 6},
            "simulation": {"time_limit_s": 400, "record_every": 10},
        }
    )
    axes = [f"gains.natural_frequency_rad_s[{i}]" for i in (1, 2, 3)]
    runs = ag.run_batch(base.with_changes({a: w for a in axes}) for w in (0.1, 0.2, 0.3))
    step = np.linalg.norm(np.subtract([60, 120, 30], [20, 20, 30]))
    for r in runs:
        assert r.ok and r.metrics["max_tracking_error_m"] == pytest.approx(step, abs=0.1)  # from the hit
        assert r.metrics["max_settled_tracking_error_m"] == pytest.approx(metrics.SETTLED * step, rel=0.05)
        assert r.metrics["steady_offset_m"] is None  # every waypoint hit: no leg left to hold
    p50 = [r.metrics["p50_cross_track_m"] for r in runs]
    assert p50[0] < p50[1] < p50[2]


@pytest.mark.parametrize("w, z", [(0.5, 1.0), (0.866, 0.866), (0.3, 0.5), (1.0, 2.0)])
def test_settling_time_is_the_nominal_errors_last_exit_from_two_percent(w, z):
    t_s = metrics.settling_time([w] * 3, [z] * 3)
    after = np.linspace(t_s, t_s + 50.0 / w, 5001)
    assert np.abs(metrics.nominal_step_error(after, w, z)).max() <= metrics.SETTLED * 1.001
    before = np.linspace(0.0, t_s * 0.995, 2001)
    assert np.abs(metrics.nominal_step_error(before, w, z)).max() > metrics.SETTLED
    assert metrics.settling_time([w, 5 * w, 5 * w], [z] * 3) == pytest.approx(t_s)  # the slowest axis


def test_the_nominal_error_solves_its_equation():
    t = np.linspace(0.0, 30.0, 30001)
    for w, z in ((0.5, 1.0), (0.866, 0.866), (1.0, 2.0)):
        e = metrics.nominal_step_error(t, w, z)
        de, dde = np.gradient(e, t), np.gradient(np.gradient(e, t), t)
        assert e[0] == pytest.approx(1.0) and abs(de[0]) < 1e-3
        assert np.abs(dde + 2 * z * w * de + w * w * e)[5:-5].max() < 1e-5


@pytest.mark.parametrize(
    "start, end, p",
    [
        ([0, 0, 0], [10, 0, 0], [3, 2, -1]),
        ([1, 2, 3], [-4, 7, 9], [0.5, -3, 2]),
        ([0, 0, 0], [0, 0, 5], [1, -1, 7]),  # a vertical leg
        ([0, 0, 0], [3, 4, 0], [6, 8, 0]),  # past the end on the line
    ],
)
def test_track_errors_are_the_path_tangential_frames(start, end, p):
    start, end, p = (np.asarray(v, dtype=float) for v in (start, end, p))
    past, y_e, z_e = metrics.track_errors(p, start, end)
    _, _, length, x_e, y_ref, z_ref = _leg_errors(start, end, p)
    assert past == pytest.approx(x_e - length, abs=1e-12)
    assert (y_e, z_e) == pytest.approx((y_ref, z_ref), abs=1e-12)
    # the frame is orthonormal: the three errors make up the distance from the leg's start
    assert np.hypot(np.hypot(x_e, y_e), z_e) == pytest.approx(np.linalg.norm(p - start))


def test_quantiles_of_the_histogram():
    rng = np.random.default_rng(1)
    values = rng.lognormal(np.log(0.3), 1.0, 20000)
    histogram = np.zeros(metrics.HISTOGRAM_BINS)
    for v in values:
        histogram[metrics.histogram_bin(v)] += 0.01
    for q in (0.5, 0.95):
        assert metrics.quantile(histogram, q) == pytest.approx(np.quantile(values, q), rel=0.06)
    assert np.isnan(metrics.quantile(np.zeros(metrics.HISTOGRAM_BINS), 0.5))
    assert metrics.histogram_bin(0.0) == 0 and metrics.histogram_bin(1e9) == metrics.HISTOGRAM_BINS - 1


def test_cross_track_percentiles_lie_under_the_maximum(stalled):
    m = stalled.metrics
    assert 0 < m["p50_cross_track_m"] <= m["p95_cross_track_m"] <= m["max_cross_track_m"] * 1.07
    assert m["rms_cross_track_y_e_m"] <= m["max_cross_track_y_e_m"] <= m["max_cross_track_m"] + 1e-12


def test_path_following_reports_its_track_errors_not_the_pose_error():
    r = ag.simulate(ag.Mission.builtin("remus100-alos").with_changes({"simulation.time_limit_s": 200.0}), notice=None)
    m = r.metrics
    assert m["max_tracking_error_m"] is None and m["max_settled_tracking_error_m"] is None
    y_e = r.guidance[:, r.guidance_columns.index("y_e_m")]
    assert m["max_cross_track_y_e_m"] == pytest.approx(np.abs(y_e).max(), rel=0.05)
    assert m["rms_vertical_track_z_e_m"] > 0.0
