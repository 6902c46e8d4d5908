"""The current as the plant sees it: held over a step, or sampled at each RK4 stage (docs/model.md §2.2).

The integrator hands the plant rate either

- a (3,) array v_c (NED, m/s), constant in {n} over the step: ``current_in_body_into``, today's
  exact form for a current that is uniform and held; or
- a (5, 3) array C of the current at the stage's position and time: C[0] = v_c, C[1] = dv_c/dt
  (at a fixed point), C[2 + i, j] = d v_c,i / d x_j (the velocity gradient G in {n}).

For the second, with p_dot = R v the vehicle's velocity over ground and a = dv_c/dt + G p_dot
the current's rate seen along the path,

    nu_c = [R^T v_c; 0],   nu_c_dot = [R^T a - omega x R^T v_c; 0],

and the fluid's own acceleration a_f = dv_c/dt + G v_c (the material derivative: minus the
ambient pressure gradient over rho) pushes the displaced mass m_f = B / g (Froude-Krylov):

    tau_fk = [m_f R^T a_f; r_b x m_f R^T a_f].

Each function is chosen by the array's number of dimensions when the plant compiles, so a plant
under a held current compiles exactly the held form.
"""

from numba import types
from numba.extending import overload

from .kinematics import cross, current_in_body_into, rotate, rotate_transpose

GRAVITY = 9.81  # m/s^2: m_f = B / g for the Froude-Krylov term

__all__ = ["current_seen_into", "held_part", "add_yaw_current_rate", "add_froude_krylov"]


def _is_sampled(cur):
    return isinstance(cur, types.Array) and cur.ndim == 2


def current_seen_into(rot, cur, nu, nu_c, nu_c_dot):
    """nu_c and nu_c_dot of the current cur (held (3,) or sampled (5, 3)) at attitude rot, velocity nu."""


@overload(current_seen_into, inline="always")
def _current_seen_into(rot, cur, nu, nu_c, nu_c_dot):
    if not _is_sampled(cur):
        return lambda rot, cur, nu, nu_c, nu_c_dot: current_in_body_into(rot, cur, nu[3:], nu_c, nu_c_dot)

    def sampled(rot, cur, nu, nu_c, nu_c_dot):
        pn0, pn1, pn2 = rotate(rot, nu[0], nu[1], nu[2])
        a0 = cur[1, 0] + cur[2, 0] * pn0 + cur[2, 1] * pn1 + cur[2, 2] * pn2
        a1 = cur[1, 1] + cur[3, 0] * pn0 + cur[3, 1] * pn1 + cur[3, 2] * pn2
        a2 = cur[1, 2] + cur[4, 0] * pn0 + cur[4, 1] * pn1 + cur[4, 2] * pn2
        c0, c1, c2 = rotate_transpose(rot, cur[0, 0], cur[0, 1], cur[0, 2])
        b0, b1, b2 = rotate_transpose(rot, a0, a1, a2)
        d0, d1, d2 = cross(nu[3], nu[4], nu[5], c0, c1, c2)
        nu_c[0], nu_c[1], nu_c[2] = c0, c1, c2
        nu_c_dot[0], nu_c_dot[1], nu_c_dot[2] = b0 - d0, b1 - d1, b2 - d2
        for i in range(3, 6):
            nu_c[i] = 0.0
            nu_c_dot[i] = 0.0

    return sampled


def held_part(cur):
    """v_c (3,) of the current cur: cur itself when held, its row 0 when sampled."""


@overload(held_part, inline="always")
def _held_part(cur):
    if not _is_sampled(cur):
        return lambda cur: cur
    return lambda cur: cur[0]


def add_yaw_current_rate(rot, cur, nu, nu_c_dot):
    """The yaw-frame convention (MSS remus100.m) of a sampled current: nu_c_dot (from the held
    form of v_c) gains R_z(psi)^T a horizontally and a_down vertically; nothing when held."""


@overload(add_yaw_current_rate, inline="always")
def _add_yaw_current_rate(rot, cur, nu, nu_c_dot):
    if not _is_sampled(cur):
        return lambda rot, cur, nu, nu_c_dot: None

    def sampled(rot, cur, nu, nu_c_dot):
        pn0, pn1, pn2 = rotate(rot, nu[0], nu[1], nu[2])
        a0 = cur[1, 0] + cur[2, 0] * pn0 + cur[2, 1] * pn1 + cur[2, 2] * pn2
        a1 = cur[1, 1] + cur[3, 0] * pn0 + cur[3, 1] * pn1 + cur[3, 2] * pn2
        a2 = cur[1, 2] + cur[4, 0] * pn0 + cur[4, 1] * pn1 + cur[4, 2] * pn2
        h = (rot[0, 0] * rot[0, 0] + rot[1, 0] * rot[1, 0]) ** 0.5
        c, s = rot[0, 0] / h, rot[1, 0] / h
        nu_c_dot[0] += c * a0 + s * a1
        nu_c_dot[1] += -s * a0 + c * a1
        nu_c_dot[2] += a2

    return sampled


def add_froude_krylov(sign, buoyancy, r_b, rot, cur, rhs):
    """rhs += sign * tau_fk (nothing for a held current): sign -1 where rhs holds the forces
    moved to the left-hand side, +1 where it holds the right-hand side."""


@overload(add_froude_krylov, inline="always")
def _add_froude_krylov(sign, buoyancy, r_b, rot, cur, rhs):
    if not _is_sampled(cur):
        return lambda sign, buoyancy, r_b, rot, cur, rhs: None

    def sampled(sign, buoyancy, r_b, rot, cur, rhs):
        v0, v1, v2 = cur[0, 0], cur[0, 1], cur[0, 2]
        a0 = cur[1, 0] + cur[2, 0] * v0 + cur[2, 1] * v1 + cur[2, 2] * v2
        a1 = cur[1, 1] + cur[3, 0] * v0 + cur[3, 1] * v1 + cur[3, 2] * v2
        a2 = cur[1, 2] + cur[4, 0] * v0 + cur[4, 1] * v1 + cur[4, 2] * v2
        m_f = sign * buoyancy / GRAVITY
        f0, f1, f2 = rotate_transpose(rot, m_f * a0, m_f * a1, m_f * a2)
        g0, g1, g2 = cross(r_b[0], r_b[1], r_b[2], f0, f1, f2)
        rhs[0] += f0
        rhs[1] += f1
        rhs[2] += f2
        rhs[3] += g0
        rhs[4] += g1
        rhs[5] += g2

    return sampled
