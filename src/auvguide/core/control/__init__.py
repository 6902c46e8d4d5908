"""Control: the laws that turn a reference into a command (docs/model.md §3, §9).

Every law is one entry of ``LAWS`` (``control.stage``); importing this package registers the
built-in ones.
"""

from . import computed_torque, pid, ismc, fin_autopilot, mpc  # noqa: F401, I001  (register the built-in laws, in this order)
from .stage import LAWS, STAGE_FIELDS, ForceLaw, stage_values

__all__ = ["LAWS", "STAGE_FIELDS", "ForceLaw", "stage_values"]
