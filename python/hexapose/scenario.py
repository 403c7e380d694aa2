"""Load and validate scenario files (TOML): what a simulated experiment does.

A scenario says where the body starts and ends, how it moves between the two,
which foot corrections to compare, and how the simulation and the attitude
sensor are set up. The packaged `scenarios/paper.toml` is the reference of the
format (its comments document every key); in short:

    schema = 1, name, description?
    [start]?   position (m, W), attitude_deg, convention    (default: the robot's stance)
    [goal]     position (m, W), attitude_deg, convention
               or, relative to the robot's stance: relative_to = "stance", height_ratio?,
               position_offset? (m, W), attitude_deg? + convention (from the stance attitude)
    [motion]   duration (s), profile, rotation, control_rate (Hz), settle (s),
               hold (s), corrections
    [sim]?     overrides of `SimSettings` (timestep, integrator, servo_setpoint, contact,
               noslip_iterations, noslip_tolerance, solref, solimp, friction, condim), and
               the hardware-like servo: servo_ticks_per_turn, servo_deadband_deg,
               servo_backlash_deg, servo_stall_torque (N m), servo_no_load_speed_rpm
    [ground]?  slope_deg (0 to 30, rising along +x), ramp_start (m), step_height (m, 0 to 0.2),
               step_start (m): flat ground z = 0 that rises at x = ramp_start / step_start;
               stones_height (m, 0 to 0.1), stones_start, stones_length (m), stone_size (m),
               stones_seed: a path of paving stones of random heights from x = stones_start
               (`sim/ground.py`; it goes into `Scenario.sim.ground`)
    [sensor]?  noise_deg, bias_deg, bias_sigma_deg (deg, heading/roll/pitch), seed,
               resolution_deg, rate (Hz), latency (s), bias_per_run, drift_deg_s (deg/s, a
               bias growing with time)

Degrees exist only in the file (`*_deg`); every `Scenario` field is SI.
Every problem is a `ScenarioFileError` naming the file, the dotted key and what
is wrong, in one line, like robot files.
"""

from __future__ import annotations

import math

import pathlib
import dataclasses
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from .errors import HexaposeError
from .files import read_text_file
from .robot_file import ATTITUDE_CONVENTIONS, RobotSpec
from .toml_fields import FieldReader, frozen
from .sim.imu import ImuSettings
from .sim.ground import GroundSettings
from .sim.mjcf import CONDIMS, CONTACT_MODELS, INTEGRATORS, SERVO_SETPOINTS, SimSettings
from .pose import Pose
from .robot import Robot
from .trajectory import Trajectory, plan

__all__ = [
    "ScenarioFileError",
    "PoseSpec",
    "RELATIVE_TO",
    "MotionSpec",
    "Scenario",
    "PROFILES",
    "ROTATION_INTERPOLATIONS",
    "CORRECTIONS",
    "load_scenario_file",
    "parse_scenario_toml",
]

SCHEMA_VERSION = 1
PROFILES = ("linear", "min_jerk")
"""Time scalings: "linear" (paper eqs. 24-25), "min_jerk" (10 t^3 - 15 t^4 + 6 t^5)."""
ROTATION_INTERPOLATIONS = ("paper_euler", "slerp")
"""Linear in the paper's Euler angles (as the paper does), or geodesic."""
CORRECTIONS = ("none", "paper", "holonomic", "rolling")
"""Foot corrections, MATH.md section 4."""
RELATIVE_TO = ("stance",)
"""What a relative pose may be relative to: the robot file's [stance] body pose."""

# a control period must be a whole number of physics steps, to this relative error
_STEP_RATIO_TOLERANCE = 1e-9


class ScenarioFileError(HexaposeError):
    """A scenario file cannot be read or breaks the schema.

    The message is one line: `<file>: <dotted key>: <what is wrong>`.
    """


@dataclass(frozen=True, eq=False)
class PoseSpec:
    """A body pose as written in a scenario. Compared by identity (holds arrays).

    Absolute (`relative_to` None): `position` is the COG in W and `attitude` the body's.
    Relative to the robot's stance (`relative_to` "stance"): the COG is the stance's with its
    height times `height_ratio`, plus `position` (an offset in W), and the attitude is the
    stance's turned by `attitude` about the body's own axes: R_WB = R_W,stance R(attitude).
    `resolve` gives the absolute pose on a robot."""

    position: np.ndarray
    """(3,) m, world frame W: the COG, p_WB (relative: the offset added to the stance's)."""
    attitude: np.ndarray
    """(3,) rad, Euler angles in `convention` order: paper = (heading, roll, pitch),
    ypr = (yaw, pitch, roll). Converted to a rotation by the core only."""
    convention: str
    """"paper" | "ypr" (MATH.md section 3)."""
    relative_to: str | None = None
    """None (absolute) or "stance"."""
    height_ratio: float = 1.0
    """Relative only: the COG height as a share of the stance's, > 0."""

    def resolve(self, robot: RobotSpec) -> "PoseSpec":
        """The absolute pose on `robot` (this one if it is absolute already)."""
        if self.relative_to is None:
            return self
        from .pose import Pose  # the core's rotations; pose imports no scenario code

        stance = robot.stance
        R_W_stance = Pose.from_euler(stance.body_position, stance.body_attitude,
                                     stance.attitude_convention).rotation
        R_WB = R_W_stance @ Pose.from_euler(np.zeros(3), self.attitude, self.convention).rotation
        position = np.array(stance.body_position, dtype=np.float64)
        position[2] *= self.height_ratio
        position += self.position
        attitude = Pose(position, R_WB).euler(self.convention)
        return PoseSpec(position=frozen(position), attitude=frozen(attitude), convention=self.convention)

    def describe(self) -> str:
        """The pose as written, in the file's units (m, deg), for messages."""
        angles = " ".join(f"{x:g}" for x in np.degrees(self.attitude))
        if self.relative_to is None:
            where = " ".join(f"{x:g}" for x in self.position)
            return f"position {where} m, {self.convention} attitude {angles} deg"
        offset = " ".join(f"{x:g}" for x in self.position)
        return (f"relative to the stance: height x {self.height_ratio:g}, offset {offset} m, "
                f"{self.convention} attitude {angles} deg")


@dataclass(frozen=True)
class MotionSpec:
    """How the body moves from start to goal."""

    duration: float
    """s, > 0."""
    profile: str
    """One of `PROFILES`."""
    rotation: str
    """One of `ROTATION_INTERPOLATIONS`."""
    control_rate: float
    """Hz, > 0: joint commands per second."""
    settle: float
    """s, >= 0: servos hold the start pose before the motion."""
    hold: float
    """s, >= 0: servos hold the goal pose after the motion; final errors are read at its end."""
    corrections: tuple[str, ...]
    """Foot corrections to run, each one of `CORRECTIONS`, no repeats, in file order."""

    @property
    def control_period(self) -> float:
        """s, 1 / control_rate."""
        return 1.0 / self.control_rate

    @property
    def n_motion_steps(self) -> int:
        """Control steps in the motion (duration * rate, rounded)."""
        return int(round(self.duration * self.control_rate))


@dataclass(frozen=True, eq=False)
class Scenario:
    """A validated scenario file. Compared by identity (holds numpy arrays)."""

    name: str
    description: str
    start: PoseSpec | None
    """None: start from the robot's stance (`start_pose`)."""
    goal: PoseSpec
    motion: MotionSpec
    sim: SimSettings
    sensor: ImuSettings
    source: pathlib.Path | None
    """The file it was loaded from, None when parsed from a string."""
    text: str
    """The file's text, so a run folder can copy it verbatim."""

    def start_pose(self, robot: RobotSpec) -> PoseSpec:
        """The start pose on `robot`, absolute: the file's [start] (resolved against the
        robot's stance if it is relative), else the robot's stance."""
        if self.start is not None:
            return self.start.resolve(robot)
        stance = robot.stance
        return PoseSpec(position=stance.body_position, attitude=stance.body_attitude,
                        convention=stance.attitude_convention)

    def goal_pose(self, robot: RobotSpec) -> PoseSpec:
        """The goal pose on `robot`, absolute (resolved against its stance if relative).
        Read the goal through this, not `goal`, which is the pose as written."""
        return self.goal.resolve(robot)

    @property
    def is_relative(self) -> bool:
        """Whether the motion is written relative to the robot's stance (fits any robot)."""
        return (self.start is None or self.start.relative_to is not None) and self.goal.relative_to is not None

    @property
    def physics_steps_per_control(self) -> int:
        """Physics steps per control period (validated to be a whole number >= 1)."""
        return int(round(self.motion.control_period / self.sim.timestep))


def load_scenario_file(path: str | pathlib.Path) -> Scenario:
    """Read and validate a scenario file; raises `ScenarioFileError` on any problem."""
    text, resolved = read_text_file(path, ScenarioFileError, "scenario file")
    return _parse(text, str(path), resolved)


def parse_scenario_toml(text: str, source: str = "<string>") -> Scenario:
    """Validate a scenario given as text; `source` names it in error messages."""
    return _parse(text, source, None)


def _parse(text: str, label: str, source: pathlib.Path | None) -> Scenario:
    v = FieldReader(label, ScenarioFileError)
    doc = v.document(text, SCHEMA_VERSION, required={"schema", "name", "goal", "motion"},
                     optional={"description", "start", "sim", "ground", "sensor"})
    name = v.string(doc, "name")
    description = v.string(doc, "description") if "description" in doc else ""

    start = _parse_pose(v, v.table(doc, "start"), "start") if "start" in doc else None
    goal = _parse_pose(v, v.table(doc, "goal"), "goal")
    motion = _parse_motion(v, v.table(doc, "motion"))
    sim = _parse_sim(v, v.table(doc, "sim")) if "sim" in doc else SimSettings()
    if "ground" in doc:
        sim = dataclasses.replace(sim, ground=_parse_ground(v, v.table(doc, "ground")))
    sensor = _parse_sensor(v, v.table(doc, "sensor")) if "sensor" in doc else ImuSettings()

    ratio = motion.control_period / sim.timestep
    # a rate so low that its period overflows (5e-324 Hz) is no control rate either
    if not math.isfinite(ratio) or round(ratio) < 1 or abs(ratio - round(ratio)) > _STEP_RATIO_TOLERANCE * ratio:
        v.fail("motion.control_rate",
               f"{motion.control_rate!r} Hz gives a control period of {ratio!r} physics steps "
               f"of {sim.timestep!r} s; it must be a whole number >= 1")

    return Scenario(name=name, description=description, start=start, goal=goal, motion=motion,
                    sim=sim, sensor=sensor, source=source, text=text)


# an Euler angle beyond this is a typo or radians taken for degrees, not a pose
_MAX_ATTITUDE_DEG = 360.0


def _parse_pose(v: FieldReader, t: dict[str, Any], where: str) -> PoseSpec:
    if "relative_to" in t:
        return _parse_relative_pose(v, t, where)
    if "position_offset" in t or "height_ratio" in t:
        key = "position_offset" if "position_offset" in t else "height_ratio"
        v.fail(f"{where}.{key}", 'goes with relative_to = "stance" (an absolute pose gives position)')
    v.keys(t, where, required={"position", "attitude_deg", "convention"})
    position = v.vector(t, f"{where}.position", 3)
    if position[2] <= 0.0:
        v.fail(f"{where}.position[2]", f"the COG must be above the ground z = 0, got {float(position[2])!r} m")
    attitude_deg = _attitude(v, t, where)
    convention = v.choice(t, f"{where}.convention", ATTITUDE_CONVENTIONS)
    return PoseSpec(position=frozen(position), attitude=frozen(np.radians(attitude_deg)),
                    convention=convention)


def _parse_relative_pose(v: FieldReader, t: dict[str, Any], where: str) -> PoseSpec:
    v.keys(t, where, required={"relative_to"},
           optional={"height_ratio", "position_offset", "attitude_deg", "convention"})
    relative_to = v.choice(t, f"{where}.relative_to", RELATIVE_TO)
    ratio = v.positive(t, f"{where}.height_ratio") if "height_ratio" in t else 1.0
    offset = v.vector(t, f"{where}.position_offset", 3) if "position_offset" in t else np.zeros(3)
    if "attitude_deg" in t:
        if "convention" not in t:
            v.fail(f"{where}.convention", "missing key (attitude_deg needs its convention)")
        attitude_deg = _attitude(v, t, where)
    else:
        attitude_deg = np.zeros(3)
    convention = v.choice(t, f"{where}.convention", ATTITUDE_CONVENTIONS) if "convention" in t else "paper"
    return PoseSpec(position=frozen(offset), attitude=frozen(np.radians(attitude_deg)),
                    convention=convention, relative_to=relative_to, height_ratio=ratio)


def _attitude(v: FieldReader, t: dict[str, Any], where: str) -> np.ndarray:
    attitude_deg = v.vector(t, f"{where}.attitude_deg", 3)
    for j, a in enumerate(attitude_deg):
        if abs(a) > _MAX_ATTITUDE_DEG:
            v.fail(f"{where}.attitude_deg[{j}]",
                   f"{float(a)!r} deg is beyond +-{_MAX_ATTITUDE_DEG:g} deg (angles are in degrees)")
    return attitude_deg


def _parse_motion(v: FieldReader, t: dict[str, Any]) -> MotionSpec:
    keys = {"duration", "profile", "rotation", "control_rate", "settle", "hold", "corrections"}
    v.keys(t, "motion", required=keys)
    corrections = t["corrections"]
    if not isinstance(corrections, list) or not corrections:
        v.fail("motion.corrections",
               f"must be a non-empty array of names ({' | '.join(CORRECTIONS)})")
    seen: list[str] = []
    for j, c in enumerate(corrections):
        key = f"motion.corrections[{j}]"
        if not isinstance(c, str):
            v.fail(key, f"must be a string, got {type(c).__name__}")
        if c not in CORRECTIONS:
            v.fail(key, f"unknown correction {c!r}, expected "
                        f"{' | '.join(repr(x) for x in CORRECTIONS)}")
        if c in seen:
            v.fail(key, f"repeats {c!r}")
        seen.append(c)
    return MotionSpec(
        duration=v.positive(t, "motion.duration"),
        profile=v.choice(t, "motion.profile", PROFILES),
        rotation=v.choice(t, "motion.rotation", ROTATION_INTERPOLATIONS),
        control_rate=v.positive(t, "motion.control_rate"),
        settle=v.non_negative(t, "motion.settle"),
        hold=v.non_negative(t, "motion.hold"),
        corrections=tuple(seen),
    )


# the hardware-like servo's [sim] keys in the file's units, and their SimSettings fields (SI)
_SERVO_KEYS = {"servo_ticks_per_turn": ("servo_ticks_per_turn", 1.0),
               "servo_deadband_deg": ("servo_deadband", np.pi / 180.0),
               "servo_backlash_deg": ("servo_backlash", np.pi / 180.0),
               "servo_stall_torque": ("servo_stall_torque", 1.0),
               "servo_no_load_speed_rpm": ("servo_no_load_speed", 2.0 * np.pi / 60.0)}


def _parse_sim(v: FieldReader, t: dict[str, Any]) -> SimSettings:
    fields_si = {field for field, _ in _SERVO_KEYS.values()}
    # the ground has its own table, [ground]
    allowed = {f.name for f in fields(SimSettings)} - fields_si - {"ground"} | set(_SERVO_KEYS)
    v.keys(t, "sim", optional=allowed)
    values: dict[str, Any] = {}
    for key, (field, scale) in _SERVO_KEYS.items():
        if key in t:
            values[field] = float(v.non_negative(t, f"sim.{key}")) * scale
    if "timestep" in t:
        values["timestep"] = v.positive(t, "sim.timestep")
    if "integrator" in t:
        values["integrator"] = v.choice(t, "sim.integrator", INTEGRATORS)
    if "servo_setpoint" in t:
        values["servo_setpoint"] = v.choice(t, "sim.servo_setpoint", SERVO_SETPOINTS)
    if "contact" in t:
        values["contact"] = v.choice(t, "sim.contact", CONTACT_MODELS)
    if "noslip_iterations" in t:
        values["noslip_iterations"] = v.integer(t, "sim.noslip_iterations")
    if "noslip_tolerance" in t:
        values["noslip_tolerance"] = v.positive(t, "sim.noslip_tolerance")
    if "condim" in t:
        condim = v.integer(t, "sim.condim")
        if condim not in CONDIMS:
            v.fail("sim.condim", f"must be one of {', '.join(map(str, CONDIMS))}, got {condim}")
        values["condim"] = condim
    for key, n in (("solref", 2), ("solimp", 5), ("friction", 3)):
        if key in t:
            values[key] = tuple(float(x) for x in v.vector(t, f"sim.{key}", n))
    try:
        return SimSettings(**values)
    except ValueError as exc:
        # the range checks live in SimSettings, whose messages start
        # "SimSettings.<field> "; report them under the file's key
        field, _, problem = str(exc).partition(" ")
        v.fail(field.replace("SimSettings.", "sim."), problem)
        raise  # unreachable: fail raises


def _parse_ground(v: FieldReader, t: dict[str, Any]) -> GroundSettings:
    v.keys(t, "ground", optional={"slope_deg", "ramp_start", "step_height", "step_start", "stones_height",
                                  "stones_start", "stones_length", "stone_size", "stones_seed"})
    values: dict[str, Any] = {}
    if "slope_deg" in t:
        values["slope"] = float(np.radians(v.non_negative(t, "ground.slope_deg")))
    for key in ("ramp_start", "step_start", "stones_start"):
        if key in t:
            values[key] = float(v.number(t, f"ground.{key}"))
    for key in ("step_height", "stones_height", "stones_length", "stone_size"):
        if key in t:
            values[key] = float(v.non_negative(t, f"ground.{key}"))
    if "stones_seed" in t:
        values["stones_seed"] = v.integer(t, "ground.stones_seed")
    try:
        return GroundSettings(**values)
    except ValueError as exc:
        field, _, problem = str(exc).partition(" ")
        key = field.replace("GroundSettings.", "ground.")
        if key == "ground.slope":
            v.fail("ground.slope_deg", f"must be in [0, 30] deg (a ramp rising along +x), got "
                                       f"{float(t['slope_deg'])!r}")
        v.fail(key, problem)
        raise  # unreachable: fail raises


def _parse_sensor(v: FieldReader, t: dict[str, Any]) -> ImuSettings:
    v.keys(t, "sensor", optional={"noise_deg", "bias_deg", "seed", "bias_sigma_deg",
                                  "resolution_deg", "rate", "latency", "bias_per_run", "drift_deg_s"})
    per_run = t.get("bias_per_run", False)
    if not isinstance(per_run, bool):
        v.fail("sensor.bias_per_run", f"must be true or false, got {per_run!r}")
    sigmas = {}
    # within a turn (hexapose.limits.ANGLE_MAX_DEG): 1e300 deg of noise is a typo, not a sensor
    for key in ("noise_deg", "bias_sigma_deg"):
        sigmas[key] = v.angles(t, f"sensor.{key}", 3) if key in t else np.zeros(3)
        for j, x in enumerate(sigmas[key]):
            if x < 0.0:
                v.fail(f"sensor.{key}[{j}]", f"must be >= 0 (a standard deviation), got {float(x)!r}")
    bias = v.angles(t, "sensor.bias_deg", 3) if "bias_deg" in t else np.zeros(3)
    seed = v.integer(t, "sensor.seed") if "seed" in t else 0
    if seed < 0:
        v.fail("sensor.seed", f"must be >= 0, got {seed}")
    extra = {key: float(v.non_negative(t, f"sensor.{key}"))
             for key in ("resolution_deg", "rate", "latency") if key in t}
    drift = v.angles(t, "sensor.drift_deg_s", 3) if "drift_deg_s" in t else np.zeros(3)
    return ImuSettings(noise_deg=tuple(float(x) for x in sigmas["noise_deg"]),
                       bias_deg=tuple(float(x) for x in bias), seed=seed,
                       bias_sigma_deg=tuple(float(x) for x in sigmas["bias_sigma_deg"]),
                       bias_per_run=per_run, drift_deg_s=tuple(float(x) for x in drift), **extra)


def plan_for(robot: Robot, scenario: Scenario) -> tuple[Pose, Pose, Trajectory]:
    """The scenario's start and goal poses on `robot`, and the planned trajectory."""
    s, g = scenario.start_pose(robot.spec), scenario.goal_pose(robot.spec)
    start = Pose.from_euler(s.position, s.attitude, s.convention)
    goal = Pose.from_euler(g.position, g.attitude, g.convention)
    m = scenario.motion
    trajectory = plan(start, goal, m.duration, m.control_rate, m.profile, m.rotation)
    return start, goal, trajectory
