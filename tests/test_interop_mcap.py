"""MCAP export: read back with the mcap reader, checked against the run's CSV and the frames."""

import json

import numpy as np
import pytest
from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoder
from mcap_ros2.decoder import DecoderFactory as Ros2Decoder
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

from auvguide.cli import app
from auvguide.core.dynamics.kinematics import rotation_matrix
from auvguide.errors import InputError
from auvguide.interop.poses import NED_IN_ENU_QUATERNION, enu_poses, euler_rotations, ned_poses
from auvguide.results import load_result, load_timeseries
from auvguide.sim import simulate
from auvguide.vehicles.frames import NED_TO_ENU, T3, position_ned_to_enu, rotation_ned_to_enu

FOXGLOVE_TOPICS = {
    "/tf": "foxglove.FrameTransforms",
    "/reference": "foxglove.PoseInFrame",
    "/path": "foxglove.PosesInFrame",
    "/reference_path": "foxglove.PosesInFrame",
    "/waypoints": "foxglove.SceneUpdate",
    "/current": "foxglove.Vector3",
    "/current_arrow": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
    "/body_force": "auvguide.BodyForce",
    "/actuators/command": "auvguide.ActuatorCommands",
    "/actuators/actual": "auvguide.ActuatorValues",
    "/metrics": "auvguide.RunMetrics",
}
ROS2_TOPICS = {
    "/tf": "tf2_msgs/msg/TFMessage",
    "/pose": "geometry_msgs/msg/PoseStamped",
    "/reference": "geometry_msgs/msg/PoseStamped",
    "/path": "nav_msgs/msg/Path",
    "/waypoints": "visualization_msgs/msg/MarkerArray",
    "/current": "geometry_msgs/msg/Vector3Stamped",
    "/actuators/command": "std_msgs/msg/Float64MultiArray",
    "/actuators/actual": "std_msgs/msg/Float64MultiArray",
}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """A thruster mission in a current, saved; its folder, the Result read back from it and the CSV."""
    folder = tmp_path_factory.mktemp("run")
    simulate("bluerov2-inspection-current").save(folder)
    result = load_result(folder)
    return folder, result, load_timeseries(folder)


class JsonDecoder(McapDecoderFactory):
    """The JSON channels (plot data) as dicts."""

    def decoder_for(self, message_encoding, schema):
        return json.loads if message_encoding == "json" else None


def read(path, decoder):
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[decoder(), JsonDecoder()])
        summary = reader.get_summary()
        schemas = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
        counts = {c.topic: summary.statistics.channel_message_counts[c.id] for c in summary.channels.values()}
        messages = {}
        for _, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
            messages.setdefault(channel.topic, []).append((message.log_time, decoded))
    return schemas, counts, messages


def csv_ns(ts):
    return np.round(ts["t_s"] * 1e9).astype(np.int64)


def eta(ts, names=("x_m", "y_m", "z_m", "phi_rad", "theta_rad", "psi_rad")):
    return np.column_stack([ts[n] for n in names])


# ----------------------------------------------------------------------------- frames


def test_ned_to_enu_on_a_known_pose():
    # 1 m north, 2 m east, 3 m deep, heading east, level: in ROS that is x = 2 (east), y = 1
    # (north), z = -3 (below the surface), facing +x, so the identity rotation
    pose = enu_poses([[1.0, 2.0, 3.0, 0.0, 0.0, np.pi / 2]])
    np.testing.assert_allclose(pose.positions[0], [2.0, 1.0, -3.0])
    np.testing.assert_allclose(pose.quaternions[0], [0.0, 0.0, 0.0, 1.0], atol=1e-15)
    # heading north is a yaw of +90 deg in ENU; a roll of 30 deg to starboard (FRD) is a roll
    # of +30 deg about FLU's x (the left side comes up): R' = R_z(90 deg) R_x(30 deg)
    pose = enu_poses([[0.0, 0.0, 0.0, np.radians(30.0), 0.0, 0.0]])
    expected = Rotation.from_euler("ZYX", [90.0, 0.0, 30.0], degrees=True).as_quat()
    np.testing.assert_allclose(pose.quaternions[0], expected, atol=1e-15)
    # nose 20 deg up in FRD (theta > 0) is a negative pitch about FLU's y (left)
    pose = enu_poses([[0.0, 0.0, 0.0, 0.0, np.radians(20.0), np.pi / 2]])
    np.testing.assert_allclose(pose.quaternions[0], Rotation.from_euler("y", -20.0, degrees=True).as_quat(), atol=1e-15)


def test_ned_enu_transform_maps_body_points_consistently():
    rng = np.random.default_rng(3)
    for _ in range(20):
        p, v = rng.normal(size=3), rng.normal(size=3)
        angles = rng.uniform(-1.4, 1.4, size=3)
        R = rotation_matrix(*angles)
        R_enu = rotation_ned_to_enu(R)
        # a point v fixed in the body lands at the same place whichever frames describe it
        np.testing.assert_allclose(
            position_ned_to_enu(p + R @ v), position_ned_to_enu(p) + R_enu @ (T3 @ v), atol=1e-14
        )
        np.testing.assert_allclose(R_enu @ R_enu.T, np.eye(3), atol=1e-14)
        assert np.linalg.det(R_enu) == pytest.approx(1.0)
        np.testing.assert_allclose(rotation_ned_to_enu(R_enu), R, atol=1e-15)  # its own inverse
        np.testing.assert_allclose(euler_rotations([angles])[0], R, atol=1e-15)  # Fossen's R(Theta)


def test_heading_in_enu_is_a_quarter_turn_minus_the_ned_heading():
    for psi in np.radians([-170.0, -30.0, 0.0, 45.0, 120.0]):
        q = enu_poses([[0.0, 0.0, 0.0, 0.0, 0.0, psi]]).quaternions[0]
        yaw = Rotation.from_quat(q).as_euler("ZYX")[0]
        assert np.angle(np.exp(1j * (yaw - (np.pi / 2 - psi)))) == pytest.approx(0.0, abs=1e-14)
    assert np.linalg.det(NED_TO_ENU) == pytest.approx(1.0)


def test_ned_frame_sits_in_the_enu_root_as_the_transform_says():
    R = Rotation.from_quat(NED_IN_ENU_QUATERNION).as_matrix()
    np.testing.assert_allclose(R, NED_TO_ENU.T, atol=1e-15)  # columns: north, east, down in ENU
    np.testing.assert_allclose(R, NED_TO_ENU, atol=1e-15)


# ----------------------------------------------------------------------------- Foxglove profile


@pytest.fixture(scope="module")
def foxglove_file(run):
    folder, result, _ = run
    return read(result.to_mcap(folder / "run.mcap"), ProtobufDecoder)


@pytest.mark.slow
def test_foxglove_schemas_and_counts(run, foxglove_file):
    _, result, ts = run
    schemas, counts, _ = foxglove_file
    assert schemas == FOXGLOVE_TOPICS
    n, hits = len(ts["t_s"]), int(result.hit.sum())
    assert hits >= 1
    for topic in (
        "/tf",
        "/reference",
        "/current",
        "/current_arrow",
        "/body_force",
        "/actuators/command",
        "/actuators/actual",
    ):
        assert counts[topic] == n, topic
    assert counts["/path"] == counts["/reference_path"] == counts["/metrics"] == 1
    assert counts["/waypoints"] == 1 + hits
    assert counts["/log"] == hits + len(result.metrics)


@pytest.mark.slow
@pytest.mark.parametrize("name,frames", [("run.mcap", "world NED"), ("run-ros2.mcap", "map ENU")])
def test_metadata_names_the_run_and_its_frames(run, foxglove_file, ros2_file, name, frames):
    with open(run[0] / name, "rb") as f:
        records = list(make_reader(f).iter_metadata())
    assert [r.name for r in records] == ["auvguide"]
    info = records[0].metadata
    assert info["mission"] == run[1].mission and info["vehicle"] == run[1].vehicle
    assert frames in info["frames"]
    np.testing.assert_array_equal(json.loads(info["waypoints_ned_m"]), run[1].waypoints)


def test_foxglove_times_are_the_csv_times(run, foxglove_file):
    ts = run[2]
    messages = foxglove_file[2]
    for topic in ("/tf", "/reference", "/current", "/actuators/actual"):
        times = np.array([t for t, _ in messages[topic]])
        assert np.all(np.diff(times) > 0), topic
        np.testing.assert_array_equal(times, csv_ns(ts))
    stamps = np.array(
        [m.transforms[1].timestamp.seconds * 10**9 + m.transforms[1].timestamp.nanos for _, m in messages["/tf"]]
    )
    np.testing.assert_array_equal(stamps, csv_ns(ts))


def test_foxglove_poses_are_the_csv_poses(run, foxglove_file):
    ts = run[2]
    messages = foxglove_file[2]
    root = [m.transforms[0] for _, m in messages["/tf"]]
    body = [m.transforms[1] for _, m in messages["/tf"]]
    assert {(r.parent_frame_id, r.child_frame_id) for r in root} == {("map", "world")}
    assert {(b.parent_frame_id, b.child_frame_id) for b in body} == {("world", "base_link")}
    position = np.array([[b.translation.x, b.translation.y, b.translation.z] for b in body])
    np.testing.assert_allclose(position, eta(ts)[:, :3], rtol=0, atol=1e-12)
    q = np.array([[b.rotation.x, b.rotation.y, b.rotation.z, b.rotation.w] for b in body])
    R = Rotation.from_quat(q).as_matrix()
    np.testing.assert_allclose(R, euler_rotations(eta(ts)[:, 3:]), atol=1e-12)
    # the Euler angles back from the quaternion: the CSV's
    back = Rotation.from_quat(q).as_euler("ZYX")[:, ::-1]
    np.testing.assert_allclose(np.angle(np.exp(1j * (back - eta(ts)[:, 3:]))), 0.0, atol=1e-9)
    ref = np.array([[m.pose.position.x, m.pose.position.y, m.pose.position.z] for _, m in messages["/reference"]])
    np.testing.assert_allclose(ref, eta(ts, ("x_d_m", "y_d_m", "z_d_m")), atol=1e-12)
    path = messages["/path"][0][1].poses
    np.testing.assert_allclose([[p.position.x, p.position.y, p.position.z] for p in path], eta(ts)[:, :3], atol=1e-12)


def test_foxglove_current_actuators_and_waypoints(run, foxglove_file):
    _, result, ts = run
    messages = foxglove_file[2]
    vc = np.array([[m.x, m.y, m.z] for _, m in messages["/current"]])
    np.testing.assert_allclose(vc, eta(ts, ("vc_north_m_s", "vc_east_m_s", "vc_down_m_s")), atol=1e-12)
    assert np.abs(vc).max() > 0
    for topic in ("/actuators/command", "/actuators/actual"):
        rows = [m for _, m in messages[topic]]
        for name in rows[0]:
            np.testing.assert_allclose([r[name] for r in rows], ts[name], atol=1e-12)
    first = messages["/waypoints"][0][1]
    assert len(first.entities) == len(result.waypoints)
    for entity, wp in zip(first.entities, result.waypoints):
        sphere = entity.spheres[0]
        assert entity.frame_id == "world"
        np.testing.assert_allclose([sphere.pose.position.x, sphere.pose.position.y, sphere.pose.position.z], wp)
        assert sphere.size.x == pytest.approx(2 * result.settings["acceptance_radius_m"])
    hit_times = sorted(int(round(t * 1e9)) for t in result.hit_time[result.hit])
    assert [t for t, _ in messages["/waypoints"][1:]] == hit_times


# ----------------------------------------------------------------------------- ROS 2 profile


@pytest.fixture(scope="module")
def ros2_file(run):
    folder, result, _ = run
    return read(result.to_mcap(folder / "run-ros2.mcap", profile="ros2"), Ros2Decoder)


def test_ros2_schemas_counts_and_times(run, ros2_file):
    _, result, ts = run
    schemas, counts, messages = ros2_file
    assert schemas == ROS2_TOPICS
    n = len(ts["t_s"])
    for topic in ("/tf", "/pose", "/reference", "/current", "/actuators/command", "/actuators/actual"):
        assert counts[topic] == n, topic
    assert counts["/path"] == 1 and counts["/waypoints"] == 1 + int(result.hit.sum())
    for topic in ("/tf", "/pose"):
        times = np.array([t for t, _ in messages[topic]])
        np.testing.assert_array_equal(times, csv_ns(ts))
    stamps = np.array([m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, m in messages["/pose"]])
    np.testing.assert_array_equal(stamps, csv_ns(ts))
    with open(run[0] / "run-ros2.mcap", "rb") as f:
        summary = make_reader(f).get_summary()
    assert {s.encoding for s in summary.schemas.values()} == {"ros2msg"}
    assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}


def test_ros2_poses_are_the_csv_poses_in_enu_flu(run, ros2_file):
    ts = run[2]
    messages = ros2_file[2]
    transforms = [m.transforms[0] for _, m in messages["/tf"]]
    assert {(t.header.frame_id, t.child_frame_id) for t in transforms} == {("map", "base_link")}
    p = np.array(
        [[t.transform.translation.x, t.transform.translation.y, t.transform.translation.z] for t in transforms]
    )
    ned = eta(ts)
    np.testing.assert_allclose(p, np.column_stack([ned[:, 1], ned[:, 0], -ned[:, 2]]), atol=1e-12)
    q = np.array(
        [
            [t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w]
            for t in transforms
        ]
    )
    # back to NED/FRD: R = A R' T, the CSV's attitude
    R = NED_TO_ENU @ Rotation.from_quat(q).as_matrix() @ T3
    np.testing.assert_allclose(R, euler_rotations(ned[:, 3:]), atol=1e-12)
    pose = np.array([[m.pose.position.x, m.pose.position.y, m.pose.position.z] for _, m in messages["/pose"]])
    np.testing.assert_allclose(pose, p, atol=0)
    vc = np.array([[m.vector.x, m.vector.y, m.vector.z] for _, m in messages["/current"]])
    np.testing.assert_allclose(
        vc, position_ned_to_enu(eta(ts, ("vc_north_m_s", "vc_east_m_s", "vc_down_m_s"))), atol=1e-12
    )
    markers = messages["/waypoints"][0][1].markers
    spheres = [m for m in markers if m.type == 2]
    np.testing.assert_allclose(
        [[m.pose.position.x, m.pose.position.y, m.pose.position.z] for m in spheres],
        position_ned_to_enu(run[1].waypoints),
        atol=1e-12,
    )


# ----------------------------------------------------------------------------- entry points


@pytest.mark.slow
def test_export_command_and_bad_profile(run, tmp_path):
    folder = run[0]
    out = tmp_path / "x.mcap"
    r = CliRunner().invoke(app, ["export", str(folder), "--mcap", "--profile", "ros2", "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert read(out, Ros2Decoder)[0] == ROS2_TOPICS
    r = CliRunner().invoke(
        app, ["export", str(folder), "--mcap", "--profile", "ros1", "--out", str(tmp_path / "y.mcap")]
    )
    assert r.exit_code == 2 and "--profile" in r.output and not (tmp_path / "y.mcap").exists()
    r = CliRunner().invoke(app, ["export", str(tmp_path), "--mcap"])
    assert r.exit_code == 2 and "summary.json" in r.output
    with pytest.raises(InputError, match="profile"):
        run[1].to_mcap(tmp_path / "z.mcap", profile="rviz")
    assert list(tmp_path.iterdir()) == [out]


def test_ned_poses_quaternions_have_nonnegative_w():
    rng = np.random.default_rng(0)
    poses = ned_poses(np.column_stack([rng.normal(size=(50, 3)), rng.uniform(-3, 3, size=(50, 3))]))
    assert np.all(poses.quaternions[:, 3] >= 0)
    np.testing.assert_allclose(np.linalg.norm(poses.quaternions, axis=1), 1.0)


@pytest.mark.slow
def test_run_writes_run_mcap(tmp_path):
    r = CliRunner().invoke(app, ["run", "bluerov2-inspection", "--out", str(tmp_path), "--no-figures", "--mcap"])
    assert r.exit_code == 0, r.output
    schemas, counts, _ = read(tmp_path / "run.mcap", ProtobufDecoder)
    assert schemas == FOXGLOVE_TOPICS
    assert counts["/tf"] == len(load_timeseries(tmp_path)["t_s"])
    # a folder given to to_mcap: the profile's file name in it
    assert load_result(tmp_path).to_mcap(tmp_path, profile="ros2") == tmp_path / "run-ros2.mcap"


def test_ros2_pose_bytes_are_cdr_as_ros_lays_them_out(run, ros2_file):
    """The raw CDR of a geometry_msgs/PoseStamped, read field by field without the decoder:
    encapsulation header (little-endian CDR), stamp (int32, uint32), frame_id (uint32 length
    with the NUL, bytes), 7 float64 aligned to 8 from the end of the header."""
    import struct

    ts = run[2]
    with open(run[0] / "run-ros2.mcap", "rb") as f:
        raw = [m for _, c, m in make_reader(f).iter_messages(topics=["/pose"])]
    k = len(raw) // 2
    data = raw[k].data
    assert data[:4] == b"\x00\x01\x00\x00"
    sec, nanosec, length = struct.unpack_from("<iII", data, 4)
    assert sec * 10**9 + nanosec == csv_ns(ts)[k]
    assert data[16 : 16 + length] == b"map\x00"
    offset = 16 + length
    offset += (-(offset - 4)) % 8
    x, y, z, qx, qy, qz, qw = struct.unpack_from("<7d", data, offset)
    assert offset + 56 == len(data)
    ned = eta(ts)[k]
    assert (x, y, z) == (ned[1], ned[0], -ned[2])
    np.testing.assert_allclose(np.linalg.norm([qx, qy, qz, qw]), 1.0)


def test_fin_vehicle_with_alos_guidance(tmp_path):
    """A hull-and-fins run (REMUS 100, ALOS): fin and propeller commands and values, the guidance columns."""
    from auvguide.batch import variant

    result = simulate(variant("remus100-alos", {"simulation.time_limit_s": 20.0}))
    result.save(tmp_path)
    ts = load_timeseries(tmp_path)
    schemas, counts, messages = read(load_result(tmp_path).to_mcap(tmp_path / "run.mcap"), ProtobufDecoder)
    assert schemas == {**FOXGLOVE_TOPICS, "/guidance": "auvguide.Guidance"}
    rows = [m for _, m in messages["/guidance"]]
    assert set(rows[0]) == set(result.guidance_columns) and len(rows) == len(ts["t_s"])
    for name in result.guidance_columns:
        np.testing.assert_allclose([r[name] for r in rows], ts[name], atol=1e-12)
    commands = [m for _, m in messages["/actuators/command"]]
    assert {"delta_r_cmd_rad", "delta_s_cmd_rad", "n_cmd_rpm"} <= set(commands[0])
    assert {"delta_r_rad", "delta_s_rad", "n_rpm"} <= set(messages["/actuators/actual"][0][1])
    schemas, counts, _ = read(load_result(tmp_path).to_mcap(tmp_path / "r.mcap", profile="ros2"), Ros2Decoder)
    assert schemas["/guidance"] == "std_msgs/msg/Float64MultiArray" and counts["/guidance"] == len(ts["t_s"])


def test_missing_interop_extra_is_one_line_before_the_run(tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "foxglove", None)  # import foxglove now fails
    r = CliRunner().invoke(app, ["run", "case1", "--out", str(tmp_path / "out"), "--mcap"])
    assert r.exit_code == 2 and "interop" in r.output and "foxglove" in r.output
    assert not (tmp_path / "out").exists()
