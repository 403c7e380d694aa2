"""`hexapose serve` in a real browser: Playwright driving Debian's headless chromium (software
WebGL) against the command-line server with the simulated robot, the default robot.

These tests are not skipped when chromium is missing: `make test` installs it (the Makefile's
`browser` step), and without it they fail saying so.
"""

from __future__ import annotations

import io
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from playwright.sync_api import sync_playwright
from served import serving

import hexapose

CHROMIUM = os.environ.get("HEXAPOSE_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run",
                 # two tabs of one test are two windows side by side, both in view: a tab behind
                 # the other would have its timers throttled (the page resends a held key's
                 # velocity every 50 ms; at 1 Hz the server's command timeout lets it lapse)
                 "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
                 "--disable-backgrounding-occluded-windows"]
HEXAPOSE = pathlib.Path(sys.executable).with_name("hexapose")

# chromium driving the page of a live server (its loop in real time): every test here
pytestmark = pytest.mark.realtime


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """`hexapose serve --no-browser --port 0` (the simulated robot at 200 Hz); its URL, session
    folder and process."""
    with serving(HEXAPOSE, tmp_path_factory.mktemp("serve")) as served:
        yield served


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if not os.access(CHROMIUM, os.X_OK):
        pytest.fail(f"{CHROMIUM} is missing: `make test` installs Debian's chromium (apt-get install "
                    f"chromium); the browser tests are not skipped without it")
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=CHROMIUM,
            args=CHROMIUM_ARGS, headless=True, viewport={"width": 1100, "height": 760})
        try:
            yield context
        finally:
            context.close()


class Tab:
    """One tab of the page: what it logged and requested, and helpers on its `window.hexapose`."""

    def __init__(self, context, url: str, ready: str = "window.hexapose.frames > 3") -> None:
        self.page = context.new_page()
        self.errors: list[str] = []
        self.requests: list[str] = []
        self.websockets: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(f"page error: {e}"))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("websocket", lambda ws: self.websockets.append(ws.url))
        self.page.goto(url)
        self.page.wait_for_function(f"window.hexapose && {ready}", timeout=30000)

    def js(self, expr: str):
        return self.page.evaluate(expr)

    def frame(self) -> dict:
        return self.js("window.hexapose.frame")

    def set_slider(self, element_id: str, value: float) -> None:
        self.page.evaluate("([id, v]) => { const el = document.getElementById(id); el.value = v; "
                           "el.dispatchEvent(new Event('input', {bubbles: true})); }", [element_id, value])

    def wait(self, expr: str, timeout_s: float = 20.0) -> None:
        self.page.wait_for_function(expr, timeout=timeout_s * 1e3)

    def close(self) -> None:
        self.page.close()


@pytest.fixture
def tab(browser, server):
    t = Tab(browser, server["url"])
    try:
        yield t
    finally:
        if not t.page.is_closed():
            t.close()


def test_the_page_loads_from_the_local_server_alone_with_no_console_error(tab, server):
    time.sleep(1.0)
    assert tab.errors == []
    assert tab.requests, "the page made no request"
    local = server["url"]
    assert all(u.startswith(local) for u in tab.requests), [u for u in tab.requests if not u.startswith(local)]
    assert tab.websockets == [local.replace("http://", "ws://") + "ws"]
    hello = tab.js("window.hexapose.hello")
    assert hello["robot"] == hexapose.Robot.default().name
    # the geometry drawn is the URDF export's, to the byte
    from hexapose.export.urdf import robot_to_urdf

    assert hello["urdf"] == robot_to_urdf(hexapose.Robot.default().spec)


def test_the_3d_view_is_not_blank_the_robot_is_drawn(tab):
    from PIL import Image

    canvas = tab.page.locator("#scene")
    tab.wait("window.hexapose.drawn > 5")

    def shot() -> np.ndarray:
        drawn = tab.js("window.hexapose.drawn")
        tab.wait(f"window.hexapose.drawn > {drawn + 2}")
        return np.asarray(Image.open(io.BytesIO(canvas.screenshot())).convert("RGB"), dtype=np.int16)

    with_robot = shot()
    tab.js("window.hexapose.scene.robot.visible = false")
    without = shot()
    tab.js("window.hexapose.scene.robot.visible = true")
    # the view has more than the background's colour, and hiding the robot changes a part of it
    assert len(np.unique(with_robot.reshape(-1, 3), axis=0)) > 20
    changed = np.any(np.abs(with_robot - without) > 30, axis=2).mean()
    assert changed > 0.01, f"the robot covers {changed:.2%} of the view"


def _kinematics_mode(tab: Tab) -> None:
    tab.page.check("input[name=mode][value=kinematics]")
    tab.wait("window.hexapose.solved !== null")


def test_moving_a_pose_control_moves_the_robot_and_the_joint_table_is_robot_solve(tab):
    robot = hexapose.Robot.default()
    _kinematics_mode(tab)
    tab.page.select_option("#correction", "rolling")
    z0 = tab.js("window.hexapose.scene.robot.position.z")
    tab.set_slider("pose-z", 265)
    tab.set_slider("pose-a1", 4)  # ypr: pitch
    tab.wait("(() => { const s = window.hexapose.solved; return s && Math.abs(s.shown.p[2] - 0.265) < 1e-9 "
             "&& s.correction === 'rolling' && document.querySelector('td[data-joint]').dataset.rad "
             "=== String(s.joints[0]); })()")
    table = np.array(tab.js("[...document.querySelectorAll('td[data-joint]')].map(td => +td.dataset.rad)"))
    pose = hexapose.Pose.from_euler([0.0, 0.0, 0.265], [0.0, 4.0, 0.0], "ypr", degrees=True)
    expected = robot.solve(pose, correction="rolling").reshape(-1)
    np.testing.assert_allclose(table, expected, rtol=0, atol=1e-12)
    # the view's robot moved with it: 25 mm down, pitched
    tab.wait("window.hexapose.drawn > 0")
    assert abs(tab.js("window.hexapose.scene.robot.position.z") - (z0 - 0.025)) < 1e-9
    # and each contact has rolled from its foothold: the page says by how much
    rolled = tab.js("window.hexapose.solved.rolled_mm")
    assert len(rolled) == robot.n_legs and max(rolled) > 0.1
    assert "contacts rolled" in tab.page.inner_text("#clamps")


def test_an_unreachable_pose_shows_a_message_and_the_robot_holds(tab):
    _kinematics_mode(tab)
    tab.set_slider("pose-z", 300)
    tab.wait("window.hexapose.solved && Math.abs(window.hexapose.solved.shown.p[2] - 0.3) < 1e-9")
    # the sliders span each axis's reach alone (the height slider ends at 397 mm, solved);
    # together, the highest body and 25 deg of pitch are out of reach
    tab.set_slider("pose-z", 430)
    assert tab.js("+document.getElementById('pose-z').value") == 397
    tab.wait("window.hexapose.solved && Math.abs(window.hexapose.solved.shown.p[2] - 0.397) < 1e-9")
    held = tab.js("[...document.querySelectorAll('td[data-joint]')].map(td => td.dataset.rad)")
    tab.set_slider("pose-a1", 25)  # ypr: pitch
    tab.wait("window.hexapose.solveError !== null && window.hexapose.solveError !== undefined")
    text = tab.page.inner_text("#clamps")
    assert "cannot solve this pose" in text and "out of reach" in text and "holding the last solved pose" in text
    assert tab.js("[...document.querySelectorAll('td[data-joint]')].map(td => td.dataset.rad)") == held
    assert abs(tab.js("window.hexapose.scene.robot.position.z") - 0.397) < 1e-9

    # live: the controller clamps it at the edge of the reach, says so, and the body holds there
    tab.page.check("input[name=mode][value=live]")
    tab.wait("window.hexapose.frame.clamps.includes('reach') && "
             "document.getElementById('clamps').innerText.includes('out of reach')")
    heights = []
    for _ in range(40):  # the posture rises at its rate limit (0.1 m/s) to the reach, then holds
        time.sleep(0.25)
        heights.append(tab.frame()["body"]["p"][2])
        if len(heights) > 4 and max(heights[-4:]) - min(heights[-4:]) < 1e-4:
            break
    f = tab.frame()
    assert 0.29 < heights[-1] < 0.397, heights  # at the edge of the reach, below the 0.397 asked
    assert "reach" in f["clamps"] and "hold" not in f["clamps"], f["clamps"]
    tab.page.click("#centre")
    tab.wait("window.hexapose.frame.clamps.length === 0 && Math.abs(window.hexapose.frame.body.p[2] - 0.29) < 1e-3")
    assert tab.errors == []


def _hold_key(tab: Tab, key: str, seconds: float) -> None:
    tab.page.keyboard.down(key)
    time.sleep(seconds)
    tab.page.keyboard.up(key)


def test_a_held_w_key_makes_the_simulated_robot_walk_forward(tab):
    tab.wait("window.hexapose.frame.walking === false")
    start = tab.frame()
    _hold_key(tab, "w", 3.0)
    tab.wait("window.hexapose.frame.velocity[0] === 0 && window.hexapose.frame.walking === false", 10.0)
    end = tab.frame()
    moved = np.subtract(end["shown"]["p"], start["shown"]["p"])  # the simulated body's own
    heading = np.radians(start["body"]["heading_deg"])
    forward = moved[0] * np.cos(heading) + moved[1] * np.sin(heading)
    assert forward > 0.15, moved  # 3 s at up to 0.149 m/s
    assert abs(moved[0] * -np.sin(heading) + moved[1] * np.cos(heading)) < 0.05 * forward
    lat = tab.js("window.hexapose.latencies")
    assert lat, "the page saw no frame with the robot moving after the key"


def test_two_tabs_at_once_both_follow_the_robot(browser, server):
    a, b = Tab(browser, server["url"]), Tab(browser, server["url"])
    try:
        a.page.bring_to_front()
        a.page.keyboard.down("w")
        a.wait("window.hexapose.frame.velocity[0] > 0.05")
        b.wait("window.hexapose.frame.velocity[0] > 0.05")
        ka, kb = a.frame()["k"], b.frame()["k"]
        time.sleep(0.5)
        assert a.frame()["k"] > ka and b.frame()["k"] > kb  # both still streamed
        a.page.keyboard.up("w")
        b.wait("window.hexapose.frame.velocity[0] === 0", 10.0)
        # the second tab takes control: its command drives the same robot
        b.page.click("#take-control")
        b.wait("window.hexapose.control.you_drive === true")
        b.set_slider("pose-z", 275)
        a.wait("Math.abs(window.hexapose.frame.body.p[2] - 0.275) < 1e-3", 10.0)
        b.page.click("#centre")
        a.wait("Math.abs(window.hexapose.frame.body.p[2] - 0.29) < 1e-3", 10.0)
        assert a.errors == [] and b.errors == []
    finally:
        a.close()
        b.close()


def test_closing_a_tab_mid_stream_leaves_the_server_serving_and_the_robot_stops(browser, server):
    a = Tab(browser, server["url"])
    a.page.keyboard.down("w")
    a.wait("window.hexapose.frame.velocity[0] > 0.05")
    a.close()  # mid-stream, the key still held
    assert server["proc"].poll() is None
    b = Tab(browser, server["url"])
    try:
        k = b.frame()["k"]
        b.wait(f"window.hexapose.frame.k > {k + 50}")
        # the velocity the closed tab held falls to zero: the robot stops
        b.wait("window.hexapose.frame.velocity[0] === 0", 10.0)
        assert b.errors == []
    finally:
        b.close()
    assert server["proc"].poll() is None


def test_the_record_button_writes_a_run_folder(tab, server):
    tab.page.click("#record")
    tab.wait("window.hexapose.frame.recording === true")
    seen = []  # frames the page drew while recording: their ticks' targets, as the page had them
    tab.page.keyboard.down("w")
    # about a second of frames, and at least five seen whatever the machine's load makes each
    # read of the page take (a read took 250 ms beside the parallel tests: four in the second)
    start = time.monotonic()
    while time.monotonic() < start + 1.0 or (len(seen) < 5 and time.monotonic() < start + 8.0):
        f = tab.frame()
        if f["recording"]:
            seen.append((f["k"], f["joints"]))
        time.sleep(0.1)
    tab.page.keyboard.up("w")
    tab.page.click("#record")
    # (a hang guard: the writer thread draws the figures, seconds on a loaded machine)
    tab.wait("window.hexapose.messages.some(m => m.text.includes('run folder'))", 60.0)
    text = [m["text"] for m in tab.js("window.hexapose.messages") if "run folder" in m["text"]][-1]
    folder = pathlib.Path(text.rsplit("run folder ", 1)[1])
    assert folder.parent == server["out"]
    # the drive's folder (its report path: report.md, metrics.json, log.npz, log.mcap, figures)
    for name in ("report.md", "metrics.json", "log.npz", "log.mcap", "attitude.png", "joints.png", "feet.png",
                 "joints.csv", "state.csv", "attitude.csv", "robot.toml", "run.json"):
        assert (folder / name).is_file(), name
    run = json.loads((folder / "run.json").read_text())
    assert run["kind"] == "serve recording" and "report_error" not in run
    ticks = run["ticks"]
    assert 150 < ticks < 2400  # about 1 s at 200 Hz (up to 8 s while the page is read slowly, above)
    joints = np.loadtxt(folder / "joints.csv", delimiter=",", skiprows=1)
    assert joints.shape == (ticks, 2 + 18)
    assert np.all(np.diff(joints[:, 0]) == 1)  # every tick, none missed
    state = np.genfromtxt(folder / "state.csv", delimiter=",", names=True, dtype=None, encoding="utf-8")
    assert state["x_m"][-1] > state["x_m"][0]  # it walked while recording
    log = np.load(folder / "log.npz")  # the Recording's arrays: the ticks sent, at k / rate
    np.testing.assert_array_equal(np.rint(log["rolling.times"] * 200.0), joints[:, 0])
    np.testing.assert_array_equal(log["rolling.q_cmd"].reshape(ticks, -1), joints[:, 2:])
    np.testing.assert_array_equal(log["rolling.plan_positions"][:, 0], state["x_m"])
    rows = {int(k): i for i, k in enumerate(joints[:, 0])}
    seen = [(k, q) for k, q in seen if k in rows]
    assert len(seen) >= 5
    for k, q in seen:  # what the page was shown is what the recording holds for that tick
        np.testing.assert_array_equal(log["rolling.q_cmd"][rows[k]].reshape(-1), q)
    assert log["rolling.p_WB"][-1, 0] - log["rolling.p_WB"][0, 0] > 0.01  # the simulated body walked
    assert log["rolling.normal_force"].shape[1] == 6 and log["rolling.normal_force"].mean() > 1.0
    assert "Drive: the sim robot" in (folder / "report.md").read_text()


def test_the_joystick_and_a_gamepad_drive_the_robot(browser, server):
    # a gamepad stands in through the Gamepad API: its left stick pushed forward (axis 1 at -1)
    t = Tab(browser, server["url"])
    try:
        t.wait("window.hexapose.frame.velocity[0] === 0", 10.0)
        box = t.page.locator("#joystick").bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        t.page.mouse.move(cx, cy)
        t.page.mouse.down()
        t.page.mouse.move(cx, cy - box["height"] / 2, steps=4)  # pushed forward to the rim
        t.wait("window.hexapose.frame.velocity[0] > 0.05")
        t.page.mouse.up()
        t.wait("window.hexapose.frame.velocity[0] === 0", 10.0)
        t.js("""window.__pad = {id: 'test pad', connected: true, axes: [0, -1, 0, 0], buttons: []};
                navigator.getGamepads = () => [window.__pad];""")
        t.wait("window.hexapose.gamepad === 'test pad' && window.hexapose.frame.velocity[0] > 0.05")
        t.js("window.__pad.axes = [0, 0, -0.8, 0]")  # right stick pushed left: turn left
        t.wait("window.hexapose.frame.velocity[2] > 0.05 && window.hexapose.frame.velocity[0] < 0.05")
        t.js("window.__pad.axes = [0.1, 0.1, 0.1, 0]")  # inside the dead zone: rest
        t.wait("window.hexapose.frame.velocity.every(v => v === 0)", 10.0)
        assert t.errors == []
    finally:
        t.close()


def test_changing_the_correction_restarts_the_controller_and_the_page_follows(tab):
    tab.page.select_option("#correction", "none")
    tab.wait("window.hexapose.config.correction === 'none'", 30.0)
    n = tab.js("window.hexapose.frames")
    # streaming from the new loop, whose ticks count from 0 again
    tab.wait(f"window.hexapose.frames > {n + 20} && window.hexapose.frame.k < 20000")
    k = tab.frame()["k"]
    tab.wait(f"window.hexapose.frame.k > {k + 20}")
    assert any("controller: none" in m["text"] for m in tab.js("window.hexapose.messages"))
    tab.page.select_option("#correction", "rolling")
    tab.wait("window.hexapose.config.correction === 'rolling'", 30.0)
    assert tab.errors == []


def _kinematics_server(port: int, out: pathlib.Path) -> tuple[subprocess.Popen, str]:
    proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--kinematics", "--port", str(port),
                             "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    m = re.search(r"at (http://127\.0\.0\.1:(\d+)/)", proc.stdout.readline())  # type: ignore[union-attr]
    assert m is not None
    return proc, m.group(1)


def test_a_kinematics_only_server_and_a_lost_connection_said_then_taken_up_again(browser, tmp_path):
    proc, url = _kinematics_server(0, tmp_path)
    port = int(url.rsplit(":", 1)[1].strip("/"))
    t = Tab(browser, url, ready="window.hexapose.solved !== null")
    try:
        assert t.js("window.hexapose.mode") == "kinematics"  # no simulation: the mode is forced
        assert t.page.is_disabled("input[name=mode][value=live]")
        proc.send_signal(signal.SIGINT)
        proc.wait(15)
        t.wait("window.hexapose.messages.some(m => m.text.includes('connection to the server lost'))")
        assert "retrying" in t.page.inner_text("#status")
        t.set_slider("pose-z", 280)  # the page still answers its controls while disconnected
        proc, _ = _kinematics_server(port, tmp_path)
        t.wait("window.hexapose.connected && window.hexapose.solved && "
               "Math.abs(window.hexapose.solved.shown.p[2] - 0.28) < 1e-9", 30.0)
        # the browser's own line for each refused retry (none when the server was back before
        # the page's first retry), and nothing else
        assert all(re.match(r"WebSocket connection to 'ws://127\.0\.0\.1:\d+/ws' failed: .*"
                                         r"ERR_CONNECTION_REFUSED", e) for e in t.errors), t.errors
    finally:
        t.close()
        proc.send_signal(signal.SIGINT)
        proc.wait(15)


def _foreign_page(port_served: int) -> tuple[object, str]:
    """A page of another origin (http.server on another port of 127.0.0.1) that opens the
    server's WebSocket and sends it velocity, as the issue's attack did."""
    import http.server

    html = f"""<!doctype html><meta charset="utf-8"><title>another site</title><script>
    window.result = {{events: []}};
    const ws = new WebSocket("ws://127.0.0.1:{port_served}/ws");
    ws.onopen = () => {{ window.result.events.push("open");
      for (let i = 0; i < 50; i++) ws.send(JSON.stringify({{type: "velocity", axes: [1, 0, 0], seq: i + 1}})); }};
    ws.onerror = () => window.result.events.push("error");
    ws.onclose = (e) => window.result.events.push("close " + e.code);
    fetch("http://127.0.0.1:{port_served}/").then((r) => {{ window.result.fetch = r.status; }})
      .catch((e) => {{ window.result.fetch = "failed"; }});
    </script>""".encode()

    class Page(http.server.BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802 - http.server's name
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(html)))
            self.end_headers()
            self.wfile.write(html)

        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Page)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}/"


def test_a_page_of_another_origin_is_refused_and_cannot_move_the_robot(browser, server):
    port = int(server["url"].rsplit(":", 1)[1].strip("/"))
    real = Tab(browser, server["url"])  # the real page, served and streaming
    httpd, foreign_url = _foreign_page(port)
    foreign = browser.new_page()
    errors: list[str] = []
    foreign.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    try:
        real.wait("window.hexapose.frame.velocity[0] === 0 && window.hexapose.frame.walking === false", 10.0)
        start = real.frame()["shown"]["p"]
        foreign.goto(foreign_url)
        foreign.wait_for_function("window.result.events.some(e => e.startsWith('close')) && "
                                  "window.result.fetch !== undefined", timeout=20000)
        result = foreign.evaluate("window.result")
        assert "open" not in result["events"], result  # the handshake never succeeded
        assert result["fetch"] == "failed"  # 403 without CORS: the page reads nothing
        assert any("403" in e for e in errors), errors  # the browser's own words for the refusal
        origin = foreign_url.rstrip("/")
        said = "".join(server["lines"])
        assert f"Origin '{origin}' is another site's page" in said, said[-2000:]
        # the robot did not move, and nobody drives it
        time.sleep(1.5)
        f = real.frame()
        assert f["velocity"] == [0.0, 0.0, 0.0] and not f["walking"]
        assert np.linalg.norm(np.subtract(f["shown"]["p"][:2], start[:2])) < 0.005
        assert real.js("window.hexapose.control.driver") is None
        # while the real page drives it
        real.page.keyboard.down("w")
        real.wait("window.hexapose.frame.velocity[0] > 0.05 && window.hexapose.control.you_drive", 10.0)
        real.page.keyboard.up("w")
        assert real.errors == []
    finally:
        foreign.close()
        httpd.shutdown()
        real.close()


def test_one_tab_drives_the_other_watches_until_it_takes_control(browser, server):
    a, b = Tab(browser, server["url"]), Tab(browser, server["url"])
    try:
        for t in (a, b):
            t.wait("window.hexapose.control !== null && window.hexapose.frame.velocity[0] === 0", 10.0)
        assert "nobody drives" in b.page.inner_text("#control")
        a.page.keyboard.down("w")  # held in a to the end
        a.wait("window.hexapose.control.you_drive && window.hexapose.frame.velocity[0] > 0.05", 10.0)
        assert "you drive" in a.page.inner_text("#control") and a.page.is_hidden("#take-control")
        b.wait("window.hexapose.control.driver !== null && !window.hexapose.control.you_drive")
        assert "watching: another tab drives" in b.page.inner_text("#control")
        assert b.page.is_visible("#take-control")
        # b's drive input is not sent while it watches: a still drives forward, nothing sideways
        b.page.keyboard.down("a")
        time.sleep(1.0)
        f = b.frame()
        assert b.js("window.hexapose.heldAxes()")[1] == 1 and abs(f["velocity"][1]) < 1e-9
        assert a.js("window.hexapose.heldAxes()")[0] == 1
        # still forward at a's speed (waited for: with two tabs drawing in software on two
        # cores, a's 50 ms resend is at times late past the server's hold, and the speed dips)
        a.wait("window.hexapose.frame.velocity[0] > 0.05 && Math.abs(window.hexapose.frame.velocity[1]) < 1e-9", 5.0)
        b.page.keyboard.up("a")
        # b takes over: a watches, and the W it still holds no longer drives: the robot stops
        b.page.click("#take-control")
        b.wait("window.hexapose.control.you_drive === true")
        a.wait("window.hexapose.control.you_drive === false")
        assert "watching: another tab drives" in a.page.inner_text("#control")
        assert "you drive" in b.page.inner_text("#control")
        b.wait("window.hexapose.frame.velocity[0] === 0 && window.hexapose.frame.walking === false", 15.0)
        assert a.js("window.hexapose.heldAxes()")[0] == 1  # still held in a, and not driving
        # b drives now
        b.page.keyboard.down("w")
        b.wait("window.hexapose.frame.velocity[0] > 0.05", 10.0)
        b.page.keyboard.up("w")
        a.page.keyboard.up("w")
        b.wait("window.hexapose.frame.velocity[0] === 0", 10.0)
        assert a.errors == [] and b.errors == []
    finally:
        a.close()
        b.close()
