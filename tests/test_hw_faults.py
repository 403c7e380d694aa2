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

from hexapose.hardware.settings import RunSettings
from hexapose.run import prepare, stream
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
    """The run folder of any ending: run.json and report.md name the stop, events.jsonl ends
    with it, and commands.csv holds every command handed to the port, in order."""
    commands = rows(out / "commands.csv")
    assert len(commands) == summary["commands_sent"]
    assert [int(r[0]) for r in commands] == list(range(len(commands)))
    assert len(rows(out / "imu.csv")) == summary["samples_received"]
    last = json.loads((out / "events.jsonl").read_text().splitlines()[-1])
    assert last["event"] == "stop" and last["code"] == summary["code"]
    assert last["commands_sent"] == summary["commands_sent"]
    report = (out / "report.md").read_text()
    assert f"code `{summary['code']}`" in report and summary["reason"] in report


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


def fail_next_command_write(monkeypatch, action):
    """From now on, the first flush after a Sync Write of Goal Position (a command, not a
    status request) runs `action` inside `termios.tcdrain`, where pyserial waits for the
    bytes to leave: an adapter unplugged or a Ctrl-C in the middle of a write."""
    import serial
    import termios

    real_write, real_drain = serial.Serial.write, termios.tcdrain
    last = {"command": False, "done": False}

    def write(self, data):
        last["command"] = len(data) > 7 and data[7] == 0x83  # instruction byte: SYNC_WRITE
        return real_write(self, data)

    def drain(fd):
        if last["command"] and not last["done"]:
            last["done"] = True
            action(fd)
        return real_drain(fd)

    monkeypatch.setattr(serial.Serial, "write", write)
    monkeypatch.setattr(termios, "tcdrain", drain)


def test_link_write_failing_in_tcdrain_is_a_link_error():
    """A pty whose master is closed while tcdrain waits: termios.error, not an OSError,
    must come out as LinkError."""
    import os
    import termios

    from hexapose.hardware.link import LinkError, SerialLink

    master, slave = os.openpty()
    link = SerialLink(os.ttyname(slave), 1_000_000)
    real = termios.tcdrain

    def drain(fd):
        os.close(master)
        real(fd)

    try:
        termios.tcdrain = drain
        with pytest.raises(LinkError, match="write failed"):
            link.write(b"x")
    finally:
        termios.tcdrain = real
        link.close()
        os.close(slave)


def test_adapter_unplugged_during_a_command_write_stops_safely_with_the_log(
        robot, scenario, make_virtual, tmp_path, monkeypatch):
    import termios

    v = make_virtual()

    def unplug(fd):
        raise termios.error(5, "Input/output error")

    prepared, result, s = go(robot, scenario, v, tmp_path,
                             fault=lambda: fail_next_command_write(monkeypatch, unplug))
    assert result.code == "servo_link_error" and "write failed" in result.reason
    # the command whose write failed is in the log: it may have reached the bus
    assert s["commands_sent"] == FAULT_AT + 2
    assert_log_complete_up_to_the_stop(tmp_path, s)
    events = [json.loads(ln) for ln in (tmp_path / "events.jsonl").read_text().splitlines()]
    (failed,) = [e for e in events if e["event"] == "write_failed"]
    assert failed["step"] == FAULT_AT + 1


def test_ctrl_c_during_a_command_write_keeps_that_command_in_the_log(
        robot, scenario, make_virtual, tmp_path, monkeypatch):
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path, fault=lambda: fail_next_command_write(
        monkeypatch, lambda fd: signal.raise_signal(signal.SIGINT)))
    assert result.code == "interrupted"
    # the write went through (the flag is read at the next tick), and its row is logged
    assert s["commands_sent"] == FAULT_AT + 2
    assert_log_complete_up_to_the_stop(tmp_path, s)
    last = [int(x) for x in rows(tmp_path / "commands.csv")[-1][4:]]
    time.sleep(0.05)
    # the pose the robot holds is the last command in the log
    np.testing.assert_array_equal(last, prepared.commands.device[FAULT_AT + 1].reshape(-1))
    np.testing.assert_allclose(v.goal_angles(), prepared.q[FAULT_AT + 1], atol=2 * math.pi / 4096)


def test_some_servos_going_silent_stops_the_run_naming_them(robot, scenario, make_virtual,
                                                            tmp_path):
    v = make_virtual()
    lost = list(range(5, 15))  # 10 of the 18 servos stop answering, the others go on
    prepared, result, s = go(robot, scenario, v, tmp_path, fault=lambda: v.silence_servo_ids(lost))
    assert result.code == "servo_silent"
    assert "servos silent" in result.reason and "while the others answer" in result.reason
    # the first to run out of time are named, and the others that left a request unanswered
    def id_set(text):
        ids = set()
        for part in text.split(", "):
            a, _, b = part.partition("-")
            ids |= set(range(int(a), int(b or a) + 1))
        return ids

    first = id_set(result.reason.split("dynamixel ids ")[1].split(" gave")[0])
    late = id_set(result.reason.split("; ids ")[1].split(" did not")[0])
    assert first and first <= set(lost) and not first & late
    assert first | late == set(lost)
    # stopped within about the watchdog (0.2 s = 20 commands) after the fault
    assert FAULT_AT < s["commands_sent"] <= FAULT_AT + 20 + 5
    assert_log_complete_up_to_the_stop(tmp_path, s)


def test_a_software_error_in_the_loop_stops_safely_with_the_traceback_logged(
        robot, scenario, make_virtual, tmp_path):
    v = make_virtual()

    def bug():
        raise RuntimeError("a bug")

    prepared, result, s = go(robot, scenario, v, tmp_path, fault=bug)
    assert result.code == "failed" and "RuntimeError: a bug" in result.reason
    assert s["commands_sent"] == FAULT_AT + 1
    assert_log_complete_up_to_the_stop(tmp_path, s)
    events = [json.loads(ln) for ln in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert any(e["event"] == "traceback" and "RuntimeError" in e["text"] for e in events)


def test_garbage_on_the_servo_line_is_counted_and_the_run_completes(robot, scenario,
                                                                    make_virtual, tmp_path):
    v = make_virtual()
    noise = bytes(range(256)) + b"\xff\xff\xfd\x00" + b"#0P1500T10\r" * 4

    def garbage():
        v.send_servo_bytes(noise)

    prepared, result, s = go(robot, scenario, v, tmp_path, fault=garbage)
    assert result.code == "completed", result.reason
    assert s["counters"]["servo"]["discarded_bytes"] > 0
    assert s["commands_sent"] == len(prepared.trajectory)


def test_a_servo_id_not_on_the_bus_is_named_before_any_command(robot, scenario, make_virtual,
                                                               tmp_path):
    from dataclasses import replace

    from hexapose import Robot

    v = make_virtual()  # the bus has ids 1-18
    cal = robot.spec.calibration
    legs = (replace(cal.legs[0], ids=(99, 2, 3)),) + cal.legs[1:]
    other = Robot(replace(robot.spec, calibration=replace(cal, legs=legs)))
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port)
    result = stream(prepare(other, scenario, settings), settings, tmp_path)
    assert result.code == "servo_missing"
    assert "dynamixel id 99 (leg 1 coxa) did not answer a ping" in result.reason
    assert "17 of 18 listed servos did" in result.reason
    assert "ids not in the calibration answered: [1]" in result.reason
    assert v.counters["sync_writes"] == 0
    assert_log_complete_up_to_the_stop(tmp_path, json.loads((tmp_path / "run.json").read_text()))


def test_a_device_that_does_not_speak_dynamixel_is_named(robot, scenario, tmp_path):
    """A port where something answers every write with bytes that are no DYNAMIXEL 2.0
    packet (another protocol, or the wrong baud rate)."""
    import os
    import threading

    master, slave = os.openpty()
    stop = threading.Event()

    def foreign():
        while not stop.is_set():
            try:
                data = os.read(master, 4096)
            except OSError:
                return
            if data:
                os.write(master, b"\x55\x55\x01\x07\x1c\x00\x00\x01" * 3)

    t = threading.Thread(target=foreign, daemon=True)
    t.start()
    try:
        settings = RunSettings(servo="dynamixel2", servo_port=os.ttyname(slave))
        result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    finally:
        stop.set()
        os.close(slave)
        os.close(master)
        t.join(2)
    assert result.code == "servo_silent"
    assert "no DYNAMIXEL 2.0 status packet" in result.reason and "--baud" in result.reason
    assert_log_complete_up_to_the_stop(tmp_path, json.loads((tmp_path / "run.json").read_text()))


def test_nothing_on_the_port_says_what_to_check(robot, scenario, tmp_path):
    import os

    master, slave = os.openpty()
    try:
        settings = RunSettings(servo="dynamixel2", servo_port=os.ttyname(slave))
        result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    finally:
        os.close(slave)
        os.close(master)
    assert result.code == "servo_silent" and "nothing came back at all" in result.reason
    assert "power" in result.reason and "--baud" in result.reason


@pytest.mark.parametrize("port, words", [
    ("/dev/hexapose-no-such-port", "no such device"),
    ("/etc/hostname", "not a serial port"),
])
def test_a_bad_port_path_is_one_line_and_a_stopped_run(port, words, tmp_path, capsys):
    from hexapose.cli import main

    scenario_file = tmp_path / "short.toml"
    scenario_file.write_text(SHORT)
    status = main(["run", "--scenario", str(scenario_file), "--servo", "dynamixel2",
                   "--servo-port", port, "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 1 and err.count("\n") == 1, err
    assert err.startswith(f"hexapose: run stopped: servo port {port}: cannot open: {words}")
    s = json.loads((tmp_path / "out" / "run.json").read_text())
    assert s["code"] == "servo_link_error" and s["commands_sent"] == 0


def test_a_port_in_use_by_another_run_is_refused(robot, scenario, make_virtual, tmp_path):
    from hexapose.hardware.link import SerialLink

    v = make_virtual()
    with SerialLink(v.servo_port, 1_000_000):  # the other run
        settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port)
        result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    assert result.code == "servo_link_error" and "busy" in result.reason
    assert v.counters["pings"] == 0


def test_swapped_ports_are_named_before_any_command(robot, scenario, make_virtual, tmp_path):
    v = make_virtual()
    settings = RunSettings(servo="dynamixel2", servo_port=v.imu_port, imu_port=v.servo_port)
    result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    assert result.code == "servo_silent"
    assert "no DYNAMIXEL 2.0 status packet" in result.reason
    assert v.counters["sync_writes"] == 0
    assert_log_complete_up_to_the_stop(tmp_path, json.loads((tmp_path / "run.json").read_text()))


def test_a_sensor_port_that_sends_something_else_is_named(robot, scenario, make_virtual, tmp_path):
    import os
    import threading

    from hexapose.hardware import dynamixel2

    v = make_virtual()
    master, slave = os.openpty()
    stop = threading.Event()

    def servo_like():  # a DYNAMIXEL status packet every 5 ms, never a WitMotion frame
        packet = dynamixel2.status_packet(1, 0, bytes(4))
        while not stop.wait(0.005):
            try:
                os.write(master, packet)
            except OSError:
                return

    t = threading.Thread(target=servo_like, daemon=True)
    t.start()
    try:
        settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port,
                               imu_port=os.ttyname(slave))
        result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    finally:
        stop.set()
        t.join(2)
        os.close(slave)
        os.close(master)
    assert result.code == "sensor_silent"
    assert "no WitMotion angle frame" in result.reason and "--imu-port" in result.reason
    assert_log_complete_up_to_the_stop(tmp_path, json.loads((tmp_path / "run.json").read_text()))


def test_the_virtual_robot_closing_its_ports_mid_run_stops_safely(robot, scenario, make_virtual,
                                                                  tmp_path):
    """The real thing behind an unplugged adapter: the other end of the pty goes away."""
    v = make_virtual()
    prepared, result, s = go(robot, scenario, v, tmp_path, fault=v.stop)
    assert result.code in ("servo_link_error", "servo_silent", "sensor_link_error",
                           "sensor_silent"), result.reason
    assert FAULT_AT < s["commands_sent"] < len(prepared.trajectory)
    assert_log_complete_up_to_the_stop(tmp_path, s)


def test_the_same_port_for_servos_and_sensor_is_refused():
    from hexapose.errors import HexaposeError

    with pytest.raises(HexaposeError, match="are the same port"):
        RunSettings(servo="dynamixel2", servo_port="/dev/ttyUSB0", imu_port="/dev/ttyUSB0")


def test_an_exit_from_inside_the_loop_still_writes_the_folder_then_exits(
        robot, scenario, make_virtual, tmp_path):
    v = make_virtual()
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port)

    def leave(k):
        if k == FAULT_AT:
            raise SystemExit(3)

    with pytest.raises(SystemExit):
        stream(prepare(robot, scenario, settings), settings, tmp_path, on_step=leave)
    s = json.loads((tmp_path / "run.json").read_text())
    assert s["code"] == "failed" and "SystemExit" in s["reason"]
    assert s["commands_sent"] == FAULT_AT + 1
    assert_log_complete_up_to_the_stop(tmp_path, s)
    # and a completed run's report shows its figure
    result = stream(prepare(robot, scenario, settings), settings, tmp_path / "again")
    assert result.code == "completed", result.reason
    assert "![attitude](attitude.png)" in (tmp_path / "again" / "report.md").read_text()


def test_a_servo_with_another_control_table_is_refused_before_any_command(
        robot, scenario, make_virtual, tmp_path):
    v = make_virtual()
    v.model_numbers[7] = 350  # an XL-320 on the bus: its Goal Position is not at 116
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port)
    result = stream(prepare(robot, scenario, settings), settings, tmp_path)
    assert result.code == "servo_error"
    assert "dynamixel id 7: model 350 (XL-320)" in result.reason
    assert v.counters["sync_writes"] == 0 and v.counters["writes"] == 0
    assert_log_complete_up_to_the_stop(tmp_path, json.loads((tmp_path / "run.json").read_text()))
