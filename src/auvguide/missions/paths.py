"""Dotted paths into a mission specification: reading, setting, scaling and offsetting fields.

A path names a field by its sections, ``controller.mass_scale`` or
``current.speed_m_s.mean``; one component of a vector field is selected by its number,
counted from 1 as every table counts waypoints (docs/guide.md, "Numbering"):
``gains.natural_frequency_rad_s[1]`` (or ``...rad_s.1``) is the first, ``waypoints_m[2]``
the second waypoint and ``waypoints_m[2][3]`` its down coordinate.
Paths are checked against the mission schema (:func:`check`), values are read and set
in the specification as plain data (:func:`get`, :func:`put`), and :func:`apply` turns a
specification plus overrides into a validated :func:`~auvguide.missions.schema.mission_file`,
with the same one-line :class:`~auvguide.errors.InputError` a mission file gets.
Batch variants and campaigns both go through this module.
"""

import copy
import re
from types import UnionType
from typing import Annotated, Any, Union, get_args, get_origin

import numpy as np
from pydantic import BaseModel

from ..errors import InputError
from .schema import mission_file, validate_mission

_INDEX = re.compile(r"(?:\[(\d+)\]|\.(\d+))$")


def split(path):
    """(head, indices): the field's path and the 0-based positions its component numbers (from 1)
    select: ('initial_state.attitude_deg', (2,)) for ``initial_state.attitude_deg[3]``,
    ('waypoints_m', (1, 2)) for ``waypoints_m[2][3]``, (path, ()) for no component. A number
    below 1 selects nothing: :func:`check` says so."""
    indices = []
    while True:
        match = _INDEX.search(path)
        if match is None or match.start() == 0:
            return path, tuple(reversed(indices))
        indices.append(int(match[1] if match[1] is not None else match[2]) - 1)
        path = path[: match.start()]


def _unwrap(annotation):
    """The model class or container behind Optional[...] / Annotated[...]."""
    while True:
        origin = get_origin(annotation)
        if origin is Annotated:
            annotation = get_args(annotation)[0]
            continue
        if origin is Union or origin is UnionType:
            args = [a for a in get_args(annotation) if a is not type(None)]
            models = [a for a in args if isinstance(a, type) and issubclass(a, BaseModel)]
            if len(args) == 1 or len(models) == 1:  # Optional[X], or a model with a short form
                annotation = models[0] if models else args[0]
                continue
        return annotation


def check(path, model=None):
    """What is wrong with path as a field of the mission schema (default: ``mission_file()``;
    None if nothing)."""
    if not isinstance(path, str) or not path or any(not k for k in split(path)[0].split(".")):
        return f"'{path}' is not a dotted path into the mission file"
    head, indices = split(path)
    if any(i < 0 for i in indices):
        return "components are numbered from 1 (the first is [1], not [0])"
    node = model if model is not None else mission_file()
    keys = head.split(".")
    for depth, key in enumerate(keys):
        where = ".".join(keys[:depth]) or "the mission file"
        if isinstance(node, type) and issubclass(node, BaseModel):
            if key not in node.model_fields:
                return f"'{key}' is not a field of {where} (fields: {', '.join(node.model_fields)})"
            node = _unwrap(node.model_fields[key].annotation)
            continue
        if get_origin(node) is dict or node is Any:
            return None
        return f"'{where}' is a value, not a section: it has no '{key}'"
    for depth, index in enumerate(indices):
        where = head + "".join(f"[{i + 1}]" for i in indices[:depth])
        node = _unwrap(node)
        origin = get_origin(node)
        if origin not in (tuple, list):
            return f"'{where}' is not a vector: it has no component {index + 1}"
        args = get_args(node)
        if origin is tuple and Ellipsis not in args:
            if index >= len(args):
                return f"component {index + 1} is out of range: {where} has {len(args)} components"
            node = args[index]
        else:
            node = args[0] if args else Any
    return None


def get(data, path):
    """The value at path in plain specification data (None where there is none)."""
    head, indices = split(path)
    node = data
    for key in head.split("."):
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    for index in indices:
        if not isinstance(node, (list, tuple)) or not 0 <= index < len(node):
            return None
        node = node[index]
    return node


def put(data, path, value, source="variant"):
    """data at path = value (in place), creating sections on the way; a component sets one entry."""
    head, indices = split(path)
    keys = head.split(".")
    node = data
    for key in keys[:-1]:
        if node.get(key) is None:  # an absent (or null) section is created
            node[key] = {}
        node = node[key]
        if not isinstance(node, dict):
            raise InputError(source, path, f"'{key}' is not a section of the mission file")
    if not indices:
        node[keys[-1]] = value
        return
    node[keys[-1]] = _set_component(node.get(keys[-1]), head, indices, value, path, source)


def _set_component(vector, head, indices, value, path, source):
    """A copy of vector (nested lists) with the component at indices (0-based) set to value."""
    index = indices[0]
    if not isinstance(vector, (list, tuple)):
        raise InputError(source, path, f"'{head}' has no vector value to set component {index + 1} of")
    if not 0 <= index < len(vector):
        raise InputError(
            source, path, f"component {index + 1} is out of range: {head} has {len(vector)} (numbered from 1)"
        )
    vector = list(vector)
    if len(indices) == 1:
        vector[index] = value
    else:
        vector[index] = _set_component(vector[index], f"{head}[{index + 1}]", indices[1:], value, path, source)
    return vector


def _numeric(data, path, how, source):
    base = get(data, path)
    if base is None or isinstance(base, (str, bool)) or (isinstance(base, list) and not base):
        raise InputError(source, path, f"has no numeric value in the base mission to {how}")
    try:
        return np.asarray(base, dtype=float)
    except (TypeError, ValueError):
        raise InputError(source, path, f"has no numeric value in the base mission to {how}") from None


def _combine(data, path, x, how, source):
    base = _numeric(data, path, how, source)
    x = np.asarray(x, dtype=float)
    if x.ndim and not base.ndim:
        raise InputError(source, path, f"{how}: {x.size} values for a scalar field")
    if x.ndim and x.shape != base.shape:
        raise InputError(source, path, f"{how}: {x.size} values for a field of {base.size}")
    value = base * x if how == "scale" else base + x
    return float(value) if value.ndim == 0 else [float(v) for v in value]


def scale(data, path, factor, source="variant"):
    """The value at path times factor (a scalar, or one factor per component); data is unchanged."""
    return _combine(data, path, factor, "scale", source)


def offset(data, path, delta, source="variant"):
    """The value at path plus delta (a scalar, or one per component); data is unchanged."""
    return _combine(data, path, delta, "offset", source)


def fold(overrides, data, source="variant"):
    """The overrides with component paths (a.b[2], a.b.2) folded into their whole vectors.

    The vector's other components come from earlier overrides of it, or from data."""
    out = {}
    for path, value in overrides.items():
        head, indices = split(path)
        if not indices:
            out[path] = value
            continue
        out[head] = _set_component(out.get(head, get(data, head)), head, indices, value, path, source)
    return out


def apply(spec, overrides, source):
    """The specification (a MissionFile or its data) with overrides set, validated as a mission file.

    overrides maps dotted paths to values. Errors are InputError(source, field, problem), the
    field as the schema names it (a path that is no field of the file: "unknown field")."""
    data = copy.deepcopy(spec.model_dump(mode="python") if isinstance(spec, BaseModel) else spec)
    for path, value in overrides.items():
        put(data, path, value, source)
    return validate_mission(data, source)
