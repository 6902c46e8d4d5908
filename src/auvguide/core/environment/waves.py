"""Linear (Airy) waves from a spectrum, realised as a sum of components (docs/ocean.md).

Spectra, in angular frequency w (rad/s), for significant height H_s and peak frequency
w_p = 2 pi / T_p (DNV-RP-C205 §3.5.5):

    S_PM(w) = 5/16 H_s^2 w_p^4 w^-5 exp(-5/4 (w_p / w)^4)                        (Pierson-Moskowitz)
    S_J(w)  = (1 - 0.287 ln gamma) S_PM(w) gamma^exp(-(w - w_p)^2 / (2 sigma^2 w_p^2))   (JONSWAP)

sigma = 0.07 for w <= w_p, 0.09 above; (1 - 0.287 ln gamma) keeps m_0 = H_s^2 / 16 (within about
1 % for 1 <= gamma <= 7). Directional spreading about the mean direction mu_0 (the direction
the waves travel toward, from north toward east):

    D(mu) = Gamma(s + 1) / (sqrt(pi) Gamma(s + 1/2)) cos^(2s)(mu - mu_0),  |mu - mu_0| <= pi/2

(s = 0: long-crested, every component along mu_0). The sea is N components, one per equal
frequency bin of [w_lo, w_hi], at a seeded random frequency within its bin, a direction drawn
from D, a seeded random phase and amplitude a_i = sqrt(2 S(w_i) dw); each has the wave number
of the exact dispersion relation w^2 = g k tanh(k d) (Newton's method; d = inf: k = w^2 / g).

Kinematics of component i at (x_n, x_e) and depth z (down), theta = k (x_n cos mu + x_e sin mu)
- w t + phi:

    eta = a cos theta,   u_h = a w F_h(z) cos theta (along mu),   u_down = -a w F_v(z) sin theta,
    F_h = cosh(k (d - z)) / sinh(k d),   F_v = sinh(k (d - z)) / sinh(k d)   (-> e^(-k z) deep),

written with E = e^(-k z) and e_2 = e^(-2 k d) as F_h = (E + e_2 / E) / (1 - e_2),
F_v = (E - e_2 / E) / (1 - e_2) (e_2 = 0 in deep water). Above the still-water level the
kinematics of z = 0 are held; below the seabed those of z = d.
"""

import math

import numpy as np

from ..jit import kernel

GRAVITY = 9.81  # m/s^2
MAX_WAVES = 512  # components of one sea
JONSWAP = 1
PIERSON_MOSKOWITZ = 2


def spectrum(w, significant_height, peak_period, kind=JONSWAP, gamma=3.3):
    """S(w) (m^2 s / rad) of the Pierson-Moskowitz or JONSWAP spectrum (module docstring).

    Parameters
    ----------
    w : numpy.ndarray
        Angular frequencies, rad/s (> 0).
    significant_height, peak_period : float
        H_s (m) and T_p (s).
    kind : int
        JONSWAP or PIERSON_MOSKOWITZ.
    gamma : float
        JONSWAP's peak enhancement factor (1: Pierson-Moskowitz).
    """
    w = np.asarray(w, dtype=float)
    wp = 2.0 * np.pi / peak_period
    s = 5.0 / 16.0 * significant_height**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (wp / w) ** 4)
    if kind == JONSWAP:
        sigma = np.where(w <= wp, 0.07, 0.09)
        s = s * (1.0 - 0.287 * np.log(gamma)) * gamma ** np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return s


def wave_number(w, depth=math.inf):
    """k (rad/m) of w^2 = g k tanh(k d), by Newton's method from the deep-water k = w^2 / g."""
    w = np.asarray(w, dtype=float)
    k = w**2 / GRAVITY
    if math.isinf(depth):
        return k
    k = np.maximum(k, w / np.sqrt(GRAVITY * depth))  # above the root: Newton converges monotonically
    for _ in range(50):
        th = np.tanh(k * depth)
        f = GRAVITY * k * th - w**2
        df = GRAVITY * (th + k * depth * (1.0 - th**2))
        step = f / df
        k = k - step
        if np.all(np.abs(step) <= 1e-15 * k):
            break
    return k


def spreading_density(mu, s):
    """D(mu) of the cos^(2s) spreading about 0 (rad^-1), zero beyond +-pi/2."""
    c = math.gamma(s + 1.0) / (math.sqrt(math.pi) * math.gamma(s + 0.5))
    mu = np.asarray(mu, dtype=float)
    return np.where(np.abs(mu) <= np.pi / 2, c * np.cos(np.clip(mu, -np.pi / 2, np.pi / 2)) ** (2.0 * s), 0.0)


def realise_sea(
    significant_height,
    peak_period,
    n,
    kind=JONSWAP,
    gamma=3.3,
    direction=0.0,
    spreading=0.0,
    depth=math.inf,
    seed=0,
    band=(0.5, 3.0),
):
    """The components of one sea: dict of arrays amplitude (m), omega (rad/s), k (rad/m),
    direction (rad), phase (rad), e2 (e^(-2 k d)).

    Parameters
    ----------
    significant_height, peak_period : float
        H_s (m), T_p (s).
    n : int
        Number of components (1 .. MAX_WAVES).
    kind, gamma : int, float
        The spectrum (``spectrum``).
    direction : float
        Mean direction the waves travel toward, rad from north toward east.
    spreading : float
        s of the cos^(2s) spreading; 0 for a long-crested sea.
    depth : float
        Water depth d (m); inf for deep water.
    seed : int
        Seed of the frequencies within their bins, the directions and the phases.
    band : tuple of float
        [w_lo, w_hi] as multiples of w_p.
    """
    rng = np.random.default_rng(seed)
    wp = 2.0 * np.pi / peak_period
    lo, hi = band[0] * wp, band[1] * wp
    dw = (hi - lo) / n
    omega = lo + (np.arange(n) + rng.uniform(size=n)) * dw
    amplitude = np.sqrt(2.0 * spectrum(omega, significant_height, peak_period, kind, gamma) * dw)
    if spreading > 0.0:
        grid = np.linspace(-np.pi / 2, np.pi / 2, 4001)
        cdf = np.cumsum(spreading_density(grid, spreading))
        cdf = (cdf - cdf[0]) / (cdf[-1] - cdf[0])
        mu = direction + np.interp(rng.uniform(size=n), cdf, grid)
    else:
        mu = np.full(n, float(direction))
    phase = rng.uniform(0.0, 2.0 * np.pi, size=n)
    k = wave_number(omega, depth)
    e2 = np.zeros(n) if math.isinf(depth) else np.exp(-2.0 * k * depth)
    return {"amplitude": amplitude, "omega": omega, "k": k, "direction": mu, "phase": phase, "e2": e2}


@kernel(inline="always")
def add_waves(env, pn, pe, pd, t, out):
    """out (5, 3) += the wave particle velocity at (pn, pe, pd) and time t, its time derivative
    and gradient (module docstring); returns the surface elevation eta (m, up) above (pn, pe)."""
    z = min(max(pd, 0.0), env.wave_depth)
    at_surface = pd < 0.0
    below_bed = pd > env.wave_depth
    eta = 0.0
    for i in range(env.n_waves):
        a, w, k = env.wave_amplitude[i], env.wave_omega[i], env.wave_k[i]
        cx, sx = env.wave_cos[i], env.wave_sin[i]
        th = k * (cx * pn + sx * pe) - w * t + env.wave_phase[i]
        c, s = np.cos(th), np.sin(th)
        eta += a * c
        big_e = np.exp(-k * z)
        e2 = env.wave_e2[i] / big_e
        scale = a * w * env.wave_inv[i]
        fh = scale * (big_e + e2)
        fv = scale * (big_e - e2)
        uh = fh * c
        out[0, 0] += uh * cx
        out[0, 1] += uh * sx
        out[0, 2] -= fv * s
        uht = fh * s * w  # d/dt, d theta / dt = -w
        out[1, 0] += uht * cx
        out[1, 1] += uht * sx
        out[1, 2] += fv * c * w
        hk = -fh * s * k  # d u_h / d theta * k
        vk = -fv * c * k  # d u_down / d theta * k
        out[2, 0] += hk * cx * cx
        out[2, 1] += hk * cx * sx
        out[3, 0] += hk * sx * cx
        out[3, 1] += hk * sx * sx
        out[4, 0] += vk * cx
        out[4, 1] += vk * sx
        if not (at_surface or below_bed):
            out[2, 2] -= k * fv * c * cx  # d F_h / dz = -k F_v
            out[3, 2] -= k * fv * c * sx
            out[4, 2] += k * fh * s  # d F_v / dz = -k F_h
    return eta


def surface_elevation(env, t, north, east):
    """eta (m, up) of the sea of an OceanSettings record at times t (s) and horizontal positions
    north, east (m; arrays of one shape): the elevation above a recorded track, the same sum the
    kernel evaluates (``add_waves``), here in numpy."""
    t, north, east = (np.asarray(a, dtype=float)[..., None] for a in (t, north, east))
    n = int(env.n_waves)
    theta = (
        env.wave_k[:n] * (env.wave_cos[:n] * north + env.wave_sin[:n] * east)
        - env.wave_omega[:n] * t
        + env.wave_phase[:n]
    )
    return np.sum(env.wave_amplitude[:n] * np.cos(theta), axis=-1)
