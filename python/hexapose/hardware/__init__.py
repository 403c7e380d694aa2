"""Hardware: the protocols of servo buses and controllers and of the attitude sensor, the servo
calibration, and the robot's side of a run.

The codecs are pure byte encoding and decoding, no I/O: a caller (the serial link, the
virtual device, a test) moves the bytes. SI units (rad, s) stop at `calibration` (the robot
file's, or its documented defaults, `default_calibration`); the codecs take and return device
units (ticks, microseconds, quarter-microseconds) as integers.

    calibration   joint angles (rad) <-> device units, and the checks every command passes
    dynamixel2    ROBOTIS DYNAMIXEL Protocol 2.0 (instruction and status packets, CRC-16)
    ssc32         Lynxmotion SSC-32 / SSC-32U ASCII group moves
    maestro       Pololu Maestro compact (and Pololu) protocol
    lx16a         Hiwonder / LewanSoul LX-16A bus servos
    witmotion     WitMotion WT901 / JY901 serial frames, attitude in the paper's convention
    budget        what one control tick puts on the servo link, and the rate / baud rate /
                  watchdog that carry it (the run's check and its suggestions)

The robot's side of a run (I/O), below the run's loop (`runtime`) and its jobs:

    settings      `RunSettings` (ports, protocols, watchdog, on-stop), the robot's mapping
                  for them (`run_mapping`) and the link budget of a tick (`link_for`)
    link          a serial port (exclusive, with timeouts; `LinkError`)
    log           the run folder's CSV and events logs, and `present_positions` (servo.csv read
                  back: the joints the servos reported)
    session       a servo bus's session during a run (`ServoSession`: the base, for buses
                  without replies; `SessionStop`), one module per protocol that does more:
    dynamixel2_session   startup (ping, present position, torque on), heartbeat (load and
                         position), errors
    lx16a_session        torque-off
    sensor        the attitude sensor's reader thread, `measured_at_instants`
    virtual       the simulated robot behind pseudo-terminals (`hexapose virtual-robot`)
    foot_loads    the feet's loads from the servos' Present Load (the core's inverse of the
                  sag model's torques)

Errors: `ProtocolError` (a `HexaposeError`) and its subclasses (`errors`). A parser fed
arbitrary bytes never raises anything else, and never loops without consuming input.
"""

from __future__ import annotations

from . import calibration, dynamixel2, lx16a, maestro, ssc32, witmotion
from .errors import CommandCheckError, CrcError, FrameError, ProtocolError, ServoStatusError

__all__ = ["ProtocolError", "CrcError", "FrameError", "ServoStatusError", "CommandCheckError",
           "calibration", "dynamixel2", "lx16a", "maestro", "ssc32", "witmotion"]
