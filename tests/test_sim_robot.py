"""The simulated robot: it stands on the stance angles, its readouts mean what
they say, it is deterministic, and the IMU model is seeded and exact at zero noise."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from hexapose.robot_file import load_robot_file
from hexapose.robots import packaged_robot_names, packaged_robot_path
from hexapose.sim import Imu, ImuSettings, SimRobot, SimWarningError
from hexapose.sim.mjcf import foot_geom_names

GRAVITY = 9.81


def paper_stance_q() -> np.ndarray:
    """(6, 3) rad: the paper robot's stance joint angles, derived by hand.

    Every leg is the same at the stance: the foothold is 0.1855 - 0.100 = 0.0855 m
    out from the coxa joint and 0.29 m below it, so with the coxa L1 = 0.04 m it
    is r = 0.0455 m out from the femur joint, z = -0.29 m; with L2 = 0.12 m and
    L3 = 0.28 m (knee up):
        theta3 = -acos((r^2 + z^2 - L2^2 - L3^2) / (2 L2 L3))
        theta2 = atan2(z, r) - atan2(L3 sin theta3, L2 + L3 cos theta3)
        theta1 = 0
    about (0, -9.43, -95.66) deg. Once `hexapose._core` exists,
    `hexapose.Robot.default().solve(pose)` replaces this.
    """
    L2, L3, r, z = 0.12, 0.28, 0.0455, -0.29
    theta3 = -math.acos((r * r + z * z - L2 * L2 - L3 * L3) / (2 * L2 * L3))
    theta2 = math.atan2(z, r) - math.atan2(L3 * math.sin(theta3), L2 + L3 * math.cos(theta3))
    return np.tile([0.0, theta2, theta3], (6, 1))


def _paper_spec(name: str = "paper-hexapod"):
    spec = load_robot_file(packaged_robot_path(name))
    # the hand derivation above assumes exactly this geometry
    for leg, foothold in zip(spec.legs, spec.stance.footholds):
        assert (leg.coxa_length, leg.femur_length, leg.tibia_length) == (0.04, 0.12, 0.28)
        assert abs(foothold[1] - leg.p_BO[1]) == pytest.approx(0.0855, abs=1e-12)
        assert foothold[0] == leg.p_BO[0]
    assert spec.stance.body_position[2] == 0.29
    return spec


def _standing_robot(name: str = "paper-hexapod", settle_s: float = 1.0):
    spec = _paper_spec(name)
    robot = SimRobot(spec)
    robot.reset(paper_stance_q(), spec.stance.body_position, np.eye(3))
    report = robot.settle(settle_s)
    return spec, robot, report


def test_hand_derived_stance_is_the_documented_angle():
    np.testing.assert_allclose(np.degrees(paper_stance_q()[0]), [0.0, -9.43, -95.66], atol=0.005)


@pytest.mark.parametrize("name", packaged_robot_names())
def test_robot_settles_at_stance_height_on_six_loaded_feet_carrying_its_weight(name):
    spec, robot, report = _standing_robot(name)
    assert report.still_after is not None and report.still_after < 0.5, report
    assert report.linear_speed < 1e-4 and report.angular_speed < 1e-3, report
    # the servos sag and round feet push up by a fraction of a millimetre
    assert abs(robot.body_position()[2] - 0.29) < 0.003
    np.testing.assert_allclose(robot.body_position()[:2], 0.0, atol=1e-3)
    contacts = robot.foot_contacts()
    assert contacts.in_contact.all()
    assert np.all(contacts.normal_force > 1.0), contacts.normal_force
    weight = robot.total_mass * GRAVITY
    assert contacts.normal_force.sum() == pytest.approx(weight, rel=0.02)
    # at rest nothing pushes sideways: the friction forces cancel out
    np.testing.assert_allclose(contacts.tangential_force_W.sum(axis=0), 0.0, atol=0.02 * weight)
    assert robot.warnings() == {}


def test_sphere_contact_point_is_on_the_ground_below_the_foot_centre():
    # a sphere touches a plane right below its centre, wherever the tibia points;
    # this also pins the sign and frame of the contact readout
    spec, robot, _ = _standing_robot()
    contacts = robot.foot_contacts()
    centres_W = robot.data.geom_xpos[robot.foot_geom_ids]
    np.testing.assert_allclose(contacts.p_WA[:, :2], centres_W[:, :2], atol=1e-4)
    np.testing.assert_allclose(contacts.p_WA[:, 2], 0.0, atol=1e-4)
    # and the stance tibia is 15 deg off vertical, so the contact is R sin(15 deg)
    # = 2.6 mm outside the tip's foothold, not at it
    offset = np.abs(contacts.p_WA[:, 1]) - np.abs(spec.stance.footholds[:, 1])
    np.testing.assert_allclose(offset, spec.foot.radius * math.sin(math.radians(15.0)),
                               atol=5e-4)


def test_foot_geom_ids_are_in_leg_order():
    spec = _paper_spec()
    robot = SimRobot(spec)
    assert [robot.model.geom(int(g)).name for g in robot.foot_geom_ids] == foot_geom_names(spec)


def test_servo_torque_is_kp_position_error_plus_kd_velocity_error():
    spec = _paper_spec()
    robot = SimRobot(spec)
    q = paper_stance_q()
    robot.reset(q, spec.stance.body_position, np.eye(3))
    rng = np.random.default_rng(3)
    qd = rng.uniform(-0.5, 0.5, size=(6, 3))
    robot.data.qvel[robot._dof_adr] = qd.reshape(-1)
    q_des = q + rng.uniform(-0.005, 0.005, size=(6, 3))
    qd_des = rng.uniform(-0.5, 0.5, size=(6, 3))
    robot.command(q_des, qd_des)
    mujoco.mj_forward(robot.model, robot.data)
    expected = spec.servo.kp * (q_des - q) + spec.servo.damping * (qd_des - qd)
    assert np.all(np.abs(expected) < spec.servo.max_torque)  # not saturated
    np.testing.assert_allclose(robot.joint_torques(), expected, rtol=0, atol=1e-9)


def test_servo_torque_saturates_at_max_torque():
    spec = _paper_spec()
    robot = SimRobot(spec)
    q = paper_stance_q()
    robot.reset(q, spec.stance.body_position, np.eye(3))
    robot.command(q + 0.5)
    mujoco.mj_forward(robot.model, robot.data)
    np.testing.assert_allclose(robot.joint_torques(), spec.servo.max_torque, rtol=0, atol=1e-12)


def test_state_readouts_equal_the_model_sensors_and_the_reset_pose():
    spec = _paper_spec()
    robot = SimRobot(spec)
    # R_WB: a rotation about a skew axis, built with MuJoCo, not our own formula
    quat = np.empty(4)
    mujoco.mju_axisAngle2Quat(quat, np.array([0.3, -0.5, 0.8]) / math.sqrt(0.98), 0.4)
    R_WB = np.empty(9)
    mujoco.mju_quat2Mat(R_WB, quat)
    R_WB = R_WB.reshape(3, 3)
    p_WB = np.array([0.1, -0.2, 0.35])
    robot.reset(paper_stance_q(), p_WB, R_WB)
    np.testing.assert_allclose(robot.body_rotation(), R_WB, atol=1e-15)
    np.testing.assert_array_equal(robot.body_position(), p_WB)
    np.testing.assert_allclose(robot.joint_angles(), paper_stance_q(), atol=0)
    robot.data.qvel[3:6] = [0.2, -0.1, 0.4]
    mujoco.mj_forward(robot.model, robot.data)
    # framequat is in MuJoCo's order w, x, y, z; the w of a 0.4 rad turn is cos(0.2)
    sensor_quat = robot.data.sensor("imu_quat").data
    np.testing.assert_allclose(sensor_quat, robot.body_quat_wxyz(), atol=1e-15)
    assert robot.body_quat_wxyz()[0] == pytest.approx(math.cos(0.2), abs=1e-15)
    np.testing.assert_allclose(robot.data.sensor("imu_gyro").data,
                               robot.body_angular_velocity(), atol=1e-15)


def _run(seed_noise: bool = False) -> np.ndarray:
    spec = _paper_spec()
    robot = SimRobot(spec)
    q0 = paper_stance_q()
    robot.reset(q0, spec.stance.body_position, np.eye(3))
    states = []
    for k in range(400):
        # a small wave on every joint: motion, contacts changing load
        t = k * 0.001
        robot.command(q0 + 0.05 * math.sin(2 * math.pi * 2 * t),
                      np.full((6, 3), 0.05 * 2 * math.pi * 2 * math.cos(2 * math.pi * 2 * t)))
        robot.step(2)
        states.append(np.concatenate([robot.data.qpos, robot.data.qvel]))
    return np.array(states)


def test_repeated_runs_are_bit_identical():
    first, second = _run(), _run()
    assert np.array_equal(first, second)
    assert np.ptp(first[:, 2]) > 1e-4  # it did move


def test_warnings_are_reported_and_raised(tmp_path, monkeypatch):
    # MuJoCo appends every warning to MUJOCO_LOG.TXT in the working directory
    monkeypatch.chdir(tmp_path)
    spec = _paper_spec()
    robot = SimRobot(spec)
    robot.reset(paper_stance_q(), spec.stance.body_position, np.eye(3))
    robot.data.qvel[0] = np.nan  # MuJoCo resets the state and warns BADQVEL
    robot.step()
    assert "mjWARN_BADQVEL" in robot.warnings()
    with pytest.raises(SimWarningError, match="mjWARN_BADQVEL"):
        robot.raise_on_warnings()


def test_commands_of_the_wrong_shape_are_refused():
    robot = SimRobot(_paper_spec())
    with pytest.raises(ValueError, match=r"q_des must have shape \(6, 3\)"):
        robot.command(np.zeros(18))
    with pytest.raises(ValueError, match="finite"):
        robot.command(np.full((6, 3), np.nan))


def _imu_sequence(settings: ImuSettings, n: int = 20) -> np.ndarray:
    spec, robot, _ = _standing_robot(settle_s=0.05)
    imu = Imu(settings)
    out = []
    for _ in range(n):
        robot.step(2)
        out.append(imu.read(robot).R_WB)
    return np.array(out)


def test_imu_noise_with_a_seed_repeats_and_another_seed_differs():
    a = _imu_sequence(ImuSettings(noise_deg=(0.5, 0.5, 0.5), seed=7))
    b = _imu_sequence(ImuSettings(noise_deg=(0.5, 0.5, 0.5), seed=7))
    c = _imu_sequence(ImuSettings(noise_deg=(0.5, 0.5, 0.5), seed=8))
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_imu_without_noise_or_bias_returns_the_exact_body_orientation():
    spec, robot, _ = _standing_robot(settle_s=0.05)
    imu = Imu(ImuSettings())
    robot.step(3)
    reading = imu.read(robot)
    assert np.array_equal(reading.R_WB, robot.body_rotation())
    assert np.array_equal(reading.quat_wxyz, robot.body_quat_wxyz())
    assert np.array_equal(reading.angular_velocity_B, robot.body_angular_velocity())
    assert reading.time == robot.time


@pytest.mark.parametrize("bias_deg, axis_B, sign", [
    ((2.0, 0.0, 0.0), 2, 1.0),   # heading about body z
    ((0.0, 2.0, 0.0), 0, 1.0),   # roll about body x (forward)
    ((0.0, 0.0, 2.0), 1, -1.0),  # paper pitch about body -y
])
def test_imu_bias_is_a_rotation_about_the_named_body_axis(bias_deg, axis_B, sign):
    spec, robot, _ = _standing_robot(settle_s=0.05)
    reading = Imu(ImuSettings(bias_deg=bias_deg)).read(robot)
    R_error = robot.body_rotation().T @ reading.R_WB  # in B
    angle = math.radians(2.0)
    # a rotation about a coordinate axis keeps that axis and turns the other two
    np.testing.assert_allclose(R_error[:, axis_B], np.eye(3)[axis_B], atol=1e-12)
    i, j = (axis_B + 1) % 3, (axis_B + 2) % 3
    assert R_error[j, i] == pytest.approx(sign * math.sin(angle), abs=1e-12)
    assert R_error[i, i] == pytest.approx(math.cos(angle), abs=1e-12)


def test_imu_settings_refuse_negative_noise():
    with pytest.raises(ValueError, match="noise_deg"):
        ImuSettings(noise_deg=(-1.0, 0.0, 0.0))


def test_a_lifted_foot_reports_no_contact_and_the_others_carry_the_weight():
    spec, robot, _ = _standing_robot(settle_s=0.2)
    q = paper_stance_q()
    q[1, 1] += 0.3  # raise the right middle leg's knee: its foot leaves the ground
    robot.command(q)
    robot.step(int(0.3 / robot.timestep))
    contacts = robot.foot_contacts()
    assert not contacts.in_contact[1]
    assert contacts.normal_force[1] == 0.0
    assert np.all(np.isnan(contacts.p_WA[1]))
    others = np.delete(np.arange(6), 1)
    assert contacts.in_contact[others].all()
    assert contacts.normal_force.sum() == pytest.approx(robot.total_mass * GRAVITY, rel=0.02)
