"""State estimation (docs/model.md §10.6): the aided INS (``ins_ekf``) and its offline driver
kernel (``offline``)."""

from . import ins_entry  # noqa: F401  (register the built-in estimator)
from .stage import ESTIMATORS

__all__ = ["ESTIMATORS"]
