"""Simulation: MJCF generated from a robot file, the simulated robot, its IMU.

The simulator is driven by joint-angle arrays computed by the core; it computes
no kinematics itself.
"""

from .imu import Imu, ImuReading, ImuSettings
from .mjcf import SimSettings, foot_geom_names, foot_tip_site_names, robot_to_mjcf
from .robot import FootContacts, SettleReport, SimRobot, SimWarningError

__all__ = [
    "FootContacts",
    "Imu",
    "ImuReading",
    "ImuSettings",
    "SettleReport",
    "SimRobot",
    "SimSettings",
    "SimWarningError",
    "foot_geom_names",
    "foot_tip_site_names",
    "robot_to_mjcf",
]
