"""Comparison files (YAML): controllers side by side on the same missions, currents and model errors.

A comparison names entries (a controller and its task, with its gains, as mission
overrides), missions (built-in names, shell patterns over the built-in names, or mission
files; each with optional overrides of its own, e.g. a shorter time limit), model errors
(named sets of overrides, ``{}`` for none) and the number of current seeds::

    name: my-comparison
    seed: 2026            # master seed: seed i's current is derived from (seed, i), the same for every entry
    seeds: 20             # current seeds per cell (a mission without a current runs once)
    missions:
      case1-smooth: {}
      case1-current: {simulation.time_limit_s: 1200.0}
      "bluerov2-*": {}     # every built-in mission matching the pattern (none: nothing)
    definitions:          # optional: values shared through YAML anchors (&name, *name)
      bandwidth: &bw {natural_frequency_rad_s: [0.5, 0.5, 0.5, 1, 1, 1], damping_ratio: [1, 1, 1, 1, 1, 1]}
    model_errors:
      exact: {}
      damping+20%: {controller.damping_scale: 1.2}
    entries:
      ct-pose:
        label: computed torque, pose task
        tuning: K_p = omega^2, K_d = 2 zeta omega
        overrides:
          controller.law: computed_torque
          gains: *bw

Overrides are dotted paths of :mod:`auvguide.missions.paths` (a whole section may be given as
a mapping). They apply in the order mission, entry, model error. Each cell (entry x mission
x model error) is a campaign of :mod:`auvguide.campaign` (current_seed: per_run, one run per
seed). Everything is validated at load time: each cell's mission is built, so an unknown
controller, a task the controller cannot serve or gains of the wrong length is one line
``<file>: entries.<entry>.overrides.<field>: <problem>`` before anything is created.
"""

import fnmatch
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..batch import variant
from ..campaign.spec import Campaign, CampaignFile
from ..datafile import read_yaml, resolve_builtin, validate
from ..errors import InputError
from ..io import check_name
from ..missions import load_mission, paths
from ..missions.loader import builtin_missions
from ..plugins import load_plugins

FOLDER = Path(__file__).parent
MAX_SEEDS = 10_000
MAX_CELLS = 10_000
Seeds = Annotated[int, Field(strict=True, gt=0, le=MAX_SEEDS)]
Seed = Annotated[int, Field(strict=True, ge=0)]


class Entry(BaseModel):
    """An entry: its overrides, or (tuned: true) those of ``tuned/<the mission's vehicle>/<name>.yaml``
    (``auvguide tune``, docs/benchmark.md), on the missions whose vehicle has such a file."""

    model_config = ConfigDict(extra="forbid")
    label: str = ""
    tuning: str = ""
    tuned: bool = False
    overrides: dict[str, Any] = {}

    @model_validator(mode="after")
    def _source(self):
        given = "overrides" in self.model_fields_set
        if given == self.tuned:
            raise ValueError("give either overrides or tuned: true")
        return self


class ComparisonFile(BaseModel):
    """The comparison file format."""

    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    plugins: list[str] = []  # modules that register entries (plugins.py), for every cell
    seed: Seed
    seeds: Seeds
    missions: dict[str, dict[str, Any]] = Field(min_length=1)
    model_errors: dict[str, dict[str, Any]] = {"exact": {}}
    entries: dict[str, Entry] = Field(min_length=1)
    definitions: dict[str, Any] = {}  # shared values for YAML anchors; not read otherwise

    @field_validator("name")
    @classmethod
    def _name(cls, v):
        return check_name(v)

    @field_validator("model_errors")
    @classmethod
    def _settings(cls, v):
        if not v:
            raise ValueError("give at least one setting ({exact: {}} for none)")
        for key in v:
            check_name(key)
        return v

    @field_validator("entries")
    @classmethod
    def _entries(cls, v):
        for key in v:
            check_name(key)
        return v


@dataclass
class Cell:
    """One entry on one mission under one model error: a campaign over the current seeds."""

    entry: str
    mission: str
    setting: str
    campaign: Campaign = field(repr=False)

    @property
    def key(self):
        return (self.entry, self.mission, self.setting)

    @property
    def folder_parts(self):
        return ("runs", self.entry, self.mission, self.setting)


@dataclass
class Comparison:
    spec: ComparisonFile
    path: str
    missions: list  # mission names in table order (patterns expanded)
    cells: list  # Cell, in the order entry, mission, setting

    @property
    def name(self):
        return self.spec.name

    @property
    def runs(self):
        return sum(c.campaign.runs for c in self.cells)

    def cell(self, entry, mission, setting):
        return next(c for c in self.cells if c.key == (entry, mission, setting))

    def label(self, entry):
        return self.spec.entries[entry].label or entry


def resolve_comparison(name_or_path):
    return resolve_builtin(name_or_path, FOLDER, "comparison")


def builtin_comparisons():
    return sorted(p.stem for p in FOLDER.glob("*.yaml"))


def load_comparison(name_or_path, seeds=None):
    """Load and validate a comparison (built-in name or file); every cell's mission is built."""
    path = resolve_comparison(name_or_path)
    spec = validate(ComparisonFile, read_yaml(path), path)
    if seeds is not None:
        if isinstance(seeds, bool) or not isinstance(seeds, int) or not 0 < seeds <= MAX_SEEDS:
            raise InputError("--seeds", "", f"must be a whole number in 1..{MAX_SEEDS:,}, got {seeds!r}")
        spec = spec.model_copy(update={"seeds": seeds})
    plugins = load_plugins(spec.plugins, path)
    missions = _expand_missions(spec, path)
    n_cells = len(spec.entries) * len(missions) * len(spec.model_errors)
    if n_cells > MAX_CELLS:
        raise InputError(
            path,
            "entries",
            f"{n_cells:,} cells (entries x missions x model errors), more than the {MAX_CELLS:,} allowed",
        )
    cells = []
    for entry_name, entry in spec.entries.items():
        for mission_name, (source, mission_overrides) in missions.items():
            base = _with(
                load_mission(source),
                {**({"plugins": plugins} if plugins else {}), **mission_overrides},
                path,
                f"missions.{source}",
            )
            overrides = entry.overrides
            if entry.tuned:
                tuned = FOLDER / "tuned" / base.spec.vehicle / f"{entry_name}.yaml"
                if not tuned.is_file():
                    continue  # no tuned entry of that name for this vehicle: no cell
                overrides = read_yaml(tuned)["overrides"]
            with_entry = _with(base, overrides, path, f"entries.{entry_name}.overrides")
            for setting, overrides in spec.model_errors.items():
                mission = _with(with_entry, overrides, path, f"model_errors.{setting}")
                cells.append(
                    Cell(
                        entry_name,
                        mission_name,
                        setting,
                        _campaign(spec, path, entry_name, mission_name, setting, mission),
                    )
                )
    return Comparison(spec, str(path), list(missions), cells)


def _expand_missions(spec, path):
    """{table name: (mission name or file, its overrides)}; patterns expand over the built-ins."""
    out = {}
    builtins = builtin_missions()
    for key, overrides in spec.missions.items():
        if any(ch in key for ch in "*?["):
            names = [n for n in builtins if fnmatch.fnmatchcase(n, key)]
        else:
            names = [key]
        for name in names:
            source = name
            if name.endswith((".yaml", ".yml")) and not Path(name).is_absolute():
                source = str(Path(path).parent / name)
            try:
                mission = load_mission(source)
            except InputError as err:
                if err.field:
                    raise
                raise InputError(path, f"missions.{key}", err.problem) from None
            label = mission.name if name.endswith((".yaml", ".yml")) else name
            if label in out and out[label][0] != source:
                raise InputError(
                    path,
                    f"missions.{key}",
                    f"a second mission named '{label}' (it names the results folder and the table)",
                )
            out.setdefault(label, (source, overrides))
    if not out:
        raise InputError(path, "missions", "no mission matches: " + ", ".join(spec.missions))
    return out


def _with(mission, overrides, path, where):
    """mission with overrides (validated); an error names the override's field under where."""
    for key in overrides:
        problem = paths.check(key)
        if problem:
            raise InputError(path, f"{where}.{key}", problem)
    if not overrides:
        return mission
    data = mission.to_dict()
    try:
        return variant(mission, paths.fold(overrides, data, path))
    except InputError as err:
        raise InputError(path, f"{where}.{_field(err, overrides)}", err.problem) from None


def _field(err, overrides):
    """The field an override error is about: the error's own field when it lies under an
    override (a section given whole), else the override it comes from."""
    f = err.field or ""
    for key in overrides:
        head = paths.split(key)[0]
        if f == head or f.startswith(head + "."):
            return f if f != head else key
    for key in overrides:
        if paths.split(key)[0].startswith(f + ".") and f:
            return key
    return f or next(iter(overrides))


def _campaign(spec, path, entry, mission_name, setting, mission):
    """The campaign of one cell: the mission as its base, one run per current seed."""
    current = mission.spec.current.model != "none"
    runs = spec.seeds if current else 1
    cspec = CampaignFile(
        name=f"{spec.name}.{entry}.{mission_name}.{setting}"[:100],
        mission=str(mission.path),
        runs=runs,
        seed=spec.seed,
        current_seed="per_run" if current else "mission",
    )
    return Campaign(cspec, str(path), mission, mission.to_dict())
