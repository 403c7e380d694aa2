"""The virtual robot behaves as a DYNAMIXEL bus and a WitMotion sensor over its ptys."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from hexapose.hardware import dynamixel2, witmotion
from hexapose.hardware.calibration import JointMapping
from hexapose.hardware.link import LinkTimeoutError, SerialLink
from hexapose.hardware.log import CsvLog
from hexapose.hardware.calibration import default_calibration
from hexapose.hardware.virtual import XL430_MODEL_NUMBER, VirtualRobot
from hexapose.pose import Pose



@pytest.fixture
def links():
    opened = []

    def open_link(port, baud=57600):
        link = SerialLink(port, baud, write_timeout=0.5)
        opened.append(link)
        return link

    try:
        yield open_link
    finally:
        for link in opened:
            link.close()


def statuses(link, want, timeout=1.0):
    """Status packets until `want` arrived or `timeout` s passed."""
    parser = dynamixel2.StatusParser()
    out = []
    end = time.monotonic() + timeout
    while len(out) < want and time.monotonic() < end:
        out += parser.feed(link.read(0.02))
    return out


def test_default_calibration_is_the_documented_xl430_example(robot):
    cal = default_calibration(robot.spec)
    assert cal.protocol == "dynamixel2" and cal.units_per_turn == 4096 and cal.device_limits == (0, 4095)
    assert [leg.ids for leg in cal.legs] == [(3 * i + 1, 3 * i + 2, 3 * i + 3) for i in range(6)]
    # paper-hexapod: legs 1-3 right, 4-6 left (mirrored femur and tibia)
    assert [leg.direction for leg in cal.legs] == [(1, 1, 1)] * 3 + [(1, -1, -1)] * 3
    from dataclasses import replace

    mapping = JointMapping.from_spec(replace(robot.spec, calibration=cal))
    ticks = mapping.to_device(robot.solve(robot.stance_pose))
    # mirrored legs: the same angle gives ticks mirrored about the centre
    np.testing.assert_array_equal(ticks[3:, 1:] - 2048, -(ticks[:3, 1:] - 2048))


def test_ping_read_write_answer_and_sync_write_does_not(make_virtual, links):
    v = make_virtual()
    assert not v.calibration_is_default  # the packaged robot's own (example) table
    link = links(v.servo_port)
    link.write(dynamixel2.ping(7))
    (s,) = statuses(link, 1)
    assert s.servo_id == 7 and s.ok and int.from_bytes(s.params[:2], "little") == XL430_MODEL_NUMBER

    # Present Position of every servo is the simulated joint angle through the calibration
    ticks = np.zeros((6, 3), dtype=np.int64)
    for (leg, j), i in np.ndenumerate(v.mapping.addresses):
        link.write(dynamixel2.read(int(i), dynamixel2.ADDR_PRESENT_POSITION, 4))
        (s,) = statuses(link, 1)
        assert s.servo_id == i
        ticks[leg, j] = s.u32()
    with v._lock:
        q_sim = v.sim.joint_angles().copy()
    np.testing.assert_allclose(v.mapping.from_device(ticks), q_sim, atol=3 * 2 * math.pi / 4096)

    # a Sync Write moves the goals and gets no reply
    q_goal = robot_q = v.goal_angles() + 0.05
    link.write(dynamixel2.sync_write_goal_position(
        zip(v.mapping.addresses.reshape(-1).tolist(), v.mapping.to_device(robot_q).reshape(-1).tolist())))
    assert statuses(link, 1, timeout=0.2) == []
    np.testing.assert_allclose(v.goal_angles(), q_goal, atol=2 * math.pi / 4096)
    assert v.counters["sync_writes"] == 1

    # Torque Enable is written with a reply; 0 makes that servo limp
    link.write(dynamixel2.torque_enable(4, False))
    (s,) = statuses(link, 1)
    assert s.servo_id == 4 and s.ok
    torque = v.torque_enabled()
    assert not torque[1, 0] and torque.sum() == 17

    # an id nobody has stays silent; a broadcast Ping gets every servo in id order
    link.write(dynamixel2.ping(99))
    assert statuses(link, 1, timeout=0.2) == []
    link.write(dynamixel2.ping(dynamixel2.BROADCAST_ID))
    replies = statuses(link, 18)
    assert [s.servo_id for s in replies] == list(range(1, 19))


def test_injected_servo_error_is_in_every_status_and_hardware_error_status(make_virtual, links):
    v = make_virtual()
    link = links(v.servo_port)
    v.inject_servo_error(5, error=dynamixel2.ALERT_BIT, hardware_error=0x20)
    link.write(dynamixel2.ping(5))
    (s,) = statuses(link, 1)
    assert s.alert and s.servo_id == 5
    link.write(dynamixel2.read(5, 70, 1))
    (s,) = statuses(link, 1)
    assert s.params[0] == 0x20
    link.write(dynamixel2.ping(6))
    (s,) = statuses(link, 1)
    assert s.ok


def test_sensor_reports_the_simulated_attitude_at_its_rate(make_virtual, links):
    v = make_virtual(imu_rate_hz=100.0)
    link = links(v.imu_port, 9600)
    link.reset_input()
    parser = witmotion.FrameParser()
    samples = []
    t_end = time.monotonic() + 0.5
    while time.monotonic() < t_end:
        samples += parser.feed(link.read(0.02))
    assert 25 <= len(samples) <= 75  # 100 Hz for 0.5 s, generous: the host is shared
    assert parser.checksum_errors == 0 and parser.other_frames[witmotion.ACCELERATION] > 0
    truth = v.body_attitude_paper()
    measured = witmotion.AttitudeConverter().paper(samples[-1])
    np.testing.assert_allclose(measured, truth, atol=math.radians(0.05))


def test_sensor_faults_corrupt_and_drop_as_configured(make_virtual, links):
    v = make_virtual(imu_rate_hz=200.0, corrupt_frames=0.3, drop_bytes=0.02, seed=3)
    link = links(v.imu_port, 9600)
    parser = witmotion.FrameParser()
    good = []
    t_end = time.monotonic() + 0.5
    while time.monotonic() < t_end:
        good += parser.feed(link.read(0.02))
    assert v.counters["imu_frames_corrupted"] > 0 and v.counters["imu_bytes_dropped"] > 0
    assert parser.checksum_errors > 0
    assert len(good) > 10  # most frames still arrive
    truth = v.body_attitude_paper()
    np.testing.assert_allclose(witmotion.AttitudeConverter().paper(good[-1]), truth,
                               atol=math.radians(0.05))


def test_noise_setting_spreads_the_reported_attitude(make_virtual, links):
    v = make_virtual(imu_rate_hz=200.0, noise_deg=1.0, seed=1)
    link = links(v.imu_port, 9600)
    parser = witmotion.FrameParser()
    samples = []
    t_end = time.monotonic() + 0.4
    while time.monotonic() < t_end:
        samples += parser.feed(link.read(0.02))
    roll = np.degrees([s.roll for s in samples])
    assert len(roll) > 20 and 0.5 < np.std(roll) < 2.0


def test_write_to_a_port_nobody_reads_times_out(make_virtual):
    v = make_virtual()
    v.silence_servos()
    link = SerialLink(v.servo_port, 57600, write_timeout=0.1)
    try:
        t = time.monotonic()
        with pytest.raises(LinkTimeoutError):
            for _ in range(1000):
                link.write(bytes(4096))
        assert time.monotonic() - t < 10.0
    finally:
        link.close()


def test_log_rows_are_on_disk_before_close(tmp_path):
    log = CsvLog(tmp_path / "x.csv", ["a", "b"])
    log.row([1, np.float64(0.5)])
    # another reader sees the row while the writer is still open (a crash now loses nothing)
    assert (tmp_path / "x.csv").read_text() == "a,b\n1,0.5\n"
    log.close()
    with pytest.raises(ValueError):
        CsvLog(tmp_path / "y.csv", ["a"]).row([1, 2])


def test_virtual_robot_uses_the_robot_files_calibration_when_it_has_one(robot):
    from dataclasses import replace

    cal = default_calibration(robot.spec)
    legs = tuple(replace(leg, ids=tuple(i + 100 for i in leg.ids)) for leg in cal.legs)
    spec = replace(robot.spec, calibration=replace(cal, legs=legs))
    v = VirtualRobot(spec)
    assert not v.calibration_is_default and int(v.mapping.addresses.min()) == 101
    # and a robot file without one gets the documented default, and says so
    bare = VirtualRobot(replace(robot.spec, calibration=None))
    assert bare.calibration_is_default
    assert bare.mapping.protocol == "dynamixel2" and int(bare.mapping.addresses.max()) == 18
    assert Pose(np.zeros(3)).position.shape == (3,)
