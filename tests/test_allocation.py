"""Thrust allocation and the thruster lag: hand-derived configuration matrices, exact
reproduction of attainable demands, limits, the direction of scaled demands, scipy's bounded
least squares as the reference of the constrained method's residual, an LP certificate of its
least norm among the minimisers, and the lag's step response and mean over a step."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.optimize import linprog, lsq_linear

from auvguide.core.actuators.allocation import CONSTRAINED, METHODS, allocate_into, configuration_matrix
from auvguide.core.actuators.thrusters import MAX_THRUSTERS, make_thruster_settings, make_thruster_state, thrusters_step
from auvguide.vehicles import load_vehicle

rng = np.random.default_rng(20221205)


def test_two_thruster_configuration_matrix():
    """Two surge thrusters 0.5 m either side of the centre line: tau = (f1 + f2, 0, 0, 0, 0, N)
    with the yaw moment N = x F_y - y F_x = -0.5 f1 + 0.5 f2."""
    B = configuration_matrix([[0.0, 0.5, 0.0], [0.0, -0.5, 0.0]], [[1.0, 0, 0], [1.0, 0, 0]])
    expected = np.array([[1, 1], [0, 0], [0, 0], [0, 0], [0, 0], [-0.5, 0.5]], dtype=float)
    np.testing.assert_array_equal(B, expected)


def test_four_thruster_configuration_matrix():
    """Four thrusters pushing down (+z, FRD) at (+-a, +-b, c): r x d = (y, -x, 0) for d = e_z,
    and one sway thruster: r x e_y = (-z, 0, x)."""
    a, b, c = 0.4, 0.3, -0.1
    positions = [[a, b, c], [a, -b, c], [-a, b, c], [-a, -b, c]]
    B = configuration_matrix(positions, [[0, 0, 1.0]] * 4)
    expected = np.array(
        [[0, 0, 0, 0], [0, 0, 0, 0], [1, 1, 1, 1], [b, -b, b, -b], [-a, -a, a, a], [0, 0, 0, 0]], dtype=float
    )
    np.testing.assert_allclose(B, expected, atol=1e-15)
    B_sway = configuration_matrix([[0.2, 0.0, 0.7]], [[0, 1.0, 0]])
    np.testing.assert_allclose(B_sway[:, 0], [0, 1, 0, -0.7, 0, 0.2], atol=1e-15)


# --------------------------------------------------------------------------- fixtures


def _layout(vehicle_name, weights=None, axis_priority=None):
    """A vehicle's thrusters with other allocation weights (the settings builder is duck-typed)."""
    t = load_vehicle(vehicle_name).thrusters
    n = len(t)
    return SimpleNamespace(
        positions=t.positions,
        directions=t.directions,
        forward=t.forward,
        reverse=t.reverse,
        time_constants=t.time_constants,
        weights=t.weights if weights is None else np.asarray(weights, dtype=float)[:n],
        axis_priority=t.axis_priority if axis_priority is None else axis_priority,
    )


LAYOUTS = {
    "bluerov2-heavy": _layout("bluerov2-heavy"),
    "bluerov2-heavy-weighted": _layout(
        "bluerov2-heavy", weights=[1, 2, 1, 3, 0.5, 1, 4, 1], axis_priority=np.array([1.0, 1.0, 2.0, 10.0, 10.0, 1.0])
    ),
    "rexrov2": _layout("rexrov2"),
}


def allocate(settings, tau):
    f = np.empty(MAX_THRUSTERS)
    allocate_into(settings, np.asarray(tau, dtype=float), f, make_thruster_state())
    return f[: settings.n]


def settings_for(layout, method):
    return make_thruster_settings(layout, method)


def unclipped(layout, tau):
    """The weighted minimum-norm solution by SVD: g = pinv(B W^-1/2) tau, f = W^-1/2 g."""
    B = configuration_matrix(layout.positions, layout.directions)
    root_w = np.sqrt(layout.weights)
    return np.linalg.lstsq(B / root_w, tau, rcond=None)[0] / root_w


def _usage(layout, tau):
    """Largest share of a limit the minimum-norm solution of tau asks of any thruster."""
    f = unclipped(layout, tau)
    return np.max(np.where(f > 0, f / layout.forward, -f / layout.reverse))


def random_demand(layout, usage_low, usage_high):
    """A random tau whose minimum-norm solution asks usage_low..usage_high of the limits."""
    tau = rng.normal(size=6) * np.array([1, 1, 1, 0.2, 0.2, 0.2])
    return tau * rng.uniform(usage_low, usage_high) / _usage(layout, tau)


def attainable_demand(layout):
    """Within the limits by the minimum-norm solution (1 % to 99 % of them)."""
    return random_demand(layout, 0.01, 0.99)


def outside_demand(layout):
    """Beyond the minimum-norm solution's reach: 1.05 to 20 times the limits (some of these
    the constrained method still meets exactly, with other thrusters)."""
    return random_demand(layout, 1.05, 20.0)


# --------------------------------------------------------------------------- attainable demands


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_attainable_demand_is_reproduced_by_every_method(name):
    layout = LAYOUTS[name]
    B = configuration_matrix(layout.positions, layout.directions)
    settings = {m: settings_for(layout, m) for m in METHODS}
    for _ in range(200):
        tau = attainable_demand(layout)
        reference = unclipped(layout, tau)
        for method, s in settings.items():
            f = allocate(s, tau)
            np.testing.assert_allclose(B @ f, tau, rtol=0, atol=1e-9, err_msg=method)
            # the weighted minimum-norm solution: the same as the SVD's
            np.testing.assert_allclose(f, reference, rtol=0, atol=1e-9, err_msg=method)


def test_pseudoinverse_is_the_minimum_weighted_norm():
    """Any other f with B f = tau (add a null-space vector) has a larger sum of w_i f_i^2."""
    layout = LAYOUTS["bluerov2-heavy-weighted"]
    B = configuration_matrix(layout.positions, layout.directions)
    null = np.linalg.svd(B)[2][6:].T
    s = settings_for(layout, "pseudoinverse")
    for _ in range(50):
        tau = attainable_demand(layout)
        f = allocate(s, tau)
        cost = np.sum(layout.weights * f**2)
        for _ in range(20):
            other = f + null @ rng.normal(size=null.shape[1]) * 0.1
            np.testing.assert_allclose(B @ other, tau, atol=1e-9)
            assert np.sum(layout.weights * other**2) > cost


# --------------------------------------------------------------------------- demands outside


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_outside_demand_keeps_limits_and_scaled_keeps_direction(name):
    layout = LAYOUTS[name]
    B = configuration_matrix(layout.positions, layout.directions)
    settings = {m: settings_for(layout, m) for m in METHODS}
    for _ in range(200):
        tau = outside_demand(layout)
        for method, s in settings.items():
            f = allocate(s, tau)
            assert np.all(f <= layout.forward * (1 + 1e-12)), method
            assert np.all(f >= -layout.reverse * (1 + 1e-12)), method
        achieved = B @ allocate(settings["scaled"], tau)
        cosine = achieved @ tau / (np.linalg.norm(achieved) * np.linalg.norm(tau))
        assert abs(cosine - 1.0) < 1e-12
        # and some thruster is at its limit (the largest scale that fits)
        f = allocate(settings["scaled"], tau)
        at_limit = np.isclose(f, layout.forward, rtol=1e-12) | np.isclose(f, -layout.reverse, rtol=1e-12)
        assert at_limit.any()


def _problem(layout):
    """A = W_tau B and the bounds: the constrained method's first stage, min ||A f - W_tau tau||."""
    B = configuration_matrix(layout.positions, layout.directions)
    return np.asarray(layout.axis_priority)[:, None] * B, (-layout.reverse, layout.forward)


def _least_residual(A, b, bounds):
    """The least ||A f - b|| within the bounds by scipy.optimize.lsq_linear (bvls)."""
    return np.linalg.norm(A @ lsq_linear(A, b, bounds=bounds, method="bvls", tol=1e-15).x - b)


def _beyond_reach(layout):
    """tau = B f for f drawn within the limits, redrawn until P tau is not within them."""
    B = configuration_matrix(layout.positions, layout.directions)
    while True:
        tau = B @ rng.uniform(-layout.reverse, layout.forward)
        if _usage(layout, tau) > 1.0:
            return tau


def mixed_demands(layout, count):
    """count demands of three kinds in equal shares: within the pseudoinverse's reach, met by
    some forces within the limits but beyond that reach, and met by none (B f for f drawn
    within the limits, scaled by 1.5 to 10 and pushed off by a random force). With six
    thrusters (B square) every attainable demand is within reach: two kinds, halves."""
    B = configuration_matrix(layout.positions, layout.directions)
    lo, hi = -layout.reverse, layout.forward
    kinds = 3 if B.shape[1] > 6 else 2
    taus = [attainable_demand(layout) for _ in range(count // kinds)]
    if kinds == 3:
        taus += [_beyond_reach(layout) for _ in range(count // kinds)]
    taus += [
        B @ rng.uniform(lo, hi) * rng.uniform(1.5, 10.0) + rng.normal(size=6) * 0.2 * hi.max()
        for _ in range(count - len(taus))
    ]
    return taus


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_constrained_residual_equals_bounded_least_squares(name):
    """The residual ||W_tau (B f - tau)|| equals lsq_linear's least one to 1e-9 |tau| on 2,000
    random demands (600 on the weighted layout): within reach, beyond the pseudoinverse's
    reach but attainable (none with six thrusters), and unattainable; the active-set loop never
    reaches its step limit."""
    layout = LAYOUTS[name]
    A, bounds = _problem(layout)
    w_tau = np.asarray(layout.axis_priority)
    s = settings_for(layout, "constrained")
    state = make_thruster_state()
    f = np.empty(MAX_THRUSTERS)
    kinds = {"reach": 0, "beyond": 0, "unattainable": 0}
    worst, iterations = 0.0, []
    for tau in mixed_demands(layout, 600 if name.endswith("weighted") else 2000):
        allocate_into(s, tau, f, state)
        iterations.append(state.iterations)
        fk = f[: s.n]
        assert np.all(fk <= bounds[1] + 1e-9) and np.all(fk >= bounds[0] - 1e-9)
        b = w_tau * tau
        reference = _least_residual(A, b, bounds)
        gap = np.linalg.norm(A @ fk - b) - reference
        worst = max(worst, abs(gap) / np.linalg.norm(tau))
        kind = (
            "reach"
            if _usage(layout, tau) <= 1.0
            else "beyond"
            if reference <= 1e-9 * np.linalg.norm(tau)
            else "unattainable"
        )
        kinds[kind] += 1
    redundant = s.n > 6
    assert min(kinds[k] for k in kinds if redundant or k != "beyond") > 0.2 * sum(kinds.values()), kinds
    assert worst < 1e-9, worst
    assert max(iterations) < 4 * s.n + 20  # converged, never hit the step limit


def _norm_certificate(A, g, lo, hi):
    """The least slack s of the KKT conditions of min ||g||^2 over {g in [lo, hi]: A g = A g}:
    a multiplier mu with (A^T mu)_j = g_j where g_j is inside its bounds, >= g_j at the upper
    and <= g_j at the lower bound (an LP; s = 0 proves g the least-norm point of that set)."""
    n = len(g)
    at_hi = g >= hi - 1e-9 * np.abs(hi)
    at_lo = g <= lo + 1e-9 * np.abs(lo)
    rows, rhs = [], []
    for j in range(n):
        col = A[:, j]
        if not at_lo[j]:  # (A^T mu)_j >= g_j - s, i.e. -col.mu - s <= -g_j
            rows.append(np.append(-col, -1.0))
            rhs.append(-g[j])
        if not at_hi[j]:  # (A^T mu)_j <= g_j + s
            rows.append(np.append(col, -1.0))
            rhs.append(g[j])
    lp = linprog(
        np.append(np.zeros(6), 1.0),
        A_ub=np.array(rows),
        b_ub=np.array(rhs),
        bounds=[(None, None)] * 6 + [(0, None)],
        method="highs",
    )
    assert lp.status == 0
    return lp.x[-1]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_constrained_is_the_least_norm_among_the_minimisers(name):
    """Among the forces with the least residual, the method's has the least sum of w_i f_i^2:
    the optimality conditions of that second problem hold with a slack below 1e-9 of the
    largest limit, on demands beyond the pseudoinverse's reach and unattainable ones."""
    layout = LAYOUTS[name]
    A, (lo, hi) = _problem(layout)
    root_w = np.sqrt(layout.weights)
    A_g = A / root_w  # in g = sqrt(w) f
    s = settings_for(layout, "constrained")
    checked = 0
    taus = mixed_demands(layout, 450)
    for tau in taus[len(taus) // 3 if s.n > 6 else len(taus) // 2 :]:
        g = allocate(s, tau) * root_w
        slack = _norm_certificate(A_g, g, lo * root_w, hi * root_w)
        assert slack < 1e-9 * np.max(hi * root_w), (tau, slack)
        checked += 1
    assert checked >= 225
    if s.n > 6:  # the certificate fails for another point of the same set: one moved along B's null space
        tau = attainable_demand(layout)
        g = allocate(s, tau) * root_w
        other = g + 1e-3 * np.max(hi * root_w) * np.linalg.svd(A_g)[2][-1]
        assert np.all(other < hi * root_w) and np.all(other > lo * root_w)
        np.testing.assert_allclose(A_g @ other, A_g @ g, atol=1e-9)
        assert _norm_certificate(A_g, other, lo * root_w, hi * root_w) > 1e-5 * np.max(hi * root_w)


def test_free_thrusters_of_deficient_rank():
    """A surge demand far beyond the limits holds the four horizontal thrusters at their limits;
    the four vertical ones span only heave, roll and pitch (rank 3) and are left free. Exact:
    the largest surge force with the other five axes met (an LP), and the verticals at the
    least-norm solution that cancels the horizontals' moments."""
    layout = LAYOUTS["bluerov2-heavy"]
    B = configuration_matrix(layout.positions, layout.directions)
    bounds = list(zip(-layout.reverse, layout.forward))
    lp = linprog(-B[0], A_eq=B[1:], b_eq=np.zeros(5), bounds=bounds, method="highs")
    f = allocate(settings_for(layout, "constrained"), [1000.0, 0, 0, 0, 0, 0])
    tau = B @ f
    np.testing.assert_allclose(tau, [-lp.fun, 0, 0, 0, 0, 0], rtol=0, atol=1e-9)
    horizontal, vertical = slice(0, 4), slice(4, 8)
    np.testing.assert_allclose(f[horizontal], lp.x[horizontal], rtol=0, atol=1e-9)
    Bv = B[2:5, vertical]
    assert np.linalg.matrix_rank(Bv) == 3
    moments = B[2:5, horizontal] @ f[horizontal]
    np.testing.assert_allclose(f[vertical], np.linalg.pinv(Bv) @ -moments, rtol=0, atol=1e-9)


def test_constrained_priorities_protect_the_heavy_axes():
    """With roll and pitch weighted 100 times the rest, a demand beyond the limits keeps
    the attitude moments far closer to the demand than with equal weights."""
    equal = settings_for(_layout("bluerov2-heavy"), "constrained")
    ranked = settings_for(_layout("bluerov2-heavy", axis_priority=np.array([1, 1, 1, 100.0, 100.0, 1])), "constrained")
    B = load_vehicle("bluerov2-heavy").thrusters.configuration_matrix
    tau = np.array([400.0, 0.0, 0.0, 5.0, -5.0, 0.0])
    err_equal = B @ allocate(equal, tau) - tau
    err_ranked = B @ allocate(ranked, tau) - tau
    assert np.abs(err_ranked[3:5]).max() < 0.1 * np.abs(err_equal[3:5]).max()


# --------------------------------------------------------------------------- the lag


def _six_axis_layout(T):
    """Six orthogonal thrusters (rank 6), each with the time constant T."""
    eye = np.eye(3)
    return SimpleNamespace(
        positions=np.array([[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0]], dtype=float),
        directions=np.array([eye[0], eye[1], eye[2], eye[2], eye[0], eye[1]]),
        forward=np.full(6, 100.0),
        reverse=np.full(6, 80.0),
        time_constants=np.full(6, T),
        weights=np.ones(6),
        axis_priority=np.ones(6),
    )


@pytest.mark.parametrize("method", sorted(METHODS))
def test_lag_step_response(method):
    """From rest, a held command f_c gives f(t) = f_c (1 - exp(-t/T)): f_now of step k is that
    at t_k = k dt, exact for any step length, and tau_applied is B times its exact mean over
    [t_k, t_k + dt], f_c (1 - T (exp(-t_k/T) - exp(-t_(k+1)/T)) / dt)."""
    T, dt = 0.2, 0.013
    layout = _six_axis_layout(T)
    a = make_thruster_settings(layout, method)
    state = make_thruster_state()
    tau = np.array([30.0, -20.0, 10.0, 4.0, 3.0, -2.0])
    f_cmd, f_now, tau_applied = np.empty(MAX_THRUSTERS), np.empty(MAX_THRUSTERS), np.empty(6)
    B = configuration_matrix(layout.positions, layout.directions)
    target = np.linalg.solve(B, tau)
    for k in range(200):
        thrusters_step(a, state, tau, dt, f_cmd, f_now, tau_applied)
        np.testing.assert_allclose(f_cmd[:6], target, atol=1e-12)
        np.testing.assert_allclose(f_now[:6], target * (1 - np.exp(-k * dt / T)), rtol=0, atol=1e-11)
        np.testing.assert_allclose(state.f[:6], target * (1 - np.exp(-(k + 1) * dt / T)), rtol=0, atol=1e-11)
        mean = target * (1 - T * (np.exp(-k * dt / T) - np.exp(-(k + 1) * dt / T)) / dt)
        np.testing.assert_allclose(tau_applied, B @ mean, rtol=0, atol=1e-11)
    # one step of 2 dt is two steps of dt (exact solution of the lag, not an approximation),
    # and its mean is the mean of the two halves' means
    one, two = make_thruster_state(f0=np.zeros(6)), make_thruster_state(f0=np.zeros(6))
    thrusters_step(a, one, tau, 2 * dt, f_cmd, f_now, tau_applied)
    whole = tau_applied.copy()
    halves = np.zeros(6)
    for _ in range(2):
        thrusters_step(a, two, tau, dt, f_cmd, f_now, tau_applied)
        halves += tau_applied / 2
    np.testing.assert_allclose(one.f, two.f, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(whole, halves, rtol=1e-13, atol=1e-13)


def test_no_lag_when_time_constant_is_zero():
    a = make_thruster_settings(_six_axis_layout(0.0), "constrained")
    state = make_thruster_state()
    f_cmd, f_now, tau_applied = np.empty(MAX_THRUSTERS), np.empty(MAX_THRUSTERS), np.empty(6)
    tau = np.array([1e4, 0, 0, 0, 0, 0])  # far beyond the two surge thrusters' 2 x 100 N
    thrusters_step(a, state, tau, 0.01, f_cmd, f_now, tau_applied)
    np.testing.assert_array_equal(f_now[:6], np.zeros(6))  # the thrust before the step
    np.testing.assert_array_equal(state.f[:6], f_cmd[:6])
    assert a.method == CONSTRAINED
    np.testing.assert_allclose(f_cmd[[0, 4]], [100.0, 100.0])
    # thruster 5 (at z = 1 m) also pitches the vehicle: M = z F_x = 100 N m
    np.testing.assert_allclose(tau_applied, [200.0, 0, 0, 0, 100.0, 0], rtol=0, atol=1e-9)


def test_vehicle_achieved_force():
    v = load_vehicle("bluerov2-heavy")
    tau = np.array([20.0, -5.0, 3.0, 0.1, -0.2, 0.3])
    np.testing.assert_allclose(v.achieved_force(tau), tau, atol=1e-9)
    big = v.achieved_force([1000.0, 0, 0, 0, 0, 0])
    # about the largest pure surge force (129.3 N, test_thruster_vehicles.py), little else
    assert 125.0 < big[0] < 130.0 and np.abs(big[1:]).max() < 1e-2
