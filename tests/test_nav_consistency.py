"""Filter consistency on a closed-loop trajectory with the tactical (FOG) grade, whose
accelerometers' scale-factor error (500 ppm, 0.5 mg on gravity) is ten times their bias
instability: the filter estimates it as a state (docs/model.md §10.6). Treated as a slow bias,
as before, the attitude NEES averaged 14 and 35 on two seeds of this trajectory (3 expected)."""

import dataclasses

import numpy as np
import pytest
from scipy.stats import chi2

from auvguide.core.estimation.ins_ekf import make_filter
from auvguide.core.records import replace_record
from auvguide.missions.loader import load_mission
from auvguide.navigation import navigate_result
from auvguide.sensors import build_suite
from auvguide.sim import simulate
from test_ins import perturbed_start

P0 = np.array([0.5, 0.5, 0.5])  # m
V0 = np.array([0.05, 0.05, 0.05])  # m/s
A0 = np.array([0.01, 0.01, 0.02])  # rad
RUNS = 50


@pytest.fixture(scope="module")
def case1_every_step():
    """Case 1 flown by the closed loop (on the truth), recorded at every step, its first 300 s
    (the dive, the first long leg and a turn)."""
    mission = load_mission("case1").with_changes({"simulation.time_limit_s": 300.0})
    mission = dataclasses.replace(
        mission, stages=mission.stages._replace(loop=replace_record(mission.stages.loop, record_every=1))
    )
    return simulate(mission, notice=None)


def test_fog_grade_nees_within_the_chi_square_bounds_on_a_closed_loop_trajectory(case1_every_step):
    """50 runs of the tactical suite (KVH 1775, A50 DVL, Bar30, FOG gyrocompass, USBL) over the
    same closed-loop trajectory, each with its own sensor noise, biases and scale factors and an
    initial error drawn from P0: the average NEES over the runs at each 10 s of the position,
    velocity and attitude blocks lies in the chi-square 95 % interval chi2(3 x 50) / 50 at 85 %
    of the instants or more (95 % expected; the filter is an EKF on a linearised model), and
    their time average within the bounds of all the samples."""
    result = case1_every_step
    sensors = build_suite(result.dt, 60.0, "kvh-1775", "waterlinked-a50", "bar30", "fog-gyrocompass", "usbl")
    filt = make_filter(sensors, P0, V0, A0)
    every = slice(1000, None, 1000)
    nees = []
    for seed in range(RUNS):
        x0_hat = perturbed_start(result.x[0], np.random.default_rng(20_000 + seed))
        nav = navigate_result(result, sensors, filt, seed=seed, x0_hat=x0_hat)
        nees.append(nav.nees[every, :3])
    anees = np.array(nees).mean(axis=0)  # (instants, 3)
    lo, hi = chi2.ppf([0.025, 0.975], 3 * RUNS) / RUNS
    for block, name in enumerate(("position", "velocity", "attitude")):
        inside = np.mean((anees[:, block] >= lo) & (anees[:, block] <= hi))
        assert inside >= 0.85, (name, inside, anees[:, block])
        assert lo <= anees[:, block].mean() <= hi, (name, anees[:, block].mean())
