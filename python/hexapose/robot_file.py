"""Load and validate robot files (TOML) into frozen, read-only specs.

A robot file is the single source of a robot's geometry: the core, the MJCF for
MuJoCo and the URDF export are all generated from the `RobotSpec` made here.
The schema is described in the packaged `robots/paper-hexapod.toml`, whose
comments are its reference; in short:

    schema = 1, name, description?
    [foot]     shape = "point" | "sphere" | "cylinder", radius (m)
    [masses]   body, coxa, femur, tibia, foot (kg)
    [stance]   body_position (m, W), body_attitude_deg, attitude_convention,
               [stance.footholds] one (3,) point in W per leg name
    [servo]?   kp, damping, armature, max_torque, goal_profile
    [calibration]?  protocol, units_per_turn, centre, device_limits, max_speed_deg_s?,
               [calibration.legs] per leg: ids, direction?, zero_offset_deg?, centre?
    [controller]?  the online controller's limits, each optional: max_joint_speed_deg_s,
               max_linear_accel, max_angular_accel_deg_s2, max_linear_jerk,
               max_angular_jerk_deg_s3, max_height_rate, max_offset_rate,
               max_attitude_rate_deg_s, max_height_accel, max_offset_accel,
               max_attitude_accel_deg_s2, min_margin, max_heading_hold_rate_deg_s,
               landing_lag_ms, landing_share, handover_hold_ms, contact_load_n;
               [controller.levelling]? kp, ki (roll, pitch, yaw), max_integral_deg,
               max_correction_deg, max_rate_deg_s, heading;
               [controller.sag]? compensate, stiffness (coxa, femur, tibia)
    [supervisor]?  the real-time loop's supervisor's thresholds, each optional:
               tilt_margin_deg, debounce_s, drop_margin, handover_s, stuck_s,
               stuck_progress, stuck_distance, stuck_tilt_deg, levelling_bound_s
    [[legs]]   name, root_position, mount_yaw_deg, coxa/femur/tibia_length,
               knee, coxa/femur/tibia_limits_deg

Degrees exist only in the file (keys ending in `_deg`); every spec field is SI.
Numbers must lie in plausible ranges (hexapose.limits: lengths 1 mm to 10 m, masses 1 g to
1000 kg, ...), and the stance must stand: at load the core's own inverse kinematics solves
it, and a leg that cannot reach its foothold or would break a joint limit is refused.
Every problem is reported as a `RobotFileError` naming the file, the dotted key
(e.g. `legs[2].femur_length`) and what is wrong, in one line, because a builder
editing the file by hand needs to find the line to fix without reading code.
"""

from __future__ import annotations

import dataclasses
import math
import pathlib
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .errors import (HexaposeError, InvalidContactError, JointLimitError, NotConvergedError,
                     UnreachableError)
from .files import read_text_file
from .controller_spec import ControllerSpec, parse_controller
from .limits import (ANGLE_MAX_DEG, LENGTH_RANGE_M, MASS_RANGE_KG, POSITION_MAX_M, SERVO_RANGES, SUPERVISOR_RANGES,
                     TOTAL_MASS_MAX_KG, WORLD_MAX_M)
from .toml_fields import FieldReader, frozen, type_name

__all__ = [
    "RobotFileError",
    "LegSpec",
    "FootSpec",
    "MassSpec",
    "StanceSpec",
    "ServoSpec",
    "CalibrationSpec",
    "LegCalibrationSpec",
    "RobotSpec",
    "SUPERVISOR_KEYS",
    "FOOT_SHAPES",
    "KNEE_BRANCHES",
    "ATTITUDE_CONVENTIONS",
    "SERVO_PROTOCOLS",
    "MAX_LEGS",
    "DEFAULT_SERVO",
    "GOAL_PROFILES",
    "load_robot_file",
    "parse_robot_toml",
    "native_robot",
]

SCHEMA_VERSION = 1
MAX_LEGS = 8
FOOT_SHAPES = ("point", "sphere", "cylinder")
KNEE_BRANCHES = ("up", "down")
ATTITUDE_CONVENTIONS = ("paper", "ypr")
# servo protocols of the optional [calibration] table: (id or channel range, device range)
# dynamixel2 ticks (extended position range), ssc32 us, maestro quarter-us, lx16a units
SERVO_PROTOCOLS = {
    "dynamixel2": ((0, 252), (-1_048_575, 1_048_575)),
    "ssc32": ((0, 31), (500, 2500)),
    "maestro": ((0, 23), (256, 16320)),
    "lx16a": ((0, 253), (0, 1000)),
}

# m: a stance foothold this far off the ground z = 0 is not on it
_ON_GROUND_TOLERANCE_M = 1e-6

# leg names become parts of URDF/MJCF identifiers and file columns, so keep
# them to characters every consumer accepts without escaping
_LEG_NAME_RE = re.compile(r"^[A-Za-z0-9_-]{1,32}$")


class RobotFileError(HexaposeError):
    """A robot file cannot be read or breaks the schema.

    The message is one line: `<file>: <dotted key>: <what is wrong>`.
    """


@dataclass(frozen=True, eq=False)
class LegSpec:
    """One leg's geometry and joint limits (MATH.md section 2).

    Compared by identity (it holds numpy arrays); compare fields explicitly.
    """

    name: str
    p_BO: np.ndarray
    """(3,) m, body frame B: the coxa (root) joint O of this leg."""
    mount_yaw: float
    """rad, about body z: the leg frame L's x axis (leg zero direction)."""
    coxa_length: float
    """m, L1 >= 0."""
    femur_length: float
    """m, L2 > 0."""
    tibia_length: float
    """m, L3 > 0, knee to foot tip."""
    knee: str
    """"up" (theta3 < 0) or "down" (theta3 > 0)."""
    limits: np.ndarray
    """(3, 2) rad: rows coxa, femur, tibia; columns min, max."""


@dataclass(frozen=True)
class FootSpec:
    """The foot's shape; a cylinder's axis lies along the knee axis."""

    shape: str
    """"point" | "sphere" | "cylinder"."""
    radius: float
    """m, 0.0 for a point foot."""


@dataclass(frozen=True)
class MassSpec:
    """Link masses in kg (each leg has the same four), for simulation."""

    body: float
    coxa: float
    femur: float
    tibia: float
    foot: float


@dataclass(frozen=True, eq=False)
class StanceSpec:
    """The default standing pose. Compared by identity (holds numpy arrays)."""

    body_position: np.ndarray
    """(3,) m, world frame W: the body's COG, p_WB."""
    body_attitude: np.ndarray
    """(3,) rad, Euler angles in `attitude_convention` order:
    paper = (heading, roll, pitch), ypr = (yaw, pitch, roll)."""
    attitude_convention: str
    """"paper" | "ypr" (MATH.md section 3)."""
    footholds: np.ndarray
    """(n_legs, 3) m, world frame W: p_WF per leg, in leg order."""


@dataclass(frozen=True)
class ServoSpec:
    """Position-servo model for simulation (torque = kp (q_ref - q) - damping qdot)."""

    kp: float
    """N m / rad."""
    damping: float
    """N m s / rad."""
    armature: float
    """kg m^2, rotor inertia reflected to the joint."""
    max_torque: float
    """N m, symmetric saturation."""
    goal_profile: str = "step"
    """How a servo moves to each new goal (`GOAL_PROFILES`): "step", at once (the goal jumps at
    every control tick); "linear", at a constant speed over one control period (a DYNAMIXEL X's
    time-based profile: docs/hardware.md, "The estimate in simulated time")."""


@dataclass(frozen=True)
class LegCalibrationSpec:
    """One leg's servos, joints coxa, femur, tibia (hexapose.hardware.calibration)."""

    ids: tuple[int, int, int]
    """Bus id or controller channel per joint."""
    direction: tuple[int, int, int]
    """+1 or -1: the sign of device units per joint angle."""
    zero_offset: tuple[float, float, float]
    """rad: the joint angle at which the servo sits at `centre`."""
    centre: tuple[int, int, int]
    """Device units at the zero offset."""


@dataclass(frozen=True)
class CalibrationSpec:
    """The optional [calibration] table: how joint angles map to servo commands."""

    protocol: str
    """"dynamixel2" | "ssc32" | "maestro" | "lx16a"."""
    units_per_turn: float
    """Device units per revolution of the servo (> 0)."""
    device_limits: tuple[int, int]
    """[min, max] device units every command must stay within."""
    max_speed: float | None
    """rad/s, the fastest joint motion allowed, None when not given."""
    legs: tuple[LegCalibrationSpec, ...]
    """In leg order."""
    return_delay_us: int | None = None
    """dynamixel2: every servo's Return Delay Time (us, even, 0 to 508), which `run` and `drive`
    set at the startup (with the torque off only) and the link's budget counts; None: the
    servos' own, taken as the factory 500 us."""


GOAL_PROFILES = ("step", "linear")
"""`[servo] goal_profile`'s values (`ServoSpec.goal_profile`)."""

# Defaults of the optional [servo] table. damping 4.0 is critical damping,
# c = 2 sqrt(kp J), for J = 0.02 kg m^2: the 0.005 armature plus an estimated
# 0.015 kg m^2 of load on a stance femur joint (a sixth of the 2 kg body at
# about 0.2 m, ~0.013, plus the tibia and foot, ~0.002). Joints that carry less
# (a coxa, a swinging leg) are then overdamped, which a position servo tolerates.
DEFAULT_SERVO = ServoSpec(kp=200.0, damping=4.0, armature=0.005, max_torque=5.0)


@dataclass(frozen=True, eq=False)
class RobotSpec:
    """A validated robot file. Compared by identity (holds numpy arrays)."""

    name: str
    description: str
    legs: tuple[LegSpec, ...]
    """In file order, which is the joint order everywhere."""
    foot: FootSpec
    masses: MassSpec
    stance: StanceSpec
    servo: ServoSpec
    source: pathlib.Path | None
    """The file it was loaded from, None when parsed from a string."""
    text: str
    """The file's text, so a run folder can copy it verbatim."""
    calibration: CalibrationSpec | None = None
    """The optional [calibration] table, None when absent."""
    controller: ControllerSpec = ControllerSpec()
    """The optional [controller] table (every field unset when absent)."""
    supervisor: tuple[tuple[str, float], ...] = ()
    """The optional [supervisor] table: the thresholds it sets, (name, value) pairs by
    `runtime.supervisor.SupervisorSettings`'s field names, SI (deg to rad); empty when absent."""

    @property
    def leg_names(self) -> tuple[str, ...]:
        """Leg names in leg (joint) order."""
        return tuple(leg.name for leg in self.legs)

    @property
    def n_legs(self) -> int:
        return len(self.legs)


def load_robot_file(path: str | pathlib.Path) -> RobotSpec:
    """Read and validate a robot file; raises `RobotFileError` on any problem."""
    text, resolved = read_text_file(path, RobotFileError, "robot file")
    return _parse(text, str(path), resolved)


def parse_robot_toml(text: str, source: str = "<string>") -> RobotSpec:
    """Validate a robot file given as text; `source` names it in error messages."""
    return _parse(text, source, None)


def _parse(text: str, label: str, source: pathlib.Path | None) -> RobotSpec:
    v = FieldReader(label, RobotFileError)
    doc = v.document(text, SCHEMA_VERSION,
                     required={"schema", "name", "foot", "masses", "stance", "legs"},
                     optional={"description", "servo", "calibration", "controller", "supervisor"})
    name = v.string(doc, "name")
    description = v.string(doc, "description") if "description" in doc else ""

    foot = _parse_foot(v, v.table(doc, "foot"))
    masses = _parse_masses(v, v.table(doc, "masses"))
    servo = _parse_servo(v, v.table(doc, "servo")) if "servo" in doc else DEFAULT_SERVO
    legs = _parse_legs(v, doc, foot)
    stance = _parse_stance(v, v.table(doc, "stance"), tuple(leg.name for leg in legs))
    calibration = (_parse_calibration(v, v.table(doc, "calibration"),
                                      tuple(leg.name for leg in legs))
                   if "calibration" in doc else None)
    controller = (parse_controller(v, v.table(doc, "controller"),
                                   calibration.max_speed if calibration is not None else None)
                  if "controller" in doc else ControllerSpec())
    supervisor = _parse_supervisor(v, v.table(doc, "supervisor")) if "supervisor" in doc else ()
    total = masses.body + len(legs) * (masses.coxa + masses.femur + masses.tibia + masses.foot)
    if total > TOTAL_MASS_MAX_KG:
        v.fail("masses", f"the robot weighs {total:g} kg in all (body and {len(legs)} legs), above the "
                         f"{TOTAL_MASS_MAX_KG:g} kg hexapose simulates")

    spec = RobotSpec(
        name=name,
        description=description,
        legs=legs,
        foot=foot,
        masses=masses,
        stance=stance,
        servo=servo,
        source=source,
        text=text,
        calibration=calibration,
        controller=controller,
        supervisor=supervisor,
    )
    _check_stance(v, spec)
    return spec


def native_robot(spec: RobotSpec, stance_footholds: np.ndarray | None = None) -> "_core.Robot":
    """The core's robot of `spec` (legs, limits, foot): its kinematics, for `Robot` and for the
    stance check at load; with `stance_footholds` (n_legs, 3) m, W, the footholds its
    `solve_pose` uses."""
    legs = [
        (
            leg.name,
            [float(x) for x in leg.p_BO],
            float(leg.mount_yaw),
            [leg.coxa_length, leg.femur_length, leg.tibia_length],
            leg.knee,
            [[float(a), float(b)] for a, b in leg.limits],
        )
        for leg in spec.legs
    ]
    return _core.Robot(legs, spec.foot.shape, float(spec.foot.radius), stance_footholds)


def _check_stance(v: FieldReader, spec: RobotSpec) -> None:
    """The stance stands: every foot reaches its foothold on the flat ground z = 0 within its
    joint limits, by the core's inverse kinematics, with the tip on the foothold (`none`) and,
    for round feet, with the contact there (`holonomic`, where every correction starts)."""
    stance = spec.stance
    R_WB = _core.euler_to_matrix(np.asarray(stance.body_attitude), stance.attitude_convention)
    n = spec.n_legs
    points, normals = np.zeros((n, 3)), np.tile([0.0, 0.0, 1.0], (n, 1))
    where = "from stance.body_position and stance.body_attitude_deg"
    native = native_robot(spec)
    for correction in ("none",) if spec.foot.shape == "point" else ("none", "holonomic"):
        how = "its tip" if correction == "none" else "its contact point"
        try:
            native.solve(np.asarray(stance.body_position), R_WB, np.asarray(stance.footholds), points,
                         normals, correction)
            continue
        except HexaposeError as exc:
            e = exc  # reported below, outside the handler: one error, no chained traceback
        if isinstance(e, UnreachableError):
            v.fail(f"stance.footholds.{e.leg_name}",
                   f"leg {e.leg_name} cannot put {how} on its foothold {where}: out of its reach "
                   f"(too far from, or too near, its femur joint) by {e.excess_m * 1e3:.2f} mm; move "
                   "the foothold or the body, or change the leg's lengths")
        if isinstance(e, JointLimitError):
            lo, hi = math.degrees(e.min_rad), math.degrees(e.max_rad)
            angle = math.degrees(e.angle_rad)
            by = lo - angle if angle < lo else angle - hi
            v.fail(f"legs[{e.leg}].{e.joint}_limits_deg",
                   f"leg {e.leg_name} stands (stance.footholds.{e.leg_name}, {how} on it) with its "
                   f"{e.joint} at {angle:.2f} deg, outside its limits [{lo:g}, {hi:g}] deg by "
                   f"{by:.2f} deg; widen the limits or move the foothold")
        if isinstance(e, (InvalidContactError, NotConvergedError)):
            v.fail(f"stance.footholds.{e.leg_name}", f"the stance has no foot contact: {e}")
        v.fail("stance", f"the stance cannot be solved: {e}")


def _parse_foot(v: FieldReader, t: dict[str, Any]) -> FootSpec:
    v.keys(t, "foot", required={"shape"}, optional={"radius"})
    shape = v.choice(t, "foot.shape", FOOT_SHAPES)
    if shape == "point":
        radius = v.number(t, "foot.radius") if "radius" in t else 0.0
        if radius != 0.0:
            v.fail("foot.radius", f"must be absent or 0 for a point foot, got {radius!r}")
    else:
        if "radius" not in t:
            v.fail("foot.radius", f"missing key (required for a {shape} foot, in m)")
        radius = v.in_range(t, "foot.radius", *LENGTH_RANGE_M, "m")
    return FootSpec(shape=shape, radius=float(radius))


def _parse_masses(v: FieldReader, t: dict[str, Any]) -> MassSpec:
    fields = ("body", "coxa", "femur", "tibia", "foot")
    v.keys(t, "masses", required=set(fields))
    return MassSpec(**{f: v.in_range(t, f"masses.{f}", *MASS_RANGE_KG, "kg") for f in fields})


def _parse_servo(v: FieldReader, t: dict[str, Any]) -> ServoSpec:
    v.keys(t, "servo", optional={"kp", "damping", "armature", "max_torque", "goal_profile"})
    units = {"kp": "N m/rad", "damping": "N m s/rad", "armature": "kg m^2", "max_torque": "N m"}
    values: dict[str, Any] = {key: v.in_range(t, f"servo.{key}", *SERVO_RANGES[key], units[key])
                              for key in units if key in t}
    if "goal_profile" in t:
        values["goal_profile"] = v.choice(t, "servo.goal_profile", GOAL_PROFILES)
    return dataclasses.replace(DEFAULT_SERVO, **values)


def _parse_calibration(v: FieldReader, t: dict[str, Any],
                       leg_names: tuple[str, ...]) -> CalibrationSpec:
    v.keys(t, "calibration",
           required={"protocol", "units_per_turn", "centre", "device_limits", "legs"},
           optional={"max_speed_deg_s", "return_delay_us"})
    protocol = v.choice(t, "calibration.protocol", tuple(SERVO_PROTOCOLS))
    return_delay_us = None
    if "return_delay_us" in t:
        # the DYNAMIXEL register's range, in its 2 us unit
        return_delay_us = v.integer(t, "calibration.return_delay_us")
        if protocol != "dynamixel2":
            v.fail("calibration.return_delay_us", f"is a DYNAMIXEL servo's setting; {protocol} has none")
        if not (0 <= return_delay_us <= 508 and return_delay_us % 2 == 0):
            v.fail("calibration.return_delay_us",
                   f"must be an even number of us from 0 to 508 (the servo counts 2 us units), got {return_delay_us}")
    (id_lo, id_hi), (dev_lo, dev_hi) = SERVO_PROTOCOLS[protocol]
    v.positive(t, "calibration.units_per_turn")
    units_per_turn = v.in_range(t, "calibration.units_per_turn", 1.0, 1e7, "units")
    lo, hi = v.int_vector(t, "calibration.device_limits", 2)
    if not dev_lo <= lo < hi <= dev_hi:
        v.fail("calibration.device_limits",
               f"[min, max] must have {dev_lo} <= min < max <= {dev_hi} for {protocol}, "
               f"got [{lo}, {hi}]")
    centre = v.integer(t, "calibration.centre")
    if not lo <= centre <= hi:
        v.fail("calibration.centre", f"{centre} is outside device_limits [{lo}, {hi}]")
    max_speed = (math.radians(v.in_range(t, "calibration.max_speed_deg_s", 1e-3, 1e5, "deg/s"))
                 if "max_speed_deg_s" in t else None)

    lt = v.per_leg_table(t, "calibration.legs", leg_names, "its servos")
    legs = []
    seen: dict[int, str] = {}
    for name in leg_names:
        k = f"calibration.legs.{name}"
        x = lt[name]
        if not isinstance(x, dict):
            v.fail(k, f"must be a table, got {type_name(x)}")
        v.keys(x, k, required={"ids"}, optional={"direction", "zero_offset_deg", "centre"})
        ids = v.int_vector(x, f"{k}.ids", 3)
        for j, i in enumerate(ids):
            if not id_lo <= i <= id_hi:
                v.fail(f"{k}.ids[{j}]", f"{i} is outside {id_lo}-{id_hi} for {protocol}")
            if i in seen:
                v.fail(f"{k}.ids[{j}]", f"id {i} is used twice (also {seen[i]})")
            seen[i] = f"{k}.ids[{j}]"
        direction = v.int_vector(x, f"{k}.direction", 3) if "direction" in x else (1, 1, 1)
        for j, d in enumerate(direction):
            if d not in (1, -1):
                v.fail(f"{k}.direction[{j}]", f"must be 1 or -1, got {d}")
        offset = (tuple(math.radians(a) for a in v.angles(x, f"{k}.zero_offset_deg", 3))
                  if "zero_offset_deg" in x else (0.0, 0.0, 0.0))
        centres = v.int_vector(x, f"{k}.centre", 3) if "centre" in x else (centre,) * 3
        for j, c in enumerate(centres):
            if not lo <= c <= hi:
                v.fail(f"{k}.centre[{j}]", f"{c} is outside device_limits [{lo}, {hi}]")
        legs.append(LegCalibrationSpec(ids=ids, direction=direction,  # type: ignore[arg-type]
                                       zero_offset=offset, centre=centres))  # type: ignore[arg-type]
    return CalibrationSpec(protocol=protocol, units_per_turn=units_per_turn,
                           device_limits=(lo, hi), max_speed=max_speed, legs=tuple(legs),
                           return_delay_us=return_delay_us)


SUPERVISOR_KEYS = {
    "tilt_margin_deg": ("tilt_margin", math.pi / 180.0, "deg"),
    "debounce_s": ("debounce_s", 1.0, "s"),
    "drop_margin": ("drop_margin", 1.0, "m"),
    "handover_s": ("handover_s", 1.0, "s"),
    "stuck_s": ("stuck_s", 1.0, "s"),
    "stuck_progress": ("stuck_progress", 1.0, "(share)"),
    "stuck_distance": ("stuck_distance", 1.0, "m"),
    "stuck_tilt_deg": ("stuck_tilt", math.pi / 180.0, "deg"),
    "levelling_bound_s": ("levelling_bound_s", 1.0, "s"),
}
"""[supervisor] keys: the `runtime.supervisor.SupervisorSettings` field each sets, the factor to
SI (deg to rad), the unit; the ranges are `limits.SUPERVISOR_RANGES`."""


def _parse_supervisor(v: FieldReader, t: dict[str, Any]) -> tuple[tuple[str, float], ...]:
    v.keys(t, "supervisor", optional=set(SUPERVISOR_KEYS))
    out = []
    for key, (name, to_si, unit) in SUPERVISOR_KEYS.items():
        if key in t:
            lo, hi = SUPERVISOR_RANGES[key]
            out.append((name, v.in_range(t, f"supervisor.{key}", lo, hi, unit) * to_si))
    return tuple(out)


_LEG_KEYS = {
    "name", "root_position", "mount_yaw_deg", "coxa_length", "femur_length",
    "tibia_length", "knee", "coxa_limits_deg", "femur_limits_deg", "tibia_limits_deg",
}


def _parse_legs(v: FieldReader, doc: dict[str, Any], foot: FootSpec) -> tuple[LegSpec, ...]:
    raw_legs = doc["legs"]
    if not isinstance(raw_legs, list) or not all(isinstance(x, dict) for x in raw_legs):
        v.fail("legs", f"must be an array of tables ([[legs]]), got {type_name(raw_legs)}")
    if len(raw_legs) == 0:
        v.fail("legs", "at least 1 leg is required")
    if len(raw_legs) > MAX_LEGS:
        v.fail("legs", f"at most {MAX_LEGS} legs are supported, got {len(raw_legs)}")

    legs: list[LegSpec] = []
    seen: dict[str, int] = {}
    for i, t in enumerate(raw_legs):
        k = f"legs[{i}]"
        v.keys(t, k, required=_LEG_KEYS)
        name = v.string(t, f"{k}.name")
        if not _LEG_NAME_RE.match(name):
            v.fail(f"{k}.name", f"{name!r} must be 1 to 32 characters among A-Z a-z 0-9 _ -")
        if name in seen:
            v.fail(f"{k}.name", f"duplicate leg name {name!r} (also legs[{seen[name]}].name)")
        seen[name] = i

        p_BO = v.vector(t, f"{k}.root_position", 3, bound=POSITION_MAX_M)
        mount_yaw = math.radians(v.in_range(t, f"{k}.mount_yaw_deg", -ANGLE_MAX_DEG, ANGLE_MAX_DEG, "deg"))
        # a coxa of 0 is allowed: the coxa and femur axes then meet
        coxa = v.number(t, f"{k}.coxa_length")
        if coxa != 0.0:
            coxa = v.in_range(t, f"{k}.coxa_length", *LENGTH_RANGE_M, "m", also="or 0")
        femur = v.in_range(t, f"{k}.femur_length", *LENGTH_RANGE_M, "m")
        tibia = v.in_range(t, f"{k}.tibia_length", *LENGTH_RANGE_M, "m")
        # the foot centre sits at s = L3 - R on the tibia; it must lie past the knee
        if foot.radius >= tibia:
            v.fail(f"{k}.tibia_length",
                   f"{tibia!r} m must exceed the foot radius {foot.radius!r} m")
        knee = v.choice(t, f"{k}.knee", KNEE_BRANCHES)

        limits_deg = np.empty((3, 2))
        for row, joint in enumerate(("coxa", "femur", "tibia")):
            jk = f"{k}.{joint}_limits_deg"
            lo, hi = v.angles(t, jk, 2)
            if not lo < hi:
                v.fail(jk, f"[min, max] must have min < max, got [{float(lo)!r}, {float(hi)!r}]")
            limits_deg[row] = (lo, hi)

        legs.append(LegSpec(
            name=name,
            p_BO=frozen(p_BO),
            mount_yaw=mount_yaw,
            coxa_length=coxa,
            femur_length=femur,
            tibia_length=tibia,
            knee=knee,
            limits=frozen(np.radians(limits_deg)),
        ))
    return tuple(legs)


def _parse_stance(v: FieldReader, t: dict[str, Any], leg_names: tuple[str, ...]) -> StanceSpec:
    v.keys(t, "stance",
           required={"body_position", "body_attitude_deg", "attitude_convention", "footholds"})
    p_WB = v.vector(t, "stance.body_position", 3, bound=WORLD_MAX_M)
    if not p_WB[2] > 0.0:
        v.fail("stance.body_position[2]", f"the body must stand above the ground z = 0, got {float(p_WB[2])!r} m")
    attitude_deg = v.angles(t, "stance.body_attitude_deg", 3)
    convention = v.choice(t, "stance.attitude_convention", ATTITUDE_CONVENTIONS)

    ft = v.per_leg_table(t, "stance.footholds", leg_names, "a foothold")
    p_WF = np.array([v.vector(ft, f"stance.footholds.{n}", 3, key=n, bound=WORLD_MAX_M)
                     for n in leg_names])
    for n, p in zip(leg_names, p_WF):
        if abs(p[2]) > _ON_GROUND_TOLERANCE_M:
            v.fail(f"stance.footholds.{n}[2]",
                   f"a stance foothold is on the ground z = 0 (the simulation's and walking's), got {float(p[2])!r} m")

    return StanceSpec(
        body_position=frozen(p_WB),
        body_attitude=frozen(np.radians(attitude_deg)),
        attitude_convention=convention,
        footholds=frozen(p_WF),
    )
