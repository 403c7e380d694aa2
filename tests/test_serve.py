"""`hexapose serve` without a browser: the page's command source in the drive loop, the record
button's folder, the server's HTTP and WebSocket answers, the kinematics mode, the CLI's refusals."""

from __future__ import annotations

import asyncio
import http.client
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
from hexapose.serve.guard import Access, bind_words, is_loopback
from hexapose.serve.kinematics import solve_pose
from hexapose.serve.messages import PageBounds, decode, flag, number
from hexapose.serve.recorder import write_folder
from hexapose.serve.server import ServeSettings, Server, STATIC_DIR
from hexapose.serve.session import PageSource, Posture, parse_posture

HEXAPOSE = pathlib.Path(sys.executable).with_name("hexapose")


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
    with pytest.raises(hexapose.HexaposeError, match="make build"):
        Server(robot, ServeSettings(port=0), tmp_path, None, static_dir=tmp_path)
    assert (STATIC_DIR / "page.js").is_file()


@pytest.mark.parametrize("args, words", [
    (["--servo-port", "/dev/null"], "--servo-port needs --servo"),
    (["--imu-port", "/dev/null"], "go with --servo-port"),
    (["--kinematics", "--servo-port", "/dev/null", "--servo", "dynamixel2"], "not with --servo-port"),
    (["--port", "-1"], "--port"),
    (["--kinematics", "--slope-deg", "5"], "for the simulated robot"),
    (["--slope-deg", "10", "--ramp-start", "0"], "across the ramp's bend"),
])
def test_bad_serve_options_are_one_line_exit_2(args, words):
    r = subprocess.run([str(HEXAPOSE), "serve", "--no-browser", *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert words in r.stderr and len(r.stderr.strip().splitlines()) <= 3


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
                hello = json.loads(await ws.recv())
                frames, refused = [], None
                t0 = time.monotonic()
                await ws.send(json.dumps({"type": "configure", "correction": "none"}))
                while time.monotonic() - t0 < 3.0:
                    await ws.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
                    msg = json.loads(await ws.recv())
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
                           capture_output=True, text=True, timeout=60)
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


# who may drive, and no client starving another (issue 16) -----------------------------------



class _LiveServer:
    """`hexapose serve --no-browser --port 0` (the simulated robot) in a process of its own,
    every line it prints kept."""

    def __init__(self, out: pathlib.Path, *args: str) -> None:
        self.proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--port", "0", "--out", str(out),
                                      *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        first = self.proc.stdout.readline()  # type: ignore[union-attr]
        m = re.search(r"at (http://127\.0\.0\.1:(\d+)/)", first)
        assert m is not None, first + self.proc.stdout.read()  # type: ignore[union-attr]
        self.url, self.port, self.out = m.group(1), int(m.group(2)), out
        self.ws_url = self.url.replace("http://", "ws://") + "ws"
        self.lines = [first]
        threading.Thread(target=lambda: self.lines.extend(self.proc.stdout), daemon=True).start()  # type: ignore[arg-type]

    def output(self) -> str:
        return "".join(self.lines)

    def rss_mb(self) -> float:
        for line in open(f"/proc/{self.proc.pid}/status"):
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
        raise AssertionError("no VmRSS")

    def stop(self) -> None:
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    server = _LiveServer(tmp_path_factory.mktemp("live"))
    try:
        yield server
    finally:
        server.stop()
    assert "Traceback" not in server.output(), server.output()


async def _next(ws, kinds: tuple[str, ...], timeout: float = 10.0) -> dict:
    """The next message of one of `kinds` (frames of state skipped)."""
    end = time.monotonic() + timeout
    while True:
        msg = json.loads(await asyncio.wait_for(ws.recv(), max(0.01, end - time.monotonic())))
        if msg["type"] in kinds:
            return msg


async def _next_error(ws, timeout: float = 10.0) -> dict:
    """The next error message (frames and the server's other words skipped)."""
    end = time.monotonic() + timeout
    while True:
        msg = await _next(ws, ("message",), max(0.01, end - time.monotonic()))
        if msg["level"] == "error":
            return msg


def _get(port: int, path: str = "/", headers: dict | None = None, method: str = "GET") -> tuple[int, str, dict]:
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    c.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
    for k, v in {"Host": f"127.0.0.1:{port}", **(headers or {})}.items():
        if v is not None:
            c.putheader(k, v)
    c.endheaders()
    r = c.getresponse()
    body = r.read().decode("utf-8", "replace")
    c.close()
    return r.status, body, dict(r.getheaders())


def test_a_foreign_host_or_origin_is_refused_403_and_said_in_one_line(robot, tmp_path):
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True), tmp_path, None, echo=said.append)
    server.start_web()
    port = server.port
    try:
        assert _get(port)[0] == 200
        for host in (f"localhost:{port}", f"[::1]:{port}"):  # loopback's equivalents are served
            assert _get(port, headers={"Host": host})[0] == 200, host
        assert _get(port, headers={"Origin": f"http://localhost:{port}"})[0] == 200
        refused = [
            ({"Host": f"evil.example:{port}"}, "Host 'evil.example"),  # DNS rebinding: its own name
            ({"Host": f"127.0.0.1:{port + 1}"}, "is not an address this server serves"),
            ({"Host": None}, "no Host header"),
            ({"Origin": f"http://127.0.0.1:{port + 1}"}, "another site's page"),
            ({"Origin": "http://evil.example"}, "another site's page"),
            ({"Origin": "null"}, "another site's page"),
        ]
        for headers, words in refused:
            n = len(said)
            status, body, _ = _get(port, "/page.js", headers)
            assert status == 403 and words in body, (headers, status, body)
            assert len(said) == n + 1 and said[-1].startswith("refused 127.0.0.1:") and words in said[-1], said[n:]

        async def ws_from(origin: str) -> int:
            from websockets.asyncio.client import connect
            from websockets.exceptions import InvalidStatus

            try:
                async with connect(server.url.replace("http", "ws") + "ws", origin=origin):
                    return 101
            except InvalidStatus as exc:
                return exc.response.status_code

        assert asyncio.run(ws_from(f"http://127.0.0.1:{port}")) == 101
        assert asyncio.run(ws_from(f"http://127.0.0.1:{port + 7}")) == 403
        assert "Origin 'http://127.0.0.1:" in said[-1]
    finally:
        server.close()


def test_beyond_loopback_a_token_is_needed_and_the_start_says_so_in_words(robot, tmp_path):
    # what a bind means: no non-loopback address is bound here, the rules are read off
    for host in ("", "0.0.0.0", "::", "192.168.1.20", "robot.lan"):
        assert not is_loopback(host) and Access.for_bind(host, 8765).token is not None, host
    for host in ("127.0.0.1", "127.0.0.2", "::1", "localhost"):
        assert is_loopback(host) and Access.for_bind(host, 8765).token is None, host
    for host in ("", "0.0.0.0", "::"):
        assert "every interface" in bind_words(host)
    lines = Server(robot, ServeSettings(host="0.0.0.0", port=8765, kinematics_only=True), tmp_path,
                   None).start_lines()
    assert "every interface" in lines[0]
    assert any(line.startswith("warning: anyone on the network who has this URL") for line in lines), lines
    a = Access.for_bind("0.0.0.0", 8765)
    assert a.refusal({"Host": "127.0.0.1:8765"}, f"token={a.token}", "127.0.0.1") is None
    assert a.refusal({"Host": "10.1.2.3:8765"}, f"token={a.token}", "10.1.2.3") is None  # the address it came on
    assert "not an address" in a.refusal({"Host": "evil.example:8765"}, f"token={a.token}", "10.1.2.3").reason
    assert a.refusal({"Host": "10.1.2.3:8765"}, "token=wrong", "10.1.2.3").reason == "a wrong token"
    with pytest.raises(hexapose.HexaposeError, match="without a token is refused"):
        Server(robot, ServeSettings(host="0.0.0.0", require_token=False), tmp_path, None)

    # the hook that treats loopback as beyond it (`--token`): the real server's answers
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True, require_token=True), tmp_path, None,
                    echo=said.append)
    server.start_web()
    token, port = server.access.token, server.port
    try:
        assert server.url.endswith(f"/?token={token}") and len(token) >= 40
        assert _get(port)[0] == 403 and "no token" in said[-1]
        assert _get(port, "/?token=" + "x" * len(token))[0] == 403 and "wrong token" in said[-1]
        status, body, headers = _get(port, f"/?token={token}")
        assert status == 200 and "page.js" in body
        cookie = headers["Set-Cookie"].split(";")[0]
        assert "HttpOnly" in headers["Set-Cookie"] and "SameSite=Strict" in headers["Set-Cookie"]
        assert _get(port, "/page.js", {"Cookie": cookie})[0] == 200  # the page's own files carry it
        assert _get(port, "/page.js")[0] == 403

        async def ws_status(query: str) -> int:
            from websockets.asyncio.client import connect
            from websockets.exceptions import InvalidStatus

            try:
                async with connect(f"ws://127.0.0.1:{port}/ws{query}") as ws:
                    assert json.loads(await ws.recv())["type"] == "hello"
                    return 101
            except InvalidStatus as exc:
                return exc.response.status_code

        assert asyncio.run(ws_status(f"?token={token}")) == 101
        assert asyncio.run(ws_status("")) == 403
        assert asyncio.run(ws_status("?token=nope")) == 403
    finally:
        server.close()


def test_no_http_route_prints_a_traceback_each_is_a_clean_4xx(robot, tmp_path):
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True), tmp_path, None, echo=said.append)
    server.start_web()
    port = server.port

    def raw(request: bytes, end: bool = False) -> str:
        """The status line answered, or "" when the connection was closed without one (`end`:
        the request is followed by the end of the stream)."""
        with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
            s.sendall(request)
            if end:
                s.shutdown(socket.SHUT_WR)
            data = b""
            try:
                while b"\r\n" not in data:
                    chunk = s.recv(4096)
                    if not chunk:
                        break
                    data += chunk
            except ConnectionResetError:
                pass
        return data.split(b"\r\n", 1)[0].decode("latin-1")

    host = f"Host: 127.0.0.1:{port}\r\n".encode()
    import logging

    records: list[logging.LogRecord] = []
    catcher = logging.Handler()
    catcher.emit = records.append  # type: ignore[method-assign]
    logging.getLogger().addHandler(catcher)
    try:
        cases = {
            b"GET /" + b"a" * 8000 + b" HTTP/1.1\r\n": "404",  # an 8 KB URL (a name too long for the disk)
            b"GET /" + b"a" * 9000 + b" HTTP/1.1\r\n": "414",  # beyond websockets' request line
            b"GET /../server.py HTTP/1.1\r\n": "404",
            b"GET /%2e%2e/server.py HTTP/1.1\r\n": "404",
            b"GET /static/../../etc/passwd HTTP/1.1\r\n": "404",
            b"GET //etc/passwd HTTP/1.1\r\n": "404",
            b"GET /page.js%00.html HTTP/1.1\r\n": "404",
            b"GET /.. HTTP/1.1\r\n": "404",
            b"GET /?" + b"q=1&" * 1500 + b" HTTP/1.1\r\n": "200",
            b"POST / HTTP/1.1\r\n": "405",
            b"PUT /page.js HTTP/1.1\r\n": "405",
            b"DELETE / HTTP/1.1\r\n": "405",
            b"OPTIONS * HTTP/1.1\r\n": "405",
            b"HEAD / HTTP/1.1\r\n": "405",
            b"BREW /pot HTTP/1.1\r\n": "405",
        }
        for line, code in cases.items():
            status = raw(line + host + b"\r\n")
            assert status.split(" ")[1:2] == [code], (line[:60], status)
        # what websockets cannot read as a request is closed without an answer, and said nowhere
        for request in (b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03" + b"\x00" * 40, b"GARBAGE\r\n\r\n",
                        b"GET / HTTP/1.1\r\n" + host + b"Content-Length: 5\r\n\r\nhello",
                        b"GET /\xff\xfe HTTP/1.1\r\n" + host + b"\r\n", b"GET / HTTP/1.1\r\n" + b"X: y\r\n" * 200 + b"\r\n"):
            assert raw(request, end=True) in ("", "HTTP/1.1 431 Request Header Fields Too Large"), request[:30]
        time.sleep(0.2)
        assert _get(port)[0] == 200  # still serving
    finally:
        logging.getLogger().removeHandler(catcher)
        server.close()
    assert not any(r.exc_info for r in records), [r.getMessage() for r in records]
    assert not any("Traceback" in s for s in said) and not any("error:" in s for s in said), said


def test_page_values_that_cannot_be_true_are_refused_with_their_range(robot):
    bounds = PageBounds.for_robot(robot)
    lim = hexapose.Controller(robot).limits
    assert bounds.offset_m == pytest.approx(10 * lim["max_offset"])
    pose = {"x": 0.0, "y": 0.0, "height": 0.28, "angles_deg": [0.0, 0.0, 0.0]}
    assert parse_posture(pose, bounds).height == 0.28
    for change, words in [
        ({"angles_deg": [1e308, 0, 0]}, "out of range: -180 to 180 deg"),
        ({"angles_deg": [0, 181, 0]}, "-180 to 180 deg"),
        ({"x": 5.0}, f"out of range: {-bounds.offset_m:g} to {bounds.offset_m:g} m"),
        ({"height": -0.1}, f"0 to {bounds.height_m:g} m"),
        ({"height": "0.28"}, "must be a number"),
        ({"height": True}, "not a boolean"),
        ({"x": None}, "not null"),
        ({"angles_deg": [0, 0]}, "3 numbers"),
        ({"angles_deg": {"a": 1}}, "3 numbers"),
        ({"convention": "zyx"}, "unknown convention"),
        ({"scale": 2}, "unknown field 'scale'"),
    ]:
        with pytest.raises(hexapose.HexaposeError, match=re.escape(words)):
            parse_posture({**pose, **change}, bounds)
    with pytest.raises(hexapose.HexaposeError, match="true or false"):
        flag("false", "configure's level")
    assert flag(False, "level") is False
    with pytest.raises(hexapose.HexaposeError, match="out of range"):
        number(10 ** 400, "seq", 0, 1)
    for text, words in [("[1]", "JSON object"), ('{"type": "velocity", "axes": [NaN, 0, 0]}', "NaN is not"),
                        (b"\xff", "binary frame"), ("[" * 2000 + "]" * 2000, "nested deeper"),
                        ("{" + "x" * 5000 + "}", "at most 4096"), ('{"type": "fly"}', "unknown message type")]:
        with pytest.raises(hexapose.HexaposeError, match=re.escape(words)):
            decode(text)


MALFORMED = [  # (the frame, words its error reply has)
    (b"\xff\xfe\x80 binary, not UTF-8", "binary frame"),
    (b'{"type": "ping"}', "binary frame"),
    ("not json", "not a JSON message"),
    ("[" * 2000 + "]" * 2000, "nested deeper"),
    ('{"type": "velocity", "axes": [NaN, 0, 0]}', "NaN is not a JSON number"),
    ('{"type": "velocity", "axes": [1e999, 0, 0]}', "out of range: -1 to 1"),
    (json.dumps({"type": "velocity", "axes": ["fast", 0, 0]}), "must be a number"),
    (json.dumps({"type": "velocity", "axes": [5, 0, 0]}), "out of range: -1 to 1"),
    (json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": "abc"}), "whole number"),
    ('{"type": "ping", "seq": ' + "9" * 3000 + "}", "out of range"),
    ('{"type": "ping", "seq": ' + "9" * 4090 + "}", "at most 4096"),
    (json.dumps({"type": "velocity", "axes": [0, 0, 0], "boost": 1}), "unknown field 'boost'"),
    (json.dumps({"type": "pose", "pose": {"x": 0, "y": 0, "height": 0.28, "angles_deg": [1e308, 0, 0]}}),
     "-180 to 180 deg"),
    (json.dumps({"type": "pose", "pose": [1, 2]}), "a pose must be a JSON object"),
    (json.dumps({"type": "configure", "level": "false"}), "true or false (a JSON boolean)"),
    (json.dumps({"type": "record", "on": 1}), "true or false"),
    (json.dumps({"type": "step_height", "m": "0.05"}), "must be a number"),
    (json.dumps({"type": "step_height", "m": 1e308}), "out of range"),
    (json.dumps({"type": "gait", "gait": 3}), "unknown gait"),
    (json.dumps({"type": "solve", "pose": {"x": 0}}), "height"),
    (json.dumps({"type": "fly"}), "unknown message type"),
    (json.dumps([1, 2]), "JSON object"),
    ("x" * 5000, "at most 4096"),
]


def test_every_malformed_message_gets_an_error_reply_and_the_connection_stays(live):
    async def talk() -> list[str]:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            assert json.loads(await ws.recv())["type"] == "hello"
            assert (await _next(ws, ("control",)))["you_drive"] is False
            replies = []
            for frame, _ in MALFORMED:
                await ws.send(frame)
                msg = await _next_error(ws)
                replies.append(msg["text"])
            await ws.send(json.dumps({"type": "ping", "seq": 9}))
            assert (await _next(ws, ("pong",)))["seq"] == 9  # the same connection, still answered
            return replies

    replies = asyncio.run(talk())
    for (frame, words), text in zip(MALFORMED, replies):
        assert words in text, (str(frame)[:60], text)
    assert "Traceback" not in live.output()


def test_one_tab_drives_the_others_watch_until_they_take_control(live):
    async def talk() -> None:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as a, connect(live.ws_url, max_size=2 ** 22) as b:
            for ws in (a, b):
                await ws.recv()
                assert (await _next(ws, ("control",)))["driver"] is None
            await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
            ca, cb = await _next(a, ("control",)), await _next(b, ("control",))
            assert ca["you_drive"] and not cb["you_drive"] and cb["driver"] == ca["you"]
            await b.send(json.dumps({"type": "velocity", "axes": [0, 1, 0], "seq": 1}))
            refusal = await _next_error(b)
            assert f"watching: {ca['you']} drives" in refusal["text"] and "take control" in refusal["text"]
            # the robot walks forward under a's command only
            end = time.monotonic() + 10
            while True:
                await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
                f = await _next(a, ("state",))
                if f["velocity"][0] > 0.05:
                    break
                assert time.monotonic() < end
            assert abs(f["velocity"][1]) < 1e-9
            await b.send(json.dumps({"type": "take_control"}))
            assert (await _next(b, ("control",)))["you_drive"] is True
            assert (await _next(a, ("control",)))["you_drive"] is False
            # a keeps holding W (its page sends it 20 times a second): refused, and the robot stops
            end = time.monotonic() + 15
            refused = 0
            while True:
                await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 2}))
                msg = await _next(a, ("state", "message"))
                refused += msg["type"] == "message" and msg["text"].startswith("watching")
                if msg["type"] == "state" and msg["velocity"][0] == 0.0 and not msg["walking"]:
                    break
                assert time.monotonic() < end, msg
                await asyncio.sleep(0.02)
            assert refused > 0
            await b.send(json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": 3}))
        # both closed: nobody drives, the next tab's first command drives
        async with connect(live.ws_url, max_size=2 ** 22) as c:
            await c.recv()
            assert (await _next(c, ("control",)))["driver"] is None

    asyncio.run(talk())


def test_a_flood_of_every_kind_from_other_tabs_never_displaces_the_driver_nor_delays_it(live):
    """The driving tab sends a new velocity every 50 ms for 16 s; from 3 s on, another process
    floods the server from eight other connections (tests/serve_flood.py: solve, record,
    configure, velocity, pose, malformed frames, one that never reads). Each velocity's way to
    the controller is measured on this machine's wall clock (time.time: the tab's send, the
    server's receipt and the tick that took it, echoed in the frames), so it includes the web
    thread's delay in reading it. Load-tolerant: the bound is on the 95th percentile (100 ms,
    the issue's), the worst is printed; the median is held to the same 100 ms. The flooding
    process runs at nice 10 (a flood from the network does not use this machine's processor;
    on the two shared cores it would otherwise take one from the server)."""
    async def drive_under_flood() -> dict:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            await ws.recv()
            sent: dict[int, float] = {}
            used: dict[int, tuple[float, float]] = {}
            controls, errors = [], []

            async def read() -> None:
                async for text in ws:
                    m = json.loads(text)
                    if m["type"] == "state" and m["ack"] in sent and m["ack"] not in used:
                        used[m["ack"]] = (m["ack_received_wall"], m["ack_applied_wall"])
                    elif m["type"] == "control":
                        controls.append(m)
                    elif m["type"] == "message" and m["level"] == "error":
                        errors.append(m["text"])

            reader = asyncio.create_task(read())
            flood = rss_before = None
            t0 = time.monotonic()
            seq = 0
            while time.monotonic() - t0 < 16.0:
                seq += 1
                sent[seq] = time.time()
                await ws.send(json.dumps({"type": "velocity", "axes": [0.5 + 0.5 * (seq % 2), 0, 0], "seq": seq}))
                if flood is None and time.monotonic() - t0 > 3.0:
                    rss_before = live.rss_mb()
                    # at nice 10: an attacker on the network does not take this machine's processor
                    flood = subprocess.Popen(["nice", "-n", "10", sys.executable,
                                              str(pathlib.Path(__file__).with_name("serve_flood.py")),
                                              live.ws_url, "11"], stdout=subprocess.PIPE, text=True)
                await asyncio.sleep(0.05)
            # waited for in a thread: this tab keeps reading (and answering the server's pings)
            flood_out = (await asyncio.to_thread(flood.communicate, timeout=120))[0]  # type: ignore[union-attr]
            rss_after = live.rss_mb()
            await asyncio.sleep(0.3)
            reader.cancel()
            # still driving until the server has let every flooding connection go (what it had
            # read of them is answered first)
            end = time.monotonic() + 60.0
            while True:
                await ws.send(json.dumps({"type": "ping", "seq": 1}))
                if (await _next(ws, ("pong",)))["tabs"] == 1:
                    break
                assert time.monotonic() < end, "the flooding connections were never let go"
                await asyncio.sleep(0.5)
            return {"sent": sent, "used": used, "controls": controls, "errors": errors,
                    "flood": json.loads(flood_out), "rss": (rss_before, rss_after)}

    r = asyncio.run(drive_under_flood())
    sent, used = r["sent"], r["used"]
    counts = r["flood"]["counts"]
    print("flood:", json.dumps(counts), "rss MB before/after:", r["rss"])
    # the flood was real: every kind sent thousands, and was answered (refused) in words
    for kind in ("solve", "record", "configure", "velocity", "pose", "malformed", "frozen"):
        assert counts[kind]["sent"] > 500, (kind, counts)  # 11 s: some times each kind's budget
    for kind in ("record", "configure", "velocity", "pose", "malformed"):
        assert counts[kind]["errors"] > 10, (kind, counts)
    assert counts["solve"]["replies"] > 100
    # never displaced: told it drives once, and nothing else
    assert [c["you_drive"] for c in r["controls"]] == [False, True], r["controls"]
    assert r["errors"] == [], r["errors"][:5]
    # every command it sent reached the controller: the frame that echoes it, or (a frame
    # skipped: a slow web thread sends the latest) the first that echoes a later one, which is
    # when the controller had this command or a newer one (an upper bound on this one's time)
    acked = sorted(used)
    assert len(acked) > 0.5 * len(sent), (len(acked), len(sent))
    to_tick, receipt_to_tick = [], []
    for s in sent:
        i = int(np.searchsorted(acked, s))
        if i == len(acked):
            assert s > len(sent) - 4, s  # only the last few may be in flight at the end
            continue
        received, applied = used[acked[i]]
        to_tick.append((applied - sent[s]) * 1e3)
        if acked[i] == s:
            receipt_to_tick.append((applied - received) * 1e3)
    to_tick, receipt_to_tick = np.array(to_tick), np.array(receipt_to_tick)
    print(f"{len(acked)} of {len(sent)} commands echoed; send to the tick that took it: median "
          f"{np.median(to_tick):.1f} ms, 95th percentile {np.percentile(to_tick, 95):.1f} ms, worst "
          f"{to_tick.max():.1f} ms; the server's receipt to the tick: median {np.median(receipt_to_tick):.1f}, "
          f"worst {receipt_to_tick.max():.1f} ms")
    assert np.percentile(to_tick, 95) <= 100.0 and np.median(to_tick) <= 100.0
    # memory stays flat: the flood of some 100 000 messages leaves the server within 60 MB
    before, after = r["rss"]
    assert after - before < 60.0, r["rss"]
    out = live.output()
    assert "Traceback" not in out and "the drive stopped" not in out, out[-3000:]


def test_record_spam_from_the_driver_writes_one_folder_at_a_time_and_the_loop_keeps_going(live):
    """Record on/off 400 times in 2 s from the driving tab: the budget (2 a second) and the one
    writer refuse the rest in words, the loop is never restarted (its watchdog untripped) and
    its ticks keep coming."""
    before = set(live.out.glob("recording-*"))

    async def spam() -> tuple[list[str], list[tuple[float, int]]]:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            await ws.recv()
            await ws.send(json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": 1}))
            first, then = await _next(ws, ("control",)), await _next(ws, ("control",))
            assert first["driver"] is None and then["you_drive"] is True, (first, then)
            errors: list[str] = []
            ticks: list[tuple[float, int]] = []

            async def read() -> None:
                async for text in ws:
                    m = json.loads(text)
                    if m["type"] == "state":
                        ticks.append((time.monotonic(), m["k"]))
                    elif m["type"] == "message" and m["level"] == "error":
                        errors.append(m["text"])

            reader = asyncio.create_task(read())
            for i in range(400):
                await ws.send(json.dumps({"type": "record", "on": i % 2 == 0}))
                await asyncio.sleep(0.005)
            await ws.send(json.dumps({"type": "record", "on": False}))
            await asyncio.sleep(6.0)  # the folders written meanwhile, the loop watched
            reader.cancel()
            return errors, ticks

    errors, ticks = asyncio.run(spam())
    assert any("too many record messages: at most 2 a second" in e for e in errors), errors[:5]
    written = set(live.out.glob("recording-*")) - before
    assert 1 <= len(written) <= 8, sorted(written)  # 2 s at 2 a second and a burst of 4: at most 4 starts
    out = live.output()
    assert "the drive stopped" not in out and "Traceback" not in out, out[-3000:]
    # one loop throughout (a restart counts k from 0 again), ticking at the control rate's order
    ks = [k for _, k in ticks]
    assert ks == sorted(ks) and len(ks) > 100, (len(ks), ks[:5], ks[-5:])
    elapsed = ticks[-1][0] - ticks[0][0]
    assert ks[-1] - ks[0] > 0.5 * 200.0 * elapsed, (ks[0], ks[-1], elapsed)


def test_the_command_line_prints_the_token_url_and_where_it_listens(tmp_path):
    proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--kinematics", "--port", "0", "--token",
                             "--out", str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        first, second, third = (proc.stdout.readline() for _ in range(3))  # type: ignore[union-attr]
        m = re.search(r"at (http://127\.0\.0\.1:(\d+)/)\?token=([\w-]+) ", first)
        assert m is not None, first
        assert "loopback (127.0.0.1: this machine only)" in second and "token is needed" in third
        port, token = int(m.group(2)), m.group(3)
        assert _get(port)[0] == 403 and _get(port, f"/?token={token}")[0] == 200
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(30)
