"""The mission file's ``navigation`` section: what guidance and control see (docs/navigation.md).

``mode: truth`` (the default, and the section left out): they read the true state. ``mode:
estimate``: they read the estimate of the chosen estimator, fed by the chosen sensor model's
samples of the truth; ``suite`` names a sensor-suite preset (``sensors/suites/``), ``sensors``
overrides its presets one by one (a preset name or file, or ``off``).
"""

from typing import Literal, Optional

from pydantic import Field

from ..fields import NonNegativeFloat, PositiveFloat, Strict, Vec3

AIDS = ("depth", "heading", "dvl", "gnss", "usbl")  # the filter's aids, in its order


class SensorChoice(Strict):
    """One preset per sensor (a built-in name or a file path; ``off``: none), over the suite's."""

    imu: Optional[str] = None
    dvl: Optional[str] = None
    depth: Optional[str] = None
    heading: Optional[str] = None
    usbl: Optional[str] = None
    gnss: Optional[str] = None


class FilterSection(Strict):
    """The estimator's settings: its initial standard deviations, the USBL outlier gate (a NIS
    threshold; 0: none), the longest time between covariance steps, the water current's initial
    std and random walk (estimated with a water-tracking DVL only), and the aids it uses."""

    initial_position_sigma_m: tuple[NonNegativeFloat, NonNegativeFloat, NonNegativeFloat] = (0.1, 0.1, 0.1)
    initial_velocity_sigma_m_s: tuple[NonNegativeFloat, NonNegativeFloat, NonNegativeFloat] = (0.02, 0.02, 0.02)
    initial_attitude_sigma_deg: tuple[NonNegativeFloat, NonNegativeFloat, NonNegativeFloat] = (0.5, 0.5, 2.0)
    usbl_gate: NonNegativeFloat = 16.27
    covariance_period_s: PositiveFloat = 0.1
    current_sigma_m_s: NonNegativeFloat = 0.5  # the water current's initial std (water track only)
    current_walk_m_s_sqrt_s: NonNegativeFloat = 1e-3  # its random walk
    aids: tuple[Literal[AIDS], ...] = AIDS


class NavigationSection(Strict):
    """What guidance and control read (``mode``), and, on the estimate, the sensors and the filter.

    seabed_depth_m: the constant seabed depth (m, positive down, whatever the file's frame) the
    DVL's altitude is taken from; usbl_transceiver_m: the USBL transceiver's position (m, in
    the file's frame, as the waypoints); seed: the sensors' noise (apart from the current's)."""

    mode: Literal["truth", "estimate"] = "truth"
    sensor_model: str = "suite"
    estimator: str = "ins_ekf"
    suite: Optional[str] = None
    sensors: SensorChoice = SensorChoice()
    seabed_depth_m: float = Field(1000.0, strict=True, allow_inf_nan=False)
    usbl_transceiver_m: Vec3 = (0.0, 0.0, 0.0)
    seed: int = Field(0, strict=True, ge=0, le=2**63 - 1)
    filter: FilterSection = FilterSection()
