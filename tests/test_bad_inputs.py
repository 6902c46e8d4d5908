"""Bad input of every kind: missions, vehicles, campaigns, command-line arguments and output paths.

Every case runs the command line in-process (typer's CliRunner) from an empty folder and
asserts the same contract: exit code 2, exactly one line of output, no traceback, the
wrong field named in that line, and nothing created. A second part mutates the built-in
files at random (Hypothesis) and asserts that a wrong type in a number's place is always
refused with the field named, and that no mutation ever escapes as anything but one
InputError line."""

import copy
import os
import re
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from auvguide.campaign import load_campaign
from auvguide.cli import app
from auvguide.errors import InputError
from auvguide.missions import load_mission
from auvguide.vehicles import load_vehicle

SRC = Path(__file__).resolve().parents[1] / "src" / "auvguide"
CASE1 = yaml.safe_load((SRC / "missions" / "case1.yaml").read_text())
CASE1_CURRENT = yaml.safe_load((SRC / "missions" / "case1-current.yaml").read_text())
PAPER = yaml.safe_load((SRC / "vehicles" / "paper.yaml").read_text())
ROBUSTNESS = yaml.safe_load((SRC / "campaign" / "case1-robustness.yaml").read_text())


# ----------------------------------------------------------------------------- building cases


def at(data, path, value):
    """data with path ("a.b.0") set to value (a copy); missing sections are created."""
    data = copy.deepcopy(data)
    *keys, last = path.split(".")
    node = data
    for k in keys:
        node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return data


def without(data, path):
    data = copy.deepcopy(data)
    *keys, last = path.split(".")
    node = data
    for k in keys:
        node = node[k]
    del node[last]
    return data


def dump(data):
    return yaml.safe_dump(data, sort_keys=False)


class Case:
    """One bad input: files to write (name -> text), the command line, the field the error must name."""

    def __init__(self, ident, files, args, field):
        self.id, self.files, self.args, self.field = ident, files, args, field


def mission(ident, data, field, base=None, extra_files=None):
    text = data if isinstance(data, str) else dump(data)
    return Case(f"mission-{ident}", {"mission.yaml": text, **(extra_files or {})}, ["run", "mission.yaml"], field)


def vehicle(ident, data, field):
    text = data if isinstance(data, str) else dump(data)
    files = {"vehicle.yaml": text, "mission.yaml": dump(at(CASE1, "vehicle", "vehicle.yaml"))}
    return [
        Case(f"vehicle-{ident}", files, ["vehicles", "vehicle.yaml"], field),
        Case(f"vehicle-in-mission-{ident}", files, ["run", "mission.yaml"], field),
    ]


SHORT_CAMPAIGN = {
    "name": "bad",
    "mission": "case1-current",
    "runs": 10,
    "seed": 1,
    "parameters": {"controller.mass_scale": {"uniform": [0.8, 1.2]}},
}


def campaign(ident, data, field, args=()):
    text = data if isinstance(data, str) else dump(data)
    return Case(f"campaign-{ident}", {"campaign.yaml": text}, ["campaign", "campaign.yaml", *args], field)


def param(dist, path="controller.mass_scale", base=SHORT_CAMPAIGN):
    return at(base, "parameters", {path: dist})


GAINS6 = "gains.natural_frequency_rad_s"

MISSIONS = [
    # numbers: no booleans, no strings, nothing silently converted
    mission("dt-true", at(CASE1, "simulation.dt_s", True), "simulation.dt_s"),
    mission("dt-string", at(CASE1, "simulation.dt_s", "0.01"), "simulation.dt_s"),
    mission("dt-null", at(CASE1, "simulation.dt_s", None), "simulation.dt_s"),
    mission("dt-list", at(CASE1, "simulation.dt_s", [0.01]), "simulation.dt_s"),
    mission("time-limit-string", at(CASE1, "simulation.time_limit_s", "1000"), "simulation.time_limit_s"),
    mission("record-every-true", at(CASE1, "simulation.record_every", True), "simulation.record_every"),
    mission("record-every-float", at(CASE1, "simulation.record_every", 1.5), "simulation.record_every"),
    mission("record-every-zero", at(CASE1, "simulation.record_every", 0), "simulation.record_every"),
    mission("radius-string", at(CASE1, "acceptance_radius_m", "0.1"), "acceptance_radius_m"),
    mission("radius-true", at(CASE1, "acceptance_radius_m", True), "acceptance_radius_m"),
    mission("waypoint-string", at(CASE1, "waypoints_m.1.0", "20"), "waypoints_m[2][1]"),
    mission("waypoint-bool", at(CASE1, "waypoints_m.2.2", False), "waypoints_m[3][3]"),
    mission("waypoint-two-numbers", at(CASE1, "waypoints_m.1", [1.0, 2.0]), "waypoints_m[2]"),
    mission("waypoint-inf", at(CASE1, "waypoints_m.3.1", float("inf")), "waypoints_m[4][2]"),
    mission("position-bool", at(CASE1, "initial_state.position_m", [True, 0, 0]), "initial_state.position_m[1]"),
    mission("attitude-four", at(CASE1, "initial_state.attitude_deg", [0, 0, 0, 0]), "initial_state.attitude_deg"),
    mission("gain-string", at(CASE1, GAINS6, ["0.15"] * 3 + [1.0] * 3), GAINS6),
    mission("damping-true", at(CASE1, "gains.damping_ratio", [True] * 6), "gains.damping_ratio"),
    mission("gain-five", at(CASE1, GAINS6, [0.15] * 5), GAINS6),
    mission("integral-negative", at(CASE1, "gains.integral_gain", [-1.0] * 6), "gains.integral_gain"),
    mission("mass-scale-string", at(CASE1, "controller.mass_scale", "1.2"), "controller.mass_scale"),
    mission("mass-scale-true", at(CASE1, "controller.mass_scale", True), "controller.mass_scale"),
    mission("mass-scale-1e308", at(CASE1, "controller.mass_scale", 1e308), "controller.mass_scale"),
    mission("mass-scale-zero", at(CASE1, "controller.mass_scale", 0.0), "controller.mass_scale"),
    mission("saturation-yes", at(CASE1, "saturation", "yes"), "saturation"),
    mission("saturation-one", at(CASE1, "saturation", 1), "saturation"),
    mission("stop-when-done-no", at(CASE1, "simulation.stop_when_done", "no"), "simulation.stop_when_done"),
    mission("feedforward-one", at(CASE1, "controller.feedforward_current", 1), "controller.feedforward_current"),
    mission("seed-true", at(CASE1_CURRENT, "current.seed", True), "current.seed"),
    mission("seed-float", at(CASE1_CURRENT, "current.seed", 1.5), "current.seed"),
    mission("current-mean-string", at(CASE1_CURRENT, "current.speed_m_s.mean", "0.4"), "current.speed_m_s.mean"),
    mission("max-pitch-string", at(CASE1, "reference.max_pitch_deg", "80"), "reference.max_pitch_deg"),
    mission("max-pitch-90", at(CASE1, "reference.max_pitch_deg", 90.0), "reference.max_pitch_deg"),
    mission("hold-radius-true", at(CASE1, "reference.los_hold_radius_m", True), "reference.los_hold_radius_m"),
    # duplicate keys: refused, not "the last wins"
    mission("duplicate-name", "name: a\n" + dump(CASE1), "name"),
    mission("duplicate-dt", dump(CASE1).replace("  dt_s: 0.01\n", "  dt_s: 0.01\n  dt_s: 0.02\n"), "simulation.dt_s"),
    mission("duplicate-gains", dump(CASE1) + "gains: {alpha: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}\n", "gains"),
    mission(
        "duplicate-mean",
        dump(CASE1_CURRENT).replace("    mean: 0.4\n", "    mean: 0.4\n    mean: 0.5\n"),
        "current.speed_m_s.mean",
    ),
    # names become folders: a documented character set, never a path
    mission("name-escape", at(CASE1, "name", "../../escape"), "name"),
    mission("name-empty", at(CASE1, "name", ""), "name"),
    mission("name-nested", at(CASE1, "name", "a/b"), "name"),
    mission("name-absolute", at(CASE1, "name", "/tmp/x"), "name"),
    mission("name-hidden", at(CASE1, "name", ".hidden"), "name"),
    mission("name-dotdot", at(CASE1, "name", ".."), "name"),
    mission("name-space", at(CASE1, "name", "my mission"), "name"),
    mission("name-backslash", at(CASE1, "name", "a\\b"), "name"),
    mission("name-number", at(CASE1, "name", 123), "name"),
    mission("name-null", at(CASE1, "name", None), "name"),
    mission("name-long", at(CASE1, "name", "x" * 101), "name"),
    mission("name-dash", at(CASE1, "name", "-rf"), "name"),
    # sizes: refused before anything is allocated, with the way out
    mission("time-limit-1e308", at(CASE1, "simulation.time_limit_s", 1e308), "simulation.time_limit_s"),
    mission("dt-1e-9", at(CASE1, "simulation.dt_s", 1e-9), "simulation.time_limit_s"),
    mission("dt-1e-300", at(CASE1, "simulation.dt_s", 1e-300), "simulation.time_limit_s"),
    mission(
        "samples-1e7-s",
        at(at(CASE1, "simulation.time_limit_s", 1e7), "simulation.record_every", 1),
        "simulation.record_every",
    ),
    mission(
        "samples-record-2",
        at(at(CASE1, "simulation.time_limit_s", 1e5), "simulation.record_every", 2),
        "simulation.record_every",
    ),
    # settings that would do nothing
    mission("speed-without-current", at(CASE1, "current.speed_m_s", {"mean": 0.5}), "speed_m_s"),
    mission("direction-without-current", at(CASE1, "current.direction_deg", 45.0), "direction_deg"),
    mission("vertical-without-current", at(CASE1, "current.vertical_angle_deg", {"mean": 5.0}), "vertical_angle_deg"),
    mission("mu-on-constant", at(CASE1_CURRENT, "current.model", "constant"), "speed_m_s.mu_per_s"),
    mission(
        "noise-on-constant",
        at(at(CASE1, "current.model", "constant"), "current.direction_deg", {"mean": 10.0, "noise_intensity": 1.0}),
        "direction_deg.noise_intensity",
    ),
    mission("cruise-speed-in-paper-mode", at(CASE1, "reference.cruise_speed_m_s", 2.0), "cruise_speed_m_s"),
    mission(
        "bandwidth-in-paper-mode", at(CASE1, "reference.attitude_bandwidth_rad_s", 0.5), "attitude_bandwidth_rad_s"
    ),
    mission(
        "fixed-attitude-in-paper-mode", at(CASE1, "reference.fixed_attitude_deg", [0, 0, 90]), "fixed_attitude_deg"
    ),
    mission(
        "fixed-attitude-in-smooth-mode",
        at(CASE1_CURRENT, "reference.fixed_attitude_deg", [0, 0, 90]),
        "fixed_attitude_deg",
    ),
    mission(
        "max-pitch-in-fixed-mode",
        at(at(CASE1, "reference.mode", "fixed"), "reference.max_pitch_deg", 60.0),
        "max_pitch_deg",
    ),
    mission(
        "period-with-continuous",
        at(at(CASE1, "simulation.control", "continuous"), "simulation.control_period_s", 0.05),
        "simulation.control_period_s",
    ),
    # the current's natural syntax works; what is wrong with it is taught, without class names
    mission("speed-word", at(at(CASE1, "current.model", "constant"), "current.speed_m_s", "fast"), "speed_m_s"),
    mission("speed-list", at(at(CASE1, "current.model", "constant"), "current.speed_m_s", [0.5]), "speed_m_s"),
    mission("speed-true", at(at(CASE1, "current.model", "constant"), "current.speed_m_s", True), "speed_m_s"),
    mission("speed-negative", at(at(CASE1, "current.model", "constant"), "current.speed_m_s", -0.5), "speed_m_s"),
    mission("model-capitalized", at(CASE1, "current.model", "Constant"), "current.model"),
    mission(
        "vertical-100",
        at(at(CASE1, "current.model", "constant"), "current.vertical_angle_deg", 100.0),
        "vertical_angle_deg",
    ),
    # paths inside a file are resolved from that file, and the tried path is named
    mission("vehicle-missing", at(CASE1, "vehicle", "vehicles/missing.yaml"), "vehicle"),
    mission("controller-vehicle-missing", at(CASE1, "controller.vehicle", "nowhere.yaml"), "controller.vehicle"),
    mission("vehicle-folder", at(CASE1, "vehicle", "sub"), "vehicle", extra_files={"sub/keep.txt": "x"}),
    mission("vehicle-number", at(CASE1, "vehicle", 5), "vehicle"),
    # structure
    mission("not-a-mapping", "- 1\n- 2\n", "mission.yaml"),
    mission("empty-file", "", "mission.yaml"),
    mission("bad-yaml", "name: [unclosed\n", "line"),
    mission("tab-indent", "name: a\n\tgains: 1\n", "line"),
    mission("waypoints-mapping", at(CASE1, "waypoints_m", {"a": 1}), "waypoints_m"),
    mission(
        "alpha-eleven", at(without(at(CASE1, "gains", {}), "gains"), "gains", {"alpha": [1.0] * 11}), "gains.alpha"
    ),
    mission("both-gain-forms", at(CASE1, "gains.alpha", [1.0] * 12), "gains"),
    mission("unknown-nested", at(CASE1, "simulation.dt", 0.01), "simulation.dt"),
    mission("frame-unknown", at(CASE1, "frame", "enu"), "frame"),
    mission("period-not-multiple", at(CASE1, "simulation.control_period_s", 0.015), "simulation.control_period_s"),
    mission("gains-missing", without(CASE1, "gains"), "gains"),
]


def _vehicle_value(name, value):
    return at(PAPER, f"parameters.{name}.value", value)


VEHICLES = [
    c
    for group in [
        vehicle("mass-true", _vehicle_value("mass", True), "parameters.mass"),
        vehicle("mass-string", _vehicle_value("mass", "188.43"), "parameters.mass"),
        vehicle("mass-list", _vehicle_value("mass", [1.0, 2.0]), "parameters.mass"),
        vehicle("mass-1e308", _vehicle_value("mass", 1e308), "parameters.mass"),
        vehicle("mass-1e-300", _vehicle_value("mass", 1e-300), "parameters.mass"),
        vehicle("mass-zero", _vehicle_value("mass", 0.0), "parameters.mass"),
        vehicle("weight-inf", _vehicle_value("weight", float("inf")), "parameters.weight"),
        vehicle("buoyancy-negative", _vehicle_value("buoyancy", -1.0), "parameters.buoyancy"),
        vehicle("inertia-2x2", _vehicle_value("inertia", [[1.0, 0.0], [0.0, 1.0]]), "parameters.inertia"),
        vehicle("inertia-too-small-for-cg", _vehicle_value("inertia", [0.01, 0.01, 0.01]), "parameters.inertia"),
        vehicle("cg-far-away", _vehicle_value("center_of_gravity", [0.0, 0.0, 10.0]), "parameters.inertia"),
        vehicle("cg-two", _vehicle_value("center_of_gravity", [0.0, 0.0]), "parameters.center_of_gravity"),
        vehicle("cg-string", _vehicle_value("center_of_gravity", "0 0 0"), "parameters.center_of_gravity"),
        vehicle("added-mass-negative", _vehicle_value("added_mass", [-1000.0] * 6), "parameters.added_mass"),
        vehicle("damping-negative", _vehicle_value("linear_damping", [-1.0] * 6), "parameters.linear_damping"),
        vehicle("damping-1e13", _vehicle_value("quadratic_damping", [1e13] * 6), "parameters.quadratic_damping"),
        vehicle("force-limits-zero", _vehicle_value("force_limits", [300.0, 0.0, 300.0]), "parameters.force_limits"),
        vehicle("moment-limits-negative", _vehicle_value("moment_limits", [-150.0] * 3), "parameters.moment_limits"),
        vehicle("unit-wrong", at(PAPER, "parameters.mass.unit", "lb"), "parameters.mass"),
        vehicle("unit-missing", without(PAPER, "parameters.mass.unit"), "parameters.mass.unit"),
        vehicle("assumption-yes", at(PAPER, "parameters.mass.assumption", "yes"), "parameters.mass.assumption"),
        vehicle("source-number", at(PAPER, "parameters.mass.source", 5), "parameters.mass.source"),
        vehicle(
            "duplicate-parameter",
            dump(PAPER).replace("  mass:\n", "  mass:\n    value: 1.0\n    unit: kg\n    source: x\n  mass:\n", 1),
            "parameters.mass",
        ),
        vehicle(
            "unknown-parameter",
            at(PAPER, "parameters.hull_volume", {"value": 1.0, "unit": "m^3", "source": "x"}),
            "parameters.hull_volume",
        ),
    ]
    for c in group
]


CAMPAIGNS = [
    campaign("runs-true", at(SHORT_CAMPAIGN, "runs", True), "runs"),
    campaign("runs-string", at(SHORT_CAMPAIGN, "runs", "10"), "runs"),
    campaign("runs-float", at(SHORT_CAMPAIGN, "runs", 1.5), "runs"),
    campaign("runs-1e12", at(SHORT_CAMPAIGN, "runs", 1_000_000_000_000), "runs"),
    campaign("runs-zero", at(SHORT_CAMPAIGN, "runs", 0), "runs"),
    campaign("seed-negative", at(SHORT_CAMPAIGN, "seed", -1), "seed"),
    campaign("seed-true", at(SHORT_CAMPAIGN, "seed", True), "seed"),
    campaign("seed-string", at(SHORT_CAMPAIGN, "seed", "1"), "seed"),
    campaign("name-escape", at(SHORT_CAMPAIGN, "name", "../x"), "name"),
    campaign("name-empty", at(SHORT_CAMPAIGN, "name", ""), "name"),
    campaign("name-nested", at(SHORT_CAMPAIGN, "name", "a/b"), "name"),
    campaign("chunk-size-huge", at(SHORT_CAMPAIGN, "chunk_size", 1_000_000_000), "chunk_size"),
    campaign("duplicate-key", "runs: 5\n" + dump(SHORT_CAMPAIGN), "runs"),
    campaign(
        "duplicate-parameter",
        dump(SHORT_CAMPAIGN) + "  controller.mass_scale: {uniform: [0.9, 1.1]}\n",
        "parameters.controller.mass_scale",
    ),
    campaign(
        "grid-1e12",
        at(
            SHORT_CAMPAIGN,
            "parameters",
            {
                f"initial_state.{f}.{i}": {"grid": list(range(100))}
                for f in ("position_m", "velocity_m_s")
                for i in range(3)
            },
        ),
        "parameters",
    ),
    campaign("uniform-three", param({"uniform": [0.9, 1.0, 1.1]}), "parameters.controller.mass_scale"),
    campaign("uniform-one", param({"uniform": [0.9]}), "parameters.controller.mass_scale"),
    campaign("uniform-string", param({"uniform": ["a", "b"]}), "parameters.controller.mass_scale"),
    campaign("uniform-bool", param({"uniform": [True, 2]}), "parameters.controller.mass_scale"),
    campaign(
        "normal-std-two-on-three",
        param({"normal": {"mean": 0.0, "std": [1.0, 1.0]}, "apply": "offset"}, "initial_state.position_m"),
        "parameters.initial_state.position_m",
    ),
    campaign(
        "uniform-two-on-six",
        param({"uniform": [[0.9, 0.9], [1.1, 1.1]], "apply": "scale"}, GAINS6),
        f"parameters.{GAINS6}",
    ),
    campaign("normal-std-string", param({"normal": {"mean": 1.0, "std": "0.1"}}), "parameters.controller.mass_scale"),
    campaign("normal-mean-bool", param({"normal": {"mean": True, "std": 0.1}}), "parameters.controller.mass_scale"),
    campaign(
        "normal-min-above-max",
        param({"normal": {"mean": 1.0, "std": 0.1, "min": 1.2, "max": 0.8}}),
        "parameters.controller.mass_scale",
    ),
    campaign(
        "choice-negative-weights",
        param({"choice": {"values": [1.0, 2.0], "weights": [-1, 2]}}),
        "parameters.controller.mass_scale",
    ),
    campaign("choice-empty", param({"choice": []}), "parameters.controller.mass_scale"),
    campaign("grid-empty", param({"grid": []}), "parameters.controller.mass_scale"),
    campaign("grid-invalid-value", param({"grid": [1.0, -1.0]}), "parameters.controller.mass_scale"),
    campaign("apply-unknown", param({"uniform": [0.9, 1.1], "apply": "times"}), "parameters.controller.mass_scale"),
    campaign(
        "scale-a-word", param({"uniform": [0.9, 1.1], "apply": "scale"}, "reference.mode"), "parameters.reference.mode"
    ),
    campaign(
        "current-on-no-current",
        param({"uniform": [0.3, 0.5]}, "current.speed_m_s.mean", at(SHORT_CAMPAIGN, "mission", "case1")),
        "parameters.current.speed_m_s.mean",
    ),
    campaign(
        "current-offset-on-no-current",
        param(
            {"normal": {"mean": 0.0, "std": 5.0}, "apply": "offset"},
            "current.direction_deg.mean",
            at(SHORT_CAMPAIGN, "mission", "case1"),
        ),
        "parameters.current.direction_deg.mean",
    ),
    campaign(
        "cruise-speed-in-paper-mode",
        param({"uniform": [1.0, 2.0]}, "reference.cruise_speed_m_s", at(SHORT_CAMPAIGN, "mission", "case1")),
        "parameters.reference.cruise_speed_m_s",
    ),
    campaign("unknown-path", param({"uniform": [0.9, 1.1]}, "controller.mass"), "parameters.controller.mass"),
    campaign(
        "component-out-of-range",
        param({"uniform": [0, 1]}, "initial_state.attitude_deg[4]"),
        "parameters.initial_state.attitude_deg[4]",
    ),
    campaign(
        "component-of-a-number",
        param({"uniform": [0, 1]}, "controller.mass_scale.1"),
        "parameters.controller.mass_scale.1",
    ),
    campaign(
        "override-dt-true", at(SHORT_CAMPAIGN, "overrides", {"simulation.dt_s": True}), "overrides.simulation.dt_s"
    ),
    campaign("override-name-escape", at(SHORT_CAMPAIGN, "overrides", {"name": "../x"}), "overrides.name"),
    campaign(
        "override-huge-time",
        at(SHORT_CAMPAIGN, "overrides", {"simulation.time_limit_s": 1e308}),
        "overrides.simulation.time_limit_s",
    ),
    campaign("mission-missing", at(SHORT_CAMPAIGN, "mission", "missions/nope.yaml"), "mission"),
    campaign("current-seed-per-run", param({"choice": [1, 2]}, "current.seed"), "parameters.current.seed"),
    campaign(
        "overlapping-parameters",
        at(
            SHORT_CAMPAIGN,
            "parameters",
            {
                "initial_state.position_m": {"uniform": [[0, 0, 0], [1, 1, 1]]},
                "initial_state.position_m.1": {"uniform": [0, 1]},
            },
        ),
        "parameters.initial_state.position_m.1",
    ),
    campaign(
        "weights-bool",
        param({"choice": {"values": [1.0, 2.0], "weights": [True, 1]}}),
        "parameters.controller.mass_scale",
    ),
    campaign("report-worst-zero", at(SHORT_CAMPAIGN, "report", {"worst_runs": 0}), "report.worst_runs"),
]

ROBUST = ["campaign", "case1-robustness"]
CLI_ARGS = [
    Case("cli-runs-word", {}, [*ROBUST, "--runs", "abc"], "--runs"),
    Case("cli-runs-zero", {}, [*ROBUST, "--runs", "0"], "--runs"),
    Case("cli-runs-negative", {}, [*ROBUST, "--runs", "-3"], "--runs"),
    Case("cli-runs-too-many", {}, [*ROBUST, "--runs", "100000000000"], "--runs"),
    Case("cli-workers-zero", {}, [*ROBUST, "--workers", "0"], "--workers"),
    Case("cli-workers-word", {}, [*ROBUST, "--workers", "two"], "--workers"),
    Case("cli-workers-and-scheduler", {}, [*ROBUST, "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers"),
    Case("cli-unknown-option", {}, ["run", "case1", "--bogus"], "--bogus"),
    Case("cli-run-nothing", {}, ["run"], "--from-campaign"),
    Case("cli-run-both", {"x.sqlite": ""}, ["run", "case1", "--from-campaign", "x.sqlite", "1"], "--from-campaign"),
    Case("cli-from-campaign-missing", {}, ["run", "--from-campaign", "none.sqlite", "1"], "none.sqlite"),
    Case(
        "cli-from-campaign-not-a-db",
        {"junk.sqlite": "not a database\n" * 200},
        ["run", "--from-campaign", "junk.sqlite", "1"],
        "junk.sqlite",
    ),
    Case("cli-from-campaign-word", {}, ["run", "--from-campaign", "x.sqlite", "one"], "--from-campaign"),
    Case("cli-unknown-mission", {}, ["run", "case9"], "case9"),
    Case("cli-unknown-campaign", {}, ["campaign", "case9-robustness"], "case9-robustness"),
    Case("cli-unknown-vehicle", {}, ["vehicles", "submarine"], "submarine"),
    Case("cli-unknown-command", {}, ["simulate", "case1"], "simulate"),
    Case("cli-mission-is-a-folder", {"m.yaml/keep": "x"}, ["run", "m.yaml"], "m.yaml"),
]

OUTPUTS = [
    Case("out-is-a-file", {"taken": "x"}, ["run", "case1", "--out", "taken"], "--out"),
    Case("out-under-a-file", {"taken": "x"}, ["run", "case1", "--out", "taken/run"], "--out"),
    Case("out-deep-under-a-file", {"taken": "x"}, ["run", "case1", "--out", "taken/a/b/c"], "--out"),
    Case("out-empty", {}, ["run", "case1", "--out", ""], "--out"),
    Case("out-blank", {}, ["run", "case1", "--out", "  "], "--out"),
    Case("campaign-out-is-a-file", {"taken": "x"}, [*ROBUST, "--runs", "2", "--out", "taken"], "--out"),
    Case("campaign-out-under-a-file", {"taken": "x"}, [*ROBUST, "--runs", "2", "--out", "taken/c"], "--out"),
    Case("campaign-out-empty", {}, [*ROBUST, "--runs", "2", "--out", ""], "--out"),
    Case(
        "campaign-out-not-a-campaign-db",
        {"c/campaign.sqlite": "garbage" * 100},
        [*ROBUST, "--runs", "2", "--out", "c", "--resume"],
        "campaign.sqlite",
    ),
    Case("default-folder-is-a-file", {"results": "x"}, ["run", "case1"], "--out"),
    Case("campaign-default-folder-under-a-file", {"results": "x"}, [*ROBUST, "--runs", "2"], "--out"),
]

CASES = MISSIONS + VEHICLES + CAMPAIGNS + CLI_ARGS + OUTPUTS


def test_the_corpus_is_large():
    assert len(CASES) >= 150, len(CASES)
    assert len({c.id for c in CASES}) == len(CASES)


def tree(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input(case, tmp_path, monkeypatch):
    for name, text in case.files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    monkeypatch.chdir(tmp_path)
    before = tree(tmp_path)
    result = CliRunner().invoke(app, case.args)
    output = result.stdout + result.stderr
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert result.exit_code == 2, output
    lines = [line for line in output.splitlines() if line.strip()]
    assert len(lines) == 1, output
    line = lines[0]
    assert line.startswith("error: "), line
    assert "Traceback" not in output
    assert case.field in line, f"{case.field!r} not named in: {line}"
    assert not re.search(r"\b(SpeedProcess|Process|MissionFile|VehicleFile|CampaignFile|Distribution)\b", line), line
    assert tree(tmp_path) == before, "something was created"


def test_errors_keep_their_brackets(tmp_path, monkeypatch):
    """Rich markup must not eat the teaching part of a message ("expected [low, high], got ...")."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "c.yaml").write_text(dump(param({"uniform": [0.9, 1.0, 1.1]})))
    r = CliRunner().invoke(app, ["campaign", "c.yaml"])
    assert "expected [low, high], got [0.9, 1.0, 1.1]" in r.stderr, r.stderr


def test_vehicle_path_is_resolved_from_the_mission_file(tmp_path, monkeypatch):
    (tmp_path / "sub" / "vehicles").mkdir(parents=True)
    (tmp_path / "sub" / "vehicles" / "v.yaml").write_text(dump(PAPER))
    mission = tmp_path / "sub" / "mission.yaml"
    mission.write_text(dump(at(CASE1, "vehicle", "vehicles/v.yaml")))
    monkeypatch.chdir(tmp_path)  # not the mission's folder
    m = load_mission("sub/mission.yaml")
    assert Path(m.vehicle.path).resolve() == tmp_path / "sub" / "vehicles" / "v.yaml"
    mission.write_text(dump(at(CASE1, "vehicle", "vehicles/w.yaml")))
    with pytest.raises(InputError, match=re.escape(f"tried {Path('sub') / 'vehicles' / 'w.yaml'}")):
        load_mission("sub/mission.yaml")


def test_constant_current_scalar_form():
    from auvguide.batch import variant

    m = variant("case1", {"current": {"model": "constant", "speed_m_s": 0.5, "direction_deg": 45}})
    assert m.spec.current.speed_m_s.mean == 0.5 and m.spec.current.direction_deg.mean == 45.0
    long_form = variant(
        "case1", {"current": {"model": "constant", "speed_m_s": {"mean": 0.5}, "direction_deg": {"mean": 45.0}}}
    )
    assert (m.stages.environment == long_form.stages.environment).all()


# ----------------------------------------------------------------------------- random mutations


def leaves(data, prefix=""):
    """(dotted path, value) of every leaf of a YAML tree."""
    if isinstance(data, dict):
        for k, v in data.items():
            yield from leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from leaves(v, f"{prefix}.{i}")
    else:
        yield prefix, data


def set_leaf(data, path, value):
    data = copy.deepcopy(data)
    keys = _split_keys(data, path)
    node = data
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return data


def _split_keys(data, path):
    """Keys of a leaf path; campaign parameter names contain dots themselves."""
    keys, node, parts = [], data, path.split(".")
    while parts:
        if isinstance(node, list):
            k = int(parts.pop(0))
        else:
            for n in range(len(parts), 0, -1):
                if ".".join(parts[:n]) in node:
                    k = ".".join(parts[:n])
                    parts = parts[n:]
                    break
        keys.append(k)
        node = node[k]
    return keys


FILES = {
    "mission": (CASE1_CURRENT, load_mission),
    "vehicle": (PAPER, load_vehicle),
    "campaign": (ROBUSTNESS, load_campaign),
}
NUMBER_LEAVES = [
    (kind, path)
    for kind, (data, _) in FILES.items()
    for path, v in leaves(data)
    if isinstance(v, (int, float)) and not isinstance(v, bool)
]
WRONG_TYPES = st.one_of(
    st.booleans(), st.sampled_from(["0.5", "1", "", "yes"]), st.none(), st.just({"x": 1}), st.just([[1.0]])
)


def load(kind, data, folder):
    path = folder / f"{kind}.yaml"
    text = dump(data)
    path.write_text(text)
    os.utime(path, ns=(0, hash(text) & 0x7FFFFFFFFFFF))  # a new version for the vehicle cache
    return FILES[kind][1](str(path))


def related(field, path):
    """field names path, a section holding it, or (inside a distribution) the parameter; the
    field numbers list items from 1 (``[1]``), the path by their 0-based positions."""
    field = re.sub(r"\[(\d+)\]", lambda m: f".{int(m[1]) - 1}", field)
    path = path.replace("[", ".").replace("]", "")
    return field == path or path.startswith(field + ".") or field.startswith(path + ".")


@pytest.mark.slow
@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(leaf=st.sampled_from(NUMBER_LEAVES), value=WRONG_TYPES)
def test_a_wrong_type_in_a_number_is_refused_with_its_field(tmp_path, leaf, value):
    kind, path = leaf
    data = set_leaf(FILES[kind][0], path, value)
    with pytest.raises(InputError) as info:
        load(kind, data, tmp_path)
    err = info.value
    assert "\n" not in str(err)
    assert related(err.field, path) or (
        kind == "campaign" and err.field.startswith("parameters") and path.startswith("parameters")
    ), (path, str(err))


def mutations():
    """A structural change to one of the built-in files: delete a key, add an unknown one, set a leaf
    to an extreme or odd value, or replace a whole section."""
    extreme = st.sampled_from([0, -1, 1e308, -1e308, 1e-300, float("nan"), float("inf"), 2**63, "", "../x", [], {}])
    return st.tuples(
        st.sampled_from(list(FILES)),
        st.sampled_from(["delete", "add", "leaf", "section"]),
        st.integers(0, 10**6),
        extreme,
    )


def apply_mutation(kind, how, pick, value):
    data = copy.deepcopy(FILES[kind][0])
    paths = [p for p, _ in leaves(data)]
    path = paths[pick % len(paths)]
    keys = _split_keys(data, path)
    if how == "leaf":
        return set_leaf(data, path, value), path
    if how == "add":
        node = data
        for k in keys[:-2]:
            node = node[k]
        if isinstance(node, dict):
            node["not_a_field"] = 1
        return data, path
    depth = 1 + pick % max(1, len(keys))
    node = data
    for k in keys[: depth - 1]:
        node = node[k]
    if isinstance(node, dict):
        if how == "delete":
            del node[keys[depth - 1]]
        else:
            node[keys[depth - 1]] = value
    return data, path


@pytest.mark.slow
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutation=mutations())
def test_a_mutated_file_loads_or_is_refused_in_one_line(tmp_path, mutation):
    kind, how, pick, value = mutation
    data, _ = apply_mutation(kind, how, pick, value)
    try:
        load(kind, data, tmp_path)
    except InputError as err:
        assert "\n" not in str(err) and str(err).strip()
        assert not re.search(r"\b(SpeedProcess|MissionFile|VehicleFile|CampaignFile|Distribution)\b", str(err))
