"""WitMotion WT901 / JY901 attitude sensor: 11-byte serial frames, attitude in our conventions.

Frame (WitMotion "WT901 Datasheet", section 5.1 "Output Data Format", 5.1.4 "Angle Output"):

    55 | type | four int16 LE | checksum = (sum of the 10 previous bytes) & 0xFF

    0x51 acceleration  ax ay az (/32768 * 16 g), temperature (/100 degC)
    0x52 angular rate  wx wy wz (/32768 * 2000 deg/s), voltage or temperature
    0x53 angle         roll pitch yaw (/32768 * 180 deg), version (older JY901: temperature)
    0x50 time, 0x54 magnetic field, 0x59 quaternion, ... the same size; we skip them.

Angle convention (same section, note 1): "Euler angle represents the rotation order of the
coordinate system when the attitude is defined as Z-Y-X, that is, first turn around the
Z-axis, then turn around the Y-axis, and then turn around the X-axis", roll about X, pitch
about Y, yaw about Z, in a z-up (east-north-up) world. That is
R_W_S = Rz(yaw) Ry(pitch) Rx(roll) of the sensor frame S, our "ypr" convention with the
angles (yaw, pitch, roll). The sensor's yaw zero is its own (magnetic north, or power-up
without the magnetometer), so `AttitudeConverter.tare` can make the current heading 0.

Conversion to the body (paper convention): R_WB = R_W_S R_SB, with R_SB the mounting (the
body axes in the sensor frame; identity when the sensor's X, Y, Z are the body's forward,
left, up), then `Pose(p, R_WB).euler("paper")` = (heading, roll, pitch).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..pose import Pose
from .errors import CrcError, FrameError
from .framing import FrameSplitter

__all__ = [
    "FRAME_LENGTH",
    "HEADER",
    "TIME",
    "ACCELERATION",
    "ANGULAR_RATE",
    "ANGLE",
    "MAGNETIC",
    "QUATERNION",
    "KNOWN_TYPES",
    "ANGLE_SCALE_RAD",
    "frame",
    "angle_frame",
    "RawFrame",
    "AngleSample",
    "decode_frame",
    "decode_angle",
    "FrameParser",
    "AttitudeConverter",
]

FRAME_LENGTH = 11
HEADER = 0x55
TIME = 0x50
ACCELERATION = 0x51
ANGULAR_RATE = 0x52
ANGLE = 0x53
MAGNETIC = 0x54
QUATERNION = 0x59
KNOWN_TYPES = frozenset(range(0x50, 0x5B))  # 0x50 time .. 0x5A satellite accuracy

ANGLE_SCALE_RAD = math.pi / 32768.0  # one count = 180/32768 deg


def _checksum(first10: bytes) -> int:
    return sum(first10) & 0xFF


def frame(frame_type: int, values: tuple[int, int, int, int]) -> bytes:
    """An 11-byte frame of `frame_type` carrying four int16 values."""
    if frame_type not in KNOWN_TYPES:
        raise FrameError(f"witmotion frame type 0x{frame_type:02X} is not one of 0x50-0x5A")
    if len(values) != 4:
        raise FrameError(f"witmotion frame carries 4 values, got {len(values)}")
    out = bytearray([HEADER, frame_type])
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not -32768 <= v <= 32767:
            raise FrameError(f"witmotion value {v!r} is not an int16")
        out += int(v).to_bytes(2, "little", signed=True)
    out.append(_checksum(out))
    return bytes(out)


def _angle_counts(angle_rad: float, what: str) -> int:
    if not math.isfinite(angle_rad):
        raise FrameError(f"witmotion {what}: cannot encode {angle_rad!r}")
    counts = round(angle_rad / ANGLE_SCALE_RAD)
    return (counts + 32768) % 65536 - 32768  # +180 deg is -180 deg


def angle_frame(roll: float, pitch: float, yaw: float, version: int = 0) -> bytes:
    """An angle frame (0x53) of the sensor's own roll, pitch, yaw (rad, wrapped to
    [-pi, pi)); resolution 180/32768 deg."""
    return frame(ANGLE, (_angle_counts(roll, "roll"), _angle_counts(pitch, "pitch"),
                         _angle_counts(yaw, "yaw"), version))


@dataclass(frozen=True)
class RawFrame:
    """A checked frame: its type and four int16 values."""

    frame_type: int
    values: tuple[int, int, int, int]


@dataclass(frozen=True)
class AngleSample:
    """The sensor's own Euler angles, rad (Z-Y-X: R_W_S = Rz(yaw) Ry(pitch) Rx(roll))."""

    roll: float
    pitch: float
    yaw: float
    version: int
    """The frame's last int16: firmware version (WT901) or temperature x100 (JY901)."""


def decode_frame(data: bytes) -> RawFrame:
    """Decode one 11-byte frame. Raises `FrameError` (`CrcError` on a bad checksum)."""
    data = bytes(data)
    if len(data) != FRAME_LENGTH:
        raise FrameError(f"witmotion frame has {len(data)} bytes, expected 11")
    if data[0] != HEADER or data[1] not in KNOWN_TYPES:
        raise FrameError(f"witmotion frame starts {data[:2].hex(' ')}, not 55 50..5a")
    expected = _checksum(data[:10])
    if data[10] != expected:
        raise CrcError(f"witmotion checksum 0x{data[10]:02X}, expected 0x{expected:02X}",
                       expected=expected, received=data[10])
    values = tuple(int.from_bytes(data[2 + 2 * k:4 + 2 * k], "little", signed=True)
                   for k in range(4))
    return RawFrame(frame_type=data[1], values=values)  # type: ignore[arg-type]


def decode_angle(f: RawFrame) -> AngleSample:
    if f.frame_type != ANGLE:
        raise FrameError(f"witmotion frame type 0x{f.frame_type:02X} is not an angle frame")
    r, p, y, v = f.values
    return AngleSample(roll=r * ANGLE_SCALE_RAD, pitch=p * ANGLE_SCALE_RAD,
                       yaw=y * ANGLE_SCALE_RAD, version=v)


class FrameParser(FrameSplitter):
    """Streaming decoder: `feed(chunk)` returns the angle samples completed so far
    (`feed_frames` returns every checked frame).

    Byte-by-byte resynchronisation: a frame must start 55 <known type>; otherwise (counted in
    `frame_errors`), or when its checksum fails (counted in `checksum_errors`), one byte is
    dropped and the search goes on. Frames of other types are counted in `other_frames` (a
    Counter by type).

    A frame of another type than the angle is taken only once the next frame's header follows
    it (`confirmed_by_next`; else a `frame_errors` and one byte dropped): a stray 55 byte before
    a frame makes a frame of type 55 of it and that frame's own bytes, and the 8-bit checksum
    passes 1 time in 256 (an angle frame numbered 3 after a zero sample always: the frame was
    lost). The angle frames, which the parser returns, are taken at once (waiting for the next
    frame would add its 10 ms to every reading); a false one needs two stray bytes, 55 53, and
    the checksum's chance."""

    header = bytes([HEADER])
    min_bytes = 2  # header, type

    def __init__(self) -> None:
        super().__init__()
        self.other_frames: Counter[int] = Counter()

    def frame_length(self, buf: bytearray) -> int:
        return FRAME_LENGTH if buf[1] in KNOWN_TYPES else 0

    def decode(self, frame: bytes) -> RawFrame:
        return decode_frame(frame)

    def confirmed_by_next(self, buf: bytearray) -> bool:
        return buf[1] != ANGLE

    def feed_frames(self, chunk: bytes) -> list[RawFrame]:
        return self.split(chunk)

    def feed(self, chunk: bytes) -> list[AngleSample]:
        samples = []
        for f in self.feed_frames(chunk):
            if f.frame_type == ANGLE:
                samples.append(decode_angle(f))
            else:
                self.other_frames[f.frame_type] += 1
        return samples


class AttitudeConverter:
    """The sensor's angles -> the body's attitude.

    `R_SB` (3, 3): the mounting, the body axes B in the sensor frame S (identity when the
    sensor's X, Y, Z point forward, left, up of the body). `tare` sets a heading reference.
    """

    def __init__(self, R_SB: object = None) -> None:
        self.R_SB = Pose(np.zeros(3), R_SB).rotation  # validates a rotation matrix
        self._R_WW0 = np.eye(3)

    @classmethod
    def from_mount_euler(cls, angles: object, convention: str = "ypr",
                         degrees: bool = False) -> "AttitudeConverter":
        """Mounting given as Euler angles of R_SB."""
        return cls(Pose.from_euler(np.zeros(3), angles, convention=convention,  # type: ignore[arg-type]
                                   degrees=degrees).rotation)

    def R_WB(self, sample: AngleSample) -> np.ndarray:
        """(3, 3) body rotation in the world: R_W_S R_SB (after the tare, if any)."""
        R_WS = Pose.from_euler(np.zeros(3), [sample.yaw, sample.pitch, sample.roll],
                               convention="ypr").rotation
        return self._R_WW0 @ R_WS @ self.R_SB

    def paper(self, sample: AngleSample) -> np.ndarray:
        """(3,) rad: (heading, roll, pitch) in the paper's convention."""
        return Pose(np.zeros(3), self.R_WB(sample)).euler("paper")

    def tare(self, sample: AngleSample) -> None:
        """Make this sample's heading 0 (the world frame turns about z); roll and pitch
        are unchanged."""
        self._R_WW0 = np.eye(3)
        heading = self.paper(sample)[0]
        self._R_WW0 = Pose.from_euler(np.zeros(3), [-heading, 0.0, 0.0],
                                      convention="ypr").rotation
