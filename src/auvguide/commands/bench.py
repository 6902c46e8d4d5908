"""``auvguide bench``: validate the suite, run every vehicle's comparison, write the score table,
the figures and the report."""

from pathlib import Path

from rich.markup import escape

from ..bench.run import check, comparisons, run_suite, write_report, write_tables
from ..bench.suite import load_suite
from ..campaign.runner import check_cluster
from ..io import check_folder
from ..signals import interrupts
from .compare import write_outputs

INTERRUPTED = 130


def bench_main(name, out_dir=None, scheduler=None, workers=None, resume=False, figures=True, out=None, err=None):
    """Run a suite from the command line; the exit code (InputError is the caller's)."""
    with interrupts():
        check_cluster(scheduler, workers)
        suite = load_suite(name)
        folder = check_folder(out_dir if out_dir is not None else Path("results") / suite.name)
        check(suite, folder, resume)
        again = escape(f"auvguide bench {name} --out {folder} --resume")
        out.print(
            f"suite [bold]{escape(suite.name)}[/] version {suite.version}: {len(suite.spec.vehicles)} vehicles, "
            f"{len(suite.spec.conditions)} conditions, {suite.spec.seeds} seeds",
            highlight=False,
            soft_wrap=True,
        )
        try:
            done = run_suite(
                suite,
                folder,
                resume,
                scheduler,
                workers,
                on_vehicle=lambda v, c: err.print(f"  {escape(v)}: {c.runs} runs", highlight=False),
            )
        except KeyboardInterrupt:
            done = None
        if done is None or any(o.interrupted for _, o in done.values()):
            err.print(f"[bold red]interrupted[/]: continue with: {again}", highlight=False, soft_wrap=True)
            return INTERRUPTED
        rows, written = write_tables(suite, folder)
        pictures = {}
        for vehicle, comparison in comparisons(suite, folder).items():
            _, files = write_outputs(comparison, folder / vehicle, figures)
            pictures[vehicle] = files
        written.append(write_report(suite, folder, pictures))
        out.print((folder / "scores.md").read_text(), highlight=False, soft_wrap=True, markup=False)
        failures = [(v, k, t) for v, (_, o) in done.items() for k, t in o.failures]
        for v, key, text in failures[:5]:
            err.print(f"[bold red]{escape(v)}/{escape('/'.join(key))} failed[/]: {escape(text)}", highlight=False)
        out.print(f"results: {', '.join(escape(str(p)) for p in written)}", highlight=False, soft_wrap=True)
        return 1 if failures else 0
