"""A run folder as a ROS 2 bag: rosbag2, MCAP storage, CDR messages, for `ros2 bag play` and the
ROS tools a user already has (`hexapose export ros2bag RUN_FOLDER`, `write_run_bag`).

Made from the folder alone (log.npz and robot.toml), so any run folder, old or new, converts.
Needs the optional `rosbags` package (`pip install hexapose[ros]`). The bag's MCAP file has
zstd-compressed chunks (no rosbag2-level compression); it is rosbag2 format version 8 (ROS 2 Jazzy's metadata.yaml) with the message definitions of ROS 2 Jazzy's
common_interfaces, which Humble's are the same as for these types.

Topics; frames are those of log.mcap (`world`, z up, and `<name>/<URDF link>`), for each
recording `<name>` (the correction, or `point_foot_reference`), only those whose arrays it has:

    /tf_static                 tf2_msgs/msg/TFMessage        the URDF's fixed joints (foot frames) of
                                                             every recording, once, first; transient
                                                             local (latched), as robot_state_publisher
    /robot_description         std_msgs/msg/String           the first recording's URDF, link names
                                                             prefixed `<name>/`; transient local
    /<name>/robot_description  std_msgs/msg/String           each recording's (the same, its prefix)
    /tf                        tf2_msgs/msg/TFMessage        world -> <name>/base_link (the body, a
                                                             simulation's truth) and every revolute
                                                             joint at the measured angles (q_cmd when
                                                             nothing was measured)
    /<name>/joint_states       sensor_msgs/msg/JointState    q_meas (position), torques (effort)
    /<name>/joint_commands     sensor_msgs/msg/JointState    q_cmd (position)
    /<name>/imu                sensor_msgs/msg/Imu           the measured attitude as orientation (W);
                                                             no rates or accelerations (their
                                                             covariance's first element -1, ROS's
                                                             "not provided"); instants without a
                                                             reading are left out
    /<name>/pose               geometry_msgs/msg/PoseStamped the body's pose in `world` (truth)
    /<name>/plan/pose          geometry_msgs/msg/PoseStamped the planned COG and attitude
    /<name>/contacts/<leg>     geometry_msgs/msg/WrenchStamped  per foot, the ground's force on it in
                                                             `world`: force = normal force x the
                                                             ground's normal + friction, torque =
                                                             contact point x force (the wrench about
                                                             the world's origin; zero off the ground)

Per-foot WrenchStamped because it is the type ROS's force-torque sensors publish (ros2_control's
force_torque_sensor_broadcaster) and every ROS tool plots it; the contact point is recovered from
the torque (the line of action's point nearest the origin, with the force's direction).

Times: each message's log time and header stamp are the recording's `start_unix_ns` plus its
time (`mcap_export.log_time_ns`), at most `mcap_export.MCAP_RATE_HZ` per channel as in log.mcap
(the contacts at their own instants).
"""

from __future__ import annotations

import pathlib
import shutil
import tempfile
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core
from .errors import HexaposeError
from .mcap_export import WORLD_FRAME, log_time_ns, logged_samples, quaternions_xyzw, urdf_link_transforms
from .recording import NPZ_FIELDS, Recording

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["BAG_DIR", "BAG_VERSION", "write_bag", "write_run_bag", "read_run_folder", "require_rosbags"]

BAG_DIR = "rosbag2"
"""The bag's folder in a run folder (`hexapose export ros2bag`'s default)."""
BAG_VERSION = 8
"""rosbag2's metadata version written (ROS 2 Jazzy's)."""


def require_rosbags() -> Any:
    """The `rosbags` package, or a HexaposeError that says how to install it."""
    try:
        import rosbags.rosbag2  # noqa: F401
        import rosbags.typesys
    except ImportError:
        raise HexaposeError("a ROS 2 bag needs the optional package rosbags: pip install 'hexapose[ros]' "
                            "(or pip install rosbags)") from None
    return rosbags


def read_run_folder(folder: str | pathlib.Path) -> tuple[dict[str, Recording], "Robot"]:
    """The recordings of a run folder's log.npz (by name) and its robot (robot.toml). Raises
    HexaposeError when either is missing or log.npz lacks a recording's times or attitudes."""
    from .robot import Robot

    folder = pathlib.Path(folder)
    npz, toml = folder / "log.npz", folder / "robot.toml"
    for f in (npz, toml):
        if not f.is_file():
            raise HexaposeError(f"{folder} is not a run folder: it has no {f.name}")
    robot = Robot.load(toml)
    arrays: dict[str, dict[str, np.ndarray]] = {}
    with np.load(npz, allow_pickle=False) as data:
        for key in data.files:
            name, _, field = key.rpartition(".")
            if field in NPZ_FIELDS and name:
                arrays.setdefault(name, {})[field] = data[key]
    if not arrays:
        raise HexaposeError(f"{npz} holds no recording")
    recordings = {}
    for name, fields in arrays.items():
        missing = [f for f in ("times", "plan_euler", "euler") if f not in fields]
        if missing:
            raise HexaposeError(f"{npz}: recording {name!r} lacks {', '.join(missing)}")
        start = fields.pop("start_unix_ns", None)
        # kind "folder": read back, whichever runner filled it (a bag does not need it)
        recordings[name] = Recording(kind="folder", correction=name, n_motion=len(fields["times"]),
                                     start_unix_ns=None if start is None else int(start), **fields)
    return recordings, robot


class _Bag:
    """The writer, its connections and the messages, sorted by time when written."""

    def __init__(self) -> None:
        from rosbags.typesys import Stores, get_typestore

        self.store = get_typestore(Stores.ROS2_JAZZY)
        self.T = self.store.types
        self.topics: dict[str, tuple[str, bool]] = {}
        self.messages: list[tuple[int, int, str, Any]] = []
        """(log time ns, order, topic, message)"""

    def add(self, topic: str, msgtype: str, ns: int, message: Any, latched: bool = False) -> None:
        self.topics.setdefault(topic, (msgtype, latched))
        self.messages.append((int(ns), len(self.messages), topic, message))

    def header(self, ns: int, frame: str) -> Any:
        stamp = self.T["builtin_interfaces/msg/Time"](sec=int(ns // 1_000_000_000), nanosec=int(ns % 1_000_000_000))
        return self.T["std_msgs/msg/Header"](stamp=stamp, frame_id=frame)

    def vector(self, v: Any) -> Any:
        return self.T["geometry_msgs/msg/Vector3"](x=float(v[0]), y=float(v[1]), z=float(v[2]))

    def quaternion(self, q: Any) -> Any:
        return self.T["geometry_msgs/msg/Quaternion"](x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))

    def transform(self, ns: int, parent: str, child: str, p: Any, q: Any) -> Any:
        T = self.T
        return T["geometry_msgs/msg/TransformStamped"](
            header=self.header(ns, parent), child_frame_id=child,
            transform=T["geometry_msgs/msg/Transform"](translation=self.vector(p), rotation=self.quaternion(q)))

    def pose(self, ns: int, p: Any, q: Any) -> Any:
        T = self.T
        point = T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=float(p[2]))
        return T["geometry_msgs/msg/PoseStamped"](header=self.header(ns, WORLD_FRAME),
                                                  pose=T["geometry_msgs/msg/Pose"](position=point,
                                                                                   orientation=self.quaternion(q)))

    def write(self, path: pathlib.Path) -> None:
        from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
        from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer

        never = QosTime(sec=0x7FFFFFFF, nsec=0xFFFFFFFF)  # rclcpp's "infinite" duration

        def qos(latched: bool) -> Qos:
            return Qos(history=QosHistory.KEEP_LAST, depth=1 if latched else 100, reliability=QosReliability.RELIABLE,
                       durability=QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE,
                       deadline=never, lifespan=never, liveliness=QosLiveliness.AUTOMATIC,
                       liveliness_lease_duration=never, avoid_ros_namespace_conventions=False)

        writer = Writer(path, version=BAG_VERSION, storage_plugin=StoragePlugin.MCAP)
        # zstd chunks inside the MCAP file (what rosbag2's own MCAP storage writes with its zstd
        # presets): the bag is a third the size, and any MCAP reader decompresses it
        writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        with writer:
            connections = {topic: writer.add_connection(topic, msgtype, typestore=self.store,
                                                        offered_qos_profiles=[qos(latched)])
                           for topic, (msgtype, latched) in self.topics.items()}
            for ns, _, topic, message in sorted(self.messages, key=lambda m: (m[0], m[1])):
                msgtype = self.topics[topic][0]
                writer.write(connections[topic], ns, self.store.serialize_cdr(message, msgtype))


def write_bag(path: str | pathlib.Path, recordings: dict[str, Recording], robot: "Robot") -> pathlib.Path:
    """Write `recordings` (keyed by name) of a run of `robot` as the ROS 2 bag folder `path`
    (module doc), replacing one that is there; returns `path`. Raises HexaposeError on a
    recording it cannot write, or without `rosbags`."""
    require_rosbags()
    from .export.urdf import robot_to_urdf, urdf_joint_names

    path = pathlib.Path(path)
    if not recordings:
        raise HexaposeError("a ROS 2 bag needs at least one recording")
    bag = _Bag()
    T = bag.T
    static, descriptions = [], []
    starts = [int(log_time_ns(r.times[:1], r.start_unix_ns)[0]) for r in recordings.values() if len(r.times)]
    if not starts:
        raise HexaposeError("a ROS 2 bag needs a recording with at least one sample")
    first_ns = min(starts)  # the latched messages' instant: the bag's first
    for name, rec in recordings.items():
        if not name or any(c in name for c in "/ \t\n"):
            raise HexaposeError(f"recording name {name!r} cannot start a topic (no '/', no spaces)")
        frame = f"{name}/"
        for parent, child, xyz, quats in urdf_link_transforms(robot, None):
            static.append(bag.transform(first_ns, frame + parent, frame + child, xyz, quats[0]))
        descriptions.append((name, T["std_msgs/msg/String"](data=robot_to_urdf(robot.spec, frame_prefix=frame))))
        _recording_messages(bag, name, rec, robot, urdf_joint_names(robot.spec))
    # the latched ones first, at the bag's first instant: a player sends them before the rest
    bag.messages[:0] = [(first_ns, -3, "/tf_static", T["tf2_msgs/msg/TFMessage"](transforms=static))]
    bag.topics = {"/tf_static": ("tf2_msgs/msg/TFMessage", True),
                  "/robot_description": ("std_msgs/msg/String", True), **bag.topics}
    bag.messages.insert(1, (first_ns, -2, "/robot_description", descriptions[0][1]))
    for i, (name, message) in enumerate(descriptions):
        bag.topics[f"/{name}/robot_description"] = ("std_msgs/msg/String", True)
        bag.messages.insert(2 + i, (first_ns, -1, f"/{name}/robot_description", message))
    parent = path.parent
    parent.mkdir(parents=True, exist_ok=True)
    # into a new folder beside it, then in its place: a failure leaves the previous bag as it was
    staging = pathlib.Path(tempfile.mkdtemp(prefix=f".{path.name}-", dir=parent))
    try:
        bag.write(staging / path.name)
        if path.exists():
            shutil.rmtree(path)
        (staging / path.name).rename(path)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return path


def _recording_messages(bag: _Bag, name: str, rec: Recording, robot: "Robot", joint_names: list[str]) -> None:
    """One recording's messages (module doc) into `bag`."""
    T = bag.T
    ns_all = log_time_ns(rec.times, rec.start_unix_ns)
    keep = logged_samples(rec.times)
    ns = ns_all[keep].tolist()
    n_legs = robot.n_legs
    frame = f"{name}/"

    def rows(a: np.ndarray | None) -> np.ndarray | None:
        if a is None:
            return None
        if len(a) != len(rec.times):
            raise HexaposeError(f"recording {name!r}: an array has {len(a)} samples, times {len(rec.times)}")
        return np.asarray(a, dtype=float)[keep]

    body_q = None
    p_WB, euler_true = rows(rec.p_WB), rows(rec.euler_true)
    if p_WB is not None and euler_true is not None:
        R = np.array([_core.euler_to_matrix(np.ascontiguousarray(e), "paper") for e in euler_true])
        body_q = quaternions_xyzw(R)
        for k, t in enumerate(ns):
            bag.add(f"/{name}/pose", "geometry_msgs/msg/PoseStamped", t, bag.pose(t, p_WB[k], body_q[k]))
    q_links = rows(rec.q_meas if rec.q_meas is not None else rec.q_cmd)
    links = (urdf_link_transforms(robot, q_links) if q_links is not None and q_links.shape[1] == n_legs else [])
    if body_q is not None or links:
        for k, t in enumerate(ns):
            tfs = [bag.transform(t, WORLD_FRAME, frame + "base_link", p_WB[k], body_q[k])] if body_q is not None else []
            tfs += [bag.transform(t, frame + parent, frame + child, xyz, quats[k]) for parent, child, xyz, quats in links]
            bag.add("/tf", "tf2_msgs/msg/TFMessage", t, T["tf2_msgs/msg/TFMessage"](transforms=tfs))
    names = joint_names if rec.q_cmd is None or rec.q_cmd.shape[1] == n_legs else [
        f"leg{i}_{j}" for i in range(rec.q_cmd.shape[1]) for j in ("coxa", "femur", "tibia")]
    empty = np.zeros(0)

    def joint_state(t: int, position: np.ndarray | None, effort: np.ndarray | None) -> Any:
        return T["sensor_msgs/msg/JointState"](
            header=bag.header(t, ""), name=list(names),
            position=empty if position is None else np.ascontiguousarray(position.reshape(-1)),
            velocity=empty, effort=empty if effort is None else np.ascontiguousarray(effort.reshape(-1)))

    q_meas, torques, q_cmd = rows(rec.q_meas), rows(rec.torques), rows(rec.q_cmd)
    if q_meas is not None or torques is not None:
        for k, t in enumerate(ns):
            bag.add(f"/{name}/joint_states", "sensor_msgs/msg/JointState", t,
                    joint_state(t, None if q_meas is None else q_meas[k], None if torques is None else torques[k]))
    if q_cmd is not None:
        for k, t in enumerate(ns):
            bag.add(f"/{name}/joint_commands", "sensor_msgs/msg/JointState", t, joint_state(t, q_cmd[k], None))
    euler = rows(rec.euler)
    measured = np.isfinite(euler).all(axis=1)
    if measured.any():
        R = np.array([_core.euler_to_matrix(np.ascontiguousarray(e), "paper") for e in euler[measured]])
        quats = iter(quaternions_xyzw(R))
        none = np.zeros(9)
        none[0] = -1.0  # ROS: "this field is not provided"
        for k, t in enumerate(ns):
            if measured[k]:
                bag.add(f"/{name}/imu", "sensor_msgs/msg/Imu", t, T["sensor_msgs/msg/Imu"](
                    header=bag.header(t, frame + "base_link"), orientation=bag.quaternion(next(quats)),
                    orientation_covariance=np.zeros(9), angular_velocity=bag.vector((0, 0, 0)),
                    angular_velocity_covariance=none.copy(), linear_acceleration=bag.vector((0, 0, 0)),
                    linear_acceleration_covariance=none.copy()))
    plan_p = rows(rec.plan_positions)
    if plan_p is not None:
        plan_R = np.array([_core.euler_to_matrix(np.ascontiguousarray(e), "paper") for e in rows(rec.plan_euler)])
        plan_q = quaternions_xyzw(plan_R)
        for k, t in enumerate(ns):
            bag.add(f"/{name}/plan/pose", "geometry_msgs/msg/PoseStamped", t, bag.pose(t, plan_p[k], plan_q[k]))
    _contact_messages(bag, name, rec, robot, ns_all)


def _contact_messages(bag: _Bag, name: str, rec: Recording, robot: "Robot", ns_all: np.ndarray) -> None:
    """Per foot, a geometry_msgs/WrenchStamped in `world` at each contact instant (module doc):
    only with the normal forces, friction, contact points and normals all recorded."""
    needed = (rec.contact_index, rec.normal_force, rec.tangential_force_W, rec.p_WA, rec.contact_normal_W)
    if any(a is None for a in needed):
        return
    T = bag.T
    index = np.asarray(rec.contact_index, dtype=int)
    if index.ndim != 1 or np.any(index < 0) or np.any(index >= len(ns_all)) or np.any(np.diff(index) < 0):
        raise HexaposeError(f"recording {name!r}: contact_index must be increasing sample numbers")
    force = rec.normal_force[..., None] * rec.contact_normal_W + rec.tangential_force_W
    torque = np.cross(rec.p_WA, force)
    off = ~(np.isfinite(force).all(axis=2) & np.isfinite(torque).all(axis=2))
    force[off], torque[off] = 0.0, 0.0  # off the ground: no force
    from .export.urdf import urdf_leg_prefix

    # the URDF's leg prefixes: names a ROS topic takes (a leg "1" is "leg1")
    legs = ([urdf_leg_prefix(leg) for leg in robot.leg_names] if robot.n_legs == force.shape[1]
            else [f"leg{i}" for i in range(force.shape[1])])
    for m, t in enumerate(ns_all[index].tolist()):
        for i, leg in enumerate(legs):
            wrench = T["geometry_msgs/msg/Wrench"](force=bag.vector(force[m, i]), torque=bag.vector(torque[m, i]))
            bag.add(f"/{name}/contacts/{leg}", "geometry_msgs/msg/WrenchStamped", t,
                    T["geometry_msgs/msg/WrenchStamped"](header=bag.header(t, WORLD_FRAME), wrench=wrench))


def write_run_bag(folder: str | pathlib.Path, out: str | pathlib.Path | None = None) -> pathlib.Path:
    """The run folder `folder` (log.npz, robot.toml) as a ROS 2 bag in `out` (default
    `folder`/rosbag2); returns the bag's path."""
    require_rosbags()
    recordings, robot = read_run_folder(folder)
    return write_bag(pathlib.Path(folder) / BAG_DIR if out is None else out, recordings, robot)
