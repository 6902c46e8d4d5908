"""``auvguide tune``: validate the tuning file, run the study, write trials.csv and the tuned entry."""

import csv
import math
from pathlib import Path

import yaml
from rich.markup import escape
from rich.table import Table

from ..campaign.runner import check_cluster
from ..io import atomic_file, check_folder
from ..signals import interrupts
from ..tune.spec import load_tuning
from ..tune.study import check_study, open_study, run_tuning, trial_rows

INTERRUPTED = 130


def write_trials(tuning, study, folder):
    """trials.csv (one row per trial) and best.yaml (the tuned entry, as a comparison entry);
    the written paths (best.yaml only once a trial completed)."""
    folder = Path(folder)
    rows = trial_rows(study)
    names = list(tuning.spec.parameters)
    with atomic_file(folder / "trials.csv", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["trial", "state", "objective", *names, "runs", "failed_fraction", "wall_time_s", "note"])
        for r in rows:
            w.writerow(
                [
                    r.number,
                    r.state,
                    _cell(r.value),
                    *(_cell(r.params.get(n)) for n in names),
                    r.runs,
                    _cell(r.failed_fraction),
                    _cell(r.wall_time_s),
                    r.note,
                ]
            )
    written = [folder / "trials.csv"]
    complete = [r for r in rows if r.state == "complete"]
    if complete:
        best = min(complete, key=lambda r: r.value)
        entry = tuning.comparison_data(best.params)["entries"]["trial"]
        o = tuning.spec.objective
        data = {
            "label": tuning.spec.entry.label,
            "tuning": (
                f"auvguide tune {Path(tuning.path).name}: trial {best.number} of {len(rows)}, "
                f"J = {o.statistic}({o.metric}; failure {o.failure_value:g}) + {o.effort_weight:g} effort "
                f"= {best.value:.6g}"
            ),
            "overrides": entry["overrides"],
        }
        with atomic_file(folder / "best.yaml", "w") as f:
            f.write(yaml.safe_dump(data, sort_keys=False))
        written.append(folder / "best.yaml")
    return written


def _cell(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return "" if not math.isfinite(x) else repr(x)
    return x


def trials_table(tuning, study, top=10):
    """The best trials as a rich Table (complete ones by objective, then the counts)."""
    rows = trial_rows(study)
    names = list(tuning.spec.parameters)
    table = Table(title=f"{tuning.name}: best of {len(rows)} trials")
    for head in ["trial", "objective", *names, "failed", "s"]:
        table.add_column(head, justify="right")
    for r in sorted((r for r in rows if r.state == "complete"), key=lambda r: r.value)[:top]:
        table.add_row(
            str(r.number),
            f"{r.value:.5g}",
            *(f"{r.params[n]:.4g}" for n in names),
            f"{r.failed_fraction:.0%}",
            f"{r.wall_time_s:.1f}",
        )
    return table


def tune_main(path, out_dir=None, scheduler=None, workers=None, resume=False, out=None, err=None):
    """Run a tuning from the command line; the exit code (InputError is the caller's)."""
    with interrupts():
        check_cluster(scheduler, workers)
        tuning = load_tuning(path)
        folder = check_folder(out_dir if out_dir is not None else Path("results") / tuning.name)
        check_study(tuning, folder, resume)
        again = escape(f"auvguide tune {path} --out {folder} --resume")
        budget = tuning.spec.optimiser.trials
        out.print(
            f"tuning [bold]{escape(tuning.name)}[/]: {len(tuning.spec.parameters)} parameters, {budget} trials "
            f"({tuning.spec.optimiser.sampler}), into {escape(str(folder))}",
            highlight=False,
            soft_wrap=True,
        )

        def progress(study):
            trials = study.get_trials(deepcopy=False)
            done = [t for t in trials if t.state.is_finished()]
            complete = [t for t in done if t.value is not None]
            best = f", best J = {min(t.value for t in complete):.5g}" if complete else ""
            last = done[-1] if done else None
            what = "" if last is None else f" (trial {last.number}: {last.state.name.lower()})"
            err.print(f"  {len(done)}/{budget} trials{best}{what}", highlight=False)

        try:
            outcome = run_tuning(
                tuning,
                folder,
                resume,
                scheduler,
                workers,
                progress,
                on_start=lambda d, n: err.print(f"{escape(d)}: {n} workers", highlight=False),
            )
        except KeyboardInterrupt:
            outcome = None
        study = open_study(tuning, folder, resume=True)
        written = write_trials(tuning, study, folder)
        if outcome is None or outcome.interrupted:
            err.print(f"[bold red]interrupted[/]: continue with: {again}", highlight=False, soft_wrap=True)
            return INTERRUPTED
        out.print(trials_table(tuning, study))
        out.print(
            f"{outcome.finished} trials, {outcome.computed_runs} runs computed in {outcome.elapsed_s:.1f} s on "
            f"{escape(outcome.cluster)}; {', '.join(escape(str(p)) for p in written)}",
            highlight=False,
            soft_wrap=True,
        )
    return 0
