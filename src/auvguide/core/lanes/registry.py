"""The lane kernels, one registry per stage that has them, keyed like the stages' registries
by the settings record's type (core/registry.py).

A stage entry runs in the lanes when its record type has an entry here: the batch runner looks
its plant and law up by ``for_dtype`` and runs every other stage through the scalar stage
kernels, lane by lane. Nothing is chosen by a name.

    plant:  step(b, added, diagonal)         one RK4 step of block b (block.Block)
            pack(b, lane, record)            the plant record into block b's rows
    law:    step(b, lane_count, dt_c)        one control sample of every lane of b
            pack(b, lane, record, model)     the law's and its model's records into b's rows
"""

from numba.extending import overload

from ..registry import Registry, kernel_of

LANE_PLANTS = Registry("lane plant", roles=("step", "pack"))
"""Plant models with a lane kernel, by the plant entry's name and record type."""

LANE_LAWS = Registry("lane law", roles=("step", "pack"))
"""Control laws with a lane kernel, by the law entry's name and record type."""


def lanes_plant_step(plant, b, added, diagonal):
    """One RK4 step of block b by the lane kernel of the plant record's type."""


@overload(lanes_plant_step, inline="always")
def _lanes_plant_step(plant, b, added, diagonal):
    step = kernel_of(LANE_PLANTS, plant, "step")
    return lambda plant, b, added, diagonal: step(b, added, diagonal)
