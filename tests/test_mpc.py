"""The MPC law (core/control/mpc.py, mpc_qp.py; docs/baselines.md §9).

* With no bound active, OSQP's first move is the unconstrained LQ solution of the same problem,
  computed independently by the backward Riccati recursion of the affine model (the state
  augmented with a constant 1).
* With bounds active the first move lies in the box (before clipping) and differs from LQ's.
* In closed loop on the BlueROV2 (eight thrusters) under a current, every solve succeeds, no
  first move leaves the box, and the force the MPC commands is one the thrusters deliver: the
  constrained allocation reproduces it (allocation error at round-off).
"""

import numpy as np
import pytest

from auvguide.batch import variant
from auvguide.core.control.mpc import problem_of
from auvguide.errors import InputError
from auvguide.missions import load_mission
from auvguide.sim import simulate

MPC_OVERRIDES = {"controller.law": "mpc", "gains": None, "simulation.control_period_s": 0.1}


@pytest.fixture(scope="module")
def mission():
    return variant(load_mission("bluerov2-inspection-current"), {**MPC_OVERRIDES, "simulation.time_limit_s": 60.0})


def riccati_first_move(problem, eta, e, e_dot, eta_d_ddot, tau0):
    """f_0 of the finite-horizon LQ problem by the backward Riccati recursion on zeta = [xi, 1]."""
    _, _, b_eta, c = problem.matrices(eta, e, e_dot, eta_d_ddot, tau0)
    n = problem.n
    a_aug = np.eye(13)
    a_aug[:12, :12] = problem.a
    a_aug[:12, 12] = problem.g @ c
    b_aug = np.zeros((13, n))
    b_aug[:12] = problem.g @ b_eta
    q_aug = np.zeros((13, 13))
    q_aug[:12, :12] = problem.q
    r = problem.r * np.eye(n)
    p = q_aug.copy()  # cost-to-go at k = N
    for k in range(problem.horizon - 1, -1, -1):
        gain = np.linalg.solve(r + b_aug.T @ p @ b_aug, b_aug.T @ p @ a_aug)
        if k == 0:
            return -gain @ np.concatenate([e, e_dot, [1.0]])
        p = q_aug + a_aug.T @ p @ (a_aug - b_aug @ gain)


STATE = dict(
    eta=np.array([1.0, 2.0, 5.0, 0.02, -0.03, 0.4]),
    e=np.array([0.05, -0.04, 0.03, 0.01, -0.01, 0.02]),
    e_dot=np.array([0.01, 0.02, -0.01, 0.0, 0.01, -0.01]),
    eta_d_ddot=np.array([0.01, 0.0, 0.0, 0.0, 0.0, 0.0]),
    tau0=np.array([2.0, -1.0, -1.0, 0.05, 0.02, 0.0]),
)


def test_without_active_bounds_it_is_the_lq_solution(mission):
    problem = problem_of(mission)
    f = problem.solve(**STATE)
    assert np.all(f < problem.f_max - 1.0) and np.all(f > problem.f_min + 1.0)  # no bound active
    lq = riccati_first_move(problem, **STATE)
    scale = np.max(np.abs(lq))
    assert scale > 0.1
    assert np.max(np.abs(f[0] - lq)) < 1e-4 * scale


def test_with_active_bounds_the_move_stays_in_the_box(mission):
    problem = problem_of(mission)
    state = {**STATE, "e": np.array([3.0, -2.0, 1.5, 0.2, -0.2, 0.8])}
    before = problem.max_violation
    f = problem.solve(**state)
    lq = riccati_first_move(problem, **state)
    assert np.any(lq > problem.f_max) or np.any(lq < problem.f_min)  # LQ would break the limits
    assert np.all(f[0] <= problem.f_max + 1e-9) and np.all(f[0] >= problem.f_min - 1e-9)
    assert problem.max_violation - before < 1e-4  # OSQP's own move, before the clip, was inside
    at_bound = np.isclose(f[0], problem.f_max, atol=1e-3) | np.isclose(f[0], problem.f_min, atol=1e-3)
    assert at_bound.any()
    assert np.max(np.abs(f[0] - lq)) > 1.0


def test_closed_loop_respects_the_thruster_limits():
    mission = variant(load_mission("bluerov2-inspection-current"), {**MPC_OVERRIDES, "simulation.time_limit_s": 60.0})
    result = simulate(mission)
    stats = problem_of(mission).stats()
    samples = int(round(result.t[-1] / 0.1)) + 1
    assert stats["solves"] == pytest.approx(samples, abs=1)
    assert set(stats["statuses"]) == {"solved"}
    assert stats["max_violation_N"] < 1e-4
    assert result.metrics["max_allocation_error_N_Nm"] < 1e-9  # every commanded force was deliverable
    n = problem_of(mission).n
    for i in range(1, n + 1):
        lower, upper = result.actuator_limits[f"thruster_{i}"]
        command = result.actuators[:, result.actuator_columns.index(f"f{i}_cmd_N")]
        assert np.all(command <= upper + 1e-9) and np.all(command >= lower - 1e-9)
    assert result.metrics["max_cross_track_m"] < 0.5  # and it tracks


def test_refused_without_thrusters_or_without_a_control_period():
    with pytest.raises(InputError, match="thrusters"):
        variant(load_mission("case1-smooth"), MPC_OVERRIDES)
    with pytest.raises(InputError, match="control_period_s"):
        variant(load_mission("bluerov2-inspection-current"), {"controller.law": "mpc", "gains": None})
