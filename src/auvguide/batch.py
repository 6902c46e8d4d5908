"""Many mission variants across all cores, keeping summaries, not time series.

A variant is a mission with some of its file's fields overridden, named by
dotted paths into the mission file (:mod:`auvguide.missions.paths`): ``{"current.seed": 7,
"controller.mass_scale": 1.2, "initial_state.position_m": [1, 0, 0]}``. Each variant is
validated like a mission file. The kernel releases the GIL, so a thread pool runs one
variant per core with no copies and no pickling; results equal single runs exactly. Missions
whose stages have lane kernels run eight to a block in SIMD lanes (``batch_lanes``,
docs/scale.md), equal to single runs to round-off.
"""

import os
from concurrent.futures import ThreadPoolExecutor, as_completed

from .batch_lanes import run_batch_parts
from .missions import build_mission, load_mission, paths
from .sim import allocate, make_result, run_kernel


def variant(mission, overrides, name=None):
    """The mission with the given dotted-path overrides, validated as a mission file.

    Parameters
    ----------
    mission : Mission or str
        A Mission, a built-in mission's name or a mission file.
    overrides : dict
        Dotted mission-file paths to values (``missions/paths.py``).
    name : str, optional
        The variant's name (default: the mission's).
    """
    mission = load_mission(mission) if not hasattr(mission, "spec") else mission
    overrides = dict(overrides)
    if name is not None:
        overrides["name"] = name
    source = f"{mission.path} (variant {overrides})"
    return build_mission(paths.apply(mission.spec, overrides, source), mission.path)


def run_one(mission):
    """Run a mission without recording its time series; a Result with empty series."""
    rec, out = allocate(mission, record=False)
    status, steps, n = run_kernel(mission, rec, out, record=False)
    return make_result(mission, status, steps, n, rec, out)


class Runs(list):
    """The Results of a batch, in the order of its missions."""

    def to_dataframe(self, fields=()):
        """One row per run: the run's metrics (Result.metrics) and, per dotted path, the mission's value.

        Parameters
        ----------
        fields : sequence of str
            Mission-file paths whose values become columns.

        fields are mission-file paths as in variants and campaigns, e.g.
        ``"gains.natural_frequency_rad_s[0]"`` or ``"current.seed"``.
        """
        import pandas as pd

        rows = []
        for result in self:
            row = result.row()
            row.update({path: paths.get(result.settings, path) for path in fields})
            rows.append(row)
        return pd.DataFrame(rows, index=pd.RangeIndex(len(rows), name="run"))


def run_batch(missions, workers=None, progress=None):
    """Run every mission on worker threads; the Results (no time series) in the missions' order.

    Parameters
    ----------
    missions : iterable of Mission
        The missions to run.
    workers : int, optional
        Threads (default: all cores).
    progress : callable, optional
        ``progress(done, total)``, called after each run.
    """
    missions = list(missions)
    workers = workers or os.cpu_count() or 1
    results = Runs([None] * len(missions))
    report = None if progress is None else (lambda done, total: progress(done, len(missions)))
    lanes, scalar = run_batch_parts(missions, workers, report)  # in SIMD lanes where they can (batch_lanes.py)
    for i, result in lanes.items():
        results[i] = result
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_one, missions[i]): i for i in scalar}
        for done, future in enumerate(as_completed(futures), start=len(lanes) + 1):
            results[futures[future]] = future.result()
            if progress is not None:
                progress(done, len(missions))
    return results
