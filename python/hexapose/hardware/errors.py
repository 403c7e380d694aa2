"""The hardware protocols' errors: `ProtocolError` (a `HexaposeError`) and its subclasses.

Their own module, below every codec that raises them, so that the package's `__init__` (which
re-exports them with the codecs) is imported by none of its submodules. A parser fed arbitrary
bytes never raises anything but these, and never loops without consuming input.
"""

from __future__ import annotations

import operator

from ..errors import HexaposeError

__all__ = ["ProtocolError", "CrcError", "FrameError", "ServoStatusError", "CommandCheckError"]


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
