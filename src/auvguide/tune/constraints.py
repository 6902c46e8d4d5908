"""Conditions a trial's gains must meet before it is run; a trial that fails one is pruned.

``damping_margin`` (docs/benchmark.md §2): a law that cancels the damping D(nu) nu at the
ground velocity while the water acts on the relative velocity nu - nu_c feeds back, per
translational axis, 2 d_q |u_c| of the velocity error (the linearisation of d_q |nu - nu_c|
(nu - nu_c) about nu = 0 minus that of d_q |nu| nu). The law's own velocity feedback must
outweigh it:

    m_i k_v,i > 2 d_q,i u_c,max,    i = surge, sway, heave

with m_i the diagonal of the controller's M = M_RB + M_A, d_q,i the plant's quadratic damping,
u_c,max the current's largest speed (its ``max`` bound, else its mean and mean changes) and k_v
the law's velocity gain: K_d on the pose task, K_p on the velocity axes of the path task
(``control.tasks``). Only the computed-torque law is checked: the PID does not cancel the
damping (its K_d is a force gain beside the plant's own damping), and ISMC, the MPC and the fin
autopilot have no such gain.
"""

import numpy as np

from ..core.control.tasks import POSE


def current_speed_max(spec):
    """The largest current speed the mission's current can take (m/s): 0 without a current."""
    current = spec.current
    if current.model == "none":
        return 0.0
    speed = current.speed_m_s
    if speed.max < 1.0e8:
        return float(speed.max)
    return float(max([speed.mean] + [c.mean for c in speed.changes]))


def damping_margin(mission):
    """None if the mission's law meets m k_v > 2 d_q u_c on every translational axis, else a
    line naming the first axis that does not."""
    if mission.entries.law.name != "computed_torque":
        return None
    record = mission.stages.control
    u_c = current_speed_max(mission.spec)
    if u_c == 0.0:
        return None
    gain = np.asarray(record["Kd"] if int(record["task"]) == POSE else record["Kp"], float)[:3]
    m = np.diag(np.asarray(mission.stages.controller_model["M"], float))[:3]
    d_q = np.diag(np.asarray(mission.stages.plant["D_quad"], float))[:3]
    for i, axis in enumerate(("surge", "sway", "heave")):
        need = 2.0 * d_q[i] * u_c
        if not m[i] * gain[i] > need:
            return f"{axis}: m k_v = {m[i] * gain[i]:.3g} N s/m is not above 2 d_q u_c = {need:.3g} N s/m"
    return None


CHECKS = {"damping_margin": damping_margin}
