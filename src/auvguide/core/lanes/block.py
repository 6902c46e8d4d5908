"""The structure-of-arrays block the lane kernels work on: WIDTH vehicles side by side.

One block is one numpy structured record whose fields are (rows, WIDTH) float arrays: row i of
a field holds component i for each of the WIDTH vehicles, so the innermost loop of a lane
kernel runs over vehicles with unit stride. The fields of one record lie at fixed offsets
from one base pointer with shapes and strides known when the kernel compiles: the compiler
proves the rows do not overlap and widens the loop over vehicles into SIMD instructions with
no run-time alias checks. A batch is an array of blocks; a vehicle is (block, lane).
"""

import numpy as np

WIDTH = 8
"""Vehicles per block: one 512-bit vector of float64 (two 256-bit ones)."""


def lanes(n):
    """A (n, WIDTH) float field of a block's dtype."""
    return ("f8", (n, WIDTH))


Block = np.dtype(
    [
        # the state and the RK4 stages
        ("x", *lanes(12)),
        ("xs", *lanes(12)),
        ("acc", *lanes(12)),
        ("k", *lanes(12)),
        ("x_next", *lanes(12)),
        ("tau", *lanes(6)),
        ("v_c", *lanes(3)),
        ("dt", *lanes(1)),
        ("allocation_error", *lanes(1)),
        # the plant's model (core/dynamics/model.py: VehicleModel)
        ("M_RB", *lanes(36)),
        ("M_A", *lanes(36)),
        ("M_inv", *lanes(36)),
        ("D_lin", *lanes(36)),
        ("D_quad", *lanes(36)),
        ("WB", *lanes(2)),
        ("r_g", *lanes(3)),
        ("r_b", *lanes(3)),
        # the controller's model and the law (core/control/computed_torque.py)
        ("c_M", *lanes(36)),
        ("c_M_RB", *lanes(36)),
        ("c_M_A", *lanes(36)),
        ("c_D_lin", *lanes(36)),
        ("c_D_quad", *lanes(36)),
        ("c_WB", *lanes(2)),
        ("c_r_g", *lanes(3)),
        ("c_r_b", *lanes(3)),
        ("Kp", *lanes(6)),
        ("Kd", *lanes(6)),
        ("Ki", *lanes(6)),
        ("ref", *lanes(18)),
        ("e", *lanes(6)),
        ("z", *lanes(6)),
        ("v_known", *lanes(3)),
        ("tau_cmd", *lanes(6)),
        ("sat", *lanes(12)),
        ("tau_max", *lanes(6)),
        ("integral_limit", *lanes(6)),
        ("law_flags", *lanes(2)),
    ]
)
"""One block of WIDTH vehicles (fields: rows x WIDTH)."""


def make_blocks(n_vehicles):
    """Zeroed blocks for n_vehicles (the last one padded with idle lanes)."""
    n = -(-n_vehicles // WIDTH)
    return np.zeros(n, Block).view(np.recarray)
