"""The BlueROV2 Heavy's thruster figures of docs/thrusters.md, measured.

1. Top speed: the largest surge force F_max the eight thrusters give while holding depth and
   attitude (a linear programme over the limits), the speed u* that solves
   X_u u + X_u|u| u|u| = F_max, the open-loop run under exactly that force (ideal actuators)
   at 6 s, the eigenvalues of the plant linearised at that equilibrium, and when the vehicle
   pitches past 10 deg from rest under that force, applied ideally and through the
   constrained allocation and the lags.
2. The lag over a step: a full-thrust step from hover (tests/test_thruster_lag.py) against
   scipy's DOP853 at rtol 1e-12, surge-speed error at 0.07 s and over 3 s (dt = 0.01 s),
   with the actuator stage's force (the lags' mean over each step) and, for comparison,
   with the lags' value at the end of each step held over it and with the exact lag
   evaluated at the plant's RK4 stage times (the lag inside the plant's integration, which
   the loop does not do: it holds the stage's force).
3. bluerov2-inspection asked for more than the thrusters give: cruise at 0.9 and 1.5 m/s,
   with the mission's 0.05 m/s^2 acceleration and with 0.3 m/s^2: hits, peak surge force and
   speed, each thruster's saturated fraction, allocation error; and the largest pitch
   angle of bluerov2-inspection and bluerov2-inspection-current as built in.

Cheap parts (1, 2) are re-run by tests/test_thruster_docs.py against the page's text.
The last line printed is JSON.

    python benchmarks/thrusters.py
"""

import json

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, linprog

from auvguide import Mission, simulate
from auvguide.core.actuators.stage import COLUMNS_MAX
from auvguide.core.actuators.thrusters import MAX_THRUSTERS, make_thruster_state, thrusters_actuator_step
from auvguide.core.dynamics.rates import plant_rate
from auvguide.core.workspace import make_workspace
from auvguide.open_loop import simulate_open_loop
from auvguide.vehicles import load_vehicle

DT = 0.01
PITCH_OVER_DEG = 10.0


@njit(cache=False)
def _rate(model, x, tau, ws, xdot):
    plant_rate(model, x, tau, np.zeros(3), ws, xdot)


def full_thrust(vehicle):
    """(F_max, the thrust forces f_full, the trimmed demand tau = B f_full): the largest surge
    force with sway, roll, pitch, yaw at zero and heave cancelling the excess weight."""
    t = vehicle.thrusters
    B = t.configuration_matrix
    trim = [0.0, -(vehicle.weight - vehicle.buoyancy), 0.0, 0.0, 0.0]
    lp = linprog(-B[0], A_eq=B[1:], b_eq=trim, bounds=list(zip(-t.reverse, t.forward)), method="highs")
    assert lp.status == 0
    return -lp.fun, lp.x, np.concatenate([[-lp.fun], trim])


def top_speed(vehicle):
    F_max, _, tau = full_thrust(vehicle)
    X_u, X_uu = vehicle.linear_damping[0, 0], vehicle.quadratic_damping[0, 0]
    u_star = brentq(lambda u: X_u * u + X_uu * u * abs(u) - F_max, 0.0, 10.0, xtol=1e-15)
    run = simulate_open_loop(vehicle, np.zeros(12), tau, t_final=6.0, dt=DT)
    return {"F_max_N": F_max, "u_closed_form_m_s": u_star, "u_open_loop_6s_m_s": float(run["u"][-1]), "tau": tau}


def linearised_eigenvalues(vehicle, u_star, tau):
    """Eigenvalues of d(x_dot)/dx at x = [0, 0, 0, 0, 0, 0, u*, 0, ...] under tau (central
    differences), and the state components of the eigenvector of the largest real part."""
    model, ws = vehicle.model(), make_workspace()
    x0 = np.zeros(12)
    x0[6] = u_star
    J = np.empty((12, 12))
    plus, minus = np.empty(12), np.empty(12)
    for j in range(12):
        h = 1e-6
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        _rate(model, xp, tau, ws, plus)
        _rate(model, xm, tau, ws, minus)
        J[:, j] = (plus - minus) / (2 * h)
    values, vectors = np.linalg.eig(J)
    k = int(np.argmax(values.real))
    names = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
    weights = np.abs(vectors[:, k]) / np.abs(vectors[:, k]).max()
    return float(values[k].real), float(abs(values[k].imag)), [names[i] for i in np.flatnonzero(weights > 0.1)]


def stage_forces(a, f0, demand, dt, n_steps):
    """The thruster stage's output for a demand held from f0: (force over each step (n, 6),
    the thrusters' commanded forces, the lag state at the end of each step (n, n_thrusters))."""
    n = int(a.n)
    state = make_thruster_state(f0)
    out, out_sat, sat, u = np.zeros(COLUMNS_MAX), np.zeros(MAX_THRUSTERS, np.int64), np.zeros(12, np.int64), np.empty(6)
    forces, ends = np.empty((n_steps, 6)), np.empty((n_steps, n))
    for k in range(n_steps):
        thrusters_actuator_step(a, state, demand, dt, out, out_sat, sat, u)
        forces[k] = u
        ends[k] = state.f[:n]
    return forces, out[6 : 6 + n].copy(), ends


def pitch_over_time(run):
    """First time |theta| exceeds PITCH_OVER_DEG, or None."""
    over = np.flatnonzero(np.abs(np.degrees(run["theta"])) > PITCH_OVER_DEG)
    return float(run.t[over[0]]) if len(over) else None


def pitch_over(vehicle, tau, t_final=60.0):
    """When the vehicle pitches over from rest under tau: ideal and through the thrusters."""
    ideal = simulate_open_loop(vehicle, np.zeros(12), tau, t_final=t_final, dt=DT)
    n_steps = int(round(t_final / DT))
    forces, _, _ = stage_forces(vehicle.thruster_settings("constrained"), None, tau, DT, n_steps)
    through = simulate_open_loop(vehicle, np.zeros(12), forces, t_final=t_final, dt=DT)
    return {"ideal_s": pitch_over_time(ideal), "thrusters_s": pitch_over_time(through)}


def lag_errors(vehicle, t_end=3.0, dt=DT):
    """Surge-speed error of a full-thrust step from hover, at 0.07 s and over t_end, against
    DOP853 (rtol 1e-12): with the stage's force, and with the lags' end-of-step value held."""
    _, _, demand = full_thrust(vehicle)
    B = vehicle.thrusters.configuration_matrix
    hover = np.array([0.0, 0.0, demand[2], 0.0, 0.0, 0.0])
    f_hover = np.linalg.pinv(B) @ hover
    a = vehicle.thruster_settings("constrained")
    T = float(vehicle.thrusters.time_constants[0])
    M = float(np.asarray(vehicle.model().M)[0, 0])
    X_u, X_uu = vehicle.linear_damping[0, 0], vehicle.quadratic_damping[0, 0]
    F = demand[0]
    sol = solve_ivp(
        lambda t, y: [(F * (1 - np.exp(-t / T)) - X_u * y[0] - X_uu * y[0] * abs(y[0])) / M],
        (0.0, t_end),
        [0.0],
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
        dense_output=True,
    ).sol
    n_steps = int(round(t_end / dt))
    forces, _, ends = stage_forces(a, f_hover, demand, dt, n_steps)
    k = int(round(0.07 / dt))
    result = {"u_ref_0.07s_m_s": float(sol(0.07)[0]), "terminal_speed_fraction": None}
    _, f_cmd, _ = stage_forces(a, f_hover, demand, dt, 1)
    at_stage_times = lambda t: B @ (f_cmd + (f_hover - f_cmd) * np.exp(-t / T))
    for label, series in (("mean", forces), ("end_of_step", ends @ B.T), ("stage_times", at_stage_times)):
        run = simulate_open_loop(vehicle, np.zeros(12), series, t_final=t_end, dt=dt)
        error = run["u"] - sol(run.t)[0]
        result[label] = {"at_0.07s_m_s": float(abs(error[k])), "max_m_s": float(np.abs(error).max())}
    result["terminal_speed_fraction"] = result["end_of_step"]["at_0.07s_m_s"] / top_speed(vehicle)["u_closed_form_m_s"]
    return result


def cruise(speed, acceleration=None):
    """bluerov2-inspection at a cruise speed (and acceleration), the whole mission, every step recorded."""
    changes = {"reference.cruise_speed_m_s": speed, "simulation.record_every": 1}
    if acceleration is not None:
        changes["reference.max_acceleration_m_s2"] = acceleration
    r = simulate(Mission.builtin("bluerov2-inspection").with_changes(changes))
    fractions = [r.actuator_saturated_fraction[f"thruster_{j}"] for j in range(1, 9)]
    return {
        "cruise_m_s": speed,
        "max_acceleration_m_s2": acceleration or 0.05,
        "hits": int(np.sum(~np.isnan(r.hit_time))),
        "waypoints": len(r.hit_time),
        "max_surge_force_N": float(r.tau[:, 0].max()),
        "max_u_m_s": float(r.x[:, 6].max()),
        "saturated_fraction": fractions,
        "max_allocation_error_N": r.metrics["max_allocation_error_N_Nm"],
        "rms_allocation_error_N": r.metrics["rms_allocation_error_N_Nm"],
        "max_error_at_hits_m": r.metrics["max_error_at_hits_m"],
    }


def max_pitch_deg(name):
    """The largest |theta| (deg) of a built-in mission, every step recorded."""
    r = simulate(Mission.builtin(name).with_changes({"simulation.record_every": 1}))
    return float(np.degrees(np.abs(r.x[:, 4]).max()))


def main():
    v = load_vehicle("bluerov2-heavy")
    top = top_speed(v)
    growth, frequency, states = linearised_eigenvalues(v, top["u_closed_form_m_s"], top["tau"])
    over = pitch_over(v, top["tau"])
    print(
        f"F_max = {top['F_max_N']:.2f} N, u* = {top['u_closed_form_m_s']:.4f} m/s, "
        f"open loop at 6 s: {top['u_open_loop_6s_m_s']:.4f} m/s"
    )
    print(
        f"linearised at u*: largest real part {growth:+.2f} 1/s (imaginary part {frequency:.2f}), "
        f"mode in {', '.join(states)}"
    )
    print(
        f"|theta| > {PITCH_OVER_DEG:g} deg from rest: ideal force {over['ideal_s']} s, "
        f"through the thrusters {over['thrusters_s']} s"
    )
    lag = lag_errors(v)
    for label in ("mean", "end_of_step", "stage_times"):
        print(
            f"lag, {label:>11}: surge-speed error {lag[label]['at_0.07s_m_s']:.2e} m/s at 0.07 s, "
            f"{lag[label]['max_m_s']:.2e} m/s max over 3 s"
        )
    runs = [cruise(s, acc) for s in (0.9, 1.5) for acc in (None, 0.3)]
    for c in runs:
        print(
            f"cruise {c['cruise_m_s']} m/s, {c['max_acceleration_m_s2']} m/s^2: {c['hits']}/{c['waypoints']} hit, "
            f"surge force <= {c['max_surge_force_N']:.2f} N, u <= {c['max_u_m_s']:.3f} m/s, saturated "
            f"{', '.join(f'{100 * f:.0f}' for f in c['saturated_fraction'])} %, allocation error <= "
            f"{c['max_allocation_error_N']:.1f} N (RMS {c['rms_allocation_error_N']:.1f})"
        )
    pitch = {name: max_pitch_deg(name) for name in ("bluerov2-inspection", "bluerov2-inspection-current")}
    for name, value in pitch.items():
        print(f"{name}: largest |theta| {value:.2f} deg")
    top.pop("tau")
    print(
        json.dumps(
            {
                "top_speed": top,
                "eigenvalue_1_s": growth,
                "eigenvalue_imag_1_s": frequency,
                "unstable_mode": states,
                "pitch_over_s": over,
                "lag": lag,
                "cruise": runs,
                "max_pitch_deg": pitch,
            }
        )
    )


if __name__ == "__main__":
    main()
