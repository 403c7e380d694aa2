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
    [servo]?   kp, damping, armature, max_torque
    [calibration]?  protocol, units_per_turn, centre, device_limits, max_speed_deg_s?,
               [calibration.legs] per leg: ids, direction?, zero_offset_deg?, centre?
    [controller]?  the online controller's limits, each optional: max_joint_speed_deg_s,
               max_linear_accel, max_angular_accel_deg_s2, max_linear_jerk,
               max_angular_jerk_deg_s3, max_height_rate, max_offset_rate,
               max_attitude_rate_deg_s, max_height_accel, max_offset_accel,
               max_attitude_accel_deg_s2, min_margin;
               [controller.levelling]? kp, ki (roll, pitch, yaw), max_integral_deg,
               max_correction_deg, max_rate_deg_s, heading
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
import tomllib
from dataclasses import dataclass
from typing import Any, NoReturn

import numpy as np

from . import _core
from .errors import (HexaposeError, InvalidContactError, JointLimitError, NotConvergedError,
                     UnreachableError)
from .files import read_text_file
from .limits import (ANGLE_MAX_DEG, CONTROLLER_RANGES, LENGTH_RANGE_M, LEVELLING_RANGES,
                     MASS_RANGE_KG, POSITION_MAX_M, SERVO_RANGES, SUPERVISOR_RANGES, TOTAL_MASS_MAX_KG,
                     WORLD_MAX_M)

__all__ = [
    "RobotFileError",
    "LegSpec",
    "FootSpec",
    "MassSpec",
    "StanceSpec",
    "ServoSpec",
    "CalibrationSpec",
    "LegCalibrationSpec",
    "ControllerSpec",
    "RobotSpec",
    "SUPERVISOR_KEYS",
    "FOOT_SHAPES",
    "KNEE_BRANCHES",
    "ATTITUDE_CONVENTIONS",
    "SERVO_PROTOCOLS",
    "MAX_LEGS",
    "DEFAULT_SERVO",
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

# a robot's name is the URDF's and the MJCF's robot name, an XML attribute: no control
# characters (XML 1.0 cannot carry most of them in any form) and no U+FFFE, U+FFFF
_NOT_XML = frozenset(chr(c) for c in (*range(0x20), *range(0x7F, 0xA0), 0xFFFE, 0xFFFF))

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


@dataclass(frozen=True)
class ControllerSpec:
    """The optional [controller] table: the online controller's limits and levelling gains
    that the robot file sets (docs/controller.md, "Configuration and defaults"); a key the
    file does not set keeps the core's default. SI units, the core's names."""

    max_joint_speed: float | None = None
    """rad/s, every joint; None: not set (`Controller` then takes the core's 6 rad/s, or the
    calibration's `max_speed` when that is lower)."""
    limits: tuple[tuple[str, float], ...] = ()
    """The other limits set, (name, value) pairs by the core's name (`Controller(...).limits`): max_linear_accel
    m/s^2, max_angular_accel rad/s^2, max_linear_jerk m/s^3, max_angular_jerk rad/s^3,
    max_height_rate, max_offset_rate m/s, max_attitude_rate rad/s, max_height_accel,
    max_offset_accel m/s^2, max_attitude_accel rad/s^2, min_margin m."""
    levelling: tuple[tuple[str, Any], ...] = ()
    """[controller.levelling] set, (name, value) pairs by the core's name: kp, ki (roll, pitch, yaw), max_integral,
    max_correction rad, max_rate rad/s, heading bool."""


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
    v = _Validator(label)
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
    controller = (_parse_controller(v, v.table(doc, "controller"), calibration)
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


def _check_stance(v: _Validator, spec: RobotSpec) -> None:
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


def _parse_foot(v: _Validator, t: dict[str, Any]) -> FootSpec:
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


def _parse_masses(v: _Validator, t: dict[str, Any]) -> MassSpec:
    fields = ("body", "coxa", "femur", "tibia", "foot")
    v.keys(t, "masses", required=set(fields))
    return MassSpec(**{f: v.in_range(t, f"masses.{f}", *MASS_RANGE_KG, "kg") for f in fields})


def _parse_servo(v: _Validator, t: dict[str, Any]) -> ServoSpec:
    v.keys(t, "servo", optional={"kp", "damping", "armature", "max_torque"})
    units = {"kp": "N m/rad", "damping": "N m s/rad", "armature": "kg m^2", "max_torque": "N m"}
    values = {key: v.in_range(t, f"servo.{key}", *SERVO_RANGES[key], units[key])
              for key in units if key in t}
    return dataclasses.replace(DEFAULT_SERVO, **values)


def _parse_calibration(v: _Validator, t: dict[str, Any],
                       leg_names: tuple[str, ...]) -> CalibrationSpec:
    v.keys(t, "calibration",
           required={"protocol", "units_per_turn", "centre", "device_limits", "legs"},
           optional={"max_speed_deg_s"})
    protocol = v.choice(t, "calibration.protocol", tuple(SERVO_PROTOCOLS))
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
            v.fail(k, f"must be a table, got {_type_name(x)}")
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
                           device_limits=(lo, hi), max_speed=max_speed, legs=tuple(legs))


# [controller] keys: the core's limit each sets and the factor to SI (deg to rad)
_CONTROLLER_KEYS = {
    "max_joint_speed_deg_s": ("max_joint_speed", math.pi / 180.0, "deg/s"),
    "max_linear_accel": ("max_linear_accel", 1.0, "m/s^2"),
    "max_angular_accel_deg_s2": ("max_angular_accel", math.pi / 180.0, "deg/s^2"),
    "max_linear_jerk": ("max_linear_jerk", 1.0, "m/s^3"),
    "max_angular_jerk_deg_s3": ("max_angular_jerk", math.pi / 180.0, "deg/s^3"),
    "max_height_rate": ("max_height_rate", 1.0, "m/s"),
    "max_offset_rate": ("max_offset_rate", 1.0, "m/s"),
    "max_attitude_rate_deg_s": ("max_attitude_rate", math.pi / 180.0, "deg/s"),
    "max_height_accel": ("max_height_accel", 1.0, "m/s^2"),
    "max_offset_accel": ("max_offset_accel", 1.0, "m/s^2"),
    "max_attitude_accel_deg_s2": ("max_attitude_accel", math.pi / 180.0, "deg/s^2"),
    "min_margin": ("min_margin", 1.0, "m"),
}
_LEVELLING_KEYS = {
    "kp": ("kp", 1.0, "rad/rad"),
    "ki": ("ki", 1.0, "1/s"),
    "max_integral_deg": ("max_integral", math.pi / 180.0, "deg"),
    "max_correction_deg": ("max_correction", math.pi / 180.0, "deg"),
    "max_rate_deg_s": ("max_rate", math.pi / 180.0, "deg/s"),
}


def _parse_controller(v: _Validator, t: dict[str, Any],
                      calibration: CalibrationSpec | None) -> ControllerSpec:
    v.keys(t, "controller", optional={*_CONTROLLER_KEYS, "levelling"})
    limits: dict[str, float] = {}
    for key, (name, to_si, unit) in _CONTROLLER_KEYS.items():
        if key in t:
            limits[name] = v.in_range(t, f"controller.{key}", *CONTROLLER_RANGES[key], unit) * to_si
    speed = limits.pop("max_joint_speed", None)
    if speed is not None and calibration is not None and calibration.max_speed is not None \
            and speed > calibration.max_speed * (1 + 1e-12):
        v.fail("controller.max_joint_speed_deg_s",
               f"{math.degrees(speed):g} deg/s is faster than calibration.max_speed_deg_s "
               f"{math.degrees(calibration.max_speed):g} deg/s, which every command to the servos "
               "is checked against: a drive would be stopped by its own controller's motion")
    levelling: dict[str, Any] = {}
    if "levelling" in t:
        lt = v.table(t, "controller.levelling")
        v.keys(lt, "controller.levelling", optional={*_LEVELLING_KEYS, "heading"})
        for key, (name, to_si, unit) in _LEVELLING_KEYS.items():
            if key not in lt:
                continue
            dotted = f"controller.levelling.{key}"
            lo, hi = LEVELLING_RANGES[key]
            if key in ("kp", "ki"):
                gains = v.vector(lt, dotted, 3, unit=unit)
                for j, g in enumerate(gains):
                    if not lo <= g <= hi:
                        v.fail(f"{dotted}[{j}]", f"{float(g)!r} {unit} is outside the plausible range "
                                                 f"{lo:g} to {hi:g} {unit} (hexapose.limits)")
                levelling[name] = tuple(float(g) for g in gains)
            else:
                levelling[name] = v.in_range(lt, dotted, lo, hi, unit) * to_si
        if "heading" in lt:
            heading = lt["heading"]
            if not isinstance(heading, bool):
                v.fail("controller.levelling.heading", f"must be true or false, got {_type_name(heading)}")
            levelling["heading"] = heading
    # pairs, not dicts: the spec is frozen, hashable and pickled into worker processes
    return ControllerSpec(max_joint_speed=speed, limits=tuple(limits.items()),
                          levelling=tuple(levelling.items()))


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


def _parse_supervisor(v: _Validator, t: dict[str, Any]) -> tuple[tuple[str, float], ...]:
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


def _parse_legs(v: _Validator, doc: dict[str, Any], foot: FootSpec) -> tuple[LegSpec, ...]:
    raw_legs = doc["legs"]
    if not isinstance(raw_legs, list) or not all(isinstance(x, dict) for x in raw_legs):
        v.fail("legs", f"must be an array of tables ([[legs]]), got {_type_name(raw_legs)}")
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
            p_BO=_frozen(p_BO),
            mount_yaw=mount_yaw,
            coxa_length=coxa,
            femur_length=femur,
            tibia_length=tibia,
            knee=knee,
            limits=_frozen(np.radians(limits_deg)),
        ))
    return tuple(legs)


def _parse_stance(v: _Validator, t: dict[str, Any], leg_names: tuple[str, ...]) -> StanceSpec:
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
        body_position=_frozen(p_WB),
        body_attitude=_frozen(np.radians(attitude_deg)),
        attitude_convention=convention,
        footholds=_frozen(p_WF),
    )


def _frozen(a: np.ndarray) -> np.ndarray:
    out = np.array(a, dtype=np.float64)
    out.setflags(write=False)
    return out


def _type_name(x: Any) -> str:
    names = {bool: "a boolean", int: "an integer", float: "a float", str: "a string",
             list: "an array", dict: "a table"}
    return names.get(type(x), type(x).__name__)


class _Validator:
    """Typed getters that raise `RobotFileError` with file and dotted key."""

    def __init__(self, label: str) -> None:
        self.label = label

    def fail(self, key: str, problem: str) -> NoReturn:
        where = f"{self.label}: {key}" if key else self.label
        raise RobotFileError(f"{where}: {problem}")

    def document(self, text: str, schema_version: int, required: set[str],
                 optional: set[str]) -> dict[str, Any]:
        """The TOML document `text`, its top-level keys checked and its `schema` equal to
        `schema_version`."""
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            # tomllib's message ends with "(at line N, column M)"; failed outside this
            # handler, so that the error carries no chained TOML traceback
            syntax_error = f"TOML syntax error: {exc}"
        else:
            self.keys(doc, "", required=required, optional=optional)
            schema = self.integer(doc, "schema")
            if schema != schema_version:
                self.fail("schema", f"unsupported schema version {schema}; "
                                    f"this hexapose reads {schema_version}")
            return doc
        self.fail("", syntax_error)

    def per_leg_table(self, t: dict[str, Any], dotted: str, leg_names: tuple[str, ...],
                      need: str) -> dict[str, Any]:
        """The table at `dotted` with one key per leg name, no other and none missing
        (`need`: what every leg needs there, for the message)."""
        x = self.table(t, dotted)
        unknown = [key for key in x if key not in leg_names]
        if unknown:
            self.fail(f"{dotted}.{unknown[0]}", f"names no leg (legs are {', '.join(leg_names)})")
        missing = [n for n in leg_names if n not in x]
        if missing:
            self.fail(f"{dotted}.{missing[0]}", f"missing key (every leg needs {need})")
        return x

    def keys(self, t: dict[str, Any], where: str, required: set[str] = frozenset(),
             optional: set[str] = frozenset()) -> None:
        prefix = f"{where}." if where else ""
        for key in t:
            if key not in required and key not in optional:
                allowed = ", ".join(sorted(required | optional))
                self.fail(f"{prefix}{key}", f"unknown key (allowed here: {allowed})")
        for key in sorted(required):
            if key not in t:
                self.fail(f"{prefix}{key}", "missing key")

    @staticmethod
    def _leaf(dotted: str) -> str:
        return dotted.rsplit(".", 1)[-1]

    def table(self, t: dict[str, Any], dotted: str) -> dict[str, Any]:
        x = t[self._leaf(dotted)]
        if not isinstance(x, dict):
            self.fail(dotted, f"must be a table, got {_type_name(x)}")
        return x

    def string(self, t: dict[str, Any], dotted: str) -> str:
        x = t[self._leaf(dotted)]
        if not isinstance(x, str):
            self.fail(dotted, f"must be a string, got {_type_name(x)}")
        if dotted == "name" and not x.strip():
            self.fail(dotted, "must not be empty")
        if dotted == "name" and any(c in _NOT_XML for c in x):
            self.fail(dotted, f"{x!r} has a control character (or U+FFFE, U+FFFF), which a "
                              "URDF or MJCF robot name cannot carry")
        return x

    def integer(self, t: dict[str, Any], dotted: str) -> int:
        x = t[self._leaf(dotted)]
        if isinstance(x, bool) or not isinstance(x, int):
            self.fail(dotted, f"must be an integer, got {_type_name(x)}")
        return x

    def choice(self, t: dict[str, Any], dotted: str, allowed: tuple[str, ...]) -> str:
        x = self.string(t, dotted)
        if x not in allowed:
            options = " | ".join(f'"{a}"' for a in allowed)
            self.fail(dotted, f"unknown value {x!r}, expected {options}")
        return x

    def _as_float(self, x: Any, dotted: str) -> float:
        # bool is an int in Python, but `true` is never a length
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            self.fail(dotted, f"must be a number, got {_type_name(x)}")
        f = float(x)
        if not math.isfinite(f):
            self.fail(dotted, f"must be finite, got {x!r}")
        return f

    def number(self, t: dict[str, Any], dotted: str) -> float:
        return self._as_float(t[self._leaf(dotted)], dotted)

    def positive(self, t: dict[str, Any], dotted: str) -> float:
        f = self.number(t, dotted)
        if not f > 0.0:
            self.fail(dotted, f"must be > 0, got {f!r}")
        return f

    def in_range(self, t: dict[str, Any], dotted: str, lo: float, hi: float, unit: str,
                 also: str = "") -> float:
        """A number in [lo, hi] (`also`: what else is allowed, for the message)."""
        f = self.number(t, dotted)
        if not lo <= f <= hi:
            extra = f" {also}" if also else ""
            self.fail(dotted, f"{f!r} {unit} is outside the plausible range {lo:g} to {hi:g} {unit}{extra} "
                              "(hexapose.limits)")
        return f

    def angles(self, t: dict[str, Any], dotted: str, n: int) -> np.ndarray:
        """`n` angles in degrees, each within +-ANGLE_MAX_DEG."""
        return self.vector(t, dotted, n, bound=ANGLE_MAX_DEG, unit="deg")

    def non_negative(self, t: dict[str, Any], dotted: str) -> float:
        f = self.number(t, dotted)
        if not f >= 0.0:
            self.fail(dotted, f"must be >= 0, got {f!r}")
        return f

    def int_vector(self, t: dict[str, Any], dotted: str, n: int) -> tuple[int, ...]:
        x = t[self._leaf(dotted)]
        if not isinstance(x, list):
            self.fail(dotted, f"must be an array of {n} integers, got {_type_name(x)}")
        if len(x) != n:
            self.fail(dotted, f"must be an array of {n} integers, got {len(x)}")
        for j, e in enumerate(x):
            if isinstance(e, bool) or not isinstance(e, int):
                self.fail(f"{dotted}[{j}]", f"must be an integer, got {_type_name(e)}")
        return tuple(x)

    def vector(self, t: dict[str, Any], dotted: str, n: int, key: str | None = None,
               bound: float | None = None, unit: str = "m") -> np.ndarray:
        # `key` is given when the leaf itself contains dots or is a leg name; `bound`: the
        # largest |element| allowed (hexapose.limits)
        x = t[key if key is not None else self._leaf(dotted)]
        if not isinstance(x, list):
            self.fail(dotted, f"must be an array of {n} numbers, got {_type_name(x)}")
        if len(x) != n:
            self.fail(dotted, f"must be an array of {n} numbers, got {len(x)}")
        out = np.array([self._as_float(e, f"{dotted}[{j}]") for j, e in enumerate(x)])
        if bound is not None:
            for j, e in enumerate(out):
                if not abs(e) <= bound:
                    self.fail(f"{dotted}[{j}]", f"{float(e)!r} {unit} is outside the plausible range -{bound:g} to "
                                                f"{bound:g} {unit} (hexapose.limits)")
        return out
