"""A small sample field: a tidal stream over a shear layer, written as a CF NetCDF file.

    python -m auvguide.ocean.sample [PATH]      (default: missions/data/tidal_stream.nc)

On north/east axes in metres about the mission's origin (-100 .. 400 m every 50 m), depths 0 ..
50 m, a time axis of 0 .. 3600 s every 600 s. The upper layer is a tidal stream toward 60 deg
(from north toward east) of speed U(t) = 0.45 + 0.15 sin(2 pi t / T_M2) m/s (T_M2 = 44 714 s,
the principal lunar semidiurnal period), stronger toward the north by a factor
1 + 0.3 sin(pi north / 500 m); below a shear layer centred at 20 m depth (half-thickness 3 m)
the water moves at a fifth of that speed toward 30 deg:

    v(z) = v_top (1 - s(z)) + v_bottom s(z),   s(z) = (1 + tanh((z - 20 m) / 3 m)) / 2.

No vertical velocity. Written on the fly by the tests and stored beside the built-in missions.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

T_M2_S = 44_714.0
DEFAULT = Path(__file__).resolve().parent.parent / "missions" / "data" / "tidal_stream.nc"

__all__ = ["tidal_stream", "write_tidal_stream"]


def tidal_stream(t, z, north, east):
    """(east, north) velocity (m/s) of the sample field at times t (s), depths z (m, down),
    north, east (m): arrays broadcast to (t, z, north, east)."""
    t, z, north, east = np.meshgrid(t, z, north, east, indexing="ij")
    speed = (0.45 + 0.15 * np.sin(2.0 * np.pi * t / T_M2_S)) * (1.0 + 0.3 * np.sin(np.pi * north / 500.0))
    s = 0.5 * (1.0 + np.tanh((z - 20.0) / 3.0))
    top, bottom = np.radians(60.0), np.radians(30.0)
    ve = speed * ((1.0 - s) * np.sin(top) + 0.2 * s * np.sin(bottom))
    vn = speed * ((1.0 - s) * np.cos(top) + 0.2 * s * np.cos(bottom))
    return ve, vn


def write_tidal_stream(path: str | Path = DEFAULT) -> Path:
    """Write the sample field (module docstring) to path; returns the path.

    Parameters
    ----------
    path : str or Path
        The NetCDF file to write (its folder is created).
    """
    import xarray as xr

    t = np.arange(0.0, 3601.0, 600.0)
    z = np.array([0.0, 5.0, 10.0, 15.0, 18.0, 20.0, 22.0, 25.0, 30.0, 40.0, 50.0])
    north = np.arange(-100.0, 401.0, 50.0)
    east = np.arange(-100.0, 401.0, 50.0)
    ve, vn = tidal_stream(t, z, north, east)
    dims = ("time", "depth", "north", "east")
    ds = xr.Dataset(
        {
            "uo": (dims, ve.astype("f4"), {"standard_name": "eastward_sea_water_velocity", "units": "m s-1"}),
            "vo": (dims, vn.astype("f4"), {"standard_name": "northward_sea_water_velocity", "units": "m s-1"}),
        },
        coords={
            "time": ("time", t, {"axis": "T", "units": "s", "long_name": "time since the run's start"}),
            "depth": ("depth", z, {"axis": "Z", "standard_name": "depth", "units": "m", "positive": "down"}),
            "north": ("north", north, {"units": "m", "long_name": "north of the mission's origin"}),
            "east": ("east", east, {"units": "m", "long_name": "east of the mission's origin"}),
        },
        attrs={"Conventions": "CF-1.8", "title": "auvguide sample: a tidal stream over a shear layer"},
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path, engine="h5netcdf")
    return path


if __name__ == "__main__":
    print(write_tidal_stream(*sys.argv[1:2]))
