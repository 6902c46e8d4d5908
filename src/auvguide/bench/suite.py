"""Suite files (YAML): the benchmark's missions, vehicles, conditions, seeds and scores (docs/benchmark.md §1).

::

    name: auvguide-3d
    version: 1                  # the author's number; the effective version adds the content's digest
    seed: 2026
    seeds: 5                    # current seeds per cell
    plugins: []                 # modules that register a user's own law (plugins.py)
    conditions:                 # model-error settings, as a comparison's model_errors
      exact: {}
      damping+20: {controller.damping_scale: 1.2}
    vehicles:
      paper:
        missions: {case1-current: {}}
        entries: [ct, pid, ismc, ilos-pid, alos-pid]   # tuned entries, compare/tuned/<vehicle>/<entry>.yaml
    entries:                    # entries of the suite's own (a user's law), for the vehicles that list them
      backstepping: {label: backstepping, overrides: {controller.law: backstepping, ...}}
    scores: [rms_cross_track_m, max_cross_track_m, control_effort_N_s]

A vehicle's entries are names of the tuned data files or of the suite's own ``entries``. Each
vehicle is one comparison (:mod:`auvguide.compare`): its entries x its missions x the conditions
x the seeds, on the campaign machinery. The effective version is ``<version>+<digest>``, the
digest (12 hex digits) of the suite's content and of every tuned entry it uses: any change to
what the benchmark runs changes the version.
"""

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator

from ..compare.spec import Entry
from ..datafile import read_yaml, resolve_builtin, validate
from ..errors import InputError
from ..io import check_name

FOLDER = Path(__file__).parent
TUNED = FOLDER.parent / "compare" / "tuned"
SCORES = ("rms_cross_track_m", "max_cross_track_m", "max_tracking_error_m", "control_effort_N_s", "completion_time_s")


class VehicleSet(BaseModel):
    model_config = ConfigDict(extra="forbid")
    missions: dict[str, dict[str, Any]] = Field(min_length=1)
    entries: list[str] = Field(min_length=1)


class SuiteFile(BaseModel):
    """The suite file format."""

    model_config = ConfigDict(extra="forbid")
    name: str
    version: int = Field(ge=0)
    description: str = ""
    seed: int = Field(ge=0)
    seeds: int = Field(gt=0, le=10_000)
    plugins: list[str] = []
    conditions: dict[str, dict[str, Any]] = {"exact": {}}
    vehicles: dict[str, VehicleSet] = Field(min_length=1)
    entries: dict[str, Entry] = {}
    scores: list[str] = list(SCORES[:3])
    definitions: dict[str, Any] = {}

    @field_validator("name")
    @classmethod
    def _name(cls, v):
        return check_name(v)

    @field_validator("scores")
    @classmethod
    def _scores(cls, v):
        for s in v:
            if s not in SCORES:
                raise ValueError(f"'{s}' is not a score; choose from {', '.join(SCORES)}")
        return v


@dataclass
class Suite:
    spec: SuiteFile
    path: str
    tuned: dict  # vehicle -> {entry name: entry data} (the tuned files it uses)

    @property
    def name(self):
        return self.spec.name

    @property
    def digest(self):
        data = {"suite": self.spec.model_dump(mode="json", exclude={"description"}), "tuned": self.tuned}
        return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:12]

    @property
    def version(self):
        """``<version>+<digest>``: the author's number and the digest of everything the suite runs."""
        return f"{self.spec.version}+{self.digest}"

    def comparison_data(self, vehicle):
        """The comparison file (plain data) of one vehicle: its entries x missions x the conditions."""
        base = Path(self.path).parent
        v = self.spec.vehicles[vehicle]
        entries = {}
        for name in v.entries:
            if name in self.spec.entries:
                entries[name] = self.spec.entries[name].model_dump(mode="json")
            else:
                entries[name] = self.tuned[vehicle][name]
        missions = {}
        for key, overrides in v.missions.items():
            path = (
                key if not key.endswith((".yaml", ".yml")) or Path(key).is_absolute() else str((base / key).resolve())
            )
            missions[path] = overrides
        return {
            "name": f"{self.spec.name}-{vehicle}",
            "plugins": [str((base / p).resolve()) for p in self.spec.plugins],
            "seed": self.spec.seed,
            "seeds": self.spec.seeds,
            "missions": missions,
            "model_errors": self.spec.conditions,
            "entries": entries,
        }

    def write_comparison(self, vehicle, folder):
        """The vehicle's comparison file in folder (its path)."""
        from ..io import atomic_file

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        target = folder / "comparison.yaml"
        with atomic_file(target, "w") as f:
            f.write(yaml.safe_dump(self.comparison_data(vehicle), sort_keys=False))
        return target


def resolve_suite(name_or_path):
    return resolve_builtin(name_or_path, FOLDER, "suite")


def tuned_entry(vehicle, name):
    """The tuned entry data of compare/tuned/<vehicle>/<name>.yaml (None if there is none)."""
    path = TUNED / vehicle / f"{name}.yaml"
    return read_yaml(path) if path.is_file() else None


def load_suite(name_or_path):
    """Load and validate a suite (built-in name or file); every vehicle's comparison is built
    (each cell's mission), so a problem is one line before anything runs."""
    import tempfile

    from ..compare.spec import load_comparison

    path = resolve_suite(name_or_path)
    spec = validate(SuiteFile, read_yaml(path), path)
    tuned = {}
    for vehicle, v in spec.vehicles.items():
        tuned[vehicle] = {}
        for name in v.entries:
            if name in spec.entries:
                continue
            data = tuned_entry(vehicle, name)
            if data is None:
                raise InputError(
                    path,
                    f"vehicles.{vehicle}.entries",
                    f"'{name}' is neither a suite entry nor a tuned entry of {vehicle}",
                )
            tuned[vehicle][name] = data
    suite = Suite(spec, str(Path(path).resolve()), tuned)
    with tempfile.TemporaryDirectory() as scratch:
        for vehicle in spec.vehicles:
            try:
                load_comparison(str(suite.write_comparison(vehicle, Path(scratch) / vehicle)))
            except InputError as err:
                raise InputError(path, f"vehicles.{vehicle}: {err.field}", err.problem) from None
    return suite
