"""log.mcap: a run's recordings as an MCAP file with Foxglove's schemas, so it opens in Foxglove.

Every run folder writes one beside log.npz (`write_run_mcap`). Messages are JSON (MCAP message
encoding `json`, schema encoding `jsonschema`); Foxglove recognises its own schemas by name
(`foxglove.PoseInFrame`, `foxglove.FrameTransform`, `foxglove.FrameTransforms`,
`foxglove.SceneUpdate`, `foxglove.JointStates`), whose text in the file is Foxglove's official
JSON schema (`mcap_schemas.py`: the npm package @foxglove/schemas, which lists the fields every
message must have, `required`, and every message here has them); the others are ours
(`hexapose.*`, closed the same way), plain JSON that the Plot, Raw Messages and Table panels read,
and `std_msgs/String` for the robot description.

Topics, for each recording `<name>` (the correction, or `point_foot_reference`), only those whose
arrays the recording has (a hardware run has no body truth, no contacts):

    /robot_description         std_msgs/String            the first recording's URDF (below)
    /<name>/robot_description  std_msgs/String            the robot file's URDF with every link
                                                          named <name>/<link>, once
    /<name>/body/pose          foxglove.PoseInFrame       p_WB, R_WB in frame `world`
    /<name>/body/transform     foxglove.FrameTransform    world -> <name>/base_link (the same)
    /<name>/links              foxglove.FrameTransforms   every revolute URDF joint, parent -> child
                                                          link, at the measured joint angles (robot
                                                          given; q_cmd when nothing was measured;
                                                          the instants with every joint measured)
    /<name>/links/fixed        foxglove.FrameTransforms   the fixed URDF joints (foot frames), once
    /<name>/plan/pose          foxglove.PoseInFrame       the planned COG and attitude
    /<name>/plan/stance        hexapose.Stance            the plan's legs on the ground (a walk)
    /<name>/attitude/measured  hexapose.Attitude          the IMU's (heading, roll, pitch); only
                                                          the instants it was measured at
    /<name>/attitude/plan      hexapose.Attitude          the plan's
    /<name>/attitude/true      hexapose.Attitude          the simulation's truth
    /<name>/joints/command     foxglove.JointStates       q_cmd (position), qd_cmd (velocity)
    /<name>/joints/measured    foxglove.JointStates       q_meas (position), torques (effort); the
                                                          instants with every joint measured
    /<name>/contacts           hexapose.FootContacts      per foot: in contact, forces, point, slip
    /<name>/contacts/points    foxglove.SceneUpdate       a sphere at each loaded foot's contact point

Every channel but the contacts is logged at most `MCAP_RATE_HZ` (100 Hz: the samples
`logged_samples` keeps); the contacts at their own instants.

Attitudes are rad in the paper's convention (the Plot panel's `.@degrees` shows degrees). Times
are wall-clock: a sample at t s of the recording (0 at the end of settling) is logged at the
recording's `start_unix_ns` + round(t 1e9) ns (`log_time_ns`; a simulated run's start plus
simulated time), and each message's `timestamp` is that same instant (Foxglove places a message
by its timestamp). Link frames are `<name>/<URDF link>` so several recordings share one scene,
and the robot descriptions name their links so: Foxglove and Lichtblick draw the URDF of
`/robot_description` in those frames with no manual step (a URDF layer on
`/<name>/robot_description` draws another recording's). The robot's URDF and robot file are
also attached (`robot.urdf`, `robot.toml`).
"""

from __future__ import annotations

import json
import pathlib
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core
from .errors import HexaposeError
from .outputs import replacing
from .mcap_schemas import SCHEMAS
from .recording import Recording

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["write_mcap", "write_run_mcap", "MCAP_FILE", "WORLD_FRAME", "MCAP_RATE_HZ",
           "log_time_ns", "logged_samples", "urdf_link_transforms", "quaternions_xyzw"]

MCAP_FILE = "log.mcap"
"""The file's name in a run folder."""
WORLD_FRAME = "world"
"""Foxglove's frame of W (z up)."""
MCAP_RATE_HZ = 100.0
"""Hz: every per-sample channel is logged at most this often (every sample of a slower run; the
contacts at their own instants, 100 Hz in every run). log.mcap is for looking at a run (a 3D view
draws at most 60 frames a second, a plot is read by eye); log.npz keeps every sample. At 1 kHz
every sample made the default experiment's file 23 MB and took 4.9 s of its 18 s."""
_CONTACT_SPHERE_M = 0.02
"""m, the contact spheres' diameter when no robot is given (else the foot's diameter)."""
_CONTACT_COLOUR = {"r": 0.95, "g": 0.45, "b": 0.1, "a": 0.9}


# --- message pieces ------------------------------------------------------------------------
# The per-sample messages (thousands per channel) are formatted from templates rather than built
# as dicts for json.dumps: five times faster, and the same text (`%r` of a float is json's
# float repr). Every number they format is checked finite first: JSON has no NaN.


def log_time_ns(times: np.ndarray, start_unix_ns: int | None = None) -> np.ndarray:
    """(K,) int64 ns since the Unix epoch: the log time of samples at `times` s (0 at the end of
    settling) of a run whose `times` 0 was at `start_unix_ns` (None: 0, 1970-01-01)."""
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or not np.isfinite(t).all():
        raise HexaposeError("a recording's times must be a finite (K,) array of seconds")
    if t.size and (t[0] < 0.0 or np.any(np.diff(t) < 0.0)):
        raise HexaposeError("a recording's times must start at 0 s or later and never decrease")
    start = 0 if start_unix_ns is None else int(start_unix_ns)
    if not 0 <= start <= 2**62:
        raise HexaposeError(f"a recording's start must be 0 .. {2**62} ns since 1970, not {start}")
    return np.round(t * 1e9).astype(np.int64) + np.int64(start)


def _stamp_texts(ns: np.ndarray) -> list[str]:
    return ['{"sec":%d,"nsec":%d}' % (t // 1_000_000_000, t % 1_000_000_000) for t in ns.tolist()]


_VEC_TEXT = '{"x":%r,"y":%r,"z":%r}'
_QUAT_TEXT = '{"x":%r,"y":%r,"z":%r,"w":%r}'


def quaternions_xyzw(R: np.ndarray) -> np.ndarray:
    """(K, 4) the rotations (K, 3, 3) as unit quaternions, Foxglove's order (x, y, z, w)."""
    import mujoco

    out = np.empty((len(R), 4))
    q = np.empty(4)
    # MuJoCo's conversion (the simulator's own), so the file agrees with the simulation
    for k, R_k in enumerate(np.ascontiguousarray(R, dtype=float).reshape(-1, 9)):
        mujoco.mju_mat2Quat(q, R_k)
        out[k] = q[1], q[2], q[3], q[0]
    return out


def _json_string(text: str) -> str:
    return json.dumps(text)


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
            axis = axis / np.linalg.norm(axis)
        joints.append(_UrdfJoint(el.get("name"), el.find("parent").get("link"), el.find("child").get("link"),
                                 xyz, q_origin, axis))  # type: ignore[arg-type]
    return joints


def _joint_rotations(joint: _UrdfJoint, angles: np.ndarray) -> np.ndarray:
    """(K, 4) x, y, z, w: the child link's orientation in the parent's, the joint's origin
    rotation then its turn by `angles` (K,) rad about its axis (URDF's definition)."""
    import mujoco

    # q_origin * q is linear in q: the matrix's columns are q_origin times the unit quaternions
    left = np.empty((4, 4))
    column = np.empty(4)
    for i, unit in enumerate(np.eye(4)):
        mujoco.mju_mulQuat(column, joint.q_origin_wxyz, unit)
        left[:, i] = column
    turn = np.column_stack([np.cos(0.5 * angles), np.outer(np.sin(0.5 * angles), joint.axis)])
    wxyz = turn @ left.T
    return wxyz[:, [1, 2, 3, 0]]


def logged_samples(times: np.ndarray, rate: float = MCAP_RATE_HZ) -> np.ndarray:
    """The sample numbers the per-sample channels log: the first, then each one at least
    1 / `rate` s after the last one kept, and the last sample."""
    t = np.asarray(times, dtype=float)
    if t.size == 0:
        return np.zeros(0, dtype=int)
    period = 1.0 / rate - 1e-9  # a 1 kHz clock's 10th sample is 10 ms on, give or take rounding
    keep = [0]
    for k in range(1, len(t)):
        if t[k] - t[keep[-1]] >= period:
            keep.append(k)
    if keep[-1] != len(t) - 1:
        keep.append(len(t) - 1)
    return np.asarray(keep, dtype=int)


def _link_transform_texts(robot: "Robot", q: np.ndarray | None, prefix: str,
                          stamps: list[str]) -> list[str]:
    """Per instant, the `foxglove.FrameTransforms` text of `robot`'s URDF joints, parent ->
    child link: the revolute ones at joint angles `q` (K, n_legs, 3) rad, or with `q` None
    the fixed ones (one instant per stamp): what a URDF reader (ROS's robot_state_publisher,
    say) makes of the joint angles. Frames are `prefix` + the link name."""
    per_joint = []
    for parent, child, xyz, rotations in urdf_link_transforms(robot, q):
        head = ('{"timestamp":%s,"parent_frame_id":' + _json_string(prefix + parent).replace("%", "%%")
                + ',"child_frame_id":' + _json_string(prefix + child).replace("%", "%%")
                + ',"translation":' + (_VEC_TEXT % xyz).replace("%", "%%") + ',"rotation":')
        rows = [tuple(r) for r in rotations.tolist()]
        if q is None:
            rows = rows * len(stamps)
        per_joint.append([head % st + _QUAT_TEXT % r + "}" for st, r in zip(stamps, rows)])
    return ['{"transforms":[' + ",".join(parts) + "]}" for parts in zip(*per_joint)]


def urdf_link_transforms(robot: "Robot", q: np.ndarray | None
                         ) -> list[tuple[str, str, tuple[float, float, float], np.ndarray]]:
    """`robot`'s URDF joints as (parent link, child link, translation m, rotations (K, 4)
    x, y, z, w): the revolute ones at joint angles `q` (K, n_legs, 3) rad, or with `q` None the
    fixed ones ((1, 4) each): the child link's pose in the parent's, what a URDF reader (ROS's
    robot_state_publisher) makes of the joint angles. Shared by log.mcap and the ROS 2 bag."""
    from .export.urdf import robot_to_urdf, urdf_joint_names

    column = {name: i for i, name in enumerate(urdf_joint_names(robot.spec))}
    flat = None if q is None else np.asarray(q, dtype=float).reshape(len(q), -1)
    out = []
    for j in _cached_urdf_joints(robot, robot_to_urdf):
        if (j.axis is None) != (q is None):
            continue
        if flat is None:
            w = j.q_origin_wxyz
            rotations = np.array([[w[1], w[2], w[3], w[0]]])
        else:
            rotations = _joint_rotations(j, flat[:, column[j.name]])
        out.append((j.parent, j.child, j.xyz, rotations))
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


def _dumps(message: dict[str, Any]) -> str:
    return json.dumps(message, separators=(",", ":"), allow_nan=False)


@dataclass
class _Channel:
    topic: str
    schema: str
    log_times: np.ndarray
    """(n,) int64 ns, increasing."""
    messages: list[str]
    """n JSON texts."""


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


_SAMPLED = ("plan_euler", "euler", "plan_positions", "plan_stance", "q_cmd", "qd_cmd", "p_WB", "R_WB",
            "euler_true", "q_meas", "torques")
"""The recording's arrays with one row per sample."""
_MEASURED = ("euler", "q_meas", "torques")
"""Of those, the ones a sensor fills: NaN where nothing was measured (a hardware run without an
IMU, a servo that did not answer). Their channels leave such samples out (a viewer keeps the
last message), as the ROS 2 bag does; a non-finite value in any other array is an error."""


def _finite_rows(value: np.ndarray | None) -> np.ndarray | None:
    """Per sample, whether every value of `value`'s row is finite (None without the array)."""
    if value is None:
        return None
    return np.isfinite(np.asarray(value, dtype=float).reshape(len(value), -1)).all(axis=1)


def _channels(name: str, rec: Recording, robot: "Robot | None") -> list[_Channel]:
    """The channels of one recording (module doc), only those whose arrays it has."""
    ns = log_time_ns(rec.times, rec.start_unix_ns)
    K = len(ns)
    for field in _SAMPLED:
        value = getattr(rec, field)
        if value is None:
            continue
        if len(value) != K:
            raise HexaposeError(f"recording {name!r}: {field} has {len(value)} samples, times {K}")
        if field not in _MEASURED and value.dtype != bool and not np.isfinite(value).all():
            raise HexaposeError(f"recording {name!r}: {field} has values that are not finite (NaN or "
                                "infinite), which JSON cannot carry")
    frame = f"{name}/"
    full, contact_ns = rec, ns  # the contacts keep their own instants
    keep = logged_samples(rec.times)
    ns, K = ns[keep], len(keep)
    rec = _samples_of(rec, keep)
    stamps = _stamp_texts(ns)
    out: list[_Channel] = []

    def add(topic: str, schema: str, texts: list[str], measured: np.ndarray | None = None) -> None:
        # `measured`: per sample whether its values were measured (the others left out)
        if measured is None:
            out.append(_Channel(f"/{name}/{topic}", schema, ns, texts))
        elif measured.any():
            out.append(_Channel(f"/{name}/{topic}", schema, ns[measured],
                                [t for t, m in zip(texts, measured.tolist()) if m]))

    def pose_texts(p: np.ndarray, quats: np.ndarray) -> list[str]:
        template = ('{"timestamp":%s,"frame_id":' + _json_string(WORLD_FRAME) + ',"pose":{"position":'
                    + _VEC_TEXT + ',"orientation":' + _QUAT_TEXT + "}}")
        return [template % (st, *pk, *qk) for st, pk, qk in zip(stamps, p.tolist(), quats.tolist())]

    if rec.p_WB is not None and rec.R_WB is not None:
        quats = quaternions_xyzw(rec.R_WB)
        add("body/pose", "foxglove.PoseInFrame", pose_texts(rec.p_WB, quats))
        template = ('{"timestamp":%s,"parent_frame_id":' + _json_string(WORLD_FRAME).replace("%", "%%")
                    + ',"child_frame_id":' + _json_string(frame + "base_link").replace("%", "%%")
                    + ',"translation":' + _VEC_TEXT + ',"rotation":' + _QUAT_TEXT + "}")
        add("body/transform", "foxglove.FrameTransform",
            [template % (st, *pk, *qk) for st, pk, qk in zip(stamps, rec.p_WB.tolist(), quats.tolist())])
    q_links = rec.q_meas if rec.q_meas is not None else rec.q_cmd
    if robot is not None and q_links is not None and robot.n_legs == q_links.shape[1] and K:
        # the instants with every joint measured (q_cmd's are all finite)
        links_at = _finite_rows(q_links)
        if links_at.any():
            out.append(_Channel(f"/{name}/links", "foxglove.FrameTransforms", ns[links_at],
                                _link_transform_texts(robot, q_links[links_at], frame,
                                                      [st for st, m in zip(stamps, links_at.tolist()) if m])))
        # the fixed joints (foot centre and tip frames) once, at the first instant: Foxglove
        # keeps a transform until a newer one comes, and fetches the last one when seeking
        fixed = _link_transform_texts(robot, None, frame, stamps[:1])
        if fixed and fixed[0] != '{"transforms":[]}':
            out.append(_Channel(f"/{name}/links/fixed", "foxglove.FrameTransforms", ns[:1], fixed))
    if rec.plan_positions is not None:
        plan_R = np.array([_core.euler_to_matrix(np.asarray(e, dtype=float), "paper") for e in rec.plan_euler])
        add("plan/pose", "foxglove.PoseInFrame", pose_texts(rec.plan_positions, quaternions_xyzw(plan_R)))
    if rec.plan_stance is not None:
        legs = json.dumps(_leg_names(rec, robot), separators=(",", ":")).replace("%", "%%")
        template = '{"timestamp":%s,"name":' + legs + ',"in_stance":%s}'
        add("plan/stance", "hexapose.Stance",
            [template % (st, json.dumps([bool(v) for v in row], separators=(",", ":")))
             for st, row in zip(stamps, rec.plan_stance.tolist())])
    template = '{"timestamp":%s,"heading":%r,"roll":%r,"pitch":%r}'
    for which, euler in (("measured", rec.euler), ("plan", rec.plan_euler), ("true", rec.euler_true)):
        if euler is not None:
            rows = np.where(np.isfinite(euler), euler, 0.0).astype(float)  # the unmeasured left out below
            add(f"attitude/{which}", "hexapose.Attitude",
                [template % (st, *e) for st, e in zip(stamps, rows.tolist())], _finite_rows(euler))
    names = _joint_names(rec, robot)

    def joint_texts(**fields: np.ndarray | None) -> list[str]:
        # foxglove.JointStates: per joint its name and the fields recorded (the others absent)
        present = {k: np.asarray(v, dtype=float).reshape(K, -1) for k, v in fields.items() if v is not None}
        heads = [('{"name":' + _json_string(n)).replace("%", "%%") for n in names]
        template = ('{"timestamp":%s,"joints":['
                    + ",".join(h + "".join(',"%s":%%r' % k for k in present) + "}" for h in heads) + "]}")
        columns = [c.tolist() for c in present.values()]  # plain floats: %r is then json's repr
        return [template % (st, *[v for j in range(len(names)) for v in (c[k][j] for c in columns)])
                for k, st in enumerate(stamps)]

    if rec.q_cmd is not None:
        add("joints/command", "foxglove.JointStates", joint_texts(position=rec.q_cmd, velocity=rec.qd_cmd))
    if rec.q_meas is not None or rec.torques is not None:
        # an instant is written when each of its measured fields is finite for every joint
        measured = [m for m in (_finite_rows(rec.q_meas), _finite_rows(rec.torques)) if m is not None]
        measured = np.logical_and.reduce(measured)
        clean = {k: None if v is None else np.where(np.isfinite(v), v, 0.0)
                 for k, v in (("position", rec.q_meas), ("effort", rec.torques))}
        add("joints/measured", "foxglove.JointStates", joint_texts(**clean), measured)
    if robot is not None and K:
        from .export.urdf import robot_to_urdf

        # the robot with this recording's frames, once at its first instant (a viewer keeps the
        # last message of a topic, and fetches it when seeking); `/robot_description` is the
        # first recording's (`write_mcap`)
        description = _dumps({"data": robot_to_urdf(robot.spec, frame_prefix=frame)})
        out.append(_Channel(f"/{name}/robot_description", "std_msgs/String", ns[:1], [description]))
    out += _contact_channels(name, full, robot, contact_ns)
    return out


def _samples_of(rec: Recording, keep: np.ndarray) -> Recording:
    """`rec` with its per-sample arrays (`_SAMPLED`, and times) at the samples `keep` only;
    the contacts as they were (their `contact_index` counts the full samples)."""
    import dataclasses

    thinned = {field: getattr(rec, field)[keep] for field in _SAMPLED if getattr(rec, field) is not None}
    return dataclasses.replace(rec, times=rec.times[keep], **thinned)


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
    legs = [_json_string(leg) for leg in _leg_names(rec, robot)]
    times = ns[index]
    stamps = _stamp_texts(times)
    # per field, per instant and foot, its JSON text, or None where it is not finite (left out);
    # formatted from plain floats (`%r` is json's float repr), not dicts a message for json.dumps
    texts = {k: _field_texts(k, v) for k, v in present.items()}
    heads = ['{"name":' + leg for leg in legs]

    def feet(m: int) -> str:
        parts = []
        for i, head in enumerate(heads):
            parts.append(head + "".join(f',"{k}":{t[m][i]}' for k, t in texts.items() if t[m][i] is not None) + "}")
        return ",".join(parts)

    out = [_Channel(f"/{name}/contacts", "hexapose.FootContacts", times,
                    ['{"timestamp":%s,"feet":[%s]}' % (stamps[m], feet(m)) for m in range(len(index))])]
    if rec.p_WA is not None:
        size = 2.0 * robot.foot_radius if robot is not None and robot.foot_radius > 0 else _CONTACT_SPHERE_M
        points = texts["point"]
        loaded = None if rec.in_contact is None else np.asarray(rec.in_contact).astype(bool).tolist()
        ball = ('{"pose":{"position":%s,"orientation":{"x":0.0,"y":0.0,"z":0.0,"w":1.0}},"size":'
                + _dumps({"x": size, "y": size, "z": size}).replace("%", "%%")
                + ',"color":' + _dumps(_CONTACT_COLOUR).replace("%", "%%") + "}")
        scene = _template({"deletions": [], "entities": [{
            "timestamp": _SLOT, "frame_id": WORLD_FRAME, "id": f"{name}/contacts",
            "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": False, "metadata": [],
            "arrows": [], "cubes": [], "spheres": _SLOT, "cylinders": [], "lines": [], "triangles": [],
            "texts": [], "models": []}]})
        messages = []
        for m in range(len(index)):
            balls = [ball % point for i, point in enumerate(points[m])
                     if point is not None and (loaded is None or loaded[m][i])]
            messages.append(scene % (stamps[m], "[" + ",".join(balls) + "]"))
        out.append(_Channel(f"/{name}/contacts/points", "foxglove.SceneUpdate", times, messages))
    return out


_SLOT = "\x00slot"
"""a placeholder value in a message `_template` makes a %-template of"""


def _template(message: dict[str, Any]) -> str:
    """`_dumps(message)` as a %-template, each `_SLOT` value its `%s`: the message's text
    exactly, its variable parts formatted in."""
    return _dumps(message).replace("%", "%%").replace(_dumps(_SLOT), "%s")


def _field_texts(field: str, values: np.ndarray) -> list[list[str | None]]:
    """Per instant and foot, the JSON text of a contact field (`_contact_channels`): a bool,
    a number, or an {x, y, z}; None where a number is not finite (JSON has no NaN)."""
    if field == "in_contact":
        return [["true" if v else "false" for v in row] for row in np.asarray(values).astype(bool).tolist()]
    v = np.asarray(values, dtype=np.float64)
    finite = np.isfinite(v) if field == "normal_force" else np.isfinite(v).all(axis=-1)
    if field == "normal_force":
        return [[repr(x) if f else None for x, f in zip(row, ok)] for row, ok in zip(v.tolist(), finite.tolist())]
    return [[_VEC_TEXT % tuple(x) if f else None for x, f in zip(row, ok)]
            for row, ok in zip(v.tolist(), finite.tolist())]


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
    # Foxglove and Lichtblick draw the URDF of the topic `/robot_description` with no manual
    # step: the first recording's; the others' are `/<name>/robot_description` (a URDF layer
    # with source "topic" draws each)
    first = next((c for c in channels if c.topic.endswith("/robot_description")), None)
    if first is not None:
        channels.append(_Channel("/robot_description", first.schema, first.log_times, first.messages))
    # through a temporary: no half-written file that a reader would choke on, and a failure
    # leaves the previous log.mcap as it was
    with replacing(path, "wb") as stream:
        _write(Writer(stream, compression=CompressionType.ZSTD), recordings, channels, robot)
    return path


def _write(writer: Any, recordings: dict[str, Recording], channels: list[_Channel],
           robot: "Robot | None") -> None:
    """The file's records: header, schemas, channels, every message in log-time order, the
    metadata, the attachments, the summary."""
    writer.start(profile="", library="hexapose")
    schema_ids = {}
    for schema in sorted({c.schema for c in channels}):
        schema_ids[schema] = writer.register_schema(name=schema, encoding="jsonschema",
                                                    data=json.dumps(SCHEMAS[schema]).encode("utf-8"))
    channel_ids = [writer.register_channel(topic=c.topic, message_encoding="json",
                                           schema_id=schema_ids[c.schema]) for c in channels]

    # every message in log-time order (channels in order at one instant), so a chunk holds one
    # stretch of time
    times = np.concatenate([c.log_times for c in channels])
    owner = np.concatenate([np.full(len(c.log_times), i) for i, c in enumerate(channels)])
    number = np.concatenate([np.arange(len(c.log_times)) for c in channels])
    order = np.lexsort((owner, times))
    for t, i, n in zip(times[order].tolist(), owner[order].tolist(), number[order].tolist()):
        writer.add_message(channel_id=channel_ids[i], log_time=t, publish_time=t,
                           data=channels[i].messages[n].encode("utf-8"), sequence=n)
    first = next(iter(recordings.values()))
    writer.add_metadata("hexapose", {
        "kind": first.kind,
        "recordings": ",".join(recordings),
        "corrections": ",".join(r.correction for r in recordings.values()),
        "robot": robot.name if robot is not None else "",
        "time_origin": "log time = the recording's start_unix_ns (the wall clock at its 0 s, the end of "
                       "settling; a simulated run's start plus simulated time) + its time, ns since 1970 UTC",
        "start_unix_ns": ",".join(str(r.start_unix_ns if r.start_unix_ns is not None else 0)
                                  for r in recordings.values()),
        "attitude_convention": "paper (heading, roll, pitch), rad",
        "frames": "world (z up); <recording>/<URDF link>",
    })
    if robot is not None:
        from .export.urdf import robot_to_urdf

        at = int(first.start_unix_ns or 0)  # the run's start
        writer.add_attachment(create_time=at, log_time=at, name="robot.urdf", media_type="application/xml",
                              data=robot_to_urdf(robot.spec).encode("utf-8"))
        writer.add_attachment(create_time=at, log_time=at, name="robot.toml", media_type="application/toml",
                              data=robot.spec.text.encode("utf-8"))
    writer.finish()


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
