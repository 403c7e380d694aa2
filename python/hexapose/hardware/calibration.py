"""Servo calibration: joint angles (rad) <-> device units, and the checks every command passes.

Per joint (docs/conventions.md joint order: legs in robot-file order, coxa, femur, tibia):

    device = centre + direction * units_per_rad * (q - zero_offset)
    q      = zero_offset + (device - centre) / (direction * units_per_rad)

`zero_offset` is the joint angle (rad) at which the servo sits at `centre`; `direction` is +1
or -1 (a mirrored servo); `units_per_rad` is ticks per rad (DYNAMIXEL, LX-16A) or
microseconds per rad (SSC-32; quarter-microseconds for the Maestro). Device values are
integers, rounded to the nearest unit, and must lie within [device_min, device_max].

`JointMapping.check_commands` is the gate in front of the encoders: it refuses a whole
trajectory if any value is non-finite, outside a servo's limits, or faster than the maximum
joint speed, and returns `CheckedCommands`, whose `encode(step)` is the only path from
angles to bytes here. The encoders check their integer ranges again.

The defaults are here too, beside what they configure (the real robot's path and the virtual
robot's both take them from this module): `default_calibration`, the documented XL430 bus of
paper-hexapod.toml's commented example, and `mapping_for`, the robot's mapping or that default.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..robot_file import CalibrationSpec, LegCalibrationSpec, RobotSpec
from . import dynamixel2, lx16a, maestro, ssc32
from .errors import CommandCheckError

__all__ = [
    "JOINT_NAMES",
    "PROTOCOLS",
    "JointCalibration",
    "JointMapping",
    "CheckedCommands",
    "default_calibration",
    "mapping_for",
]

JOINT_NAMES = ("coxa", "femur", "tibia")
PROTOCOLS = ("dynamixel2", "ssc32", "maestro", "lx16a")


@dataclass(frozen=True)
class JointCalibration:
    """One joint's servo."""

    address: int
    """Bus id (DYNAMIXEL, LX-16A) or controller channel (SSC-32, Maestro)."""
    zero_offset: float
    """rad: the joint angle at which the servo is at `centre`."""
    direction: int
    """+1 or -1."""
    units_per_rad: float
    """Device units per rad of joint motion, > 0."""
    centre: float
    """Device units at `zero_offset`."""
    device_min: int
    device_max: int

    def __post_init__(self) -> None:
        if self.direction not in (1, -1):
            raise CommandCheckError(f"joint calibration: direction must be 1 or -1, got "
                                    f"{self.direction!r}", reason="range")
        if not (math.isfinite(self.units_per_rad) and self.units_per_rad > 0):
            raise CommandCheckError(f"joint calibration: units_per_rad must be finite and "
                                    f"> 0, got {self.units_per_rad!r}", reason="range")
        if not (math.isfinite(self.zero_offset) and math.isfinite(self.centre)):
            raise CommandCheckError("joint calibration: zero_offset and centre must be "
                                    "finite", reason="range")
        if not self.device_min < self.device_max:
            raise CommandCheckError(f"joint calibration: device limits [{self.device_min}, "
                                    f"{self.device_max}] must have min < max", reason="range")

    @property
    def angle_limits(self) -> tuple[float, float]:
        """rad, (min, max): the joint angles of the device limits."""
        a = self.zero_offset + (self.device_min - self.centre) / (self.direction * self.units_per_rad)
        b = self.zero_offset + (self.device_max - self.centre) / (self.direction * self.units_per_rad)
        return (min(a, b), max(a, b))


@dataclass(frozen=True, eq=False)
class CheckedCommands:
    """A trajectory that passed `JointMapping.check_commands`: device units, ready to send.

    `device` (N, n_legs, 3) int64, read-only."""

    mapping: "JointMapping"
    device: np.ndarray
    rate_hz: float

    def __len__(self) -> int:
        return self.device.shape[0]

    def encode(self, step: int) -> bytes:
        """The bytes that command all servos to sample `step`, in the mapping's protocol:
        one Sync Write (dynamixel2), one group move with T = the sample period (ssc32), Set
        Target per channel (maestro), SERVO_MOVE_TIME_WRITE per servo (lx16a)."""
        m = self.mapping
        d = self.device[step]
        ids = m.addresses
        period_ms = max(1, round(1000.0 / self.rate_hz))
        flat = [(int(ids[leg, j]), int(d[leg, j])) for leg in range(m.n_legs) for j in range(3)]
        lo, hi = m.device_limits_overall
        if m.protocol == "dynamixel2":
            return dynamixel2.sync_write_goal_position(flat, limits=(lo, hi))
        if m.protocol == "ssc32":
            return ssc32.group_move(flat, time_ms=period_ms, limits_us=(lo, hi))
        if m.protocol == "maestro":
            return b"".join(maestro.set_target(ch, t, limits_qus=(lo, hi)) for ch, t in flat)
        if m.protocol == "lx16a":
            return b"".join(lx16a.move_time_write(i, p, period_ms, limits=(lo, hi))
                            for i, p in flat)
        raise CommandCheckError(f"no encoder for protocol {m.protocol!r}", reason="range")


class JointMapping:
    """Joint angles of a robot (n_legs, 3) <-> device units, for one protocol."""

    def __init__(self, joints: Sequence[Sequence[JointCalibration]],
                 leg_names: Sequence[str] | None = None, protocol: str | None = None,
                 max_speed: float | None = None, return_delay_s: float | None = None) -> None:
        rows = [tuple(leg) for leg in joints]
        if not rows or any(len(r) != 3 for r in rows):
            raise CommandCheckError("joint mapping: needs (n_legs, 3) joint calibrations",
                                    reason="range")
        if protocol is not None and protocol not in PROTOCOLS:
            raise CommandCheckError(f"joint mapping: unknown protocol {protocol!r}",
                                    reason="range")
        self.joints: tuple[tuple[JointCalibration, ...], ...] = tuple(rows)
        self.n_legs = len(rows)
        self.leg_names = (tuple(leg_names) if leg_names is not None
                          else tuple(str(i) for i in range(self.n_legs)))
        if len(self.leg_names) != self.n_legs:
            raise CommandCheckError("joint mapping: one leg name per leg", reason="range")
        self.protocol = protocol
        self.max_speed = max_speed
        self.return_delay_s = return_delay_s
        """s, every servo's Return Delay Time as the robot file sets it ([calibration]
        return_delay_us; DYNAMIXEL); None: the servos' own, the budget taking the factory's"""
        addresses = [j.address for r in rows for j in r]
        if len(set(addresses)) != len(addresses):
            raise CommandCheckError("joint mapping: a bus id / channel is used twice",
                                    reason="range")

        def grid(attr: str, dtype: type) -> np.ndarray:
            a = np.array([[getattr(j, attr) for j in r] for r in rows], dtype=dtype)
            a.setflags(write=False)
            return a

        self.addresses = grid("address", np.int64)
        """(n_legs, 3) bus ids or channels."""
        self._offset = grid("zero_offset", np.float64)
        self.direction = grid("direction", np.float64)
        """(n_legs, 3) 1 or -1: the device's position (and its Present Load) grows with the
        joint angle, or against it."""
        self._scale = grid("units_per_rad", np.float64) * self.direction
        self._centre = grid("centre", np.float64)
        self.device_min = grid("device_min", np.int64)
        """(n_legs, 3) device units."""
        self.device_max = grid("device_max", np.int64)
        """(n_legs, 3) device units."""

    @property
    def device_limits_overall(self) -> tuple[int, int]:
        """The widest device range over all joints (what the encoder re-checks)."""
        return int(self.device_min.min()), int(self.device_max.max())

    @classmethod
    def from_spec(cls, spec: RobotSpec) -> "JointMapping":
        """The mapping of a robot file's [calibration] table."""
        cal: CalibrationSpec | None = spec.calibration
        if cal is None:
            raise CommandCheckError(f"robot {spec.name!r} has no [calibration] table",
                                    reason="range")
        upr = cal.units_per_turn / (2.0 * math.pi)
        lo, hi = cal.device_limits
        joints = [
            [JointCalibration(address=leg.ids[j], zero_offset=leg.zero_offset[j],
                              direction=leg.direction[j], units_per_rad=upr,
                              centre=float(leg.centre[j]), device_min=lo, device_max=hi)
             for j in range(3)]
            for leg in cal.legs
        ]
        return cls(joints, spec.leg_names, cal.protocol, cal.max_speed,
                   None if cal.return_delay_us is None else cal.return_delay_us * 1e-6)

    def _shape(self, a: np.ndarray, what: str, batched: bool) -> None:
        want = ("N",) if batched else ()
        ok = a.ndim == len(want) + 2 and a.shape[-2:] == (self.n_legs, 3)
        if not ok:
            shape = f"({'N, ' if batched else ''}{self.n_legs}, 3)"
            raise CommandCheckError(f"{what} must have shape {shape}, got {a.shape}",
                                    reason="range")

    def _raw_device(self, q: np.ndarray) -> np.ndarray:
        return self._centre + self._scale * (q - self._offset)

    def to_device(self, q: object) -> np.ndarray:
        """(n_legs, 3) rad -> (n_legs, 3) int64 device units; refuses non-finite or
        out-of-limit values (`CommandCheckError`)."""
        q_arr = np.asarray(q, dtype=np.float64)
        self._shape(q_arr, "joint angles", batched=False)
        return self._check(q_arr[None], rate_hz=None, max_speed=None, q_start=None)[0]

    def from_device(self, device: object) -> np.ndarray:
        """(n_legs, 3) (or (N, n_legs, 3)) device units -> joint angles, rad."""
        d = np.asarray(device, dtype=np.float64)
        if d.ndim == 3:
            self._shape(d, "device values", batched=True)
        else:
            self._shape(d, "device values", batched=False)
        return self._offset + (d - self._centre) / self._scale

    def check_commands(self, q_path: object, rate_hz: float,
                       max_speed_rad_s: float | object | None = None,
                       q_start: object = None) -> CheckedCommands:
        """Check a joint trajectory (N, n_legs, 3) rad sampled at `rate_hz` and convert it.

        Refuses (`CommandCheckError` naming leg, joint, time and value) the first sample,
        in time order, that is non-finite, outside its servo's device limits, or moves
        faster than `max_speed_rad_s` (a number, or (3,) per joint, or (n_legs, 3); default
        the mapping's own `max_speed`) from the previous sample, or from `q_start` (the
        robot's present joint angles, (n_legs, 3)) for the first one."""
        if not (isinstance(rate_hz, (int, float)) and math.isfinite(rate_hz) and rate_hz > 0):
            raise CommandCheckError(f"rate_hz must be finite and > 0, got {rate_hz!r}",
                                    reason="range")
        q = np.asarray(q_path, dtype=np.float64)
        self._shape(q, "q_path", batched=True)
        if q.shape[0] == 0:
            raise CommandCheckError("q_path has no samples", reason="range")
        speed = self.max_speed if max_speed_rad_s is None else max_speed_rad_s
        if speed is None:
            raise CommandCheckError("no maximum joint speed: pass max_speed_rad_s or set "
                                    "calibration.max_speed_deg_s", reason="range")
        speed_arr = np.broadcast_to(np.asarray(speed, dtype=np.float64), (self.n_legs, 3))
        if not np.all(np.isfinite(speed_arr) & (speed_arr > 0)):
            raise CommandCheckError("max_speed_rad_s must be finite and > 0", reason="range")
        start = None
        if q_start is not None:
            start = np.asarray(q_start, dtype=np.float64)
            self._shape(start, "q_start", batched=False)
            if not np.all(np.isfinite(start)):
                raise CommandCheckError("q_start must be finite", reason="non-finite")
        device = self._check(q, float(rate_hz), speed_arr, start)
        device.setflags(write=False)
        return CheckedCommands(mapping=self, device=device, rate_hz=float(rate_hz))

    def _check(self, q: np.ndarray, rate_hz: float | None, max_speed: np.ndarray | None,
               q_start: np.ndarray | None) -> np.ndarray:
        n = q.shape[0]
        bad = np.zeros(q.shape, dtype=np.int8)  # 0 ok, 1 non-finite, 2 limit, 3 speed
        finite = np.isfinite(q)
        bad[~finite] = 1
        with np.errstate(invalid="ignore"):
            raw = self._raw_device(np.where(finite, q, 0.0))
            device = np.rint(raw)
            out_of_limits = finite & ((device < self.device_min) | (device > self.device_max))
        bad[(bad == 0) & out_of_limits] = 2
        if rate_hz is not None and max_speed is not None:
            prev = np.concatenate([q_start[None], q[:-1]]) if q_start is not None else None
            step = np.zeros(q.shape)
            if prev is not None:
                step = np.abs(q - prev)
            elif n > 1:
                step[1:] = np.abs(np.diff(q, axis=0))
            with np.errstate(invalid="ignore"):
                too_fast = np.isfinite(step) & (step * rate_hz > max_speed * (1 + 1e-12))
            bad[(bad == 0) & too_fast] = 3
        if bad.any():
            i, leg, j = (int(x) for x in np.argwhere(bad)[0])  # time order, then leg, joint
            self._refuse(int(bad[i, leg, j]), i, leg, j, q, rate_hz, max_speed, q_start)
        return device.astype(np.int64)

    def _refuse(self, kind: int, i: int, leg: int, j: int, q: np.ndarray,
                rate_hz: float | None, max_speed: np.ndarray | None,
                q_start: np.ndarray | None) -> None:
        name = self.leg_names[leg]
        joint = JOINT_NAMES[j]
        t = i / rate_hz if rate_hz else 0.0
        value = float(q[i, leg, j])
        where = f"leg {name} {joint} at t={t:.4f} s (sample {i})"
        fields = dict(leg=leg, leg_name=name, joint=joint, time_s=t, sample=i)
        if kind == 1:
            raise CommandCheckError(f"{where}: joint angle is {value!r}, not finite",
                                    reason="non-finite", value=value, **fields)
        if kind == 2:
            dev = float(self._centre[leg, j] + self._scale[leg, j] * (value - self._offset[leg, j]))
            lo, hi = int(self.device_min[leg, j]), int(self.device_max[leg, j])
            a_lo, a_hi = self.joints[leg][j].angle_limits
            raise CommandCheckError(
                f"{where}: {math.degrees(value):.3f} deg = {dev:.1f} device units is outside "
                f"the servo's limits [{lo}, {hi}] ([{math.degrees(a_lo):.3f}, "
                f"{math.degrees(a_hi):.3f}] deg)",
                reason="limit", value=value, limit=(a_lo, a_hi), **fields)
        assert rate_hz is not None and max_speed is not None
        prev = q[i - 1, leg, j] if i > 0 else q_start[leg, j]  # type: ignore[index]
        speed = abs(value - float(prev)) * rate_hz
        raise CommandCheckError(
            f"{where}: joint speed {math.degrees(speed):.1f} deg/s exceeds the maximum "
            f"{math.degrees(float(max_speed[leg, j])):.1f} deg/s",
            reason="speed", value=speed, limit=float(max_speed[leg, j]), **fields)


# --- the defaults -------------------------------------------------------------------------------


def default_calibration(spec: RobotSpec) -> CalibrationSpec:
    """The documented default mapping: DYNAMIXEL XL430 in position mode (4096 ticks per
    turn, centre 2048 at joint angle 0, limits 0-4095, at most 366 deg/s, the XL430-W250's
    no-load speed at 12 V), ids 3 i + 1,
    3 i + 2, 3 i + 3 for leg i (file order), femur and tibia mirrored on left legs
    (root y > 0), as in paper-hexapod.toml's commented example."""
    legs = []
    for i, leg in enumerate(spec.legs):
        left = float(leg.p_BO[1]) > 0.0
        legs.append(LegCalibrationSpec(ids=(3 * i + 1, 3 * i + 2, 3 * i + 3),
                                       direction=(1, -1, -1) if left else (1, 1, 1),
                                       zero_offset=(0.0, 0.0, 0.0), centre=(2048, 2048, 2048)))
    return CalibrationSpec(protocol="dynamixel2", units_per_turn=4096.0, device_limits=(0, 4095),
                           max_speed=math.radians(366.0), legs=tuple(legs))


def mapping_for(spec: RobotSpec, allow_default: bool) -> tuple[JointMapping, bool]:
    """The robot's joint mapping and whether it is `default_calibration`'s (only when the
    robot file has no [calibration] and `allow_default`)."""
    if spec.calibration is not None:
        return JointMapping.from_spec(spec), False
    if not allow_default:
        return JointMapping.from_spec(spec), False  # raises: no [calibration] table
    from dataclasses import replace

    return JointMapping.from_spec(replace(spec, calibration=default_calibration(spec))), True
