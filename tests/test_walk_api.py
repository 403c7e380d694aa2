"""The walking API: plan_walk's arrays, options and refusals, and solve_walk (the planner
and solver themselves are tested in crates/hexapose/tests/walk.rs)."""

from __future__ import annotations

import numpy as np
import pytest

import hexapose


def test_plan_has_the_documented_shapes_and_stays_stable(robot):
    plan = hexapose.plan_walk(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), duration=3.0, rate=500.0)
    n = len(plan)
    # the walk, a stop cycle, and the last swing: 3 + 1 + 0.5 s at 500 Hz
    assert n == 4.5 * 500 + 1 and plan.times[-1] == pytest.approx(4.5)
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
    plan = hexapose.plan_walk(robot, velocity=(0.04, 0.02, 0.0), distance=0.2, rate=250.0)
    np.testing.assert_allclose(plan.distance, 0.2, rtol=1e-6)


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
    # a walk that bends a joint past its limit: refused by the solver, with the time
    deep = hexapose.Posture(hexapose.Pose([0, 0, 0.18]), start_time=0.0, duration=2.0)
    plan = hexapose.plan_walk(robot, velocity=(0.06, 0, 0), duration=4.0, rate=250.0, posture=deep)
    with pytest.raises(hexapose.JointLimitError, match=r"^at t = \d+\.\d{3} s: leg") as info:
        robot.solve_walk(plan, "rolling")
    assert info.value.time_s > 0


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
