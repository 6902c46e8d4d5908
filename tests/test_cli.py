"""The ``auvguide`` command line: listings, a run, exit codes 0 / 1 / 2, one-line input errors.

Most calls go through typer's CliRunner (in-process, fast); a few run the installed console
script in a subprocess, as a user would."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.missions import load_mission
from auvguide.results import load_summary
from auvguide.sim import simulate

SRC = Path(__file__).resolve().parents[1] / "src" / "auvguide"
PAPER_VEHICLE = SRC / "vehicles" / "paper.yaml"
CASE1 = SRC / "missions" / "case1.yaml"


def invoke(*args):
    result = CliRunner().invoke(app, [str(a) for a in args])
    # a command may only end by returning or by typer.Exit / SystemExit, never by a crash
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


def console_script():
    """The installed ``auvguide`` entry point next to this interpreter (or on PATH)."""
    candidate = Path(sys.executable).parent / "auvguide"
    if candidate.exists():
        return str(candidate)
    found = shutil.which("auvguide")
    if found is None:
        pytest.skip("the auvguide console script is not installed")
    return found


def run_script(*args, cwd=None):
    return subprocess.run([console_script(), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)


def table_rows(text):
    """First cell -> the rest of the row, for rich tables without box characters."""
    rows = {}
    for line in text.splitlines():
        cells = line.split()
        if cells:
            rows.setdefault(cells[0], line)
    return rows


def waypoint_rows(text):
    """Rows of the run table: waypoint number -> cells."""
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("│┃").split("│")]
        if len(cells) >= 7 and cells[0].isdigit():
            rows[int(cells[0])] = cells
    return rows


# ----------------------------------------------------------------------------- listings


def test_vehicles_lists_paper():
    r = invoke("vehicles")
    assert r.exit_code == 0
    assert "paper" in table_rows(r.stdout)


def test_vehicle_shows_units_and_assumptions():
    r = invoke("vehicles", "paper")
    assert r.exit_code == 0, r.output
    rows = table_rows(r.stdout)
    assert "188.43" in rows["mass"] and " kg " in rows["mass"] + " "
    assert " N " in rows["weight"] and " N " in rows["buoyancy"]
    assert "kg*m^2" in rows["inertia"]
    assert " m " in rows["center_of_gravity"]
    for damping in ("linear_damping", "quadratic_damping"):
        assert "ASSUMPTION" in rows[damping]
    assert "N*s/m" in rows["linear_damping"]


@pytest.mark.slow
def test_missions_lists_the_paper_cases():
    r = invoke("missions")
    assert r.exit_code == 0
    rows = table_rows(r.stdout)
    for name, n_wp, mode in [
        ("case1", 6, "paper"),
        ("case1-smooth", 6, "smooth"),
        ("case2", 50, "paper"),
        ("case2-smooth", 50, "smooth"),
    ]:
        assert name in rows
        assert rows[name].split()[1:3] == [str(n_wp), mode]


@pytest.mark.slow
def test_console_script_lists_missions():
    r = run_script("missions")
    assert r.returncode == 0, r.stderr
    for name in ("case1", "case1-smooth", "case2", "case2-smooth"):
        assert name in table_rows(r.stdout)


# ----------------------------------------------------------------------------- runs


def test_run_case1(tmp_path):
    out = tmp_path / "case1"
    r = invoke("run", "case1", "--out", out, "--no-figures")
    assert r.exit_code == 0, r.output
    assert (out / "timeseries.csv").is_file() and (out / "summary.json").is_file()
    assert not list(out.glob("*.png")) and not list(out.glob("*.pdf"))
    rows = waypoint_rows(r.stdout)
    assert sorted(rows) == [1, 2, 3, 4, 5, 6]
    assert all(cells[6] == "hit" for cells in rows.values())
    s = load_summary(out)
    assert s["all_hit"] is True and s["mission"] == "case1"
    # the table shows the same hit times as the summary
    for w in s["waypoints"]:
        assert float(rows[w["index"]][4]) == pytest.approx(w["hit_time_s"], abs=0.006)


@pytest.mark.slow
def test_console_script_run(tmp_path):
    out = tmp_path / "run"
    r = run_script("run", "case1", "--out", out, "--no-figures")
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    assert load_summary(out)["all_hit"] is True
    assert sorted(waypoint_rows(r.stdout)) == [1, 2, 3, 4, 5, 6]


def test_default_run_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = invoke("run", "case1", "--no-figures")
    assert r.exit_code == 0
    assert (tmp_path / "results" / "case1" / "summary.json").is_file()


def write_yaml(path, data):
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def case1_data():
    return yaml.safe_load(CASE1.read_text())


@pytest.mark.slow
@pytest.mark.parametrize("via_script", [False, True])
def test_run_out_of_time_exits_1_and_names_missed(tmp_path, via_script):
    data = case1_data()
    data["simulation"]["time_limit_s"] = 30.0
    path = write_yaml(tmp_path / "short.yaml", data)
    expected = simulate(load_mission(path))
    missed = expected.missed()
    assert missed and not expected.ok
    out = tmp_path / "out"
    if via_script:
        p = run_script("run", path, "--out", out, "--no-figures")
        code, stdout, stderr = p.returncode, p.stdout, p.stderr
    else:
        r = invoke("run", path, "--out", out, "--no-figures")
        code, stdout, stderr = r.exit_code, r.stdout, r.stderr
    assert code == 1
    assert "Traceback" not in stderr
    # one line a script can grep, whatever the terminal width
    lines = [l for l in stderr.splitlines() if "missed waypoints" in l]
    assert len(lines) == 1, stderr
    assert ("missed waypoints: " + ", ".join(map(str, missed)) + ";") in lines[0], stderr
    assert f"stuck on waypoint {missed[0]}, closest " in lines[0], stderr
    rows = waypoint_rows(stdout)
    assert [n for n, cells in rows.items() if cells[6] == "missed"] == missed
    assert load_summary(out)["all_hit"] is False  # the partial run is kept


# ----------------------------------------------------------------------------- bad missions


def _del(key):
    def f(d):
        del d[key]

    return f


def _set(*path_value):
    *path, value = path_value

    def f(d):
        node = d
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value

    return f


# (id, mutation, expected field in the message, a word of the problem)
BAD_MISSIONS = [
    ("no-gains", _del("gains"), "gains", "required"),
    ("no-name", _del("name"), "name", "required"),
    ("unknown-vehicle", _set("vehicle", "submarine-x"), "vehicle", "no such vehicle"),
    ("empty-waypoints", _set("waypoints_m", []), "waypoints_m", "at least 1"),
    ("nan-waypoint", _set("waypoints_m", 2, 1, float("nan")), "waypoints_m[3][2]", "finite"),
    ("negative-dt", _set("simulation", "dt_s", -0.01), "simulation.dt_s", "greater than 0"),
    ("zero-radius", _set("acceptance_radius_m", 0.0), "acceptance_radius_m", "greater than 0"),
    ("negative-radius", _set("acceptance_radius_m", -0.1), "acceptance_radius_m", "greater than 0"),
    ("unknown-key", _set("colour", "yellow"), "colour", "unknown field"),
    ("unknown-nested-key", _set("reference", "speed", 2.0), "reference.speed", "unknown field"),
    ("eleven-alphas", _set("gains", {"alpha": [1.0] * 11}), "gains", "12 values"),
    ("thirteen-alphas", _set("gains", {"alpha": [1.0] * 13}), "gains", "12 values"),
]


def assert_one_line_input_error(code, stderr, stdout, path, field, problem, out):
    assert code == 2, stdout + stderr
    lines = [l for l in stderr.splitlines() if l.strip()]
    assert len(lines) == 1, stderr
    line = lines[0]
    assert str(path) in line, line
    # the field, or a part of it (parameters.mass.value for parameters.mass), then the problem
    assert re.search(rf": {re.escape(field)}(\.[\w.\[\]]+)?: ", line), line
    assert problem.lower() in line.lower(), line
    assert "Traceback" not in stderr + stdout
    assert not out.exists(), "no run folder for bad input"


@pytest.mark.parametrize("case_id, mutate, field, problem", BAD_MISSIONS, ids=[c[0] for c in BAD_MISSIONS])
def test_bad_mission_file(tmp_path, case_id, mutate, field, problem):
    data = case1_data()
    mutate(data)
    path = write_yaml(tmp_path / f"{case_id}.yaml", data)
    if case_id == "nan-waypoint":
        assert ".nan" in path.read_text()
    out = tmp_path / "out"
    r = invoke("run", path, "--out", out, "--no-figures")
    assert_one_line_input_error(r.exit_code, r.stderr, r.stdout, path, field, problem, out)


@pytest.mark.slow
def test_bad_mission_file_via_console_script(tmp_path):
    data = case1_data()
    data["simulation"]["dt_s"] = -0.01
    path = write_yaml(tmp_path / "negative dt.yaml", data)  # a space in the name, too
    out = tmp_path / "out"
    p = run_script("run", path, "--out", out, "--no-figures")
    assert_one_line_input_error(p.returncode, p.stderr, p.stdout, path, "simulation.dt_s", "greater than 0", out)


def test_missing_mission_file(tmp_path):
    path = tmp_path / "nowhere.yaml"
    r = invoke("run", path, "--out", tmp_path / "out", "--no-figures")
    assert r.exit_code == 2
    assert str(path) in r.stderr and "not found" in r.stderr
    assert not (tmp_path / "out").exists()


# ----------------------------------------------------------------------------- bad vehicles


def _vehicle_value(name, value):
    def f(d):
        d["parameters"][name]["value"] = value

    return f


def _inertia_entry(i, j, value):
    def f(d):
        d["parameters"]["inertia"]["value"][i][j] = value

    return f


def _del_parameter(name):
    def f(d):
        del d["parameters"][name]

    return f


# (id, mutation, field, a word of the problem)
BAD_VEHICLES = [
    ("missing-mass", _del_parameter("mass"), "parameters.mass", "required"),
    ("string-mass", _vehicle_value("mass", "188.43"), "parameters.mass", "number"),
    ("zero-mass", _vehicle_value("mass", 0.0), "parameters.mass", "positive"),
    ("negative-mass", _vehicle_value("mass", -188.43), "parameters.mass", "positive"),
    ("non-symmetric-inertia", _inertia_entry(0, 1, 5.0), "parameters.inertia", "symmetric"),
    (
        "indefinite-inertia",
        _vehicle_value("inertia", [[68.41, 100.0, 0.0], [100.0, 68.41, 0.0], [0.0, 0.0, 141.32]]),
        "parameters.inertia",
        "positive definite",
    ),
    (
        "nan-damping",
        lambda d: d["parameters"]["linear_damping"]["value"].__setitem__(2, float("nan")),
        "parameters.linear_damping",
        "finite",
    ),
    ("nan-weight", _vehicle_value("weight", float("nan")), "parameters.weight", "finite"),
]


@pytest.fixture()
def bad_vehicle(tmp_path, request):
    case_id, mutate = request.param
    data = yaml.safe_load(PAPER_VEHICLE.read_text())
    mutate(data)
    return write_yaml(tmp_path / f"{case_id}.yaml", data)


def test_paper_vehicle_copy_is_fine(tmp_path):
    """The mutations below are the only thing wrong with the bad files."""
    path = write_yaml(tmp_path / "copy.yaml", yaml.safe_load(PAPER_VEHICLE.read_text()))
    assert invoke("vehicles", path).exit_code == 0
    data = case1_data()
    data["vehicle"] = str(path)
    data["simulation"]["time_limit_s"] = 0.5
    mission = write_yaml(tmp_path / "mission.yaml", data)
    r = invoke("run", mission, "--out", tmp_path / "out", "--no-figures")
    assert r.exit_code == 1  # it ran (and ran out of time): the file loaded


@pytest.mark.parametrize(
    "bad_vehicle, field, problem",
    [((c[0], c[1]), c[2], c[3]) for c in BAD_VEHICLES],
    ids=[c[0] for c in BAD_VEHICLES],
    indirect=["bad_vehicle"],
)
def test_bad_vehicle_file(tmp_path, bad_vehicle, field, problem):
    out = tmp_path / "out"
    r = invoke("vehicles", bad_vehicle)
    assert r.exit_code == 2
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1, r.stderr
    assert str(bad_vehicle) in lines[0] and field in lines[0], lines[0]
    assert problem.lower() in lines[0].lower(), lines[0]
    assert "Traceback" not in r.output

    # the same file used by a mission: the error names the vehicle file and its field
    data = case1_data()
    data["vehicle"] = str(bad_vehicle)
    mission = write_yaml(tmp_path / "mission.yaml", data)
    r = invoke("run", mission, "--out", out, "--no-figures")
    assert_one_line_input_error(r.exit_code, r.stderr, r.stdout, bad_vehicle, field, problem, out)


def test_bad_controller_vehicle_file(tmp_path):
    data = yaml.safe_load(PAPER_VEHICLE.read_text())
    data["parameters"]["mass"]["value"] = -1.0
    vehicle = write_yaml(tmp_path / "bad.yaml", data)
    mission_data = case1_data()
    mission_data["controller"] = {"vehicle": str(vehicle)}
    mission = write_yaml(tmp_path / "mission.yaml", mission_data)
    out = tmp_path / "out"
    r = invoke("run", mission, "--out", out, "--no-figures")
    assert_one_line_input_error(r.exit_code, r.stderr, r.stdout, vehicle, "parameters.mass", "positive", out)


@pytest.mark.slow
def test_bad_vehicle_file_via_console_script(tmp_path):
    data = yaml.safe_load(PAPER_VEHICLE.read_text())
    data["parameters"]["inertia"]["value"][2][0] = 3.0
    path = write_yaml(tmp_path / "asym.yaml", data)
    p = run_script("vehicles", path)
    assert p.returncode == 2
    assert "Traceback" not in p.stderr
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and str(path) in lines[0] and "parameters.inertia" in lines[0]
