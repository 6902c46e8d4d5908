"""report.html: self-contained, and drawn in a real (headless Chromium) browser with no network.

The browser tests need chromium, chromedriver and selenium (.ci/run installs them; the
``browser`` fixture is in conftest.py).
"""

import json
import re
import time

import numpy as np
import pytest

import auvguide as ag
from auvguide.core import metrics, rotation_matrix
from auvguide.plots.decimation import stride_indices
from auvguide.report import run as run_report
from auvguide.report.page import plotly_js


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    """Case 1's first two legs, recorded every 20th step, with its report."""
    m = ag.Mission.builtin("case1").with_changes(
        {"waypoints_m": [[0, 0, 0], [20, 20, -30], [60, 120, -30]], "simulation.record_every": 20}
    )
    result = ag.simulate(m)
    folder = tmp_path_factory.mktemp("run")
    return result, ag.write_report(result, folder)


def embedded(path):
    """The DATA object the page embeds."""
    text = path.read_text()
    start = text.index("const DATA = ") + len("const DATA = ")
    return json.JSONDecoder().raw_decode(text[start:])[0]


def test_report_is_self_contained(short):
    result, path = short
    text = path.read_text()
    js = plotly_js().decode()
    assert text.startswith("<!DOCTYPE html>") and js in text  # Plotly inlined, whole
    page = text.replace(js, "")
    # nothing to fetch: no script, stylesheet or image from elsewhere (the browser test below
    # also watches the network)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "<script src" not in page and "<link" not in page
    data = embedded(path)
    path_trace = next(d for d in data["trajectory"]["data"] if d["name"] == "AUV path")
    i = stride_indices(len(result.t), run_report.PATH_POINTS)
    np.testing.assert_allclose(path_trace["x"], result.x[i, 0], atol=5e-4)
    np.testing.assert_allclose(path_trace["z"], -result.x[i, 2], atol=5e-4)  # z = -depth
    wp = next(d for d in data["trajectory"]["data"] if d["name"] == "waypoints")
    assert wp["text"] == ["1", "2", "3"]
    np.testing.assert_allclose(data["motion"]["t"][-1], result.t[-1], atol=1e-3)


@pytest.mark.slow
def test_long_run_report_is_decimated(tmp_path):
    result = ag.simulate("case2")  # 28 000 samples
    path = ag.write_report(result, tmp_path)
    data = embedded(path)
    assert len(data["motion"]["t"]) <= run_report.MOTION_POINTS + 1
    for trace in data["series"]["data"]:
        assert len(trace["x"]) <= run_report.SERIES_POINTS + 4
    assert path.stat().st_size < 6_500_000  # plotly.js (~4.8 MB) and the data


# ----------------------------------------------------------------------------- in a browser


def load(driver, path, timeout_s=60.0):
    driver.get(path.as_uri())
    end = time.monotonic() + timeout_s
    while not driver.execute_script("return document.body.dataset.ready === '1'"):
        if time.monotonic() > end:
            raise AssertionError(f"{path.name} did not finish drawing; console: {driver.get_log('browser')}")
        time.sleep(0.1)


def errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def requests(driver):
    """URLs the page asked the network for (anything but file: and data:)."""
    urls = []
    for entry in driver.get_log("performance"):
        msg = json.loads(entry["message"])["message"]
        if msg["method"] == "Network.requestWillBeSent":
            url = msg["params"]["request"]["url"]
            if not url.startswith(("file:", "data:", "blob:")):
                urls.append(url)
    return urls


def test_run_report_in_a_browser(browser, short, tmp_path):
    result, path = short
    load(browser, path)
    assert errors(browser) == []
    assert requests(browser) == []
    # the 3-D plot holds the trajectory's points and is drawn (a WebGL canvas that is not blank)
    x = browser.execute_script("""
        const g = document.getElementById('trajectory');
        return g.data.find(d => d.name === 'AUV path').x;""")
    i = stride_indices(len(result.t), run_report.PATH_POINTS)
    np.testing.assert_allclose(x, result.x[i, 0], atol=5e-4)
    shot = tmp_path / "trajectory.png"
    browser.find_element("id", "trajectory").screenshot(str(shot))
    from PIL import Image

    img = np.asarray(Image.open(shot).convert("RGB"), dtype=float)
    assert img.shape[0] > 400 and img.std() > 10, "blank screenshot"
    blue = np.all(np.abs(img - [31, 119, 180]) < 40, axis=2)  # the path's colour
    assert blue.sum() > 200, "the path is not drawn"

    # the slider moves the vehicle: its vertices are the body turned by R(Theta) at the sample
    last = browser.execute_script("""
        const s = document.getElementById('time');
        s.value = s.max; s.dispatchEvent(new Event('input'));
        const g = document.getElementById('trajectory'), v = g.data[DATA.vehicle];
        return [parseInt(s.max), v.x, v.y, v.z, DATA.body, document.getElementById('time-label').textContent];""")
    k, vx, vy, vz, body, label = last
    data = embedded(path)
    state = np.array([data["motion"][c][k] for c in ("n", "e", "d", "phi", "theta", "psi")])
    verts = np.column_stack([body["x"], body["y"], body["z"]])
    expected = state[:3] + verts @ rotation_matrix(*state[3:]).T
    np.testing.assert_allclose(np.column_stack([vx, vy, -np.asarray(vz)]), expected, atol=1e-6)
    np.testing.assert_allclose(state[:3], result.x[-1, :3], atol=1e-3)
    assert label == f"t = {result.t[-1]:.1f} s"
    trail = browser.execute_script("return document.getElementById('trajectory').data[DATA.trail].x.length")
    assert trail == k + 1
    # the linked time plots' cursor follows the slider
    cursor = browser.execute_script("return document.getElementById('series').layout.shapes[0].x0")
    assert cursor == pytest.approx(result.t[-1], abs=1e-3)
    assert errors(browser) == []


def test_campaign_report_in_a_browser(browser, tmp_path):
    from auvguide.campaign import load_campaign, run_row, summarize
    from auvguide.report import write_campaign_report

    campaign = load_campaign("case1-robustness", runs=4)
    rows = [run_row(campaign, i) for i in range(4)]
    report = summarize(rows, {"runs": 4, "name": campaign.name})
    path = write_campaign_report(rows, report, tmp_path)
    load(browser, path)
    assert errors(browser) == [] and requests(browser) == []
    points = browser.execute_script("""
        const g = document.getElementById('runs');
        return g.data.map(d => [d.x, d.text]);""")
    ids = sorted(x for xs, _ in points for x in xs)
    assert ids == [0, 1, 2, 3]
    hover = {x: t for xs, ts in points for x, t in zip(xs, ts)}
    assert hover[2].startswith("run 2: ") and "max tracking error" in hover[2]
    hist = browser.execute_script("return document.getElementById('distributions').data.map(d => d.name)")
    labels = [m.label for m in metrics.RUN if m.name != "steady_offset_m"]  # no run stalled: no offset
    assert hist == labels


def test_report_of_a_diverged_or_one_sample_run(short, tmp_path):
    import dataclasses

    result, _ = short
    x = result.x.copy()
    x[len(x) // 2 :] = np.nan  # the state became non-finite half-way
    e = result.e.copy()
    e[len(e) // 2 :] = np.inf
    diverged = dataclasses.replace(
        result,
        x=x,
        e=e,
        status=2,
        message="the state became non-finite",
        run_metrics={**result.run_metrics, "max_tracking_error_m": float("inf")},
    )
    data = embedded(ag.write_report(diverged, tmp_path / "diverged"))  # JSON: NaN and inf -> null
    assert None in data["motion"]["n"] and None not in data["motion"]["n"][:10]
    assert "non-finite" in (tmp_path / "diverged" / "report.html").read_text()
    one = dataclasses.replace(
        result, **{k: getattr(result, k)[:1] for k in ("t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active")}
    )
    data = embedded(ag.write_report(one, tmp_path / "one"))
    assert len(data["motion"]["t"]) == 1
