"""``auvguide tune``: the gains of one entry chosen by Optuna on the campaign machinery (docs/benchmark.md)."""

from .spec import Tuning, load_tuning
from .study import TuningOutcome, run_tuning

__all__ = ["Tuning", "TuningOutcome", "load_tuning", "run_tuning"]
