"""The robot file's [controller] table reaches the core's limits and levelling gains, and the
levelling law's state reads back from Python (controller.state.levelling)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexapose import Command, Controller, Pose, Robot
from hexapose.controller import DEFAULT_MAX_JOINT_SPEED, LevellingState, joint_speed_of
from hexapose.robot_file import RobotFileError, parse_robot_toml
from hexapose.robots import DEFAULT_ROBOT, packaged_robot_path

BASE = packaged_robot_path(DEFAULT_ROBOT).read_text()

TABLE = """
[controller]
max_joint_speed_deg_s = 300.0
max_linear_accel = 0.25
max_angular_accel_deg_s2 = 40.0
max_linear_jerk = 2.0
max_angular_jerk_deg_s3 = 400.0
max_height_rate = 0.05
max_offset_rate = 0.1
max_attitude_rate_deg_s = 30.0
max_height_accel = 0.5
max_offset_accel = 1.0
max_attitude_accel_deg_s2 = 200.0
min_margin = 0.03
max_heading_hold_rate_deg_s = 0.0
landing_lag_ms = 35.0
landing_share = 0.25
handover_hold_ms = 20.0
contact_load_n = 3.0

[controller.levelling]
kp = [0.4, 0.3, 0.2]
ki = [3.0, 2.5, 1.0]
max_integral_deg = 10.0
max_correction_deg = 12.0
max_rate_deg_s = 20.0
heading = true
"""


def _robot(extra: str, base: str = BASE) -> Robot:
    return Robot(parse_robot_toml(base + extra, "my.toml"))


def test_every_controller_key_reaches_the_core_limits_in_si_units():
    c = Controller(_robot(TABLE), rate=200.0)
    lim = c.limits
    assert lim["max_joint_speed"] == math.radians(300.0)
    assert lim["max_linear_accel"] == 0.25
    assert lim["max_angular_accel"] == math.radians(40.0)
    assert lim["max_linear_jerk"] == 2.0
    assert lim["max_angular_jerk"] == math.radians(400.0)
    assert lim["max_height_rate"] == 0.05 and lim["max_offset_rate"] == 0.1
    assert lim["max_attitude_rate"] == math.radians(30.0)
    assert lim["max_height_accel"] == 0.5 and lim["max_offset_accel"] == 1.0
    assert lim["max_attitude_accel"] == math.radians(200.0)
    assert lim["min_margin"] == 0.03
    # 0: the heading hold off (a sensor whose heading drifts); the default is the core's
    assert lim["max_heading_hold_rate"] == 0.0
    assert Controller(_robot(""), rate=200.0).limits["max_heading_hold_rate"] == 0.01
    # the landing lag in ms, the core's in s; by default the simulated servos' 20 ms
    assert lim["landing_lag"] == pytest.approx(0.035)
    assert Controller(_robot(""), rate=200.0).limits["landing_lag"] == 0.02
    # the slower vertical landing's share of the swing, as the core takes it; by default 0.5
    assert lim["landing_share"] == 0.25
    assert Controller(_robot(""), rate=200.0).limits["landing_share"] == 0.5
    # the hand-over's hold in ms; by default none (one reading)
    assert lim["handover_hold"] == pytest.approx(0.020)
    assert Controller(_robot(""), rate=200.0).limits["handover_hold"] == 0.0
    # the loads' noise in N; by default the simulated contacts' 1 N
    assert lim["contact_load"] == 3.0
    assert Controller(_robot(""), rate=200.0).limits["contact_load"] == 1.0


def test_the_levelling_table_reaches_the_core_and_level_switches_it_on():
    robot = _robot(TABLE)
    off = Controller(robot, rate=200.0).levelling
    on = Controller(robot, rate=200.0, level=True).levelling
    assert off["enabled"] is False and on["enabled"] is True
    for lev in (off, on):
        assert lev["kp"] == (0.4, 0.3, 0.2) and lev["ki"] == (3.0, 2.5, 1.0)
        assert lev["max_integral"] == math.radians(10.0)
        assert lev["max_correction"] == math.radians(12.0)
        assert lev["max_rate"] == math.radians(20.0)
        assert lev["heading"] is True


def test_the_robot_files_joint_speed_sets_the_derived_walking_limits():
    """Slower joints: slower derived speeds (the coxa limits the paper hexapod's forward
    walk), and the acceleration and jerk defaults derived from them."""
    default = Controller(Robot.default(), rate=200.0).limits
    slow = Controller(_robot("[controller]\nmax_joint_speed_deg_s = 150.0\n"), rate=200.0).limits
    assert slow["max_joint_speed"] == math.radians(150.0)
    assert slow["max_forward"] < default["max_forward"]
    assert slow["max_turn"] < default["max_turn"]
    assert slow["max_linear_accel"] == slow["max_forward"] / 0.5  # full speed in half a 1 s cycle


def test_explicit_limits_override_the_robot_file():
    c = Controller(_robot(TABLE), rate=200.0, limits={"max_linear_accel": 0.1, "min_margin": 0.025})
    assert c.limits["max_linear_accel"] == 0.1 and c.limits["min_margin"] == 0.025
    assert c.limits["max_height_rate"] == 0.05  # the file's, not overridden


def test_a_robot_file_without_the_table_gives_the_core_defaults_bit_for_bit():
    """The packaged robot (no [controller], a calibration of 366 deg/s, faster than the
    core's 6 rad/s) and the same robot without its calibration give the same limits and the
    same joints to the bit as the core's defaults (joint speed passed as the default)."""
    packaged = Robot.default()
    assert packaged.spec.controller.max_joint_speed is None and not packaged.spec.controller.limits
    assert joint_speed_of(packaged) is None
    start = BASE.index("[calibration]\n")
    end = BASE.index("# One [[legs]] table per leg")
    bare = Robot(parse_robot_toml(BASE[:start] + BASE[end:], "bare.toml"))
    assert bare.spec.calibration is None
    runs = []
    for robot in (packaged, bare):
        c = Controller(robot, rate=200.0, level=True)
        q = [c.step(Command(velocity=(0.1, 0.02, 0.1)),
                    Pose.from_euler(np.zeros(3), [0.0, 0.03, -0.02], "ypr")).copy() for _ in range(400)]
        runs.append((c.limits, c.levelling, np.array(q)))
    assert runs[0][0] == runs[1][0] and runs[0][1] == runs[1][1]
    np.testing.assert_array_equal(runs[0][2], runs[1][2])
    d = runs[0][0]
    assert d["max_joint_speed"] == DEFAULT_MAX_JOINT_SPEED == 6.0
    assert d["min_margin"] == 0.02 and d["max_height_rate"] == 0.1 and d["max_attitude_rate"] == 1.0
    lev = runs[0][1]
    assert lev["kp"] == (0.5, 0.5, 0.5) and lev["ki"] == (4.0, 4.0, 2.0) and lev["max_rate"] == 0.3


def test_a_calibration_slower_than_the_default_lowers_the_controllers_joint_speed():
    slow = BASE.replace("max_speed_deg_s = 366.0", "max_speed_deg_s = 200.0")
    assert slow != BASE
    robot = _robot("", base=slow)
    assert joint_speed_of(robot) == math.radians(200.0)
    assert Controller(robot, rate=200.0).limits["max_joint_speed"] == math.radians(200.0)


@pytest.mark.parametrize("table, key, words", [
    ("[controller]\nmax_joint_speed_deg_s = 6.0e4\n", "controller.max_joint_speed_deg_s",
     "outside the plausible range 1 to 3600 deg/s"),
    ("[controller]\nmax_joint_speed_deg_s = 400.0\n", "controller.max_joint_speed_deg_s",
     "faster than calibration.max_speed_deg_s 366 deg/s"),
    ("[controller]\nmax_linear_accel = -1.0\n", "controller.max_linear_accel", "plausible range"),
    ("[controller]\nmin_margin = 20.0\n", "controller.min_margin", "outside the plausible range 0 to 1 m"),
    ("[controller]\nmax_heading_hold_rate_deg_s = -0.5\n", "controller.max_heading_hold_rate_deg_s",
     "outside the plausible range 0 to 10 deg/s"),
    ("[controller]\nlanding_lag_ms = 20000.0\n", "controller.landing_lag_ms",
     "outside the plausible range 0 to 200 ms"),
    ("[controller]\nlanding_share = 0.7\n", "controller.landing_share",
     "outside the plausible range 0 to 0.5 of the swing"),
    ("[controller]\nhandover_hold_ms = 0.5e3\n", "controller.handover_hold_ms",
     "outside the plausible range 0 to 200 ms"),
    ("[controller]\ncontact_load_n = 0.0\n", "controller.contact_load_n",
     "outside the plausible range 0.1 to 20 N"),
    ("[controller]\nmax_attitude_rate_deg_s = \"fast\"\n", "controller.max_attitude_rate_deg_s",
     "must be a number"),
    ("[controller]\nmax_speed = 1.0\n", "controller.max_speed", "unknown key"),
    ("[controller.levelling]\nkp = [0.5, 0.5]\n", "controller.levelling.kp", "array of 3 numbers"),
    ("[controller.levelling]\nki = [4.0, 400.0, 2.0]\n", "controller.levelling.ki[1]",
     "outside the plausible range 0 to 100 1/s"),
    ("[controller.levelling]\nmax_correction_deg = 90.0\n", "controller.levelling.max_correction_deg",
     "plausible range"),
    ("[controller.levelling]\nheading = 1\n", "controller.levelling.heading", "true or false"),
    ("[controller.levelling]\ngain = 1\n", "controller.levelling.gain", "unknown key"),
])
def test_a_bad_controller_key_is_refused_at_load_in_one_line_naming_it(table, key, words):
    with pytest.raises(RobotFileError) as info:
        parse_robot_toml(BASE + "\n" + table, "my.toml")
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"my.toml: {key}: "), message
    assert words in message, message


def test_levelling_state_is_plain_python_values_and_follows_the_law():
    robot = Robot.default()
    c = Controller(robot, rate=200.0, level=True)
    start = c.state.levelling
    assert isinstance(start, LevellingState)
    assert start.measured is False and start.correction == (0.0, 0.0, 0.0)
    assert start.up == (0.0, 0.0, 1.0)
    tilted = Pose.from_euler(np.zeros(3), [0.0, 0.05, 0.02], "ypr")  # yaw, pitch, roll
    c.step(Command(velocity=(0.0, 0.0, 0.0)), tilted)
    first = c.state.levelling
    # the correction's rate bound (0.3 rad/s) holds the first step's: limited, and the
    # integrator back-calculated to what the bounded correction leaves, I = c - kp e
    assert first.limited[:2] == (True, True) and first.limited[2] is False
    assert first.correction[1] == pytest.approx(-0.3 / 200.0, rel=1e-12)
    assert first.integral[1] == pytest.approx(first.correction[1] - 0.5 * first.error[1], abs=1e-15)
    for _ in range(19):
        c.step(Command(velocity=(0.0, 0.0, 0.0)), tilted)
    lev = c.state.levelling
    assert lev.enabled is True and lev.measured is True
    for name in ("error", "integral", "correction", "up"):
        value = getattr(lev, name)
        assert isinstance(value, tuple) and len(value) == 3 and all(type(x) is float for x in value)
    assert isinstance(lev.limited, tuple) and all(type(b) is bool for b in lev.limited)
    # the body pitched nose down by 0.05 rad and rolled 0.02: level means a correction against them
    assert lev.error[0] == pytest.approx(-0.02, abs=1e-9) and lev.error[1] == pytest.approx(-0.05, abs=1e-9)
    assert lev.correction[0] < first.correction[0] < 0.0 and lev.correction[1] < first.correction[1]
    assert lev.correction[2] == 0.0
    assert math.isclose(math.hypot(*lev.up), 1.0, rel_tol=1e-12)
    # without a measurement the correction is held and `measured` says so
    c.step(Command(velocity=(0.0, 0.0, 0.0)))
    held = c.state.levelling
    assert held.measured is False and held.correction == lev.correction


def test_levelling_off_reports_disabled_and_no_correction():
    c = Controller(Robot.default(), rate=200.0)
    tilted = Pose.from_euler(np.zeros(3), [0.0, 0.05, 0.02], "ypr")
    for _ in range(10):
        c.step(Command(velocity=(0.0, 0.0, 0.0)), tilted)
    lev = c.state.levelling
    assert lev.enabled is False and lev.correction == (0.0, 0.0, 0.0) and lev.integral == (0.0, 0.0, 0.0)


def test_the_documented_controller_table_loads_and_reaches_the_controller():
    import pathlib

    doc = (pathlib.Path(__file__).parents[1] / "docs" / "controller.md").read_text()
    start = doc.index("```toml\n[controller]")
    block = doc[start + len("```toml\n"):doc.index("```", start + 8)]
    c = Controller(_robot("\n" + block), rate=200.0, level=True)
    assert c.limits["max_joint_speed"] == math.radians(300.0) and c.limits["min_margin"] == 0.02
    assert c.levelling["ki"] == (4.0, 4.0, 2.0) and c.levelling["heading"] is False
