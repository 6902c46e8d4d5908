"""Missions: from a file, a built-in name or a dict, validated, to the arrays the kernel takes.

    m = Mission.builtin("case1-smooth")            # or Mission.from_file("my.yaml")
    m = Mission.from_dict({"name": "dive", "waypoints_m": [[5, 0, 2]], "gains": {...}})
    faster = m.with_changes({"reference.cruise_speed_m_s": 2.0,
                             "gains.natural_frequency_rad_s[1]": 0.6})

Every form is validated by the same schema and raises the same one-line InputError.
A Mission is immutable: assigning to it (or to its spec) raises; ``with_changes``
returns a new, re-validated mission.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field
from html import escape
from pathlib import Path

import numpy as np

from ..core.loop import Stages, States
from ..datafile import builtin_names, read_yaml, resolve_builtin
from ..errors import InputError
from ..sensors.setup import build_navigation
from ..vehicles import load_vehicle
from . import paths
from .schema import sections, validate_mission
from .stages import Chosen, build_stages, chosen_entries, controller_scales, nominal_gains

FOLDER = Path(__file__).parent


@dataclass(frozen=True, eq=False)
class Mission:
    """A validated mission, in SI units, NED and radians, ready to simulate.

    Build one with :meth:`from_dict`, :meth:`from_file` or :meth:`builtin`. The arrays
    are what the kernel reads; the spec (the validated mission file) is frozen.
    """

    name: str
    path: str
    spec: object = field(repr=False)  # the validated mission file (schema.mission_file())
    vehicle: object = field(repr=False)
    controller_vehicle: object = field(repr=False)
    waypoints: np.ndarray = field(repr=False)  # (n, 3) NED, m
    x0: np.ndarray = field(repr=False)  # (12,) [eta, nu]
    stages: Stages = field(repr=False)  # every record the kernel takes
    navigation: object = field(repr=False, default=None)  # None (the truth) or sensors.setup.NavigationSetup

    @property
    def entries(self) -> Chosen:
        """The registry entries the mission runs: law, mode, actuators, current, plant."""
        return chosen_entries(self.spec, self.vehicle, self.path)

    @property
    def follows_path(self):
        """True for path following (a mode of the path task), False for the pose task."""
        return self.entries.mode.trait("task") == "path"

    @property
    def actuator_columns(self):
        """Names of the actuator model's recorded columns (none for the ideal actuator)."""
        return self.entries.actuators.columns(self.stages.actuators)

    @property
    def guidance_columns(self):
        """Names of the guidance mode's recorded columns (none for the pose task)."""
        return self.entries.mode.columns(self.stages.guidance)

    @property
    def builtin_stages(self):
        """True when every implementation it runs ships with the package (its loop is cached on
        disk; see core/registry.py)."""
        return all(e.builtin for e in self.entries) and (self.navigation is None or self.navigation.builtin)

    def make_states(self) -> States:
        """Fresh stage states for one run (each entry's ``make_state``)."""
        e, s = self.entries, self.stages
        return States(
            guidance=e.mode.make_state(s.guidance),
            control=e.law.make_state(s.control),
            actuators=e.actuators.make_state(s.actuators),
            environment=e.current.make_state(s.environment),
        )

    @property
    def seed(self):
        return self.spec.current.seed

    @property
    def loop(self):
        """The loop settings (core.loop.LoopSettings)."""
        return self.stages.loop

    def __eq__(self, other):
        """Equal validated content and the same vehicle files (the arrays follow from these)."""
        if not isinstance(other, Mission):
            return NotImplemented
        return (
            self.spec == other.spec
            and str(self.vehicle.path) == str(other.vehicle.path)
            and str(self.controller_vehicle.path) == str(other.controller_vehicle.path)
        )

    def __repr__(self):
        s = self.spec
        gains, pd_gains = "", nominal_gains(s)
        if pd_gains is not None:
            gains = f", omega_n {_brief(pd_gains[0])} rad/s, zeta {_brief(pd_gains[1])}"
        return (
            f"<Mission '{self.name}': {self.vehicle.name}, {len(self.waypoints)} waypoints, "
            f"{s.reference.mode} reference, current {s.current.model}{gains}, "
            f"time limit {s.simulation.time_limit_s:g} s>"
        )

    def summary_table(self):
        """The mission at a glance (what a notebook shows), a pandas DataFrame: one row a setting."""
        import pandas as pd

        s = self.spec
        rows = {
            "vehicle": self.vehicle.name,
            "law": s.controller.law,
            "reference": s.reference.mode,
            "current": s.current.model,
            "acceptance radius (m)": s.acceptance_radius_m,
            "time limit (s)": s.simulation.time_limit_s,
            "dt (s)": s.simulation.dt_s,
        }
        pd_gains = nominal_gains(s)
        if pd_gains is not None:
            rows["natural frequency (rad/s)"] = _brief(pd_gains[0])
            rows["damping ratio"] = _brief(pd_gains[1])
            rows["integral gain (1/s^3)"] = _brief(s.gains.integral_gain)
        return pd.DataFrame({"value": [str(v) for v in rows.values()]}, index=pd.Index(list(rows), name=self.name))

    def waypoints_table(self):
        """One row per waypoint, numbered from 1 as in a Result's: its NED position (m)."""
        import pandas as pd

        wp = self.waypoints
        return pd.DataFrame(
            {"north_m": wp[:, 0], "east_m": wp[:, 1], "down_m": wp[:, 2]},
            index=pd.RangeIndex(1, len(wp) + 1, name="waypoint"),
        )

    def _repr_html_(self):
        return (
            f"<p><b>Mission {escape(self.name)}</b> ({escape(str(self.path))})</p>"
            + self.summary_table()._repr_html_()
            + self.waypoints_table()._repr_html_()
        )

    def settings(self):
        """The mission as plain data (for summary.json)."""
        return self.to_dict()

    def to_dict(self):
        """The mission file's content as plain data: ``Mission.from_dict(m.to_dict())`` equals m.

        The sections of the registered implementations that the mission leaves unset are left
        out: a law registered in this process (a plugin, a notebook cell) would otherwise put
        its ``section: null`` into every mission's data, which a process without it refuses."""
        data = self.spec.model_dump(mode="json")
        for name in sections():
            if data.get(name, 0) is None:
                del data[name]
        return data

    @classmethod
    def from_dict(cls, data, source="mission"):
        """A mission from the mission file's fields, validated like a file.

        Parameters
        ----------
        data : dict
            The fields, as in a mission file.
        source : str
            What errors name as the file.
        """
        if not isinstance(data, dict):
            raise InputError(source, "", "expected a mapping of fields at the top level")
        return build_mission(validate_mission(data, source), source)

    @classmethod
    def from_file(cls, path):
        """Load and validate a mission YAML file.

        Parameters
        ----------
        path : str or Path
            The file.
        """
        return build_mission(validate_mission(read_yaml(path), path), path)

    @classmethod
    def builtin(cls, name):
        """A built-in mission by name.

        Parameters
        ----------
        name : str
            One of :func:`builtin_missions`.
        """
        if name not in builtin_missions():
            raise InputError(name, "", f"no such built-in mission (built-in: {', '.join(builtin_missions())})")
        return cls.from_file(FOLDER / f"{name}.yaml")

    def with_changes(self, changes, name=None):
        """A new mission with fields changed by dotted path, validated again.

        Parameters
        ----------
        changes : dict
            Dotted paths (the campaigns' and batch variants', :mod:`.paths`) to values:
            ``"reference.cruise_speed_m_s"``, and one component of a vector as
            ``"gains.natural_frequency_rad_s[1]"`` (or ``...rad_s.1``), numbered from 1.
        name : str, optional
            The new mission's name.
        """
        source = f"{self.path} (with_changes)"
        if not isinstance(changes, Mapping):
            raise InputError(
                source,
                "",
                f"expected a mapping of dotted paths to values, got {type(changes).__name__} {str(changes)[:40]!r}",
            )
        changes = dict(changes)
        for key in changes:
            problem = paths.check(key)
            if problem:
                raise InputError(source, key, problem)
        if name is not None:
            changes["name"] = name
        return build_mission(paths.apply(self.spec, changes, source), self.path)


def build_mission(spec, path):
    """Mission from a validated mission file (``schema.mission_file()``; path names the file in errors)."""
    flip = np.array([1.0, 1.0, -1.0]) if spec.frame == "paper" else np.ones(3)
    waypoints = np.array(spec.waypoints_m, dtype=float).reshape(-1, 3) * flip + 0.0  # no -0.0
    s = spec.initial_state
    x0 = np.concatenate(
        [np.asarray(s.position_m) * flip, np.deg2rad(s.attitude_deg), s.velocity_m_s, np.deg2rad(s.angular_rate_deg_s)]
    ).astype(float)
    vehicle = _vehicle(spec.vehicle, path, "vehicle")
    c = spec.controller
    controller = _vehicle(c.vehicle, path, "controller.vehicle") if c.vehicle else vehicle
    controller = controller.with_model_errors(**controller_scales(spec))
    stages = build_stages(spec, vehicle, controller, waypoints, path)
    navigation = build_navigation(spec, path)
    for array in (waypoints, x0):
        array.flags.writeable = False
    return Mission(spec.name, str(path), spec, vehicle, controller, waypoints, x0, stages, navigation)


def _brief(values):
    """A vector in a few characters: one value when its components are equal."""
    values = [float(v) for v in values]
    if len(set(values)) == 1:
        return f"{values[0]:.3g} x {len(values)}"
    return "[" + ", ".join(f"{v:.3g}" for v in values) + "]"


def _vehicle(name, path, field_name):
    """The vehicle a mission names; a relative vehicle path is taken from the mission file's folder."""
    try:
        return load_vehicle(name, relative_to=Path(path).parent)
    except InputError as err:
        if err.field:  # the vehicle file itself is bad: report that file
            raise
        raise InputError(path, field_name, err.problem) from None


def load_mission(name_or_path):
    """A Mission from a built-in name, a file, or a Mission (returned as it is).

    Parameters
    ----------
    name_or_path : str, Path or Mission
        A built-in name (``case1``), a mission YAML file's path, or a Mission.
    """
    if isinstance(name_or_path, Mission):
        return name_or_path
    path = resolve_builtin(name_or_path, FOLDER, "mission")
    spec = validate_mission(read_yaml(path), path)
    return build_mission(spec, path)


def builtin_missions():
    """Names of the built-in missions."""
    return builtin_names(FOLDER)
