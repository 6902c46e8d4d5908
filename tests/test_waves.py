"""Linear waves (core/environment/waves.py): the dispersion relation, the kinematics' depth decay,
phase and derivatives, the spectra's moments and the directional spreading of a realised sea."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from auvguide.core.environment.ocean import make_ocean_state, ocean_into
from auvguide.core.environment.ocean_record import ocean_record
from auvguide.core.environment.ocean_section import Waves
from auvguide.core.environment.section import Current
from auvguide.core.environment.waves import (
    GRAVITY,
    JONSWAP,
    PIERSON_MOSKOWITZ,
    realise_sea,
    spectrum,
    spreading_density,
    wave_number,
)


def sea(**settings):
    return ocean_record(Current(), waves=Waves(**settings)), make_ocean_state()


def sample(env, state, p, t):
    out = np.zeros((5, 3))
    eta = ocean_into(env, state, p[0], p[1], p[2], t, out)
    return out, eta


@pytest.mark.parametrize("depth", [2.0, 10.0, 50.0, 500.0])
def test_dispersion_relation_is_solved_exactly(depth):
    w = np.linspace(0.2, 3.0, 30)
    k = wave_number(w, depth)
    np.testing.assert_allclose(GRAVITY * k * np.tanh(k * depth), w**2, rtol=1e-13)
    assert np.all(k >= w**2 / GRAVITY)  # finite depth shortens the waves
    np.testing.assert_array_equal(wave_number(w), w**2 / GRAVITY)


def test_deep_water_velocity_decays_as_e_kz():
    env, state = sea(significant_height_m=2.0, peak_period_s=9.0, components=1)
    a, w, k = env.wave_amplitude[0], env.wave_omega[0], env.wave_k[0]
    for z in (0.0, 3.0, 12.0, 40.0):
        speeds = [np.linalg.norm(sample(env, state, (0.0, 0.0, z), t)[0][0]) for t in np.linspace(0, 10, 7)]
        np.testing.assert_allclose(speeds, a * w * math.exp(-k * z), rtol=1e-12)  # a circle: |u| constant


def test_finite_depth_kinematics():
    d = 20.0
    env, state = sea(significant_height_m=1.0, peak_period_s=10.0, components=1, water_depth_m=d, direction_deg=30.0)
    a, w, k, phase = env.wave_amplitude[0], env.wave_omega[0], env.wave_k[0], env.wave_phase[0]
    mu = math.radians(30.0)
    p, t, z = np.array([7.0, -3.0, 6.0]), 2.5, 6.0
    out, eta = sample(env, state, p, t)
    th = k * (p[0] * math.cos(mu) + p[1] * math.sin(mu)) - w * t + phase
    uh = a * w * math.cosh(k * (d - z)) / math.sinh(k * d) * math.cos(th)
    w_up = a * w * math.sinh(k * (d - z)) / math.sinh(k * d) * math.sin(th)
    np.testing.assert_allclose(out[0], [uh * math.cos(mu), uh * math.sin(mu), -w_up], rtol=1e-12)
    assert eta == pytest.approx(a * math.cos(th))
    assert abs(sample(env, state, (7.0, -3.0, d), t)[0][0, 2]) < 1e-15  # no flow through the seabed


def test_time_derivative_and_gradient_are_those_of_the_velocity():
    env, state = sea(significant_height_m=3.0, peak_period_s=8.0, components=20, spreading=4.0, water_depth_m=30.0)
    p, t, h = np.array([12.0, -4.0, 7.0]), 3.3, 1e-5
    out, _ = sample(env, state, p, t)
    dvdt = (sample(env, state, p, t + h)[0][0] - sample(env, state, p, t - h)[0][0]) / (2 * h)
    np.testing.assert_allclose(out[1], dvdt, atol=1e-8)
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        col = (sample(env, state, p + e, t)[0][0] - sample(env, state, p - e, t)[0][0]) / (2 * h)
        np.testing.assert_allclose(out[2:, j], col, atol=1e-8)
    np.testing.assert_allclose(out[2:], out[2:].T, atol=1e-12)  # irrotational: G is symmetric


def test_velocity_and_acceleration_are_in_quadrature():
    env, state = sea(significant_height_m=1.0, peak_period_s=6.0, components=1)
    w = env.wave_omega[0]
    ts = np.linspace(0.0, 2 * math.pi / w, 400, endpoint=False)
    rows = [sample(env, state, (0.0, 0.0, 2.0), t)[0] for t in ts]
    u = np.array([r[0, 0] for r in rows])
    du = np.array([r[1, 0] for r in rows])
    assert abs(np.mean(u * du)) < 1e-12 * np.max(u) ** 2 * w
    # the acceleration leads the velocity by a quarter period: du(t) = w u(t + T/4)
    quarter = sample(env, state, (0.0, 0.0, 2.0), ts[37] + 0.5 * math.pi / w)[0][0, 0]
    assert du[37] == pytest.approx(w * quarter, rel=1e-9)


@pytest.mark.parametrize("kind, gamma", [(PIERSON_MOSKOWITZ, 1.0), (JONSWAP, 1.0), (JONSWAP, 3.3), (JONSWAP, 7.0)])
def test_spectra_carry_hs_squared_over_16(kind, gamma):
    m0, _ = quad(lambda w: spectrum(w, 2.5, 9.0, kind, gamma), 0.05, 20.0, limit=400)
    assert 4 * math.sqrt(m0) == pytest.approx(2.5, rel=0.01)
    wp = 2 * math.pi / 9.0
    grid = np.linspace(0.3, 2.0, 20001)
    assert grid[np.argmax(spectrum(grid, 2.5, 9.0, kind, gamma))] == pytest.approx(wp, abs=1e-3)


def test_realised_elevation_has_the_significant_height():
    env, state = sea(spectrum="jonswap", significant_height_m=2.5, peak_period_s=9.0, components=200, seed=11)
    ts = np.arange(0.0, 3 * 3600.0, 0.5)
    eta = np.array([sample(env, state, (0.0, 0.0, 1.0), t)[1] for t in ts])
    m0 = 0.5 * np.sum(env.wave_amplitude[:200] ** 2)
    assert 4 * math.sqrt(m0) == pytest.approx(2.5, rel=0.02)  # the band holds all but the tails
    # sampling error of the variance over ~1200 wave periods: a few per cent
    assert 4 * np.std(eta) == pytest.approx(2.5, rel=0.05)


def test_spreading():
    s, mu0 = 3.0, math.radians(40.0)
    total, _ = quad(lambda m: spreading_density(m, s), -math.pi / 2, math.pi / 2)
    assert total == pytest.approx(1.0, rel=1e-10)
    mean_cos, _ = quad(lambda m: math.cos(m) * spreading_density(m, s), -math.pi / 2, math.pi / 2)
    parts = realise_sea(2.0, 8.0, 4000, direction=mu0, spreading=s, seed=5)
    d = parts["direction"] - mu0
    assert np.all(np.abs(d) <= math.pi / 2)
    assert np.mean(np.cos(d)) == pytest.approx(mean_cos, abs=4 * np.std(np.cos(d)) / math.sqrt(4000))
    assert abs(np.mean(d)) < 4 * np.std(d) / math.sqrt(4000)
    long = realise_sea(2.0, 8.0, 50, direction=mu0, seed=5)
    np.testing.assert_array_equal(long["direction"], mu0)


def test_a_sea_is_its_seed():
    a = realise_sea(2.0, 8.0, 30, seed=1, spreading=2.0)
    b = realise_sea(2.0, 8.0, 30, seed=1, spreading=2.0)
    c = realise_sea(2.0, 8.0, 30, seed=2, spreading=2.0)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])
    assert not np.array_equal(a["phase"], c["phase"])


def test_pierson_moskowitz_is_the_ittc_modified_spectrum_of_mss():
    """MSS waveSpectrum.m's ITTC-modified Pierson-Moskowitz spectrum for (H_s, T_0):
    S = A w^-5 exp(-B w^-4), A = 487 H_s^2 / T_0^4, B = 1949 / T_0^4 (Fossen 2021, §10.2.1), whose
    peak, at w_0 = 2 pi / T_0, is 5/16 e^(-5/4) H_s^2 / w_0 (7.12 m^2 s for MSS wavedemo's H_s = 10 m,
    T_0 = 5 s)."""
    hs, t0 = 10.0, 5.0
    w = np.linspace(1.0, 3.0, 200)  # (the rounded constants, where the spectrum is not negligible)
    mss = 487.0 * hs**2 / t0**4 * w**-5 * np.exp(-1949.0 / t0**4 * w**-4)
    np.testing.assert_allclose(spectrum(w, hs, t0, PIERSON_MOSKOWITZ), mss, rtol=2e-3)
    w0 = 2 * math.pi / t0
    assert spectrum(np.array([w0]), hs, t0, PIERSON_MOSKOWITZ)[0] == pytest.approx(7.124, abs=1e-3)


def test_surface_elevation_of_a_track_is_the_kernels():
    from auvguide.core.environment.waves import surface_elevation

    env, state = sea(significant_height_m=2.0, peak_period_s=7.0, components=30, spreading=1.0)
    t, n, e = np.linspace(0, 50, 11), np.linspace(-5, 40, 11), np.linspace(3, -8, 11)
    kernel = [sample(env, state, (a, b, 4.0), c)[1] for a, b, c in zip(n, e, t)]
    np.testing.assert_allclose(surface_elevation(env, t, n, e), kernel, atol=1e-12)
