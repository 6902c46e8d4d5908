"""``auvguide bench``: a versioned suite (vehicles x missions x conditions x seeds), one score table.

See docs/benchmark.md.
"""

from .scores import score_rows
from .suite import Suite, load_suite

__all__ = ["Suite", "load_suite", "score_rows"]
