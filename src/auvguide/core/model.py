"""The vehicle model as the kernels see it: a named tuple of plain arrays."""

from collections import namedtuple

import numpy as np

VehicleModel = namedtuple(
    "VehicleModel", ["M_RB", "M_A", "M", "M_inv", "D_lin", "D_quad", "W", "B", "r_g", "r_b"]
)
VehicleModel.__doc__ = """Plant or controller model in SI units, inertia about CO.

M = M_RB + M_A and M_inv = M^-1 are precomputed; D_lin, D_quad are 6x6;
W, B in N; r_g, r_b in m (body frame).
"""


def make_model(M_RB, M_A, D_lin, D_quad, W, B, r_g, r_b):
    """Build a VehicleModel from its parts (float64 copies, M^-1 precomputed)."""
    f = lambda a: np.ascontiguousarray(a, dtype=np.float64).copy()
    M = f(M_RB) + f(M_A)
    return VehicleModel(
        f(M_RB), f(M_A), M, np.linalg.inv(M), f(D_lin), f(D_quad),
        float(W), float(B), f(r_g), f(r_b),
    )
