"""``auvguide compare``: validate, run every cell, write comparison.csv, comparison.md, report.html and
the figures."""

import sqlite3
import time
from pathlib import Path

from rich.markup import escape

from ..campaign.runner import check_cluster
from ..campaign.store import count_below, db_path
from ..compare.runner import cell_folder, cell_rows, check_targets, run_comparison
from ..compare.spec import load_comparison
from ..compare.table import comparison_rows, markdown, summary, write_csv
from ..errors import InputError
from ..io import atomic_file, check_folder
from ..plots.compare import saturation, seed0_results, write_figures
from ..signals import interrupts

INTERRUPTED, WRITE_FAILED = 130, 3


def write_outputs(comparison, folder, figures=True, between=None):
    """comparison.csv, comparison.md and (figures) the figures of what is stored; the written paths.

    between() is called between the files (each written whole): where a held Ctrl-C stops the
    writing (``compare_main``), never inside a file or a library's callback."""
    between = between or (lambda: None)
    folder = Path(folder)
    rows = comparison_rows(comparison, cell_rows(comparison, folder))
    written = [write_csv(rows, folder / "comparison.csv")]
    between()
    results = seed0_results(comparison, between) if figures else {}
    between()
    sat = {key: saturation(r) for key, r in results.items()}
    with atomic_file(folder / "comparison.md", "w") as f:
        f.write(markdown(comparison, summary(comparison, rows, sat)))
    written.append(folder / "comparison.md")
    if figures:
        between()
        from ..report.compare import write_compare_report

        written.append(write_compare_report(comparison, rows, folder))
        between()
        written += write_figures(comparison, rows, results, folder, between)
    return rows, written


def compare_main(
    spec, out_dir=None, scheduler=None, workers=None, resume=False, figures=True, seeds=None, out=None, err=None
):
    """Run a comparison from the command line; the exit code (InputError is the caller's).

    As a campaign: Ctrl-C or SIGTERM at any moment stops the runs and ends it with 130 and the
    command that continues it, writing nothing more (every cell's database holds exactly its
    committed chunks; the tables and figures are written once every run is stored); a full disk
    or a read-only folder ends it with 3 in one line. A signal while the tables and figures are
    written stops that too (130; the files already written are whole, atomic_file)."""
    with interrupts():
        try:
            check_cluster(scheduler, workers)
            comparison = load_comparison(spec, seeds=seeds)
            folder = check_folder(out_dir if out_dir is not None else Path("results") / comparison.name)
            check_targets(comparison, folder, resume)  # before anything is created or started
            again = escape(f"auvguide compare {spec} --out {folder} --resume" + (f" --seeds {seeds}" if seeds else ""))
        except KeyboardInterrupt:
            return _say(err, "[bold red]interrupted[/] while the comparison was loaded; nothing was created")
        try:
            return _run(comparison, folder, again, scheduler, workers, resume, figures, out, err)
        except KeyboardInterrupt:  # between the steps: the databases hold whole chunks only
            return _say(
                err,
                f"[bold red]interrupted[/]: {_stored(comparison, folder)}/{comparison.runs} runs "
                f"stored; continue with: {again}",
            )


def _say(err, line, code=INTERRUPTED):
    """Print the closing line (a second signal meanwhile is held and dropped); the exit code
    (the command line then ignores further signals while the process exits: cli.OneLineErrors)."""
    with interrupts("hold", deliver=False):
        err.print(line, highlight=False, soft_wrap=True)
    return code


def _stored(comparison, folder):
    """Runs stored in every cell's database ('?' if one cannot be read)."""
    try:
        return sum(
            count_below(db_path(cell_folder(folder, cell)), cell.campaign.runs)
            for cell in comparison.cells
            if db_path(cell_folder(folder, cell)).exists()
        )
    except (OSError, sqlite3.Error, InputError):
        return "?"


def _run(comparison, folder, again, scheduler, workers, resume, figures, out, err):
    from ..io import write_problem

    out.print(
        f"comparison [bold]{escape(comparison.name)}[/]: {len(comparison.spec.entries)} entries x "
        f"{len(comparison.missions)} missions x {len(comparison.spec.model_errors)} model errors, "
        f"{comparison.runs} runs",
        highlight=False,
        soft_wrap=True,
    )
    outcome, interrupted = None, False
    try:
        outcome = run_comparison(
            comparison,
            folder,
            resume=resume,
            scheduler=scheduler,
            workers=workers,
            on_start=lambda d, n: err.print(f"{escape(d)}: {n} workers", highlight=False),
        )
        interrupted = outcome.interrupted
    except KeyboardInterrupt:  # while the cluster started or stopped, or between cells
        interrupted = True
    except (OSError, sqlite3.Error) as e:  # a full disk, a read-only folder: committed chunks stay
        problem = write_problem(e) if isinstance(e, OSError) else f"cannot write the cell databases: {e}"
        return _say(
            err,
            f"[bold red]error:[/] {escape(problem)}; {_stored(comparison, folder)}/{comparison.runs} "
            f"runs are stored in {escape(str(folder))}; once there is space (or the folder is "
            f"writable) again, continue with: {again}",
            WRITE_FAILED,
        )
    if interrupted:
        return _say(
            err,
            f"[bold red]interrupted[/]: {_stored(comparison, folder)}/{comparison.runs} runs stored; "
            f"continue with: {again}",
        )
    t0 = time.perf_counter()

    def stop_if_interrupted():
        if seen:
            raise KeyboardInterrupt

    try:
        with interrupts("hold", deliver=False) as seen:  # Ctrl-C stops at the next file boundary
            rows, written = write_outputs(comparison, folder, figures, stop_if_interrupted)
    except KeyboardInterrupt:
        return _say(
            err,
            f"[bold red]interrupted[/] while the tables and figures were written (every run is "
            f"stored); write them with: {again}",
        )
    except (OSError, sqlite3.Error) as e:
        problem = write_problem(e) if isinstance(e, OSError) else f"cannot read the cell databases: {e}"
        return _say(
            err,
            f"[bold red]error:[/] {escape(problem)}; every run is stored in {escape(str(folder))}; "
            f"write the tables and figures again with: {again}",
            WRITE_FAILED,
        )
    rate = ""
    if outcome.computed == len(rows):  # every stored run was computed now
        steps = sum(r["steps"] or 0 for r in rows)
        rate = f" ({steps / max(outcome.elapsed_s, 1e-9):,.0f} vehicle-steps/s, cluster start included)"
    out.print(
        f"{outcome.computed} runs computed in {outcome.elapsed_s:.1f} s on {escape(outcome.cluster)}{rate}; "
        f"tables and figures in {time.perf_counter() - t0:.1f} s",
        highlight=False,
        soft_wrap=True,
    )
    out.print(
        f"results: {escape(str(folder))}/comparison.md, comparison.csv"
        + (f", report.html, {len(written) - 3} figures" if figures else ""),
        highlight=False,
        soft_wrap=True,
    )
    if outcome.failures:
        for key, text in outcome.failures[:5]:
            err.print(
                f"[bold red]{escape('/'.join(key))} failed[/]: {escape(' '.join(text.split()))}",
                highlight=False,
                soft_wrap=True,
            )
        return _say(err, f"retry with: {again}", 1)
    return 0
