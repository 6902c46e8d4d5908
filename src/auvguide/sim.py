"""Vehicle + mission -> arrays -> the core closed loop -> a Result."""

import hashlib
import json
import sys
import threading
import time
from pathlib import Path

import numba
import numpy as np

from .core import metrics
from .core.actuators import CHANNELS_MAX, channels, limits
from .core.jit import CACHE_DIR
from .core.loop import continuous_input, make_loop_state, plant_attitude, run_closed_loop, run_closed_loop_uncached
from .core.metrics import make_outcome
from .core.recording import empty_record
from .core.records import replace_record
from .core.status import MESSAGES
from .core.workspace import make_workspace
from .missions import load_mission
from .missions.duration import expected_steps, grown_total
from .navigation import navigation_fields
from .results import Result


def allocate(mission, record=True):
    """Record and Outcome arrays sized for the mission (record=False: no time series)."""
    loop = mission.loop
    n_rec = loop.n_steps_max // loop.record_every + 2 if record else 0  # + the final state
    n_wp = len(mission.waypoints)
    out = make_outcome(n_wp, CHANNELS_MAX)
    nav = mission.navigation
    n_nav = len(nav.columns) if nav is not None and record else 0
    return empty_record(n_rec, len(mission.actuator_columns), len(mission.guidance_columns), n_nav), out


def run_kernel(mission, rec, out, record=True, notice=None, navigation=None):
    """Call the core loop for mission. Returns (status, steps, samples).

    notice(line) is called first when the loop must be compiled for this mission's stages
    (no compiled copy in this process or in the kernel cache): one line saying so. navigation:
    the run's Navigation on the estimate (default: a fresh one, ``mission.navigation.make``)."""
    stages = mission.stages
    if not record:
        stages = stages._replace(loop=replace_record(stages.loop, record_every=0))
    rng = np.random.default_rng(mission.seed)
    loop = run_closed_loop if mission.builtin_stages else run_closed_loop_uncached
    states, wsc, ls = mission.make_states(), make_workspace(), make_loop_state()
    args = (
        stages,
        states,
        rng,
        mission.x0,
        rec,
        out,
        make_workspace(),
        wsc,
        ls,
        continuous_input(stages),
        plant_attitude(stages),
    )
    if mission.navigation is not None:  # the loop on the estimate (core/navigation.py)
        if navigation is None:
            navigation = mission.navigation.make(mission.x0, len(mission.waypoints))
        args += (navigation,)
    marker = _compiled_marker(loop, args)
    start = time.perf_counter()
    if marker is not None and notice is not None:
        notice(compile_notice(mission))
    status, steps, n = loop(*args)
    if marker is not None and loop is run_closed_loop:
        _write_marker(marker, time.perf_counter() - start)
    return int(status), int(steps), int(n)


def _compiled_marker(loop, args):
    """None when the loop for these argument types is compiled (in this process, or in the kernel
    cache, as a marker beside it says); else the marker's path, to write once it is."""
    types = tuple(numba.typeof(a) for a in args)
    if types in loop.signatures:
        return None
    marker = Path(CACHE_DIR) / f"loop-{hashlib.sha256(repr(types).encode()).hexdigest()[:20]}.json"
    if loop is run_closed_loop and marker.is_file():
        return None
    return marker


def _write_marker(marker, seconds):
    try:
        marker.parent.mkdir(parents=True, exist_ok=True)
        marker.write_text(json.dumps({"first_call_s": round(seconds, 1)}))
    except OSError:  # a read-only cache: the notice is shown again next time, nothing else changes
        pass


def compile_notice(mission) -> str:
    """The line shown before the loop is compiled for a mission's stages, with the time the last
    compilations took on this machine."""
    e = mission.entries
    what = f"{e.law.name} law, {e.mode.name} guidance, {e.actuators.name} actuators, {e.plant.name} plant"
    seconds = []
    for path in Path(CACHE_DIR).glob("loop-*.json"):
        try:
            seconds.append(float(json.loads(path.read_text())["first_call_s"]))
        except (OSError, ValueError, KeyError, TypeError):
            continue
    estimate = f"about {np.median(seconds):.0f} s, as before on this machine" if seconds else "up to a minute"
    where = (
        "kept in the kernel cache" if mission.builtin_stages else "for this session (a plugin's kernels are not cached)"
    )
    return f"compiling the closed loop for the {what}, once ({estimate}; {where})"


def _stderr(line):
    print(line, file=sys.stderr, flush=True)


def simulate(mission, progress=None, notice=_stderr):
    """Run a mission (a Mission, a built-in name or a file path) and return its Result.

    Parameters
    ----------
    mission : Mission or str
        A Mission, a built-in mission's name or a mission file's path.
    progress : callable, optional
        ``progress(steps_done, steps_expected, waypoints_hit)``, called about ten times a second
        while the run goes (the kernel releases the GIL and runs in a worker thread);
        steps_expected is the steps the mission is expected to take to its last waypoint
        (``missions.duration``), grown as the run passes it, up to the step budget; the last
        call has steps_done == steps_expected.
    notice : callable, optional
        ``notice(line)``, called once before the loop is compiled for this mission's stages
        (default: the line goes to stderr; None: nothing is said).
    """
    mission = load_mission(mission) if not hasattr(mission, "loop") else mission
    rec, out = allocate(mission)
    box = {}
    start = time.perf_counter()
    nav = mission.navigation.make(mission.x0, len(mission.waypoints)) if mission.navigation is not None else None

    def work():
        try:
            box["value"] = run_kernel(mission, rec, out, notice=notice, navigation=nav)
        except BaseException as err:  # re-raised in the caller's thread
            box["error"] = err

    worker = threading.Thread(target=work, daemon=True)
    worker.start()
    total = expected_steps(mission) if progress is not None else 0
    while worker.is_alive():
        worker.join(0.1)
        if progress is not None:
            done = int(out.progress[0])
            total = grown_total(total, done, mission.loop.n_steps_max)
            progress(done, total, int(np.isfinite(out.hit_time).sum()))
    if "error" in box:
        raise box["error"]
    status, steps, n = box["value"]
    if progress is not None:
        progress(steps, steps, int(np.isfinite(out.hit_time).sum()))
    return make_result(mission, status, steps, n, rec, out, time.perf_counter() - start, nav)


def make_result(mission, status, steps, n, rec, out, wall_time=0.0, navigation=None):
    """Result from the kernel's outputs (the first n recorded samples; navigation: the run's
    Navigation on the estimate, for the true miss distances)."""
    run_metrics, leg_metrics = metrics.finalize(out, pose_task=not mission.follows_path)
    names = channels(mission.stages.actuators)
    return Result(
        mission=mission.name,
        vehicle=mission.vehicle.name,
        status=status,
        message=MESSAGES[status],
        waypoints=mission.waypoints.copy(),
        hit_time=out.hit_time.copy(),
        closest=out.closest.copy(),
        saturated_fraction=out.saturated_steps[:6] / max(steps, 1),
        integral_saturated_fraction=out.saturated_steps[6:] / max(steps, 1),
        actuator_saturated_fraction=dict(
            zip(names, (out.actuator_saturated_steps[: len(names)] / max(steps, 1)).tolist())
        ),
        actuator_limits=limits(mission.stages.actuators),
        actuator_columns=mission.actuator_columns,
        actuators=rec.actuators[:n],
        guidance_columns=mission.guidance_columns,
        guidance=rec.guidance[:n],
        run_metrics=run_metrics,
        leg_metrics=leg_metrics,
        steps=steps,
        dt=mission.loop.dt,
        t=rec.t[:n],
        x=rec.x[:n],
        eta_d=rec.eta_d[:n],
        e=rec.e[:n],
        tau=rec.tau[:n],
        tau_eta=rec.tau_eta[:n],
        v_c=rec.v_c[:n],
        active=rec.active[:n],
        settings=mission.settings(),
        current_model=mission.spec.current.model,
        wall_time_s=wall_time,
        hit_radius_m=float(mission.entries.mode.trait("hit_radius")(mission.spec)),
        **navigation_fields(mission, rec, n, navigation, out.closest),
    )
