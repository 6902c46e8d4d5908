"""Running a campaign on Dask: chunks of runs as tasks, each finished chunk committed at once.

Default: an embedded ``distributed.LocalCluster`` with one single-threaded worker
process per core. With ``scheduler="tcp://HOST:PORT"``: an existing cluster (its
workers need the same auvguide installed). A task is a chunk of run ids; the worker
rebuilds the campaign from plain data (cached per process), draws each run's
parameters (:mod:`.sampling`, a pure function of the seed and the run id), runs the
chunk with :func:`auvguide.batch.run_batch` (eight runs to a block in SIMD lanes when the
stages allow it) and returns plain rows. The main process writes
each chunk to SQLite in one transaction as it finishes (``as_completed``), so an
interruption loses at most the chunks in flight; ``resume`` computes only the run
ids that are missing. Chunking and the number of workers change nothing in the rows.
"""

import json
import logging
import math
import os
import socket
import time
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..batch import run_batch, run_one, variant
from ..batch_lanes import WIDTH as LANE_WIDTH
from ..errors import InputError
from ..signals import interrupts
from .sampling import draw
from .spec import campaign_from_payload
from .store import FIXED, Store, check_target, count_below, db_path

MAX_CHUNK = 64  # eight blocks of lanes (batch_lanes.py)


# ------------------------------------------------------------------------------ worker side

_CACHE = {}


def _cached_campaign(payload):
    campaign = _CACHE.get(payload["digest"])
    if campaign is None:
        _CACHE.clear()
        campaign = _CACHE[payload["digest"]] = campaign_from_payload(payload)
    return campaign


def _finite(x):
    """A number for the database: None for a missing or non-finite value."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _column(value):
    """A drawn value as an SQLite column value: numbers and strings as is, vectors as JSON."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (int, float, str)) or value is None:
        return value
    return json.dumps(value)


def result_row(d, result, param_keys):
    """The database row of run d (a sampling.Draw) from its Result."""
    hit = result.hit_time
    row = {
        "run_id": d.run_id,
        "current_seed": d.current_seed,
        "grid_index": d.grid_index,
        "overrides": json.dumps(d.overrides, sort_keys=True),
        "samples": json.dumps(d.samples, sort_keys=True),
        "success": int(result.ok),
        "status": result.message,
        "waypoints_hit": int(np.isfinite(hit).sum()),
        "final_time_s": float(result.final_time),
        **{name: _finite(value) for name, value in result.metrics.items()},
        "steps": int(result.steps),
        "hit_times_s": json.dumps([_finite(t) for t in hit]),
        "closest_m": json.dumps([_finite(c) for c in result.closest]),
        "error": None,
    }
    row.update({k: _column(d.samples[k]) for k in param_keys})
    return row


def invalid_row(d, error, param_keys):
    """The row of a run whose drawn mission is not valid (e.g. a normal draw out of a field's range)."""
    row = dict.fromkeys(FIXED)
    row.update(
        {
            "run_id": d.run_id,
            "current_seed": d.current_seed,
            "grid_index": d.grid_index,
            "overrides": json.dumps(d.overrides, sort_keys=True),
            "samples": json.dumps(d.samples, sort_keys=True),
            "success": 0,
            "status": "invalid variant",
            "error": f"{error.field}: {error.problem}",
        }
    )
    row.update({k: _column(d.samples[k]) for k in param_keys})
    return row


def run_row(campaign, run_id):
    """Draw, build and run one run of the campaign; its database row."""
    d = draw(campaign, run_id)
    keys = list(campaign.spec.parameters)
    try:
        mission = variant(campaign.base, d.overrides)
    except InputError as err:
        return invalid_row(d, err, keys)
    return result_row(d, run_one(mission), keys)


def chunk_rows(campaign, run_ids):
    """The rows of run_ids: drawn and built one by one, run together by ``run_batch`` on one
    thread (in SIMD lanes when the stages allow it, docs/scale.md); the same rows as run_row's."""
    keys = list(campaign.spec.parameters)
    rows, draws, missions, places = [None] * len(run_ids), [], [], []
    for place, run_id in enumerate(run_ids):
        d = draw(campaign, int(run_id))
        try:
            missions.append(variant(campaign.base, d.overrides))
        except InputError as err:
            rows[place] = invalid_row(d, err, keys)
            continue
        draws.append(d)
        places.append(place)
    for place, d, result in zip(places, draws, run_batch(missions, workers=1), strict=True):
        rows[place] = result_row(d, result, keys)
    return rows


def run_chunk(payload, run_ids):
    """A Dask task: the rows of run_ids (plain dicts), the worker's name and the wall time."""
    start = time.perf_counter()
    campaign = _cached_campaign(payload)
    rows = chunk_rows(campaign, run_ids)
    return {"rows": rows, "worker": f"{socket.gethostname()}:{os.getpid()}", "wall_time_s": time.perf_counter() - start}


# ------------------------------------------------------------------------------ main process


@dataclass
class Outcome:
    """What a call of run_campaign did."""

    folder: str
    db: str
    total: int
    stored_before: int
    computed: int = 0
    workers: int = 0
    cluster: str = ""
    elapsed_s: float = 0.0
    interrupted: bool = False
    lost_scheduler: bool = False
    failures: list = field(default_factory=list)  # (first run id, last run id, error text) per failed chunk

    @property
    def stored(self):
        return self.stored_before + self.computed

    @property
    def complete(self):
        return self.stored >= self.total


SCHEDULER_SCHEMES = ("tcp", "tls")
CONNECT_TIMEOUT_S = 5.0  # to open a TCP connection to a scheduler; a Dask handshake then gets 10 s


def check_cluster(scheduler, workers):
    """The command line's cluster options, checked in a few seconds before anything is loaded:
    --workers sizes the embedded local cluster only, and a --scheduler must answer
    (:func:`check_scheduler`). InputError in one line otherwise."""
    if scheduler and workers:
        raise InputError(
            "--workers",
            "",
            "sets the size of the embedded local cluster; with --scheduler the cluster's own workers are used",
        )
    if scheduler:
        check_scheduler(scheduler)


def check_scheduler(address):
    """address, if it is ``tcp://HOST:PORT`` (or ``tls://``) and something listens there; else
    InputError in one line, within CONNECT_TIMEOUT_S (no Dask client is made for that)."""
    from urllib.parse import urlsplit

    text = str(address)
    expected = "expected tcp://HOST:PORT (a running Dask scheduler's address)"
    try:
        parts = urlsplit(text)
        host, port = parts.hostname, parts.port
    except ValueError as err:  # a port that is no number, or out of range
        raise InputError("--scheduler", text, f"{expected}: {err}") from None
    if parts.scheme not in SCHEDULER_SCHEMES or not host or port is None or parts.path not in ("", "/"):
        raise InputError("--scheduler", text, expected)
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S) as probe:
            # a Dask server speaks first (its handshake), so silence means something else listens there
            # (where the client would wait for that handshake without a time limit)
            if parts.scheme == "tcp" and not probe.recv(1):
                raise InputError("--scheduler", text, "the server there closed the connection: not a Dask scheduler")
    except TimeoutError:
        raise InputError(
            "--scheduler", text, f"no Dask scheduler answers there within {CONNECT_TIMEOUT_S:g} s"
        ) from None
    except OSError as err:
        problem = err.strerror or str(err) or type(err).__name__
        raise InputError("--scheduler", text, f"cannot connect to the Dask scheduler ({problem})") from None
    return text


@contextmanager
def dask_client(scheduler=None, workers=None, scratch=None):
    """A distributed.Client: on an embedded LocalCluster, or connected to scheduler.

    scratch: the folder for the local workers' spill and lock files (Dask's "temporary-directory",
    else $TMPDIR/dask-scratch-space); it is removed when the cluster is closed.

    Starting and stopping happen with Ctrl-C and SIGTERM held (:func:`auvguide.signals.interrupts`):
    one arriving then is delivered once the cluster is up, or once it is closed, so a cluster
    is never left half started or half stopped. The cluster's log messages are silenced
    while it is in use: what matters (a failed chunk, a lost scheduler) reaches the caller
    through the futures, in one line, not as the client's tracebacks."""
    import dask
    from distributed import Client, LocalCluster

    with _quiet_logs():
        if scheduler:
            check_scheduler(scheduler)
            with interrupts("hold"), dask.config.set({"distributed.comm.timeouts.connect": "10s"}):
                try:
                    client = Client(scheduler, timeout="10s")
                except (OSError, TimeoutError, ValueError) as err:
                    raise InputError(
                        "--scheduler", scheduler, f"cannot connect to the Dask scheduler ({' '.join(str(err).split())})"
                    ) from None
            try:
                yield client, f"Dask scheduler {scheduler}"
            finally:
                with interrupts("hold"):
                    client.close()
            return
        n = workers or os.cpu_count() or 1
        cluster = client = None
        settings = {"distributed.worker.multiprocessing-method": "forkserver"}
        if scratch is not None:
            settings["temporary-directory"] = str(scratch)
        # worker processes are forked from one server process that ignores SIGINT (see _forkserver)
        with dask.config.set(settings), _scratch(scratch):
            try:
                with interrupts("hold"):
                    _forkserver()
                    # dashboard_address ":0": the scheduler's HTTP server (and the dashboard, with bokeh) on a
                    # free port, so that two campaigns (or another cluster on 8787) do not collide
                    cluster = LocalCluster(
                        n_workers=n,
                        threads_per_worker=1,
                        processes=True,
                        dashboard_address=":0",
                        silence_logs=logging.ERROR,
                        local_directory=None if scratch is None else str(scratch),
                    )
                    client = Client(cluster)
                yield client, "local Dask cluster"
            finally:
                with interrupts("hold"):
                    _shutdown(client, cluster)


@contextmanager
def _scratch(folder):
    """folder created for the block (with the parents it needs) and removed after it, with those
    parents if they are left empty."""
    if folder is None:
        yield
        return
    import shutil

    folder = Path(folder)
    created = []
    for parent in [folder, *folder.parents]:
        if parent.exists():
            break
        created.append(parent)
    folder.mkdir(parents=True, exist_ok=True)
    try:
        yield
    finally:
        shutil.rmtree(folder, ignore_errors=True)
        for parent in created[1:]:
            try:
                parent.rmdir()  # only if empty: the results written meanwhile stay
            except OSError:
                break


@contextmanager
def _quiet_logs():
    """Every distributed logger at CRITICAL in this process (and the local workers), then as before;
    tornado's too: an interrupt inside one of distributed's synchronous calls makes its cancel
    callback fail (a NameError in distributed.utils.sync) and tornado log that traceback, while
    the interrupt itself is handled and reported in one line."""
    names = ["distributed", "tornado", "tornado.application"] + [
        n for n in logging.root.manager.loggerDict if n.startswith("distributed.")
    ]
    levels = {n: logging.getLogger(n).level for n in names}
    for n in names:
        logging.getLogger(n).setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for n, level in levels.items():
            logging.getLogger(n).setLevel(level)


def _forkserver():
    """Start multiprocessing's fork server with SIGINT ignored. Every worker process (and any the
    nannies restart) is forked from it and inherits that: a Ctrl-C in the terminal, which reaches
    the whole process group, is the main process's to handle (it stops the cluster in order),
    not every worker's to die of with a traceback. The signal is ignored here only around the
    server's fork and exec (a disposition the new process keeps), not while the rest of the
    start runs, so a Ctrl-C meanwhile is held, not lost."""
    from multiprocessing import forkserver, util

    from distributed.utils import get_mp_context

    get_mp_context()  # sets the fork server's preloaded modules (distributed)
    spawn = util.spawnv_passfds

    def spawn_ignoring_sigint(path, args, passfds):
        with interrupts("ignore"):
            return spawn(path, args, passfds)

    util.spawnv_passfds = spawn_ignoring_sigint
    try:
        forkserver.ensure_running()
    finally:
        util.spawnv_passfds = spawn


WORKER_STOP_S = 0.5  # a local worker still running a chunk then is terminated (its rows are not wanted)


def _shutdown(client, cluster):
    """An orderly shutdown: workers' heartbeats racing the closing scheduler log errors that
    mean nothing here (task failures reach us through their futures).

    The local workers are closed first, each given WORKER_STOP_S to finish what it runs before
    its process is terminated: after an interrupt, a chunk in flight would otherwise hold the
    shutdown for as long as the chunk takes (its rows are discarded anyway; at the end of a
    campaign no chunk runs and the workers stop at once)."""
    try:
        if client is not None:
            try:
                client.run(_quiet_worker_logs, on_error="ignore")
            except Exception:
                pass
            client.close(timeout=10)
    finally:
        if cluster is not None:
            for nanny in list(getattr(cluster, "workers", {}).values()):
                try:
                    cluster.sync(nanny.close, timeout=WORKER_STOP_S)
                except Exception:
                    pass
            cluster.close(timeout=10)


def _quiet_worker_logs():
    logging.getLogger("distributed").setLevel(logging.CRITICAL)


def _worker_count(client, wait_s=60.0):
    """Number of workers; with an existing cluster, wait a while for at least one."""
    deadline = time.monotonic() + wait_s
    while True:
        n = len(client.scheduler_info().get("workers", {}))
        if n or time.monotonic() > deadline:
            return n
        time.sleep(0.5)


def kernel_digest():
    """The kernel cache's digest of this installation (the tail of ``core.jit.CACHE_DIR``: core's
    sources, numba's and Python's versions)."""
    from ..core.jit import CACHE_DIR

    return Path(CACHE_DIR).name


def _check_workers(client):
    """Every worker must have auvguide of this version and the same kernels (the kernel cache's
    digest), else results could differ: one InputError line when they do not."""
    from .._version import __version__

    def info():  # runs on each worker
        from auvguide._version import __version__ as worker_version
        from auvguide.campaign.runner import kernel_digest as worker_digest

        return worker_version, worker_digest()

    try:
        found = client.run(info)
    except Exception as err:
        raise InputError("--scheduler", "", f"the Dask workers cannot import auvguide ({err})") from None
    versions = {value[0] if isinstance(value, (tuple, list)) else value for value in found.values()}
    other = {v for v in versions if v != __version__}
    if other:
        raise InputError(
            "--scheduler",
            "",
            f"the Dask workers run auvguide {', '.join(sorted(other))}, "
            f"this process {__version__}: install the same version everywhere",
        )
    digests = {value[1] for value in found.values() if isinstance(value, (tuple, list))}
    mine = kernel_digest()
    if digests - {mine}:
        raise InputError(
            "--scheduler",
            "",
            f"the Dask workers' kernels ({', '.join(sorted(digests - {mine}))}) differ from this "
            f"process's ({mine}): the same auvguide {__version__} but other sources, numba or Python; "
            "install the same everywhere",
        )


def chunk_size_for(campaign, missing, workers, chunk_size=None):
    if chunk_size or campaign.spec.chunk_size:
        return chunk_size or campaign.spec.chunk_size
    size = max(1, min(MAX_CHUNK, math.ceil(missing / (max(workers, 1) * 8))))
    return size if size < LANE_WIDTH else LANE_WIDTH * math.ceil(size / LANE_WIDTH)  # whole blocks of lanes


def scratch_folder(folder):
    """The local Dask workers' scratch space of a campaign or comparison in folder."""
    return Path(folder) / ".dask-scratch"


def run_campaign(
    campaign,
    folder,
    resume=False,
    scheduler=None,
    workers=None,
    chunk_size=None,
    progress=None,
    on_start=None,
    client=None,
):
    """Run (or continue, with resume) campaign into folder/campaign.sqlite.

    client: a connected ``distributed.Client`` to run on (a comparison passes one to all its
    cells); by default one is made for the call (``dask_client(scheduler, workers)``).

    progress(stored, total) is called after each committed chunk (and once at the start);
    on_start(description, n_workers) once the cluster is up. Ctrl-C (KeyboardInterrupt)
    stops it cleanly: committed chunks stay, the Outcome says interrupted. Chunks are
    submitted a few per worker at a time, from the missing run ids as they are needed:
    no list of every run id (or of every task) is ever built."""
    start = time.perf_counter()
    meta = check_target(campaign, folder, resume)  # before anything is created or started
    total = campaign.runs
    if meta is not None and count_below(db_path(folder), total) == total:
        store = Store.open(campaign, folder, resume=resume)  # records the run count
        store.close()
        outcome = Outcome(str(folder), str(store.path), total, total, elapsed_s=time.perf_counter() - start)
        if progress is not None:
            progress(total, total)
        return outcome
    given = nullcontext((client, "the cluster already in use"))
    with (
        given if client is not None else dask_client(scheduler, workers, scratch=scratch_folder(folder)) as (
            client,
            description,
        )
    ):
        n_workers = _worker_count(client)
        if scheduler:
            _check_workers(client)
        store = Store.open(campaign, folder, resume=resume)
        try:
            done = store.done_ids(below=total)
            outcome = Outcome(str(folder), str(store.path), total, done.size, workers=n_workers, cluster=description)
            if on_start is not None:
                on_start(description, n_workers)
            if progress is not None:
                progress(outcome.stored, total)
            size = chunk_size_for(campaign, total - done.size, n_workers, chunk_size)
            chunks = _chunks(_missing(done, total), size)
            _consume(client, campaign.payload(), chunks, max(8, 4 * n_workers), store, outcome, progress)
        finally:
            store.close()
    outcome.elapsed_s = time.perf_counter() - start
    return outcome


def _missing(done, total):
    """The run ids below total that are not in done (a sorted array), in increasing order."""
    k = 0
    for i in range(total):
        if k < done.size and done[k] == i:
            k += 1
        else:
            yield i


def _chunks(ids, size):
    chunk = []
    for i in ids:
        chunk.append(i)
        if len(chunk) == size:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


def _consume(client, payload, chunks, window, store, outcome, progress):
    """Keep `window` chunks in flight; commit each as it finishes, submit the next."""
    from distributed import as_completed

    pending = {}
    running = as_completed()

    def submit_next():
        ids = next(chunks, None)
        if ids is not None:
            future = client.submit(run_chunk, payload, ids, pure=False)
            pending[future] = ids
            running.add(future)

    try:
        for _ in range(window):
            submit_next()
        for future in running:
            ids = pending.pop(future)
            try:
                out = future.result()
            except Exception as err:
                if client.status != "running":  # the scheduler is gone: nothing more will finish
                    outcome.lost_scheduler = True
                    break
                outcome.failures.append((ids[0], ids[-1], f"{type(err).__name__}: {err}"))
                submit_next()
                continue
            finally:
                future.release()
            outcome.computed += store.insert(out["rows"], out["worker"], out["wall_time_s"])
            if progress is not None:
                progress(outcome.stored, outcome.total)
            submit_next()
    except KeyboardInterrupt:
        outcome.interrupted = True
    finally:
        if not outcome.lost_scheduler:  # (cancelling needs the scheduler)
            for future in pending:
                future.cancel()
