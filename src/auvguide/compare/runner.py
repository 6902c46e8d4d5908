"""Running a comparison: every cell is a campaign (:mod:`auvguide.campaign`) on one Dask cluster.

The cells run one after another on the same cluster (an embedded ``LocalCluster``, or the
scheduler given), each into its own SQLite database under ``<out>/runs/<entry>/<mission>/
<setting>/``, with the campaign machinery's guarantees: a row is a pure function of the
cell and the seed (whatever the workers or chunks), each chunk is committed as it finishes,
and ``resume`` computes only what is missing.
"""

import time
from dataclasses import dataclass, field
from pathlib import Path

from ..campaign.runner import dask_client, run_campaign, scratch_folder
from ..campaign.store import check_target, db_path, load_rows


@dataclass
class ComparisonOutcome:
    folder: str
    total: int
    computed: int = 0
    elapsed_s: float = 0.0
    cluster: str = ""
    interrupted: bool = False
    failures: list = field(default_factory=list)  # (cell key, error text)


def cell_folder(folder, cell):
    return Path(folder).joinpath(*cell.folder_parts)


def check_targets(comparison, folder, resume):
    """InputError if any cell's database belongs to another campaign, or holds runs without resume.
    Creates nothing."""
    for cell in comparison.cells:
        check_target(cell.campaign, cell_folder(folder, cell), resume)


def run_comparison(comparison, folder, resume=False, scheduler=None, workers=None, progress=None, on_start=None):
    """Run every cell of comparison into folder; progress(stored runs, total runs) after each cell."""
    start = time.perf_counter()
    check_targets(comparison, folder, resume)
    outcome = ComparisonOutcome(str(folder), comparison.runs)
    with dask_client(scheduler, workers, scratch=scratch_folder(folder)) as (client, description):
        outcome.cluster = description
        address = scheduler or client.scheduler.address
        if on_start is not None:
            on_start(description, len(client.scheduler_info().get("workers", {})))
        stored = 0
        for cell in comparison.cells:
            done = run_campaign(
                cell.campaign, cell_folder(folder, cell), resume=resume, scheduler=address, client=client
            )
            outcome.computed += done.computed
            outcome.failures.extend((cell.key, text) for _, _, text in done.failures)
            stored += done.stored
            if progress is not None:
                progress(stored, outcome.total)
            if done.interrupted or done.lost_scheduler:
                outcome.interrupted = True
                break
    outcome.elapsed_s = time.perf_counter() - start
    return outcome


def cell_rows(comparison, folder):
    """{cell key: stored rows (by seed)} of the cells that have a database."""
    out = {}
    for cell in comparison.cells:
        db = db_path(cell_folder(folder, cell))
        if db.exists():
            out[cell.key] = load_rows(db)[0]
    return out
