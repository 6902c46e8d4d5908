"""The RK4 plant as a whole: energy, order, terminal speed, current, and an independent integrator."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from auvguide.core import potential_energy, rigid_body_mass, rotation_matrix
from auvguide.core.dynamics.plant import plant_derivative
from auvguide.core.status import FINISHED
from auvguide.core.workspace import make_workspace
from auvguide.open_loop import simulate_open_loop

ZERO6 = np.zeros((6, 6))


def spd_added_mass():
    """A symmetric positive definite M_A with off-diagonal coupling (fixed, not random)."""
    a = np.array(
        [
            [1.0, 0.2, -0.1, 0.0, 0.3, 0.1],
            [0.0, 1.0, 0.2, -0.2, 0.0, 0.3],
            [0.1, 0.0, 1.0, 0.1, -0.2, 0.0],
            [0.0, 0.1, 0.0, 1.0, 0.1, -0.1],
            [0.2, 0.0, 0.1, 0.0, 1.0, 0.2],
            [0.0, -0.1, 0.0, 0.2, 0.0, 1.0],
        ]
    )
    m_a = a @ np.diag([20.0, 60.0, 60.0, 5.0, 40.0, 30.0]) @ a.T
    assert np.linalg.eigvalsh(m_a).min() > 1.0
    return m_a


# ---------------------------------------------------------------- energy

W_C, B_C = 1850.0, 1847.0  # slightly heavy
R_G = np.array([0.05, 0.05, 0.10])
R_B = np.array([0.01, -0.02, 0.02])  # r_g != r_b
X0_TUMBLE = np.array([0, 0, 0, 0.2, -0.1, 0.3, 0.5, -0.2, 0.1, 0.3, 0.2, -0.4])  # all rates nonzero


@pytest.fixture(scope="module")
def conservative(paper, variant, paper_model):
    """Paper rigid body + SPD added mass, D = 0, W != B, r_g != r_b."""
    return variant(
        paper_model,
        M_RB=rigid_body_mass(paper.mass, R_G, paper.inertia),
        M_A=spd_added_mass(),
        D_lin=ZERO6,
        D_quad=ZERO6,
        W=W_C,
        B=B_C,
        r_g=R_G,
        r_b=R_B,
    )


def energy(model, x):
    nu = x[:, 6:]
    ke = 0.5 * np.einsum("ni,ij,nj->n", nu, model.M, nu)
    u = np.array([potential_energy(e, model.W, model.B, model.r_g, model.r_b) for e in x[:, :6]])
    return ke + u, ke


def energy_drift(model, kernel, dt, t_final):
    """max_t |E(t) - E(0)| / KE(0): the energy scale is the initial kinetic energy
    (U has an arbitrary zero; KE(0) is the smaller and so the stricter scale here)."""
    status, _, _, x = kernel(model, X0_TUMBLE, np.zeros(6), dt, int(round(t_final / dt)))
    assert status == FINISHED
    e, ke = energy(model, x)
    return np.abs(e - e[0]).max() / ke[0], x


def test_energy_conserved_without_damping(conservative, kernel):
    drift, x = energy_drift(conservative, kernel, 0.01, 100.0)
    print(f"energy drift over 100 s at dt = 0.01 s: {drift:.3e} of KE(0)")
    assert np.abs(x[:, 4]).max() < np.deg2rad(60.0)  # well away from the pole
    assert np.all(np.abs(x[:, 9:]).max(axis=0) > 0.1)  # it really tumbles
    assert np.ptp(x[:, 2]) > 1.0 and np.ptp(x[:, 5]) > 2 * np.pi  # sinks (W > B) and spins
    assert drift < 1e-6


def test_energy_drift_converges_at_least_fourth_order(conservative, kernel):
    """Halving dt must cut the energy drift by >= 2^4 (within a band).

    Measured: ~30 per halving, i.e. about 2^5: for a conservative system the h^4 term of
    RK4's energy error is small and its drift behaves like the harmonic-oscillator case,
    |R(ih)|^2 = 1 - h^6/72 per step. The band [12, 45] rejects any order <= 3.5 and also
    results that are round-off dominated.
    """
    dts = (0.1, 0.05, 0.025)
    drifts = [energy_drift(conservative, kernel, dt, 20.0)[0] for dt in dts]
    ratios = np.array(drifts[:-1]) / np.array(drifts[1:])
    print(f"energy drift {drifts} at dt {dts}; ratios {ratios}")
    assert drifts[-1] > 1e-11  # far above round-off
    assert np.all((ratios > 12.0) & (ratios < 45.0))


# ---------------------------------------------------------------- order of accuracy


def smooth_tau(t):
    """Sum of sinusoids in every axis, moderate amplitude."""
    return np.array(
        [
            60.0 + 40.0 * np.sin(0.3 * t),
            30.0 * np.sin(0.5 * t + 0.3),
            40.0 * np.cos(0.4 * t + 1.0),
            8.0 * np.sin(0.9 * t + 1.0),
            20.0 * np.sin(0.6 * t + 2.0),
            15.0 * np.cos(0.35 * t + 0.5),
        ]
    )


X0_MOVING = np.array([0, 0, 0, 0, 0, 0, 0.5, 0, 0, 0.1, -0.05, 0.08])


def test_rk4_is_fourth_order(paper_model, variant, kernel, stages):
    """Final-state error vs a dt/16 reference falls by 16 +- 3 per halving of dt.

    The model is the paper vehicle with a smooth right-hand side: D_quad = 0 and an added
    mass. With the quadratic damping D_quad |nu| nu the right-hand side is only C^1 where
    a velocity component crosses zero; each crossing adds an O(dt^3) error whose sign
    depends on where the kink falls in the step, so the paper vehicle's ratios scatter
    (measured 5.6 ... 124) and are not a clean test of the integrator.
    """
    model = variant(paper_model, M_A=spd_added_mass(), D_quad=ZERO6)
    t_final = 20.0

    def final_state(dt):
        n = int(round(t_final / dt))
        assert abs(n * dt - t_final) < 1e-9
        status, _, _, x = kernel(model, X0_MOVING, stages(smooth_tau, n, dt), dt, n, record_every=n)
        assert status == FINISHED
        return x[-1]

    dts = (0.08, 0.04, 0.02)
    ref = final_state(dts[-1] / 16)
    errors = np.array([np.linalg.norm(final_state(dt) - ref) for dt in dts])
    ratios = errors[:-1] / errors[1:]
    print(f"RK4 final-state errors {errors} at dt {dts}; ratios {ratios}")
    assert np.all(np.abs(ratios - 16.0) < 3.0)


# ---------------------------------------------------------------- terminal speed


def terminal_speed(d1, d2, x):
    """Root of X = d1 u + d2 u |u|."""
    return np.sign(x) * (-d1 + np.sqrt(d1 * d1 + 4.0 * d2 * abs(x))) / (2.0 * d2)


@pytest.mark.parametrize("thrust", [100.0, 400.0, -60.0])
def test_terminal_surge_speed_centred_vehicle(paper, paper_model, variant, kernel, thrust):
    """r_g = r_b = 0, W = B: surge decouples exactly; u -> the root of D_lin + D_quad."""
    zero3 = np.zeros(3)
    model = variant(paper_model, M_RB=rigid_body_mass(paper.mass, zero3, paper.inertia), r_g=zero3, r_b=zero3)
    d1, d2 = paper.linear_damping[0, 0], paper.quadratic_damping[0, 0]
    status, _, _, x = kernel(model, np.zeros(12), [thrust, 0, 0, 0, 0, 0], 0.02, 4500, record_every=4500)
    assert status == FINISHED
    u_ref = terminal_speed(d1, d2, thrust)
    assert abs(x[-1, 6] / u_ref - 1.0) < 1e-9
    np.testing.assert_allclose(x[-1, 7:], 0.0, atol=1e-12)
    np.testing.assert_allclose(x[-1, 3:6], 0.0, atol=1e-12)
    np.testing.assert_allclose(x[-1, 0] / 90.0, u_ref, rtol=0.05)  # it did travel at about u


def test_terminal_surge_speed_paper_vehicle(paper):
    """The paper vehicle (r_g = (0.05, 0.05, 0.10) m, r_b = 0, W = B) is not in equilibrium level:
    it hangs with CG under CB, at tan(phi) = y_G / z_G, sin(theta) = -x_G / |r_g|. In that attitude
    with nu = (u, 0, 0, 0, 0, 0) the Coriolis terms vanish (omega = 0, v x m v = 0) and the
    restoring moment is zero, so the analytic u is still exact in steady state. The coupling
    (M_RB's m S(r_g), the lightly damped roll pendulum, zeta ~ 0.05) only slows the approach:
    relative error ~4e-5 at 50 s, ~5e-7 at 100 s; checked to 1e-6 at 200 s."""
    thrust = 100.0
    res = simulate_open_loop(paper, np.zeros(12), [thrust, 0, 0, 0, 0, 0], 200.0, 0.02, record_every=100)
    assert res.ok
    u_ref = terminal_speed(paper.linear_damping[0, 0], paper.quadratic_damping[0, 0], thrust)
    assert abs(u_ref - 2.0) < 1e-12  # d1 = 20, d2 = 15, X = 100: u = 2 m/s
    assert abs(res["u"][-1] / u_ref - 1.0) < 1e-6
    np.testing.assert_allclose(res.nu[-1, 1:], 0.0, atol=1e-6)
    xg, yg, zg = paper.r_g
    assert abs(res["phi"][-1] - np.arctan2(yg, zg)) < 1e-6
    assert abs(res["theta"][-1] + np.arcsin(xg / np.linalg.norm(paper.r_g))) < 1e-6
    # nose-heavy (x_G > 0) means nose down (theta < 0): the vehicle sinks at z_dot = -u sin(theta)
    assert res["theta"][-1] < 0
    z_rate = (res["z"][-1] - res["z"][-2]) / (res.t[-1] - res.t[-2])
    np.testing.assert_allclose(z_rate, -u_ref * np.sin(res["theta"][-1]), rtol=1e-5)


# ---------------------------------------------------------------- current formulation


def test_constant_current_is_galilean(paper, paper_model, variant, kernel, stages):
    """With a constant irrotational current the model depends only on nu_r (Fossen Property 8.1):
    a run in current v_c from nu(0) = nu_r0 + [R^T v_c; 0] equals the current-free run from
    nu_r0, shifted by v_c t in position. Uses an added mass so the M_A nu_c_dot term matters."""
    model = variant(paper_model, M_A=spd_added_mass())
    v_c = np.array([0.4, -0.3, 0.1])
    dt, n = 0.01, 1500
    tau = stages(smooth_tau, n, dt)
    _, _, t, still = kernel(model, X0_MOVING, tau, dt, n, record_every=50)
    x0 = X0_MOVING.copy()
    x0[6:9] += rotation_matrix(*x0[3:6]).T @ v_c
    _, _, _, moving = kernel(model, x0, tau, dt, n, record_every=50, v_c_n=v_c)
    np.testing.assert_allclose(moving[:, :3], still[:, :3] + t[:, None] * v_c, rtol=0, atol=1e-7)
    np.testing.assert_allclose(moving[:, 3:6], still[:, 3:6], rtol=0, atol=1e-8)
    nu_c = np.array([rotation_matrix(*e[3:6]).T @ v_c for e in moving[:, :6]])
    np.testing.assert_allclose(moving[:, 6:9] - nu_c, still[:, 6:9], rtol=0, atol=1e-8)
    np.testing.assert_allclose(moving[:, 9:], still[:, 9:], rtol=0, atol=1e-8)
    assert np.abs(moving[:, 6:9] - still[:, 6:9]).max() > 0.1  # the current was felt


# ---------------------------------------------------------------- independent integrator


@pytest.mark.slow
def test_matches_scipy_dop853(paper, paper_model):
    """60 s under smooth_tau: RK4 at dt = 0.005 s vs solve_ivp DOP853 (rtol 1e-10, atol 1e-12)
    agree to 1e-6 m in position at every recorded sample."""
    t_final, dt = 60.0, 0.005
    res = simulate_open_loop(paper, X0_MOVING, smooth_tau, t_final, dt, record_every=20)
    assert res.ok
    assert np.abs(res.eta[:, 3:5]).max() < np.deg2rad(60.0)
    assert np.abs(res.x[:, :3]).max() > 30.0  # it went somewhere

    ws, v_c, xdot = make_workspace(), np.zeros(3), np.empty(12)

    def rhs(t, x):
        plant_derivative(paper_model, x, smooth_tau(t), v_c, ws, xdot)
        return xdot.copy()

    sol = solve_ivp(rhs, (0.0, t_final), X0_MOVING, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=res.t)
    assert sol.success
    diff = np.abs(sol.y.T - res.x)
    print(
        f"max |RK4 - DOP853|: position {diff[:, :3].max():.2e} m, attitude {diff[:, 3:6].max():.2e} rad,"
        f" velocity {diff[:, 6:].max():.2e}"
    )
    assert diff[:, :3].max() < 1e-6
    assert diff[:, 3:6].max() < 1e-7
