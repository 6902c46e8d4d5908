"""The fins' timing over a step: a lagged channel gives the plant the exact mean of its state
over [t, t + dt] and records its state at t; a channel without lag is a discrete rate limiter
whose output is held over the step (core/actuators/fins.py).

The reference is the exact solution a(s) of a_dot = sat((c - a) / T, -R, R) (itself checked
against scipy in tests/test_remus100.py), averaged by composite Simpson quadrature."""

import numpy as np
import pytest

from auvguide.core.actuators.fins import ENTRY, _lag_mean, _lag_rate_limited, make_fin_settings

N_MAX = 1525.0


def simpson_mean(a, c, T, rate, dt, n=20000):
    s = np.linspace(0.0, dt, n + 1)
    y = np.array([_lag_rate_limited(a, c, T, rate, si) for si in s])
    w = np.ones(n + 1)
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return float(w @ y) * (dt / n) / 3.0 / dt


@pytest.mark.parametrize(
    "a, c, T, rate, dt",
    [
        (0.0, 0.2, 0.5, np.inf, 0.05),  # pure exponential
        (0.1, -0.3, 0.5, np.inf, 2.0),  # a long step, going down
        (0.0, 0.3, 0.5, 0.1, 0.05),  # on the rate limit for the whole step
        (0.0, 0.3, 0.5, 0.2, 2.0),  # the ramp ends within the step, then the exponential
        (1300.0, 1000.0, 1.0, 2.0, 200.0),  # the propeller, down, ramp then exponential
        (0.25, 0.25, 0.5, 0.1, 0.05),  # at rest on the command
    ],
)
def test_lag_mean_is_the_exact_mean(a, c, T, rate, dt):
    assert _lag_mean(a, c, T, rate, dt) == pytest.approx(simpson_mean(a, c, T, rate, dt), rel=1e-11, abs=1e-13)


def run_stage(settings, command, dt, n):
    """(recorded actual values (n, 3), plant input over each step (n, 3)) for a held command."""
    state = ENTRY.make_state(settings)
    step = ENTRY.kernels["step"]
    out, out_sat, sat, u = np.zeros(6), np.zeros(3, np.int64), np.zeros(12, np.int64), np.zeros(6)
    recorded, applied = np.empty((n, 3)), np.empty((n, 3))
    for k in range(n):
        step(settings, state, np.asarray(command, float), dt, out, out_sat, sat, u)
        recorded[k], applied[k] = out[3:6], u[:3]
        assert np.all(u[3:] == 0.0)
    return recorded, applied


def test_lagged_channels_record_the_state_at_t_and_apply_the_mean():
    T, T_n, dt, n = 0.7, 1.3, 0.05, 60
    settings = make_fin_settings(np.deg2rad(20.0), T, 0.0, N_MAX, T_n)
    command = [np.deg2rad(10.0), np.deg2rad(-15.0), 1000.0]
    recorded, applied = run_stage(settings, command, dt, n)
    t = np.arange(n) * dt
    for i, Ti in enumerate((T, T, T_n)):
        c = command[i]
        np.testing.assert_allclose(recorded[:, i], c * (1.0 - np.exp(-t / Ti)), rtol=1e-12, atol=1e-12)
        # the mean of c (1 - exp(-s / T)) over [t, t + dt]
        mean = c * (1.0 - Ti / dt * (np.exp(-t / Ti) - np.exp(-(t + dt) / Ti)))
        np.testing.assert_allclose(applied[:, i], mean, rtol=1e-12, atol=1e-12)
    assert recorded[0] == pytest.approx([0.0, 0.0, 0.0])  # the state at t = 0, not after the first step


def test_a_channel_without_lag_holds_its_rate_limited_output():
    """T = 0 (MSS SIMremus100.m): the output moves by R dt per step towards the command and is
    held over the step: recorded and applied values are the same."""
    rate, dt = 2.0, 0.05
    settings = make_fin_settings(np.deg2rad(20.0), 0.0, 0.0, N_MAX, 0.0, rate, np.inf, u0=(0.0, 0.0, 1000.0))
    recorded, applied = run_stage(settings, [np.deg2rad(5.0), 0.0, 1300.0], dt, 40)
    np.testing.assert_array_equal(recorded, applied)
    np.testing.assert_allclose(recorded[:, 2], 1000.0 + rate * dt * np.arange(1, 41), rtol=1e-14)
    assert np.all(recorded[:, 0] == np.deg2rad(5.0))  # no lag, no rate limit on the rudder: at once
