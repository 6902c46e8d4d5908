"""The docs run: docs/tutorial.md (its Python blocks, in order, in one namespace, in a fresh
folder) and the README's Python API lines."""

import re
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

TUTORIAL = Path(__file__).resolve().parent.parent / "docs" / "tutorial.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


@pytest.mark.slow
def test_tutorial_runs(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    blocks = BLOCK.findall(TUTORIAL.read_text())
    assert len(blocks) >= 8
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "tutorial"}
    for k, code in enumerate(blocks, start=1):
        exec(compile(code, f"{TUTORIAL.name}, python block {k}", "exec"), namespace)
    plt.close("all")
    assert (tmp_path / "tutorial-run" / "report.html").is_file()
    assert (tmp_path / "tutorial-run" / "dive.gif").is_file()
    assert namespace["result"].ok


def test_readme_api_lines_run(tmp_path, monkeypatch):
    readme = (TUTORIAL.parent.parent / "README.md").read_text()
    first = BLOCK.findall(readme[readme.index("## Python API") :])[0]
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(first, "README.md, Python API", "exec"), namespace)
    assert (tmp_path / "out" / "report.html").is_file() and namespace["r"].ok
