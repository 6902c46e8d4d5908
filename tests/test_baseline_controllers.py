"""The baseline laws (core/control/pid.py, ismc.py, docs/baselines.md §2-5) in a closed loop
with the paper vehicle: continuous control, RK4 (tests/closed_loop_harness.py), no current
except in the last test.

* The PATH-task computed torque gives exactly the commanded [v_dot, Theta_ddot].

* Linearised at a trimmed operating point (numerical Jacobian of [x, int e]' = [f(x, law(x, z)), e]),
  every law has the poles its gains were designed for:
  - computed torque (the task-shaped law of the harness): s^2 + K_d s + K_p per axis
    (PATH velocity axes s + K_p), and a zero per idle integrator;
  - ISMC inside the boundary layer: -lambda (double; single on first-order axes) and -K/phi;
  - PID: the eigenvalues of the linearisation derived by hand (docs/baselines.md §3.3), and,
    for a vehicle whose mass matrix is diagonal, the poles of the tuning rule (pid_gains).
* PID removes a constant disturbance; without K_i it keeps the static offset K_p^-1 F.
* ISMC with a model error inside its bound reaches the layer in the predicted time and keeps
  the error inside the layer's bound; it flies the paper's step reference with the
  controller's damping 20 % high.
* ALOS, the PATH reference and either law bring the vehicle onto a leg in a current.
"""

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from auvguide.core import attitude_transform, jacobian, jacobian_dot, rigid_body_mass, rotation_matrix, skew
from auvguide.core.control.computed_torque import computed_torque_at, make_control, pd_acceleration_into
from auvguide.core.control.ismc import ismc_into
from auvguide.core.control.pid import pid_gains, pid_into
from auvguide.core.control.tasks import PATH, POSE, path_acceleration_to_eta
from auvguide.core.dynamics.kinetics import restoring_forces
from auvguide.core.dynamics.plant import plant_derivative
from auvguide.core.workspace import make_workspace
from closed_loop_harness import Loop, control_settings, ct_into
from conftest import model_variant

OMEGA = np.array([0.5, 0.6, 0.7, 1.1, 1.3, 1.5])  # distinct per axis: no repeated poles across axes
ZETA = 0.8
LAMBDA = np.array([0.3, 0.35, 0.4, 0.8, 0.9, 1.0])
K_ACC = np.array([0.4, 0.45, 0.5, 1.2, 1.4, 1.6])
PHI = np.array([0.2, 0.2, 0.2, 0.5, 0.5, 0.5])
ETA_D = np.array([1.0, -2.0, 3.0, 0.1, -0.2, 0.5])
U_D = 1.2
THETA_D, PSI_D = 0.15, -0.7
POSITIONS = [0, 1, 2]


def pose_ref(eta_d=ETA_D):
    ref = np.zeros((3, 6))
    ref[0] = eta_d
    return ref


def path_ref(theta_d=THETA_D, psi_d=PSI_D):
    ref = np.zeros((3, 6))
    ref[0] = [U_D, 0.0, 0.0, 0.0, theta_d, psi_d]
    return ref


def trim_state(task, ref):
    """[x, z] at the operating point, integral states zero: at rest on eta_d (POSE), or at surge u_d
    with the commanded attitude (PATH)."""
    xz = np.zeros(18)
    if task == POSE:
        xz[:6] = ref[0]
    else:
        xz[:3] = [5.0, -3.0, 20.0]
        xz[3:6] = ref[0, 3:]
        xz[6:9] = ref[0, :3]
    return xz


def assert_poles(computed, design, tol=1e-6, cluster_tol=1e-4):
    """computed == design, one to one. A design pole of multiplicity m (a Jordan block: the
    eigenvalues split by ~sqrt of the Jacobian's error) is checked by the mean of its m matches,
    which is as accurate as a simple pole, and each match to cluster_tol."""
    computed, design = np.asarray(computed), np.asarray(design, complex)
    assert computed.size == design.size
    rows, cols = linear_sum_assignment(np.abs(design[:, None] - computed[None, :]))
    matched = computed[cols[np.argsort(rows)]]
    keys = np.round(design, 9)
    for key in np.unique(keys):
        group = keys == key
        scale = max(1.0, abs(key))
        assert abs(matched[group].mean() - design[group][0]) < tol * scale, (design[group], matched[group])
        assert np.all(np.abs(matched[group] - design[group]) < cluster_tol * scale)


def eigenvalues(loop, xz0, task):
    """Eigenvalues of the Jacobian at xz0; for PATH the positions are left out, after checking
    that nothing depends on them (the guidance closes that loop)."""
    A = loop.linearisation(xz0)
    assert np.max(np.abs(loop.rhs(xz0)[3:])) < 1e-9  # xz0 is a (relative) equilibrium
    if task == PATH:
        assert np.max(np.abs(A[:, POSITIONS])) < 1e-9
        keep = [i for i in range(18) if i not in POSITIONS]
        A = A[np.ix_(keep, keep)]
    return np.linalg.eigvals(A), A


# ----------------------------------------------------------------------------- the task-shaped CT law


def test_task_shaped_computed_torque_is_the_existing_law(paper_model):
    """The harness' CT law (task shape, POSE) gives the same force as the kernels of computed_torque.py."""
    rng = np.random.default_rng(3)
    gains = make_control(np.full(6, OMEGA**2), np.full(6, 2 * ZETA * OMEGA), Ki=np.full(6, 0.05 * OMEGA**3))
    c = control_settings(POSE, Kp=gains.Kp, Kd=gains.Kd, Ki=gains.Ki)
    ws = make_workspace()
    for _ in range(20):
        x = np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-0.8, 0.8, 3), rng.uniform(-1, 1, 6)])
        ref = rng.uniform(-1, 1, (3, 6))
        cstate = np.concatenate([rng.uniform(-1, 1, 6), np.zeros(6)])
        e, tau = np.empty(6), np.empty(6)
        ct_into(c, paper_model, cstate, x, ref, np.zeros(3), ws, e, tau)
        eta_dot = jacobian(x[:6]) @ x[6:]
        e_ref = x[:6] - ref[0]
        e_ref[3:] = (e_ref[3:] + np.pi) % (2 * np.pi) - np.pi
        a = np.empty(6)
        pd_acceleration_into(e_ref, eta_dot, ref[1], ref[2], cstate[:6], gains, a)
        tau_ref = np.empty(6)
        computed_torque_at(paper_model, x[:6], x[6:], a, np.zeros(3), make_workspace(), tau_ref)
        assert np.allclose(e, e_ref, atol=1e-12)
        assert np.allclose(tau, tau_ref, rtol=1e-12, atol=1e-9)


def test_path_computed_torque_gives_the_commanded_task_acceleration(paper_model):
    """Computed torque of a PATH acceleration (after path_acceleration_to_eta) on the same model:
    the plant's v_dot and Theta_ddot = d/dt (T omega) are the commanded ones."""
    rng = np.random.default_rng(5)
    ws, xdot = make_workspace(), np.empty(12)
    for _ in range(20):
        x = np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-0.8, 0.8, 3), rng.uniform(-1, 1, 6)])
        a_task = rng.uniform(-1, 1, 6)
        a = a_task.copy()
        path_acceleration_to_eta(rotation_matrix(*x[3:6]), x[6:], a)
        tau = np.empty(6)
        computed_torque_at(paper_model, x[:6], x[6:], a, np.zeros(3), ws, tau)
        plant_derivative(paper_model, x, tau, np.zeros(3), make_workspace(), xdot)
        eta_ddot = jacobian(x[:6]) @ xdot[6:] + jacobian_dot(x[:6], x[6:]) @ x[6:]
        assert np.allclose(xdot[6:9], a_task[:3], rtol=0, atol=1e-10)
        assert np.allclose(eta_ddot[3:], a_task[3:], rtol=0, atol=1e-10)


# ----------------------------------------------------------------------------- linearisations


@pytest.mark.parametrize("task", [POSE, PATH])
def test_computed_torque_poles(paper_model, task):
    kp, kd = OMEGA**2, 2 * ZETA * OMEGA
    ref = pose_ref() if task == POSE else path_ref()
    loop = Loop(ct_into, control_settings(task, Kp=kp, Kd=kd), paper_model, paper_model, ref)
    ev, _ = eigenvalues(loop, trim_state(task, ref), task)
    design = []
    for i in range(6):
        design += [-kp[i]] if (task == PATH and i < 3) else list(np.roots([1.0, kd[i], kp[i]]))
        design += [0.0]  # the idle integrator (K_i = 0)
    assert_poles(ev, design)


@pytest.mark.parametrize("task", [POSE, PATH])
def test_ismc_poles_inside_the_layer(paper_model, task):
    ref = pose_ref() if task == POSE else path_ref()
    c = control_settings(task, lam=LAMBDA, K=K_ACC, phi=PHI)
    loop = Loop(ismc_into, c, paper_model, paper_model, ref)
    ev, _ = eigenvalues(loop, trim_state(task, ref), task)
    design = []
    for i in range(6):
        design += [-LAMBDA[i]] if (task == PATH and i < 3) else [-LAMBDA[i], -LAMBDA[i]]
        design += [-K_ACC[i] / PHI[i]]
    assert_poles(ev, design)


def pid_trim(loop, model, task, ref):
    """The operating point with the integral states that hold it: K_i z balances the forces the
    PID does not know of (drag at u_d in PATH): J_task^T K_i z = -(D(nu) nu + C(nu) nu) there."""
    xz = trim_state(task, ref)
    x = xz[:12]
    xdot = np.empty(12)
    plant_derivative(
        model, x, restoring_forces(x[:6], model.W, model.B, model.r_g, model.r_b), np.zeros(3), make_workspace(), xdot
    )
    unknown = -(model.M @ xdot[6:])  # forces other than g(eta) at x
    J_t = _task_jacobian(task, x[:6])
    xz[12:] = np.linalg.solve(J_t.T @ np.diag(loop.c.Ki), -unknown)
    return xz


def _task_jacobian(task, eta):
    if task == POSE:
        return jacobian(eta)
    J = np.eye(6)
    J[3:, 3:] = attitude_transform(eta[3], eta[4])
    return J


def coriolis_linearisation(M, nu):
    """d(C(nu) nu)/d nu for the Kirchhoff form [w x a1; v x a1 + w x a2], a = M nu."""
    a = M @ nu
    a1, a2, v, w = a[:3], a[3:], nu[:3], nu[3:]
    M11, M12, M21, M22 = M[:3, :3], M[:3, 3:], M[3:, :3], M[3:, 3:]
    N = np.zeros((6, 6))
    N[:3, :3] = skew(w) @ M11
    N[:3, 3:] = skew(w) @ M12 - skew(a1)
    N[3:, :3] = skew(v) @ M11 - skew(a1) + skew(w) @ M21
    N[3:, 3:] = skew(v) @ M12 + skew(w) @ M22 - skew(a2)
    return N


def pid_linearisation(model, c, xz0, task):
    """The closed loop linearised by hand (docs/baselines.md §3.3), states [eta, nu, z]:

        eta rows:  d eta_dot = J0 d nu                                   (exact for the angle rows)
        nu rows:   M d nu_dot = -(D_lin + 2 D_quad |nu0| + N_C(nu0)) d nu
                                - J_t0^T (K_p de + K_d de_dot + K_i dz)   (g cancels exactly)
        z rows:    dz_dot = de

    POSE: de = d eta, de_dot = J0 d nu, J_t0 = J0. PATH: de = [d v, d Theta], de_dot = [0, T0 d omega],
    J_t0 = diag(I, T0)."""
    assert not model.has_added_mass
    eta, nu = xz0[:6], xz0[6:12]
    J0 = jacobian(eta)
    J_t = _task_jacobian(task, eta)
    E_eta, E_nu, Edot_nu = np.eye(6), np.zeros((6, 6)), J0.copy()
    if task == PATH:
        E_eta, E_nu = np.diag([0, 0, 0, 1.0, 1, 1]), np.diag([1.0, 1, 1, 0, 0, 0])
        Edot_nu = np.zeros((6, 6))
        Edot_nu[3:, 3:] = J0[3:, 3:]
    N = model.D_lin + 2.0 * model.D_quad * np.abs(nu)[None, :] + coriolis_linearisation(model.M_RB, nu)
    Kp, Kd, Ki = np.diag(c.Kp), np.diag(c.Kd), np.diag(c.Ki)
    Minv = np.linalg.inv(model.M)
    A = np.zeros((18, 18))
    A[:6, 6:12] = J0
    A[6:12, :6] = -Minv @ J_t.T @ Kp @ E_eta
    A[6:12, 6:12] = -Minv @ (N + J_t.T @ (Kp @ E_nu + Kd @ Edot_nu))
    A[6:12, 12:] = -Minv @ J_t.T @ Ki
    A[12:, :6] = E_eta
    A[12:, 6:12] = E_nu
    return A


@pytest.mark.parametrize("task", [POSE, PATH])
def test_pid_poles_are_those_of_the_derived_linearisation(paper_model, task):
    ref = pose_ref() if task == POSE else path_ref()
    kp, kd, ki = pid_gains(paper_model, OMEGA, ZETA, task=task, u_d=U_D, integral_ratio=0.1)
    c = control_settings(task, Kp=kp, Kd=kd, Ki=ki)
    loop = Loop(pid_into, c, paper_model, paper_model, ref)
    xz0 = pid_trim(loop, paper_model, task, ref)
    ev, A = eigenvalues(loop, xz0, task)
    A_pred = pid_linearisation(paper_model, c, xz0, task)
    if task == PATH:
        keep = [i for i in range(18) if i not in POSITIONS]
        A_pred = A_pred[np.ix_(keep, keep)]
    assert np.all(ev.real < 0)
    assert_poles(ev, np.linalg.eigvals(A_pred))


@pytest.mark.parametrize("task", [POSE, PATH])
def test_pid_poles_are_the_tuning_rule_for_a_diagonal_mass(paper_model, task):
    """With r_g = 0 (M diagonal, g = 0) and zero roll and pitch the axes decouple (PATH: the
    Coriolis coupling that remains is triangular), so each axis has the poles pid_gains placed."""
    M_RB = rigid_body_mass(paper_model.M_RB[0, 0], np.zeros(3), paper_model.M_RB[3:, 3:].copy())
    model = model_variant(paper_model, M_RB=M_RB, r_g=np.zeros(3))
    assert np.count_nonzero(model.M - np.diag(np.diag(model.M))) == 0
    ref = pose_ref(np.array([1.0, -2.0, 3.0, 0.0, 0.0, 0.0])) if task == POSE else path_ref(0.0, 0.4)
    ratio = 0.15
    kp, kd, ki = pid_gains(model, OMEGA, ZETA, task=task, u_d=U_D, integral_ratio=ratio)
    c = control_settings(task, Kp=kp, Kd=kd, Ki=ki)
    loop = Loop(pid_into, c, model, model, ref)
    ev, _ = eigenvalues(loop, pid_trim(loop, model, task, ref), task)
    design = []
    for i in range(6):
        pair = list(np.roots([1.0, 2 * ZETA * OMEGA[i], OMEGA[i] ** 2]))
        design += pair if (task == PATH and i < 3) else pair + [-ratio * OMEGA[i]]
    assert_poles(ev, design)


# ----------------------------------------------------------------------------- PID steady state

F_ETA = np.array([30.0, -20.0, 15.0, 5.0, -4.0, 6.0])  # N and N m, constant in the eta frame


@pytest.mark.slow
def test_pid_integral_removes_a_constant_disturbance(paper_model):
    kp, kd, ki = pid_gains(paper_model, 1.0, ZETA, integral_ratio=0.25)
    loop = Loop(
        pid_into, control_settings(POSE, Kp=kp, Kd=kd, Ki=ki), paper_model, paper_model, pose_ref(), F_eta=F_ETA
    )
    t, xz, _ = loop.run(trim_state(POSE, pose_ref()), 0.05, 200.0)
    e = xz[:, :6] - ETA_D
    assert np.max(np.abs(e[:, :3])) > 0.05  # the disturbance did push it off
    assert np.max(np.abs(e[-1, :3])) < 1e-4 and np.max(np.abs(e[-1, 3:])) < 1e-4
    assert np.allclose(ki * xz[-1, 12:], F_ETA, rtol=1e-3)  # the integrator holds F


@pytest.mark.slow
def test_pid_without_integral_keeps_the_static_offset(paper_model):
    """At rest J^T (F - K_p e) = 0 (g compensated at every attitude), so e = K_p^-1 F exactly."""
    kp, kd, _ = pid_gains(paper_model, 1.0, ZETA, integral_ratio=0.1)
    loop = Loop(pid_into, control_settings(POSE, Kp=kp, Kd=kd), paper_model, paper_model, pose_ref(), F_eta=F_ETA)
    t, xz, _ = loop.run(trim_state(POSE, pose_ref()), 0.05, 60.0)
    e = xz[-1, :6] - ETA_D
    assert np.allclose(e, F_ETA / kp, rtol=1e-6, atol=0.0)


# ----------------------------------------------------------------------------- ISMC robustness


def damping_error_bound(plant, ctrl, v_max, attitude_max):
    """Bound on |delta| = |J M^-1 (D_ctrl - D_plant)(nu) nu| per eta axis for |nu_j| <= v_max_j and
    |phi|, |theta| <= attitude_max (the mass is right, so delta does not depend on the command)."""
    dD = (np.abs(ctrl.D_lin - plant.D_lin) + np.abs(ctrl.D_quad - plant.D_quad) * v_max[None, :]) @ v_max
    t = np.tan(attitude_max)
    c = np.cos(attitude_max)
    J_abs = np.ones((6, 6))
    J_abs[:3, 3:] = J_abs[3:, :3] = 0.0
    J_abs[3:, 3:] = [[1, t, t], [0, 1, 1], [0, 1 / c, 1 / c]]
    return J_abs @ (np.abs(np.linalg.inv(plant.M)) @ dD)


def sliding_checks(loop, t, xz, s, K, lam, phi, eta_reach, dt):
    """Per axis, with delta_bar = max |delta| up to the reaching time t_r: d|s|/dt lies in
    [-K - delta_bar, -K + delta_bar] outside the layer, so (|s(0)| - phi) / (K + delta_bar) <= t_r
    <= (|s(0)| - phi) / (K - delta_bar) <= (|s(0)| - phi) / eta_reach; the layer is never left
    after; |e| stays within 2 phi / lambda plus the decaying homogeneous part of
    (d/dt + lambda)^2 z = s from t_r."""
    inside = np.abs(s) <= phi
    assert np.all(inside.any(axis=0))
    k_r = np.argmax(inside, axis=0)
    delta = np.array([loop.model_error(xz[k]) for k in range(max(k_r) + 1)])
    for i in range(6):
        delta_bar = np.max(np.abs(delta[: k_r[i] + 1, i]))
        assert delta_bar <= K[i] - eta_reach[i]  # the premise, along the run
        gap = max(abs(s[0, i]) - phi[i], 0.0)
        assert gap / (K[i] + delta_bar) - dt <= t[k_r[i]] <= gap / (K[i] - delta_bar) + dt
        assert np.all(np.abs(s[k_r[i] :, i]) <= phi[i] * (1 + 1e-9))
        z0, e0 = xz[k_r[i], 12 + i], xz[k_r[i], i] - loop.ref[0, i]
        tau = t[k_r[i] :] - t[k_r[i]]
        c1 = e0 + lam[i] * z0
        e_h = (c1 - lam[i] * (z0 + c1 * tau)) * np.exp(-lam[i] * tau)
        e = xz[k_r[i] :, i] - loop.ref[0, i]
        assert np.all(np.abs(e) <= 2 * phi[i] / lam[i] + np.abs(e_h) + 1e-9)


@pytest.mark.slow
def test_ismc_reaches_the_layer_in_the_predicted_time(paper_model):
    ctrl = model_variant(paper_model, D_lin=1.5 * paper_model.D_lin, D_quad=1.5 * paper_model.D_quad)
    v_max = np.array([1.5, 1.5, 1.5, 1.0, 1.0, 1.0])
    delta_max = damping_error_bound(paper_model, ctrl, v_max, 0.5)
    eta_reach = np.array([0.2, 0.2, 0.2, 0.5, 0.5, 0.5])
    K = delta_max + eta_reach
    lam = np.array([0.15, 0.15, 0.15, 0.6, 0.6, 0.6])
    phi = np.array([0.05, 0.05, 0.05, 0.05, 0.05, 0.05])
    eta_d = np.array([3.0, -2.0, 2.5, 0.2, 0.3, -0.8])
    loop = Loop(ismc_into, control_settings(POSE, lam=lam, K=K, phi=phi), ctrl, paper_model, pose_ref(eta_d))
    dt = 0.01
    t, xz, s = loop.run(np.zeros(18), dt, 60.0)
    # the premise: velocities and attitude within the assumed ranges, so |delta| <= K - eta_reach
    assert np.all(np.max(np.abs(xz[:, 6:12]), axis=0) <= v_max)
    assert np.max(np.abs(xz[:, 3:5])) <= 0.5
    delta = np.array([loop.model_error(xz[k]) for k in range(0, len(t), 50)])
    assert np.all(np.max(np.abs(delta), axis=0) <= delta_max)
    assert np.max(np.abs(s[0])) > 2 * phi.max()  # there is a reaching phase
    sliding_checks(loop, t, xz, s, K, lam, phi, eta_reach, dt)
    assert np.max(np.abs(xz[-1, :6] - eta_d)) < 2 * phi.max() / lam.min()


@pytest.mark.slow
def test_ismc_flies_the_step_reference_with_the_damping_20_percent_high(paper_model):
    """Case 1's first waypoint as a step (paper mode: eta_d jumps to the waypoint, LOS attitude),
    the controller's damping 1.2 times the plant's."""
    ctrl = model_variant(paper_model, D_lin=1.2 * paper_model.D_lin, D_quad=1.2 * paper_model.D_quad)
    wp = np.array([20.0, 20.0, 30.0])
    eta_d = np.array([*wp, 0.0, -np.arctan2(wp[2], np.hypot(wp[0], wp[1])), np.arctan2(wp[1], wp[0])])
    lam = np.array([0.05, 0.05, 0.05, 0.5, 0.5, 0.5])
    v_max = np.array([4.5, 4.5, 4.5, 1.0, 1.0, 1.0])
    eta_reach = np.array([0.1, 0.1, 0.1, 0.5, 0.5, 0.5])
    delta_max = damping_error_bound(paper_model, ctrl, v_max, 1.0)
    K = delta_max + eta_reach
    phi = K / 15.0  # in-layer bandwidth K / phi = 15 1/s
    loop = Loop(ismc_into, control_settings(POSE, lam=lam, K=K, phi=phi), ctrl, paper_model, pose_ref(eta_d))
    dt = 0.02
    t, xz, s = loop.run(np.zeros(18), dt, 250.0)
    assert np.all(np.max(np.abs(xz[:, 6:12]), axis=0) <= v_max)
    assert np.max(np.abs(xz[:, 3:5])) <= 1.0
    sliding_checks(loop, t, xz, s, K, lam, phi, eta_reach, dt)
    assert np.linalg.norm(xz[-1, :3] - wp) < 0.1  # Case 1's acceptance radius


# ----------------------------------------------------------------------------- ALOS and the PATH task


@pytest.mark.slow
@pytest.mark.parametrize("law", ["pid", "ismc"])
def test_alos_with_the_path_task_brings_the_vehicle_onto_the_leg(paper_model, law):
    """The stages together: ALOS every step (held over it), its PATH reference, the law at every
    RK4 stage, the integral reset on a leg switch; the plant in a constant current the law is
    not told of. The vehicle starts 8 m to port of and 3 m above the first waypoint: ALOS takes
    it there (the first leg), then onto the 400 m leg that follows."""
    from auvguide.core.guidance import alos
    from auvguide.core.records import make_record

    u_d = 1.0
    if law == "pid":
        kp, kd, ki = pid_gains(paper_model, [0.6, 0.6, 0.6, 1.0, 1.0, 1.0], 0.9, task=PATH, u_d=u_d, integral_ratio=0.1)
        c, law_into = control_settings(PATH, Kp=kp, Kd=kd, Ki=ki), pid_into
    else:
        c = control_settings(PATH, lam=[0.5, 0.5, 0.5, 1.0, 1.0, 1.0], K=0.3, phi=[0.1, 0.1, 0.1, 0.3, 0.3, 0.3])
        law_into = ismc_into
    g = make_record(
        alos.ALOSSettings,
        alos_delta_h=10.0,
        alos_delta_v=10.0,
        alos_gamma_h=0.002,
        alos_gamma_v=0.002,
        alos_max_crab=0.3,
        alos_switch_radius=2.0,
    )
    wps = np.array([[0.0, 0.0, 10.0], [300.0, 250.0, 30.0]])
    pi_h = np.arctan2(250.0, 300.0)
    loop = Loop(law_into, c, paper_model, paper_model, np.zeros((3, 6)), v_c=[0.1, -0.15, 0.0])
    gstate, out, ws = np.zeros(alos.GSTATE_SIZE), np.zeros(alos.OUT_SIZE), make_workspace()
    xz = np.zeros(18)
    xz[:3] = wps[0] + 8.0 * np.array([np.sin(pi_h), -np.cos(pi_h), 0.0]) + [0.0, 0.0, -3.0]
    alos.alos_init(g, gstate, xz[:12], wps)
    dt = 0.05
    switches = 0
    for _ in range(int(300.0 / dt)):
        alos.alos_step(g, gstate, wps, xz[:12], dt, ws, out)
        if out[alos.SWITCHED]:
            switches += 1
            xz[12:] = 0.0
        alos.alos_path_reference_into(out, u_d, loop.ref)
        xz = loop.step(xz, dt)
    assert switches == 1 and out[alos.LEG] == 1  # on the long leg
    assert abs(out[alos.Y_E]) < 0.01 and abs(out[alos.Z_E]) < 0.01
    assert abs(xz[6] - u_d) < 1e-3 and np.max(np.abs(xz[7:9])) < 1e-3
    # sway and heave over ground are regulated to zero, so the velocity loop takes the current
    # out and leaves ALOS no crab angle to estimate
    assert abs(out[alos.BETA_HAT_OUT]) < 1e-3 and abs(out[alos.ALPHA_HAT_OUT]) < 1e-3
