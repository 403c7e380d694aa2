"""ROBOTIS DYNAMIXEL Protocol 2.0: instruction packets, status packets, a streaming parser.

Packet layout (ROBOTIS e-Manual, "DYNAMIXEL Protocol 2.0", sections Instruction Packet and
Status Packet):

    FF FF FD 00 | id | length (u16 LE) | instruction | parameters ... | CRC (u16 LE)

`length` counts the bytes after it: instruction + parameters (after byte stuffing) + 2 CRC
bytes. The CRC is CRC-16 with polynomial 0x8005 (x^16 + x^15 + x^2 + 1), initial value 0,
no reflection, no final XOR (e-Manual, "CRC" section), over every byte from the header to the
last (stuffed) parameter. Byte stuffing (e-Manual, "Byte Stuffing"): wherever FF FF FD occurs
in the instruction + parameter field, an extra FD follows it, so the header pattern
FF FF FD 00 never appears inside a packet. A status packet is instruction 0x55 whose first
parameter is the error byte: bit 7 the hardware alert, bits 0-6 an error number.

Values are device units: positions in ticks (0-4095 per turn on an XL430 in position mode).
The control-table addresses below are those of the X series (XL430-W250).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from .errors import CommandCheckError, CrcError, FrameError, ServoStatusError, _int_in_range
from .framing import FrameSplitter

__all__ = [
    "ADDR_HARDWARE_ERROR_STATUS",
    "HARDWARE_ERROR_BITS",
    "HEADER",
    "BROADCAST_ID",
    "MAX_ID",
    "PING",
    "READ",
    "WRITE",
    "REG_WRITE",
    "ACTION",
    "FACTORY_RESET",
    "REBOOT",
    "STATUS",
    "SYNC_READ",
    "SYNC_WRITE",
    "ADDR_TORQUE_ENABLE",
    "ADDR_GOAL_POSITION",
    "ADDR_PRESENT_POSITION",
    "ERROR_NAMES",
    "ALERT_BIT",
    "crc16",
    "stuff",
    "unstuff",
    "instruction_packet",
    "ping",
    "read",
    "write",
    "torque_enable",
    "sync_write",
    "sync_write_goal_position",
    "sync_torque_enable",
    "status_packet",
    "Packet",
    "StatusPacket",
    "decode_packet",
    "decode_status",
    "PacketParser",
    "StatusParser",
]

HEADER = b"\xff\xff\xfd\x00"
BROADCAST_ID = 0xFE
MAX_ID = 252  # device ids 0-252; 0xFD and 0xFF are reserved, 0xFE is broadcast

# instructions (e-Manual, Protocol 2.0, "Instruction")
PING = 0x01
READ = 0x02
WRITE = 0x03
REG_WRITE = 0x04
ACTION = 0x05
FACTORY_RESET = 0x06
REBOOT = 0x08
STATUS = 0x55
SYNC_READ = 0x82
SYNC_WRITE = 0x83

# X-series control table (e-Manual, XL430-W250, "Control Table")
ADDR_RETURN_DELAY_TIME = 9  # 1 byte, EEPROM (written with the torque off only)
RETURN_DELAY_UNIT_S = 2e-6
"""s of one unit of Return Delay Time: a servo waits that many 2 us before its status packet
(0 to 254: 0 to 508 us; the factory's 250, 500 us)."""
RETURN_DELAY_MAX = 254
ADDR_DRIVE_MODE = 10  # 1 byte, EEPROM (written with the torque off only)
DRIVE_MODE_TIME_BASED = 0x04
"""Drive Mode's bit 2: the profile is time-based (Profile Velocity the time to reach a goal,
ms; Profile Acceleration the time to accelerate, ms, 0: a rectangular profile, a constant
speed); the servo's own direction (bit 0) is left as it is. From firmware 42 (e-Manual, X
series, Drive Mode)."""
TIME_BASED_PROFILE_FIRMWARE = 42
ADDR_PROFILE_ACCELERATION = 108  # 4 bytes (time-based: ms)
ADDR_PROFILE_VELOCITY = 112  # 4 bytes (time-based: ms; 0: no profile, each goal at once)
ADDR_TORQUE_ENABLE = 64  # 1 byte
ADDR_GOAL_POSITION = 116  # 4 bytes, signed
ADDR_PRESENT_LOAD = 126  # 2 bytes, signed, 0.1 % of the servo's maximum torque, -1000 to 1000
ADDR_PRESENT_VELOCITY = 128  # 4 bytes, signed, 0.229 rev/min
VELOCITY_UNIT_RAD_S = 0.229 * 2.0 * 3.141592653589793 / 60.0
"""rad/s of one unit of Present Velocity (0.229 rev/min)."""
ADDR_PRESENT_POSITION = 132  # 4 bytes, signed
LOAD_FULL_SCALE = 1000
"""Present Load at the servo's maximum torque (its unit is 0.1 %); positive: the torque turns
the horn the way its position counts up (the e-Manual's CCW)."""
HEARTBEAT_READ = (ADDR_PRESENT_LOAD, 10)
"""(address, length): the heartbeat's Sync Read, Present Load, Velocity and Position in one
block of the control table (126-135), so one status packet carries the load and the position."""
ADDR_HARDWARE_ERROR_STATUS = 70  # 1 byte (X series)
HARDWARE_ERROR_BITS = {
    0x01: "input voltage error",
    0x04: "overheating error",
    0x08: "motor encoder error",
    0x10: "electrical shock error",
    0x20: "overload error",
}
"""Bits of Hardware Error Status (X series, address 70)."""

# goal position range of extended position mode; position mode is 0-4095
GOAL_POSITION_RANGE = (-1_048_575, 1_048_575)

# status error numbers, bits 0-6 of the error byte (e-Manual, Protocol 2.0, "Error")
ERROR_NAMES = {
    0x01: "result fail",
    0x02: "instruction error",
    0x03: "crc error",
    0x04: "data range error",
    0x05: "data length error",
    0x06: "data limit error",
    0x07: "access error",
}
ALERT_BIT = 0x80

_MAX_LENGTH_FIELD = 0xFFFF


def _make_crc_table() -> tuple[int, ...]:
    # MSB-first CRC-16 table for polynomial 0x8005: entry i is the CRC of the byte i
    table = []
    for i in range(256):
        crc = i << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _make_crc_table()


def crc16(data: bytes | bytearray | memoryview, crc: int = 0) -> int:
    """CRC-16 of `data` as Protocol 2.0 defines it (polynomial 0x8005, initial 0,
    MSB first); pass a previous result as `crc` to continue over more bytes."""
    table = _CRC_TABLE
    for byte in data:
        crc = ((crc << 8) ^ table[((crc >> 8) ^ byte) & 0xFF]) & 0xFFFF
    return crc


def stuff(field: bytes) -> bytes:
    """Byte-stuff an instruction + parameter field: FF FF FD -> FF FF FD FD."""
    out = bytearray()
    for byte in field:
        out.append(byte)
        if byte == 0xFD and len(out) >= 3 and out[-3] == 0xFF and out[-2] == 0xFF:
            out.append(0xFD)
    return bytes(out)


def unstuff(field: bytes) -> bytes:
    """Undo `stuff`: FF FF FD FD -> FF FF FD. Raises `FrameError` if FF FF FD is followed
    by anything but the stuffing FD (a stuffed field cannot contain that)."""
    out = bytearray()
    i = 0
    n = len(field)
    while i < n:
        byte = field[i]
        out.append(byte)
        i += 1
        if byte == 0xFD and len(out) >= 3 and out[-3] == 0xFF and out[-2] == 0xFF:
            if i >= n or field[i] != 0xFD:
                raise FrameError("byte stuffing: FF FF FD not followed by FD")
            i += 1  # drop the stuffing FD (it cannot start a new match: FD is not FF)
    return bytes(out)


def _check_id(servo_id: object, broadcast: bool) -> int:
    hi = BROADCAST_ID if broadcast else MAX_ID
    n = _int_in_range("dynamixel id", servo_id, 0, hi)
    if n == 0xFD:
        raise CommandCheckError("dynamixel id 0xFD is reserved", reason="range", value=n)
    return n


def instruction_packet(servo_id: int, instruction: int, params: bytes = b"") -> bytes:
    """A complete packet: header, id, length, stuffed instruction + params, CRC.
    `servo_id` 0-252 or 0xFE (broadcast)."""
    sid = _check_id(servo_id, broadcast=True)
    inst = _int_in_range("dynamixel instruction", instruction, 0, 0xFF)
    body = stuff(bytes([inst]) + bytes(params))
    length = len(body) + 2
    if length > _MAX_LENGTH_FIELD:
        raise FrameError(f"dynamixel packet too long: length field {length} > 65535")
    head = HEADER + bytes([sid]) + length.to_bytes(2, "little") + body
    return head + crc16(head).to_bytes(2, "little")


def ping(servo_id: int) -> bytes:
    """Ping instruction (0x01); 0xFE pings every servo on the bus."""
    return instruction_packet(servo_id, PING)


def read(servo_id: int, address: int, length: int) -> bytes:
    """Read instruction (0x02): `length` bytes from control-table `address`."""
    a = _int_in_range("dynamixel address", address, 0, 0xFFFF)
    n = _int_in_range("dynamixel read length", length, 1, 0xFFFF)
    return instruction_packet(servo_id, READ, a.to_bytes(2, "little") + n.to_bytes(2, "little"))


def write(servo_id: int, address: int, data: bytes) -> bytes:
    """Write instruction (0x03): `data` to control-table `address`."""
    a = _int_in_range("dynamixel address", address, 0, 0xFFFF)
    if len(data) == 0:
        raise FrameError("dynamixel write: no data")
    return instruction_packet(servo_id, WRITE, a.to_bytes(2, "little") + bytes(data))


def torque_enable(servo_id: int, on: bool) -> bytes:
    """Write Torque Enable (address 64, 1 byte) of one servo (or 0xFE, all)."""
    return write(servo_id, ADDR_TORQUE_ENABLE, b"\x01" if on else b"\x00")


def sync_write(address: int, data_length: int, items: Iterable[tuple[int, bytes]]) -> bytes:
    """Sync Write (0x83) to the broadcast id: the same `data_length` bytes at `address` of
    several servos, `items` = (id, data) pairs, ids unique."""
    a = _int_in_range("dynamixel address", address, 0, 0xFFFF)
    n = _int_in_range("dynamixel sync write data length", data_length, 1, 0xFFFF)
    params = bytearray(a.to_bytes(2, "little") + n.to_bytes(2, "little"))
    seen: set[int] = set()
    for servo_id, data in items:
        sid = _check_id(servo_id, broadcast=False)
        if sid in seen:
            raise FrameError(f"dynamixel sync write: id {sid} appears twice")
        seen.add(sid)
        if len(data) != n:
            raise FrameError(
                f"dynamixel sync write: id {sid} has {len(data)} data bytes, expected {n}")
        params.append(sid)
        params += data
    if not seen:
        raise FrameError("dynamixel sync write: no servos")
    return instruction_packet(BROADCAST_ID, SYNC_WRITE, bytes(params))


def sync_write_goal_position(positions: Mapping[int, int] | Iterable[tuple[int, int]],
                             limits: tuple[int, int] = (0, 4095)) -> bytes:
    """Sync Write of Goal Position (address 116, 4 bytes) for all servos in one packet.

    `positions`: id -> ticks (or (id, ticks) pairs), each checked again against `limits`
    (default position mode, 0-4095; at most the extended range +-1048575)."""
    lo = _int_in_range("goal position limit", limits[0], *GOAL_POSITION_RANGE)
    hi = _int_in_range("goal position limit", limits[1], lo, GOAL_POSITION_RANGE[1])
    pairs = positions.items() if isinstance(positions, Mapping) else positions
    items = []
    for servo_id, ticks in pairs:
        t = _int_in_range(f"goal position of id {servo_id}", ticks, lo, hi)
        items.append((servo_id, t.to_bytes(4, "little", signed=True)))
    return sync_write(ADDR_GOAL_POSITION, 4, items)


def sync_torque_enable(ids: Iterable[int], on: bool) -> bytes:
    """Sync Write of Torque Enable (address 64) for several servos."""
    value = b"\x01" if on else b"\x00"
    return sync_write(ADDR_TORQUE_ENABLE, 1, [(i, value) for i in ids])


def status_packet(servo_id: int, error: int = 0, params: bytes = b"") -> bytes:
    """A status packet (instruction 0x55) as a servo sends it: for the virtual device and
    tests."""
    e = _int_in_range("dynamixel error byte", error, 0, 0xFF)
    return instruction_packet(_check_id(servo_id, broadcast=False), STATUS,
                              bytes([e]) + bytes(params))


@dataclass(frozen=True)
class Packet:
    """A decoded packet: `params` are unstuffed."""

    servo_id: int
    instruction: int
    params: bytes


@dataclass(frozen=True)
class StatusPacket:
    """A decoded status packet: the error byte and the returned data (`params`)."""

    servo_id: int
    error: int
    """The raw error byte: bit 7 alert, bits 0-6 error number (0 = none)."""
    params: bytes

    @property
    def alert(self) -> bool:
        """Hardware alert: the servo has a hardware error (read Hardware Error Status)."""
        return bool(self.error & ALERT_BIT)

    @property
    def error_number(self) -> int:
        return self.error & 0x7F

    @property
    def error_name(self) -> str:
        n = self.error_number
        if n == 0:
            return "none"
        return ERROR_NAMES.get(n, f"unknown error {n}")

    @property
    def ok(self) -> bool:
        return self.error == 0

    def raise_for_error(self) -> None:
        """Raise `ServoStatusError` if the error byte is not 0."""
        if self.error:
            flags = self.error_name + (" + hardware alert" if self.alert else "")
            raise ServoStatusError(
                f"dynamixel id {self.servo_id}: {flags} (error byte 0x{self.error:02X})",
                servo_id=self.servo_id, error_number=self.error_number,
                error_name=self.error_name, alert=self.alert)

    def u32(self) -> int:
        """The first 4 data bytes as a signed 32-bit value (e.g. Present Position)."""
        if len(self.params) < 4:
            raise FrameError(f"dynamixel id {self.servo_id}: status has {len(self.params)} "
                             "data bytes, 4 needed")
        return int.from_bytes(self.params[:4], "little", signed=True)


def heartbeat_velocity(params: bytes) -> int:
    """Present Velocity (0.229 rev/min) of a status packet's data read from `HEARTBEAT_READ`
    (at its offset 2)."""
    if len(params) < HEARTBEAT_READ[1]:
        raise FrameError(f"a heartbeat status has {len(params)} data bytes, {HEARTBEAT_READ[1]} needed")
    return int.from_bytes(params[2:6], "little", signed=True)


def heartbeat_values(params: bytes) -> tuple[int, int]:
    """(Present Load in 0.1 %, Present Position in ticks) of a status packet's data read from
    `HEARTBEAT_READ` (Present Load at its offset 0, Present Position at 6)."""
    if len(params) < HEARTBEAT_READ[1]:
        raise FrameError(f"a heartbeat status has {len(params)} data bytes, {HEARTBEAT_READ[1]} needed")
    return (int.from_bytes(params[0:2], "little", signed=True),
            int.from_bytes(params[6:10], "little", signed=True))


def decode_packet(frame: bytes) -> Packet:
    """Decode one complete packet (header to CRC). Raises `FrameError` or `CrcError`."""
    frame = bytes(frame)
    if len(frame) < 10:
        raise FrameError(f"dynamixel packet too short: {len(frame)} bytes, at least 10")
    if frame[:4] != HEADER:
        raise FrameError(f"dynamixel packet header is {frame[:4].hex(' ')}, not ff ff fd 00")
    length = int.from_bytes(frame[5:7], "little")
    if length + 7 != len(frame):
        raise FrameError(f"dynamixel length field {length} does not match a "
                         f"{len(frame)}-byte packet")
    expected = crc16(frame[:-2])
    received = int.from_bytes(frame[-2:], "little")
    if expected != received:
        raise CrcError(f"dynamixel CRC 0x{received:04X}, expected 0x{expected:04X}",
                       expected=expected, received=received)
    servo_id = frame[4]
    if servo_id in (0xFD, 0xFF):
        raise FrameError(f"dynamixel id 0x{servo_id:02X} is reserved")
    body = unstuff(frame[7:-2])
    return Packet(servo_id=servo_id, instruction=body[0], params=body[1:])


def _to_status(p: Packet) -> StatusPacket:
    if p.instruction != STATUS:
        raise FrameError(f"dynamixel packet has instruction 0x{p.instruction:02X}, "
                         "not a status packet (0x55)")
    if len(p.params) < 1:
        raise FrameError("dynamixel status packet without an error byte")
    return StatusPacket(servo_id=p.servo_id, error=p.params[0], params=p.params[1:])


def decode_status(frame: bytes) -> StatusPacket:
    """Decode one complete status packet. Does not raise on a servo error: see
    `StatusPacket.raise_for_error`."""
    return _to_status(decode_packet(frame))


class PacketParser(FrameSplitter):
    """Streaming decoder: `feed(chunk)` takes any bytes and returns the complete, valid
    packets found so far.

    After garbage it resynchronises on the header; a packet with a bad CRC is counted in
    `crc_errors` and the search restarts one byte after its header, so a real packet hidden
    behind a corrupted length is still found. Lengths above `max_length` are rejected at
    once (counted in `frame_errors`), which bounds the buffer to about `max_length` bytes.
    """

    header = HEADER
    min_bytes = 7  # header, id, length

    def __init__(self, max_length: int = 1024) -> None:
        if max_length < 3:
            raise ValueError("max_length must be at least 3")
        super().__init__()
        self.max_length = max_length

    @property
    def packets(self) -> int:
        return self.frames

    @property
    def crc_errors(self) -> int:
        return self.checksum_errors

    def frame_length(self, buf: bytearray) -> int:
        length = int.from_bytes(buf[5:7], "little")
        # an id of 0xFD or 0xFF is a stuffed or repeated header, not a packet
        if length < 3 or length > self.max_length or buf[4] in (0xFD, 0xFF):
            return 0
        return 7 + length

    def decode(self, frame: bytes) -> Packet:
        return decode_packet(frame)

    def feed(self, chunk: bytes) -> list[Packet]:
        return self.split(chunk)


class StatusParser(PacketParser):
    """`PacketParser` that returns `StatusPacket`s only. Instruction packets (for example
    our own, echoed by a half-duplex adapter) are skipped and counted in `skipped`."""

    def __init__(self, max_length: int = 1024) -> None:
        super().__init__(max_length)
        self.skipped = 0

    def feed(self, chunk: bytes) -> list[StatusPacket]:  # type: ignore[override]
        return super().feed(chunk)  # type: ignore[return-value]

    def accept(self, packet: Packet, out: list) -> None:
        try:
            out.append(_to_status(packet))
        except FrameError:
            self.skipped += 1
