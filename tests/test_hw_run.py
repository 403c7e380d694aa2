"""`hexapose run` end to end: plan, check, stream to the virtual robot over ptys, log, report.

Every run here is short (0.5 s of motion at 100 Hz) and bounded: the virtual robot's ports
are closed and its thread joined in a fixture finaliser, subprocesses are killed on failure.
"""

from __future__ import annotations

import pathlib
import csv
import json
import math
import os
import queue
import select
import subprocess
import sys
import threading

import numpy as np
import pytest

from hexapose.cli import main
from hexapose.metrics import attitude_block
from hexapose.experiment.simulation import simulate_correction
from hexapose.hardware.settings import RunSettings
from hexapose.run import prepare, run, stream
from hexapose.hardware.virtual import VirtualRobot, VirtualSettings
from hexapose.scenario import parse_scenario_toml, plan_for

SHORT = (pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text()


@pytest.fixture(scope="module")
def scenario():
    return parse_scenario_toml(SHORT, "short.toml")


@pytest.fixture
def virtual(robot):
    v = VirtualRobot(robot.spec, VirtualSettings(imu_rate_hz=100.0)).start()
    try:
        yield v
    finally:
        v.stop()
    assert v.error is None, v.error


def settings_for(v, **kw):
    # the watchdog at its largest (1 s, was the default 0.2 s): these runs test what a run logs,
    # not how soon a silent link stops it (tests/test_hw_faults.py does), and they run beside the
    # page's browser tests on two cores, where the virtual robot's thread once went unanswered
    # for 0.2 s (`servo_silent` in a fresh clone's real-time run, session 17)
    kw.setdefault("watchdog_s", 1.0)
    return RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port,
                       baud=1_000_000, default_calibration=True, **kw)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def log_shape(n_commands: int, scenario, robot) -> tuple[int, int, int]:
    """(K, n_legs, 3): the recording of a completed run, its commands then the hold."""
    n_hold = int(round(scenario.motion.hold * scenario.motion.control_rate))
    return (n_commands + n_hold, robot.n_legs, 3)



def _put_lines(stream, lines: "queue.Queue") -> None:
    """Each line of a child's pipe into `lines`, until the pipe ends or is closed (the test's
    `communicate` at its end closes it under this thread)."""
    try:
        for line in stream:
            lines.put(line)
    except ValueError:  # I/O operation on closed file
        pass

def test_run_on_virtual_robot_follows_the_plan_and_logs_every_command(robot, scenario, virtual,
                                                                      tmp_path):
    settings = settings_for(virtual)
    prepared = prepare(robot, scenario, settings)
    told: list[tuple[str, int, int]] = []
    result = stream(prepared, settings, tmp_path, steps=lambda name, i, n: told.append((name, i, n)))
    assert result.code == "completed", result.reason
    s = json.loads((tmp_path / "run.json").read_text())
    assert s["code"] == "completed" and s["reason"] == "completed"
    # the folder's writing told step by step after the loop (the progress line), every file there
    names = ["report.md", "attitude.png", "joints.png", "log.npz", "log.mcap"]
    assert told == [(name, i, len(names)) for i, name in enumerate(names)]
    assert all((tmp_path / name).exists() for name in names)

    # every command of the plan was sent once, in order, with the checked device values
    header, rows = read_csv(tmp_path / "commands.csv")
    N = len(prepared.trajectory)
    assert s["commands_sent"] == s["commands_planned"] == N == len(rows)
    assert [int(r[0]) for r in rows] == list(range(N))
    device = np.array([[int(x) for x in r[4:]] for r in rows])
    np.testing.assert_array_equal(device, prepared.commands.device.reshape(N, -1))
    # and the servos received them: the bus holds the last one as its goal
    assert virtual.counters["sync_writes"] == N
    np.testing.assert_allclose(virtual.goal_angles(), prepared.q[-1], atol=2 * math.pi / 4096)

    # the sensor was read all along: about 100 Hz over settle + motion + hold (1.0 s)
    _, imu_rows = read_csv(tmp_path / "imu.csv")
    assert len(imu_rows) == s["samples_received"]
    assert 50 <= len(imu_rows) <= 200
    assert s["counters"]["sensor"]["checksum_errors"] == 0
    assert s["counters"]["sensor"]["other_frames"].get("0x51", 0) > 0  # counted, not an error

    # the measured attitude reaches the goal, as the simulation does
    a = s["attitude"]
    np.testing.assert_allclose(a["final_measured_deg"], [2.0, 3.0, 2.0], atol=0.1)
    for axis in ("heading", "roll", "pitch"):
        assert abs(a["final_deg"][axis]) < 0.1

    # errors over the motion of the same order as the experiment's on the same plan
    _, _, trajectory = plan_for(robot, scenario)
    sim = attitude_block(simulate_correction(robot, scenario, trajectory, "rolling"), False)
    for axis in ("heading", "roll", "pitch"):
        hw, ref = a["motion"][axis]["rms_deg"], sim["motion"][axis]["rms_deg"]
        # the bus carries positions only (no velocity feed-forward) and the link adds latency
        assert hw <= ref + 0.5, (axis, hw, ref)
        assert hw > 0.0

    # timing is reported (not asserted beyond a sanity bound)
    j = s["jitter"]
    assert j["samples"] == N and j["median_ms"] <= j["p99_ms"] <= j["max_ms"]
    assert 0 <= j["median_ms"] < 50.0
    for name in ("report.md", "attitude.png", "plan.csv", "servo.csv", "events.jsonl",
                 "robot.toml", "scenario.toml"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert "Ended: completed" in (tmp_path / "report.md").read_text()
    # the joint part of the run's recording: the commands sent and the positions the servos
    # reported, which follow them (the virtual robot's servos track within a few degrees)
    assert (tmp_path / "joints.png").stat().st_size > 0
    with np.load(tmp_path / "log.npz") as log:
        np.testing.assert_array_equal(log[f"{s['correction']}.q_cmd"][:N], prepared.q)
        q_meas = log[f"{s['correction']}.q_meas"]
    assert q_meas.shape == log_shape(N, scenario, robot)
    tracking = json.loads((tmp_path / "metrics.json").read_text())["corrections"][s["correction"]]["joint_tracking"]
    assert tracking == s["joint_tracking"] and tracking["instants"] > 0.9 * N   # over the motion
    assert 0.0 < tracking["rms_deg"] < 3.0
    last = json.loads((tmp_path / "events.jsonl").read_text().splitlines()[-1])
    assert last["event"] == "stop" and last["code"] == "completed"


def test_heartbeat_replies_are_logged_with_present_positions(robot, scenario, virtual, tmp_path):
    result = run(robot, scenario, settings_for(virtual), tmp_path)
    assert result.code == "completed", result.reason
    _, rows = read_csv(tmp_path / "servo.csv")
    positions = [int(r[3]) for r in rows if r[3]]
    assert len(positions) >= 18 + 5  # the startup reads and the streaming heartbeats
    assert all(0 <= p <= 4095 for p in positions)
    assert result.summary["counters"]["servo"]["heartbeats_sent"] >= 5
    # every heartbeat reply carries the servo's Present Load too, and the feet's loads estimated
    # from them (loads.csv, a row a tick) carry the robot's weight once every servo has answered
    loads = [int(r[4]) for r in rows if r[4]]
    assert len(loads) >= 5 and all(-1000 <= x <= 1000 for x in loads)
    header, load_rows = read_csv(tmp_path / "loads.csv")
    assert header == ["t_s", *(f"load_{leg}_N" for leg in robot.leg_names)]
    known = np.array([[float(x) for x in r[1:]] for r in load_rows if all(r[1:])])
    weight = 9.81 * (robot.spec.masses.body + robot.n_legs * (robot.spec.masses.coxa + robot.spec.masses.femur
                                                              + robot.spec.masses.tibia + robot.spec.masses.foot))
    assert len(known) > 10
    assert np.median(known.sum(axis=1)) == pytest.approx(weight, rel=0.1)


def without_calibration(text):
    """A robot file's text with its [calibration] tables taken out (up to the next [[legs]])."""
    if "\n[calibration]\n" not in text:
        return text
    start = text.index("\n[calibration]\n") + 1
    return text[:start] + text[text.index("\n[[legs]]", start) + 1:]


def calibrated_toml(robot, limits="[0, 4095]"):
    """The default robot file with its [calibration] table replaced by one with `limits`."""
    lines = ["[calibration]", 'protocol = "dynamixel2"', "units_per_turn = 4096.0",
             "centre = 2048", f"device_limits = {limits}", "max_speed_deg_s = 300.0"]
    for i, leg in enumerate(robot.spec.legs):
        direction = "[1, -1, -1]" if leg.p_BO[1] > 0 else "[1, 1, 1]"
        lines += [f'[calibration.legs."{leg.name}"]', f"ids = [{3 * i + 1}, {3 * i + 2}, {3 * i + 3}]",
                  f"direction = {direction}"]
    text = without_calibration(robot.spec.text)
    cut = text.index("\n[[legs]]\n") + 1
    return text[:cut] + "\n".join(lines) + "\n\n" + text[cut:]


def test_trajectory_breaking_a_servo_limit_is_refused_before_any_byte(robot, scenario, tmp_path,
                                                                     capsys):
    # device limits that hold the start of the plan but not all of it
    device = prepare(robot, scenario, RunSettings(servo="dynamixel2", servo_port="unused",
                                                  baud=1_000_000,
                                                  default_calibration=True)).commands.device
    start_min, plan_min = int(device[0].min()), int(device.min())
    assert plan_min < start_min - 2
    robot_file = tmp_path / "limited.toml"
    robot_file.write_text(calibrated_toml(robot, f"[{start_min - 1}, 4095]"))
    scenario_file = tmp_path / "short.toml"
    scenario_file.write_text(SHORT)
    master, slave = os.openpty()
    try:
        status = main(["run", "--robot", str(robot_file), "--scenario", str(scenario_file),
                       "--servo", "dynamixel2", "--servo-port", os.ttyname(slave),
                       "--baud", "1000000", "--out", str(tmp_path / "out")])
        err = capsys.readouterr().err
        assert status == 2
        assert err.startswith("hexapose: error: ") and err.count("\n") == 1
        assert "outside the servo's limits" in err
        readable, _, _ = select.select([master], [], [], 0.2)
        assert readable == []  # the port was never written to
        assert not (tmp_path / "out").exists()
    finally:
        os.close(master)
        os.close(slave)


@pytest.mark.parametrize("args, message", [
    (["--servo", "ssc32"], "calibrated for dynamixel2; use --servo dynamixel2"),
    (["--servo", "ssc32", "--on-stop", "torque-off"], "no torque-off command"),
    # the point-foot variant has no [calibration] table
    (["--servo", "dynamixel2", "--robot", "paper-hexapod-point"], "no [calibration] table"),
    # 18 servos at 100 Hz do not fit in the XL430's factory 57600 baud
    (["--servo", "dynamixel2", "--baud", "57600", "--rate", "100"],
     "cannot carry this run: at 100 Hz"),
    # nor 1 kHz in 1 Mbaud
    (["--servo", "dynamixel2", "--rate", "1000"], "; use --rate 400"),
    # a rate so slow that the replies come too late for the watchdog
    (["--servo", "dynamixel2", "--rate", "5"], "use --rate 400, or --watchdog-ms 400"),
])
def test_bad_run_settings_are_refused_in_one_line(args, message, tmp_path, capsys):
    scenario_file = tmp_path / "short.toml"
    scenario_file.write_text(SHORT)
    master, slave = os.openpty()
    try:
        status = main(["run", "--scenario", str(scenario_file), "--servo-port",
                       os.ttyname(slave), *args])
        err = capsys.readouterr().err
        assert status == 2 and err.count("\n") == 1 and message in err, err
        assert select.select([master], [], [], 0.1)[0] == []
    finally:
        os.close(master)
        os.close(slave)


@pytest.mark.realtime  # the virtual robot of another process, streamed to in real time
def test_cli_run_drives_the_cli_virtual_robot_in_another_process(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    scenario_file = tmp_path / "short.toml"
    scenario_file.write_text(SHORT)
    proc = subprocess.Popen([sys.executable, "-m", "hexapose", "virtual-robot", "--servo",
                             "dynamixel2", "--imu", "witmotion", "--duration", "60"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # read its lines in a thread: a buffered pipe and select() do not mix
        lines: queue.Queue = queue.Queue()
        threading.Thread(target=_put_lines, args=(proc.stdout, lines), daemon=True).start()
        ports = {}
        while "imu-port" not in ports:
            line = lines.get(timeout=60)
            key, _, value = line.strip().partition(": ")
            ports[key] = value
        assert ports["servo-port"].startswith("/dev/") and ports["imu-port"].startswith("/dev/")
        status = main(["run", "--scenario", str(scenario_file), "--servo", "dynamixel2",
                       "--servo-port", ports["servo-port"], "--imu-port", ports["imu-port"],
                       "--baud", "1000000", "--default-calibration", "--live",
                       "--out", str(tmp_path / "out")])
        out = capsys.readouterr().out
        assert status == 0, out
        assert "stopped: completed" in out and "send-time error: median" in out
        assert "live plot skipped: no display" in out
        s = json.loads((tmp_path / "out" / "run.json").read_text())
        assert s["commands_sent"] == s["commands_planned"] and s["samples_received"] > 0
    finally:
        proc.terminate()
        try:
            proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0


def test_a_planned_walk_streams_to_the_virtual_robot_and_every_command_arrives(robot, scenario, virtual,
                                                                             tmp_path):
    from hexapose import plan_walk

    walk = plan_walk(robot, gait="tripod", velocity=(0.04, 0.0, 0.0), duration=1.0, ramp=0.5, rate=100.0)
    settings = settings_for(virtual)
    prepared = prepare(robot, scenario, settings, walk=walk)
    # the walk replaces the scenario's motion: its poses and its solved joint angles
    assert len(prepared.trajectory) == len(walk)
    np.testing.assert_array_equal(prepared.q, robot.solve_walk(walk, settings.correction))
    result = run(robot, scenario, settings, tmp_path, walk=walk)
    assert result.code == "completed", result.reason
    s = json.loads((tmp_path / "run.json").read_text())
    assert s["commands_sent"] == s["commands_planned"] == len(walk)
    assert virtual.counters["sync_writes"] == len(walk)
    np.testing.assert_allclose(virtual.goal_angles(), prepared.q[-1], atol=2 * math.pi / 4096)


def test_cli_run_refuses_a_walk_length_without_a_gait(capsys):
    status = main(["run", "--servo-port", "/nonexistent", "--servo", "dynamixel2", "--duration", "2"])
    assert status == 2
    assert "--walk" in capsys.readouterr().err
