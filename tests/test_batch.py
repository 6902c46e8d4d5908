"""Batch runs equal single runs of the same variants exactly; record_every keeps the samples it
says it keeps and changes no dynamics."""

import numpy as np
import pytest

from auvguide.batch import run_batch, variant
from auvguide.errors import InputError
from auvguide.sim import simulate

SHORT = {"simulation.time_limit_s": 150.0}
VARIANTS = [  # case1-current (Gauss-Markov current, PID, smooth reference), 150 s each
    {},
    {"current.seed": 7},
    {"current.seed": 8, "initial_state.position_m": [2.0, -1.0, -0.5]},
    {"initial_state.position_m": [-3.0, 4.0, 1.0]},
    {"gains.natural_frequency_rad_s": [0.7, 0.7, 0.7, 1.2, 1.2, 1.2]},
    {"controller.mass_scale": 1.2, "current.seed": 9},
]

SCALARS = ("status", "steps")
ARRAYS = ("hit_time", "closest", "saturated_fraction", "integral_saturated_fraction")


def missions():
    return [variant("case1-current", {**SHORT, **v}) for v in VARIANTS]


def assert_same_outcome(a, b):
    for name in SCALARS:
        assert getattr(a, name) == getattr(b, name), (name, getattr(a, name), getattr(b, name))
    for name in ARRAYS:
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True), name
    assert_same_metrics(a, b)


def assert_same_metrics(a, b):
    """Every run and leg metric of the table, equal to the last bit (NaN equal to NaN)."""
    assert a.metrics.keys() == b.metrics.keys()
    for name, value in a.metrics.items():
        other = b.metrics[name]
        assert value == other or (value != value and other != other), name
    for name, values in a.leg_metrics.items():
        assert np.array_equal(values, b.leg_metrics[name], equal_nan=True), name


def test_variant_applies_and_validates_overrides():
    m = variant(
        "case1-current",
        {"current.seed": 7, "controller.mass_scale": 1.2, "initial_state.position_m": [2.0, -1.0, -0.5]},
    )
    assert m.seed == 7 and m.spec.controller.mass_scale == 1.2
    assert np.array_equal(m.x0[:3], [2.0, -1.0, 0.5])  # paper frame: z flipped to NED
    base = variant("case1-current", {})
    assert m.controller_vehicle.model().M[0, 0] == pytest.approx(1.2 * base.controller_vehicle.model().M[0, 0])
    assert m.vehicle.model().M[0, 0] == base.vehicle.model().M[0, 0]  # the plant is untouched
    with pytest.raises(InputError, match="mass_scale"):
        variant("case1-current", {"controller.mass_scale": -1.0})
    with pytest.raises(InputError, match="unknown field"):
        variant("case1-current", {"current.sead": 7})


@pytest.mark.slow
def test_batch_equals_single_runs_exactly():
    ms = missions()
    parallel = run_batch(ms, workers=2)
    serial = run_batch(missions(), workers=1)
    singles = [simulate(m) for m in missions()]  # recording the series changes nothing either
    assert len(parallel) == len(serial) == len(singles) == len(VARIANTS)
    one_every = ms[0].loop.record_every
    for p, s, one in zip(parallel, serial, singles):
        assert_same_outcome(p, one)
        assert_same_outcome(s, one)
        assert len(p.t) == 0 and len(one.t) == len(kept_steps(one.steps, one_every))
    # the variants really differ (so a mix-up of the order would be caught)
    efforts = [r.metrics["control_effort_N_s"] for r in singles]
    assert len(set(efforts)) == len(efforts)
    assert len({tuple(r.closest) for r in singles}) == len(singles)
    # and a second parallel batch, in reverse order, gives the same results in its own order
    again = run_batch(list(reversed(missions())), workers=2)
    for p, r in zip(parallel, reversed(again)):
        assert_same_outcome(p, r)


def test_batch_progress_is_called_once_per_run():
    calls = []
    run_batch(missions()[:3], workers=2, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(1, 3), (2, 3), (3, 3)]


SERIES = ("x", "eta_d", "e", "tau", "tau_eta", "v_c", "active")


@pytest.mark.slow
@pytest.mark.parametrize(
    "overrides,k",
    [
        ({"simulation.time_limit_s": 60.0, "simulation.stop_when_done": False}, 7),  # 6000 steps, 7 does not divide
        ({}, 25),  # the whole mission, stops when done
        ({"simulation.time_limit_s": 60.0, "simulation.control_period_s": 0.05}, 3),  # zero-order hold of 5 steps
    ],
)
def test_record_every_keeps_every_kth_sample_and_changes_nothing(overrides, k):
    """record_every = k records the steps j with j % k == 0, j = 0 .. steps, and the final step:
    t = 0, k dt, 2 k dt, ..., steps dt, each equal to that step of the record_every = 1 run."""
    full = simulate(variant("case1-current", {**overrides, "simulation.record_every": 1}))
    sparse = simulate(variant("case1-current", {**overrides, "simulation.record_every": k}))
    assert_same_outcome(full, sparse)
    assert len(full.t) == full.steps + 1
    steps_kept = kept_steps(full.steps, k)
    assert len(sparse.t) == len(steps_kept)
    assert np.array_equal(sparse.t, steps_kept * full.dt)  # t = j dt exactly, as the kernel computes it
    assert np.array_equal(full.t, np.arange(full.steps + 1) * full.dt)
    for name in SERIES:
        assert np.array_equal(getattr(sparse, name), getattr(full, name)[steps_kept]), name
    # the sparse run really is sparse and the current really moved
    assert len(sparse.t) < len(full.t) and np.ptp(full.v_c[:, 0]) > 0


def kept_steps(steps, k):
    """The steps record_every = k keeps: every k-th from 0, and the last."""
    return np.union1d(np.arange(0, steps + 1, k), [steps])


def test_record_every_larger_than_the_run():
    """Only the initial and the final state are kept when k exceeds the number of steps."""
    m = variant(
        "case1-current",
        {"simulation.time_limit_s": 1.0, "simulation.stop_when_done": False, "simulation.record_every": 1000},
    )
    r = simulate(m)
    assert r.steps == 100 and len(r.t) == 2 and r.t[0] == 0.0 and r.t[1] == 100 * m.loop.dt
    assert np.array_equal(r.x[0], m.x0)
    assert np.array_equal(r.x[1], simulate(variant(m, {"simulation.record_every": 1})).x[-1])
