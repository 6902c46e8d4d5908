"""Many vehicles per core: the closed loop over blocks of vehicles in SIMD lanes (docs/scale.md).

``block``: the structure-of-arrays block; ``trig``: vectorisable sin and cos; ``fossen``: the
6-DOF plant's RK4 step in lanes; ``registry``: which stage entries have lane kernels;
``loop``: the block's closed loop.
"""

from . import computed_torque, fossen  # noqa: F401  (registers the lane kernels)
from .registry import LANE_LAWS, LANE_PLANTS

__all__ = ["LANE_LAWS", "LANE_PLANTS"]
