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

Errors: `ProtocolError` (a `HexaposeError`) and its subclasses below. A parser fed arbitrary
bytes never raises anything else, and never loops without consuming input.
"""

from __future__ import annotations

import operator

from ..errors import HexaposeError

__all__ = [
    "ProtocolError",
    "CrcError",
    "FrameError",
    "ServoStatusError",
    "CommandCheckError",
]


class ProtocolError(HexaposeError):
    """Base of every hardware-protocol error."""


class CrcError(ProtocolError):
    """A frame's CRC or checksum does not match. Attributes: expected, received."""

    expected: int
    received: int


class FrameError(ProtocolError):
    """Bytes that are not a well-formed frame of the protocol (header, length, stuffing,
    field ranges), or a value that no frame can carry."""


class ServoStatusError(ProtocolError):
    """A servo answered with an error. Attributes: servo_id, error_number (0-127),
    error_name, alert (the hardware-alert bit: read the servo's hardware error status)."""

    servo_id: int
    error_number: int
    error_name: str
    alert: bool


class CommandCheckError(ProtocolError):
    """A command was refused before it reached a servo: non-finite, outside the servo's
    limits, or faster than the allowed joint speed.

    Attributes (those that apply): reason ("non-finite" | "limit" | "speed" | "range"),
    leg (index), leg_name, joint ("coxa" | "femur" | "tibia"), time_s, value (the offending
    value, in the unit the message names), limit.
    """

    reason: str


def _int_in_range(what: str, value: object, lo: int, hi: int) -> int:
    """`value` as an int in [lo, hi], else `CommandCheckError` (reason "range").

    Integers only (Python or numpy); a float, bool or NaN is refused, because a value that
    is not already a device integer has skipped the calibration layer."""
    if isinstance(value, bool):
        raise CommandCheckError(f"{what}: must be an integer, got a boolean",
                                reason="range", value=value)
    try:
        n = operator.index(value)
    except TypeError:
        raise CommandCheckError(f"{what}: must be an integer, got {type(value).__name__}",
                                reason="range", value=value) from None
    if not lo <= n <= hi:
        raise CommandCheckError(f"{what}: {n} is outside [{lo}, {hi}]",
                                reason="range", value=n, limit=(lo, hi))
    return n


# the submodules import the errors above, so they come last
from . import calibration, dynamixel2, lx16a, maestro, ssc32, witmotion  # noqa: E402

__all__ += ["calibration", "dynamixel2", "lx16a", "maestro", "ssc32", "witmotion"]
