"""The tuned entries (src/auvguide/compare/tuned/, docs/benchmark.md §4): each is the product of a
tuning file, and a comparison entry with ``tuned: true`` takes the gains of the mission's vehicle."""

from pathlib import Path

import pytest
import yaml

from auvguide.compare import load_comparison
from auvguide.errors import InputError
from auvguide.tune import load_tuning

COMPARE = Path(__file__).resolve().parents[1] / "src" / "auvguide" / "compare"
TUNED = sorted((COMPARE / "tuned").glob("*/*.yaml"))


def test_every_tuned_entry_has_its_tuning_file_and_the_common_budget():
    assert TUNED
    for path in TUNED:
        tuning = load_tuning(COMPARE / "tuning" / path.parent.name / path.name)
        data = yaml.safe_load(path.read_text())
        assert f"compare/tuning/{path.parent.name}/{path.name}" in data["tuning"]
        assert (tuning.spec.optimiser.trials, tuning.spec.seeds, len(tuning.spec.model_errors)) == (20, 3, 2)
        assert data["overrides"]["controller.law"] == tuning.spec.entry.overrides["controller.law"]


def test_a_tuned_comparison_entry_takes_the_missions_vehicles_gains():
    comparison = load_comparison("tuned")
    assert comparison.cells
    for cell in comparison.cells:
        vehicle = cell.campaign.base.spec.vehicle
        data = yaml.safe_load((COMPARE / "tuned" / vehicle / f"{cell.entry}.yaml").read_text())
        spec = cell.campaign.base.spec
        assert spec.controller.law == data["overrides"]["controller.law"]
        gains = data["overrides"].get("gains")
        if gains:
            assert list(spec.gains.natural_frequency_rad_s) == pytest.approx(gains["natural_frequency_rad_s"])
    vehicles = {(c.entry, c.campaign.base.spec.vehicle) for c in comparison.cells}
    assert ("mpc", "paper") not in vehicles  # no tuned MPC for the paper vehicle: no cell


def test_an_entry_needs_overrides_or_tuned(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(
        yaml.safe_dump({"name": "c", "seed": 1, "seeds": 1, "missions": {"case1": {}}, "entries": {"x": {}}})
    )
    with pytest.raises(InputError, match="overrides or tuned"):
        load_comparison(str(path))
