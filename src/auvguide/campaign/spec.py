"""Campaign files (YAML): a base mission, a run count, a master seed and distributions.

A campaign file names a base mission, fixed ``overrides`` applied to every run, and
``parameters``: dotted paths into the mission file, each with one distribution::

    name: my-study
    mission: case1-current          # a built-in mission, or a mission file (relative to this file)
    runs: 1000
    seed: 2026
    current_seed: per_run           # per_run: each run's current.seed derived from (seed, run id)
    overrides:                      # fixed for every run
      simulation.time_limit_s: 1200
    parameters:
      controller.mass_scale: {uniform: [0.8, 1.2]}
      current.speed_m_s.mean: {normal: {mean: 0.4, std: 0.05, min: 0.3, max: 0.5}}
      initial_state.position_m: {normal: {mean: 0, std: [1, 1, 0.2]}, apply: offset}
      initial_state.attitude_deg.3: {uniform: [-10, 10]}      # one component (psi, numbered from 1)
      gains.natural_frequency_rad_s: {uniform: [0.9, 1.1], apply: scale}
      reference.cruise_speed_m_s: {grid: [1.0, 1.5]}

The distributions and ``apply`` are described in :mod:`.distributions`; paths are
those of :mod:`auvguide.missions.paths`.

Validation happens at load time, including that every path exists in the mission
schema and that the values a distribution can take build a valid mission; a problem
is one line ``<file>: parameters.<path>: <problem>``.
"""

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal, Optional

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..batch import variant
from ..datafile import builtin_names, read_yaml, resolve_builtin, validate
from ..errors import InputError
from ..io import check_name
from ..missions import build_mission, load_mission, paths
from ..missions.schema import validate_mission
from .distributions import Distribution
from .sampling import applied_value, grid_size

FOLDER = Path(__file__).parent
PositiveInt = Annotated[int, Field(strict=True, gt=0)]
NonNegativeInt = Annotated[int, Field(strict=True, ge=0)]
MAX_RUNS = 10_000_000  # one database row each (about 1 KB): some 10 GB at the limit
MAX_GRID_POINTS = 1_000_000  # the grid parameters' Cartesian product
MAX_CHUNK_SIZE = 10_000  # runs per task: a chunk's rows travel and are committed together


class Report(BaseModel):
    model_config = ConfigDict(extra="forbid")
    worst_runs: PositiveInt = 10


class CampaignFile(BaseModel):
    """The campaign file format."""

    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    mission: str
    runs: PositiveInt
    seed: NonNegativeInt
    current_seed: Literal["per_run", "mission"] = "per_run"
    chunk_size: Optional[PositiveInt] = None
    overrides: dict[str, Any] = {}
    parameters: dict[str, Distribution] = {}
    report: Report = Report()

    @field_validator("name")
    @classmethod
    def _name(cls, v):
        return check_name(v)

    @field_validator("runs")
    @classmethod
    def _runs(cls, v):
        return check_runs(v)

    @field_validator("chunk_size")
    @classmethod
    def _chunk(cls, v):
        if v is not None and v > MAX_CHUNK_SIZE:
            raise ValueError(f"at most {MAX_CHUNK_SIZE:,} runs per chunk, got {v:,}")
        return v

    @model_validator(mode="after")
    def _paths(self):
        for path in list(self.overrides) + list(self.parameters):
            if not path or any(not k for k in paths.split(path)[0].split(".")):
                raise ValueError(f"'{path}' is not a dotted path into the mission file")
        return self


def check_runs(runs):
    """runs, if a campaign can hold that many; else ValueError saying how to get under the limit."""
    if runs > MAX_RUNS:
        raise ValueError(
            f"at most {MAX_RUNS:,} runs per campaign (one database row each), got {runs:,}: "
            "split the study into several campaigns"
        )
    return runs


# ------------------------------------------------------------------------------ the loaded campaign


@dataclass
class Campaign:
    """A validated campaign: its file, the effective base mission (file + overrides) and a hash."""

    spec: CampaignFile
    path: str
    base: object = field(repr=False)  # missions.Mission: the base with the fixed overrides
    base_data: dict = field(repr=False)  # base.spec as JSON data (what workers rebuild from)

    @property
    def name(self):
        return self.spec.name

    @property
    def runs(self):
        return self.spec.runs

    def identity(self):
        """What fixes every run's result: seed, distributions, base mission, vehicle files.

        Not included: name, description, runs (run i does not depend on the count), chunk_size
        and the report settings."""
        return {
            "seed": self.spec.seed,
            "current_seed": self.spec.current_seed,
            "parameters": {k: v.model_dump(mode="json", exclude_none=True) for k, v in self.spec.parameters.items()},
            "base_mission": self.base_data,
            "vehicle_files": _vehicle_digests(self.base),
        }

    @property
    def digest(self):
        text = json.dumps(self.identity(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def spec_data(self):
        return self.spec.model_dump(mode="json", exclude_none=True)

    def payload(self):
        """Plain data a worker process needs to reproduce any run of this campaign."""
        return {
            "digest": self.digest,
            "spec": self.spec_data(),
            "base": self.base_data,
            "base_path": self.base.path,
            "source": self.path,
        }


def _vehicle_digests(mission):
    out = {}
    for role, v in (("plant", mission.vehicle), ("controller", mission.controller_vehicle)):
        try:
            out[role] = hashlib.sha256(Path(v.path).read_bytes()).hexdigest()
        except OSError:
            out[role] = None
    return out


def campaign_from_payload(payload):
    """Rebuild a Campaign from Campaign.payload() (in a worker, or from a database)."""
    spec = CampaignFile.model_validate(payload["spec"])
    base = build_mission(validate_mission(payload["base"], payload["base_path"]), payload["base_path"])
    return Campaign(spec, payload["source"], base, payload["base"])


def resolve_campaign(name_or_path):
    return resolve_builtin(name_or_path, FOLDER, "campaign")


def builtin_campaigns():
    return builtin_names(FOLDER)


def load_campaign(name_or_path, runs=None):
    """Load and validate a campaign (built-in name or file); runs overrides the file's count."""
    path = resolve_campaign(name_or_path)
    spec = validate(CampaignFile, read_yaml(path), path)
    if runs is not None:
        if isinstance(runs, bool) or not isinstance(runs, int) or runs <= 0:
            raise InputError("--runs", "", f"must be a positive whole number, got {runs!r}")
        try:
            check_runs(runs)
        except ValueError as err:
            raise InputError("--runs", "", str(err)) from None
        spec = spec.model_copy(update={"runs": runs})
    points = grid_size(spec)
    if points is not None and points > MAX_GRID_POINTS:
        grids = ", ".join(f"{k} ({len(d.values)})" for k, d in spec.parameters.items() if d.kind == "grid")
        raise InputError(
            path,
            "parameters",
            f"the grid parameters {grids} make {points:,} points, more than the "
            f"{MAX_GRID_POINTS:,} allowed: use fewer grid values, or draw some "
            "parameters (uniform, choice) instead",
        )
    base = _base_mission(spec, path)
    campaign = Campaign(spec, str(path), base, base.to_dict())
    _check_parameters(campaign)
    return campaign


def _base_mission(spec, path):
    candidate = Path(spec.mission)
    if candidate.suffix in (".yaml", ".yml") and not candidate.is_absolute():
        candidate = Path(path).parent / candidate
        target = str(candidate)
    else:
        target = spec.mission
    try:
        base = load_mission(target)
    except InputError as err:
        if err.field:  # the mission file itself is bad: report that file
            raise
        raise InputError(path, "mission", err.problem) from None
    for key in spec.overrides:
        problem = paths.check(key)
        if problem:
            raise InputError(path, f"overrides.{key}", problem)
    if spec.overrides:
        try:
            base = variant(base, paths.fold(spec.overrides, base.to_dict(), path))
        except InputError as err:
            key = _culprit(err, spec.overrides)
            raise InputError(path, f"overrides.{key}", _problem(err, key)) from None
    return base


def _culprit(err, keys):
    field_ = err.field or ""
    for key in keys:
        if field_ == key or field_.startswith(key + ".") or key.startswith(field_ + "."):
            return key
    return next(iter(keys)) if len(keys) == 1 else field_


def _problem(err, key=None):
    if not err.field or err.field == key or (key and err.field == paths.split(key)[0]):
        return err.problem
    return f"{err.field}: {err.problem}"


def _check_parameters(campaign):
    """Every parameter path exists, and the values each distribution reaches make valid missions."""
    spec, base = campaign.spec, campaign.base
    heads = {}
    for key, dist in spec.parameters.items():
        where = f"parameters.{key}"
        problem = paths.check(key)
        if problem:
            raise InputError(campaign.path, where, problem)
        head, index = paths.split(key)
        for other, other_index in heads.items():
            if other == head and (not index or not other_index):
                raise InputError(campaign.path, where, f"overlaps another parameter on '{head}'")
            if other.startswith(head + ".") or head.startswith(other + "."):
                raise InputError(campaign.path, where, f"overlaps another parameter on '{other}'")
        heads[head] = index
        if key == "current.seed" and spec.current_seed == "per_run":
            raise InputError(
                campaign.path,
                where,
                "current_seed: per_run already sets current.seed; set current_seed: mission to draw it yourself",
            )
        for label, value in dist.check_values():
            try:
                final = applied_value(dist, key, value, campaign.base_data)
                variant(base, paths.fold({key: final}, campaign.base_data, campaign.path))
            except InputError as err:
                raise InputError(
                    campaign.path, where, f"{label} ({_brief(value)}) is invalid: {_problem(err, key)}"
                ) from None
        problem = _inert(campaign, key)
        if problem:
            raise InputError(campaign.path, where, f"changes nothing in this mission: {problem}")
    # all parameters at once (one representative each), for cross-field checks
    if spec.parameters:
        final = {}
        for key, dist in spec.parameters.items():
            final[key] = applied_value(
                dist, key, dist.check_values()[-1 if dist.kind == "uniform" else 0][1], campaign.base_data
            )
        try:
            variant(base, paths.fold(final, campaign.base_data, campaign.path))
        except InputError as err:
            key = _culprit(err, final)
            raise InputError(
                campaign.path, f"parameters.{key}", f"together with the other parameters: {_problem(err, key)}"
            ) from None


def _inert(campaign, key):
    """The mission's own words if the field at key has no effect in the base mission (a current
    speed where the current model is none, a smooth-reference setting in paper mode): every
    run would be the same. Probed with the field's base value plus one, which differs from
    the field's default whatever the drawn values are."""
    value = paths.get(campaign.base_data, key)
    if isinstance(value, bool) or not isinstance(value, (int, float, list)):
        return None
    try:
        probe = paths.offset(campaign.base_data, key, 1.0, campaign.path)
        variant(campaign.base, paths.fold({key: probe}, campaign.base_data, campaign.path))
    except InputError as err:
        return _problem(err, key) if "has no effect" in err.problem else None
    return None


def _brief(value):
    text = json.dumps(value)
    return text if len(text) <= 60 else text[:57] + "..."
