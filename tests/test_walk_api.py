"""The walking API: plan_walk's arrays, options and refusals, and solve_walk (the planner
and solver themselves are tested in crates/hexapose/tests/suite/walk.rs)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import hexapose


def test_plan_has_the_documented_shapes_and_stays_stable(robot):
    plan = hexapose.plan_walk(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), duration=3.0, rate=500.0)
    n = len(plan)
    # the walk, then the steps home: it ends standing, within a cycle and a swing of the walk
    assert plan.times[0] == 0.0 and np.all(np.diff(plan.times) == pytest.approx(1 / 500.0))
    assert 3.0 <= plan.times[-1] <= 4.5
    assert plan.positions.shape == (n, 3) and plan.rotations.shape == (n, 3, 3)
    assert plan.stance.shape == (n, 6) and plan.stance.dtype == bool
    assert plan.groups.tolist() == [0, 1, 0, 1, 0, 1] and plan.duty == 0.5
    assert plan.touchdowns.shape[1] == 5
    assert plan.stability_margin.min() >= plan.min_margin
    # three feet are always down in a tripod, and all six at the start and the end
    assert plan.stance.sum(axis=1).min() == 3
    assert plan.stance[0].all() or plan.stance[0].sum() == 3
    assert plan.stance[-1].all()
    with pytest.raises(ValueError):
        plan.positions[0, 0] = 1.0


def test_distance_sets_the_duration_so_the_body_walks_that_far(robot):
    # straight ahead the S-curve ramps are symmetric: each loses half a ramp
    plan = hexapose.plan_walk(robot, velocity=(0.04, 0.0, 0.0), distance=0.2, rate=250.0)
    np.testing.assert_allclose(plan.distance, 0.2, rtol=1e-3)
    # obliquely each axis ramps on its own, the smaller change sooner: a little further
    plan = hexapose.plan_walk(robot, velocity=(0.04, 0.02, 0.0), distance=0.2, rate=250.0)
    np.testing.assert_allclose(plan.distance, 0.2, rtol=1e-2)


def test_velocity_changes_along_the_way_and_a_posture_change_while_walking(robot):
    commands = [hexapose.VelocityCommand(0.0, forward=0.04), hexapose.VelocityCommand(2.0, forward=0.02, turn=np.radians(5))]
    goal = hexapose.Pose.from_euler([0, 0, 0.26], [0, 4, 2], "paper", degrees=True)
    plan = hexapose.plan_walk(
        robot, gait="ripple", velocity=commands, duration=5.0, rate=250.0,
        posture=hexapose.Posture(goal, start_time=0.5, duration=3.0),
    )
    end = hexapose.Pose(plan.positions[-1], plan.rotations[-1])
    heading, roll, pitch = end.euler("paper", degrees=True)
    # the posture's roll and pitch on top of the walk's turn: 5 deg/s from 2 s to the end at
    # 5 s, less half a (1 s) ramp in and half a ramp out
    assert roll == pytest.approx(4.0, abs=1e-9) and pitch == pytest.approx(2.0, abs=1e-9)
    assert heading == pytest.approx(5.0 * (3.0 - 1.0), abs=1e-6)
    assert end.position[2] == pytest.approx(0.26, abs=1e-12)


def test_refusals_name_what_is_wrong(robot):
    with pytest.raises(hexapose.UnstableWalkError) as info:
        hexapose.plan_walk(robot, duration=2.0, min_margin=0.3)
    assert info.value.required_m == 0.3 and info.value.margin_m < 0.3 and "statically stable" in str(info.value)
    with pytest.raises(hexapose.InvalidWalkError):
        hexapose.plan_walk(robot, duration=2.0, duty=0.3)
    with pytest.raises(hexapose.HexaposeError, match="gait"):
        hexapose.plan_walk(robot, gait="gallop", duration=2.0)
    with pytest.raises(hexapose.HexaposeError, match="exactly one"):
        hexapose.plan_walk(robot, duration=2.0, distance=0.1)
    # a walk that bends a joint past its limit: refused when planned, with the time and pose;
    # the plan is the walk's run with `none`, so planned unchecked it is refused the same way
    # (at the default 8 rad/s: the packaged robot's XL430 speed refuses this swing first)
    fast = hexapose.Robot(dataclasses.replace(robot.spec, calibration=None))
    deep = hexapose.Posture(hexapose.Pose([0, 0, 0.18]), start_time=0.0, duration=2.0)
    with pytest.raises(hexapose.JointLimitError, match=r"^at t = \d+\.\d{3} s \(pose .* m, heading/roll/pitch .* deg\): leg") as info:
        hexapose.plan_walk(fast, velocity=(0.06, 0, 0), duration=4.0, rate=250.0, posture=deep, check="rolling")
    planned_error = info.value
    with pytest.raises(hexapose.JointLimitError) as info:
        hexapose.plan_walk(fast, velocity=(0.06, 0, 0), duration=4.0, rate=250.0, posture=deep, check=[])
    assert info.value.time_s == planned_error.time_s == info.value.step / 250.0 > 0
    assert str(planned_error).split(";")[0] == str(info.value).split(";")[0]


# walks the planner must refuse because the controller cannot do them: (arguments, error class)
REFUSED = {
    "wave at 0.2 m/s: joints too fast": (dict(gait="wave", velocity=(0.2, 0, 0), duration=4.0), hexapose.SpeedLimitError),
    "steps longer than the legs reach": (dict(velocity=(0.4, 0, 0), cycle_time=2.0, duration=6.0, min_margin=-1.0),
                                         hexapose.SpeedLimitError),
    # no lower speed, shorter cycle or lower step passes this one: no suggestion
    "a body raised beyond the legs' reach": (
        dict(velocity=(0.05, 0, 0), duration=3.0, posture=hexapose.Posture(hexapose.Pose([0, 0, 0.42]), duration=2.0)),
        (hexapose.UnreachableError, hexapose.JointLimitError, hexapose.JointSpeedError)),
    "the paper's posture while walking a curve": (
        dict(velocity=(0.05, 0, np.radians(4)), distance=0.6,
             posture=hexapose.Posture(hexapose.Pose.from_euler([0, 0, 0.22], [5, 8, 5], "paper", degrees=True),
                                      duration=4.0, profile="linear", rotation="paper_euler")),
        (hexapose.JointSpeedError, hexapose.JointLimitError)),
}


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_plan_walk_refuses_what_solve_walk_refuses_naming_time_leg_joint_and_a_change_that_passes(robot, case):
    kwargs, error = REFUSED[case]
    with pytest.raises(error) as info:
        hexapose.plan_walk(robot, **kwargs)
    e = info.value
    assert e.time_s is not None and str(e).startswith(f"at t = {e.time_s:.3f} s (pose ")
    assert e.time_s == pytest.approx(e.step / 1000.0)
    if isinstance(e, hexapose.SpeedLimitError):
        assert 0 < e.share < 1
    else:
        assert e.leg_name in str(e)
    if isinstance(e, hexapose.JointSpeedError):
        assert e.speed_rad_s > e.max_rad_s == robot.max_joint_speed
    # each correction checked alone: refused at the same instant, or planned and then solved
    # (solve_walk runs the same controller)
    for c in hexapose.CORRECTIONS:
        try:
            plan = hexapose.plan_walk(robot, check=[c], **kwargs)
        except hexapose.HexaposeError as alone:
            assert alone.step >= e.step
            continue
        assert not _solve_fails(robot, plan, c)
    # the change suggested is one that passes
    assert ("passes:" in str(e)) == ("raised" not in case), str(e)


def _solve_fails(robot, plan, correction) -> bool:
    try:
        robot.solve_walk(plan, correction)
    except hexapose.HexaposeError:
        return True
    return False


def test_a_suggested_lower_speed_is_one_that_plans_and_solves(robot):
    with pytest.raises(hexapose.SpeedLimitError) as info:
        hexapose.plan_walk(robot, gait="wave", velocity=(0.2, 0, 0), duration=4.0)
    share = float(str(info.value).split("passes: ")[1].split("%")[0]) / 100
    assert share <= info.value.share
    plan = hexapose.plan_walk(robot, gait="wave", velocity=(0.2 * share, 0, 0), duration=4.0)
    for c in hexapose.CORRECTIONS:
        q = robot.solve_walk(plan, c)
        speed = np.abs(np.diff(q, axis=0)) / np.diff(plan.times)[:, None, None]
        assert speed.max() <= robot.max_joint_speed


def test_every_accepted_walk_solves_with_every_correction_within_the_speed_limit(robot):
    for gait in hexapose.GAITS:
        for velocity in ((0.05, 0, 0), (0.03, 0.02, 0.0), (0.04, 0.0, np.radians(6))):
            try:
                plan = hexapose.plan_walk(robot, gait=gait, velocity=velocity, duration=3.0, rate=500.0)
            except hexapose.HexaposeError:
                continue
            for c in hexapose.CORRECTIONS:
                q = robot.solve_walk(plan, c)
                speed = np.abs(np.diff(q, axis=0)) / np.diff(plan.times)[:, None, None]
                assert speed.max() <= plan.max_joint_speed, (gait, velocity, c)


def test_the_joint_speed_limit_is_the_robot_files_when_it_gives_one(robot):
    import dataclasses

    from hexapose.robot import DEFAULT_MAX_JOINT_SPEED_RAD_S
    from hexapose.robot_file import CalibrationSpec

    uncalibrated = hexapose.Robot(dataclasses.replace(robot.spec, calibration=None))
    assert uncalibrated.max_joint_speed == DEFAULT_MAX_JOINT_SPEED_RAD_S
    # the packaged robot's example calibration gives its servos' speed
    assert robot.max_joint_speed == pytest.approx(np.radians(366.0))
    slow_cal = CalibrationSpec(protocol="dynamixel2", units_per_turn=4096.0, device_limits=(0, 4095),
                               max_speed=np.radians(80.0), legs=())
    slow = hexapose.Robot(dataclasses.replace(robot.spec, calibration=slow_cal))
    assert slow.max_joint_speed == pytest.approx(np.radians(80.0))
    plan = hexapose.plan_walk(robot, velocity=(0.05, 0, 0), duration=3.0, rate=500.0)
    assert plan.max_joint_speed == robot.max_joint_speed
    # this walk's joints peak near 91 deg/s: at 80 deg/s its swings are more than the legs
    # allow (the controller's speed limit, 80 % of the joint speed for the stride)
    with pytest.raises(hexapose.SpeedLimitError, match="more than the legs allow"):
        hexapose.plan_walk(slow, velocity=(0.05, 0, 0), duration=3.0, rate=500.0)
    plan = hexapose.plan_walk(slow, velocity=(0.05, 0, 0), duration=3.0, rate=500.0, max_joint_speed=10.0)
    assert plan.max_joint_speed == 10.0


def test_a_walk_no_longer_than_its_ramps_is_refused_with_a_duration_that_moves(robot):
    for duration in (0.5, 1.0):
        with pytest.raises(hexapose.InvalidWalkError, match=r"does not move.*duration above 1 s, e\.g\. 3 s") as info:
            hexapose.plan_walk(robot, velocity=(0.05, 0, 0), duration=duration)
        assert "velocity changes" not in str(info.value)
    plan = hexapose.plan_walk(robot, velocity=(0.05, 0, 0), duration=3.0, rate=250.0)
    assert plan.distance == pytest.approx(0.05 * (3.0 - 1.0), rel=1e-6)


def test_the_plan_says_what_it_plans_ramps_inside_the_duration(robot):
    plan = hexapose.plan_walk(robot, velocity=(0.04, 0, 0), duration=6.0, rate=250.0)
    text = plan.describe()
    assert plan.distance == pytest.approx(0.20, rel=1e-3)
    assert "0.200 m planned" in text and "1.00 s ramp up" in text and "4.00 s at the commanded velocity" in text
    assert "all inside the duration" in text and ("s of steps home to a stand" in text or "standing" in text)
    assert (plan.walk_duration, plan.ramp) == (6.0, 1.0)


@pytest.mark.parametrize("kwargs, match", [
    (dict(cycle_time=0.0), "cycle_time must be > 0 s, got 0 s"),
    (dict(cycle_time=float("nan")), "cycle_time must be finite"),
    (dict(step_height=-0.01), "step_height must be >= 0 m"),
    (dict(rate=-100.0), "rate must be > 0 Hz"),
    (dict(duty=0.3), r"duty factor in \[0\.5, 1\)"),
    (dict(gait="wave", duty=0.7), r"duty factor in \[0\.8333, 1\)"),
    (dict(duty=1.0), r"duty factor in \[0\.5, 1\)"),
    (dict(cycle_time=0.002), r"a swing lasts .* less than two control periods .* give cycle_time >= 0\.004 s"),
    (dict(velocity=(float("nan"), 0, 0)), "forward must be finite"),
    (dict(velocity=(0.05, 0, 0), ramp=-1.0), "ramp must be > 0 s"),
    (dict(max_joint_speed=0.0), "max_joint_speed must be > 0 rad/s"),
    (dict(check=["fast"]), "unknown correction 'fast'"),
    (dict(velocity=[hexapose.VelocityCommand(2.5, forward=0.05)]), r"velocity change at t = 2\.5 s.*0 \.\. duration - ramp = 2 s"),
    (dict(velocity=[hexapose.VelocityCommand(0.0, forward=float("nan"))]), "VelocityCommand.forward must be finite"),
    (dict(velocity=[hexapose.VelocityCommand(1.0), hexapose.VelocityCommand(0.0)]), "in time order"),
    (dict(distance=-0.5, duration=None), "distance must be > 0 m"),
    (dict(posture=hexapose.Posture(goal=[0.0, 0.0, 0.2])), "posture must be a hexapose.Posture whose goal is a hexapose.Pose"),
    (dict(posture=hexapose.Posture(goal=hexapose.Pose([0, 0, 0.27]), duration=0.0)), "posture.duration must be > 0 s"),
    (dict(posture=hexapose.Posture(goal=hexapose.Pose([0, 0, 0.27]), start_time=float("inf"))), "posture.start_time must be finite"),
    (dict(start_pose=[0.0, 0.0, 0.29]), "start_pose must be a hexapose.Pose, got list"),
    (dict(posture=hexapose.Posture(goal=hexapose.Pose([0, 0, 0.27]), profile="cubic")), "posture.profile: unknown 'cubic'"),
    (dict(posture=hexapose.Posture(goal=hexapose.Pose([0, 0, 0.27]), rotation="squad")), "posture.rotation: unknown 'squad'"),
])
def test_bad_walk_arguments_are_refused_naming_the_value(robot, kwargs, match):
    args = dict(velocity=(0.05, 0, 0), duration=3.0)
    args.update(kwargs)
    with pytest.raises(hexapose.HexaposeError, match=match):
        hexapose.plan_walk(robot, **args)


def test_solve_walk_gives_each_correction_and_point_feet_walk_identically():
    robot = hexapose.Robot.packaged("paper-hexapod-point")
    plan = hexapose.plan_walk(robot, gait="wave", velocity=(0.03, 0, 0), duration=2.0, rate=250.0)
    q = {c: robot.solve_walk(plan, c) for c in hexapose.CORRECTIONS}
    for c in hexapose.CORRECTIONS:
        assert q[c].shape == (len(plan), 6, 3)
        np.testing.assert_array_equal(q[c], q["none"])
    sphere = hexapose.Robot.default()
    plan = hexapose.plan_walk(sphere, gait="wave", velocity=(0.03, 0, 0), duration=2.0, rate=250.0)
    assert np.abs(sphere.solve_walk(plan, "rolling") - sphere.solve_walk(plan, "none")).max() > 1e-4


def test_a_step_height_beyond_the_legs_length_is_refused_in_words(robot):
    with pytest.raises(hexapose.HexaposeError, match=r"step_height 1e\+308 m is more than the legs are long "
                                                     r"\(femur \+ tibia 0\.4 m\)"):
        hexapose.plan_walk(robot, velocity=(0.05, 0, 0), duration=3.0, step_height=1e308)
    # at the legs' length the check passes on to the planner's own (reach, limits)
    with pytest.raises(hexapose.HexaposeError) as info:
        hexapose.plan_walk(robot, velocity=(0.05, 0, 0), duration=3.0, step_height=0.4)
    assert "more than the legs are long" not in str(info.value)
