"""The sensors and the filter over a recorded true trajectory, with the estimation error and its
consistency per step (docs/model.md §10.7).

The error state of the truth against the estimate, in the filter's convention,

    e = [p - p_hat, R nu_1 - v_hat, Log(R_hat^T R), b_a - b_a_hat, b_g - b_g_hat,
         b_psi - b_psi_hat, s_g - s_g_hat, s_a - s_a_hat, c - c_hat]

(b_a, b_g: the accelerometers' and gyros' biases; b_psi the heading sensor's; s_g, s_a the
gyros' and accelerometers' scale-factor errors; c the current the DVL's water track sees), and
its normalised estimation error squared NEES = e_S^T P_SS^-1 e_S over the blocks S = position,
velocity, attitude (3 each) and all 25 states.
"""

import numpy as np

from ..jit import kernel
from ..sensors.imu import log_rotation_of
from ..sensors.suite import sensors_step
from .ins_ekf import BA, BG, BH, SA, SG, TH, C, N, P, V, estimator_step


@kernel(inline="always")
def nees_of(cov, e, lo, n, chol, y, index):
    """(e_S^T P_SS^-1 e_S, dim S) for S the states of lo..lo+n-1 with a positive variance (a
    state of zero variance, as a bias the sensors do not have, is known exactly and left out),
    by Cholesky (chol, y, index scratch); NaN if P_SS is not positive definite."""
    m = 0
    for i in range(n):
        if cov[lo + i, lo + i] > 0.0:
            index[m] = lo + i
            m += 1
    for i in range(m):
        for j in range(i + 1):
            acc = cov[index[i], index[j]]
            for k in range(j):
                acc -= chol[i, k] * chol[j, k]
            if i == j:
                if acc <= 0.0:
                    return np.nan, m
                chol[i, i] = np.sqrt(acc)
            else:
                chol[i, j] = acc / chol[j, j]
    q = 0.0
    for i in range(m):
        acc = e[index[i]]
        for k in range(i):
            acc -= chol[i, k] * y[k]
        y[i] = acc / chol[i, i]
        q += y[i] * y[i]
    return q, m


@kernel()
def run_navigation(
    s,
    sstate,
    f,
    fstate,
    rng,
    t,
    x,
    nu_dot,
    meas,
    rot,
    m3,
    chol,
    y,
    index,
    x_hat,
    error,
    sigma,
    nees,
    nees_dof,
    nis,
    nis_dof,
    valid,
):
    """sensors_step and estimator_step at every sample k of (t, x, nu_dot), recording x_hat (n, 12),
    the error state (n, 25), the filter's std sqrt(diag P) (n, 25), NEES (n, 4: position, velocity,
    attitude, all; sigma and NEES NaN at the steps where P is not current, between covariance steps)
    with its degrees of freedom (n, 4: the states of positive variance), the aids' NIS and degrees
    of freedom (n, 6; 0: no update) and which sensors delivered (n, 6: imu, dvl, depth, heading,
    usbl, gnss). rot, m3 (3, 3), chol (25, 25), y (25), index (25, int) are scratch."""
    dt = s.dt
    for k in range(t.shape[0]):
        xk = x[k]
        sensors_step(s, sstate, rng, t[k], xk, nu_dot[k], meas)
        estimator_step(f, fstate, meas, t[k], dt, x_hat[k])
        cf, sf = np.cos(xk[3]), np.sin(xk[3])
        ct, st = np.cos(xk[4]), np.sin(xk[4])
        cp, sp = np.cos(xk[5]), np.sin(xk[5])
        rot[0, 0], rot[0, 1], rot[0, 2] = cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st
        rot[1, 0], rot[1, 1], rot[1, 2] = sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf
        rot[2, 0], rot[2, 1], rot[2, 2] = -st, ct * sf, ct * cf
        e = error[k]
        for i in range(3):
            e[P + i] = xk[i] - fstate.p[i]
            e[V + i] = rot[i, 0] * xk[6] + rot[i, 1] * xk[7] + rot[i, 2] * xk[8] - fstate.v[i]
            e[BA + i] = sstate.imu.accel_bias[i] - fstate.ba[i]
            e[BG + i] = sstate.imu.gyro_bias[i] - fstate.bg[i]
        e[BH] = sstate.heading.bias - fstate.bh
        for i in range(3):
            e[SG + i] = sstate.imu.gyro_scale[i] - fstate.sg[i]
            e[SA + i] = sstate.imu.accel_scale[i] - fstate.sa[i]
            e[C + i] = sstate.current[i] - fstate.c[i]
        log_rotation_of(fstate.rot, rot, m3, e[TH : TH + 3])
        fresh = fstate.covariance_fresh
        for i in range(N):
            sigma[k, i] = np.sqrt(fstate.P[i, i]) if fresh else np.nan
        for b in range(4):
            lo = P if b == 0 else (V if b == 1 else (TH if b == 2 else 0))
            if fresh:
                nees[k, b], nees_dof[k, b] = nees_of(fstate.P, e, lo, 3 if b < 3 else N, chol, y, index)
            else:
                nees[k, b], nees_dof[k, b] = np.nan, 0
        for i in range(6):
            nis_dof[k, i] = fstate.nis_dof[i]
            nis[k, i] = fstate.nis[i] if fstate.nis_dof[i] > 0 else np.nan
        valid[k, 0] = meas.imu.valid
        valid[k, 1] = meas.dvl.valid
        valid[k, 2] = meas.depth.valid
        valid[k, 3] = meas.heading.valid
        valid[k, 4] = meas.usbl.valid
        valid[k, 5] = meas.gnss.valid
