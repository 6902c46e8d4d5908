"""Tuning files (YAML): one entry, the gains to choose, the missions and the objective.

A tuning file is a comparison file (:mod:`auvguide.compare.spec`) with one entry, plus the
search space, the objective, the optimiser and the budget::

    name: tune-pid-bluerov2
    seed: 2026                 # master seed of the currents (as in a comparison)
    seeds: 4                   # current seeds per mission and model error
    missions: {bluerov2-inspection-current: {simulation.time_limit_s: 300.0}}
    model_errors: {exact: {}, damping+20: {controller.damping_scale: 1.2}}
    entry:
      label: PID
      overrides: {controller.law: pid, gains: {...}}
    parameters:                # name -> the mission fields it sets (every one to the same value)
      omega_position:
        paths: [gains.natural_frequency_rad_s[1], gains.natural_frequency_rad_s[2]]
        low: 0.2
        high: 5.0
        log: true
    objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 10.0, effort_weight: 0.0}
    constraints: [damping_margin]
    optimiser: {sampler: tpe, seed: 0, trials: 24, startup_trials: 6}

Each trial is the comparison of that one entry with the trial's values set (a temporary
comparison file, ``trials/<number>/comparison.yaml`` in the output folder, whose cells are
campaigns with their own resumable databases). The runs per trial are seeds (1 for a mission
without a current) x missions x model errors; the budget is trials x runs per trial.
"""

import copy
import hashlib
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..compare.spec import Entry, load_comparison
from ..datafile import read_yaml, validate
from ..errors import InputError
from ..io import check_name
from ..missions import paths

MAX_TRIALS = 10_000
Trials = Annotated[int, Field(strict=True, gt=0, le=MAX_TRIALS)]
STATISTICS = ("mean", "median", "p95", "max")
CONSTRAINTS = ("damping_margin",)


class Parameter(BaseModel):
    """One tuned number: the mission fields it sets and its range (log: sampled on a log scale)."""

    model_config = ConfigDict(extra="forbid")
    paths: list[str] = Field(min_length=1)
    low: float
    high: float
    log: bool = False

    @model_validator(mode="after")
    def _range(self):
        if not self.low < self.high:
            raise ValueError(f"low must be below high, got {self.low} and {self.high}")
        if self.log and self.low <= 0:
            raise ValueError("a log-scale range needs low > 0")
        return self


class Objective(BaseModel):
    """J = statistic over the runs of each run's score + effort_weight * mean control effort.

    A run's score is its ``metric`` (a column of the campaign database) when it succeeded
    (finished with every waypoint hit), else ``failure_value`` (in the metric's unit); the
    effort is the mean ``control_effort_N_s`` of the successful runs (0 if none)."""

    model_config = ConfigDict(extra="forbid")
    metric: str = "rms_cross_track_m"
    statistic: Literal[STATISTICS] = "p95"
    failure_value: float = Field(10.0, gt=0.0)
    effort_weight: float = Field(0.0, ge=0.0)


class Optimiser(BaseModel):
    """Optuna's sampler (TPE or CMA-ES), its seed, the number of trials and the median pruner's
    start (trials before pruning begins)."""

    model_config = ConfigDict(extra="forbid")
    sampler: Literal["tpe", "cmaes"] = "tpe"
    seed: int = Field(0, ge=0)
    trials: Trials = 20
    startup_trials: int = Field(5, ge=0)


class TuningFile(BaseModel):
    """The tuning file format."""

    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    plugins: list[str] = []
    seed: int = Field(ge=0)
    seeds: int = Field(gt=0, le=10_000)
    missions: dict[str, dict[str, Any]] = Field(min_length=1)
    model_errors: dict[str, dict[str, Any]] = {"exact": {}}
    entry: Entry
    parameters: dict[str, Parameter] = Field(min_length=1)
    objective: Objective = Objective()
    constraints: list[Literal[CONSTRAINTS]] = []
    optimiser: Optimiser = Optimiser()
    definitions: dict[str, Any] = {}

    @field_validator("name")
    @classmethod
    def _name(cls, v):
        return check_name(v)

    @field_validator("parameters")
    @classmethod
    def _parameters(cls, v):
        for key, p in v.items():
            check_name(key)
            for path in p.paths:
                problem = paths.check(path)
                if problem:
                    raise ValueError(f"{key}: {problem}")
        return v


@dataclass
class Tuning:
    """A validated tuning file; ``comparison(values)`` is one trial's comparison."""

    spec: TuningFile
    path: str

    @property
    def name(self):
        return self.spec.name

    @property
    def digest(self):
        """What fixes every trial: the file's content less its name, description and budget."""
        data = self.spec.model_dump(mode="json", exclude={"name", "description", "definitions"})
        data["optimiser"].pop("trials")
        return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()

    def comparison_data(self, values, entry_name="trial"):
        """The comparison file (plain data) of the entry with values {parameter: number} set."""
        base = Path(self.path).parent
        overrides = copy.deepcopy(self.spec.entry.overrides)
        for name, value in values.items():
            for p in self.spec.parameters[name].paths:
                _set(overrides, p, float(value))
        missions = {_absolute(k, base): v for k, v in self.spec.missions.items()}
        return {
            "name": self.spec.name,
            "plugins": [str((base / p).resolve()) for p in self.spec.plugins],
            "seed": self.spec.seed,
            "seeds": self.spec.seeds,
            "missions": missions,
            "model_errors": self.spec.model_errors,
            "entries": {entry_name: {"label": self.spec.entry.label, "overrides": overrides}},
        }

    def comparison(self, values, folder):
        """One trial's comparison, its file written into folder (validated as any comparison)."""
        import yaml

        from ..io import atomic_file

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        target = folder / "comparison.yaml"
        with atomic_file(target, "w") as f:
            f.write(yaml.safe_dump(self.comparison_data(values), sort_keys=False))
        return load_comparison(str(target))

    def midpoint(self):
        """The values at the middle of every range (geometric for log ranges): the check at load time."""
        out = {}
        for name, p in self.spec.parameters.items():
            out[name] = (p.low * p.high) ** 0.5 if p.log else 0.5 * (p.low + p.high)
        return out


def _set(overrides, path, value):
    """overrides with path = value: inside a section the entry gives whole (a mapping), else as a
    dotted override of its own."""
    head, indices = paths.split(path)  # 0-based positions of the components numbered from 1
    index = indices[0] if len(indices) == 1 else None
    if len(indices) > 1:  # a component of a nested vector: a dotted override of its own
        overrides[path] = value
        return
    keys = head.split(".")
    for depth in range(len(keys) - 1, 0, -1):
        section = ".".join(keys[:depth])
        node = overrides.get(section)
        if isinstance(node, dict):
            for key in keys[depth:-1]:
                node = node.setdefault(key, {})
            leaf = keys[-1]
            if index is None:
                node[leaf] = value
            elif isinstance(node.get(leaf), list) and index < len(node[leaf]):
                node[leaf] = list(node[leaf])
                node[leaf][index] = value
            else:
                break
            return
    overrides[path] = value


def _absolute(key, base):
    if key.endswith((".yaml", ".yml")) and not Path(key).is_absolute():
        return str((base / key).resolve())
    return key


def load_tuning(path):
    """Load and validate a tuning file; the entry is built on every mission and model error with
    the values at the ranges' middle (as a comparison is), before anything is created."""
    source = Path(path)
    if not source.is_file():
        raise InputError(str(path), "", "no such tuning file")
    spec = validate(TuningFile, read_yaml(source), source)
    tuning = Tuning(spec, str(source.resolve()))
    with tempfile.TemporaryDirectory() as scratch:
        try:
            tuning.comparison(tuning.midpoint(), scratch)
        except InputError as err:
            where = (err.field or "").replace("entries.trial.overrides", "entry.overrides")
            raise InputError(str(source), where, err.problem) from None
    return tuning
