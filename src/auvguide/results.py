"""Result of a closed-loop run: time series, waypoint hits, metrics; as data, saved and loaded.

A run folder holds ``timeseries.csv`` (header row names each column with its unit),
``summary.json``, the figures and ``report.html``. Every file is written to a
temporary name in the same folder and renamed into place, so a crash never leaves a
half-written file under a final name. Waypoint numbers are 1-based wherever a user
sees them (the CSV's ``waypoint`` column, :meth:`Result.waypoints_table`,
:meth:`Result.missed`, summary.json), as in the paper's tables.

    r = auvguide.simulate("case1")
    r.to_dataframe()          # pandas, indexed by t_s, the CSV's columns
    r.waypoints_table()       # one row per waypoint, 1-based
    r.save("out/"); auvguide.load_result("out/")   # the same Result back
    r.to_dataframe(angles="deg")                   # angles and rates in degrees

A Result from ``run_batch(..., record=False)`` holds the summary and the metrics but no time
series: every method that needs the series raises one :class:`~auvguide.errors.InputError`
line saying so (and how to keep them: ``record=True`` or ``record="every N"``).
"""

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._version import __version__
from .core import metrics
from .core.status import FINISHED, TIME_LIMIT
from .errors import InputError
from .io import atomic_file

AXES = ("x", "y", "z", "phi", "theta", "psi")
STATE_COLUMNS = [
    "x_m",
    "y_m",
    "z_m",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "u_m_s",
    "v_m_s",
    "w_m_s",
    "p_rad_s",
    "q_rad_s",
    "r_rad_s",
]
REF_COLUMNS = ["x_d_m", "y_d_m", "z_d_m", "phi_d_rad", "theta_d_rad", "psi_d_rad"]
ERROR_COLUMNS = ["e_x_m", "e_y_m", "e_z_m", "e_phi_rad", "e_theta_rad", "e_psi_rad"]
TAU_COLUMNS = ["X_body_N", "Y_body_N", "Z_body_N", "K_body_Nm", "M_body_Nm", "N_body_Nm"]
TAU_ETA_COLUMNS = ["F_x_N", "F_y_N", "F_z_N", "tau_phi_Nm", "tau_theta_Nm", "tau_psi_Nm"]
CURRENT_COLUMNS = ["vc_north_m_s", "vc_east_m_s", "vc_down_m_s"]
COLUMNS = (
    ["t_s"]
    + STATE_COLUMNS
    + REF_COLUMNS
    + ERROR_COLUMNS
    + TAU_COLUMNS
    + TAU_ETA_COLUMNS
    + CURRENT_COLUMNS
    + ["waypoint"]
)


@dataclass
class Result:
    """One run. Series are (n, k) arrays in SI units, NED, radians; tau is the applied body force."""

    mission: str
    vehicle: str
    status: int
    message: str
    waypoints: np.ndarray  # (n_wp, 3) NED, m
    hit_time: np.ndarray  # (n_wp,) s, NaN where missed
    closest: np.ndarray  # (n_wp,) m, closest approach while active
    saturated_fraction: np.ndarray  # (6,) fraction of steps each axis of tau was at its limit
    integral_saturated_fraction: np.ndarray  # (6,) fraction of steps each error integral was at its limit
    actuator_saturated_fraction: dict  # actuator channel -> fraction of steps at a limit
    run_metrics: dict  # core.metrics.RUN name -> value (the kernel-accumulated ones)
    leg_metrics: dict  # core.metrics.LEGS name -> (n_wp,) array, leg i ends at waypoint i
    steps: int
    dt: float
    t: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    eta_d: np.ndarray = field(repr=False)
    e: np.ndarray = field(repr=False)
    tau: np.ndarray = field(repr=False)
    tau_eta: np.ndarray = field(repr=False)
    v_c: np.ndarray = field(repr=False)
    active: np.ndarray = field(repr=False)  # 0-based index into waypoints per sample (see .waypoint)
    actuators: np.ndarray = field(repr=False, default_factory=lambda: np.empty((0, 0)))  # actuator columns
    actuator_columns: list = field(repr=False, default_factory=list)
    actuator_limits: dict = field(
        repr=False, default_factory=dict
    )  # channel -> (lower, upper), e.g. thruster forces (N)
    guidance: np.ndarray = field(repr=False, default_factory=lambda: np.empty((0, 0)))  # guidance columns
    guidance_columns: list = field(repr=False, default_factory=list)
    navigation: np.ndarray = field(repr=False, default_factory=lambda: np.empty((0, 0)))  # the estimate's columns
    navigation_columns: list = field(repr=False, default_factory=list)  # none on the truth
    navigation_summary: dict = field(repr=False, default_factory=dict)  # true miss distances, errors
    settings: dict = field(default_factory=dict, repr=False)
    current_model: str = "none"
    hit_radius_m: float = float("nan")  # within this distance the guidance counts a waypoint as hit
    wall_time_s: float = 0.0

    @property
    def hit(self):
        return np.isfinite(self.hit_time)

    def __repr__(self):
        series = f"{len(self.t)} samples" if self.has_series else "no time series"
        return (
            f"<Result '{self.mission}' on {self.vehicle}: {self.message} at t = {self.final_time:.2f} s, "
            f"{int(self.hit.sum())}/{len(self.waypoints)} waypoints hit, {series}>"
        )

    def summary_table(self):
        """The run at a glance (what a notebook shows), a pandas DataFrame: status, time, every run
        metric with its unit, and the diagnosis when it stalled."""
        import pandas as pd

        rows = {
            "status": f"{self.message} (code {self.status})",
            "vehicle": self.vehicle,
            "current": self.current_model,
            "final time (s)": f"{self.final_time:.6g}",
            "waypoints hit": f"{int(self.hit.sum())}/{len(self.waypoints)}",
        }
        labels = {m.name: f"{m.label} ({m.unit})" for m in metrics.RUN}
        for name, value in self.metrics.items():
            rows[labels[name]] = "-" if value is None else f"{value:.6g}"
        diagnosis = self.diagnosis()
        if diagnosis:
            rows["diagnosis"] = diagnosis
        return pd.DataFrame({"value": list(rows.values())}, index=pd.Index(list(rows), name=self.mission))

    def _repr_html_(self):
        from html import escape

        return (
            f"<p><b>{escape(self.mission)}</b> on {escape(self.vehicle)}: {escape(self.message)}</p>"
            + self.summary_table()._repr_html_()
            + self.waypoints_table()._repr_html_()
        )

    @property
    def status_label(self):
        """The status as a sentence (``message``); ``status`` is its code (core/status.py)."""
        return self.message

    @property
    def has_series(self):
        """True when the run kept its time series (False: ``run_batch(..., record=False)``)."""
        return len(self.t) > 0

    def require_series(self, what):
        """Raise one InputError line when the run kept no time series; what: the method asked for."""
        if not self.has_series:
            raise InputError(
                f"run '{self.mission}'",
                what,
                "this result holds no time series (run_batch keeps summaries only by default): "
                'run the batch with record=True or record="every N", or the mission with simulate()',
            )

    @property
    def all_hit(self):
        return bool(np.all(self.hit))

    @property
    def ok(self):
        return self.status == FINISHED and self.all_hit

    @property
    def final_time(self):
        return self.steps * self.dt

    @property
    def waypoint(self):
        """1-based number of the active waypoint per sample (the CSV's ``waypoint`` column)."""
        return self.active + 1

    def missed(self):
        """1-based numbers of the waypoints not hit."""
        return [int(i) + 1 for i in np.flatnonzero(~self.hit)]

    @property
    def stuck_on(self):
        """1-based number of the waypoint the run ended on without hitting it (None: all hit)."""
        missed = self.missed()
        return missed[0] if missed else None

    def diagnosis(self):
        """Why a run that stopped at its time limit stalled short of a waypoint, in one line (None:
        it did not): the steady offset it held, the predicted cause (a constant force the law does
        not model: the current, a model error) and the remedy (integral action)."""
        offset = self.run_metrics.get("steady_offset_m")
        k = self.stuck_on
        if self.status != TIME_LIMIT or k is None or offset is None or not np.isfinite(offset):
            return None
        if not offset > self.hit_radius_m:
            return None
        gains = self.settings.get("gains") or {}
        integral = np.asarray(gains.get("integral_gain") or [0.0] * 3, dtype=float)[:3]
        line = (
            f"stalled at waypoint {k}: a steady offset of {offset:.2f} m against the "
            f"{self.hit_radius_m:g} m acceptance radius"
        )
        force = "a constant force the law does not model"
        if self.current_model != "none":
            force += f" (the {self.current_model} current's drag)"
        else:
            force += " (a model error: the controller's weight, buoyancy or damping)"
        line += f"; predicted cause: {force} holds the vehicle off"
        if not np.any(integral > 0):
            return line + "; remedy: integral action (gains.integral_gain > 0, with gains.integral_limit)"
        if np.any(self.integral_saturated_fraction[:3] > 0.01):
            return line + "; the error integral is at its limit: raise gains.integral_limit"
        return line + "; integral action is on but slow: raise gains.integral_gain or simulation.time_limit_s"

    @property
    def metrics(self):
        """Every run metric of core.metrics.RUN, name -> value (None where it does not apply or
        is taken over no time: the null of summary.json)."""
        values = dict(self.run_metrics)
        values["completion_time_s"] = float(self.hit_time[-1]) if self.ok else None
        return {m.name: _finite_or_none(values[m.name]) for m in metrics.RUN}

    def row(self):
        """The run's scalar outcomes (one row of a batch or campaign table): status and every run metric."""
        return {
            "mission": self.mission,
            "status": self.status,
            "status_label": self.message,
            "success": self.ok,
            "waypoints_hit": int(self.hit.sum()),
            "waypoints": len(self.waypoints),
            "final_time_s": self.final_time,
            **self.metrics,
            "diagnosis": self.diagnosis(),
        }

    def to_dataframe(self, angles="rad"):
        """The time series as a pandas DataFrame: index ``t_s``, the CSV's columns (units in names).

        Parameters
        ----------
        angles : {"rad", "deg"}
            "deg": every angle (``*_rad``) and angular rate (``*_rad_s``) column in degrees,
            renamed ``*_deg`` and ``*_deg_s``.
        """
        import pandas as pd

        if angles not in ("rad", "deg"):
            raise InputError("to_dataframe", "angles", f"'rad' or 'deg', got {angles!r}")
        self.require_series("to_dataframe")
        table = self.table()
        frame = pd.DataFrame(table[:, 1:], columns=self.columns[1:], index=pd.Index(table[:, 0], name="t_s"))
        frame = frame.astype({"waypoint": np.int64})
        return in_degrees(frame) if angles == "deg" else frame

    def waypoints_table(self):
        """One row per waypoint, indexed by its 1-based number: position, hit, hit time, closest approach."""
        import pandas as pd

        wp = np.asarray(self.waypoints, dtype=float).reshape(-1, 3)
        return pd.DataFrame(
            {
                "north_m": wp[:, 0],
                "east_m": wp[:, 1],
                "down_m": wp[:, 2],
                "hit": self.hit,
                "hit_time_s": self.hit_time,
                "closest_m": self.closest,
            },
            index=pd.RangeIndex(1, len(wp) + 1, name="waypoint"),
        )

    def plot(self, names=None, paper_frame=True):
        """The figure set as matplotlib Figures by name (a notebook shows them); see auvguide.plots."""
        from .plots import run_figures

        self.require_series("plot")
        return run_figures(self, paper_frame=paper_frame, names=names)

    def summary(self):
        """The summary.json content."""
        return {
            "mission": self.mission,
            "vehicle": self.vehicle,
            "package_version": __version__,
            "status": self.message,
            "settings": self.settings,
            "current_model": self.current_model,
            "hit_radius_m": self.hit_radius_m,
            "final_time_s": self.final_time,
            "steps": int(self.steps),
            "wall_time_s": self.wall_time_s,
            "waypoints": [
                {
                    "index": i + 1,
                    "position_ned": [float(v) for v in self.waypoints[i]],
                    "hit": bool(self.hit[i]),
                    "hit_time_s": float(self.hit_time[i]) if self.hit[i] else None,
                    "closest_distance_m": float(self.closest[i]) if np.isfinite(self.closest[i]) else None,
                    "leg": {m.name: _finite_or_none(self.leg_metrics[m.name][i]) for m in metrics.LEGS},
                }
                for i in range(len(self.waypoints))
            ],
            "all_hit": self.all_hit,
            "stuck_on_waypoint": self.stuck_on,
            "diagnosis": self.diagnosis(),
            **self.metrics,
            "metric_units": {m.name: m.unit for m in metrics.RUN},
            "saturated_fraction": dict(zip(TAU_COLUMNS, map(float, self.saturated_fraction))),
            "integral_saturated_fraction": dict(zip(ERROR_COLUMNS, map(float, self.integral_saturated_fraction))),
            "actuator_saturated_fraction": self.actuator_saturated_fraction,
            "actuator_limits": {name: list(bounds) for name, bounds in self.actuator_limits.items()},
            "columns": {"actuators": list(self.actuator_columns), "guidance": list(self.guidance_columns)},
            **(
                {"navigation": {**self.navigation_summary, "columns": list(self.navigation_columns)}}
                if self.navigation_columns
                else {}
            ),
        }

    @property
    def columns(self):
        """The CSV's column names, with units: COLUMNS, then the actuator model's, then the
        guidance mode's, then the navigation's (on the estimate)."""
        return COLUMNS + list(self.actuator_columns) + list(self.guidance_columns) + list(self.navigation_columns)

    def table(self):
        """Columns of the CSV as one (n, len(self.columns)) array."""
        self.require_series("table")
        return np.column_stack(
            [
                self.t,
                self.x,
                self.eta_d,
                self.e,
                self.tau,
                self.tau_eta,
                self.v_c,
                self.active + 1,
                self.actuators.reshape(len(self.t), -1),
                self.guidance.reshape(len(self.t), -1),
                self.navigation.reshape(len(self.t), -1),
            ]
        )

    def to_mcap(self, path, profile="foxglove"):
        """Write the run as MCAP (profile "foxglove" or "ros2"; docs/interop.md); the file's Path."""
        from .interop.mcap_export import write_mcap

        self.require_series("to_mcap")
        return write_mcap(self, path, profile)

    def save(self, folder):
        """Write timeseries.csv and summary.json into folder (created if needed), atomically.

        Parameters
        ----------
        folder : str or Path
            The run folder.
        """
        self.require_series("save")  # before anything is created
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        with atomic_file(folder / "timeseries.csv", "w") as f:
            np.savetxt(f, self.table(), delimiter=",", header=",".join(self.columns), comments="", fmt="%.10g")
        with atomic_file(folder / "summary.json", "w") as f:
            json.dump(_finite_or_null(self.summary()), f, indent=2, allow_nan=False)
        return folder


def _angle_name(name):
    """The degree column's name of an angle or angular-rate column (None: not one)."""
    if name.endswith("_rad"):
        return name[: -len("_rad")] + "_deg"
    if name.endswith("_rad_s"):
        return name[: -len("_rad_s")] + "_deg_s"
    return None


def in_degrees(frame):
    """frame with every ``*_rad`` / ``*_rad_s`` column in degrees, renamed ``*_deg`` / ``*_deg_s``."""
    renamed = {c: _angle_name(c) for c in frame.columns if isinstance(c, str) and _angle_name(c)}
    frame = frame.copy()
    for column in renamed:
        frame[column] = np.rad2deg(frame[column].to_numpy())
    return frame.rename(columns=renamed)


def _finite_or_null(value):
    """JSON has no NaN or infinity: such numbers (a diverged run's) become null."""
    if isinstance(value, dict):
        return {k: _finite_or_null(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_null(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def load_timeseries(folder):
    """The run folder's time series as a dict column name -> array."""
    path = Path(folder) / "timeseries.csv"
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(names, data.T))


def load_summary(folder):
    """The run folder's summary.json."""
    return json.loads((Path(folder) / "summary.json").read_text())


def _finite_or_none(value):
    if value is None:
        return None
    value = float(value)
    return value if np.isfinite(value) else None


def _number(value):
    return np.nan if value is None else float(value)


def load_result(folder):
    """The Result a run folder holds (timeseries.csv + summary.json), as ``Result.save`` wrote it.

    Parameters
    ----------
    folder : str or Path
        The run folder.

    Numbers come back to the CSV's 10 significant digits; a non-finite number that
    summary.json stores as null comes back as NaN.
    """
    from .core.status import MESSAGES
    from .errors import InputError
    from .run_folder import read_run_folder

    run = read_run_folder(
        folder,
        COLUMNS,
        [m.name for m in metrics.RUN if m.kind != metrics.RESULT],
        [m.name for m in metrics.LEGS],
        {"saturated_fraction": TAU_COLUMNS, "integral_saturated_fraction": ERROR_COLUMNS},
    )
    summary, columns, ts = run.summary, run.names, run.columns
    groups = summary.get("columns")
    if (
        not isinstance(groups, dict)
        or not all(isinstance(groups.get(k), list) for k in ("actuators", "guidance"))
        or columns[len(COLUMNS) :]
        != groups["actuators"] + groups["guidance"] + (summary.get("navigation") or {}).get("columns", [])
    ):
        raise InputError(
            Path(folder) / "summary.json",
            "columns",
            "missing, or not the stage columns timeseries.csv has "
            "after the common ones (a run folder of another auvguide version?)",
        )
    actuator_columns, guidance_columns = list(groups["actuators"]), list(groups["guidance"])
    navigation_columns = list((summary.get("navigation") or {}).get("columns", []))
    codes = {message: code for code, message in MESSAGES.items()}
    wps = summary["waypoints"]
    settings = summary.get("settings") or {}
    block = lambda names: np.column_stack([ts[n] for n in names])
    return Result(
        mission=summary["mission"],
        vehicle=summary["vehicle"],
        status=codes.get(summary["status"], -1),
        message=summary["status"],
        waypoints=np.array([w["position_ned"] for w in wps], dtype=float).reshape(-1, 3),
        hit_time=np.array([_number(w["hit_time_s"]) for w in wps]),
        closest=np.array([_number(w["closest_distance_m"]) for w in wps]),
        saturated_fraction=np.array([_number(summary["saturated_fraction"][c]) for c in TAU_COLUMNS]),
        integral_saturated_fraction=np.array(
            [_number(summary["integral_saturated_fraction"][c]) for c in ERROR_COLUMNS]
        ),
        actuator_saturated_fraction=dict(summary.get("actuator_saturated_fraction") or {}),
        run_metrics={m.name: _number(summary[m.name]) for m in metrics.RUN if m.kind != metrics.RESULT},
        leg_metrics={m.name: np.array([_number(w["leg"][m.name]) for w in wps]) for m in metrics.LEGS},
        steps=int(summary["steps"]),
        dt=float(settings.get("simulation", {}).get("dt_s", np.nan)),
        t=ts["t_s"],
        x=block(STATE_COLUMNS),
        eta_d=block(REF_COLUMNS),
        e=block(ERROR_COLUMNS),
        tau=block(TAU_COLUMNS),
        tau_eta=block(TAU_ETA_COLUMNS),
        v_c=block(CURRENT_COLUMNS),
        active=ts["waypoint"].astype(np.int64) - 1,
        settings=settings,
        actuators=np.column_stack([ts[n] for n in actuator_columns])
        if actuator_columns
        else np.empty((len(ts["t_s"]), 0)),
        actuator_columns=actuator_columns,
        actuator_limits={name: tuple(bounds) for name, bounds in (summary.get("actuator_limits") or {}).items()},
        guidance=block(guidance_columns) if guidance_columns else np.empty((len(ts["t_s"]), 0)),
        guidance_columns=guidance_columns,
        navigation=block(navigation_columns) if navigation_columns else np.empty((len(ts["t_s"]), 0)),
        navigation_columns=navigation_columns,
        navigation_summary={k: v for k, v in (summary.get("navigation") or {}).items() if k != "columns"},
        current_model=summary.get("current_model", "none"),
        hit_radius_m=_number(summary.get("hit_radius_m")),
        wall_time_s=float(summary.get("wall_time_s", 0.0)),
    )
