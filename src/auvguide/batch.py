"""Many mission variants across all cores, keeping summaries (and, asked, time series).

A variant is a mission with some of its file's fields overridden, named by
dotted paths into the mission file (:mod:`auvguide.missions.paths`): ``{"current.seed": 7,
"controller.mass_scale": 1.2, "initial_state.position_m": [1, 0, 0]}``. Each variant is
validated like a mission file. The kernel releases the GIL, so a thread pool runs one
variant per core with no copies and no pickling; results equal single runs exactly. Missions
whose stages have lane kernels run eight to a block in SIMD lanes (``batch_lanes``,
docs/scale.md), equal to single runs to round-off; a batch that keeps time series runs every
mission on its own.

``run_batch(..., record=True)`` keeps each run's time series as its mission records it
(``simulation.record_every``), ``record="every N"`` every N-th plant step instead; the
memory this holds is bounded before anything runs (:func:`series_bytes`, ``max_memory_mb``).
"""

import os
import re
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

import numpy as np

from .batch_lanes import run_batch_parts
from .errors import InputError
from .missions import build_mission, load_mission, paths
from .sim import allocate, make_result, run_kernel

SERIES_FIELDS = ("t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active", "actuators", "guidance")
MAX_MEMORY_MB = 1024.0
"""Default bound on the time series a recording batch keeps (MB)."""
_EVERY = re.compile(r"^\s*every\s+(\d+)\s*$")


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


def recording_period(record, source="run_batch"):
    """The plant steps between recorded samples that record asks for: 0 (False: no series), None
    (True: the mission's own ``simulation.record_every``) or N ("every N")."""
    if record is False or record is None:
        return 0
    if record is True:
        return None
    match = _EVERY.match(record) if isinstance(record, str) else None
    if match is None or int(match[1]) < 1:
        raise InputError(source, "record", f'True, False or "every N" (N >= 1 plant steps), got {record!r}')
    return int(match[1])


def recorded(mission, every):
    """The mission as it runs in a batch recording every `every` steps (None: as it is)."""
    return mission if every is None else variant(mission, {"simulation.record_every": every})


def series_bytes(mission):
    """Upper bound on the bytes of a run's time series: every sample the time limit allows
    (``n_steps_max // record_every + 2``) of every recorded column (8 bytes each)."""
    columns = 1 + 12 + 6 * 4 + 3 + 1 + len(mission.actuator_columns) + len(mission.guidance_columns)
    return (mission.loop.n_steps_max // mission.loop.record_every + 2) * columns * 8


def run_one(mission, record=False):
    """Run a mission; a Result with its time series (record=True) or with empty series.

    Parameters
    ----------
    mission : Mission
        The mission.
    record : bool
        Keep the time series, as the mission records them (trimmed to the samples taken).
    """
    start = time.perf_counter()
    rec, out = allocate(mission, record=record)
    status, steps, n = run_kernel(mission, rec, out, record=record)
    result = make_result(mission, status, steps, n, rec, out, time.perf_counter() - start)
    if record:  # the record was sized for the time limit: keep only the samples taken
        for name in SERIES_FIELDS:
            setattr(result, name, np.array(getattr(result, name)))
    return result


class Runs(list):
    """The Results of a batch, in the order of its missions; runs are numbered from 1 in its tables
    (``runs[k - 1]`` is run k, as Python lists count from 0); runs re-run from a campaign keep
    the campaign's run ids instead (``ids``; :func:`auvguide.reruns.rerun_campaign`)."""

    ids = None  # the runs' numbers in the tables, when they are not 1 .. n

    def run_numbers(self):
        """The runs' numbers in the tables: ``ids``, or 1 .. n."""
        return list(self.ids) if self.ids is not None else list(range(1, len(self) + 1))

    def to_dataframe(self, fields=()):
        """One row per run: the run's metrics (Result.metrics) and, per dotted path, the mission's value.

        Parameters
        ----------
        fields : sequence of str
            Mission-file paths whose values become columns.

        fields are mission-file paths as in variants and campaigns, e.g.
        ``"gains.natural_frequency_rad_s[1]"`` or ``"current.seed"``. The index ``run``
        numbers the runs from 1; ``status`` is the status code, ``status_label`` its sentence.
        """
        import pandas as pd

        rows = []
        for result in self:
            row = result.row()
            row["wall_time_s"] = result.wall_time_s
            row.update({path: paths.get(result.settings, path) for path in fields})
            rows.append(row)
        return pd.DataFrame(rows, index=pd.Index(self.run_numbers(), name="run"))

    def timeseries(self, angles="rad"):
        """Every run's time series in one long table: columns ``run`` (from 1), ``mission``,
        ``t_s`` and the CSV's columns (a column a run lacks is NaN there), for overlaying
        (``df.groupby("run")``, seaborn's ``hue="run"``).

        Parameters
        ----------
        angles : {"rad", "deg"}
            As :meth:`Result.to_dataframe`.
        """
        import pandas as pd

        frames = []
        for k, result in zip(self.run_numbers(), self):
            result.require_series("timeseries")
            frame = result.to_dataframe(angles=angles).reset_index()
            frame.insert(0, "mission", result.mission)
            frame.insert(0, "run", k)
            frames.append(frame)
        if not frames:
            return pd.DataFrame(columns=["run", "mission", "t_s"])
        return pd.concat(frames, ignore_index=True)

    def plot(self, labels=None):
        """The runs' trajectories overlaid (plan view, depth and distance to the active waypoint
        over time), a matplotlib Figure (:func:`auvguide.plots.overlay.overlay_figure`).

        Parameters
        ----------
        labels : sequence of str, optional
            One legend entry a run (default: ``run k: mission``).
        """
        from .plots.overlay import overlay_figure

        for result in self:
            result.require_series("plot")
        if labels is None:
            labels = [f"run {k}: {r.mission}" for k, r in zip(self.run_numbers(), self)]
        return overlay_figure(self, labels)

    def __repr__(self):
        ok = sum(r.ok for r in self)
        return f"<Runs: {len(self)} runs, {ok} successful; .to_dataframe(), .timeseries(), .plot()>"

    def _repr_html_(self):
        return f"<p>{len(self)} runs, {sum(r.ok for r in self)} successful</p>" + self.to_dataframe()._repr_html_()


def run_batch(missions, workers=None, progress=None, record=False, max_memory_mb=MAX_MEMORY_MB):
    """Run every mission on worker threads; the Results in the missions' order.

    Parameters
    ----------
    missions : iterable of Mission
        The missions to run.
    workers : int, optional
        Threads (default: all cores).
    progress : callable, optional
        ``progress(done, total)``, called after each run.
    record : bool or str
        False (default): summaries and metrics only, no time series. True: each run's time
        series as its mission records it (``simulation.record_every``). ``"every N"``: a
        sample every N plant steps (and the last).
    max_memory_mb : float
        Bound on the time series kept (record): the batch is refused before it runs when
        every run's series at its time limit (:func:`series_bytes`) would exceed it.

    A run's wall time (``wall_time_s``) is the time its own kernel call took.
    """
    every = recording_period(record)
    missions = list(missions)
    if every != 0:
        missions = [recorded(m, every) for m in missions]
        need = sum(series_bytes(m) for m in missions) / 1e6
        if need > max_memory_mb:
            raise InputError(
                "run_batch",
                "record",
                f"keeping {len(missions)} runs' time series needs up to {need:,.0f} MB, more than "
                f'max_memory_mb = {max_memory_mb:,.0f}: record "every N" with a larger N, run fewer '
                "variants, or raise max_memory_mb",
            )
    workers = workers or os.cpu_count() or 1
    results = Runs([None] * len(missions))
    report = None if progress is None else (lambda done, total: progress(done, len(missions)))
    # in SIMD lanes where they can (batch_lanes.py); the lanes keep no time series
    lanes, scalar = run_batch_parts(missions, workers, report) if every == 0 else ({}, range(len(missions)))
    for i, result in lanes.items():
        results[i] = result
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_one, missions[i], every != 0): i for i in scalar}
        for done, future in enumerate(as_completed(futures), start=len(lanes) + 1):
            results[futures[future]] = future.result()
            if progress is not None:
                progress(done, len(missions))
    return results
