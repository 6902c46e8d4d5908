"""The reports of every kind of run, campaign and comparison: in headless Chromium, every subplot's
domain lies in [0, 1] and overlaps no other, and every panel draws data; path following shows its
track errors and its switching radius; the 3-D camera frames the start and every waypoint;
compare's report marks an entry that failed every seed and shows every run on hover."""

import math

import numpy as np
import pytest

import auvguide as ag
from auvguide.core import metrics
from auvguide.report import run as run_report
from auvguide.report import write_compare_report
from runs_for_figures import circling, path_run, pose_run, thruster_run
from test_report import embedded, errors, load

PANELS = r"""
const out = {};
document.querySelectorAll('.js-plotly-plot').forEach(gd => {
  const L = gd._fullLayout, D = gd._fullData, panels = [];
  const finite = a => Array.isArray(a) ? a.filter(v => v !== null && Number.isFinite(+v) && v !== '').length : 0;
  for (const id of (L._subplots.cartesian || [])) {
    const m = id.match(/^(x\d*)(y\d*)$/);
    const xa = L['xaxis' + m[1].slice(1)], ya = L['yaxis' + m[2].slice(1)];
    const mine = D.filter(t => t.visible === true && (t.xaxis || 'x') === m[1] && (t.yaxis || 'y') === m[2]);
    const points = mine.reduce((n, t) => n + (t.type === 'histogram' ? finite(t.x) : finite(t.y)), 0);
    panels.push({id: id, x: xa.domain, y: ya.domain, points: points});
  }
  for (const id of (L._subplots.gl3d || [])) {
    const mine = D.filter(t => t.visible === true && (t.scene || 'scene') === id);
    panels.push({id: id, x: L[id].domain.x, y: L[id].domain.y, points: mine.reduce((n, t) => n + finite(t.x), 0)});
  }
  out[gd.id] = panels;
});
return out;
"""


def check_panels(driver, path):
    """Every subplot of the page: domain within [0, 1], no two overlapping, each with data."""
    load(driver, path)
    assert errors(driver) == []
    plots = driver.execute_script(PANELS)
    assert plots, "no plot on the page"
    for name, panels in plots.items():
        assert panels, name
        for p in panels:
            for lo, hi in (p["x"], p["y"]):
                assert -1e-9 <= lo < hi <= 1 + 1e-9, (path.parent.name, name, p)
            assert p["points"] > 0, f"{path.parent.name}: {name} panel {p['id']} draws no data"
        for a in range(len(panels)):
            for b in range(a + 1, len(panels)):
                pa, pb = panels[a], panels[b]
                dx = min(pa["x"][1], pb["x"][1]) - max(pa["x"][0], pb["x"][0])
                dy = min(pa["y"][1], pb["y"][1]) - max(pa["y"][0], pb["y"][0])
                assert dx <= 1e-9 or dy <= 1e-9, (path.parent.name, name, pa, pb)
    return plots


@pytest.fixture(scope="module")
def run_reports(tmp_path_factory):
    kinds = {
        "pose": pose_run(),
        "path": path_run(),
        "thrusters": thruster_run(),
        "circling": circling(pose_run()),
    }
    return {k: (r, ag.write_report(r, tmp_path_factory.mktemp(k))) for k, r in kinds.items()}


@pytest.mark.parametrize("kind", ["pose", "path", "thrusters", "circling"])
def test_run_report_panels(browser, run_reports, kind):
    result, path = run_reports[kind]
    plots = check_panels(browser, path)
    assert len(plots["series"]) == (5 if kind == "thrusters" else 4)


def test_path_following_report_shows_track_errors_and_the_switching_radius(run_reports):
    result, path = run_reports["path"]
    data = embedded(path)
    names = [t["name"] for t in data["trajectory"]["data"]]
    assert "switching spheres (r = 5 m)" in names and not any("acceptance" in n for n in names)
    first = data["series"]["layout"]["yaxis"]["title"]["text"]
    assert first.startswith("track error")
    cross = next(t for t in data["series"]["data"] if t["name"].startswith("y<sub>e</sub>"))
    assert max(abs(v) for v in cross["y"] if v is not None) > 1e-3  # not the pose task's flat zero
    assert "switching radius 5 m" in path.read_text()
    _, pose_path = run_reports["pose"]
    names = [t["name"] for t in embedded(pose_path)["trajectory"]["data"]]
    assert "acceptance spheres (r = 0.1 m)" in names


def test_report_attitude_is_wrapped(run_reports):
    _, path = run_reports["circling"]
    series = embedded(path)["series"]
    yaw = [t for t in series["data"] if t["yaxis"] == "y2"]
    values = [v for t in yaw for v in t["y"] if v is not None]
    assert min(values) >= -180.0 and max(values) <= 180.0


def test_thruster_panel_names_the_thrusters_as_the_vehicle_file(run_reports):
    result, path = run_reports["thrusters"]
    series = embedded(path)["series"]
    names = [t["name"] for t in series["data"] if t["yaxis"] == "y5"]
    assert names == [f"thruster_{k}" for k in range(6)]
    limits = {b for bounds in result.actuator_limits.values() for b in bounds}
    assert {a["text"] for a in series["layout"]["annotations"]} == {f"limit {b:+.4g} N" for b in limits}


def test_camera_frames_the_start_and_every_waypoint(run_reports):
    """The scene's axis ranges hold the start, every waypoint and the path, and the camera is far
    enough for the box's bounding sphere to fit the vertical field of view."""
    for kind in ("pose", "path", "thrusters"):
        result, path = run_reports[kind]
        scene = embedded(path)["trajectory"]["layout"]["scene"]
        ranges = [scene[f"{a}axis"]["range"] for a in "xyz"]
        pos = np.asarray(result.x[:, :3], dtype=float)
        pts = np.vstack([pos[np.isfinite(pos).all(axis=1)], result.waypoints, result.x[:1, :3]]) * [1, 1, -1]
        for k, (lo, hi) in enumerate(ranges):
            assert lo < pts[:, k].min() and pts[:, k].max() < hi, (kind, k)
        aspect = np.array([scene["aspectratio"][a] for a in "xyz"])
        spans = np.array([hi - lo for lo, hi in ranges])
        np.testing.assert_allclose(aspect, spans / spans.max(), rtol=1e-6)  # true proportions
        eye = np.array([scene["camera"]["eye"][a] for a in "xyz"])
        assert scene["camera"]["center"] == {"x": 0, "y": 0, "z": 0}
        # every corner of the box in a perspective view of Plotly's field of view (pi/4 high)
        forward = -eye / np.linalg.norm(eye)
        right = np.cross(forward, [0, 0, 1.0])
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        corners = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]) * aspect / 2 - eye
        depth = corners @ forward
        assert (depth > 0).all()
        assert (np.abs(corners @ up) / depth < math.tan(math.pi / 8)).all(), kind
        assert (np.abs(corners @ right) / depth < 1.3 * math.tan(math.pi / 8)).all(), kind
        # and not from afar: a camera 30 % nearer would cut a corner off
        assert not run_report.view_fits(0.7 * eye, aspect, fill=1.0), kind


def test_campaign_report_panels(browser, tmp_path):
    from auvguide.campaign import load_campaign, run_row, summarize
    from auvguide.report import write_campaign_report

    campaign = load_campaign("case1-robustness", runs=3)
    rows = [run_row(campaign, i) for i in range(3)]
    report = summarize(rows, {"runs": 3, "name": campaign.name})
    path = write_campaign_report(rows, report, tmp_path)
    plots = check_panels(browser, path)
    # one histogram per metric with a value, none stacked (the steady offset has none: every
    # run hit every waypoint)
    with_values = [m for m in metrics.RUN if any(np.isfinite(r[m.name]) for r in rows if r[m.name] is not None)]
    assert "steady_offset_m" not in {m.name for m in with_values}
    assert len(plots["distributions"]) == len(with_values) >= len(metrics.RUN) - 2

    # a diverged run is counted, not drawn (its 1e140 m "error" would flatten every histogram)
    from auvguide.campaign.statistics import DIVERGED
    from auvguide.report.campaign import _figures

    metric = next(m for m in metrics.RUN if m.population == "all")
    diverged = dict(rows[0], run_id=3, status=sorted(DIVERGED)[0], success=False, **{metric.name: 1e140})
    distributions, _ = _figures(rows + [diverged], report)
    drawn = next(t for t in distributions["data"] if t["name"] == metric.label)
    assert len(drawn["x"]) == 3 and 1e140 not in drawn["x"]
    assert "1 diverged runs not drawn" in distributions["layout"]["title"]["text"]


def _rows(comparison, failing):
    """Comparison rows (as compare.table.comparison_rows makes them) for two missions, three seeds:
    every entry succeeds with varied metrics except `failing`, which fails every seed (no
    completion time, the other metrics finite)."""
    rng = np.random.default_rng(3)
    rows = []
    for mission in comparison.missions[:2]:
        for entry in comparison.spec.entries:
            for seed in range(3):
                ok = entry != failing
                values = {m.name: float(rng.uniform(0.5, 2.0)) for m in metrics.RUN}
                if not ok:
                    values["completion_time_s"] = None
                rows.append(
                    {
                        "entry": entry,
                        "label": comparison.label(entry),
                        "mission": mission,
                        "setting": "exact",
                        "seed": seed,
                        "current_seed": 100 + seed,
                        "success": ok,
                        "status": "finished" if ok else "time limit reached before every waypoint was hit",
                        "diverged": 0,
                        "waypoints_hit": 6 if ok else 2,
                        "waypoints": 6,
                        "final_time_s": 300.0,
                        **values,
                        "steps": 30000,
                    }
                )
    return rows


def test_compare_report(browser, tmp_path):
    from auvguide.compare.spec import load_comparison

    comparison = load_comparison("baselines", seeds=3)
    failing = "pid"
    rows = _rows(comparison, failing)
    path = write_compare_report(comparison, rows, tmp_path)
    assert path == tmp_path / "report.html"
    plots = check_panels(browser, path)
    assert len(plots) == 2  # one figure per mission and model error that has runs
    for k in range(2):
        figure = embedded(path)["cells"][k]
        label = comparison.label(failing)
        # the entry that failed every seed is marked: a red cross per seed in the outcome panel
        failed = next(t for t in figure["data"] if t["name"] == "failure" and t.get("yaxis") == "y")
        assert failed["x"] == [label] * 3 and failed["marker"]["symbol"] == "x"
        # its completion time has no value: the panel says so
        assert any(label == a["x"] and "3/3 failed" in a["text"] for a in figure["layout"]["annotations"])
        # every run is on hover, in the outcome panel
        hover = [h for t in figure["data"] if t.get("yaxis") == "y" for h in t["text"]]
        assert len(hover) == len(comparison.spec.entries) * 3
        assert any(h.startswith(f"{label}, seed 2: time limit") for h in hover)
    shown = browser.execute_script(
        "return document.getElementById('cell0').data.filter(t => t.name === 'failure' && t.yaxis === 'y')[0].x"
    )
    assert shown == [comparison.label(failing)] * 3
