"""The feet's loads on a real robot from the servos' Present Load (docs/hardware.md, "The feet's
loads"): the heartbeat reads load and position in one block, the virtual robot's servos report
the simulated servo's torque there, and the core's inverse of the sag model's torques turns
them into each foot's load, which matches the simulator's contact forces."""

from __future__ import annotations

import numpy as np
import pytest

from hexapose import Robot
from hexapose.hardware import budget, dynamixel2
from hexapose.hardware.foot_loads import foot_loads, joint_angles, joint_torques
from hexapose.hardware.virtual import VirtualRobot


@pytest.fixture(scope="module")
def standing():
    """A virtual robot standing settled on its stance (its simulation stepped here, no threads)."""
    robot = Robot.default()
    virtual = VirtualRobot(robot.spec)
    q0 = robot.solve(virtual.start_pose)
    virtual.sim.reset(q0, virtual.start_pose.position, virtual.start_pose.rotation)
    virtual.sim.command(q0)
    virtual.sim.settle(1.0)
    return robot, virtual


def _heartbeat(virtual):
    """What the run's session keeps of one heartbeat reply of every servo (`present_load`,
    `present_ticks`, (n_legs, 3))."""
    address, length = dynamixel2.HEARTBEAT_READ
    load = np.full(virtual.mapping.addresses.shape, np.nan)
    ticks = np.full(virtual.mapping.addresses.shape, np.nan)
    for (leg, j), servo_id in np.ndenumerate(virtual.mapping.addresses):
        params = virtual._read(int(servo_id), address, length)
        # the same bytes a status packet carries, and its size is the budget's
        assert len(dynamixel2.status_packet(int(servo_id), 0, params)) == budget.STATUS_BYTES
        load[leg, j], ticks[leg, j] = dynamixel2.heartbeat_values(params)
    return load, ticks


def _estimate(robot, virtual, present):
    load, ticks = present
    q = joint_angles(ticks, virtual.mapping)
    tau = joint_torques(load, virtual.mapping, robot.spec.servo.max_torque)
    return q, tau, foot_loads(robot, virtual.sim.body_rotation(), q, tau)


def test_the_heartbeat_block_holds_the_load_and_the_same_position_as_a_position_read(standing):
    _, virtual = standing
    for servo_id in (1, 11, 18):
        block = virtual._read(servo_id, *dynamixel2.HEARTBEAT_READ)
        position = virtual._read(servo_id, dynamixel2.ADDR_PRESENT_POSITION, 4)
        assert dynamixel2.heartbeat_values(block)[1] == int.from_bytes(position, "little", signed=True)
    with pytest.raises(Exception, match="10 needed"):
        dynamixel2.heartbeat_values(bytes(4))


def test_the_present_load_is_the_simulated_servos_torque_in_the_devices_direction(standing):
    robot, virtual = standing
    _, tau, _ = _estimate(robot, virtual, _heartbeat(virtual))
    true = virtual.sim.joint_torques()
    # one count is 0.1 % of the 5 N m max torque: 5 mN m
    step = robot.spec.servo.max_torque / dynamixel2.LOAD_FULL_SCALE
    np.testing.assert_allclose(tau, true, atol=0.51 * step)
    # a standing femur holds its knee down (negative), every one, mirrored servos too
    assert np.all(tau[:, 1] < -20 * step)


def test_the_feet_loads_from_the_servos_are_the_simulators_contact_forces(standing):
    robot, virtual = standing
    _, _, loads = _estimate(robot, virtual, _heartbeat(virtual))
    contacts = virtual.sim.foot_contacts().normal_force
    weight = (robot.spec.masses.body + robot.n_legs * (robot.spec.masses.coxa + robot.spec.masses.femur
                                                       + robot.spec.masses.tibia + robot.spec.masses.foot)) * 9.81
    print("estimated", np.round(loads, 2), "simulated", np.round(contacts, 2), "weight", round(weight, 2))
    assert loads.sum() == pytest.approx(weight, rel=0.03)
    # each foot within 0.3 N of MuJoCo's own contact force (about 4.6 N each): the Present Load's
    # 5 mN m steps and the tangential forces the estimate does not separate
    np.testing.assert_allclose(loads, contacts, atol=0.3)


def test_a_limp_servo_reads_no_load_and_a_servo_not_heard_from_leaves_its_foot_unknown(standing):
    robot, virtual = standing
    load, ticks = _heartbeat(virtual)
    load[2, 1] = ticks[2, 1] = np.nan  # leg 3's femur: no reply yet
    q, _, loads = _estimate(robot, virtual, (load, ticks))
    assert np.isnan(q[2, 1]) and np.isfinite(np.delete(q.reshape(-1), 7)).all()
    assert np.isnan(loads[2]) and np.all(np.isfinite(np.delete(loads, 2)))
    servo_id = int(virtual.mapping.addresses[0, 1])
    virtual._set_torque(servo_id, False)
    try:
        virtual.sim.step(1)
        assert dynamixel2.heartbeat_values(virtual._read(servo_id, *dynamixel2.HEARTBEAT_READ))[0] == 0
    finally:
        virtual._set_torque(servo_id, True)


def test_a_mirrored_servos_load_counts_against_its_joint():
    robot = Robot.default()
    mapping = VirtualRobot(robot.spec).mapping
    load = np.full((6, 3), 100.0)  # 10 % each
    tau = joint_torques(load, mapping, 2.0)
    # the left legs' femur and tibia servos are mirrored (paper-hexapod.toml's calibration)
    np.testing.assert_array_equal(tau[:3], 0.2)
    np.testing.assert_array_equal(tau[3:, 0], 0.2)
    np.testing.assert_array_equal(tau[3:, 1:], -0.2)
    with pytest.raises(ValueError, match="max_torque"):
        joint_torques(load, mapping, 0.0)


def test_the_session_keeps_each_servos_latest_load_and_position_and_no_load_from_another_model(tmp_path):
    from hexapose.hardware.dynamixel2_session import DynamixelSession
    from hexapose.hardware.log import EventLog
    from hexapose.runtime.hardware_body import _Logs

    mapping = VirtualRobot(Robot.default().spec).mapping

    class Bus:  # the bytes the servos answered the heartbeat with
        bytes_read = 0
        data = b""

        def write(self, data):
            pass

        def read_available(self):
            out, self.data = self.data, b""
            return out

    link = Bus()
    logs = _Logs(tmp_path, EventLog(tmp_path / "events.jsonl"), ("1", "2", "3", "4", "5", "6"))
    session = DynamixelSession(link, mapping, logs, 0.0)
    session.model_numbers.update({int(i): 1060 for i in mapping.addresses.reshape(-1)})
    session.model_numbers[5] = 1020  # an XM430-W350: Present Current at 126, not a load
    for servo_id in mapping.addresses.reshape(-1):
        block = (-30 - int(servo_id)).to_bytes(2, "little", signed=True) + bytes(4) + (2000 + int(servo_id)).to_bytes(4, "little")
        link.data += dynamixel2.status_packet(int(servo_id), 0, block)
    session.poll()
    assert session.present_replies == 18
    leg, j = (int(x) for x in np.argwhere(mapping.addresses == 5)[0])
    expected_load = -30.0 - mapping.addresses
    expected_load[leg, j] = np.nan
    np.testing.assert_array_equal(session.present_load, expected_load)
    np.testing.assert_array_equal(session.present_ticks, 2000.0 + mapping.addresses)
    # each servo's Present Velocity (offset 2 of the block) and the one before, with their
    # reply times: the joints' accelerations for the rotors' share of the loads
    assert np.isnan(session.velocity_before).all() and (session.present_velocity == 0).all()
    for servo_id in mapping.addresses.reshape(-1):
        block = bytes(2) + (7 * int(servo_id)).to_bytes(4, "little", signed=True) + (2000).to_bytes(4, "little")
        link.data += dynamixel2.status_packet(int(servo_id), 0, block)
    session.poll()
    assert (session.velocity_before == 0).all()
    np.testing.assert_array_equal(session.present_velocity, 7.0 * mapping.addresses)
    assert (session.velocity_time > session.velocity_time_before).all()
    logs.close()
    # servo.csv has every reply's position and raw 126, the XM's too (both heartbeats)
    rows = (tmp_path / "servo.csv").read_text().splitlines()
    assert rows[0] == "t_s,id,error,present_position,present_load" and len(rows) == 37
    assert rows[5].split(",")[1:] == ["5", "0", "2005", "-35"]


def test_foot_forces_refuses_arrays_of_the_wrong_shape_and_reads_nan_for_a_nan_joint():
    robot = Robot.default()
    q = robot.solve(robot.stance_pose)
    with pytest.raises(ValueError, match="foot_forces takes"):
        robot.foot_forces(np.eye(3), q[:5], np.zeros((6, 3)))
    with pytest.raises(ValueError, match="not finite"):
        robot.foot_forces(np.full((3, 3), np.nan), q, np.zeros((6, 3)))
    q = q.copy()
    q[4, 2] = np.nan
    f = robot.foot_forces(np.eye(3), q, np.zeros((6, 3)))
    assert np.isnan(f[4]).all() and np.isfinite(np.delete(f, 4, axis=0)).all()
    # limp servos (no torque) hold nothing: the ground then carries part of each leg's own
    # weight, a push below the whole leg's
    m = robot.spec.masses
    leg_weight = 9.81 * (m.coxa + m.femur + m.tibia + m.foot)
    assert np.all((np.delete(f, 4, axis=0)[:, 2] > 0.0) & (np.delete(f, 4, axis=0)[:, 2] < leg_weight))
