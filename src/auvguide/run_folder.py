"""Reading a run folder back (what ``auvguide run`` and ``Result.save`` write), checked.

:func:`read_run_folder` is the one reader of ``summary.json`` and ``timeseries.csv`` for
``load_result`` (and so for ``auvguide animate``): a folder that is not a run folder, a
``summary.json`` that is not JSON, lacks a field or holds one of the wrong type, a
``timeseries.csv`` cut in the middle of a row, with a row longer or shorter than its header,
a value that is not a number, time that goes backwards or a waypoint number outside the
mission's, is one :class:`~auvguide.errors.InputError` naming the file and the field (or
line), never a ``KeyError`` or ``ValueError`` from deep inside.
"""

import json
import math
import re
import stat
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

SUMMARY, TIMESERIES = "summary.json", "timeseries.csv"
MAX_SUMMARY_BYTES = 64 * 1024 * 1024
_ROW = re.compile(r"at row (\d+)")


@dataclass(frozen=True)
class RunFolder:
    """The checked content of a run folder: summary.json as data, the CSV's columns by name."""

    summary: dict
    names: list
    columns: dict  # name -> (n,) array


def read_run_folder(folder, header, run_metrics=(), leg_metrics=(), fractions=None):
    """The checked content of a run folder, or InputError naming the damaged file and field.

    Parameters
    ----------
    folder : path-like
        The run folder.
    header : sequence of str
        The columns timeseries.csv must begin with (it may have more after them).
    run_metrics, leg_metrics : sequence of str
        The metrics summary.json must give for the run and for every waypoint's leg (a number or null).
    fractions : dict of str to sequence of str, optional
        Sections of summary.json that map each of the names given to a number or null
        (the saturated fractions per axis).
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(
            folder,
            "",
            "not found: not a run folder (auvguide run writes one)"
            if not folder.exists()
            else "is a file, not a run folder",
        )
    for name in (SUMMARY, TIMESERIES):
        path = folder / name
        if not path.exists():
            raise InputError(folder, name, "not found: not a run folder (auvguide run writes one)")
        if not stat.S_ISREG(path.stat().st_mode):
            raise InputError(path, "", "is not a regular file")
    summary = _summary(folder / SUMMARY, run_metrics, leg_metrics, fractions or {})
    names, columns = _timeseries(folder / TIMESERIES, header, len(summary["waypoints"]))
    return RunFolder(summary, names, columns)


# ------------------------------------------------------------------------------ summary.json


def _summary(path, run_metrics, leg_metrics, fractions):
    try:
        if path.stat().st_size > MAX_SUMMARY_BYTES:
            raise InputError(path, "", f"larger than {MAX_SUMMARY_BYTES // 2**20} MiB: not a summary.json")
        data = json.loads(path.read_bytes().decode("utf-8"), parse_constant=_no_constant)
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(path, "", f"cannot read: {getattr(err, 'strerror', None) or err}") from None
    except json.JSONDecodeError as err:
        raise InputError(path, f"line {err.lineno}", f"not valid JSON ({err.msg})") from None
    except (ValueError, RecursionError) as err:
        raise InputError(path, "", f"not valid JSON ({err})") from None
    if not isinstance(data, dict):
        raise InputError(path, "", "expected a JSON object of the run's fields")
    check = _Checker(path)
    for key in ("mission", "vehicle", "status"):
        check.text(data, key)
    check.integer(data, "steps")
    for key in run_metrics:
        check.number(data, key, null=True)
    for section, keys in fractions.items():
        block = check.mapping(data, section)
        for key in keys:
            check.number(block, key, null=True, where=f"{section}.{key}")
    waypoints = check.field(data, "waypoints", list, "a list of waypoints")
    if not waypoints:
        raise InputError(path, "waypoints", "empty: a run has at least one waypoint")
    for i, wp in enumerate(waypoints):
        where = f"waypoints[{i + 1}]"  # numbered from 1, as summary.json's own "index" (docs/guide.md)
        if not isinstance(wp, dict):
            raise InputError(path, where, f"expected an object, got {_kind(wp)}")
        position = check.field(wp, "position_ned", list, "3 numbers", where=f"{where}.position_ned")
        if len(position) != 3:
            raise InputError(path, f"{where}.position_ned", f"expected 3 numbers, got {len(position)}")
        for k in range(3):
            check.number(position, k, where=f"{where}.position_ned[{k + 1}]")
        check.number(wp, "hit_time_s", null=True, where=f"{where}.hit_time_s")
        check.number(wp, "closest_distance_m", null=True, where=f"{where}.closest_distance_m")
        leg = check.mapping(wp, "leg", where=f"{where}.leg")
        for key in leg_metrics:
            check.number(leg, key, null=True, where=f"{where}.leg.{key}")
    optional = (
        ("settings", dict, "an object"),
        ("actuator_saturated_fraction", dict, "an object"),
        ("actuator_limits", dict, "an object"),
        ("current_model", str, "a text"),
    )
    for key, kind, what in optional:
        if data.get(key) is not None and not isinstance(data[key], kind):
            raise InputError(path, key, f"expected {what}, got {_kind(data[key])}")
    if data.get("wall_time_s") is not None:
        check.number(data, "wall_time_s")
    for name in data.get("actuator_saturated_fraction") or {}:
        check.number(data["actuator_saturated_fraction"], name, null=True, where=f"actuator_saturated_fraction.{name}")
    for name, bounds in (data.get("actuator_limits") or {}).items():
        if not isinstance(bounds, list) or len(bounds) != 2:
            raise InputError(path, f"actuator_limits.{name}", "expected [lower, upper]")
        for k in range(2):
            check.number(bounds, k, null=True, where=f"actuator_limits.{name}.{k}")
    simulation = (data.get("settings") or {}).get("simulation")
    if simulation is not None and (not isinstance(simulation, dict) or not _is_number(simulation.get("dt_s", 0.0))):
        raise InputError(path, "settings.simulation.dt_s", "expected a number")
    return data


def _no_constant(name):
    raise ValueError(f"{name} is not JSON (summary.json stores a non-finite number as null)")


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _kind(value):
    return {dict: "an object", list: "a list", str: "a text", bool: "true/false", type(None): "null"}.get(
        type(value), type(value).__name__
    )


class _Checker:
    """Field checks on parsed JSON, each an InputError naming the field in path."""

    def __init__(self, path):
        self.path = path

    def field(self, data, key, kind, what, where=None):
        where = where or str(key)
        if key not in data:
            raise InputError(self.path, where, "missing: not a summary.json this auvguide writes")
        if not isinstance(data[key], kind) or (kind is int and isinstance(data[key], bool)):
            raise InputError(self.path, where, f"expected {what}, got {_kind(data[key])}")
        return data[key]

    def text(self, data, key):
        return self.field(data, key, str, "a text")

    def integer(self, data, key):
        value = self.field(data, key, int, "a whole number")
        if value < 0:
            raise InputError(self.path, key, f"must not be negative, got {value}")
        return value

    def mapping(self, data, key, where=None):
        return self.field(data, key, dict, "an object", where)

    def number(self, data, key, null=False, where=None):
        where = where or str(key)
        if isinstance(data, dict) and key not in data:
            raise InputError(self.path, where, "missing: not a summary.json this auvguide writes")
        value = data[key]
        if value is None and null:
            return value
        if not _is_number(value) or not math.isfinite(value):
            raise InputError(self.path, where, f"expected a number{' or null' if null else ''}, got {_kind(value)}")
        return value


# ------------------------------------------------------------------------------ timeseries.csv


def _timeseries(path, header, n_waypoints):
    try:
        with open(path, encoding="utf-8") as f:
            first = f.readline()
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(path, "", f"cannot read: {getattr(err, 'strerror', None) or err}") from None
    names = first.strip().split(",")
    if names[: len(header)] != list(header):
        raise InputError(path, "header", "not the columns this auvguide version writes")
    if len(set(names)) != len(names):
        raise InputError(path, "header", "a column is named twice")
    try:
        with open(path, encoding="utf-8") as f:
            f.readline()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # no rows: reported below
                data = np.loadtxt(f, delimiter=",", ndmin=2, dtype=float)
    except (ValueError, UnicodeDecodeError) as err:
        found = _ROW.search(str(err))
        where = f"line {int(found.group(1)) + 1}" if found else ""
        detail = " ".join(str(err).split(";")[0].split())
        raise InputError(
            path, where, f"not a table of numbers under the header, row by row (cut short or changed?): {detail[:160]}"
        ) from None
    except OSError as err:
        raise InputError(path, "", f"cannot read: {err.strerror or err}") from None
    if data.size == 0:
        raise InputError(path, "", "holds no samples under the header (a run records at least two)")
    if data.shape[1] != len(names):
        raise InputError(path, "line 2", f"{data.shape[1]} values in a row, {len(names)} columns in the header")
    columns = dict(zip(names, data.T))
    t = columns.get("t_s")
    if t is not None and (not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0)):
        raise InputError(path, "t_s", "time must be finite and never decrease from one row to the next")
    wp = columns.get("waypoint")
    if wp is not None and (np.any(wp != np.round(wp)) or wp.min() < 1 or wp.max() > n_waypoints):
        raise InputError(
            path,
            "waypoint",
            f"expected whole numbers 1..{n_waypoints} (the waypoints of {SUMMARY}), got {wp.min():g}..{wp.max():g}",
        )
    return names, columns
