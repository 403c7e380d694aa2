"""Scenario files: the packaged ones hold the paper's experiment, and every
validation error is reached with a message naming file, key and problem."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexapose.robot_file import load_robot_file
from hexapose.robots import packaged_robot_path
from hexapose.scenario import (ScenarioFileError, load_scenario_file, parse_scenario_toml)
from hexapose.scenarios import (DEFAULT_SCENARIO, packaged_scenario_names,
                                packaged_scenario_path)
from hexapose.sim import ImuSettings, SimSettings

PAPER = packaged_scenario_path("paper").read_text(encoding="utf-8")


def test_packaged_scenarios_are_the_paper_its_variants_and_the_relative_one():
    assert packaged_scenario_names() == ["lower-and-tilt", "paper", "paper-hardware", "paper-min-jerk"]
    assert DEFAULT_SCENARIO == "paper"


@pytest.mark.parametrize("name", ["paper", "paper-min-jerk", "paper-hardware"])
def test_packaged_scenario_holds_the_papers_experiment(name):
    s = load_scenario_file(packaged_scenario_path(name))
    assert s.name == name
    # paper section 3: level at 0.29 m to 0.22 m with heading 5, roll 8, pitch 5 deg, 4 s
    np.testing.assert_array_equal(s.start.position, [0.0, 0.0, 0.29])
    np.testing.assert_array_equal(s.start.attitude, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(s.goal.position, [0.0, 0.0, 0.22])
    np.testing.assert_allclose(s.goal.attitude, np.radians([5.0, 8.0, 5.0]), rtol=0, atol=0)
    assert s.start.convention == s.goal.convention == "paper"
    assert s.motion.duration == 4.0
    assert s.motion.control_rate == 1000.0
    assert (s.motion.settle, s.motion.hold) == (1.0, 0.5)
    assert s.motion.corrections == ("none", "paper", "holonomic", "rolling")
    assert s.motion.n_motion_steps == 4000
    if name == "paper-hardware":  # its servo and sensor: tests/test_hardware_preset.py
        assert s.sim.hardware_servo and not s.sensor.is_live
    else:
        assert s.sim == SimSettings(timestep=0.0005)
        assert s.sensor == ImuSettings()
    assert s.physics_steps_per_control == 2
    assert s.text == packaged_scenario_path(name).read_text(encoding="utf-8")
    expected = {"paper": ("linear", "paper_euler"), "paper-min-jerk": ("min_jerk", "slerp"),
                "paper-hardware": ("linear", "paper_euler")}
    assert (s.motion.profile, s.motion.rotation) == expected[name]


def test_scenario_arrays_are_read_only():
    s = parse_scenario_toml(PAPER)
    with pytest.raises(ValueError):
        s.goal.position[0] = 1.0


def test_missing_start_means_the_robot_stance():
    text = _drop_table(PAPER, "start")
    s = parse_scenario_toml(text)
    assert s.start is None
    robot = load_robot_file(packaged_robot_path("paper-hexapod"))
    start = s.start_pose(robot)
    np.testing.assert_array_equal(start.position, robot.stance.body_position)
    assert start.convention == robot.stance.attitude_convention


def test_optional_tables_may_be_left_out():
    text = _drop_table(_drop_table(_drop_table(PAPER, "start"), "sim"), "sensor")
    s = parse_scenario_toml(text.replace('description = "The paper\'s experiment: lower and '
                                         'tilt the body in 4 s on flat ground"   # optional\n', ""))
    assert s.sim == SimSettings() and s.sensor == ImuSettings() and s.description == ""


def test_sim_and_sensor_overrides_are_read():
    text = PAPER.replace("timestep = 0.0005", 'timestep = 0.00025\nsolref = [0.004, 0.8]\n'
                                              'condim = 6\nintegrator = "RK4"')
    text = text.replace("noise_deg = [0.0, 0.0, 0.0]", "noise_deg = [0.1, 0.2, 0.3]")
    text = text.replace("seed = 0", "seed = 42")
    s = parse_scenario_toml(text)
    assert s.sim == SimSettings(timestep=0.00025, solref=(0.004, 0.8), condim=6,
                                integrator="RK4")
    assert s.physics_steps_per_control == 4
    assert s.sensor == ImuSettings(noise_deg=(0.1, 0.2, 0.3), seed=42)


def _drop_table(text: str, table: str) -> str:
    """The text without `[table]` and its lines up to the next table."""
    out, skipping = [], False
    for line in text.splitlines(keepends=True):
        if line.startswith("["):
            skipping = line.strip() == f"[{table}]"
        if not skipping:
            out.append(line)
    return "".join(out)


def _replace(old: str, new: str):
    def edit(text: str) -> str:
        assert old in text, old
        return text.replace(old, new, 1)
    return edit


# (edit of the paper scenario, dotted key in the message, problem in the message)
BAD = {
    "toml-syntax": (_replace("duration = 4.0", "duration = = 4.0"), "", "TOML syntax error"),
    "schema-version": (_replace("schema = 1", "schema = 2"), "schema", "unsupported schema"),
    "unknown-top-key": (_replace("schema = 1", "schema = 1\ncolour = 3"), "colour",
                        "unknown key"),
    "unknown-motion-key": (_replace("hold = 0.5", "hold = 0.5\nspeed = 2.0"), "motion.speed",
                           "unknown key"),
    "missing-goal": (lambda t: _drop_table(t, "goal"), "goal", "missing key"),
    "missing-duration": (_replace("duration = 4.0", ""), "motion.duration", "missing key"),
    "missing-convention": (_replace('convention = "paper"             #', "#"),
                           "start.convention", "missing key"),
    "name-not-string": (_replace('name = "paper"', "name = 3"), "name", "must be a string"),
    "duration-string": (_replace("duration = 4.0", 'duration = "4 s"'), "motion.duration",
                        "must be a number"),
    "duration-bool": (_replace("duration = 4.0", "duration = true"), "motion.duration",
                      "must be a number"),
    "duration-zero": (_replace("duration = 4.0", "duration = 0.0"), "motion.duration",
                      "must be > 0"),
    "duration-negative": (_replace("duration = 4.0", "duration = -1.0"), "motion.duration",
                          "must be > 0"),
    "duration-nan": (_replace("duration = 4.0", "duration = nan"), "motion.duration",
                     "must be finite"),
    "rate-zero": (_replace("control_rate = 1000.0", "control_rate = 0.0"),
                  "motion.control_rate", "must be > 0"),
    "rate-inf": (_replace("control_rate = 1000.0", "control_rate = inf"),
                 "motion.control_rate", "must be finite"),
    "rate-not-whole-steps": (_replace("control_rate = 1000.0", "control_rate = 700.0"),
                             "motion.control_rate", "whole number"),
    "rate-faster-than-physics": (_replace("control_rate = 1000.0", "control_rate = 4000.0"),
                                 "motion.control_rate", "whole number >= 1"),
    "settle-negative": (_replace("settle = 1.0", "settle = -0.1"), "motion.settle",
                        "must be >= 0"),
    "hold-negative": (_replace("hold = 0.5", "hold = -0.5"), "motion.hold", "must be >= 0"),
    "unknown-profile": (_replace('profile = "linear"', 'profile = "cubic"'), "motion.profile",
                        "unknown value 'cubic'"),
    "unknown-rotation": (_replace('rotation = "paper_euler"', 'rotation = "squad"'),
                         "motion.rotation", "unknown value 'squad'"),
    "unknown-convention": (_replace('convention = "paper"\n\n[motion]',
                                    'convention = "rpy"\n\n[motion]'),
                           "goal.convention", "unknown value 'rpy'"),
    "unknown-correction": (_replace('"holonomic", "rolling"]', '"holonomic", "magic"]'),
                           "motion.corrections[3]", "unknown correction 'magic'"),
    "repeated-correction": (_replace('"holonomic", "rolling"]', '"holonomic", "none"]'),
                            "motion.corrections[3]", "repeats 'none'"),
    "empty-corrections": (_replace('corrections = ["none", "paper", "holonomic", "rolling"]',
                                   "corrections = []"), "motion.corrections", "non-empty"),
    "correction-not-string": (_replace('["none", "paper"', '[1, "paper"'),
                              "motion.corrections[0]", "must be a string"),
    "position-short": (_replace("position = [0.0, 0.0, 0.22]", "position = [0.0, 0.22]"),
                       "goal.position", "array of 3 numbers, got 2"),
    "attitude-not-array": (_replace("attitude_deg = [5.0, 8.0, 5.0]", "attitude_deg = 5.0"),
                           "goal.attitude_deg", "must be an array of 3 numbers"),
    "attitude-nan": (_replace("attitude_deg = [5.0, 8.0, 5.0]", "attitude_deg = [5.0, nan, 5.0]"),
                     "goal.attitude_deg[1]", "must be finite"),
    "start-not-table": (lambda t: "start = 1\n" + _drop_table(t, "start"), "start",
                        "must be a table"),
    "sim-unknown-key": (_replace("timestep = 0.0005", "timestep = 0.0005\ngravity = 1.0"),
                        "sim.gravity", "unknown key"),
    "sim-timestep-zero": (_replace("timestep = 0.0005", "timestep = 0.0"), "sim.timestep",
                          "must be > 0"),
    "sim-integrator": (_replace("timestep = 0.0005", 'timestep = 0.0005\nintegrator = "rk45"'),
                       "sim.integrator", "unknown value 'rk45'"),
    "sim-condim": (_replace("timestep = 0.0005", "timestep = 0.0005\ncondim = 2"),
                   "sim.condim", "must be one of 1, 3, 4, 6"),
    "sim-solref-range": (_replace("timestep = 0.0005", "timestep = 0.0005\nsolref = [-0.002, 1.0]"),
                         "sim.solref", "time constant > 0"),
    "sim-solimp-length": (_replace("timestep = 0.0005", "timestep = 0.0005\nsolimp = [0.9, 0.95]"),
                          "sim.solimp", "array of 5 numbers, got 2"),
    "sensor-unknown-key": (_replace("seed = 0", "seed = 0\ndrift_deg = 1.0"),
                           "sensor.drift_deg", "unknown key"),
    "sensor-noise-negative": (_replace("noise_deg = [0.0, 0.0, 0.0]",
                                       "noise_deg = [0.0, -0.1, 0.0]"),
                              "sensor.noise_deg[1]", "must be >= 0 (a standard deviation), got -0.1"),
    "goal-under-the-ground": (_replace("position = [0.0, 0.0, 0.22]", "position = [0.0, 0.0, -0.22]"),
                              "goal.position[2]", "above the ground"),
    "attitude-in-radians-by-mistake": (_replace("attitude_deg = [5.0, 8.0, 5.0]", "attitude_deg = [5.0, 800.0, 5.0]"),
                                       "goal.attitude_deg[1]", "800.0 deg is beyond"),
    "offset-without-relative-to": (_replace("position = [0.0, 0.0, 0.22]", "position_offset = [0.0, 0.0, -0.07]"),
                                   "goal.position_offset", 'goes with relative_to = "stance"'),
    "relative-to-unknown": (_replace("position = [0.0, 0.0, 0.22]", 'relative_to = "start"'),
                            "goal.relative_to", "unknown value 'start'"),
    "relative-with-absolute-position": (_replace("position = [0.0, 0.0, 0.22]", 'relative_to = "stance"\nposition = [0.0, 0.0, 0.22]'),
                                        "goal.position", "unknown key"),
    "relative-ratio-zero": (_replace("position = [0.0, 0.0, 0.22]", 'relative_to = "stance"\nheight_ratio = 0.0'),
                            "goal.height_ratio", "must be > 0"),
    "relative-offset-nan": (_replace("position = [0.0, 0.0, 0.22]", 'relative_to = "stance"\nposition_offset = [0.0, nan, 0.0]'),
                            "goal.position_offset[1]", "must be finite"),
    "relative-attitude-without-convention": (
        _replace('position = [0.0, 0.0, 0.22]\nattitude_deg = [5.0, 8.0, 5.0]\nconvention = "paper"',
                 'relative_to = "stance"\nattitude_deg = [5.0, 8.0, 5.0]'),
        "goal.convention", "attitude_deg needs its convention"),
    "sensor-seed-float": (_replace("seed = 0", "seed = 1.5"), "sensor.seed",
                          "must be an integer"),
    "sensor-seed-negative": (_replace("seed = 0", "seed = -3"), "sensor.seed", "must be >= 0"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenario_is_refused_naming_file_key_and_problem(case):
    edit, key, problem = BAD[case]
    text = edit(PAPER)
    with pytest.raises(ScenarioFileError) as info:
        parse_scenario_toml(text, source="bad.toml")
    message = str(info.value)
    assert "\n" not in message
    prefix = f"bad.toml: {key}: " if key else "bad.toml: "
    assert message.startswith(prefix), message
    assert problem in message, message


def test_scenario_file_error_is_a_value_error():
    assert issubclass(ScenarioFileError, ValueError)


def test_missing_and_non_utf8_files_are_refused(tmp_path):
    with pytest.raises(ScenarioFileError, match="file not found"):
        load_scenario_file(tmp_path / "nope.toml")
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(PAPER.encode("utf-8").replace(b"paper", "pap\u00e9r".encode("latin-1"), 1))
    with pytest.raises(ScenarioFileError, match="not UTF-8"):
        load_scenario_file(bad)
    with pytest.raises(ScenarioFileError, match="is a directory"):
        load_scenario_file(tmp_path)


def test_loaded_file_keeps_its_source_path():
    path = packaged_scenario_path("paper")
    s = load_scenario_file(path)
    assert s.source == path.resolve()
    assert math.isclose(s.motion.control_period, 0.001)


# --- poses relative to the robot's stance ------------------------------------------------------


def _scaled_robot(k: float, name: str | None = None):
    """The default robot with every length scaled by `k` (root joints, links, foot, stance),
    angles and limits as they are: the same robot at another size."""
    import dataclasses

    from hexapose import Robot

    spec = Robot.default().spec
    legs = tuple(dataclasses.replace(leg, p_BO=leg.p_BO * k, coxa_length=leg.coxa_length * k,
                                     femur_length=leg.femur_length * k, tibia_length=leg.tibia_length * k)
                 for leg in spec.legs)
    stance = dataclasses.replace(spec.stance, body_position=spec.stance.body_position * k,
                                 footholds=spec.stance.footholds * k)
    foot = dataclasses.replace(spec.foot, radius=spec.foot.radius * k)
    return Robot(dataclasses.replace(spec, name=name or f"paper-hexapod-x{k:g}", legs=legs, stance=stance, foot=foot))


def test_a_relative_goal_is_the_stance_scaled_offset_and_turned_in_the_body_frame():
    from hexapose import Pose, Robot

    text = _replace('position = [0.0, 0.0, 0.22]\nattitude_deg = [5.0, 8.0, 5.0]\nconvention = "paper"',
                    'relative_to = "stance"\nheight_ratio = 0.5\nposition_offset = [0.01, -0.02, 0.03]\n'
                    'attitude_deg = [0.0, 10.0, 0.0]\nconvention = "paper"')(PAPER)
    s = parse_scenario_toml(text)
    assert s.goal.relative_to == "stance" and not s.is_relative  # the start is absolute
    robot = Robot.default()
    # a stance turned to heading 30 deg: the roll is about the turned body's own x axis
    import dataclasses

    stance = dataclasses.replace(robot.spec.stance, body_attitude=np.radians([30.0, 0.0, 0.0]),
                                 attitude_convention="paper")
    spec = dataclasses.replace(robot.spec, stance=stance)
    goal = s.goal_pose(spec)
    np.testing.assert_allclose(goal.position, [0.01, -0.02, 0.29 * 0.5 + 0.03], atol=1e-15)
    R = Pose.from_euler(goal.position, goal.attitude, goal.convention).rotation
    expected = (Pose.from_euler([0, 0, 0], [30.0, 0.0, 0.0], "paper", degrees=True).rotation
                @ Pose.from_euler([0, 0, 0], [0.0, 10.0, 0.0], "paper", degrees=True).rotation)
    np.testing.assert_allclose(R, expected, atol=1e-12)
    np.testing.assert_allclose(np.degrees(goal.attitude), [30.0, 10.0, 0.0], atol=1e-9)


def test_lower_and_tilt_is_the_papers_motion_on_the_papers_robot():
    from hexapose import Robot

    relative = load_scenario_file(packaged_scenario_path("lower-and-tilt"))
    paper = load_scenario_file(packaged_scenario_path("paper"))
    assert relative.is_relative and not paper.is_relative
    robot = Robot.default()
    for pick in ("start_pose", "goal_pose"):
        a, b = getattr(relative, pick)(robot.spec), getattr(paper, pick)(robot.spec)
        np.testing.assert_allclose(a.position, b.position, atol=0.0005)  # 0.76 * 0.29 = 0.2204 m
        np.testing.assert_allclose(a.attitude, b.attitude, atol=1e-12)
    assert relative.motion.duration == paper.motion.duration


@pytest.mark.parametrize("robot_name", ["paper-hexapod", "paper-hexapod-cylinder", "paper-hexapod-point",
                                        "scaled-0.6", "scaled-1.5"])
def test_lower_and_tilt_solves_with_every_correction_on_every_packaged_and_a_scaled_robot(robot_name):
    from hexapose import CORRECTIONS, Robot
    from hexapose.scenario import plan_for

    robot = (_scaled_robot(float(robot_name.split("-")[1]), robot_name) if robot_name.startswith("scaled")
             else Robot.packaged(robot_name))
    scenario = load_scenario_file(packaged_scenario_path("lower-and-tilt"))
    start, goal, trajectory = plan_for(robot, scenario)
    np.testing.assert_allclose(start.position, robot.stance_pose.position, atol=1e-15)
    assert goal.position[2] == pytest.approx(0.76 * robot.stance_pose.position[2], rel=1e-12)
    for correction in CORRECTIONS:
        q = robot.solve_trajectory(trajectory, correction=correction)
        assert q.shape == (len(trajectory), robot.n_legs, 3) and np.isfinite(q).all()


def test_a_scaled_robot_gives_the_same_joint_angles_on_lower_and_tilt():
    from hexapose import Robot
    from hexapose.scenario import plan_for

    scenario = load_scenario_file(packaged_scenario_path("lower-and-tilt"))
    default, scaled = Robot.default(), _scaled_robot(0.6)
    for correction in ("none", "holonomic", "rolling"):
        q = [r.solve_trajectory(plan_for(r, scenario)[2], correction=correction) for r in (default, scaled)]
        np.testing.assert_allclose(q[1], q[0], atol=1e-9, err_msg=correction)


def test_the_papers_absolute_scenario_fails_on_a_smaller_robot_naming_time_and_pose():
    from hexapose import UnreachableError
    from hexapose.scenario import plan_for

    robot = _scaled_robot(0.6)
    scenario = load_scenario_file(packaged_scenario_path("paper"))
    _, _, trajectory = plan_for(robot, scenario)
    with pytest.raises(UnreachableError) as info:
        robot.solve_trajectory(trajectory, correction="none")
    e = info.value
    assert e.step == 0 and e.time_s == trajectory.times[0]
    assert str(e).startswith("at t = 0.000 s (pose 0.0000 0.0000 0.2900 m, heading/roll/pitch 0.000 0.000 0.000 deg): leg 1: target out of reach by")
