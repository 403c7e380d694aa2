"""The drive loop: the controller stepped in real time, one tick per control period.

Tick k is due at t0 + k / rate (absolute deadlines: a late tick never shifts the later ones, and
the controller's clock is k / rate whatever the wall clock did, so a script repeats exactly). At
each tick: the command in force at k / rate (the script's, or the keys read since the last
tick), one `Controller.step` (with the measured attitude when the controller levels), the joint
targets sent to the body, the body brought up to the wall clock and checked (its watchdogs),
the tick logged, the status line drawn. A tick later than `watchdog_s` stops the drive before its send
(`overrun`): the targets would no longer be the controller's. Ctrl-C and SIGTERM stop it at
the next tick (`hardware.run`'s stop signals: the handler only sets a flag). Whatever the way
it ends, the body is stopped (`Body.stop`: hold, or torque off), and the run folder is written:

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
  report.md, metrics.json, log.npz, attitude.png, joints.png, feet.png: at the end, the
                 drive's `Recording` (kind "drive", `record.DriveRecorder`: every tick's commands,
                 measurements, and the simulated body's truth and contacts) through the one
                 report path (`hexapose.report`, `hexapose.figures`)

With `DriveSettings.sim_time` (`hexapose drive --sim-time`, the simulated robot only) the
clock is the controller's own instead of the wall clock: no tick waits or is late, and after
each tick's send the body is advanced by exactly one control period, so a closed-loop run
(levelling on the simulated attitude) repeats to the bit and runs as fast as the machine can.
With a simulated body the loop also writes feet.csv: k, t_s, each foot's load along the ground's
normal (N) and its contact point's x (m, empty off the ground) after the tick's physics, and
whether the controller has it in stance.

This loop is written to be `hardware.run`'s too: it uses run's deadline sleep, stop signals and
jitter summary, and a `Body` is what run's bus and sensor reader become (`bodies.HardwareBody`
already is them); moving run's streaming of a planned trajectory onto it is a later step.
"""

from __future__ import annotations

import math
import pathlib
import time
import traceback
from dataclasses import asdict, dataclass, field
from typing import Any, Callable

import numpy as np

from ..controller import CLAMP_NAMES, Controller
from ..errors import HexaposeError
from ..hardware import run as _run
from ..hardware.log import CsvLog, EventLog
from ..pose import Pose
from ..report import write_json
from .bodies import Body
from .keyboard import KeySource, Teleop
from .record import DRIVE_REPORT_FILES, DriveRecorder
from .script import CommandScript

__all__ = ["DriveSettings", "DriveResult", "drive", "STOP_CODES", "DRIVE_FILES"]

STOP_CODES = ("completed", "quit", "interrupted", "overrun", "servo_silent", "sensor_silent",
              "servo_error", "servo_link_error", "sensor_link_error", "servo_missing",
              "not_at_start", "failed")
DRIVE_FILES = ("run.json", *DRIVE_REPORT_FILES, "commands.csv", "joints.csv", "state.csv", "attitude.csv",
               "feet.csv", "events.jsonl", "robot.toml", "servo.csv", "imu.csv")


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

    def __post_init__(self) -> None:
        if self.duration is not None and not (math.isfinite(self.duration) and self.duration > 0):
            raise HexaposeError(f"duration must be > 0 s, got {self.duration!r}")
        if not (math.isfinite(self.watchdog_s) and self.watchdog_s > 0):
            raise HexaposeError(f"watchdog must be > 0 s, got {self.watchdog_s!r}")


@dataclass(eq=False)
class DriveResult:
    out: pathlib.Path
    code: str
    reason: str
    summary: dict[str, Any] = field(default_factory=dict)


def _status_line(t: float, state: Any, clamped: list[str]) -> str:
    v = state.velocity
    p = state.pose.position
    h = state.heading[2]
    return (f"t {t:6.2f} s | v {v[0]:+.3f} {v[1]:+.3f} m/s {math.degrees(v[2]):+5.1f} deg/s | "
            f"body {p[0]:+.3f} {p[1]:+.3f} {p[2]:.3f} m {math.degrees(h):+6.1f} deg | "
            f"margin {state.margin * 1e3:5.1f} mm | {'+'.join(clamped) if clamped else 'ok'}")


def drive(controller: Controller, body: Body, source: "CommandScript | tuple[Teleop, KeySource]",
          settings: DriveSettings, out: pathlib.Path,
          status: Callable[[str], None] | None = None,
          echo: Callable[[str], None] | None = None,
          progress: Callable[[int, int], None] | None = None) -> DriveResult:
    """Drive `body` with `controller` from `source` (a script, or keyboard teleop) in real time
    or simulated time (`settings.sim_time`); writes the run folder `out` (module doc).
    `status(line)` draws the live status line; `progress(k, n_ticks)` is told how far a run of
    known length is, at the status line's rate."""
    if settings.sim_time:
        if not hasattr(body, "feet"):
            raise HexaposeError("simulated time needs the simulated robot (not a real one)")
        if settings.duration is None and not isinstance(source, CommandScript):
            raise HexaposeError("simulated time needs --commands or --duration (the keyboard runs "
                                "on the wall clock)")
    with _run._StopSignals() as signals:
        return _drive(controller, body, source, settings, out, status, echo, signals, progress)


def _drive(controller: Controller, body: Body, source: Any, settings: DriveSettings,
           out: pathlib.Path, status: Callable[[str], None] | None,
           echo: Callable[[str], None] | None, signals: Any,
           progress: Callable[[int, int], None] | None = None) -> DriveResult:
    say = echo if echo is not None else (lambda _m: None)
    robot = controller.robot
    rate = controller.rate
    period = 1.0 / rate
    sim_time = settings.sim_time
    wall = time.perf_counter
    # the loop's clock: the wall clock, or (sim_time) the controller's, which the loop sets
    virtual = [0.0]
    clock: Callable[[], float] = (lambda: virtual[0]) if sim_time else wall
    script = source if isinstance(source, CommandScript) else None
    teleop, keys = (None, None) if script is not None else source
    duration = settings.duration
    if duration is None and script is not None:
        duration = script.end + 1.0
    n_ticks = None if duration is None else int(math.floor(duration * rate + 1e-9))
    out.mkdir(parents=True, exist_ok=True)
    (out / "robot.toml").write_text(robot.spec.text, encoding="utf-8")
    joints = [f"{n}_rad" for n in robot.joint_names]
    events = EventLog(out / "events.jsonl")
    commands_log = CsvLog(out / "commands.csv", ["k", "t_s", "forward_m_s", "sideways_m_s", "turn_rad_s",
                                                 "x_m", "y_m", "height_m", "roll_rad", "pitch_rad",
                                                 "yaw_rad", "gait"])
    joints_log = CsvLog(out / "joints.csv", ["k", "t_s", *joints])
    state_log = CsvLog(out / "state.csv", ["k", "t_s", "t_sent_s", "late_s", "x_m", "y_m", "z_m",
                                           "heading_rad", "forward_m_s", "sideways_m_s", "turn_rad_s",
                                           "margin_m", "clamped"])
    has_position = hasattr(body, "position")
    has_feet = hasattr(body, "feet")
    legs = robot.leg_names
    feet_log = CsvLog(out / "feet.csv", ["k", "t_s", *(f"{n}.load_N" for n in legs),
                                         *(f"{n}.contact_x_m" for n in legs),
                                         *(f"{n}.stance" for n in legs)]) if has_feet else None
    attitude_log = CsvLog(out / "attitude.csv", ["k", "t_s", "heading_deg", "roll_deg", "pitch_deg",
                                                 *(("x_m", "y_m", "z_m") if has_position else ())])
    recorder = DriveRecorder(controller, body)
    events.write({"event": "start", "body": body.name, "rate_Hz": rate, "duration_s": duration,
                  "correction": controller.correction, "source": "script" if script else "keyboard",
                  "settings": asdict(settings), "limits": controller.limits})
    late = np.zeros(0)
    lateness: list[float] = []
    clamp_counts = {name: 0 for name in CLAMP_NAMES}
    k = 0
    n_sent = 0  # ticks whose targets were handed to the body
    t0 = clock()
    wall0 = wall()
    stop: _run._Stop | None = None
    pending: BaseException | None = None
    action = "none"
    last_command = None
    try:
        body.start(controller.state.joints, events, clock())
        signals.check()
        t0 = clock() + (0.0 if sim_time else period)
        wall0 = wall()
        events.write({"event": "driving", "wall_time": time.time()})
        say(f"driving the {body.name} robot at {rate:g} Hz"
            + (f" for {duration:g} s" if duration is not None else "")
            + (" in simulated time" if sim_time else "")
            + ("" if script else ": w/s a/d q/e move, r/f height, arrows or i/k/j/l tilt, u/o yaw, "
               "space stops, x quits"))
        next_status = 0.0
        while True:
            if n_ticks is not None and k >= n_ticks:
                stop = _run._Stop("completed", "completed")
                break
            deadline = t0 + k * period
            if sim_time:
                virtual[0] = deadline
            else:
                _run._sleep_until(deadline)
            signals.check()
            t = k * period
            if script is not None:
                command = script.at(t)
            else:
                for key in keys.keys():
                    teleop.press(key, t)
                if teleop.quit:
                    stop = _run._Stop("quit", "quit (x)")
                    break
                command = teleop.command(t, period)
            attitude = body.attitude()
            q = controller.step(command, attitude if controller.level else None)
            sent = clock()
            if sent - deadline > settings.watchdog_s:
                # checked before the send: a target this late is not the controller's any more
                raise _run._Stop("overrun", f"tick {k} at t = {t:.3f} s was {(sent - deadline) * 1e3:.0f} ms "
                                            f"late (> watchdog {settings.watchdog_s * 1e3:.0f} ms): the "
                                            f"machine cannot keep {rate:g} Hz; try a lower --rate")
            body.send(q, k)
            n_sent = k + 1
            lateness.append(sent - deadline)
            state = controller.state
            clamped = state.clamped
            for name in clamped:
                clamp_counts[name] += 1
            if command is not last_command:
                v = command.velocity
                posture = command.posture
                commands_log.row([k, t, *v, *(posture if posture is not None else ("",) * 6),
                                  command.gait or ""])
                last_command = command
            joints_log.row([k, t, *q.reshape(-1).tolist()])
            p = state.pose.position
            vel = state.velocity
            state_log.row([k, t, sent - t0, sent - deadline, float(p[0]), float(p[1]), float(p[2]),
                           state.heading[2], *vel, state.margin, "+".join(clamped)])
            if attitude is not None:
                e = np.degrees(Pose(np.zeros(3), attitude).euler("paper"))
                extra = body.position().tolist() if has_position else []  # type: ignore[attr-defined]
                attitude_log.row([k, t, float(e[0]), float(e[1]), float(e[2]), *extra])
            recorder.tick(k, q, command, attitude, state)
            if sim_time:
                virtual[0] = deadline + period  # the body runs one control period on this target
            body.advance(clock())
            if feet_log is not None:
                load, contact_x = body.feet()  # type: ignore[attr-defined]
                feet_log.row([k, t, *load.tolist(), *("" if math.isnan(x) else x for x in contact_x),
                              *(int(b) for b in state.in_stance)])
            if t >= next_status:
                if status is not None:
                    status(_status_line(t, state, clamped))
                if progress is not None and n_ticks is not None:
                    progress(k, n_ticks)
                next_status = t + settings.status_every_s
            k += 1
    except _run._Stop as s:
        stop = s
    except KeyboardInterrupt:
        stop = _run._Stop("interrupted", "interrupted (Ctrl-C)")
    except Exception as exc:  # noqa: BLE001 - a bug must still stop the robot and keep the log
        stop = _run._Stop("failed", f"software error: {type(exc).__name__}: {exc}")
        events.write({"event": "traceback", "text": traceback.format_exc()})
    except BaseException as exc:  # SystemExit and the like: the folder first, then re-raised
        stop = _run._Stop("failed", f"stopped by {type(exc).__name__}")
        pending = exc
    finally:
        t_stop = wall() - wall0
        if progress is not None and n_ticks is not None:
            progress(n_sent - 1, n_ticks)  # where it ended
        if stop is None:  # pragma: no cover
            stop = _run._Stop("failed", "stopped by an exception the drive could not handle")
        try:
            action = body.stop(stop.code)
        except Exception as exc:  # noqa: BLE001
            action = f"stop failed: {exc}"
        events.write({"event": "stop", "code": stop.code, "reason": stop.reason, "t_s": t_stop,
                      "ticks": n_sent, "on_stop": action})
        body_summary: dict[str, Any] = {}
        try:
            body_summary = body.summary()
        except Exception as exc:  # noqa: BLE001 - the folder stands without it
            body_summary = {"error": str(exc)}
        body.close()
        for f in (commands_log, joints_log, state_log, attitude_log, feet_log, events):
            if f is not None:
                f.close()
    late = np.asarray(lateness)
    state = controller.state
    p = state.pose.position
    summary: dict[str, Any] = {
        "code": stop.code,
        "reason": stop.reason,
        "on_stop": action,
        "robot": robot.name,
        "body": body.name,
        "correction": controller.correction,
        "source": "script" if script is not None else "keyboard",
        "control_rate_Hz": rate,
        "ticks": n_sent,
        "ticks_definition": "control steps whose joint targets were handed to the body",
        "clock": "simulated" if sim_time else "wall",
        "controller_time_s": n_sent * period,
        "wall_time_s": t_stop,
        "step_rate_Hz": n_sent / t_stop if t_stop > 0 else None,
        "late_ticks": int(np.sum(late > period / 2)),
        "late_ticks_definition": "ticks sent more than half a period after their deadline",
        "jitter": _run._jitter(late, period),
        "clamps": {n: c for n, c in clamp_counts.items() if c},
        "final": {"position_m": p.tolist(), "heading_rad": state.heading[2], "margin_m": state.margin},
        "body_summary": body_summary,
        "keys": ({"seen": teleop.keys_seen, "unknown": teleop.unknown_keys} if teleop is not None else None),
        "files": [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"],
    }
    write_json(out / "run.json", summary)  # first: the folder's core stands if the report fails
    _write_report(out, recorder, body, summary)
    say(f"stopped: {stop.reason}")
    result = DriveResult(out=out, code=stop.code, reason=stop.reason, summary=summary)
    if pending is not None:
        raise pending
    return result


def _write_report(out: pathlib.Path, recorder: DriveRecorder, body: Body, summary: dict[str, Any]) -> None:
    """The end of the drive: what the loop recorded becomes the run's Recording, and its
    report.md, metrics.json, log.npz and figures (`record.DriveRecorder.finish`); run.json then
    lists the files. A failure here is named in run.json, the logs stand."""
    try:
        q_meas = None
        mapping, bus = getattr(body, "mapping", None), getattr(body, "bus", None)
        if getattr(body, "sim", None) is None and mapping is not None and bus is not None and recorder.ticks:
            # servo.csv's times are from the bus's start: each tick's on that clock
            q_meas = _run.present_positions(out / "servo.csv", mapping, recorder.wall_times() - bus.t0)
        recorder.finish(out, summary, q_meas)
    except Exception as exc:  # noqa: BLE001 - the logs and run.json are the drive's record
        summary["report_error"] = f"{type(exc).__name__}: {exc}"
    summary["files"] = [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"]
    write_json(out / "run.json", summary)
