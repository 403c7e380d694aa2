"""hexapose: position-posture control of multilegged walking robots.

Inverse kinematics corrected for round rigid feet that roll on the ground, so the body
goes where it was told. The kinematics live in the Rust core (`hexapose._core`); this
package is its Python face:

    >>> import hexapose
    >>> robot = hexapose.Robot.default()
    >>> goal = hexapose.Pose.from_euler([0, 0, 0.22], [5, 8, 5], convention="paper", degrees=True)
    >>> q = robot.solve(goal, correction="rolling")     # (6, 3) joint angles, rad
    >>> traj = hexapose.plan(robot.stance_pose, goal, duration=4.0, rate=1000.0)
    >>> robot.solve_trajectory(traj, correction="rolling").shape
    (4001, 6, 3)
"""

from ._core import __version__
from . import errors
from .errors import *  # noqa: F403 (the exception classes: errors.__all__)
from .controller import CLAMP_NAMES, Command, Controller, ControllerState
from .pose import CONVENTIONS, Pose
from .robot import CORRECTIONS, JOINTS, ForwardKinematics, GroundPlane, Robot, RollingTracker
from .robot_file import RobotFileError, RobotSpec, load_robot_file
from .trajectory import PROFILES, ROTATIONS, Trajectory, plan
from .walk import GAITS, Posture, VelocityCommand, WalkPlan, plan_walk

__all__ = [
    "__version__",
    "Robot",
    "Controller",
    "ControllerState",
    "Command",
    "CLAMP_NAMES",
    "RobotSpec",
    "RollingTracker",
    "ForwardKinematics",
    "GroundPlane",
    "Pose",
    "Trajectory",
    "plan",
    "plan_walk",
    "Posture",
    "VelocityCommand",
    "WalkPlan",
    "GAITS",
    "load_robot_file",
    "CORRECTIONS",
    "CONVENTIONS",
    "JOINTS",
    "PROFILES",
    "ROTATIONS",
    "RobotFileError",
]
__all__ += errors.__all__
