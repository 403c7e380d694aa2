"""Inputs that cannot be true are refused (issue 16, item 4), from Python, the command line and
the commands file: attitudes that are not rotations or that the robot cannot be at on its feet
are held and reported, never acted on; flags must be bools; contacts must be bools (a NaN is
not "loaded"); every size with a range is checked with the range in the message; a cycle time
is bounded, so that a long one cannot latch, and a change takes effect within one cycle."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hexapose
from hexapose import limits
from hexapose.checks import flag, in_range
from hexapose.cli import main
from hexapose.drive import DriveSettings
from hexapose.drive.script import load_script
from hexapose.errors import FlagError, HexaposeError, LimitError, ShapeError
from hexapose.hardware.settings import RunSettings

RATE = 200.0


@pytest.fixture(scope="module")
def robot():
    return hexapose.Robot.default()


def _tilt(deg: float) -> np.ndarray:
    return hexapose.Pose.from_euler([0, 0, 0], [0, deg, 0.6 * deg], "ypr", degrees=True).rotation


def _joints(controller, command, attitude, steps):
    return np.array([controller.step(command, attitude) for _ in range(steps)])


# --- attitudes -----------------------------------------------------------------------------


def test_mirror_attitude_is_held_and_reported_not_levelled(robot):
    # a reflection of a 10 deg tilt: its z axis is 10 deg from up, only det -1 tells it
    mirror = _tilt(10.0) @ np.diag([1.0, -1.0, 1.0])
    assert np.linalg.det(mirror) == pytest.approx(-1.0)
    command = hexapose.Command()
    fed = hexapose.Controller(robot, level=True, rate=RATE)
    none = hexapose.Controller(robot, level=True, rate=RATE)
    q_fed, q_none = _joints(fed, command, mirror, 400), _joints(none, command, None, 400)
    assert np.array_equal(q_fed, q_none)  # levelling did nothing, to the bit
    s = fed.state
    assert s.levelling.correction == (0.0, 0.0, 0.0) and not s.levelling.measured
    assert s.attitude_rejected == "mirror" and "det R = -1" in s.attitude_rejected_reason
    assert s.attitudes_rejected == 400
    # a true 10 deg reading is acted on (the check is not refusing everything)
    good = hexapose.Controller(robot, level=True, rate=RATE)
    good.step(command, _tilt(10.0))
    assert good.state.attitude_rejected is None and good.state.levelling.correction != (0.0, 0.0, 0.0)


def test_upside_down_reading_is_held(robot):
    command = hexapose.Command()
    c = hexapose.Controller(robot, level=True, rate=RATE)
    _joints(c, command, _tilt(10.0), 60)
    before = c.state.levelling
    upside_down = np.diag([1.0, -1.0, -1.0]) @ _tilt(10.0)  # a rotation, 168 deg from up
    _joints(c, command, upside_down, 100)
    s = c.state
    assert s.levelling.correction == before.correction and s.levelling.integral == before.integral
    assert s.attitude_rejected == "implausible" and s.attitudes_rejected == 100
    assert "168.4 deg from up" in s.attitude_rejected_reason, s.attitude_rejected_reason


@pytest.mark.parametrize("matrix, name", [
    (1.01 * np.eye(3), "not_rotation"),
    (np.array([[np.nan, 0, 0], [0, 1, 0], [0, 0, 1]]), "not_finite"),
    (np.zeros((3, 3)), "not_rotation"),
])
def test_scaled_and_nan_attitudes_are_held_and_named_not_raised(robot, matrix, name):
    c = hexapose.Controller(robot, level=True, rate=RATE)
    c.step(hexapose.Command(), matrix)  # a sensor's glitch: the loop goes on
    assert c.state.attitude_rejected == name and c.state.levelling.correction == (0.0, 0.0, 0.0)
    assert name in hexapose.controller.ATTITUDE_REJECTION_NAMES


def test_an_attitude_of_the_wrong_shape_is_a_program_error(robot):
    c = hexapose.Controller(robot, level=True, rate=RATE)
    with pytest.raises(ShapeError):
        c.step(hexapose.Command(), np.eye(4))


# --- flags and contacts --------------------------------------------------------------------


@pytest.mark.parametrize("value", ["false", "False", 0, 1, float("nan"), None])
def test_level_string_flag_refused(robot, value):
    with pytest.raises(FlagError, match="level must be True or False") as info:
        hexapose.Controller(robot, level=value)
    assert info.value.argument == "level"


def test_numpy_bools_are_flags(robot):
    assert hexapose.Controller(robot, level=np.bool_(True)).level is True
    assert flag("x", np.False_) is False


@pytest.mark.parametrize("contacts", [
    [float("nan")] * 6, np.full(6, np.nan), ["no"] * 6, "loaded", [1, 1, 1, 0, 0, 0], np.ones(6),
])
def test_nan_contacts_refused(robot, contacts):
    c = hexapose.Controller(robot, rate=RATE)
    with pytest.raises(FlagError, match="contacts") as info:
        c.step(hexapose.Command(), None, contacts)
    assert info.value.argument == "contacts"
    assert not c.state.sensing  # nothing was taken as a signal


def test_bool_contacts_pass(robot):
    c = hexapose.Controller(robot, rate=RATE)
    c.step(hexapose.Command(), None, [True] * 6)
    c.step(hexapose.Command(), None, np.ones(6, dtype=bool))
    c.step(hexapose.Command(), None, [np.True_] * 6)
    assert c.state.sensing


@pytest.mark.parametrize("kwargs, name", [
    (dict(contacts="no"), "contacts"), (dict(sim_time="yes"), "sim_time"), (dict(log_ticks=1), "log_ticks"),
])
def test_drive_settings_flags_refused(kwargs, name):
    with pytest.raises(FlagError) as info:
        DriveSettings(**kwargs)
    assert info.value.argument == name


# --- ranges --------------------------------------------------------------------------------


def _one_error(capsys) -> str:
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hexapose: error:"), err
    return lines[0]


@pytest.mark.parametrize("argv, shown", [
    (["drive", "--watchdog-ms", "1e308"], "1 .. 10000 ms"),
    (["drive", "--watchdog-ms", "0"], "1 .. 10000 ms"),
    (["serve", "--no-browser", "--watchdog-ms", "1e308"], "1 .. 10000 ms"),
    (["run", "--servo", "dynamixel2", "--servo-port", "/dev/null", "--watchdog-ms", "1e308"], "1 .. 1000 ms"),
    (["run", "--servo", "dynamixel2", "--servo-port", "/dev/null", "--watchdog-ms", "2000"], "1 .. 1000 ms"),
    # the loop's range lets 5 s through; a real robot's link does not
    (["drive", "--servo", "dynamixel2", "--servo-port", "/dev/null", "--watchdog-ms", "5000"], "1 .. 1000 ms"),
    (["serve", "--no-browser", "--servo", "dynamixel2", "--servo-port", "/dev/null", "--watchdog-ms", "5000"],
     "1 .. 1000 ms"),
])
def test_watchdog_range_in_message(tmp_path, capsys, argv, shown):
    assert main([*argv, "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert "--watchdog-ms" in line and shown in line and "WATCHDOG_MS_RANGE" in line, line
    assert not (tmp_path / "o").exists()


def test_a_real_robots_watchdog_is_at_most_a_second_from_python_too():
    with pytest.raises(LimitError, match=r"watchdog \(--watchdog-ms\) 2000 ms is outside 1 \.\. 1000 ms") as info:
        RunSettings(servo="dynamixel2", servo_port="/dev/null", watchdog_s=2.0)
    assert (info.value.limit, info.value.maximum) == ("WATCHDOG_MS_RANGE", 1000.0)
    with pytest.raises(LimitError, match="LOOP_WATCHDOG_MS_RANGE"):
        DriveSettings(watchdog_s=1e305)
    assert DriveSettings(watchdog_s=5.0).watchdog_s == 5.0  # serve's simulated default


@pytest.mark.parametrize("argv", [
    ["run", "--servo", "dynamixel2", "--servo-port", "/dev/null"],
    ["drive", "--servo", "dynamixel2", "--servo-port", "/dev/null"],
    ["serve", "--no-browser", "--servo", "dynamixel2", "--servo-port", "/dev/null"],
])
def test_start_tolerance_range_in_message(tmp_path, capsys, argv):
    assert main([*argv, "--start-tolerance-deg", "1e308", "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert "--start-tolerance-deg" in line and "0.001 .. 45 deg" in line, line
    with pytest.raises(LimitError, match="START_TOLERANCE_DEG_RANGE"):
        RunSettings(servo="dynamixel2", servo_port="/dev/null", start_tolerance_deg=90.0)


@pytest.mark.parametrize("option, value, shown", [
    ("--cycle-time", "1e7", "(0, 10] s"),
    ("--step-height", "2", "0 .. 0.5 m"),
    ("--max-speed", "1e308", "(0, 10] m/s"),
    ("--max-turn", "1e6", "(0, 3600] deg/s"),
    ("--rate", "1e9", "1 .. 10000 Hz"),
    ("--duration", "1e308", "(0, 1e+06] s"),
])
def test_drive_sizes_range_in_message(tmp_path, capsys, option, value, shown):
    assert main(["drive", option, value, "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert option in line and shown in line, line


@pytest.mark.parametrize("argv", [["walk", "--cycle-time", "20"], ["walk", "--speed", "1e308"],
                                  ["walk", "--turn=-1e308"], ["walk", "--step-height", "1e308"]])
def test_walk_sizes_range_in_message(tmp_path, capsys, argv):
    assert main([*argv, "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert argv[1].split("=")[0] in line and "is outside" in line and "hexapose.limits" in line, line


def test_in_range_names_value_and_range():
    with pytest.raises(LimitError, match=r"x 11 s is outside 0 \.\. 10 s \(CYCLE_TIME_MAX_S"):
        in_range("x", 11, 0.0, 10.0, "s", "CYCLE_TIME_MAX_S")
    for bad in ("1", True, float("inf")):
        with pytest.raises(LimitError):
            in_range("x", bad, 0.0, 10.0, "s", "L")


# --- the commands file ---------------------------------------------------------------------


def _script(tmp_path, text):
    f = tmp_path / "moves.toml"
    f.write_text(text)
    return f


def test_commands_file_attitude_1e308_refused_with_line(tmp_path, capsys):
    f = _script(tmp_path, "[[command]]\nt = 0.0\nheight = 0.27\n\n[[command]]\nt = 1.0\n"
                          "# tilt\nattitude_deg = [0, 1e308, 0]\n")
    with pytest.raises(LimitError) as info:
        load_script(f)
    message = str(info.value)
    assert "line 8: command 2: attitude_deg[1] = 1e+308 deg is outside -90 .. 90 deg" in message, message
    assert info.value.limit == "COMMAND_ATTITUDE_MAX_DEG"
    # and from the command line: one line, exit 2, before anything runs
    assert main(["drive", "--commands", str(f), "--out", str(tmp_path / "o")]) == 2
    assert "line 8" in _one_error(capsys) and not (tmp_path / "o").exists()


@pytest.mark.parametrize("line, words", [
    ("cycle_time = 1e7", "cycle_time = 1e+07 s is outside 0 .. 10 s"),
    ("velocity = [1e308, 0, 0]", "velocity[0] = 1e+308 m/s is outside -10 .. 10 m/s"),
    ("velocity = [0, 0, 1e5]", "velocity[2] (turn) = 100000 deg/s is outside -3600 .. 3600 deg/s"),
    ("step_height = 3.0", "step_height = 3 m is outside 0 .. 0.5 m"),
    ("height = 1e308", "height = 1e+308 m is outside 0.001 .. 10 m"),
    ("offset = [0, 1e9]", "offset[1] = 1e+09 m is outside -10 .. 10 m"),
])
def test_commands_file_sizes_refused_with_line_and_range(tmp_path, line, words):
    f = _script(tmp_path, f"[[command]]\nt = 0.0\n{line}\n")
    with pytest.raises(LimitError, match="line 3: command 1: " + words.replace("[", r"\[").replace("]", r"\]")
                       .replace("(", r"\(").replace(")", r"\)").replace("+", r"\+")):
        load_script(f)


def test_commands_file_within_the_ranges_loads_as_before(tmp_path):
    f = _script(tmp_path, "[[command]]\nt = 0.0\nvelocity = [0.1, 0, 30]\nheight = 0.27\n"
                          "attitude_deg = [0, 5, -90]\ncycle_time = 10\nstep_height = 0.5\n")
    e = load_script(f).entries[0]
    assert e.cycle_time == 10.0 and e.attitude[2] == pytest.approx(-math.pi / 2)


def test_a_sim_time_drive_is_bounded_by_its_physics_steps(tmp_path, capsys):
    f = _script(tmp_path, "[[command]]\nt = 0.0\n[[command]]\nt = 1e5\n")
    assert main(["drive", "--sim-time", "--commands", str(f), "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert "MAX_SIM_STEPS" in line and "--sim-time" in line, line
    assert not (tmp_path / "o").exists()


# --- the cycle time ------------------------------------------------------------------------


def _steps_until(c, command, limit, done):
    for k in range(1, limit + 1):
        c.step(command)
        if done(c.state):
            return k
    return None


def _at_rest_all_down(s) -> bool:
    return not s.walking and bool(np.all(s.in_stance)) and s.velocity == (0.0, 0.0, 0.0)


def test_cycle_time_1e7_does_not_latch(robot):
    c = hexapose.Controller(robot, rate=RATE)
    walk = hexapose.Command(velocity=(0.04, 0.0, 0.0))
    for _ in range(int(1.3 * RATE)):
        c.step(walk)
    long = hexapose.Command(velocity=(0.04, 0.0, 0.0), cycle_time=1e7)
    c.step(long)
    assert "gait" in c.state.clamped
    assert _steps_until(c, long, int(1.1 * RATE), lambda s: s.cycle_time != 1.0) is not None
    assert c.state.cycle_time == limits.CYCLE_TIME_MAX_S == c.limits["max_cycle_time"]
    stop = hexapose.Command(velocity=(0.0, 0.0, 0.0))
    at = _steps_until(c, stop, int(2 * limits.CYCLE_TIME_MAX_S * RATE), _at_rest_all_down)
    assert at is not None, f"feet still in the air: {c.state.in_stance}"


def test_cycle_time_change_1_to_2_s_and_back_lands_within_one_cycle(robot):
    c = hexapose.Controller(robot, rate=RATE)
    walk = hexapose.Command(velocity=(0.03, 0.0, 0.0))
    for _ in range(int(1.7 * RATE)):
        c.step(walk)
    slow = hexapose.Command(velocity=(0.03, 0.0, 0.0), cycle_time=2.0)
    up = _steps_until(c, slow, int(3 * RATE), lambda s: s.cycle_time == 2.0)
    assert up is not None and up <= 1.0 * RATE + 1, up
    for _ in range(int(0.7 * RATE)):
        c.step(slow)
    fast = hexapose.Command(velocity=(0.03, 0.0, 0.0), cycle_time=1.0)
    down = _steps_until(c, fast, int(5 * RATE), lambda s: s.cycle_time == 1.0)
    assert down is not None and down <= 2.0 * RATE + 1, down
    assert _steps_until(c, hexapose.Command(), int(4 * RATE), _at_rest_all_down) is not None


def test_a_configured_cycle_beyond_the_longest_is_refused(robot):
    with pytest.raises(HexaposeError, match="max_cycle_time"):
        hexapose.Controller(robot, cycle_time=20.0)
    assert hexapose.Controller(robot, cycle_time=20.0, limits={"max_cycle_time": 25.0}).limits["max_cycle_time"] == 25.0


@pytest.mark.parametrize("flag, shown", [("--loads", "--loads feeds"), ("--log-ticks", "--log-ticks keeps")])
def test_serves_kinematics_mode_refuses_the_options_of_a_loop_it_does_not_run(tmp_path, capsys, flag, shown):
    assert main(["serve", "--no-browser", "--kinematics", flag, "--out", str(tmp_path / "o")]) == 2
    line = _one_error(capsys)
    assert shown in line and "kinematics mode" in line, line
    assert not (tmp_path / "o").exists()
