"""Batches in SIMD lanes: many missions per kernel call, eight vehicles per block (docs/scale.md).

A mission runs in the lanes when its plant's record type has a lane kernel (``core/lanes``:
``LANE_PLANTS``), its control is sampled (not continuous), its attitude is Euler and all its
stages ship with the package; the others run on the scalar path (``batch.run_one``). Missions
whose stage records have the same types, the same number of waypoints and control period and
the same plant flags share blocks; each keeps its own parameters, gains, current, generator
and stop time. Results equal the scalar runs' to round-off (``tests/test_lanes.py``).
"""

from __future__ import annotations

import os
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba.typed import List

from .core import metrics
from .core.actuators import CHANNELS_MAX
from .core.lanes import LANE_LAWS, LANE_PLANTS
from .core.lanes.block import WIDTH, make_blocks
from .core.lanes.loop import lane_dtype, run_block
from .core.loop import LoopState
from .core.metrics import Outcome
from .core.recording import empty_record
from .core.registry import RegistryError
from .core.workspace import Workspace
from .sim import make_result

STAGE_FIELDS = ("plant", "controller_model", "control", "guidance", "actuators", "environment", "metrics", "loop")
STATE_FIELDS = ("guidance", "control", "actuators", "environment")


def lane_plant(mission):
    """The lane entry of the mission's plant, or None when the mission runs on the scalar path."""
    s = mission.stages
    if not mission.builtin_stages or s.loop.continuous or s.plant.quaternion:
        return None
    if mission.entries.current.trait("sampled", False) or mission.navigation is not None:
        return None  # the lanes' RK4 holds the current over the step, and guidance reads the truth
    try:
        return LANE_PLANTS.for_dtype(s.plant.dtype)
    except RegistryError:
        return None


def lane_law(mission):
    """The lane entry of the mission's law when its record runs in lanes, else None (the law
    then runs through its scalar kernel, lane by lane)."""
    s = mission.stages
    try:
        entry = LANE_LAWS.for_dtype(s.control.dtype)
    except RegistryError:
        return None
    return entry if entry.trait("ready")(s.control, s.controller_model) else None


def _law_flags(mission):
    law = lane_law(mission)
    return None if law is None else law.trait("flags")(mission.stages.control, mission.stages.controller_model)


def _group_key(mission, entry):
    s, made = mission.stages, mission.make_states()
    types = tuple(getattr(s, name).dtype for name in STAGE_FIELDS)
    states = tuple(getattr(made, name).dtype for name in STATE_FIELDS)
    flags = entry.trait("flags")(s.plant)
    return entry.name, types, states, len(mission.waypoints), int(s.loop.control_every), flags, _law_flags(mission)


def _stack(records):
    """The records (one dtype) as a structured array, one element each."""
    out = np.empty(len(records), records[0].dtype)
    for i, record in enumerate(records):
        out[i] = record
    return out.view(np.recarray)


class _Group:
    """The arrays of one group of missions that share blocks."""

    def __init__(self, missions, entry):
        self.missions = missions
        self.flags = entry.trait("flags")(missions[0].stages.plant)
        law, law_flags = lane_law(missions[0]), _law_flags(missions[0])
        self.law_lanes = None if law is None else True
        self.law_flags = (None, None) if law_flags is None else law_flags
        n, n_wp = len(missions), len(missions[0].waypoints)
        self.settings = [_stack([getattr(m.stages, name) for m in missions]) for name in STAGE_FIELDS]
        states = [m.make_states() for m in missions]
        self.states = [_stack([getattr(st, name) for st in states]) for name in STATE_FIELDS]
        self.runs = np.zeros(n, lane_dtype(n_wp, metrics.N_RUN, metrics.N_LEG, CHANNELS_MAX)).view(np.recarray)
        for i, m in enumerate(missions):
            self.runs[i].x0[:] = m.x0
            self.runs[i].waypoints[:] = m.waypoints
        self.loop_states = np.zeros(n, LoopState).view(np.recarray)
        self.workspaces = np.zeros(n, Workspace).view(np.recarray)
        self.controller_workspaces = np.zeros(n, Workspace).view(np.recarray)
        self.rngs = List([np.random.default_rng(m.seed) for m in missions])
        self.blocks = make_blocks(n)
        for i, m in enumerate(missions):
            entry.kernels["pack"](self.blocks[i // WIDTH], i % WIDTH, m.stages.plant)
            if law is not None:
                law.kernels["pack"](self.blocks[i // WIDTH], i % WIDTH, m.stages.control, m.stages.controller_model)

    def run(self, block):
        i0 = block * WIDTH
        n_live = min(WIDTH, len(self.missions) - i0)
        run_block(
            self.blocks[block],
            i0,
            n_live,
            *self.settings,
            *self.states,
            self.runs,
            self.loop_states,
            self.workspaces,
            self.controller_workspaces,
            self.rngs,
            self.flags,
            self.law_flags,
            self.law_lanes,
        )

    def result(self, i):
        mission, r = self.missions[i], self.runs[i]
        out = Outcome(
            r.hit_time.copy(),
            r.closest.copy(),
            r.saturated_steps.copy(),
            r.actuator_saturated_steps.copy(),
            r.run.copy(),
            r.legs.copy(),
            r.progress.copy(),
            r.histogram.copy(),
            r.arrival.copy(),
        )
        rec = empty_record(0, len(mission.actuator_columns), len(mission.guidance_columns))
        return make_result(mission, int(r.status), int(r.steps), 0, rec, out)


def lane_groups(missions):
    """The indices of the missions that run in lanes, grouped by what they must share, and the
    indices of the others."""
    groups, scalar = defaultdict(list), []
    for i, mission in enumerate(missions):
        entry = lane_plant(mission)
        if entry is None:
            scalar.append(i)
        else:
            groups[_group_key(mission, entry)].append(i)
    return list(groups.values()), scalar


MIN_GROUP = WIDTH
"""The fewest missions of one group that run in lanes: a full block (fewer run on the scalar
path, where a batch equals its single runs to the last bit)."""


def split_lanes(missions):
    """(indices that run in lanes, indices that run on the scalar path): the missions of the
    lane groups with at least MIN_GROUP members, and the others."""
    groups, scalar = _split(missions)
    return sorted(i for g in groups for i in g), scalar


def _split(missions):
    groups, scalar = lane_groups(missions)
    kept = []
    for indices in groups:
        if len(indices) >= MIN_GROUP:
            kept.append(indices)
        else:
            scalar.extend(indices)
    return kept, sorted(scalar)


def run_batch_parts(missions, workers=None, progress=None):
    """The Results of the missions that run in lanes, by index, and the indices of the others
    (for ``batch.run_batch`` to run on the scalar path); missions are grouped once."""
    groups, scalar = _split(missions)
    results, _ = _run_groups(missions, groups, workers, progress)
    return {i: results[i] for g in groups for i in g}, scalar


def run_lanes(missions, workers=None, progress=None):
    """Run missions that all have lane kernels (``lane_plant``) in blocks; their Results in order.

    The same as ``run_lanes_with_states(...)[0]``.
    """
    return run_lanes_with_states(missions, workers, progress)[0]


def run_lanes_with_states(missions, workers=None, progress=None):
    """Run missions that all have lane kernels (``lane_plant``) in blocks: their Results and
    final states (n, 12), in order.

    Parameters
    ----------
    missions : sequence of Mission
        Missions that share one group's key or several.
    workers : int, optional
        Threads, each running whole blocks (default: all cores).
    progress : callable, optional
        ``progress(done, total)``, called as blocks finish (done counts missions).
    """
    missions = list(missions)
    groups, scalar = lane_groups(missions)
    if scalar:
        raise ValueError(f"missions {scalar} have no lane kernels (batch_lanes.lane_plant)")
    return _run_groups(missions, groups, workers, progress)


def _run_groups(missions, groups, workers, progress):
    workers = workers or os.cpu_count() or 1
    results = [None] * len(missions)
    final = np.empty((len(missions), 12))
    jobs = []
    for indices in groups:
        members = [missions[i] for i in indices]
        group = _Group(members, lane_plant(members[0]))
        jobs += [(group, indices, b) for b in range(len(group.blocks))]
    done = 0
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [(pool.submit(group.run, b), group, indices, b) for group, indices, b in jobs]
        for future, group, indices, b in futures:
            future.result()
            for j in range(b * WIDTH, min((b + 1) * WIDTH, len(indices))):
                results[indices[j]] = group.result(j)
                final[indices[j]] = group.loop_states[j].x
                done += 1
            if progress is not None:
                progress(done, len(missions))
    return results, final
