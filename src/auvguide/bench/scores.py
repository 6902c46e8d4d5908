"""The score table (docs/benchmark.md §3): one row per vehicle x entry x condition.

Over every run of the cell's missions and seeds:

* ``runs``, ``failed``: the runs, and the fraction that did not succeed (diverged, stopped, or a
  waypoint missed);
* for each score: the mean over the successful runs and the 95th percentile (numpy's linear
  interpolation) over them; none when no run succeeded.

A failed run is counted in ``failed`` and in no score: a table reads the failure rate first,
then how well the successful runs did.
"""

import math

import numpy as np


def _value(x):
    if x is None:
        return math.nan
    x = float(x)
    return x if math.isfinite(x) else math.nan


def score_rows(suite, rows_by_vehicle):
    """The table's rows (dicts), in the order vehicle, entry (as listed), condition.

    rows_by_vehicle: {vehicle: comparison rows (``compare.table.comparison_rows``)}."""
    out = []
    for vehicle, v in suite.spec.vehicles.items():
        rows = rows_by_vehicle.get(vehicle, [])
        for entry in v.entries:
            for condition in suite.spec.conditions:
                cell = [r for r in rows if r["entry"] == entry and r["setting"] == condition]
                ok = [r for r in cell if r["success"]]
                row = {
                    "vehicle": vehicle,
                    "entry": entry,
                    "label": cell[0]["label"] if cell else entry,
                    "condition": condition,
                    "runs": len(cell),
                    "failed": (1.0 - len(ok) / len(cell)) if cell else math.nan,
                }
                for score in suite.spec.scores:
                    values = np.array([_value(r[score]) for r in ok])
                    values = values[np.isfinite(values)]
                    row[f"{score}_mean"] = float(values.mean()) if values.size else math.nan
                    row[f"{score}_p95"] = float(np.percentile(values, 95)) if values.size else math.nan
                out.append(row)
    return out


def columns(suite):
    return ["vehicle", "entry", "label", "condition", "runs", "failed"] + [
        f"{s}_{k}" for s in suite.spec.scores for k in ("mean", "p95")
    ]


def _fmt(x, digits=4):
    if isinstance(x, float):
        return "—" if not math.isfinite(x) else f"{x:.{digits}g}"
    return str(x)


def markdown(suite, rows, header):
    """The table as Markdown: a heading line with the suite, its version and the machine, then
    one line per vehicle x entry x condition."""
    scores = suite.spec.scores
    head = ["vehicle", "entry", "condition", "runs", "failed"] + [f"{s} mean / p95" for s in scores]
    lines = [header, "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [
            r["vehicle"],
            r["label"],
            r["condition"],
            str(r["runs"]),
            f"{r['failed']:.0%}" if math.isfinite(r["failed"]) else "—",
        ]
        cells += [f"{_fmt(r[f'{s}_mean'])} / {_fmt(r[f'{s}_p95'])}" for s in scores]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
