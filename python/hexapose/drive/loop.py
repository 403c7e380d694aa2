"""The one real-time loop: joint targets from a source sent to a body, one tick per control period.

Both `hexapose drive` (the controller fed commands) and `hexapose run` (a planned trajectory
played sample by sample, `hardware.run`) run here: `run_loop(source, body, ...)`. Tick k is due
at t0 + source.time_of(k) (absolute deadlines: a late tick never shifts the later ones; the
drive's tick k is at k / rate, so the controller's clock is k / rate whatever the wall clock
did and a script repeats exactly; the run's are the plan's own times, after `settle` s of ticks
with no target). At each tick: the source's targets (`TargetSource.at`: the controller stepped
on the command in force, with the measured attitude when it levels; or the plan's next sample;
or None, a tick with no target), logged before they are handed to the body (so the log holds
every target that may have reached it), sent to the body, the body brought up to the wall clock
and checked (`Body.advance`: its watchdogs), the supervisor's rules run on what the body
measures against what the source commanded (`supervisor.Supervisor`: a fall, a drop, unloaded
feet, no progress, levelling at its bound stop the loop with that code), the status line drawn.
With `overrun_s` (the
drive's watchdog), a target later than that stops the loop before its send (`overrun`): it
would no longer be its source's. Without (the run: a plan checked whole, whose commands stay
right at any time), a late tick is sent late and the later ones catch up on their deadlines;
its lateness is in the jitter.
Ctrl-C and SIGTERM stop it at the next tick (`StopSignals`: the handler only sets a flag, so a
write or a log row is never cut in half). Whatever the way it ends, the body is stopped
(`Body.stop`: hold, or torque off), the stop event ends events.jsonl, and the caller writes the
rest of its folder from the `LoopEnd`.

`drive` (below) is `hexapose drive`: a `sources.ControllerSource` and the drive's run.json.
Its folder:

  commands.csv   the command of every tick: k, t_s (controller time), forward, sideways (m/s),
                 turn (rad/s), and the commanded posture when the tick changed it
  joints.csv     the joint targets of every tick: k, t_s, <leg>.<joint>_rad (the same to the
                 bit for two drives of one script)
  state.csv      k, t_s, wall-clock send time and lateness (s), the body in W (x, y, z m,
                 heading rad), velocity after the clamps, margin (m), clamps (names joined by +)
  attitude.csv   k, t_s, the measured attitude (heading, roll, pitch deg, paper convention);
                 with the simulated robot also its true position (x, y, z m)
  events.jsonl   start, stop and everything between; run.json: why it ended, the step rate
                 achieved, late ticks, send-time jitter, clamps counted by name, the body's
                 summary; robot.toml: the robot file

A live `CommandSource` (the page of `hexapose serve`) is the third kind of the drive's command
sources: asked for the command at each tick, told each tick's outcome (`tick`), and it may end
the drive (`quit_reason`). With `DriveSettings.log_ticks` False the per-tick files (commands,
joints, state, attitude, feet) and the drive's Recording are not kept (a server that runs for
hours records on demand instead); events.jsonl, run.json and robot.toml still are.

With `DriveSettings.sim_time` (`hexapose drive --sim-time`, the simulated robot only) the
clock is the controller's own instead of the wall clock: no tick waits or is late, and after
each tick's send the body is advanced by exactly one control period, so a closed-loop run
(levelling on the simulated attitude) repeats to the bit and runs as fast as the machine can.
With a simulated body the loop also writes feet.csv: k, t_s, each foot's load along the ground's
normal (N) and its contact point's x (m, empty off the ground) after the tick's physics, and
whether the controller has it in stance.
"""

from __future__ import annotations

import math
import pathlib
import signal
import threading
import time
import traceback
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Protocol

import numpy as np

from ..errors import HexaposeError
from ..hardware.log import EventLog
from ..outputs import write_text
from ..report import write_json
from .record import DRIVE_REPORT_FILES, DriveRecorder

if TYPE_CHECKING:  # bodies imports hardware.run, which imports this module
    from ..controller import Command, Controller
    from .bodies import Body
    from .keyboard import KeySource, Teleop
    from .script import CommandScript
    from .supervisor import Commanded, Supervisor, SupervisorSettings

__all__ = ["DriveSettings", "RunResult", "DriveResult", "drive", "run_loop", "LoopEnd", "Tick",
           "TargetSource", "CommandSource", "Stop", "StopSignals", "sleep_until", "jitter",
           "STOP_CODES", "SUPERVISOR_STOPS", "DRIVE_FILES", "CONTACT_N"]

CONTACT_N = 1.0
"""N: a simulated foot whose normal force is above this is loaded (the contact signal)"""

SUPERVISOR_STOPS = ("fell", "dropped", "unloaded", "stuck", "levelling_bound")
"""The supervisor's stop codes (`supervisor.SUPERVISOR_CODES`, the same)."""
STOP_CODES = ("completed", "quit", "interrupted", "overrun", "servo_silent", "sensor_silent",
              "servo_error", "servo_link_error", "sensor_link_error", "servo_missing",
              "not_at_start", "failed", *SUPERVISOR_STOPS)
"""Every way the loop ends (`quit`: the keyboard's x, drive only; the supervisor's last)."""
DRIVE_FILES = ("run.json", *DRIVE_REPORT_FILES, "commands.csv", "joints.csv", "state.csv", "attitude.csv",
               "feet.csv", "events.jsonl", "robot.toml", "servo.csv", "imu.csv")


# --- stopping, timing --------------------------------------------------------------------------


class Stop(Exception):
    """The loop stops: `code` (one of `STOP_CODES`) and one line of `reason`."""

    def __init__(self, code: str, reason: str) -> None:
        super().__init__(reason)
        self.code = code
        self.reason = reason


class StopSignals:
    """Ctrl-C (SIGINT) and SIGTERM during a run only set a flag, which the loop reads once a
    tick: a KeyboardInterrupt raised anywhere would cut a write or a log row in half. A
    second Ctrl-C raises KeyboardInterrupt as usual (a run stuck writing its report can still
    be left). Installed only in the main thread (Python delivers signals there)."""

    def __init__(self) -> None:
        self.received: str | None = None
        self._previous: dict[int, Any] = {}

    def _handler(self, signum: int, _frame: Any) -> None:
        if self.received is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.received = "interrupted (Ctrl-C)" if signum == signal.SIGINT else \
            f"interrupted ({signal.Signals(signum).name})"

    def __enter__(self) -> "StopSignals":
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handler)
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)

    def check(self) -> None:
        if self.received is not None:
            raise Stop("interrupted", self.received)


def sleep_until(deadline: float) -> None:
    """Until `deadline` on `time.perf_counter`'s clock (sleep errors never accumulate: every
    deadline is absolute)."""
    while True:
        left = deadline - time.perf_counter()
        if left <= 0:
            return
        time.sleep(left)


def jitter(errors_s: np.ndarray, period: float) -> dict[str, Any]:
    """The send-time error summary (run.json `jitter`) of the ticks that sent a target."""
    if errors_s.size == 0:
        return {"samples": 0}
    e = errors_s * 1e3
    return {"samples": int(e.size), "median_ms": float(np.median(e)),
            "p99_ms": float(np.percentile(e, 99)), "max_ms": float(np.max(e)),
            "late_over_half_period": int(np.sum(errors_s > period / 2)),
            "definition": "send time - deadline t0 + t_k, ms, over the ticks that sent a target"}


@dataclass(eq=False)
class RunResult:
    """How a run of the loop ended, for every kind (drive, hardware run)."""

    out: pathlib.Path
    code: str
    """One of `STOP_CODES`."""
    reason: str
    """One line: why it ended."""
    summary: dict[str, Any] = field(default_factory=dict)
    """The contents of run.json."""


DriveResult = RunResult
"""The drive's name for `RunResult` (one type)."""


# --- what the loop plays -----------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Tick:
    """One tick's targets: `index`, the source's number of the target (the drive's tick, the
    plan's sample), and `q` (n_legs, 3) rad."""

    index: int
    q: np.ndarray


class TargetSource(Protocol):
    """A source of joint targets (`sources.ControllerSource`, `sources.TrajectorySource`)."""

    rate: float
    """Hz, the control rate."""
    n_ticks: int | None
    """Ticks in all; None: until the source stops the loop (`Stop`)."""
    q0: np.ndarray
    """(n_legs, 3) rad: where the body starts (its startup checks it)."""
    counted: str
    """The stop event's name for the targets sent ("ticks", "commands_sent")."""
    begin_event: str
    """The event written when the clock starts."""
    uncommanded: dict[str, str]
    """What the source does not command of the supervisor's inputs ("attitude", "height",
    "gait", "motion", "levelling"), and why."""

    def time_of(self, k: int) -> float:
        """s: tick k's time from the clock's origin t0 (its deadline is t0 + this)."""
        ...

    def begin_line(self) -> str:
        """The console line when the clock starts."""
        ...

    def at(self, k: int, t: float, attitude: np.ndarray | None) -> Tick | None:
        """Tick k's targets (None: nothing is sent this tick, the body is still checked);
        `attitude` is the body's last measured R_WB or None. May raise `Stop` (a quit)."""
        ...

    def log(self, tick: Tick, t: float, sent_s: float, late_s: float,
            attitude: np.ndarray | None) -> None:
        """Log the tick's targets before they are sent (`sent_s` from t0, `late_s` after the
        deadline)."""
        ...

    def sent(self, tick: Tick) -> None:
        """After the body took the targets."""
        ...

    def after(self, k: int, t: float, tick: Tick | None) -> None:
        """After the body caught up with the clock (its measurements of the tick)."""
        ...

    def commanded(self) -> "Commanded":
        """What tick k commanded, for the supervisor (after `after`)."""
        ...

    def status_line(self, t: float) -> str:
        ...

    def close(self) -> None:
        ...


@dataclass(eq=False)
class LoopEnd:
    """What `run_loop` leaves for the caller's end-of-run files."""

    stop: Stop
    action: str
    """what the body did on the stop (`Body.stop`)"""
    n_sent: int
    """targets handed to the body (the last sent index + 1)"""
    lateness: np.ndarray
    """s after its deadline, each target sent, in order"""
    t0: float
    """the clock's origin (tick k due at t0 + time_of(k)), on the loop's clock"""
    wall0: float
    """perf_counter when the clock started"""
    t_end: float
    """perf_counter when the loop ended"""
    body_summary: dict[str, Any]
    pending: BaseException | None
    """an exit (SystemExit and the like) to re-raise once the folder is written"""


def run_loop(source: TargetSource, body: "Body", events: EventLog, signals: StopSignals, *,
             overrun_s: float | None, sim_time: bool = False,
             say: Callable[[str], None] = lambda _m: None,
             status: Callable[[str], None] | None = None, status_every_s: float = 0.1,
             progress: Callable[[int, int], None] | None = None,
             supervisor: "Supervisor | None" = None) -> LoopEnd:
    """Play `source` on `body` (module doc): start the body at `source.q0`, tick until the source
    is done or a stop, stop and close the body and the source; with a `supervisor`, its rules
    at every tick (a trip is a stop like the others, its numbers in the events' `supervisor`
    line). Never raises but for an exit (`LoopEnd.pending`, returned for the caller to re-raise
    after its folder)."""
    rate = source.rate
    period = 1.0 / rate
    wall = time.perf_counter
    # the loop's clock: the wall clock, or (sim_time) the source's, which the loop sets
    virtual = [0.0]
    clock: Callable[[], float] = (lambda: virtual[0]) if sim_time else wall
    n_ticks = source.n_ticks
    lead = (0.0 if sim_time else period) - source.time_of(0)  # the first tick a period ahead
    lateness: list[float] = []
    k = 0
    n_sent = 0
    t0 = clock() + lead  # provisional until the body has started
    wall0 = wall()
    stop: Stop | None = None
    pending: BaseException | None = None
    begin = getattr(body, "begin", None)  # a body that logs on the clock's origin is told it
    try:
        body.start(source.q0, events, t0)
        signals.check()
        t0 = clock() + lead
        wall0 = wall()
        if begin is not None:
            begin(t0)
        events.write({"event": source.begin_event, "t_s": clock() - t0, "wall_time": time.time()})
        say(source.begin_line())
        next_status = -math.inf
        while True:
            if n_ticks is not None and k >= n_ticks:
                stop = Stop("completed", "completed")
                break
            t = source.time_of(k)
            deadline = t0 + t
            if sim_time:
                virtual[0] = deadline
            else:
                sleep_until(deadline)
            signals.check()
            attitude = body.attitude()
            tick = source.at(k, t, attitude)
            if tick is not None:
                sent = clock()
                if overrun_s is not None and sent - deadline > overrun_s:
                    # checked before the send: a target this late is not its source's any more
                    raise Stop("overrun", f"tick {k} at t = {t:.3f} s was {(sent - deadline) * 1e3:.0f} ms "
                                          f"late (> watchdog {overrun_s * 1e3:.0f} ms): the machine "
                                          f"cannot keep {rate:g} Hz; try a lower --rate")
                # logged before the send: a target that may have reached the body (a write cut
                # by an unplugged adapter) is always in the log
                source.log(tick, t, sent - t0, sent - deadline, attitude)
                n_sent = tick.index + 1
                body.send(tick.q, tick.index)
                lateness.append(sent - deadline)
                source.sent(tick)
            if sim_time:
                virtual[0] = deadline + period  # the body runs one control period on this target
            body.advance(clock())
            source.after(k, t, tick)
            if supervisor is not None:
                trip = supervisor.check(t, source.commanded(), body.measure())
                if trip is not None:
                    events.write({"event": "supervisor", **trip.details})
                    raise trip
            if t >= next_status:
                if status is not None:
                    status(source.status_line(t))
                if progress is not None and n_ticks is not None:
                    progress(k, n_ticks)
                next_status = t + status_every_s
            k += 1
    except Stop as s:
        stop = s
    except KeyboardInterrupt:  # outside the loop's flag (e.g. a caller's own handler)
        stop = Stop("interrupted", "interrupted (Ctrl-C)")
    except Exception as exc:  # noqa: BLE001 - a bug must still stop the robot and keep the log
        stop = Stop("failed", f"software error: {type(exc).__name__}: {exc}")
        events.write({"event": "traceback", "text": traceback.format_exc()})
    except BaseException as exc:  # SystemExit and the like: the folder first, then re-raised
        stop = Stop("failed", f"stopped by {type(exc).__name__}")
        pending = exc
    finally:
        t_end = wall()
        if progress is not None and n_ticks is not None:
            progress(n_sent - 1, n_ticks)  # where it ended
        if stop is None:  # pragma: no cover - every exception is taken above
            stop = Stop("failed", "stopped by an exception the loop could not handle")
        try:
            action = body.stop(stop.code)
        except Exception as exc:  # noqa: BLE001
            action = f"stop failed: {exc}"
        events.write({"event": "stop", "code": stop.code, "reason": stop.reason,
                      "t_s": t_end - t0, source.counted: n_sent, "on_stop": action})
        body_summary: dict[str, Any] = {}
        try:
            body_summary = body.summary()
        except Exception as exc:  # noqa: BLE001 - the folder stands without it
            body_summary = {"error": str(exc)}
        body.close()
        source.close()
    say(f"stopped: {stop.reason}")
    return LoopEnd(stop=stop, action=action, n_sent=n_sent, lateness=np.asarray(lateness), t0=t0,
                   wall0=wall0, t_end=t_end, body_summary=body_summary, pending=pending)


# --- hexapose drive ----------------------------------------------------------------------------


@dataclass(frozen=True)
class DriveSettings:
    duration: float | None = None
    """s of controller time; None: until quit (x), Ctrl-C, or 1 s after a script's last command."""
    watchdog_s: float = 0.2
    """a tick later than this stops the drive (`overrun`)"""
    status_every_s: float = 0.1
    sim_time: bool = False
    """the controller's clock instead of the wall clock (module doc); needs a body that can be
    stepped (the simulated one) and a duration or a script"""
    log_ticks: bool = True
    """write the per-tick files and the Recording (module doc); False: events, run.json and
    robot.toml only"""
    contacts: bool | None = None
    """feed the feet's contact signal (a foot's load above `CONTACT_N`) to the controller's
    step; None: on with the simulated body when the controller levels and the ground is not
    flat (on flat ground the signal costs heading: docs/controller.md, touchdown sensing)"""
    supervise: bool = True
    """run the supervisor (`supervisor.Supervisor`) at every tick; False: `--no-supervisor`,
    said in the events and run.json"""
    supervisor: "SupervisorSettings | None" = None
    """its thresholds; None: the robot file's `[supervisor]` (the defaults where it sets none)"""

    def __post_init__(self) -> None:
        # ranges and flags (`hexapose.limits`, `hexapose.checks`): a watchdog of 1e308 ms never
        # fires, contacts="no" is truthy
        from .. import checks, limits

        if self.duration is not None:
            checks.at_most("duration (--duration)", self.duration, limits.DURATION_MAX_S, "s",
                           "DURATION_MAX_S")
        watchdog_ms = checks.number("watchdog (--watchdog-ms)", self.watchdog_s, "s") * 1e3
        checks.in_range("watchdog (--watchdog-ms)", watchdog_ms, *limits.LOOP_WATCHDOG_MS_RANGE, "ms",
                        "LOOP_WATCHDOG_MS_RANGE")
        checks.flag("sim_time", self.sim_time)
        checks.flag("log_ticks", self.log_ticks)
        checks.optional_flag("contacts", self.contacts)


class CommandSource(Protocol):
    """A live source of commands (module doc). `command` and `tick` run in the loop's thread,
    once a tick each: they must be quick."""

    quit_reason: str | None
    """set (from any thread) to end the drive at the next tick, code "quit", this reason"""

    def command(self, t: float, period: float) -> "Command": ...

    def tick(self, k: int, t: float, q: np.ndarray, state: Any, attitude: np.ndarray | None,
             body: "Body") -> None: ...


def drive(controller: "Controller", body: "Body",
          source: "CommandScript | tuple[Teleop, KeySource] | CommandSource",
          settings: DriveSettings, out: pathlib.Path,
          status: Callable[[str], None] | None = None,
          echo: Callable[[str], None] | None = None,
          progress: Callable[[int, int], None] | None = None) -> RunResult:
    """Drive `body` with `controller` from `source` (a script, or keyboard teleop) in real time
    or simulated time (`settings.sim_time`); writes the run folder `out` (module doc).
    `status(line)` draws the live status line; `progress(k, n_ticks)` is told how far a run of
    known length is, at the status line's rate."""
    from .script import CommandScript

    if settings.contacts and not hasattr(body, "feet"):
        raise HexaposeError("the contact signal (--contacts) needs the simulated robot (its feet's loads)")
    if settings.sim_time:
        if not hasattr(body, "feet"):
            raise HexaposeError("simulated time needs the simulated robot (not a real one)")
        if settings.duration is None and not isinstance(source, CommandScript):
            raise HexaposeError("simulated time needs --commands or --duration (the keyboard runs "
                                "on the wall clock)")
    with StopSignals() as signals:
        return _drive(controller, body, source, settings, out, status, echo, signals, progress)


def _drive(controller: "Controller", body: "Body", source: Any, settings: DriveSettings,
           out: pathlib.Path, status: Callable[[str], None] | None,
           echo: Callable[[str], None] | None, signals: StopSignals,
           progress: Callable[[int, int], None] | None = None) -> RunResult:
    from .sources import ControllerSource

    say = echo if echo is not None else (lambda _m: None)
    robot = controller.robot
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "robot.toml", robot.spec.text)
    events = EventLog(out / "events.jsonl")
    feed_contacts = settings.contacts if settings.contacts is not None else (
        hasattr(body, "feet") and controller.level and not getattr(body, "flat_ground", True))
    targets = ControllerSource(controller, source, body, out, settings.duration, settings.sim_time,
                               log_ticks=settings.log_ticks, contacts=feed_contacts)
    supervisor = make_supervisor(settings.supervise, settings.supervisor, robot, body, targets, say)
    events.write({"event": "start", "body": body.name, "rate_Hz": controller.rate,
                  "duration_s": targets.duration, "correction": controller.correction,
                  "source": targets.source_name, "settings": asdict(settings),
                  "limits": controller.limits,
                  "supervisor": supervisor_summary(supervisor)})
    end = run_loop(targets, body, events, signals, overrun_s=settings.watchdog_s,
                   sim_time=settings.sim_time, say=say, status=status,
                   status_every_s=settings.status_every_s, progress=progress, supervisor=supervisor)
    events.close()
    return _write_drive_summary(controller, body, targets, out, end, supervisor)


def make_supervisor(on: bool, settings: "SupervisorSettings | None", robot: Any, body: "Body",
                    source: TargetSource, say: Callable[[str], None]) -> "Supervisor | None":
    """The loop's supervisor for `body` playing `source` (None when switched off, which is said
    with `say`, as is what it guards): `settings`, or the robot file's."""
    from .supervisor import Supervisor, SupervisorSettings

    if not on:
        say("warning: the supervisor is off (--no-supervisor): nothing stops the robot when it falls, "
            "drops, stands on too few feet, makes no progress or cannot be levelled")
        return None
    supervisor = Supervisor(settings if settings is not None else SupervisorSettings.of(robot),
                            getattr(body, "unmeasured", {}), getattr(source, "uncommanded", {}))
    say(supervisor.line())
    return supervisor


def supervisor_summary(supervisor: "Supervisor | None") -> dict[str, Any]:
    """run.json's (and the start event's) `supervisor`."""
    from .supervisor import OFF

    return dict(OFF) if supervisor is None else supervisor.summary()


def _write_drive_summary(controller: "Controller", body: "Body", targets: Any, out: pathlib.Path,
                         end: LoopEnd, supervisor: "Supervisor | None" = None) -> RunResult:
    """The drive's run.json, then its report (`_write_report`), and its result."""

    stop, late, n_sent = end.stop, end.lateness, end.n_sent
    period = 1.0 / controller.rate
    t_stop = end.t_end - end.wall0
    state = controller.state
    p = state.pose.position
    teleop = targets.teleop
    summary: dict[str, Any] = {
        "code": stop.code,
        "reason": stop.reason,
        "on_stop": end.action,
        "robot": controller.robot.name,
        "body": body.name,
        "correction": controller.correction,
        "source": targets.source_name,
        "control_rate_Hz": controller.rate,
        "ticks": n_sent,
        "ticks_definition": "control steps whose joint targets were handed to the body",
        "clock": "simulated" if targets.sim_time else "wall",
        "controller_time_s": n_sent * period,
        "wall_time_s": t_stop,
        "step_rate_Hz": n_sent / t_stop if t_stop > 0 else None,
        "late_ticks": int(np.sum(late > period / 2)),
        "late_ticks_definition": "ticks sent more than half a period after their deadline",
        "jitter": jitter(late, period),
        "clamps": {n: c for n, c in targets.clamp_counts.items() if c},
        "supervisor": supervisor_summary(supervisor),
        "final": {"position_m": p.tolist(), "heading_rad": state.heading[2], "margin_m": state.margin},
        "levelling": _levelling_summary(controller, state),
        "body_summary": end.body_summary,
        "keys": ({"seen": teleop.keys_seen, "unknown": teleop.unknown_keys} if teleop is not None else None),
        "files": [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"],
    }
    write_json(out / "run.json", summary)  # first: the folder's core stands if the report fails
    if targets.recorder is not None:
        _write_report(out, targets.recorder, body, summary)
    result = RunResult(out=out, code=stop.code, reason=stop.reason, summary=summary)
    if end.pending is not None:
        raise end.pending
    return result


def _levelling_summary(controller: "Controller", state: Any) -> dict[str, Any] | None:
    """The levelling law's state at the end (None when it is off), degrees: the correction (body
    relative to H), the anchor (the contacts' plane relative to H) and the relative correction
    (the body to that ground, held within the bound), the bound itself and whether it is reached."""
    lv = state.levelling
    if not lv.enabled:
        return None
    deg = lambda v: [math.degrees(x) for x in v]  # noqa: E731
    bound = controller.levelling["max_correction"]
    return {"correction_deg": deg(lv.correction), "anchor_deg": deg(lv.anchor),
            "relative_deg": deg(lv.relative), "integral_deg": deg(lv.integral),
            "max_correction_deg": math.degrees(bound),
            "at_bound": any(abs(r) >= bound for r in lv.relative[:2])}


def _write_report(out: pathlib.Path, recorder: DriveRecorder, body: "Body", summary: dict[str, Any]) -> None:
    """The end of the drive: what the loop recorded becomes the run's Recording, and its
    report.md, metrics.json, log.npz, log.mcap and figures (`record.DriveRecorder.finish`);
    run.json then lists the files. A failure here is named in run.json, the logs stand."""
    from ..hardware.run import present_positions

    try:
        q_meas = None
        mapping, bus = getattr(body, "mapping", None), getattr(body, "bus", None)
        if getattr(body, "sim", None) is None and mapping is not None and bus is not None and recorder.ticks:
            # servo.csv's times are from the bus's start: each tick's on that clock
            q_meas = present_positions(out / "servo.csv", mapping, recorder.wall_times() - bus.t0)
        recorder.finish(out, summary, q_meas)
    except Exception as exc:  # noqa: BLE001 - the logs and run.json are the drive's record
        summary["report_error"] = f"{type(exc).__name__}: {exc}"
    summary["files"] = [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"]
    write_json(out / "run.json", summary)
