"""`hexapose serve` without a browser: the page's command source in the drive loop, the record
button's folder, the server's files and WebSocket answers, the kinematics mode, the CLI's
refusals, the real robot over its links. Who may connect and what a message may say:
tests/test_serve_guard.py; several tabs on one live server: tests/test_serve_clients.py."""

from __future__ import annotations

import asyncio
import json
import pathlib
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

import hexapose
from hexapose.drive import DriveSettings, drive
from hexapose.runtime import SimBody
from hexapose.serve.kinematics import solve_pose
from hexapose.serve.recorder import write_folder
from hexapose.serve.server import ServeSettings, Server, STATIC_DIR
from hexapose.serve.session import PageSource, Posture


HEXAPOSE = pathlib.Path(sys.executable).with_name("hexapose")


@pytest.mark.realtime  # the hold (0.2 s) on the wall clock
def test_a_held_axis_falls_to_zero_when_the_page_stops_sending_it(robot):
    controller = hexapose.Controller(robot, rate=200.0)
    source = PageSource(controller, lambda _f: None, hold_s=0.2)
    source.set_velocity((1.0, 0.0, -0.5), seq=7)
    v = source.command(0.0, 0.005).velocity
    assert v == pytest.approx((controller.limits["max_forward"], 0.0, -0.5 * controller.limits["max_turn"]))
    time.sleep(0.3)
    assert source.command(0.005, 0.005).velocity == (0.0, 0.0, 0.0)
    source.set_velocity((5.0, -9.0, 0.0))  # clamped to the limits, never beyond
    assert source.command(0.01, 0.005).velocity == pytest.approx(
        (controller.limits["max_forward"], -controller.limits["max_sideways"], 0.0))
    with pytest.raises(hexapose.HexaposeError):
        source.set_velocity((float("nan"), 0.0, 0.0))


class _SendsKept(SimBody):
    """The simulated robot, keeping every target sent to it by tick."""

    def __init__(self, robot) -> None:
        super().__init__(robot)
        self.sent: dict[int, np.ndarray] = {}

    def send(self, q, k):
        self.sent[k] = np.array(q, dtype=np.float64)
        super().send(q, k)


@pytest.mark.realtime  # the drive loop in real time
def test_the_drive_loop_runs_a_page_source_records_and_stops_when_asked(robot, tmp_path):
    controller = hexapose.Controller(robot, rate=200.0)
    frames: list[dict] = []
    source = PageSource(controller, frames.append, publish_hz=50.0)
    source.set_posture(Posture(0.0, 0.0, 0.28, (0.0, 0.0, 0.0)))
    body = _SendsKept(robot)

    def record_then_stop() -> None:
        while not frames or frames[-1]["t"] < 0.5:
            time.sleep(0.01)
        source.recorder.start(tmp_path / "rec")  # mid-run, as the button: ticks from k > 0
        while frames[-1]["t"] < 1.0:
            time.sleep(0.01)
        source.set_velocity((1.0, 0.0, 0.0))
        while frames[-1]["t"] < 2.0:
            time.sleep(0.01)
        source.quit_reason = "enough"

    threading.Thread(target=record_then_stop, daemon=True).start()
    result = drive(controller, body, source, DriveSettings(log_ticks=False, watchdog_s=5.0), tmp_path / "loop")
    assert result.code == "quit" and result.reason == "enough"
    assert result.summary["source"] == "live"
    # the per-tick files are not written (a server runs for hours); events and run.json are
    assert not (tmp_path / "loop" / "joints.csv").exists()
    assert (tmp_path / "loop" / "run.json").is_file() and (tmp_path / "loop" / "events.jsonl").is_file()
    # frames at about 50 Hz of controller time, each a JSON-ready view of its tick
    ts = np.array([f["t"] for f in frames])
    assert np.all(np.diff(ts) >= 0.02 - 1e-9) and np.median(np.diff(ts)) < 0.03
    json.dumps(frames[-1])
    assert frames[-1]["velocity"][0] > 0.0 and frames[-1]["loads"] is not None
    ticks = source.recorder.stop()
    assert ticks.drive.correction == "rolling" and ticks.body == "sim"
    run = write_folder(ticks, tmp_path / "rec")
    out = tmp_path / "rec"
    # the drive's own folder: its report path, MCAP and figures, beside the CSVs
    for name in ("report.md", "metrics.json", "log.npz", "log.mcap", "attitude.png", "joints.png", "feet.png",
                 "joints.csv", "state.csv", "attitude.csv", "robot.toml", "run.json"):
        assert (out / name).is_file(), name
    assert "report_error" not in run and run["kind"] == "serve recording" and run["body"] == "sim"
    assert sorted(run["files"]) == sorted(f.name for f in out.iterdir())
    assert "Drive: the sim robot" in (out / "report.md").read_text()
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["drive"]["ticks_recorded"] == ticks.ticks == run["ticks"]
    assert metrics["corrections"]["rolling"]["contacts"]  # the simulated feet's contacts measured
    # log.npz is what was sent: every tick from the first recorded to the quit, none missed
    log = np.load(out / "log.npz")
    k = np.rint(log["rolling.times"] * controller.rate).astype(int)
    assert k[0] == run["first_tick"] > 50 and np.all(np.diff(k) == 1)
    assert k[-1] == result.summary["ticks"] - 1  # recorded to the last tick sent
    sent = np.stack([body.sent[i] for i in k]).reshape(len(k), robot.n_legs, 3)
    np.testing.assert_array_equal(log["rolling.q_cmd"], sent)
    assert log["rolling.p_WB"][-1, 0] - log["rolling.p_WB"][0, 0] > 0.02  # it walked while recorded
    joints = np.loadtxt(out / "joints.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(joints[:, 0], k)
    np.testing.assert_array_equal(joints[:, 2:], sent.reshape(len(k), -1))
    state = np.genfromtxt(out / "state.csv", delimiter=",", names=True, dtype=None, encoding="utf-8")
    np.testing.assert_array_equal(state["x_m"], log["rolling.plan_positions"][:, 0])
    assert state["forward_m_s"][-1] > 0.0
    att = np.genfromtxt(out / "attitude.csv", delimiter=",", names=True)
    np.testing.assert_allclose(att["roll_deg"], np.degrees(log["rolling.euler"][:, 1]), rtol=0, atol=1e-12)


def test_kinematics_mode_is_robot_solve_and_says_an_unreachable_pose(robot):
    posture = Posture(0.01, -0.005, 0.27, (2.0, 3.0, -1.0), "paper")
    for correction in hexapose.CORRECTIONS:
        got = solve_pose(robot, posture, correction)
        pose = hexapose.Pose.from_euler([0.01, -0.005, 0.27], [2.0, 3.0, -1.0], "paper", degrees=True)
        np.testing.assert_array_equal(np.reshape(got["joints"], (-1, 3)), robot.solve(pose, correction=correction))
        fk = robot.forward(pose, robot.solve(pose, correction=correction))
        np.testing.assert_array_equal(got["contacts"], fk.contacts)
    # the round feet roll with the corrections that roll them, the tip stays put without
    assert max(solve_pose(robot, posture, "rolling")["rolled_mm"]) > 0.5
    bad = solve_pose(robot, Posture(0.0, 0.0, 0.43, (0.0, 0.0, 0.0)), "none")
    assert "out of reach" in bad["error"] and "joints" not in bad


def _serve(robot, tmp_path, **kw):
    server = Server(robot, ServeSettings(port=0, **kw), tmp_path, None)
    server.start_web()
    return server


def test_the_server_serves_its_files_only_and_answers_every_message_in_words(robot, tmp_path):
    server = _serve(robot, tmp_path, kinematics_only=True)
    try:
        with urllib.request.urlopen(server.url) as r:
            assert r.headers["Content-Type"].startswith("text/html") and b"page.js" in r.read()
        with urllib.request.urlopen(server.url + "page.js") as r:
            assert r.headers["Content-Type"].startswith("text/javascript")
        for path in ("nothing.js", "..%2f__init__.py", "../server.py"):
            with pytest.raises(urllib.error.HTTPError) as e:
                urllib.request.urlopen(server.url + path)
            assert e.value.code == 404

        async def talk() -> list[dict]:
            from websockets.asyncio.client import connect

            async with connect(server.url.replace("http", "ws") + "ws") as ws:
                hello = json.loads(await ws.recv())
                replies = [hello]
                for msg in ("not json", json.dumps([1]), json.dumps({"type": "fly"}),
                            json.dumps({"type": "velocity", "axes": [1, 0, 0]}),
                            json.dumps({"type": "solve", "pose": {"x": 0, "y": 0, "height": 0.28,
                                                                  "angles_deg": [0, 0, 5]},
                                        "correction": "holonomic", "seq": 3}),
                            json.dumps({"type": "solve", "pose": {"x": 0}})):
                    await ws.send(msg)
                    replies.append(json.loads(await ws.recv()))
                return replies

        hello, *replies = asyncio.run(talk())
        from hexapose.export.urdf import robot_to_urdf

        assert hello["urdf"] == robot_to_urdf(robot.spec) and hello["config"]["body"] == "none"
        assert [r["type"] for r in replies] == ["message"] * 4 + ["solved", "message"]
        assert "unknown message type 'fly'" in replies[2]["text"]
        assert "kinematics mode only" in replies[3]["text"]
        assert replies[4]["seq"] == 3 and replies[4]["error"] is None
        assert "x, y, height" in replies[5]["text"]
    finally:
        server.close()


def test_the_page_must_be_built(robot, tmp_path):
    with pytest.raises(hexapose.HexaposeError, match="make page"):
        Server(robot, ServeSettings(port=0), tmp_path, None, static_dir=tmp_path)
    assert (STATIC_DIR / "page.js").is_file()


@pytest.mark.parametrize("args, words", [
    (["--servo-port", "/dev/null"], "--servo-port needs --servo"),
    (["--imu-port", "/dev/null"], "go with --servo-port"),
    (["--kinematics", "--servo-port", "/dev/null", "--servo", "dynamixel2"], "not with --servo-port"),
    (["--port", "-1"], "--port"),
    (["--kinematics", "--slope-deg", "5"], "for the simulated robot"),
    (["--slope-deg", "10", "--ramp-start", "0"], "across the ramp's bend"),
    (["--kinematics", "--stones-height", "0.02"], "for the simulated robot"),
    (["--stones-height", "0.02", "--stones-start", "0"], "are on the stones"),
    (["--stones-height", "0.5"], "stones_height must be in [0, 0.1] m"),
])
def test_bad_serve_options_are_one_line_exit_2(args, words):
    r = subprocess.run([str(HEXAPOSE), "serve", "--no-browser", *args], capture_output=True, text=True, timeout=180)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert words in r.stderr and len(r.stderr.strip().splitlines()) <= 3


@pytest.mark.realtime  # the server driving the virtual robot in real time
def test_serve_drives_a_real_robot_over_its_links_the_virtual_one(tmp_path):
    import re
    import signal

    from hexapose.hardware.virtual import VirtualRobot, VirtualSettings

    robot = hexapose.Robot.default()
    v = VirtualRobot(robot.spec, VirtualSettings(imu_rate_hz=100.0)).start()
    proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--port", "0", "--out", str(tmp_path),
                             "--servo-port", v.servo_port, "--servo", "dynamixel2", "--imu-port", v.imu_port,
                             "--default-calibration", "--rate", "100"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = proc.stdout.readline()  # type: ignore[union-attr]
        url = re.search(r"at (http://\S+/)", line).group(1)  # type: ignore[union-attr]
        start = v.sim.body_position().copy()

        async def talk() -> tuple[dict, list[dict], dict]:
            from websockets.asyncio.client import connect

            async with connect(url.replace("http", "ws") + "ws", max_size=2 ** 22) as ws:
                hello = json.loads(await asyncio.wait_for(ws.recv(), 30.0))
                frames, refused = [], None
                t0 = time.monotonic()
                await ws.send(json.dumps({"type": "configure", "correction": "none"}))
                while time.monotonic() - t0 < 3.0:
                    await ws.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
                    try:  # the loop stopped (its watchdog on a starved machine) sends nothing more
                        msg = json.loads(await asyncio.wait_for(ws.recv(), 10.0))
                    except TimeoutError:
                        raise AssertionError(f"no message for 10 s after {len(frames)} frames") from None
                    if msg["type"] == "state":
                        frames.append(msg)
                    elif msg["type"] == "message" and refused is None:
                        refused = msg
                return hello, frames, refused  # type: ignore[return-value]

        hello, frames, refused = asyncio.run(talk())
        assert hello["config"]["body"] == "hardware"
        assert "real robot keeps the correction" in refused["text"]
        assert frames and max(f["velocity"][0] for f in frames) > 0.05
        assert frames[-1]["attitude_meas"] is not None  # the sensor's attitude reaches the page
        time.sleep(0.5)
        assert v.sim.body_position()[0] - start[0] > 0.05  # the virtual robot walked
    finally:
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=30)
        v.stop()
    assert proc.returncode == 0, out
    assert v.error is None, v.error
    run = json.loads((tmp_path / "loop-1" / "run.json").read_text())
    assert run["body"] == "hardware" and run["code"] == "interrupted" and run["source"] == "live"


def test_a_port_in_use_is_one_line_exit_2():
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        r = subprocess.run([str(HEXAPOSE), "serve", "--no-browser", "--kinematics", "--port", str(port)],
                           capture_output=True, text=True, timeout=180)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert f"cannot serve on 127.0.0.1:{port}" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_recording_stops_itself_at_its_limit_and_says_so(robot):
    from hexapose.serve.recorder import SessionRecorder

    controller = hexapose.Controller(robot, rate=200.0)
    rec = SessionRecorder(controller, max_ticks=5)
    rec.start(pathlib.Path("unused"))
    command = hexapose.Command(velocity=(0.05, 0.0, 0.0))
    sent = []
    for k in range(8):
        sent.append(controller.step(command))
        rec.add(k, sent[-1], command, None, controller.state, object())
    assert not rec.active and "limit of 5 ticks (0.025 s)" in rec.stopped_reason
    ticks = rec.stop()
    recording = ticks.drive.recording()
    assert ticks.ticks == 5 and list(ticks.drive.k.array()) == [0, 1, 2, 3, 4]
    np.testing.assert_array_equal(recording.q_cmd, np.stack(sent[:5]).reshape(5, -1, 3))
    assert recording.normal_force is None and recording.p_WB is None  # no simulation: None, not zeros
    assert np.all(np.isnan(recording.euler))  # no attitude measured
    rec.start(pathlib.Path("unused"))
    rec.add(8, sent[-1], command, None, controller.state, object())
    assert rec.stop() is None  # one tick is not a recording


@pytest.mark.realtime  # the server loop in real time
def test_a_correction_change_ends_the_recording_for_the_controller_it_recorded(robot, tmp_path):
    server = Server(robot, ServeSettings(port=0, publish_hz=20.0, watchdog_s=5.0), tmp_path,
                    lambda: SimBody(robot))
    stop = threading.Event()
    said: list[str] = []
    server.say = said.append

    def wait_for(what, timeout=60.0):
        end = time.monotonic() + timeout
        while not what():
            assert time.monotonic() < end, said
            time.sleep(0.02)

    def page() -> None:
        try:
            wait_for(lambda: server.source is not None)
            time.sleep(0.5)
            server._handle(None, {"type": "record", "on": True})
            time.sleep(0.5)
            server._handle(None, {"type": "configure", "correction": "none"})
            wait_for(lambda: server.loop_runs == 2 and server.controller.correction == "none")
            wait_for(lambda: any("run folder" in m for m in said))
            server._handle(None, {"type": "record", "on": True})  # the new loop's recorder, for "none"
            time.sleep(0.5)
            server._handle(None, {"type": "record", "on": False})
            wait_for(lambda: sum("run folder" in m for m in said) == 2)
        finally:
            stop.set()

    threading.Thread(target=page, daemon=True).start()
    server.serve_forever(stop)
    folders = [tmp_path / "recording-1", tmp_path / "recording-2"]
    for folder, correction in zip(folders, ("rolling", "none")):
        run = json.loads((folder / "run.json").read_text())
        assert run["correction"] == correction and "report_error" not in run, run
        log = np.load(folder / "log.npz")
        assert f"{correction}.q_cmd" in log and len(log[f"{correction}.times"]) == run["ticks"] > 20
        assert (folder / "report.md").is_file() and (folder / "log.mcap").is_file()
    # the first ended with its loop: recorded to that loop's last tick, and says why
    assert "controller restarts" in json.loads((folders[0] / "run.json").read_text())["reason"]
    assert json.loads((folders[1] / "run.json").read_text())["reason"] == "stopped from the page"
    first = np.load(folders[0] / "log.npz")["rolling.times"] * 200.0
    assert round(first[-1]) == json.loads((tmp_path / "loop-1" / "run.json").read_text())["ticks"] - 1
