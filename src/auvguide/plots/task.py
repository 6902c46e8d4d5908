"""What a run's figures and report show is chosen by its task: the guidance mode's registry entry
says ``task`` ("pose": track eta_d toward each waypoint; "path": follow the legs), and the hit
radius is the mode's own (the acceptance radius of the pose task, the switching radius of path
following). The vertical axis of a 3-D view is labelled in the frame the mission file used
(``frame: paper``: z up, as the paper's; ``ned``: z down, drawn as the height -z)."""

from ..core.guidance import MODES

POSE, PATH = "pose", "path"


def mode_name(result) -> str:
    """The run's guidance mode (its mission's ``reference.mode``; "paper" when not recorded)."""
    reference = (getattr(result, "settings", None) or {}).get("reference") or {}
    return str(reference.get("mode", "paper"))


def run_task(result) -> str:
    """ "path" or "pose": the task trait of the run's guidance mode (core/guidance registry).

    A mode that is not registered in this process (a plug-in not imported) counts as pose."""
    name = mode_name(result)
    if name in MODES:
        return str(MODES[name].trait("task", POSE))
    return POSE


def radius_label(result) -> str:
    """What the hit radius is for the run's task, with its value: "switching radius 5 m" or
    "acceptance radius 0.1 m"."""
    what = "switching radius" if run_task(result) == PATH else "acceptance radius"
    return f"{what} {float(result.hit_radius_m):g} m"


def height_label(result, tex=False) -> str:
    """Label of a 3-D view's upward vertical axis (-z of NED) in the mission file's frame: the
    paper frame's z (up) for a ``frame: paper`` mission, else the height -z of NED."""
    frame = (getattr(result, "settings", None) or {}).get("frame", "ned")
    minus = "$-z$" if tex else "\u2212z"
    z = "$z$" if tex else "z"
    if frame == "paper":
        return f"{z} (m, paper frame: up, {minus} of NED)"
    return f"height {minus} (m, up; NED {z} is depth)"
