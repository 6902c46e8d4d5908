"""Environment: the ocean current (docs/model.md §5, §9).

Every current model is one entry of ``CURRENTS`` (``environment.stage``); importing this
package registers the built-in ones: none (``still_water``), constant and gauss_markov (``uniform``),
ocean (``ocean_entry``: depth profiles, gridded fields and waves), in this order.
"""

from . import ocean_entry, still_water, uniform  # noqa: F401  (register the built-in models)
from .stage import CURRENTS

__all__ = ["CURRENTS"]
