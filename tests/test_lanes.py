"""The lane kernels (core/lanes, batch_lanes.py; docs/scale.md): equal to the scalar loop to
round-off for every vehicle of a batch, SIMD in the generated code, chosen by the registries."""

import re

import numpy as np
import pytest
from numba import njit

from auvguide.batch import run_batch, variant
from auvguide.batch_lanes import lane_law, lane_plant, run_lanes_with_states, split_lanes
from auvguide.core.control.computed_torque import ComputedTorqueSettings
from auvguide.core.dynamics.model import VehicleModel
from auvguide.core.lanes import LANE_LAWS, LANE_PLANTS
from auvguide.core.lanes.trig import sincos
from auvguide.sim import simulate


def test_sincos_is_the_library_s_to_round_off():
    rng = np.random.default_rng(3)
    x = np.concatenate([np.linspace(-20.0, 20.0, 40001), rng.uniform(-1e5, 1e5, 20000), [0.0, -0.0, np.pi / 4]])
    s, c = np.array([sincos(v) for v in x]).T
    assert np.max(np.abs(s - np.sin(x))) <= 2.3e-16
    assert np.max(np.abs(c - np.cos(x))) <= 2.3e-16
    # the octants: exact signs at the quarter turns
    for k in range(-8, 9):
        s, c = sincos(k * np.pi / 2)
        assert abs(s - np.sin(k * np.pi / 2)) < 1e-15 and abs(c - np.cos(k * np.pi / 2)) < 1e-15


def _variants():
    """Case 1 and its variants: three guidance modes, with and without a current, varied seeds,
    controller masses, gains, starts, saturation and stop times (masking), 11 vehicles (a
    partly idle block)."""
    out = []
    for i in range(11):
        base = ("case1", "case1-smooth", "case1-current")[i % 3]
        changes = {
            "simulation.time_limit_s": 20.0 + 7.0 * i,
            "controller.mass_scale": 0.85 + 0.03 * i,
            "initial_state.position_m": [0.5 * i, -0.3 * i, 0.2 * i],
            "gains.natural_frequency_rad_s": [0.6 + 0.02 * i] * 3 + [1.0, 1.0, 1.0],
        }
        if base == "case1-current":
            changes["current.seed"] = 100 + i
        if i == 4:
            changes["simulation.stop_when_done"] = False
        out.append(variant(base, changes))
    return out


@pytest.fixture(scope="module")
def runs():
    missions = _variants()
    lanes, final = run_lanes_with_states(missions, workers=2)
    scalar = [simulate(m, notice=None) for m in missions]
    return missions, lanes, final, scalar


def test_every_vehicle_equals_its_scalar_run(runs):
    missions, lanes, final, scalar = runs
    worst_state, worst_metric = 0.0, 0.0
    for m, a, x, b in zip(missions, lanes, final, scalar, strict=True):
        assert (a.status, a.steps) == (b.status, b.steps), m.name
        scale = np.maximum(1.0, np.abs(b.x[-1]))
        worst_state = max(worst_state, float(np.max(np.abs(x - b.x[-1]) / scale)))
        for key, value in b.run_metrics.items():
            if value is not None:
                worst_metric = max(worst_metric, abs(a.run_metrics[key] - value) / max(1.0, abs(value)))
        np.testing.assert_array_equal(np.isnan(a.hit_time), np.isnan(b.hit_time))
        np.testing.assert_allclose(a.hit_time, b.hit_time, rtol=0, atol=1e-9)
        np.testing.assert_allclose(a.closest, b.closest, rtol=1e-10, atol=1e-10)
        np.testing.assert_array_equal(a.saturated_fraction, b.saturated_fraction)
    assert worst_state < 1e-10
    assert worst_metric < 1e-10
    assert len({r.steps for r in lanes}) > 3  # the vehicles stopped at different steps


def test_run_batch_uses_the_lanes_and_keeps_the_order(runs):
    missions, lanes, _, _ = runs
    batch = run_batch(missions, workers=2)
    in_lanes, scalar = split_lanes(missions)
    assert len(in_lanes) >= 8 and sorted(in_lanes + scalar) == list(range(len(missions)))
    assert [r.mission for r in batch] == [m.name for m in missions]
    assert [r.steps for r in batch] == [r.steps for r in lanes]
    for a, b in zip(batch, lanes, strict=True):
        for key, value in a.run_metrics.items():
            assert value == pytest.approx(b.run_metrics[key], rel=1e-10, abs=1e-12, nan_ok=True), key


def test_eligibility_comes_from_the_registries():
    assert LANE_PLANTS.for_dtype(VehicleModel).name == "fossen"
    assert LANE_LAWS.for_dtype(ComputedTorqueSettings).name == "computed_torque"
    case1 = variant("case1", {})
    assert lane_plant(case1) is LANE_PLANTS["fossen"] and lane_law(case1) is LANE_LAWS["computed_torque"]
    assert lane_plant(variant("case1", {"simulation.attitude": "quaternion"})) is None
    assert lane_plant(variant("case1", {"simulation.control": "continuous"})) is None
    assert lane_plant(variant("remus100-alos", {})) is None  # hull-and-fins plant: no lane kernel
    few = [variant("case1", {"controller.mass_scale": 1.0 + 0.01 * i}) for i in range(3)]
    assert split_lanes(few) == ([], [0, 1, 2])  # less than a block: the scalar path


@pytest.mark.parametrize("name", ["rk4_lanes", "step_lanes"])
def test_the_loops_over_lanes_are_simd(name):
    from auvguide.core.lanes import computed_torque, fossen
    from auvguide.core.lanes.block import make_blocks

    module = fossen if name == "rk4_lanes" else computed_torque
    function = njit(nogil=True, error_model="numpy")(getattr(module, name).py_func)  # as kernel(), uncached
    b = make_blocks(8)[0]
    args = (b, None, True) if name == "rk4_lanes" else (b, 0.01, None, True)
    function(*args)
    asm = "\n".join(function.inspect_asm().values())
    packed = len(re.findall(r"\tv\w+pd\t", asm))  # vmulpd, vaddpd, vfmadd...pd on ymm/zmm
    scalar = len(re.findall(r"\tv\w+sd\t", asm))
    assert re.search(r"%[yz]mm", asm)
    assert packed > 3 * scalar
