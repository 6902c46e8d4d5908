"""The pieces behind the campaign's guarantees: far-tail truncated normals, size limits that act
at once, grid points from the run index, diverged runs out of the statistics, dotted paths,
the signal guard and atomic writes."""

import math
import os
import signal
import time
from itertools import product

import numpy as np
import pytest
import yaml
from scipy.special import erfcx
from scipy.stats import truncnorm

from auvguide.campaign import load_campaign
from auvguide.campaign.distributions import Distribution, truncated_normal_ppf
from auvguide.campaign.runner import _missing
from auvguide.campaign.sampling import grid_point, grid_size, parameter_rng
from auvguide.campaign.statistics import summarize
from auvguide.core.status import MESSAGES, NON_FINITE
from auvguide.errors import InputError
from auvguide.io import atomic_file
from auvguide.missions import load_mission, paths
from auvguide.signals import interrupts

BASE = {
    "name": "limits",
    "mission": "case1-current",
    "runs": 10,
    "seed": 3,
    "parameters": {"controller.mass_scale": {"uniform": [0.8, 1.2]}},
}


def write(tmp_path, data):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


# ----------------------------------------------------------------------------- truncated normals


def one_sided_moments(a, b):
    """Mean and std of the standard normal truncated to [a, b], a > 0, from the scaled complementary
    error function (no cancellation however far out): with r = exp(-(b^2 - a^2)/2),
    mean = sqrt(2/pi) (1 - r) / (erfcx(a/sqrt2) - r erfcx(b/sqrt2)) and
    E[x^2] = 1 + sqrt(2/pi) (a - r b) / (erfcx(a/sqrt2) - r erfcx(b/sqrt2))."""
    r = math.exp(-(b * b - a * a) / 2)
    z = erfcx(a / math.sqrt(2)) - r * erfcx(b / math.sqrt(2))
    mean = math.sqrt(2 / math.pi) * (1 - r) / z
    second = 1 + math.sqrt(2 / math.pi) * (a - r * b) / z
    return mean, math.sqrt(second - mean * mean)


@pytest.mark.slow
@pytest.mark.parametrize("sigmas", [10.0, 40.0])
def test_truncated_normal_stays_distributed_far_out(sigmas):
    """Bounds 10 and 40 std above the mean: the draws fill [min, max] with the truncated law's own
    mean and spread (a clipped or collapsed sampler puts them all on the bound)."""
    mean, std = 2.0, 0.5
    lo, hi = mean + sigmas * std, mean + (sigmas + 2) * std
    d = Distribution.model_validate({"normal": {"mean": mean, "std": std, "min": lo, "max": hi}})
    x = np.array([d.sample(parameter_rng(7, i, "p")) for i in range(4000)])
    m, s = one_sided_moments(sigmas, sigmas + 2)
    assert x.min() >= lo and x.max() <= hi
    assert np.unique(x).size == x.size  # no draw piles up on a bound
    assert abs(x.mean() - (mean + std * m)) < 4 * std * s / math.sqrt(x.size)
    assert abs(x.std() / (std * s) - 1) < 0.06


@pytest.mark.parametrize(
    "a, b",
    [
        (-np.inf, 0.3),
        (-2.0, 2.0),
        (0.5, np.inf),
        (8.0, 9.0),
        (10.0, 11.0),
        (40.0, 41.0),
        (-41.0, -40.0),
        (-60.0, -39.0),
        (3.0, 50.0),
    ],
)
def test_truncated_normal_quantiles_equal_scipy(a, b):
    u = np.linspace(0.001, 0.999, 999)
    np.testing.assert_allclose(truncated_normal_ppf(u, a, b), truncnorm.ppf(u, a, b), rtol=1e-10, atol=1e-12)


# ----------------------------------------------------------------------------- sizes


@pytest.mark.parametrize(
    "change",
    [
        {"runs": 1_000_000_000_000},
        {"runs": 10_000_001},
        {
            "parameters": {
                f"initial_state.{f}.{i}": {"grid": list(range(100))}
                for f in ("position_m", "velocity_m_s")
                for i in range(3)
            }
        },
    ],
)
def test_sizes_are_refused_at_once(tmp_path, change):
    path = write(tmp_path, {**BASE, **change})
    start = time.perf_counter()
    with pytest.raises(InputError) as info:
        load_campaign(path)
    assert time.perf_counter() - start < 2.0
    assert info.value.field in ("runs", "parameters")
    assert not list(tmp_path.glob("*.sqlite"))


def test_runs_option_is_limited_too():
    with pytest.raises(InputError, match="--runs"):
        load_campaign("case1-robustness", runs=10**12)


def test_grid_point_is_the_product_in_order(tmp_path):
    grids = {
        "reference.cruise_speed_m_s": {"grid": [1.0, 1.5, 2.0]},
        "controller.mass_scale": {"grid": [0.9, 1.1]},
        "initial_state.attitude_deg.3": {"grid": [0.0, 10.0, 20.0, 30.0]},
    }
    spec = load_campaign(write(tmp_path, {**BASE, "parameters": grids})).spec
    expected = list(product(*(g["grid"] for g in grids.values())))
    assert grid_size(spec) == len(expected) == 24
    for i, point in enumerate(expected):
        assert [grid_point(spec, i)[k] for k in grids] == list(point)


def test_missing_ids_are_generated():
    assert list(_missing(np.array([0, 2, 5], dtype=np.int64), 7)) == [1, 3, 4, 6]
    assert list(_missing(np.array([], dtype=np.int64), 3)) == [0, 1, 2]
    assert list(_missing(np.arange(4), 4)) == []


# ----------------------------------------------------------------------------- report


def test_report_leaves_diverged_runs_out_of_the_statistics():
    ok = [
        {
            "run_id": i,
            "success": 1,
            "status": "finished",
            "waypoints_hit": 3,
            "max_tracking_error_m": 1.0 + i,
            "max_error_at_hits_m": 0.05,
            "completion_time_s": 100.0 + i,
            "control_effort_N_s": 10.0,
            "samples": "{}",
            "error": None,
        }
        for i in range(4)
    ]
    diverged = {
        **ok[0],
        "run_id": 4,
        "success": 0,
        "status": MESSAGES[NON_FINITE],
        "max_tracking_error_m": 1e137,
        "max_error_at_hits_m": 1e137,
        "completion_time_s": None,
    }
    report = summarize(ok + [diverged], {"name": "x", "runs": "5"})
    m = report["metrics"]["max_tracking_error_m"]
    assert report["diverged_excluded"] == 1 and m["diverged_excluded"] == 1
    assert m["count"] == 4 and m["mean"] == pytest.approx(2.5) and m["max"] == 4.0
    assert report["metrics"]["completion_time_s"]["diverged_excluded"] == 0  # successful runs only
    assert report["success_rate"] == pytest.approx(0.8) and report["statuses"][MESSAGES[NON_FINITE]] == 1


# ----------------------------------------------------------------------------- dotted paths


def test_paths_components_scale_and_offset():
    data = load_mission("case1-current").spec.model_dump(mode="json")
    assert paths.split("gains.natural_frequency_rad_s[3]") == ("gains.natural_frequency_rad_s", (2,))
    assert paths.split("initial_state.attitude_deg.2") == ("initial_state.attitude_deg", (1,))
    assert paths.get(data, "current.speed_m_s.mean") == 0.4
    assert paths.get(data, "gains.damping_ratio[4]") == 1.0
    assert paths.scale(data, "gains.natural_frequency_rad_s", 2.0) == pytest.approx(
        [2 * w for w in data["gains"]["natural_frequency_rad_s"]]
    )
    assert paths.offset(data, "initial_state.position_m", [1.0, 2.0, 3.0]) == [1.0, 2.0, 3.0]
    with pytest.raises(InputError, match="2 values for a field of 3"):
        paths.offset(data, "initial_state.position_m", [1.0, 2.0])
    folded = paths.fold({"initial_state.attitude_deg[3]": 5.0, "initial_state.attitude_deg.1": 1.0}, data)
    assert folded == {"initial_state.attitude_deg": [1.0, 0.0, 5.0]}
    spec = paths.apply(data, {"gains.natural_frequency_rad_s[1]": 2.0, "current.speed_m_s.mean": 0.45}, "test")
    assert spec.gains.natural_frequency_rad_s[0] == 2.0 and spec.current.speed_m_s.mean == 0.45
    assert paths.get(data, "current.speed_m_s.mean") == 0.4  # the input is untouched
    assert paths.check("controller.mass") and paths.check("initial_state.attitude_deg[4]")
    assert paths.check("controller.mass_scale[1]") and paths.check("current.speed_m_s.mean") is None
    with pytest.raises(InputError, match="simulation.dt_s"):
        paths.apply(data, {"simulation.dt_s": "0.01"}, "test")


# ----------------------------------------------------------------------------- signals and writes


def test_signal_guard_modes():
    with pytest.raises(KeyboardInterrupt):
        with interrupts():
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(1)
    order = []
    with pytest.raises(KeyboardInterrupt):
        with interrupts():
            with interrupts("hold"):
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)
                order.append("held")  # still here: the signal waits for the block's end
            order.append("not reached")
    assert order == ["held"]
    with interrupts("hold", deliver=False) as held:
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.05)
    assert held == [signal.SIGTERM]
    with interrupts("ignore"):
        assert signal.getsignal(signal.SIGINT) == signal.SIG_IGN
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_atomic_file_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "x.json"
    target.write_text("old")
    with pytest.raises(OSError):
        with atomic_file(target) as f:
            f.write("new, half")
            raise OSError(28, "No space left on device")
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["x.json"]
