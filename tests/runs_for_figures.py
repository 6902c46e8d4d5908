"""Short runs of each kind (pose task, path following, thrusters, a circling yaw) shared by the
figure, report and animation tests; each is simulated once per test session."""

import dataclasses
from functools import cache

import numpy as np

import auvguide as ag


@cache
def pose_run():
    """Case 1's first two legs (pose task, paper mode), every 20th step recorded."""
    m = ag.Mission.builtin("case1").with_changes(
        {"waypoints_m": [[0, 0, 0], [20, 20, -30], [60, 120, -30]], "simulation.record_every": 20}
    )
    return ag.simulate(m)


@cache
def path_run():
    """remus100-alos's first two legs (path following, ALOS, switching radius 5 m)."""
    m = ag.Mission.builtin("remus100-alos").with_changes(
        {
            "waypoints_m": [[0, 0, 0], [-20, 200, 10], [-100, 600, 100]],
            "simulation.time_limit_s": 500.0,
            "simulation.record_every": 10,
        }
    )
    return ag.simulate(m)


@cache
def thruster_run():
    """rexrov2-survey's first two legs (six thrusters, RexROV 2's names thruster_0 .. thruster_5)."""
    m = ag.Mission.builtin("rexrov2-survey").with_changes(
        {
            "waypoints_m": [[0, 0, 20], [60, 0, 20], [60, 10, 20]],
            "simulation.time_limit_s": 250.0,
            "simulation.record_every": 20,
        }
    )
    return ag.simulate(m)


def circling(result, turns=5.0):
    """result with a yaw that turns `turns` times (as Case 2's vehicle does: an unwrapped yaw
    reaching thousands of degrees), the desired yaw following it."""
    x = result.x.copy()
    eta_d = result.eta_d.copy()
    x[:, 5] = -np.linspace(0.0, 2.0 * np.pi * turns, len(x))
    eta_d[:, 5] = x[:, 5] - 0.05
    return dataclasses.replace(result, x=x, eta_d=eta_d)
