"""Bounds (hexapose.limits): inputs that once crashed, aborted, hung or gave silent garbage
are now one line `hexapose: error: ...` (exit 2) or a correct result; every size is checked
before anything is allocated or simulated, and the limit's message says which limit, the
value asked, the limit, why, and what would pass."""

from __future__ import annotations

import dataclasses
import math
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import hexapose
from hexapose import LimitError, Pose, Robot, UnreachableError
from hexapose.experiment import run
from hexapose.experiment.report import SATURATION_WARNING_SHARE, SLIP_WARNING_M, run_warnings
from hexapose.experiment.simulation import (MAX_SNAPSHOTS, _snapshot_every, default_scenario,
                                            simulate_correction)
from hexapose.scenario import plan_for
from hexapose.limits import MAX_SAMPLES, MAX_SIM_STEPS
from hexapose.robots import packaged_robot_path
from hexapose.scenario import ScenarioFileError, parse_scenario_toml
from hexapose.scenarios import packaged_scenario_path
from hexapose.sim import SimRobot, SimSettings, UnstableSimulationError

ROBOT_TEXT = packaged_robot_path("paper-hexapod").read_text()
SCENARIO_TEXT = packaged_scenario_path("paper").read_text()


def _patched(text: str, old: str, new: str) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


def _cli(tmp_path: pathlib.Path, *argv: str) -> tuple[int, str, str]:
    # a subprocess: a regression to a Rust abort must fail this test, not kill the test run. The
    # timeout only ends a hang, on a machine however loaded: the plan at the limit takes about
    # 20 s of CPU (120 s was not enough beside the real-time tests and two other sessions' walks)
    done = subprocess.run([sys.executable, "-m", "hexapose", *argv], cwd=tmp_path, capture_output=True,
                          text=True, timeout=600)
    return done.returncode, done.stdout, done.stderr


def _one_error_line(status: int, err: str) -> str:
    assert status == 2, err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("hexapose: error: "), err
    assert "Traceback" not in err
    return lines[0]


# --- the crashes and aborts, from the command line ---------------------------------

def test_a_rate_of_a_gigahertz_is_refused_with_the_limit_and_a_rate_that_passes(tmp_path, robot):
    line = _one_error_line(*_cli(tmp_path, "plan", "--rate", "1e9", "--out", "q.csv")[::2])
    assert f"above the limit of {MAX_SAMPLES} (MAX_SAMPLES" in line and "memory" in line, line
    assert not (tmp_path / "q.csv").exists()
    duration = float(re.search(r"([0-9.e+]+) s at 1\.0000e9 Hz", line).group(1))
    rate = float(re.search(r"lower the rate to at most ([0-9.]+) Hz", line).group(1))
    # the rate it suggests is planned, as the command plans it (its text, 380 MB of JSON at the
    # limit, took 22 s of this test's 23 and tested no bound), and a rate 0.1 % above it is not:
    # the suggestion is the limit's own, not merely below it
    start, goal = robot.stance_pose, Pose([0, 0, 0.22])
    assert len(hexapose.plan(start, goal, duration, rate)) <= MAX_SAMPLES
    with pytest.raises(LimitError, match="MAX_SAMPLES"):
        hexapose.plan(start, goal, duration, rate * 1.001)


def test_a_scenario_of_1e9_seconds_is_refused_before_planning(tmp_path):
    (tmp_path / "long.toml").write_text(_patched(SCENARIO_TEXT, "duration = 4.0 ", "duration = 1e9 "))
    line = _one_error_line(*_cli(tmp_path, "plan", "--scenario", "long.toml", "--out", "q.csv")[::2])
    assert "1.0000e12 samples" in line and "MAX_SAMPLES" in line and "at most 999.999 s" in line, line


def test_a_walk_of_a_million_kilometres_is_refused(tmp_path):
    line = _one_error_line(*_cli(tmp_path, "walk", "--distance", "1e9", "--out", "w")[::2])
    assert "MAX_SAMPLES" in line, line
    assert not (tmp_path / "w").exists()


@pytest.mark.parametrize("position", [("1e5", "0", "0.29"), ("0", "0", "1e308")])
def test_a_rolling_solve_far_beyond_reach_says_it_is_out_of_reach(tmp_path, position):
    line = _one_error_line(*_cli(tmp_path, "solve", "--position", *position, "--correction", "rolling")[::2])
    assert "out of reach" in line, line


@pytest.mark.parametrize("position", [("1e5", "0", "0.29"), ("0", "0", "1e308"), ("1e200", "0", "0.2")])
def test_a_solve_far_beyond_reach_names_a_finite_excess_on_one_short_line(tmp_path, position):
    line = _one_error_line(*_cli(tmp_path, "solve", "--position", *position, "--correction", "none")[::2])
    excess = re.search(r"out of reach by (\S+) (mm|m)\b", line)
    assert excess is not None, line
    assert math.isfinite(float(excess.group(1))), line  # was "inf mm": the distance's square overflowed
    assert len(line) < 300, line  # was a 300-digit position


def test_a_tibia_of_1e308_m_is_refused_before_the_urdf_is_written(tmp_path):
    (tmp_path / "r.toml").write_text(ROBOT_TEXT.replace("tibia_length = 0.28", "tibia_length = 1e308", 1))
    line = _one_error_line(*_cli(tmp_path, "export", "urdf", "--robot", "r.toml")[::2])
    assert "legs[0].tibia_length" in line and "plausible range 0.001 to 10 m" in line, line


def test_a_stance_1e20_m_away_is_refused_at_load(tmp_path):
    (tmp_path / "r.toml").write_text(_patched(ROBOT_TEXT, "body_position = [0.0, 0.0, 0.29]",
                                              "body_position = [1e20, 0, 0.29]"))
    line = _one_error_line(*_cli(tmp_path, "solve", "--robot", "r.toml", "--correction", "rolling")[::2])
    assert "stance.body_position[0]" in line, line


@pytest.mark.parametrize(("old", "new"), [("settle = 1.0 ", "settle = 1e9 "),
                                          ("timestep = 0.0005 ", "timestep = 1e-9 ")])
def test_an_experiment_that_would_run_for_ever_is_refused_before_it_starts(tmp_path, old, new):
    (tmp_path / "s.toml").write_text(_patched(SCENARIO_TEXT, old, new))
    line = _one_error_line(*_cli(tmp_path, "experiment", "--scenario", "s.toml", "--out", "run",
                                 "--no-progress")[::2])
    assert f"above the limit of {MAX_SIM_STEPS} (MAX_SIM_STEPS" in line and "run time" in line, line
    assert not (tmp_path / "run").exists()


# --- the same limits from the Python API -----------------------------------------------------

def test_plan_raises_a_limit_error_carrying_the_numbers(robot):
    with pytest.raises(LimitError) as info:
        hexapose.plan(robot.stance_pose, Pose([0, 0, 0.22]), duration=4.0, rate=1e9)
    e = info.value
    assert (e.limit, e.maximum, e.duration_s, e.rate_hz) == ("MAX_SAMPLES", MAX_SAMPLES, 4.0, 1e9)
    assert e.value == pytest.approx(4e9 + 1)
    # at the limit itself the trajectory is made
    assert len(hexapose.plan(robot.stance_pose, Pose([0, 0, 0.22]), 4.0, (MAX_SAMPLES - 1) / 4.0)) == MAX_SAMPLES


def test_a_rate_too_low_for_one_interval_still_plans_the_start_and_the_goal(robot):
    goal = Pose([0, 0, 0.22])
    trajectory = hexapose.plan(robot.stance_pose, goal, duration=4.0, rate=1e-300)
    np.testing.assert_array_equal(trajectory.times, [0.0, 4.0])
    np.testing.assert_array_equal(trajectory.positions, [robot.stance_pose.position, goal.position])


def test_a_motion_shorter_than_a_control_period_is_refused_before_simulating(robot, tmp_path):
    with pytest.raises(hexapose.HexaposeError, match="shorter than one control period"):
        run(robot=robot, scenario=_scenario(duration=1e-6), out=tmp_path / "r", progress=False)
    assert not (tmp_path / "r").exists()


def test_plan_walk_raises_a_limit_error_for_a_walk_too_long(robot):
    with pytest.raises(LimitError, match="MAX_SAMPLES"):
        hexapose.plan_walk(robot, duration=1e9)


@pytest.mark.parametrize("kwargs", [dict(rate=1e9), dict(cycle_time=1e-300), dict(speed=1e-300)])
def test_walks_of_absurd_timing_are_refused_before_their_storage_is_made(robot, kwargs):
    if "speed" in kwargs:
        # 1 m at 1e-300 m/s: the duration overflows to inf before the core sees it
        with pytest.raises(hexapose.HexaposeError):
            hexapose.plan_walk(robot, velocity=(kwargs["speed"], 0.0, 0.0), distance=1.0)
        return
    with pytest.raises((LimitError, hexapose.InvalidWalkError)):
        hexapose.plan_walk(robot, duration=4.0, **kwargs)


def test_rolling_solve_far_away_is_unreachable_not_a_crash(robot):
    for position in ([1e5, 0, 0.29], [0, 0, 1e308], [1e300, -1e300, 0.2]):
        with pytest.raises(UnreachableError):
            robot.solve(Pose(position), correction="rolling")
    # and near the stance it still solves
    assert robot.solve(Pose([0.0, 0.0, 0.285]), correction="rolling").shape == (6, 3)


# --- simulation ---------------------------------------------------------------------------

def _scenario(**motion):
    s = default_scenario()
    return dataclasses.replace(s, motion=dataclasses.replace(s.motion, **motion))


def test_a_simulation_too_long_is_refused_before_the_first_step(robot):
    sim = SimRobot(robot.spec)
    sim.reset(robot.solve(robot.stance_pose), robot.stance_pose.position, robot.stance_pose.rotation)
    with pytest.raises(LimitError, match="MAX_SIM_STEPS") as info:
        sim.settle(1e9)
    assert info.value.value == pytest.approx(1e9 / sim.timestep) and sim.time == 0.0
    scenario = _scenario(hold=1e7)
    _, _, trajectory = plan_for(robot, _scenario())
    with pytest.raises(LimitError, match="MAX_SIM_STEPS"):
        simulate_correction(robot, scenario, trajectory, "none")


def test_a_recording_too_long_for_memory_is_refused(robot, tmp_path):
    # 1000 s of hold at 1 kHz fits the step limit (2 M steps) but is 10^6 more samples
    with pytest.raises(LimitError, match="MAX_SAMPLES"):
        run(robot=robot, scenario=_scenario(hold=1000.0, settle=0.0), out=tmp_path / "r", progress=False)
    assert not (tmp_path / "r").exists()


def test_the_recordings_of_every_correction_together_are_bounded(robot, tmp_path):
    # 300 s at 1 kHz is 0.3 M samples a correction: one fits, four (1.2 M, all kept until the
    # run folder is written) do not
    scenario = _scenario(duration=300.0, settle=0.0, hold=0.0)
    with pytest.raises(LimitError, match=r"the 4 corrections' recordings .* run fewer corrections"):
        run(robot=robot, scenario=scenario, out=tmp_path / "r", progress=False)
    from hexapose.experiment.simulation import check_run_size

    check_run_size(scenario, 1)
    assert not (tmp_path / "r").exists()


UNSTABLE_SIM = SimSettings(timestep=0.001, integrator="implicitfast", contact="soft")


def _unstable_robot() -> Robot:
    # servos of 10^4 N m/rad without armature or damping on 1 g links: at a 1 ms step the
    # joints' natural period is far below the step and MuJoCo's state blows up (with the
    # semi-implicit integrator: RK4, the experiment's default, is stable for longer)
    text = ROBOT_TEXT
    for old, new in (("kp = 200.0 ", "kp = 1e4 "), ("armature = 0.005 ", "armature = 0.0 "),
                     ("damping = 4.0 ", "damping = 0.0 "), ("coxa = 0.03", "coxa = 0.001"),
                     ("femur = 0.05", "femur = 0.001"), ("tibia = 0.05", "tibia = 0.001"),
                     ("foot = 0.01", "foot = 0.001")):
        text = _patched(text, old, new)
    return Robot(hexapose.robot_file.parse_robot_toml(text))


def test_a_simulation_that_goes_unstable_fails_naming_correction_time_and_cause(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    robot = _unstable_robot()
    s = default_scenario()
    scenario = dataclasses.replace(s, sim=UNSTABLE_SIM,
                                   motion=dataclasses.replace(s.motion, settle=0.0))
    _, _, trajectory = plan_for(robot, scenario)
    with pytest.raises(UnstableSimulationError) as info:
        simulate_correction(robot, scenario, trajectory, "rolling")
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("correction 'rolling': ") and "during the motion" in message, message
    assert "likely cause: servo.armature 0" in message, message
    # the time is the simulated time of the blow-up, not MuJoCo's clock restarted by its reset
    assert 0.0 < info.value.time_s < scenario.motion.duration
    assert f"by t = {info.value.time_s:.4f} s" in message
    # MuJoCo's own warning text is in the message, not printed nor logged to the working folder
    assert "MuJoCo: Nan, Inf or huge value" in message
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_settling_that_goes_unstable_fails_too():
    robot = _unstable_robot()
    sim = SimRobot(robot.spec, UNSTABLE_SIM)
    sim.reset(robot.solve(robot.stance_pose), robot.stance_pose.position, robot.stance_pose.rotation)
    with pytest.raises(UnstableSimulationError, match="while settling by t = "):
        sim.settle(2.0)


def test_a_stable_simulation_passes_the_check(robot):
    sim = SimRobot(robot.spec)
    sim.reset(robot.solve(robot.stance_pose), robot.stance_pose.position, robot.stance_pose.rotation)
    sim.settle(0.2)
    sim.check_stable()


@pytest.mark.parametrize(("settings", "problem"), [
    (dict(timestep=0.002), "below 2 timesteps"),  # the default solref is 2 ms
    (dict(solimp=(0.9, 0.95, 0.001, 5.0, 2.0)), "0 < midpoint < 1"),
    (dict(solimp=(0.9, 0.95, 0.001, 0.5, 0.5)), "power >= 1"),
    (dict(friction=(1e6, 0.0, 0.0)), "at most 10"),
    (dict(friction=(1.0, 1e300, 0.0)), "at most 10"),
    (dict(solref=(1e300, 1.0)), "time constant of at most 0.1 s"),
    (dict(solref=(0.002, 1e300)), "damping ratio of at most 10"),
    (dict(solimp=(0.9, 0.95, 1e300, 0.5, 2.0)), "width must be at most 0.1 m"),
])
def test_sim_settings_mujoco_would_silently_change_are_refused(settings, problem):
    with pytest.raises(ValueError, match=re.escape(problem)):
        SimSettings(**settings)


@pytest.mark.parametrize(("line", "key"), [
    ("timestep = 0.0005 ", "sim.solref"),
    ("timestep = 0.0005 ", "sim.friction"),
])
def test_scenario_sim_keys_out_of_range_are_named(line, key):
    extra = {"sim.solref": "solref = [0.0005, 1.0]", "sim.friction": "friction = [100.0, 0.0, 0.0]"}[key]
    with pytest.raises(ScenarioFileError, match=re.escape(f"<string>: {key}")):
        parse_scenario_toml(_patched(SCENARIO_TEXT, line, f"{line}\n{extra}\n#"))


@pytest.mark.parametrize("key", ["noise_deg", "bias_deg"])
def test_scenario_sensor_errors_beyond_a_turn_are_refused(key):
    text = _patched(SCENARIO_TEXT, f"{key} = [0.0, 0.0, 0.0]", f"{key} = [0.0, 1e300, 0.0]")
    with pytest.raises(ScenarioFileError, match=re.escape(f"sensor.{key}[1]: 1e+300 deg is outside the plausible")):
        parse_scenario_toml(text)


# --- the report says so at the top --------------------------------------------------------

def test_a_heavy_body_run_warns_at_the_top_of_its_report_and_on_the_console(tmp_path):
    (tmp_path / "heavy.toml").write_text(_patched(ROBOT_TEXT, "body = 2.0", "body = 200.0"))
    (tmp_path / "short.toml").write_text(
        _patched(_patched(_patched(SCENARIO_TEXT, "duration = 4.0 ", "duration = 1.0 "),
                          "settle = 1.0 ", "settle = 0.3 "), "hold = 0.5 ", "hold = 0.2 "))
    status, out, err = _cli(tmp_path, "experiment", "--robot", "heavy.toml", "--scenario", "short.toml",
                            "--corrections", "rolling", "--out", "run", "--no-progress")
    assert status == 0, err
    warnings = err.splitlines()
    assert len(warnings) == 2 and all(w.startswith("hexapose: warning: ") for w in warnings), err
    assert "servos saturate" in warnings[0] and "feet slip" in warnings[1], err
    report = (tmp_path / "run" / "report.md").read_text().splitlines()
    assert report[2] == "> **Warning: this run's numbers are doubtful.**"
    assert "servos saturate" in report[4] and "feet slip" in report[5]


# a sound run has no warning: tests/test_experiment.py, on that module's short run of the
# default robot (the same run as was made here, but for 0.1 s more hold), not a run of its own


def test_warnings_come_from_the_thresholds(robot):
    def metrics(saturated: float, slip: float) -> dict:
        return {"corrections": {"none": {"torques": {"saturated_share": saturated},
                                         "contacts": {"slip_distance_m": {"1": slip, "2": None}}}}}

    assert run_warnings(metrics(SATURATION_WARNING_SHARE, SLIP_WARNING_M), robot) == []
    sat, slip = run_warnings(metrics(0.5, 0.01), robot)
    assert "`none` 50 %" in sat and "2.84 kg" in sat
    assert "`none` 10.0 mm (foot 1)" in slip


def test_snapshots_stay_every_half_second_on_the_paper_motion_and_are_bounded_on_a_long_one():
    # the paper's 4 s at 1 kHz: every 0.5 s, 9 frames
    assert _snapshot_every(4001, 0.001) == 500
    # 1000 s at 1 kHz would be 2001 frames (a 20 GB figure): spread to at most MAX_SNAPSHOTS
    every = _snapshot_every(1_000_001, 0.001)
    assert len(range(0, 1_000_001, every)) <= MAX_SNAPSHOTS
