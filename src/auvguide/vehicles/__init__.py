"""Vehicle data files and their validated loader."""

from .loader import Vehicle, builtin_vehicles, load_vehicle

__all__ = ["Vehicle", "builtin_vehicles", "load_vehicle"]
