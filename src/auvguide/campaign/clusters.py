"""HPC schedulers for campaigns: Dask workers as SLURM or PBS jobs, through dask-jobqueue
(docs/scale.md, "Clusters").

A job is one node's share: ``cores`` single-threaded worker processes (the kernels release the
GIL but a campaign chunk runs on one thread, so one process per core keeps every core busy),
``memory`` split among them. Start the cluster, scale it to some jobs, and give its scheduler's
address to ``auvguide campaign run --scheduler``; the workers are checked at connect (same
auvguide, same kernel-cache digest: ``runner._check_workers``).
"""

from __future__ import annotations

from ..errors import InputError

KINDS = ("slurm", "pbs")


def hpc_cluster(
    kind: str,
    cores: int,
    memory: str,
    walltime: str,
    queue: str | None = None,
    account: str | None = None,
    python: str | None = None,
    directives: tuple[str, ...] = (),
    prologue: tuple[str, ...] = (),
):
    """A dask-jobqueue cluster whose jobs run ``cores`` single-threaded workers each.

    Parameters
    ----------
    kind : str
        "slurm" or "pbs".
    cores : int
        Cores per job (worker processes per job).
    memory : str
        Memory per job ("16GB").
    walltime : str
        Wall time per job ("02:00:00").
    queue, account : str, optional
        The scheduler's partition / queue and account.
    python : str, optional
        The workers' Python (default: this one), where the same auvguide is installed.
    directives : tuple of str
        Further scheduler directives (``"--exclusive"``, ``"-l place=scatter"``).
    prologue : tuple of str
        Shell lines run before the workers start (``"module load python"``).
    """
    if kind not in KINDS:
        raise InputError("cluster", kind, f"expected one of {', '.join(KINDS)}")
    import signal

    handler = signal.getsignal(signal.SIGINT)
    try:
        import dask_jobqueue  # its slurm module sets a SIGINT handler (sys.exit) as it is imported
    except ImportError:
        raise InputError("cluster", kind, "needs dask-jobqueue: pip install 'auvguide[cluster]'") from None
    finally:  # Ctrl-C stays this process's to handle (auvguide.signals)
        if handler is not None and signal.getsignal(signal.SIGINT) is not handler:
            signal.signal(signal.SIGINT, handler)
    cls = dask_jobqueue.SLURMCluster if kind == "slurm" else dask_jobqueue.PBSCluster
    options = dict(
        cores=cores,
        processes=cores,
        memory=memory,
        walltime=walltime,
        queue=queue,
        account=account,
        job_extra_directives=list(directives),
        job_script_prologue=list(prologue),
    )
    if python is not None:
        options["python"] = python
    return cls(**options)
