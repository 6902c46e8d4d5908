"""The interactive report of a campaign: ``report.html`` beside report.json.

Distributions of the run metrics (histograms, one per metric that has a value; diverged runs left out and counted,
as in the PNG figures), every run as a point (max tracking error against run id,
failures marked) with that run's summary on hover, the statistics and the worst runs.
"""

import html
import json
from pathlib import Path

import numpy as np

from ..campaign.statistics import DIVERGED, METRICS, metric_values, summarize
from ..campaign.store import load_rows
from ..io import atomic_file
from .page import grid, numbers, table, write_page


def _fmt(v, spec=".4g"):
    return "-" if v is None or (isinstance(v, float) and not np.isfinite(v)) else format(v, spec)


def _short(value):
    """A drawn value for reading: numbers to 4 significant digits, vectors per component."""
    if isinstance(value, float):
        return float(f"{value:.4g}")
    if isinstance(value, list):
        return [_short(v) for v in value]
    return value


def _samples_text(samples):
    return ", ".join(f"{k} = {json.dumps(_short(v))}" for k, v in samples.items())


def _hover(row):
    samples = json.loads(row["samples"]) if isinstance(row["samples"], str) else row["samples"]
    lines = [
        f"run {row['run_id']}: {row['status']}",
        f"waypoints hit: {row['waypoints_hit']}" if row.get("waypoints_hit") is not None else "",
        f"max tracking error: {_fmt(row.get('max_tracking_error_m'))} m",
        f"max error at hits: {_fmt(row.get('max_error_at_hits_m'))} m",
        f"completion time: {_fmt(row.get('completion_time_s'))} s",
        f"control effort: {_fmt(row.get('control_effort_N_s'))} N s",
    ]
    lines += [f"{k} = {json.dumps(_short(v))}" for k, v in samples.items()]
    return "<br>".join(html.escape(x) for x in lines if x)


def _figures(rows, report):
    drawn = [r for r in rows if r["status"] not in DIVERGED]
    left_out = len(rows) - len(drawn)
    # a metric no drawn run has a value of (e.g. the steady offset when every run hit every
    # waypoint) gets no panel; the metrics table still lists it with n = 0
    shown = [(m, metric_values(drawn, m[0], m[3])) for m in METRICS]
    shown = [(m, values) for m, values in shown if values.size]
    cols = 3 if len(shown) > 4 else 2
    n_rows = max(-(-len(shown) // cols), 1)
    cells = grid(len(shown), cols, gap_x=0.07, gap_y=0.22 / max(n_rows - 1, 1) if n_rows > 1 else 0.0)
    hist, layout = (
        [],
        dict(
            height=60 + 290 * n_rows,
            margin=dict(l=60, r=20, t=40, b=50),
            showlegend=False,
            title=dict(
                text="distributions" + (f" ({left_out} diverged runs not drawn)" if left_out else ""),
                font=dict(size=14),
            ),
        ),
    )
    for k, ((_, label, unit, pop), values) in enumerate(shown):
        ax = "" if k == 0 else str(k + 1)
        hist.append(
            dict(
                type="histogram",
                x=numbers(values, 6),
                xaxis=f"x{ax}",
                yaxis=f"y{ax}",
                name=label,
                marker=dict(color="#1f77b4"),
            )
        )
        x_domain, y_domain = cells[k]
        layout[f"xaxis{ax}"] = dict(
            domain=x_domain,
            anchor=f"y{ax}",
            title=dict(text=f"{label} ({unit}), {pop} runs, n = {values.size}", font=dict(size=11)),
        )
        layout[f"yaxis{ax}"] = dict(domain=y_domain, anchor=f"x{ax}", title=dict(text="runs"))
    runs = []
    for ok, name, color, symbol in ((True, "success", "#1f77b4", "circle"), (False, "failure", "#d62728", "x")):
        sel = [r for r in drawn if bool(r["success"]) == ok and r.get("max_tracking_error_m") is not None]
        runs.append(
            dict(
                type="scattergl",
                mode="markers",
                name=name,
                x=[r["run_id"] for r in sel],
                y=numbers([r["max_tracking_error_m"] for r in sel], 6),
                text=[_hover(r) for r in sel],
                hoverinfo="text",
                marker=dict(color=color, symbol=symbol, size=6 if ok else 9),
            )
        )
    runs_layout = dict(
        height=420,
        margin=dict(l=60, r=20, t=40, b=50),
        hovermode="closest",
        title=dict(text="every run (hover for its summary)", font=dict(size=14)),
        xaxis=dict(title=dict(text="run id")),
        yaxis=dict(title=dict(text="max tracking error (m)"), type="log"),
    )
    return dict(data=hist, layout=layout), dict(data=runs, layout=runs_layout)


def _tables(report):
    lo, hi = report["success_rate_95ci"] or (None, None)
    rate = report["success_rate"]
    overview = table(
        ["", "value"],
        [
            ["runs stored / asked", f"{report['stored']} / {report['runs']}"],
            ["successes", report["successes"]],
            ["failures", report["failures"]],
            [
                "success rate (95 % Wilson interval)",
                "-" if rate is None else f"{100 * rate:.1f} % ({100 * lo:.1f} - {100 * hi:.1f} %)",
            ],
        ]
        + [[f"status: {k}", v] for k, v in report["statuses"].items()],
    )
    metric_rows = []
    for m in report["metrics"].values():
        metric_rows.append(
            [f"{m['label']} ({m['unit']}), {m['population']} runs", m["count"]]
            + [_fmt(m.get(k)) for k in ("mean", "p5", "p50", "p95", "max")]
        )
    metrics = table(["metric", "n", "mean", "p5", "p50", "p95", "max"], metric_rows)
    worst = table(
        ["run", "status", "hits", "max tracking error (m)", "max error at hits (m)", "drawn parameters"],
        [
            [
                w["run_id"],
                w["status"],
                w["waypoints_hit"],
                _fmt(w["max_tracking_error_m"]),
                _fmt(w["max_error_at_hits_m"]),
                _samples_text(w["samples"]),
            ]
            for w in report["worst_runs"]
        ],
    )
    return overview, metrics, worst


_SCRIPT = r"""
Promise.all([
  Plotly.newPlot('distributions', DATA.distributions.data, DATA.distributions.layout, {responsive: true}),
  Plotly.newPlot('runs', DATA.runs.data, DATA.runs.layout, {responsive: true}),
]).then(() => { document.body.dataset.ready = '1'; });
"""


def write_campaign_report(rows, report, folder):
    """Write folder/report.html from the stored rows and the report (campaign.statistics.summarize).

    The folder is created if needed; returns the file's Path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    distributions, runs = _figures(rows, report)
    overview, metrics, worst = _tables(report)
    name = html.escape(str(report["campaign"]))
    body = f"""
<h1>campaign {name}</h1>
<div class="row"><div><h2>Outcome</h2>{overview}</div><div><h2>Metrics</h2>{metrics}</div></div>
<div id="distributions"></div><div id="runs"></div>
<h2>Worst runs</h2><div class="note">{html.escape(report["worst_runs_order"])}</div>{worst}
"""
    return write_page(
        folder / "report.html",
        f"auvguide campaign: {report['campaign']}",
        body,
        {"distributions": distributions, "runs": runs},
        _SCRIPT,
    )


def write_campaign_outputs(db, folder=None, figures=True, worst=None):
    """Compute the report of database db (``campaign.statistics.summarize``) and write it into
    folder (default: db's): report.json, report.html (interactive: distributions, every run with
    its summary on hover, the worst runs; one file, opens offline) and the figures
    (histograms.png, cdfs.png, sensitivity.png).

    Returns (report, list of written paths)."""
    rows, meta = load_rows(db)
    if worst is None:
        payload = json.loads(meta["payload"])
        worst = payload["spec"].get("report", {}).get("worst_runs", 10)
    report = summarize(rows, meta, worst)
    db = Path(db)
    folder = Path(folder) if folder is not None else (db if db.is_dir() else db.parent)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    with atomic_file(folder / "report.json", "w") as f:
        json.dump(report, f, indent=2, allow_nan=False)
    written.append(folder / "report.json")
    if figures and rows:  # the PNGs and report.html (~5 MB, most of it Plotly's JavaScript)
        from ..plots.campaign import campaign_figures

        written.append(write_campaign_report(rows, report, folder))
        written += campaign_figures(rows, report).save(folder, dpi=110)
    return report, written
