"""auvguide: nonlinear PD guidance of AUVs through 3-D waypoints on a 6-DOF simulator."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("auvguide")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0"
