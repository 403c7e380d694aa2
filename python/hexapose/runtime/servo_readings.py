"""The simulated servos read as a bus reads them, for the simulated body's `servos` load source
(`bodies.SimBody.foot_loads`; docs/hardware.md, "The estimate in simulated time").

A real robot's heartbeat asks a few servos a tick, in the bus's order (leg by leg: coxa, femur,
tibia), and each reply is that servo's Present Load, Velocity and Position at its moment
(`hardware.dynamixel2_session`). `ServoReadings` keeps the same per servo: its last reading
(load as Present Load reports it, angle, velocity as Present Velocity reports it, time) and the
velocity before, from which its joint's acceleration comes (the rotors' share of its load,
`hardware.foot_loads`). With `servos_per_tick` 0 every servo is read at every tick (the best
a bus could do); with k, k servos a tick in turn, as the heartbeat's share
(`hardware.budget.heartbeat_share`: 4 at 100 Hz on 1 Mbaud with the 50 ms default)."""

from __future__ import annotations

import numpy as np

from ..hardware.dynamixel2 import LOAD_FULL_SCALE, VELOCITY_UNIT_RAD_S
from ..hardware.foot_loads import foot_loads, joint_accelerations, present_load, present_velocity
from ..robot import Robot

__all__ = ["ServoReadings"]


class ServoReadings:
    """Each simulated servo's latest reading on the bus's schedule (module doc)."""

    def __init__(self, robot: Robot, servos_per_tick: int = 0) -> None:
        n = 3 * robot.n_legs
        if not (isinstance(servos_per_tick, int) and 0 <= servos_per_tick <= n):
            raise ValueError(f"servos_per_tick must be a whole number from 0 (all, every tick) to {n}, "
                             f"got {servos_per_tick!r}")
        self.robot = robot
        self.per_tick = servos_per_tick or n
        self.reset()

    def reset(self) -> None:
        n = 3 * self.robot.n_legs
        self._cursor = 0
        self._t = np.nan  # the sim time of the last reading
        self.q = np.full(n, np.nan)
        self.tau = np.full(n, np.nan)
        self.v = np.full(n, np.nan)
        self.t = np.full(n, np.nan)
        self.qdd = np.zeros(n)
        """rad/s^2 between each servo's last two readings (0 before its second)"""

    def read(self, t: float, q: np.ndarray, tau: np.ndarray, qd: np.ndarray) -> None:
        """The servos due at sim time `t` read (once a tick: a second call at `t` reads none):
        joint angles `q` rad, the servos' torques `tau` N m and joint speeds `qd` rad/s, each
        (n_legs, 3)."""
        if t == self._t:
            return
        self._t = t
        n = self.q.size
        due = (self._cursor + np.arange(self.per_tick)) % n
        self._cursor = int((self._cursor + self.per_tick) % n)
        max_torque = float(self.robot.spec.servo.max_torque)
        tau_read = present_load(np.asarray(tau).reshape(-1)[due], max_torque) / LOAD_FULL_SCALE * max_torque
        v_read = present_velocity(np.asarray(qd).reshape(-1)[due]) * VELOCITY_UNIT_RAD_S
        known = np.isfinite(self.v[due])
        self.qdd[due] = np.where(known, joint_accelerations(v_read, t, self.v[due], self.t[due]), 0.0)
        self.q[due] = np.asarray(q).reshape(-1)[due]
        self.tau[due], self.v[due], self.t[due] = tau_read, v_read, t

    def loads(self, R_WB: np.ndarray) -> np.ndarray:
        """(n_legs,) N: each foot's load from its servos' latest readings, the body at attitude
        `R_WB` (`hardware.foot_loads.foot_loads`, as the hardware body's: the rotors' share
        taken off where the robot file's goals glide); NaN for a foot one of whose servos was
        not read yet."""
        shape = (self.robot.n_legs, 3)
        return np.ascontiguousarray(foot_loads(self.robot, R_WB, self.q.reshape(shape), self.tau.reshape(shape),
                                               self.qdd.reshape(shape)), dtype=np.float64)
