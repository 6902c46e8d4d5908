"""Stored campaign runs re-run with their time series, as a batch (:class:`auvguide.batch.Runs`).

    runs = auvguide.rerun_campaign("results/case1-robustness", [3, 17])
    runs.timeseries(); runs.plot()       # long format and overlay, the campaign's run ids kept

A comparison's cells are campaigns too: pass a cell's folder.
"""

import json
from pathlib import Path

from ..batch import run_batch, variant
from ..missions import build_mission
from ..missions.schema import validate_mission
from .store import load_row


def stored_mission(db, run_id):
    """(Mission, row, default run folder) of one stored run: the base mission and the run's overrides."""
    row, meta = load_row(db, run_id)
    payload = json.loads(meta["payload"])
    base = build_mission(validate_mission(payload["base"], payload["base_path"]), payload["base_path"])
    mission = variant(base, json.loads(row["overrides"]), name=f"{meta['name']}-run{int(run_id)}")
    db = Path(db)
    folder = (db if db.is_dir() else db.parent) / f"run-{int(run_id)}"
    return mission, row, folder


def rerun_campaign(db, run_ids, record=True, workers=None):
    """Stored runs of a campaign (or of one comparison cell) re-run with their time series: the
    same runs, bit for bit, as the database's rows (``auvguide run --from-campaign``).

    Parameters
    ----------
    db : str or Path
        The campaign database (``campaign.sqlite``) or its folder.
    run_ids : sequence of int
        The runs, by the ids the database and its report use.
    record : bool or str
        As :func:`auvguide.batch.run_batch` (default True).
    workers : int, optional
        Threads (default: all cores).

    Returns
    -------
    Runs
        The Results, numbered in their tables by run_ids.
    """
    run_ids = [int(i) for i in run_ids]
    runs = run_batch([stored_mission(db, i)[0] for i in run_ids], workers=workers, record=record)
    runs.ids = run_ids
    return runs
