"""The REMUS 100 on MSS SIMremus100.m's 3-D ALOS benchmark (control option 4), end to end.

True crab angles from the current and the path (auvguide.path_following): on a leg with unit
tangent t (azimuth pi_h, elevation pi_v, climbing positive) in the current v_c, a vehicle
moving through the water at speed U_r along its own x axis keeps on the path when its ground
velocity U_g t = U_r d + v_c, with d its body x axis, so

    U_g = t.v_c + sqrt((t.v_c)^2 - |v_c|^2 + U_r^2),   d = (U_g t - v_c) / U_r,
    beta_c = pi_h - atan2(d_y, d_x),   alpha_c = atan2(-d_z, |d_h|) - pi_v,

the angles ALOS's estimates converge to (psi = pi_h - beta_hat, theta = pi_v + alpha_hat on
the path). U_r = |nu_lin - R^T v_c| is taken from the run. What is left between estimate and
this value is the vehicle's own sideslip and angle of attack and the lag of the slow
adaptation (gamma = 0.001) behind the random walk of the current.

These true crab angles hold for a current constant in {n}: the check runs on
remus100-alos-lagged (current.frame: ned). remus100-alos takes the current as remus100.m
does (w_c as body heave), for which the vertical crab angle is another one; that mission is
compared with MSS itself in tests/test_mss_reference.py.

Bounds checked over the full run (1400 s, h = 0.05 s, seed 100): every switching circle of
5 m is entered, in order; over the second half of each leg from leg 2 on (leg 1 is 100 s
long and starts with zero estimates in a 0.5 m/s cross-current) |y_e| < 1 m, |z_e| < 1 m,
|alpha_hat - alpha_c| < 1 deg, |beta_hat - beta_c| < 3 deg, the true horizontal crab angles
being above 10 deg.
"""

import numpy as np
import pytest
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.core import rotation_matrix
from auvguide.core.status import PITCH_SINGULAR
from auvguide.missions import load_mission
from auvguide.path_following import crab_angles, true_crab_angles
from auvguide.plots import run_figures
from auvguide.sim import simulate
from test_current import _scheduled_series  # the current through the environment stage

SWITCH_RADIUS_M = 5.0


@pytest.fixture(scope="module")
def run():
    return simulate("remus100-alos")


@pytest.fixture(scope="module")
def lagged():
    return simulate("remus100-alos-lagged")


def test_crab_angles_closed_form():
    """Northward level leg, current 0.5 m/s toward east, 2 m/s through the water: the bow points
    west of north by asin(0.25) (beta_c = pi_h - psi > 0); a current straight down on the same
    leg needs the nose up by asin(0.25) (alpha_c > 0); one along the path needs no crab; a
    descending leg (pi_v < 0) with no current has none either."""
    alpha, beta = crab_angles([1.0, 0.0, 0.0], [0.0, 0.5, 0.0], 2.0)
    assert abs(alpha) < 1e-15 and np.isclose(beta, np.arcsin(0.25), rtol=0, atol=1e-15)
    alpha, beta = crab_angles([1.0, 0.0, 0.0], [0.0, 0.0, 0.5], 2.0)
    assert np.isclose(alpha, np.arcsin(0.25), rtol=0, atol=1e-15) and abs(beta) < 1e-15
    assert np.allclose(crab_angles([1.0, 0.0, 0.0], [0.7, 0.0, 0.0], 2.0), 0.0, atol=1e-15)
    t = np.array([0.0, 3.0, 4.0]) / 5.0
    assert np.allclose(crab_angles(t, [0.0, 0.0, 0.0], 1.5), 0.0, atol=1e-15)
    assert np.isnan(crab_angles([1.0, 0.0, 0.0], [0.0, 3.0, 0.0], 2.0)).all()  # cannot hold the path


@pytest.mark.slow
def test_path_following_figures(run):
    names = list(run_figures(run, names=None))
    assert {"track_errors", "crab_angles", "fins", "trajectory_3d", "current"} <= set(names)
    assert not {"track_errors", "crab_angles", "fins"} & set(run_figures(simulate("case1-current")))


def test_passes_every_switching_circle_in_order(run):
    assert run.ok and run.steps == 28000
    assert np.all(run.hit) and np.all(np.diff(run.hit_time) > 0)
    assert np.all(run.closest[1:] < SWITCH_RADIUS_M)
    # the propeller ramps from 1000 toward 1300 rpm at MSS's 0.1 rpm per 0.05 s step (as in MSS
    # the plant sees over the step from t the speed advanced by one step) and, without a lag,
    # stops at 1300 rpm (MSS: n_p = 1000 + 0.1 i until it equals n_d, to rounding)
    n_rpm = run.actuators[:, run.actuator_columns.index("n_rpm")]
    ramp = run.t < 149.9
    assert np.allclose(n_rpm[ramp], 1000.0 + 2.0 * (run.t[ramp] + 0.05), rtol=0, atol=1e-9)
    assert np.all(np.diff(n_rpm) >= 0.0) and np.all(n_rpm <= 1300.0) and np.all(n_rpm[run.t >= 150.0] == 1300.0)


@pytest.mark.slow
def test_errors_settle_and_estimates_approach_the_true_crab_angles(lagged):
    run = lagged
    assert run.ok and np.all(np.diff(run.hit_time) > 0) and np.all(run.closest[1:] < SWITCH_RADIUS_M)
    g = dict(zip(run.guidance_columns, run.guidance.T))
    true = true_crab_angles(run)
    assert np.isfinite(true).all()
    hat = np.column_stack([g["alpha_c_hat_rad"], g["beta_c_hat_rad"]])
    for leg in range(2, len(run.waypoints)):
        start, end = run.hit_time[leg - 1], run.hit_time[leg]
        settled = (run.t >= 0.5 * (start + end)) & (run.t < end) & (run.active == leg)
        assert settled.sum() > 500
        assert np.abs(g["y_e_m"][settled]).max() < 1.0
        assert np.abs(g["z_e_m"][settled]).max() < 1.0
        miss = np.degrees(np.abs(hat[settled] - true[settled]).max(axis=0))
        assert miss[0] < 1.0 and miss[1] < 3.0, (leg, miss)
        # the crab angles are not small: the estimates did have to move
        assert np.degrees(np.abs(true[settled, 1]).min()) > 10.0


def test_body_force_columns_hold_the_fin_and_propeller_force(run):
    """X_body_N..N_body_Nm are the forces of the actuators, not their state: steady thrust on a
    straight leg is of the order of the drag, a few newtons; the yaw moment follows the rudder
    (N = x_r Y_r with x_r < 0 and Y_r = -q A CL delta_r: the same sign as delta_r)."""
    delta_r = run.actuators[:, run.actuator_columns.index("delta_r_rad")]
    X, N = run.tau[:, 0], run.tau[:, 5]
    late = run.t > 300.0
    assert 2.0 < np.median(X[late]) < 50.0
    turning = np.abs(delta_r) > np.deg2rad(1.0)
    assert turning.sum() > 10 and np.all(np.sign(N[turning]) == np.sign(delta_r[turning]))
    # the fins act at the tail: N = x_r Y and M = -x_s Z, x_r = x_s = -a (half the hull length)
    p = load_mission("remus100-alos").stages.plant
    Y, Z, M = run.tau[:, 1], run.tau[:, 2], run.tau[:, 4]
    assert p.x_r < 0 and np.allclose(N[turning], p.x_r * Y[turning], rtol=1e-12, atol=0)
    pitching = np.abs(Z) > 0.1
    assert pitching.sum() > 100 and np.allclose(M[pitching], -p.x_s * Z[pitching], rtol=1e-12, atol=0)
    # the control effort (N s) integrates the same force, not rpm: the recorded samples
    # (every 2nd step) give the integral to well within 1 %
    effort = np.trapezoid(np.linalg.norm(run.tau, axis=1), run.t)
    assert abs(run.run_metrics["control_effort_N_s"] / effort - 1.0) < 0.01


def test_mission_current_schedule_closed_form():
    """Without its noise, the mission's current is MSS's: betaVc = 150 deg until 500 s, then
    160 + (150 - 160) exp(-0.1 (t - 500)); the speed and vertical angle of the 3-D vector
    |(0.5, 0.1)| until 800 s, then approaching |(0.65, 0.1)| as exp(-0.05 (t - 800))."""
    m = load_mission("remus100-alos").with_changes(
        {"current.speed_m_s.noise_intensity": 0.0, "current.direction_deg.noise_intensity": 0.0}
    )
    h = m.loop.dt
    x = _scheduled_series(m.stages.environment, h, 28000, np.random.default_rng(0))
    t = h * np.arange(x.shape[0])
    beta = np.where(t <= 500.0, 150.0, 160.0 - 10.0 * np.exp(-0.1 * (t - 500.0)))
    speed = np.where(
        t <= 800.0,
        np.hypot(0.5, 0.1),
        np.hypot(0.65, 0.1) + (np.hypot(0.5, 0.1) - np.hypot(0.65, 0.1)) * np.exp(-0.05 * (t - 800.0)),
    )
    assert np.abs(np.degrees(x[:, 1]) - beta).max() < 1e-9
    assert np.abs(x[:, 0] - speed).max() < 1e-12
    assert abs(np.degrees(x[0, 2]) - np.degrees(np.arctan2(0.1, 0.5))) < 1e-12
    assert abs(np.degrees(x[-1, 2]) - np.degrees(np.arctan2(0.1, 0.65))) < 1e-6
    # the horizontal and vertical components MSS sets: (0.5, 0.1) m/s at the start
    assert np.isclose(x[0, 0] * np.cos(x[0, 2]), 0.5) and np.isclose(x[0, 0] * np.sin(x[0, 2]), 0.1)


def test_the_pose_law_is_refused_on_the_remus_in_one_line(tmp_path):
    text = open(load_mission("remus100-alos").path).read()
    path = tmp_path / "remus-ct.yaml"
    path.write_text(text.replace("  law: autopilot", "  law: computed_torque"))
    r = CliRunner().invoke(app, ["run", str(path), "--out", str(tmp_path / "out"), "--no-figures"])
    assert r.exit_code == 2
    lines = [line for line in r.output.strip().splitlines() if line.strip()]
    assert len(lines) == 1, r.output
    assert lines[0].startswith(f"error: {path}: controller.law: computed_torque needs six independent forces")
    assert "the controllers that can drive it: autopilot" in lines[0]


# ----------------------------------------------------------------------------- attitude: euler | quaternion


def test_quaternion_and_euler_plants_agree_through_the_loop():
    """100 s of the benchmark (turning to the first leg, diving, the current): both plants are
    RK4 discretisations of the same equations, so they differ by RK4's O(h^4) global error
    only: below 1e-9 at h = 0.01 s, and about 2^4 = 16 times more at twice the step."""
    m = load_mission("remus100-alos")
    diff = {}
    for dt in (0.01, 0.02):
        runs = [
            simulate(
                m.with_changes(
                    {"simulation.time_limit_s": 100.0, "simulation.dt_s": dt, "simulation.attitude": attitude}
                )
            )
            for attitude in ("euler", "quaternion")
        ]
        assert all(r.steps == round(100.0 / dt) for r in runs)
        diff[dt] = np.abs(runs[0].x - runs[1].x).max()
    assert np.degrees(np.abs(runs[0].x[:, 4]).max()) < 10.0  # away from the singularity
    assert np.degrees(np.ptp(runs[0].x[:, 5])) > 10.0  # but manoeuvring
    assert diff[0.01] < 1e-9
    assert 8.0 < diff[0.02] / diff[0.01] < 32.0


DIVE = {
    "simulation.time_limit_s": 20.0,
    "simulation.dt_s": 0.01,
    "initial_state.attitude_deg": [0.0, 60.0, 90.0],
    "initial_state.velocity_m_s": [0.0, 0.0, 0.0],
    "initial_state.angular_rate_deg_s": [0.0, 170.0, 0.0],
    "autopilot.propeller_rpm": 0.0,
    "actuators.initial": [0.0, 0.0, 0.0],
    "current.model": "none",
    "current.speed_m_s": {"mean": 0.0},
    "current.direction_deg": {"mean": 0.0},
    "current.vertical_angle_deg": {"mean": 0.0},
}


def test_pitch_through_90_deg_runs_with_quaternions_and_stops_the_euler_plant():
    """Pitched up 60 deg at 170 deg/s at rest: the hull pitches over the vertical. The quaternion
    plant goes through (the Euler read-out reflects at 90 deg: theta turns back while phi and
    psi jump by 180 deg; R stays continuous); the Euler plant stops within 1 deg of 90 deg,
    having followed the same motion until near it."""
    m = load_mission("remus100-alos")
    euler = simulate(m.with_changes({**DIVE, "simulation.attitude": "euler"}))
    quat = simulate(m.with_changes({**DIVE, "simulation.attitude": "quaternion"}))
    assert euler.status == PITCH_SINGULAR and 89.0 <= np.degrees(abs(euler.x[-1, 4])) < 90.0
    assert np.isfinite(euler.x).all() and euler.steps < 100
    assert quat.status != PITCH_SINGULAR and quat.steps == 2000 and np.isfinite(quat.x).all()
    theta = np.degrees(quat.x[:, 4])
    over = np.flatnonzero(theta > 89.9)
    assert over.size > 0
    k = over[0]
    assert abs(abs(quat.x[k + 2, 3] - quat.x[k - 2, 3]) - np.pi) < 0.05  # phi jumps by 180 deg
    rotations = np.array([rotation_matrix(*x[3:6]) for x in quat.x])
    step = np.abs(np.diff(rotations, axis=0)).max()
    assert step < np.linalg.norm(quat.x[:, 9:12], axis=1).max() * np.diff(quat.t).max()  # |dR| <= |omega| dt: no jump
    # the same motion up to 80 deg; closer to 90 the Euler rates (1/cos theta) spoil its RK4
    n = np.flatnonzero(np.degrees(euler.x[:, 4]) > 80.0)[0]
    assert n > 10 and np.abs(euler.x[:n] - quat.x[:n]).max() < 1e-6
