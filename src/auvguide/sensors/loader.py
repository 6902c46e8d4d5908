"""Sensor preset files: every value with its unit and its source, validated on load, and the
sensor suite built from them (docs/model.md §10).

A preset is ``{name, kind, description, vehicle (optional), parameters}`` where kind is one of
KINDS and each parameter is ``{value, unit, source, assumption (optional), note (optional)}``
(``vehicles/parameter.py``). Each parameter of a kind has a quantity with a few accepted
units (the datasheets' own: deg/sqrt(h), ug/sqrt(Hz), %FS, ...), converted to SI once, here.
"""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Optional

import numpy as np
from pydantic import BaseModel, ConfigDict

from ..core.sensors.depth import make_depth
from ..core.sensors.dvl import make_dvl
from ..core.sensors.heading import make_heading
from ..core.sensors.imu import make_imu
from ..core.sensors.position_fix import make_gnss, make_usbl
from ..core.sensors.suite import GRAVITY, make_suite
from ..datafile import builtin_names, read_yaml, resolve_builtin, validate
from ..errors import InputError
from ..vehicles.parameter import Parameter

FOLDER = Path(__file__).parent
G0 = 9.80665  # m/s^2, standard gravity: the g of mg and ug
SEAWATER_DENSITY = 1025.0  # kg/m^3: converts a pressure full scale to a depth (assumption)
DEG = np.pi / 180.0

# quantity -> {unit: factor to SI}
UNITS = {
    "rate": {"Hz": 1.0},
    "angular_rate_density": {"rad/s/sqrt(Hz)": 1.0, "deg/s/sqrt(Hz)": DEG, "deg/sqrt(h)": DEG / 60.0},
    "acceleration_density": {
        "m/s^2/sqrt(Hz)": 1.0,
        "mg/sqrt(Hz)": 1e-3 * G0,
        "ug/sqrt(Hz)": 1e-6 * G0,
        "m/s/sqrt(h)": 1.0 / 60.0,
    },
    "angular_rate": {"rad/s": 1.0, "deg/s": DEG, "deg/h": DEG / 3600.0},
    "acceleration": {"m/s^2": 1.0, "mg": 1e-3 * G0, "ug": 1e-6 * G0},
    "time": {"s": 1.0},
    "fraction": {"-": 1.0, "%": 1e-2, "ppm": 1e-6},
    "fraction_of_full_scale": {"%FS": 1e-2, "-": 1.0},
    "speed": {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3},
    "length": {"m": 1.0},
    "angle": {"rad": 1.0, "deg": DEG},
    "full_scale": {"m": 1.0, "bar": 1e5 / (SEAWATER_DENSITY * G0)},
}

# kind -> parameter -> (quantity, rule); rule: "positive", "not_negative", "probability"
KINDS = {
    "imu": {
        "rate": ("rate", "positive"),
        "gyro_noise_density": ("angular_rate_density", "not_negative"),
        "gyro_bias_instability": ("angular_rate", "not_negative"),
        "gyro_bias_time_constant": ("time", "positive"),
        "gyro_scale_factor": ("fraction", "not_negative"),
        "accel_noise_density": ("acceleration_density", "not_negative"),
        "accel_bias_instability": ("acceleration", "not_negative"),
        "accel_bias_time_constant": ("time", "positive"),
        "accel_scale_factor": ("fraction", "not_negative"),
    },
    "dvl": {
        "rate": ("rate", "positive"),
        "noise_fraction": ("fraction", "not_negative"),
        "noise_floor": ("speed", "not_negative"),
        "min_altitude": ("length", "not_negative"),
        "max_altitude": ("length", "positive"),
        "water_track_noise_fraction": ("fraction", "not_negative"),
        "water_track_noise_floor": ("speed", "not_negative"),
    },
    "depth": {
        "rate": ("rate", "positive"),
        "full_scale": ("full_scale", "positive"),
        "noise": ("fraction_of_full_scale", "not_negative"),
        "offset": ("length", "any"),
    },
    "heading": {
        "rate": ("rate", "positive"),
        "noise": ("angle", "not_negative"),
        "bias": ("angle", "not_negative"),
    },
    "usbl": {
        "rate": ("rate", "positive"),
        "range_fraction": ("fraction", "not_negative"),
        "noise_floor": ("length", "not_negative"),
        "latency": ("time", "not_negative"),
        "outlier_probability": ("fraction", "probability"),
        "outlier_sigma": ("length", "not_negative"),
    },
    "gnss": {
        "rate": ("rate", "positive"),
        "noise": ("length", "not_negative"),
        "surface_depth": ("length", "any"),
    },
}
OPTIONAL = {"depth": {"offset"}, "dvl": {"water_track_noise_fraction", "water_track_noise_floor"}}


class SensorFile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    kind: Literal[tuple(KINDS)]
    description: str = ""
    vehicle: Optional[str] = None
    parameters: dict[str, Parameter]


@dataclass(frozen=True)
class SensorPreset:
    """A validated preset: its values in SI (``values``) and the file's parameters for display."""

    name: str
    kind: str
    description: str
    path: str
    vehicle: Optional[str]
    values: dict
    parameters: dict = field(repr=False, default_factory=dict)


def _check(path, kind, parameters):
    """SI values of the parameters, or InputError naming the parameter."""
    spec = KINDS[kind]
    values = {}
    for name, p in parameters.items():
        where = f"parameters.{name}"
        if name not in spec:
            raise InputError(path, where, f"unknown field for a {kind} (fields: {', '.join(spec)})")
        quantity, rule = spec[name]
        if not p.source.strip():
            raise InputError(
                path, f"{where}.source", "every value needs its source (a datasheet, or why it is assumed)"
            )
        if not isinstance(p.value, (int, float)):
            raise InputError(path, f"{where}.value", f"expected a single number, got {p.value!r}")
        units = UNITS[quantity]
        if p.unit.replace(" ", "") not in units:
            raise InputError(path, f"{where}.unit", f"unit must be one of {', '.join(units)}, got '{p.unit}'")
        value = float(p.value)
        if rule == "positive" and not value > 0.0:
            raise InputError(path, f"{where}.value", f"must be positive, got {value:g}")
        if rule == "not_negative" and value < 0.0:
            raise InputError(path, f"{where}.value", f"must not be negative, got {value:g}")
        si = value * units[p.unit.replace(" ", "")]
        if rule == "probability" and not 0.0 <= si <= 1.0:
            raise InputError(
                path, f"{where}.value", f"must be a probability in [0, 1] (0-100 %), got {value:g} {p.unit}"
            )
        values[name] = si
    for name in spec:
        if name not in values and name not in OPTIONAL.get(kind, ()):
            raise InputError(path, f"parameters.{name}", "Field required")
    water = [name for name in OPTIONAL["dvl"] if name in values] if kind == "dvl" else []
    if len(water) == 1:
        other = (OPTIONAL["dvl"] - set(water)).pop()
        raise InputError(path, f"parameters.{other}", "Field required (water track needs both its noise terms)")
    if kind == "dvl" and not values["max_altitude"] > values["min_altitude"]:
        raise InputError(
            path,
            "parameters.max_altitude",
            f"must exceed min_altitude ({values['min_altitude']:g} m): the DVL has no bottom-lock range",
        )
    return values


def load_sensor(name_or_path, kind=None):
    """Load and validate a sensor preset (a built-in name or a file path).

    Parameters
    ----------
    name_or_path : str or pathlib.Path
        A built-in preset name (``builtin_sensors()``) or a YAML file path.
    kind : str, optional
        The kind it must be (one of KINDS).

    Returns
    -------
    SensorPreset

    Raises
    ------
    InputError
        Naming the file and the field, for any bad value.
    """
    path = resolve_builtin(name_or_path, FOLDER, "sensor")
    data = validate(SensorFile, read_yaml(path), path)
    if kind is not None and data.kind != kind:
        raise InputError(path, "kind", f"expected a {kind} preset, got a {data.kind}")
    values = _check(path, data.kind, data.parameters)
    return SensorPreset(
        name=data.name,
        kind=data.kind,
        description=data.description,
        path=str(path),
        vehicle=data.vehicle,
        values=values,
        parameters=data.parameters,
    )


def builtin_sensors(kind=None):
    """Names of the built-in presets (of one kind, if given)."""
    names = builtin_names(FOLDER)
    if kind is None:
        return names
    return [n for n in names if read_yaml(FOLDER / f"{n}.yaml").get("kind") == kind]


def _record(preset, dt, transceiver):
    """The core settings record of a preset for loop step dt (ValueError from the builders)."""
    v = preset.values
    if preset.kind == "imu":
        return make_imu(
            v["rate"],
            dt,
            v["gyro_noise_density"],
            v["gyro_bias_instability"],
            v["gyro_bias_time_constant"],
            v["gyro_scale_factor"],
            v["accel_noise_density"],
            v["accel_bias_instability"],
            v["accel_bias_time_constant"],
            v["accel_scale_factor"],
        )
    if preset.kind == "dvl":
        return make_dvl(
            v["rate"],
            dt,
            v["noise_fraction"],
            v["noise_floor"],
            v["min_altitude"],
            v["max_altitude"],
            water_track="water_track_noise_fraction" in v,
            water_noise_fraction=v.get("water_track_noise_fraction", 0.0),
            water_noise_floor=v.get("water_track_noise_floor", 0.0),
        )
    if preset.kind == "depth":
        return make_depth(v["rate"], dt, v["full_scale"], v["noise"], v.get("offset", 0.0))
    if preset.kind == "heading":
        return make_heading(v["rate"], dt, v["noise"], v["bias"])
    if preset.kind == "usbl":
        return make_usbl(
            v["rate"],
            dt,
            transceiver,
            v["range_fraction"],
            v["noise_floor"],
            v["latency"],
            v["outlier_probability"],
            v["outlier_sigma"],
        )
    return make_gnss(v["rate"], dt, v["noise"], v["surface_depth"])


_OFF = {
    "dvl": lambda dt: make_dvl(0.0, dt, 0.0, 0.0, 0.0, 1.0),
    "depth": lambda dt: make_depth(0.0, dt, 1.0, 0.0),
    "heading": lambda dt: make_heading(0.0, dt, 0.0, 0.0),
    "usbl": lambda dt: make_usbl(0.0, dt, (0.0, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0, 0.0),
    "gnss": lambda dt: make_gnss(0.0, dt, 0.0, 0.0),
}


def build_suite(
    dt,
    seabed_depth,
    imu,
    dvl=None,
    depth=None,
    heading=None,
    usbl=None,
    gnss=None,
    transceiver=(0.0, 0.0, 0.0),
    gravity=GRAVITY,
):
    """The SuiteSettings record of a set of presets for loop step dt.

    Parameters
    ----------
    dt : float
        Loop step (s).
    seabed_depth : float
        Constant seabed depth (m, NED z of the bottom), for the DVL's altitude.
    imu : str, pathlib.Path or SensorPreset
        The IMU preset (required).
    dvl, depth, heading, usbl, gnss : str, pathlib.Path, SensorPreset or None
        The other presets; None: that sensor is off.
    transceiver : sequence of 3 float
        USBL transceiver position (m, NED).
    gravity : float
        g (m/s^2).

    Raises
    ------
    InputError
        For a bad preset file, or a rate or latency that does not fit dt (naming the
        preset's file and parameter).
    """
    records = {}
    for kind, given in (
        ("imu", imu),
        ("dvl", dvl),
        ("depth", depth),
        ("heading", heading),
        ("usbl", usbl),
        ("gnss", gnss),
    ):
        if given is None:
            records[kind] = _OFF[kind](dt)
            continue
        preset = given if isinstance(given, SensorPreset) else load_sensor(given, kind)
        try:
            records[kind] = _record(preset, dt, transceiver)
        except ValueError as err:
            field_name = str(err).split(":")[0].split(" ")[0].split(".")[-1]
            field_name = {"rate_hz": "rate"}.get(field_name, field_name)
            raise InputError(preset.path, f"parameters.{field_name}", str(err)) from None
    return make_suite(dt, seabed_depth=seabed_depth, gravity=gravity, **records)
