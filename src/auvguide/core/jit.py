"""The one numba decorator every kernel uses: cached, GIL-free, numpy error model."""

from functools import partial

from numba import njit

kernel = partial(njit, cache=True, nogil=True, error_model="numpy")
