"""Guidance: the waypoint manager and the references of each mode (docs/model.md §4, §9).

Every mode is one entry of ``MODES`` (``guidance.stage``); importing this package registers the
built-in ones: fixed, paper and smooth (``pose``), alos and los (``path_following``), ilos (``ilos``).
"""

from . import pose, path_following, ilos  # noqa: F401, I001  (register the built-in modes, in this order)
from .stage import MODES

__all__ = ["MODES"]
