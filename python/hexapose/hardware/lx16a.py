"""Hiwonder / LewanSoul LX-16A serial bus servos.

Frame (Hiwonder "LX-16A Bus Servo Communication Protocol", sections "Command Packet Format"
and "Command List"):

    55 55 | id | length | cmd | params ... | checksum

`length` = number of params + 3 (it counts itself, cmd and checksum); the checksum is
~(id + length + cmd + params) & 0xFF. Ids 0-253, 254 broadcast. Position units: 0-1000 over
0-240 degrees (centre 500). Servo replies use the same frame with the command's number.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import CrcError, FrameError, _int_in_range
from .framing import FrameSplitter

__all__ = [
    "HEADER",
    "BROADCAST_ID",
    "MOVE_TIME_WRITE",
    "MOVE_TIME_READ",
    "MOVE_STOP",
    "ID_READ",
    "TEMP_READ",
    "VIN_READ",
    "POS_READ",
    "LOAD_OR_UNLOAD_WRITE",
    "POSITION_RANGE",
    "UNITS_PER_RAD",
    "MAX_TIME_MS",
    "checksum",
    "frame",
    "move_time_write",
    "pos_read",
    "load_or_unload",
    "Frame",
    "decode_frame",
    "decode_position",
    "FrameParser",
]

HEADER = b"\x55\x55"
BROADCAST_ID = 254
MOVE_TIME_WRITE = 1
MOVE_TIME_READ = 2
MOVE_STOP = 12
ID_READ = 14
TEMP_READ = 26
VIN_READ = 27
POS_READ = 28
LOAD_OR_UNLOAD_WRITE = 31

POSITION_RANGE = (0, 1000)
UNITS_PER_RAD = 1000.0 / math.radians(240.0)  # 0-1000 = 0-240 deg
MAX_TIME_MS = 30000
MAX_PARAMS = 7  # the longest command of the protocol carries 7 params


def checksum(body: bytes) -> int:
    """~(id + length + cmd + params) & 0xFF, `body` = id .. last param."""
    return (~sum(body)) & 0xFF


def frame(servo_id: int, cmd: int, params: bytes = b"") -> bytes:
    """A complete frame. `servo_id` 0-253 or 254 (broadcast)."""
    sid = _int_in_range("lx16a id", servo_id, 0, BROADCAST_ID)
    c = _int_in_range("lx16a command", cmd, 0, 0xFF)
    if len(params) > MAX_PARAMS:
        raise FrameError(f"lx16a frame: {len(params)} params, at most {MAX_PARAMS}")
    body = bytes([sid, len(params) + 3, c]) + bytes(params)
    return HEADER + body + bytes([checksum(body)])


def move_time_write(servo_id: int, position: int, time_ms: int,
                    limits: tuple[int, int] = POSITION_RANGE) -> bytes:
    """SERVO_MOVE_TIME_WRITE (1): go to `position` (0-1000, within `limits`) in `time_ms`
    (0-30000)."""
    lo = _int_in_range("lx16a position limit", limits[0], *POSITION_RANGE)
    hi = _int_in_range("lx16a position limit", limits[1], lo, POSITION_RANGE[1])
    p = _int_in_range(f"lx16a position of id {servo_id}", position, lo, hi)
    t = _int_in_range("lx16a move time (ms)", time_ms, 0, MAX_TIME_MS)
    return frame(servo_id, MOVE_TIME_WRITE, p.to_bytes(2, "little") + t.to_bytes(2, "little"))


def pos_read(servo_id: int) -> bytes:
    """SERVO_POS_READ (28) request; the servo replies with a signed 16-bit position."""
    return frame(servo_id, POS_READ)


def load_or_unload(servo_id: int, load: bool) -> bytes:
    """SERVO_LOAD_OR_UNLOAD_WRITE (31): 1 = torque on, 0 = motor free."""
    return frame(servo_id, LOAD_OR_UNLOAD_WRITE, b"\x01" if load else b"\x00")


@dataclass(frozen=True)
class Frame:
    servo_id: int
    cmd: int
    params: bytes


def decode_frame(data: bytes) -> Frame:
    """Decode one complete frame. Raises `FrameError` or `CrcError`."""
    data = bytes(data)
    if len(data) < 6:
        raise FrameError(f"lx16a frame too short: {len(data)} bytes, at least 6")
    if data[:2] != HEADER:
        raise FrameError(f"lx16a header is {data[:2].hex(' ')}, not 55 55")
    length = data[3]
    if not 3 <= length <= MAX_PARAMS + 3 or len(data) != length + 3:
        raise FrameError(f"lx16a length field {length} does not match a "
                         f"{len(data)}-byte frame")
    expected = checksum(data[2:-1])
    if data[-1] != expected:
        raise CrcError(f"lx16a checksum 0x{data[-1]:02X}, expected 0x{expected:02X}",
                       expected=expected, received=data[-1])
    return Frame(servo_id=data[2], cmd=data[4], params=data[5:-1])


def decode_position(f: Frame) -> int:
    """The position of a SERVO_POS_READ reply (signed: it can go below 0)."""
    if f.cmd != POS_READ or len(f.params) != 2:
        raise FrameError(f"lx16a frame cmd {f.cmd} with {len(f.params)} params is not a "
                         "position reply")
    return int.from_bytes(f.params, "little", signed=True)


class FrameParser(FrameSplitter):
    """Streaming decoder: `feed(chunk)` returns complete, valid frames. Resynchronises on
    55 55 after garbage; a bad checksum (counted in `checksum_errors`) or an impossible
    length (`frame_errors`) drops one byte and searches again."""

    header = HEADER
    min_bytes = 4  # header, id, length

    def frame_length(self, buf: bytearray) -> int:
        length = buf[3]
        return length + 3 if 3 <= length <= MAX_PARAMS + 3 else 0

    def decode(self, frame: bytes) -> Frame:
        return decode_frame(frame)

    def feed(self, chunk: bytes) -> list[Frame]:
        return self.split(chunk)
