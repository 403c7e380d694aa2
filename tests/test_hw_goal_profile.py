"""The robot file's `[servo] goal_profile = "linear"` on a real robot's servos (docs/hardware.md,
"The estimate in simulated time"): the DYNAMIXEL session sets every servo to a time-based rectangular
profile of one control period at the startup, safely (never under a torqued robot, never on a
firmware without it), and the virtual robot's servos move to each goal as such a profile does."""

from __future__ import annotations

import csv
import dataclasses
import json
import time

import numpy as np
import pytest

from hexapose import Robot
from hexapose.errors import HexaposeError
from hexapose.hardware import dynamixel2
from hexapose.hardware.session import SessionStop
from hexapose.hardware.settings import RunSettings
from hexapose.hardware.virtual import VirtualRobot, VirtualSettings
from hexapose.runtime.hardware_body import HardwareBody
from virtual_bus import session_on, torque_off


def _linear() -> Robot:
    base = Robot.default()
    return Robot(dataclasses.replace(base.spec, servo=dataclasses.replace(base.spec.servo, goal_profile="linear")))


def test_the_session_sets_a_time_based_profile_keeping_each_servos_direction_bit(tmp_path):
    # the servos' Drive Mode has its direction bit (0x01) set, and their torque is off
    with VirtualRobot(_linear().spec, VirtualSettings(drive_mode=0x01)) as virtual:
        torque_off(virtual)
        with session_on(virtual, tmp_path) as session:
            session.set_goal_profile(10, 1.0)
        assert (virtual._drive_mode == 0x05).all()  # time-based, the direction kept
        assert (virtual._profile_velocity == 10).all() and (virtual._profile_acceleration == 0).all()
    events = [json.loads(x) for x in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert sum(e["event"] == "drive_mode" for e in events) == 18
    assert [e for e in events if e["event"] == "goal_profile"][0]["profile_velocity_ms"] == 10


def test_the_session_never_switches_a_torqued_servos_torque_off_to_write_its_drive_mode(tmp_path):
    with VirtualRobot(_linear().spec) as virtual:  # standing, torque on, Drive Mode 0
        with session_on(virtual, tmp_path) as session, \
                pytest.raises(SessionStop, match="its torque is on: hexapose writes Drive Mode only with the torque off"):
            session.set_goal_profile(10, 1.0)
        assert virtual.torque_enabled().all()
        assert (virtual._drive_mode == 0).all()


def test_the_session_refuses_a_firmware_without_the_time_based_profile(tmp_path):
    with VirtualRobot(_linear().spec, VirtualSettings(drive_mode=0x04)) as virtual:
        virtual.firmware_versions[7] = 41
        with session_on(virtual, tmp_path) as session, \
                pytest.raises(SessionStop, match="id 7: firmware 41 has no time-based profile"):
            session.set_goal_profile(10, 1.0)
        assert (virtual._profile_velocity == 0).all()  # nothing written


def test_goals_at_once_clear_a_profile_left_by_a_linear_run_with_the_torque_on(tmp_path):
    # a linear run left its servos time-based with a 10 ms profile (RAM: until power-off); the
    # robot file's default "step" then wants each goal at once: Profile Velocity 0 on each servo
    # that had one, written under the standing robot's torque (RAM), each change said
    with VirtualRobot(Robot.default().spec, VirtualSettings(drive_mode=0x04)) as virtual:
        virtual._profile_velocity[:] = 10
        virtual._profile_velocity[0, 0] = 0  # one already at once: left alone
        with session_on(virtual, tmp_path) as session:
            writes = virtual.counters["writes"]
            session.clear_goal_profile(1.0)
            assert virtual.counters["writes"] - writes == 17
        assert (virtual._profile_velocity == 0).all() and virtual.torque_enabled().all()
        assert (virtual._drive_mode == 0x04).all()  # EEPROM left as it is: no profile without a velocity
    (event,) = [e for e in (json.loads(x) for x in (tmp_path / "events.jsonl").read_text().splitlines())
                if e["event"] == "goal_profile"]
    assert event["profile"] == "step" and event["ids"] == list(range(2, 19))
    assert set(event["profile_velocity_was"].values()) == {10}
    # the Profile Velocity replies (4 bytes, as a Present Position's) are no position in
    # servo.csv: taken for one, the joints' tracking read 0 ticks, half a turn off
    with open(tmp_path / "servo.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) >= 36 and all(r["present_position"] == "" for r in rows)


def test_a_virtual_servo_with_the_profile_moves_its_setpoint_to_each_goal_at_a_constant_speed():
    virtual = VirtualRobot(_linear().spec, VirtualSettings(drive_mode=0x04))
    virtual.sim.reset(virtual.robot.solve(virtual.start_pose), virtual.start_pose.position,
                      virtual.start_pose.rotation)
    q0 = virtual.robot.solve(virtual.start_pose)
    virtual._goal[:] = virtual.mapping.to_device(q0)
    virtual._ramp_from = virtual._ramp_to = virtual.mapping.from_device(virtual._goal)
    start = virtual.mapping.from_device(virtual._goal)
    virtual._profile_velocity[0, 1] = 10  # leg 1's femur: 10 ms; every other servo none
    virtual._goal[:, 1] += 100
    virtual._apply_goals()
    goal = virtual.mapping.from_device(virtual._goal)
    t = virtual.sim.time
    half = virtual._setpoints(t + 0.005)
    np.testing.assert_allclose(half[0, 1], 0.5 * (start[0, 1] + goal[0, 1]), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(half[1:, 1], goal[1:, 1])  # at once
    np.testing.assert_array_equal(virtual._setpoints(t + 0.02), goal)
    assert virtual._ramping()


def test_a_real_robot_on_servos_hexapose_cannot_profile_refuses_the_linear_goal_profile(tmp_path):
    settings = RunSettings(servo="ssc32", servo_port="/dev/null-not-opened", baud=115200,
                           default_calibration=True)
    with pytest.raises(HexaposeError, match="needs servos hexapose can set to it"):
        HardwareBody(_linear(), settings, 100.0, tmp_path)


@pytest.mark.realtime  # a drive on the virtual robot on the wall clock
def test_a_drive_on_the_virtual_robot_profiles_its_servos_over_one_control_period(tmp_path):
    from hexapose import Controller
    from hexapose.drive.job import DriveSettings, drive
    from hexapose.drive.script import CommandScript, ScriptEntry

    robot = _linear()
    with VirtualRobot(robot.spec, VirtualSettings(drive_mode=0x04)) as virtual:
        settings = RunSettings(servo="dynamixel2", servo_port=virtual.servo_port, baud=1_000_000,
                               default_calibration=True)
        body = HardwareBody(robot, settings, 100.0, tmp_path)
        script = CommandScript([ScriptEntry(0.0, (0.03, 0.0, 0.0), None, None, None, None, None, None)])
        result = drive(Controller(robot, correction="rolling", rate=100.0), body, script,
                       DriveSettings(duration=2.0), tmp_path)
        assert result.code == "completed", result
        assert (virtual._profile_velocity == 10).all() and (virtual._profile_acceleration == 0).all()
        assert (virtual._ramp_s == 0.01).all()  # the goals came, each taken over 10 ms
    events = [json.loads(x) for x in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert any(e["event"] == "goal_profile" for e in events)
