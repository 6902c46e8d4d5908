"""The numba cache: one folder per state of the core sources, so an edit or an upgrade
rebuilds instead of loading stale machine code."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from auvguide.core import jit


def test_cache_folder_changes_with_any_core_source(tmp_path, monkeypatch):
    core = Path(jit.__file__).parent
    copy = tmp_path / "core"
    shutil.copytree(core, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(jit, "__file__", str(copy / "jit.py"))
    before = jit._cache_dir()
    assert before == jit._cache_dir()  # stable while nothing changes
    assert before == jit.CACHE_DIR  # and equal to the real sources' folder
    current = copy / "environment" / "current.py"  # a file in a subpackage, inlined into the loop
    current.write_text(current.read_text() + "\n# edited\n")
    assert jit._cache_dir() != before


@pytest.mark.slow
def test_cache_lands_under_numba_cache_dir(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    code = (
        "from auvguide.core import rotation_matrix; rotation_matrix(0.1, 0.2, 0.3); "
        "from auvguide.core.jit import CACHE_DIR; print(CACHE_DIR)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True
    ).stdout.strip()
    assert Path(out).parent == tmp_path and Path(out).name.startswith("kernels-")
    assert list(Path(out).rglob("*.nbi")), "no cache index written"
