"""The command-line side of campaigns: ``auvguide campaign`` and ``auvguide run --from-campaign``.

Kept here so that ``cli.py`` only declares the options."""

import json
import sqlite3
import time
from pathlib import Path

import numpy as np
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table
from rich.text import Text

from .._version import __version__
from ..campaign.reruns import stored_mission
from ..campaign.runner import check_cluster
from ..campaign.spec import load_campaign
from ..campaign.store import check_target, count_below, db_path, read_meta
from ..core import metrics
from ..core.status import FINISHED, MESSAGES, NON_FINITE, PITCH_SINGULAR, TIME_LIMIT
from ..errors import InputError
from ..io import check_folder
from ..report.campaign import write_campaign_outputs
from ..signals import interrupts

INTERRUPTED, WRITE_FAILED = 130, 3


def campaign_main(
    spec, out_dir=None, runs=None, scheduler=None, workers=None, resume=False, figures=True, out=None, err=None
):
    """Run a campaign from the command line; returns the exit code (InputError is the caller's).

    Ctrl-C or SIGTERM at any moment ends it with 130 and the command that continues it;
    a full disk or a read-only folder with 3; a lost Dask scheduler or failed chunks with 1.
    In every case the database holds exactly the chunks committed before."""
    with interrupts():
        try:
            check_cluster(scheduler, workers)
            campaign = load_campaign(spec, runs=runs)
            folder = check_folder(out_dir if out_dir is not None else Path("results") / campaign.name)
            meta = check_target(campaign, folder, resume)  # before anything is created or started
            again = escape(f"auvguide campaign {spec} --out {folder} --resume" + (f" --runs {runs}" if runs else ""))
        except KeyboardInterrupt:
            err.print("[bold red]interrupted[/] while the campaign was loaded; nothing was created", highlight=False)
            return INTERRUPTED
        try:
            return _run(campaign, folder, meta, again, scheduler, workers, resume, figures, out, err)
        except KeyboardInterrupt:  # before the run started
            err.print(
                f"[bold red]interrupted[/] before any run was stored; start it again with: {again}",
                highlight=False,
                soft_wrap=True,
            )
            return INTERRUPTED


def _run(campaign, folder, meta, again, scheduler, workers, resume, figures, out, err):
    from ..campaign.runner import run_campaign

    if meta is not None and meta.get("package_version") != __version__:
        err.print(
            f"[yellow]warning[/]: {escape(str(db_path(folder)))} was started with auvguide "
            f"{escape(str(meta.get('package_version')))}, this is {__version__}: if the simulation changed "
            "in between, old and new rows differ",
            highlight=False,
            soft_wrap=True,
        )
    params = ", ".join(campaign.spec.parameters) or "none"
    out.print(
        f"campaign [bold]{escape(campaign.name)}[/]: {campaign.runs} runs of {escape(campaign.base.name)}, "
        f"seed {campaign.spec.seed}; drawn: {escape(params)}",
        highlight=False,
        soft_wrap=True,
    )

    bar = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("runs  {task.fields[rate]}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=err,
        transient=True,
    )
    state = {"task": None, "first": None, "t0": None}

    def on_start(description, n_workers):
        err.print(
            f"{escape(description)}: {n_workers} worker{'s' if n_workers != 1 else ''} (1 thread each)", highlight=False
        )
        state["t0"] = time.perf_counter()

    def progress(stored, total):
        if state["task"] is None:
            state["task"] = bar.add_task(escape(campaign.name), total=total, completed=stored, rate="")
            state["first"] = stored
            return
        rate = ""
        if state["t0"] is not None and stored > state["first"]:
            rate = f"{(stored - state['first']) / max(time.perf_counter() - state['t0'], 1e-9):.1f}/s"
        bar.update(state["task"], completed=stored, rate=rate)

    outcome, interrupted, write_error = None, False, None
    try:
        with bar:
            outcome = run_campaign(
                campaign,
                folder,
                resume=resume,
                scheduler=scheduler,
                workers=workers,
                progress=progress,
                on_start=on_start,
            )
    except KeyboardInterrupt:  # while the cluster was starting or stopping
        interrupted = True
    except (OSError, sqlite3.Error) as e:  # a full disk, a read-only folder: committed chunks stay
        write_error = e
    # the report of what is stored is written whatever happened; a second Ctrl-C meanwhile is held
    with interrupts("hold", deliver=False) as held:
        code = _summary(
            campaign,
            folder,
            outcome,
            interrupted or (outcome is not None and outcome.interrupted),
            write_error,
            again,
            scheduler,
            figures,
            out,
            err,
        )
    if held and code != INTERRUPTED:
        err.print(f"[bold red]interrupted[/]; continue with: {again}", highlight=False, soft_wrap=True)
        code = INTERRUPTED
    return code


def _stored(db, runs):
    """Runs stored in db (0 without a database; '?' if it cannot even be read any more)."""
    try:
        return count_below(db, runs) if db.exists() and read_meta(db) is not None else 0
    except (OSError, sqlite3.Error, InputError):
        return "?"


def _summary(campaign, folder, outcome, interrupted, write_error, again, scheduler, figures, out, err):
    """The report and the closing lines; the exit code."""
    db = db_path(folder)
    stored = _stored(db, campaign.runs)
    where = escape(str(db))
    if write_error is not None:
        from ..io import write_problem

        problem = (
            write_problem(write_error) if isinstance(write_error, OSError) else f"cannot write {db}: {write_error}"
        )
        err.print(
            f"[bold red]error:[/] {escape(problem)}; {stored}/{campaign.runs} runs are stored in {where}; "
            f"once there is space (or the folder is writable) again, continue with: {again}",
            highlight=False,
            soft_wrap=True,
        )
        return WRITE_FAILED
    if stored in (0, "?") and (outcome is None or not outcome.computed):
        if interrupted:
            err.print(
                f"[bold red]interrupted[/] before any run was stored; start it again with: {again}",
                highlight=False,
                soft_wrap=True,
            )
            return INTERRUPTED
    try:
        report, written = write_campaign_outputs(db, figures=figures) if db.exists() else (None, [])
        if db.exists():  # the runs table for pandas / DuckDB (interop/parquet.py)
            from ..interop.parquet import write_runs_parquet

            written.append(write_runs_parquet(db))
    except OSError as e:
        from ..io import write_problem

        err.print(
            f"[bold red]error:[/] {escape(write_problem(e))}; {stored}/{campaign.runs} runs are stored in "
            f"{where}; write the report again with: {again}",
            highlight=False,
            soft_wrap=True,
        )
        return WRITE_FAILED
    if report is not None:
        out.print(report_table(report))
        if report["worst_runs"]:
            out.print(worst_table(report))
        if report["diverged_excluded"]:
            out.print(
                f"{report['diverged_excluded']} diverged runs are left out of the metric statistics", highlight=False
            )
    if outcome is not None and outcome.computed:
        out.print(
            f"{outcome.computed} runs computed in {outcome.elapsed_s:.1f} s on {escape(outcome.cluster)} "
            f"({outcome.computed / max(outcome.elapsed_s, 1e-9):.1f} runs/s, cluster start included)",
            highlight=False,
        )
    if report is not None:
        out.print(
            f"results: {where} ({report['stored']}/{report['runs']} runs), "
            f"{', '.join(p.name for p in written)} in {escape(str(folder))}/",
            highlight=False,
            soft_wrap=True,
        )
        out.print(
            f"re-run one with its time series: auvguide run --from-campaign {where} RUN_ID",
            highlight=False,
            soft_wrap=True,
        )
    if interrupted:
        err.print(
            f"[bold red]interrupted[/]: {stored}/{campaign.runs} runs stored; continue with: {again}",
            highlight=False,
            soft_wrap=True,
        )
        return INTERRUPTED
    if outcome is not None and outcome.lost_scheduler:
        err.print(
            f"[bold red]lost the Dask scheduler[/] {escape(str(scheduler or ''))}: {stored}/{campaign.runs} "
            f"runs stored; once it is back, continue with: {again}",
            highlight=False,
            soft_wrap=True,
        )
        return 1
    if outcome is not None and outcome.failures:
        for first, last, text in outcome.failures[:5]:
            err.print(
                f"[bold red]chunk of runs {first}..{last} failed[/]: {escape(' '.join(text.split()))}",
                highlight=False,
                soft_wrap=True,
            )
        err.print(
            f"{len(outcome.failures)} chunks failed; "
            f"{campaign.runs - stored if stored != '?' else 'some'} runs missing; "
            f"retry them with: {again}",
            highlight=False,
            soft_wrap=True,
        )
        return 1
    return 0


def _fmt(v, digits=4):
    if v is None:
        return "-"
    if 1e3 <= abs(v) < 1e7:
        return f"{v:.0f}" if digits < 6 or abs(v) >= 1e5 else f"{v:.{digits}g}"
    if v == 0 or 1e-3 <= abs(v) < 1e3:
        return f"{v:.{digits}g}"
    return f"{v:.3g}"


SHORT_STATUS = {
    MESSAGES[FINISHED]: "ok",
    MESSAGES[TIME_LIMIT]: "time limit",
    MESSAGES[NON_FINITE]: "diverged",
    MESSAGES[PITCH_SINGULAR]: "pitch near 90 deg",
}


def report_table(report):
    rate = report["success_rate"]
    lo, hi = report["success_rate_95ci"] or (None, None)
    title = f"{report['campaign']}: {report['stored']}/{report['runs']} runs, success " + (
        f"{100 * rate:.1f} % (95 % CI {100 * lo:.1f}-{100 * hi:.1f} %)" if rate is not None else "-"
    )
    rows = []
    for metric in metrics.RUN:
        m = report["metrics"][metric.name]
        rows.append(
            [
                f"{metric.label} ({metric.unit})",
                f"{m['count']} {'all' if metric.population == 'all' else 'ok'}",
                *(_fmt(m.get(k)) for k in ("p5", "p50", "p95", "max")),
            ]
        )
    table = Table(title=Text(title))
    table.add_column("metric", overflow="fold")  # the labels wrap in a narrow terminal; numbers never shrink
    for j, name in enumerate(("runs", "p5", "p50", "p95", "max"), start=1):
        width = max([len(name)] + [len(r[j]) for r in rows])
        table.add_column(name, justify="left" if j == 1 else "right", no_wrap=True, min_width=width)
    for row in rows:
        table.add_row(*row)
    return table


def worst_table(report):
    table = Table(title=Text(f"worst {len(report['worst_runs'])} runs: {report['worst_runs_order']}"))
    table.add_column("run", justify="right", no_wrap=True)
    table.add_column("status", no_wrap=True)
    table.add_column("hit", justify="right", no_wrap=True)
    table.add_column("max err (m)", justify="right", no_wrap=True)
    table.add_column("time (s)", justify="right", no_wrap=True)
    table.add_column("drawn parameters", overflow="fold")
    for w in report["worst_runs"]:
        drawn = "  ".join(f"{_short_key(k)}={_short(v)}" for k, v in w["samples"].items())
        status = (
            "[green]ok[/]" if w["success"] else f"[red]{escape(str(SHORT_STATUS.get(w['status'], w['status'])))}[/]"
        )
        table.add_row(
            str(w["run_id"]),
            status,
            str(w["waypoints_hit"] if w["waypoints_hit"] is not None else "-"),
            _fmt(w["max_tracking_error_m"]),
            _fmt(w["completion_time_s"], 6),
            Text(drawn),
        )
    return table


def _short_key(key):
    parts = key.split(".")
    return ".".join(parts[-2:]) if parts[-1] in ("mean", "0", "1", "2", "3", "4", "5") or len(parts) > 2 else parts[-1]


def _short(v):
    if isinstance(v, float):
        return f"{v:.3g}"
    if isinstance(v, list):
        return "[" + ", ".join(_short(x) for x in v) + "]"
    return str(v)


# ------------------------------------------------------------------------------ run --from-campaign


def mission_from_campaign(db, run_id):
    """(Mission, row, default run folder) of one stored run: the base mission and the run's overrides."""
    return stored_mission(db, run_id)


def differences(result, row):
    """Fields in which a full re-run differs from the stored row (empty: it reproduces exactly)."""
    from ..campaign.runner import _finite

    mine = {
        "success": int(result.ok),
        "status": result.message,
        "steps": int(result.steps),
        **{name: _finite(value) for name, value in result.metrics.items()},
        "hit_times_s": [_finite(t) for t in result.hit_time],
        "closest_m": [_finite(c) for c in result.closest],
    }
    stored = {k: (json.loads(row[k]) if k in ("hit_times_s", "closest_m") else row[k]) for k in mine}
    return [k for k in mine if not _same(mine[k], stored[k])]


def _same(a, b):
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (np.isnan(a) and np.isnan(b))
    return a == b
