"""The lane kernels, one registry per stage that has them, keyed like the stages' registries
by the settings record's type (core/registry.py).

A stage entry runs in the lanes when its record type has an entry here: the batch runner looks
its plant and law up by ``for_dtype`` and runs every other stage through the scalar stage
kernels, lane by lane. Nothing is chosen by a name.

    plant:  step(b, added, diagonal)         one RK4 step of block b (block.Block)
            pack(b, lane, record)            the plant record into block b's rows
    law:    step(b, dt_c, added, diagonal)   one control sample of every lane of b
            pack(b, lane, record, model)     the law's and its model's records into b's rows
            reset(b, lane)                   a waypoint was released (the integral restarts)

Traits: ``flags(record[, model]) -> tuple``, what one batch must share (the model's
``has_added_mass`` and ``diagonal_damping``); a law's ``ready(record, model)``, whether this
record runs in lanes (else the law runs through its scalar kernel, lane by lane).
"""

from numba.extending import overload

from ..registry import Registry, kernel_of

LANE_PLANTS = Registry("lane plant", roles=("step", "pack"))
"""Plant models with a lane kernel, by the plant entry's name and record type."""

LANE_LAWS = Registry("lane law", roles=("step", "pack", "reset"))
"""Control laws with a lane kernel, by the law entry's name and record type."""


def lanes_plant_step(plant, b, added, diagonal):
    """One RK4 step of block b by the lane kernel of the plant record's type."""


@overload(lanes_plant_step, inline="always")
def _lanes_plant_step(plant, b, added, diagonal):
    step = kernel_of(LANE_PLANTS, plant, "step")
    return lambda plant, b, added, diagonal: step(b, added, diagonal)


def lanes_law_step(c, b, dt_c, added, diagonal):
    """One control sample of block b by the lane kernel of the law record's type."""


@overload(lanes_law_step, inline="always")
def _lanes_law_step(c, b, dt_c, added, diagonal):
    step = kernel_of(LANE_LAWS, c, "step")
    return lambda c, b, dt_c, added, diagonal: step(b, dt_c, added, diagonal)


def lanes_law_reset(c, b, lane):
    """Lane ``lane`` of block b released a waypoint (the law's lane reset)."""


@overload(lanes_law_reset, inline="always")
def _lanes_law_reset(c, b, lane):
    reset = kernel_of(LANE_LAWS, c, "reset")
    return lambda c, b, lane: reset(b, lane)
