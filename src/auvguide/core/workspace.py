"""Scratch arrays owned by one simulation, so the loop itself never allocates."""

from collections import namedtuple

import numpy as np
from numba import njit

Workspace = namedtuple(
    "Workspace",
    ["rot", "nu_c", "nu_c_dot", "nu_r", "rhs", "k1", "k2", "k3", "k4", "xs",
     "jinv", "jdot", "a", "e", "tmp6", "tau_stages"],
)


@njit(cache=True, nogil=True)
def make_workspace():
    """Allocate every scratch array a closed- or open-loop run needs."""
    return Workspace(
        np.empty((3, 3)), np.empty(6), np.empty(6), np.empty(6), np.empty(6),
        np.empty(12), np.empty(12), np.empty(12), np.empty(12), np.empty(12),
        np.empty((6, 6)), np.empty((6, 6)), np.empty(6), np.empty(6), np.empty(6),
        np.empty((3, 6)),
    )
