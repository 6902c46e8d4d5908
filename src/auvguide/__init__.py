"""auvguide: nonlinear PD guidance of AUVs through 3-D waypoints on a 6-DOF simulator.

    import auvguide as ag
    m = ag.Mission.builtin("case1-smooth").with_changes({"reference.cruise_speed_m_s": 2.0})
    r = ag.simulate(m)
    r.to_dataframe(angles="deg"); r.waypoints_table(); r.plot()
    runs = ag.run_batch((m.with_changes({"gains.natural_frequency_rad_s[1]": w}) for w in (0.1, 0.2)), record=True)
    runs.to_dataframe(); runs.timeseries(); runs.plot()   # one row a run; long format; overlay
    ag.write_report(r, "out/")          # out/report.html, rotatable and scrubbable
    from auvguide.animate import animate; animate(r, "out/run.gif")

The names below are imported on first use, so ``import auvguide`` stays cheap.
"""

from importlib import import_module

from ._version import __version__

_PUBLIC = {
    "InputError": "errors",
    "Mission": "missions",
    "builtin_missions": "missions",
    "load_mission": "missions",
    "simulate": "sim",
    "Result": "results",
    "load_result": "results",
    "run_batch": "batch",
    "variant": "batch",
    "rerun_campaign": "campaign.reruns",
    "write_report": "report",
}

_SUBPACKAGES = ("plots", "report", "campaign")  # ag.plots.save_figures(...) without an import

__all__ = ["__version__", *_PUBLIC]


def __getattr__(name):
    if name in _PUBLIC:
        value = getattr(import_module(f".{_PUBLIC[name]}", __name__), name)
        globals()[name] = value
        return value
    if name in _SUBPACKAGES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'auvguide' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_PUBLIC) | set(_SUBPACKAGES))
