"""The mission file format (YAML), validated with pydantic. Units are in field names.

Numbers are strict: a string ("0.01") or a boolean (true) where a number belongs is an
error, not converted. The choices of each stage (``controller.law``, ``reference.mode``,
``actuators.model``, ``current.model``) are the names of the stage's registry, and the
sections the registered implementations bring (``gains``, ``sliding_mode``, ``autopilot``,
...) are fields of the file: ``mission_file()`` builds the schema from the registries. A
setting that no chosen implementation reads is refused when the mission is built
(``stages.check_effects``), and so are runs too long to simulate or to record
(:data:`MAX_STEPS`, :data:`MAX_SAMPLES`).
"""

import math
from typing import Literal, Optional

from pydantic import Field, StrictBool, ValidationInfo, create_model, field_validator

from ..core.actuators import ACTUATORS
from ..core.actuators.allocation import METHODS as ALLOCATION_METHODS
from ..core.control import LAWS
from ..core.environment import CURRENTS
from ..core.environment.section import Current
from ..core.guidance import MODES
from ..datafile import validate
from ..fields import NonNegativeFloat, PositiveFloat, PositiveInt, Scale, Strict, Vec3
from ..io import check_name
from ..ocean import entry as _ocean  # noqa: F401  (reads current_field files, docs/ocean.md)
from ..plugins import load_plugins
from ..sensors.section import NavigationSection

__all__ = ["MAX_STEPS", "MAX_SAMPLES", "REGISTRIES", "mission_file", "sections", "validate_mission"]

MAX_STEPS = 1_000_000_000  # ceil(time_limit_s / dt_s): about 20 min of one core at 0.8 million steps/s
MAX_SAMPLES = 2_000_000  # recorded samples, steps // record_every + 2: about 0.7 GB of time series

REGISTRIES = {"controller.law": LAWS, "reference.mode": MODES, "actuators.model": ACTUATORS, "current.model": CURRENTS}
"""The stages a mission file chooses an implementation of, by the field that chooses it."""


class ControllerModel(Strict):
    """The control law (one of the law registry's names) and the controller's own model of the
    vehicle (default: the plant's).

    mass_scale scales m in M_RB (and C_RB); weight_scale and buoyancy_scale scale the W and B
    the law cancels; inertia, damping and added mass scale those matrices."""

    law: str = "computed_torque"
    vehicle: Optional[str] = None
    mass_scale: Scale = 1.0
    inertia_scale: Scale = 1.0
    damping_scale: Scale = 1.0
    added_mass_scale: Scale = 1.0
    weight_scale: Scale = 1.0
    buoyancy_scale: Scale = 1.0
    feedforward_current: StrictBool = False


class InitialState(Strict):
    position_m: Vec3 = (0.0, 0.0, 0.0)
    attitude_deg: Vec3 = (0.0, 0.0, 0.0)
    velocity_m_s: Vec3 = (0.0, 0.0, 0.0)
    angular_rate_deg_s: Vec3 = (0.0, 0.0, 0.0)


class Reference(Strict):
    """The guidance mode (one of the mode registry's names) and the settings of the built-in
    modes: the pose task (paper, smooth, fixed: track eta_d toward each waypoint) or path
    following along the legs (alos: adaptive line of sight; los: the same without adaptation).
    Which mode reads which setting is its registry entry's ``uses``."""

    mode: str = "paper"
    los_hold_radius_m: PositiveFloat = 1.0
    max_pitch_deg: float = Field(80.0, strict=True, gt=0.0, lt=89.0, allow_inf_nan=False)
    cruise_speed_m_s: PositiveFloat = 1.5
    max_acceleration_m_s2: PositiveFloat = 0.1
    attitude_bandwidth_rad_s: PositiveFloat = 1.0
    attitude_damping_ratio: PositiveFloat = 1.0
    fixed_attitude_deg: Vec3 = (0.0, 0.0, 0.0)
    # path following (alos, los)
    surge_speed_m_s: PositiveFloat = 1.0
    look_ahead_m: tuple[PositiveFloat, PositiveFloat] = (20.0, 20.0)  # Delta_h, Delta_v
    adaptation_gain: tuple[NonNegativeFloat, NonNegativeFloat] = (0.001, 0.001)  # gamma_h, gamma_v, 1/(m s)
    max_crab_deg: float = Field(20.0, strict=True, gt=0.0, lt=90.0, allow_inf_nan=False)
    switch_radius_m: PositiveFloat = 5.0


class Actuators(Strict):
    """How the command reaches the plant: one of the actuator registry's names (ideal: tau as
    commanded; thrusters: the vehicle file's thrusters, allocated by ``allocation``; fins:
    rudder, stern planes, propeller). Default: the vehicle's own (its first actuator model).
    initial: the actuators' state at t = 0 (fins: [delta_r_deg, delta_s_deg, n_rpm]). lags
    (fins): false drops the vehicle file's first-order lags of fins and propeller, keeping their
    limits and rate limits (MSS SIMremus100.m)."""

    model: Optional[str] = None
    allocation: Literal[tuple(ALLOCATION_METHODS)] = "constrained"
    initial: Optional[Vec3] = None
    lags: StrictBool = True


class Simulation(Strict):
    """Step, control sampling and length of the run; the time series keeps every record_every-th step.

    Checked here so that nothing is allocated for a run that cannot be done: at most
    MAX_STEPS steps, ceil(time_limit_s / dt_s), and at most MAX_SAMPLES recorded samples,
    steps // record_every + 2 (every k-th step, the first and the last).

    attitude: how the plant integrates its attitude: euler (the zyx angles; the run stops
    within 1 deg of theta = +-90 deg) or quaternion (a unit quaternion, normalised each step,
    through any attitude; the Euler angles are still recorded, as a read-out)."""

    dt_s: PositiveFloat = 0.01
    attitude: Literal["euler", "quaternion"] = "euler"
    control: Literal["sampled", "continuous"] = "sampled"
    control_period_s: Optional[PositiveFloat] = None  # default: every step
    time_limit_s: PositiveFloat = 2000.0
    record_every: PositiveInt = 1
    stop_when_done: StrictBool = True

    @field_validator("control_period_s")
    @classmethod
    def _sampled_only(cls, v, info: ValidationInfo):
        if v is not None and info.data.get("control") == "continuous":
            raise ValueError("has no effect with control: continuous (the law runs at every RK4 stage); remove it")
        return v

    @field_validator("time_limit_s")
    @classmethod
    def _steps(cls, v, info: ValidationInfo):
        dt = info.data.get("dt_s")
        if dt is not None and v / dt > MAX_STEPS:
            raise ValueError(
                f"{v:g} s at dt_s = {dt:g} s is {_count(v / dt)} steps, more than the {MAX_STEPS:,} "
                f"allowed: shorten time_limit_s to at most {MAX_STEPS * dt:.6g} s or raise dt_s"
            )
        return v

    @field_validator("record_every")
    @classmethod
    def _samples(cls, v, info: ValidationInfo):
        dt, limit = info.data.get("dt_s"), info.data.get("time_limit_s")
        if dt is None or limit is None:
            return v
        samples = math.ceil(limit / dt - 1e-9) // v + 2
        if samples > MAX_SAMPLES:
            needed = math.ceil(math.ceil(limit / dt - 1e-9) / (MAX_SAMPLES - 2))
            raise ValueError(
                f"{samples:,} recorded samples (time_limit_s / dt_s / record_every), more than the "
                f"{MAX_SAMPLES:,} allowed: set record_every to at least {needed}, or shorten "
                f"time_limit_s"
            )
        return v


def _count(x):
    return f"{x:,.0f}" if x < 1e15 else f"{x:.3g}"


class MissionBase(Strict):
    """The fields of every mission file; ``mission_file()`` adds the stages' choices and sections."""

    name: str
    description: str = ""
    plugins: tuple[str, ...] = ()
    vehicle: str = "paper"
    frame: Literal["ned", "paper"] = "ned"
    initial_state: InitialState = InitialState()
    waypoints_m: tuple[Vec3, ...] = Field(min_length=1)
    acceptance_radius_m: PositiveFloat = 0.1
    saturation: StrictBool = False
    simulation: Simulation = Simulation()
    navigation: Optional[NavigationSection] = None  # None: the truth (docs/navigation.md)

    @field_validator("name")
    @classmethod
    def _name(cls, v):
        return check_name(v)


def sections() -> dict:
    """The mission-file sections the registered implementations bring: name -> pydantic model."""
    found = {}
    for registry in REGISTRIES.values():
        for entry in registry:
            for name, model in entry.sections.items():
                if found.setdefault(name, model) is not model:
                    raise ValueError(f"two implementations bring different '{name}' sections")
    return found


_CACHE = {}


def _choice(base, field, names, default):
    """base with ``field`` narrowed to the registered names."""
    choice = Literal[tuple(names)]
    return create_model(
        base.__name__,
        __base__=base,
        __doc__=base.__doc__,
        **{field: (Optional[choice] if default is None else choice, default)},
    )


def mission_file():
    """The mission file's schema (a pydantic model) for the implementations registered now.

    Built from the registries and rebuilt only when one of them changes (a law registered from
    outside the package adds its name and its sections)."""
    key = tuple(r.version for r in REGISTRIES.values())
    if _CACHE.get("key") != key:
        controller = _choice(ControllerModel, "law", LAWS.names(), "computed_torque")
        reference = _choice(Reference, "mode", MODES.names(), "paper")
        actuators = _choice(Actuators, "model", ACTUATORS.names(), None)
        current = _choice(Current, "model", CURRENTS.names(), "none")
        fields = dict(
            controller=(controller, controller()),
            reference=(reference, reference()),
            actuators=(actuators, actuators()),
            current=(current, current()),
        )
        for name, model in sections().items():
            if name not in fields:
                fields[name] = (Optional[model], None)
        _CACHE["model"] = create_model("MissionFile", __base__=MissionBase, **fields)
        _CACHE["key"] = key
    return _CACHE["model"]


def validate_mission(data, source, relative_to=None):
    """The validated mission file of data (its ``plugins`` imported first, their file paths made
    absolute; ``plugins.load_plugins``); errors are one InputError naming source."""
    if isinstance(data, dict) and data.get("plugins"):
        data = {**data, "plugins": load_plugins(data["plugins"], source, relative_to)}
    return validate(mission_file(), data, source)
