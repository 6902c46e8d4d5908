"""The path-following guidance modes: 3-D adaptive line of sight (alos) and plain LOS (los).

One implementation under two names (plain LOS is ALOS with zero adaptation gains): ALOS
(``alos``) runs along the legs and gives the PATH task's reference (``control.tasks``). A leg
switches when the vehicle is inside the circle of acceptance around its waypoint or has passed
the leg's end; the waypoint is *hit* at that step only if the vehicle came within the circle of
acceptance of it while it was active (its closest approach), so a run that passes a waypoint
far off, or diverges, does not count it as hit.
"""

import numpy as np

from ..jit import kernel
from ..records import make_record
from ..registry import Entry
from . import alos
from .stage import MODES
from .waypoints import switch_to_leg

PathFollowingSettings = np.dtype(alos.FIELDS + [("surge_speed", "f8")])
"""ALOS's fields (``alos.FIELDS``) and the desired surge speed of path following (m/s)."""

PathFollowingState = np.dtype([("filter", "f8", (alos.GSTATE_SIZE,)), ("out", "f8", (alos.OUT_SIZE,))])
"""ALOS's state (``alos_init``, ``alos_step``: the active leg and the crab-angle estimates) and
the output of its last step."""

COLUMNS = ["x_e_m", "y_e_m", "z_e_m", "alpha_c_hat_rad", "beta_c_hat_rad"]
"""The recorded columns: the along-, cross- and vertical-track errors of the active leg and the
crab-angle estimates (the vertical one alpha_hat, the horizontal one beta_hat)."""
assert (alos.Y_E, alos.Z_E, alos.ALPHA_HAT_OUT, alos.BETA_HAT_OUT) == tuple(alos.X_E + k for k in range(1, 5))


@kernel(inline="always")
def _init(g, gstate, x0, waypoints):
    alos.alos_init(g, gstate.filter, x0, waypoints)


@kernel(inline="always")
def _waypoints(g, gstate, waypoints, x, t, dt, ws, active, hit_time, closest):
    """ALOS over one step; waypoints it switches past are released now (and hit if the vehicle
    came within the circle of acceptance). Returns the largest distance to a waypoint released
    at this step (-1.0: none)."""
    out = gstate.out
    alos.alos_step(g, gstate.filter, waypoints, x, dt, ws, out)
    return switch_to_leg(int(out[alos.LEG]), g.alos_switch_radius, x, waypoints, t, active, hit_time, closest)


@kernel(inline="always")
def _reference(g, gstate, waypoints, x, t, dt_c, active, ref):
    alos.alos_path_reference_into(gstate.out, g.surge_speed, ref)


@kernel(inline="always")
def _columns_into(g, gstate, row):
    for j in range(row.shape[0]):
        row[j] = gstate.out[alos.X_E + j]


def _make_state(g):
    return np.zeros(1, PathFollowingState).view(np.recarray)[0]


def _builder(adaptive):
    def build(spec, context):
        r = spec.reference
        adaptation = r.adaptation_gain if adaptive else (0.0, 0.0)
        return make_record(
            PathFollowingSettings,
            alos_delta_h=r.look_ahead_m[0],
            alos_delta_v=r.look_ahead_m[1],
            alos_gamma_h=adaptation[0],
            alos_gamma_v=adaptation[1],
            alos_max_crab=np.deg2rad(r.max_crab_deg),
            alos_switch_radius=r.switch_radius_m,
            surge_speed=r.surge_speed_m_s,
        )

    return build


KERNELS = {"init": _init, "waypoints": _waypoints, "reference": _reference, "columns_into": _columns_into}
USES = ("reference.surge_speed_m_s", "reference.look_ahead_m", "reference.switch_radius_m")
COMMON = dict(
    dtype=PathFollowingSettings,
    kernels=KERNELS,
    make_state=_make_state,
    columns=lambda g: list(COLUMNS),
    traits={"task": "path", "hit_radius": lambda spec: spec.reference.switch_radius_m},
)

MODES.register(
    Entry(
        name="alos",
        summary="3-D adaptive line of sight along the legs (Fossen & Aguiar 2024), crab angles estimated",
        build=_builder(True),
        uses=USES + ("reference.adaptation_gain", "reference.max_crab_deg"),
        **COMMON,
    ),
    builtin=True,
)
MODES.register(
    Entry(
        name="los",
        summary="3-D line of sight along the legs, no adaptation (ALOS with zero gains)",
        build=_builder(False),
        uses=USES,
        **COMMON,
    ),
    builtin=True,
)
