"""The ``thrusters`` and ``allocation`` sections of a vehicle file, validated into arrays.

``thrusters`` is a list, one entry per thruster; every value is ``{value, unit, source,
assumption, note}`` like the vehicle's parameters::

    thrusters:
      - name: T1                                  # optional
        position: {value: [0.156, 0.111, 0.085], unit: m, source: ...}     # body frame
        direction: {value: [0.7071..., -0.7071..., 0], unit: "-", source: ...}
        # or orientation: {value: [roll, pitch, yaw], unit: deg, ...}: d = R_zyx e_x
        forward_limit: {value: 51.5, unit: N, source: ...}   # magnitudes, both > 0
        reverse_limit: {value: 39.9, unit: N, source: ...}
        time_constant: {value: 0.03, unit: s, source: ...}   # 0: no lag
        thrust_curve:                            # optional: thrust vs command or rpm
          input: command                         # command (-1..1) or rpm
          points: {value: [[-1, -39.9], ..., [1, 51.5]], unit: "-, N", source: ...}
    allocation:                                  # optional
      weights: {value: [1, ...], unit: "-", ...}           # W, one per thruster (> 0)
      axis_priority: {value: [1, 1, 1, 1, 1, 1], unit: "-", ...}   # W_tau (> 0)

A direction must be a unit vector: one within 1e-6 of norm 1 is normalised, any other
is rejected (a direction of norm 0.98 is a typo, not a rounding). Positions and
directions are given in the file's frame and converted to FRD with vehicles/frames.py.
"""

from dataclasses import dataclass
from typing import Literal, Optional

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError

from ..core.actuators.allocation import configuration_matrix, unactuated_axes
from ..core.actuators.thrusters import MAX_THRUSTERS
from ..core.dynamics.kinematics import rotation_matrix
from ..errors import InputError, from_validation_error
from .frames import vector_to_ned
from .parameter import Parameter

UNIT_TOLERANCE = 1e-6


class ThrustCurveEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    input: Literal["command", "rpm"]
    points: Parameter


class ThrusterEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = ""
    position: Parameter
    direction: Optional[Parameter] = None
    orientation: Optional[Parameter] = None
    forward_limit: Parameter
    reverse_limit: Parameter
    time_constant: Parameter
    thrust_curve: Optional[ThrustCurveEntry] = None


class AllocationEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    weights: Optional[Parameter] = None
    axis_priority: Optional[Parameter] = None


@dataclass(frozen=True)
class ThrustCurve:
    """Thrust (N) at increasing inputs (normalised command -1..1, or rpm), linear in between."""

    input: str
    inputs: np.ndarray
    thrust: np.ndarray

    def __call__(self, x):
        return np.interp(x, self.inputs, self.thrust)


@dataclass(frozen=True)
class Thrusters:
    """n validated thrusters in the body frame FRD (SI), plus the allocation weights."""

    names: tuple
    positions: np.ndarray  # (n, 3) m
    directions: np.ndarray  # (n, 3) unit
    forward: np.ndarray  # (n,) N, > 0
    reverse: np.ndarray  # (n,) N, > 0 (magnitude of the reverse limit)
    time_constants: np.ndarray  # (n,) s, >= 0
    curves: tuple  # n x (ThrustCurve or None)
    weights: np.ndarray  # (n,) W
    axis_priority: np.ndarray  # (6,) W_tau
    entries: tuple  # the file's entries (units, sources) for display

    @property
    def configuration_matrix(self):
        """B (6 x n), tau = B f."""
        return configuration_matrix(self.positions, self.directions)

    def __len__(self):
        return len(self.forward)


def _array(path, field, p, unit, shape):
    """p's value as an array of shape, after checking its unit; InputError naming field."""
    if p.unit.replace(" ", "") != unit.replace(" ", ""):
        raise InputError(path, field, f"unit must be '{unit}', got '{p.unit}'")
    arr = np.asarray(p.value, dtype=float)
    if arr.shape != shape:
        what = "a single number" if shape == () else f"{shape[0]} numbers"
        raise InputError(path, field, f"expected {what}, got shape {arr.shape}")
    return arr


def _direction(path, field, arr):
    norm = float(np.linalg.norm(arr))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise InputError(path, field, f"must be a unit vector (norm {norm:.6g})")
    return arr / norm


def _curve(path, field, entry, forward, reverse):
    unit = "-, N" if entry.input == "command" else "rpm, N"
    points = np.asarray(entry.points.value, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2:
        raise InputError(
            path, f"{field}.points", f"expected a list of at least 2 [input, thrust] pairs, got shape {points.shape}"
        )
    _array(path, f"{field}.points", entry.points, unit, points.shape)
    x, thrust = points[:, 0].copy(), points[:, 1].copy()
    x.flags.writeable = thrust.flags.writeable = False
    if np.any(np.diff(x) <= 0):
        raise InputError(path, f"{field}.points", "inputs must increase strictly")
    if entry.input == "command" and (x[0] < -1 or x[-1] > 1):
        raise InputError(path, f"{field}.points", "a normalised command lies in -1..1")
    if np.any(np.diff(thrust) < 0):
        raise InputError(path, f"{field}.points", "thrust must not decrease as the input increases")
    slack = 1e-9 * max(forward, reverse)
    if thrust.max() > forward + slack or thrust.min() < -reverse - slack:
        raise InputError(
            path,
            f"{field}.points",
            f"thrust must lie within -reverse_limit..forward_limit "
            f"({-reverse:g}..{forward:g} N), got {thrust.min():g}..{thrust.max():g} N",
        )
    return ThrustCurve(entry.input, x, thrust)


def _entry(path, i, raw):
    field = f"thrusters[{i + 1}]"  # numbered from 1, as every table numbers (docs/guide.md)
    if not isinstance(raw, dict):
        raise InputError(path, field, "expected a mapping of the thruster's fields")
    try:
        return ThrusterEntry.model_validate(raw)
    except ValidationError as err:
        inner = from_validation_error(path, err)
        raise InputError(path, f"{field}.{inner.field}", inner.problem) from None


def parse_thrusters(path, raw_list, raw_allocation, frame):
    """The validated Thrusters of a vehicle file (frame: "ned" or "flu" for the file's values)."""
    if not isinstance(raw_list, list) or not raw_list:
        raise InputError(path, "thrusters", "expected a list of thrusters")
    if len(raw_list) > MAX_THRUSTERS:
        raise InputError(path, "thrusters", f"at most {MAX_THRUSTERS} thrusters, got {len(raw_list)}")
    entries = [_entry(path, i, raw) for i, raw in enumerate(raw_list)]
    positions, directions, forward, reverse, lags, curves = [], [], [], [], [], []
    for i, e in enumerate(entries):
        field = f"thrusters[{i + 1}]"
        positions.append(_array(path, f"{field}.position", e.position, "m", (3,)))
        if (e.direction is None) == (e.orientation is None):
            raise InputError(path, field, "give either direction or orientation (not both)")
        if e.direction is not None:
            d = _array(path, f"{field}.direction", e.direction, "-", (3,))
            directions.append(_direction(path, f"{field}.direction", d))
        else:
            angles = np.radians(_array(path, f"{field}.orientation", e.orientation, "deg", (3,)))
            directions.append(rotation_matrix(*angles)[:, 0])
        for name, values in (("forward_limit", forward), ("reverse_limit", reverse)):
            limit = float(_array(path, f"{field}.{name}", getattr(e, name), "N", ()))
            if limit <= 0:
                raise InputError(path, f"{field}.{name}", f"must be positive (a magnitude in N), got {limit:g}")
            values.append(limit)
        lag = float(_array(path, f"{field}.time_constant", e.time_constant, "s", ()))
        if lag < 0:
            raise InputError(path, f"{field}.time_constant", f"must not be negative, got {lag:g}")
        lags.append(lag)
        curves.append(
            None
            if e.thrust_curve is None
            else _curve(path, f"{field}.thrust_curve", e.thrust_curve, forward[-1], reverse[-1])
        )
    positions, directions = np.array(positions), np.array(directions)
    if frame == "flu":
        positions, directions = vector_to_ned(positions), vector_to_ned(directions)
    n = len(entries)
    weights, priority = _allocation(path, raw_allocation, n)
    B = configuration_matrix(positions, directions)
    rank = np.linalg.matrix_rank(B)
    if rank < 6:
        missing = unactuated_axes(B)
        raise InputError(
            path,
            "thrusters",
            f"the 6x{n} configuration matrix B has rank {rank} < 6: "
            f"no thrust gives pure {', '.join(missing)} (cannot be actuated on its own)",
        )
    arrays = [positions, directions, np.array(forward), np.array(reverse), np.array(lags), weights, priority]
    for arr in arrays:
        arr.flags.writeable = False
    return Thrusters(
        names=tuple(e.name or f"T{i + 1}" for i, e in enumerate(entries)),
        positions=positions,
        directions=directions,
        forward=arrays[2],
        reverse=arrays[3],
        time_constants=arrays[4],
        curves=tuple(curves),
        weights=weights,
        axis_priority=priority,
        entries=tuple(entries),
    )


def _allocation(path, raw, n):
    """(weights (n), axis priorities (6)) of the optional allocation section."""
    if raw is None:
        return np.ones(n), np.ones(6)
    try:
        section = AllocationEntry.model_validate(raw)
    except ValidationError as err:
        inner = from_validation_error(path, err)
        raise InputError(path, f"allocation.{inner.field}", inner.problem) from None
    weights, priority = np.ones(n), np.ones(6)
    if section.weights is not None:
        weights = _array(path, "allocation.weights", section.weights, "-", (n,))
    if section.axis_priority is not None:
        priority = _array(path, "allocation.axis_priority", section.axis_priority, "-", (6,))
    for name, values in (("weights", weights), ("axis_priority", priority)):
        if np.any(np.asarray(values) <= 0):
            raise InputError(path, f"allocation.{name}", "every value must be positive")
    return weights, priority
