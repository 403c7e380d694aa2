"""Simulation: MJCF generated from a robot file, the simulated robot, its IMU.

The simulator is driven by joint-angle arrays computed by the core; it computes
no kinematics itself.
"""

import os
import sys

# off-screen rendering (the experiment's snapshots): MuJoCo picks its GL backend when it is
# first imported, and every hexapose module that uses MuJoCo imports it through this package,
# so ask for EGL here, before that happens. A user's own MUJOCO_GL is kept; with a display
# or off Linux nothing is changed.
if sys.platform.startswith("linux") and "mujoco" not in sys.modules and not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")

from .ground import GroundSettings  # noqa: E402
from .imu import Imu, ImuReading, ImuSettings  # noqa: E402 (after the GL choice)
from .mjcf import SimSettings, foot_geom_names, foot_tip_site_names, robot_to_mjcf
from .robot import FootContacts, SettleReport, SimRobot, SimWarningError, UnstableSimulationError

__all__ = [
    "FootContacts",
    "GroundSettings",
    "Imu",
    "ImuReading",
    "ImuSettings",
    "SettleReport",
    "SimRobot",
    "SimSettings",
    "SimWarningError",
    "UnstableSimulationError",
    "foot_geom_names",
    "foot_tip_site_names",
    "robot_to_mjcf",
]
