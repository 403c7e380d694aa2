"""hexapose.Controller from Python: the core's online controller behind the bindings."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hexapose
from hexapose import Command, Controller, HexaposeError, Pose, Robot


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.default()


def _script(n: int) -> list[Command]:
    """A walk with changes of every kind: speed, turn, posture, gait, an absurd speed."""
    out = []
    for k in range(n):
        t = k / 1000.0
        if t < 1.0:
            out.append(Command(velocity=(0.08, 0.0, 0.0)))
        elif t < 2.0:
            out.append(Command(velocity=(0.05, 0.03, 0.2),
                               pose=Pose.from_euler([0.0, 0.0, 0.26], [0.05, 0.04, -0.03], "ypr")))
        elif t < 2.5:
            out.append(Command(velocity=(5.0, 0.0, 0.0), gait="ripple"))
        else:
            out.append(Command(velocity=(0.0, 0.0, 0.0)))
    return out


def test_a_scripted_command_list_run_twice_gives_bit_identical_joints(robot):
    script = _script(3000)
    runs = []
    for _ in range(2):
        c = Controller(robot, correction="rolling", gait="tripod", rate=1000.0)
        runs.append(np.array([c.step(cmd) for cmd in script]))
    assert runs[0].shape == (3000, 6, 3)
    assert np.array_equal(runs[0], runs[1])  # to the bit
    assert np.ptp(runs[0][:, :, 0]) > 0.05  # it walked: the coxae swung


def test_with_none_the_joints_are_the_inverse_kinematics_of_the_states_pose_and_contacts(robot):
    # an independent check of the binding: the (non-rolling) IK of the state's own body pose
    # and foot points reproduces the joints the step returned, swing legs included
    c = Controller(robot, correction="none", gait="tripod", rate=500.0)
    for cmd in _script(1500)[::2]:
        q = c.step(cmd)
        s = c.state
        assert np.array_equal(q, s.joints)
        q_ik = robot.solve(s.pose, footholds=s.contacts, correction="none")
        np.testing.assert_allclose(q_ik, q, atol=1e-9)


def test_stance_tips_stay_fixed_in_the_world_with_none(robot):
    c = Controller(robot, correction="none", gait="tripod", rate=1000.0)
    walk = Command(velocity=(0.08, 0.0, 0.15))
    tips_last = stance_last = None
    checked = 0
    for _ in range(2500):
        q = c.step(walk)
        s = c.state
        tips = robot.forward(s.pose, q).tips
        if tips_last is not None:
            both = s.in_stance & stance_last
            np.testing.assert_allclose(tips[both], tips_last[both], atol=1e-9)
            checked += int(both.sum())
        tips_last, stance_last = tips, s.in_stance.copy()
    assert checked > 2500 * 2  # about half the legs down at every step
    assert c.state.pose.position[0] > 0.1


def test_an_infeasible_command_is_clamped_and_reported_never_raised(robot):
    c = Controller(robot, rate=1000.0)
    c.step(Command(velocity=(10.0, 0.0, 0.0)))
    assert "speed" in c.state.clamped
    c.step(Command(velocity=(math.nan, 0.0, 0.0)))
    assert "command" in c.state.clamped
    c.step(Command(pose=Pose([0.0, 0.0, 5.0])))  # 5 m high
    assert "posture" in c.state.clamped
    assert set(c.state.clamped) <= set(hexapose.CLAMP_NAMES)
    c2 = Controller(robot, rate=1000.0)
    c2.step(Command(velocity=(0.05, 0.0, 0.0)))
    assert c2.state.clamped == []


def test_a_commands_none_fields_keep_what_was_last_commanded(robot):
    c = Controller(robot, rate=1000.0)
    for _ in range(400):
        c.step(Command(pose=Pose([0.0, 0.0, 0.25])))
    for _ in range(1500):
        c.step(Command(velocity=(0.0, 0.0, 0.0)))  # no pose: the height stays commanded
    assert c.state.posture[2] == pytest.approx(0.25, abs=1e-9)
    assert c.state.pose.position[2] == pytest.approx(0.25, abs=1e-9)


def test_the_measured_attitude_is_passed_to_the_core(robot):
    c = Controller(robot, rate=1000.0)
    assert c.state.measured_attitude is None
    R = Pose.from_euler([0, 0, 0], [0.1, 0.02, -0.03], "ypr")
    c.step(Command(), attitude=R)
    np.testing.assert_array_equal(c.state.measured_attitude, R.rotation)
    c.step(Command(), attitude=R.rotation)
    np.testing.assert_array_equal(c.state.measured_attitude, R.rotation)


def test_a_foot_never_loaded_searches_down_the_walk_waits_and_the_bound_is_reported(robot):
    # the contact signal from Python: the feet in stance are loaded, a swinging one never is
    c = Controller(robot, rate=200.0)
    go = Command(velocity=(0.05, 0.0, 0.0))
    assert not c.state.sensing
    phases, clamps = [], set()
    for _ in range(600):
        s = c.state
        c.step(go, contacts=np.asarray(s.in_stance))  # an (n_legs,) bool array
        s = c.state
        assert s.sensing
        if s.searching.any():
            phases.append(s.phase)
        clamps.update(s.clamped)
    # the feet in the air at their touchdown search down; the clock waits for them
    assert len(phases) > 10 and len(set(phases[1:10])) == 1
    # at the search's depth bound they are taken as down, and it is said
    assert "ground" in clamps and "hold" not in clamps
    assert isinstance(c.state.ground_height, float)
    c.step(go, contacts=[True] * 6)  # any sequence of truth values
    with pytest.raises(HexaposeError, match="contacts must be 6 bools"):
        c.step(go, contacts=[True] * 5)


def test_the_state_has_what_issue_11_lists(robot):
    c = Controller(robot, rate=1000.0)
    c.step(Command(velocity=(0.05, 0, 0)))
    s = c.state
    assert isinstance(s.pose, Pose)
    assert s.in_stance.dtype == bool and s.in_stance.shape == (6,)
    assert s.contacts.shape == (6, 3)
    assert isinstance(s.margin, float) and s.margin > 0.02
    assert s.clamped == []


@pytest.mark.parametrize("kwargs, words", [
    ({"gait": "gallop"}, "unknown gait"),
    ({"correction": "magic"}, "unknown correction"),
    ({"rate": -5.0}, "positive"),
    ({"limits": {"max_forward": -0.1}}, "limits.max_forward must be a finite number >= 0"),
    ({"limits": {"max_forwrd": 0.1}}, "limits.max_forwrd: unknown limit"),
    ({"limits": {"min_margin": 0.5}}, "margin"),
])
def test_a_bad_configuration_raises_a_typed_error_at_construction(robot, kwargs, words):
    with pytest.raises(HexaposeError, match=words):
        Controller(robot, **kwargs)


def test_command_fields_and_bad_velocity():
    c = Command(velocity=[0.1, 0.2, 0.3], gait="wave", step_height=0.02)
    assert c.velocity == (0.1, 0.2, 0.3) and c.gait == "wave" and c.step_height == 0.02
    assert c.posture is None and c.cycle_time is None
    with pytest.raises(hexapose.ShapeError, match="velocity"):
        Command(velocity=(0.1, 0.2))
    with pytest.raises(HexaposeError, match="unknown gait"):
        Command(gait="trot")


def _roll_pitch_deg(R: np.ndarray) -> tuple[float, float]:
    """(roll, pitch) deg of R, ypr convention (R = Rz Ry Rx)."""
    return math.degrees(math.atan2(R[2, 1], R[2, 2])), math.degrees(-math.asin(R[2, 0]))


@pytest.mark.parametrize("level", [False, True])
def test_levelling_brings_the_body_level_on_a_5_deg_slope_through_the_python_api(robot, level):
    # a plant: the controller's W lies on the ground, which is rolled 5 deg against gravity,
    # so the sensor reads R_tilt R_WB; closed through Controller.step's attitude
    R_tilt = Pose.from_euler([0, 0, 0], [0.0, 0.0, 5.0], "ypr", degrees=True).rotation
    controller = Controller(robot, correction="rolling", rate=500.0, level=level)
    stand = Command(velocity=(0.0, 0.0, 0.0))
    measured = R_tilt @ controller.state.pose.rotation
    for _ in range(1500):  # 3 s
        controller.step(stand, measured)
        measured = R_tilt @ controller.state.pose.rotation
    roll, pitch = _roll_pitch_deg(measured)
    if level:
        assert abs(roll) < 0.5 and abs(pitch) < 0.5, (roll, pitch)
        assert controller.state.clamped == []
    else:  # open loop: the body stays as the ground tilts it
        assert roll == pytest.approx(5.0, abs=1e-6) and abs(pitch) < 1e-6
    assert all(controller.state.in_stance)
