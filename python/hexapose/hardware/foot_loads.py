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
few N either way); a joint not yet heard from makes its foot NaN, and so does one not heard
from within the watchdog (`stale_feet`: an old load is not a load). The run logs the estimate
(loads.csv, `runtime.hardware_body.HardwareBody`), the supervisor judges it (`Measurement.loads`: its
`unloaded`) and `drive --loads` feeds it to the controller; `loads_problem` says why a link
cannot (the protocol, the baud rate) and
`dynamixel2_session.models_without_load` which servos report none.
"""

from __future__ import annotations

import math
import numpy as np

from ..robot import Robot
from .calibration import JointMapping
from .dynamixel2 import LOAD_FULL_SCALE, VELOCITY_UNIT_RAD_S
from .dynamixel2_session import LOADS_NEED

__all__ = ["present_load", "present_velocity", "joint_accelerations", "rotors_removed", "joint_torques", "joint_angles", "foot_loads", "stale_feet", "loads_problem"]


def present_load(tau: np.ndarray, max_torque: float) -> np.ndarray:
    """Present Load (0.1 %, whole numbers in [-1000, 1000]) of servos exerting the torques
    `tau` (N m, in the device's direction) against `max_torque` (the torque at 100 %): what the
    virtual robot's servos report and what a simulated body's `servos` load source reads (its
    resolution, 0.1 % of `max_torque`, and its clip at 100 %)."""
    full = LOAD_FULL_SCALE
    return np.clip(np.rint(full * np.asarray(tau, dtype=np.float64) / max_torque), -full, full)


def present_velocity(qd: np.ndarray) -> np.ndarray:
    """Present Velocity (whole units of 0.229 rev/min) of joints turning at `qd` (rad/s, in the
    device's direction)."""
    return np.rint(np.asarray(qd, dtype=np.float64) / VELOCITY_UNIT_RAD_S)


def joint_accelerations(v: np.ndarray, t: np.ndarray, v_before: np.ndarray, t_before: np.ndarray) -> np.ndarray:
    """rad/s^2 (the arrays' shape): each joint's acceleration between its last two velocity
    readings, v at t and v_before at t_before (rad/s, s); NaN where either is unknown or they
    are not apart in time. For `foot_loads`' rotors (a servo's measured torque holds its rotor's
    I_a qdd too)."""
    dt = np.asarray(t, dtype=np.float64) - np.asarray(t_before, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(dt > 0.0, (np.asarray(v, dtype=np.float64) - v_before) / dt, np.nan)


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


def rotors_removed(robot: Robot) -> bool:
    """Whether a load estimate takes the rotors' share off its servos' torques: where the robot
    file's goals glide (`[servo] goal_profile = "linear"`). Where each goal jumps, a rotor's
    acceleration at a reading is a part of the tick's sawtooth that two velocity readings a
    heartbeat apart cannot give, and taking their mean off was worse (a flat tripod walk on the
    50 ms heartbeat's reads: 0.27 against 0.39 m at 100 Hz, stopped `unloaded` against completed
    at 200 Hz; docs/hardware.md, "The estimate in simulated time")."""
    return robot.spec.servo.goal_profile == "linear"


def foot_loads(robot: Robot, R_WB: np.ndarray, q: np.ndarray, tau: np.ndarray,
               qdd: np.ndarray | None = None) -> np.ndarray:
    """(n_legs,) N: each foot's load along the up (against gravity), read back from its
    servos' torques `tau` (n_legs, 3) N m at the present joints `q` (n_legs, 3) rad with the
    body at attitude `R_WB` (3, 3; the sensor's, W's z up), the rotors' share taken off with
    the joints' accelerations `qdd` (n_legs, 3) rad/s^2 (`joint_accelerations`) where the
    robot's goals glide (`rotors_removed`; `qdd` is not used otherwise); NaN where a joint is
    unknown or the leg is at a singularity."""
    return robot.foot_forces(R_WB, q, tau, qdd if rotors_removed(robot) else None)[:, 2]


def stale_feet(addresses: np.ndarray, last_reply: dict[int, float], now: float,
               watchdog_s: float) -> np.ndarray:
    """(n_legs,) bool: the feet one of whose servos (`addresses`, (n_legs, 3) ids) has not
    answered within `watchdog_s` of `now` (`last_reply`: id -> the time of its last status,
    the session's): their load is not known now. (The run's watchdog stops on such a servo;
    this keeps its last load from counting as a load until it does.)"""
    ages = np.array([[now - last_reply.get(int(i), -math.inf) for i in row] for row in addresses])
    return np.any(~(ages <= watchdog_s), axis=1)


def loads_problem(protocol: str, baud: int, carries_loads: bool, loads_link_problem: str | None) -> str | None:
    """Why the feet's loads cannot be read on this servo link (one line naming what would make
    it work), or None when the link reads them (the servos' models are checked at the startup
    ping: `dynamixel2_session.models_without_load`). `carries_loads`: the run's link reads Present Load with the
    position (`budget.Link.loads`); `loads_link_problem`: that link's own `problem()` (its
    ways out: baud, rate, watchdog)."""
    if protocol != "dynamixel2":
        return (f"the {protocol} servos report no load ({'the LX-16A has no load register' if protocol == 'lx16a' else 'a bus that does not answer'}): " + LOADS_NEED)
    if carries_loads:
        return None
    return (f"at {baud} baud the DYNAMIXEL heartbeat reads the position alone (the link cannot carry "
            f"Present Load too: {loads_link_problem})")

