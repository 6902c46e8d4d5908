"""The simulated figures of docs/thrusters.md, re-run by the scripts that produce them
(benchmarks/thrusters.py, benchmarks/allocation.py) and compared with the page's text."""

import importlib.util
import re
from pathlib import Path

import numpy as np
import pytest

from auvguide.vehicles import load_vehicle

ROOT = Path(__file__).resolve().parents[1]
TEXT = " ".join((ROOT / "docs" / "thrusters.md").read_text().split())  # line breaks as spaces


def _script(name):
    spec = importlib.util.spec_from_file_location(f"benchmark_{name}", ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


thrusters = _script("thrusters")


def says(fragment):
    assert fragment in TEXT, f"docs/thrusters.md does not say {fragment!r}"


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle("bluerov2-heavy")


@pytest.mark.slow
def test_top_speed_and_its_instability(vehicle):
    top = thrusters.top_speed(vehicle)
    says(f"**F_max = {top['F_max_N']:.2f} N**")
    says(f"is **u = {top['u_closed_form_m_s']:.4f} m/s**")
    says(f"is at **{top['u_open_loop_6s_m_s']:.4f} m/s** after 6 s")
    growth, _, states = thrusters.linearised_eigenvalues(vehicle, top["u_closed_form_m_s"], top["tau"])
    assert {"w", "theta"} <= set(states) and not {"u", "v", "psi"} & set(states)
    says(f"a real eigenvalue of **{growth:+.2f} s⁻¹** in heave and pitch")
    over = thrusters.pitch_over(vehicle, top["tau"])
    assert over["ideal_s"] is None
    says(f"pitches the vehicle past {thrusters.PITCH_OVER_DEG:g}° at **{over['thrusters_s']:.2f} s**")


def test_lag_errors(vehicle):
    lag = thrusters.lag_errors(vehicle)
    says(
        f"surge-speed error of **{lag['mean']['at_0.07s_m_s']:.1e} m/s** at 0.07 s and "
        f"**{lag['mean']['max_m_s']:.1e} m/s** at most over 3 s"
    )
    says(
        f"leaves **{lag['end_of_step']['at_0.07s_m_s']:.1e} m/s** at 0.07 s "
        f"({100 * lag['terminal_speed_fraction']:.1f} % of the top speed)"
    )
    says(f"would leave **{lag['stage_times']['at_0.07s_m_s']:.1e} m/s**")


@pytest.mark.slow
def test_allocation_residual_gaps():
    """Gaps at rounding level: the page's figures within a factor of 3 of a re-run, and the
    page's worst of each vehicle the largest of its kinds."""
    allocation = _script("allocation")
    match = re.search(
        r"BlueROV2 Heavy \*\*(\S+)\*\* \(within reach (\S+), beyond it (\S+), unattainable (\S+)\), "
        r"RexROV2 \*\*(\S+)\*\* \((\S+), (\S+)\)",
        TEXT,
    )
    assert match, "the residual gaps sentence"
    stated = [float(x.rstrip(",")) for x in match.groups()]
    measured = []
    for name in ("bluerov2-heavy", "rexrov2"):
        worst = allocation.residual_gaps(name, np.random.default_rng(2))
        measured += [max(worst.values())] + list(worst.values())
    assert stated[0] == max(stated[1:4]) and stated[4] == max(stated[5:])
    for doc, run in zip(stated, measured):
        assert doc / 3 < run < 3 * doc and run < 1e-12, (stated, measured)


def test_limits_bind_when_asked_for_more():
    fast = thrusters.cruise(1.5, 0.3)
    assert fast["hits"] == fast["waypoints"] == 7 and fast["max_error_at_hits_m"] < 0.1
    says(f"the surge force is pinned at **{fast['max_surge_force_N']:.2f} N**")
    says(f"the surge speed tops out at **{fast['max_u_m_s']:.3f} m/s**")
    horizontal = [100 * f for f in fast["saturated_fraction"][:4]]
    says(f"thrusters 1–4 are at a limit **{min(horizontal):.0f}–{max(horizontal):.0f} %** of the run")
    says(
        f"the allocation error reaches **{fast['max_allocation_error_N']:.1f} N** "
        f"(RMS **{fast['rms_allocation_error_N']:.1f} N**)"
    )
    for speed in (1.5, 0.9):
        slow = thrusters.cruise(speed)
        assert max(slow["saturated_fraction"]) == 0.0 and slow["max_allocation_error_N"] < 1e-9
        says(f"the vehicle reaches at most **{slow['max_u_m_s']:.3f} m/s**, and no thruster saturates")
