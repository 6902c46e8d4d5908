"""The physics of a non-uniform current (docs/model.md §2.2): a neutrally buoyant vehicle with no
velocity relative to the water and no control drifts with it, so it follows the flow's
streamlines (a steady field) or the wave's particle orbits, whose size decays as e^(-k z)."""

import math

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from auvguide.core.dynamics.integrator import held_input_into, rk4_step
from auvguide.core.dynamics.kinematics import rotation_into
from auvguide.core.dynamics.kinetics import rigid_body_mass
from auvguide.core.dynamics.model import make_model
from auvguide.core.environment.ocean import make_ocean_state, ocean_into
from auvguide.core.environment.ocean_record import ocean_record
from auvguide.core.environment.ocean_section import Waves
from auvguide.core.environment.section import Current
from auvguide.core.workspace import make_workspace

G = 9.81


def neutral_vehicle():
    """120 kg, its weight equal to its buoyancy, CG = CB = CO, with added mass and damping."""
    m = 120.0
    M_RB = rigid_body_mass(m, np.zeros(3), np.diag([5.0, 30.0, 30.0]))
    M_A = np.diag([10.0, 60.0, 60.0, 1.0, 20.0, 20.0])
    D_lin = np.diag([20.0, 50.0, 50.0, 5.0, 20.0, 20.0])
    D_quad = np.diag([10.0, 40.0, 40.0, 2.0, 10.0, 10.0])
    return make_model(M_RB, M_A, D_lin, D_quad, m * G, m * G, np.zeros(3), np.zeros(3))


@njit
def drift(model, env, estate, x0, dt, n, ws, held):
    """States of n uncontrolled RK4 steps; held: the current at the start, held (as for a
    uniform current) instead of sampled at each stage."""
    out = np.empty((n + 1, 12))
    x, xn, tau, v_c = x0.copy(), np.empty(12), np.zeros(6), np.zeros(3)
    seen = np.zeros((5, 3))
    out[0] = x
    for k in range(n):
        t = k * dt
        if held:
            ocean_into(env, estate, x[0], x[1], x[2], t, seen)
            for i in range(3):
                v_c[i] = seen[0, i]
            rk4_step(model, x, held_input_into(tau, ws), v_c, dt, ws, xn)
        else:
            rk4_step(model, x, held_input_into(tau, ws), (env, estate, v_c, t), dt, ws, xn)
        x[:] = xn
        out[k + 1] = x
    return out


def at_rest_in_the_water(env, estate, position, yaw, t=0.0):
    """x0 with nu = [R^T v_c(p0, t); 0]: no velocity relative to the water."""
    seen = np.zeros((5, 3))
    ocean_into(env, estate, position[0], position[1], position[2], t, seen)
    R = np.zeros((3, 3))
    rotation_into(0.0, 0.0, yaw, R)
    return np.concatenate([position, [0.0, 0.0, yaw], R.T @ seen[0], np.zeros(3)])


B = np.array([0.3, 0.1, 0.0])
A = np.array([[0.0, 0.003, 0.0], [-0.002, 0.001, 0.0], [0.0, 0.0, 0.0]])  # strain and rotation


def linear_field_state():
    t, z, n, e = np.array([0.0]), np.array([0.0, 100.0]), np.linspace(-400, 600, 6), np.linspace(-400, 600, 6)
    N, E = np.meshgrid(n, e, indexing="ij")
    v = np.zeros((1, 2, 6, 6, 3))
    v[..., 0] = B[0] + A[0, 0] * N + A[0, 1] * E
    v[..., 1] = B[1] + A[1, 0] * N + A[1, 1] * E
    return make_ocean_state((t, z, n, e, v))


def test_drifting_vehicle_follows_the_streamlines():
    env, estate, model = ocean_record(Current(), grid_path="/nowhere.nc"), linear_field_state(), neutral_vehicle()
    p0 = np.array([10.0, 20.0, 15.0])
    x0 = at_rest_in_the_water(env, estate, p0, yaw=0.7)
    dt, n = 0.05, 4000  # 200 s, some 80 m along a curving streamline
    xs = drift(model, env, estate, x0, dt, n, make_workspace(), False)
    ref = solve_ivp(
        lambda t, p: B + A @ p, (0.0, n * dt), p0, t_eval=np.arange(0, n + 1, 400) * dt, rtol=1e-12, atol=1e-12
    )
    np.testing.assert_allclose(xs[::400, :3], ref.y.T, atol=1e-6)
    assert abs(xs[-1, 3:6] - x0[3:6]).max() < 1e-9  # nothing turns it
    assert np.linalg.norm(ref.y[:2, -1] - ref.y[:2, 0]) > 50.0
    # the same vehicle under the current held over each step (the uniform model's form) strays
    held = drift(model, env, estate, x0, dt, n, make_workspace(), True)
    assert np.linalg.norm(held[-1, :3] - ref.y[:, -1]) > 0.5


def one_wave(depth=None):
    waves = Waves(significant_height_m=1.0, peak_period_s=8.0, components=1, seed=3, water_depth_m=depth)
    return ocean_record(Current(), waves=waves)


def test_drift_in_waves_decays_with_depth_as_the_orbits():
    env, estate, model = one_wave(), make_ocean_state(), neutral_vehicle()
    a, k, w = env.wave_amplitude[0], env.wave_k[0], env.wave_omega[0]
    period = 2 * math.pi / w
    dt = period / 400
    sizes = {}
    for z in (5.0, 15.0):
        x0 = at_rest_in_the_water(env, estate, np.array([0.0, 0.0, z]), yaw=0.0)
        xs = drift(model, env, estate, x0, dt, 400, make_workspace(), False)
        sizes[z] = ((xs[:, 0].max() - xs[:, 0].min()) / 2, (xs[:, 2].max() - xs[:, 2].min()) / 2)
        # a deep-water particle orbit: a circle of radius a e^(-k z), to first order in a k
        for r in sizes[z]:
            assert abs(r / (a * math.exp(-k * z)) - 1.0) < 0.05
    ratio = sizes[15.0][0] / sizes[5.0][0]
    assert abs(ratio / math.exp(-10.0 * k) - 1.0) < 0.02
