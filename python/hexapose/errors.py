"""The exceptions of hexapose: one base class, `HexaposeError` (a `ValueError`), and one
subclass per kind of problem, carrying the numbers that say what to fix.

The Rust core raises these through the bindings (crates/hexapose-py/src/errors.rs) with
the attributes below set; the robot-file and scenario loaders raise their own subclasses.
An error at one pose of a trajectory or a walk (`Robot.solve_trajectory`, `plan_walk`,
`Robot.solve_walk`) starts "at t = 2.345 s (pose x y z m, heading/roll/pitch a b c deg): "
and has the attributes step (the pose's index), time_s (its time, from the trajectory's
sample times; None when there are none), position_m and attitude_deg (paper convention).
"""

from __future__ import annotations

__all__ = [
    "HexaposeError",
    "ShapeError",
    "UnreachableError",
    "JointLimitError",
    "NonFiniteError",
    "InvalidContactError",
    "NotConvergedError",
    "FootholdOffGroundError",
    "InvalidRobotError",
    "InvalidWalkError",
    "UnstableWalkError",
    "JointSpeedError",
    "SpeedLimitError",
    "StepTooLargeError",
    "LimitError",
    "FlagError",
]


class HexaposeError(ValueError):
    """Base of every hexapose error. Keyword arguments become attributes."""

    def __init__(self, message: str, **fields: object) -> None:
        super().__init__(message)
        for key, value in fields.items():
            setattr(self, key, value)


class ShapeError(HexaposeError):
    """An array has the wrong shape, or a list the wrong length."""


class UnreachableError(HexaposeError):
    """A foot target is out of the leg's reach.

    Attributes: leg (index), leg_name, excess_m (how far beyond the reachable shell, m).
    """

    leg: int
    leg_name: str
    excess_m: float


class JointLimitError(HexaposeError):
    """A solved joint angle is outside its limits.

    Attributes: leg, leg_name, joint ("coxa" | "femur" | "tibia"), angle_rad, min_rad, max_rad.
    """

    leg: int
    leg_name: str
    joint: str
    angle_rad: float
    min_rad: float
    max_rad: float


class NonFiniteError(HexaposeError):
    """An input is NaN or infinite. Attribute: what."""

    what: str


class InvalidContactError(HexaposeError):
    """The tibia does not point into the ground (phi >= 90 deg), so a round foot has no
    contact. Attributes: leg, leg_name, phi_rad."""

    leg: int
    leg_name: str
    phi_rad: float


class NotConvergedError(HexaposeError):
    """The implicit contact equation (holonomic or rolling) did not converge.
    Attributes: leg, leg_name, iterations, residual_rad."""

    leg: int
    leg_name: str
    iterations: int
    residual_rad: float


class FootholdOffGroundError(HexaposeError):
    """A foothold is not on its ground plane (round-foot corrections need contact).
    Attributes: leg, leg_name, distance_m."""

    leg: int
    leg_name: str
    distance_m: float


class InvalidRobotError(HexaposeError):
    """A robot description breaks a rule of the core (lengths, limits, leg count, radius)."""


class InvalidWalkError(HexaposeError):
    """A gait or walk breaks a rule (duty factor, swing groups, timing, flat ground)."""


class UnstableWalkError(HexaposeError):
    """A planned walk is not statically stable: at `time_s` the COG's ground projection is
    `margin_m` inside the support polygon (negative: outside), below `required_m`."""

    time_s: float
    margin_m: float
    required_m: float


class JointSpeedError(HexaposeError):
    """A planned walk moves a joint faster than the robot's limit between two control
    instants. Attributes: leg, leg_name, joint, speed_rad_s, max_rad_s (and step, time_s)."""

    leg: int
    leg_name: str
    joint: str
    speed_rad_s: float
    max_rad_s: float


class SpeedLimitError(InvalidWalkError):
    """A walk's commanded velocity is more than the legs allow at its gait and cycle time
    (the controller's speed limit: every stance foot within its stride, the swinging joints
    within 80 % of the joint speed limit). `share` (< 1) is the most of the velocity that
    passes."""

    share: float


class StepTooLargeError(HexaposeError):
    """One step of the rolling correction moved the body further than the correction's
    small-step bound (it rolls each contact along one rotation per step, exact only for small
    steps). Attributes: translation_m, rotation_rad, max_translation_m, max_rotation_rad."""

    translation_m: float
    rotation_rad: float
    max_translation_m: float
    max_rotation_rad: float


class LimitError(HexaposeError):
    """An input asks for more than one of hexapose's limits allows (hexapose.limits): too
    many trajectory samples, too many simulation steps. The message says which limit, the
    value asked, the limit, why it exists and what would pass.

    Attributes: limit (the limit's name, e.g. "MAX_SAMPLES"), value (what was asked),
    maximum (the limit); samples limits also duration_s and rate_hz.
    """

    limit: str
    value: float
    maximum: float


class FlagError(HexaposeError):
    """An on/off input is not a bool (a Python bool or a numpy bool): a string ("false" is
    truthy), a number, a NaN. Never taken by its truth value. Attributes: argument (its name),
    value (what was given, when it is from Python)."""

    argument: str
