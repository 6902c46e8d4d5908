"""Aided INS: an error-state (indirect, feedback) Kalman filter on a strapdown mechanisation
(docs/model.md §10.6; Fossen 2021, ch. 14; the error model of MSS ``INS/functions/ins_mekf.m``).

Calling shape:

    estimator_init(f, fstate, x0_hat)
    estimator_step(f, fstate, meas, t, dt, x_hat)

f: FilterSettings (``make_filter``); fstate: FilterState (``make_filter_state``); x0_hat (12):
the initial estimate [eta, nu] in the loop's layout; meas: the sensor stage's Measurements of
this step (``core/sensors/suite.py``); t: time (s) of the step, dt: the loop step (s), the IMU's
output interval; x_hat (12) out: the estimate of the state at t, [x, y, z, phi, theta, psi,
u, v, w, p, q, r] (psi continuous, unwrapped like the plant's).

Nominal state: position p and velocity v in {n} (flat-earth NED, a non-rotating frame: earth
rate, transport rate and the variation of gravity are neglected, as in the plant), the
rotation R from {b} to {n}, accelerometer and gyro biases b_a, b_g, the heading sensor's
constant bias b_psi, the gyros' scale-factor errors s_g and the accelerometers' s_a, and the
water current c in {n} (for a DVL's water track). Error state (25):
dx = [dp, dv, dtheta, db_a, db_g, db_psi, ds_g, ds_a, dc] with p = p_hat + dp, c = c_hat + dc,
v = v_hat + dv, R = R_hat Exp(dtheta) (attitude error in {b}), b = b_hat + db,
s = s_hat + ds. (The accelerometers' scale-factor errors are states, not lumped into their
bias: s_a f_b changes with the attitude and the acceleration far faster than the bias, and a
filter that took it for a slow bias was over-confident of its attitude, NEES about 10 per
degree of freedom, with a tactical IMU whose bias is ten times smaller than s_a g.)

Each step: (1) the mechanisation over [t - dt, t] with the IMU output at t (bias corrected:
the IMU's means over that step, ``core/sensors/imu.py``), integrated exactly for that constant
rate and specific force;
the covariance P+ = Phi P Phi^T + Q_d at the steps with an aid, and at least every
covariance_every steps (the error dynamics summed in between); (2) the aiding measurements of this step as sequential
scalar updates (depth, heading, DVL, GNSS, then the USBL fix at its time of validity);
(3) the correction injected into the nominal state and dx reset; (4) x_hat written.
"""

import numpy as np

from ..dynamics.kinematics import wrap_angle
from ..jit import kernel

N = 25  # error states
HISTORY = 1024  # past position estimates kept for latent fixes (loop steps)
P, V, TH, BA, BG, BH, SG, SA, C = 0, 3, 6, 9, 12, 15, 16, 19, 22  # offsets of the error-state blocks (BH:
#                the heading bias, SG, SA: the gyros' and accelerometers' scale-factor errors, C: the current)
AIDS = ("depth", "heading", "dvl", "gnss", "usbl", "dvl_water")  # order of the NIS entries
DEPTH, HEADING, DVL, GNSS, USBL, WATER = range(6)  # (use: the first five; the DVL's covers its water track)

FilterSettings = np.dtype(
    [
        ("gravity", "f8"),
        ("gyro_noise_density", "f8"),
        ("gyro_bias_sigma", "f8"),
        ("gyro_bias_tau", "f8"),
        ("accel_noise_density", "f8"),
        ("accel_bias_sigma", "f8"),
        ("accel_bias_tau", "f8"),
        ("dvl_noise_fraction", "f8"),
        ("dvl_noise_floor", "f8"),
        ("dvl_water_noise_fraction", "f8"),
        ("dvl_water_noise_floor", "f8"),
        ("current_sigma", "f8"),
        ("current_walk", "f8"),
        ("depth_noise", "f8"),
        ("heading_noise", "f8"),
        ("heading_bias_sigma", "f8"),
        ("gyro_scale_sigma", "f8"),
        ("accel_scale_sigma", "f8"),
        ("usbl_transceiver", "f8", (3,)),
        ("usbl_range_fraction", "f8"),
        ("usbl_noise_floor", "f8"),
        ("usbl_gate", "f8"),
        ("gnss_noise", "f8"),
        ("p0_sigma", "f8", (3,)),
        ("v0_sigma", "f8", (3,)),
        ("att0_sigma", "f8", (3,)),
        ("use", "u1", (5,)),
        ("covariance_every", "i8"),
    ]
)
"""The filter's model of the sensors (SI; the same quantities as the sensor records), the USBL
outlier gate (a NIS threshold, 0: none), the initial standard deviations of the position (m,
NED), velocity (m/s, NED) and attitude error (rad, about {b}), which aids are used (1/0 in
the order of AIDS), and the most steps between covariance steps (P also steps at every step
with an aid)."""

FilterState = np.dtype(
    [
        ("p", "f8", (3,)),
        ("v", "f8", (3,)),
        ("rot", "f8", (3, 3)),
        ("ba", "f8", (3,)),
        ("bg", "f8", (3,)),
        ("bh", "f8"),
        ("sg", "f8", (3,)),
        ("sa", "f8", (3,)),
        ("c", "f8", (3,)),
        ("P", "f8", (N, N)),
        ("phi", "f8", (N, N)),
        ("work", "f8", (N, N)),
        ("dx", "f8", (N,)),
        ("h", "f8", (N,)),
        ("ph", "f8", (N,)),
        ("m3", "f8", (3, 3)),
        ("e3", "f8", (3, 3)),
        ("gyro_prev", "f8", (3,)),
        ("has_imu", "?"),
        ("psi", "f8"),
        ("correction", "f8", (3,)),
        ("history", "f8", (HISTORY, 3)),
        ("history_head", "i8"),
        ("history_count", "i8"),
        ("nis", "f8", (6,)),
        ("nis_dof", "i8", (6,)),
        ("rejected", "i8"),
        ("phi_cols", "i8", (N, 16)),
        ("phi_count", "i8", (N,)),
        ("rates", "f8", (N, N)),
        ("covariance_time", "f8"),
        ("covariance_steps", "i8"),
        ("covariance_fresh", "?"),
    ]
)
"""Nominal state (p, v in {n}; R; IMU biases; heading bias; gyro and accelerometer scale factors), covariance P,
scratch (Phi, Phi P, dx, a measurement row h and P h^T, 3x3 matrices, the columns where each row of
Phi can be non-zero), the sum A of F h and the time and steps since the covariance last stepped,
whether P is current at this step, the previous IMU output, the output yaw (continuous), the sum of
the position corrections injected so far and the past position estimates less that sum (a ring, for
latent fixes), and this step's NIS per aid (with its degrees of freedom, 0: no update; a gated USBL
fix has none) and the count of gated USBL fixes."""


def make_filter(
    suite,
    p0_sigma,
    v0_sigma,
    att0_sigma,
    usbl_gate=16.27,
    use=(True,) * 5,
    covariance_period=0.1,
    current_sigma=0.5,
    current_walk=1e-3,
):
    """FilterSettings matching a sensor suite (the filter models the datasheet values).

    Parameters
    ----------
    suite : numpy.record
        The SuiteSettings the measurements come from.
    p0_sigma, v0_sigma, att0_sigma : sequence of 3 float
        Initial error std: position (m, NED), velocity (m/s, NED), roll, pitch, yaw (rad).
    usbl_gate : float
        NIS above which a USBL fix is rejected as an outlier (default: the chi-square 99.9 %
        point for 3 degrees of freedom); 0: no gate.
    use : sequence of 5 bool
        Which of the aids (depth, heading, dvl, gnss, usbl) the filter uses.
    covariance_period : float
        Longest time (s) between covariance steps (at least one loop step); P steps at every
        step with an aid regardless. The nominal state steps at every IMU output.
    current_sigma : float
        Initial std of each component of the water current (m/s), a random walk of
        current_walk (m/s/sqrt(s)); both are 0 (the current is not estimated) unless the DVL
        water-tracks.
    current_walk : float
        See current_sigma.

    Raises
    ------
    ValueError
        If an initial std is negative, or the USBL latency exceeds the filter's history.

    Notes
    -----
    The heading sensor's bias is a state (a random constant of std heading.bias_sigma: not
    observable from the heading alone, so its variance bounds the yaw's). The gyros' and the
    accelerometers' scale-factor errors are states (random constants). The depth offset is not
    modelled.
    """
    for name, values in (("p0_sigma", p0_sigma), ("v0_sigma", v0_sigma), ("att0_sigma", att0_sigma)):
        if np.shape(values) != (3,) or not np.all(np.asarray(values, float) >= 0.0):
            raise ValueError(f"{name} must be 3 values, none negative, got {values}")
    if suite.usbl.latency_steps >= HISTORY:
        raise ValueError(
            f"usbl.latency: {suite.usbl.latency:g} s is more than the filter's history of "
            f"{HISTORY - 1} steps ({(HISTORY - 1) * suite.dt:g} s)"
        )
    imu = suite.imu
    rec = np.zeros(1, FilterSettings).view(np.recarray)[0]
    rec.gravity = suite.gravity
    for name in ("gyro_noise_density", "gyro_bias_sigma", "gyro_bias_tau", "accel_noise_density", "accel_bias_tau"):
        rec[name] = imu[name]
    rec.accel_bias_sigma = imu.accel_bias_sigma
    rec.accel_scale_sigma = imu.accel_scale_sigma
    rec.dvl_noise_fraction, rec.dvl_noise_floor = suite.dvl.noise_fraction, suite.dvl.noise_floor
    rec.dvl_water_noise_fraction = suite.dvl.water_noise_fraction
    rec.dvl_water_noise_floor = suite.dvl.water_noise_floor
    water = bool(suite.dvl.water_track) and suite.dvl.period_steps > 0
    rec.current_sigma, rec.current_walk = (current_sigma, current_walk) if water else (0.0, 0.0)
    rec.depth_noise = suite.depth.noise_fraction * suite.depth.full_scale
    rec.heading_noise, rec.heading_bias_sigma = suite.heading.noise, suite.heading.bias_sigma
    rec.gyro_scale_sigma = imu.gyro_scale_sigma
    rec.usbl_transceiver = suite.usbl.transceiver
    rec.usbl_range_fraction, rec.usbl_noise_floor = suite.usbl.range_fraction, suite.usbl.noise_floor
    rec.usbl_gate, rec.gnss_noise = usbl_gate, suite.gnss.noise
    rec.p0_sigma, rec.v0_sigma, rec.att0_sigma = p0_sigma, v0_sigma, att0_sigma
    rec.use = [1 if u else 0 for u in use]
    rec.covariance_every = max(1, int(round(covariance_period / suite.dt)))
    return rec


def make_filter_state():
    """A zeroed FilterState record."""
    return np.zeros(1, FilterState).view(np.recarray)[0]


# ---------------------------------------------------------------- rotations


@kernel(inline="always")
def exp_coefficients(theta):
    """(sin t / t, (1 - cos t) / t^2, (t - sin t) / t^3, (cos t - 1 + t^2 / 2) / t^4) at t = theta
    (series below 0.02, where the closed forms lose digits)."""
    t2 = theta * theta
    if theta < 0.02:
        t4 = t2 * t2
        t6 = t4 * t2
        return (
            1.0 - t2 / 6.0 + t4 / 120.0 - t6 / 5040.0,
            0.5 - t2 / 24.0 + t4 / 720.0 - t6 / 40320.0,
            1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0 - t6 / 362880.0,
            1.0 / 24.0 - t2 / 720.0 + t4 / 40320.0 - t6 / 3628800.0,
        )
    s, c = np.sin(theta), np.cos(theta)
    return s / theta, (1.0 - c) / t2, (theta - s) / (t2 * theta), (c - 1.0 + 0.5 * t2) / (t2 * t2)


@kernel(inline="always")
def series_into(w0, w1, w2, c0, c1, c2, out):
    """out = c0 I + c1 S(w) + c2 S(w)^2."""
    s00, s11, s22 = -(w1 * w1 + w2 * w2), -(w0 * w0 + w2 * w2), -(w0 * w0 + w1 * w1)
    out[0, 0] = c0 + c2 * s00
    out[1, 1] = c0 + c2 * s11
    out[2, 2] = c0 + c2 * s22
    out[0, 1] = -c1 * w2 + c2 * w0 * w1
    out[1, 0] = c1 * w2 + c2 * w0 * w1
    out[0, 2] = c1 * w1 + c2 * w0 * w2
    out[2, 0] = -c1 * w1 + c2 * w0 * w2
    out[1, 2] = -c1 * w0 + c2 * w1 * w2
    out[2, 1] = c1 * w0 + c2 * w1 * w2


@kernel(inline="always")
def right_multiply_exp(rot, w0, w1, w2, e3, m3):
    """rot <- rot Exp(w) (Rodrigues); e3, m3 scratch 3x3."""
    theta = np.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    a, b, _, _ = exp_coefficients(theta)
    series_into(w0, w1, w2, 1.0, a, b, e3)
    for i in range(3):
        for j in range(3):
            m3[i, j] = rot[i, 0] * e3[0, j] + rot[i, 1] * e3[1, j] + rot[i, 2] * e3[2, j]
    for i in range(3):
        for j in range(3):
            rot[i, j] = m3[i, j]


@kernel(inline="always")
def euler_to_rotation(phi, theta, psi, rot):
    """R(Theta) = Rz(psi) Ry(theta) Rx(phi) (Fossen 2021, eq. 2.18)."""
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    rot[0, 0] = cp * ct
    rot[0, 1] = -sp * cf + cp * st * sf
    rot[0, 2] = sp * sf + cp * cf * st
    rot[1, 0] = sp * ct
    rot[1, 1] = cp * cf + sf * st * sp
    rot[1, 2] = -cp * sf + st * sp * cf
    rot[2, 0] = -st
    rot[2, 1] = ct * sf
    rot[2, 2] = ct * cf


# ---------------------------------------------------------------- init, output


@kernel(inline="always")
def _add_column(fstate, i, j):
    fstate.phi_cols[i, fstate.phi_count[i]] = j
    fstate.phi_count[i] += 1


@kernel(inline="always")
def _phi_pattern(fstate):
    """The columns where row i of Phi may be non-zero (``propagate``): p: p_i, v_i, th, b_a;
    v: v_i, th, b_a, b_g, s_g, s_a; th: th, b_g, s_g; b_a: b_a,i; b_g: b_g,i; b_psi: b_psi;
    s_g: s_g,i; s_a: s_a,i (p also s_a, through A^2)."""
    for i in range(N):
        fstate.phi_count[i] = 0
    for i in range(3):
        _add_column(fstate, P + i, P + i)
        _add_column(fstate, P + i, V + i)
        _add_column(fstate, V + i, V + i)
        for j in range(3):
            _add_column(fstate, P + i, TH + j)
            _add_column(fstate, P + i, BA + j)
            _add_column(fstate, V + i, TH + j)
            _add_column(fstate, V + i, BA + j)
            _add_column(fstate, V + i, BG + j)
            _add_column(fstate, TH + i, TH + j)
            _add_column(fstate, TH + i, BG + j)
            _add_column(fstate, TH + i, SG + j)
            _add_column(fstate, V + i, SG + j)
            _add_column(fstate, V + i, SA + j)
            _add_column(fstate, P + i, SA + j)
        _add_column(fstate, BA + i, BA + i)
        _add_column(fstate, BG + i, BG + i)
    _add_column(fstate, BH, BH)
    for i in range(3):
        _add_column(fstate, SG + i, SG + i)
        _add_column(fstate, SA + i, SA + i)
        _add_column(fstate, C + i, C + i)


@kernel()
def estimator_init(f, fstate, x0_hat):
    """The nominal state from x0_hat (v = R nu_1, zero biases), P = diag of the initial and
    the biases' stationary variances, no IMU output yet, an empty history."""
    euler_to_rotation(x0_hat[3], x0_hat[4], x0_hat[5], fstate.rot)
    rot = fstate.rot
    for i in range(3):
        fstate.p[i] = x0_hat[i]
        fstate.v[i] = rot[i, 0] * x0_hat[6] + rot[i, 1] * x0_hat[7] + rot[i, 2] * x0_hat[8]
        fstate.ba[i] = 0.0
        fstate.bg[i] = 0.0
        fstate.correction[i] = 0.0
        fstate.gyro_prev[i] = x0_hat[9 + i]
    for i in range(N):
        fstate.dx[i] = 0.0
        for j in range(N):
            fstate.P[i, j] = 0.0
            fstate.phi[i, j] = 0.0
            fstate.rates[i, j] = 0.0
    for i in range(3):
        fstate.P[P + i, P + i] = f.p0_sigma[i] ** 2
        fstate.P[V + i, V + i] = f.v0_sigma[i] ** 2
        fstate.P[TH + i, TH + i] = f.att0_sigma[i] ** 2
        fstate.P[BA + i, BA + i] = f.accel_bias_sigma**2
        fstate.P[BG + i, BG + i] = f.gyro_bias_sigma**2
    fstate.P[BH, BH] = f.heading_bias_sigma**2
    fstate.bh = 0.0
    for i in range(3):
        fstate.P[SG + i, SG + i] = f.gyro_scale_sigma**2
        fstate.sg[i] = 0.0
        fstate.P[SA + i, SA + i] = f.accel_scale_sigma**2
        fstate.sa[i] = 0.0
        fstate.P[C + i, C + i] = f.current_sigma**2
        fstate.c[i] = 0.0
    _phi_pattern(fstate)
    fstate.covariance_time = 0.0
    fstate.covariance_steps = 0
    fstate.covariance_fresh = True
    fstate.has_imu = False
    fstate.psi = x0_hat[5]
    fstate.history_head = 0
    fstate.history_count = 0
    fstate.rejected = 0


@kernel(inline="always")
def _output(fstate, x_hat):
    """x_hat = [p, Euler(R) (psi continuous), R^T v, (omega_m - b_g) (1 - s_g)]."""
    rot, v = fstate.rot, fstate.v
    for i in range(3):
        x_hat[i] = fstate.p[i]
        x_hat[6 + i] = rot[0, i] * v[0] + rot[1, i] * v[1] + rot[2, i] * v[2]
        x_hat[9 + i] = (fstate.gyro_prev[i] - fstate.bg[i]) * (1.0 - fstate.sg[i])
    x_hat[3] = np.arctan2(rot[2, 1], rot[2, 2])
    x_hat[4] = -np.arcsin(min(max(rot[2, 0], -1.0), 1.0))
    psi = fstate.psi + wrap_angle(np.arctan2(rot[1, 0], rot[0, 0]) - fstate.psi)
    fstate.psi = psi
    x_hat[5] = psi


# ---------------------------------------------------------------- propagation


@kernel(inline="always")
def propagate(f, fstate, w0, w1, w2, a0, a1, a2, h):
    """Mechanise over h with the bias-corrected rate w and specific force a (held constant):

        R+ = R Exp(w h),   v+ = v + R G1 a + g_n h,   p+ = p + v h + R G2 a + g_n h^2 / 2,
        G1 = int_0^h Exp(w s) ds,   G2 = int_0^h int_0^s Exp(w r) dr ds   (exact for constant w, a),

    the biases decay as their Gauss-Markov means; and add F h to the sum A of the error
    dynamics since the last covariance step, F the Jacobian of the error state's rate
    (Fossen 2021, ch. 14; MSS ins_mekf.m):

        F_pv = I, F_v,th = -R S(a), F_v,ba = -R, F_th,th = -S(w), F_th,bg = -I,
        F_th,sg = -diag(w), F_v,sa = -R diag(a), F_b = -I / tau.
    """
    rot, e3, m3, rates = fstate.rot, fstate.e3, fstate.m3, fstate.rates
    theta = np.sqrt(w0 * w0 + w1 * w1 + w2 * w2) * h
    ca, cb, cc, cd = exp_coefficients(theta)
    wh0, wh1, wh2 = w0 * h, w1 * h, w2 * h
    # the error dynamics at the start of the step, times h
    for i in range(3):
        rates[P + i, V + i] += h
        rates[TH + i, BG + i] -= h
        rates[TH + i, SG + i] -= h * (w0 if i == 0 else (w1 if i == 1 else w2))
        rates[BA + i, BA + i] -= h / f.accel_bias_tau
        rates[BG + i, BG + i] -= h / f.gyro_bias_tau
        rates[V + i, TH + 0] -= h * (rot[i, 1] * a2 - rot[i, 2] * a1)
        rates[V + i, TH + 1] -= h * (rot[i, 2] * a0 - rot[i, 0] * a2)
        rates[V + i, TH + 2] -= h * (rot[i, 0] * a1 - rot[i, 1] * a0)
        for j in range(3):
            rates[V + i, BA + j] -= h * rot[i, j]
        rates[V + i, SA + 0] -= h * rot[i, 0] * a0
        rates[V + i, SA + 1] -= h * rot[i, 1] * a1
        rates[V + i, SA + 2] -= h * rot[i, 2] * a2
    rates[TH + 0, TH + 1] += wh2
    rates[TH + 0, TH + 2] -= wh1
    rates[TH + 1, TH + 0] -= wh2
    rates[TH + 1, TH + 2] += wh0
    rates[TH + 2, TH + 0] += wh1
    rates[TH + 2, TH + 1] -= wh0
    fstate.covariance_time += h
    # nominal state: G1 a and G2 a (body vectors)
    series_into(wh0, wh1, wh2, h, h * cb, h * cc, e3)
    series_into(wh0, wh1, wh2, 0.5 * h * h, h * h * cc, h * h * cd, m3)
    g1a0 = e3[0, 0] * a0 + e3[0, 1] * a1 + e3[0, 2] * a2
    g1a1 = e3[1, 0] * a0 + e3[1, 1] * a1 + e3[1, 2] * a2
    g1a2 = e3[2, 0] * a0 + e3[2, 1] * a1 + e3[2, 2] * a2
    g2a0 = m3[0, 0] * a0 + m3[0, 1] * a1 + m3[0, 2] * a2
    g2a1 = m3[1, 0] * a0 + m3[1, 1] * a1 + m3[1, 2] * a2
    g2a2 = m3[2, 0] * a0 + m3[2, 1] * a1 + m3[2, 2] * a2
    decay_a, decay_g = np.exp(-h / f.accel_bias_tau), np.exp(-h / f.gyro_bias_tau)
    g = f.gravity
    for i in range(3):
        dv = rot[i, 0] * g1a0 + rot[i, 1] * g1a1 + rot[i, 2] * g1a2
        dp = rot[i, 0] * g2a0 + rot[i, 1] * g2a1 + rot[i, 2] * g2a2
        fstate.p[i] += fstate.v[i] * h + dp
        fstate.v[i] += dv
        fstate.ba[i] *= decay_a
        fstate.bg[i] *= decay_g
    fstate.p[2] += 0.5 * g * h * h
    fstate.v[2] += g * h
    right_multiply_exp(rot, wh0, wh1, wh2, e3, m3)


@kernel(inline="always")
def propagate_covariance(f, fstate):
    """P+ = Phi P Phi^T + Q_d over the time T since the last covariance step, with
    Phi = I + A + A^2 / 2 (A = the sum of F h; second order, as MSS's Taylor series of
    exp(F h)) over Phi's non-zero pattern, and

        Q_d: pp = N_a^2 T^3 / 3, pv = N_a^2 T^2 / 2, vv = N_a^2 T, th th = N_g^2 T,
             b = sigma_b^2 (1 - exp(-2 T / tau))   (each times I);

    then A = 0, T = 0."""
    big_t = fstate.covariance_time
    if big_t == 0.0:
        return
    cov, work, phi, rates = fstate.P, fstate.work, fstate.phi, fstate.rates
    cols, count = fstate.phi_cols, fstate.phi_count
    for i in range(N):
        for m in range(count[i]):
            j = cols[i, m]
            acc = 0.0
            for n in range(count[i]):
                k = cols[i, n]
                acc += rates[i, k] * rates[k, j]
            phi[i, j] = (1.0 if i == j else 0.0) + rates[i, j] + 0.5 * acc
    for i in range(N):
        for j in range(N):
            acc = 0.0
            for m in range(count[i]):
                k = cols[i, m]
                acc += phi[i, k] * cov[k, j]
            work[i, j] = acc
    for i in range(N):
        for j in range(i, N):
            acc = 0.0
            for m in range(count[j]):
                k = cols[j, m]
                acc += work[i, k] * phi[j, k]
            cov[i, j] = acc
            cov[j, i] = acc
    qa, qg = f.accel_noise_density**2, f.gyro_noise_density**2
    decay_a, decay_g = np.exp(-big_t / f.accel_bias_tau), np.exp(-big_t / f.gyro_bias_tau)
    qba = f.accel_bias_sigma**2 * (1.0 - decay_a * decay_a)
    qbg = f.gyro_bias_sigma**2 * (1.0 - decay_g * decay_g)
    for i in range(3):
        cov[P + i, P + i] += qa * big_t**3 / 3.0
        cov[P + i, V + i] += qa * big_t**2 / 2.0
        cov[V + i, P + i] += qa * big_t**2 / 2.0
        cov[V + i, V + i] += qa * big_t
        cov[TH + i, TH + i] += qg * big_t
        cov[BA + i, BA + i] += qba
        cov[BG + i, BG + i] += qbg
        cov[C + i, C + i] += f.current_walk**2 * big_t
    for i in range(N):
        for m in range(count[i]):
            rates[i, cols[i, m]] = 0.0
    fstate.covariance_time = 0.0
    fstate.covariance_steps = 0


# ---------------------------------------------------------------- updates


@kernel(inline="always")
def _clear_row(fstate):
    for i in range(N):
        fstate.h[i] = 0.0


@kernel(inline="always")
def scalar_update(fstate, innovation0, r):
    """One scalar measurement y with row h (fstate.h) and noise variance r, innovation0 =
    y - h(x_hat nominal): the innovation nu = innovation0 - h dx, s = h P h^T + r,
    dx += P h^T nu / s, P -= P h^T h P / s. Returns nu^2 / s (its NIS term)."""
    cov, h, ph = fstate.P, fstate.h, fstate.ph
    nu = innovation0
    for k in range(N):
        nu -= h[k] * fstate.dx[k]
    s = r
    for i in range(N):
        acc = 0.0
        for k in range(N):
            if h[k] != 0.0:
                acc += cov[i, k] * h[k]
        ph[i] = acc
    for k in range(N):
        s += h[k] * ph[k]
    for i in range(N):
        fstate.dx[i] += ph[i] * nu / s
    for i in range(N):
        for j in range(N):
            cov[i, j] -= ph[i] * ph[j] / s
    return nu * nu / s


@kernel(inline="always")
def _position_updates(fstate, z0, z1, z2, p0, p1, p2, var, count, lag):
    """Sequential updates of `count` (2 or 3) position components z against the estimate p of
    the position `lag` seconds ago: row h = [e_i, -lag e_i, 0, 0, 0] (the position error then,
    dp - lag dv, to first order in the lag)."""
    nis = 0.0
    for i in range(count):
        _clear_row(fstate)
        fstate.h[P + i] = 1.0
        fstate.h[V + i] = -lag
        z = z0 if i == 0 else (z1 if i == 1 else z2)
        p = p0 if i == 0 else (p1 if i == 1 else p2)
        nis += scalar_update(fstate, z - p, var)
    return nis


@kernel(inline="always")
def _lagged(cov, i, j, lag):
    """(H P H^T)_ij for the position rows H = [I, -lag I, 0, 0, 0]."""
    return cov[P + i, P + j] - lag * (cov[P + i, V + j] + cov[V + i, P + j]) + lag * lag * cov[V + i, V + j]


@kernel(inline="always")
def _usbl_nis(fstate, n0, n1, n2, var, lag):
    """nu^T S^-1 nu for the fix innovation nu (before any update of this fix),
    S = H P H^T + var I with the rows of ``_position_updates`` (Cramer's rule; the gate)."""
    cov = fstate.P
    dx = fstate.dx
    n0 = n0 - dx[P] + lag * dx[V]
    n1 = n1 - dx[P + 1] + lag * dx[V + 1]
    n2 = n2 - dx[P + 2] + lag * dx[V + 2]
    a, b, c = _lagged(cov, 0, 0, lag) + var, _lagged(cov, 0, 1, lag), _lagged(cov, 0, 2, lag)
    d, e, g = _lagged(cov, 1, 1, lag) + var, _lagged(cov, 1, 2, lag), _lagged(cov, 2, 2, lag) + var
    c00, c01, c02 = d * g - e * e, c * e - b * g, b * e - c * d
    c11, c12, c22 = a * g - c * c, b * c - a * e, a * d - b * b
    det = a * c00 + b * c01 + c * c02
    q = (
        n0 * (c00 * n0 + c01 * n1 + c02 * n2)
        + n1 * (c01 * n0 + c11 * n1 + c12 * n2)
        + n2 * (c02 * n0 + c12 * n1 + c22 * n2)
    )
    return q / det


@kernel(inline="always")
def _record_nis(fstate, kind, value, dof):
    fstate.nis[kind] = value
    fstate.nis_dof[kind] = dof


@kernel(inline="always")
def _updates(f, fstate, meas, t, dt):
    """Every aid valid at this step, in the order of AIDS; returns whether any was applied."""
    rot = fstate.rot
    applied = False
    if f.use[DEPTH] == 1 and meas.depth.valid:
        _clear_row(fstate)
        fstate.h[P + 2] = 1.0
        _record_nis(fstate, DEPTH, scalar_update(fstate, meas.depth.depth - fstate.p[2], f.depth_noise**2), 1)
        applied = True
    if f.use[HEADING] == 1 and meas.heading.valid:
        # psi = atan2(R10, R00); d psi / d dtheta for R = R_hat (I + S(dtheta))
        r00, r10 = rot[0, 0], rot[1, 0]
        n2 = r00 * r00 + r10 * r10
        _clear_row(fstate)
        fstate.h[TH + 1] = (r10 * rot[0, 2] - r00 * rot[1, 2]) / n2
        fstate.h[TH + 2] = (r00 * rot[1, 1] - r10 * rot[0, 1]) / n2
        fstate.h[BH] = 1.0
        nu0 = wrap_angle(meas.heading.heading - np.arctan2(r10, r00) - fstate.bh)
        _record_nis(fstate, HEADING, scalar_update(fstate, nu0, f.heading_noise**2), 1)
        applied = True
    if f.use[DVL] == 1 and meas.dvl.valid:
        # y = R^T v: h_v = R^T (row i: column i of R), h_th = S(R^T v) (row i)
        v = fstate.v
        b0 = rot[0, 0] * v[0] + rot[1, 0] * v[1] + rot[2, 0] * v[2]
        b1 = rot[0, 1] * v[0] + rot[1, 1] * v[1] + rot[2, 1] * v[2]
        b2 = rot[0, 2] * v[0] + rot[1, 2] * v[1] + rot[2, 2] * v[2]
        y = meas.dvl.velocity
        speed = np.sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2])
        var = (f.dvl_noise_fraction * speed + f.dvl_noise_floor) ** 2
        nis = 0.0
        for i in range(3):
            _clear_row(fstate)
            for j in range(3):
                fstate.h[V + j] = rot[j, i]
            if i == 0:
                fstate.h[TH + 1], fstate.h[TH + 2] = -b2, b1
                bi = b0
            elif i == 1:
                fstate.h[TH + 0], fstate.h[TH + 2] = b2, -b0
                bi = b1
            else:
                fstate.h[TH + 0], fstate.h[TH + 1] = -b1, b0
                bi = b2
            nis += scalar_update(fstate, y[i] - bi, var)
        _record_nis(fstate, DVL, nis, 3)
        applied = True
    if f.use[DVL] == 1 and meas.dvl.water_valid:
        # y = R^T (v - c): h_v = R^T, h_c = -R^T, h_th = S(R^T (v - c))
        v, c = fstate.v, fstate.c
        d0, d1, d2 = v[0] - c[0], v[1] - c[1], v[2] - c[2]
        b0 = rot[0, 0] * d0 + rot[1, 0] * d1 + rot[2, 0] * d2
        b1 = rot[0, 1] * d0 + rot[1, 1] * d1 + rot[2, 1] * d2
        b2 = rot[0, 2] * d0 + rot[1, 2] * d1 + rot[2, 2] * d2
        y = meas.dvl.water_velocity
        speed = np.sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2])
        var = (f.dvl_water_noise_fraction * speed + f.dvl_water_noise_floor) ** 2
        nis = 0.0
        for i in range(3):
            _clear_row(fstate)
            for j in range(3):
                fstate.h[V + j] = rot[j, i]
                fstate.h[C + j] = -rot[j, i]
            if i == 0:
                fstate.h[TH + 1], fstate.h[TH + 2] = -b2, b1
                bi = b0
            elif i == 1:
                fstate.h[TH + 0], fstate.h[TH + 2] = b2, -b0
                bi = b1
            else:
                fstate.h[TH + 0], fstate.h[TH + 1] = -b1, b0
                bi = b2
            nis += scalar_update(fstate, y[i] - bi, var)
        _record_nis(fstate, WATER, nis, 3)
        applied = True
    if f.use[GNSS] == 1 and meas.gnss.valid:
        z = meas.gnss.position
        nis = _position_updates(fstate, z[0], z[1], 0.0, fstate.p[0], fstate.p[1], 0.0, f.gnss_noise**2, 2, 0.0)
        _record_nis(fstate, GNSS, nis, 2)
        applied = True
    if f.use[USBL] == 1 and meas.usbl.valid:
        back = int(round((t - meas.usbl.time_of_validity) / dt))
        if back <= 0 or back > fstate.history_count:
            back = 0
            p0, p1, p2 = fstate.p[0], fstate.p[1], fstate.p[2]
        else:
            slot = (fstate.history_head - back) % HISTORY
            p0 = fstate.history[slot, 0] + fstate.correction[0]
            p1 = fstate.history[slot, 1] + fstate.correction[1]
            p2 = fstate.history[slot, 2] + fstate.correction[2]
        z = meas.usbl.position
        tr = f.usbl_transceiver
        rho = np.sqrt((p0 - tr[0]) ** 2 + (p1 - tr[1]) ** 2 + (p2 - tr[2]) ** 2)
        var = (f.usbl_range_fraction * rho + f.usbl_noise_floor) ** 2
        lag = back * dt
        gate_nis = _usbl_nis(fstate, z[0] - p0, z[1] - p1, z[2] - p2, var, lag)
        if f.usbl_gate > 0.0 and gate_nis > f.usbl_gate:
            fstate.rejected += 1
        else:
            _position_updates(fstate, z[0], z[1], z[2], p0, p1, p2, var, 3, lag)
            _record_nis(fstate, USBL, gate_nis, 3)
            applied = True
    return applied


@kernel(inline="always")
def _inject(fstate):
    """x_nominal <- x_nominal (+) dx (R <- R Exp(dtheta)); dx <- 0. The covariance reset
    Jacobian I - S(dtheta / 2) is taken as I (first order)."""
    dx = fstate.dx
    for i in range(3):
        fstate.p[i] += dx[P + i]
        fstate.correction[i] += dx[P + i]
        fstate.v[i] += dx[V + i]
        fstate.ba[i] += dx[BA + i]
        fstate.bg[i] += dx[BG + i]
    fstate.bh += dx[BH]
    for i in range(3):
        fstate.sg[i] += dx[SG + i]
        fstate.sa[i] += dx[SA + i]
        fstate.c[i] += dx[C + i]
    right_multiply_exp(fstate.rot, dx[TH], dx[TH + 1], dx[TH + 2], fstate.e3, fstate.m3)
    for i in range(N):
        dx[i] = 0.0


@kernel(inline="always")
def _any_aid(f, meas):
    return (
        (f.use[DEPTH] == 1 and meas.depth.valid)
        or (f.use[HEADING] == 1 and meas.heading.valid)
        or (f.use[DVL] == 1 and (meas.dvl.valid or meas.dvl.water_valid))
        or (f.use[GNSS] == 1 and meas.gnss.valid)
        or (f.use[USBL] == 1 and meas.usbl.valid)
    )


@kernel()
def estimator_step(f, fstate, meas, t, dt, x_hat):
    """Propagate to t on the IMU, update with this step's aids, inject, and write x_hat."""
    for k in range(6):
        fstate.nis_dof[k] = 0
    if meas.imu.valid:
        g, a = meas.imu.gyro, meas.imu.accel
        if fstate.has_imu:
            propagate(
                f,
                fstate,
                (g[0] - fstate.bg[0]) * (1.0 - fstate.sg[0]),
                (g[1] - fstate.bg[1]) * (1.0 - fstate.sg[1]),
                (g[2] - fstate.bg[2]) * (1.0 - fstate.sg[2]),
                (a[0] - fstate.ba[0]) * (1.0 - fstate.sa[0]),
                (a[1] - fstate.ba[1]) * (1.0 - fstate.sa[1]),
                (a[2] - fstate.ba[2]) * (1.0 - fstate.sa[2]),
                dt,
            )
            fstate.covariance_steps += 1
        for i in range(3):
            fstate.gyro_prev[i] = g[i]
        fstate.has_imu = True
    fstate.covariance_fresh = False
    if _any_aid(f, meas) or fstate.covariance_steps >= f.covariance_every:
        propagate_covariance(f, fstate)
        fstate.covariance_fresh = True
    if _updates(f, fstate, meas, t, dt):
        _inject(fstate)
    head = fstate.history_head
    for i in range(3):
        fstate.history[head, i] = fstate.p[i] - fstate.correction[i]
    fstate.history_head = (head + 1) % HISTORY
    fstate.history_count = min(fstate.history_count + 1, HISTORY - 1)
    _output(fstate, x_hat)
