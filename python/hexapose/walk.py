"""Walking with posture control: gaits whose stance legs keep the foot correction.

There is one implementation of walking, the online controller's (`hexapose.Controller`,
docs/controller.md). An offline walk is that controller fed a scripted command sequence
(the core's `walk` module): start standing, the velocity of each `VelocityCommand` from its
time on, rest from `duration - ramp` on, the posture change sampled from its path at every
instant, the gait, duty, cycle time and step height; stepped at the control rate, its states
collected. `plan_walk` runs it with `none` (the body path, stance table, footholds and margin,
the same for every correction) and with each correction it checks; `Robot.solve_walk` (see
`solve_walk` here) runs it with a correction and returns the joint angles: stance legs use the
correction (with `rolling` each stance starts a new contact at touchdown and rolls until
lift-off); swing legs follow the controller's swing path between the foot's contact point at
lift-off and its foothold (leaving the ground upwards at a finite speed, landing at rest, no
speed along the ground at either end), lifted by the step height. An offline plan must be what
was asked: where the controller would clamp (too fast, out of reach, beyond a joint limit or
speed, below the margin) the walk is refused, naming the instant.

Gaits are phase tables: the legs form groups that swing one after another, each for
(1 - duty) of the cycle; `tripod` (2 groups), `ripple` (as many groups as legs per side),
`wave` (one leg at a time, rear to front, right side then left). Groups come from the robot
file's geometry (side by the sign of y, order along x), so any robot with the same number of
legs on each side walks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import numpy as np

from . import _core
from .errors import HexaposeError, InvalidWalkError, JointSpeedError, SpeedLimitError, UnstableWalkError
from .pose import Pose
from .robot import Robot, check_corrections, solve_planned_walk
from .trajectory import PROFILES, ROTATIONS

__all__ = ["GAITS", "Posture", "VelocityCommand", "WalkPlan", "plan_walk", "solve_walk", "gait_groups"]

Gait = Literal["tripod", "ripple", "wave"]
GAITS: tuple[str, ...] = ("tripod", "ripple", "wave")


@dataclass(frozen=True)
class VelocityCommand:
    """From `time` s on, the body moves at (`forward`, `sideways`) m/s in its heading frame
    and turns at `turn` rad/s. Changes between commands are smoothed over `ramp` s."""

    time: float
    forward: float = 0.0
    sideways: float = 0.0
    turn: float = 0.0


@dataclass(frozen=True, eq=False)
class WalkPlan:
    """A planned walk, sampled at the control rate (from `plan_walk`: the controller's run of
    the walk's script with `none`). Arrays are read-only.

    All positions are in the world frame W, m; the ground is the plane z = 0."""

    gait: str
    duty: float
    cycle_time: float
    """s, one gait cycle."""
    step_height: float
    """m, swing clearance of the contact point above the ground."""
    rate: float
    """Hz."""
    times: np.ndarray
    """(N,) s."""
    positions: np.ndarray
    """(N, 3) m: body origin (COG) in W."""
    rotations: np.ndarray
    """(N, 3, 3): R_WB."""
    stance: np.ndarray
    """(N, n_legs) bool: the leg is on the ground."""
    groups: np.ndarray
    """(n_legs,) int: each leg's swing group (the phase table)."""
    touchdowns: np.ndarray
    """(M, 5): one row per stance phase: leg index, touchdown time s (the first instant of the
    stance), lift-off time s (the first instant of the swing after it; inf for the last),
    foothold x, y (m, W; z = 0)."""
    stability_margin: np.ndarray
    """(N,) m: distance of the COG's ground projection inside the support polygon of the
    stance feet's footholds (negative outside)."""
    min_margin: float
    """m, the margin the plan was checked against."""
    ramp: float = 0.0
    """s, the time each velocity change takes (the start and the stop too)."""
    walk_duration: float | None = None
    """s, the commanded walk, ramps included (the stop follows); None if unknown."""
    max_joint_speed: float = float("inf")
    """rad/s, the joint speed limit the plan was checked against."""

    def __len__(self) -> int:
        return len(self.times)

    def describe(self) -> str:
        """One line saying what is planned: distance, ramps, the steps home to a stand."""
        total = float(self.times[-1] - self.times[0])
        if self.walk_duration is None:
            return f"{self.gait} walk: {self.distance:.3f} m in {total:.2f} s"
        walk = self.walk_duration
        cruise = max(0.0, walk - 2.0 * self.ramp)
        return (f"{self.gait} walk: {self.distance:.3f} m planned in {total:.2f} s: {walk:.2f} s of walking "
                f"({self.ramp:.2f} s ramp up from rest, {cruise:.2f} s at the commanded velocity, "
                f"{self.ramp:.2f} s ramp down, all inside the duration), "
                + (f"then {total - walk:.2f} s of steps home to a stand" if total - walk >= 0.005
                   else "every foot home by its end, standing"))

    @property
    def distance(self) -> float:
        """m, the path length of the body's ground projection."""
        return float(np.linalg.norm(np.diff(self.positions[:, :2], axis=0), axis=1).sum())


@dataclass(frozen=True)
class Posture:
    """A change of the body's height and attitude while it walks: the body pose relative to
    the heading frame (on the ground under the body, x along its heading) goes from the
    stance to `goal` in `duration` s, starting at `start_time` s. E.g. the paper's lowering
    and tilting: goal = Pose.from_euler([0, 0, 0.22], [5, 8, 5], "paper", degrees=True)."""

    goal: Pose
    start_time: float = 0.0
    duration: float = 4.0
    profile: str = "min_jerk"
    rotation: str = "slerp"


def plan_walk(
    robot: "Robot",
    gait: Gait = "tripod",
    velocity: tuple[float, float, float] | Sequence[VelocityCommand] = (0.05, 0.0, 0.0),
    duration: float | None = None,
    distance: float | None = None,
    cycle_time: float = 1.0,
    step_height: float = 0.03,
    duty: float | None = None,
    rate: float = 1000.0,
    ramp: float | None = None,
    posture: Posture | None = None,
    start_pose: Pose | None = None,
    footholds: object = None,
    min_margin: float = 0.02,
    max_joint_speed: float | None = None,
    check: Sequence[str] | str | None = None,
) -> WalkPlan:
    """Plan a statically stable walk from the stance (default) and back to it.

    velocity: (forward m/s, sideways m/s, turn rad/s) in the body's heading frame, or a list
    of `VelocityCommand` changing it along the way. Give `duration` (s) of the commanded walk,
    or `distance` (m) at the first command's speed. Each change takes `ramp` s (default one
    cycle; the controller's acceleration and jerk limits set from it: an S-curve), the start
    from and the stop to rest too, both inside `duration`: the body covers about speed *
    (duration - ramp), and a walk no longer than one ramp does not move (refused). The robot
    then steps until every foot is back under the body and it stands. duty: the gait's duty
    factor (default the smallest its phase table allows).

    The plan is checked before it is returned: the walk is run with `none` and with each
    correction of `check` (default all four; [] for `none` alone) as `solve_walk` runs it, and
    refused at the first instant the controller cannot do what was asked: the COG closer than
    `min_margin` m to the edge of the support polygon (UnstableWalkError), a velocity beyond
    what the legs allow at this gait and cycle (SpeedLimitError), a foot out of reach
    (UnreachableError), a joint out of its limits (JointLimitError) or faster than
    `max_joint_speed` rad/s (JointSpeedError; default `robot.max_joint_speed`; `solve_walk`
    applies the same limit, give `float("inf")` for none). Each error names the time and the
    body pose, and where a lower speed, a shorter cycle or a lower step would pass (tried by
    planning it), says so."""
    if not isinstance(robot, Robot):
        raise HexaposeError("plan_walk(robot, ...) takes a hexapose.Robot")
    if gait not in GAITS:
        raise HexaposeError(f"unknown gait {gait!r}; expected one of {', '.join(GAITS)}")
    checked = check_corrections(check) if not (isinstance(check, (list, tuple)) and len(check) == 0) else []
    cycle_time = _number("cycle_time", cycle_time, "s", low=0.0)
    step_height = _number("step_height", step_height, "m", low=0.0, low_ok=True)
    # no foot lifts further than its femur and tibia are long: above that, say so plainly
    # rather than "out of reach by inf mm" at the first swing
    reach = max(leg.femur_length + leg.tibia_length for leg in robot.spec.legs)
    if step_height > reach:
        raise HexaposeError(f"step_height {step_height:g} m is more than the legs are long "
                            f"(femur + tibia {reach:g} m): no foot can lift that high")
    rate = _number("rate", rate, "Hz", low=0.0)
    min_margin = _number("min_margin", min_margin, "m")
    ramp = _number("ramp", cycle_time if ramp is None else ramp, "s", low=0.0)
    speed_limit = robot.max_joint_speed if max_joint_speed is None else _number(
        "max_joint_speed", max_joint_speed, "rad/s", low=0.0)
    if duty is not None:
        duty = _number("duty", duty, "")
        lowest = 1.0 - 1.0 / gait_groups(robot, gait)
        if not lowest - 1e-12 <= duty < 1.0:
            raise InvalidWalkError(f"duty = {duty:g}: a {gait} gait on {robot.name} needs a duty factor in "
                                   f"[{lowest:.4g}, 1) (below {lowest:.4g} two swing groups are in the air at once)")
    if isinstance(velocity, tuple) and len(velocity) == 3 and not isinstance(velocity[0], VelocityCommand):
        commands = [VelocityCommand(0.0, *(_number(name, v, unit) for name, v, unit in
                                           zip(("forward", "sideways", "turn"), velocity, ("m/s", "m/s", "rad/s"))))]
    else:
        commands = list(velocity)  # type: ignore[arg-type]
        if not commands or not all(isinstance(c, VelocityCommand) for c in commands):
            raise HexaposeError("velocity is (forward, sideways, turn) or a list of VelocityCommand")
    for c in commands:
        for name in ("time", "forward", "sideways", "turn"):
            _number(f"VelocityCommand.{name}", getattr(c, name), "")
    if posture is not None and not (isinstance(posture, Posture) and isinstance(posture.goal, Pose)):
        raise HexaposeError("posture must be a hexapose.Posture whose goal is a hexapose.Pose")
    if posture is not None:
        _number("posture.start_time", posture.start_time, "s", low=0.0, low_ok=True)
        _number("posture.duration", posture.duration, "s", low=0.0)
        for name, value, allowed in (("profile", posture.profile, PROFILES), ("rotation", posture.rotation, ROTATIONS)):
            if value not in allowed:
                raise HexaposeError(f"posture.{name}: unknown {value!r}; expected one of {', '.join(allowed)}")
    if start_pose is not None and not isinstance(start_pose, Pose):
        raise HexaposeError(f"start_pose must be a hexapose.Pose, got {type(start_pose).__name__}")
    if (duration is None) == (distance is None):
        raise HexaposeError("give exactly one of duration (s) and distance (m)")
    speed = float(np.hypot(commands[0].forward, commands[0].sideways))
    if distance is not None:
        distance = _number("distance", distance, "m", low=0.0)
        if len(commands) > 1 or speed <= 0:
            raise HexaposeError("distance needs one velocity command with a non-zero speed")
        # the ramps in and out each lose half a ramp of travel
        duration = distance / speed + ramp
    duration = _number("duration", duration, "s", low=0.0, low_ok=True)
    moving = any(c.forward or c.sideways or c.turn for c in commands)
    if moving and duration <= ramp:
        raise InvalidWalkError(
            f"a walk of duration {duration:g} s does not move: the speed ramps up from rest over {ramp:g} s "
            f"and back down over {ramp:g} s, both inside the duration, so the body covers speed * "
            f"(duration - {ramp:g} s); give a duration above {ramp:g} s, e.g. {ramp + 2.0:g} s "
            f"({speed * 2.0:.3g} m at {speed:g} m/s)")
    for c in commands:
        if not (np.isfinite(c.time) and 0.0 <= c.time <= duration - ramp + 1e-9):
            raise InvalidWalkError(
                f"a velocity change at t = {c.time:g} s: changes must come at 0 .. duration - ramp "
                f"= {duration - ramp:g} s, so that the {ramp:g} s ramp to rest ends at the duration")
    if [c.time for c in commands] != sorted(c.time for c in commands):
        raise InvalidWalkError("velocity changes must be in time order")
    arguments = dict(gait=gait, duty=duty, cycle_time=cycle_time, step_height=step_height, rate=rate,
                     duration=duration, commands=commands, ramp=ramp,
                     start=robot.stance_pose if start_pose is None else start_pose,
                     footholds=robot._footholds(footholds), posture=posture, min_margin=min_margin,
                     max_joint_speed=speed_limit)
    groups = gait_groups(robot, gait)
    swing = (1.0 - (1.0 - 1.0 / groups if duty is None else duty)) * cycle_time
    if swing * rate < 2.0:
        raise InvalidWalkError(
            f"cycle_time = {cycle_time:g} s: a swing lasts (1 - duty) * cycle_time = {swing:.4g} s, less than "
            f"two control periods ({2.0 / rate:.4g} s at {rate:g} Hz); give cycle_time >= "
            f"{cycle_time * 2.0 / (swing * rate):.4g} s or a higher rate")
    try:
        native = _native_plan(robot, checked, **arguments)
    except HexaposeError as exc:
        if getattr(exc, "step", None) is not None or isinstance(exc, UnstableWalkError):
            hint = _suggestion(robot, exc, checked, arguments, distance)
            if hint:
                exc.args = (f"{exc.args[0]}; {hint}",)
        raise
    arrays = {name: getattr(native, name) for name in ("times", "positions", "rotations", "stance", "groups", "phases", "margins")}
    for a in arrays.values():
        a.setflags(write=False)
    plan = WalkPlan(
        gait=gait, duty=native.duty, cycle_time=cycle_time, step_height=step_height, rate=rate,
        times=arrays["times"], positions=arrays["positions"], rotations=arrays["rotations"], stance=arrays["stance"],
        groups=arrays["groups"], touchdowns=arrays["phases"], stability_margin=arrays["margins"],
        min_margin=min_margin, ramp=ramp, walk_duration=duration, max_joint_speed=speed_limit,
    )
    object.__setattr__(plan, "_native", native)
    return plan


def gait_groups(robot: "Robot", gait: str) -> int:
    """The number of swing groups of a standard gait on `robot` (gait.rs): tripod 2, ripple
    the legs per side, wave every leg."""
    return {"tripod": 2, "ripple": robot.n_legs // 2, "wave": robot.n_legs}[gait]


def _number(name: str, value: object, unit: str, low: float | None = None, low_ok: bool = False) -> float:
    """`value` as a finite float, > `low` (>= with `low_ok`), else a HexaposeError naming it."""
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise HexaposeError(f"{name} must be a number, got {value!r}") from None
    unit_text = f" {unit}" if unit else ""
    if not np.isfinite(x):
        raise HexaposeError(f"{name} must be finite, got {x!r}")
    if low is not None and (x < low or (x == low and not low_ok)):
        raise HexaposeError(f"{name} must be {'>=' if low_ok else '>'} {low:g}{unit_text}, got {x:g}{unit_text}")
    return x


def _native_plan(robot: "Robot", check: Sequence[str], *, gait: str, duty: float | None, cycle_time: float,
                 step_height: float, rate: float, duration: float, commands: Sequence[VelocityCommand],
                 ramp: float, start: Pose, footholds: np.ndarray, posture: Posture | None, min_margin: float,
                 max_joint_speed: float) -> "_core.WalkPlan":
    table = np.array([[c.time, c.forward, c.sideways, c.turn] for c in commands], dtype=np.float64)
    posture_args = None
    if posture is not None:
        posture_args = (
            posture.goal.position, posture.goal.rotation, float(posture.start_time), float(posture.duration),
            posture.profile, posture.rotation,
        )
    return _core.plan_walk(
        robot._native, gait, duty, cycle_time, step_height, rate, duration, table, ramp,
        start.position, start.rotation, footholds, posture_args, min_margin, max_joint_speed, list(check),
    )


# scales of the velocity and of the cycle time tried for a suggestion, largest first
_SPEED_SCALES = (0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1)
_CYCLE_SCALES = (0.8, 0.6, 0.5, 0.4)


def _suggestion(robot: "Robot", exc: HexaposeError, check: Sequence[str], arguments: dict,
                distance: float | None) -> str:
    """A change that makes a refused walk pass, tried by planning it: a lower velocity for a
    joint too fast (a swing's joint speed grows with the speed over the swing's share of the
    cycle, not with the cycle time), a shorter cycle (shorter steps) for reach and limits,
    else a lower velocity. '' when none of those passes."""
    def passes(**changes: object) -> bool:
        args = dict(arguments, **changes)
        if distance is not None:  # keep the distance: the duration follows the new speed
            c = args["commands"][0]
            args["duration"] = distance / float(np.hypot(c.forward, c.sideways)) + args["ramp"]
        try:
            _native_plan(robot, check, **args)
        except HexaposeError:
            return False
        return True

    def slower(scale: float) -> list[VelocityCommand]:
        return [VelocityCommand(c.time, c.forward * scale, c.sideways * scale, c.turn * scale)
                for c in arguments["commands"]]

    cycle, ramp, height = arguments["cycle_time"], arguments["ramp"], arguments["step_height"]
    shorter_cycles = []
    for scale in _CYCLE_SCALES:
        # a ramp of one cycle (the default) shortens with it
        changes = {"cycle_time": cycle * scale, "ramp": ramp * scale if ramp == cycle else ramp}
        shorter_cycles.append((f"a shorter cycle (shorter steps) passes: cycle_time = {cycle * scale:.3g} s", changes))
    lower_speeds = []
    scales = list(_SPEED_SCALES)
    if isinstance(exc, SpeedLimitError):
        # the largest share the legs allow, to a percent below: the first to try
        best = np.floor(float(exc.share) * 100.0) / 100.0
        scales = [best] + [scale for scale in scales if scale < best] if best > 0 else scales
    for scale in scales:
        c = slower(scale)[0]
        what = f"forward {c.forward:.3g} m/s, sideways {c.sideways:.3g} m/s, turn {np.degrees(c.turn):.3g} deg/s"
        lower_speeds.append((f"a lower speed passes: {scale:.0%} of the velocity ({what})", {"commands": slower(scale)}))
    lower_steps = [(f"a lower step passes: step_height = {height * scale:.3g} m", {"step_height": height * scale})
                   for scale in (0.5, 0.25) if height > 0]
    if isinstance(exc, SpeedLimitError):
        tries = lower_speeds
    elif isinstance(exc, JointSpeedError):
        tries = lower_speeds + lower_steps
    elif isinstance(exc, UnstableWalkError):
        tries = lower_speeds + shorter_cycles
    else:
        tries = shorter_cycles + lower_speeds + lower_steps
    for text, changes in tries:
        if passes(**changes):
            return text
    return ""


def solve_walk(robot: "Robot", plan: WalkPlan, correction: str = "none") -> np.ndarray:
    """Joint angles (N, n_legs, 3) rad of a planned walk with `correction` on the stance legs
    (and, for the round-foot corrections, swings that land the contact point on the foothold).
    Errors name the time and the pose: e.g. a JointLimitError "at t = 2.340 s (pose ...): leg
    3: ...". A plan checked with `correction` (plan_walk's `check`) solves."""
    return solve_planned_walk(plan, correction)
