"""The online controller: walking and posture control stepped once per control period.

`Controller(robot, ...)` wraps the Rust core's controller (crates/hexapose/src/controller/,
docs/controller.md): each `step(command, attitude=None)` takes a `Command` (body velocity in the
heading frame, optionally the standing pose, gait, step height and cycle time) and returns the
joint angles (n_legs, 3) rad. It never raises for an infeasible command: the command is clamped
to the nearest feasible one and `controller.state.clamped` names what was clamped. A bad
configuration raises a typed `HexaposeError` at construction.

    >>> import hexapose
    >>> robot = hexapose.Robot.default()
    >>> controller = hexapose.Controller(robot, correction="rolling", gait="tripod", rate=1000.0)
    >>> walk = hexapose.Command(velocity=(0.05, 0.0, 0.0))
    >>> for _ in range(2000):
    ...     q = controller.step(walk)                    # (6, 3) joint angles, rad
    >>> round(float(controller.state.pose.position[0]), 2)
    0.09

Frames: W world, H the heading frame (on the ground under the body, x along its heading, z up),
B body. `Command.pose` is the body in H: its position is the COG offset (x, y) and height (z),
its rotation R_HB (yaw, pitch, roll about H); `state.pose` is the body in W.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from . import _core
from .checks import at_most, flag
from .pose import Pose
from .robot import Robot, sag_model_of, sag_of

__all__ = ["Controller", "ControllerState", "Command", "CLAMP_NAMES", "ATTITUDE_REJECTION_NAMES", "LOAD_REJECTION_NAMES", "STEP_REFUSAL_NAMES", "CONTACT_LOAD_N", "LIFTED_S", "LevellingState",
           "DEFAULT_MAX_JOINT_SPEED", "joint_speed_of"]

Command = _core.Command
"""`Command(velocity=(vx, vy, wz), pose=None, gait=None, step_height=None, cycle_time=None)`:
velocity (m/s, m/s, rad/s) in H; pose the body in H (COG offset and height, attitude R_HB);
gait "tripod" | "ripple" | "wave"; step height m; cycle time s. A field left None keeps what was
last commanded (at the start: the controller's configuration). SI units throughout. A value the
controller cannot do is clamped at the step, never raised: a cycle time beyond `max_cycle_time`
(10 s, `hexapose.limits.CYCLE_TIME_MAX_S`) or below the shortest the rate allows, a step height
beyond `max_step_height` ("gait" in `state.clamped`); it takes effect at the next cycle start."""

LevellingState = _core.LevellingState
"""What the levelling law did at a step (`ControllerState.levelling`; the core's
`LevellingState`, docs/controller.md): `enabled`, `measured` bools; `error`, `integral`,
`correction` (roll, pitch, yaw) rad; `limited` (roll, pitch, yaw) bools; `up` (x, y, z) the
estimated up against gravity in W; `anchor` (roll, pitch, yaw) rad, the plane of the feet's
last contacts relative to H (zeros without the contact signal), and `relative`, the correction
less it: the body's tilt to the ground its feet stand on, which the bound `max_correction`
holds (the correction itself also follows W's drift from level)."""

CLAMP_NAMES: tuple[str, ...] = tuple(_core.CLAMP_NAMES)
"""Every name `ControllerState.clamped` can hold (docs/controller.md, step 1 and 6)."""

ATTITUDE_REJECTION_NAMES: tuple[str, ...] = tuple(_core.ATTITUDE_REJECTION_NAMES)
"""Every name `ControllerState.attitude_rejected` can hold: "not_finite", "not_rotation" (|R^T R -
I| above `hexapose.limits.ATTITUDE_TOLERANCE`), "mirror" (det -1), "implausible" (tilted from
up beyond the commanded tilt + the levelling's bound + `limits.ATTITUDE_MARGIN_DEG`)."""

LOAD_REJECTION_NAMES: tuple[str, ...] = tuple(_core.LOAD_REJECTION_NAMES)
"""Every name `ControllerState.load_rejected` can hold: why a foot's load reading was refused: "not_finite", "negative" (below -1 N), "too_large" (above `max_foot_load`)"""
STEP_REFUSAL_NAMES: tuple[str, ...] = tuple(_core.STEP_REFUSAL_NAMES)
"""Every name `ControllerState.step_refused` can hold: why the controller stopped the walk
before a step the legs cannot take: "too_high" (a swing met ground above what it may rise to,
`max_step_height`, or still a face after its rises), "too_deep" (no ground within
`max_search_depth` below its foothold)"""
CONTACT_LOAD_N: float = _core.CONTACT_LOAD_N
"""N: a foot above this load is in contact (the contact flag the loads make)"""
LIFTED_S: float = _core.LIFTED_S
"""s: no foot loaded this long is a robot off the ground (`ControllerState.lifted`)"""

_new = object.__new__


class ControllerState:
    """The controller's state after a step (a copy; arrays are built when read).

    - `pose`: the body in W (a `Pose`); `in_stance` (n_legs,) bool; `contacts` (n_legs, 3) m, W
      (each foot's contact point on the ground, in the air the swing path's point);
    - `margin` m (the COG's ground projection inside the support polygon); `clamped`: what was
      clamped at the step, by name (`CLAMP_NAMES`), empty when the command was feasible;
    - `time` s, `joints` (n_legs, 3) rad (the kinematics' joints), `joint_commands` (n_legs, 3)
      rad (the targets `step` returns: `joints` plus the sag feed-forward when it is on), `velocity` (forward, sideways, turn) after the filter
      and clamps, `posture` (x, y, height, roll, pitch, yaw) of B in H, `heading` (x, y, heading)
      of H in W, `phase`, `walking`, `cycle_time`, `progress`, `support` (k, 2),
      `measured_attitude` (3, 3) or None (the attitude given to the step);
    - with the contact signal: `sensing` (it has been given), `searching` (n_legs,) bool (a
      foot past its planned touchdown, unloaded, searching down), `ground_height` m (W's z of
      the ground under the body);
    - with the loads: `weighing` (they have been given), `loads` (n_legs,) N as used (a refused
      reading: the last accepted), `load_shares` (n_legs,) N each stance foot's share of the
      weight, `handover` (n_legs,) bool (landed, yet to take its hand-over load and hold it
      `handover_hold`), `lifted` (no foot loaded for `LIFTED_S`: off the ground, the ground
      its feet found forgotten),
      `load_rejected` (a name of `LOAD_REJECTION_NAMES`, the step's first refused reading) or
      None, `load_rejected_reason` in words (leg and numbers), `loads_rejected` since the start;
    - `heading_error` rad: with the contact signal and a measured attitude, the measured heading
      less the commanded one, which the walk turns back (docs/controller.md, "The heading held");
    - with the contact signal: `step_refused`, why the walk was stopped before a step the legs
      cannot take (a name of `STEP_REFUSAL_NAMES`) or None, `step_refused_reason` in words
      (leg, time, numbers), `step_refused_at` (leg, x, y, z where the foot met it, the refused
      direction's x, y; W); held until the command walks away from it;
    - `stalled_s`: how long in a row the steps of a walk have done none of it (the body's
      motion and the phase both held by the back-off; 0: this step walked, or it stands),
      `stalled_reason` why in words while it lasts (the first failure: a joint's speed, a leg's
      reach); longer than a tick or two the controller cannot go on (a drive's
      `stalled` stop, docs/controller.md, "The gait that stalled");
    - `attitude_rejected`: why the step's measured attitude was not acted on (a name of
      `ATTITUDE_REJECTION_NAMES`) or None; `attitude_rejected_reason` the same in words with
      the numbers; `attitudes_rejected` how many since the start (docs/controller.md, "Inputs
      refused");
    - `levelling`: what the levelling law did (a `LevellingState`: `enabled`, `measured`,
      `error`, `integral`, `correction` (roll, pitch, yaw) rad, `limited` (3,) bools, `up` the
      estimated up in W), plain Python values.
    """

    __slots__ = ("_native",)

    def __init__(self, native: _core.ControllerState) -> None:
        self._native = native

    @property
    def pose(self) -> Pose:
        pose = _new(Pose)
        Pose._native.__set__(pose, self._native.pose)  # type: ignore[attr-defined]
        return pose

    def __getattr__(self, name: str) -> object:
        # everything but the pose is the native state's own (numbers, tuples, arrays)
        return getattr(self._native, name)

    def __repr__(self) -> str:
        p = self._native.pose.position
        return (f"ControllerState(t={self._native.time:.3f} s, body at ({p[0]:.4f}, {p[1]:.4f}, "
                f"{p[2]:.4f}) m, margin {self._native.margin * 1e3:.1f} mm, "
                f"clamped={self._native.clamped})")


DEFAULT_MAX_JOINT_SPEED: float = _core.DEFAULT_MAX_JOINT_SPEED
"""rad/s, the core's joint speed limit when the robot file sets none (docs/controller.md)."""


def joint_speed_of(robot: "Robot") -> float | None:
    """rad/s, the joint speed the controller of `robot` derives its limits from: the robot
    file's `controller.max_joint_speed_deg_s`; else the calibration's `max_speed_deg_s` when it
    is below `DEFAULT_MAX_JOINT_SPEED` (a drive on the robot checks every command against it,
    so the controller must not plan faster); else None, the core's default. (The calibration's
    speed is a servo's no-load maximum, so it only ever lowers the default.)"""
    spec = robot.spec
    if spec.controller.max_joint_speed is not None:
        return spec.controller.max_joint_speed
    cal = spec.calibration
    if cal is not None and cal.max_speed is not None and cal.max_speed < DEFAULT_MAX_JOINT_SPEED:
        return cal.max_speed
    return None


class Controller:
    """The online controller for `robot` (docs/controller.md).

    correction: "none" | "paper" | "holonomic" | "rolling"; gait: "tripod" | "ripple" | "wave"
    (duty None: the gait's default); rate Hz (one `step` per period); cycle_time s;
    step_height m; stance_height m (None: the robot file's stance pose height); limits: the
    core's limits to change, by name (`Controller(...).limits` lists them and their defaults,
    derived from the robot's geometry), over the robot file's; level: close the loop on the
    measured attitude (True or False: a string or a number is refused, `FlagError`); sag: add
    to every joint target the deflection the servos will sag by under the robot's weight
    (`sag_model_of`: the robot file's masses and the joints' stiffness; docs/controller.md,
    "Sag compensation"): True or False, or None (the default) for the robot file's
    `[controller.sag] compensate`, itself off when absent: the joints then to the bit as
    without it.

    The robot file's [controller] table (`robot.spec.controller`) sets the limits it names and
    the levelling gains; its joint speed, or without one the calibration's `max_speed` when that
    is below the core's 6 rad/s, is the speed the walking speed, acceleration and jerk limits
    are derived from (`joint_speed_of`). Without the table and a calibration this fast or none,
    the limits are the core's defaults to the bit.

    The controller starts standing at the robot file's stance, the heading frame H on the
    world frame, every foot on its stance foothold.
    """

    def __init__(self, robot: "Robot", correction: str = "rolling", gait: str = "tripod",
                 rate: float = 1000.0, level: bool = False, *, duty: float | None = None,
                 cycle_time: float = 1.0, step_height: float = 0.03,
                 stance_height: float | None = None,
                 limits: Mapping[str, float | tuple[float, float]] | None = None,
                 sag: bool | None = None) -> None:
        stance = robot.stance_pose
        if stance_height is None:
            stance_height = float(stance.position[2])
        # the nominal feet in H: H starts under the stance COG
        feet_H = np.array(robot.stance_footholds, dtype=np.float64)
        feet_H[:, :2] -= stance.position[:2]
        self.robot = robot
        self.correction = correction
        self.level = flag("level", level)
        self.sag = sag_of(robot, sag)
        spec = robot.spec.controller
        merged = {**dict(spec.limits), **(limits or {})}
        # the longest cycle (a longer one would leave feet in the air that long after a stop);
        # the shortest, from the rate and gait, is the core's
        max_cycle = merged.get("max_cycle_time", _core.DEFAULT_MAX_CYCLE_TIME)
        if isinstance(max_cycle, (int, float)) and math.isfinite(max_cycle):
            at_most("cycle_time", cycle_time, float(max_cycle), "s", "max_cycle_time, hexapose.limits.CYCLE_TIME_MAX_S")
        self._native = _core.Controller(robot._native, correction, gait, duty, float(rate),
                                        float(cycle_time), float(step_height),
                                        float(stance_height), feet_H,
                                        merged or None, flag("level", level),
                                        joint_speed_of(robot), dict(spec.levelling) or None,
                                        sag_model_of(robot) if self.sag else None)
        # bound once: the per-step call goes straight to the core
        self.step = self._native.step

    def step(self, command: Command, attitude: object = None,  # type: ignore[no-redef]
             contacts: object = None, loads: object = None) -> np.ndarray:
        """One control step: `command`, and optionally the measured attitude R_WB (a `Pose`,
        whose rotation is taken, or a (3, 3) array) and the feet's contact signal `contacts`
        ((n_legs,) bools, array-like: the foot is loaded). From the first step given contacts
        the touchdowns are found from them and every foot keeps its own ground height
        (docs/controller.md, "Touchdown sensing"), and with levelling off the body's attitude is
        held relative to the plane of the feet's contacts ("The body on the contacts' plane");
        without, the footholds are on W's plane.
        Returns the joint angles (n_legs, 3) rad. Never raises for an infeasible command: it
        is clamped (`state.clamped`). An attitude of the wrong shape, or contacts that are not
        n_legs bools (a string, a number, a NaN), raise (`ShapeError`, `FlagError`): a program's
        mistake. An attitude of the right shape that cannot be true (not a rotation, a mirror,
        a NaN, upside down) is a sensor's: the step runs as without one and
        `state.attitude_rejected` says why. Instead of `contacts`, `loads`: each foot's normal
        load ((n_legs,) numbers, N; docs/controller.md, "Loads and hand-over by force"): the
        contacts are then the loads above `CONTACT_LOAD_N`, a foot that lands carries its
        `handover_share` of its share of the weight (for `handover_hold`) before the next
        lift-off, and a stance foot below `press_share` of it is pressed down. Loads that are not n_legs numbers raise
        `ShapeError`; a reading that cannot be a load (NaN, a pull, above `max_foot_load`) is
        held at the foot's last load (the foot is not pressed or risen on it) and
        `state.load_rejected` says why."""
        return self._native.step(command, attitude, contacts, loads)

    @property
    def state(self) -> ControllerState:
        """The state after the last step (at the start: standing)."""
        return ControllerState(self._native.state)

    @property
    def limits(self) -> dict[str, float | tuple[float, float]]:
        """The limits in force, by name (SI units)."""
        return dict(self._native.limits)

    def posture_ranges(self) -> dict[str, tuple[float, float]]:
        """What the robot can reach from its stance on each posture axis alone, with this
        controller's correction, footholds and limits (the core's `reach`, docs/controller.md,
        "Reachable posture ranges"): {"x", "y": (low, high) m offsets of the COG in H,
        "height": (low, high) m, "roll", "pitch", "yaw": (low, high) rad}. Each end is found
        by bisection: every foot on its stance foothold, every leg solved within its joint
        limits and the coxa clearance, the margin at least `min_margin`, within the
        controller's posture bounds. Axes combined may be out of reach (the controller clamps
        them and says so). Computed once (about a second with `rolling`)."""
        return dict(self._native.posture_ranges())

    @property
    def levelling(self) -> dict[str, object]:
        """The levelling law's settings in force (enabled, heading, kp and ki per roll, pitch,
        yaw, max_integral and max_correction rad, max_rate rad/s)."""
        return dict(self._native.levelling)

    @property
    def rate(self) -> float:
        return self._native.rate

    @property
    def n_legs(self) -> int:
        return self._native.n_legs

    def __repr__(self) -> str:
        return (f"Controller({self.robot.name!r}, correction={self.correction!r}, "
                f"rate={self.rate:g} Hz)")
