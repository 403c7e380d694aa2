"""The feet's loads on a real robot, from what its servos report (issue 17 item 2: "the servo's
measured load where hardware has it"; docs/hardware.md, "The feet's loads").

A DYNAMIXEL X servo reports Present Load (address 126, 0.1 % of its maximum torque; the
heartbeat reads it with the position, `dynamixel2.HEARTBEAT_READ`). `joint_torques` turns the
latest reply of every servo into the torque it exerts on its joint (N m):

    tau = direction * present_load / 1000 * max_torque

with `direction` the calibration's (a mirrored servo's load counts the other way) and
`max_torque` the robot file's `[servo] max_torque`, the torque at 100 % (set it to the servo's
stall torque: an XL430-W250 1.5 N m at 12 V). `foot_loads` turns those torques, the present
joint angles and the measured attitude into each foot's load along the up (N), through the
core's inverse of the sag model's torques (`Robot.foot_forces`: f from J^T f = -(tau + the
legs' own weight)).

The estimate is as good as the servo's load reading: Present Load is the motor current's
share, so gear friction and the servo's own dead band are in it (a foot in the air reads a
few N either way); a joint not yet heard from makes its foot NaN. This module only
estimates: the run logs it (loads.csv, `runtime.bodies.HardwareBody`); the supervisor and the
controller do not use it yet (`Measurement.loads`, the controller's per-foot load input).
"""

from __future__ import annotations

import math
import numpy as np

from ..robot import Robot
from .calibration import JointMapping
from .dynamixel2 import LOAD_FULL_SCALE

__all__ = ["joint_torques", "joint_angles", "foot_loads"]


def joint_angles(ticks: np.ndarray, mapping: JointMapping) -> np.ndarray:
    """(n_legs, 3) rad: the joints at the servos' Present Position (`ticks`, (n_legs, 3),
    `DynamixelSession.present_ticks`); NaN where a servo was not heard from yet."""
    ticks = np.asarray(ticks, dtype=np.float64)
    known = np.isfinite(ticks)
    return np.where(known, mapping.from_device(np.where(known, ticks, 0.0)), np.nan)


def joint_torques(load: np.ndarray, mapping: JointMapping, max_torque: float) -> np.ndarray:
    """(n_legs, 3) N m: the torque each servo exerts on its joint, from its Present Load
    (`load`, (n_legs, 3), 0.1 % of `max_torque` N m, in the device's direction; NaN stays
    NaN)."""
    if not (math.isfinite(max_torque) and max_torque > 0):
        raise ValueError(f"max_torque must be a torque > 0 N m, got {max_torque!r}")
    load = np.asarray(load, dtype=np.float64)
    return mapping.direction * load / LOAD_FULL_SCALE * max_torque


def foot_loads(robot: Robot, R_WB: np.ndarray, q: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """(n_legs,) N: each foot's load along the up (against gravity), read back from its
    servos' torques `tau` (n_legs, 3) N m at the present joints `q` (n_legs, 3) rad with the
    body at attitude `R_WB` (3, 3; the sensor's, W's z up); NaN where a joint is unknown or
    the leg is at a singularity."""
    return robot.foot_forces(R_WB, q, tau)[:, 2]
