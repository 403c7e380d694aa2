"""`hexapose run`'s planned trajectory on the drive's real-time loop (drive/loop.run_loop with a
drive/sources.TrajectorySource), with a body that records what it is sent: no serial port."""

from __future__ import annotations

import csv
import json
import pathlib

import numpy as np
import pytest

from hexapose import Robot
from hexapose.drive import DriveResult
from hexapose.runtime import RunResult, TrajectorySource, run_loop
from hexapose.runtime.stops import Stop, StopSignals
from hexapose.run import streaming as hw_run

from cue_body import CueBody
from hexapose.hardware.log import EventLog
from hexapose.hardware.settings import RunSettings
from hexapose.run import prepare
from hexapose.scenario import parse_scenario_toml

SHORT = (pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text()


@pytest.fixture(scope="module")
def prepared():
    scenario = parse_scenario_toml(SHORT, "short.toml")
    return prepare(Robot.default(), scenario, RunSettings(servo="dynamixel2", servo_port="unused"))


def _play(prepared, out, body):
    motion = prepared.scenario.motion
    rate = motion.control_rate
    n_settle, n_hold = int(round(motion.settle * rate)), int(round(motion.hold * rate))
    source = TrajectorySource(prepared.trajectory.times, prepared.q, prepared.commands.device, rate,
                              n_settle, n_hold, out, prepared.robot.joint_names)
    events = EventLog(out / "events.jsonl")
    with StopSignals() as signals:
        end = run_loop(source, body, events, signals, overrun_s=None)
    events.close()
    return source, end, n_settle, n_hold


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def test_a_plan_on_the_loop_sends_each_sample_once_in_order_and_nothing_while_settling_or_holding(
        prepared, tmp_path):
    body = CueBody()
    source, end, n_settle, n_hold = _play(prepared, tmp_path, body)
    N = len(prepared.trajectory)
    assert end.stop.code == "completed" and end.n_sent == N
    np.testing.assert_array_equal(body.started_at, prepared.q[0])  # the startup checks the first pose
    assert body.ticks == list(range(N))
    for j, q in body.sent:
        np.testing.assert_array_equal(q, prepared.q[j])
    # every tick checks the body, the settle and hold ones too
    assert n_settle > 0 and n_hold > 0 and body.advanced == n_settle + N + n_hold
    # commands.csv: every command, the device values run checked, each sent on its planned deadline
    rows = _rows(tmp_path / "commands.csv")
    assert rows[0][:4] == ["step", "t_plan_s", "t_sent_s", "send_error_s"] and len(rows) == 1 + N
    table = np.array([[float(x) for x in r] for r in rows[1:]])
    np.testing.assert_array_equal(table[:, 0], np.arange(N))
    np.testing.assert_array_equal(table[:, 1], prepared.trajectory.times)
    np.testing.assert_allclose(table[:, 2] - table[:, 3], table[:, 1], atol=1e-9)  # sent - late = deadline
    np.testing.assert_array_equal(table[:, 4:], prepared.commands.device.reshape(N, -1))
    np.testing.assert_array_equal(source.sent_error, table[:, 3])
    last = json.loads((tmp_path / "events.jsonl").read_text().splitlines()[-1])
    assert last["event"] == "stop" and last["code"] == "completed" and last["commands_sent"] == N
    assert body.stopped_with == "completed"


def test_a_fault_the_body_sees_stops_the_plan_after_that_command_with_the_log_complete(prepared, tmp_path):
    def fault():
        raise Stop("servo_error", "servo error: dynamixel id 5: overload")

    body = CueBody(at=7, what=fault, when="advance")
    _, end, _, _ = _play(prepared, tmp_path, body)
    assert end.stop.code == "servo_error" and body.stopped_with == "servo_error"
    assert end.n_sent == 8 and body.ticks == list(range(8))
    assert len(_rows(tmp_path / "commands.csv")) == 1 + 8
    last = json.loads((tmp_path / "events.jsonl").read_text().splitlines()[-1])
    assert last["event"] == "stop" and last["commands_sent"] == 8 and last["on_stop"] == "hold"


def test_run_and_drive_have_one_result_type_and_one_set_of_stop_signals():
    assert hw_run.RunResult is RunResult is DriveResult
    assert hw_run._StopSignals is StopSignals and hw_run._Stop is Stop
