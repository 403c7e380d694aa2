"""Hardware protocols: servo buses and controllers, the attitude sensor, servo calibration.

Everything here is pure byte encoding and decoding, no I/O: a caller (the serial link, the
virtual device, a test) moves the bytes. SI units (rad, s) stop at `calibration`; the codecs
take and return device units (ticks, microseconds, quarter-microseconds) as integers.

    calibration   joint angles (rad) <-> device units, and the checks every command passes
    dynamixel2    ROBOTIS DYNAMIXEL Protocol 2.0 (instruction and status packets, CRC-16)
    ssc32         Lynxmotion SSC-32 / SSC-32U ASCII group moves
    maestro       Pololu Maestro compact (and Pololu) protocol
    lx16a         Hiwonder / LewanSoul LX-16A bus servos
    witmotion     WitMotion WT901 / JY901 serial frames, attitude in the paper's convention
    budget        what one control tick puts on the servo link, and the rate / baud rate /
                  watchdog that carry it (the run's check and its suggestions)

The run itself (I/O): `link` (a serial port), `log` (the run folder's files), `virtual`
(the simulated robot behind pseudo-terminals), `run` (`hexapose run`).

Errors: `ProtocolError` (a `HexaposeError`) and its subclasses (`errors`). A parser fed
arbitrary bytes never raises anything else, and never loops without consuming input.
"""

from __future__ import annotations

from . import calibration, dynamixel2, lx16a, maestro, ssc32, witmotion
from .errors import CommandCheckError, CrcError, FrameError, ProtocolError, ServoStatusError

__all__ = ["ProtocolError", "CrcError", "FrameError", "ServoStatusError", "CommandCheckError",
           "calibration", "dynamixel2", "lx16a", "maestro", "ssc32", "witmotion"]
