"""sin and cos written in arithmetic, so that a loop over vehicles vectorises them.

The library's sin and cos are calls the compiler cannot widen; these are Cody-Waite reduction
by pi/4 in three parts and the minimax polynomials of the Cephes library's double-precision
sin.c on [-pi/4, pi/4] (Moshier 1989, "Methods and Programs for Mathematical Functions",
§6.3), with the octant chosen by selects instead of branches. Their error is within about one
unit in the last place of the library's for |x| < 1e8 (``tests/test_lanes.py``): round-off.
"""

import numpy as np

from ..jit import kernel

FOUR_OVER_PI = 1.27323954473516268615
DP1 = 7.85398125648498535156e-1  # pi/4 split into three parts, each exact in few bits
DP2 = 3.77489470793079817668e-8
DP3 = 2.69515142907905952645e-15
S0, S1, S2, S3, S4, S5 = (
    1.58962301576546568060e-10,
    -2.50507477628578072866e-8,
    2.75573136213857245213e-6,
    -1.98412698295895385996e-4,
    8.33333333332211858878e-3,
    -1.66666666666666307295e-1,
)
C0, C1, C2, C3, C4, C5 = (
    -1.13585365213876817300e-11,
    2.08757008419747316778e-9,
    -2.75573141792967388112e-7,
    2.48015872888517045348e-5,
    -1.38888888888730564116e-3,
    4.16666666666665929218e-2,
)


@kernel(inline="always")
def sincos(x):
    """(sin x, cos x), branch-free: reduce |x| to z in [-pi/4, pi/4] and octant j, then the
    sine and cosine polynomials of z, swapped and signed by j."""
    a = abs(x)
    y = np.floor(a * FOUR_OVER_PI)
    j = np.int64(y)
    odd = j & 1
    j = j + odd
    y = y + odd
    j = j & 7
    z = ((a - y * DP1) - y * DP2) - y * DP3
    zz = z * z
    ps = z + z * zz * (((((S0 * zz + S1) * zz + S2) * zz + S3) * zz + S4) * zz + S5)
    pc = 1.0 - 0.5 * zz + zz * zz * (((((C0 * zz + C1) * zz + C2) * zz + C3) * zz + C4) * zz + C5)
    swap = (j == 1) | (j == 2) | (j == 5) | (j == 6)
    s = pc if swap else ps
    c = ps if swap else pc
    s = -s if (j > 3) != (x < 0.0) else s
    c = -c if (j == 2) | (j == 3) | (j == 4) | (j == 5) else c
    return s, c
