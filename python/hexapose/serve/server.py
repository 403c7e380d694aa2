"""`hexapose serve`'s server: one process, two threads (and a writer for the recordings).

- The main thread runs the drive loop (`drive.job.drive`, the one real-time loop, so Ctrl-C
  and SIGTERM stop it as they stop `hexapose drive`) with a `PageSource` as its command source,
  against the simulated robot (`SimBody`) or a real one (`HardwareBody`). Changing the
  correction or levelling builds a new controller: the loop is ended and started again, the
  simulated robot back at its stance (a real robot keeps what it was started with). A loop that
  stops on a fault (a tick later than the watchdog on a loaded machine) is said on the page and,
  with the simulation, started again.
- A daemon thread runs asyncio with `websockets`: the page's files over plain HTTP (GET /,
  /page.js, ...: `routes.HttpRoutes`, the `process_request` that answers them before any
  WebSocket handshake, every request through `guard.Access` first) and the WebSocket /ws, one
  connection a tab (`tabs`: the tabs, who drives, each message read within its budget). The
  loop's thread only hands its latest frame over (`_publish`: one pending at most), never
  waits for the web thread; each tab's sender sends the latest when it can (a slow tab skips
  frames).
- Recordings are written by one writer thread, one at a time, at a lower priority
  (`recording_writer`).

Nothing is fetched from anywhere else: the page is one bundle (three.js, its URDF loader and
uPlot, built by esbuild from web/ at `make build`).
"""

from __future__ import annotations

import asyncio
import dataclasses
import datetime
import json
import logging
import pathlib
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

from ..controller import Controller
from ..drive.job import DriveResult, DriveSettings, drive, real_robot_loads_warning
from ..errors import HexaposeError
from ..export.urdf import robot_to_urdf, urdf_joint_names
from ..outputs import new_run_folder
from ..robot import CORRECTIONS, Robot
from ..walk import GAITS
from .guard import EVERY_INTERFACE, Access, LineBudget, bind_words, is_loopback
from .messages import MAX_FRAME, PageBounds, duty_ranges
from .recording_writer import RecordingWriter
from .routes import HttpRoutes
from .session import PageSource
from .tabs import Tab, Tabs

__all__ = ["ServeSettings", "Server", "STATIC_DIR", "ControllerChoice"]

STATIC_DIR = pathlib.Path(__file__).with_name("static")
_RESTART = "reconfigure"



def ground_message(ground: Any) -> dict[str, Any] | None:
    """The hello's `ground`: the simulation's `sim.ground.GroundSettings` as a dict (None on
    flat ground the run did not set), with the stones' heights drawn (`stone_heights`, m, along
    x then y; the page draws each as a box from z = 0, the path `stones_half_width` either side
    of y = 0): the page does not draw the seed's numbers again, it shows the simulation's."""
    if ground is None:
        return None
    from ..sim.ground import STONES_HALF_WIDTH

    return {**dataclasses.asdict(ground), "stone_heights": ground.stone_heights().tolist(),
            "stones_half_width": STONES_HALF_WIDTH}

@dataclass(frozen=True)
class ControllerChoice:
    """What the page may change that needs a new controller."""

    correction: str = "rolling"
    level: bool = True
    gait: str = "tripod"
    duty: float | None = None
    """the gait's duty factor (None: the gait's own, 1 - 1/groups); the core takes it at the
    start only, so a change restarts the controller"""
    cycle_time: float | None = None
    """s (None: the settings'); changed live too, kept here for the next controller"""
    step_height: float | None = None
    """m (None: the settings'); as cycle_time"""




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
    loads: bool = False
    """the feet's loads in N as the controller's contact signal (`drive --loads`): the simulated
    feet's, or a real robot's servos' Present Load"""
    log_ticks: bool = False
    """each loop's per-tick logs (commands, joints, state, attitude, feet CSVs) in its folder, as
    a drive's without its report: to see afterwards what the served robot did tick by tick"""
    ground: Any = None
    """the simulated ground (`sim.ground.GroundSettings`; None: flat), drawn by the page"""
    require_token: bool | None = None
    """None: a token beyond loopback only (`guard`); True: on loopback too (other users of
    this machine); False: never (refused beyond loopback)"""
    allow_hosts: tuple[str, ...] = ()
    """more host names the page may be reached by (a DNS name of this machine, a proxy's)"""
    max_tabs: int = 16
    """connections at once; more are answered 503"""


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
            raise HexaposeError(f"the page is missing ({static_dir / 'page.js'}): it is kept built in the "
                                f"package; in a checkout `make page` bundles it again from web/ (npm, esbuild)")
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
        self.tabs = Tabs(self)
        self.frame_text: str | None = None
        self.messages: list[dict[str, Any]] = []  # said to every tab, the last few kept for new ones
        self.controller: Controller | None = None
        self.source: PageSource | None = None
        self.loop_runs = 0
        self.recordings = 0
        self._pending_choice: ControllerChoice | None = None
        self._writer = RecordingWriter(self._say, self._broadcast)
        self._frame_lock = threading.Lock()
        self._next_frame: dict[str, Any] | None = None
        self._frame_scheduled = False
        self._line = LineBudget(lambda line: self.say(line))
        self.routes = HttpRoutes(self.access, static_dir, settings.max_tabs,
                                 lambda: len(self.tabs.clients), self._line)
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
                          level=choice.level, duty=choice.duty,
                          cycle_time=s.cycle_time if choice.cycle_time is None else choice.cycle_time,
                          step_height=s.step_height if choice.step_height is None else choice.step_height)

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
                                     log_ticks=self.settings.log_ticks, report=False,
                                     loads=self.settings.loads)
            result: DriveResult = drive(self.controller, body, source, settings,
                                        new_run_folder(self.out / f"loop-{self.loop_runs}"))
            # a recording under way, or stopped at its cap, unwritten: to the writer thread, for
            # the controller it recorded (the next loop has a new one)
            self._writer.end(self.source.recorder, "the controller restarts (correction or levelling changed)"
                             if result.reason == _RESTART else f"the loop ended: {result.reason}")
            if result.code == "quit" and result.reason == _RESTART and self._pending_choice is not None:
                choice, self._pending_choice = self._pending_choice, None
                try:
                    self.controller = self._new_controller(choice)
                    self.choice = choice
                    duty = self._config()["duty"]
                    self._say("info", f"controller: {choice.correction}, levelling "
                                      f"{'on' if choice.level else 'off'}, {choice.gait} at duty {duty:.2f}; "
                                      f"the robot starts again at its stance")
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
        c, s = self.choice, self.settings
        duties = duty_ranges(self.robot)
        return {"correction": c.correction, "level": c.level, "gait": c.gait,
                "rate": s.rate, "step_height": s.step_height if c.step_height is None else c.step_height,
                "cycle_time": s.cycle_time if c.cycle_time is None else c.cycle_time,
                "duty": c.duty if c.duty is not None else duties.get(c.gait, [None])[0],
                "body": "none" if self.settings.kinematics_only or self.make_body is None else
                "sim" if getattr(self.make_body, "simulated", True) else "hardware",
                "loads": s.loads}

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
        if self.settings.loads and self.make_body is not None and not getattr(self.make_body, "simulated", True):
            lines.append(real_robot_loads_warning())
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
        async with serve(self.tabs.connection, host, self.settings.port, process_request=self.routes,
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
        self._writer.shutdown()  # a recording being written is written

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
            # the gait controls' ends: the core's limits (the cycle, the step's height) and each
            # gait's duty range
            "gait_limits": {"max_cycle_time": float(lim["max_cycle_time"]),
                            "max_step_height": float(lim["max_step_height"]),
                            "duty": duty_ranges(r)} if lim else None,
            # what the sliders offer: each posture axis's reachable range from the stance, per
            # correction (the core's bisection, `Controller.posture_ranges`; computed once)
            "posture_ranges": self._posture_ranges(),
            "config": self._config(),
            "ground": ground_message(self.settings.ground),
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

    @property
    def _kinematics_only(self) -> bool:
        return self.settings.kinematics_only or self.make_body is None

    def _publish(self, frame: dict[str, Any]) -> None:
        """From the loop's thread: hand a frame to the web thread (module doc). One frame waits
        at most: a web thread behind is handed the latest, never a backlog."""
        aloop = self._aloop
        if aloop is None or not self.tabs.clients:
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
            self._writer.end(rec)  # stopped at its cap
        frame["web_wall"] = time.time()
        self.frame_text = json.dumps(frame)
        for c in self.tabs.clients:
            c.wake.set()

    def _broadcast(self, msg: dict[str, Any]) -> None:
        """From any thread: a message to every tab."""
        aloop = self._aloop
        if aloop is None:
            return
        text = json.dumps(msg)

        def send() -> None:
            for c in list(self.tabs.clients):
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

    # what the tabs' commands change (the web thread: `tabs`) ----------------------------------

    def _handle(self, client: Tab | None, msg: dict[str, Any]) -> None:
        """One message (checked by `messages.decode`), as from the tab `client`; None: this
        process's own call, no budget nor driver (`Tabs.handle`)."""
        self.tabs.handle(client, msg)

    def _configure(self, correction: str, level: bool, duty: float | None = None,
                   gait: str | None = None) -> None:
        """A new controller with this correction, levelling, duty (None: as it is) and gait
        (None: as it is; a gait given comes with its own duty)."""
        source = self.source
        choice = dataclasses.replace(self.choice, correction=correction, level=level)
        if duty is not None:
            choice = dataclasses.replace(choice, duty=duty)
        if gait is not None:
            choice = dataclasses.replace(choice, gait=gait, duty=None)
        if choice == self.choice or source is None:
            return
        if self.make_body is not None and not getattr(self.make_body, "simulated", True):
            raise HexaposeError("a real robot keeps the correction, levelling and duty it was started "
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
            if self._writer.busy:
                raise HexaposeError("the last recording is still being written: record again when "
                                    "its run folder is said")
            self.recordings += 1
            source.recorder.start(new_run_folder(self.out / f"recording-{self.recordings}"))
            self._say("info", f"recording into {source.recorder.out}")
        else:
            self._writer.end(source.recorder)

