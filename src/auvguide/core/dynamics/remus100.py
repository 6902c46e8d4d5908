"""The REMUS 100 torpedo AUV of Fossen's MSS toolbox (remus100.m), in 6 DOF (docs/remus100.md).

    M nu_dot = tau_act + tau_liftdrag + tau_crossflow - C_RB(nu) nu - C_A(nu_r) nu_r
               - D(nu) nu_r - g(R) + M_A nu_c_dot

with nu_r = nu - nu_c, nu_c = [R^T v_c; 0], nu_c_dot = [-omega x R^T v_c; 0] for a current
v_c constant in {n} (the formulation of core/dynamics/plant.py). With the record's
``current_yaw_frame`` set, the current is mapped into {b} as MSS remus100.m does instead
(``current_yaw_frame_into``): the horizontal part turned by the yaw angle only, the vertical
part taken as the body heave velocity. MSS writes the same model
as M nu_r_dot + C_RB(omega) nu_r + ... = ..., nu_dot = nu_c_dot + nu_r_dot; the two are
identical because M_RB nu_c_dot + C_RB(omega) nu_c = 0 for an irrotational current with
C_RB in the linear-velocity-independent form of MSS spheroid.m (Fossen 2021, §3.3.1), and
C_RB(nu) nu is the same vector in every parametrisation (Fossen 2021, Thm 3.2).

Terms, as remus100.m (every difference from it is listed in docs/remus100.md):

- hull: prolate spheroid with semi-axes a, b (scaled so that m = 31.9 kg); M_RB about CO
  (CG at r_g below CO), M_A = diag(m_w k1, m_w k2, m_w k2, r44 I_x,w, k' I_y,w, k' I_y,w)
  from Lamb's k-factors (Fossen 2021, §8.4.2; Imlay 1961);
- C_A(nu_r) nu_r of m2c(M_A, nu_r) with the Munk-moment entries (1,5), (1,6), (2,6),
  (3,5) and their transposes set to zero, as remus100.m does;
- D = diag(M11/T1, M22/T2, M33/T2, 2 zeta4 w4 M44, 2 zeta5 w5 M55, M66/T6), w_i =
  sqrt(W z_gb / M_ii) (MSS Dmtrx.m), D11 scaled by exp(-k_U U_g), U_g = sqrt(u^2 + v^2);
- lift and drag of the hull as a wing of span D and area S (Beard & McLain 2012, MSS
  forceLiftDrag.m/coeffLiftDrag.m): CL = CL_alpha alpha, CD = CD_0 + CL^2 / (pi e AR);
- cross-flow drag by strip theory over 20 strips (MSS crossFlowDrag.m), the 2-D cylinder
  drag coefficient from Reynolds number and aspect ratio (DNV-RP-C205, MSS cylinderDrag.m);
- rudder and stern planes: lift -1/2 rho U^2 A CL_delta delta and induced drag
  -1/2 rho U^2 A CL_delta delta^2, acting at x_r = x_s = -a;
- propeller: thrust rho D^4 KT(J) n|n| and torque rho D^5 KQ(J) n|n| with KT, KQ linear in
  the advance number J = V_a / (n D), V_a = (1 - w) U, thrust deduction t;
- restoring forces g from R (kinetics.add_restoring_rotation), W = B = m g.
"""

import numpy as np

from ..jit import kernel
from ..records import make_record
from .current_seen import add_froude_krylov, add_yaw_current_rate, current_seen_into, held_part
from .kinematics import attitude_trig_into, cross, eta_dot_from_trig, rotation_from_trig, skew
from .kinetics import add_coriolis_times, add_restoring_rotation, rigid_body_mass

CD_TABLE_MAX = 32  # rows of the cross-flow drag table the record can hold

M6 = ("f8", (6, 6))
Remus100Params = np.dtype(
    [
        ("M_RB", *M6),
        ("M", *M6),
        ("M_inv", *M6),
        ("A", "f8", (6,)),
        ("D_lin", "f8", (6,)),
        ("surge_damping_decay", "f8"),
        ("W", "f8"),
        ("B", "f8"),
        ("r_g", "f8", (3,)),
        ("r_b", "f8", (3,)),
        ("rho", "f8"),
        ("length", "f8"),
        ("diameter", "f8"),
        ("S", "f8"),
        ("CD_0", "f8"),
        ("CL_alpha", "f8"),
        ("CD_induced", "f8"),
        ("D_prop", "f8"),
        ("t_prop", "f8"),
        ("advance_factor", "f8"),
        ("KT_0", "f8"),
        ("KT_slope", "f8"),
        ("KQ_0", "f8"),
        ("KQ_slope", "f8"),
        ("roll_moment_scale", "f8"),
        ("A_r", "f8"),
        ("CL_r", "f8"),
        ("x_r", "f8"),
        ("A_s", "f8"),
        ("CL_s", "f8"),
        ("x_s", "f8"),
        ("delta_max", "f8"),
        ("n_max_rpm", "f8"),
        ("n_strips", "i8"),
        ("nu_kin", "f8"),
        ("n_cd", "i8"),
        ("cd_re", "f8", (CD_TABLE_MAX,)),
        ("cd", "f8", (CD_TABLE_MAX,)),
        ("re_critical", "f8"),
        ("kappa_sub", "f8"),
        ("kappa_super", "f8"),
        ("quaternion", "?"),
        ("current_yaw_frame", "?"),
    ]
)
"""REMUS 100 parameters in SI units (rad, rpm for the propeller limit), a numpy dtype.

M_RB about CO; M = M_RB + diag(A), M_inv = M^-1; A: the diagonal added mass; D_lin: the
diagonal linear damping before the surge term is scaled by exp(-surge_damping_decay U_g);
KT(J) = KT_0 + KT_slope J, KQ likewise; advance_factor = 1 - w; CD_induced = 1 / (pi e AR);
cd_re[:n_cd], cd[:n_cd]: 2-D cylinder drag coefficient against Reynolds number;
kappa_sub / kappa_super: its aspect-ratio factor below / above re_critical.
Built by make_remus100_params; the vehicle file is vehicles/remus100.yaml.
"""


def spheroid_mass(density, a, b):
    """m = 4/3 pi rho a b^2, the mass of a prolate spheroid with semi-axes a > b."""
    return 4.0 / 3.0 * np.pi * density * a * b * b


def spheroid_inertia(m, a, b):
    """(I_x, I_y = I_z) of a solid spheroid about its centre: 2/5 m b^2, 1/5 m (a^2 + b^2)."""
    return 0.4 * m * b * b, 0.2 * m * (a * a + b * b)


def lamb_k_factors(a, b):
    """Lamb's k-factors (k1, k2, k') of a prolate spheroid, a > b (Fossen 2021, §8.4.2).

    e = sqrt(1 - (b/a)^2), alpha_0 = 2 (1 - e^2) / e^3 (atanh(e) - e),
    beta_0 = 1/e^2 - (1 - e^2) / e^3 atanh(e), k1 = alpha_0 / (2 - alpha_0),
    k2 = beta_0 / (2 - beta_0), k' = e^4 (beta_0 - alpha_0) /
    ((2 - e^2) (2 e^2 - (2 - e^2)(beta_0 - alpha_0))).
    """
    e = np.sqrt(1.0 - (b / a) ** 2)
    log_term = 0.5 * np.log((1.0 + e) / (1.0 - e))
    alpha_0 = 2.0 * (1.0 - e * e) / e**3 * (log_term - e)
    beta_0 = 1.0 / e**2 - (1.0 - e * e) / e**3 * log_term
    k1 = alpha_0 / (2.0 - alpha_0)
    k2 = beta_0 / (2.0 - beta_0)
    k_prime = e**4 * (beta_0 - alpha_0) / ((2.0 - e * e) * (2.0 * e * e - (2.0 - e * e) * (beta_0 - alpha_0)))
    return k1, k2, k_prime


def make_remus100_params(
    *,
    length,
    diameter,
    spheroid_scale,
    hull_density,
    water_density,
    gravity,
    r_g,
    r_b,
    roll_added_inertia_ratio,
    planform_ratio,
    drag_coefficient,
    oswald_efficiency,
    surge_time_constant,
    sway_time_constant,
    yaw_time_constant,
    roll_damping_ratio,
    pitch_damping_ratio,
    surge_damping_decay,
    propeller_diameter,
    thrust_deduction,
    wake_fraction,
    KT_0,
    KQ_0,
    KT_max,
    KQ_max,
    J_max,
    roll_moment_scale,
    rudder_area,
    rudder_lift_slope,
    rudder_x,
    stern_plane_area,
    stern_plane_lift_slope,
    stern_plane_x,
    fin_angle_max,
    propeller_speed_max_rpm,
    crossflow_strips,
    kinematic_viscosity,
    cd_table,
    kappa_subcritical,
    kappa_supercritical,
    reynolds_critical,
):
    """A Remus100Params record from the vehicle's physical data (SI, rad), as remus100.m builds it.

    kappa_* are (aspect ratio, factor) tables, interpolated here at L/D; cd_table is
    (Reynolds number, Cd) rows. Every number comes from the caller (the vehicle file).
    """
    a = spheroid_scale * length / 2.0
    b = spheroid_scale * diameter / 2.0
    m = spheroid_mass(hull_density, a, b)
    I_x, I_y = spheroid_inertia(m, a, b)
    r_g = np.asarray(r_g, dtype=float)
    r_b = np.asarray(r_b, dtype=float)
    s_g = skew(r_g)
    M_RB = rigid_body_mass(m, r_g, np.diag([I_x, I_y, I_y]) - m * s_g @ s_g)  # I_o = I_g - m S(r_g)^2
    # added mass: imlay61.m uses the mass of the displaced water, rho_w V
    m_w = spheroid_mass(water_density, a, b)
    I_xw, I_yw = spheroid_inertia(m_w, a, b)
    k1, k2, k_prime = lamb_k_factors(a, b)
    A = np.array([m_w * k1, m_w * k2, m_w * k2, roll_added_inertia_ratio * I_xw, k_prime * I_yw, k_prime * I_yw])
    M = M_RB + np.diag(A)
    W = m * gravity
    z_gb = r_g[2] - r_b[2]
    w4 = np.sqrt(W * z_gb / M[3, 3])
    w5 = np.sqrt(W * z_gb / M[4, 4])
    D_lin = np.array(
        [
            M[0, 0] / surge_time_constant,
            M[1, 1] / sway_time_constant,
            M[2, 2] / sway_time_constant,
            2.0 * roll_damping_ratio * w4 * M[3, 3],
            2.0 * pitch_damping_ratio * w5 * M[4, 4],
            M[5, 5] / yaw_time_constant,
        ]
    )
    S = planform_ratio * length * diameter
    aspect = diameter**2 / S
    cd_table = np.asarray(cd_table, dtype=float)
    if cd_table.shape[0] > CD_TABLE_MAX:
        raise ValueError(f"cd_table: at most {CD_TABLE_MAX} rows")
    cd_re = np.zeros(CD_TABLE_MAX)
    cd = np.zeros(CD_TABLE_MAX)
    cd_re[: len(cd_table)] = cd_table[:, 0]
    cd[: len(cd_table)] = cd_table[:, 1]
    slender = length / diameter
    kappa_sub = np.interp(slender, *np.asarray(kappa_subcritical, dtype=float).T)
    kappa_super = np.interp(slender, *np.asarray(kappa_supercritical, dtype=float).T)
    return make_record(
        Remus100Params,
        quaternion=False,
        current_yaw_frame=False,
        M_RB=M_RB,
        M=M,
        M_inv=np.linalg.inv(M),
        A=A,
        D_lin=D_lin,
        surge_damping_decay=surge_damping_decay,
        W=W,
        B=W,
        r_g=r_g,
        r_b=r_b,
        rho=water_density,
        length=length,
        diameter=diameter,
        S=S,
        CD_0=drag_coefficient * np.pi * b * b / S,
        CL_alpha=np.pi * aspect / (1.0 + np.sqrt(1.0 + (aspect / 2.0) ** 2)),
        CD_induced=1.0 / (np.pi * oswald_efficiency * aspect),
        D_prop=propeller_diameter,
        t_prop=thrust_deduction,
        advance_factor=1.0 - wake_fraction,
        KT_0=KT_0,
        KT_slope=(KT_max - KT_0) / J_max,
        KQ_0=KQ_0,
        KQ_slope=(KQ_max - KQ_0) / J_max,
        roll_moment_scale=roll_moment_scale,
        A_r=rudder_area,
        CL_r=rudder_lift_slope,
        x_r=rudder_x,
        A_s=stern_plane_area,
        CL_s=stern_plane_lift_slope,
        x_s=stern_plane_x,
        delta_max=fin_angle_max,
        n_max_rpm=propeller_speed_max_rpm,
        n_strips=int(crossflow_strips),
        nu_kin=kinematic_viscosity,
        n_cd=len(cd_table),
        cd_re=cd_re,
        cd=cd,
        re_critical=reynolds_critical,
        kappa_sub=kappa_sub,
        kappa_super=kappa_super,
    )


@kernel(inline="always")
def _clip(x, limit):
    return min(max(x, -limit), limit)


@kernel()
def cylinder_drag_coefficient(p, v_r, w_r):
    """2-D cross-flow drag coefficient Cd(Re) kappa(L/D), Re = sqrt(v_r^2 + w_r^2) D / nu.

    Cd is interpolated linearly in the table (held at its end values outside it), kappa is
    the sub- or super-critical aspect-ratio factor (DNV-RP-C205; MSS cylinderDrag.m).
    """
    re = np.sqrt(v_r * v_r + w_r * w_r) * p.diameter / p.nu_kin
    n = p.n_cd
    if re <= p.cd_re[0]:
        cd = p.cd[0]
    elif re >= p.cd_re[n - 1]:
        cd = p.cd[n - 1]
    else:
        i = 1
        while p.cd_re[i] < re:
            i += 1
        s = (re - p.cd_re[i - 1]) / (p.cd_re[i] - p.cd_re[i - 1])
        cd = p.cd[i - 1] + s * (p.cd[i] - p.cd[i - 1])
    kappa = p.kappa_sub if re < p.re_critical else p.kappa_super
    return cd * kappa


@kernel(inline="always")
def _add_crossflow(p, nu_r, out):
    """out += cross-flow drag [0, Y, Z, 0, M, N]: strip theory over n_strips midpoints.

    Y = -1/2 rho D Cd_2D sum |v + x r| (v + x r) dx, N = the same weighted by x;
    Z, M likewise with (w + x q) (the cross-flow drag principle; MSS crossFlowDrag.m).
    """
    v, w, q, r = nu_r[1], nu_r[2], nu_r[4], nu_r[5]
    dx = p.length / p.n_strips
    k = 0.5 * p.rho * p.diameter * cylinder_drag_coefficient(p, v, w) * dx
    Y = Z = Mm = N = 0.0
    for i in range(p.n_strips):
        x = -0.5 * p.length + (i + 0.5) * dx
        uh = v + x * r
        uv = w + x * q
        Y -= k * abs(uh) * uh
        Z -= k * abs(uv) * uv
        Mm -= k * x * abs(uv) * uv
        N -= k * x * abs(uh) * uh
    out[1] += Y
    out[2] += Z
    out[4] += Mm
    out[5] += N


@kernel(inline="always")
def _actuator_forces(p, U, ur, vr, wr, u_act):
    """The body force of the propeller, rudder and stern planes (X, Y, Z, K, M, N) at speed U
    over ground and relative velocity (ur, vr, wr), actuator state u_act clipped to its range."""
    rho = p.rho
    delta_r = _clip(u_act[0], p.delta_max)
    delta_s = _clip(u_act[1], p.delta_max)
    n = _clip(u_act[2], p.n_max_rpm) / 60.0  # rps

    # propeller: rho D^4 KT(J) n|n| with KT = KT_0 + KT_slope J, J = V_a / (n D)
    V_a = p.advance_factor * U
    D4 = p.D_prop**4
    if n > 0.0:
        X_prop = rho * D4 * (p.KT_0 * abs(n) * n + p.KT_slope * (V_a / p.D_prop) * abs(n))
        K_prop = rho * D4 * p.D_prop * (p.KQ_0 * abs(n) * n + p.KQ_slope * (V_a / p.D_prop) * abs(n))
    else:  # reverse (braking): J-independent
        X_prop = rho * D4 * p.KT_0 * abs(n) * n
        K_prop = rho * D4 * p.D_prop * p.KQ_0 * abs(n) * n

    # rudder (horizontal plane) and stern planes (vertical plane): lift and induced drag
    q_h = 0.5 * rho * (ur * ur + vr * vr)
    q_v = 0.5 * rho * (ur * ur + wr * wr)
    Y_r = -q_h * p.A_r * p.CL_r * delta_r
    Z_s = -q_v * p.A_s * p.CL_s * delta_s
    X_r = Y_r * delta_r
    X_s = Z_s * delta_s
    return ((1.0 - p.t_prop) * X_prop + X_r + X_s, Y_r, Z_s, p.roll_moment_scale * K_prop, -p.x_s * Z_s, p.x_r * Y_r)


@kernel(inline="always")
def current_yaw_frame_into(rot, v_c_n, r, nu_c, nu_c_dot):
    """MSS remus100.m's current in {b}: nu_c = [V cos(beta - psi), V sin(beta - psi), w_c, 0, 0, 0],
    nu_c_dot = [r v_c, -r u_c, 0, 0, 0, 0], for v_c_n = [V cos beta, V sin beta, w_c].

    psi = atan2(R21, R11) (the zyx yaw of R = rot, as remus100.m reads it from the quaternion);
    r is the yaw rate. nu_c_dot is the time derivative of nu_c for psi_dot = r (level flight).
    """
    h = np.sqrt(rot[0, 0] * rot[0, 0] + rot[1, 0] * rot[1, 0])
    c, s = rot[0, 0] / h, rot[1, 0] / h
    u_c = c * v_c_n[0] + s * v_c_n[1]
    v_c = -s * v_c_n[0] + c * v_c_n[1]
    nu_c[0], nu_c[1], nu_c[2] = u_c, v_c, v_c_n[2]
    nu_c_dot[0], nu_c_dot[1], nu_c_dot[2] = r * v_c, -r * u_c, 0.0
    for i in range(3, 6):
        nu_c[i] = 0.0
        nu_c_dot[i] = 0.0


@kernel(inline="always")
def _current_into(p, rot, v_c_n, nu, nu_c, nu_c_dot):
    if p.current_yaw_frame:
        current_yaw_frame_into(rot, held_part(v_c_n), nu[5], nu_c, nu_c_dot)
        add_yaw_current_rate(rot, v_c_n, nu, nu_c_dot)
    else:
        current_seen_into(rot, v_c_n, nu, nu_c, nu_c_dot)


@kernel(inline="always")
def _add_yaw_frame_current_terms(p, nu, nu_c, nu_c_dot, rhs):
    """rhs += M_RB nu_c_dot + C_RB(omega) nu_c: MSS's M nu_r_dot = ... - C_RB(omega) nu_r form.

    With a = nu_c_dot[:3] + omega x nu_c[:3] this is [m a; m r_g x a] (C_RB of spheroid.m,
    H^T diag(m S(omega), -S(I_g omega)) H, on [nu_c; 0]). It vanishes for the exact derivative
    of a current constant in {n} (nu_c_dot = -omega x nu_c), so the {n} form drops it; the
    yaw-frame nu_c_dot of remus100.m leaves a = [q w_c, -p w_c, p v_c - q u_c].
    """
    m = p.M_RB[0, 0]
    wx, wy, wz = nu[3], nu[4], nu[5]
    cx, cy, cz = cross(wx, wy, wz, nu_c[0], nu_c[1], nu_c[2])
    ax, ay, az = nu_c_dot[0] + cx, nu_c_dot[1] + cy, nu_c_dot[2] + cz
    gx, gy, gz = cross(p.r_g[0], p.r_g[1], p.r_g[2], ax, ay, az)
    rhs[0] += m * ax
    rhs[1] += m * ay
    rhs[2] += m * az
    rhs[3] += m * gx
    rhs[4] += m * gy
    rhs[5] += m * gz


@kernel()
def remus100_actuator_force_into(p, x, u_act, v_c_n, ws, tau):
    """tau (6): the body force the propeller, rudder and stern planes produce at state x under
    actuator state u_act in the current v_c_n: the actuator terms of remus100_nu_dot_into."""
    rot = ws.rot
    attitude_trig_into(x[:6], ws.trig)
    rotation_from_trig(ws.trig, rot)
    nu = x[6:]
    nu_c, nu_r = ws.nu_c, ws.nu_r
    _current_into(p, rot, v_c_n, nu, nu_c, ws.nu_c_dot)
    for i in range(6):
        nu_r[i] = nu[i] - nu_c[i]
    U = np.sqrt(nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2])
    tau[0], tau[1], tau[2], tau[3], tau[4], tau[5] = _actuator_forces(p, U, nu_r[0], nu_r[1], nu_r[2], u_act)


@kernel()
def remus100_nu_dot_into(p, rot, nu, u_act, v_c_n, ws, nu_dot):
    """nu_dot of the REMUS 100 at attitude R = rot ({b} to {n}) under actuator state u_act.

    u_act = [delta_r (rad), delta_s (rad), n (rpm)], clipped to +-delta_max, +-n_max as
    remus100.m does. ws needs nu_c, nu_c_dot, nu_r, rhs, tmp6 (6 each), as workspace.Workspace.
    """
    nu_c, nu_c_dot, nu_r, rhs = ws.nu_c, ws.nu_c_dot, ws.nu_r, ws.rhs
    _current_into(p, rot, v_c_n, nu, nu_c, nu_c_dot)
    for i in range(6):
        nu_r[i] = nu[i] - nu_c[i]
    u, v = nu[0], nu[1]
    ur, vr, wr = nu_r[0], nu_r[1], nu_r[2]
    pp, q, r = nu[3], nu[4], nu[5]
    rho = p.rho
    U = np.sqrt(u * u + v * v + nu[2] * nu[2])
    U_r2 = ur * ur + vr * vr + wr * wr
    alpha = np.arctan2(wr, ur)

    X_act, Y_r, Z_s, K_act, M_act, N_act = _actuator_forces(p, U, ur, vr, wr, u_act)

    # hull lift and drag in flow axes, rotated to {b} by the angle of attack
    CL = p.CL_alpha * alpha
    CD = p.CD_0 + p.CD_induced * CL * CL
    qS = 0.5 * rho * U_r2 * p.S
    F_drag = qS * CD
    F_lift = qS * CL
    ca, sa = np.cos(alpha), np.sin(alpha)

    rhs[0] = X_act - ca * F_drag + sa * F_lift
    rhs[1] = Y_r
    rhs[2] = Z_s - sa * F_drag - ca * F_lift
    rhs[3] = K_act
    rhs[4] = M_act
    rhs[5] = N_act
    _add_crossflow(p, nu_r, rhs)

    # C_A(nu_r) nu_r of m2c(diag(A), nu_r) without the zeroed Munk entries
    A = p.A
    rhs[1] -= -A[2] * wr * pp
    rhs[2] -= A[1] * vr * pp
    rhs[3] -= (A[2] - A[1]) * vr * wr + (A[5] - A[4]) * q * r
    rhs[4] -= (A[3] - A[5]) * pp * r
    rhs[5] -= (A[4] - A[3]) * pp * q

    # linear damping, the surge term fading with the speed over ground
    d = p.D_lin
    rhs[0] -= d[0] * np.exp(-p.surge_damping_decay * np.sqrt(u * u + v * v)) * nu_r[0]
    for i in range(1, 6):
        rhs[i] -= d[i] * nu_r[i]

    # rigid-body Coriolis on the absolute velocity, restoring forces, current term M_A nu_c_dot
    f = ws.tmp6
    for i in range(6):
        f[i] = 0.0
    add_coriolis_times(p.M_RB, nu, f)
    add_restoring_rotation(rot, p.W, p.B, p.r_g, p.r_b, f)
    for i in range(6):
        rhs[i] -= f[i]
    for i in range(3):
        rhs[i] += A[i] * nu_c_dot[i]
    if p.current_yaw_frame:
        _add_yaw_frame_current_terms(p, nu, nu_c, nu_c_dot, rhs)
    else:
        add_froude_krylov(1.0, p.B, p.r_b, rot, v_c_n, rhs)
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += p.M_inv[i, j] * rhs[j]
        nu_dot[i] = acc


@kernel()
def remus100_derivative_into(p, x, u_act, v_c_n, ws, xdot):
    """xdot = [J(eta) nu; nu_dot] of the REMUS 100 for x = [eta(6), nu(6)] (zyx Euler).

    u_act = [delta_r (rad), delta_s (rad), n (rpm)] is the actual actuator state; v_c_n
    the current in {n} (m/s), constant over the step; ws a workspace.make_workspace()
    record (rot, trig, nu_c, nu_c_dot, nu_r, rhs, tmp6 are used). Allocation-free; the caller
    checks the pitch singularity (kinematics.pitch_is_singular) before calling.
    """
    eta = x[:6]
    nu = x[6:]
    rot, trig = ws.rot, ws.trig
    attitude_trig_into(eta, trig)
    rotation_from_trig(trig, rot)
    eta_dot_from_trig(trig, rot, nu, xdot[:6])
    remus100_nu_dot_into(p, rot, nu, u_act, v_c_n, ws, xdot[6:])


def remus100_derivative(x, u_act, params, v_c_n=(0.0, 0.0, 0.0)):
    """xdot (12) of the REMUS 100: THE reference function other implementations check against.

    x = [x, y, z, phi, theta, psi, u, v, w, p, q, r] (NED, zyx Euler, body FRD; SI, rad);
    u_act = [delta_r (rad), delta_s (rad), n (rpm)], the actual actuator state;
    params: a Remus100Params record (a hull-and-fins vehicle's ``plant_record()``);
    v_c_n = current in {n} (m/s). Allocates; raises ValueError at theta = +-90 deg.
    """
    from ..workspace import make_workspace
    from .kinematics import pitch_is_singular

    x = np.ascontiguousarray(x, dtype=float)
    if pitch_is_singular(x[4]):
        raise ValueError("remus100_derivative: theta is within 1 deg of +-90 deg (T is singular)")
    xdot = np.empty(12)
    remus100_derivative_into(
        params,
        x,
        np.ascontiguousarray(u_act, dtype=float),
        np.ascontiguousarray(v_c_n, dtype=float),
        make_workspace(),
        xdot,
    )
    return xdot
