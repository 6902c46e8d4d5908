"""A gridded current from a NetCDF file on CF conventions, as the ocean model's arrays (docs/ocean.md).

The velocity is found by its CF standard_name (eastward_sea_water_velocity,
northward_sea_water_velocity, upward_sea_water_velocity; the ``surface_`` and
``baroclinic_`` variants) or a common variable name (uo/vo/wo of CMEMS, water_u/water_v of
HYCOM, u/v/w of ROMS-like files); the vertical velocity is optional (zero without it). Its axes
are found by their CF ``axis`` attribute, standard_name or name: time (optional: a steady field),
depth (optional, metres, positive down unless ``positive: up``), and either latitude/longitude
(degrees, turned into north/east metres about the mission's origin, flat-earth: north =
R (lat - lat_0), east = R cos(lat_0) (lon - lon_0), R = 6371 km) or north/east in metres (about
the mission's origin). Each axis must be strictly monotonic; a decreasing one is reversed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

EARTH_RADIUS_M = 6_371_000.0
STANDARD_NAMES = {
    "east": (
        "eastward_sea_water_velocity",
        "surface_eastward_sea_water_velocity",
        "baroclinic_eastward_sea_water_velocity",
    ),
    "north": (
        "northward_sea_water_velocity",
        "surface_northward_sea_water_velocity",
        "baroclinic_northward_sea_water_velocity",
    ),
    "up": ("upward_sea_water_velocity",),
}
COMMON_NAMES = {
    "east": ("uo", "water_u", "u", "east_velocity"),
    "north": ("vo", "water_v", "v", "north_velocity"),
    "up": ("wo", "water_w", "w"),
}
AXES = {
    "time": ("T", ("time",), ("time", "t", "ocean_time")),
    "depth": ("Z", ("depth",), ("depth", "z", "deptht", "lev")),
    "lat": ("Y", ("latitude",), ("latitude", "lat", "nav_lat")),
    "lon": ("X", ("longitude",), ("longitude", "lon", "nav_lon")),
    "north": (None, (), ("north", "north_m", "y")),
    "east": (None, (), ("east", "east_m", "x")),
}

__all__ = ["FieldError", "Grid", "read_field", "start_seconds"]


class FieldError(ValueError):
    """A file that cannot serve as a gridded current (one line: what is wrong)."""


@dataclass(frozen=True)
class Grid:
    """The field on the mission's axes: t (s; the file's time, since 1970 for a CF date), z (m, down), north, east (m
    from the origin), velocity (n_t, n_z, n_north, n_east, 3) NED m/s (NaN where the file has none)."""

    t: np.ndarray
    z: np.ndarray
    north: np.ndarray
    east: np.ndarray
    velocity: np.ndarray

    def arrays(self):
        """(t, z, north, east, velocity) for ``core.environment.ocean.make_ocean_state``."""
        return self.t, self.z, self.north, self.east, self.velocity


def _velocity_variable(ds, which, required):
    for name, var in ds.data_vars.items():
        if var.attrs.get("standard_name") in STANDARD_NAMES[which]:
            return name
    for name in COMMON_NAMES[which]:
        if name in ds.data_vars:
            return name
    if required:
        raise FieldError(
            f"no {which}ward sea-water velocity (standard_name {STANDARD_NAMES[which][0]} or a variable "
            f"named {', '.join(COMMON_NAMES[which])})"
        )
    return None


def _axis(var, ds, key):
    """The name of var's dimension that is the axis key, or None."""
    cf_axis, standard, names = AXES[key]
    for dim in var.dims:
        coord = ds[dim] if dim in ds.variables else None
        attrs = coord.attrs if coord is not None else {}
        if (cf_axis and attrs.get("axis") == cf_axis) or attrs.get("standard_name") in standard or dim in names:
            if key in ("north", "east") and attrs.get("units", "m") not in ("m", "meter", "metre", "meters", "metres"):
                continue
            return dim
    return None


def _monotonic(values, name):
    """(values increasing, reversed?) or FieldError."""
    if values.size > 1:
        steps = np.diff(values)
        if np.all(steps > 0):
            return values, False
        if np.all(steps < 0):
            return values[::-1], True
        raise FieldError(f"axis {name} is not sorted (its values must strictly increase or decrease)")
    return values, False


def _seconds(values):
    values = np.asarray(values)
    if np.issubdtype(values.dtype, np.datetime64):
        return values.astype("datetime64[ns]").astype(np.int64) / 1e9
    return values.astype(float)


def read_field(path: str | Path, origin: tuple[float, float] | None = None) -> Grid:
    """The gridded current of a NetCDF file.

    Parameters
    ----------
    path : str or Path
        The file.
    origin : tuple of float or None
        (latitude, longitude) deg of the mission's NED origin (for a latitude/longitude grid).

    Raises
    ------
    FieldError
        The file cannot be read, lacks a velocity or an axis, or has an unsorted axis.
    """
    try:
        import xarray as xr
    except ImportError:
        raise FieldError("needs xarray and h5netcdf to be read: pip install 'auvguide[ocean]'") from None
    try:
        ds = xr.open_dataset(path)
    except Exception as err:  # any reader failure is the file's
        raise FieldError(f"cannot be read as NetCDF ({type(err).__name__}: {err})") from None
    with ds:
        names = {w: _velocity_variable(ds, w, w != "up") for w in ("east", "north", "up")}
        east_var = ds[names["east"]]
        dims = {key: _axis(east_var, ds, key) for key in AXES}
        if dims["lat"] and dims["lon"]:
            horizontal = ("lat", "lon")
            if origin is None:
                raise FieldError("a latitude/longitude grid needs current_field.origin_deg (the mission's origin)")
        elif dims["north"] and dims["east"]:
            horizontal = ("north", "east")
        else:
            raise FieldError(
                f"no horizontal axes: latitude/longitude or north/east in metres (dimensions {east_var.dims})"
            )
        order = [d for d in (dims["time"], dims["depth"], dims[horizontal[0]], dims[horizontal[1]]) if d]
        extra = [d for d in east_var.dims if d not in order]
        if any(east_var.sizes[d] != 1 for d in extra):
            raise FieldError(f"the velocity has dimensions the field does not know: {extra}")
        parts = []
        for w in ("east", "north", "up"):
            if names[w] is None:
                parts.append(None)
                continue
            var = ds[names[w]].squeeze([d for d in ds[names[w]].dims if d not in order])
            if set(var.dims) != set(order):
                raise FieldError(f"{names[w]} has dimensions {var.dims}, the eastward velocity {tuple(order)}")
            parts.append(np.asarray(var.transpose(*order).values, dtype=float))
        t = _seconds(ds[dims["time"]].values) if dims["time"] else np.zeros(1)
        z = np.asarray(ds[dims["depth"]].values, dtype=float) if dims["depth"] else np.zeros(1)
        if dims["depth"] and ds[dims["depth"]].attrs.get("positive", "down") == "up":
            z = -z
        a = np.asarray(ds[dims[horizontal[0]]].values, dtype=float)
        b = np.asarray(ds[dims[horizontal[1]]].values, dtype=float)
        axis_names = [dims["time"] or "", dims["depth"] or "", dims[horizontal[0]], dims[horizontal[1]]]
    shape = (t.size, z.size, a.size, b.size)
    velocity = np.zeros(shape + (3,))
    velocity[..., 0] = parts[1].reshape(shape)
    velocity[..., 1] = parts[0].reshape(shape)
    if parts[2] is not None:
        velocity[..., 2] = -parts[2].reshape(shape)
    axes = []
    for i, (values, name) in enumerate(zip((t, z, a, b), axis_names)):
        values, flipped = _monotonic(values, name)
        if flipped:
            velocity = np.flip(velocity, axis=i)
        axes.append(values)
    t, z, a, b = axes
    if horizontal == ("lat", "lon"):
        lat0, lon0 = origin
        a = EARTH_RADIUS_M * np.radians(a - lat0)
        b = EARTH_RADIUS_M * math.cos(math.radians(lat0)) * np.radians(b - lon0)
    return Grid(t, z, a, b, np.ascontiguousarray(velocity))


def start_seconds(grid: Grid, start_time: str | None) -> float:
    """The run's t = 0 on the grid's time axis (s): start_time (ISO 8601) or the first time.

    Raises
    ------
    FieldError
        When start_time cannot be read or lies outside a time axis of more than one node.
    """
    if start_time is None:
        return float(grid.t[0])
    try:
        start = float(_seconds(np.datetime64(start_time, "ns")))
    except ValueError:
        raise FieldError(f"start_time {start_time!r} is no ISO 8601 time") from None
    if grid.t.size > 1 and not grid.t[0] <= start <= grid.t[-1]:
        raise FieldError(f"start_time {start_time} lies outside the file's time axis")
    return start
