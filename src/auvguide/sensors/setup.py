"""A mission's ``navigation`` section -> the records of the sensor and the estimator stages
(docs/navigation.md), built once when the mission is loaded, and a fresh ``Navigation`` per run.

A sensor-suite preset (``suites/<name>.yaml``) names one sensor preset per sensor kind (a kind
it leaves out is off); the section's ``sensors`` override it one by one (``off``: none). The
IMU is required.
"""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np
from pydantic import BaseModel, ConfigDict

from ..core.estimation import ESTIMATORS
from ..core.estimation.ins_ekf import make_filter
from ..core.navigation import Navigation, NavigationState
from ..core.sensors import SENSOR_MODELS
from ..core.sensors.suite import GRAVITY, make_measurements
from ..datafile import builtin_names, read_yaml, resolve_builtin, validate
from ..errors import InputError
from .loader import build_suite
from .section import AIDS

SUITES = Path(__file__).parent / "suites"
KINDS = ("imu", "dvl", "depth", "heading", "usbl", "gnss")
X_HAT_COLUMNS = [
    "x_hat_m",
    "y_hat_m",
    "z_hat_m",
    "phi_hat_rad",
    "theta_hat_rad",
    "psi_hat_rad",
    "u_hat_m_s",
    "v_hat_m_s",
    "w_hat_m_s",
    "p_hat_rad_s",
    "q_hat_rad_s",
    "r_hat_rad_s",
]
"""The estimate's recorded columns (the state's, with ``_hat``)."""


class SuiteFile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    description: str = ""
    imu: str
    dvl: Optional[str] = None
    depth: Optional[str] = None
    heading: Optional[str] = None
    usbl: Optional[str] = None
    gnss: Optional[str] = None


def builtin_suites() -> list:
    """Names of the built-in sensor-suite presets."""
    return builtin_names(SUITES)


def load_suite(name_or_path, relative_to=None) -> dict:
    """kind -> the sensor preset a suite file names (None: off), and the file's path."""
    path = resolve_builtin(name_or_path, SUITES, "sensor suite", relative_to=relative_to)
    data = validate(SuiteFile, read_yaml(path), path)
    return {kind: getattr(data, kind) for kind in KINDS}, path


@dataclass(frozen=True)
class NavigationSetup:
    """The stages' records of a mission on the estimate; ``make(x0, n_waypoints)`` a fresh run's."""

    sensor_entry: object
    estimator_entry: object
    sensors: np.record = field(repr=False)
    estimator: np.record = field(repr=False)
    seed: int

    @property
    def columns(self) -> list:
        """The recorded columns: the estimate, the estimator's, the sensors'."""
        return X_HAT_COLUMNS + self.estimator_entry.columns(self.estimator) + self.sensor_entry.columns(self.sensors)

    @property
    def builtin(self) -> bool:
        return self.sensor_entry.builtin and self.estimator_entry.builtin

    def make(self, x0, n_waypoints) -> Navigation:
        """A fresh Navigation for one run from x0 (the initial estimate: the true x0)."""
        state = np.zeros(1, NavigationState).view(np.recarray)[0]
        state.x0_hat = x0
        state.n_estimator_columns = len(self.estimator_entry.columns(self.estimator))
        return Navigation(
            sensors=self.sensors,
            sensors_state=self.sensor_entry.make_state(self.sensors),
            estimator=self.estimator,
            estimator_state=self.estimator_entry.make_state(self.estimator),
            meas=make_measurements(),
            rng=np.random.default_rng(self.seed),
            state=state,
            true_closest=np.full(n_waypoints, np.inf),
        )


def _choice(registry, name, path, where):
    if name not in registry:
        raise InputError(path, where, f"no {registry.stage} {name!r} (registered: {', '.join(registry.names())})")
    return registry[name]


def build_navigation(spec, path, gravity=GRAVITY) -> Optional[NavigationSetup]:
    """The NavigationSetup of a validated mission (None on the truth).

    Parameters
    ----------
    spec : pydantic model
        The validated mission file.
    path : str or Path
        The mission file (errors name it; relative preset paths are taken from its folder).
    gravity : float
        The g the accelerometers sense (m/s^2).

    Raises
    ------
    InputError
        For a section that cannot be built: no suite and no IMU, an unknown sensor model or
        estimator, a preset that does not fit the step, continuous control on an estimate.
    """
    nav = spec.navigation
    if nav is None or nav.mode == "truth":
        return None
    if spec.simulation.control == "continuous":
        raise InputError(
            path, "simulation.control", "continuous control reads the true state at every RK4 stage: use sampled"
        )
    sensor_entry = _choice(SENSOR_MODELS, nav.sensor_model, path, "navigation.sensor_model")
    estimator_entry = _choice(ESTIMATORS, nav.estimator, path, "navigation.estimator")
    folder = Path(path).parent
    chosen = dict.fromkeys(KINDS)
    if nav.suite is not None:
        try:
            chosen, _ = load_suite(nav.suite, relative_to=folder)
        except InputError as err:
            if err.field:
                raise
            raise InputError(path, "navigation.suite", err.problem) from None
    for kind in KINDS:
        given = getattr(nav.sensors, kind)
        if given is not None:
            chosen[kind] = None if given == "off" else given
    if chosen["imu"] is None:
        raise InputError(path, "navigation.sensors.imu", "an estimate needs an IMU: name a suite or an IMU preset")
    presets = {}
    for kind, given in chosen.items():
        if given is None:
            presets[kind] = None
            continue
        candidate = Path(given)
        presets[kind] = str(folder / candidate) if candidate.suffix in (".yaml", ".yml") else given
    sim = spec.simulation
    flip = np.array([1.0, 1.0, -1.0]) if spec.frame == "paper" else np.ones(3)  # as the waypoints
    suite = build_suite(
        sim.dt_s,
        nav.seabed_depth_m,
        transceiver=tuple(np.asarray(nav.usbl_transceiver_m) * flip + 0.0),
        gravity=gravity,
        **presets,
    )
    f = nav.filter
    try:
        filt = make_filter(
            suite,
            f.initial_position_sigma_m,
            f.initial_velocity_sigma_m_s,
            np.deg2rad(f.initial_attitude_sigma_deg),
            usbl_gate=f.usbl_gate,
            use=[aid in f.aids for aid in AIDS],
            covariance_period=f.covariance_period_s,
            current_sigma=f.current_sigma_m_s,
            current_walk=f.current_walk_m_s_sqrt_s,
        )
    except ValueError as err:
        raise InputError(path, "navigation.filter", str(err)) from None
    return NavigationSetup(sensor_entry, estimator_entry, suite, filt, nav.seed)
