"""``auvguide bench`` (src/auvguide/bench/, docs/benchmark.md): the same table with 1 and 2 workers,
a user's own law (registered by a plugin) in the suite beside a tuned entry, and a version that
changes with anything the suite runs.

The suites with the plugin run in a subprocess of the command line: a law registered in this
process would stay registered for the tests that follow (the registries have no removal)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from auvguide.bench import load_suite
from auvguide.errors import InputError

pytestmark = [pytest.mark.dask]

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SHORT = {"waypoints_m": [[0.0, 0.0, 0.0], [10.0, 10.0, -10.0]], "simulation.time_limit_s": 90.0}


def small(tmp_path, **changes):
    data = {
        "name": "small",
        "version": 1,
        "seed": 11,
        "seeds": 2,
        "plugins": [str(EXAMPLES / "backstepping.py")],
        "conditions": {"exact": {}, "damping+20": {"controller.damping_scale": 1.2}},
        "vehicles": {"paper": {"missions": {"case1-current": SHORT}, "entries": ["ct", "backstepping"]}},
        "entries": {
            "backstepping": {
                "label": "backstepping (user's law)",
                "overrides": {
                    "controller.law": "backstepping",
                    "gains": None,
                    "backstepping": {"k1_per_s": [0.5] * 6, "k2_per_s": [1.0] * 6},
                },
            }
        },
        "scores": ["rms_cross_track_m", "max_cross_track_m"],
    }
    data.update(changes)
    path = tmp_path / "suite.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def bench(path, out, workers):
    command = [str(Path(sys.executable).parent / "auvguide"), "bench", str(path), "--out", str(out)]
    done = subprocess.run([*command, "--workers", str(workers), "--no-figures"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done


def plugin_free(tmp_path, **changes):
    """The small suite without the plugin: the tuned computed-torque entry alone."""
    vehicles = {"paper": {"missions": {"case1-current": SHORT}, "entries": ["ct"]}}
    return small(tmp_path, **{"plugins": [], "entries": {}, "vehicles": vehicles, **changes})


def test_identical_tables_with_one_and_two_workers_and_the_users_law_runs(tmp_path):
    path = small(tmp_path)
    bench(path, tmp_path / "one", 1)
    bench(path, tmp_path / "two", 2)
    for name in ("scores.csv", "scores.md"):
        assert (tmp_path / "one" / name).read_text() == (tmp_path / "two" / name).read_text()
    table = (tmp_path / "one" / "scores.md").read_text()
    assert "backstepping (user's law)" in table and "computed torque" in table
    data = json.loads((tmp_path / "one" / "scores.json").read_text())
    assert data["suite_version"] == json.loads((tmp_path / "two" / "scores.json").read_text())["suite_version"]
    assert data["suite_version"].startswith("1+") and f"`{data['suite_version']}`" in table
    assert data["auvguide_version"] and data["machine"]
    rows = data["scores"]
    assert len(rows) == 2 * 2  # entries x conditions
    assert all(r["runs"] == 2 for r in rows)
    assert any(r["rms_cross_track_m_mean"] is not None for r in rows)
    assert (tmp_path / "one" / "report.md").exists()


def test_a_changed_suite_changes_the_version(tmp_path):
    first = load_suite(plugin_free(tmp_path)).version
    assert load_suite(plugin_free(tmp_path)).version == first  # the same content, the same version
    assert load_suite(plugin_free(tmp_path, seeds=3)).version != first
    assert load_suite(plugin_free(tmp_path, conditions={"exact": {}})).version != first
    assert load_suite(plugin_free(tmp_path, version=2)).version.startswith("2+")


def test_an_unknown_entry_is_one_line(tmp_path):
    path = plugin_free(tmp_path, vehicles={"paper": {"missions": {"case1-current": SHORT}, "entries": ["nope"]}})
    with pytest.raises(InputError, match="vehicles.paper.entries"):
        load_suite(path)
