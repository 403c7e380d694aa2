"""`hexapose serve`: one process, two threads.

- The main thread runs the drive loop (`drive.job.drive`, the one real-time loop, so Ctrl-C
  and SIGTERM stop it as they stop `hexapose drive`) with a `PageSource` as its command source,
  against the simulated robot (`SimBody`) or a real one (`HardwareBody`). Changing the
  correction or levelling builds a new controller: the loop is ended and started again, the
  simulated robot back at its stance (a real robot keeps what it was started with). A loop that
  stops on a fault (a tick later than the watchdog on a loaded machine) is said on the page and,
  with the simulation, started again.
- A daemon thread runs asyncio with `websockets`: the page's files over plain HTTP (GET /,
  /page.js, ...: `process_request` answers them before any WebSocket handshake) and the
  WebSocket /ws. Every request passes `guard.Access` first (Host, Origin, and beyond loopback
  the token: 403 and one line said otherwise). Each tab gets the robot (`hello`: its URDF, from
  the same function as `hexapose export urdf`, so the page draws the robot file's geometry),
  who drives (`control`), then the latest frame of state whenever one is published, and sends
  commands (JSON messages, `_on_message`, read through `messages`).
- One tab drives at a time (`driver`): the first to send a driving command (`messages.DRIVING`)
  while nobody drives, or the one that sends `take_control`; the others watch, and their
  driving commands are refused saying who drives. A take-over, and a driving tab that closes,
  drop the velocity it was holding to zero.
- No client holds another back (`messages.BUDGETS`): each connection is read within a budget of
  frames a second (beyond, it is not read: the WebSocket and TCP push back on it alone), and
  each kind has its own budget; what goes out to a tab is one bounded queue (`_Client.outbox`)
  and the latest frame (a slow tab skips frames), sent by its own task. The loop's thread only
  hands its latest frame over (one pending at most), never waits for the web thread. Recordings
  are written by one writer thread, one at a time, at a lower priority.

Nothing is fetched from anywhere else: the page is one bundle (three.js, its URDF loader and
uPlot, built by esbuild from web/ at `make build`).
"""

from __future__ import annotations

import asyncio
import collections
import concurrent.futures
import dataclasses
import datetime
import json
import logging
import mimetypes
import os
import pathlib
import re
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

from ..controller import Controller
from ..drive.job import DriveResult, DriveSettings, drive
from ..errors import HexaposeError
from ..outputs import new_run_folder, remove_if_empty
from ..export.urdf import robot_to_urdf, urdf_joint_names
from ..robot import CORRECTIONS, Robot
from ..walk import GAITS
from .guard import EVERY_INTERFACE, Access, LineBudget, TokenBucket, bind_words, is_loopback
from .kinematics import solve_pose
from .messages import (BUDGETS, COALESCED, DRIVING, ERROR_BUDGET, FIELDS, MAX_FRAME, READ_BUDGET,
                       SEQ_MAX, WATCH_READ_BUDGET, PageBounds, choice, decode, flag, integer, number)
from .recorder import write_folder
from .session import PageSource, parse_posture

__all__ = ["ServeSettings", "Server", "STATIC_DIR"]

STATIC_DIR = pathlib.Path(__file__).with_name("static")
_RESTART = "reconfigure"
_STATIC_NAME = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]{0,63}")
OUTBOX = 64
"""messages waiting for one tab (replies, the server's words); beyond, the oldest is dropped"""
SOLVE_BUDGET = (240.0, 60.0)
"""solves a second over every connection (each holds the interpreter for up to 0.4 ms)"""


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
    require_token: bool | None = None
    """None: a token beyond loopback only (`guard`); True: on loopback too (other users of
    this machine); False: never (refused beyond loopback)"""
    allow_hosts: tuple[str, ...] = ()
    """more host names the page may be reached by (a DNS name of this machine, a proxy's)"""
    max_tabs: int = 16
    """connections at once; more are answered 503"""


class _Client:
    """One tab's connection: what goes out to it, and its budgets (module doc)."""

    def __init__(self, ws: Any, number: int, peer: str) -> None:
        self.ws = ws
        self.number = number
        self.name = f"tab {number} ({peer})"
        self.wake = asyncio.Event()
        self.outbox: collections.deque[str] = collections.deque(maxlen=OUTBOX)
        self.frame_sent: str | None = None
        self.budgets = {kind: TokenBucket(*BUDGETS[kind]) for kind in FIELDS}
        self.reads = TokenBucket(*READ_BUDGET)
        self.watch_reads = TokenBucket(*WATCH_READ_BUDGET)  # while another tab drives
        self.errors = TokenBucket(*ERROR_BUDGET)
        self.unsaid = 0  # error replies held back by the budget, said with the next one
        self.pending: dict[str, Callable[[], None]] = {}  # coalesced kinds waiting for budget
        self.timer: asyncio.TimerHandle | None = None

    def post(self, msg: dict[str, Any] | str) -> None:
        self.outbox.append(msg if isinstance(msg, str) else json.dumps(msg))
        self.wake.set()

    def error(self, text: str) -> None:
        if not self.errors.take():
            self.unsaid += 1
            return
        if self.unsaid:
            text += f" ({self.unsaid} more refused messages were not answered)"
            self.unsaid = 0
        self.post({"type": "message", "level": "error", "text": text})


class _OneLineHandler(logging.Handler):
    """websockets' own log records as one line each, never a traceback (they are said through
    the server's rate-limited line budget)."""

    def __init__(self, say: Callable[[str], None]) -> None:
        super().__init__(logging.WARNING)
        self.say_line = say

    def emit(self, record: logging.LogRecord) -> None:
        try:
            text = record.getMessage()
            if record.exc_info and record.exc_info[1] is not None:
                exc = record.exc_info[1]
                text += f": {type(exc).__name__}: {exc}"
            self.say_line(f"web: {text[:300]}")
        except Exception:  # noqa: BLE001 - a log line must never raise
            pass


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
        if settings.require_token is False and not is_loopback(settings.host):
            raise HexaposeError(f"serving {bind_words(settings.host)} without a token is refused: "
                                f"anyone who reaches the port would drive the robot")
        self.urdf = robot_to_urdf(robot.spec)
        try:
            self.bounds = PageBounds.for_robot(robot)
        except HexaposeError:  # a robot the controller refuses: the kinematics mode's bounds
            self.bounds = PageBounds()
        self.access = Access.for_bind(settings.host, settings.port, settings.require_token,
                                      settings.allow_hosts)
        self.clients: set[_Client] = set()
        self.driver: _Client | None = None
        self.frame_text: str | None = None
        self.messages: list[dict[str, Any]] = []  # said to every tab, the last few kept for new ones
        self.controller: Controller | None = None
        self.source: PageSource | None = None
        self.loop_runs = 0
        self.recordings = 0
        self.tabs_opened = 0
        self.refused_requests = 0
        self._pending_choice: ControllerChoice | None = None
        self._recording_lock = threading.Lock()
        self._writes = 0  # recordings handed to the writer, not yet written
        self._writer = concurrent.futures.ThreadPoolExecutor(
            max_workers=1, thread_name_prefix="serve-recording", initializer=_lower_priority)
        self._solves = TokenBucket(*SOLVE_BUDGET)
        self._frame_lock = threading.Lock()
        self._next_frame: dict[str, Any] | None = None
        self._frame_scheduled = False
        self._line = LineBudget(lambda line: self.say(line))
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
        from ..runtime.stops import StopSignals

        with StopSignals() as signals:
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
                                        new_run_folder(self.out / f"loop-{self.loop_runs}"))
            # a recording under way, or stopped at its cap, unwritten: to the writer thread, for
            # the controller it recorded (the next loop has a new one)
            self._end_recording(self.source, "the controller restarts (correction or levelling changed)"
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
    def base_url(self) -> str:
        """The page's address without its token; bound to every interface, this machine's
        loopback one (for a browser here)."""
        host = self.settings.host
        if host in EVERY_INTERFACE:
            host = "127.0.0.1"
        shown = f"[{host}]" if ":" in host else host
        return f"http://{shown}:{self.port}/"

    @property
    def url(self) -> str:
        """The page's address to open: with `?token=...` when a token is needed."""
        token = self.access.token
        return self.base_url + (f"?token={token}" if token is not None else "")

    def start_lines(self) -> list[str]:
        """What the command line says at the start beside the URL: where it listens, in words,
        and beyond loopback the warning and the address for another computer."""
        host = self.settings.host
        lines = [f"listening on {bind_words(host)}"]
        token = self.access.token
        if not is_loopback(host):
            if host in EVERY_INTERFACE:
                import socket

                lines.append(f"from another computer: http://{socket.gethostname()}:{self.port}/"
                             f"?token={token} (or this machine's address in place of its name)")
            lines.append("warning: anyone on the network who has this URL (its token) can drive the "
                         "robot; the token is new at each start, keep it to the people who may drive")
        elif token is not None:
            lines.append("a token is needed (--token): the URL above has it")
        return lines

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
        log = logging.getLogger(f"hexapose.serve.web.{id(self)}")
        log.propagate = False
        log.setLevel(logging.WARNING)
        log.handlers[:] = [_OneLineHandler(self._line)]
        host = None if self.settings.host in EVERY_INTERFACE else self.settings.host
        async with serve(self._handler, host, self.settings.port, process_request=self._http,
                         max_size=MAX_FRAME, max_queue=8, write_limit=2 ** 16, compression=None,
                         logger=log) as server:
            sockets = list(server.sockets)
            if sockets:
                self.port = sockets[0].getsockname()[1]
                self.access.port = self.port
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
        self._writer.shutdown(wait=True)  # a recording being written is written

    # HTTP: every request, the WebSocket's handshake too ----------------------------------

    def _refuse(self, status: int, reason: str, who: str, what: str) -> Any:
        self.refused_requests += 1
        self._line(f"refused {who} ({what[:80]}): {reason}")
        return self._response(status, f"refused: {reason}\n")

    @staticmethod
    def _response(status: int, text: str, kind: str = "text/plain; charset=utf-8",
                  body: bytes | None = None, extra: tuple[tuple[str, str], ...] = ()) -> Any:
        import http

        from websockets.datastructures import Headers
        from websockets.http11 import Response

        data = text.encode() if body is None else body
        headers = Headers([("Content-Type", kind), ("Content-Length", str(len(data))),
                           ("Cache-Control", "no-cache"), ("Connection", "close"),
                           ("X-Content-Type-Options", "nosniff"), *extra])
        return Response(status, http.HTTPStatus(status).phrase, headers, data)

    def _http(self, connection: Any, request: Any) -> Any:
        try:
            return self._route(connection, request)
        except Exception as exc:  # noqa: BLE001 - a route must never print a traceback
            self._line(f"error: the request {str(request.path)[:80]!r} failed: {type(exc).__name__}: {exc}")
            return self._response(500, "the server could not answer this request\n")

    def _route(self, connection: Any, request: Any) -> Any:
        who = _address(connection.remote_address)
        local = connection.local_address
        local_ip = str(local[0]) if local else None
        raw = str(request.path)
        path, _, query = raw.partition("?")
        what = f"{request.method} {raw}"
        refusal = self.access.refusal(request.headers, query, local_ip)
        if refusal is not None:
            return self._refuse(refusal.status, refusal.reason, who, what)
        if request.method != "GET":
            return self._response(405, f"{request.method[:20]} is not answered here: GET only\n",
                                  extra=(("Allow", "GET"),))
        if path == "/ws":
            if len(self.clients) >= self.settings.max_tabs:
                return self._refuse(503, f"{len(self.clients)} tabs are open, the most this server "
                                         f"serves at once", who, what)
            return None  # the WebSocket handshake
        name = "index.html" if path == "/" else path[1:]
        file = self.static_dir / name
        if not _STATIC_NAME.fullmatch(name) or not file.is_file():
            return self._response(404, f"not found: {path[:100]}\n")
        kind = mimetypes.guess_type(file.name)[0] or "application/octet-stream"
        if kind in ("text/javascript", "application/javascript"):
            kind = "text/javascript; charset=utf-8"
        elif kind.startswith("text/"):
            kind += "; charset=utf-8"
        extra: tuple[tuple[str, str], ...] = ()
        if self.access.token is not None:  # the page's own files and WebSocket carry it from here
            extra = (("Set-Cookie", f"{self.access.cookie_name}={self.access.token}; HttpOnly; "
                                    f"SameSite=Strict; Path=/"),)
        return self._response(200, "", kind, file.read_bytes(), extra)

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

        self.tabs_opened += 1
        client = _Client(ws, self.tabs_opened, _address(ws.remote_address))
        try:
            await ws.send(json.dumps(self._hello()))
        except ConnectionClosed:
            return
        self.clients.add(client)
        if self.source is not None or not self._kinematics_only:
            client.post(self._control_for(client))
        sender = asyncio.create_task(self._sender(client))
        try:
            async for data in ws:
                watching = self.driver is not None and self.driver is not client
                reads = client.watch_reads if watching else client.reads
                wait = reads.wait_s()
                if wait > 0:  # over its budget: this connection is not read meanwhile
                    await asyncio.sleep(wait)
                reads.take()
                self._on_message(client, data)
                await asyncio.sleep(0)  # the other tabs' turn
        except ConnectionClosed:
            pass
        finally:
            self.clients.discard(client)
            sender.cancel()
            if client.timer is not None:
                client.timer.cancel()
            client.pending.clear()
            if self.driver is client:
                self.driver = None
                if self.source is not None:
                    self.source.set_velocity((0.0, 0.0, 0.0))
                self._control_changed()

    @property
    def _kinematics_only(self) -> bool:
        return self.settings.kinematics_only or self.make_body is None

    async def _sender(self, client: _Client) -> None:
        from websockets.exceptions import ConnectionClosed

        try:
            while True:
                await client.wake.wait()
                client.wake.clear()
                while client.outbox:
                    await client.ws.send(client.outbox.popleft())
                text = self.frame_text
                if text is not None and text is not client.frame_sent:
                    client.frame_sent = text
                    await client.ws.send(text)
        except ConnectionClosed:
            return

    def _publish(self, frame: dict[str, Any]) -> None:
        """From the loop's thread: hand a frame to the web thread (module doc). One frame waits
        at most: a web thread behind is handed the latest, never a backlog."""
        aloop = self._aloop
        if aloop is None or not self.clients:
            return
        frame["sent_wall"] = time.time()
        with self._frame_lock:
            self._next_frame = frame
            if self._frame_scheduled:
                return
            self._frame_scheduled = True
        try:
            aloop.call_soon_threadsafe(self._set_frame)
        except RuntimeError:  # the web loop is closing
            pass

    def _set_frame(self) -> None:
        with self._frame_lock:
            frame, self._next_frame = self._next_frame, None
            self._frame_scheduled = False
        if frame is None:
            return
        source = self.source
        rec = source.recorder if source is not None else None
        if rec is not None and rec.stopped_reason is not None and not rec.active and rec.out is not None:
            self._end_recording(source)  # stopped at its cap  # type: ignore[arg-type]
        frame["web_wall"] = time.time()
        self.frame_text = json.dumps(frame)
        for c in self.clients:
            c.wake.set()

    def _broadcast(self, msg: dict[str, Any]) -> None:
        """From any thread: a message to every tab."""
        aloop = self._aloop
        if aloop is None:
            return
        text = json.dumps(msg)

        def send() -> None:
            for c in list(self.clients):
                c.post(text)
        try:
            aloop.call_soon_threadsafe(send)
        except RuntimeError:
            pass

    def _say(self, level: str, text: str) -> None:
        msg = {"type": "message", "level": level, "text": text,
               "at": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
        self.messages.append(msg)
        del self.messages[:-20]
        self._broadcast(msg)
        self.say(f"{level}: {text}")

    # who drives (the web thread) ---------------------------------------------------------

    def _control_for(self, client: _Client) -> dict[str, Any]:
        d = self.driver
        return {"type": "control", "you": client.name, "you_drive": d is client,
                "driver": d.name if d is not None else None}

    def _control_changed(self) -> None:
        for c in self.clients:
            c.post(self._control_for(c))

    def _take_control(self, client: _Client) -> None:
        previous = self.driver
        if previous is client:
            return
        self.driver = client
        if self.source is not None:  # what the previous tab held stops here
            self.source.set_velocity((0.0, 0.0, 0.0))
        self._say("info", f"{client.name} drives" + (f" (taken from {previous.name})" if previous else ""))
        self._control_changed()

    # the page's messages (the web thread) ----------------------------------------------------

    def _on_message(self, client: _Client, data: str | bytes) -> None:
        try:
            self._handle(client, decode(data))
        except HexaposeError as exc:
            client.error(str(exc))
        except Exception as exc:  # noqa: BLE001 - a bug, said in one line; the tab stays connected
            client.error(f"the server could not handle that message ({type(exc).__name__}: {exc})")
            self._line(f"error: a message from {client.name}: {type(exc).__name__}: {exc}")

    def _handle(self, client: _Client | None, msg: dict[str, Any]) -> None:
        """One message (checked by `messages.decode`; `client` None: this process's own call,
        no budget nor driver). Replies go to the client's outbox."""
        kind = msg.get("type")
        if kind not in FIELDS:
            raise HexaposeError(f"unknown message type {kind!r}")
        if kind == "ping":
            seq = integer(msg.get("seq", 0), "ping's seq", 0, SEQ_MAX)
            self._budgeted(client, kind, lambda: client.post(  # type: ignore[union-attr]
                {"type": "pong", "seq": seq, "server_wall": time.time(), "tabs": len(self.clients)}))
            return
        if kind == "solve":
            posture = parse_posture(msg.get("pose"), self.bounds)
            correction = choice(msg.get("correction", "none"), "correction", CORRECTIONS)
            seq = integer(msg.get("seq", 0), "solve's seq", 0, SEQ_MAX)

            def solve() -> None:
                reply = {**solve_pose(self.robot, posture, correction), "seq": seq}
                if client is not None:
                    client.post(reply)
            self._budgeted(client, kind, solve)
            return
        source = self.source
        if source is None:
            raise HexaposeError("no live robot: this server runs the kinematics mode only"
                                if self._kinematics_only else "the robot is starting")
        if kind == "take_control":
            if client is not None:
                self._budgeted(client, kind, lambda: self._take_control(client))  # type: ignore[arg-type]
            return
        if kind not in DRIVING:
            raise HexaposeError(f"unknown message type {kind!r}")
        apply = self._driving(msg, kind)
        if client is not None:
            if self.driver is None:
                self._take_control(client)  # the first to drive
            elif self.driver is not client:
                raise HexaposeError(f"watching: {self.driver.name} drives; this {kind} was not applied "
                                    f"(take control to drive)")

            def as_driver() -> None:  # a coalesced command taken later: still the driver's?
                if self.driver is client:
                    apply()
            self._budgeted(client, kind, as_driver)
        else:
            apply()

    def _driving(self, msg: dict[str, Any], kind: str) -> Callable[[], None]:
        """A driving command's values checked (the ranges in the error), as what applies it."""
        b = self.bounds
        if kind == "velocity":
            axes = msg.get("axes")
            if not isinstance(axes, list) or len(axes) != 3:
                raise HexaposeError("velocity needs axes: a list of 3 numbers (forward, sideways, turn, "
                                    "-1 to 1: fractions of the speed limits)")
            a = tuple(number(v, f"velocity axis {i}", -1.0, 1.0) for i, v in enumerate(axes))
            seq = integer(msg.get("seq", 0), "velocity's seq", 0, SEQ_MAX)
            return lambda: self.source.set_velocity(a, seq)  # type: ignore[union-attr]
        if kind == "pose":
            posture = parse_posture(msg.get("pose"), b)
            return lambda: self.source.set_posture(posture)  # type: ignore[union-attr]
        if kind == "gait":
            gait = choice(msg.get("gait"), "gait", GAITS)

            def set_gait() -> None:
                self.source.set_gait(gait)  # type: ignore[union-attr]
                self.choice = dataclasses.replace(self.choice, gait=gait)
            return set_gait
        if kind == "step_height":
            m = number(msg.get("m"), "step height", 0.0, b.step_height_m, "m")
            return lambda: self.source.set_step_height(m)  # type: ignore[union-attr]
        if kind == "configure":
            correction = choice(msg.get("correction", self.choice.correction), "correction", CORRECTIONS)
            level = flag(msg.get("level", self.choice.level), "configure's level")
            return lambda: self._configure(correction, level)
        if kind == "record":
            on = flag(msg.get("on"), "record's on")
            return lambda: self._record(on)
        raise HexaposeError(f"unknown message type {kind!r}")

    def _budgeted(self, client: _Client | None, kind: str, apply: Callable[[], None]) -> None:
        """`apply` now, or (coalesced kinds) when the budget allows, or refused (module doc)."""
        if client is None:
            apply()
            return
        if kind in COALESCED:
            if kind in client.pending or not self._take(client, kind):
                client.pending[kind] = apply  # the latest waits; the one it replaces is dropped
                self._schedule(client)
                return
            apply()
            return
        if not client.budgets[kind].take():
            rate, burst = BUDGETS[kind]
            raise HexaposeError(f"too many {kind} messages: at most {rate:g} a second (bursts of "
                                f"{burst:g}); this one was refused")
        apply()

    def _take(self, client: _Client, kind: str) -> bool:
        bucket = client.budgets[kind]
        if kind == "solve":  # and the server's budget over every tab
            if bucket.wait_s() > 0 or self._solves.wait_s() > 0:
                return False
            self._solves.take()
        return bucket.take()

    def _schedule(self, client: _Client) -> None:
        if client.timer is not None or not client.pending or self._aloop is None:
            return
        waits = [client.budgets[k].wait_s() for k in client.pending]
        if "solve" in client.pending:
            waits.append(max(client.budgets["solve"].wait_s(), self._solves.wait_s()))
        client.timer = self._aloop.call_later(max(min(waits), 1e-3), self._run_pending, client)

    def _run_pending(self, client: _Client) -> None:
        client.timer = None
        if client not in self.clients:
            return
        for kind in list(client.pending):
            if self._take(client, kind):
                apply = client.pending.pop(kind)
                try:
                    apply()
                except HexaposeError as exc:
                    client.error(str(exc))
                except Exception as exc:  # noqa: BLE001 - as _on_message
                    client.error(f"the server could not handle that message ({type(exc).__name__}: {exc})")
                    self._line(f"error: a message from {client.name}: {type(exc).__name__}: {exc}")
        self._schedule(client)

    def _configure(self, correction: str, level: bool) -> None:
        source = self.source
        choice = dataclasses.replace(self.choice, correction=correction, level=level)
        if choice == self.choice or source is None:
            return
        if self.make_body is not None and not getattr(self.make_body, "simulated", True):
            raise HexaposeError("a real robot keeps the correction and levelling it was started "
                                "with: restart `hexapose serve` to change them")
        self._pending_choice = choice
        source.quit_reason = _RESTART

    def _record(self, on: bool) -> None:
        source = self.source
        if source is None:
            return
        if on:
            if source.recorder.active:
                return
            if self._writes:
                raise HexaposeError("the last recording is still being written: record again when "
                                    "its run folder is said")
            self.recordings += 1
            source.recorder.start(new_run_folder(self.out / f"recording-{self.recordings}"))
            self._say("info", f"recording into {source.recorder.out}")
        else:
            self._end_recording(source)

    # recordings: written by the writer thread, never the loop's nor the web's ------------------

    def _end_recording(self, source: PageSource, ended: str | None = None) -> None:
        """Hand `source`'s recording (if one is under way or stopped at its cap, unwritten) to
        the writer thread; `ended`: why, when not the page's stop nor the recording's cap."""
        rec = source.recorder
        with self._recording_lock:  # the web thread and the loop's end may race
            out, reason = rec.out, rec.stopped_reason or ended
            rec.out = None
            if out is None:
                return
            self._writes += 1
        try:
            self._writer.submit(self._write_recording, rec, out, reason)
        except RuntimeError:  # shut down: the process is ending, written here
            self._write_recording(rec, out, reason)

    def _write_recording(self, rec: Any, out: pathlib.Path, reason: str | None) -> None:
        said: list[tuple[str, str]] = []
        recorded: dict[str, Any] | None = None
        try:
            ticks = rec.stop()
            if ticks is None:
                remove_if_empty(out)  # the folder claimed at the start
                said.append(("error", "nothing was recorded (fewer than two ticks between start and stop)"))
            else:
                try:
                    summary = write_folder(ticks, out, reason)
                except OSError as exc:
                    said.append(("error", f"the recording could not be written to {out}: {exc}"))
                else:
                    if "report_error" in summary:
                        said.append(("error", f"the recording's report failed ({summary['report_error']}); "
                                              f"its CSVs are in {out}"))
                    said.append(("info", (f"{reason}; " if reason else "") +
                                 f"recorded {ticks.ticks} ticks ({summary['controller_time_s']:.1f} s): "
                                 f"run folder {out}"))
                    recorded = {"type": "recorded", "folder": str(out), "ticks": ticks.ticks}
        except Exception as exc:  # noqa: BLE001 - said, never a traceback in the writer thread
            said.append(("error", f"the recording {out} failed: {type(exc).__name__}: {exc}"))
        finally:
            with self._recording_lock:  # written: the next may start (before it is said)
                self._writes -= 1
        for level, text in said:
            self._say(level, text)
        if recorded is not None:
            self._broadcast(recorded)


def _address(addr: Any) -> str:
    if not addr:
        return "?"
    host, port = str(addr[0]), addr[1]
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def _lower_priority() -> None:
    """The writer thread at nice 10 (Linux: per thread), below the loop's."""
    try:
        os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 10)
    except (AttributeError, OSError):
        pass
