"""Ocean current (docs/model.md §2.1, §5): Gauss-Markov statistics, {n} -> {b} rotation, the
direction convention, zero current changing nothing, and free drift with the water.

Statistical tolerances are derived, not tuned: each check allows 5 standard deviations of
its estimator (with fixed seeds the outcome is deterministic; 5 sigma only says how far
from the theory a correct implementation may land, about 1 in 1.7 million)."""

import numpy as np
import pytest
from numba import njit
from scipy.linalg import expm

from auvguide.batch import variant
from auvguide.core import rotation_matrix, skew
from auvguide.core.dynamics.kinematics import current_in_body_into
from auvguide.core.environment.current import (
    CONSTANT,
    GAUSS_MARKOV,
    MAX_CHANGES,
    CurrentSettings,
    advance_current,
    current_velocity_into,
    init_current,
    step_coefficients_into,
)
from auvguide.core.environment.stage import environment_init, environment_step
from auvguide.core.environment.uniform import CurrentState
from auvguide.core.records import make_record
from auvguide.open_loop import simulate_open_loop
from auvguide.sim import simulate
from auvguide.vehicles import load_vehicle

Z = 5.0  # standard deviations allowed for every statistical check
WIDE = 1.0e9


@njit(cache=True)
def _series(settings, h, n, rng):
    """The current state (V_c, beta_c, alpha_c) at t = 0, h, ..., n h, as the closed loop runs it."""
    phi = np.empty(3)
    std = np.empty(3)
    state = np.empty(3)
    init_current(settings, state)
    step_coefficients_into(settings, h, phi, std)
    out = np.empty((n + 1, 3))
    out[0] = state
    for k in range(n):
        advance_current(settings, state, phi, std, rng, k * h)
        out[k + 1] = state
    return out


def gm(mean, mu, q, lower=(-WIDE,) * 3, upper=(WIDE,) * 3, model=GAUSS_MARKOV, changes=((), (), ())):
    """CurrentSettings; changes: per variable ((after_s, new mean), ...)."""
    n = [len(c) for c in changes]
    time, new_mean = np.zeros((3, MAX_CHANGES)), np.zeros((3, MAX_CHANGES))
    for i, c in enumerate(changes):
        for j, (t, m) in enumerate(c):
            time[i, j], new_mean[i, j] = t, m
    return make_record(
        CurrentSettings,
        model=model,
        mean=mean,
        mu=mu,
        q=q,
        lower=lower,
        upper=upper,
        n_changes=n,
        change_time=time,
        change_mean=new_mean,
    )


def series(settings, h, n, seed):
    return _series(settings, float(h), int(n), np.random.default_rng(seed))


# ----------------------------------------------------------------------------- Gauss-Markov


def test_same_seed_same_series_different_seeds_differ():
    s = gm([0.4, 0.5, 0.0], [0.05, 0.02, 0.1], [2e-4, 1e-3, 1e-4])
    a, b, c = series(s, 0.01, 5000, 7), series(s, 0.01, 5000, 7), series(s, 0.01, 5000, 8)
    assert np.array_equal(a, b)
    for i in range(3):  # every variable is random and seed-dependent
        assert not np.array_equal(a[1:, i], c[1:, i])
        assert np.unique(a[:, i]).size == a.shape[0]  # a continuous random walk never repeats


def test_starts_at_mean_and_constant_models_do_not_move():
    s = gm([0.4, 0.5, -0.1], [0.05, 0.02, 0.1], [2e-4, 1e-3, 1e-4])
    x = series(s, 0.01, 100, 1)
    assert np.array_equal(x[0], s["mean"])
    const = gm([0.4, 0.5, -0.1], [0.05, 0.02, 0.1], [2e-4, 1e-3, 1e-4], model=CONSTANT)
    assert np.all(series(const, 0.01, 100, 1) == const["mean"])


def test_bounds_hold_and_are_reached():
    # stationary std 0.1 about 0.4, bounds at +-1 std: the process spends long stretches clipped
    lower, upper = [0.3, -0.2, -0.05], [0.5, 0.2, 0.05]
    s = gm([0.4, 0.0, 0.0], [0.1, 0.1, 0.1], [2e-3, 2e-3, 2e-3], lower, upper)
    x = series(s, 0.1, 50_000, 3)
    assert np.all(x >= lower) and np.all(x <= upper)
    assert np.array_equal(x.min(0), lower) and np.array_equal(x.max(0), upper)


@pytest.mark.slow
def test_stationary_mean_variance_and_one_step_correlation():
    """x_dot + mu (x - x_bar) = w, E[w w'] = q delta: stationary mean x_bar, variance q / (2 mu),
    and the exact discretisation is AR(1) with coefficient exp(-mu h).

    Tolerances (T = n h the record length, sigma^2 = q / (2 mu), rho(tau) = exp(-mu |tau|)):
    - sample mean: Var = (sigma^2 / T) int rho = 2 sigma^2 / (mu T), i.e. N_eff = mu T / 2
      independent samples;
    - sample variance: Var = (2 / T) int 2 sigma^4 rho^2 = 2 sigma^4 / (mu T), a relative std
      of sqrt(2 / (mu T)) = 1 / sqrt(N_eff);
    - least-squares AR(1) coefficient: Var = (1 - phi^2) / n (n one-step pairs).
    Bounds are 20 stationary stds away, so clipping never biases these."""
    h, n = 0.1, 1_000_000
    T = n * h
    mean = np.array([0.4, np.deg2rad(30.0), np.deg2rad(2.0)])
    mu = np.array([0.05, 0.02, 0.2])
    sigma = np.array([0.05, np.deg2rad(8.0), np.deg2rad(1.0)])
    q = 2.0 * mu * sigma**2
    s = gm(mean, mu, q, mean - 20 * sigma, mean + 20 * sigma)
    x = series(s, h, n, 2026)
    n_eff = mu * T / 2.0
    m = x.mean(0)
    v = x.var(0)
    assert np.all(np.abs(m - mean) < Z * sigma / np.sqrt(n_eff)), (m - mean) / (sigma / np.sqrt(n_eff))
    assert np.all(np.abs(v / sigma**2 - 1.0) < Z / np.sqrt(n_eff)), (v / sigma**2 - 1.0) * np.sqrt(n_eff)
    d = x - mean
    phi_hat = (d[1:] * d[:-1]).sum(0) / (d[:-1] ** 2).sum(0)
    phi = np.exp(-mu * h)
    assert np.all(np.abs(phi_hat - phi) < Z * np.sqrt((1.0 - phi**2) / n)), phi_hat - phi


def test_mu_zero_is_a_random_walk_with_increment_variance_qh():
    """mu = 0: x+ = x + sqrt(q h) n, independent Gaussian increments of variance q h.
    Sample-variance relative std sqrt(2 / n); mean std sqrt(q h / n); lag-1 correlation 1 / sqrt(n)."""
    h, n = 0.05, 400_000
    q = np.array([1e-4, 3e-3, 2e-5])
    s = gm([0.2, 0.0, 0.0], [0.0, 0.0, 0.0], q)
    dx = np.diff(series(s, h, n, 11), axis=0)
    assert np.all(np.abs(dx.var(0) / (q * h) - 1.0) < Z * np.sqrt(2.0 / n))
    assert np.all(np.abs(dx.mean(0)) < Z * np.sqrt(q * h / n))
    c = (dx[1:] * dx[:-1]).mean(0) / dx.var(0)
    assert np.all(np.abs(c) < Z / np.sqrt(n))
    # and it really wanders: the spread after n steps is of order sqrt(q n h), not bounded by q
    phi, std = np.empty(3), np.empty(3)
    step_coefficients_into(s, h, phi, std)
    assert np.array_equal(phi, np.ones(3)) and np.allclose(std, np.sqrt(q * h), rtol=1e-15)


def hold_mission(overrides=None, **sim):
    """Hold a fixed point (fixed reference, PD); the current is whatever the overrides say."""
    base = {
        "name": "hold",
        "frame": "ned",
        "waypoints_m": [[0.0, 0.0, 20.0]],
        "initial_state.position_m": [0.0, 0.0, 20.0],
        "reference.mode": "fixed",
        "gains.natural_frequency_rad_s": [0.5] * 3 + [1.0] * 3,
        "gains.damping_ratio": [1.0] * 6,
        "simulation.stop_when_done": False,
    }
    base.update({f"simulation.{k}": v for k, v in sim.items()})
    base.update(overrides or {})
    return variant("case1", base)


@pytest.mark.slow
def test_mission_level_gauss_markov_statistics_and_seeds():
    """The whole path (mission file -> SI -> kernel, advanced once per plant step): with
    alpha_c = 0 the recorded v_c gives V_c = |v_c| and beta_c = atan2(v_E, v_N), whose
    statistics over T = 1e5 s match the stationary values (tolerances as above). Recorded every
    10 steps (1 s), far shorter than the correlation times 1/mu (20 s, 50 s)."""
    V, s_V, mu_V = 0.4, 0.05, 0.05
    b, s_b, mu_b = 30.0, 10.0, 0.02  # deg
    cur = {
        "current.model": "gauss_markov",
        "current.seed": 99,
        "current.speed_m_s": {
            "mean": V,
            "mu_per_s": mu_V,
            "noise_intensity": 2 * mu_V * s_V**2,
            "min": 0.0,
            "max": V + 8 * s_V,
        },
        "current.direction_deg": {
            "mean": b,
            "mu_per_s": mu_b,
            "noise_intensity": 2 * mu_b * s_b**2,
            "min": b - 9 * s_b,
            "max": b + 9 * s_b,
        },
    }
    T = 1.0e5
    r = simulate(hold_mission(cur, dt_s=0.1, time_limit_s=T, record_every=10))
    assert r.steps == 1_000_000 and len(r.t) == 100_001
    assert np.array_equal(r.v_c[:, 2], np.zeros(len(r.t)))
    speed = np.hypot(r.v_c[:, 0], r.v_c[:, 1])
    beta = np.rad2deg(np.arctan2(r.v_c[:, 1], r.v_c[:, 0]))
    assert speed[0] == pytest.approx(V, abs=1e-15) and beta[0] == pytest.approx(b, abs=1e-12)
    for x, mean, sigma, mu in ((speed, V, s_V, mu_V), (beta, b, s_b, mu_b)):
        n_eff = mu * T / 2.0
        assert abs(x.mean() - mean) < Z * sigma / np.sqrt(n_eff), (x.mean(), mean)
        assert abs(x.var() / sigma**2 - 1.0) < Z / np.sqrt(n_eff), (x.var(), sigma**2)
    # reproducible by seed, and the seed matters
    short = dict(dt_s=0.1, time_limit_s=200.0, record_every=1)
    a = simulate(hold_mission(cur, **short))
    again = simulate(hold_mission(cur, **short))
    other = simulate(hold_mission({**cur, "current.seed": 100}, **short))
    assert np.array_equal(a.v_c, again.v_c) and np.array_equal(a.x, again.x)
    assert not np.array_equal(a.v_c, other.v_c) and not np.array_equal(a.x, other.x)


# ----------------------------------------------------------------------------- schedule of the mean


@njit(cache=True)
def _scheduled_series_kernel(settings, estate, h, n, rng):
    """As _series, through the environment stage (the step from t = k h uses the mean at t)."""
    v_c = np.empty(3)
    environment_init(settings, estate, h, v_c)
    out = np.empty((n + 1, 3))
    out[0] = estate.value
    for k in range(n):
        environment_step(settings, estate, rng, k * h, v_c)
        out[k + 1] = estate.value
    return out


def _scheduled_series(settings, h, n, rng):
    return _scheduled_series_kernel(settings, np.zeros(1, CurrentState).view(np.recarray)[0], h, n, rng)


def test_scheduled_mean_first_order_approach_closed_form():
    """Without noise, after a change of the mean to m at t_s the Gauss-Markov state is
    m + (x(t_s) - m) exp(-mu (t - t_s)) exactly (the exact discretisation); before t_s it stays at
    the base mean. Two changes of the speed, one of the direction, none of the vertical angle."""
    h, n = 0.05, 40000
    mu = np.array([0.05, 0.1, 0.2])
    s = gm(
        [0.5, np.deg2rad(150.0), 0.1],
        mu,
        [0.0, 0.0, 0.0],
        changes=(((800.0, 0.65), (1500.0, 0.2)), ((500.0, np.deg2rad(160.0)),), ()),
    )
    x = _scheduled_series(s, h, n, np.random.default_rng(0))
    t = h * np.arange(n + 1)
    speed = np.where(t <= 800.0, 0.5, 0.65 + (0.5 - 0.65) * np.exp(-mu[0] * (t - 800.0)))
    at_1500 = 0.65 + (0.5 - 0.65) * np.exp(-mu[0] * 700.0)
    speed = np.where(t <= 1500.0, speed, 0.2 + (at_1500 - 0.2) * np.exp(-mu[0] * (t - 1500.0)))
    b0, b1 = np.deg2rad(150.0), np.deg2rad(160.0)
    direction = np.where(t <= 500.0, b0, b1 + (b0 - b1) * np.exp(-mu[1] * (t - 500.0)))
    assert np.abs(x[:, 0] - speed).max() < 1e-12
    assert np.abs(x[:, 1] - direction).max() < 1e-12
    assert np.all(x[:, 2] == 0.1)


def test_scheduled_mean_of_a_constant_current_jumps():
    s = gm([0.5, 0.0, 0.0], [0.0] * 3, [0.0] * 3, model=CONSTANT, changes=(((10.0, 0.8),), (), ()))
    x = _scheduled_series(s, 0.5, 40, np.random.default_rng(0))
    t = 0.5 * np.arange(41)
    assert np.array_equal(x[:, 0], np.where(t <= 10.0, 0.5, 0.8))


def test_scheduled_noisy_mean_settles_about_the_new_mean():
    """With noise the mean of many seeds follows the closed form within 5 sigma of the estimator
    (variance of the state q (1 - exp(-2 mu t)) / (2 mu) after a start at the mean)."""
    h, n, mu, q = 0.1, 400, 0.05, 8.0e-5
    s = gm([0.5, 0.0, 0.0], [mu, 0.0, 0.0], [q, 0.0, 0.0], changes=(((10.0, 0.65),), (), ()))
    finals = np.array([_scheduled_series(s, h, n, np.random.default_rng(seed))[-1, 0] for seed in range(400)])
    t = n * h
    expected = 0.65 + (0.5 - 0.65) * np.exp(-mu * (t - 10.0))
    sigma = np.sqrt(q * (1.0 - np.exp(-2.0 * mu * t)) / (2.0 * mu) / finals.size)
    assert abs(finals.mean() - expected) < Z * sigma


# ----------------------------------------------------------------------------- {n} -> {b}


def test_direction_convention():
    """v_c = V [cos a cos b, sin b cos a, sin a] (NED, alpha positive down), i.e. the water
    moves along the body x axis of a frame with yaw beta and pitch -alpha."""
    out = np.empty(3)
    for state, expected in (
        ((0.5, 0.0, 0.0), (0.5, 0.0, 0.0)),  # to the north
        ((0.5, np.pi / 2, 0.0), (0.0, 0.5, 0.0)),  # to the east
        ((0.5, np.pi, 0.0), (-0.5, 0.0, 0.0)),  # to the south
        ((0.5, 1.234, np.pi / 2), (0.0, 0.0, 0.5)),  # straight down
        ((0.5, 0.0, -np.pi / 2), (0.0, 0.0, -0.5)),
    ):  # straight up
        current_velocity_into(np.array(state), out)
        assert np.allclose(out, expected, atol=1e-15), (state, out)
    rng = np.random.default_rng(5)
    for _ in range(50):
        V, beta, alpha = rng.uniform(0, 2), rng.uniform(-np.pi, np.pi), rng.uniform(-np.pi / 2, np.pi / 2)
        current_velocity_into(np.array([V, beta, alpha]), out)
        assert np.allclose(out, rotation_matrix(0.0, -alpha, beta) @ [V, 0.0, 0.0], rtol=0, atol=1e-14)
        assert np.linalg.norm(out) == pytest.approx(V, rel=1e-14)
        if V > 1e-3 and abs(alpha) < 1.5:
            assert np.arctan2(out[1], out[0]) == pytest.approx(beta, abs=1e-12)
            assert np.arcsin(out[2] / V) == pytest.approx(alpha, abs=1e-9)


@pytest.mark.slow
def test_constant_current_in_body_frame():
    """nu_c = [R^T v_c; 0] and nu_c_dot = [-omega x nu_c; 0]; the latter checked against a
    central difference of R(t)^T v_c along R(t) = R expm(S(omega) t) (R_dot = R S(omega))."""
    rng = np.random.default_rng(12)
    nu_c, nu_c_dot = np.empty(6), np.empty(6)
    for _ in range(30):
        att = rng.uniform([-np.pi, -1.4, -np.pi], [np.pi, 1.4, np.pi])
        R = rotation_matrix(*att)
        v_c = rng.normal(size=3)
        omega = rng.normal(size=3)
        current_in_body_into(R, v_c, omega, nu_c, nu_c_dot)
        assert np.allclose(nu_c[:3], R.T @ v_c, rtol=0, atol=1e-14)
        assert np.array_equal(nu_c[3:], np.zeros(3)) and np.array_equal(nu_c_dot[3:], np.zeros(3))
        assert np.allclose(nu_c_dot[:3], -np.cross(omega, nu_c[:3]), rtol=0, atol=1e-14)
        h = 1e-5
        plus, minus = R @ expm(skew(omega) * h), R @ expm(-skew(omega) * h)
        fd = (plus.T @ v_c - minus.T @ v_c) / (2 * h)
        assert np.allclose(nu_c_dot[:3], fd, rtol=0, atol=1e-8)
        # the body sees the same water speed in every attitude
        assert np.linalg.norm(nu_c[:3]) == pytest.approx(np.linalg.norm(v_c), rel=1e-14)


# ----------------------------------------------------------------------------- zero current

SERIES = ("t", "x", "eta_d", "e", "tau", "tau_eta", "v_c", "active")
SUMMARY = ("hit_time", "closest", "saturated_fraction", "integral_saturated_fraction")
SCALARS = ("status", "steps", "metrics")


def assert_identical(a, b):
    for name in SERIES + SUMMARY:
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=name == "hit_time"), name
    for name in SCALARS:
        assert getattr(a, name) == getattr(b, name), name


@pytest.mark.slow
@pytest.mark.parametrize("mission", ["case1", "case1-smooth"])
def test_zero_current_changes_nothing(mission):
    """Model 'constant' at speed 0, and 'gauss_markov' with q = 0 about speed 0 (random numbers
    drawn every step, a direction that wanders): bit-identical to model 'none'."""
    every = {"simulation.record_every": 1}
    none = simulate(variant(mission, {**every, "current.model": "none"}))
    const = simulate(
        variant(
            mission,
            {
                **every,
                "current.model": "constant",
                "current.speed_m_s.mean": 0.0,
                "current.direction_deg.mean": 70.0,
                "current.vertical_angle_deg.mean": 10.0,
            },
        )
    )
    markov = simulate(
        variant(
            mission,
            {
                **every,
                "current.model": "gauss_markov",
                "current.seed": 3,
                "current.speed_m_s": {"mean": 0.0, "mu_per_s": 0.1, "noise_intensity": 0.0},
                "current.direction_deg": {"mean": 30.0, "mu_per_s": 0.01, "noise_intensity": 5.0},
                "current.vertical_angle_deg": {"mean": 0.0, "mu_per_s": 0.0, "noise_intensity": 0.0},
            },
        )
    )
    assert none.ok and len(none.t) == none.steps + 1
    assert_identical(none, const)
    assert_identical(none, markov)
    assert np.all(none.v_c == 0.0)


# ----------------------------------------------------------------------------- free drift


def test_free_drift_moves_with_the_water():
    """No thrust, from rest, in a constant current (with a vertical component): damping drags the
    vehicle up to the water's velocity, nu_r -> 0, i.e. nu -> [R^T v_c; 0] at whatever attitude
    it settles in; it settles with its CG straight below its CB (r_b = 0: R r_g points down),
    and then moves in {n} at v_c."""
    v_c = np.array([0.3, -0.4, 0.1])
    r = simulate_open_loop("paper", np.zeros(12), np.zeros(6), 400.0, 0.02, current_ned=v_c, record_every=250)
    assert r.ok
    x = r.x[-1]
    R = rotation_matrix(*x[3:6])
    assert np.abs(x[6:9] - R.T @ v_c).max() < 1e-10
    assert np.abs(x[9:]).max() < 1e-10
    # it did have to move: the start was at rest and the attitude changed
    assert np.abs(r.x[0, 6:9] - v_c).max() > 0.1 and np.abs(x[3:5]).max() > 0.1
    model = load_vehicle("paper").model()
    assert not np.any(model.r_b) and np.any(model.r_g[:2])  # the premise: CG off-centre, CB at CO
    g_n = R @ model.r_g
    assert np.hypot(g_n[0], g_n[1]) < 1e-9 and g_n[2] > 0
    velocity_n = (r.x[-1, :3] - r.x[-2, :3]) / (r.t[-1] - r.t[-2])
    assert np.allclose(velocity_n, v_c, rtol=0, atol=1e-9)


def test_schedule_of_the_mean_is_validated_in_one_line():
    from auvguide.errors import InputError
    from auvguide.missions import load_mission

    m = load_mission("case1-current")
    speed = {"mean": 0.4, "mu_per_s": 0.01, "noise_intensity": 2.0e-4, "min": 0.3, "max": 0.5}
    for changes, problem in (
        ([{"after_s": 10.0, "mean": 0.45}, {"after_s": 5.0, "mean": 0.35}], "must increase"),
        ([{"after_s": 10.0, "mean": 0.6}], "min <= mean <= max"),
    ):
        with pytest.raises(InputError) as err:
            m.with_changes({"current.speed_m_s": {**speed, "changes": changes}})
        assert "current.speed_m_s" in str(err.value) and problem in str(err.value) and "\n" not in str(err.value)
    ok = m.with_changes({"current.speed_m_s": {**speed, "changes": [{"after_s": 10.0, "mean": 0.45}]}})
    assert ok.stages.environment.n_changes.tolist() == [1, 0, 0]
    assert ok.stages.environment.change_mean[0, 0] == 0.45 and ok.stages.environment.change_time[0, 0] == 10.0
