"""`hexapose drive`: the online controller in real time against the simulated robot."""

from __future__ import annotations

import json
import os
import pathlib
import pty
import subprocess
import sys
import time

import numpy as np
import pytest

from hexapose.cli import main
from hexapose.drive import KeySource, Teleop
from hexapose.drive.keyboard import TeleopSettings
from hexapose.drive.script import load_script

from cue_body import CueBody


def _hexapose() -> list[str]:
    return [sys.executable, "-m", "hexapose"]


FORWARD = """
[[command]]
t = 0.0
velocity = [0.1, 0.0, 0.0]
"""


def test_a_scripted_drive_walks_the_simulated_robot_forward_and_writes_its_folder(tmp_path, capsys):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "run"
    assert main(["drive", "--commands", str(script), "--duration", "3", "--out", str(out)]) == 0
    s = json.loads((out / "run.json").read_text())
    assert s["code"] == "completed" and s["ticks"] == 600 and s["body"] == "sim"
    for f in ("commands.csv", "joints.csv", "state.csv", "attitude.csv", "events.jsonl", "robot.toml"):
        assert (out / f).exists(), f
    moved = np.array(s["body_summary"]["moved_m"])
    # 0.1 m/s for 3 s, less the start (full speed in half a cycle): the controller's body
    # covers about 0.27 m, and the simulated body follows it
    planned = s["final"]["position_m"][0]
    assert 0.2 < planned < 0.3
    assert moved[0] == pytest.approx(planned, rel=0.15)
    assert abs(moved[1]) < 0.02
    joints = np.loadtxt(out / "joints.csv", delimiter=",", skiprows=1)
    assert joints.shape == (600, 2 + 18)
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    assert events[0]["event"] == "start" and events[-1]["event"] == "stop"


def test_a_drive_folder_has_the_shared_report_metrics_recording_and_figures(tmp_path, capsys):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "2", "--out", str(out)]) == 0
    s = json.loads((out / "run.json").read_text())
    for f in ("report.md", "metrics.json", "log.npz", "attitude.png", "joints.png", "feet.png"):
        assert (out / f).stat().st_size > 0 and f in s["files"], f
    m = json.loads((out / "metrics.json").read_text())
    block = m["corrections"]["rolling"]
    # the shared contact statistics, stance being the controller's: a tripod walk swings
    # each foot about half the time, and a swing foot is not counted as unloaded
    contacts = block["contacts"]
    assert contacts["samples"] == 200                               # every 10 ms of 2 s
    assert all(v is not None and v < 0.1 for v in contacts["unloaded_share_per_foot"].values())
    assert all(v is not None for v in contacts["swing_loaded_share_per_foot"].values())
    assert 0.0 < contacts["slip_distance_total_m"] < 0.02
    # the simulated body followed the controller's: a few mm apart, attitude within 0.1 deg
    assert block["position_relative_to_start"]["motion"]["max_m"] < 0.01
    assert all(block["attitude"]["motion"][a]["rms_deg"] < 0.1 for a in ("heading", "roll", "pitch"))
    assert block["joint_tracking"]["instants"] == 400 and block["joint_tracking"]["rms_deg"] < 3.0
    assert 0.0 < block["torques"]["peak_abs_Nm"]["1"] < 5.0
    # log.npz holds the recording: the commanded joints are joints.csv's, the stance feet.csv's
    joints = np.loadtxt(out / "joints.csv", delimiter=",", skiprows=1)
    feet = np.genfromtxt(out / "feet.csv", delimiter=",", skip_header=1)  # empty: off the ground
    with np.load(out / "log.npz") as log:
        np.testing.assert_allclose(log["rolling.q_cmd"].reshape(400, -1), joints[:, 2:], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(log["rolling.plan_stance"], feet[:, -6:].astype(bool))
        np.testing.assert_allclose(log["rolling.times"], joints[:, 1], atol=1e-12)
        assert log["rolling.q_meas"].shape == (400, 6, 3)
    report = (out / "report.md").read_text()
    assert report.startswith("# Drive: the sim robot") and "**Ended: completed**" in report
    assert "## Feet and servos" in report and "![joints](joints.png)" in report


def test_a_drive_longer_than_the_recordings_bound_keeps_its_first_ticks_and_says_so(tmp_path, capsys,
                                                                                    monkeypatch):
    import hexapose.runtime.record as record

    monkeypatch.setattr(record, "MAX_SAMPLES", 120)  # limits.MAX_SAMPLES: 10^6 ticks
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1", "--out", str(out)]) == 0
    drive = json.loads((out / "metrics.json").read_text())["drive"]
    assert (drive["ticks_recorded"], drive["ticks_not_recorded"]) == (120, 80)
    with np.load(out / "log.npz") as log:
        assert log["rolling.q_cmd"].shape == (120, 6, 3)
    assert len((out / "joints.csv").read_text().splitlines()) == 1 + 200      # the logs have every tick
    assert "80 later ones are in the CSV logs only" in (out / "report.md").read_text()


def test_a_scripted_open_loop_drive_repeats_to_the_bit(tmp_path, capsys):
    script = tmp_path / "turns.toml"
    script.write_text(FORWARD + """
[[command]]
t = 0.5
velocity = [0.05, 0.02, 10.0]
height = 0.27
attitude_deg = [2.0, -3.0, 1.0]
[[command]]
t = 1.0
velocity = [0.0, 0.0, 0.0]
""")
    texts = []
    # open loop: with levelling (the default) the joints follow the measured attitude, which
    # depends on how the real-time simulation met the wall clock
    for run in ("a", "b"):
        out = tmp_path / run
        assert main(["drive", "--no-level", "--commands", str(script), "--duration", "1.5",
                     "--out", str(out)]) == 0
        texts.append((out / "joints.csv").read_bytes())
        assert json.loads((out / "run.json").read_text())["code"] == "completed"
    assert texts[0] == texts[1]
    assert len(texts[0].splitlines()) == 1 + 300


@pytest.mark.parametrize("text, words", [
    ("[[command]]\nt = 0.0\nspeed = 0.1\n", "command 1: unknown key 'speed'"),
    ("[[command]]\nt = 1.0\n[[command]]\nt = 0.5\n", "command 2: t = 0.5 s must come after"),
    ("[[command]]\nt = 0.0\nvelocity = [0.1, 0.0]\n", "velocity must be a list of 3 numbers"),
    ("[[command]]\nt = 0.0\ngait = 'trot'\n", "unknown gait 'trot'"),
    ("[[command]]\nt = 0.0\nattitude_deg = [0, 1, 0]\n", "before any height"),
    ("[[commands]]\nt = 0.0\n", "unknown top-level key 'commands'"),
])
def test_a_bad_commands_file_is_one_line_and_exit_2(tmp_path, capsys, text, words):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    assert main(["drive", "--commands", str(f), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hexapose: error: commands file") and words in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()  # refused before anything runs


@pytest.mark.parametrize("argv, words", [
    (["--max-speed", "-0.1"], "--max-speed"),
    (["--rate", "0"], "--rate"),
    (["--duration", "-1"], "--duration"),
    (["--imu-port", "/dev/null"], "go with --servo-port"),
])
def test_bad_drive_options_are_one_line_and_exit_2(tmp_path, capsys, argv, words):
    assert main(["drive", "--out", str(tmp_path / "o"), *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hexapose: error:") and words in err
    assert len(err.strip().splitlines()) == 1


def test_keyboard_teleop_through_a_pty_walks_forward_and_x_quits(tmp_path):
    # the whole terminal path: stdin, stdout and stderr on a pty (cbreak mode, the status line)
    import threading

    out = tmp_path / "keys"
    master, slave = pty.openpty()
    proc = subprocess.Popen([*_hexapose(), "drive", "--duration", "20", "--out", str(out)],
                            stdin=slave, stdout=slave, stderr=slave)
    os.close(slave)
    screen = bytearray()

    def drain():  # the terminal's side: read everything, or the child blocks on a full pty
        while True:
            try:
                data = os.read(master, 4096)
            except OSError:
                return
            if not data:
                return
            screen.extend(data)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    try:
        time.sleep(2.0)  # start-up and the simulation's settling
        end = time.monotonic() + 2.5
        while time.monotonic() < end:  # a held key: the terminal's autorepeat
            os.write(master, b"w")
            time.sleep(0.03)
        os.write(master, b" ")
        time.sleep(0.5)
        os.write(master, b"x")
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
        reader.join(2.0)
        os.close(master)
    text = screen.decode(errors="replace")
    assert proc.returncode == 0, text
    s = json.loads((out / "run.json").read_text())
    assert s["code"] == "quit" and s["source"] == "keyboard"
    assert s["keys"]["seen"] > 20 and s["keys"]["unknown"] == 0
    assert s["ticks"] < 20 * 200  # x ended it, not the duration
    assert s["final"]["position_m"][0] > 0.05  # walked forward at the key's full speed
    assert s["body_summary"]["moved_m"][0] > 0.03
    # the live status line was drawn (speed, body, margin), and no key was echoed
    assert "m/s" in text and "margin" in text and "+0.1" in text
    assert "www" not in text
    assert "run folder:" in text


def test_the_key_source_reads_characters_and_arrow_sequences_from_a_descriptor():
    r, w = os.pipe()
    try:
        src = KeySource(r)
        os.write(w, b"wA\x1b[A\x1b[D \x1b[")
        assert src.keys() == ["w", "a", "up", "left", " "]
        os.write(w, b"B")  # the escape sequence completed in the next read
        assert src.keys() == ["down"]
    finally:
        os.close(w)
        os.close(r)


def test_a_held_key_walks_and_letting_go_decays_to_rest():
    t = Teleop(TeleopSettings(speed=(0.1, 0.1, 0.3), hold_s=0.6, decay_s=0.15), height=0.29)
    dt = 0.005
    t.press("w", 0.0)
    assert t.command(0.0, dt).velocity == (0.1, 0.0, 0.0)
    assert t.command(0.5, dt).velocity[0] == 0.1  # within the hold: the autorepeat delay
    v = [t.command(0.6 + k * dt, dt).velocity[0] for k in range(1, 400)]
    assert v[0] < 0.1 and all(b <= a for a, b in zip(v, v[1:])) and v[-1] == 0.0
    t.press("r", 3.0)
    c = t.command(3.0, dt)
    assert c.posture is not None and c.posture[2] == pytest.approx(0.295)
    t.press("x", 3.1)
    assert t.quit


def test_a_script_is_looked_up_on_the_controllers_clock(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text(FORWARD + "[[command]]\nt = 1.0\nvelocity = [0.0, 0.0, 90.0]\n")
    s = load_script(f)
    assert s.at(0.999).velocity == (0.1, 0.0, 0.0)
    assert s.at(1.0).velocity == pytest.approx((0.0, 0.0, np.pi / 2))
    assert s.at(0.2).velocity == (0.1, 0.0, 0.0)  # back in time: searched again


# --- the real-robot body, against the virtual robot behind its ptys ---------------------------


@pytest.fixture
def virtual():
    from hexapose import Robot
    from hexapose.hardware.virtual import VirtualRobot, VirtualSettings

    v = VirtualRobot(Robot.default().spec, VirtualSettings(imu_rate_hz=100.0)).start()
    try:
        yield v
    finally:
        v.stop()
    assert v.error is None, v.error


def _hardware_argv(v, out, *extra):
    return ["drive", "--servo-port", v.servo_port, "--servo", "dynamixel2", "--imu-port", v.imu_port,
            "--default-calibration", "--rate", "100", "--out", str(out), *extra]


def test_drive_over_the_serial_links_sends_every_target_and_walks_the_virtual_robot(tmp_path, virtual, capsys):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "hw"
    start = virtual.sim.body_position().copy()
    assert main(_hardware_argv(virtual, out, "--commands", str(script), "--duration", "2")) == 0
    s = json.loads((out / "run.json").read_text())
    assert s["code"] == "completed" and s["body"] == "hardware" and s["ticks"] == 200
    # one Sync Write a tick, the last one the bus's goal
    assert virtual.counters["sync_writes"] == 200
    last = np.loadtxt(out / "joints.csv", delimiter=",", skiprows=1)[-1, 2:].reshape(6, 3)
    np.testing.assert_allclose(virtual.goal_angles(), last, atol=2 * np.pi / 4096)
    assert virtual.sim.body_position()[0] - start[0] > 0.1  # it walked
    # the sensor was read and logged, the servos answered the heartbeats
    assert len((out / "imu.csv").read_text().splitlines()) > 50
    assert s["body_summary"]["counters"]["servo"]["status_replies"] > 0
    attitude = np.loadtxt(out / "attitude.csv", delimiter=",", skiprows=1)
    assert attitude.shape[0] > 150 and np.all(np.abs(attitude[:, 2:5]) < 5.0)
    # the recording has the joints the servos reported (the heartbeats' present positions)
    tracking = json.loads((out / "metrics.json").read_text())["corrections"]["rolling"]["joint_tracking"]
    assert tracking["instants"] > 150 and tracking["rms_deg"] < 5.0
    assert (out / "joints.png").is_file() and not (out / "feet.png").exists()


def test_a_silent_sensor_stops_the_drive_with_its_watchdog(tmp_path, virtual, capsys):
    import threading

    out = tmp_path / "silent"
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    timer = threading.Timer(1.5, virtual.silence_imu)
    timer.start()
    try:
        code = main(_hardware_argv(virtual, out, "--commands", str(script), "--duration", "10"))
    finally:
        timer.cancel()
    assert code == 1
    s = json.loads((out / "run.json").read_text())
    assert s["code"] == "sensor_silent" and "watchdog" in s["reason"]
    assert s["ticks"] < 1000  # stopped long before the duration
    assert "drive stopped: watchdog: sensor silent" in capsys.readouterr().err
    stop = json.loads((out / "events.jsonl").read_text().splitlines()[-1])
    assert stop["event"] == "stop" and stop["code"] == "sensor_silent"
    # no target after the stop: the bus received exactly the ticks sent
    assert virtual.counters["sync_writes"] == s["ticks"]


# --- the loop's safety, with a body that misbehaves on cue ------------------------------------


def _drive_with(body, tmp_path, duration=2.0):
    from hexapose import Controller, Robot
    from hexapose.drive import DriveSettings, drive

    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    controller = Controller(Robot.default(), rate=200.0)
    return drive(controller, body, load_script(script), DriveSettings(duration=duration, watchdog_s=0.1),
                 tmp_path / "out")


def test_a_tick_later_than_the_watchdog_stops_the_drive_and_sends_nothing_more(tmp_path):
    body = CueBody(at=40, what=lambda: time.sleep(0.3))  # the machine stalls for 0.3 s
    result = _drive_with(body, tmp_path)
    assert result.code == "overrun" and "late" in result.reason and "--rate" in result.reason
    assert body.stopped_with == "overrun"
    assert body.ticks == list(range(41))  # tick 41 was the late one: refused before its send
    assert result.summary["ticks"] == 41


def test_ctrl_c_stops_the_drive_at_the_next_tick_and_writes_the_folder(tmp_path):
    import signal

    body = CueBody(at=30, what=lambda: os.kill(os.getpid(), signal.SIGINT))
    result = _drive_with(body, tmp_path)
    assert result.code == "interrupted"
    assert body.stopped_with == "interrupted"
    assert body.ticks == list(range(31))  # the signal only set a flag: tick 30 finished whole
    assert json.loads((tmp_path / "out" / "run.json").read_text())["code"] == "interrupted"
    assert len((tmp_path / "out" / "joints.csv").read_text().splitlines()) == 1 + 31
