"""Sag compensation from the robot file (docs/controller.md, "Sag compensation"): the
`[controller.sag]` table switches it on and gives the joints' identified stiffness, each key
range-checked; without the table every run is as before, to the bit; a run's own choice
(`sag=`, --sag / --no-sag) overrides the file."""

from __future__ import annotations

import re

import numpy as np
import pytest

from hexapose import Command, Controller, Robot
from hexapose.errors import FlagError, HexaposeError
from hexapose.robot import sag_model_of, sag_of
from hexapose.robot_file import RobotFileError, parse_robot_toml
from hexapose.robots import packaged_robot_path


def _robot(table: str) -> Robot:
    text = packaged_robot_path("paper-hexapod").read_text()
    return Robot(parse_robot_toml(text + "\n[controller.sag]\n" + table, "sag-test.toml"))


def _commands(controller: Controller, steps: int = 200) -> list[bytes]:
    walk = Command(velocity=(0.05, 0.0, 0.1))
    return [controller.step(walk).tobytes() for _ in range(steps)]


def test_without_the_table_a_controller_sends_the_kinematic_joints_to_the_bit():
    robot = Robot.default()
    assert robot.spec.controller.sag is False and robot.spec.controller.sag_stiffness is None
    default = Controller(robot, rate=200.0)
    assert default.sag is False
    walk = Command(velocity=(0.05, 0.0, 0.1))
    for _ in range(100):
        q = default.step(walk)
        assert q.tobytes() == default.state.joints.tobytes()


def test_compensate_true_in_the_file_is_the_same_feed_forward_as_sag_true():
    on_in_file = Controller(_robot("compensate = true\n"), rate=200.0)
    assert on_in_file.sag is True
    assert _commands(on_in_file) == _commands(Controller(Robot.default(), rate=200.0, sag=True))


def test_the_runs_choice_overrides_the_file_both_ways():
    on_in_file = _robot("compensate = true\n")
    assert sag_of(on_in_file, None) is True and sag_of(on_in_file, False) is False
    assert sag_of(Robot.default(), True) is True
    off = Controller(on_in_file, rate=200.0, sag=False)
    assert _commands(off) == _commands(Controller(Robot.default(), rate=200.0))
    with pytest.raises(FlagError):
        sag_of(on_in_file, "no")


def test_the_servo_kp_as_stiffness_gives_the_default_model_to_the_bit():
    same = _robot("compensate = true\nstiffness = [200.0, 200.0, 200.0]\n")
    assert sag_model_of(same) == sag_model_of(Robot.default())
    assert _commands(Controller(same, rate=200.0)) == _commands(Controller(Robot.default(), rate=200.0, sag=True))


def test_an_identified_stiffness_scales_each_joints_deflection_by_its_inverse():
    # the femur half as stiff, the tibia twice: their deflections double and halve, the coxa's stays
    soft = Controller(_robot("compensate = true\nstiffness = [200.0, 100.0, 400.0]\n"), rate=200.0)
    plain = Controller(Robot.default(), rate=200.0, sag=True)
    d_soft = soft.state.joint_commands - soft.state.joints
    d_plain = plain.state.joint_commands - plain.state.joints
    assert np.abs(d_plain[:, 1]).min() > 1e-4  # a femur deflection well above rounding
    np.testing.assert_allclose(d_soft[:, 0], d_plain[:, 0], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(d_soft[:, 1], 2.0 * d_plain[:, 1], rtol=1e-9)
    np.testing.assert_allclose(d_soft[:, 2], 0.5 * d_plain[:, 2], rtol=1e-9)


@pytest.mark.parametrize("table, key, words", [
    ("compensate = \"yes\"\n", "controller.sag.compensate", "true or false"),
    ("compensate = 1\n", "controller.sag.compensate", "true or false"),
    ("stiffness = [200.0, 0.0, 200.0]\n", r"controller.sag.stiffness\[1\]", "0.001 to 1e\\+06 N m/rad"),
    ("stiffness = [200.0, 200.0, -5.0]\n", r"controller.sag.stiffness\[2\]", "0.001 to 1e\\+06 N m/rad"),
    ("stiffness = [2e7, 200.0, 200.0]\n", r"controller.sag.stiffness\[0\]", "0.001 to 1e\\+06 N m/rad"),
    ("stiffness = [200.0, 200.0]\n", "controller.sag.stiffness", "array of 3"),
    ("stiffness = 200.0\n", "controller.sag.stiffness", "array of 3"),
    ("stiffness = [200.0, nan, 200.0]\n", r"controller.sag.stiffness\[1\]", ""),
    ("kp = 200.0\n", "controller.sag", "kp"),
])
def test_a_wrong_sag_table_is_refused_naming_the_key_and_the_range(table, key, words):
    with pytest.raises(RobotFileError, match=key) as info:
        _robot(table)
    assert re.search(words, str(info.value)), str(info.value)


@pytest.mark.parametrize("command", ["walk", "experiment", "drive"])
def test_the_cli_leaves_the_choice_to_the_file_unless_told_sag_or_no_sag(command):
    from hexapose.cli import build_parser

    parser = build_parser()
    assert parser.parse_args([command]).sag is None
    assert parser.parse_args([command, "--sag"]).sag is True
    assert parser.parse_args([command, "--no-sag"]).sag is False


def test_a_sweep_or_seeds_refuse_a_sag_other_than_the_files_naming_the_key():
    from hexapose.errors import HexaposeError
    from hexapose.experiment import run

    with pytest.raises(HexaposeError, match=r"\[controller.sag\] compensate = false.*single run"):
        run(sweep=("foot_radius", ["0", "0.01"]), sag=True, progress=False, out=None)
    with pytest.raises(HexaposeError, match=r"compensate = true.*single run"):
        run(robot=_robot("compensate = true\n"), seeds=2, sag=False, progress=False, out=None)


def test_a_run_on_the_robot_sends_the_compensated_targets_when_the_file_says_so():
    import pathlib

    from hexapose.hardware.settings import RunSettings
    from hexapose.run import prepare
    from hexapose.scenario import parse_scenario_toml

    scenario = parse_scenario_toml((pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text(), "s.toml")
    settings = RunSettings(servo="dynamixel2", servo_port="unused")
    plain = prepare(Robot.default(), scenario, settings)
    on = prepare(_robot("compensate = true\n"), scenario, settings)
    trajectory = plain.trajectory
    dq = Robot.default().sag_deflections(trajectory.positions, trajectory.rotations, plain.q,
                                         np.ones(plain.q.shape[:2], dtype=bool))
    assert np.abs(dq).max() > 1e-4
    assert (on.q == plain.q + dq).all()


def _tripod_plan(robot: Robot):
    from hexapose import plan_walk

    plan = plan_walk(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), distance=0.1)
    return plan, robot.solve_walk(plan, "rolling")


def test_a_handover_of_zero_is_the_instant_feed_forward_to_the_bit():
    plain, zero = Robot.default(), _robot("handover = 0.0\n")
    assert zero.spec.controller.sag_handover == 0.0
    plan, q = _tripod_plan(plain)
    a = plain.sag_deflections(plan.positions, plan.rotations, q, plan.stance)
    b = zero.sag_deflections(plan.positions, plan.rotations, q, plan.stance, plan.times)
    assert a.tobytes() == b.tobytes()


def test_a_handover_ramps_each_foots_deflection_across_its_touchdown_and_nothing_far_from_it():
    plain, ramped = Robot.default(), _robot("handover = 0.04\n")
    plan, q = _tripod_plan(plain)
    flags = plain.sag_deflections(plan.positions, plan.rotations, q, plan.stance)
    ramp = ramped.sag_deflections(plan.positions, plan.rotations, q, plan.stance, plan.times)
    stance = np.asarray(plan.stance, dtype=bool)
    times = np.asarray(plan.times)
    changes = [k for k in range(1, len(times)) if np.any(stance[k] != stance[k - 1])]
    assert len(changes) >= 4
    # farther than half the ramp from every change: the same feed-forward (shares 0 or 1)
    far = np.ones(len(times), dtype=bool)
    for k in changes:
        far &= np.abs(times - 0.5 * (times[k - 1] + times[k])) > 0.02 + 1e-9
    np.testing.assert_allclose(ramp[far], flags[far], rtol=0, atol=1e-15)
    # at each hand-over's first stance sample (x just past 1/2), the landing femur is part way
    # from its swing deflection (a few samples before) to its stance one (a few after), and
    # the deflections change by at most a fifth of that from one sample to the next
    assert np.allclose(np.diff(times), 1e-3)  # 25 samples: 25 ms, beyond the 20 ms half ramp
    inside = [k for k in changes if 25 <= k < len(times) - 25]
    assert len(inside) >= 3
    for k in inside:
        landing = np.nonzero(stance[k] & ~stance[k - 1])[0]
        for i in landing:
            before, after, at = flags[k - 25, i, 1], flags[k + 25, i, 1], ramp[k, i, 1]
            assert min(before, after) < at < max(before, after), (k, i, before, at, after)
            steps = np.abs(np.diff(ramp[k - 25:k + 25, i, 1]))
            assert steps.max() < 0.2 * abs(after - before), steps.max()


def test_a_handover_needs_the_samples_times():
    ramped = _robot("handover = 0.04\n")
    plan, q = _tripod_plan(ramped)
    with pytest.raises(HexaposeError, match="times"):
        ramped.sag_deflections(plan.positions, plan.rotations, q, plan.stance)


@pytest.mark.parametrize("table, words", [("handover = -0.01\n", "0 to 0.5 s"), ("handover = 0.6\n", "0 to 0.5 s"),
                                          ("handover = \"fast\"\n", "must be a number"),
                                          ("handover = nan\n", "must be finite")])
def test_a_wrong_handover_is_refused_naming_the_key_and_the_range(table, words):
    with pytest.raises(RobotFileError, match="controller.sag.handover") as info:
        _robot(table)
    assert words in str(info.value), str(info.value)
