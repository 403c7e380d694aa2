"""`hexapose serve`: one process, two threads.

- The main thread runs the drive loop (`drive.loop.drive`, the one real-time loop, so Ctrl-C
  and SIGTERM stop it as they stop `hexapose drive`) with a `PageSource` as its command source,
  against the simulated robot (`SimBody`) or a real one (`HardwareBody`). Changing the
  correction or levelling builds a new controller: the loop is ended and started again, the
  simulated robot back at its stance (a real robot keeps what it was started with). A loop that
  stops on a fault (a tick later than the watchdog on a loaded machine) is said on the page and,
  with the simulation, started again.
- A daemon thread runs asyncio with `websockets`: the page's files over plain HTTP (GET /,
  /page.js, ...: `process_request` answers them before any WebSocket handshake) and the
  WebSocket /ws. Each tab gets the robot (`hello`: its URDF, from the same function as
  `hexapose export urdf`, so the page draws the robot file's geometry), then the latest frame
  of state whenever one is published (a slow tab skips frames, it never holds the others or
  the loop back), and sends commands (JSON messages, `_on_message`). A tab that closes is
  forgotten; the velocity it was holding falls to zero.

Nothing is fetched from anywhere else: the page is one bundle (three.js, its URDF loader and
uPlot, built by esbuild from web/ at `make build`).
"""

from __future__ import annotations

import asyncio
import dataclasses
import datetime
import json
import mimetypes
import pathlib
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

from ..controller import Controller
from ..drive.loop import DriveResult, DriveSettings, drive
from ..errors import HexaposeError
from ..export.urdf import robot_to_urdf, urdf_joint_names
from ..robot import CORRECTIONS, Robot
from ..walk import GAITS
from .kinematics import solve_pose
from .recorder import write_folder
from .session import PageSource, parse_posture

__all__ = ["ServeSettings", "Server", "STATIC_DIR"]

STATIC_DIR = pathlib.Path(__file__).with_name("static")
_RESTART = "reconfigure"
_LIVE_MESSAGES = ("velocity", "pose", "gait", "step_height", "configure", "record")


@dataclass(frozen=True)
class ControllerChoice:
    """What the page may change that needs a new controller."""

    correction: str = "rolling"
    level: bool = True
    gait: str = "tripod"


@dataclass(frozen=True)
class ServeSettings:
    host: str = "127.0.0.1"
    port: int = 8765
    """0: any free port (the URL printed says which)"""
    rate: float = 200.0
    """Hz, the control rate"""
    publish_hz: float = 50.0
    """frames of state a second to every tab"""
    kinematics_only: bool = False
    """no simulation and no controller: the page's kinematics mode only"""
    watchdog_s: float = 0.2
    cycle_time: float = 1.0
    step_height: float = 0.03
    ground: Any = None
    """the simulated ground (`sim.ground.GroundSettings`; None: flat), drawn by the page"""


class _Client:
    def __init__(self, ws: Any) -> None:
        self.ws = ws
        self.new_frame = asyncio.Event()
        self.driving = False  # its last velocity message was not zero


class Server:
    """The server of one robot (module doc)."""

    def __init__(self, robot: Robot, settings: ServeSettings, out: pathlib.Path,
                 make_body: Callable[[], Any] | None, choice: ControllerChoice = ControllerChoice(),
                 static_dir: pathlib.Path = STATIC_DIR, echo: Callable[[str], None] = print) -> None:
        self.robot = robot
        self.settings = settings
        self.out = out
        self.make_body = make_body
        self.choice = choice
        self.static_dir = static_dir
        self.say = echo
        if not (static_dir / "page.js").is_file():
            raise HexaposeError(f"the page is not built ({static_dir / 'page.js'} is missing): run "
                                f"`make build` (it bundles web/ with npm and esbuild)")
        self.urdf = robot_to_urdf(robot.spec)
        self.clients: set[_Client] = set()
        self.frame_text: str | None = None
        self.messages: list[dict[str, Any]] = []  # said to every tab, the last few kept for new ones
        self.controller: Controller | None = None
        self.source: PageSource | None = None
        self.loop_runs = 0
        self.recordings = 0
        self._pending_choice: ControllerChoice | None = None
        self._recording_lock = threading.Lock()
        self._aloop: asyncio.AbstractEventLoop | None = None
        self._ready = threading.Event()
        self._stop_server: asyncio.Future[None] | None = None
        self._thread: threading.Thread | None = None
        self._startup_error: BaseException | None = None
        self.port = settings.port

    # controller and loop (the main thread) -----------------------------------------------------

    def _new_controller(self, choice: ControllerChoice) -> Controller:
        s = self.settings
        return Controller(self.robot, correction=choice.correction, gait=choice.gait, rate=s.rate,
                          level=choice.level, cycle_time=s.cycle_time, step_height=s.step_height)

    def serve_forever(self, stop: threading.Event | None = None) -> None:
        """Start the web thread, then run the loop (or, kinematics only, wait) until Ctrl-C,
        SIGTERM or `stop`."""
        # the two threads share the interpreter: hand it over within 1 ms (default 5 ms), so a
        # page's command is not kept waiting behind a tick's physics
        import sys

        sys.setswitchinterval(0.001)
        self.start_web()
        try:
            if self.settings.kinematics_only or self.make_body is None:
                self._wait(stop)
            else:
                self._run_loops(stop)
        finally:
            self.close()

    def _wait(self, stop: threading.Event | None) -> None:
        from ..hardware import run as _run

        with _run._StopSignals() as signals:
            while stop is None or not stop.is_set():
                time.sleep(0.05)
                if signals.received is not None:
                    return

    def _run_loops(self, stop: threading.Event | None) -> None:
        body = self.make_body()  # type: ignore[misc]
        choice = self.choice
        self.controller = self._new_controller(choice)
        watcher: threading.Thread | None = None
        while True:
            self.loop_runs += 1
            source = PageSource(self.controller, self._publish, publish_hz=self.settings.publish_hz)
            if self.source is not None:  # the page's posture and gait carry over a restart
                source.set_posture(self.source.posture())
            self.source = source
            self._broadcast({"type": "config", "config": self._config()})
            if stop is not None and watcher is None:
                def watch() -> None:
                    stop.wait()
                    if self.source is not None:
                        self.source.quit_reason = "stopped"
                watcher = threading.Thread(target=watch, daemon=True, name="serve-stop")
                watcher.start()
            settings = DriveSettings(watchdog_s=self.settings.watchdog_s, status_every_s=1e9,
                                     log_ticks=False)
            result: DriveResult = drive(self.controller, body, source, settings,
                                        self.out / f"loop-{self.loop_runs}")
            if self.source.recorder.out is not None:  # recording, or stopped at its cap, unwritten:
                # written now, for the controller it recorded (the next loop has a new one)
                self._finish_recording("the controller restarts (correction or levelling changed)"
                                       if result.reason == _RESTART else f"the loop ended: {result.reason}")
            if result.code == "quit" and result.reason == _RESTART and self._pending_choice is not None:
                choice, self._pending_choice = self._pending_choice, None
                try:
                    self.controller = self._new_controller(choice)
                    self.choice = choice
                    self._say("info", f"controller: {choice.correction}, levelling "
                                      f"{'on' if choice.level else 'off'}; the robot starts again at its stance")
                except HexaposeError as exc:
                    self._say("error", f"that configuration is refused: {exc}")
                    self.controller = self._new_controller(self.choice)
                continue
            if result.code in ("quit", "interrupted", "completed"):
                return
            self._say("error", f"the drive stopped: {result.reason}")
            if not hasattr(body, "sim"):
                self._say("error", "a real robot is not restarted: restart `hexapose serve`")
                self._wait(stop)
                return
            self._say("info", "the simulated robot starts again at its stance")
            self.controller = self._new_controller(self.choice)

    def _config(self) -> dict[str, Any]:
        c = self.choice
        return {"correction": c.correction, "level": c.level, "gait": c.gait,
                "rate": self.settings.rate, "step_height": self.settings.step_height,
                "body": "none" if self.settings.kinematics_only or self.make_body is None else
                "sim" if getattr(self.make_body, "simulated", True) else "hardware"}

    # the web thread ------------------------------------------------------------------------

    def start_web(self) -> None:
        if self._thread is not None:
            return
        self._thread = threading.Thread(target=self._web_main, daemon=True, name="serve-web")
        self._thread.start()
        self._ready.wait(10.0)
        if self._startup_error is not None:
            err = self._startup_error
            raise HexaposeError(f"cannot serve on {self.settings.host}:{self.settings.port}: {err}") from None
        if not self._ready.is_set():
            raise HexaposeError("the web server did not start within 10 s")

    @property
    def url(self) -> str:
        host = self.settings.host
        shown = f"[{host}]" if ":" in host else host
        return f"http://{shown}:{self.port}/"

    def _web_main(self) -> None:
        try:
            asyncio.run(self._web())
        except BaseException as exc:  # noqa: BLE001 - said by start_web
            self._startup_error = exc
            self._ready.set()

    async def _web(self) -> None:
        from websockets.asyncio.server import serve

        self._aloop = asyncio.get_running_loop()
        self._stop_server = self._aloop.create_future()
        async with serve(self._handler, self.settings.host, self.settings.port,
                         process_request=self._http, max_size=2 ** 20, compression=None) as server:
            sockets = list(server.sockets)
            if sockets:
                self.port = sockets[0].getsockname()[1]
            self._ready.set()
            await self._stop_server

    def close(self) -> None:
        if self._aloop is not None and self._stop_server is not None:
            def stop() -> None:
                if not self._stop_server.done():  # type: ignore[union-attr]
                    self._stop_server.set_result(None)  # type: ignore[union-attr]
            try:
                self._aloop.call_soon_threadsafe(stop)
            except RuntimeError:
                pass
        if self._thread is not None:
            self._thread.join(5.0)

    def _http(self, connection: Any, request: Any) -> Any:
        from websockets.datastructures import Headers
        from websockets.http11 import Response

        path = request.path.split("?", 1)[0]
        if path == "/ws":
            return None  # the WebSocket handshake
        name = "index.html" if path == "/" else path.lstrip("/")
        file = (self.static_dir / name).resolve()
        if self.static_dir.resolve() not in file.parents or not file.is_file():
            return Response(404, "Not Found", Headers([("Content-Type", "text/plain"),
                                                       ("Connection", "close")]),
                            f"not found: {path}\n".encode())
        kind = mimetypes.guess_type(file.name)[0] or "application/octet-stream"
        if kind in ("text/javascript", "application/javascript"):
            kind = "text/javascript; charset=utf-8"
        elif kind.startswith("text/"):
            kind += "; charset=utf-8"
        body = file.read_bytes()
        return Response(200, "OK", Headers([("Content-Type", kind), ("Content-Length", str(len(body))),
                                            ("Cache-Control", "no-cache"), ("Connection", "close")]), body)

    def _hello(self) -> dict[str, Any]:
        r = self.robot
        limits = [[float(lo), float(hi)] for leg in r.spec.legs for lo, hi in leg.limits]
        ctrl = self.controller
        lim = ctrl.limits if ctrl is not None else None
        stance = r.stance_pose
        return {
            "type": "hello",
            "robot": r.name,
            "urdf": self.urdf,
            "urdf_joints": urdf_joint_names(r.spec),
            "joint_names": list(r.joint_names),
            "leg_names": list(r.leg_names),
            "joint_limits": limits,
            "foot_radius": r.foot_radius,
            "stance": {"p": stance.position.tolist(), "footholds": r.stance_footholds.tolist()},
            "corrections": list(CORRECTIONS),
            "gaits": list(GAITS),
            "speed": ([lim["max_forward"], lim["max_sideways"], lim["max_turn"]] if lim else None),
            "height_range": list(lim["height_range"]) if lim else
            [0.5 * float(stance.position[2]), 1.5 * float(stance.position[2])],
            "max_tilt": float(lim["max_tilt"]) if lim else 0.5,
            "max_offset": float(lim["max_offset"]) if lim else 0.06,
            # what the sliders offer: each posture axis's reachable range from the stance, per
            # correction (the core's bisection, `Controller.posture_ranges`; computed once)
            "posture_ranges": self._posture_ranges(),
            "config": self._config(),
            "ground": dataclasses.asdict(self.settings.ground) if self.settings.ground is not None else None,
            "messages": self.messages[-5:],
        }

    def _posture_ranges(self) -> dict[str, dict[str, list[float]]]:
        """{correction: {axis: [low, high]}} (m, rad) of the controller's settings, each
        correction's once (`Controller.posture_ranges`, docs/controller.md)."""
        cached = getattr(self, "_ranges_cache", None)
        if cached is None:
            cached = {}
            for correction in CORRECTIONS:
                ranges = self._new_controller(dataclasses.replace(self.choice, correction=correction)).posture_ranges()
                cached[correction] = {axis: [float(lo), float(hi)] for axis, (lo, hi) in ranges.items()}
            self._ranges_cache = cached
        return cached

    async def _handler(self, ws: Any) -> None:
        from websockets.exceptions import ConnectionClosed

        client = _Client(ws)
        try:
            await ws.send(json.dumps(self._hello()))
        except ConnectionClosed:
            return
        self.clients.add(client)
        sender = asyncio.create_task(self._sender(client))
        try:
            async for text in ws:
                reply = self._on_message(client, text)
                if reply is not None:
                    await ws.send(json.dumps(reply))
        except ConnectionClosed:
            pass
        finally:
            self.clients.discard(client)
            sender.cancel()
            if client.driving and self.source is not None:
                self.source.set_velocity((0.0, 0.0, 0.0))

    async def _sender(self, client: _Client) -> None:
        from websockets.exceptions import ConnectionClosed

        try:
            while True:
                await client.new_frame.wait()
                client.new_frame.clear()
                if self.frame_text is not None:
                    await client.ws.send(self.frame_text)
        except ConnectionClosed:
            return

    def _publish(self, frame: dict[str, Any]) -> None:
        """From the loop's thread: hand a frame to the web thread (module doc)."""
        aloop = self._aloop
        if aloop is None or not self.clients:
            return
        frame["sent_wall"] = time.time()
        try:
            aloop.call_soon_threadsafe(self._set_frame, frame)
        except RuntimeError:  # the web loop is closing
            pass

    def _set_frame(self, frame: dict[str, Any]) -> None:
        rec = self.source.recorder if self.source is not None else None
        if rec is not None and rec.stopped_reason is not None and not rec.active and rec.out is not None:
            threading.Thread(target=self._finish_recording, name="serve-recording").start()
        frame["web_wall"] = time.time()
        self.frame_text = json.dumps(frame)
        for c in self.clients:
            c.new_frame.set()

    def _broadcast(self, msg: dict[str, Any]) -> None:
        """From any thread: a message to every tab."""
        aloop = self._aloop
        if aloop is None:
            return
        text = json.dumps(msg)

        def send() -> None:
            for c in list(self.clients):
                asyncio.ensure_future(self._send_quietly(c, text))
        try:
            aloop.call_soon_threadsafe(send)
        except RuntimeError:
            pass

    async def _send_quietly(self, client: _Client, text: str) -> None:
        try:
            await client.ws.send(text)
        except Exception:  # noqa: BLE001 - a closed tab
            pass

    def _say(self, level: str, text: str) -> None:
        msg = {"type": "message", "level": level, "text": text,
               "at": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
        self.messages.append(msg)
        del self.messages[:-20]
        self._broadcast(msg)
        self.say(f"{level}: {text}")

    # the page's messages (the web thread) ----------------------------------------------------

    def _on_message(self, client: _Client, text: str) -> dict[str, Any] | None:
        try:
            msg = json.loads(text)
            if not isinstance(msg, dict):
                raise HexaposeError("a message must be a JSON object")
            return self._handle(client, msg)
        except (HexaposeError, json.JSONDecodeError) as exc:
            return {"type": "message", "level": "error", "text": str(exc)}

    def _handle(self, client: _Client, msg: dict[str, Any]) -> dict[str, Any] | None:
        kind = msg.get("type")
        if kind == "solve":
            posture = parse_posture(msg.get("pose", {}))
            return {**solve_pose(self.robot, posture, str(msg.get("correction", "none"))),
                    "seq": msg.get("seq")}
        if kind == "ping":
            return {"type": "pong", "seq": msg.get("seq"), "server_wall": time.time()}
        if kind not in _LIVE_MESSAGES:
            raise HexaposeError(f"unknown message type {kind!r}")
        source = self.source
        if source is None:
            raise HexaposeError("no live robot: this server runs the kinematics mode only"
                                if self.settings.kinematics_only else "the robot is starting")
        if kind == "velocity":
            source.set_velocity(msg.get("axes", ()), int(msg.get("seq", 0)))
            client.driving = any(float(a) != 0.0 for a in msg.get("axes", ()))
            return None
        if kind == "pose":
            source.set_posture(parse_posture(msg.get("pose", {})))
            return None
        if kind == "gait":
            gait = str(msg.get("gait"))
            if gait not in GAITS:
                raise HexaposeError(f"unknown gait {gait!r}; expected one of {', '.join(GAITS)}")
            source.set_gait(gait)
            self.choice = dataclasses.replace(self.choice, gait=gait)
            return None
        if kind == "step_height":
            source.set_step_height(float(msg.get("m", "nan")))
            return None
        if kind == "configure":
            correction = str(msg.get("correction", self.choice.correction))
            if correction not in CORRECTIONS:
                raise HexaposeError(f"unknown correction {correction!r}; expected one of {', '.join(CORRECTIONS)}")
            level = bool(msg.get("level", self.choice.level))
            choice = dataclasses.replace(self.choice, correction=correction, level=level)
            if choice == self.choice:
                return None
            if self.make_body is not None and not getattr(self.make_body, "simulated", True):
                raise HexaposeError("a real robot keeps the correction and levelling it was started "
                                    "with: restart `hexapose serve` to change them")
            self._pending_choice = choice
            source.quit_reason = _RESTART
            return None
        if kind == "record":
            if msg.get("on"):
                if source.recorder.active:
                    return None
                self.recordings += 1
                source.recorder.start(self.out / f"recording-{self.recordings}")
                self._say("info", f"recording into {source.recorder.out}")
            else:
                # written in a thread of its own: a long recording takes seconds to write, and
                # the web thread keeps serving the frames meanwhile
                threading.Thread(target=self._finish_recording, name="serve-recording").start()
            return None
        raise HexaposeError(f"unknown message type {kind!r}")

    def _finish_recording(self, ended: str | None = None) -> None:
        """Write the recording's folder (`recorder.write_folder`); `ended`: why, when not the
        page's stop nor the recording's cap."""
        source = self.source
        if source is None:
            return
        rec = source.recorder
        with self._recording_lock:  # the web thread, a writer thread and the loop's end may race
            out, reason = rec.out, rec.stopped_reason or ended
            rec.out = None
        if out is None:
            return
        ticks = rec.stop()
        if ticks is None:
            self._say("error", "nothing was recorded (fewer than two ticks between start and stop)")
            return
        try:
            summary = write_folder(ticks, out, reason)
        except OSError as exc:
            self._say("error", f"the recording could not be written to {out}: {exc}")
            return
        if "report_error" in summary:
            self._say("error", f"the recording's report failed ({summary['report_error']}); its CSVs are in {out}")
        self._say("info", (f"{reason}; " if reason else "") +
                  f"recorded {ticks.ticks} ticks ({summary['controller_time_s']:.1f} s): run folder {out}")
        self._broadcast({"type": "recorded", "folder": str(out), "ticks": ticks.ticks})
