"""Pololu Maestro servo controller: compact (and Pololu) serial protocol.

Pololu "Maestro Servo Controller User's Guide", section 5.e "Serial Servo Commands":

    Set Target            0x84, channel, target low 7 bits, target high 7 bits
    Set Multiple Targets  0x9F, count, first channel, (low 7 bits, high 7 bits) per target
                          (Mini Maestro 12, 18 and 24 only)
    Get Position          0x90, channel  ->  reply: position low byte, high byte (8-bit bytes)

Targets are in quarter-microseconds (1500 us = 6000), 14 bits; 0 means "stop pulses".
The Pololu protocol (for daisy-chained devices) is 0xAA, device number, then the same
command with its most significant bit cleared (section 5.c, "Serial Protocols").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .errors import FrameError, _int_in_range

__all__ = [
    "SET_TARGET",
    "SET_MULTIPLE_TARGETS",
    "GET_POSITION",
    "POLOLU_START",
    "N_CHANNELS",
    "TARGET_RANGE_QUS",
    "set_target",
    "set_multiple_targets",
    "get_position",
    "pololu",
    "decode_position_reply",
    "SetTarget",
    "CommandParser",
]

SET_TARGET = 0x84
SET_MULTIPLE_TARGETS = 0x9F
GET_POSITION = 0x90
POLOLU_START = 0xAA
N_CHANNELS = 24  # the Mini Maestro 24; smaller models ignore the channels they lack
# pulse range a Maestro can be configured for, 64-4080 us (its Channel Settings limits)
TARGET_RANGE_QUS = (256, 16320)


def _target_bytes(what: str, target_qus: int, limits: tuple[int, int]) -> bytes:
    t = _int_in_range(what, target_qus, limits[0], limits[1])
    return bytes([t & 0x7F, (t >> 7) & 0x7F])


def _limits(limits_qus: tuple[int, int]) -> tuple[int, int]:
    lo = _int_in_range("maestro target limit (quarter-us)", limits_qus[0], *TARGET_RANGE_QUS)
    hi = _int_in_range("maestro target limit (quarter-us)", limits_qus[1], lo,
                       TARGET_RANGE_QUS[1])
    return lo, hi


def set_target(channel: int, target_qus: int,
               limits_qus: tuple[int, int] = (2000, 10000)) -> bytes:
    """Set Target of one channel; `target_qus` in quarter-microseconds, checked against
    `limits_qus` (default 500-2500 us)."""
    ch = _int_in_range("maestro channel", channel, 0, N_CHANNELS - 1)
    return bytes([SET_TARGET, ch]) + _target_bytes(
        f"maestro target of channel {ch} (quarter-us)", target_qus, _limits(limits_qus))


def set_multiple_targets(first_channel: int, targets_qus: Sequence[int],
                         limits_qus: tuple[int, int] = (2000, 10000)) -> bytes:
    """Set Multiple Targets of consecutive channels from `first_channel`."""
    ch0 = _int_in_range("maestro first channel", first_channel, 0, N_CHANNELS - 1)
    n = len(targets_qus)
    if n == 0:
        raise FrameError("maestro set multiple targets: no targets")
    if ch0 + n > N_CHANNELS:
        raise FrameError(f"maestro set multiple targets: channels {ch0}-{ch0 + n - 1} "
                         f"exceed {N_CHANNELS}")
    lim = _limits(limits_qus)
    out = bytearray([SET_MULTIPLE_TARGETS, n, ch0])
    for k, t in enumerate(targets_qus):
        out += _target_bytes(f"maestro target of channel {ch0 + k} (quarter-us)", t, lim)
    return bytes(out)


def get_position(channel: int) -> bytes:
    """Get Position request of one channel."""
    return bytes([GET_POSITION, _int_in_range("maestro channel", channel, 0, N_CHANNELS - 1)])


def decode_position_reply(reply: bytes) -> int:
    """The 2-byte reply to Get Position: the position in quarter-microseconds."""
    if len(reply) != 2:
        raise FrameError(f"maestro position reply has {len(reply)} bytes, expected 2")
    return reply[0] | (reply[1] << 8)


def pololu(device_number: int, compact_command: bytes) -> bytes:
    """Wrap a compact-protocol command for the Pololu protocol: 0xAA, device, command & 0x7F,
    data bytes."""
    dev = _int_in_range("maestro device number", device_number, 0, 127)
    if len(compact_command) < 1 or not compact_command[0] & 0x80:
        raise FrameError("maestro: not a compact-protocol command")
    return bytes([POLOLU_START, dev, compact_command[0] & 0x7F]) + bytes(compact_command[1:])


@dataclass(frozen=True)
class SetTarget:
    """A decoded target: channel and quarter-microseconds."""

    channel: int
    target_qus: int


class CommandParser:
    """Streaming decoder of compact-protocol Set Target / Set Multiple Targets (for the
    virtual controller and tests). `feed(chunk)` returns the targets completed so far.

    Command bytes have the top bit set and data bytes do not, so the parser resynchronises
    on any command byte: a command cut short by one is counted in `bad_commands`, data bytes
    outside a command and unknown commands are counted in `discarded_bytes`."""

    def __init__(self) -> None:
        self._cmd: bytearray | None = None
        self.bad_commands = 0
        self.discarded_bytes = 0
        self.commands = 0

    def feed(self, chunk: bytes) -> list[SetTarget]:
        out: list[SetTarget] = []
        for byte in bytes(chunk):
            if byte & 0x80:
                if self._cmd is not None:
                    self.bad_commands += 1
                if byte in (SET_TARGET, SET_MULTIPLE_TARGETS):
                    self._cmd = bytearray([byte])
                else:
                    self._cmd = None
                    self.discarded_bytes += 1
                continue
            if self._cmd is None:
                self.discarded_bytes += 1
                continue
            self._cmd.append(byte)
            self._step(out)
        return out

    def _step(self, out: list[SetTarget]) -> None:
        cmd = self._cmd
        assert cmd is not None
        if cmd[0] == SET_TARGET:
            if len(cmd) == 2 and cmd[1] >= N_CHANNELS:
                self._bad()
            elif len(cmd) == 4:
                out.append(SetTarget(cmd[1], cmd[2] | (cmd[3] << 7)))
                self.commands += 1
                self._cmd = None
            return
        # Set Multiple Targets: 0x9F, count, first channel, 2 bytes per target
        if len(cmd) == 2 and not 1 <= cmd[1] <= N_CHANNELS:
            self._bad()
        elif len(cmd) == 3 and cmd[2] + cmd[1] > N_CHANNELS:
            self._bad()
        elif len(cmd) >= 3 and len(cmd) == 3 + 2 * cmd[1]:
            n, ch0 = cmd[1], cmd[2]
            for k in range(n):
                lo, hi = cmd[3 + 2 * k], cmd[4 + 2 * k]
                out.append(SetTarget(ch0 + k, lo | (hi << 7)))
            self.commands += 1
            self._cmd = None

    def _bad(self) -> None:
        self.bad_commands += 1
        self._cmd = None
