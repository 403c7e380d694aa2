"""A hardware-like position servo: resolution, deadband, backlash and a torque-speed limit.

The ideal servo of `mjcf.py` is torque = kp (q_d - q) + kd (qd_d - qd), saturated. A real
hobby servo (a DYNAMIXEL XL430, the paper robot's kind) differs from it in four ways, each a
`SimSettings` key (all 0 turn it off; `scenarios/paper-hardware.toml` cites the numbers):

- resolution (`servo_ticks_per_turn`): the setpoint is a whole number of encoder counts,
  q_m = round(q_d / tick) tick, tick = 2 pi / ticks_per_turn;
- deadband (`servo_deadband`): the servo keeps the setpoint it holds, q_m, until a new one
  differs from it by more than the deadband (a command change below it moves nothing);
- backlash (`servo_backlash`, the total play b): the motor side sits at q_m (the servo's
  own loop is taken as stiff), the joint is coupled to it through the gear with the play b
  and the servo's compliance kp, kd (the robot file's [servo]):
      torque = kp dz(q_m - q) + kd (qd_m - qd)   where the gear is engaged,
      torque = 0                                 inside the play, |q_m - q| <= b / 2,
  dz(x) = x - sign(x) b / 2 (a dead zone); a joint under a steady load rests b / 2 off the
  motor side, on the side the load pushes it to, and a setpoint that reverses shows the play
  as hysteresis;
- torque limit (`servo_stall_torque`, `servo_no_load_speed`): |torque| <= stall torque at
  rest, falling linearly to 0 at the no-load speed while the joint moves in the direction
  of the torque (a DC motor's torque-speed line); braking gets the full stall torque.

The torque is computed at the start of every physics step and applied through the MuJoCo
position actuator as ctrl = q + (torque + kd qd) / kp: the actuator's force is then exactly
this torque at the step's start and keeps the servo's stiffness within the step (RK4's
stages), which engaged is exactly the model; inside the play it leaves a spring of kp about
the step's start position, a force of kp |qd| dt (0.01 N m at 0.1 rad/s, kp 200, dt 0.5 ms)
that does not accumulate from step to step.
"""

from __future__ import annotations

import math

import numpy as np

from ..robot_file import ServoSpec
from .mjcf import SimSettings

__all__ = ["HardwareServo"]


class HardwareServo:
    """The servo model of the module doc for `n` joints (flat arrays, rad, rad/s, N m)."""

    def __init__(self, settings: SimSettings, servo: ServoSpec, n: int) -> None:
        self.kp = float(servo.kp)
        self.kd = float(servo.damping)
        self.tick = 2.0 * math.pi / settings.servo_ticks_per_turn if settings.servo_ticks_per_turn > 0 else 0.0
        self.deadband = float(settings.servo_deadband)
        self.half_play = 0.5 * float(settings.servo_backlash)
        self.stall_torque = float(settings.servo_stall_torque) if settings.servo_stall_torque > 0 \
            else float(servo.max_torque)
        self.no_load_speed = float(settings.servo_no_load_speed)
        self.q_m = np.zeros(n)
        """rad, the setpoint the servo holds (motor side), whole counts."""
        self.qd_m = np.zeros(n)
        """rad/s, its feed-forward velocity."""

    def quantize(self, q: np.ndarray) -> np.ndarray:
        """q rounded to whole encoder counts (unchanged without a resolution)."""
        return np.round(q / self.tick) * self.tick if self.tick > 0.0 else np.array(q, dtype=np.float64)

    def reset(self, q: np.ndarray) -> None:
        """Hold q (rounded to counts), at rest."""
        self.q_m = self.quantize(q)
        self.qd_m = np.zeros_like(self.q_m)

    def set_setpoint(self, q_des: np.ndarray, qd_des: np.ndarray) -> None:
        """A new command: taken (rounded to counts) where it leaves the deadband."""
        target = self.quantize(q_des)
        moved = np.abs(target - self.q_m) > self.deadband
        self.q_m = np.where(moved, target, self.q_m)
        self.qd_m = np.array(qd_des, dtype=np.float64)

    def torque(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """N m on each joint at state (q, qd)."""
        e = self.q_m - q
        engaged = np.abs(e) > self.half_play
        spring = e - np.sign(e) * self.half_play
        tau = np.where(engaged, self.kp * spring + self.kd * (self.qd_m - qd), 0.0)
        limit = np.full_like(tau, self.stall_torque)
        if self.no_load_speed > 0.0:
            motoring = np.sign(tau) * qd  # > 0: moving in the direction of the torque
            limit = self.stall_torque * np.clip(1.0 - np.maximum(motoring, 0.0) / self.no_load_speed, 0.0, 1.0)
        return np.clip(tau, -limit, limit)

    def ctrl(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """The position actuator's ctrl that makes its force `torque(q, qd)` at this state."""
        return q + (self.torque(q, qd) + self.kd * qd) / self.kp
