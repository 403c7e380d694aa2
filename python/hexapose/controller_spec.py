"""The robot file's optional [controller] table: the online controller's limits, its
levelling gains (docs/controller.md, "Configuration and defaults") and its sag compensation
([controller.sag]: on or off and the joints' stiffness; "Sag compensation"), read and checked
into a `ControllerSpec` (SI units, the core's names; the ranges are `limits.CONTROLLER_RANGES`,
`limits.LEVELLING_RANGES` and `limits.SERVO_RANGES`' kp)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .limits import CONTROLLER_RANGES, LEVELLING_RANGES, SAG_HANDOVER_RANGE_S, SERVO_RANGES
from .toml_fields import FieldReader, type_name

__all__ = ["ControllerSpec", "parse_controller"]


@dataclass(frozen=True)
class ControllerSpec:
    """The optional [controller] table: the online controller's limits and levelling gains
    that the robot file sets (docs/controller.md, "Configuration and defaults"); a key the
    file does not set keeps the core's default. SI units, the core's names."""

    max_joint_speed: float | None = None
    """rad/s, every joint; None: not set (`Controller` then takes the core's 6 rad/s, or the
    calibration's `max_speed` when that is lower)."""
    limits: tuple[tuple[str, float], ...] = ()
    """The other limits set, (name, value) pairs by the core's name (`Controller(...).limits`): max_linear_accel
    m/s^2, max_angular_accel rad/s^2, max_linear_jerk m/s^3, max_angular_jerk rad/s^3,
    max_height_rate, max_offset_rate m/s, max_attitude_rate rad/s, max_height_accel,
    max_offset_accel m/s^2, max_attitude_accel rad/s^2, min_margin m."""
    levelling: tuple[tuple[str, Any], ...] = ()
    """[controller.levelling] set, (name, value) pairs by the core's name: kp, ki (roll, pitch, yaw), max_integral,
    max_correction rad, max_rate rad/s, heading bool."""
    sag: bool = False
    """[controller.sag] compensate: the controller adds the servos' sag to its joint targets
    when the run does not say (`Controller(sag=None)`, no --sag / --no-sag); off when absent."""
    sag_stiffness: tuple[float, float, float] | None = None
    """[controller.sag] stiffness: N m/rad, the coxa, femur and tibia joints' stiffness the
    feed-forward divides the torques by (identified on the robot); None: the [servo] kp for
    every joint."""
    sag_handover: float = 0.0
    """[controller.sag] handover: s, the time over which the offline feed-forward ramps each
    foot's share of the load at its touchdowns and lift-offs (`Robot.sag_deflections`); 0 (the
    default): at the planned instant."""


# [controller] keys: the core's limit each sets and the factor to SI (deg to rad)
_CONTROLLER_KEYS = {
    "max_joint_speed_deg_s": ("max_joint_speed", math.pi / 180.0, "deg/s"),
    "max_linear_accel": ("max_linear_accel", 1.0, "m/s^2"),
    "max_angular_accel_deg_s2": ("max_angular_accel", math.pi / 180.0, "deg/s^2"),
    "max_linear_jerk": ("max_linear_jerk", 1.0, "m/s^3"),
    "max_angular_jerk_deg_s3": ("max_angular_jerk", math.pi / 180.0, "deg/s^3"),
    "max_height_rate": ("max_height_rate", 1.0, "m/s"),
    "max_offset_rate": ("max_offset_rate", 1.0, "m/s"),
    "max_attitude_rate_deg_s": ("max_attitude_rate", math.pi / 180.0, "deg/s"),
    "max_height_accel": ("max_height_accel", 1.0, "m/s^2"),
    "max_offset_accel": ("max_offset_accel", 1.0, "m/s^2"),
    "max_attitude_accel_deg_s2": ("max_attitude_accel", math.pi / 180.0, "deg/s^2"),
    "min_margin": ("min_margin", 1.0, "m"),
    "max_heading_hold_rate_deg_s": ("max_heading_hold_rate", math.pi / 180.0, "deg/s"),
    "landing_lag_ms": ("landing_lag", 1e-3, "ms"),
    "landing_share": ("landing_share", 1.0, "of the swing"),
    "handover_hold_ms": ("handover_hold", 1e-3, "ms"),
    "contact_load_n": ("contact_load", 1.0, "N"),
}
_LEVELLING_KEYS = {
    "kp": ("kp", 1.0, "rad/rad"),
    "ki": ("ki", 1.0, "1/s"),
    "max_integral_deg": ("max_integral", math.pi / 180.0, "deg"),
    "max_correction_deg": ("max_correction", math.pi / 180.0, "deg"),
    "max_rate_deg_s": ("max_rate", math.pi / 180.0, "deg/s"),
}


def parse_controller(v: FieldReader, t: dict[str, Any], calibration_max_speed: float | None) -> ControllerSpec:
    """The [controller] table `t` (with [controller.levelling]); `calibration_max_speed`:
    rad/s, the [calibration]'s max_speed_deg_s (None when it has none), which the joint speed
    must not exceed."""
    v.keys(t, "controller", optional={*_CONTROLLER_KEYS, "levelling", "sag"})
    limits: dict[str, float] = {}
    for key, (name, to_si, unit) in _CONTROLLER_KEYS.items():
        if key in t:
            limits[name] = v.in_range(t, f"controller.{key}", *CONTROLLER_RANGES[key], unit) * to_si
    speed = limits.pop("max_joint_speed", None)
    if speed is not None and calibration_max_speed is not None and speed > calibration_max_speed * (1 + 1e-12):
        v.fail("controller.max_joint_speed_deg_s",
               f"{math.degrees(speed):g} deg/s is faster than calibration.max_speed_deg_s "
               f"{math.degrees(calibration_max_speed):g} deg/s, which every command to the servos "
               "is checked against: a drive would be stopped by its own controller's motion")
    levelling: dict[str, Any] = {}
    if "levelling" in t:
        lt = v.table(t, "controller.levelling")
        v.keys(lt, "controller.levelling", optional={*_LEVELLING_KEYS, "heading"})
        for key, (name, to_si, unit) in _LEVELLING_KEYS.items():
            if key not in lt:
                continue
            dotted = f"controller.levelling.{key}"
            lo, hi = LEVELLING_RANGES[key]
            if key in ("kp", "ki"):
                gains = v.vector(lt, dotted, 3, unit=unit)
                for j, g in enumerate(gains):
                    if not lo <= g <= hi:
                        v.fail(f"{dotted}[{j}]", f"{float(g)!r} {unit} is outside the plausible range "
                                                 f"{lo:g} to {hi:g} {unit} (hexapose.limits)")
                levelling[name] = tuple(float(g) for g in gains)
            else:
                levelling[name] = v.in_range(lt, dotted, lo, hi, unit) * to_si
        if "heading" in lt:
            heading = lt["heading"]
            if not isinstance(heading, bool):
                v.fail("controller.levelling.heading", f"must be true or false, got {type_name(heading)}")
            levelling["heading"] = heading
    sag, stiffness, handover = _parse_sag(v, v.table(t, "controller.sag")) if "sag" in t else (False, None, 0.0)
    # pairs, not dicts: the spec is frozen, hashable and pickled into worker processes
    return ControllerSpec(max_joint_speed=speed, limits=tuple(limits.items()),
                          levelling=tuple(levelling.items()), sag=sag, sag_stiffness=stiffness,
                          sag_handover=handover)


def _parse_sag(v: FieldReader, t: dict[str, Any]) -> tuple[bool, tuple[float, float, float] | None, float]:
    """[controller.sag]: `compensate` (true or false, default false), `stiffness` (three
    N m/rad, coxa, femur, tibia, each in the [servo] kp's range: a joint that is not stiff
    would be given a feed-forward without bound, which `sag::MAX_DEFLECTION` then cuts) and
    `handover` (s, in `SAG_HANDOVER_RANGE_S`: a ramp longer than a stance would load a foot
    through its whole swing)."""
    v.keys(t, "controller.sag", optional={"compensate", "stiffness", "handover"})
    compensate = t.get("compensate", False)
    if not isinstance(compensate, bool):
        v.fail("controller.sag.compensate", f"must be true or false, got {type_name(compensate)}")
    handover = 0.0
    if "handover" in t:
        lo, hi = SAG_HANDOVER_RANGE_S
        handover = v.in_range(t, "controller.sag.handover", lo, hi, "s")
    if "stiffness" not in t:
        return compensate, None, handover
    lo, hi = SERVO_RANGES["kp"]
    values = v.vector(t, "controller.sag.stiffness", 3, unit="N m/rad")
    for j, k in enumerate(values):
        if not lo <= k <= hi:
            v.fail(f"controller.sag.stiffness[{j}]", f"{float(k)!r} N m/rad is outside the plausible "
                                                    f"range {lo:g} to {hi:g} N m/rad (hexapose.limits)")
    return compensate, (float(values[0]), float(values[1]), float(values[2])), handover
