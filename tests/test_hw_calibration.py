"""Servo calibration: the robot-file [calibration] table, angle <-> device units, command checks."""

from __future__ import annotations

import math
import re
from importlib import resources

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import hexapose
from hexapose.hardware import CommandCheckError, dynamixel2, ssc32
from hexapose.hardware.calibration import JointCalibration, JointMapping
from hexapose.robot_file import RobotFileError, parse_robot_toml

PAPER_TOML = resources.files("hexapose").joinpath("robots/paper-hexapod.toml").read_text()


CAL_TOML = PAPER_TOML  # the packaged robot carries the documented example table


def without_calibration(text: str = PAPER_TOML) -> str:
    """The packaged file with its [calibration] tables taken out (up to the next [[legs]])."""
    start = text.index("\n[calibration]\n") + 1
    end = text.index("\n[[legs]]", start) + 1
    return text[:start] + text[end:]


def test_packaged_robot_carries_the_documented_example_calibration():
    from hexapose.hardware.calibration import default_calibration

    spec = hexapose.load_robot_file(resources.files("hexapose").joinpath("robots/paper-hexapod.toml"))
    cal = spec.calibration
    assert cal is not None and cal.protocol == "dynamixel2"
    assert cal.units_per_turn == 4096.0 and cal.device_limits == (0, 4095)
    assert cal.max_speed == pytest.approx(math.radians(366.0))
    assert [leg.ids for leg in cal.legs] == [(3 * k + 1, 3 * k + 2, 3 * k + 3) for k in range(6)]
    assert cal.legs[0].direction == (1, 1, 1) and cal.legs[3].direction == (1, -1, -1)
    assert all(leg.centre == (2048, 2048, 2048) for leg in cal.legs)
    # it is exactly the virtual robot's bus, which is what `run` recognises as the example
    assert cal == default_calibration(spec)
    # and it says in the file that it is an example, not a measurement
    assert "AN EXAMPLE, NOT A MEASUREMENT" in PAPER_TOML
    # the table is optional: the file without it loads, with no calibration
    assert parse_robot_toml(without_calibration()).calibration is None


@pytest.mark.parametrize("old, new, key, problem", [
    ('protocol = "dynamixel2"', 'protocol = "pwm"', "calibration.protocol", "unknown value"),
    ("ids = [1, 2, 3]", "ids = [1, 2, 4]", "calibration.legs.2.ids[0]", "used twice"),
    ("ids = [1, 2, 3]", "ids = [1, 2, 300]", "calibration.legs.1.ids[2]", "outside 0-252"),
    ("ids = [1, 2, 3]", "ids = [1, 2, 3.0]", "calibration.legs.1.ids[2]", "must be an integer"),
    ("direction = [1, 1, 1]", "direction = [1, 2, 1]", "calibration.legs.1.direction[1]",
     "must be 1 or -1"),
    ("device_limits = [0, 4095]", "device_limits = [0, 5000000]", "calibration.device_limits",
     "min < max"),
    ("centre = 2048", "centre = 5000", "calibration.centre", "outside device_limits"),
    ("units_per_turn = 4096.0", "units_per_turn = -1.0", "calibration.units_per_turn",
     "must be > 0"),
    ("max_speed_deg_s = 366.0", "max_speed_deg_s = 366.0\ncolour = 1", "calibration.colour",
     "unknown key"),
    ("[calibration.legs.6]", "[calibration.legs.7]", "calibration.legs.7", "names no leg"),
    ("zero_offset_deg = [0.0, 0.0, 0.0]", "zero_offset_deg = [0.0, 0.0]",
     "calibration.legs.1.zero_offset_deg", "array of 3"),
])
def test_calibration_errors_name_file_key_and_problem(old, new, key, problem):
    assert CAL_TOML.count(old) >= 1
    text = CAL_TOML.replace(old, new, 1)
    with pytest.raises(RobotFileError) as info:
        parse_robot_toml(text, source="my.toml")
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(f"my.toml: {key}: "), msg
    assert problem in msg


def test_missing_leg_table_is_reported():
    text = re.sub(r"\[calibration\.legs\.6\]\nids = \[16, 17, 18\]\ndirection = \[1, -1, -1\]\n",
                  "", CAL_TOML)
    assert text != CAL_TOML
    with pytest.raises(RobotFileError, match=r"calibration\.legs\.6: missing key"):
        parse_robot_toml(text)


def xl430(address: int, direction: int = 1, zero_offset: float = 0.0) -> JointCalibration:
    return JointCalibration(address=address, zero_offset=zero_offset, direction=direction,
                            units_per_rad=4096 / (2 * math.pi), centre=2048.0,
                            device_min=0, device_max=4095)


def one_leg(**kw) -> JointMapping:
    return JointMapping([[xl430(1), xl430(2, direction=-1), xl430(3, zero_offset=-math.pi / 2)]],
                        leg_names=["front"], protocol="dynamixel2", **kw)


def test_to_device_by_hand():
    m = one_leg()
    # coxa +90 deg: 2048 + 1024; femur mirrored +45 deg: 2048 - 512; tibia at its zero
    # offset (-90 deg): centre
    d = m.to_device([[math.pi / 2, math.pi / 4, -math.pi / 2]])
    assert d.tolist() == [[3072, 1536, 2048]] and d.dtype == np.int64
    np.testing.assert_allclose(m.from_device(d), [[math.pi / 2, math.pi / 4, -math.pi / 2]])
    # one tick is 2 pi / 4096 rad
    assert m.to_device([[2 * math.pi / 4096, 0, -math.pi / 2]])[0, 0] == 2049
    # the device limits in angles: 0 and 4095 ticks
    lo, hi = m.joints[0][0].angle_limits
    assert lo == pytest.approx(-math.pi) and hi == pytest.approx(math.pi * 2047 / 2048)


def test_to_device_refuses_limits_and_non_finite():
    m = one_leg()
    with pytest.raises(CommandCheckError) as info:
        m.to_device([[0.0, 0.0, math.pi / 2 + 0.01]])  # tibia 180.6 deg past its centre
    e = info.value
    assert (e.reason, e.leg, e.leg_name, e.joint) == ("limit", 0, "front", "tibia")
    with pytest.raises(CommandCheckError, match="not finite"):
        m.to_device([[math.nan, 0.0, 0.0]])
    with pytest.raises(CommandCheckError, match="shape"):
        m.to_device([0.0, 0.0, 0.0])


def path_of(n: int, step: float = 0.001) -> np.ndarray:
    q = np.zeros((n, 1, 3))
    q[:, 0, 0] = np.arange(n) * step
    q[:, 0, 2] = -math.pi / 2
    return q


def test_check_commands_accepts_and_converts():
    m = one_leg()
    checked = m.check_commands(path_of(50), rate_hz=100.0, max_speed_rad_s=1.0)
    assert checked.device.shape == (50, 1, 3)
    assert not checked.device.flags.writeable
    np.testing.assert_array_equal(checked.device[:, 0, 0],
                                  np.rint(2048 + np.arange(50) * 0.001 * 4096 / (2 * math.pi)))
    p = dynamixel2.decode_packet(checked.encode(10))
    body = p.params[4:]
    sent = {body[k]: int.from_bytes(body[k + 1:k + 5], "little", signed=True)
            for k in range(0, len(body), 5)}
    assert sent == {1: int(checked.device[10, 0, 0]), 2: 2048, 3: 2048}


@pytest.mark.parametrize("kind", ["non-finite", "limit", "speed"])
def test_check_commands_refuses_naming_leg_joint_time_value(kind):
    m = one_leg()
    q = path_of(40)
    if kind == "non-finite":
        q[17, 0, 1] = math.inf
    elif kind == "limit":
        q[17:, 0, 1] = -math.pi - 0.01  # femur mirrored: past 4095 ticks
    else:
        q[17:, 0, 1] = 0.05  # a 0.05 rad jump in 10 ms = 5 rad/s
    with pytest.raises(CommandCheckError) as info:
        m.check_commands(q, rate_hz=100.0, max_speed_rad_s=2.0)
    e = info.value
    assert (e.reason, e.leg_name, e.joint, e.sample) == (kind, "front", "femur", 17)
    assert e.time_s == pytest.approx(0.17)
    msg = str(e)
    assert "leg front femur" in msg and "t=0.1700 s" in msg
    if kind == "speed":
        assert e.value == pytest.approx(5.0)
        assert "286.5 deg/s" in msg


def test_check_commands_earliest_problem_wins_and_q_start_is_checked():
    m = one_leg(max_speed=1.0)
    q = path_of(30)
    q[20, 0, 0] = math.nan
    q[5, 0, 2] = 10.0
    with pytest.raises(CommandCheckError) as info:
        m.check_commands(q, rate_hz=100.0)  # the mapping's own max speed
    assert info.value.sample == 5 and info.value.joint == "tibia"
    q = path_of(5)
    start = q[0].copy()
    start[0, 0] = 0.5
    with pytest.raises(CommandCheckError) as info:
        m.check_commands(q, rate_hz=100.0, q_start=start)
    assert (info.value.reason, info.value.sample, info.value.joint) == ("speed", 0, "coxa")
    m.check_commands(q, rate_hz=100.0, q_start=q[0])
    with pytest.raises(CommandCheckError, match="maximum joint speed"):
        one_leg().check_commands(q, rate_hz=100.0)
    with pytest.raises(CommandCheckError):
        m.check_commands(q, rate_hz=0.0)


def test_paper_hexapod_stance_goes_out_as_one_sync_write():
    spec = parse_robot_toml(CAL_TOML)
    robot = hexapose.Robot(spec)
    mapping = JointMapping.from_spec(spec)
    q_stance = robot.solve(robot.stance_pose)
    checked = mapping.check_commands(np.stack([q_stance, q_stance]), rate_hz=50.0)
    packet = checked.encode(1)
    p = dynamixel2.decode_packet(packet)
    assert p.instruction == dynamixel2.SYNC_WRITE and len(p.params) == 4 + 18 * 5
    np.testing.assert_allclose(mapping.from_device(checked.device[1]), q_stance,
                               atol=math.pi / 4096 + 1e-12)


def test_ssc32_mapping_encodes_a_group_move():
    joints = [[JointCalibration(address=3 * leg + j, zero_offset=0.0, direction=1,
                                units_per_rad=2000 / math.pi, centre=1500.0,
                                device_min=600, device_max=2400) for j in range(3)]
              for leg in range(2)]
    m = JointMapping(joints, protocol="ssc32")
    checked = m.check_commands(np.zeros((3, 2, 3)), rate_hz=50.0, max_speed_rad_s=5.0)
    move = ssc32.parse_group_move(checked.encode(0))
    assert move.pulses_us == {ch: 1500 for ch in range(6)} and move.time_ms == 20


@settings(max_examples=200, deadline=None)
@given(q=st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3),
       direction=st.sampled_from([1, -1]), offset=st.floats(-0.1, 0.1))
def test_device_round_trip_within_half_a_tick(q, direction, offset):
    m = JointMapping([[xl430(1, direction, offset), xl430(2, direction, offset),
                       xl430(3, direction, offset)]])
    q_arr = np.array([q])
    d = m.to_device(q_arr)
    assert np.all(np.abs(m.from_device(d) - q_arr) <= math.pi / 4096 + 1e-12)


def test_bad_calibrations_are_refused():
    with pytest.raises(CommandCheckError):
        JointCalibration(1, 0.0, 2, 100.0, 2048.0, 0, 4095)
    with pytest.raises(CommandCheckError):
        JointCalibration(1, 0.0, 1, -100.0, 2048.0, 0, 4095)
    with pytest.raises(CommandCheckError, match="used twice"):
        JointMapping([[xl430(1), xl430(1), xl430(2)]])
