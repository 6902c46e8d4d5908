"""A gridded current: v_c(t, z, x_n, y_e) on a rectilinear grid, interpolated linearly in each axis
(docs/ocean.md).

The grid's axes are increasing: t (s from the run's start), z (down, m), north and east (m from
the mission's origin); the velocity is (n_t, n_z, n_north, n_east, 3) in NED, m/s. Between the
nodes the value is the tensor-product linear interpolant (trilinear in space, linear in time),
which reproduces any field linear in each axis exactly; its derivatives are those of the
interpolant (constant across a cell in the axis differentiated). Outside an axis's range the
value is held at the nearest end (constant extrapolation) and the derivative along that axis
is zero; an axis of one node is constant.
"""

from ..jit import kernel


@kernel(inline="always")
def bracket(axis, v):
    """(i, j, w, dw): the nodes i <= j around v, the weight w of node j (1 - w of node i) and
    dw/dv; held at the ends (i = j, w = 0, dw = 0 outside the axis)."""
    n = axis.shape[0]
    if n == 1 or v <= axis[0]:
        return 0, 0, 0.0, 0.0
    if v >= axis[n - 1]:
        return n - 1, n - 1, 0.0, 0.0
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if axis[mid] <= v:
            lo = mid
        else:
            hi = mid
    inv = 1.0 / (axis[hi] - axis[lo])
    return lo, hi, (v - axis[lo]) * inv, inv


@kernel(inline="always")
def add_grid(t_axis, z_axis, n_axis, e_axis, velocity, pn, pe, pd, t, out):
    """out (5, 3) += the interpolated current at (pn, pe, pd) and time t: out[0] the velocity,
    out[1] its time derivative, out[2 + i, j] = d v_i / d x_j (x = north, east, down).
    velocity: the grid's (n_t, n_z, n_north, n_east, 3) values, flattened (C order)."""
    it0, it1, wt, dwt = bracket(t_axis, t)
    iz0, iz1, wz, dwz = bracket(z_axis, pd)
    in0, in1, wn, dwn = bracket(n_axis, pn)
    ie0, ie1, we, dwe = bracket(e_axis, pe)
    nz, nn, ne = z_axis.shape[0], n_axis.shape[0], e_axis.shape[0]
    for a in range(2):
        it = it1 if a else it0
        ft, gt = (wt, dwt) if a else (1.0 - wt, -dwt)
        for b in range(2):
            iz = iz1 if b else iz0
            fz, gz = (wz, dwz) if b else (1.0 - wz, -dwz)
            row_tz = (it * nz + iz) * nn
            for c in range(2):
                i_n = in1 if c else in0
                fn, gn = (wn, dwn) if c else (1.0 - wn, -dwn)
                row = (row_tz + i_n) * ne
                for d in range(2):
                    ie = ie1 if d else ie0
                    fe, ge = (we, dwe) if d else (1.0 - we, -dwe)
                    base = (row + ie) * 3
                    ftz, ffe = ft * fz, fn * fe
                    w_v = ftz * ffe
                    w_t = gt * fz * ffe
                    w_n = ftz * gn * fe
                    w_e = ftz * fn * ge
                    w_z = ft * gz * ffe
                    for i in range(3):
                        v = velocity[base + i]
                        out[0, i] += w_v * v
                        out[1, i] += w_t * v
                        out[2 + i, 0] += w_n * v
                        out[2 + i, 1] += w_e * v
                        out[2 + i, 2] += w_z * v
