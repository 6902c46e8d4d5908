"""The mission-file sections of the ocean current model (``current.model: ocean``, docs/ocean.md).

``current_profile`` (a depth profile), ``current_field`` (a gridded field read from a NetCDF
file) and ``waves`` (a sea from a spectrum); each is optional, and the ``current`` section's
speed, direction and vertical angle processes add their uniform (constant or Gauss-Markov)
current on top. Units in the names; angles in degrees.
"""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ...fields import FiniteFloat, NonNegativeFloat, PositiveFloat, Strict, Vec3
from .profile import MAX_TABLE
from .waves import MAX_WAVES

__all__ = ["CurrentProfile", "CurrentField", "Waves"]


class CurrentProfile(Strict):
    """A horizontal current varying with depth (``profile``): shape power_law or log_layer
    scales speed_m_s (the speed at reference_depth_m, toward direction_deg) by the height above
    a seabed at water_depth_m; shape table gives NED velocities velocity_m_s at depths_m."""

    shape: Literal["power_law", "log_layer", "table"]
    speed_m_s: FiniteFloat = 0.0
    direction_deg: FiniteFloat = 0.0
    reference_depth_m: NonNegativeFloat = 0.0
    water_depth_m: PositiveFloat = 50.0
    exponent: PositiveFloat = 7.0
    roughness_m: PositiveFloat = 0.01
    depths_m: tuple[FiniteFloat, ...] = Field(default=(), max_length=MAX_TABLE)
    velocity_m_s: tuple[Vec3, ...] = Field(default=(), max_length=MAX_TABLE)

    @model_validator(mode="after")
    def _consistent(self):
        if self.shape == "table":
            if len(self.depths_m) < 1 or len(self.depths_m) != len(self.velocity_m_s):
                raise ValueError("a table needs depths_m and as many velocity_m_s rows (NED, m/s)")
            if any(b <= a for a, b in zip(self.depths_m, self.depths_m[1:])):
                raise ValueError(f"depths_m must increase, got {list(self.depths_m)}")
        else:
            if self.depths_m or self.velocity_m_s:
                raise ValueError(f"depths_m and velocity_m_s belong to shape: table, not {self.shape}")
            height = self.water_depth_m - self.reference_depth_m
            if height <= 0.0:
                raise ValueError("reference_depth_m must lie above the seabed (less than water_depth_m)")
            if self.shape == "log_layer" and self.roughness_m >= height:
                raise ValueError("roughness_m must be below the reference depth's height above the seabed")
        return self


class CurrentField(Strict):
    """A gridded current read from a NetCDF (CF) file: eastward/northward (and upward, if
    present) sea-water velocity on time x depth x two horizontal axes, either in metres
    (north, east about the mission's origin) or in latitude/longitude around origin_deg.

    file: relative to the mission file; origin_deg: [latitude, longitude] of the mission's NED
    origin (needed for a latitude/longitude grid); start_time: the run's t = 0 in the file's
    time (ISO 8601; default the file's first time)."""

    file: str
    origin_deg: tuple[FiniteFloat, FiniteFloat] | None = None
    start_time: str | None = None


class Waves(Strict):
    """A linear sea (``waves``): spectrum jonswap or pierson_moskowitz of significant_height_m
    and peak_period_s (peak_enhancement: JONSWAP's gamma), travelling toward direction_deg;
    spreading 0 is long-crested, s > 0 a cos^(2s) short-crested sea; components of seeded
    frequency, direction and phase; water_depth_m (absent: deep water)."""

    spectrum: Literal["jonswap", "pierson_moskowitz"] = "jonswap"
    significant_height_m: PositiveFloat
    peak_period_s: PositiveFloat
    peak_enhancement: Annotated[float, Field(strict=True, ge=1.0, le=10.0)] = 3.3
    direction_deg: FiniteFloat = 0.0
    spreading: Annotated[float, Field(strict=True, ge=0.0, le=50.0)] = 0.0
    components: Annotated[int, Field(strict=True, ge=1, le=MAX_WAVES)] = 100
    water_depth_m: PositiveFloat | None = None
    seed: Annotated[int, Field(strict=True, ge=0, le=2**63 - 1)] = 0

    @model_validator(mode="after")
    def _gamma_of_jonswap(self):
        if self.spectrum == "pierson_moskowitz" and self.peak_enhancement != 3.3:
            raise ValueError("peak_enhancement is JONSWAP's; it has no effect with spectrum: pierson_moskowitz")
        return self
