"""The one real-time loop: joint targets from a source sent to a body, one tick per control period.

Both `hexapose drive` (the controller fed commands) and `hexapose run` (a planned trajectory
played sample by sample, `run`) run here: `run_loop(source, body, ...)`. Tick k is due
at t0 + source.time_of(k) (absolute deadlines: the jitter of a sleep never shifts the later
ones; only a stall does, in the drive, below; the drive's tick k is at k / rate, so the
controller's clock is k / rate whatever the wall clock did and a script repeats exactly; the
run's are the plan's own times, after `settle` s of ticks with no target). At each tick: the source's targets (`TargetSource.at`: the controller stepped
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
its lateness is in the jitter. With `hold_after_s` (the drive: `HOLD_AFTER_S`), a tick sent
later than that moves every later deadline on by its lateness instead: the ticks after a stall
of the machine come one period apart, not back to back. Caught up, the controller's clock
(k / rate) would play the stall's length of gait in one instant, and the servos would be sent a
swing's landing and the next lift-off at once (a 150 ms stall every half second stopped the
simulated tripod `unloaded` within a second; 100 ms ones it walked through); held, the robot
stands on its last targets through the stall and walks on from there. Lateness below it (a
sleep's or a busy moment's) is caught up as before, so the controller keeps the wall clock's
pace. The time held is `LoopEnd.held`.
Ctrl-C and SIGTERM stop it at the next tick (`stops.StopSignals`: the handler only sets a flag, so a
write or a log row is never cut in half). Whatever the way it ends, the body is stopped
(`Body.stop`: hold, or torque off), the stop event ends events.jsonl, and the caller writes the
rest of its folder from the `LoopEnd`.

The names every part of a run needs (`Stop`, the stop codes, the signals) are in `stops`,
below this module; the drive's job (`hexapose drive`, its settings and its run folder) is
`drive.job`, above it.
"""

from __future__ import annotations

import math
import pathlib
import time
import traceback
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Protocol

import numpy as np

from ..hardware.log import EventLog
from .stops import Stop, StopSignals
from .supervisor import OFF, Supervisor, SupervisorSettings

if TYPE_CHECKING:
    from .bodies import Body
    from .supervisor import Commanded

__all__ = ["HOLD_AFTER_S", "RunResult", "run_loop", "LoopEnd", "Tick", "TargetSource", "sleep_until", "jitter",
           "make_supervisor", "supervisor_summary"]


# --- timing ------------------------------------------------------------------------------------

HOLD_AFTER_S = 0.05
"""s: a drive's tick sent later than this holds the gait (module doc): a stall, ten ticks at
200 Hz, a tenth of the tripod's swing; the 150 ms stalls that stopped the walk are three times
it, and the jitter of a busy page (a few ms) is far below it."""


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
    held: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """s, each time the later deadlines were moved on by a late tick (`hold_after_s`)"""


def run_loop(source: TargetSource, body: "Body", events: EventLog, signals: StopSignals, *,
             overrun_s: float | None, sim_time: bool = False, hold_after_s: float | None = None,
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
    held: list[float] = []  # s the deadlines were moved on, each time (hold_after_s)
    k = 0
    n_sent = 0
    t0 = clock() + lead  # provisional until the body has started
    wall0 = wall()
    stop: Stop | None = None
    pending: BaseException | None = None
    begin = getattr(body, "begin", None)  # a body that logs on the clock's origin is told it
    try:
        body.start(source.q0, events, t0)
        # what a real robot measures is known once its servos answered (their models' loads)
        if supervisor is not None and supervisor.remeasure(getattr(body, "unmeasured", {})):
            events.write({"event": "supervisor_inputs", "guarded": list(supervisor.guarded),
                          "not_checked": supervisor.not_checked})
            say(supervisor.line())
        signals.check()
        t0 = clock() + lead
        wall0 = wall()
        if begin is not None:
            begin(t0)
        events.write({"event": source.begin_event, "t_s": clock() - t0, "wall_time": time.time()})
        say(source.begin_line())
        next_status = -math.inf
        sum_held = 0.0
        while True:
            if n_ticks is not None and k >= n_ticks:
                stop = Stop("completed", "completed")
                break
            t = source.time_of(k)
            deadline = t0 + sum_held + t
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
                if hold_after_s is not None and sent - deadline > hold_after_s:
                    held.append(sent - deadline)  # the later ticks are due from this one on
                    sum_held += sent - deadline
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
        t_end, t_end_clock = wall(), clock()
        if progress is not None and n_ticks is not None:
            progress(n_sent - 1, n_ticks)  # where it ended
        if stop is None:  # pragma: no cover - every exception is taken above
            stop = Stop("failed", "stopped by an exception the loop could not handle")
        try:
            action = body.stop(stop.code)
        except Exception as exc:  # noqa: BLE001
            action = f"stop failed: {exc}"
        # on the loop's clock, as the begin event's t_s (in simulated time the wall clock's
        # t_end less the virtual t0 was no time at all: the machine's uptime)
        events.write({"event": "stop", "code": stop.code, "reason": stop.reason,
                      "t_s": t_end_clock - t0, source.counted: n_sent, "on_stop": action})
        body_summary: dict[str, Any] = {}
        try:
            body_summary = body.summary()
        except Exception as exc:  # noqa: BLE001 - the folder stands without it
            body_summary = {"error": str(exc)}
        body.close()
        source.close()
    say(f"stopped: {stop.reason}")
    return LoopEnd(stop=stop, action=action, n_sent=n_sent, lateness=np.asarray(lateness), t0=t0,
                   wall0=wall0, t_end=t_end, body_summary=body_summary, pending=pending,
                   held=np.asarray(held))


# --- the loop's supervisor ---------------------------------------------------------------------


def make_supervisor(on: bool, settings: "SupervisorSettings | None", robot: Any, body: "Body",
                    source: TargetSource, say: Callable[[str], None]) -> "Supervisor | None":
    """The loop's supervisor for `body` playing `source` (None when switched off, which is said
    with `say`, as is what it guards): `settings`, or the robot file's."""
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
    return dict(OFF) if supervisor is None else supervisor.summary()
