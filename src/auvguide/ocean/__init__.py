"""The ocean as files give it: gridded currents read from NetCDF/CF files (``netcdf``), the
``ocean`` current model's registry entry (``entry``), and a sample field (``sample``).
docs/ocean.md. The kernels are ``core.environment``'s; reading is here, outside ``core``."""

from . import entry  # noqa: F401  (installs the gridded fields' reading)
