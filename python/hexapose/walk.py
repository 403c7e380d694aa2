"""Walking with posture control: gaits whose stance legs keep the foot correction.

`plan_walk` plans a statically stable walk (body trajectory, gait, footholds, swing paths)
in the Rust core; `Robot.solve_walk` (see `solve_walk` here) turns it into joint angles with
a foot correction: stance legs use the correction (with `rolling` each stance phase starts a
new contact at touchdown and rolls until lift-off); swing legs follow a smooth path between
the foot's contact point at lift-off and at the next touchdown, zero velocity at both ends,
lifted by the step height, so the contact point, not the tip, lands on the planned foothold
when a round-foot correction is on.

Gaits are phase tables: the legs form groups that swing one after another, each for
(1 - duty) of the cycle; `tripod` (2 groups), `ripple` (as many groups as legs per side),
`wave` (one leg at a time, rear to front, right side then left). Groups come from the robot
file's geometry (side by the sign of y, order along x), so any robot with the same number of
legs on each side walks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, Sequence

import numpy as np

from . import _core
from .errors import HexaposeError
from .pose import Pose

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["GAITS", "Posture", "VelocityCommand", "WalkPlan", "plan_walk", "solve_walk"]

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
    """A planned walk, sampled at the control rate (from `plan_walk`). Arrays are read-only.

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
    """(M, 5): one row per stance phase: leg index, touchdown time s, lift-off time s (the end
    of the walk for the last one), foothold x, y (m, W; z = 0)."""
    stability_margin: np.ndarray
    """(N,) m: distance of the COG's ground projection inside the support polygon of the
    stance feet's footholds (negative outside)."""
    min_margin: float
    """m, the margin the plan was checked against."""

    def __len__(self) -> int:
        return len(self.times)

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
) -> WalkPlan:
    """Plan a statically stable walk from the stance (default) and back to it.

    velocity: (forward m/s, sideways m/s, turn rad/s) in the body's heading frame, or a list
    of `VelocityCommand` changing it along the way. Give `duration` (s) of the commanded walk,
    or `distance` (m) at the first command's speed. Every change is blended over `ramp` s
    (default one cycle), the start from and the stop to rest too; a stop cycle then brings
    every foot back under the body. duty: the gait's duty factor (default the smallest its
    phase table allows). Refuses (UnstableWalkError) a plan whose COG comes closer than
    `min_margin` m to the edge of the support polygon, naming the time."""
    from .robot import Robot

    if not isinstance(robot, Robot):
        raise HexaposeError("plan_walk(robot, ...) takes a hexapose.Robot")
    if gait not in GAITS:
        raise HexaposeError(f"unknown gait {gait!r}; expected one of {', '.join(GAITS)}")
    ramp = float(cycle_time if ramp is None else ramp)
    if isinstance(velocity, tuple) and len(velocity) == 3 and not isinstance(velocity[0], VelocityCommand):
        commands = [VelocityCommand(0.0, *map(float, velocity))]
    else:
        commands = list(velocity)  # type: ignore[arg-type]
        if not commands or not all(isinstance(c, VelocityCommand) for c in commands):
            raise HexaposeError("velocity is (forward, sideways, turn) or a list of VelocityCommand")
    if (duration is None) == (distance is None):
        raise HexaposeError("give exactly one of duration (s) and distance (m)")
    if distance is not None:
        speed = float(np.hypot(commands[0].forward, commands[0].sideways))
        if len(commands) > 1 or speed <= 0:
            raise HexaposeError("distance needs one velocity command with a non-zero speed")
        # the ramps in and out each lose half a ramp of travel
        duration = float(distance) / speed + ramp
    table = np.array([[c.time, c.forward, c.sideways, c.turn] for c in commands], dtype=np.float64)
    start = robot.stance_pose if start_pose is None else start_pose
    posture_args = None
    if posture is not None:
        posture_args = (
            posture.goal.position, posture.goal.rotation, float(posture.start_time), float(posture.duration),
            posture.profile, posture.rotation,
        )
    native = _core.plan_walk(
        robot._native, gait, duty, float(cycle_time), float(step_height), float(rate), float(duration), table, ramp,
        start.position, start.rotation, robot._footholds(footholds), posture_args, float(min_margin),
    )
    arrays = {name: getattr(native, name) for name in ("times", "positions", "rotations", "stance", "groups", "phases", "margins")}
    for a in arrays.values():
        a.setflags(write=False)
    plan = WalkPlan(
        gait=gait, duty=native.duty, cycle_time=float(cycle_time), step_height=float(step_height), rate=float(rate),
        times=arrays["times"], positions=arrays["positions"], rotations=arrays["rotations"], stance=arrays["stance"],
        groups=arrays["groups"], touchdowns=arrays["phases"], stability_margin=arrays["margins"],
        min_margin=float(min_margin),
    )
    object.__setattr__(plan, "_native", native)
    return plan


def solve_walk(robot: "Robot", plan: WalkPlan, correction: str = "none") -> np.ndarray:
    """Joint angles (N, n_legs, 3) rad of a planned walk with `correction` on the stance legs
    (and, for the round-foot corrections, swings that land the contact point on the foothold).
    Errors name the time: e.g. a JointLimitError "at t = 2.340 s: leg 3: ..."."""
    native = getattr(plan, "_native", None)
    if native is None:
        raise HexaposeError("solve_walk takes a plan made by plan_walk")
    return native.solve(correction)
