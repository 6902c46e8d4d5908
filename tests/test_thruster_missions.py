"""The thruster vehicles end to end: the built-in BlueROV2 Heavy and RexROV2 missions, the
thruster stage against the ideal one, the recorded thruster columns and the thrust lag."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

import auvguide
from auvguide import Mission, load_result, simulate
from auvguide.results import TAU_COLUMNS

VEHICLES = Path(auvguide.__file__).parent / "vehicles"
MISSIONS = ["bluerov2-inspection", "bluerov2-inspection-current", "rexrov2-survey", "rexrov2-survey-mismatch"]


def thruster_forces(result):
    """(f_cmd, f_actual), each (n_samples, n_thrusters), from the recorded columns."""
    column = {name: k for k, name in enumerate(result.actuator_columns)}
    n = sum(1 for name in column if name.endswith("_cmd_N") and name.startswith("f"))
    pick = lambda suffix: result.actuators[:, [column[f"f{i + 1}{suffix}"] for i in range(n)]]
    return pick("_cmd_N"), pick("_N")


def B_matrix(mission):
    a = mission.stages.actuators
    return np.array(a.B)[:, : int(a.n)]


@pytest.mark.parametrize("name", MISSIONS)
def test_mission_hits_every_waypoint_with_the_thruster_limits(name):
    m = Mission.builtin(name)
    assert m.spec.actuators.model == "thrusters" and m.spec.acceptance_radius_m == 0.1
    r = simulate(m)
    assert r.ok, (name, r.message, r.missed())
    assert np.all(r.closest < 0.1)
    assert r.metrics["max_error_at_hits_m"] < 0.1
    f_cmd, f = thruster_forces(r)
    lower, upper = np.array([r.actuator_limits[c] for c in sorted(r.actuator_limits, key=lambda c: int(c[9:]))]).T
    assert np.all(f_cmd >= lower - 1e-9) and np.all(f_cmd <= upper + 1e-9)
    assert np.all(f >= lower - 1e-9) and np.all(f <= upper + 1e-9)


def far_limits_vehicle(tmp_path):
    """bluerov2-heavy with every thrust limit at 1e6 N and no lag."""
    data = yaml.safe_load((VEHICLES / "bluerov2-heavy.yaml").read_text())
    data["name"] = "bluerov2-heavy-unlimited"
    for t in data["thrusters"]:
        t["forward_limit"]["value"] = 1.0e6
        t["reverse_limit"]["value"] = 1.0e6
        t["time_constant"]["value"] = 0.0
    path = tmp_path / "bluerov2-heavy-unlimited.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.parametrize("name", ["bluerov2-inspection", "bluerov2-inspection-current"])
def test_thrusters_without_limits_or_lag_equal_the_ideal_force(tmp_path, name):
    base = Mission.builtin(name).with_changes(
        {"vehicle": str(far_limits_vehicle(tmp_path)), "simulation.time_limit_s": 80.0, "simulation.record_every": 1}
    )
    thrusters = simulate(base.with_changes({"actuators.model": "thrusters"}))
    ideal = simulate(base.with_changes({"actuators.model": "ideal"}))
    assert len(thrusters.t) == len(ideal.t) > 7000
    assert np.abs(thrusters.x - ideal.x).max() < 1e-9
    assert np.abs(thrusters.tau - ideal.tau).max() < 1e-9
    assert np.isnan(ideal.hit_time).sum() == np.isnan(thrusters.hit_time).sum()
    np.testing.assert_allclose(thrusters.hit_time[:2], ideal.hit_time[:2], atol=1e-12)
    assert thrusters.metrics["max_allocation_error_N_Nm"] < 1e-9
    assert max(thrusters.actuator_saturated_fraction.values()) == 0.0


@pytest.fixture(scope="module")
def saturating(tmp_path_factory):
    """bluerov2-inspection asked to cruise at 1.5 m/s, above the 0.91 m/s full-forward speed,
    every step recorded and saved: its thrusters saturate."""
    m = Mission.builtin("bluerov2-inspection").with_changes(
        {
            "reference.cruise_speed_m_s": 1.5,
            "reference.max_acceleration_m_s2": 0.3,
            "simulation.time_limit_s": 50.0,
            "simulation.record_every": 1,
        }
    )
    r = simulate(m)
    folder = tmp_path_factory.mktemp("saturating")
    r.save(folder)
    return m, r, folder


def test_recorded_thrust_is_the_lag_at_its_time_and_the_body_force_its_mean(saturating):
    """Row k holds f(t_k) and the force the plant receives over [t_k, t_k + dt]: B times the
    lags' exact mean f_cmd + (f(t_k) - f_cmd) (1 - exp(-x)) / x, x = dt / T; the next row's
    thrust is f_cmd + (f(t_k) - f_cmd) exp(-x)."""
    m, r, _ = saturating
    f_cmd, f = thruster_forces(r)
    assert f.shape[1] == 8
    x = r.dt / np.array(m.stages.actuators.time_constant)[:8]
    mean = f_cmd + (f - f_cmd) * (1 - np.exp(-x)) / x
    np.testing.assert_allclose(mean @ B_matrix(m).T, r.tau, rtol=0, atol=1e-9)
    np.testing.assert_allclose(f[1:], (f_cmd + (f - f_cmd) * np.exp(-x))[:-1], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(f[0], np.zeros(8))  # at rest when the run starts


def test_saturation_and_allocation_error_agree_with_the_columns(saturating):
    m, r, _ = saturating
    f_cmd, _ = thruster_forces(r)
    a = m.stages.actuators
    n = int(a.n)
    lower, upper = np.array(a.lower)[:n], np.array(a.upper)[:n]
    assert max(r.actuator_saturated_fraction.values()) > 0.05  # the demand is beyond reach
    # the kernel counts the steps before each plant step: every recorded row but the final one
    at_limit = (f_cmd[:-1] <= lower + 1e-9) | (f_cmd[:-1] >= upper - 1e-9)
    for j in range(n):
        assert r.actuator_saturated_fraction[f"thruster_{j + 1}"] == pytest.approx(at_limit[:, j].mean(), abs=1e-12)
    cmd = {c: k for k, c in enumerate(r.actuator_columns)}
    tau_cmd = r.actuators[:, [cmd[c] for c in ("X_cmd_N", "Y_cmd_N", "Z_cmd_N", "K_cmd_Nm", "M_cmd_Nm", "N_cmd_Nm")]]
    error = np.linalg.norm(f_cmd @ B_matrix(m).T - tau_cmd, axis=1)[:-1]
    assert r.metrics["max_allocation_error_N_Nm"] == pytest.approx(error.max(), rel=1e-9)
    assert 0.0 < r.metrics["rms_allocation_error_N_Nm"] < r.metrics["max_allocation_error_N_Nm"]
    # where no thruster is at a limit the demand is met exactly
    free = ~at_limit.any(axis=1)
    assert free.sum() > 100 and error[free].max() < 1e-9


def test_saved_thruster_columns_and_summary(saturating):
    m, r, folder = saturating
    header = (folder / "timeseries.csv").read_text().split("\n", 1)[0].split(",")
    assert [c for c in header if c.startswith("f")] == [f"f{i}_cmd_N" for i in range(1, 9)] + [
        f"f{i}_N" for i in range(1, 9)
    ]
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["actuator_saturated_fraction"] == r.actuator_saturated_fraction
    assert summary["max_allocation_error_N_Nm"] == r.metrics["max_allocation_error_N_Nm"] > 0
    assert summary["actuator_limits"]["thruster_1"] == [-39.913, 51.485]
    back = load_result(folder)
    assert back.actuator_limits == r.actuator_limits
    np.testing.assert_allclose(back.actuators, r.actuators, rtol=1e-9, atol=1e-9)
    assert TAU_COLUMNS[0] in header


def test_thrust_lag_in_closed_loop_is_first_order():
    """With the command held for 0.5 s the thrust after each new command is
    f(t) = f_cmd + (f_0 - f_cmd) exp(-t/T), T = 0.0287 s (the file's lag), recorded at every
    0.01 s step from the command's own time stamp on (ratio 1 at the first row)."""
    m = Mission.builtin("bluerov2-inspection").with_changes(
        {"simulation.control_period_s": 0.5, "simulation.time_limit_s": 3.0, "simulation.record_every": 1}
    )
    T = float(m.stages.actuators.time_constant[0])
    assert T == 0.0287
    r = simulate(m)
    f_cmd, f = thruster_forces(r)
    dt, checked = r.dt, 0
    for k0 in range(50, len(r.t) - 50, 50):  # control samples after the first
        step = f_cmd[k0] - f[k0]
        j = int(np.argmax(np.abs(step)))
        assert np.all(f_cmd[k0 : k0 + 50] == f_cmd[k0])  # held
        if abs(step[j]) < 1e-3:
            continue
        ratio = (f_cmd[k0 : k0 + 50, j] - f[k0 : k0 + 50, j]) / step[j]
        expected = np.exp(-np.arange(0, 50) * dt / T)
        np.testing.assert_allclose(ratio, expected, rtol=0, atol=1e-9)
        checked += 1
    assert checked >= 3


def downstream_run(kd, u0=0.6, u_c=0.3, t_end=70.0):
    """BlueROV2 Heavy (ideal force) tracking a reference that runs north at u0 in a constant
    current u_c toward north, surge PD K_p = 1, K_d = kd; the law does not know the current."""
    m = Mission.from_dict(
        {
            "name": "downstream",
            "vehicle": "bluerov2-heavy",
            "actuators": {"model": "ideal"},
            "initial_state": {"position_m": [0, 0, 5]},
            "waypoints_m": [[300, 0, 5]],
            "reference": {
                "mode": "smooth",
                "cruise_speed_m_s": u0,
                "max_acceleration_m_s2": 0.05,
                "max_pitch_deg": 1.0,
            },
            "gains": {
                "natural_frequency_rad_s": [1.0, 1.0, 1.0, 3.5, 3.5, 3.5],
                "damping_ratio": [kd / 2.0, 1.0, 1.0, 0.9, 0.9, 0.9],
            },
            "current": {"model": "constant", "speed_m_s": u_c, "direction_deg": 0.0},
            "simulation": {"time_limit_s": t_end, "record_every": 10},
        }
    )
    return m, simulate(m)


def test_downstream_damping_cancellation_needs_m_kd_above_2_dq_uc():
    """The law cancels D(u) u at the ground speed u, the plant sees D(u - u_c)(u - u_c): about
    u0 > u_c the surge error obeys m e'' + (m K_d - 2 d_q u_c) e' + m K_p e = const, stable only for
    K_d > 2 d_q u_c / m (the condition the BlueROV2 missions' gains are chosen by). Stable, it
    settles ahead of the reference by [D(u0) u0 - D(u0 - u_c)(u0 - u_c)] / (m K_p)."""
    u0, u_c = 0.6, 0.3
    m, _ = downstream_run(1.0)
    model = m.stages.plant
    mass = float(model.M[0, 0])  # m + X_udot
    d_l, d_q = float(model.D_lin[0, 0]), float(model.D_quad[0, 0])
    kd_star = 2.0 * d_q * u_c / mass
    assert kd_star == pytest.approx(4.26, abs=0.01)
    _, above = downstream_run(1.1 * kd_star)
    late = above.t > 60.0
    assert np.abs(above.x[late, 6] - u0).max() < 1e-3
    drag = lambda u: d_l * u + d_q * abs(u) * u
    offset = (drag(u0) - drag(u0 - u_c)) / mass  # K_p = 1
    assert np.abs(above.e[late, 0] - offset).max() < 1e-3
    _, below = downstream_run(0.9 * kd_star)
    swing = below.x[late, 6].max() - below.x[late, 6].min()
    assert swing > 1.0  # a limit cycle, not a steady speed
