"""Gridded fields for the ``ocean`` current model (``core.environment.ocean_entry``): read from
NetCDF (``netcdf``), checked against the mission before the run, and read again (cached) for
each run's state. Importing this module installs them (``FIELD_FILES``; docs/ocean.md).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from ..core.environment.ocean_entry import FIELD_FILES
from ..errors import InputError
from .netcdf import FieldError, Grid, read_field, start_seconds

__all__ = ["check_region", "load_grid"]


@lru_cache(maxsize=4)
def _cached(path: str, mtime: float, origin: tuple | None) -> Grid:
    return read_field(path, origin)


def load_grid(path: str, origin: tuple | None, start: float = 0.0) -> Grid:
    """The file's grid (``netcdf.read_field``, read once per file version), its time counted
    from start (s on the file's time axis)."""
    g = _cached(path, Path(path).stat().st_mtime, origin)
    return Grid(g.t - start, g.z, g.north, g.east, g.velocity)


def check_region(grid: Grid, points: np.ndarray, duration: float) -> None:
    """FieldError unless the points (n, 3; NED m) lie inside the field's horizontal extent and
    above its deepest level, the field lasts for the duration (s; a field of one time is
    steady), and it has no NaN in the cells that hold them over that time.

    The region checked: every node from one below the points' least coordinate to one above
    their greatest on each axis (depth: from the surface), the times from 0 to the duration."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    for name, axis, i in (("north", grid.north, 0), ("east", grid.east, 1)):
        if axis.size > 1 and (lo[i] < axis[0] or hi[i] > axis[-1]):
            raise FieldError(
                f"the mission ({lo[i]:.1f} .. {hi[i]:.1f} m {name}) lies outside the field "
                f"({axis[0]:.1f} .. {axis[-1]:.1f} m {name} of the mission's origin)"
            )
    if grid.z.size > 1 and hi[2] > grid.z[-1]:
        raise FieldError(
            f"the mission reaches {hi[2]:.1f} m depth, below the field's deepest level ({grid.z[-1]:.1f} m)"
        )
    if grid.t.size > 1 and grid.t[-1] < duration:
        raise FieldError(f"the field ends {grid.t[-1]:.0f} s after the start, before the mission's {duration:.0f} s")

    def span(axis, a, b):
        i = max(int(np.searchsorted(axis, a, side="right")) - 2, 0)
        j = min(int(np.searchsorted(axis, b, side="left")) + 2, axis.size)
        return slice(i, max(j, i + 1))

    region = grid.velocity[
        span(grid.t, 0.0, duration),
        span(grid.z, 0.0, hi[2]),
        span(grid.north, lo[0], hi[0]),
        span(grid.east, lo[1], hi[1]),
    ]
    if np.isnan(region).any():
        raise FieldError("NaN velocities (land or missing data) in the cells the mission crosses")


def _prepare(spec, context):
    """(path, origin, start) of the mission's field, read and checked before the run."""
    field = spec.current_field
    path = str((Path(context.path).parent / field.file).resolve())
    try:
        if not Path(path).is_file():
            raise FieldError(f"no such file: {path}")
        start = start_seconds(load_grid(path, field.origin_deg), field.start_time)
        grid = load_grid(path, field.origin_deg, start)
        check_region(grid, np.asarray(context.waypoints, dtype=float), spec.simulation.time_limit_s)
    except FieldError as err:
        raise InputError(context.path, "current_field.file", str(err)) from None
    return path, field.origin_deg, start


def _load(path, origin, start):
    """A run's grid arrays; NaN (outside the region checked) is still water."""
    return tuple(np.nan_to_num(a, nan=0.0) for a in load_grid(path, origin, start).arrays())


FIELD_FILES.update(prepare=_prepare, load=_load)
