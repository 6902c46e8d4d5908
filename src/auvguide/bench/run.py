"""Running a suite: one comparison per vehicle into ``<out>/<vehicle>/``, then the score table."""

import csv
import json
import os
import platform
from pathlib import Path

from .._version import __version__
from ..compare.runner import cell_rows, check_targets, run_comparison
from ..compare.spec import load_comparison
from ..compare.table import comparison_rows
from ..io import atomic_file
from .scores import columns, markdown, score_rows


def machine():
    """The machine the table was made on: platform, processor, cores, Python."""
    return {
        "platform": platform.platform(),
        "machine": platform.machine(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
    }


def comparisons(suite, folder):
    """{vehicle: its comparison}, each file written into <folder>/<vehicle>/ and loaded."""
    return {v: load_comparison(str(suite.write_comparison(v, Path(folder) / v))) for v in suite.spec.vehicles}


def check(suite, folder, resume):
    """InputError if a vehicle's cell databases belong to another run or hold runs without resume
    (before anything is created: the comparisons are loaded from a scratch copy)."""
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        for vehicle, comparison in comparisons(suite, scratch).items():
            check_targets(comparison, Path(folder) / vehicle, resume)


def run_suite(suite, folder, resume=False, scheduler=None, workers=None, on_vehicle=None):
    """Run every vehicle's comparison; {vehicle: (comparison, outcome)}; stops at an interruption."""
    out = {}
    for vehicle, comparison in comparisons(suite, folder).items():
        if on_vehicle is not None:
            on_vehicle(vehicle, comparison)
        outcome = run_comparison(
            comparison, Path(folder) / vehicle, resume=resume, scheduler=scheduler, workers=workers
        )
        out[vehicle] = (comparison, outcome)
        if outcome.interrupted:
            break
    return out


def write_tables(suite, folder):
    """scores.md, scores.csv, scores.json of what is stored; (rows, written paths)."""
    folder = Path(folder)
    by_vehicle = {}
    for vehicle, comparison in comparisons(suite, folder).items():
        by_vehicle[vehicle] = comparison_rows(comparison, cell_rows(comparison, folder / vehicle))
    rows = score_rows(suite, by_vehicle)
    header = (
        f"Suite **{suite.name}** version `{suite.version}`, auvguide {__version__}, "
        f"{suite.spec.seeds} seeds; {machine()['platform']}, {machine()['cpu_count']} cores"
    )
    with atomic_file(folder / "scores.md", "w") as f:
        f.write(markdown(suite, rows, header))
    with atomic_file(folder / "scores.csv", "w") as f:
        w = csv.DictWriter(f, fieldnames=columns(suite), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if isinstance(v, float) and v != v else v) for k, v in r.items()})
    data = {
        "suite": suite.name,
        "suite_version": suite.version,
        "auvguide_version": __version__,
        "machine": machine(),
        "scores": [{k: (None if isinstance(v, float) and v != v else v) for k, v in r.items()} for r in rows],
    }
    with atomic_file(folder / "scores.json", "w") as f:
        json.dump(data, f, indent=1)
    return rows, [folder / "scores.md", folder / "scores.csv", folder / "scores.json"]


def write_report(suite, folder, figures):
    """report.md: the table, then per vehicle its comparison table and figures."""
    folder = Path(folder)
    lines = [f"# Benchmark {suite.name}, version {suite.version}", "", (folder / "scores.md").read_text(), ""]
    for vehicle in suite.spec.vehicles:
        lines += [
            f"## {vehicle}",
            "",
            f"Per mission and condition: [{vehicle}/comparison.md]({vehicle}/comparison.md)",
            "",
        ]
        for p in figures.get(vehicle, []):
            rel = Path(p).relative_to(folder)
            if rel.suffix == ".png":
                lines.append(f"![{rel.stem}]({rel})")
        lines.append("")
    with atomic_file(folder / "report.md", "w") as f:
        f.write("\n".join(lines))
    return folder / "report.md"
