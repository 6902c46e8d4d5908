"""Control options under current: the PD steady offset (predicted vs simulated), integral action,
actuator saturation, current feed-forward, the current missions, and bad current sections."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvguide.batch import run_batch, run_one, variant
from auvguide.cli import app
from auvguide.core import jacobian, rotation_matrix
from auvguide.core.control.computed_torque import computed_torque
from auvguide.core.dynamics.kinematics import eta_dot_into
from auvguide.core.environment.current import current_velocity_into
from auvguide.errors import InputError
from auvguide.missions import load_mission
from auvguide.sim import simulate

EVERY_STEP = {"simulation.record_every": 1}  # the built-in missions record at 10 Hz only
CROSS = {
    "current.model": "constant",
    "current.speed_m_s.mean": 0.5,
    "current.direction_deg.mean": 90.0,
    "current.vertical_angle_deg.mean": 0.0,
}


def hold_mission(overrides=None):
    """PD holding one fixed point and level attitude (reference 'fixed'), from 5 m away."""
    base = {
        "name": "hold",
        "frame": "ned",
        "waypoints_m": [[10.0, 5.0, 20.0]],
        "initial_state.position_m": [5.0, 5.0, 20.0],
        "reference.mode": "fixed",
        "reference.fixed_attitude_deg": [0.0, 0.0, 0.0],
        "gains.natural_frequency_rad_s": [0.5] * 3 + [1.0] * 3,
        "gains.damping_ratio": [1.0] * 6,
        "simulation.dt_s": 0.01,
        "simulation.time_limit_s": 300.0,
        "simulation.stop_when_done": False,
        "simulation.record_every": 100,
    }
    base.update(overrides or {})
    return variant("case1", base)


def predicted_steady_error(m):
    """The steady error of the law with no integral action under a constant current it does not know.

    At rest (nu = 0, eta_dot = 0, eta_d constant) the law gives a = -K_p e and
    tau = M J^-1 a + g(eta) (its own model: C(0) 0 = D(0) 0 = 0), while the plant, seeing
    nu_r = -nu_c, needs tau = D(nu_r) nu_r + g(eta) (C_RB(0) 0 = 0, no added mass). So
        M J(eta)^-1 K_p e = D(nu_c) nu_c,   nu_c = [R(Theta)^T v_c; 0],   eta = eta_d + e,
    i.e. e = K_p^-1 J(eta) M^-1 D(nu_c) nu_c. M couples translation and rotation (r_g != 0), so
    the current also tilts the vehicle: J != I at the steady state and the fixed point is solved
    (plain iteration; it contracts fast)."""
    plant, ctrl = m.vehicle.model(), m.controller_vehicle.model()
    assert not plant.has_added_mass  # (the paper vehicle: otherwise C_A terms join D)
    M, D_lin, D_quad = np.asarray(ctrl.M), np.asarray(plant.D_lin), np.asarray(plant.D_quad)
    Kp = np.asarray(m.stages.control.Kp)
    eta_d = np.asarray(m.stages.guidance.fixed_eta_d)
    v_c = np.empty(3)
    current_velocity_into(m.stages.environment["mean"], v_c)
    e = np.zeros(6)
    for _ in range(200):
        eta = eta_d + e
        nu_c = np.concatenate([rotation_matrix(*eta[3:]).T @ v_c, np.zeros(3)])
        e_next = jacobian(eta) @ np.linalg.solve(M, (D_lin + D_quad * np.abs(nu_c)) @ nu_c) / Kp
        if np.abs(e_next - e).max() < 1e-14:
            return e_next
        e = e_next
    raise AssertionError("fixed point did not converge")


def test_pd_steady_offset_matches_prediction():
    m = hold_mission(CROSS)
    r = simulate(m)
    assert r.steps == 30_000  # ran the full time (the offset keeps the waypoint from being "hit")
    predicted = predicted_steady_error(m)
    final = r.e[-1]
    assert np.abs(r.x[-1, 6:]).max() < 1e-9  # settled: at rest in {n}
    assert np.abs(r.e[-1] - r.e[-11]).max() < 1e-9  # and 10 s earlier too
    assert np.linalg.norm(final[:3]) > 1.0  # a real offset (about 3 m downstream)
    assert final[1] > 0  # pushed with the water (east)
    rel = np.linalg.norm(final[:3] - predicted[:3]) / np.linalg.norm(predicted[:3])
    assert rel < 1e-6, (final, predicted)
    assert np.allclose(final[3:], predicted[3:], rtol=1e-6, atol=1e-9)
    # the naive decoupled estimate (J = I, M = m I: only e_y = D_vv(v_c) v_c / (m K_p)) misses the
    # tilt and the x, z offsets it brings (0.13 m, 0.31 m): off by about 10 % of the offset
    plant = m.vehicle.model()
    naive = np.array(
        [0.0, (plant.D_lin[1, 1] + plant.D_quad[1, 1] * 0.5) * 0.5 / (plant.M[0, 0] * m.stages.control.Kp[1]), 0.0]
    )
    assert np.linalg.norm(naive - final[:3]) / np.linalg.norm(final[:3]) > 0.05
    # no current: no offset at all
    calm = simulate(hold_mission())
    assert np.abs(calm.e[-1]).max() < 1e-9


def test_integral_action_removes_the_offset():
    """PID on position, triple pole at -0.5 rad/s: K_d = 1.5, K_p = 0.75, K_i = 0.125 (Routh:
    K_d K_p > K_i). The integral must be allowed to reach K_p e_PD / K_i (about 18 m s)."""
    w = 0.5
    wn, zeta = np.sqrt(3.0) * w, np.sqrt(3.0) / 2
    pid = {
        **CROSS,
        "gains.natural_frequency_rad_s": [wn] * 3 + [1.0] * 3,
        "gains.damping_ratio": [zeta] * 3 + [1.0] * 3,
        "gains.integral_gain": [w**3] * 3 + [0.0] * 3,
        "gains.integral_limit": [100.0] * 6,
    }
    m_pd = hold_mission({**pid, "gains.integral_gain": [0.0] * 6})
    pd = simulate(m_pd)
    r = simulate(hold_mission(pid))
    assert np.linalg.norm(pd.e[-1, :3]) > 0.5
    assert np.linalg.norm(r.e[-1, :3]) < 0.01, r.e[-1]
    # the attitude (no integral there) keeps the same tilt as the PD run
    assert np.allclose(r.e[-1, 3:], predicted_steady_error(m_pd)[3:], rtol=1e-4, atol=1e-7)
    # a too small integral limit caps the integral term and leaves an offset
    capped = simulate(hold_mission({**pid, "gains.integral_limit": [1.0] * 6}))
    assert np.linalg.norm(capped.e[-1, :3]) > 0.1


# ----------------------------------------------------------------------------- saturation


def commanded(m, r, rows):
    """The unsaturated law at recorded states of a paper-mode run (eta_d_dot = eta_d_ddot = 0,
    no integral): a = -K_d eta_dot - K_p e, tau = the body-frame law with the controller's model."""
    ctrl = m.controller_vehicle.model()
    out = np.empty((len(rows), 6))
    eta_dot = np.empty(6)
    for j, k in enumerate(rows):
        eta, nu = r.x[k, :6], r.x[k, 6:]
        eta_dot_into(eta, nu, eta_dot)
        a = -m.stages.control.Kd * eta_dot - m.stages.control.Kp * r.e[k]
        out[j] = computed_torque(ctrl, eta, nu, a)
    return out


@pytest.mark.slow
def test_saturation_limits_applied_force():
    """Case 1, paper mode: the step reference asks for kN. With saturation on, every applied
    force and moment is within the vehicle's limits, the saturated fraction of each axis equals
    the fraction of steps whose commanded value exceeds its limit, and the applied value is the
    commanded one clipped."""
    free = simulate(variant("case1", EVERY_STEP))
    m = variant("case1", {**EVERY_STEP, "saturation": True})
    limits = m.vehicle.tau_limits
    assert limits is not None and m.stages.control.saturate
    assert np.all(np.abs(free.tau).max(0)[:3] > limits[:3])  # unsaturated forces exceed the limits
    r = simulate(m)
    assert r.ok
    assert np.all(np.abs(r.tau) <= limits)
    assert np.all(r.saturated_fraction[:3] > 0.0)
    assert np.array_equal(np.abs(r.tau).max(0) == limits, r.saturated_fraction > 0)
    rows = np.arange(r.steps)  # steps 0 .. steps-1 moved the plant and were counted
    cmd = commanded(m, r, rows)
    over = np.abs(cmd) > limits
    assert np.allclose(over.mean(0), r.saturated_fraction, rtol=0, atol=2.0 / r.steps)
    assert np.allclose(r.tau[rows], np.clip(cmd, -limits, limits), rtol=1e-9, atol=1e-6)
    # the limits cost time: the saturated run arrives later at the last waypoint
    assert r.hit_time[-1] > free.hit_time[-1]


@pytest.mark.slow
def test_smooth_case1_still_hits_every_waypoint_when_saturated():
    """case1-smooth stays within the paper vehicle's limits, so saturation changes nothing."""
    free = run_one(load_mission("case1-smooth"))
    peak = np.abs(simulate(variant("case1-smooth", EVERY_STEP)).tau).max(0)
    m = variant("case1-smooth", {"saturation": True})
    assert np.all(peak < m.vehicle.tau_limits), (peak, m.vehicle.tau_limits)
    r = run_one(m)
    assert r.ok and np.all(r.closest < m.spec.acceptance_radius_m)
    assert np.all(np.diff(r.hit_time) > 0)
    assert np.array_equal(r.saturated_fraction, np.zeros(6))
    assert np.array_equal(r.hit_time, free.hit_time)


# ----------------------------------------------------------------------------- feed-forward

FF_CURRENT = {
    "current.model": "constant",
    "current.speed_m_s.mean": 0.5,
    "current.direction_deg.mean": 120.0,
    "current.vertical_angle_deg.mean": 10.0,
}


@pytest.mark.slow
def test_feedforward_restores_case1_hit_times():
    """With the measured current fed into nu_r of a perfect model, the closed loop is again
    e_ddot + K_d e_dot + K_p e = 0: the same path as without current. Continuous control (the law
    at every RK4 stage) makes the closed-loop vector field the same function, so the runs agree
    to rounding; the sampled law (zero-order hold over a step, while the plant's nu_r moves)
    differs by O(dt) in force, a few steps in the hit times."""
    calm, ff, blind = run_batch(
        [
            variant("case1", {}),
            variant("case1", {**FF_CURRENT, "controller.feedforward_current": True}),
            variant("case1", FF_CURRENT),
        ],
        workers=2,
    )
    dt = calm.dt
    assert calm.ok and ff.ok
    assert np.abs(ff.hit_time - calm.hit_time).max() <= 3 * dt + 1e-9, ff.hit_time - calm.hit_time
    assert not blind.all_hit  # the law alone (PD, K_p = 0.0225) is blown well off by this current

    horizon = {"simulation.control": "continuous", "simulation.time_limit_s": 200.0}
    calm_c = simulate(variant("case1", horizon))
    ff_c = simulate(variant("case1", {**FF_CURRENT, **horizon, "controller.feedforward_current": True}))
    assert np.array_equal(ff_c.hit_time, calm_c.hit_time, equal_nan=True)
    assert np.abs(ff_c.x[:, :6] - calm_c.x[:, :6]).max() < 1e-9
    assert np.abs(ff_c.tau - calm_c.tau).max() > 10.0  # while the force differs: it fights the current


# ----------------------------------------------------------------------------- current missions


@pytest.mark.slow
@pytest.mark.parametrize("name", ["case1-current", "case2-current"])
def test_current_missions_hit_every_waypoint_in_order(name):
    m = load_mission(name)
    assert m.spec.current.model == "gauss_markov"
    r = run_one(m)
    assert r.status == 0 and r.message == "finished", r.message
    assert r.all_hit, r.missed()
    assert np.all(r.closest < 0.1) and m.spec.acceptance_radius_m == 0.1
    assert np.all(np.diff(r.hit_time) > 0), r.hit_time


@pytest.mark.slow
def test_case1_current_hits_are_real_and_the_current_matters():
    """At each recorded hit time the vehicle is within 0.1 m of that waypoint, and it is that
    waypoint that was active; pure PD (no integral) under the same current misses waypoint 2."""
    r = simulate(variant("case1-current", EVERY_STEP))
    assert r.ok
    for i, t_hit in enumerate(r.hit_time):
        k = int(round(t_hit / r.dt))
        assert r.t[k] == pytest.approx(t_hit, abs=1e-9)
        assert np.linalg.norm(r.x[k, :3] - r.waypoints[i]) < 0.1
        if k > 0:
            assert r.active[k - 1] == i  # it was the active waypoint on the way in
    assert np.abs(r.v_c).max() > 0.2
    pd = run_one(variant("case1-current", {"gains.integral_gain": [0.0] * 6}))
    assert not pd.all_hit and 2 in pd.missed()


# ----------------------------------------------------------------------------- bad current sections

GOOD_CURRENT = {
    "model": "gauss_markov",
    "seed": 1,
    "speed_m_s": {"mean": 0.2, "mu_per_s": 0.01, "noise_intensity": 1.0e-4, "min": 0.0, "max": 0.5},
    "direction_deg": {"mean": 45.0, "mu_per_s": 0.01, "noise_intensity": 1.0},
}


def _set(path, value):
    def change(c):
        node = c
        *keys, last = path.split(".")
        for key in keys:
            node = node[key]
        node[last] = value

    return change


BAD = [  # (id, change, field named, words of the problem)
    ("negative-speed-bound", _set("speed_m_s.min", -0.1), "current.speed_m_s", ["min", "negative"]),
    ("negative-mu", _set("speed_m_s.mu_per_s", -0.01), "current.speed_m_s.mu_per_s", ["greater than or equal to 0"]),
    (
        "negative-mu-direction",
        _set("direction_deg.mu_per_s", -1.0),
        "current.direction_deg.mu_per_s",
        ["greater than or equal to 0"],
    ),
    ("unknown-model", _set("model", "gauss-markov"), "current.model", ["gauss_markov"]),
    ("nan-noise", _set("speed_m_s.noise_intensity", float("nan")), "current.speed_m_s.noise_intensity", ["finite"]),
    ("mean-above-max", _set("speed_m_s.mean", 0.7), "current.speed_m_s", ["mean", "max"]),
    ("mean-below-min", _set("direction_deg.min", 50.0), "current.direction_deg", ["mean", "min"]),
    ("unknown-field", _set("speed_m_s.sigma", 1.0), "current.speed_m_s.sigma", ["unknown field"]),
]


def bad_file(tmp_path, change):
    data = yaml.safe_load(Path(load_mission("case1").path).read_text())
    assert "current" not in data
    current = yaml.safe_load(yaml.safe_dump(GOOD_CURRENT))
    change(current)
    data["current"] = current
    path = tmp_path / "bad-current.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_good_current_section_loads(tmp_path):
    m = load_mission(bad_file(tmp_path, lambda c: None))
    assert m.stages.environment["model"] == 2 and m.stages.environment["mean"][1] == pytest.approx(np.pi / 4)


@pytest.mark.parametrize("change,field,words", [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_current_section(tmp_path, monkeypatch, change, field, words):
    path = bad_file(tmp_path, change)
    with pytest.raises(InputError) as info:
        load_mission(path)
    msg = str(info.value)
    assert "\n" not in msg and str(path) in msg and f": {field}:" in msg, msg
    assert all(w.lower() in msg.lower() for w in words), msg

    monkeypatch.chdir(tmp_path)  # the default run folder would be results/<name> here
    out = tmp_path / "out"
    r = CliRunner().invoke(app, ["run", str(path), "--out", str(out)])
    assert r.exit_code == 2, r.output
    assert r.exception is None or isinstance(r.exception, SystemExit)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, r.stderr
    assert str(path) in lines[0] and field in lines[0], lines[0]
    assert all(w.lower() in lines[0].lower() for w in words), lines[0]
    assert "Traceback" not in r.output
    assert not out.exists() and not (tmp_path / "results").exists()
    r = CliRunner().invoke(app, ["run", str(path)])
    assert r.exit_code == 2 and not (tmp_path / "results").exists()
