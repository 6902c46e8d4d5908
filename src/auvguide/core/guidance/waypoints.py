"""The waypoint manager: which waypoint is active, when it is hit, how close the vehicle came
(docs/model.md §4.3).

One meaning of *hit*: waypoint i is hit, and released, at the first step at which the
vehicle is inside the acceptance radius R of it *and* the reference has arrived at it
(at once in the paper and fixed modes; at the end of the leg's speed profile in the smooth
mode). The next waypoint becomes active at that step. The closest approach is tracked while
a waypoint is active; a run that ends early is stuck on the active waypoint.
"""

import numpy as np

from ..jit import kernel
from .reference import reference_arrived, start_leg


@kernel(inline="always")
def distance3(a, b):
    """||a - b|| of two 3-vectors."""
    return np.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2)


@kernel(inline="always")
def update_waypoints(g, gstate, waypoints, p, t, active, hit_time, closest):
    """Advance the active waypoint active[0] for vehicle position p at time t.

    Returns the largest distance to a waypoint released at this step (-1.0: none released);
    hit_time and closest (n_waypoints) are updated in place."""
    released = -1.0
    n_wp = waypoints.shape[0]
    while active[0] < n_wp:
        i = active[0]
        d = distance3(p, waypoints[i])
        if d < closest[i]:
            closest[i] = d
        if not (d < g.acceptance_radius and reference_arrived(g, gstate, t)):
            break
        hit_time[i] = t
        released = max(released, d)
        active[0] = i + 1
        if i + 1 < n_wp:
            start_leg(gstate, waypoints[i], waypoints[i + 1], t)
    return released


@kernel(inline="always")
def switch_to_leg(leg, switch_radius, x, waypoints, t, active, hit_time, closest):
    """The waypoint manager of a path-following mode, whose guidance has switched to leg leg
    (its active waypoint's index): the closest approach to the active waypoint is tracked, and
    every waypoint it switched past is released now, and hit only if the vehicle came within
    switch_radius of it. Returns the largest distance to a waypoint released at this step
    (-1.0: none)."""
    n_wp = waypoints.shape[0]
    i = active[0]
    if i < n_wp:
        d = distance3(x, waypoints[i])
        if d < closest[i]:
            closest[i] = d
    released = -1.0
    while active[0] < min(leg, n_wp):
        k = active[0]
        if closest[k] <= switch_radius:
            hit_time[k] = t
        released = max(released, distance3(x, waypoints[k]))
        active[0] = k + 1
    return released


@kernel(inline="always")
def leg_ends(waypoints, x0, active, start, end):
    """The straight leg of the active waypoint: from the previous waypoint (the start point
    for the first) to the active one. False when every waypoint has been hit."""
    i = active[0]
    if i >= waypoints.shape[0]:
        return False
    for k in range(3):
        start[k] = x0[k] if i == 0 else waypoints[i - 1, k]
        end[k] = waypoints[i, k]
    return True
