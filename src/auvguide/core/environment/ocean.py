"""The ocean current model: a current that varies in depth, space and time, plus waves (docs/ocean.md).

    v_c(p, t) = v_uniform(t) + v_profile(z) + v_grid(t, p) + v_waves(p, t)

v_uniform is the Gauss-Markov (or constant) current of ``current`` (advanced once per step and
held within it, §5), v_profile a depth profile (``profile``), v_grid an interpolated field
(``grid``, its arrays in the model's state, read from a file outside ``core``), v_waves the
particle velocity of a linear sea (``waves``). Every part but the first varies along the path,
so the plant samples the sum at each RK4 stage, with its time derivative and gradient (the
``at_stage`` kernel, which ``stage._current_of_stage`` hands the plant; ``current_seen``,
docs/model.md §2.2); the law and the record see the current at the vehicle at the start of
each step (the ``sample`` kernel, ``stage.environment_sample``).
"""

from collections import namedtuple

import numpy as np

from ..jit import kernel
from .current import CurrentSettings, advance_current, current_velocity_into, init_current, step_coefficients_into
from .grid import add_grid
from .profile import MAX_TABLE, add_profile
from .waves import MAX_WAVES, add_waves

PATH_BYTES = 1024  # the grid file's path, utf-8, zero-padded (read outside core)

W = ("f8", (MAX_WAVES,))
OceanSettings = np.dtype(
    [
        ("uniform", CurrentSettings),
        ("profile", "i8"),
        ("reference_speed", "f8"),
        ("profile_direction", "f8"),
        ("reference_depth", "f8"),
        ("water_depth", "f8"),
        ("exponent", "f8"),
        ("roughness", "f8"),
        ("n_table", "i8"),
        ("table_depth", "f8", (MAX_TABLE,)),
        ("table_velocity", "f8", (MAX_TABLE, 3)),
        ("gridded", "?"),
        ("grid_path", "u1", (PATH_BYTES,)),
        ("grid_origin", "f8", (2,)),
        ("grid_start", "f8"),
        ("n_waves", "i8"),
        ("wave_depth", "f8"),
        ("wave_amplitude", *W),
        ("wave_omega", *W),
        ("wave_k", *W),
        ("wave_cos", *W),
        ("wave_sin", *W),
        ("wave_phase", *W),
        ("wave_e2", *W),
        ("wave_inv", *W),
    ]
)
"""SI and radians throughout. uniform: the uniform part's settings (``current``); profile: its
code (``profile``), reference speed (m/s) and direction beta (rad, toward), reference depth and
water depth (m), power-law exponent alpha, roughness z_0 (m), the table (depths m, NED velocity
m/s); gridded: a grid in the state, read from grid_path with the mission origin (lat, lon deg;
NaN: a grid in metres) and start time (s since 1970; NaN: the file's first time); the sea's
components (``waves``): amplitude a, w, k, cos mu, sin mu, phase, e^(-2 k d), 1 / (1 - e^(-2 k d))."""

OceanRecord = np.dtype(
    [
        ("value", "f8", (3,)),
        ("phi", "f8", (3,)),
        ("std", "f8", (3,)),
        ("uniform_v", "f8", (3,)),
        ("seen", "f8", (5, 3)),
        ("at", "f8", (5, 3)),
        ("elevation", "f8"),
    ]
)
"""The uniform part's state (``uniform.CurrentState``) and its velocity in {n}; the sampled
current at the latest RK4 stage (seen) and at the vehicle at the step's start (at); the surface
elevation above the vehicle (m, up)."""

OceanState = namedtuple("OceanState", ["record", "t", "z", "north", "east", "velocity"])
OceanState.__doc__ = """The model's state for one run: an OceanRecord and the grid (axes t (s), z (m,
down), north, east (m); velocity (n_t, n_z, n_north, n_east, 3), NED m/s, flattened in C order),
one node of zeros when there is none."""

__all__ = ["OceanSettings", "OceanState", "make_ocean_state", "ocean_into"]


def make_ocean_state(grid=None):
    """A fresh OceanState; grid: (t, z, north, east, velocity) arrays, or None for no grid."""
    record = np.zeros(1, OceanRecord).view(np.recarray)[0]
    if grid is None:
        one = np.zeros(1)
        grid = (one, one.copy(), one.copy(), one.copy(), np.zeros((1, 1, 1, 1, 3)))
    t, z, north, east, velocity = (np.ascontiguousarray(a, dtype=float) for a in grid)
    if velocity.shape != (t.size, z.size, north.size, east.size, 3):
        raise ValueError(f"velocity of shape {velocity.shape} on axes of {t.size, z.size, north.size, east.size}")
    return OceanState(record, t, z, north, east, velocity.reshape(-1))


@kernel(inline="always")
def ocean_into(env, estate, pn, pe, pd, t, out):
    """out (5, 3) = the current at (pn, pe, pd) (NED, m) and time t: [v_c; dv_c/dt; G] (module
    docstring); returns the surface elevation above (pn, pe) (m, up)."""
    r = estate.record
    for i in range(5):
        for j in range(3):
            out[i, j] = 0.0
    for j in range(3):
        out[0, j] = r.uniform_v[j]
    if env.profile != 0:
        add_profile(env, pd, out)
    if env.gridded:
        add_grid(estate.t, estate.z, estate.north, estate.east, estate.velocity, pn, pe, pd, t, out)
    eta = 0.0
    if env.n_waves > 0:
        eta = add_waves(env, pn, pe, pd, t, out)
    return eta


@kernel(inline="always")
def _init(env, estate, dt, v_c):
    r = estate.record
    init_current(env.uniform, r.value)
    step_coefficients_into(env.uniform, dt, r.phi, r.std)
    current_velocity_into(r.value, r.uniform_v)
    for i in range(3):
        v_c[i] = r.uniform_v[i]


@kernel(inline="always")
def _step(env, estate, rng, t, v_c):
    r = estate.record
    advance_current(env.uniform, r.value, r.phi, r.std, rng, t)
    current_velocity_into(r.value, r.uniform_v)


@kernel(inline="always")
def _sample(env, estate, x, t, v_c):
    r = estate.record
    r.elevation = ocean_into(env, estate, x[0], x[1], x[2], t, r.at)
    for i in range(3):
        v_c[i] = r.at[0, i]


@kernel()
def _at_stage(env, estate, t, x):
    seen = estate.record.seen
    ocean_into(env, estate, x[0], x[1], x[2], t, seen)
    return seen


KERNELS = {"init": _init, "step": _step, "sample": _sample, "at_stage": _at_stage}
"""The model's kernels in the current stage's calling shape (``stage``)."""
