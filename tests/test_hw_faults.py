"""Safety of `hexapose run`: watchdogs, servo errors, Ctrl-C, corrupted frames, refusals.

Faults are injected into the virtual robot from the run's `on_step` hook, so each happens
at a known command; every run is bounded by its watchdog (0.2 s) and a 0.5 s motion.
"""

from __future__ import annotations

import pathlib
import csv
import json
import math
import signal
import time

import numpy as np
import pytest

from hexapose.hardware.run import RunSettings, prepare, stream
from hexapose.scenario import parse_scenario_toml

SHORT = (pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text()
FAULT_AT = 20


@pytest.fixture(scope="module")
def scenario():
    return parse_scenario_toml(SHORT, "short.toml")



def go(robot, scenario, v, out, fault=None, **kw):
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port,
                           baud=1_000_000, default_calibration=True, **kw)
    prepared = prepare(robot, scenario, settings)

    def on_step(k):
        if k == FAULT_AT and fault is not None:
            fault()

    t = time.monotonic()
    result = stream(prepared, settings, out, on_step=on_step)
    assert time.monotonic() - t < 30.0
    summary = json.loads((out / "run.json").read_text())
    assert summary["code"] == result.code and summary["reason"] == result.reason
    return prepared, result, summary


def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))[1:]


def assert_log_complete_up_to_the_stop(out, summary):
    commands = rows(out / "commands.csv")
    assert len(commands) == summary["commands_sent"]
    assert [int(r[0]) for r in commands] == list(range(len(commands)))
    assert len(rows(out / "imu.csv")) == summary["samples_received"]
    last = json.loads((out / "events.jsonl").read_text().splitlines()[-1])
    assert last["event"] == "stop" and last["code"] == summary["code"]


def test_sensor_silent_stops_with_the_watchdog_and_keeps_the_log(robot, scenario, make_virtual,
                                                                tmp_path):
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path, fault=v.silence_imu)
    assert result.code == "sensor_silent" and "sensor silent" in result.reason
    # stopped within about the watchdog (0.2 s = 20 commands) after the fault
    assert FAULT_AT < s["commands_sent"] <= FAULT_AT + 20 + 5
    assert s["commands_sent"] < len(prepared.trajectory)
    assert s["samples_received"] > 20
    assert_log_complete_up_to_the_stop(tmp_path, s)
    # holding: the servos' goal is the last command sent, nothing after it
    np.testing.assert_allclose(v.goal_angles(), prepared.q[s["commands_sent"] - 1],
                               atol=2 * math.pi / 4096)
    assert s["on_stop"].startswith("hold")


def test_servo_link_silent_stops_with_the_watchdog(robot, scenario, make_virtual, tmp_path):
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path, fault=v.silence_servos)
    assert result.code == "servo_silent" and "servo link silent" in result.reason
    assert FAULT_AT < s["commands_sent"] < len(prepared.trajectory)
    assert_log_complete_up_to_the_stop(tmp_path, s)


def test_servo_error_status_stops_the_run_naming_the_error_and_torque_goes_off(
        robot, scenario, make_virtual, tmp_path):
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path,
                             fault=lambda: v.inject_servo_error(5, hardware_error=0x20),
                             on_stop="torque-off")
    assert result.code == "servo_error"
    assert "dynamixel id 5" in result.reason and "overload" in result.reason
    assert "hardware alert" in result.reason
    assert s["on_stop"] == "torque off"
    time.sleep(0.05)
    assert not v.torque_enabled().any()
    assert_log_complete_up_to_the_stop(tmp_path, s)


def test_ctrl_c_in_the_streaming_loop_stops_holding_the_last_pose(robot, scenario, make_virtual,
                                                                 tmp_path):
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path,
                             fault=lambda: signal.raise_signal(signal.SIGINT))
    assert result.code == "interrupted" and "interrupted" in result.reason
    assert s["commands_sent"] == FAULT_AT + 1
    assert_log_complete_up_to_the_stop(tmp_path, s)
    time.sleep(0.05)
    np.testing.assert_allclose(v.goal_angles(), prepared.q[FAULT_AT], atol=2 * math.pi / 4096)
    assert v.torque_enabled().all()


def test_corrupted_and_dropped_sensor_bytes_are_counted_and_the_run_completes(
        robot, scenario, make_virtual, tmp_path):
    v = make_virtual(imu_rate_hz=200.0, corrupt_frames=0.2, drop_bytes=0.005, seed=2)
    prepared, result, s = go(robot, scenario, v, tmp_path)
    assert result.code == "completed", result.reason
    sensor = s["counters"]["sensor"]
    assert sensor["checksum_errors"] > 0 and sensor["discarded_bytes"] > 0
    assert s["commands_sent"] == len(prepared.trajectory)
    np.testing.assert_allclose(s["attitude"]["final_measured_deg"], [2.0, 3.0, 2.0], atol=0.1)


def test_robot_away_from_the_start_pose_is_refused_before_any_command(robot, scenario,
                                                                     make_virtual, tmp_path):
    v = make_virtual()
    # the simulated stance sags a little under load; a tolerance below that refuses
    prepared, result, s = go(robot, scenario, v, tmp_path, start_tolerance_deg=1e-3)
    assert result.code == "not_at_start" and "not at the plan's start pose" in result.reason
    assert s["commands_sent"] == 0 and rows(tmp_path / "commands.csv") == []
    assert v.counters["sync_writes"] == 0
