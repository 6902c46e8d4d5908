"""Strapdown IMU: gyro and accelerometer triads in {b} (docs/model.md §10.1).

Per axis, for the true angular rate omega and specific force f_b,

    omega_m = (1 + s_g) omega + b_g + n_g,        f_m = (1 + s_a) f_b + b_a + n_a,
    f_b = nu_dot[0:3] + omega x v - R^T [0, 0, g]

where, from the second output on, omega and f_b are the means over the step that ends at the
output (an integrating IMU's delta-angle and delta-velocity over the step, divided by it,
coning and sculling compensated), taken from the true states at the step's two ends
(``step_means``): the rotation R_prev^T R = Exp(omega h) and the velocity change
v_n - v_n,prev = R_prev G1(omega) f_b + [0, 0, g] h with G1(omega) = int_0^h Exp(omega s) ds,
the held rate and specific force that carry the first state to the second; the first output
is of the instantaneous omega and f_b (with nu_dot).

s: a scale-factor error drawn once per run, N(0, sigma_s^2); b: a first-order Gauss-Markov
bias about zero with stationary standard deviation sigma_b (the datasheet's bias
instability) and correlation time tau_b, started from its stationary distribution and
advanced exactly over each output interval h,

    b+ = exp(-h / tau_b) b + sigma_b sqrt(1 - exp(-2 h / tau_b)) w,     w ~ N(0, 1);

n: white noise of noise density N (the datasheet's angle / velocity random walk). The IMU
runs at an integer multiple m of the loop rate and outputs, once per loop step h = dt, the
mean of its m samples over the step (the true value is held over the step, as the plant
holds its input), so that

    std(n) = N sqrt(rate / m) = N / sqrt(h),

and the Allan deviation of the output is N / sqrt(tau) for tau >= h (N at tau = 1 s),
whatever m. Sources: Fossen 2021, §14.2 (the IMU model); IEEE Std 952 (Allan variance).
"""

import numpy as np

from ..jit import kernel
from .timing import samples_per_step

ImuSettings = np.dtype(
    [
        ("rate_hz", "f8"),
        ("samples_per_step", "i8"),
        ("gyro_noise_density", "f8"),
        ("gyro_bias_sigma", "f8"),
        ("gyro_bias_tau", "f8"),
        ("gyro_scale_sigma", "f8"),
        ("accel_noise_density", "f8"),
        ("accel_bias_sigma", "f8"),
        ("accel_bias_tau", "f8"),
        ("accel_scale_sigma", "f8"),
    ]
)
"""rate_hz: sample rate; samples_per_step: samples averaged per loop step (rate dt);
gyro: noise density (rad/s/sqrt(Hz)), bias instability (rad/s), bias correlation time (s),
scale-factor error std (-); accel: the same in m/s^2/sqrt(Hz), m/s^2, s, -."""

ImuState = np.dtype(
    [
        ("gyro_bias", "f8", (3,)),
        ("accel_bias", "f8", (3,)),
        ("gyro_scale", "f8", (3,)),
        ("accel_scale", "f8", (3,)),
    ]
)
"""The run's biases (rad/s, m/s^2) and scale-factor errors (-), drawn at the first sample."""

ImuMeasurement = np.dtype([("gyro", "f8", (3,)), ("accel", "f8", (3,)), ("valid", "?")])
"""Measured angular rate (rad/s) and specific force (m/s^2) in {b}, valid at every step."""


def make_imu(
    rate_hz,
    dt,
    gyro_noise_density,
    gyro_bias_sigma,
    gyro_bias_tau,
    gyro_scale_sigma,
    accel_noise_density,
    accel_bias_sigma,
    accel_bias_tau,
    accel_scale_sigma,
):
    """An ImuSettings record (SI units) for loop step dt.

    Parameters
    ----------
    rate_hz : float
        IMU sample rate; an integer multiple of the loop rate 1/dt.
    dt : float
        Loop step (s).
    gyro_noise_density, accel_noise_density : float
        White-noise densities, rad/s/sqrt(Hz) and m/s^2/sqrt(Hz).
    gyro_bias_sigma, accel_bias_sigma : float
        Bias instability (stationary std of the Gauss-Markov bias), rad/s and m/s^2.
    gyro_bias_tau, accel_bias_tau : float
        Bias correlation times (s), positive (inf: a constant turn-on bias).
    gyro_scale_sigma, accel_scale_sigma : float
        Scale-factor error std (dimensionless).

    Raises
    ------
    ValueError
        If the rate is not an integer multiple of the loop rate, or a value is negative.
    """
    m = samples_per_step("imu.rate_hz", rate_hz, dt)
    values = dict(
        gyro_noise_density=gyro_noise_density,
        gyro_bias_sigma=gyro_bias_sigma,
        gyro_scale_sigma=gyro_scale_sigma,
        accel_noise_density=accel_noise_density,
        accel_bias_sigma=accel_bias_sigma,
        accel_scale_sigma=accel_scale_sigma,
    )
    for name, value in values.items():
        if not value >= 0.0:
            raise ValueError(f"imu.{name} must not be negative, got {value}")
    for name, value in (("gyro_bias_tau", gyro_bias_tau), ("accel_bias_tau", accel_bias_tau)):
        if not value > 0.0:
            raise ValueError(f"imu.{name} must be positive (s), got {value}")
    rec = np.zeros(1, ImuSettings).view(np.recarray)[0]
    rec.rate_hz, rec.samples_per_step = rate_hz, m
    rec.gyro_bias_tau, rec.accel_bias_tau = gyro_bias_tau, accel_bias_tau
    for name, value in values.items():
        rec[name] = value
    return rec


@kernel(inline="always")
def gauss_markov_coefficients(sigma, tau, h):
    """(exp(-h / tau), sigma sqrt(1 - exp(-2 h / tau))): the exact step of a Gauss-Markov process."""
    phi = np.exp(-h / tau)
    return phi, sigma * np.sqrt(max(1.0 - phi * phi, 0.0))


@kernel(inline="always")
def imu_start(s, st, rng):
    """Draw the run's biases (stationary distribution) and scale-factor errors."""
    for i in range(3):
        st.gyro_bias[i] = s.gyro_bias_sigma * rng.standard_normal()
        st.accel_bias[i] = s.accel_bias_sigma * rng.standard_normal()
        st.gyro_scale[i] = s.gyro_scale_sigma * rng.standard_normal()
        st.accel_scale[i] = s.accel_scale_sigma * rng.standard_normal()


@kernel(inline="always")
def specific_force(x, nu_dot, rot, g):
    """f_b = nu_dot[0:3] + omega x v - R^T [0, 0, g] (the accelerometer's input at CO), as a tuple."""
    u, v, w, p, q, r = x[6], x[7], x[8], x[9], x[10], x[11]
    return (
        nu_dot[0] + q * w - r * v - rot[2, 0] * g,
        nu_dot[1] + r * u - p * w - rot[2, 1] * g,
        nu_dot[2] + p * v - q * u - rot[2, 2] * g,
    )


@kernel(inline="always")
def log_rotation_of(rot_a, rot_b, m3, out):
    """out = Log(rot_a^T rot_b) (3, the rotation vector); m3 scratch 3x3."""
    for i in range(3):
        for j in range(3):
            m3[i, j] = rot_a[0, i] * rot_b[0, j] + rot_a[1, i] * rot_b[1, j] + rot_a[2, i] * rot_b[2, j]
    s0 = 0.5 * (m3[2, 1] - m3[1, 2])
    s1 = 0.5 * (m3[0, 2] - m3[2, 0])
    s2 = 0.5 * (m3[1, 0] - m3[0, 1])
    sin_a = np.sqrt(s0 * s0 + s1 * s1 + s2 * s2)
    cos_a = 0.5 * (m3[0, 0] + m3[1, 1] + m3[2, 2] - 1.0)
    angle = np.arctan2(sin_a, cos_a)
    scale = angle / sin_a if sin_a > 1e-12 else 1.0 + angle * angle / 6.0
    out[0], out[1], out[2] = scale * s0, scale * s1, scale * s2


@kernel(inline="always")
def step_means(x_prev, x, rot_prev, rot, g, h, m3, w, a):
    """The mean body rate w and specific force a (3 each, out) over a step of length h between
    the true states x_prev and x (rotations rot_prev, rot; m3 scratch 3x3):

        w h = theta = Log(R_prev^T R),
        a = J_l(theta)^-1 R_prev^T (v_n - v_n,prev - [0, 0, g] h) / h,
        J_l^-1 b = b - theta x b / 2 + c theta x (theta x b),
        c = 1 / |theta|^2 - (1 + cos |theta|) / (2 |theta| sin |theta|)

    (G1 = h J_l(theta), J_l the left Jacobian of SO(3); c by its series below 0.02 rad). A
    strapdown mechanisation holding w and a over the step (``ins_ekf.propagate``) lands
    exactly on the true attitude and velocity at the step's end."""
    log_rotation_of(rot_prev, rot, m3, w)
    t0, t1, t2 = w[0], w[1], w[2]
    t2n = t0 * t0 + t1 * t1 + t2 * t2
    if t2n < 4e-4:
        c = 1.0 / 12.0 + t2n / 720.0 + t2n * t2n / 30240.0
    else:
        th = np.sqrt(t2n)
        c = 1.0 / t2n - (1.0 + np.cos(th)) / (2.0 * th * np.sin(th))
    dv0, dv1, dv2 = 0.0, 0.0, -g * h
    for i in range(3):
        dv0 += rot[0, i] * x[6 + i] - rot_prev[0, i] * x_prev[6 + i]
        dv1 += rot[1, i] * x[6 + i] - rot_prev[1, i] * x_prev[6 + i]
        dv2 += rot[2, i] * x[6 + i] - rot_prev[2, i] * x_prev[6 + i]
    b0 = (rot_prev[0, 0] * dv0 + rot_prev[1, 0] * dv1 + rot_prev[2, 0] * dv2) / h
    b1 = (rot_prev[0, 1] * dv0 + rot_prev[1, 1] * dv1 + rot_prev[2, 1] * dv2) / h
    b2 = (rot_prev[0, 2] * dv0 + rot_prev[1, 2] * dv1 + rot_prev[2, 2] * dv2) / h
    c0, c1, c2 = t1 * b2 - t2 * b1, t2 * b0 - t0 * b2, t0 * b1 - t1 * b0  # theta x b
    d0, d1, d2 = t1 * c2 - t2 * c1, t2 * c0 - t0 * c2, t0 * c1 - t1 * c0  # theta x (theta x b)
    a[0], a[1], a[2] = b0 - 0.5 * c0 + c * d0, b1 - 0.5 * c1 + c * d1, b2 - 0.5 * c2 + c * d2
    for i in range(3):
        w[i] /= h


@kernel(inline="always")
def imu_sample(s, st, rng, w, f, dt, out):
    """The biases advance over the step, then one output (the mean of the step's samples) of
    the true rate w and specific force f (3 each: the step's means, ``step_means``) into out
    (ImuMeasurement); st then holds the biases of this output."""
    phi_g, std_g = gauss_markov_coefficients(s.gyro_bias_sigma, s.gyro_bias_tau, dt)
    phi_a, std_a = gauss_markov_coefficients(s.accel_bias_sigma, s.accel_bias_tau, dt)
    for i in range(3):
        st.gyro_bias[i] = phi_g * st.gyro_bias[i] + std_g * rng.standard_normal()
        st.accel_bias[i] = phi_a * st.accel_bias[i] + std_a * rng.standard_normal()
    sg = s.gyro_noise_density / np.sqrt(dt)
    sa = s.accel_noise_density / np.sqrt(dt)
    for i in range(3):
        out.gyro[i] = (1.0 + st.gyro_scale[i]) * w[i] + st.gyro_bias[i] + sg * rng.standard_normal()
        out.accel[i] = (1.0 + st.accel_scale[i]) * f[i] + st.accel_bias[i] + sa * rng.standard_normal()
    out.valid = True
