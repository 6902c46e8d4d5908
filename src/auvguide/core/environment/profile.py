"""Depth profiles of a horizontal current (docs/ocean.md): the speed at depth z (down, m) of a
current toward beta, for a seabed at depth H (h = H - z, the height above it):

- power law (tidal streams; Soulsby 1997): U(z) = U_ref (h / h_ref)^(1/alpha), alpha = 7 typical;
- logarithmic bottom layer (law of the wall): U(z) = U_ref ln(h / z_0) / ln(h_ref / z_0), zero
  for h <= z_0 (z_0 the bed roughness length);
- tabulated: v_c (NED) at given depths, linear between them, held beyond the first and last.

h_ref = H - z_ref, the height of the depth where U = U_ref. Above the surface (z < 0) the
surface value is held; below the seabed the current is zero. The velocity gradient is
d v_c / d z_down = -dU/dh [cos beta, sin beta, 0].
"""

import numpy as np

from ..jit import kernel

NO_PROFILE = 0
POWER_LAW = 1
LOG_LAYER = 2
TABLE = 3
MAX_TABLE = 32  # depths of a tabulated profile


@kernel(inline="always")
def _add_table(env, pd, out):
    n = env.n_table
    z = env.table_depth
    if n == 1 or pd <= z[0]:
        i, j, w, dw = 0, 0, 0.0, 0.0
    elif pd >= z[n - 1]:
        i, j, w, dw = n - 1, n - 1, 0.0, 0.0
    else:
        i = 0
        while z[i + 1] < pd:
            i += 1
        j = i + 1
        dw = 1.0 / (z[j] - z[i])
        w = (pd - z[i]) * dw
    for k in range(3):
        a, b = env.table_velocity[i, k], env.table_velocity[j, k]
        out[0, k] += a + w * (b - a)
        out[2 + k, 2] += dw * (b - a)


@kernel(inline="always")
def add_profile(env, pd, out):
    """out (5, 3) += the profile's current at depth pd (m, down) and its depth derivative."""
    if env.profile == TABLE:
        _add_table(env, pd, out)
        return
    h = env.water_depth - max(pd, 0.0)
    h_ref = env.water_depth - env.reference_depth
    surface = pd < 0.0
    f, df = 0.0, 0.0
    if h > 0.0:
        if env.profile == POWER_LAW:
            f = (h / h_ref) ** (1.0 / env.exponent)
            df = f / (env.exponent * h)
        elif env.profile == LOG_LAYER and h > env.roughness:
            scale = 1.0 / np.log(h_ref / env.roughness)
            f = np.log(h / env.roughness) * scale
            df = scale / h
    if surface:
        df = 0.0
    u = env.reference_speed
    c, s = np.cos(env.profile_direction), np.sin(env.profile_direction)
    out[0, 0] += u * f * c
    out[0, 1] += u * f * s
    out[2, 2] -= u * df * c
    out[3, 2] -= u * df * s
