"""log.mcap: a run's recordings as an MCAP file with Foxglove's schemas, so it opens in Foxglove.

Every run folder writes one beside log.npz (`write_run_mcap`). Messages are JSON (MCAP message
encoding `json`, schema encoding `jsonschema`); Foxglove recognises its own schemas by name
(`foxglove.PoseInFrame`, `foxglove.FrameTransform`, `foxglove.FrameTransforms`,
`foxglove.SceneUpdate`), the others are ours (`hexapose.*`), plain JSON that the Plot, Raw
Messages and Table panels read. The JSON schemas below are written from Foxglove's published
field tables; ours also list which fields every message has (`required`) and refuse others, so a
reader can validate every message.

Topics, for each recording `<name>` (the correction, or `point_foot_reference`), only those whose
arrays the recording has (a hardware run has no body truth, no contacts):

    /<name>/body/pose          foxglove.PoseInFrame       p_WB, R_WB in frame `world`
    /<name>/body/transform     foxglove.FrameTransform    world -> <name>/base_link (the same)
    /<name>/links              foxglove.FrameTransforms   every revolute URDF joint, parent -> child
                                                          link, at the measured joint angles (robot
                                                          given; q_cmd when nothing was measured)
    /<name>/links/fixed        foxglove.FrameTransforms   the fixed URDF joints (foot frames), once
    /<name>/plan/pose          foxglove.PoseInFrame       the planned COG and attitude
    /<name>/plan/stance        hexapose.Stance            the plan's legs on the ground (a walk)
    /<name>/attitude/measured  hexapose.Attitude          the IMU's (heading, roll, pitch)
    /<name>/attitude/plan      hexapose.Attitude          the plan's
    /<name>/attitude/true      hexapose.Attitude          the simulation's truth
    /<name>/joints/command     hexapose.JointState        q_cmd (position), qd_cmd (velocity)
    /<name>/joints/measured    hexapose.JointState        q_meas (position), torques (effort)
    /<name>/contacts           hexapose.FootContacts      per foot: in contact, forces, point, slip
    /<name>/contacts/points    foxglove.SceneUpdate       a sphere at each loaded foot's contact point

Attitudes are rad in the paper's convention (the Plot panel's `.@degrees` shows degrees). Times:
a sample at t s of the recording (0 at the end of settling) is logged at round(t 1e9) ns, and
each message's `timestamp` is that same instant (Foxglove places a message by its timestamp).
Link frames are `<name>/<URDF link>` so several recordings share one scene: give Foxglove's URDF
layer the robot's URDF (attached to the file as `robot.urdf`, also `hexapose export urdf`) with
frame prefix `<name>/`.
"""

from __future__ import annotations

import heapq
import json
import math
import pathlib
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Iterator

import numpy as np

from . import _core
from .errors import HexaposeError
from .recording import Recording

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["write_mcap", "write_run_mcap", "MCAP_FILE", "WORLD_FRAME", "SCHEMAS",
           "log_time_ns", "link_transforms"]

MCAP_FILE = "log.mcap"
"""The file's name in a run folder."""
WORLD_FRAME = "world"
"""Foxglove's frame of W (z up)."""
_CONTACT_SPHERE_M = 0.02
"""m, the contact spheres' diameter when no robot is given (else the foot's diameter)."""
_CONTACT_COLOUR = {"r": 0.95, "g": 0.45, "b": 0.1, "a": 0.9}


# --- JSON schemas --------------------------------------------------------------------------
# Foxglove's are open (no `required`); ours, and the parts of Foxglove's we fill, are closed, so
# a reader validates what we write. The field names and meanings are Foxglove's own.


def _obj(properties: dict[str, Any], title: str | None = None, description: str | None = None,
         optional: tuple[str, ...] = ()) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "object"}
    if title:
        out["title"] = title
    if description:
        out["description"] = description
    out["properties"] = properties
    out["required"] = [k for k in properties if k not in optional]
    out["additionalProperties"] = False
    return out


def _num(description: str) -> dict[str, Any]:
    return {"type": "number", "description": description}


_TIME = _obj({"sec": {"type": "integer", "minimum": 0},
              "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}, "time")
_VECTOR3 = _obj({a: _num(f"{a} coordinate length") for a in "xyz"}, "foxglove.Vector3")
_QUATERNION = _obj({a: _num(f"{a} value") for a in "xyzw"}, "foxglove.Quaternion")
_POSE = _obj({"position": _VECTOR3, "orientation": _QUATERNION}, "foxglove.Pose",
             "A position and orientation for an object or reference frame in 3D space")
_COLOUR = _obj({c: _num(f"{c} between 0 and 1") for c in "rgba"}, "foxglove.Color")
_DURATION = _obj({"sec": {"type": "integer"},
                  "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}, "duration")

_FRAME_TRANSFORM = _obj({
    "timestamp": _TIME,
    "parent_frame_id": {"type": "string", "description": "Name of the parent frame"},
    "child_frame_id": {"type": "string", "description": "Name of the child frame"},
    "translation": _VECTOR3,
    "rotation": _QUATERNION,
}, "foxglove.FrameTransform", "A transform between two reference frames in 3D space")

_SPHERE = _obj({"pose": _POSE, "size": _VECTOR3, "color": _COLOUR}, "foxglove.SpherePrimitive",
               "A sphere (size: its diameter along each axis)")


def _array(items: dict[str, Any], description: str) -> dict[str, Any]:
    return {"type": "array", "items": items, "description": description}


_NULLABLE_NUMBER = {"type": ["number", "null"]}
_NULLABLE_VECTOR3 = {"anyOf": [_VECTOR3, {"type": "null"}]}

SCHEMAS: dict[str, dict[str, Any]] = {
    "foxglove.PoseInFrame": _obj({
        "timestamp": _TIME,
        "frame_id": {"type": "string", "description": "Frame of reference for pose position and orientation"},
        "pose": _POSE,
    }, "foxglove.PoseInFrame", "A timestamped pose for an object or reference frame in 3D space"),
    "foxglove.FrameTransform": _FRAME_TRANSFORM,
    "foxglove.FrameTransforms": _obj({"transforms": _array(_FRAME_TRANSFORM, "Array of transforms")},
                                     "foxglove.FrameTransforms", "An array of FrameTransform messages"),
    "foxglove.SceneUpdate": _obj({
        "deletions": _array(_obj({}), "Scene entities to delete (none: each update replaces its entity)"),
        "entities": _array(_obj({
            "timestamp": _TIME,
            "frame_id": {"type": "string"},
            "id": {"type": "string"},
            "lifetime": _DURATION,
            "frame_locked": {"type": "boolean"},
            "spheres": _array(_SPHERE, "Sphere primitives"),
        }, "foxglove.SceneEntity"), "Scene entities to add or replace"),
    }, "foxglove.SceneUpdate", "An update to the entities displayed in a 3D scene"),
    "hexapose.Attitude": _obj({
        "timestamp": _TIME,
        "heading": _num("rad, rotation about the world's z axis (paper convention)"),
        "roll": _num("rad (paper convention)"),
        "pitch": _num("rad (paper convention)"),
    }, "hexapose.Attitude", "The body's attitude (heading, roll, pitch) in the paper's convention"),
    "hexapose.JointState": _obj({
        "timestamp": _TIME,
        "name": _array({"type": "string"}, "joint names, legs in robot-file order x (coxa, femur, tibia)"),
        "position": _array({"type": "number"}, "rad, one per name, or empty"),
        "velocity": _array({"type": "number"}, "rad/s, one per name, or empty"),
        "effort": _array({"type": "number"}, "N m, one per name, or empty"),
    }, "hexapose.JointState", "Joint states, the fields of ROS's sensor_msgs/JointState"),
    "hexapose.Stance": _obj({
        "timestamp": _TIME,
        "name": _array({"type": "string"}, "leg names"),
        "in_stance": _array({"type": "boolean"}, "the plan has the leg on the ground"),
    }, "hexapose.Stance", "The plan's stance legs"),
    "hexapose.FootContacts": _obj({
        "timestamp": _TIME,
        "name": _array({"type": "string"}, "leg names"),
        "in_contact": _array({"type": "boolean"}, "the foot touches the ground"),
        "normal_force": _array(_NULLABLE_NUMBER, "N, >= 0"),
        "tangential_force": _array(_VECTOR3, "N, world frame: the friction force on the foot"),
        "point": _array(_NULLABLE_VECTOR3, "m, world frame: the contact point (null off the ground)"),
        "slip_velocity": _array(_NULLABLE_VECTOR3,
                                "m/s, world frame: the foot's material point at the contact point "
                                "(0 for pure rolling; null off the ground)"),
    }, "hexapose.FootContacts", "Each foot's contact with the ground",
        optional=("in_contact", "normal_force", "tangential_force", "point", "slip_velocity")),
}
"""Every schema the file may hold, by name."""


# --- message pieces ------------------------------------------------------------------------


def log_time_ns(times: np.ndarray) -> np.ndarray:
    """(K,) int64 ns: the log time of samples at `times` s (0 at the end of settling)."""
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or not np.isfinite(t).all():
        raise HexaposeError("a recording's times must be a finite (K,) array of seconds")
    if t.size and (t[0] < 0.0 or np.any(np.diff(t) < 0.0)):
        raise HexaposeError("a recording's times must start at 0 s or later and never decrease")
    return np.round(t * 1e9).astype(np.int64)


def _stamp(ns: int) -> dict[str, int]:
    return {"sec": int(ns // 1_000_000_000), "nsec": int(ns % 1_000_000_000)}


def _vec(v: np.ndarray) -> dict[str, float] | None:
    if not np.isfinite(v).all():
        return None
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    q = np.empty(4)
    # MuJoCo's conversion (the simulator's own), so the file agrees with the simulation
    import mujoco

    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=float).reshape(9))
    return q


def _quat(q_wxyz: np.ndarray) -> dict[str, float]:
    return {"x": float(q_wxyz[1]), "y": float(q_wxyz[2]), "z": float(q_wxyz[3]), "w": float(q_wxyz[0])}


def _pose(p: np.ndarray, R: np.ndarray) -> dict[str, Any]:
    return {"position": _vec(p), "orientation": _quat(_quat_wxyz(R))}


def _number(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


@dataclass(frozen=True)
class _UrdfJoint:
    name: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    q_origin_wxyz: np.ndarray
    axis: np.ndarray | None
    """None for a fixed joint."""


def _urdf_joints(urdf: str) -> list[_UrdfJoint]:
    """The URDF's joints, in document order."""
    import mujoco

    joints = []
    for el in ET.fromstring(urdf).iter("joint"):
        origin = el.find("origin")
        xyz = tuple(float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split())
        rpy = np.array([float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()])
        q_origin = np.empty(4)
        # URDF's rpy: roll about the fixed x, then pitch about the fixed y, then yaw about the fixed z
        mujoco.mju_euler2Quat(q_origin, rpy, "XYZ")
        axis = None
        if el.get("type") != "fixed":
            axis_el = el.find("axis")
            axis = np.array([float(v) for v in (axis_el.get("xyz") if axis_el is not None else "1 0 0").split()])
        joints.append(_UrdfJoint(el.get("name"), el.find("parent").get("link"), el.find("child").get("link"),
                                 xyz, q_origin, axis))  # type: ignore[arg-type]
    return joints


def link_transforms(robot: "Robot", q: np.ndarray | None, prefix: str = "") -> list[dict[str, Any]]:
    """The joints of `robot`'s URDF export as parent -> child link transforms: the revolute ones
    at joint angles `q` (n_legs, 3) rad, or with `q` None the fixed ones (the same at every
    instant); what a URDF reader (ROS's robot_state_publisher, say) makes of the joint angles.
    Frames are `prefix` + the link name. Without timestamps (the caller adds them)."""
    import mujoco

    from .export.urdf import robot_to_urdf, urdf_joint_names

    angles = {} if q is None else dict(zip(urdf_joint_names(robot.spec), np.asarray(q, dtype=float).reshape(-1)))
    out = []
    rotation = np.empty(4)
    turn = np.empty(4)
    for j in _cached_urdf_joints(robot, robot_to_urdf):
        if (j.axis is None) != (q is None):
            continue
        if j.axis is None:
            rotation[:] = j.q_origin_wxyz
        else:
            mujoco.mju_axisAngle2Quat(turn, j.axis, angles[j.name])
            mujoco.mju_mulQuat(rotation, j.q_origin_wxyz, turn)
        out.append({"parent_frame_id": prefix + j.parent, "child_frame_id": prefix + j.child,
                    "translation": {"x": j.xyz[0], "y": j.xyz[1], "z": j.xyz[2]},
                    "rotation": _quat(rotation)})
    return out


_URDF_CACHE: dict[int, tuple[Any, list[_UrdfJoint]]] = {}


def _cached_urdf_joints(robot: "Robot", to_urdf: Any) -> list[_UrdfJoint]:
    hit = _URDF_CACHE.get(id(robot))
    if hit is None or hit[0] is not robot:
        hit = (robot, _urdf_joints(to_urdf(robot.spec)))
        _URDF_CACHE.clear()  # one robot at a time is all a run needs
        _URDF_CACHE[id(robot)] = hit
    return hit[1]


# --- channels ------------------------------------------------------------------------------

_Message = tuple[int, int, bytes]
"""(log time ns, channel index, JSON bytes)"""


def _dumps(message: dict[str, Any]) -> bytes:
    return json.dumps(message, separators=(",", ":"), allow_nan=False).encode("utf-8")


@dataclass
class _Channel:
    topic: str
    schema: str
    messages: Iterator[tuple[int, dict[str, Any]]]
    """(log time ns, message) in time order."""


def _leg_names(rec: Recording, robot: "Robot | None") -> list[str]:
    n = _n_legs(rec)
    if robot is not None and robot.n_legs == n:
        return list(robot.leg_names)
    return [f"leg{i}" for i in range(n)]


def _n_legs(rec: Recording) -> int:
    for field in ("q_cmd", "q_meas", "torques", "plan_stance", "normal_force", "in_contact", "p_WA"):
        value = getattr(rec, field)
        if value is not None:
            return int(value.shape[1])
    return 0


def _joint_names(rec: Recording, robot: "Robot | None") -> list[str]:
    if robot is not None and robot.n_legs == _n_legs(rec):
        from .export.urdf import urdf_joint_names

        return urdf_joint_names(robot.spec)
    return [f"{leg}_{j}" for leg in _leg_names(rec, None) for j in ("coxa", "femur", "tibia")]


def _channels(name: str, rec: Recording, robot: "Robot | None") -> list[_Channel]:
    """The channels of one recording (module doc), only those whose arrays it has."""
    ns = log_time_ns(rec.times)
    K = len(ns)
    for field in ("plan_euler", "euler", "plan_positions", "plan_stance", "q_cmd", "qd_cmd", "p_WB", "R_WB",
                  "euler_true", "q_meas", "torques"):
        value = getattr(rec, field)
        if value is not None and len(value) != K:
            raise HexaposeError(f"recording {name!r}: {field} has {len(value)} samples, times {K}")
    frame = f"{name}/"
    out: list[_Channel] = []

    def per_sample(make):
        return ((int(ns[k]), make(k)) for k in range(K))

    if rec.p_WB is not None and rec.R_WB is not None:
        p, R = rec.p_WB, rec.R_WB
        out.append(_Channel(f"/{name}/body/pose", "foxglove.PoseInFrame", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "frame_id": WORLD_FRAME, "pose": _pose(p[k], R[k])})))
        out.append(_Channel(f"/{name}/body/transform", "foxglove.FrameTransform", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "parent_frame_id": WORLD_FRAME,
                       "child_frame_id": frame + "base_link", "translation": _vec(p[k]),
                       "rotation": _quat(_quat_wxyz(R[k]))})))
    q_links = rec.q_meas if rec.q_meas is not None else rec.q_cmd
    if robot is not None and q_links is not None and robot.n_legs == q_links.shape[1]:
        def links(k):
            stamp = _stamp(ns[k])
            return {"transforms": [{"timestamp": stamp, **t} for t in link_transforms(robot, q_links[k], frame)]}
        out.append(_Channel(f"/{name}/links", "foxglove.FrameTransforms", per_sample(links)))
        # the fixed joints (foot centre and tip frames) once, at the first instant: Foxglove
        # keeps a transform until a newer one comes, and fetches the last one when seeking
        fixed = [{"timestamp": _stamp(ns[0]), **t} for t in link_transforms(robot, None, frame)]
        if fixed and K:
            out.append(_Channel(f"/{name}/links/fixed", "foxglove.FrameTransforms",
                                iter([(int(ns[0]), {"transforms": fixed})])))
    if rec.plan_positions is not None:
        plan_R = [_core.euler_to_matrix(np.asarray(e, dtype=float), "paper") for e in rec.plan_euler]
        out.append(_Channel(f"/{name}/plan/pose", "foxglove.PoseInFrame", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "frame_id": WORLD_FRAME,
                       "pose": _pose(rec.plan_positions[k], plan_R[k])})))
    if rec.plan_stance is not None:
        legs = _leg_names(rec, robot)
        out.append(_Channel(f"/{name}/plan/stance", "hexapose.Stance", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "name": legs,
                       "in_stance": [bool(v) for v in rec.plan_stance[k]]})))
    for which, euler in (("measured", rec.euler), ("plan", rec.plan_euler), ("true", rec.euler_true)):
        if euler is not None:
            out.append(_Channel(f"/{name}/attitude/{which}", "hexapose.Attitude", per_sample(
                lambda k, e=euler: {"timestamp": _stamp(ns[k]), "heading": float(e[k, 0]),
                                    "roll": float(e[k, 1]), "pitch": float(e[k, 2])})))
    joints = _joint_names(rec, robot)

    def flat(a, k):
        return [] if a is None else [float(v) for v in a[k].reshape(-1)]

    if rec.q_cmd is not None:
        out.append(_Channel(f"/{name}/joints/command", "hexapose.JointState", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "name": joints, "position": flat(rec.q_cmd, k),
                       "velocity": flat(rec.qd_cmd, k), "effort": []})))
    if rec.q_meas is not None or rec.torques is not None:
        out.append(_Channel(f"/{name}/joints/measured", "hexapose.JointState", per_sample(
            lambda k: {"timestamp": _stamp(ns[k]), "name": joints, "position": flat(rec.q_meas, k),
                       "velocity": [], "effort": flat(rec.torques, k)})))
    out += _contact_channels(name, rec, robot, ns)
    return out


def _contact_channels(name: str, rec: Recording, robot: "Robot | None", ns: np.ndarray) -> list[_Channel]:
    fields = {"in_contact": rec.in_contact, "normal_force": rec.normal_force,
              "tangential_force": rec.tangential_force_W, "point": rec.p_WA, "slip_velocity": rec.slip_velocity_W}
    present = {k: v for k, v in fields.items() if v is not None}
    if rec.contact_index is None or not present:
        return []
    index = np.asarray(rec.contact_index, dtype=int)
    if index.ndim != 1 or np.any(index < 0) or np.any(index >= len(ns)) or np.any(np.diff(index) < 0):
        raise HexaposeError(f"recording {name!r}: contact_index must be increasing sample numbers")
    for k, v in present.items():
        if len(v) != len(index):
            raise HexaposeError(f"recording {name!r}: {k} has {len(v)} instants, contact_index {len(index)}")
    legs = _leg_names(rec, robot)
    encode = {"in_contact": lambda row: [bool(v) for v in row],
              "normal_force": lambda row: [_number(float(v)) for v in row],
              "tangential_force": lambda row: [_vec(np.nan_to_num(v)) for v in row],
              "point": lambda row: [_vec(v) for v in row],
              "slip_velocity": lambda row: [_vec(v) for v in row]}

    def contacts(m):
        msg = {"timestamp": _stamp(ns[index[m]]), "name": legs}
        msg.update({k: encode[k](v[m]) for k, v in present.items()})
        return msg

    out = [_Channel(f"/{name}/contacts", "hexapose.FootContacts",
                    ((int(ns[index[m]]), contacts(m)) for m in range(len(index))))]
    if rec.p_WA is not None:
        size = 2.0 * robot.foot_radius if robot is not None and robot.foot_radius > 0 else _CONTACT_SPHERE_M
        p_WA, loaded = rec.p_WA, rec.in_contact

        def spheres(m):
            stamp = _stamp(ns[index[m]])
            balls = [{"pose": {"position": _vec(p_WA[m, i]), "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}},
                      "size": {"x": size, "y": size, "z": size}, "color": _CONTACT_COLOUR}
                     for i in range(p_WA.shape[1])
                     if np.isfinite(p_WA[m, i]).all() and (loaded is None or loaded[m, i])]
            return {"deletions": [], "entities": [{"timestamp": stamp, "frame_id": WORLD_FRAME,
                                                   "id": f"{name}/contacts", "lifetime": {"sec": 0, "nsec": 0},
                                                   "frame_locked": False, "spheres": balls}]}
        out.append(_Channel(f"/{name}/contacts/points", "foxglove.SceneUpdate",
                            ((int(ns[index[m]]), spheres(m)) for m in range(len(index)))))
    return out


# --- the file ------------------------------------------------------------------------------


def write_mcap(path: str | pathlib.Path, recordings: dict[str, Recording],
               robot: "Robot | None" = None) -> pathlib.Path:
    """Write `recordings` (keyed by their topic prefix: the correction, or a reference run's
    name) to the MCAP file `path` (module doc); with `robot`, also the link transforms, the
    joint and leg names, and the robot's URDF and robot file as attachments. Returns the path.
    Raises HexaposeError on a recording it cannot write (times that go back, arrays of the
    wrong length, a name that is not a topic)."""
    from mcap.writer import CompressionType, Writer

    path = pathlib.Path(path)
    if not recordings:
        raise HexaposeError("write_mcap needs at least one recording")
    channels: list[_Channel] = []
    for name, rec in recordings.items():
        if not name or any(c in name for c in "/ \t\n"):
            raise HexaposeError(f"recording name {name!r} cannot start a topic (no '/', no spaces)")
        channels += _channels(name, rec, robot)
    with path.open("wb") as stream:
        writer = Writer(stream, compression=CompressionType.ZSTD)
        writer.start(profile="", library="hexapose")
        schema_ids = {}
        for schema in sorted({c.schema for c in channels}):
            schema_ids[schema] = writer.register_schema(name=schema, encoding="jsonschema",
                                                        data=json.dumps(SCHEMAS[schema]).encode("utf-8"))
        channel_ids = [writer.register_channel(topic=c.topic, message_encoding="json",
                                               schema_id=schema_ids[c.schema]) for c in channels]

        def stream_of(i: int, channel: _Channel) -> Iterator[_Message]:
            for t, message in channel.messages:
                yield t, i, _dumps(message)

        # one merged stream in log-time order, so a chunk holds one stretch of time
        sequence = [0] * len(channels)
        for t, i, data in heapq.merge(*(stream_of(i, c) for i, c in enumerate(channels)),
                                      key=lambda m: (m[0], m[1])):
            writer.add_message(channel_id=channel_ids[i], log_time=t, publish_time=t, data=data,
                               sequence=sequence[i])
            sequence[i] += 1
        first = next(iter(recordings.values()))
        writer.add_metadata("hexapose", {
            "kind": first.kind,
            "recordings": ",".join(recordings),
            "corrections": ",".join(r.correction for r in recordings.values()),
            "robot": robot.name if robot is not None else "",
            "time_origin": "log time 0 ns = 0 s of the recording (the end of settling)",
            "attitude_convention": "paper (heading, roll, pitch), rad",
            "frames": "world (z up); <recording>/<URDF link>",
        })
        if robot is not None:
            from .export.urdf import robot_to_urdf

            writer.add_attachment(create_time=0, log_time=0, name="robot.urdf", media_type="application/xml",
                                  data=robot_to_urdf(robot.spec).encode("utf-8"))
            writer.add_attachment(create_time=0, log_time=0, name="robot.toml", media_type="application/toml",
                                  data=robot.spec.text.encode("utf-8"))
        writer.finish()
    return path


def write_run_mcap(out: str | pathlib.Path, recordings: dict[str, Recording],
                   robot: "Robot | None" = None) -> pathlib.Path | None:
    """A run folder's log.mcap: `write_mcap` into `out`/log.mcap, called after the folder's
    other files; if it fails, the partial file is removed, one `hexapose: warning:` line goes to
    stderr, and None is returned (the rest of the folder stands)."""
    path = pathlib.Path(out) / MCAP_FILE
    try:
        return write_mcap(path, recordings, robot)
    except Exception as exc:  # noqa: BLE001 - the run folder is complete without it
        path.unlink(missing_ok=True)
        words = " ".join(str(exc).split()) or type(exc).__name__
        print(f"hexapose: warning: {MCAP_FILE} not written ({type(exc).__name__}: {words}); "
              "the rest of the run folder is complete", file=sys.stderr)
        return None
