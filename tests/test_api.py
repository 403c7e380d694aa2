"""The Python API: names and shapes the users rely on, consistency with independent oracles
(Pinocchio on the exported URDF), and the typed exceptions."""

from __future__ import annotations

import doctest

import numpy as np
import pinocchio
import pytest

import hexapose
from hexapose.export.urdf import robot_to_urdf, urdf_leg_prefix

GOAL = hexapose.Pose.from_euler([0, 0, 0.22], [5, 8, 5], convention="paper", degrees=True)


def random_q(robot: hexapose.Robot, rng: np.random.Generator) -> np.ndarray:
    limits = np.array([leg.limits for leg in robot.spec.legs])  # (n, 3, 2)
    return rng.uniform(limits[..., 0], limits[..., 1])


def test_forward_tips_and_centres_equal_pinocchio_on_the_exported_urdf(robot):
    model = pinocchio.buildModelFromXML(robot_to_urdf(robot.spec))
    data = model.createData()
    rng = np.random.default_rng(3)
    for _ in range(30):
        q = random_q(robot, rng)
        pose = hexapose.Pose.from_euler(rng.normal(0, 0.05, 3) + [0, 0, 0.25], rng.normal(0, 0.2, 3))
        pinocchio.forwardKinematics(model, data, q.reshape(-1))
        pinocchio.updateFramePlacements(model, data)
        fk = robot.forward(pose, q)
        for i, name in enumerate(robot.leg_names):
            prefix = urdf_leg_prefix(name)
            for frame, ours in ((f"{prefix}_foot_tip", fk.tips[i]), (f"{prefix}_foot_centre", fk.centres[i])):
                p_B = data.oMf[model.getFrameId(frame)].translation
                np.testing.assert_allclose(ours, pose.rotation @ p_B + pose.position, atol=1e-9)


def test_solve_puts_each_tip_on_its_foothold_and_corrections_move_the_centre(robot):
    for correction in hexapose.CORRECTIONS:
        q = robot.solve(GOAL, correction=correction)
        assert q.shape == (6, 3) and q.dtype == np.float64
        fk = robot.forward(GOAL, q)
        if correction == "none":
            np.testing.assert_allclose(fk.tips, robot.stance_footholds, atol=1e-12)
        else:
            # a round-foot correction puts the sphere on the ground, not the tip
            np.testing.assert_allclose(fk.centres[:, 2], robot.foot_radius, atol=1e-9 if correction != "paper" else 5e-4)
            assert np.abs(fk.tips - robot.stance_footholds).max() > 1e-4


def test_point_feet_make_all_four_corrections_identical():
    robot = hexapose.Robot.packaged("paper-hexapod-point")
    q_none = robot.solve(GOAL)
    for correction in ("paper", "holonomic", "rolling"):
        np.testing.assert_allclose(robot.solve(GOAL, correction=correction), q_none, atol=1e-12)
    traj = hexapose.plan(robot.stance_pose, GOAL, 4.0, 250.0)
    q_path = robot.solve_trajectory(traj, correction="rolling")
    np.testing.assert_allclose(q_path, robot.solve_trajectory(traj), atol=1e-12)


def test_single_pose_rolling_is_the_fine_straight_path_solution(robot):
    # the docstring promises: tracker from the stance along linear position + slerp rotation
    fine = hexapose.plan(robot.stance_pose, GOAL, 1.0, 20000.0, profile="linear", rotation="slerp")
    q_fine = robot.solve_trajectory(fine, correction="rolling")[-1]
    np.testing.assert_allclose(robot.solve(GOAL, correction="rolling"), q_fine, atol=1e-8)
    # and the rolling result depends on the path: the paper's Euler-linear path ends elsewhere
    paper_path = hexapose.plan(robot.stance_pose, GOAL, 4.0, 1000.0)
    q_paper = robot.solve_trajectory(paper_path, correction="rolling")[-1]
    assert np.abs(q_paper - q_fine).max() > 1e-6


def test_trajectory_rolling_equals_stepping_a_tracker(robot):
    traj = hexapose.plan(robot.stance_pose, GOAL, 0.5, 200.0, profile="min_jerk", rotation="slerp")
    q_batch = robot.solve_trajectory(traj, correction="rolling")
    tracker = robot.rolling_tracker(start_pose=traj.pose(0))
    np.testing.assert_allclose(tracker.contacts, robot.stance_footholds, atol=1e-15)
    np.testing.assert_allclose(tracker.joint_angles, q_batch[0], atol=0)
    for k in range(1, len(traj)):
        np.testing.assert_array_equal(tracker.step(traj.pose(k)), q_batch[k])
    # the feet rolled away from the footholds, and the centres stay R above the ground
    assert np.abs(tracker.contacts - robot.stance_footholds).max() > 1e-4
    np.testing.assert_allclose(tracker.centres[:, 2], robot.foot_radius, atol=1e-12)


def test_plan_samples_at_the_rate_and_follows_the_paper_eq25(robot):
    traj = hexapose.plan(robot.stance_pose, GOAL, 4.0, 1000.0)
    assert len(traj) == 4001 and traj.times[-1] == 4.0
    assert traj.positions.shape == (4001, 3) and traj.rotations.shape == (4001, 3, 3)
    euler = traj.euler("paper", degrees=True)
    np.testing.assert_allclose(euler, np.outer(traj.times / 4.0, [5, 8, 5]), atol=1e-10)
    np.testing.assert_allclose(traj.positions[:, 2], 0.29 - 0.07 * traj.times / 4.0, atol=1e-15)


def test_pose_euler_round_trips_and_conventions_differ():
    rng = np.random.default_rng(5)
    for convention in hexapose.CONVENTIONS:
        for _ in range(20):
            angles = rng.uniform([-3, -1.5, -3], [3, 1.5, 3])
            pose = hexapose.Pose.from_euler([0, 0, 0], angles, convention=convention)
            np.testing.assert_allclose(pose.euler(convention), angles, atol=1e-12)
    a = hexapose.Pose.from_euler([0, 0, 0], [5, 8, 5], convention="paper", degrees=True)
    b = hexapose.Pose.from_euler([0, 0, 0], [5, 8, 5], convention="ypr", degrees=True)
    assert np.abs(a.rotation - b.rotation).max() > 1e-3
    # rotation vectors round trip through Pose.from_rotvec
    np.testing.assert_allclose(hexapose.Pose.from_rotvec([0, 0, 0], a.rotvec()).rotation, a.rotation, atol=1e-14)


def test_pose_refuses_what_is_not_a_pose():
    with pytest.raises(hexapose.ShapeError):
        hexapose.Pose([0, 0])
    with pytest.raises(hexapose.HexaposeError, match="not a rotation matrix"):
        hexapose.Pose([0, 0, 0], np.diag([1.0, 1.0, 2.0]))
    with pytest.raises(hexapose.HexaposeError, match="finite"):
        hexapose.Pose([0, np.nan, 0])
    with pytest.raises(hexapose.HexaposeError, match="convention"):
        hexapose.Pose.from_euler([0, 0, 0], [0, 0, 0], convention="zyx")
    pose = hexapose.Pose([0, 0, 0.3])
    with pytest.raises(AttributeError):
        pose.position = np.zeros(3)
    with pytest.raises(ValueError):
        pose.position[0] = 1.0


def test_errors_are_typed_with_numbers_and_named_legs(robot):
    assert issubclass(hexapose.HexaposeError, ValueError)
    for cls in (hexapose.UnreachableError, hexapose.JointLimitError, hexapose.ShapeError,
                hexapose.RobotFileError, hexapose.InvalidContactError, hexapose.NotConvergedError):
        assert issubclass(cls, hexapose.HexaposeError)
    # 0.45 m up: leg "1" misses by the distance past full reach, 0.45 - 0.29 ... > 0
    with pytest.raises(hexapose.UnreachableError) as info:
        robot.solve(hexapose.Pose([0, 0, 0.45]))
    assert info.value.leg == 0 and info.value.leg_name == "1" and info.value.excess_m > 0.01
    assert str(info.value).startswith("leg 1: target out of reach by")
    # a 70 deg heading turns the coxae past their 60 deg limits
    with pytest.raises(hexapose.JointLimitError) as info:
        robot.solve(hexapose.Pose.from_euler([0, 0, 0.29], [70, 0, 0], "paper", degrees=True))
    assert info.value.joint == "coxa" and abs(info.value.max_rad - np.radians(60)) < 1e-12
    with pytest.raises(hexapose.ShapeError, match=r"\(6, 3\)"):
        robot.solve(GOAL, footholds=np.zeros((5, 3)))
    bad = robot.stance_footholds.copy()
    bad[2, 0] = np.inf
    with pytest.raises(hexapose.NonFiniteError):
        robot.solve(GOAL, footholds=bad)
    raised = robot.stance_footholds.copy()
    raised[4, 2] = 0.01
    with pytest.raises(hexapose.FootholdOffGroundError) as info:
        robot.rolling_tracker(footholds=raised)
    assert info.value.leg_name == "5" and abs(info.value.distance_m - 0.01) < 1e-15
    with pytest.raises(hexapose.HexaposeError, match="unknown correction"):
        robot.solve(GOAL, correction="exact")


def test_invalid_contact_is_raised_when_the_tibia_points_up():
    # a knee-down leg reaching a foothold above its femur joint: the tibia points upward
    text = hexapose.Robot.default().spec.text.replace('knee = "up"', 'knee = "down"')
    text = text.replace("tibia_limits_deg = [-170.0, 0.0]", "tibia_limits_deg = [0.0, 170.0]")
    # the knee-down stance bends the femur down past the knee-up limits
    spec = hexapose.robot_file.parse_robot_toml(text.replace("femur_limits_deg = [-90.0, 90.0]", "femur_limits_deg = [-170.0, 90.0]"))
    robot = hexapose.Robot(spec)
    # feet 0.3 m out from the femur joints and 0.05 m above them: the knee-down tibia
    # then rises about 33 deg above the horizontal
    below = hexapose.Pose([0, 0, -0.05])
    far = robot.stance_footholds * [1.0, 0.44 / 0.1855, 1.0]
    with pytest.raises(hexapose.InvalidContactError) as info:
        robot.solve(below, footholds=far, correction="holonomic")
    assert info.value.phi_rad > np.pi / 2


def test_tracker_state_survives_an_error(robot):
    tracker = robot.rolling_tracker()
    tracker.step(hexapose.Pose([0, 0, 0.285]))
    before = tracker.contacts.copy()
    # lifted 5 mm a step until the legs cannot follow
    with pytest.raises(hexapose.UnreachableError):
        for z in np.arange(0.29, 0.6, 0.005):
            before = tracker.contacts.copy()
            tracker.step(hexapose.Pose([0, 0, z]))
    np.testing.assert_array_equal(tracker.contacts, before)


def test_a_tracker_step_that_jumps_beyond_the_stated_bound_is_refused_and_changes_nothing(robot):
    tracker = robot.rolling_tracker()
    assert tracker.MAX_STEP_M == 0.010 and tracker.MAX_STEP_RAD == pytest.approx(np.radians(5.0))
    before = tracker.contacts.copy()
    with pytest.raises(hexapose.StepTooLargeError) as info:
        tracker.step(hexapose.Pose([0.0, 0.015, 0.29]))  # 15 mm in one step
    assert info.value.translation_m == pytest.approx(0.015) and info.value.max_translation_m == 0.010
    assert "15.00 mm" in str(info.value) and "smaller steps" in str(info.value)
    with pytest.raises(hexapose.StepTooLargeError):
        tracker.step(hexapose.Pose.from_euler([0, 0, 0.29], [6.0, 0, 0], "paper", degrees=True))
    np.testing.assert_array_equal(tracker.contacts, before)
    # the same moves in steps within the bound go through
    for y in (0.005, 0.010, 0.015):
        tracker.step(hexapose.Pose([0.0, y, 0.29]))
    # and a trajectory at a control rate too low for its motion is refused naming the time
    fast = hexapose.plan(robot.stance_pose, hexapose.Pose([0.0, 0.0, 0.24]), 1.0, 2.0)
    with pytest.raises(hexapose.StepTooLargeError) as info:
        robot.solve_trajectory(fast, correction="rolling")
    assert info.value.time_s == 0.5 and str(info.value).startswith("at t = 0.500 s (pose 0.0000 0.0000 0.2650 m")
    assert str(info.value).endswith("plan this trajectory at 6 Hz or more (it is at 2 Hz)")
    robot.solve_trajectory(hexapose.plan(robot.stance_pose, hexapose.Pose([0.0, 0.0, 0.24]), 1.0, 6.0),
                           correction="rolling")


def test_a_tracker_step_or_a_solve_given_no_pose_says_what_it_takes(robot):
    tracker = robot.rolling_tracker()
    for bad in (None, [0.0, 0.0, 0.29], np.eye(3)):
        with pytest.raises(hexapose.HexaposeError, match="takes a hexapose.Pose"):
            tracker.step(bad)
        with pytest.raises(hexapose.HexaposeError, match="takes a hexapose.Pose"):
            robot.solve(bad)
    with pytest.raises(hexapose.HexaposeError, match="takes a hexapose.Trajectory"):
        robot.solve_trajectory([GOAL])


def test_a_trajectory_error_names_the_time_from_the_trajectory_and_the_pose_there(robot):
    # 0.29 -> 0.45 m in 1.05 s at 10 Hz: the last interval is 0.05 s; the legs run out of
    # reach on the way, at the first sample the core refuses
    goal = hexapose.Pose.from_euler([0.0, 0.0, 0.45], [0.0, 4.0, 0.0], "paper", degrees=True)
    trajectory = hexapose.plan(robot.stance_pose, goal, 1.05, 10.0)
    for correction in hexapose.CORRECTIONS:
        if correction == "rolling":
            trajectory = hexapose.plan(robot.stance_pose, goal, 1.05, 1000.0)
        with pytest.raises(hexapose.UnreachableError) as info:
            robot.solve_trajectory(trajectory, correction=correction)
        e = info.value
        k = e.step
        assert e.time_s == trajectory.times[k]
        if correction != "rolling":  # the pose before solves, the one named does not
            robot.solve(trajectory.pose(k - 1), correction=correction)
        np.testing.assert_allclose(e.position_m, trajectory.positions[k], atol=1e-15)
        np.testing.assert_allclose(e.attitude_deg, trajectory.pose(k).euler("paper", degrees=True), atol=1e-12)
        z = trajectory.positions[k, 2]
        roll = trajectory.pose(k).euler("paper", degrees=True)[1]
        assert str(e).startswith(f"at t = {trajectory.times[k]:.3f} s (pose 0.0000 0.0000 {z:.4f} m, "
                                 f"heading/roll/pitch 0.000 {roll:.3f} 0.000 deg): leg "), str(e)
        assert e.leg_name in str(e) and "out of reach by" in str(e)


def test_a_zero_ground_normal_is_refused_naming_the_leg_and_a_normal_that_works(robot):
    planes = [hexapose.GroundPlane()] * robot.n_legs
    planes[3] = hexapose.GroundPlane(normal=(0.0, 0.0, 0.0))
    with pytest.raises(hexapose.HexaposeError) as info:
        robot.solve(GOAL, ground=planes)
    message = str(info.value)
    assert message.startswith("leg 4: ground plane") and "zero length" in message and "(0, 0, 1)" in message
    assert "invalid robot" not in message


def test_robot_describes_itself(robot):
    assert robot.leg_names == ("1", "2", "3", "4", "5", "6")
    assert robot.joint_names[:3] == ("1.coxa", "1.femur", "1.tibia") and len(robot.joint_names) == 18
    assert robot.stance_footholds.shape == (6, 3)
    np.testing.assert_allclose(robot.stance_pose.position, [0, 0, 0.29])
    assert robot.foot_shape == "sphere" and robot.foot_radius == 0.010
    with pytest.raises(hexapose.HexaposeError, match="packaged robots"):
        hexapose.Robot.packaged("nonexistent")


def test_leg_targets_are_the_footholds_in_each_leg_frame(robot):
    p_L = robot.leg_targets(robot.stance_pose)
    # at stance every foot is 0.0855 m straight out along its leg's x and 0.29 m down
    np.testing.assert_allclose(p_L, np.tile([0.0855, 0.0, -0.29], (6, 1)), atol=1e-15)


def test_package_docstring_example_runs():
    failures, tried = doctest.testmod(hexapose, verbose=False)[:2]
    assert tried > 0 and failures == 0
