"""The MPC's quadratic programme, solved by OSQP (docs/baselines.md §9).

Linearised model. With the computed-torque split of the controller's model (``computed_torque``),
the body force is affine in the earth-frame acceleration a = eta_ddot:
tau = M J^-1 (a - J_dot nu) + n(x) = M J^-1 a + tau_0(x), tau_0 the law's force at a = 0. With
tau = B f (the thruster forces f, B the configuration matrix) the pose error e = eta - eta_d obeys

    e_ddot = J M^-1 B f + c,     c = -J M^-1 tau_0 - eta_d_ddot,

and the MPC freezes J, tau_0 and eta_d_ddot at the sample (a model linearised at the present
state) and discretises the double integrator exactly over the step h (the control period):

    xi = [e, e_dot],  xi_{k+1} = A xi_k + G (B_eta f_k + c),  A = [[I, h I], [0, I]],  G = [[h^2/2 I], [h I]].

QP over F = [f_0 .. f_{N-1}] (condensed: the states eliminated, Xi = Phi xi_0 + Gamma (B_bar F + c_bar)):

    min  sum_{k=1..N} xi_k^T Q xi_k + sum_{k=0..N-1} f_k^T R f_k    s.t.  f_min <= f_k <= f_max,

Q = diag(q_pos, q_vel), R = r I: P = 2 (Gamma_B^T Q_bar Gamma_B + R_bar), q = 2 Gamma_B^T Q_bar
(Phi xi_0 + Gamma c_bar). Solved by OSQP (Stellato et al. 2020, Math. Prog. Comp. 12:637) with
fixed settings (no warm start, a fixed rho-adaptation interval), so a solve is a pure function
of its inputs; the first move f_0 is clipped to the box (OSQP's tolerance) and applied as
tau = B f_0. The solve times are kept per problem (``stats``).
"""

import time

import numpy as np

SETTINGS = dict(
    verbose=False,
    eps_abs=1.0e-7,
    eps_rel=1.0e-7,
    max_iter=20000,
    polishing=False,  # (its "not needed" line is printed whatever verbose says)
    warm_starting=False,
    adaptive_rho_interval=25,  # fixed: the default (0) adapts on the measured setup time
)

MAX_TIMES = 200_000  # solve times kept per problem (the statistics use the first ones)


def attitude_jacobian(eta):
    """J(eta) = diag(R(Theta), T(Theta)) of the zyx Euler angles (Fossen 2021, eq. 2.40)."""
    phi, theta, psi = eta[3], eta[4], eta[5]
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    r = np.array(
        [
            [cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st],
            [sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf],
            [-st, ct * sf, ct * cf],
        ]
    )
    t = np.array([[1.0, sf * st / ct, cf * st / ct], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])
    j = np.zeros((6, 6))
    j[:3, :3], j[3:, 3:] = r, t
    return j


class ThrusterMPC:
    """The condensed QP of one mission's MPC (module docstring) and its OSQP solver.

    Parameters
    ----------
    m_inv : (6, 6) array
        The controller's M^-1.
    b : (6, n) array
        The thruster configuration matrix.
    f_min, f_max : (n,) arrays
        Thrust bounds (N).
    horizon : int
        N, prediction steps.
    step_s : float
        h, the prediction step (the control period), s.
    q_pos, q_vel : (6,) arrays
        State weights on e and e_dot (1/m^2, 1/rad^2; s^2/m^2, s^2/rad^2).
    r_force : float
        Weight on each thrust (1/N^2).
    """

    def __init__(self, m_inv, b, f_min, f_max, horizon, step_s, q_pos, q_vel, r_force):
        import osqp
        from scipy import sparse

        self.m_inv, self.b = np.asarray(m_inv, float), np.asarray(b, float)
        self.f_min, self.f_max = np.asarray(f_min, float), np.asarray(f_max, float)
        self.n, self.horizon, self.h = self.b.shape[1], int(horizon), float(step_s)
        n, big_n, h = self.n, self.horizon, self.h
        eye = np.eye(6)
        self.a = np.block([[eye, h * eye], [np.zeros((6, 6)), eye]])
        self.g = np.vstack([0.5 * h * h * eye, h * eye])
        self.q = np.diag(np.concatenate([q_pos, q_vel]))
        self.r = float(r_force)
        powers = [np.eye(12)]
        for _ in range(big_n):
            powers.append(self.a @ powers[-1])
        self.phi = np.vstack(powers[1:])
        self.gamma = np.zeros((12 * big_n, 6 * big_n))
        for k in range(1, big_n + 1):
            for j in range(k):
                self.gamma[12 * (k - 1) : 12 * k, 6 * j : 6 * (j + 1)] = powers[k - 1 - j] @ self.g
        self.q_bar = np.kron(np.eye(big_n), self.q)
        nv = n * big_n
        pattern = sparse.csc_matrix(np.triu(np.ones((nv, nv))))
        cols = np.repeat(np.arange(nv), np.diff(pattern.indptr))
        self._p_index = (pattern.indices, cols)
        self.solver = osqp.OSQP()
        self.solver.setup(
            P=pattern,
            q=np.zeros(nv),
            A=sparse.identity(nv, format="csc"),
            l=np.tile(self.f_min, big_n),
            u=np.tile(self.f_max, big_n),
            **SETTINGS,
        )
        self.times = []
        self.statuses = {}
        self.max_violation = 0.0  # N: the largest excess of OSQP's first move over the box, before clipping

    def matrices(self, eta, e, e_dot, eta_d_ddot, tau0):
        """(P, q, B_eta, c) of the QP at this sample (P dense and symmetric)."""
        j = attitude_jacobian(eta)
        b_eta = j @ self.m_inv @ self.b
        c = -j @ self.m_inv @ np.asarray(tau0, float) - np.asarray(eta_d_ddot, float)
        xi0 = np.concatenate([e, e_dot])
        gamma_b = self.gamma @ np.kron(np.eye(self.horizon), b_eta)
        offset = self.phi @ xi0 + self.gamma @ np.tile(c, self.horizon)
        p = 2.0 * (gamma_b.T @ self.q_bar @ gamma_b + self.r * np.eye(self.n * self.horizon))
        q = 2.0 * gamma_b.T @ (self.q_bar @ offset)
        return p, q, b_eta, c

    def solve(self, eta, e, e_dot, eta_d_ddot, tau0):
        """The thrust sequence F (N x n) minimising the QP (OSQP), its first move clipped to the box.

        BLAS runs on one thread here: for matrices this small its threads only contend with the
        simulation's processes (measured: 19 ms instead of 0.5 ms per build on a loaded machine)."""
        with _blas_controller().limit(limits=1, user_api="blas"):
            p, q, _, _ = self.matrices(eta, e, e_dot, eta_d_ddot, tau0)
            t0 = time.perf_counter()
            self.solver.update(Px=p[self._p_index], q=q)
            res = self.solver.solve(raise_error=False)
            elapsed = time.perf_counter() - t0
        if len(self.times) < MAX_TIMES:
            self.times.append(elapsed)
        status = str(res.info.status)
        self.statuses[status] = self.statuses.get(status, 0) + 1
        x = res.x
        if x is None or not np.all(np.isfinite(x)):  # not solved: no thrust rather than garbage
            x = np.zeros(self.n * self.horizon)
        f = x.reshape(self.horizon, self.n)
        excess = max(float(np.max(f[0] - self.f_max)), float(np.max(self.f_min - f[0])), 0.0)
        self.max_violation = max(self.max_violation, excess)
        f[0] = np.clip(f[0], self.f_min, self.f_max)
        return f

    def stats(self):
        """Solve-time statistics (s): count, mean, median, p95, max; and the solver statuses."""
        t = np.asarray(self.times)
        if t.size == 0:
            return {"solves": 0, "statuses": dict(self.statuses)}
        return {
            "max_violation_N": self.max_violation,
            "solves": int(t.size),
            "mean_s": float(t.mean()),
            "median_s": float(np.median(t)),
            "p95_s": float(np.percentile(t, 95)),
            "max_s": float(t.max()),
            "statuses": dict(self.statuses),
        }


_CONTROLLER = []


def _blas_controller():
    """threadpoolctl's controller of the BLAS thread pools (made once per process)."""
    if not _CONTROLLER:
        from threadpoolctl import ThreadpoolController

        _CONTROLLER.append(ThreadpoolController())
    return _CONTROLLER[0]


PROBLEMS: dict[int, ThrusterMPC] = {}
"""The problems of the missions built in this process, by the key in the law's record (the
latest MAX_PROBLEMS: a campaign's worker builds each run's mission just before running it)."""

MAX_PROBLEMS = 256


def add_problem(key, problem):
    """Register a mission's problem, forgetting the oldest beyond MAX_PROBLEMS (a mission built
    that long ago and run now raises KeyError in its first solve, never a silent wrong force)."""
    PROBLEMS[key] = problem
    while len(PROBLEMS) > MAX_PROBLEMS:
        PROBLEMS.pop(next(iter(PROBLEMS)))


def solve_into(key, eta, e, e_dot, eta_d_ddot, tau):
    """Called from the law's kernel (numba objmode): tau holds tau_0 on entry, B f_0 on return."""
    problem = PROBLEMS[int(key)]
    f = problem.solve(eta, e, e_dot, eta_d_ddot, tau.copy())
    tau[:] = problem.b @ f[0]
