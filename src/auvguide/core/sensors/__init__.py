"""Sensor models (docs/model.md §10): IMU, DVL, depth, heading and position fixes, each with
its own settings and state records, composed by ``suite`` into one stage."""

from . import suite_entry  # noqa: F401  (register the built-in sensor model)
from .stage import SENSOR_MODELS

__all__ = ["SENSOR_MODELS"]
