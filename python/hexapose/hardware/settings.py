"""How a run reaches the robot: `RunSettings` (ports, protocols, baud rates, watchdog,
heartbeat, what to do on a stop), and what they make with a robot's calibration.

`hexapose run` and `hexapose drive` on the real robot (`runtime.hardware_body.HardwareBody`) both take
these: `run_mapping` (the robot file's calibration, or with `default_calibration` the documented
default, checked against --servo), and `link_for` (the link budget of a tick at a control rate,
`budget.Link`, with `command_bytes` the longest command of the protocol for the robot).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, replace

import numpy as np

from .. import checks, limits
from ..errors import HexaposeError
from ..robot import Robot
from . import budget
from .calibration import CheckedCommands, JointMapping, mapping_for
from .errors import CommandCheckError

__all__ = ["RunSettings", "run_mapping", "link_for", "command_bytes", "DEFAULT_BAUD", "FACTORY_BAUD",
           "DEFAULT_IMU_BAUD", "ON_STOP", "TORQUE_OFF_PROTOCOLS"]

DEFAULT_BAUD = {"dynamixel2": 1000000, "ssc32": 9600, "maestro": 9600, "lx16a": 115200}
"""The baud rate a run assumes without --baud. DYNAMIXEL: 1 Mbaud, the rate a bus of many
servos is set to (and the virtual robot's), because the XL430's factory 57600 baud carries
18 servos' commands and status replies at 10 Hz at most; the others: their factory rates
(SSC-32U 9600, Maestro serial mode 9600 (its USB Command Port ignores it), LX-16A 115200)."""
FACTORY_BAUD = {"dynamixel2": 57600, "ssc32": 9600, "maestro": 9600, "lx16a": 115200}
DEFAULT_IMU_BAUD = 9600
"""The WT901's factory baud rate."""
ON_STOP = ("hold", "torque-off")
TORQUE_OFF_PROTOCOLS = ("dynamixel2", "lx16a")


@dataclass(frozen=True)
class RunSettings:
    """How to run; times in s."""

    servo: str
    """Servo protocol: dynamixel2 | ssc32 | maestro | lx16a (must match the calibration)."""
    servo_port: str
    imu_port: str | None = None
    imu: str = "witmotion"
    baud: int | None = None
    """Servo link baud rate; None: `DEFAULT_BAUD` of the protocol."""
    imu_baud: int = DEFAULT_IMU_BAUD
    correction: str = "rolling"
    watchdog_s: float = 0.2
    heartbeat_s: float | None = None
    """DYNAMIXEL: each servo is asked for a status at least this often (s); None:
    min(0.05, watchdog_s / 4)."""
    on_stop: str = "hold"
    start_tolerance_deg: float = 5.0
    tare: bool = True
    """Make the sensor's first heading the plan's start heading (its yaw zero is its own)."""
    default_calibration: bool = False
    """Use `calibration.default_calibration` when the robot file has no [calibration]."""
    live: bool = False

    def __post_init__(self) -> None:
        if self.servo not in DEFAULT_BAUD:
            raise HexaposeError(f"unknown servo protocol {self.servo!r}; expected one of "
                                f"{', '.join(DEFAULT_BAUD)}")
        if self.imu != "witmotion":
            raise HexaposeError(f"unknown attitude sensor {self.imu!r}; expected witmotion")
        if self.on_stop not in ON_STOP:
            raise HexaposeError(f"unknown --on-stop {self.on_stop!r}; expected hold or torque-off")
        if self.on_stop == "torque-off" and self.servo not in TORQUE_OFF_PROTOCOLS:
            raise HexaposeError(f"--on-stop torque-off: {self.servo} has no torque-off command; "
                                f"use hold (or a bus of {', '.join(TORQUE_OFF_PROTOCOLS)})")
        # a watchdog or a tolerance out of range switches the check off (`hexapose.limits`)
        watchdog_ms = checks.number("watchdog (--watchdog-ms)", self.watchdog_s, "s") * 1e3
        checks.in_range("watchdog (--watchdog-ms)", watchdog_ms, *limits.WATCHDOG_MS_RANGE, "ms",
                        "WATCHDOG_MS_RANGE")
        checks.in_range("start tolerance (--start-tolerance-deg)", self.start_tolerance_deg,
                        *limits.START_TOLERANCE_DEG_RANGE, "deg", "START_TOLERANCE_DEG_RANGE")
        for name in ("tare", "default_calibration", "live"):
            checks.flag(name, getattr(self, name))
        if self.imu_port is not None and os.path.realpath(self.imu_port) == os.path.realpath(
                self.servo_port):
            raise HexaposeError(f"--servo-port and --imu-port are the same port "
                                f"({self.servo_port}): the servo bus and the sensor need one each")
        if self.heartbeat_s is not None and not (
                math.isfinite(self.heartbeat_s) and 0 < self.heartbeat_s <= self.watchdog_s / 2):
            raise HexaposeError(f"heartbeat (--heartbeat-ms) {self.heartbeat_s * 1e3:g} ms must be more than 0 and "
                                f"at most half the watchdog (--watchdog-ms {self.watchdog_s * 1e3:g}): "
                                f"{self.watchdog_s * 1e3 / 2:g} ms, so that a silent servo is seen in time")

    @property
    def baud_rate(self) -> int:
        return self.baud if self.baud is not None else DEFAULT_BAUD[self.servo]

    @property
    def heartbeat_period(self) -> float:
        return self.heartbeat_s if self.heartbeat_s is not None else budget.heartbeat_for(self.watchdog_s)


def run_mapping(robot: Robot, settings: RunSettings) -> tuple[JointMapping, bool]:
    """The robot's joint mapping for the run and whether it is the default one; raises
    `HexaposeError` (one line) without a calibration, or for another protocol than --servo."""
    try:
        mapping, is_default = mapping_for(robot.spec, settings.default_calibration)
    except CommandCheckError:
        raise HexaposeError(
            f"robot {robot.name!r} has no [calibration] table: add one (docs/hardware.md), or "
            "pass --default-calibration to use the documented XL430 default (virtual robot)"
        ) from None
    if mapping.protocol != settings.servo:
        raise HexaposeError(f"--servo {settings.servo} but robot {robot.name!r} is calibrated for "
                            f"{mapping.protocol}; use --servo {mapping.protocol}")
    return mapping, is_default


def command_bytes(mapping: JointMapping) -> int:
    """The longest command of the protocol for this robot: every servo at its upper limit
    (the ASCII protocols' commands grow with the digits)."""
    hi = np.full((1, *mapping.addresses.shape), mapping.device_limits_overall[1], dtype=np.int64)
    return len(CheckedCommands(mapping=mapping, device=hi, rate_hz=1.0).encode(0))


def link_for(settings: RunSettings, rate: float, mapping: JointMapping) -> budget.Link:
    """The servo link of the run at `rate` Hz (`budget.Link`: what a tick puts on it): its
    heartbeat reads the servos' Present Load with their position where the link carries it
    (`Link.loads`), else the position alone, whose budget (passing or not, the refusal's
    words and the default rate) is then the run's, as before loads were read."""
    link = budget.Link(protocol=settings.servo, n_servos=mapping.addresses.size,
                       command_bytes=command_bytes(mapping), rate_hz=rate,
                       baud=settings.baud_rate, watchdog_s=settings.watchdog_s,
                       heartbeat_s=settings.heartbeat_s,
                       return_delay_s=(budget.STATUS_DELAY_S if mapping.return_delay_s is None
                                       else mapping.return_delay_s))
    return link if link.passes else replace(link, loads=False)
