"""The ``ocean`` current model in the current registry (``stage.CURRENTS``): the uniform current
of ``current`` plus a depth profile (``current_profile``), a gridded field (``current_field``)
and a linear sea (``waves``), each optional (docs/ocean.md; kernels: ``ocean``).

A gridded field is read from a file, which ``core`` does not do: ``auvguide.ocean`` installs the
two functions of ``FIELD_FILES`` when it is imported (the mission schema imports it):
``prepare(spec, context) -> (path, origin, start)`` reads and checks the field against the
mission before the run (an InputError otherwise), ``load(path, origin, start)`` gives the
(t, z, north, east, velocity) arrays of a run's state.
"""

import math

from ...errors import InputError
from ..registry import Entry
from . import still_water, uniform  # noqa: F401  (registered before this model: the listed order)
from .ocean import KERNELS, OceanSettings, make_ocean_state
from .ocean_record import ocean_record
from .ocean_section import CurrentField, CurrentProfile, Waves
from .section import Current
from .stage import CURRENTS

FIELD_FILES = {}
"""``prepare`` and ``load`` of gridded fields (module docstring), installed by ``auvguide.ocean``."""

__all__ = ["FIELD_FILES", "ENTRY"]


def _build(spec, context):
    path, origin, start = "", None, math.nan
    if spec.current_field is not None:
        if "prepare" not in FIELD_FILES:
            raise InputError(context.path, "current_field", "reading a gridded field needs auvguide.ocean")
        path, origin, start = FIELD_FILES["prepare"](spec, context)
    return ocean_record(spec.current, spec.current_profile, spec.waves, path, origin, start)


def _make_state(env):
    if not env.gridded:
        return make_ocean_state()
    path = bytes(env.grid_path).rstrip(b"\0").decode()
    origin = None if math.isnan(env.grid_origin[0]) else (float(env.grid_origin[0]), float(env.grid_origin[1]))
    return make_ocean_state(FIELD_FILES["load"](path, origin, float(env.grid_start)))


ENTRY = CURRENTS.register(
    Entry(
        name="ocean",
        summary="a current varying in depth, space and time (profile, NetCDF field) plus waves",
        dtype=OceanSettings,
        kernels=KERNELS,
        build=_build,
        uses=("current.*", "current_profile.*", "current_field.*", "waves.*"),
        sections={"current": Current, "current_profile": CurrentProfile, "current_field": CurrentField, "waves": Waves},
        make_state=_make_state,
        traits={"sampled": True},  # seen at each RK4 stage, not held over the step (current_seen.py)
    ),
    builtin=True,
)
