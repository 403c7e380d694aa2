"""`Robot`: a robot file's geometry behind the Rust core's kinematics.

Every array is float64 in SI units; legs are in robot-file order and joints in the order
coxa, femur, tibia, everywhere. Footholds default to the robot file's stance footholds and
the ground to the flat plane z = 0 under every foot.
"""

from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass
from typing import Literal, Sequence

import numpy as np

from . import _core
from .checks import optional_flag
from .errors import HexaposeError, ShapeError, StepTooLargeError
from .limits import MAX_SAMPLES, check_samples
from .pose import Pose
from .robot_file import RobotSpec, load_robot_file, native_robot
from .robots import DEFAULT_ROBOT, packaged_robot_names, packaged_robot_path
from .trajectory import Trajectory, plan

__all__ = ["Robot", "RollingTracker", "ForwardKinematics", "GroundPlane", "CORRECTIONS", "JOINTS",
           "STANDARD_GRAVITY", "sag_model_of", "sag_of", "solve_planned_walk"]

Correction = Literal["none", "paper", "holonomic", "rolling"]
CORRECTIONS: tuple[str, ...] = ("none", "paper", "holonomic", "rolling")
_STATELESS = ("none", "paper", "holonomic")  # solved at one pose, without a path
JOINTS: tuple[str, ...] = ("coxa", "femur", "tibia")

# single-pose `rolling`: the straight path from the start pose is cut into steps of at most
# this rotation and translation; the result then agrees with a 1 kHz tracker on the paper
# path to well under a micrometre (the scheme converges at second order in the step)
_ROLLING_STEP_RAD = 5e-4
_ROLLING_STEP_M = 1e-4

DEFAULT_MAX_JOINT_SPEED_RAD_S = 8.0
"""rad/s (458 deg/s): the joint speed limit of a robot file without
`calibration.max_speed_deg_s`: about the no-load speed of a fast hobby servo (0.13 s per
60 deg); a DYNAMIXEL XL430 at 12 V does 61 rpm, 6.4 rad/s. Give your servos' own speed in
the robot file: walks are planned within it."""


def check_corrections(corrections: Sequence[str] | str | None, default: Sequence[str] = CORRECTIONS) -> list[str]:
    """The corrections to run (`default` when None; one name or several), each known, none
    repeated; else a HexaposeError naming the problem."""
    if corrections is None:
        return list(default)
    chosen = [corrections] if isinstance(corrections, str) else list(corrections)
    if not chosen:
        raise HexaposeError("corrections must name at least one of " + ", ".join(CORRECTIONS))
    for c in chosen:
        if c not in CORRECTIONS:
            raise HexaposeError(f"unknown correction {c!r}; expected one of {', '.join(CORRECTIONS)}")
    if len(set(chosen)) != len(chosen):
        raise HexaposeError(f"corrections repeat: {', '.join(chosen)}")
    return chosen


@dataclass(frozen=True)
class GroundPlane:
    """A ground plane in the world: `point` (3,) m on it and unit `normal` (3,) out of it."""

    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)


@dataclass(frozen=True, eq=False)
class ForwardKinematics:
    """Forward kinematics of every leg at one body pose, all in the world frame."""

    tips: np.ndarray
    """(n_legs, 3) m, the foot tips (s = L3 along the tibia)."""
    centres: np.ndarray
    """(n_legs, 3) m, the foot centres (s = L3 - R)."""
    contacts: np.ndarray
    """(n_legs, 3) m, where each foot touches its ground plane if it does: centre - R n."""
    tibia_rotations: np.ndarray
    """(n_legs, 3, 3), R_W_tibia: x along the tibia (knee to foot), y along the knee axis."""


class RollingTracker:
    """The `rolling` correction's state: feet rolling without slip from where they touched.

    Made by `Robot.rolling_tracker`; call `step(pose)` once per control step, in order.
    A step may move the body at most `MAX_STEP_M` and `MAX_STEP_RAD` from the last one
    (StepTooLargeError beyond): the correction rolls each contact along the step as one
    rotation, which is exact only for small steps; cut a longer move into steps (or use
    `Robot.solve`, which does).
    """

    MAX_STEP_M: float = _core.MAX_ROLLING_STEP_M
    """m, the largest body translation of one step."""
    MAX_STEP_RAD: float = _core.MAX_ROLLING_STEP_RAD
    """rad, the largest body rotation of one step."""

    def __init__(self, native: _core.RollingTracker) -> None:
        self._native = native

    def step(self, pose: Pose) -> np.ndarray:
        """Advance every foot to body pose `pose`; joint angles (n_legs, 3) rad.
        On error (unreachable, limits, a jump: StepTooLargeError, ...) the tracker's state is
        unchanged."""
        if not isinstance(pose, Pose):
            raise HexaposeError(f"RollingTracker.step takes a hexapose.Pose, got {type(pose).__name__}")
        return self._native.step_pose(pose._native)

    @property
    def contacts(self) -> np.ndarray:
        """(n_legs, 3) m, W: the current contact points of the feet on the ground."""
        return self._native.contacts

    @property
    def centres(self) -> np.ndarray:
        """(n_legs, 3) m, W: the current foot centres."""
        return self._native.centres

    @property
    def joint_angles(self) -> np.ndarray:
        """(n_legs, 3) rad: the joint angles of the last step."""
        return self._native.joint_angles



STANDARD_GRAVITY: float = 9.81
"""m/s^2, the gravity of the sag model (MuJoCo's default)."""


def sag_model_of(robot: "Robot") -> tuple[float, tuple[float, float, float, float], tuple[float, float, float], float]:
    """The sag model of `robot` for the core (docs/controller.md, "Sag compensation"): the
    robot file's `[masses]` (body; coxa, femur, tibia, foot) and the joints' stiffness,
    `[controller.sag] stiffness` (coxa, femur, tibia; identified on the robot) or, without it,
    the `[servo]` kp for every joint, at `STANDARD_GRAVITY`."""
    m, kp = robot.spec.masses, robot.spec.servo.kp
    stiffness = robot.spec.controller.sag_stiffness or (kp, kp, kp)
    return (m.body, (m.coxa, m.femur, m.tibia, m.foot), stiffness, STANDARD_GRAVITY)


def sag_of(robot: "Robot", sag: object) -> bool:
    """Whether a run compensates the sag: `sag` True or False as given (a run's --sag /
    --no-sag, a `sag=` argument), None for the robot file's `[controller.sag] compensate`
    (off when the file does not say). Anything else raises `FlagError`."""
    chosen = optional_flag("sag", sag)
    return robot.spec.controller.sag if chosen is None else chosen


def solve_planned_walk(plan: object, correction: str) -> np.ndarray:
    """Joint angles (N, n_legs, 3) rad of a walk planned by `hexapose.plan_walk` (the core's
    walk it holds) with `correction`; `Robot.solve_walk` and `walk.solve_walk` both solve it
    here, so the robot needs nothing of the walk module."""
    native = getattr(plan, "_native", None)
    if native is None:
        raise HexaposeError("solve_walk takes a plan made by plan_walk")
    return native.solve(correction)


class Robot:
    """A robot from a robot file: legs, feet, masses, stance. Immutable."""

    def __init__(self, spec: RobotSpec) -> None:
        self.spec = spec
        stance = spec.stance
        footholds = np.array(stance.footholds, dtype=np.float64)
        footholds.setflags(write=False)
        # the native robot keeps the stance footholds: `solve`'s defaults need no conversion per call
        self._native = native_robot(spec, footholds)
        self._stance_pose = Pose.from_euler(stance.body_position, stance.body_attitude, stance.attitude_convention)
        self._stance_footholds = footholds
        self._flat = self._ground_arrays(None)

    # construction -------------------------------------------------------------------------

    @classmethod
    def default(cls) -> "Robot":
        """The paper's hexapod (`paper-hexapod`, packaged)."""
        return cls.packaged(DEFAULT_ROBOT)

    @classmethod
    def packaged(cls, name: str) -> "Robot":
        """A packaged robot by name (see `hexapose.robots.packaged_robot_names()`)."""
        try:
            path = packaged_robot_path(name)
        except KeyError:
            raise HexaposeError(
                f"no packaged robot {name!r}; packaged robots: {', '.join(packaged_robot_names())}"
            ) from None
        return cls.load(path)

    @classmethod
    def load(cls, path: str | pathlib.Path) -> "Robot":
        """A robot from a robot file (TOML); raises `RobotFileError` naming key and problem."""
        return cls(load_robot_file(path))

    # description --------------------------------------------------------------------------

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def leg_names(self) -> tuple[str, ...]:
        return self.spec.leg_names

    @property
    def n_legs(self) -> int:
        return self.spec.n_legs

    @property
    def joint_names(self) -> tuple[str, ...]:
        """`<leg>.<coxa|femur|tibia>` in joint order (n_legs * 3)."""
        return tuple(f"{leg}.{joint}" for leg in self.leg_names for joint in JOINTS)

    @property
    def foot_shape(self) -> str:
        return self.spec.foot.shape

    @property
    def foot_radius(self) -> float:
        """m, 0 for point feet."""
        return self.spec.foot.radius

    @property
    def max_joint_speed(self) -> float:
        """rad/s, the fastest a joint may move: the robot file's `calibration.max_speed_deg_s`,
        else `DEFAULT_MAX_JOINT_SPEED_RAD_S`. Walks are planned within it (`plan_walk`)."""
        calibration = self.spec.calibration
        if calibration is not None and calibration.max_speed is not None:
            return float(calibration.max_speed)
        return DEFAULT_MAX_JOINT_SPEED_RAD_S

    @property
    def stance_pose(self) -> Pose:
        """The robot file's standing body pose."""
        return self._stance_pose

    @property
    def stance_footholds(self) -> np.ndarray:
        """(n_legs, 3) m, W: the robot file's stance footholds."""
        return self._stance_footholds

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {self.n_legs} legs, {self.foot_shape} feet R={self.foot_radius * 1e3:g} mm)"

    # kinematics ---------------------------------------------------------------------------

    def leg_targets(self, pose: Pose, footholds: object = None) -> np.ndarray:
        """The footholds in each leg's root frame at body pose `pose`, (n_legs, 3) m
        (paper eqs. 20-23)."""
        return self._native.leg_targets(pose.position, pose.rotation, self._footholds(footholds))

    def solve(
        self,
        pose: Pose,
        footholds: object = None,
        correction: Correction = "none",
        ground: GroundPlane | Sequence[GroundPlane] | None = None,
        start_pose: Pose | None = None,
    ) -> np.ndarray:
        """Joint angles (n_legs, 3) rad that put every foot on its foothold at body `pose`.

        correction: "none" (tip on the foothold), "paper" (the paper's one-pass correction),
        "holonomic" (its model with the true normal, converged), "rolling" (exact rolling
        without slip). `rolling` depends on the path the body took, so here it runs a rolling
        tracker from `start_pose` (default: the stance pose), where the feet touch the
        footholds, along the straight path to `pose`: position linear, rotation by slerp, in
        steps of at most 0.5 mrad and 0.1 mm. For a real path use `solve_trajectory` or
        `rolling_tracker`.
        footholds: (n_legs, 3) m in the world, default the stance footholds.
        ground: one plane for every foot or one per foot, default flat z = 0.
        Raises UnreachableError, JointLimitError, InvalidContactError, ... (HexaposeError).
        """
        if correction in _STATELESS and footholds is None and ground is None and isinstance(pose, Pose):
            # the per-control-step call: stance footholds and flat ground, held by the native robot
            return self._native.solve_pose(pose._native, correction)
        self._check_correction(correction)
        if not isinstance(pose, Pose):
            raise HexaposeError(f"solve takes a hexapose.Pose, got {type(pose).__name__}")
        p_WF = self._footholds(footholds)
        points, normals = self._ground(ground)
        if correction != "rolling":
            return self._native.solve(pose.position, pose.rotation, p_WF, points, normals, correction)
        start = self._stance_pose if start_pose is None else start_pose
        angle = float(np.linalg.norm(Pose(start.position, start.rotation.T @ pose.rotation).rotvec()))
        distance = math.dist(pose.position, start.position)  # inf, not an overflow warning
        steps = max(angle / _ROLLING_STEP_RAD, distance / _ROLLING_STEP_M)  # inf for poses ~1e308 apart
        if not steps < MAX_SAMPLES - 1:
            # 10^6 steps of 0.1 mm is 100 m: no leg of a plausible robot reaches that far, and
            # the core's inverse kinematics says by how much; the limit only if it does reach
            self._native.solve(pose.position, pose.rotation, p_WF, points, normals, "none")
            check_samples(f"the rolling path from the start pose to this pose ({distance:.4g} m, "
                          f"{math.degrees(angle):.4g} deg, in steps of at most {_ROLLING_STEP_M * 1e3:g} mm "
                          f"and {_ROLLING_STEP_RAD * 1e3:g} mrad)", steps + 1,
                          "give a pose nearer the start pose, or a start_pose nearer this one")
        path = plan(start, pose, 1.0, float(max(1, math.ceil(steps))), profile="linear", rotation="slerp")
        return self._native.solve_path(path.positions, path.rotations, p_WF, points, normals, "rolling")[-1]

    def solve_trajectory(
        self,
        trajectory: Trajectory,
        footholds: object = None,
        correction: Correction = "none",
        ground: GroundPlane | Sequence[GroundPlane] | None = None,
    ) -> np.ndarray:
        """Joint angles (N, n_legs, 3) rad along a trajectory; the loop runs in Rust.
        With "rolling" the feet touch the footholds at the first pose and roll from there.
        An error names the time and the body pose where it happened: "at t = 2.345 s (pose
        ... m, heading/roll/pitch ... deg): leg ...", with `time_s` and `step` set."""
        self._check_correction(correction)
        if not isinstance(trajectory, Trajectory):
            raise HexaposeError(f"solve_trajectory takes a hexapose.Trajectory (from plan), "
                                f"got {type(trajectory).__name__}")
        points, normals = self._ground(ground)
        try:
            return self._native.solve_path(
                trajectory.positions, trajectory.rotations, self._footholds(footholds), points, normals, correction,
                trajectory.times,
            )
        except StepTooLargeError as exc:
            # the rolling steps are the trajectory's samples: a higher rate makes them small enough
            # (0.1 % above the bound, so that round-off cannot land a step on it)
            share = max(exc.translation_m / exc.max_translation_m, exc.rotation_rad / exc.max_rotation_rad)
            exc.args = (f"{exc.args[0]}; plan this trajectory at {math.ceil(trajectory.rate * share * 1.001):g} Hz "
                        f"or more (it is at {trajectory.rate:g} Hz)",)
            raise

    def rolling_tracker(
        self,
        footholds: object = None,
        start_pose: Pose | None = None,
        ground: GroundPlane | Sequence[GroundPlane] | None = None,
    ) -> RollingTracker:
        """A tracker of the `rolling` correction whose feet touch `footholds` (default: the
        stance footholds) at `start_pose` (default: the stance pose)."""
        start = self._stance_pose if start_pose is None else start_pose
        points, normals = self._ground(ground)
        native = _core.RollingTracker(
            self._native, start.position, start.rotation, self._footholds(footholds), points, normals
        )
        return RollingTracker(native)

    def forward(
        self, pose: Pose, q: object, ground: GroundPlane | Sequence[GroundPlane] | None = None
    ) -> ForwardKinematics:
        """Forward kinematics of joint angles `q` (n_legs, 3) rad at body `pose`."""
        q_array = np.asarray(q, dtype=np.float64)
        points, normals = self._ground(ground)
        tips, centres, contacts, rotations = self._native.forward(pose.position, pose.rotation, q_array, points, normals)
        return ForwardKinematics(tips, centres, contacts, rotations)

    def solve_walk(self, plan: object, correction: Correction = "none") -> np.ndarray:
        """Joint angles (N, n_legs, 3) rad of a walk (a `WalkPlan`) from `hexapose.plan_walk`
        (see there)."""
        self._check_correction(correction)
        return solve_planned_walk(plan, correction)

    def foot_forces(self, R_WB: object, q: object, tau: object, qdd: object = None) -> np.ndarray:
        """(n_legs, 3) N in W: the ground's force on each foot read back from the torques its
        servos exert (the core's `SagModel::contact_force`, the inverse of the sag model's
        torques: tau = -J^T f less the legs' own weight). R_WB (3, 3) the body's attitude
        against gravity (W's z up), q (n_legs, 3) rad, tau (n_legs, 3) N m (a servo's measured
        load, `hardware.foot_loads.joint_torques`). A leg at a singularity (stretched straight),
        or with a NaN angle or torque, reads NaN. The load of foot i along the up is
        `foot_forces(...)[i, 2]`. With `qdd` (n_legs, 3) rad/s^2, the joints' accelerations,
        each torque is first taken less its rotor's, `[servo] armature` times qdd (a servo that
        measures its motor's current measures that too: `hexapose::rotor_torques_removed`)."""
        def f64(a: object) -> np.ndarray:
            return np.ascontiguousarray(a, dtype=np.float64)

        return self._native.foot_forces(f64(R_WB), f64(q), f64(tau), sag_model_of(self),
                                        None if qdd is None else f64(qdd), float(self.spec.servo.armature))

    def sag_deflections(self, positions: object, rotations: object, q: object, stance: object,
                        times: object = None) -> np.ndarray:
        """The sag feed-forward of a joint path on flat ground (docs/controller.md, "Sag
        compensation"): (N, n_legs, 3) rad, the deflection each servo will sag by under the
        robot's weight on the stance feet (the robot file's masses and the joints' stiffness, `sag_model_of`); add it
        to the joint targets so that the joints settle at `q`. positions (N, 3) m and
        rotations (N, 3, 3) the body in W, q (N, n_legs, 3) rad, stance (N, n_legs) bool.
        times (N,) s: the samples' times, for the robot file's `[controller.sag] handover`
        (each foot's load ramped over its touchdowns and lift-offs; needed when it is > 0)."""
        f64 = lambda a: np.ascontiguousarray(a, dtype=np.float64)  # noqa: E731
        handover = self.spec.controller.sag_handover
        return self._native.sag_deflections(f64(positions), f64(rotations), f64(q),
                                            np.ascontiguousarray(stance, dtype=bool), sag_model_of(self),
                                            None if times is None else f64(times), handover)

    # argument handling --------------------------------------------------------------------

    def _check_correction(self, correction: str) -> None:
        if correction not in CORRECTIONS:
            raise HexaposeError(f"unknown correction {correction!r}; expected one of {', '.join(CORRECTIONS)}")

    def _footholds(self, footholds: object) -> np.ndarray:
        if footholds is None:
            return self._stance_footholds
        p = np.asarray(footholds, dtype=np.float64)
        if p.shape != (self.n_legs, 3):
            raise ShapeError(f"footholds must have shape ({self.n_legs}, 3), got {p.shape}")
        return p

    def _ground(self, ground: object) -> tuple[np.ndarray, np.ndarray]:
        if ground is None:
            return self._flat
        return self._ground_arrays(ground)

    def _ground_arrays(self, ground: object) -> tuple[np.ndarray, np.ndarray]:
        if ground is None:
            planes = [GroundPlane()] * self.n_legs
        elif isinstance(ground, GroundPlane):
            planes = [ground] * self.n_legs
        else:
            planes = list(ground)  # type: ignore[call-overload]
            if len(planes) != self.n_legs or not all(isinstance(g, GroundPlane) for g in planes):
                raise ShapeError(f"ground must be one GroundPlane or {self.n_legs} of them")
        points = np.array([g.point for g in planes], dtype=np.float64)
        normals = np.array([g.normal for g in planes], dtype=np.float64)
        return points, normals
