"""The hardware-like preset: the servo model (resolution, deadband, backlash, torque-speed
limit), the sensor model (random bias, rate, latency, resolution) and the repetition over
sensor seeds with confidence intervals (docs/experiment.md, "Would a real robot see it?")."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from hexapose import Robot
from hexapose.experiment.simulation import simulate_correction
from hexapose.experiment.seeds import interval_stats, run_seeds, t_quantile_975
from hexapose.robot_file import load_robot_file
from hexapose.robots import packaged_robot_path
from hexapose.scenario import ScenarioFileError, load_scenario_file, parse_scenario_toml, plan_for
from hexapose.scenarios import packaged_scenario_path
from hexapose.sim import Imu, ImuSettings, SimRobot, SimSettings
from hexapose.sim.servo import HardwareServo

TICK = 2 * math.pi / 4096


def _servo(**kw) -> HardwareServo:
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    return HardwareServo(SimSettings(**kw), spec.servo, 1)


def _stance_q() -> np.ndarray:
    robot = Robot.default()
    return robot.solve(robot.stance_pose, correction="none")


# --- servo --------------------------------------------------------------------------------


def test_servo_setpoint_is_rounded_to_whole_encoder_counts():
    s = _servo(servo_ticks_per_turn=4096)
    s.reset(np.zeros(1))
    s.set_setpoint(np.array([0.4 * TICK]), np.zeros(1))
    assert s.q_m[0] == 0.0
    s.set_setpoint(np.array([0.6 * TICK]), np.zeros(1))
    assert s.q_m[0] == pytest.approx(TICK, abs=1e-15)


def test_a_command_change_below_the_deadband_moves_nothing_and_one_above_it_does():
    s = _servo(servo_deadband=math.radians(0.5))
    s.reset(np.zeros(1))
    s.set_setpoint(np.array([math.radians(0.3)]), np.zeros(1))
    assert s.q_m[0] == 0.0 and s.torque(np.zeros(1), np.zeros(1))[0] == 0.0
    s.set_setpoint(np.array([math.radians(0.7)]), np.zeros(1))
    assert s.q_m[0] == pytest.approx(math.radians(0.7))
    assert s.torque(np.zeros(1), np.zeros(1))[0] == pytest.approx(200.0 * math.radians(0.7))


def _leg_wave(settings: SimSettings, step_deg: float) -> np.ndarray:
    """Right front femur angle after stepping its command by step_deg on the standing robot."""
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    robot = SimRobot(spec, settings)
    q0 = _stance_q()
    robot.reset(q0, spec.stance.body_position, np.eye(3))
    robot.settle(0.1)
    before = robot.joint_angles().copy()
    q = q0.copy()
    q[2, 1] += math.radians(step_deg)
    robot.command(q)
    robot.settle(0.1)
    return robot.joint_angles()[2, 1] - before[2, 1]


def test_in_the_simulator_a_command_inside_the_deadband_leaves_the_joint_where_it_is():
    deadband = SimSettings(servo_deadband=math.radians(0.5))
    ideal = SimSettings()
    still = _leg_wave(deadband, 0.0)  # the robot as it settles with no new command
    assert _leg_wave(deadband, 0.3) == still                        # ignored, bit for bit
    assert _leg_wave(ideal, 0.3) - _leg_wave(ideal, 0.0) > math.radians(0.1)  # the ideal servo follows
    assert _leg_wave(deadband, 1.0) - still > math.radians(0.5)    # outside the deadband it moves


def test_backlash_is_a_dead_zone_of_the_play_and_shows_as_hysteresis():
    b = math.radians(0.5)
    s = _servo(servo_backlash=b)
    s.reset(np.zeros(1))
    # inside the play no torque, past it the spring acts on the excess only
    assert s.torque(np.array([0.4 * b / 2]), np.zeros(1))[0] == 0.0
    assert s.torque(np.array([-b]), np.zeros(1))[0] == pytest.approx(200.0 * b / 2)
    # a 1-DOF joint (inertia, some friction) following a slow triangle setpoint: going up it
    # trails by b / 2, coming down it leads by b / 2 -- a hysteresis loop of width b
    J, c, dt = 0.02, 0.5, 1e-4
    q = qd = 0.0
    up, down = {}, {}
    ramp = np.concatenate([np.linspace(-2 * b, 2 * b, 20001), np.linspace(2 * b, -2 * b, 20001)])
    for k, sp in enumerate(ramp):
        s.set_setpoint(np.array([sp]), np.zeros(1))
        tau = s.torque(np.array([q]), np.array([qd]))[0] - c * qd
        qd += tau / J * dt
        q += qd * dt
        if abs(sp) < b / 2:
            (up if k <= 20000 else down).setdefault(round(sp / b, 2), q)
    keys = sorted(set(up) & set(down))
    width = np.mean([down[x] - up[x] for x in keys])
    assert width == pytest.approx(b, rel=0.1)
    assert _servo().torque(np.array([0.0]), np.zeros(1))[0] == 0.0  # no play: no loop


def test_torque_limit_is_the_stall_torque_falling_to_zero_at_the_no_load_speed():
    s = _servo(servo_stall_torque=1.4, servo_no_load_speed=6.0)
    s.reset(np.array([1.0]))  # a large error: the limit binds
    assert s.torque(np.zeros(1), np.zeros(1))[0] == pytest.approx(1.4)
    assert s.torque(np.zeros(1), np.array([3.0]))[0] == pytest.approx(0.7, abs=1e-12)
    assert s.torque(np.zeros(1), np.array([6.5]))[0] == 0.0
    assert s.torque(np.zeros(1), np.array([-3.0]))[0] == pytest.approx(1.4)  # braking: all of it


def test_the_stall_torque_replaces_the_robot_files_actuator_limit():
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    assert 'forcerange="-1.4 1.4"' in SimRobot(spec, SimSettings(servo_stall_torque=1.4)).mjcf
    assert f'forcerange="-{spec.servo.max_torque!r} {spec.servo.max_torque!r}"' in SimRobot(spec).mjcf
    assert not SimSettings().hardware_servo and SimSettings(servo_backlash=1e-3).hardware_servo
    with pytest.raises(ValueError, match="servo_backlash must be a finite number >= 0"):
        SimSettings(servo_backlash=-1.0)


# --- sensor -------------------------------------------------------------------------------


def _yaw_series(times: np.ndarray, rate_rad_s: float = 1.0) -> np.ndarray:
    from hexapose import _core

    return np.stack([_core.euler_to_matrix(np.array([rate_rad_s * t, 0.0, 0.0]), "paper") for t in times])


def _heading(R: np.ndarray) -> np.ndarray:
    from hexapose import _core

    return _core.matrices_to_euler(R, "paper")[:, 0]


def test_the_series_reading_equals_the_live_readings_with_noise_and_a_fixed_bias():
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    robot = SimRobot(spec)
    robot.reset(_stance_q(), spec.stance.body_position, np.eye(3))
    settings = ImuSettings(noise_deg=(0.5, 0.2, 0.1), bias_deg=(0.1, 0.0, -0.2), seed=7)
    live, truth, times = Imu(settings), [], []
    readings = []
    for _ in range(30):
        robot.step(2)
        readings.append(live.read(robot).R_WB)
        truth.append(robot.body_rotation())
        times.append(robot.time)
    series = Imu(settings).measure_series(np.array(times), np.array(truth))
    np.testing.assert_allclose(series, np.array(readings), atol=1e-12)


def test_readings_are_held_between_output_instants_and_show_the_state_a_latency_earlier():
    times = np.arange(0, 101) * 1e-3  # 1 kHz samples over 0.1 s, heading = t rad
    R = _yaw_series(times)
    held = _heading(Imu(ImuSettings(rate=200.0)).measure_series(times, R))
    # a new reading every 5 ms, made at the multiple of 5 ms, held until the next
    np.testing.assert_allclose(held, np.floor(times / 0.005 + 1e-9) * 0.005, atol=1e-12)
    late = _heading(Imu(ImuSettings(latency=0.01)).measure_series(times, R))
    np.testing.assert_allclose(late[10:], times[:-10], atol=1e-12)
    assert np.all(late[:10] == 0.0)  # before the first sample: the first


def test_readings_are_rounded_to_the_resolution():
    times = np.array([0.0, 1.0])
    R = _yaw_series(times, math.radians(0.123))
    h = np.degrees(_heading(Imu(ImuSettings(resolution_deg=0.05)).measure_series(times, R)))
    np.testing.assert_allclose(h, [0.0, 0.1], atol=1e-9)


def test_the_random_bias_is_fixed_in_a_run_shared_by_the_seeds_runs_and_new_with_a_seed():
    times = np.arange(50) * 1e-3
    R = _yaw_series(times, 0.0)
    s = ImuSettings(bias_sigma_deg=(1.0, 1.0, 1.0), seed=3)
    a0 = _heading(Imu(s).measure_series(times, R, run=0))
    a1 = _heading(Imu(s).measure_series(times, R, run=1))
    other = _heading(Imu(dataclasses.replace(s, seed=4)).measure_series(times, R))
    per_run = _heading(Imu(dataclasses.replace(s, bias_per_run=True)).measure_series(times, R, run=1))
    assert np.ptp(a0) < 1e-12 and abs(a0[0]) > 1e-4  # constant, and not zero
    assert np.array_equal(a0, a1)  # one sensor in one session
    assert abs(other[0] - a0[0]) > 1e-4 and abs(per_run[0] - a0[0]) > 1e-4
    with pytest.raises(ValueError, match="measure_series"):
        Imu(s).read(None)


def test_each_run_of_a_seed_gets_its_own_noise():
    times = np.arange(50) * 1e-3
    R = _yaw_series(times, 0.0)
    s = ImuSettings(noise_deg=(0.1, 0.1, 0.1), seed=3)
    a, b = (_heading(Imu(s).measure_series(times, R, run=j)) for j in (0, 1))
    assert np.std(a) > 0 and not np.allclose(a, b)


# --- scenario and intervals ----------------------------------------------------------------


def test_the_hardware_scenario_holds_the_cited_numbers():
    s = load_scenario_file(packaged_scenario_path("paper-hardware"))
    assert s.sim.servo_ticks_per_turn == 4096  # XL430-W250 resolution
    assert s.sim.servo_backlash == pytest.approx(math.radians(0.25))
    assert s.sim.servo_stall_torque == 1.4
    assert s.sim.servo_no_load_speed == pytest.approx(57 * 2 * math.pi / 60)
    assert (s.sensor.rate, s.sensor.resolution_deg) == (200.0, 180 / 32768)
    text = packaged_scenario_path("paper-hardware").read_text(encoding="utf-8")
    with pytest.raises(ScenarioFileError, match=r"sim.servo_backlash_deg: must be >= 0"):
        parse_scenario_toml(text.replace("servo_backlash_deg = 0.25", "servo_backlash_deg = -0.25"))
    with pytest.raises(ScenarioFileError, match=r"sensor.rate: must be >= 0"):
        parse_scenario_toml(text.replace("rate = 200.0", "rate = -1.0"))


def test_t_quantiles_and_intervals_match_the_tables():
    for df, t in ((2, 4.302653), (4, 2.776445), (11, 2.200985), (19, 2.093024), (60, 2.000298)):
        assert t_quantile_975(df) == pytest.approx(t, abs=1e-5)
    s = interval_stats([2.0, None, 3.0, 4.0])  # None (an undefined reduction) is left out
    half = 4.302653 / math.sqrt(3)
    assert s["n"] == 3 and s["mean"] == 3.0 and s["sd"] == 1.0
    np.testing.assert_allclose(s["ci95"], [3 - half, 3 + half], atol=1e-5)
    np.testing.assert_allclose(s["pi95"], [3 - 4.302653 * math.sqrt(4 / 3), 3 + 4.302653 * math.sqrt(4 / 3)],
                               atol=1e-5)
    assert s["mean_nonzero"] and not s["detectable"]
    assert interval_stats([5.0, 5.1, 4.9, 5.05])["detectable"]


# --- seeds -------------------------------------------------------------------------------

_SHORT = """
schema = 1
name = "short-hardware"
[start]
position = [0.0, 0.0, 0.29]
attitude_deg = [0.0, 0.0, 0.0]
convention = "paper"
[goal]
position = [0.0, 0.0, 0.28]
attitude_deg = [0.5, 1.0, 0.5]
convention = "paper"
[motion]
duration = 0.2
profile = "linear"
rotation = "paper_euler"
control_rate = 1000.0
settle = 0.1
hold = 0.1
corrections = ["none", "rolling"]
[sim]
servo_ticks_per_turn = 4096
servo_backlash_deg = 0.25
servo_stall_torque = 1.4
servo_no_load_speed_rpm = 57.0
[sensor]
rate = 200.0
resolution_deg = 0.0054931640625
noise_deg = [0.01, 0.01, 0.01]
bias_sigma_deg = [0.05, 0.05, 0.05]
latency = 0.005
"""


def test_the_physics_does_not_depend_on_the_sensor_seed():
    robot = Robot.default()
    s0 = parse_scenario_toml(_SHORT)
    s5 = dataclasses.replace(s0, sensor=dataclasses.replace(s0.sensor, seed=5))
    _, _, traj = plan_for(robot, s0)
    a, b = (simulate_correction(robot, s, traj, "none") for s in (s0, s5))
    assert np.array_equal(a.R_WB, b.R_WB) and np.array_equal(a.q_meas, b.q_meas)
    assert not np.allclose(a.euler, b.euler)


def test_three_seeds_give_intervals_per_reduction_and_write_the_run_folder(tmp_path):
    robot = Robot.default()
    scenario = parse_scenario_toml(_SHORT)
    result = run_seeds(robot, scenario, tmp_path, 3, ["none", "rolling"], workers=2)
    for name in ("metrics.json", "report.md", "seeds.csv", "reductions.png"):
        assert (tmp_path / name).stat().st_size > 0
    point = json.loads((tmp_path / "metrics.json").read_text())["seeds"]["points"][0]
    assert point == json.loads(json.dumps(result.metrics["seeds"]["points"][0]))
    for d in ("paper", "floor_referenced"):
        values = [row["rolling"][d]["roll"] for row in point["per_seed"]]
        st = point["stats"]["rolling"][d]["roll"]
        assert st["n"] == 3 and st["mean"] == pytest.approx(np.mean(values))
        assert len(set(values)) == 3  # every seed reads the motion differently
        assert st["ci95"][0] < st["mean"] < st["ci95"][1]
    assert "| scenario | `rolling` | floor-referenced |" in (tmp_path / "report.md").read_text()

    # a noiseless sensor: every seed gives the exact sensor's reduction, a zero-width interval
    exact = dataclasses.replace(scenario, sensor=ImuSettings())
    quiet = run_seeds(robot, exact, tmp_path / "exact", 2, ["none", "rolling"], workers=1)
    p = quiet.metrics["seeds"]["points"][0]
    st = p["stats"]["rolling"]["floor_referenced"]["heading"]
    assert st["sd"] == 0.0
    assert st["mean"] == pytest.approx(p["exact_sensor"]["rolling"]["floor_referenced"]["heading"])


def test_a_scenario_sensor_drift_reaches_the_sensor_and_a_bad_one_is_refused_naming_the_key():
    from hexapose.scenario import ScenarioFileError

    s = parse_scenario_toml(_SHORT + "drift_deg_s = [0.05, 0.0, 0.0]\n")
    assert s.sensor.drift_deg_s == (0.05, 0.0, 0.0) and parse_scenario_toml(_SHORT).sensor.drift_deg_s == (0.0, 0.0, 0.0)
    with pytest.raises(ScenarioFileError, match=r"sensor\.drift_deg_s"):
        parse_scenario_toml(_SHORT + "drift_deg_s = [0.05, 0.0]\n")
