"""The HPC recipe (campaign/clusters.py): the job scripts dask-jobqueue generates for SLURM and
PBS, with one single-threaded worker per core."""

import importlib.util
import re

import pytest

from auvguide.campaign.clusters import hpc_cluster
from auvguide.errors import InputError

# not pytest.importorskip: importing dask_jobqueue outside hpc_cluster would set its SIGINT
# handler in this session (see the last test)
if importlib.util.find_spec("dask_jobqueue") is None:
    pytest.skip("no dask-jobqueue", allow_module_level=True)


@pytest.mark.parametrize("kind", ["slurm", "pbs"])
def test_the_job_script(kind):
    cluster = hpc_cluster(
        kind,
        cores=8,
        memory="16GB",
        walltime="02:00:00",
        queue="compute",
        account="auv",
        python="/opt/auvguide/bin/python",
        directives=("--exclusive",) if kind == "slurm" else ("-l place=scatter",),
        prologue=("module load python/3.11",),
    )
    try:
        script = cluster.job_script()
    finally:
        cluster.close()
    lines = script.splitlines()
    assert lines[0].startswith("#!")
    if kind == "slurm":
        for directive in ("#SBATCH -p compute", "#SBATCH -A auv", "#SBATCH --cpus-per-task=8", "#SBATCH -t 02:00:00"):
            assert directive in lines
        assert "#SBATCH --exclusive" in lines
    else:
        for directive in ("#PBS -q compute", "#PBS -A auv", "#PBS -l walltime=02:00:00"):
            assert directive in lines
        assert "#PBS -l place=scatter" in lines
        assert any(re.match(r"#PBS -l select=1:ncpus=8:mem=\d+GB", line) for line in lines)
    assert lines.index("module load python/3.11") < next(i for i, l in enumerate(lines) if "dask_worker" in l)
    worker = next(line for line in lines if "distributed.cli.dask_worker" in line)
    assert worker.startswith("/opt/auvguide/bin/python -m distributed.cli.dask_worker tcp://")
    assert "--nthreads 1" in worker and "--nworkers 8" in worker  # one single-threaded worker per core


def test_an_unknown_scheduler_is_one_line():
    with pytest.raises(InputError, match="expected one of slurm, pbs"):
        hpc_cluster("lsf", cores=1, memory="1GB", walltime="00:10:00")


def test_making_a_cluster_leaves_ctrl_c_to_auvguide():
    """dask-jobqueue's slurm module sets a SIGINT handler (sys.exit) when it is imported; making a
    cluster keeps this process's handler, so Ctrl-C still stops a campaign in order."""
    import signal
    import subprocess
    import sys

    script = (
        "import signal; from auvguide.campaign.clusters import hpc_cluster; "
        "before = signal.getsignal(signal.SIGINT); "
        "c = hpc_cluster('slurm', cores=1, memory='1GB', walltime='00:10:00'); c.close(); "
        "assert signal.getsignal(signal.SIGINT) is before, signal.getsignal(signal.SIGINT)"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # this session's, untouched
