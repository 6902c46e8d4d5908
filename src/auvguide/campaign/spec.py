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
      initial_state.attitude_deg.2: {uniform: [-10, 10]}      # one component (psi)
      gains.natural_frequency_rad_s: {uniform: [0.9, 1.1], apply: scale}
      reference.cruise_speed_m_s: {grid: [1.0, 1.5]}

Distributions: ``uniform: [low, high]`` (or ``{low, high}``), ``normal: {mean, std}``
with optional truncation ``min``/``max``, ``choice: [v, ...]`` (or ``{values, weights}``)
and ``grid: [v, ...]``. Numbers may be vectors (per component) or scalars.
``apply``: ``value`` (default: the draw is the value), ``scale`` (base value times the
draw) or ``offset`` (base value plus the draw).

Validation happens at load time, including that every path exists in the mission
schema and that the values a distribution can take build a valid mission; a problem
is one line ``<file>: parameters.<path>: <problem>``.
"""

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from types import UnionType
from typing import Annotated, Any, Literal, Optional, Union, get_args, get_origin

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..batch import variant
from ..datafile import builtin_names, read_yaml, resolve_builtin, validate
from ..errors import InputError
from ..missions import build_mission, load_mission
from ..missions.schema import MissionFile

FOLDER = Path(__file__).parent
KINDS = ("uniform", "normal", "choice", "grid")
APPLY = ("value", "scale", "offset")
PositiveInt = Annotated[int, Field(strict=True, gt=0)]
NonNegativeInt = Annotated[int, Field(strict=True, ge=0)]
Number = Union[float, list[float]]


def _numbers(value, what):
    """A finite number or a non-empty list of finite numbers (no bools, no strings)."""
    def one(x, where):
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise ValueError(f"{where}: expected a number, got {x!r}")
        if not math.isfinite(x):
            raise ValueError(f"{where}: expected a finite number, got {x!r}")
        return float(x)

    if isinstance(value, (list, tuple)):
        if not value:
            raise ValueError(f"{what}: expected a number or a list of numbers, got an empty list")
        return [one(x, f"{what}[{i}]") for i, x in enumerate(value)]
    return one(value, what)


def _shape(*values):
    """Common length of the vector values (scalars broadcast); ValueError if they disagree."""
    lengths = {len(v) for v in values if isinstance(v, list)}
    if len(lengths) > 1:
        raise ValueError(f"vector lengths differ: {sorted(lengths)}")
    return lengths.pop() if lengths else None


def _json_value(x, where):
    """Check that a choice/grid value is plain data (numbers, strings, bools, lists of them)."""
    if isinstance(x, float) and not math.isfinite(x):
        raise ValueError(f"{where}: expected a finite value, got {x!r}")
    if isinstance(x, (list, tuple)):
        return [_json_value(v, f"{where}[{i}]") for i, v in enumerate(x)]
    if x is None or isinstance(x, (bool, int, float, str)):
        return x
    raise ValueError(f"{where}: expected a number, string, bool or a list of them, got {x!r}")


def _is_numeric(x):
    if isinstance(x, list):
        return all(_is_numeric(v) for v in x)
    return isinstance(x, (int, float)) and not isinstance(x, bool)


class Distribution(BaseModel):
    """One parameter's distribution, normalized from the file's short forms."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["uniform", "normal", "choice", "grid"]
    apply: Literal["value", "scale", "offset"] = "value"
    low: Optional[Number] = None
    high: Optional[Number] = None
    mean: Optional[Number] = None
    std: Optional[Number] = None
    min: Optional[Number] = None
    max: Optional[Number] = None
    values: Optional[list[Any]] = None
    weights: Optional[list[float]] = None

    @model_validator(mode="before")
    @classmethod
    def _normalize(cls, data):
        if not isinstance(data, dict):
            raise ValueError("expected a distribution mapping such as {uniform: [low, high]} "
                             "(fixed values go under 'overrides')")
        if "kind" in data:  # already normalized (a stored spec read back)
            return data
        data = dict(data)
        apply = data.pop("apply", "value")
        if apply not in APPLY:
            raise ValueError(f"apply: expected one of {', '.join(APPLY)}, got {apply!r}")
        unknown = [k for k in data if k not in KINDS]
        if unknown:
            raise ValueError(f"unknown distribution '{unknown[0]}' (expected one of {', '.join(KINDS)}"
                             f"{', and optional apply' if unknown[0] != 'apply' else ''})")
        if len(data) != 1:
            raise ValueError(f"give exactly one distribution ({', '.join(KINDS)}), got "
                             f"{', '.join(data) or 'none'}")
        kind, args = next(iter(data.items()))
        out = {"kind": kind, "apply": apply}
        if kind == "uniform":
            if isinstance(args, dict):
                extra = set(args) - {"low", "high"}
                if extra or set(args) != {"low", "high"}:
                    raise ValueError("uniform: expected [low, high] or {low: ..., high: ...}")
                low, high = args["low"], args["high"]
            elif isinstance(args, (list, tuple)) and len(args) == 2:
                low, high = args
            else:
                raise ValueError(f"uniform: expected [low, high], got {args!r}")
            low, high = _numbers(low, "uniform.low"), _numbers(high, "uniform.high")
            _check_shape("uniform", low, high)
            if np.any(np.asarray(low) > np.asarray(high)):
                raise ValueError(f"uniform: need low <= high, got low {low} > high {high}")
            out.update(low=low, high=high)
        elif kind == "normal":
            if isinstance(args, (list, tuple)) and len(args) == 2:
                args = {"mean": args[0], "std": args[1]}
            if not isinstance(args, dict) or not {"mean", "std"} <= set(args):
                raise ValueError("normal: expected {mean: ..., std: ...} (optional min, max)")
            extra = set(args) - {"mean", "std", "min", "max"}
            if extra:
                raise ValueError(f"normal: unknown field '{sorted(extra)[0]}' (expected mean, std, min, max)")
            for key in ("mean", "std", "min", "max"):
                if key in args:
                    out[key] = _numbers(args[key], f"normal.{key}")
            _check_shape("normal", *(out[k] for k in ("mean", "std", "min", "max") if k in out))
            if np.any(np.asarray(out["std"]) < 0):
                raise ValueError(f"normal: std must not be negative, got {out['std']}")
            lo = np.asarray(out.get("min", -np.inf))
            hi = np.asarray(out.get("max", np.inf))
            if np.any(lo >= hi):
                raise ValueError(f"normal: need min < max, got min {out.get('min')} >= max {out.get('max')}")
        else:  # choice, grid
            values, weights = args, None
            if kind == "choice" and isinstance(args, dict):
                extra = set(args) - {"values", "weights"}
                if extra or "values" not in args:
                    raise ValueError("choice: expected [v1, v2, ...] or {values: [...], weights: [...]}")
                values, weights = args["values"], args.get("weights")
            if not isinstance(values, (list, tuple)) or not values:
                raise ValueError(f"{kind}: expected a non-empty list of values, got {values!r}")
            out["values"] = [_json_value(v, f"{kind}[{i}]") for i, v in enumerate(values)]
            if weights is not None:
                w = _numbers(weights, "choice.weights")
                if not isinstance(w, list) or len(w) != len(values):
                    raise ValueError(f"choice.weights: need one weight per value ({len(values)})")
                if min(w) < 0 or sum(w) <= 0:
                    raise ValueError("choice.weights: need non-negative weights with a positive sum")
                out["weights"] = w
            if apply != "value" and not all(_is_numeric(v) for v in out["values"]):
                raise ValueError(f"apply: {apply} needs numeric values")
        return out

    # -- sampling ---------------------------------------------------------------------------

    def sample(self, rng):
        """One draw with the generator rng (grid parameters are not drawn: see grid_values)."""
        if self.kind == "uniform":
            return _plain(rng.uniform(np.asarray(self.low), np.asarray(self.high)))
        if self.kind == "normal":
            mean, std = np.asarray(self.mean, float), np.asarray(self.std, float)
            shape = np.broadcast_shapes(mean.shape, std.shape, np.shape(self.min or 0.0),
                                        np.shape(self.max or 0.0))
            if self.min is None and self.max is None:
                return _plain(mean + std * rng.standard_normal(shape))
            # truncated normal by inversion: one uniform draw per component, exact and bounded
            from scipy.special import ndtr, ndtri

            safe = np.where(std > 0, std, 1.0)
            a = ndtr((np.asarray(self.min if self.min is not None else -np.inf) - mean) / safe)
            b = ndtr((np.asarray(self.max if self.max is not None else np.inf) - mean) / safe)
            u = rng.uniform(0.0, 1.0, shape)
            x = mean + std * ndtri(np.clip(a + u * (b - a), 1e-300, 1.0 - 1e-16))
            lo = -np.inf if self.min is None else np.asarray(self.min)
            hi = np.inf if self.max is None else np.asarray(self.max)
            return _plain(np.clip(x, lo, hi))
        if self.kind == "choice":
            p = None if self.weights is None else np.asarray(self.weights) / np.sum(self.weights)
            return self.values[int(rng.choice(len(self.values), p=p))]
        raise ValueError("grid parameters are enumerated, not drawn")

    def check_values(self):
        """(label, value) pairs whose missions must all be valid: the values the draw can reach."""
        if self.kind == "uniform":
            mid = _plain((np.asarray(self.low) + np.asarray(self.high)) / 2.0)
            return [("uniform low", self.low), ("uniform high", self.high), ("uniform midpoint", mid)]
        if self.kind == "normal":
            pairs = [("normal mean", _plain(np.clip(np.asarray(self.mean, float),
                                                    -np.inf if self.min is None else self.min,
                                                    np.inf if self.max is None else self.max)))]
            pairs += [(f"normal {k}", getattr(self, k)) for k in ("min", "max") if getattr(self, k) is not None]
            return pairs
        return [(f"{self.kind} value {v!r}", v) for v in self.values]


def _check_shape(kind, *values):
    try:
        _shape(*values)
    except ValueError as err:
        raise ValueError(f"{kind}: {err}") from None


def _plain(x):
    """numpy scalar/array -> float / list of floats (JSON- and YAML-friendly)."""
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else [float(v) for v in x.ravel()]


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

    @model_validator(mode="after")
    def _paths(self):
        for path in list(self.overrides) + list(self.parameters):
            if not path or any(not k for k in path.split(".")):
                raise ValueError(f"'{path}' is not a dotted path into the mission file")
        return self


# ------------------------------------------------------------------------------ paths

def _unwrap(annotation):
    """The model class or container behind Optional[...] / Annotated[...]."""
    while True:
        origin = get_origin(annotation)
        if origin is Annotated:
            annotation = get_args(annotation)[0]
            continue
        if origin is Union or origin is UnionType:
            args = [a for a in get_args(annotation) if a is not type(None)]
            if len(args) == 1:
                annotation = args[0]
                continue
        return annotation


def check_path(path, model=MissionFile):
    """Problem with a dotted path into the mission schema (None if fine).

    A trailing integer after a vector field selects one component (``attitude_deg.2``)."""
    node = model
    keys = path.split(".")
    for depth, key in enumerate(keys):
        where = ".".join(keys[:depth]) or "the mission file"
        if isinstance(node, type) and issubclass(node, BaseModel):
            if key not in node.model_fields:
                known = ", ".join(node.model_fields)
                return f"'{key}' is not a field of {where} (fields: {known})"
            node = _unwrap(node.model_fields[key].annotation)
            continue
        origin = get_origin(node)
        if origin in (tuple, list) and key.isdigit():
            args = [a for a in get_args(node) if a is not Ellipsis]
            if origin is tuple and Ellipsis not in get_args(node) and int(key) >= len(args):
                return f"component {key} is out of range: {where} has {len(args)} components"
            if depth != len(keys) - 1:
                return f"'{'.'.join(keys[depth + 1:])}' goes below a number"
            return None
        if origin is dict or node is Any:
            continue
        return f"'{where}' is a value, not a section: it has no '{key}'"
    return None


def split_component(path):
    """('initial_state.attitude_deg', 2) for a component path, (path, None) otherwise."""
    head, _, last = path.rpartition(".")
    if head and last.isdigit():
        return head, int(last)
    return path, None


def get_path(data, path):
    node = data
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    return node


# ------------------------------------------------------------------------------ the loaded campaign

@dataclass
class Campaign:
    """A validated campaign: its file, the effective base mission (file + overrides) and a hash."""

    spec: CampaignFile
    path: str
    base: object = field(repr=False)           # missions.Mission: the base with the fixed overrides
    base_data: dict = field(repr=False)        # base.spec as JSON data (what workers rebuild from)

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
        return {"digest": self.digest, "spec": self.spec_data(), "base": self.base_data,
                "base_path": self.base.path, "source": self.path}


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
    base = build_mission(validate(MissionFile, payload["base"], payload["base_path"]), payload["base_path"])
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
        spec = spec.model_copy(update={"runs": runs})
    base = _base_mission(spec, path)
    campaign = Campaign(spec, str(path), base, base.spec.model_dump(mode="json"))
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
        problem = check_path(key)
        if problem:
            raise InputError(path, f"overrides.{key}", problem)
    if spec.overrides:
        try:
            base = variant(base, _component_overrides(spec.overrides, base.spec.model_dump(mode="json")))
        except InputError as err:
            key = _culprit(err, spec.overrides)
            raise InputError(path, f"overrides.{key}", _problem(err, key)) from None
    return base


def _component_overrides(values, base_data):
    """Dotted path -> value, with component paths (a.b.2) folded into their full vectors."""
    out = {}
    for key, value in values.items():
        head, index = split_component(key)
        if index is None:
            out[key] = value
            continue
        vector = list(out.get(head, get_path(base_data, head)) or [])
        if index >= len(vector):
            raise InputError("campaign", key, f"component {index} is out of range (length {len(vector)})")
        vector[index] = value
        out[head] = vector
    return out


def _culprit(err, keys):
    field_ = err.field or ""
    for key in keys:
        if field_ == key or field_.startswith(key + ".") or key.startswith(field_ + "."):
            return key
    return next(iter(keys)) if len(keys) == 1 else field_


def _problem(err, key=None):
    if not err.field or err.field == key or (key and err.field == split_component(key)[0]):
        return err.problem
    return f"{err.field}: {err.problem}"


def _check_parameters(campaign):
    """Every parameter path exists, and the values each distribution reaches make valid missions."""
    from .sampling import applied_value

    spec, base = campaign.spec, campaign.base
    heads = {}
    for key, dist in spec.parameters.items():
        where = f"parameters.{key}"
        problem = check_path(key)
        if problem:
            raise InputError(campaign.path, where, problem)
        head, index = split_component(key)
        for other, other_index in heads.items():
            if other == head and (index is None or other_index is None):
                raise InputError(campaign.path, where, f"overlaps another parameter on '{head}'")
            if other.startswith(head + ".") or head.startswith(other + "."):
                raise InputError(campaign.path, where, f"overlaps another parameter on '{other}'")
        heads[head] = index
        if key == "current.seed" and spec.current_seed == "per_run":
            raise InputError(campaign.path, where, "current_seed: per_run already sets current.seed; "
                                                   "set current_seed: mission to draw it yourself")
        for label, value in dist.check_values():
            try:
                final = applied_value(dist, key, value, campaign.base_data)
                variant(base, _component_overrides({key: final}, campaign.base_data))
            except InputError as err:
                raise InputError(campaign.path, where,
                                 f"{label} ({_brief(value)}) is invalid: {_problem(err, key)}") from None
    # all parameters at once (one representative each), for cross-field checks
    if spec.parameters:
        final = {}
        for key, dist in spec.parameters.items():
            final[key] = applied_value(dist, key, dist.check_values()[-1 if dist.kind == "uniform" else 0][1],
                                       campaign.base_data)
        try:
            variant(base, _component_overrides(final, campaign.base_data))
        except InputError as err:
            key = _culprit(err, final)
            raise InputError(campaign.path, f"parameters.{key}",
                             f"together with the other parameters: {_problem(err, key)}") from None


def _brief(value):
    text = json.dumps(value)
    return text if len(text) <= 60 else text[:57] + "..."
