"""Robot files: the packaged robots, the paper's numbers, and every validation error."""

from __future__ import annotations

import dataclasses
import math
import pathlib
import re
from collections.abc import Callable

import numpy as np
import pytest

from hexapose.robot_file import (
    DEFAULT_SERVO,
    RobotFileError,
    RobotSpec,
    load_robot_file,
    parse_robot_toml,
)
from hexapose.robots import DEFAULT_ROBOT, packaged_robot_names, packaged_robot_path

# a small valid robot that every mutation below starts from
GOOD = """\
schema = 1
name = "two-leg"
description = "test robot"

[foot]
shape = "sphere"
radius = 0.01

[masses]
body = 1.0
coxa = 0.02
femur = 0.04
tibia = 0.04
foot = 0.01

[stance]
body_position = [0.0, 0.0, 0.2]
body_attitude_deg = [4.0, -2.0, 3.0]
attitude_convention = "ypr"

[stance.footholds]
A = [0.1, -0.2, 0.0]
B = [0.1, 0.24, 0.0]

[servo]
kp = 100.0
max_torque = 2.5

[[legs]]
name = "A"
root_position = [0.1, -0.05, 0.01]
mount_yaw_deg = -90.0
coxa_length = 0.03
femur_length = 0.10
tibia_length = 0.20
knee = "up"
coxa_limits_deg = [-45.0, 45.0]
femur_limits_deg = [-80.0, 85.0]
tibia_limits_deg = [-160.0, 0.0]

[[legs]]
name = "B"
root_position = [0.1, 0.05, 0.01]
mount_yaw_deg = 90.0
coxa_length = 0.0
femur_length = 0.11
tibia_length = 0.20
knee = "down"
coxa_limits_deg = [-30.0, 30.0]
femur_limits_deg = [-100.0, 75.0]
tibia_limits_deg = [0.0, 150.0]
"""

# the second [[legs]] table starts here; used to target leg B's keys
_LEG_B = GOOD.index('name = "B"')


def replace_once(old: str, new: str, start: int = 0) -> Callable[[str], str]:
    """A mutation replacing the one occurrence of `old` (at or after `start`)."""

    def mutate(text: str) -> str:
        head, tail = text[:start], text[start:]
        assert tail.count(old) == 1, f"mutation target {old!r} is not unique"
        return head + tail.replace(old, new)

    return mutate


def nine_legs(text: str) -> str:
    leg_b = text[text.index("[[legs]]", _LEG_B - 20):]
    extra = "".join("\n" + leg_b.replace('"B"', f'"X{i}"') for i in range(7))
    footholds = "".join(f"X{i} = [0.0, 0.3, 0.0]\n" for i in range(7))
    text = text.replace("B = [0.1, 0.24, 0.0]\n", "B = [0.1, 0.24, 0.0]\n" + footholds)
    return text + extra


def no_legs(text: str) -> str:
    head = text[: text.index("[[legs]]")]
    head = head.replace("A = [0.1, -0.2, 0.0]\nB = [0.1, 0.24, 0.0]\n", "")
    return head.replace("schema = 1\n", "schema = 1\nlegs = []\n")


def legs_as_table(text: str) -> str:
    before, leg_a, _leg_b = text.split("[[legs]]")
    return before + "[legs]" + leg_a


# a [calibration] table for GOOD's legs, its numbers to fill in
CALIBRATION = """
[calibration]
protocol = "dynamixel2"
units_per_turn = {units}
centre = 2048
device_limits = [0, 4095]
max_speed_deg_s = {speed}
[calibration.legs.A]
ids = [1, 2, 3]
zero_offset_deg = [{offset}, 0.0, 0.0]
[calibration.legs.B]
ids = [4, 5, 6]

"""

# (id, mutation of GOOD, dotted key the message must name, problem it must say)
BAD_FILES = [
    ("unknown top-level key", replace_once('name = "two-leg"', 'name = "two-leg"\ncolour = "red"'),
     "colour", "unknown key"),
    ("unknown key in a leg", replace_once('knee = "down"', 'knee = "down"\nknee_angle = 3', _LEG_B),
     "legs[1].knee_angle", "unknown key"),
    ("unknown key in foot", replace_once("radius = 0.01", 'radius = 0.01\nmaterial = "steel"'),
     "foot.material", "unknown key"),
    ("unknown key in masses", replace_once("foot = 0.01", "foot = 0.01\nbattery = 0.3"),
     "masses.battery", "unknown key"),
    ("unknown key in stance", replace_once('attitude_convention = "ypr"',
                                           'attitude_convention = "ypr"\nheight = 0.2'),
     "stance.height", "unknown key"),
    ("unknown key in servo", replace_once("kp = 100.0", "kp = 100.0\ngain = 3.0"),
     "servo.gain", "unknown key"),
    ("missing leg length", replace_once("femur_length = 0.10\n", ""),
     "legs[0].femur_length", "missing key"),
    ("missing name", replace_once('name = "two-leg"\n', ""), "name", "missing key"),
    ("missing mass", replace_once("foot = 0.01\n", ""), "masses.foot", "missing key"),
    ("missing foot table", replace_once('[foot]\nshape = "sphere"\nradius = 0.01\n', ""),
     "foot", "missing key"),
    ("missing radius of a sphere", replace_once("radius = 0.01\n", ""),
     "foot.radius", "missing key"),
    ("missing attitude convention", replace_once('attitude_convention = "ypr"\n', ""),
     "stance.attitude_convention", "missing key"),
    ("length given as a string", replace_once("femur_length = 0.10", 'femur_length = "0.10"'),
     "legs[0].femur_length", "must be a number, got a string"),
    ("bool is not a number", replace_once("tibia_length = 0.20", "tibia_length = true", _LEG_B),
     "legs[1].tibia_length", "must be a number, got a boolean"),
    ("bool is not a number in an array",
     replace_once("root_position = [0.1, -0.05, 0.01]", "root_position = [0.1, false, 0.01]"),
     "legs[0].root_position[1]", "must be a number, got a boolean"),
    ("position of the wrong length",
     replace_once("root_position = [0.1, -0.05, 0.01]", "root_position = [0.1, -0.05]"),
     "legs[0].root_position", "must be an array of 3 numbers, got 2"),
    ("position not an array",
     replace_once("body_position = [0.0, 0.0, 0.2]", "body_position = 0.2"),
     "stance.body_position", "must be an array of 3 numbers, got a float"),
    ("limits of the wrong length",
     replace_once("coxa_limits_deg = [-45.0, 45.0]", "coxa_limits_deg = [-45.0, 0.0, 45.0]"),
     "legs[0].coxa_limits_deg", "must be an array of 2 numbers, got 3"),
    ("foothold of the wrong length", replace_once("A = [0.1, -0.2, 0.0]", "A = [0.1, -0.2]"),
     "stance.footholds.A", "must be an array of 3 numbers, got 2"),
    ("schema not an integer", replace_once("schema = 1", "schema = 1.0"),
     "schema", "must be an integer"),
    ("unsupported schema", replace_once("schema = 1", "schema = 2"),
     "schema", "unsupported schema version 2"),
    ("robot name not a string", replace_once('name = "two-leg"', "name = 7"),
     "name", "must be a string, got an integer"),
    ("leg name not a string", replace_once('name = "A"', "name = 1"),
     "legs[0].name", "must be a string, got an integer"),
    ("leg name with a space", replace_once('name = "A"', 'name = "A leg"'),
     "legs[0].name", "must be 1 to 32 characters"),
    ("zero femur", replace_once("femur_length = 0.10", "femur_length = 0.0"),
     "legs[0].femur_length", "outside the plausible range"),
    ("negative tibia", replace_once("tibia_length = 0.20", "tibia_length = -0.2", _LEG_B),
     "legs[1].tibia_length", "outside the plausible range"),
    ("negative coxa", replace_once("coxa_length = 0.03", "coxa_length = -0.01"),
     "legs[0].coxa_length", "outside the plausible range"),
    ("zero body mass", replace_once("body = 1.0", "body = 0"), "masses.body", "outside the plausible range"),
    ("negative servo gain", replace_once("kp = 100.0", "kp = -1.0"), "servo.kp", "outside the plausible range"),
    ("foot radius equal to the tibia", replace_once("radius = 0.01", "radius = 0.2"),
     "legs[0].tibia_length", "must exceed the foot radius"),
    ("foot radius beyond the tibia", replace_once("radius = 0.01", "radius = 0.5"),
     "legs[0].tibia_length", "must exceed the foot radius"),
    ("inverted limits", replace_once("femur_limits_deg = [-100.0, 75.0]",
                                     "femur_limits_deg = [75.0, -100.0]", _LEG_B),
     "legs[1].femur_limits_deg", "min < max"),
    ("equal limits", replace_once("coxa_limits_deg = [-45.0, 45.0]", "coxa_limits_deg = [10, 10]"),
     "legs[0].coxa_limits_deg", "min < max"),
    ("infinite length", replace_once("femur_length = 0.10", "femur_length = inf"),
     "legs[0].femur_length", "must be finite"),
    ("nan in a position", replace_once("body_position = [0.0, 0.0, 0.2]",
                                       "body_position = [nan, 0.0, 0.2]"),
     "stance.body_position[0]", "must be finite"),
    ("nan in limits", replace_once("tibia_limits_deg = [-160.0, 0.0]",
                                   "tibia_limits_deg = [-160.0, nan]"),
     "legs[0].tibia_limits_deg[1]", "must be finite"),
    ("infinite mount yaw", replace_once("mount_yaw_deg = -90.0", "mount_yaw_deg = -inf"),
     "legs[0].mount_yaw_deg", "must be finite"),
    ("duplicate leg names", replace_once('name = "B"', 'name = "A"', _LEG_B - 10),
     "legs[1].name", "duplicate leg name 'A'"),
    ("foothold missing for a leg", replace_once("B = [0.1, 0.24, 0.0]\n", ""),
     "stance.footholds.B", "missing key"),
    ("foothold for an unknown leg", replace_once("B = [0.1, 0.24, 0.0]",
                                                 "B = [0.1, 0.24, 0.0]\nC = [0.0, 0.0, 0.0]"),
     "stance.footholds.C", "names no leg"),
    ("unknown foot shape", replace_once('shape = "sphere"', 'shape = "cube"'),
     "foot.shape", "unknown value 'cube'"),
    ("point foot with a radius", replace_once('shape = "sphere"', 'shape = "point"'),
     "foot.radius", "must be absent or 0 for a point foot"),
    ("knee neither up nor down", replace_once('knee = "up"', 'knee = "sideways"'),
     "legs[0].knee", "unknown value 'sideways'"),
    ("unknown attitude convention", replace_once('"ypr"', '"rpy"'),
     "stance.attitude_convention", "unknown value 'rpy'"),
    ("more than 8 legs", nine_legs, "legs", "at most 8 legs"),
    ("no legs", no_legs, "legs", "at least 1 leg"),
    ("legs as a table", legs_as_table, "legs", "must be an array of tables"),
    # plausible ranges (hexapose.limits): unit mistakes and typos, refused at load
    ("a length that overflows the exports", replace_once("tibia_length = 0.20", "tibia_length = 1e308", _LEG_B),
     "legs[1].tibia_length", "1e+308 m is outside the plausible range 0.001 to 10 m"),
    ("a femur of a micrometre", replace_once("femur_length = 0.10", "femur_length = 1e-6"),
     "legs[0].femur_length", "outside the plausible range 0.001 to 10 m"),
    ("a coxa of a micrometre (only 0 is allowed below 1 mm)",
     replace_once("coxa_length = 0.03", "coxa_length = 1e-6"),
     "legs[0].coxa_length", "0.001 to 10 m or 0"),
    ("a foot radius of a micrometre", replace_once("radius = 0.01", "radius = 1e-6"),
     "foot.radius", "outside the plausible range 0.001 to 10 m"),
    ("a root joint a kilometre away", replace_once("root_position = [0.1, -0.05, 0.01]",
                                                   "root_position = [1000.0, -0.05, 0.01]"),
     "legs[0].root_position[0]", "outside the plausible range -10 to 10 m"),
    ("a tibia of 1e308 kg", replace_once("tibia = 0.04", "tibia = 1e308"),
     "masses.tibia", "outside the plausible range 0.001 to 1000 kg"),
    ("a body of 1e-300 kg", replace_once("body = 1.0", "body = 1e-300"),
     "masses.body", "outside the plausible range 0.001 to 1000 kg"),
    ("a negative foot mass", replace_once("foot = 0.01", "foot = -0.01"),
     "masses.foot", "outside the plausible range"),
    ("parts within range but over a tonne in all", replace_once("body = 1.0", "body = 999.95"),
     "masses", "weighs 1000.17 kg in all"),
    ("a servo gain of 1e300", replace_once("kp = 100.0", "kp = 1e300"),
     "servo.kp", "outside the plausible range 0.001 to 1e+06 N m/rad"),
    ("a negative damping", replace_once("kp = 100.0", "kp = 100.0\ndamping = -1.0"),
     "servo.damping", "outside the plausible range 0 to 10000"),
    ("a zero torque limit", replace_once("max_torque = 2.5", "max_torque = 0.0"),
     "servo.max_torque", "outside the plausible range"),
    ("a huge armature", replace_once("kp = 100.0", "kp = 100.0\narmature = 1e9"),
     "servo.armature", "outside the plausible range 0 to 100 kg m^2"),
    ("a goal profile neither step nor linear", replace_once("kp = 100.0", "kp = 100.0\ngoal_profile = \"cubic\""),
     "servo.goal_profile", "unknown value 'cubic'"),
    ("a mount yaw beyond a turn", replace_once("mount_yaw_deg = -90.0", "mount_yaw_deg = -9000.0"),
     "legs[0].mount_yaw_deg", "outside the plausible range -360 to 360 deg"),
    ("joint limits beyond a turn", replace_once("coxa_limits_deg = [-45.0, 45.0]", "coxa_limits_deg = [-45.0, 1e9]"),
     "legs[0].coxa_limits_deg[1]", "outside the plausible range -360 to 360 deg"),
    ("a stance attitude beyond a turn", replace_once("body_attitude_deg = [4.0, -2.0, 3.0]",
                                                     "body_attitude_deg = [4.0, -2.0, 1e20]"),
     "stance.body_attitude_deg[2]", "outside the plausible range -360 to 360 deg"),
    ("a stance 1e20 m away", replace_once("body_position = [0.0, 0.0, 0.2]", "body_position = [1e20, 0.0, 0.2]"),
     "stance.body_position[0]", "1e+20 m is outside the plausible range -1000 to 1000 m"),
    # the stance must stand, by the core's inverse kinematics
    ("a body under the ground", replace_once("body_position = [0.0, 0.0, 0.2]", "body_position = [0.0, 0.0, -0.2]"),
     "stance.body_position[2]", "must stand above the ground"),
    ("a foothold in the air", replace_once("A = [0.1, -0.2, 0.0]", "A = [0.1, -0.2, 0.05]"),
     "stance.footholds.A[2]", "on the ground z = 0"),
    ("a stance too high for the legs", replace_once("body_position = [0.0, 0.0, 0.2]",
                                                    "body_position = [0.0, 0.0, 0.5]"),
     "stance.footholds.A", "leg A cannot put its tip on its foothold"),
    ("a foothold out of reach", replace_once("A = [0.1, -0.2, 0.0]", "A = [0.1, -0.6, 0.0]"),
     "stance.footholds.A", "out of its reach (too far from, or too near, its femur joint) by"),
    ("a stance that breaks a joint limit", replace_once("coxa_limits_deg = [-45.0, 45.0]",
                                                        "coxa_limits_deg = [0.0, 45.0]"),
     "legs[0].coxa_limits_deg", "leg A stands (stance.footholds.A, its tip on it) with its coxa at -7."),
    ("a stance whose round-foot contact breaks a limit",
     replace_once("tibia_limits_deg = [-160.0, 0.0]", "tibia_limits_deg = [-75.85, 0.0]"),
     "legs[0].tibia_limits_deg", "its contact point on it) with its tibia at -75.87 deg"),
    ("a leg table that is empty", replace_once("[[legs]]\nname = \"A\"", "[[legs]]\n[[legs]]\nname = \"A\""),
     "legs[0].coxa_length", "missing key"),
    ("calibration units per turn of 1e300", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="1e300", speed="300.0", offset="0.0") + "[[legs]]\nname = \"A\""),
     "calibration.units_per_turn", "outside the plausible range 1 to 1e+07 units"),
    ("calibration speed of 1e300 deg/s", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="4096.0", speed="1e300", offset="0.0") + "[[legs]]\nname = \"A\""),
     "calibration.max_speed_deg_s", "outside the plausible range"),
    ("calibration zero offset beyond a turn", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="4096.0", speed="300.0", offset="1e9") + "[[legs]]\nname = \"A\""),
     "calibration.legs.A.zero_offset_deg[0]", "outside the plausible range -360 to 360 deg"),
    ("a return delay the servo cannot hold (odd: its unit is 2 us)", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="4096.0", speed="300.0", offset="0.0").replace("centre = 2048", "centre = 2048\nreturn_delay_us = 3")
        + "[[legs]]\nname = \"A\""),
     "calibration.return_delay_us", "must be an even number of us from 0 to 508"),
    ("a return delay beyond the register", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="4096.0", speed="300.0", offset="0.0").replace("centre = 2048", "centre = 2048\nreturn_delay_us = 510")
        + "[[legs]]\nname = \"A\""),
     "calibration.return_delay_us", "got 510"),
    ("a return delay on servos that have none", replace_once("[[legs]]\nname = \"A\"", CALIBRATION.format(
        units="4096.0", speed="300.0", offset="0.0").replace("centre = 2048", "centre = 1500\nreturn_delay_us = 0")
        .replace('"dynamixel2"', '"ssc32"').replace("device_limits = [0, 4095]", "device_limits = [500, 2500]")
        .replace("ids = [1, 2, 3]", "ids = [0, 1, 2]").replace("ids = [4, 5, 6]", "ids = [3, 4, 5]")
        + "[[legs]]\nname = \"A\""),
     "calibration.return_delay_us", "is a DYNAMIXEL servo's setting; ssc32 has none"),
    ("a thousand legs", lambda text: text + "".join("\n[[legs]]\nname = \"X\"\n" for _ in range(998)),
     "legs", "at most 8 legs are supported, got 1000"),
]


def _write(tmp_path: pathlib.Path, text: str) -> pathlib.Path:
    path = tmp_path / "robot.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_good_base_file_loads_so_each_mutation_alone_causes_its_error(tmp_path):
    spec = load_robot_file(_write(tmp_path, GOOD))
    assert spec.leg_names == ("A", "B")


@pytest.mark.parametrize(("mutate", "key", "problem"),
                         [case[1:] for case in BAD_FILES], ids=[case[0] for case in BAD_FILES])
def test_bad_file_error_names_file_key_and_problem_in_one_line(tmp_path, mutate, key, problem):
    path = _write(tmp_path, mutate(GOOD))
    with pytest.raises(RobotFileError) as info:
        load_robot_file(path)
    message = str(info.value)
    assert message.startswith(f"{path}: {key}: "), message
    assert problem in message, message
    assert "\n" not in message


def test_robot_file_error_is_a_value_error():
    assert issubclass(RobotFileError, ValueError)


def test_toml_syntax_error_names_the_file_and_the_line(tmp_path):
    text = GOOD.replace("coxa_length = 0.03", "coxa_length = = 0.03")
    path = _write(tmp_path, text)
    line = text.splitlines().index("coxa_length = = 0.03") + 1
    with pytest.raises(RobotFileError) as info:
        load_robot_file(path)
    message = str(info.value)
    assert message.startswith(f"{path}: TOML syntax error")
    assert re.search(rf"\bline {line}\b", message), message


def test_missing_file_is_reported_with_its_path(tmp_path):
    path = tmp_path / "nowhere.toml"
    with pytest.raises(RobotFileError, match="file not found") as info:
        load_robot_file(path)
    assert str(path) in str(info.value)


def test_parse_from_string_names_the_given_source_in_errors():
    with pytest.raises(RobotFileError, match=r"^my-robot: legs\[0\]\.femur_length: 0.0 m is outside"):
        parse_robot_toml(GOOD.replace("femur_length = 0.10", "femur_length = 0.0", 1),
                         source="my-robot")


def test_degrees_in_file_become_radians_in_spec():
    spec = parse_robot_toml(GOOD)
    a, b = spec.legs
    assert a.mount_yaw == pytest.approx(-math.pi / 2, abs=1e-15)
    assert b.mount_yaw == pytest.approx(math.pi / 2, abs=1e-15)
    np.testing.assert_allclose(
        a.limits, np.radians([[-45.0, 45.0], [-80.0, 85.0], [-160.0, 0.0]]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        b.limits, np.radians([[-30.0, 30.0], [-100.0, 75.0], [0.0, 150.0]]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(spec.stance.body_attitude, np.radians([4.0, -2.0, 3.0]),
                               rtol=0, atol=1e-15)
    # lengths and positions are already SI and pass through unchanged
    np.testing.assert_array_equal(a.p_BO, [0.1, -0.05, 0.01])
    assert (a.coxa_length, a.femur_length, a.tibia_length) == (0.03, 0.10, 0.20)
    assert (b.coxa_length, b.femur_length, b.knee) == (0.0, 0.11, "down")


def test_footholds_follow_leg_order_not_table_order():
    swapped = GOOD.replace("A = [0.1, -0.2, 0.0]\nB = [0.1, 0.24, 0.0]\n",
                           "B = [0.1, 0.24, 0.0]\nA = [0.1, -0.2, 0.0]\n")
    assert swapped != GOOD
    spec = parse_robot_toml(swapped)
    np.testing.assert_array_equal(spec.stance.footholds, [[0.1, -0.2, 0.0], [0.1, 0.24, 0.0]])
    assert spec.stance.footholds.shape == (2, 3)


def test_servo_keys_left_out_take_the_defaults():
    spec = parse_robot_toml(GOOD)
    assert spec.servo.kp == 100.0 and spec.servo.max_torque == 2.5
    assert spec.servo.damping == DEFAULT_SERVO.damping
    assert spec.servo.armature == DEFAULT_SERVO.armature
    assert spec.servo.goal_profile == "step"
    assert parse_robot_toml(GOOD.replace("kp = 100.0", "kp = 100.0\ngoal_profile = \"linear\"")).servo.goal_profile == "linear"
    no_servo = GOOD.replace("[servo]\nkp = 100.0\nmax_torque = 2.5\n", "")
    assert no_servo != GOOD
    assert parse_robot_toml(no_servo).servo == DEFAULT_SERVO


def test_default_servo_damping_is_critical_for_the_documented_inertia():
    # robot_file.DEFAULT_SERVO documents J = 0.02 kg m^2 for c = 2 sqrt(kp J)
    assert DEFAULT_SERVO.damping == pytest.approx(2 * math.sqrt(DEFAULT_SERVO.kp * 0.02))


def test_spec_is_frozen_and_its_arrays_read_only():
    spec = parse_robot_toml(GOOD)
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.name = "other"  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.legs[0].femur_length = 1.0  # type: ignore[misc]
    for array in (spec.legs[0].p_BO, spec.legs[0].limits, spec.stance.body_position,
                  spec.stance.body_attitude, spec.stance.footholds):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0


def test_text_and_source_are_kept_for_run_folders(tmp_path):
    path = _write(tmp_path, GOOD)
    spec = load_robot_file(path)
    assert spec.text == GOOD
    assert spec.source == path.resolve()
    assert parse_robot_toml(GOOD).source is None


# --- packaged robots -------------------------------------------------------------

def test_packaged_robots_include_the_default_and_its_foot_variants():
    names = packaged_robot_names()
    assert DEFAULT_ROBOT == "paper-hexapod"
    assert {"paper-hexapod", "paper-hexapod-point", "paper-hexapod-cylinder"} <= set(names)
    assert names == sorted(names)


@pytest.mark.parametrize("name", packaged_robot_names())
def test_every_packaged_robot_loads_and_is_named_as_its_file(name):
    path = packaged_robot_path(name)
    assert path.is_file() and path.name == f"{name}.toml"
    spec = load_robot_file(path)
    assert isinstance(spec, RobotSpec)
    assert spec.name == name
    assert spec.description


def test_packaged_robot_path_accepts_suffix_and_rejects_unknown_names():
    assert packaged_robot_path("paper-hexapod.toml") == packaged_robot_path("paper-hexapod")
    with pytest.raises(KeyError, match="paper-hexapod"):
        packaged_robot_path("no-such-robot")


def _paper_expected():
    """The paper's robot, derived here from the paper's text and our stated choices.

    Paper Table 1 (footholds in W, paper axes x right, y forward):
    legs 1-3 x = +0.1855, legs 4-6 x = -0.1855, y = -0.2635, -0.0135, +0.2635.
    Ours: x forward = y_paper, y left = -x_paper.
    """
    table1 = [(0.1855, -0.2635), (0.1855, -0.0135), (0.1855, 0.2635),
              (-0.1855, -0.2635), (-0.1855, -0.0135), (-0.1855, 0.2635)]
    p_WF = np.array([[y_p, -x_p, 0.0] for x_p, y_p in table1])
    # root joints: same x as the footholds, 0.100 m either side (our choice)
    p_BO = np.array([[x, math.copysign(0.100, y), 0.0] for x, y, _ in p_WF])
    mount_yaw = [-math.pi / 2] * 3 + [math.pi / 2] * 3  # right legs point to -y
    return p_WF, p_BO, mount_yaw


def test_default_robot_has_the_papers_numbers():
    spec = load_robot_file(packaged_robot_path(DEFAULT_ROBOT))
    p_WF, p_BO, mount_yaw = _paper_expected()
    assert spec.leg_names == ("1", "2", "3", "4", "5", "6")
    np.testing.assert_array_equal(spec.stance.footholds, p_WF)
    np.testing.assert_array_equal(spec.stance.body_position, [0.0, 0.0, 0.29])
    np.testing.assert_array_equal(spec.stance.body_attitude, [0.0, 0.0, 0.0])
    assert spec.stance.attitude_convention == "paper"
    # spot-check one value written out by hand: leg 3 is the right front leg
    np.testing.assert_array_equal(spec.legs[2].p_BO, [0.2635, -0.100, 0.0])
    for leg, p, yaw in zip(spec.legs, p_BO, mount_yaw):
        np.testing.assert_array_equal(leg.p_BO, p)
        assert leg.mount_yaw == pytest.approx(yaw, abs=1e-15)
        assert (leg.coxa_length, leg.femur_length, leg.tibia_length) == (0.04, 0.12, 0.28)
        assert leg.knee == "up"
    assert (spec.foot.shape, spec.foot.radius) == ("sphere", 0.010)
    assert dataclasses.astuple(spec.masses) == (2.0, 0.03, 0.05, 0.05, 0.01)
    assert spec.servo == DEFAULT_SERVO


def test_default_robot_limits_contain_the_stance_joint_angles():
    # MATH.md: at the stance every leg is at about (0, -9.4, -95.7) deg
    spec = load_robot_file(packaged_robot_path(DEFAULT_ROBOT))
    q_stance = np.radians([0.0, -9.4, -95.7])
    for leg in spec.legs:
        assert np.all(leg.limits[:, 0] < q_stance) and np.all(q_stance < leg.limits[:, 1])


@pytest.mark.parametrize(("name", "shape", "radius"),
                         [("paper-hexapod-point", "point", 0.0),
                          ("paper-hexapod-cylinder", "cylinder", 0.010)])
def test_foot_variants_differ_from_the_default_only_in_the_foot(name, shape, radius):
    base = load_robot_file(packaged_robot_path(DEFAULT_ROBOT))
    variant = load_robot_file(packaged_robot_path(name))
    assert (variant.foot.shape, variant.foot.radius) == (shape, radius)
    assert variant.masses == base.masses and variant.servo == base.servo
    np.testing.assert_array_equal(variant.stance.footholds, base.stance.footholds)
    np.testing.assert_array_equal(variant.stance.body_position, base.stance.body_position)
    assert variant.leg_names == base.leg_names
    for a, b in zip(variant.legs, base.legs):
        np.testing.assert_array_equal(a.p_BO, b.p_BO)
        np.testing.assert_array_equal(a.limits, b.limits)
        assert (a.mount_yaw, a.coxa_length, a.femur_length, a.tibia_length, a.knee) == (
            b.mount_yaw, b.coxa_length, b.femur_length, b.tibia_length, b.knee)
