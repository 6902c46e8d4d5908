"""The ocean model's currents in space and time: depth profiles and the gridded field against
analytic fields, the NetCDF reader (round trip, latitude/longitude, CF variants) and the bad
files a mission refuses before the run (docs/ocean.md)."""

import math

import numpy as np
import pytest
import xarray as xr
import yaml
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.core.environment.ocean import make_ocean_state, ocean_into
from auvguide.core.environment.ocean_record import ocean_record
from auvguide.core.environment.ocean_section import CurrentProfile
from auvguide.core.environment.section import Current
from auvguide.missions import load_mission
from auvguide.ocean.netcdf import EARTH_RADIUS_M, FieldError, read_field
from auvguide.ocean.sample import tidal_stream, write_tidal_stream


def sample(env, state, p, t=0.0):
    out = np.zeros((5, 3))
    eta = ocean_into(env, state, p[0], p[1], p[2], t, out)
    return out, eta


def numeric_derivatives(env, state, p, t, h=1e-4):
    """[dv/dt; G] by central differences of the sampled velocity."""
    d = np.zeros((4, 3))
    d[0] = (sample(env, state, p, t + h)[0][0] - sample(env, state, p, t - h)[0][0]) / (2 * h)
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        d[1:, j] = (sample(env, state, p + e, t)[0][0] - sample(env, state, p - e, t)[0][0]) / (2 * h)
    return d


# ---------------------------------------------------------------- depth profiles


def test_power_law_profile():
    prof = CurrentProfile(shape="power_law", speed_m_s=1.2, direction_deg=30.0, water_depth_m=40.0, exponent=7.0)
    env, state = ocean_record(Current(), prof), make_ocean_state()
    beta = math.radians(30.0)
    for z in (0.0, 5.0, 20.0, 39.0):
        out, _ = sample(env, state, np.array([3.0, -2.0, z]))
        u = 1.2 * ((40.0 - z) / 40.0) ** (1 / 7)
        np.testing.assert_allclose(out[0], [u * math.cos(beta), u * math.sin(beta), 0.0], rtol=1e-12)
        if z > 0.0:  # (at the surface the derivative is one-sided: held above it)
            np.testing.assert_allclose(
                out[2:], numeric_derivatives(env, state, np.array([3.0, -2.0, z]), 0)[1:], atol=1e-7
            )
    below, _ = sample(env, state, np.array([0.0, 0.0, 41.0]))
    assert not below.any()  # below the seabed: still water


def test_log_layer_profile():
    prof = CurrentProfile(
        shape="log_layer", speed_m_s=0.8, reference_depth_m=10.0, water_depth_m=30.0, roughness_m=0.02
    )
    env, state = ocean_record(Current(), prof), make_ocean_state()
    for z in (0.5, 10.0, 25.0, 29.9):
        out, _ = sample(env, state, np.array([0.0, 0.0, z]))
        u = 0.8 * math.log((30.0 - z) / 0.02) / math.log(20.0 / 0.02)
        np.testing.assert_allclose(out[0], [u, 0.0, 0.0], rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(out[2:], numeric_derivatives(env, state, np.array([0.0, 0.0, z]), 0)[1:], atol=1e-6)
    assert sample(env, state, np.array([0.0, 0.0, 10.0]))[0][0, 0] == pytest.approx(0.8)


def test_table_profile_and_its_ends():
    prof = CurrentProfile(
        shape="table", depths_m=(5.0, 15.0, 25.0), velocity_m_s=((0.5, 0.0, 0.0), (0.2, 0.1, 0.01), (0.0, 0.0, 0.0))
    )
    env, state = ocean_record(Current(), prof), make_ocean_state()
    out, _ = sample(env, state, np.array([0.0, 0.0, 10.0]))
    np.testing.assert_allclose(out[0], [0.35, 0.05, 0.005])
    np.testing.assert_allclose(out[2:, 2], [-0.03, 0.01, 0.001])
    np.testing.assert_allclose(sample(env, state, np.array([0.0, 0.0, 1.0]))[0][0], [0.5, 0.0, 0.0])  # held above
    np.testing.assert_allclose(sample(env, state, np.array([0.0, 0.0, 90.0]))[0][0], [0.0, 0.0, 0.0])  # held below
    assert not sample(env, state, np.array([0.0, 0.0, 1.0]))[0][2:].any()


def test_profile_adds_to_the_uniform_current():
    prof = CurrentProfile(shape="power_law", speed_m_s=0.5, water_depth_m=40.0)
    cur = Current.model_validate({"model": "ocean", "speed_m_s": 0.3, "direction_deg": 90.0})
    env, state = ocean_record(cur, prof), make_ocean_state()
    from auvguide.core.environment.ocean import KERNELS

    v_c = np.zeros(3)
    KERNELS["init"](env, state, 0.01, v_c)
    out, _ = sample(env, state, np.array([0.0, 0.0, 0.0]))
    np.testing.assert_allclose(out[0], [0.5, 0.3, 0.0], atol=1e-12)


# ---------------------------------------------------------------- the gridded field


def grid_state(f, t, z, n, e):
    T, Z, N, E = np.meshgrid(t, z, n, e, indexing="ij")
    return make_ocean_state((t, z, n, e, np.ascontiguousarray(np.stack(f(T, Z, N, E), axis=-1))))


def gridded_env():
    return ocean_record(Current(), grid_path="/nowhere.nc")


def linear(T, Z, N, E):
    return (0.1 + 0.002 * N - 0.001 * E + 0.01 * Z + 1e-4 * T, -0.05 + 0.003 * N + 0.002 * E, 0.001 * Z - 2e-5 * T)


def test_grid_is_exact_for_a_linear_field():
    rng = np.random.default_rng(1)
    axes = (
        np.array([0.0, 50.0, 300.0]),
        np.array([0.0, 3.0, 10.0, 40.0]),
        np.linspace(-50, 50, 5),
        np.array([-20.0, 0.0, 7.0, 60.0]),
    )
    state, env = grid_state(linear, *axes), gridded_env()
    for _ in range(20):
        t, p = rng.uniform(0, 300), np.array([rng.uniform(-50, 50), rng.uniform(-20, 60), rng.uniform(0, 40)])
        out, _ = sample(env, state, p, t)
        np.testing.assert_allclose(out[0], np.array(linear(t, p[2], p[0], p[1])), atol=1e-13)
        np.testing.assert_allclose(out[1], [1e-4, 0.0, -2e-5], atol=1e-13)
        np.testing.assert_allclose(out[2:], [[0.002, -0.001, 0.01], [0.003, 0.002, 0.0], [0.0, 0.0, 0.001]], atol=1e-12)


def test_grid_extrapolation_holds_the_ends():
    axes = (np.array([0.0, 100.0]), np.array([0.0, 10.0]), np.array([0.0, 10.0]), np.array([0.0, 10.0]))
    state, env = grid_state(linear, *axes), gridded_env()
    inside, _ = sample(env, state, np.array([10.0, 10.0, 10.0]), 100.0)
    outside, _ = sample(env, state, np.array([25.0, 40.0, 80.0]), 500.0)
    np.testing.assert_array_equal(inside[0], outside[0])
    assert not outside[1:].any()  # no derivative along a held axis


def smooth(T, Z, N, E):
    return (np.sin(N / 30.0) * np.cos(E / 20.0) * np.exp(-Z / 25.0), np.cos(N / 25.0 + T / 500.0), 0.0 * Z)


def test_grid_converges_at_second_order_for_a_smooth_field():
    errors = []
    points = np.random.default_rng(2).uniform([0, 0, 0], [100, 100, 40], size=(40, 3))
    for n in (6, 11, 21):
        axes = (np.linspace(0, 600, n), np.linspace(0, 40, n), np.linspace(0, 100, n), np.linspace(0, 100, n))
        state, env = grid_state(smooth, *axes), gridded_env()
        err = max(
            abs(sample(env, state, p, 300.0)[0][0] - np.array(smooth(300.0, p[2], p[0], p[1]))).max() for p in points
        )
        errors.append(err)
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all(ratios > 3.0), (errors, ratios)  # h halves: the error falls ~4x


# ---------------------------------------------------------------- NetCDF files


def write_latlon(
    path, lat, lon, depth=(0.0, 10.0, 50.0), times=("2026-01-01T00:00", "2026-01-01T06:00"), nan=False, up=True
):
    t = np.array(times, dtype="datetime64[ns]")
    shape = (t.size, len(depth), len(lat), len(lon))
    u = np.full(shape, 0.3)
    v = np.broadcast_to(np.asarray(lat, dtype=float)[None, None, :, None] - lat[0], shape) * 0.1
    w = np.full(shape, 0.001)
    if nan:
        u[:, 1, 1, 1] = np.nan
    data = {
        "water_u": (("time", "depth", "lat", "lon"), u, {"standard_name": "eastward_sea_water_velocity"}),
        "water_v": (("time", "depth", "lat", "lon"), v, {"standard_name": "northward_sea_water_velocity"}),
    }
    if up:
        data["wo"] = (("time", "depth", "lat", "lon"), w, {"standard_name": "upward_sea_water_velocity"})
    ds = xr.Dataset(
        data,
        coords={
            "time": t,
            "depth": ("depth", np.asarray(depth), {"positive": "down", "units": "m"}),
            "lat": ("lat", np.asarray(lat, dtype=float), {"standard_name": "latitude", "units": "degrees_north"}),
            "lon": ("lon", np.asarray(lon, dtype=float), {"standard_name": "longitude", "units": "degrees_east"}),
        },
    )
    ds.to_netcdf(path, engine="h5netcdf")
    return path


def test_latlon_round_trip(tmp_path):
    lat = np.array([43.03, 43.02, 43.01, 43.0])  # decreasing, as some products store it
    path = write_latlon(tmp_path / "hycom.nc", lat, [5.0, 5.01, 5.02, 5.03])
    g = read_field(path, origin=(43.0, 5.0))
    np.testing.assert_allclose(g.north, EARTH_RADIUS_M * np.radians(lat[::-1] - 43.0))
    np.testing.assert_allclose(
        g.east, EARTH_RADIUS_M * math.cos(math.radians(43.0)) * np.radians([0, 0.01, 0.02, 0.03])
    )
    assert g.t[1] - g.t[0] == 6 * 3600.0
    np.testing.assert_allclose(g.velocity[0, 0, :, 0, 0], 0.1 * (lat[::-1] - lat[0]))  # north, reordered with its axis
    np.testing.assert_allclose(g.velocity[..., 1], 0.3)
    np.testing.assert_allclose(g.velocity[..., 2], -0.001)  # upward -> down


def test_sample_field_round_trip(tmp_path):
    path = write_tidal_stream(tmp_path / "tidal.nc")
    g = read_field(path)
    ve, vn = tidal_stream(g.t, g.z, g.north, g.east)
    np.testing.assert_allclose(g.velocity[..., 0], vn, atol=1e-7)
    np.testing.assert_allclose(g.velocity[..., 1], ve, atol=1e-7)
    assert not g.velocity[..., 2].any()


def test_unsorted_axis_is_refused(tmp_path):
    path = write_latlon(tmp_path / "bad.nc", [43.0, 43.02, 43.01], [5.0, 5.01])
    with pytest.raises(FieldError, match="not sorted"):
        read_field(path, origin=(43.0, 5.0))


def test_missing_velocity_is_refused(tmp_path):
    xr.Dataset(
        {"temperature": (("north", "east"), np.zeros((2, 2)))}, coords={"north": [0.0, 1.0], "east": [0.0, 1.0]}
    ).to_netcdf(tmp_path / "t.nc", engine="h5netcdf")
    with pytest.raises(FieldError, match="no eastward sea-water velocity"):
        read_field(tmp_path / "t.nc")


def mission_with_field(tmp_path, field, waypoints=((0, 0, 5), (100, 100, 20)), time_limit=300.0):
    data = {
        "name": "field-test",
        "vehicle": "paper",
        "frame": "ned",
        "initial_state": {"position_m": list(waypoints[0]), "attitude_deg": [0.0, 0.0, 0.0]},
        "waypoints_m": [list(w) for w in waypoints],
        "gains": {"natural_frequency_rad_s": [0.5] * 6, "damping_ratio": [1.0] * 6},
        "current": {"model": "ocean"},
        "current_field": field,
        "simulation": {"dt_s": 0.01, "record_every": 10, "time_limit_s": time_limit},
    }
    path = tmp_path / "mission.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def assert_refused(tmp_path, path, problem):
    out = tmp_path / "out"
    r = CliRunner().invoke(app, ["run", str(path), "--out", str(out), "--no-figures"])
    assert r.exit_code == 2, r.output
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "current_field.file" in lines[0] and problem in lines[0], r.stderr
    assert "Traceback" not in r.output and not out.exists()


def test_mission_reads_a_latlon_field(tmp_path):
    write_latlon(tmp_path / "f.nc", np.linspace(42.99, 43.01, 5), np.linspace(4.99, 5.01, 5))
    m = load_mission(
        mission_with_field(tmp_path, {"file": "f.nc", "origin_deg": [43.0, 5.0], "start_time": "2026-01-01T01:00"})
    )
    assert m.stages.environment.gridded
    assert m.make_states().environment.t[0] == -3600.0


@pytest.mark.parametrize(
    "case, problem",
    [
        ("outside", "lies outside the field"),
        ("nan", "NaN velocities"),
        ("deep", "below the field's deepest level"),
        ("short", "before the mission's"),
        ("origin", "needs current_field.origin_deg"),
        ("missing", "no such file"),
        ("start", "lies outside the file's time axis"),
    ],
)
def test_bad_fields_exit_2_before_the_run(tmp_path, case, problem):
    lat, lon = np.linspace(42.99, 43.01, 5), np.linspace(4.99, 5.01, 5)
    field = {"file": "f.nc", "origin_deg": [43.0, 5.0]}
    waypoints, time_limit = ((0, 0, 5), (100, 100, 20)), 300.0
    if case == "outside":
        waypoints = ((0, 0, 5), (5000, 100, 20))
    if case == "deep":
        waypoints = ((0, 0, 5), (100, 100, 80))
    if case == "short":
        time_limit = 30000.0
    if case == "origin":
        field = {"file": "f.nc"}
    if case == "missing":
        field = {"file": "nowhere.nc", "origin_deg": [43.0, 5.0]}
    if case == "start":
        field["start_time"] = "2027-01-01T00:00"
    write_latlon(tmp_path / "f.nc", lat, np.linspace(4.99, 5.01, 5) if case != "nan" else lon, nan=case == "nan")
    assert_refused(tmp_path, mission_with_field(tmp_path, field, waypoints, time_limit), problem)
