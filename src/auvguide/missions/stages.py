"""A validated mission specification -> every record the closed-loop kernel takes, built once.

The names a mission chooses (``controller.law``, ``reference.mode``, ``actuators.model``,
``current.model``, and the vehicle file's ``model``) are looked up in the stages' registries;
each chosen entry builds its own settings record. Everything checked here is derived from the
entries: which combinations can work (a law's ``commands`` against the actuators', the
actuators' ``delivers`` against the plant's ``input``, the mode's ``task`` against the law's
``tasks``) and which settings do nothing (``check_effects``: a field that no chosen entry
``uses`` and that differs from its default). Every refusal is one InputError naming the field.
"""

from collections import namedtuple

import numpy as np

from ..core.actuators import ACTUATORS
from ..core.control import LAWS
from ..core.control.gains import pose_gains
from ..core.control.tasks import PATH, POSE
from ..core.dynamics import PLANTS
from ..core.environment import CURRENTS
from ..core.guidance import MODES
from ..core.loop import LoopSettings, Stages
from ..core.metrics import MetricSettings, settling_time
from ..core.records import make_record, replace_record
from ..errors import InputError
from ..vehicles.kinds import VEHICLE_KINDS
from .schema import REGISTRIES

Context = namedtuple(
    "Context", ["path", "plant_vehicle", "controller_vehicle", "controller_model", "task", "tau_limits", "waypoints"]
)
Context.__doc__ = """What an entry's ``build(spec, context)`` may use besides the mission file: the
file's path (for errors), the plant's and the controller's vehicle, the controller's model
record, the task (``control.tasks.POSE`` or ``PATH``), the per-axis force limits (inf where
none) and the waypoints (n, 3; NED, m)."""

Chosen = namedtuple("Chosen", ["law", "mode", "actuators", "current", "plant"])

COMMANDS = {"body_force": "a body force (six forces and moments)", "fins": "rudder, stern-plane and propeller settings"}
NEEDS = {
    "body_force": "needs six independent forces and moments",
    "fins": "steers with rudder, stern planes and propeller",
}


def chosen_entries(spec, vehicle, path) -> Chosen:
    """The registry entries a mission chooses (actuators: the vehicle's own unless named)."""
    if vehicle.plant_model not in PLANTS:
        raise InputError(vehicle.path, "model", f"no plant model {vehicle.plant_model!r} is registered")
    actuators = spec.actuators.model or vehicle.actuator_models[0]
    return Chosen(
        LAWS[spec.controller.law],
        MODES[spec.reference.mode],
        ACTUATORS[actuators],
        CURRENTS[spec.current.model],
        PLANTS[vehicle.plant_model],
    )


def _owners():
    """field pattern -> the (selector, name) of every entry (and vehicle kind) that uses it."""
    owners = {}
    for selector, registry in REGISTRIES.items():
        for entry in registry:
            for pattern in entry.uses:
                owners.setdefault(pattern, []).append((selector, entry.name))
    for kind in VEHICLE_KINDS.values():
        for pattern in kind.uses:
            owners.setdefault(pattern, []).append(("vehicle model", kind.name))
    return owners


def _fields(spec, pattern):
    """(dotted field, value, default) for each field a pattern names that the spec has set."""
    *parents, last = pattern.split(".")
    holder = spec
    for name in parents:
        holder = getattr(holder, name)
        if holder is None:  # an absent section sets nothing
            return []
    names = list(type(holder).model_fields) if last == "*" else [last]
    prefix = ".".join(parents)
    return [
        (
            f"{prefix}.{n}" if prefix else n,
            getattr(holder, n),
            type(holder).model_fields[n].get_default(call_default_factory=True),
        )
        for n in names
    ]


def check_effects(spec, chosen: Chosen, vehicle, path):
    """InputError for the first setting that no chosen implementation reads and that differs from
    its default (the file asks for something that would do nothing)."""
    selected = {
        "controller.law": chosen.law.name,
        "reference.mode": chosen.mode.name,
        "actuators.model": chosen.actuators.name,
        "current.model": chosen.current.name,
        "vehicle model": vehicle.plant_model,
    }
    used = set()
    for entry in chosen[:4]:
        used.update(entry.uses)
    used.update(VEHICLE_KINDS[vehicle.plant_model].uses)
    for pattern, owners in _owners().items():
        section = pattern.split(".")[0] + ".*"
        for name, value, default in _fields(spec, pattern):
            if name in used or pattern in used or section in used or value == default:
                continue
            users = sorted({f"{s}: {n}" for s, n in owners})
            now = sorted({f"{s}: {selected[s]}" for s, _ in owners})
            raise InputError(path, name, f"has no effect with {', '.join(now)} (read by {', '.join(users)}); remove it")


def check_combination(spec, chosen: Chosen, vehicle, controller, path):
    """The chosen implementations must fit each other and the vehicle."""
    law, mode, actuators, plant = chosen.law, chosen.mode, chosen.actuators, chosen.plant
    if controller.plant_model != vehicle.plant_model:
        raise InputError(
            path,
            "controller.vehicle",
            f"'{controller.name}' is a {controller.plant_model} vehicle and "
            f"the plant '{vehicle.name}' a {vehicle.plant_model} one: the controller's model must be "
            f"of the plant's kind",
        )
    if actuators.name not in vehicle.actuator_models:
        raise InputError(
            path,
            "actuators.model",
            f"vehicle '{vehicle.name}' has no {actuators.name} actuators "
            f"(it has: {', '.join(vehicle.actuator_models)})",
        )
    if actuators.trait("delivers") != plant.trait("input"):
        raise InputError(
            path,
            "actuators.model",
            f"{actuators.name} deliver {COMMANDS[actuators.trait('delivers')]}, "
            f"but '{vehicle.name}' is driven by {COMMANDS[plant.trait('input')]}",
        )
    if law.trait("commands") != actuators.trait("commands"):
        fits = LAWS.names(commands=actuators.trait("commands"))
        raise InputError(
            path,
            "controller.law",
            f"{law.name} {NEEDS[law.trait('commands')]}, but '{vehicle.name}' "
            f"{actuators.trait('actuates')}; the controllers that can drive it: {', '.join(fits)}",
        )
    if mode.trait("task") not in law.trait("tasks"):
        modes = [m.name for m in MODES if m.trait("task") in law.trait("tasks")]
        raise InputError(
            path,
            "reference.mode",
            f"the {law.name} law does not do the {mode.trait('task')} task of "
            f"mode {mode.name}: use {' or '.join(modes)}",
        )
    if spec.current.frame not in plant.trait("current_frames", ("ned",)):
        raise InputError(
            path,
            "current.frame",
            f"the {plant.name} plant of '{vehicle.name}' takes the current in "
            f"{' or '.join(plant.trait('current_frames', ('ned',)))}, not {spec.current.frame}",
        )
    if spec.simulation.control == "continuous":
        if not law.trait("continuous", False):
            raise InputError(path, "simulation.control", f"the {law.name} law runs at control samples only")
        if actuators.name != "ideal":
            raise InputError(
                path, "simulation.control", "continuous control needs the ideal actuator (actuators.model: ideal)"
            )


def loop_record(spec, path):
    """LoopSettings: the step, the step budget, the control and recording periods."""
    sim = spec.simulation
    control_every = 1
    if sim.control_period_s is not None:
        control_every = int(round(sim.control_period_s / sim.dt_s))
        if control_every < 1 or abs(control_every * sim.dt_s - sim.control_period_s) > 1e-9 * sim.control_period_s:
            raise InputError(
                path,
                "simulation.control_period_s",
                f"must be a whole multiple of dt_s = {sim.dt_s}, got {sim.control_period_s}",
            )
    return make_record(
        LoopSettings,
        dt=sim.dt_s,
        n_steps_max=int(np.ceil(sim.time_limit_s / sim.dt_s - 1e-9)),
        control_every=control_every,
        continuous=sim.control == "continuous",
        record_every=sim.record_every,
        stop_when_done=sim.stop_when_done,
    )


def controller_scales(spec) -> dict:
    """The controller section's model-error scales, by name (``mass``, ``damping``, ...)."""
    c = spec.controller
    return {
        name: getattr(c, f"{name}_scale") for name in ("mass", "inertia", "damping", "added_mass", "weight", "buoyancy")
    }


def nominal_gains(spec):
    """(omega_n, zeta) arrays of the law's PD gains (either form: K_p = omega_n^2, K_d = 2 zeta
    omega_n), or None for a mission without them."""
    g = spec.gains
    if g is None or (g.alpha is None and g.natural_frequency_rad_s is None):
        return None
    kp, kd = pose_gains(g)
    w = np.sqrt(kp)
    return w, kd / (2.0 * w)


def _settle_time(spec):
    """The metrics' settling time (core/metrics.py: settling_time); infinite without PD gains."""
    gains = nominal_gains(spec)
    return np.inf if gains is None else settling_time(*gains)


def build_stages(spec, vehicle, controller, waypoints, path) -> Stages:
    """The Stages of a validated mission (vehicle: the plant's; controller: the controller's
    model of it, model errors applied: ``controller_scales``)."""
    chosen = chosen_entries(spec, vehicle, path)
    check_combination(spec, chosen, vehicle, controller, path)
    check_effects(spec, chosen, vehicle, path)
    if spec.saturation and vehicle.tau_limits is None:
        raise InputError(path, "saturation", f"vehicle '{vehicle.name}' gives no force_limits/moment_limits")
    limits = vehicle.tau_limits if vehicle.tau_limits is not None else np.full(6, np.inf)
    context = Context(
        path=path,
        plant_vehicle=vehicle,
        controller_vehicle=controller,
        controller_model=controller.plant_record(),
        task=POSE if chosen.mode.trait("task") == "pose" else PATH,
        tau_limits=limits,
        waypoints=waypoints,
    )
    plant = vehicle.plant_record()
    if len(chosen.plant.trait("current_frames", ("ned",))) > 1:
        plant = chosen.plant.trait("with_current_frame")(plant, spec.current.frame)
    if spec.simulation.attitude == "quaternion":
        plant = replace_record(plant, quaternion=True)
    return Stages(
        plant=plant,
        controller_model=context.controller_model,
        control=chosen.law.build(spec, context),
        guidance=chosen.mode.build(spec, context),
        waypoints=waypoints,
        actuators=chosen.actuators.build(spec, context),
        environment=chosen.current.build(spec, context),
        metrics=make_record(
            MetricSettings,
            pose_task=chosen.mode.trait("task") == "pose",
            settle_time=_settle_time(spec),
        ),
        loop=loop_record(spec, path),
    )
