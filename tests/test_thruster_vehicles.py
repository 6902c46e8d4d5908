"""The fully actuated presets (BlueROV2 Heavy, RexROV2): published values, the thruster
geometry against UUV Simulator's own allocation matrix, full-forward top speed against the
closed form, the ENU/FLU -> NED/FRD conversion, and one-line errors for bad thruster sections."""

import copy
from dataclasses import replace

import numpy as np
import pytest
import yaml
from scipy.optimize import brentq, linprog
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.errors import InputError
from auvguide.open_loop import simulate_open_loop
from auvguide.vehicles import builtin_vehicles, load_vehicle
from auvguide.vehicles.loader import FOLDER

SIGNS6 = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])  # the diagonal of T6

# rexrov2_control/config/TAM.yaml (UUV Simulator), 6 x 6 in FLU, columns thruster_0..5
REXROV2_TAM_FLU = np.array(
    [
        [0.0, 0.2588192276583895, 0.0, 0.0, 0.9063078136609996, 0.9063078136609996],
        [0.9999999999999744, 0.0, 0.3826835895134471, 0.3826835895134471, 0.4226182046445928, -0.4226182046445928],
        [0.0, 0.9659257773733522, 0.9238794674182862, -0.9238794674182862, 0.0, 0.0],
        [
            -0.23729999999999393,
            0.0,
            -0.6957355424885819,
            -0.6957355424885819,
            -0.10159741639656011,
            0.10159741639656011,
        ],
        [0.0, 0.946145736358475, -0.7995252448269914, 0.7995253373805782, 0.2178763984041043, 0.2178763984041043],
        [0.4877999999999876, 0.0, 0.3311744245549398, 0.33117433217493447, -0.7638899192332406, 0.7638899192332406],
    ]
)


def test_presets_are_built_in():
    assert {"bluerov2-heavy", "rexrov2", "rexrov2-exact", "paper"} <= set(builtin_vehicles())


@pytest.mark.parametrize("name", ["bluerov2-heavy", "rexrov2", "rexrov2-exact"])
def test_configuration_matrix_has_rank_6(name):
    B = load_vehicle(name).thrusters.configuration_matrix
    assert np.linalg.matrix_rank(B) == 6
    assert np.linalg.svd(B, compute_uv=False).min() > 0.05


def test_bluerov2_heavy_published_values():
    """von Benzon et al. 2022, Table A1, and Blue Robotics' T200 data at 16 V."""
    v = load_vehicle("bluerov2-heavy")
    assert v.mass == 13.5
    assert v.weight == pytest.approx(13.5 * 9.82) and v.buoyancy == pytest.approx(1000 * 9.82 * 0.0134)
    np.testing.assert_array_equal(np.diag(v.inertia), [0.26, 0.23, 0.37])
    np.testing.assert_array_equal(v.r_b, [0, 0, -0.01])
    np.testing.assert_array_equal(np.diag(v.added_mass), [6.36, 7.12, 18.68, 0.189, 0.135, 0.222])
    np.testing.assert_array_equal(np.diag(v.linear_damping), [13.7, 0, 33.0, 0, 0.8, 0])
    np.testing.assert_array_equal(np.diag(v.quadratic_damping), [141.0, 217.0, 190.0, 1.19, 0.47, 1.5])
    t = v.thrusters
    assert len(t) == 8
    np.testing.assert_allclose(t.forward, 5.25 * 9.80665, rtol=1e-4)
    np.testing.assert_allclose(t.reverse, 4.07 * 9.80665, rtol=1e-4)
    # the layout is mirror-symmetric about the x-z plane (thrusters 1/2, 3/4, 5/6, 7/8)
    for i, j in ((0, 1), (2, 3), (4, 5), (6, 7)):
        np.testing.assert_array_equal(t.positions[i] * [1, -1, 1], t.positions[j])
    # the thrust curve ends at the limits and passes through zero at zero command
    for curve, fwd, rev in zip(t.curves, t.forward, t.reverse):
        assert curve(1.0) == fwd and curve(-1.0) == -rev and curve(0.0) == 0.0
    assert all(p.assumption for p in (t.entries[0].direction, t.entries[0].time_constant))


def test_rexrov2_geometry_matches_uuv_simulator_allocation_matrix():
    """B from the xacro's thruster origins, converted to FRD, is T6 times UUV Simulator's TAM."""
    for name in ("rexrov2", "rexrov2-exact"):
        B = load_vehicle(name).thrusters.configuration_matrix
        np.testing.assert_allclose(B, SIGNS6[:, None] * REXROV2_TAM_FLU, atol=1e-6)


# --------------------------------------------------------------------------- top speed


def test_full_forward_thrust_settles_at_the_closed_form_speed():
    """The largest surge force the eight T200s give while holding depth and attitude
    (a linear programme over the limits) drives the BlueROV2 Heavy to the u that solves
    X_u u + X_u|u| u|u| = F_max."""
    v = load_vehicle("bluerov2-heavy")
    t = v.thrusters
    B = t.configuration_matrix
    trim = np.array([0.0, -(v.weight - v.buoyancy), 0.0, 0.0, 0.0])  # sway, heave, roll, pitch, yaw
    lp = linprog(-B[0], A_eq=B[1:], b_eq=trim, bounds=list(zip(-t.reverse, t.forward)), method="highs")
    assert lp.status == 0
    f_full = lp.x
    assert np.all(f_full <= t.forward + 1e-9) and np.all(f_full >= -t.reverse - 1e-9)
    tau = B @ f_full
    F_max = tau[0]
    X_u, X_uu = v.linear_damping[0, 0], v.quadratic_damping[0, 0]
    u_star = brentq(lambda u: X_u * u + X_uu * u * abs(u) - F_max, 0.0, 10.0, xtol=1e-15)
    result = simulate_open_loop(v, np.zeros(12), tau, t_final=6.0, dt=0.01)
    assert result.ok
    assert abs(result["u"][-1] - u_star) < 1e-6
    assert np.abs(result.nu[-1, 1:]).max() < 1e-9 and np.abs(result.eta[-1, 2:]).max() < 1e-9


# --------------------------------------------------------------------------- FLU -> NED


def _file(name):
    return yaml.safe_load((FOLDER / f"{name}.yaml").read_text())


def test_flu_matrices_are_converted_entry_for_entry():
    raw = _file("rexrov2-exact")["parameters"]
    v = load_vehicle("rexrov2-exact")
    assert v.frame == "flu"
    M_A = np.array(raw["added_mass"]["value"])
    for i in range(6):
        for j in range(6):
            assert v.added_mass[i, j] == SIGNS6[i] * SIGNS6[j] * M_A[i, j]
    I_flu = np.array(raw["inertia"]["value"])
    for i in range(3):
        for j in range(3):
            assert v.inertia[i, j] == SIGNS6[i] * SIGNS6[j] * I_flu[i, j]
    np.testing.assert_array_equal(np.diag(v.linear_damping), raw["linear_damping"]["value"])
    np.testing.assert_array_equal(v.r_b, [0.0, 0.0, -0.3])  # 0.3 m above the CG in FLU
    for k, entry in enumerate(_file("rexrov2-exact")["thrusters"]):
        np.testing.assert_array_equal(v.thrusters.positions[k], np.array(entry["position"]["value"]) * [1, -1, -1])


def test_flu_force_gives_the_same_motion_in_both_descriptions():
    """A constant force along FLU +y on the RexROV2 (exact set: full added mass, products of
    inertia) is a force along FRD -y: integrated with the FLU numbers and with the converted
    ones, nu_frd = T6 nu_flu and eta_frd = (x, -y, -z, phi, -theta, -psi) at every step.
    Restoring forces are left out (W = B at the CG): the plant's gravity points along +z of
    NED only, so an FLU run with gravity would describe another world."""
    raw = _file("rexrov2-exact")["parameters"]
    ned = load_vehicle("rexrov2-exact")
    ned = replace(ned, buoyancy=ned.weight, r_b=np.zeros(3))
    flu = replace(
        ned,
        inertia=np.array(raw["inertia"]["value"]),
        added_mass=np.array(raw["added_mass"]["value"]),
        linear_damping=np.diag(raw["linear_damping"]["value"]),
        quadratic_damping=np.diag(raw["quadratic_damping"]["value"]),
    )
    tau_flu = np.array([0.0, 800.0, 0.0, 0.0, 0.0, 0.0])
    run_flu = simulate_open_loop(flu, np.zeros(12), tau_flu, t_final=20.0, dt=0.01)
    run_ned = simulate_open_loop(ned, np.zeros(12), SIGNS6 * tau_flu, t_final=20.0, dt=0.01)
    assert run_flu.ok and run_ned.ok
    # the couplings make it a real 6-DOF motion, not a pure sway
    assert np.abs(run_flu.nu[:, [3, 5]]).max() > 1e-3
    np.testing.assert_allclose(run_ned.nu, run_flu.nu * SIGNS6, rtol=0, atol=1e-9)
    np.testing.assert_allclose(run_ned.eta, run_flu.eta * SIGNS6, rtol=0, atol=1e-9)
    assert run_ned["v"][-1] < 0 < run_flu["v"][-1]


# --------------------------------------------------------------------------- bad files


def _set(index, field, value):
    def mutate(d):
        d["thrusters"][index][field]["value"] = value

    return mutate


def _unit(index, field, unit):
    def mutate(d):
        d["thrusters"][index][field]["unit"] = unit

    return mutate


def _horizontal_only(d):
    d["thrusters"] = d["thrusters"][:4]


def _both_axes(d):
    d["thrusters"][0]["orientation"] = {"value": [0, 0, 45], "unit": "deg", "source": "x"}


def _curve_beyond_limit(d):
    d["thrusters"][2]["thrust_curve"]["points"]["value"][-1][1] = 60.0


def _short_weights(d):
    d["allocation"] = {"weights": {"value": [1.0] * 7, "unit": "-", "source": "x"}}


def _seventeen(d):
    d["thrusters"] = d["thrusters"] * 3


BAD_THRUSTERS = [
    # (id, mutation, field named, a word of the problem)
    ("zero-direction", _set(3, "direction", [0.0, 0.0, 0.0]), "thrusters[4].direction", "norm 0"),
    ("non-unit-direction", _set(1, "direction", [1.0, 0.1, 0.0]), "thrusters[2].direction", "unit vector"),
    ("negative-forward", _set(0, "forward_limit", -51.0), "thrusters[1].forward_limit", "positive"),
    ("zero-reverse", _set(5, "reverse_limit", 0.0), "thrusters[6].reverse_limit", "positive"),
    ("negative-lag", _set(2, "time_constant", -0.1), "thrusters[3].time_constant", "negative"),
    ("rank-deficient", _horizontal_only, "thrusters", "heave"),
    ("short-position", _set(2, "position", [0.1, 0.2]), "thrusters[3].position", "3 numbers"),
    ("long-direction", _set(4, "direction", [0.0, 0.0, 1.0, 0.0]), "thrusters[5].direction", "3 numbers"),
    ("short-weights", _short_weights, "allocation.weights", "8 numbers"),
    ("wrong-lag-unit", _unit(6, "time_constant", "ms"), "thrusters[7].time_constant", "unit"),
    ("direction-and-orientation", _both_axes, "thrusters[1]", "either"),
    ("curve-beyond-limit", _curve_beyond_limit, "thrusters[3].thrust_curve.points", "forward_limit"),
    ("unknown-field", lambda d: d["thrusters"][7].update(colour="red"), "thrusters[8].colour", "unknown"),
    ("string-limit", _set(1, "forward_limit", "fifty"), "thrusters[2].forward_limit", "number"),
    ("not-a-list", lambda d: d.update(thrusters={"T1": 1}), "thrusters", "list"),
    ("seventeen-thrusters", _seventeen, "thrusters", "at most 16"),
]


@pytest.mark.parametrize("case_id, mutate, field, problem", BAD_THRUSTERS, ids=[c[0] for c in BAD_THRUSTERS])
def test_bad_thruster_section_is_one_line_exit_2(tmp_path, case_id, mutate, field, problem):
    data = copy.deepcopy(_file("bluerov2-heavy"))
    mutate(data)
    path = tmp_path / f"{case_id}.yaml"
    path.write_text(yaml.safe_dump(data))
    r = CliRunner().invoke(app, ["vehicles", str(path)])
    assert r.exit_code == 2, r.output
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, r.stderr
    assert lines[0].removeprefix("error: ").startswith(f"{path}: {field}"), lines[0]
    assert problem.lower() in lines[0].lower(), lines[0]
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    assert info.value.field.startswith(field)


def _drop(name):
    def mutate(d):
        del d["parameters"][name]

    return mutate


BAD_FILES = [
    # the sections around the thrusters: frame, weight and buoyancy from gravity, volume, density
    ("unknown-frame", lambda d: d.update(frame="enu"), "frame", "ned"),
    ("no-weight-no-gravity", _drop("gravity"), "parameters.weight", "gravity"),
    ("volume-without-density", _drop("density"), "parameters.density", "required"),
    (
        "buoyancy-and-volume",
        lambda d: d["parameters"].update(buoyancy={"value": 131.6, "unit": "N", "source": "x"}),
        "parameters.buoyancy",
        "not both",
    ),
    ("negative-volume", lambda d: d["parameters"]["volume"].update(value=-0.0134), "parameters.volume", "positive"),
    (
        "allocation-without-thrusters",
        lambda d: (d.pop("thrusters"), d.update(allocation={})),
        "allocation",
        "thrusters",
    ),
]


@pytest.mark.parametrize("case_id, mutate, field, problem", BAD_FILES, ids=[c[0] for c in BAD_FILES])
def test_bad_vehicle_sections(tmp_path, case_id, mutate, field, problem):
    data = copy.deepcopy(_file("bluerov2-heavy"))
    mutate(data)
    path = tmp_path / f"{case_id}.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    assert info.value.field == field, str(info.value)
    assert problem.lower() in info.value.problem.lower(), str(info.value)


def test_unmutated_copy_loads(tmp_path):
    """The harness: the built-in file written back unchanged loads."""
    path = tmp_path / "copy.yaml"
    path.write_text(yaml.safe_dump(_file("bluerov2-heavy")))
    assert len(load_vehicle(path).thrusters) == 8


def test_cli_prints_the_thruster_table():
    r = CliRunner().invoke(app, ["vehicles", "bluerov2-heavy"], env={"COLUMNS": "250"})
    assert r.exit_code == 0, r.output
    rows = {line.split()[0]: line for line in r.stdout.splitlines() if line.strip()}
    for k in range(1, 9):
        assert f"T{k}" in rows
    assert "51.485" in rows["T1"] and "39.913" in rows["T1"] and "0.0287" in rows["T1"]
    assert "position of T1 (horizontal): von Benzon et al. 2022, Table A1" in r.stdout
    assert "forward_limit: Blue Robotics T200" in r.stdout


def test_paper_vehicle_has_no_thrusters():
    v = load_vehicle("paper")
    assert v.thrusters is None
    with pytest.raises(InputError, match="no thrusters"):
        v.thruster_settings()
