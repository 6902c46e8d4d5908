"""Figures (matplotlib): a run's figure set, a campaign's figures, and the one way to save them.

    from auvguide.plots import run_figures, save_figures, save
    figs = run_figures(result)          # name -> matplotlib Figure (shown inline in a notebook)
    save_figures(result, "out/")        # the PNG files
    figs.save("paper/", formats=("pdf", "svg", "png"), dpi=300, titles=False)  # for a paper
    save(figs["attitude"], "a.pdf")     # one figure, written atomically (format by suffix)

Modules: :mod:`.run` (a run's figures), :mod:`.campaign` (a campaign's),
:mod:`.decimation` (what long series are drawn with; also used by the HTML report),
:mod:`.style` (shared look, ``save``), :mod:`.task` (which set a run gets). Names are imported on first use, so the
decimation can be used without importing matplotlib.
"""

from importlib import import_module

_PUBLIC = {
    "campaign_figures": "campaign",
    "MAX_PATH_POINTS": "decimation",
    "MAX_POINTS": "decimation",
    "envelope_indices": "decimation",
    "stride_indices": "decimation",
    "save": "style",
    "FORMATS": "style",
    "run_task": "task",
    **dict.fromkeys(
        [
            "FILES",
            "FigureSet",
            "attitude_figure",
            "current_figure",
            "forces_figure",
            "moments_figure",
            "plan_view_figure",
            "position_errors_figure",
            "run_figures",
            "save_figures",
            "thruster_count",
            "thruster_names",
            "wrapped_deg",
            "thrusters_figure",
            "trajectory_figure",
            "track_errors_figure",
            "crab_angles_figure",
            "fins_figure",
        ],
        "run",
    ),
}

__all__ = sorted(_PUBLIC)


def __getattr__(name):
    if name in _PUBLIC:
        value = getattr(import_module(f".{_PUBLIC[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'auvguide.plots' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_PUBLIC))
