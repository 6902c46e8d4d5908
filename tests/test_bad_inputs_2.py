"""Bad input, second round: what was added since the first corpus (tests/test_bad_inputs.py).

Every case runs the command line in-process (typer's CliRunner) in an empty folder holding only
the case's files, and asserts the contract: exit 2, one line, no traceback, the field or file
named in it, nothing created and nothing changed (every file's content and every link kept).
Case ids begin with the class of issue 25 they belong to (``seed-``, ``ragged-``, ``markup-``,
``runfolder-``, ``database-``, ``limits-``, ``reseed-``, ``yaml-``, ``paths-``, ``scheduler-``,
``bounds-``); ``python tests/test_bad_inputs_2.py`` prints the count per class.

The second part mutates files at random (Hypothesis): vehicle files of both kinds, comparison
specs and run folders, and asserts that every mutation loads or is refused in one InputError line.
"""

import copy
import json
import os
import re
import shutil
import sqlite3
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.errors import InputError

SRC = Path(__file__).resolve().parents[1] / "src" / "auvguide"


def _load(rel):
    return yaml.safe_load((SRC / rel).read_text())


CASE1 = _load("missions/case1.yaml")
CASE1_CURRENT = _load("missions/case1-current.yaml")
BLUEROV = _load("vehicles/bluerov2-heavy.yaml")
BLUEROV_MISSION = _load("missions/bluerov2-inspection.yaml")
REMUS = _load("vehicles/remus100.yaml")
REMUS_MISSION = _load("missions/remus100-alos.yaml")
PAPER = _load("vehicles/paper.yaml")
SHORT_CAMPAIGN = {
    "name": "bad",
    "mission": "case1-current",
    "runs": 4,
    "seed": 1,
    "parameters": {"controller.mass_scale": {"uniform": [0.8, 1.2]}},
}
SMALL_COMPARISON = {
    "name": "small",
    "seed": 7,
    "seeds": 2,
    "missions": {"case1-smooth": {"simulation.time_limit_s": 20.0}},
    "model_errors": {"exact": {}},
    "entries": {
        "ct": {
            "overrides": {
                "controller.law": "computed_torque",
                "gains": {"natural_frequency_rad_s": [0.5, 0.5, 0.5, 1, 1, 1], "damping_ratio": [1.0] * 6},
            }
        }
    },
}


def at(data, path, value):
    """data with the dotted path set to value (a copy)."""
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


def dump(data):
    return yaml.safe_dump(data, sort_keys=False)


class Case:
    """One bad input: files (name -> text, bytes, or a special entry), the command line, what the
    error line must name, and an optional setup(folder, artifacts) run before (copies, databases)."""

    def __init__(self, ident, files, args, field, setup=None):
        self.id, self.files, self.args, self.field, self.setup = ident, files, args, field, setup


FIFO, FOLDER = ("fifo",), ("folder",)


def link(target):
    return ("link", target)


# ----------------------------------------------------------------------------- seed (3)


def mission_case(ident, data, field, extra=None):
    return Case(
        ident,
        {"mission.yaml": data if isinstance(data, str) else dump(data), **(extra or {})},
        ["run", "mission.yaml"],
        field,
    )


def campaign_case(ident, data, field, args=(), extra=None):
    return Case(
        ident,
        {"campaign.yaml": data if isinstance(data, str) else dump(data), **(extra or {})},
        ["campaign", "campaign.yaml", "--out", "out", *args],
        field,
    )


SEED = [
    mission_case(f"seed-mission-{name}", at(CASE1_CURRENT, "current.seed", value), "current.seed")
    for name, value in (
        ("negative", -5),
        ("minus-one", -1),
        ("too-large", 2**63),
        ("huge", 10**30),
        ("string", "5"),
        ("bool", True),
        ("float", 1.5),
        ("null", None),
        ("list", [1]),
    )
] + [
    campaign_case(
        "seed-override-negative",
        {**SHORT_CAMPAIGN, "current_seed": "mission", "overrides": {"current.seed": -5}},
        "overrides.current.seed",
    ),
    campaign_case(
        "seed-override-too-large",
        {**SHORT_CAMPAIGN, "current_seed": "mission", "overrides": {"current.seed": 2**64}},
        "overrides.current.seed",
    ),
    campaign_case(
        "seed-choice-negative",
        {**SHORT_CAMPAIGN, "current_seed": "mission", "parameters": {"current.seed": {"choice": [1, 2, -5]}}},
        "parameters.current.seed",
    ),
    campaign_case(
        "seed-grid-negative",
        {**SHORT_CAMPAIGN, "current_seed": "mission", "parameters": {"current.seed": {"grid": [-1, 3]}}},
        "parameters.current.seed",
    ),
    campaign_case(
        "seed-base-mission-negative",
        {**SHORT_CAMPAIGN, "mission": "base.yaml", "current_seed": "mission"},
        "current.seed",
        extra={"base.yaml": dump(at(CASE1_CURRENT, "current.seed", -5))},
    ),
    campaign_case("seed-master-negative", {**SHORT_CAMPAIGN, "seed": -1}, "seed"),
]


# ----------------------------------------------------------------------------- ragged arrays (4)


def vehicle_cases(ident, data, field, mission):
    """The same bad vehicle file through `vehicles FILE` and through a mission that uses it."""
    files = {"vehicle.yaml": dump(data), "mission.yaml": dump(at(mission, "vehicle", "vehicle.yaml"))}
    return [
        Case(f"{ident}", files, ["vehicles", "vehicle.yaml"], field),
        Case(f"{ident}-in-mission", files, ["run", "mission.yaml"], field),
    ]


def curve(points):
    return {"input": "command", "points": {"value": points, "unit": "-, N", "source": "test"}}


def param(data, name, value, section="parameters"):
    return at(data, f"{section}.{name}.value", value)


CD = copy.deepcopy(REMUS["parameters"]["crossflow_drag_table"]["value"])
KAPPA = copy.deepcopy(REMUS["parameters"]["crossflow_kappa_subcritical"]["value"])
RAGGED = []
for ident, points in (
    ("short-row", [[-1, -30], [0], [1, 30]]),
    ("long-row", [[-1, -30], [0, 0, 0], [1, 30]]),
    ("number-row", [[-1, -30], 0, [1, 30]]),
    ("empty-row", [[-1, -30], [], [1, 30]]),
):
    RAGGED += vehicle_cases(
        f"ragged-thrust-curve-{ident}",
        at(BLUEROV, "thrusters.0.thrust_curve", curve(points)),
        "thrusters[1].thrust_curve.points",
        BLUEROV_MISSION,
    )
for ident, weights in (("rows", [[1, 2], [1]] + [1] * 6), ("nested", [[1]] * 7 + [[1, 1]])):
    RAGGED += vehicle_cases(
        f"ragged-allocation-weights-{ident}",
        at(BLUEROV, "allocation", {"weights": {"value": weights, "unit": "-", "source": "t"}}),
        "allocation.weights",
        BLUEROV_MISSION,
    )
for name, table in (
    ("crossflow_drag_table", CD),
    ("crossflow_kappa_subcritical", KAPPA),
    ("crossflow_kappa_supercritical", KAPPA),
):
    bad = copy.deepcopy(table)
    bad[1] = bad[1][:1]
    RAGGED += vehicle_cases(f"ragged-{name}", param(REMUS, name, bad), f"parameters.{name}", REMUS_MISSION)
for name in ("inertia", "added_mass", "linear_damping"):
    RAGGED += vehicle_cases(
        f"ragged-{name}", param(PAPER, name, [[1.0, 0, 0], [0, 1.0], [0, 0, 1.0]]), f"parameters.{name}", CASE1
    )


# ----------------------------------------------------------------------------- markup in user text (5)

MARKUP = [
    # the user's text, with rich markup in it, appears in the error line as written
    mission_case("markup-unknown-field", {**CASE1, "[/]": 1}, "[/]"),
    mission_case("markup-unknown-nested-field", at(CASE1, "gains.[bold]x[/bold]", 1), "gains.[bold]x[/bold]"),
    mission_case("markup-name", {**CASE1, "name": "[/]"}, "name"),
    mission_case("markup-vehicle-name", {**CASE1, "vehicle": "[red]no[/]"}, "vehicle"),
    campaign_case(
        "markup-campaign-parameter", {**SHORT_CAMPAIGN, "parameters": {"[/].x": {"uniform": [0, 1]}}}, "[/].x"
    ),
    campaign_case(
        "markup-campaign-description-and-bad-runs", {**SHORT_CAMPAIGN, "description": "[/] [bold]", "runs": 0}, "runs"
    ),
    Case(
        "markup-vehicle-with-markup-and-a-bad-value",
        {"vehicle.yaml": dump(at(at(BLUEROV, "thrusters.0.name", "[/]T1"), "parameters.mass.value", -1.0))},
        ["vehicles", "vehicle.yaml"],
        "parameters.mass",
    ),
    Case(
        "markup-thruster-name-bad-limit",
        {"vehicle.yaml": dump(at(at(BLUEROV, "thrusters.0.name", "[/]"), "thrusters.0.forward_limit.value", -1))},
        ["vehicles", "vehicle.yaml"],
        "thrusters[1].forward_limit",
    ),
    Case(
        "markup-comparison-entry",
        {"c.yaml": dump(at(SMALL_COMPARISON, "entries.[/]", {"overrides": {"x.y": 1}}))},
        ["compare", "c.yaml", "--out", "out"],
        "got '[/]'",
    ),
]


# ----------------------------------------------------------------------------- run folders and databases (6, 9)


def run_folder_case(ident, damage, field, args=()):
    def setup(folder, artifacts):
        shutil.copytree(artifacts["run"], folder / "r")
        damage(folder / "r")

    return Case(f"runfolder-{ident}", {}, ["animate", "r", "--out", "a.gif", *args], field, setup)


def csv_lines(change):
    def damage(run):
        path = run / "timeseries.csv"
        path.write_text("\n".join(change(path.read_text().rstrip("\n").split("\n"))) + "\n")

    return damage


def summary_change(change):
    def damage(run):
        path = run / "summary.json"
        data = json.loads(path.read_text())
        out = change(data)
        path.write_text(out if isinstance(out, str) else json.dumps(data if out is None else out))

    return damage


def _set(path, value):
    def change(data):
        node = data
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node[k]
        last = keys[-1]
        if value is _DELETE:
            del node[int(last) if isinstance(node, list) else last]
        elif isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value

    return change


_DELETE = object()
TS, SUM = "timeseries.csv", "summary.json"
RUN_FOLDERS = [
    run_folder_case("csv-cut-mid-row", lambda r: (r / TS).write_text((r / TS).read_text()[:-25]), TS),
    run_folder_case("csv-cut-after-a-comma", csv_lines(lambda l: l[:-1] + [l[-1][: l[-1].index(",") + 1]]), TS),
    run_folder_case("csv-extra-value", csv_lines(lambda l: l[:3] + [l[3] + ",1.0"] + l[4:]), TS),
    run_folder_case("csv-missing-value", csv_lines(lambda l: l[:3] + [l[3].rsplit(",", 1)[0]] + l[4:]), TS),
    run_folder_case("csv-text-value", csv_lines(lambda l: l[:2] + ["abc" + l[2][1:]] + l[3:]), TS),
    run_folder_case("csv-header-only", csv_lines(lambda l: l[:1]), TS),
    run_folder_case("csv-empty", lambda r: (r / TS).write_text(""), TS),
    run_folder_case("csv-header-renamed", csv_lines(lambda l: [l[0].replace("x_m", "north_m", 1)] + l[1:]), TS),
    run_folder_case("csv-header-twice", csv_lines(lambda l: [l[0] + ",t_s"] + [x + ",0" for x in l[1:]]), TS),
    run_folder_case("csv-time-backwards", csv_lines(lambda l: l[:1] + l[1:][::-1]), "t_s"),
    run_folder_case(
        "csv-waypoint-zero", csv_lines(lambda l: l[:1] + [x.rsplit(",", 1)[0] + ",0" for x in l[1:]]), "waypoint"
    ),
    run_folder_case(
        "csv-waypoint-too-large", csv_lines(lambda l: l[:1] + [x.rsplit(",", 1)[0] + ",99" for x in l[1:]]), "waypoint"
    ),
    run_folder_case("csv-binary", lambda r: (r / TS).write_bytes(b"\xff\xfe\x00" * 100), TS),
    run_folder_case("csv-missing", lambda r: (r / TS).unlink(), TS),
    run_folder_case("csv-is-a-folder", lambda r: ((r / TS).unlink(), (r / TS).mkdir()), TS),
    run_folder_case("summary-not-json", lambda r: (r / SUM).write_text("{nope"), SUM),
    run_folder_case("summary-cut", lambda r: (r / SUM).write_text((r / SUM).read_text()[:200]), SUM),
    run_folder_case("summary-empty-object", lambda r: (r / SUM).write_text("{}"), SUM),
    run_folder_case("summary-a-list", lambda r: (r / SUM).write_text("[]"), SUM),
    run_folder_case("summary-empty-file", lambda r: (r / SUM).write_text(""), SUM),
    run_folder_case("summary-nan", lambda r: (r / SUM).write_text('{"mission": NaN}'), SUM),
    run_folder_case("summary-missing", lambda r: (r / SUM).unlink(), SUM),
    run_folder_case("summary-no-waypoints", summary_change(_set("waypoints", _DELETE)), "waypoints"),
    run_folder_case("summary-waypoints-text", summary_change(_set("waypoints", "x")), "waypoints"),
    run_folder_case("summary-waypoints-empty", summary_change(_set("waypoints", [])), "waypoints"),
    run_folder_case("summary-waypoint-not-object", summary_change(_set("waypoints.0", 3)), "waypoints[1]"),
    run_folder_case(
        "summary-position-two", summary_change(_set("waypoints.0.position_ned", [1, 2])), "waypoints[1].position_ned"
    ),
    run_folder_case(
        "summary-position-text",
        summary_change(_set("waypoints.1.position_ned.2", "deep")),
        "waypoints[2].position_ned[3]",
    ),
    run_folder_case(
        "summary-hit-time-text", summary_change(_set("waypoints.0.hit_time_s", "soon")), "waypoints[1].hit_time_s"
    ),
    run_folder_case("summary-no-leg", summary_change(_set("waypoints.0.leg", _DELETE)), "waypoints[1].leg"),
    run_folder_case("summary-steps-text", summary_change(_set("steps", "100")), "steps"),
    run_folder_case("summary-steps-negative", summary_change(_set("steps", -3)), "steps"),
    run_folder_case("summary-mission-number", summary_change(_set("mission", 5)), "mission"),
    run_folder_case("summary-no-status", summary_change(_set("status", _DELETE)), "status"),
    run_folder_case(
        "summary-saturation-missing", summary_change(_set("saturated_fraction", _DELETE)), "saturated_fraction"
    ),
    run_folder_case(
        "summary-saturation-axis-text",
        summary_change(_set("saturated_fraction.X_body_N", "x")),
        "saturated_fraction.X_body_N",
    ),
    run_folder_case("summary-metric-text", summary_change(_set("max_tracking_error_m", "big")), "max_tracking_error_m"),
    run_folder_case("summary-settings-list", summary_change(_set("settings", [])), "settings"),
    run_folder_case("summary-limits-one", summary_change(_set("actuator_limits", {"T1": [1]})), "actuator_limits.T1"),
    Case("runfolder-not-a-folder", {"r": "x"}, ["animate", "r"], "r"),
    Case("runfolder-missing", {}, ["animate", "nothing"], "nothing"),
    Case("runfolder-empty-folder", {"r": FOLDER}, ["animate", "r"], SUM),
]


def db_case(ident, damage, args, field, folder_name="c"):
    def setup(folder, artifacts):
        shutil.copytree(artifacts["campaign"], folder / folder_name)
        con = sqlite3.connect(folder / folder_name / "campaign.sqlite")
        try:
            damage(con)
            con.commit()
        finally:
            con.close()

    return Case(f"database-{ident}", {"spec.yaml": dump(DB_CAMPAIGN)}, args, field, setup)


def sql(*statements):
    return lambda con: [con.execute(s) for s in statements]


DB_CAMPAIGN = {
    "name": "dbc",
    "mission": "case1-current",
    "runs": 6,
    "seed": 3,
    "chunk_size": 3,
    "overrides": {"waypoints_m": [[0, 0, 0], [5, 5, -3]], "simulation.time_limit_s": 30.0},
    "parameters": {"controller.mass_scale": {"uniform": [0.8, 1.2]}},
}
FROM = ["run", "--from-campaign", "c/campaign.sqlite", "1", "--no-figures", "--out", "rerun"]
RESUME = ["campaign", "spec.yaml", "--out", "c", "--resume", "--workers", "1", "--no-figures"]
DATABASES = []
for name, args in (("from-campaign", FROM), ("resume", RESUME)):
    DATABASES += [
        db_case(
            f"{name}-overrides-not-json",
            sql("UPDATE runs SET overrides = '{nope' WHERE run_id = 1"),
            args,
            "runs.overrides (run 1)",
        ),
        db_case(
            f"{name}-overrides-a-list",
            sql("UPDATE runs SET overrides = '[1]' WHERE run_id = 1"),
            args,
            "runs.overrides (run 1)",
        ),
        db_case(
            f"{name}-samples-not-json",
            sql("UPDATE runs SET samples = 'x' WHERE run_id = 1"),
            args,
            "runs.samples (run 1)",
        ),
        db_case(
            f"{name}-hit-times-not-json",
            sql("UPDATE runs SET hit_times_s = '[1,' WHERE run_id = 1"),
            args,
            "runs.hit_times_s (run 1)",
        ),
        db_case(f"{name}-meta-table-dropped", sql("DROP TABLE meta"), args, "meta"),
        db_case(f"{name}-runs-table-dropped", sql("DROP TABLE runs"), args, "runs"),
        db_case(
            f"{name}-payload-not-json", sql("UPDATE meta SET value = '{x' WHERE key = 'payload'"), args, "meta.payload"
        ),
        db_case(
            f"{name}-runs-not-a-number", sql("UPDATE meta SET value = 'six' WHERE key = 'runs'"), args, "meta.runs"
        ),
    ] + [
        db_case(f"{name}-meta-row-{key}-deleted", sql(f"DELETE FROM meta WHERE key = '{key}'"), args, f"meta.{key}")
        for key in ("payload", "runs", "digest", "seed", "parameters", "name")
    ]
# item 9: another seed resumed into a database whose meta table was dropped: refused, never adopted
RESEED = [
    db_case(
        "reseed-meta-dropped",
        sql("DROP TABLE meta"),
        ["campaign", "other.yaml", "--out", "c", "--resume", "--workers", "1", "--no-figures"],
        "meta",
    ),
    db_case(
        "reseed-meta-emptied",
        sql("DELETE FROM meta"),
        ["campaign", "other.yaml", "--out", "c", "--resume", "--workers", "1", "--no-figures"],
        "meta",
    ),
    db_case(
        "reseed-meta-dropped-no-resume",
        sql("DROP TABLE meta"),
        ["campaign", "other.yaml", "--out", "c", "--workers", "1", "--no-figures"],
        "meta",
    ),
    db_case(
        "reseed-other-seed",
        sql(),
        ["campaign", "other.yaml", "--out", "c", "--resume", "--workers", "1", "--no-figures"],
        "master seed",
    ),
]
for c in RESEED:
    c.id = c.id.replace("database-", "")
    c.files["other.yaml"] = dump({**DB_CAMPAIGN, "seed": 4})


# ----------------------------------------------------------------------------- work without bound (7, 12)


def billion_laughs(levels=9, width=10):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]" for i in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def with_top(data, text):
    return dump(data) + text


DEEP = "x: " + "[" * 100_000 + "]" * 100_000 + "\n"
RECURSIVE = "loop: &loop [1, *loop]\n"
YAML = []
for kind, data, args in (
    ("mission", CASE1, ["run", "f.yaml"]),
    ("vehicle", PAPER, ["vehicles", "f.yaml"]),
    ("campaign", SHORT_CAMPAIGN, ["campaign", "f.yaml", "--out", "out"]),
    ("comparison", SMALL_COMPARISON, ["compare", "f.yaml", "--out", "out"]),
):
    YAML += [
        Case(f"yaml-{kind}-billion-laughs", {"f.yaml": with_top(data, billion_laughs())}, args, "alias"),
        Case(f"yaml-{kind}-recursive-alias", {"f.yaml": with_top(data, RECURSIVE)}, args, "recursive"),
        Case(f"yaml-{kind}-deep-flow", {"f.yaml": with_top(data, DEEP)}, args, "f.yaml"),
        Case(f"yaml-{kind}-fifo", {"f.yaml": FIFO}, args, "not a regular file"),
        Case(f"yaml-{kind}-too-large", {"f.yaml": with_top(data, "pad: '" + "x" * (5 * 2**20) + "'\n")}, args, "MiB"),
        Case(
            f"yaml-{kind}-python-tag",
            {"f.yaml": with_top(data, "evil: !!python/object/apply:os.system [id]\n")},
            args,
            "tag",
        ),
        Case(f"yaml-{kind}-two-documents", {"f.yaml": dump(data) + "---\n" + dump(data)}, args, "one YAML document"),
        Case(f"yaml-{kind}-undefined-alias", {"f.yaml": with_top(data, "extra: *nowhere\n")}, args, "nowhere"),
        Case(f"yaml-{kind}-not-utf8", {"f.yaml": dump(data).encode() + b"# \xff\xfe\n"}, args, "UTF-8"),
        Case(
            f"yaml-{kind}-duplicate-key-merged",
            {"f.yaml": with_top(data, "d: &d {k: 1}\ne: {<<: *d, z: 1, z: 2}\n")},
            args,
            "e.z",
        ),
    ]
YAML += [
    Case("yaml-mission-is-dev-zero", {}, ["run", "/dev/zero"], "/dev/zero"),
    Case(
        "yaml-vehicle-fifo-named-by-a-mission",
        {"v.yaml": FIFO, "m.yaml": dump(at(CASE1, "vehicle", "v.yaml"))},
        ["run", "m.yaml"],
        "not a regular file",
    ),
    mission_case(
        "yaml-deep-block-nesting",
        dump(CASE1) + "".join(" " * i + f"k{i}:\n" for i in range(150)) + " " * 150 + "1\n",
        "deep",
    ),
]
LIMITS = [
    Case(
        "limits-speed-nan",
        {},
        ["animate", "r", "--speed", "nan"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case(
        "limits-speed-inf",
        {},
        ["animate", "r", "--speed", "inf"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case(
        "limits-speed-minus-inf",
        {},
        ["animate", "r", "--speed", "-inf"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case(
        "limits-speed-tiny",
        {},
        ["animate", "r", "--speed", "1e-300"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case(
        "limits-speed-zero",
        {},
        ["animate", "r", "--speed", "0"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case(
        "limits-speed-negative",
        {},
        ["animate", "r", "--speed", "-2"],
        "--speed",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case("limits-long-component-run", {}, ["run", "case1", "--out", "x" * 300], "--out"),
    Case("limits-long-component-nested-run", {}, ["run", "case1", "--out", "a/" + "x" * 300 + "/b"], "--out"),
    Case("limits-long-component-campaign", {}, ["campaign", "case1-robustness", "--out", "y" * 300], "--out"),
    Case("limits-long-component-compare", {}, ["compare", "baselines", "--out", "z" * 300], "--out"),
    Case(
        "limits-long-component-animate",
        {},
        ["animate", "r", "--out", "w" * 300 + ".gif"],
        "--out",
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    ),
    Case("limits-long-path-run", {}, ["run", "case1", "--out", "/".join(["p" * 200] * 25)], "--out"),
    Case(
        "limits-crossflow-strips-1e9",
        {"vehicle.yaml": dump(param(REMUS, "crossflow_strips", 1e9))},
        ["vehicles", "vehicle.yaml"],
        "parameters.crossflow_strips",
    ),
    Case(
        "limits-crossflow-strips-1e4",
        {"vehicle.yaml": dump(param(REMUS, "crossflow_strips", 10_000))},
        ["vehicles", "vehicle.yaml"],
        "parameters.crossflow_strips",
    ),
]


# ----------------------------------------------------------------------------- paths, scheduler, bounds (14)

PATHS = []
for name, args in (
    ("run", ["run", "case1", "--no-figures"]),
    ("campaign", ["campaign", "case1-robustness", "--runs", "2"]),
    ("compare", ["compare", "baselines"]),
):
    PATHS += [
        Case(f"paths-{name}-out-dangling-link", {"out": link("nowhere")}, [*args, "--out", "out"], "symbolic link"),
        Case(f"paths-{name}-out-link-loop", {"l1": link("l2"), "l2": link("l1")}, [*args, "--out", "l1"], "loops"),
        Case(f"paths-{name}-out-under-a-loop", {"l1": link("l2"), "l2": link("l1")}, [*args, "--out", "l1/x"], "loops"),
        Case(f"paths-{name}-out-under-dangling", {"d": link("gone/deeper")}, [*args, "--out", "d/x"], "symbolic link"),
    ]


def animate_case(ident, files, out, field):
    return Case(
        f"paths-animate-{ident}",
        files,
        ["animate", "r", "--out", out],
        field,
        lambda f, a: shutil.copytree(a["run"], f / "r"),
    )


PATHS += [
    animate_case("out-existing-folder", {"film": FOLDER}, "film", "is a folder"),
    animate_case("out-existing-folder-gif", {"film.gif": FOLDER}, "film.gif", "is a folder"),
    animate_case("out-missing-parent", {}, "no/such/film.gif", "does not exist"),
    animate_case("out-parent-is-a-file", {"taken": "x"}, "taken/film.gif", "taken"),
    animate_case("out-dangling-link", {"film.gif": link("nowhere.gif")}, "film.gif", "symbolic link"),
    animate_case("out-parent-dangling-link", {"d": link("gone")}, "d/film.gif", "symbolic link"),
    animate_case("out-unknown-format", {}, "film.png", "unknown animation format"),
    animate_case("out-no-suffix", {}, "film", "unknown animation format"),
    animate_case("out-empty", {}, "", "--out"),
]
SCHEDULER = []
for name, args in (
    ("campaign", ["campaign", "case1-robustness", "--runs", "2", "--out", "o"]),
    ("compare", ["compare", "baselines", "--out", "o"]),
):
    SCHEDULER += [
        Case(f"scheduler-{name}-{ident}", {}, [*args, "--scheduler", address], "--scheduler")
        for ident, address in (
            ("no-scheme", "localhost:8786"),
            ("http", "http://localhost:8786"),
            ("no-port", "tcp://localhost"),
            ("port-text", "tcp://localhost:port"),
            ("port-out-of-range", "tcp://127.0.0.1:99999"),
            ("refused", "tcp://127.0.0.1:1"),
            ("unknown-host", "tcp://no-such-host.invalid:8786"),
            ("with-workers", "tcp://127.0.0.1:1 --workers 2"),
        )
    ]
for c in SCHEDULER:  # "--workers" given with --scheduler: the option itself is named
    if c.id.endswith("with-workers"):
        c.args = c.args[:-1] + ["tcp://127.0.0.1:1", "--workers", "2"]
        c.field = "--workers"

BOUNDS = []
for name, value in (
    ("length", 1e300),
    ("length", 1e3),
    ("length", 0.05),
    ("diameter", 50.0),
    ("water_density", 1.0),
    ("water_density", 1e5),
    ("hull_density", 1e6),
    ("hull_density", 1.0),
    ("spheroid_scale", 10.0),
    ("fin_angle_max", 180.0),
    ("propeller_speed_max", 1e9),
    ("rudder_area", 1e6),
    ("kinematic_viscosity", 1.0),
    ("oswald_efficiency", 2.0),
    ("drag_coefficient", 1e4),
    ("surge_time_constant", 1e9),
    ("propeller_diameter", 1e3),
    ("rudder_lift_slope", 1e3),
    ("rudder_x", -1e6),
    ("crossflow_reynolds_critical", 1e30),
):
    BOUNDS.append(
        Case(
            f"bounds-{name}-{value:g}",
            {"vehicle.yaml": dump(param(REMUS, name, value))},
            ["vehicles", "vehicle.yaml"],
            f"parameters.{name}",
        )
    )
BOUNDS += [
    Case(
        "bounds-center-of-gravity-far",
        {"vehicle.yaml": dump(param(REMUS, "center_of_gravity", [0, 0, 1e9]))},
        ["vehicles", "vehicle.yaml"],
        "parameters.center_of_gravity",
    ),
    Case(
        "bounds-drag-table-huge",
        {"vehicle.yaml": dump(param(REMUS, "crossflow_drag_table", [[1, 1.0], [1e30, 1.0]]))},
        ["vehicles", "vehicle.yaml"],
        "parameters.crossflow_drag_table",
    ),
    Case(
        "bounds-length-in-mission",
        {"v.yaml": dump(param(REMUS, "length", 1e300)), "m.yaml": dump(at(REMUS_MISSION, "vehicle", "v.yaml"))},
        ["run", "m.yaml"],
        "parameters.length",
    ),
]

CASES = SEED + RAGGED + MARKUP + RUN_FOLDERS + DATABASES + RESEED + YAML + LIMITS + PATHS + SCHEDULER + BOUNDS
CLASSES = (
    "seed",
    "ragged",
    "markup",
    "runfolder",
    "database",
    "reseed",
    "limits",
    "yaml",
    "paths",
    "scheduler",
    "bounds",
)


def case_class(case):
    return case.id.split("-")[0]


def test_the_corpus_is_large_and_every_case_has_a_class():
    assert len(CASES) >= 150, len(CASES)
    assert len({c.id for c in CASES}) == len(CASES), [i for i, n in Counter(c.id for c in CASES).items() if n > 1]
    assert {case_class(c) for c in CASES} == set(CLASSES)


# ----------------------------------------------------------------------------- artifacts: a run folder, a database


@pytest.fixture(scope="session")
def artifacts(tmp_path_factory):
    """A real run folder (a short run of case1) and a real campaign database (6 runs, stored without
    Dask through the store, exactly as a worker's rows are)."""
    from auvguide.campaign import load_campaign, run_row
    from auvguide.campaign.store import Store
    from auvguide.missions import load_mission
    from auvguide.sim import simulate

    root = tmp_path_factory.mktemp("artifacts")
    mission = load_mission("case1").with_changes({"simulation.time_limit_s": 40.0})
    simulate(mission).save(root / "run")
    spec = root / "spec.yaml"
    spec.write_text(dump(DB_CAMPAIGN))
    campaign = load_campaign(spec)
    store = Store.open(campaign, root / "campaign")
    try:
        store.insert([run_row(campaign, i) for i in range(campaign.runs)])
    finally:
        store.close()
    return {"run": root / "run", "campaign": root / "campaign"}


def snapshot(folder):
    """Every entry under folder (not following links): kind, link target or content."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(folder, followlinks=False):
        for name in dirnames + filenames:
            path = Path(dirpath) / name
            rel = str(path.relative_to(folder))
            if path.is_symlink():
                out[rel] = ("link", os.readlink(path))
            elif path.is_fifo():
                out[rel] = ("fifo",)
            elif path.is_dir():
                out[rel] = ("dir",)
            else:
                out[rel] = ("file", path.read_bytes())
    return out


def make_files(folder, files):
    for name, content in files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if content == FIFO:
            os.mkfifo(path)
        elif content == FOLDER:
            path.mkdir()
        elif isinstance(content, tuple) and content[0] == "link":
            os.symlink(content[1], path)
        elif isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input(case, tmp_path, monkeypatch, artifacts):
    make_files(tmp_path, case.files)
    if case.setup is not None:
        case.setup(tmp_path, artifacts)
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    result = CliRunner().invoke(app, case.args)
    output = result.stdout + result.stderr
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert result.exit_code == 2, output
    lines = [line for line in output.splitlines() if line.strip()]
    assert len(lines) == 1, output
    assert lines[0].startswith("error: ") and "Traceback" not in output, output
    assert case.field in lines[0], f"{case.field!r} not named in: {lines[0]}"
    assert snapshot(tmp_path) == before, "something was created or changed"


# ----------------------------------------------------------------------------- the Python side of the same classes


@pytest.mark.slow
def test_from_dict_refuses_a_100000_deep_list():
    from auvguide.missions import Mission

    deep = inner = []
    for _ in range(100_000):
        inner.append([])
        inner = inner[0]
    with pytest.raises(InputError, match="nested more than") as info:
        Mission.from_dict({**CASE1, "waypoints_m": deep})
    assert "\n" not in str(info.value) and len(str(info.value)) < 300


@pytest.mark.parametrize("changes", ["gains", 5, ["gains"], None, b"x"])
def test_with_changes_refuses_what_is_not_a_mapping(changes):
    from auvguide.missions import load_mission

    with pytest.raises(InputError, match="expected a mapping of dotted paths"):
        load_mission("case1").with_changes(changes)


def test_a_billion_laughs_file_is_refused_at_once(tmp_path):
    """10^10 scalars if expanded: measured, not expanded (the refusal is immediate; no timing asserted)."""
    from auvguide.datafile import read_yaml

    path = tmp_path / "laughs.yaml"
    path.write_text(billion_laughs(levels=10))
    with pytest.raises(InputError, match="aliases expanded"):
        read_yaml(path)


def test_shared_aliases_within_the_budget_load_as_pyyaml_loads_them(tmp_path):
    from auvguide.datafile import read_yaml

    text = billion_laughs(levels=3) + "m: &m {a: 1, b: 2}\nn: {<<: *m, b: 3}\nflags: [yes, no, ~, 1.0e-6, 1e3, 0x10]\n"
    path = tmp_path / "ok.yaml"
    path.write_text(text)
    assert read_yaml(path) == yaml.safe_load(text)


@pytest.mark.parametrize("name", sorted(p.relative_to(SRC).as_posix() for p in SRC.glob("*/*.yaml")))
def test_every_builtin_file_reads_as_pyyaml_reads_it(name):
    from auvguide.datafile import read_yaml

    assert read_yaml(SRC / name) == yaml.safe_load((SRC / name).read_text())


@pytest.mark.slow
def test_a_200000_waypoint_file_is_parsed(tmp_path):
    """3 MB of waypoints: parsed by the event reader (a few seconds; benchmarks/ measures it)."""
    from auvguide.datafile import read_yaml

    path = tmp_path / "big.yaml"
    path.write_text(
        dump(CASE1).replace("waypoints_m:", "old_waypoints:")
        + "waypoints_m:\n"
        + "".join(f"- [{i % 1000}, {i % 97}.5, -30]\n" for i in range(200_000))
    )
    assert 2.5e6 < path.stat().st_size < 4 * 2**20
    data = read_yaml(path)
    assert len(data["waypoints_m"]) == 200_000 and data["waypoints_m"][-1] == [199_999 % 1000, 199_999 % 97 + 0.5, -30]


def test_user_text_with_markup_is_printed_as_written(tmp_path, monkeypatch):
    vehicle = at(
        at(at(BLUEROV, "name", "blue[/]rov [bold]x"), "description", "[/] desc [red]"), "thrusters.0.name", "[/]T1"
    )
    vehicle = at(vehicle, "parameters.mass.source", "[/] a [link]source")
    (tmp_path / "v.yaml").write_text(dump(vehicle))
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["vehicles", "v.yaml"])
    assert result.exit_code == 0, result.output
    for text in ("blue[/]rov [bold]x", "[/] desc [red]", "[/]T1", "[/] a [link]source"):
        assert text in result.stdout, text


# ----------------------------------------------------------------------------- Hypothesis: mutated files and folders


def leaves(data, prefix=()):
    """(key path as a tuple, value) of every leaf (keys may hold dots: a comparison's overrides)."""
    if isinstance(data, dict) and data:
        for k, v in data.items():
            yield from leaves(v, (*prefix, k))
    elif isinstance(data, list) and data:
        for i, v in enumerate(data):
            yield from leaves(v, (*prefix, i))
    else:
        yield prefix, data


def set_path(data, keys, value, delete=False):
    node = data
    for k in keys[:-1]:
        node = node[k]
    if delete:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value


ODD = st.sampled_from(
    [
        0,
        -1,
        1e300,
        -1e300,
        1e-300,
        float("nan"),
        float("inf"),
        2**64,
        "",
        "[/]",
        "x",
        True,
        None,
        [],
        {},
        [1, [2]],
        [[1, 2], [3]],
        [[1.0] * 3] * 2,
    ]
)
FILES = {"bluerov2": BLUEROV, "remus100": REMUS, "paper": PAPER, "comparison": SMALL_COMPARISON}


def mutate(data, how, pick, value):
    data = copy.deepcopy(data)
    paths = [p for p, _ in leaves(data) if p]
    keys = paths[pick % len(paths)]
    cut = keys[: 1 + pick % len(keys)]
    if how == "leaf":
        set_path(data, keys, value)
    elif how == "section":
        set_path(data, cut, value)
    elif how == "delete":
        set_path(data, cut, None, delete=True)
    else:  # ragged: one entry of a list (a row of a table) replaced by a list of it
        set_path(data, keys, [value])
    return data


def load_kind(kind, data, folder):
    from auvguide.compare import load_comparison
    from auvguide.vehicles import load_vehicle

    path = folder / f"{kind}.yaml"
    path.write_text(dump(data))
    if kind == "comparison":
        return load_comparison(path)
    return load_vehicle(path)


def one_line(err):
    text = str(err)
    assert "\n" not in text and text.strip(), text
    assert not re.search(r"\b(MissionFile|VehicleFile|HullFinsFile|ComparisonFile|Parameter)\b", text), text


@pytest.mark.slow
@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    kind=st.sampled_from(sorted(FILES)),
    how=st.sampled_from(["leaf", "section", "delete", "ragged"]),
    pick=st.integers(0, 10**6),
    value=ODD,
)
def test_a_mutated_vehicle_or_comparison_loads_or_is_refused_in_one_line(tmp_path, kind, how, pick, value):
    try:
        load_kind(kind, mutate(FILES[kind], how, pick, value), tmp_path)
    except InputError as err:
        one_line(err)


JSON_ODD = st.sampled_from([0, -1, 1e300, 1.5, "", "x", True, None, [], {}, [1, 2], {"a": 1}])


@pytest.mark.slow
@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    target=st.sampled_from(["summary-leaf", "summary-delete", "csv-line", "csv-cut", "csv-cell"]),
    pick=st.integers(0, 10**6),
    value=JSON_ODD,
)
def test_a_damaged_run_folder_loads_or_is_refused_in_one_line(tmp_path, artifacts, target, pick, value):
    from auvguide.results import load_result

    folder = tmp_path / f"r{pick}-{target}"
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(artifacts["run"], folder)
    if target.startswith("summary"):
        data = json.loads((folder / SUM).read_text())
        paths = [p for p, _ in leaves(data) if p]
        set_path(data, paths[pick % len(paths)], value, delete=target == "summary-delete")
        (folder / SUM).write_text(json.dumps(data))
    else:
        lines = (folder / TS).read_text().split("\n")
        i = pick % len(lines)
        if target == "csv-line":
            lines[i] = json.dumps(value)
        elif target == "csv-cut":
            text = "\n".join(lines)
            lines = [text[: pick % len(text)]]
        else:
            cells = lines[i].split(",")
            cells[pick % len(cells)] = str(value)
            lines[i] = ",".join(cells)
        (folder / TS).write_text("\n".join(lines))
    try:
        result = load_result(folder)
    except InputError as err:
        one_line(err)
    else:
        assert len(result.t) == len(result.x) and np.all(np.diff(result.t) >= 0)


if __name__ == "__main__":  # the count of cases per class
    counts = Counter(case_class(c) for c in CASES)
    for name in CLASSES:
        print(f"{name:10s} {counts[name]}")
    print(f"{'total':10s} {len(CASES)}")
    sys.exit(0)
