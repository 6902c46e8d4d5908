"""Mission data files (the paper's Cases 1 and 2, ...) and their validated loader."""

from .loader import Mission, build_mission, builtin_missions, load_mission

__all__ = ["Mission", "build_mission", "builtin_missions", "load_mission"]
