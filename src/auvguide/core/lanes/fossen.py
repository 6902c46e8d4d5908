"""The 6-DOF matrix plant (core/dynamics/fossen.py) on a block of vehicles: its derivative and
the RK4 step, each a loop over the block's lanes (docs/scale.md).

Every operation is the scalar kernel's, in the same order (``dynamics/plant.py``,
``kinetics.py``, ``kinematics.py``, ``integrator.py``), so a lane's result equals the scalar
run's but for sin and cos (``trig``), within round-off. ``added`` and ``diagonal`` (the records'
``has_added_mass``, ``diagonal_damping``) are one value for the whole batch, passed as True or
None: a None argument prunes its branch when the kernel compiles, so the loop over lanes has
no branch on them and vectorises.
"""

import numpy as np

from ..dynamics.model import VehicleModel
from ..jit import kernel
from ..registry import Entry
from .block import WIDTH
from .registry import LANE_PLANTS
from .trig import sincos


@kernel(inline="always")
def restoring(WB, rg, rb, lane, cphi, sphi, cth, sth):
    """g(eta) of one lane (kinetics.add_restoring_trig), as a tuple."""
    W, B = WB[0, lane], WB[1, lane]
    xg, yg, zg = rg[0, lane], rg[1, lane], rg[2, lane]
    xb, yb, zb = rb[0, lane], rb[1, lane], rb[2, lane]
    return (
        (W - B) * sth,
        -(W - B) * cth * sphi,
        -(W - B) * cth * cphi,
        -(yg * W - yb * B) * cth * cphi + (zg * W - zb * B) * cth * sphi,
        (zg * W - zb * B) * sth + (xg * W - xb * B) * cth * cphi,
        -(xg * W - xb * B) * cth * sphi - (yg * W - yb * B) * sth,
    )


@kernel(inline="always")
def dot6(M, i, lane, n):
    """Row i of the (36, WIDTH) matrix rows M times the 6-tuple n, summed from 0 in order j = 0..5."""
    acc = 0.0
    acc += M[6 * i, lane] * n[0]
    acc += M[6 * i + 1, lane] * n[1]
    acc += M[6 * i + 2, lane] * n[2]
    acc += M[6 * i + 3, lane] * n[3]
    acc += M[6 * i + 4, lane] * n[4]
    acc += M[6 * i + 5, lane] * n[5]
    return acc


@kernel(inline="always")
def coriolis(M, lane, u, v, w, p, q, r):
    """C(nu) nu in Kirchhoff form for the (36, WIDTH) matrix rows M (kinetics.add_coriolis_times)."""
    n = (u, v, w, p, q, r)
    a0, a1, a2 = dot6(M, 0, lane, n), dot6(M, 1, lane, n), dot6(M, 2, lane, n)
    a3, a4, a5 = dot6(M, 3, lane, n), dot6(M, 4, lane, n), dot6(M, 5, lane, n)
    return (
        q * a2 - r * a1,
        r * a0 - p * a2,
        p * a1 - q * a0,
        v * a2 - w * a1 + q * a5 - r * a4,
        w * a0 - u * a2 + r * a3 - p * a5,
        u * a1 - v * a0 + p * a4 - q * a3,
    )


@kernel(inline="always")
def rotation(cphi, sphi, cth, sth, cpsi, spsi):
    """R(Theta) row by row (kinematics.rotation_from_trig), as a 9-tuple."""
    return (
        cpsi * cth,
        -spsi * cphi + cpsi * sth * sphi,
        spsi * sphi + cpsi * cphi * sth,
        spsi * cth,
        cpsi * cphi + sphi * sth * spsi,
        -cpsi * sphi + sth * spsi * cphi,
        -sth,
        cth * sphi,
        cth * cphi,
    )


@kernel(inline="always")
def _damping_row(Dl, Dq, i, lane, nr):
    """Row i of D(nu_r) nu_r with full matrices, summed from 0 in order j = 0..5."""
    acc = 0.0
    for j in range(6):
        acc += (Dl[6 * i + j, lane] + Dq[6 * i + j, lane] * abs(nr[j])) * nr[j]
    return acc


@kernel(inline="always")
def damping(Dl, Dq, lane, nr, diagonal):
    """D(nu_r) nu_r of one lane (kinetics.add_damping_times), as a 6-tuple."""
    if diagonal is not None:
        return (
            (Dl[0, lane] + Dq[0, lane] * abs(nr[0])) * nr[0],
            (Dl[7, lane] + Dq[7, lane] * abs(nr[1])) * nr[1],
            (Dl[14, lane] + Dq[14, lane] * abs(nr[2])) * nr[2],
            (Dl[21, lane] + Dq[21, lane] * abs(nr[3])) * nr[3],
            (Dl[28, lane] + Dq[28, lane] * abs(nr[4])) * nr[4],
            (Dl[35, lane] + Dq[35, lane] * abs(nr[5])) * nr[5],
        )
    return (
        _damping_row(Dl, Dq, 0, lane, nr),
        _damping_row(Dl, Dq, 1, lane, nr),
        _damping_row(Dl, Dq, 2, lane, nr),
        _damping_row(Dl, Dq, 3, lane, nr),
        _damping_row(Dl, Dq, 4, lane, nr),
        _damping_row(Dl, Dq, 5, lane, nr),
    )


@kernel(inline="always")
def model_forces(M_RB, M_A, Dl, Dq, WB, rg, rb, lane, cphi, sphi, cth, sth, u, v, w, p, q, r, nr, added, diagonal):
    """C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) of one lane, as a 6-tuple
    (kinetics.hydro_forces_into: the same sums in the same order)."""
    f0, f1, f2, f3, f4, f5 = coriolis(M_RB, lane, u, v, w, p, q, r)
    f0, f1, f2, f3, f4, f5 = 0.0 + f0, 0.0 + f1, 0.0 + f2, 0.0 + f3, 0.0 + f4, 0.0 + f5
    if added is not None:
        g0, g1, g2, g3, g4, g5 = coriolis(M_A, lane, nr[0], nr[1], nr[2], nr[3], nr[4], nr[5])
        f0, f1, f2, f3, f4, f5 = f0 + g0, f1 + g1, f2 + g2, f3 + g3, f4 + g4, f5 + g5
    d0, d1, d2, d3, d4, d5 = damping(Dl, Dq, lane, nr, diagonal)
    f0, f1, f2, f3, f4, f5 = f0 + d0, f1 + d1, f2 + d2, f3 + d3, f4 + d4, f5 + d5
    g0, g1, g2, g3, g4, g5 = restoring(WB, rg, rb, lane, cphi, sphi, cth, sth)
    return f0 + g0, f1 + g1, f2 + g2, f3 + g3, f4 + g4, f5 + g5


@kernel(inline="always")
def rate_lanes(b, added, diagonal):
    """b.k = f(b.xs, b.tau, b.v_c) for every lane of block b (dynamics.plant.plant_derivative).
    The rows are read and written as fields of b itself, so the compiler sees that they do not
    overlap and vectorises the loop over lanes."""
    for lane in range(WIDTH):
        phi, theta, psi = b.xs[3, lane], b.xs[4, lane], b.xs[5, lane]
        u, v, w, p, q, r = b.xs[6, lane], b.xs[7, lane], b.xs[8, lane], b.xs[9, lane], b.xs[10, lane], b.xs[11, lane]
        sphi, cphi = sincos(phi)
        sth, cth = sincos(theta)
        spsi, cpsi = sincos(psi)
        R00, R01, R02, R10, R11, R12, R20, R21, R22 = rotation(cphi, sphi, cth, sth, cpsi, spsi)
        b.k[0, lane] = R00 * u + R01 * v + R02 * w
        b.k[1, lane] = R10 * u + R11 * v + R12 * w
        b.k[2, lane] = R20 * u + R21 * v + R22 * w
        qs = q * sphi + r * cphi
        b.k[3, lane] = p + qs * sth / cth
        b.k[4, lane] = q * cphi - r * sphi
        b.k[5, lane] = qs / cth
        # the current in {b} and its rate (kinematics.current_in_body_into)
        vc0, vc1, vc2 = b.v_c[0, lane], b.v_c[1, lane], b.v_c[2, lane]
        c0 = R00 * vc0 + R10 * vc1 + R20 * vc2
        c1 = R01 * vc0 + R11 * vc1 + R21 * vc2
        c2 = R02 * vc0 + R12 * vc1 + R22 * vc2
        nr = (u - c0, v - c1, w - c2, p - 0.0, q - 0.0, r - 0.0)
        f = model_forces(
            b.M_RB,
            b.M_A,
            b.D_lin,
            b.D_quad,
            b.WB,
            b.r_g,
            b.r_b,
            lane,
            cphi,
            sphi,
            cth,
            sth,
            u,
            v,
            w,
            p,
            q,
            r,
            nr,
            added,
            diagonal,
        )
        # M nu_dot = tau - f + M_A nu_c_dot (dynamics.plant.body_acceleration_into)
        n0 = -(q * c2 - r * c1)
        n1 = -(r * c0 - p * c2)
        n2 = -(p * c1 - q * c0)
        rhs0 = b.tau[0, lane] - f[0]
        rhs1 = b.tau[1, lane] - f[1]
        rhs2 = b.tau[2, lane] - f[2]
        rhs3 = b.tau[3, lane] - f[3]
        rhs4 = b.tau[4, lane] - f[4]
        rhs5 = b.tau[5, lane] - f[5]
        if added is not None:
            MA = b.M_A
            rhs0 = rhs0 + MA[0, lane] * n0 + MA[1, lane] * n1 + MA[2, lane] * n2
            rhs1 = rhs1 + MA[6, lane] * n0 + MA[7, lane] * n1 + MA[8, lane] * n2
            rhs2 = rhs2 + MA[12, lane] * n0 + MA[13, lane] * n1 + MA[14, lane] * n2
            rhs3 = rhs3 + MA[18, lane] * n0 + MA[19, lane] * n1 + MA[20, lane] * n2
            rhs4 = rhs4 + MA[24, lane] * n0 + MA[25, lane] * n1 + MA[26, lane] * n2
            rhs5 = rhs5 + MA[30, lane] * n0 + MA[31, lane] * n1 + MA[32, lane] * n2
        rhs = (rhs0, rhs1, rhs2, rhs3, rhs4, rhs5)
        Mi = b.M_inv
        b.k[6, lane] = dot6(Mi, 0, lane, rhs)
        b.k[7, lane] = dot6(Mi, 1, lane, rhs)
        b.k[8, lane] = dot6(Mi, 2, lane, rhs)
        b.k[9, lane] = dot6(Mi, 3, lane, rhs)
        b.k[10, lane] = dot6(Mi, 4, lane, rhs)
        b.k[11, lane] = dot6(Mi, 5, lane, rhs)


@kernel()
def rk4_lanes(b, added, diagonal):
    """One classical RK4 step of every lane of block b from b.x, the body force b.tau and the
    current b.v_c held over the step b.dt, into b.x_next (integrator.rk4_step: the same sums in
    the same order)."""
    x, xs, acc, k, dt = b.x, b.xs, b.acc, b.k, b.dt
    for i in range(12):
        for lane in range(WIDTH):
            xs[i, lane] = x[i, lane]
    rate_lanes(b, added, diagonal)
    for i in range(12):
        for lane in range(WIDTH):
            acc[i, lane] = k[i, lane]
            xs[i, lane] = x[i, lane] + 0.5 * dt[0, lane] * k[i, lane]
    rate_lanes(b, added, diagonal)
    for i in range(12):
        for lane in range(WIDTH):
            acc[i, lane] = acc[i, lane] + 2.0 * k[i, lane]
            xs[i, lane] = x[i, lane] + 0.5 * dt[0, lane] * k[i, lane]
    rate_lanes(b, added, diagonal)
    for i in range(12):
        for lane in range(WIDTH):
            acc[i, lane] = acc[i, lane] + 2.0 * k[i, lane]
            xs[i, lane] = x[i, lane] + dt[0, lane] * k[i, lane]
    rate_lanes(b, added, diagonal)
    for i in range(12):
        for lane in range(WIDTH):
            b.x_next[i, lane] = x[i, lane] + dt[0, lane] / 6.0 * (acc[i, lane] + k[i, lane])


def pack(b, lane, model):
    """Write a VehicleModel record into lane ``lane`` of block b (the rows rk4_lanes reads)."""
    for name in ("M_RB", "M_A", "M_inv", "D_lin", "D_quad"):
        b[name][:, lane] = np.asarray(model[name]).reshape(36)
    b.WB[:, lane] = (model.W, model.B)
    b.r_g[:, lane] = model.r_g
    b.r_b[:, lane] = model.r_b


def batch_flags(model):
    """What one batch shares: (has_added_mass, diagonal_damping) of the model, True or None."""
    return (True if model.has_added_mass else None), (True if model.diagonal_damping else None)


ENTRY = LANE_PLANTS.register(
    Entry(
        name="fossen",
        summary="the 6-DOF matrix plant's RK4 step in SIMD lanes",
        dtype=VehicleModel,
        kernels={"step": rk4_lanes, "pack": pack},
        traits={"flags": batch_flags},
    ),
    builtin=True,
)
