"""`hexapose export ros2bag` (hexapose.ros2bag): a run folder as a ROS 2 bag. Read back with
rosbags, every message of an experiment's and a sim-time drive's bag equals the folder's log.npz
(joints, attitude, pose, link frames, contacts, wall-clock times), the latched topics come first
with ROS's transient-local QoS, and what cannot be converted is one line."""

from __future__ import annotations

import dataclasses
import pathlib
import sys

import numpy as np
import pytest

from hexapose import _core
from hexapose.cli import main
from hexapose.experiment import run
from hexapose.experiment.simulation import default_scenario
from hexapose.export.urdf import urdf_joint_names, urdf_leg_prefix
from hexapose.mcap_export import WORLD_FRAME, logged_samples
from hexapose.recording import START_ENV
from hexapose.ros2bag import BAG_DIR, read_run_folder

from rosbags.rosbag2 import Reader  # pinned in requirements-dev.txt (the extra hexapose[ros])
from rosbags.typesys import Stores, get_typestore

START_NS = 1_766_000_000 * 1_000_000_000
STORE = get_typestore(Stores.ROS2_JAZZY)


@pytest.fixture(scope="module", autouse=True)
def fixed_start():
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(START_ENV, str(START_NS // 1_000_000_000))
        yield


@pytest.fixture(scope="module")
def experiment_folder(tmp_path_factory):
    s = default_scenario()
    s = dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=0.5, settle=0.2, hold=0.2))
    out = tmp_path_factory.mktemp("bag") / "experiment"
    run(scenario=s, out=out, corrections=["none", "rolling"], progress=False)
    return out


@pytest.fixture(scope="module")
def drive_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bag-drive")
    script = folder / "forward.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.1, 0.0, 0.0]\n")
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1", "--no-status",
                 "--out", str(folder / "run")]) == 0
    return folder / "run"


def read_bag(path: pathlib.Path):
    """[(topic, log time, message)] in the bag's order, and the connections by topic."""
    out = []
    with Reader(path) as reader:
        connections = {c.topic: c for c in reader.connections}
        for connection, t, raw in reader.messages():
            out.append((connection.topic, t, STORE.deserialize_cdr(raw, connection.msgtype)))
    return out, connections


def stamp(header) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def matrix(q) -> np.ndarray:
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def xyz(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z])


def paper(euler) -> np.ndarray:
    return _core.euler_to_matrix(np.ascontiguousarray(euler, dtype=float), "paper")


def check_bag_equals_log(folder: pathlib.Path, bag: pathlib.Path) -> set[str]:
    """Every message of `bag` against `folder`/log.npz; returns the topics checked."""
    messages, connections = read_bag(bag)
    recordings, robot = read_run_folder(folder)
    by_topic: dict[str, list] = {}
    for topic, t, msg in messages:
        by_topic.setdefault(topic, []).append((t, msg))
    tf_by_child: dict[str, list] = {}
    for t, msg in by_topic["/tf"]:
        for tf in msg.transforms:
            assert stamp(tf.header) == t
            tf_by_child.setdefault(tf.child_frame_id, []).append((t, tf))
    checked = {"/tf"}
    for name, rec in recordings.items():
        keep = logged_samples(rec.times)
        ns = START_NS + np.round(rec.times[keep] * 1e9).astype(np.int64)
        assert rec.start_unix_ns == START_NS

        def series(topic, expect_n=len(keep)):
            got = by_topic[topic]
            assert len(got) == expect_n, topic
            for t, msg in got:
                assert stamp(msg.header) == t, topic
            checked.add(topic)
            return got

        states = series(f"/{name}/joint_states")
        np.testing.assert_array_equal([t for t, _ in states], ns)
        assert all(list(m.name) == urdf_joint_names(robot.spec) for _, m in states)
        np.testing.assert_array_equal([m.position for _, m in states], rec.q_meas[keep].reshape(len(keep), -1))
        np.testing.assert_array_equal([m.effort for _, m in states], rec.torques[keep].reshape(len(keep), -1))
        commands = series(f"/{name}/joint_commands")
        np.testing.assert_array_equal([m.position for _, m in commands], rec.q_cmd[keep].reshape(len(keep), -1))
        measured = np.isfinite(rec.euler[keep]).all(axis=1)
        imu = series(f"/{name}/imu", int(measured.sum()))
        np.testing.assert_array_equal([t for t, _ in imu], ns[measured])
        for (_, m), e in zip(imu, rec.euler[keep][measured]):
            np.testing.assert_allclose(matrix(m.orientation), paper(e), rtol=0, atol=1e-12)
            assert m.header.frame_id == f"{name}/base_link" and m.angular_velocity_covariance[0] == -1.0
        poses = series(f"/{name}/pose")
        body = tf_by_child[f"{name}/base_link"]
        assert [t for t, _ in body] == ns.tolist()
        for (_, m), (_, tf), p, e in zip(poses, body, rec.p_WB[keep], rec.euler_true[keep]):
            assert m.header.frame_id == WORLD_FRAME == tf.header.frame_id
            np.testing.assert_array_equal(xyz(m.pose.position), p)
            np.testing.assert_array_equal(xyz(tf.transform.translation), p)
            np.testing.assert_allclose(matrix(m.pose.orientation), paper(e), rtol=0, atol=1e-12)
            np.testing.assert_allclose(matrix(tf.transform.rotation), paper(e), rtol=0, atol=1e-12)
        plans = series(f"/{name}/plan/pose")
        np.testing.assert_array_equal([xyz(m.pose.position) for _, m in plans], rec.plan_positions[keep])
        # the contacts: per foot, the ground's whole force and its moment about the origin
        index = rec.contact_index
        force = rec.normal_force[..., None] * rec.contact_normal_W + rec.tangential_force_W
        for i, leg in enumerate(robot.leg_names):
            wrenches = series(f"/{name}/contacts/{urdf_leg_prefix(leg)}", len(index))
            np.testing.assert_array_equal([t for t, _ in wrenches],
                                          START_NS + np.round(rec.times[index] * 1e9).astype(np.int64))
            on = np.isfinite(rec.p_WA[:, i]).all(axis=1)
            f = np.array([xyz(m.wrench.force) for _, m in wrenches])
            tau = np.array([xyz(m.wrench.torque) for _, m in wrenches])
            np.testing.assert_allclose(f[on], force[on, i], rtol=0, atol=1e-12)
            np.testing.assert_allclose(tau[on], np.cross(rec.p_WA[on, i], force[on, i]), rtol=0, atol=1e-12)
            assert not f[~on].any() and not tau[~on].any()  # off the ground: no force
            # the contact point comes back: the line of action's point where it meets the foot's
            r = np.cross(f[on], tau[on]) / np.sum(f[on] ** 2, axis=1, keepdims=True)
            d = rec.p_WA[on, i] - r
            np.testing.assert_allclose(np.cross(d, f[on]), 0.0, atol=1e-9)
    return checked


def test_an_experiments_bag_reads_back_equal_to_its_log_npz(experiment_folder, capsys):
    assert main(["export", "ros2bag", str(experiment_folder)]) == 0
    bag = experiment_folder / BAG_DIR
    assert capsys.readouterr().out.startswith(f"wrote {bag}: ROS 2 bag")
    checked = check_bag_equals_log(experiment_folder, bag)
    assert {"/none/joint_states", "/rolling/imu", "/point_foot_reference/contacts/leg1"} <= checked
    # on the flat ground of the default scenario every recorded normal is +z
    with np.load(experiment_folder / "log.npz") as log:
        n = log["rolling.contact_normal_W"]
    on = np.isfinite(n).all(axis=2)
    assert on.sum() > 100
    np.testing.assert_allclose(n[on], np.tile([0.0, 0.0, 1.0], (int(on.sum()), 1)), atol=1e-9)


def test_a_sim_time_drives_bag_reads_back_equal_to_its_log_npz(drive_folder, tmp_path):
    bag = tmp_path / "drive-bag"
    assert main(["export", "ros2bag", str(drive_folder), "--out", str(bag)]) == 0
    checked = check_bag_equals_log(drive_folder, bag)
    assert "/rolling/contacts/leg1" in checked
    # written again over the old one: replaced, not refused
    assert main(["export", "ros2bag", str(drive_folder), "--out", str(bag)]) == 0


def test_a_walks_bag_reads_back_equal_to_its_log_npz(tmp_path):
    out = tmp_path / "walk"
    assert main(["walk", "--duration", "1.5", "--corrections", "rolling", "--no-progress", "--out", str(out)]) == 0
    assert main(["export", "ros2bag", str(out)]) == 0
    checked = check_bag_equals_log(out, out / BAG_DIR)
    assert {"/rolling/joint_states", "/rolling/imu", "/rolling/contacts/leg1"} <= checked


def test_the_latched_topics_come_first_with_transient_local_qos_and_the_urdf_has_the_frames(
        experiment_folder, robot):
    bag = experiment_folder / "latched-bag"
    assert main(["export", "ros2bag", str(experiment_folder), "--out", str(bag)]) == 0
    messages, connections = read_bag(bag)
    assert messages[0][0] == "/tf_static" and messages[1][0] == "/robot_description"
    for topic in ("/tf_static", "/robot_description", "/rolling/robot_description"):
        (qos,) = connections[topic].ext.offered_qos_profiles
        assert qos.durability.name == "TRANSIENT_LOCAL" and qos.depth == 1, topic
    assert connections["/tf"].ext.offered_qos_profiles[0].durability.name == "VOLATILE"
    urdf = next(m.data for t, _, m in messages if t == "/rolling/robot_description")
    static = {tf.child_frame_id for tf in messages[0][2].transforms}
    moving = {tf.child_frame_id for t, _, m in messages if t == "/tf" for tf in m.transforms}
    import xml.etree.ElementTree as ET

    links = {el.get("name") for el in ET.fromstring(urdf).iter("link")}
    # every link of the rolling robot has a frame, fixed in /tf_static or moving in /tf
    assert links == {f for f in static | moving if f.startswith("rolling/")}
    assert messages[0][1] == min(t for _, t, _ in messages)


def test_a_folder_it_cannot_convert_is_one_line_and_exit_2(tmp_path, capsys, monkeypatch, experiment_folder):
    assert main(["export", "ros2bag", str(tmp_path)]) == 2
    assert f"{tmp_path} is not a run folder: it has no log.npz" in capsys.readouterr().err
    assert main(["export", "ros2bag"]) == 2
    assert "needs the RUN_FOLDER" in capsys.readouterr().err
    monkeypatch.setitem(sys.modules, "rosbags", None)  # as if it were not installed
    assert main(["export", "ros2bag", str(experiment_folder), "--out", str(tmp_path / "b")]) == 2
    assert "pip install 'hexapose[ros]'" in capsys.readouterr().err
    assert not (tmp_path / "b").exists()
