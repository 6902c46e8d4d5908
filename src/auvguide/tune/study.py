"""Running a tuning: an Optuna study persisted in SQLite, each trial a comparison on Dask.

The study lives in ``<out>/study.sqlite`` (Optuna's RDB storage), each trial's runs in the
campaign databases under ``<out>/trials/<number>/``. A trial is asked (ask-and-tell), its
values set in its comparison, its constraints checked (a violation prunes it before any run),
then its cells run one after another on one Dask cluster; after each cell the objective of the
runs so far is reported and the median pruner may stop the trial. The sampler is made afresh
for every trial, seeded with ``optimiser.seed + trial number``: a trial's values depend only on
the trials before it, so an interrupted tuning, resumed, asks exactly what an uninterrupted one
would have asked. An interruption (Ctrl-C, SIGTERM, SIGKILL) leaves the trial in flight in the
state RUNNING with its values stored; ``resume`` finishes that trial first (its committed runs
are kept, the campaign machinery computes only the missing ones), then goes on to the budget:
no trial is lost, none is asked twice.
"""

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..campaign.runner import dask_client, run_campaign, scratch_folder
from ..campaign.store import db_path, load_rows
from ..compare.runner import cell_folder
from ..errors import InputError
from .constraints import CHECKS
from .objective import failed_fraction, objective_value

STUDY_FILE = "study.sqlite"
DIGEST_ATTR = "tuning_digest"


@dataclass
class TuningOutcome:
    folder: str
    trials: int
    finished: int = 0
    computed_runs: int = 0
    elapsed_s: float = 0.0
    cluster: str = ""
    interrupted: bool = False


def storage_url(folder):
    return f"sqlite:///{Path(folder).resolve() / STUDY_FILE}"


def _optuna():
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def make_sampler(optimiser, number):
    """The sampler of trial ``number`` (seeded by the trial number: see the module docstring)."""
    optuna = _optuna()
    seed = optimiser.seed + number
    if optimiser.sampler == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=seed, n_startup_trials=optimiser.startup_trials)
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=optimiser.startup_trials)


def check_study(tuning, folder, resume):
    """InputError if folder holds a study of another tuning, or one and not resume. Creates nothing."""
    path = Path(folder) / STUDY_FILE
    if not path.exists():
        return
    if not resume:
        raise InputError(path, "", "already holds a tuning: pass --resume to continue it, or choose another --out")
    optuna = _optuna()
    try:
        study = optuna.load_study(study_name=tuning.name, storage=storage_url(folder))
    except KeyError:
        raise InputError(path, "", f"holds no tuning named '{tuning.name}': choose another --out") from None
    if study.user_attrs.get(DIGEST_ATTR) != tuning.digest:
        raise InputError(
            path, "", "holds a tuning made from a different tuning file: results cannot be mixed, choose another --out"
        )


def open_study(tuning, folder, resume=False):
    """The persisted study (created when new)."""
    optuna = _optuna()
    check_study(tuning, folder, resume)
    Path(folder).mkdir(parents=True, exist_ok=True)
    study = optuna.create_study(
        study_name=tuning.name,
        storage=storage_url(folder),
        direction="minimize",
        pruner=optuna.pruners.MedianPruner(n_startup_trials=tuning.spec.optimiser.startup_trials, n_warmup_steps=0),
        load_if_exists=True,
    )
    if DIGEST_ATTR not in study.user_attrs:
        study.set_user_attr(DIGEST_ATTR, tuning.digest)
    return study


def trial_folder(folder, number):
    return Path(folder) / "trials" / f"{number:04d}"


def _next_trial(study, tuning):
    """The trial to work on: the one left RUNNING by an interruption, else a new one while the
    budget allows (None when it is spent)."""
    optuna = _optuna()
    trials = study.get_trials(deepcopy=False)
    for t in trials:
        if t.state == optuna.trial.TrialState.RUNNING:
            study.sampler = make_sampler(tuning.spec.optimiser, t.number)
            return optuna.trial.Trial(study, t._trial_id)
    if len(trials) >= tuning.spec.optimiser.trials:
        return None
    study.sampler = make_sampler(tuning.spec.optimiser, len(trials))
    return study.ask()


def _values(trial, tuning):
    return {name: trial.suggest_float(name, p.low, p.high, log=p.log) for name, p in tuning.spec.parameters.items()}


class _Interrupted(Exception):
    pass


def _evaluate(trial, tuning, folder, address, outcome):
    """J of the trial; raises optuna.TrialPruned (constraint or pruner) or _Interrupted."""
    optuna = _optuna()
    values = _values(trial, tuning)
    comparison = tuning.comparison(values, trial_folder(folder, trial.number))
    for cell in comparison.cells:
        for name in tuning.spec.constraints:
            problem = CHECKS[name](cell.campaign.base)
            if problem:
                trial.set_user_attr("pruned_by", f"{name} on {cell.mission} ({cell.setting}): {problem}")
                raise optuna.TrialPruned()
    rows = []
    objective = tuning.spec.objective
    for step, cell in enumerate(comparison.cells):
        done = run_campaign(
            cell.campaign, cell_folder(trial_folder(folder, trial.number), cell), resume=True, scheduler=address
        )
        outcome.computed_runs += done.computed
        if done.interrupted or done.lost_scheduler:
            raise _Interrupted()
        stored = load_rows(db_path(cell_folder(trial_folder(folder, trial.number), cell)))[0]
        rows += stored + [{"success": 0}] * (cell.campaign.runs - len(stored))  # a failed chunk scores as failed
        partial = objective_value(rows, objective)
        trial.report(partial, step)
        if step < len(comparison.cells) - 1 and trial.should_prune():
            trial.set_user_attr("pruned_by", f"median pruner after {step + 1} of {len(comparison.cells)} cells")
            raise optuna.TrialPruned()
    trial.set_user_attr("runs", len(rows))
    trial.set_user_attr("failed_fraction", failed_fraction(rows, objective))
    return objective_value(rows, objective)


def run_tuning(tuning, folder, resume=False, scheduler=None, workers=None, progress=None, on_start=None):
    """Run (or continue, with resume) the tuning into folder; progress(study) after each trial.

    Ctrl-C (KeyboardInterrupt) stops it: the trial in flight stays RUNNING, to be finished by
    a resumed run."""
    optuna = _optuna()
    start = time.perf_counter()
    study = open_study(tuning, folder, resume)
    outcome = TuningOutcome(str(folder), tuning.spec.optimiser.trials)
    with dask_client(scheduler, workers, scratch=scratch_folder(folder)) as (client, description):
        outcome.cluster = description
        address = scheduler or client.scheduler.address
        if on_start is not None:
            on_start(description, len(client.scheduler_info().get("workers", {})))
        if progress is not None:
            progress(study)
        try:
            while True:
                trial = _next_trial(study, tuning)
                if trial is None:
                    break
                t0 = time.perf_counter()
                try:
                    value = _evaluate(trial, tuning, folder, address, outcome)
                except optuna.TrialPruned:
                    trial.set_user_attr("wall_time_s", time.perf_counter() - t0)
                    study.tell(trial, state=optuna.trial.TrialState.PRUNED)
                except _Interrupted:
                    outcome.interrupted = True
                    break
                else:
                    trial.set_user_attr("wall_time_s", time.perf_counter() - t0)
                    if math.isfinite(value):
                        study.tell(trial, value)
                    else:
                        study.tell(trial, state=optuna.trial.TrialState.FAIL)
                if progress is not None:
                    progress(study)
        except KeyboardInterrupt:
            outcome.interrupted = True
    outcome.finished = sum(t.state.is_finished() for t in study.get_trials(deepcopy=False))
    outcome.elapsed_s = time.perf_counter() - start
    return outcome


@dataclass
class TrialRow:
    number: int
    state: str
    value: float
    params: dict = field(default_factory=dict)
    runs: int = 0
    failed_fraction: float = math.nan
    wall_time_s: float = math.nan
    note: str = ""


def trial_rows(study):
    """One TrialRow per trial, in trial order."""
    out = []
    for t in study.get_trials(deepcopy=False):
        a = t.user_attrs
        out.append(
            TrialRow(
                t.number,
                t.state.name.lower(),
                math.nan if t.value is None else float(t.value),
                dict(t.params),
                int(a.get("runs", 0)),
                float(a.get("failed_fraction", math.nan)),
                float(a.get("wall_time_s", math.nan)),
                str(a.get("pruned_by", "")),
            )
        )
    return out
