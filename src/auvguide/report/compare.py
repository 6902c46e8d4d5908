"""The interactive report of a comparison: ``report.html`` beside comparison.csv.

Per mission and model error, one figure of stacked panels sharing the entries' axis: the
outcome of every run (one marker per current seed: a hit-every-waypoint run a filled circle,
a failed one a red cross, a diverged one a red diamond, so an entry that failed every seed
shows a row of crosses), then the distribution of each run metric over the seeds (a box per
entry and every run as a point; failed runs drawn as red crosses; an entry with no finite
value says so in the panel). Hovering a marker shows that run's status and metrics. Then the
table of means per entry (comparison.md's numbers).
"""

import html
from pathlib import Path

import numpy as np

from ..core import metrics
from .page import grid, numbers, table, write_page

PANEL_HEIGHT = 210  # px per panel
_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22")


def _finite(v):
    return v is not None and isinstance(v, (int, float)) and np.isfinite(v)


def _fmt(v, spec=".4g"):
    return format(v, spec) if _finite(v) else "-"


def _hover(row):
    lines = [
        f"{row['label']}, seed {row['seed']}: {row['status']}",
        f"waypoints hit: {row['waypoints_hit']} / {row['waypoints']}",
        *[f"{m.label}: {_fmt(row.get(m.name))} {m.unit}" for m in metrics.RUN],
    ]
    return "<br>".join(html.escape(str(x)) for x in lines)


def _outcome(row):
    """'success', 'failure' or 'diverged'."""
    if row.get("diverged"):
        return "diverged"
    return "success" if row["success"] else "failure"


def cell_figure(comparison, rows, mission, setting):
    """Plotly JSON of one mission and model error: the outcome panel and one panel per run metric."""
    mine = [r for r in rows if r["mission"] == mission and r["setting"] == setting]
    entries = [e for e in comparison.spec.entries if any(r["entry"] == e for r in mine)]
    labels = [comparison.label(e) for e in entries]
    panels = [("outcome (seed)", None)] + [(f"{m.label} ({m.unit})", m) for m in metrics.RUN]
    cells = grid(len(panels), 1, gap_y=0.035)
    traces, annotations = [], []
    layout = dict(
        height=80 + PANEL_HEIGHT * len(panels),
        margin=dict(l=90, r=20, t=50, b=150),
        hovermode="closest",
        showlegend=True,
        legend=dict(orientation="h", x=0, y=1.0, yanchor="bottom"),
        title=dict(text=f"{html.escape(mission)}, model error {html.escape(setting)}", font=dict(size=14)),
        boxmode="overlay",  # one box per entry, on its category
    )
    for k, ((title, metric), (_, y_domain)) in enumerate(zip(panels, cells)):
        ax = "" if k == 0 else str(k + 1)
        layout[f"yaxis{ax}"] = dict(domain=y_domain, anchor=f"x{ax}", title=dict(text=title, font=dict(size=11)))
        xaxis = dict(domain=[0.0, 1.0], anchor=f"y{ax}", showticklabels=k == len(panels) - 1, tickangle=-30)
        if k:
            xaxis["matches"] = "x"  # one entries' axis for every panel
        else:
            xaxis.update(type="category", categoryorder="array", categoryarray=labels)
        layout[f"xaxis{ax}"] = xaxis
        if metric is None:
            for outcome, color, symbol, size in (
                ("success", "#1a7f37", "circle", 8),
                ("failure", "#d62728", "x", 11),
                ("diverged", "#d62728", "diamond", 10),
            ):
                sel = [r for r in mine if _outcome(r) == outcome]
                traces.append(
                    dict(
                        type="scatter",
                        mode="markers",
                        name=outcome,
                        legendgroup=outcome,
                        x=[r["label"] for r in sel],
                        y=[r["seed"] for r in sel],
                        text=[_hover(r) for r in sel],
                        hoverinfo="text",
                        marker=dict(color=color, symbol=symbol, size=size),
                        xaxis=f"x{ax}",
                        yaxis=f"y{ax}",
                    )
                )
            layout[f"yaxis{ax}"]["dtick"] = 1
            continue
        for j, (entry, label) in enumerate(zip(entries, labels)):
            runs = [r for r in mine if r["entry"] == entry]
            good = [r for r in runs if _finite(r.get(metric.name))]
            ok = [r for r in good if r["success"]]
            bad = [r for r in good if not r["success"]]
            color = _COLORS[j % len(_COLORS)]
            if ok:
                traces.append(
                    dict(
                        type="box",
                        name=label,
                        legendgroup=label,
                        showlegend=False,
                        x=[label] * len(ok),
                        y=numbers([r[metric.name] for r in ok], 6),
                        text=[_hover(r) for r in ok],
                        hoverinfo="text",
                        boxpoints="all",
                        jitter=0.4,
                        pointpos=0,
                        marker=dict(color=color, size=6),
                        line=dict(color=color, width=1.2),
                        xaxis=f"x{ax}",
                        yaxis=f"y{ax}",
                    )
                )
            if bad:
                traces.append(
                    dict(
                        type="scatter",
                        mode="markers",
                        name="failure",
                        legendgroup="failure",
                        showlegend=False,
                        x=[label] * len(bad),
                        y=numbers([r[metric.name] for r in bad], 6),
                        text=[_hover(r) for r in bad],
                        hoverinfo="text",
                        marker=dict(color="#d62728", symbol="x", size=10),
                        xaxis=f"x{ax}",
                        yaxis=f"y{ax}",
                    )
                )
            if not good:
                failed = sum(not r["success"] for r in runs)
                annotations.append(
                    dict(
                        xref=f"x{ax}",
                        yref=f"y{ax} domain",
                        x=label,
                        y=0.5,
                        text=f"no value ({failed}/{len(runs)} failed)" if failed else "no value",
                        showarrow=False,
                        font=dict(size=10, color="#d62728" if failed else "#666"),
                    )
                )
    layout["annotations"] = annotations
    return dict(data=traces, layout=layout)


def _means(comparison, rows, mission, setting):
    mine = [r for r in rows if r["mission"] == mission and r["setting"] == setting]
    out, classes = [], []
    for entry in comparison.spec.entries:
        runs = [r for r in mine if r["entry"] == entry]
        if not runs:
            continue
        ok = sum(bool(r["success"]) for r in runs)
        line = [comparison.label(entry), f"{ok} / {len(runs)}"]
        for m in metrics.RUN:
            v = [r[m.name] for r in runs if _finite(r.get(m.name))]
            line.append(_fmt(float(np.mean(v))) if v else "-")
        out.append(line[:1] + line[2:] + line[1:2])
        classes.append("ok" if ok == len(runs) else "bad")
    header = ["entry"] + [f"{m.label} ({m.unit})" for m in metrics.RUN] + ["successes"]
    return table(header, out, classes)


_SCRIPT = r"""
Promise.all(DATA.cells.map((c, k) => Plotly.newPlot('cell' + k, c.data, c.layout, {responsive: true})))
  .then(() => { document.body.dataset.ready = '1'; });
"""


def write_compare_report(comparison, rows, folder):
    """Write folder/report.html of a comparison from its rows (``compare.table.comparison_rows``);
    the folder is created if needed; returns the file's Path.

    Parameters
    ----------
    comparison : Comparison
        The loaded comparison (``compare.spec.load_comparison``).
    rows : list of dict
        One row per entry x mission x setting x seed, as in comparison.csv.
    folder : str or Path
        Where report.html goes.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    figures, sections = [], []
    for mission in comparison.missions:
        for setting in comparison.spec.model_errors:
            if not any(r["mission"] == mission and r["setting"] == setting for r in rows):
                continue
            k = len(figures)
            figures.append(cell_figure(comparison, rows, mission, setting))
            sections.append(
                f"<h2>{html.escape(mission)}, model error {html.escape(setting)}</h2>"
                f'<div id="cell{k}"></div><h3>means over the seeds</h3>'
                f"{_means(comparison, rows, mission, setting)}"
            )
    n_ok = sum(bool(r["success"]) for r in rows)
    body = f"""
<h1>comparison {html.escape(str(comparison.name))}</h1>
<div class="note">{len(comparison.spec.entries)} entries x {len(comparison.missions)} missions x
{len(comparison.spec.model_errors)} model errors; {len(rows)} runs, {n_ok} hit every waypoint.
Hover a marker for that run's status and metrics; red crosses are runs that failed.</div>
{"".join(sections)}
"""
    return write_page(
        folder / "report.html", f"auvguide comparison: {comparison.name}", body, {"cells": figures}, _SCRIPT
    )
