"""The job `hexapose drive`: the controller driven from a command source, on the one real-time
loop (`runtime.loop.run_loop`), into a run folder.

`drive` is `hexapose drive`: a `runtime.sources.ControllerSource` (the controller stepped on
the command in force) on the simulated or the real body (`runtime.bodies`), the loop, then the
drive's run.json and report (`runtime.record.DriveRecorder`). Its folder:

  commands.csv   the command of every tick: k, t_s (controller time), forward, sideways (m/s),
                 turn (rad/s), and the commanded posture when the tick changed it
  joints.csv     the joint targets of every tick: k, t_s, <leg>.<joint>_rad (the same to the
                 bit for two drives of one script)
  state.csv      k, t_s, wall-clock send time and lateness (s), the body in W (x, y, z m,
                 heading rad), velocity after the clamps, margin (m), clamps (names joined by +)
  attitude.csv   k, t_s, the measured attitude (heading, roll, pitch deg, paper convention);
                 with the simulated robot also its true position (x, y, z m)
  events.jsonl   start, stop and everything between; run.json: why it ended, the step rate
                 achieved, late ticks, send-time jitter, the stalls held through (`held_late`:
                 a tick over `HOLD_AFTER_S` late moves the later deadlines on, `run_loop`),
                 clamps counted by name, the body's summary; robot.toml: the robot file

A live `runtime.sources.CommandSource` (the page of `hexapose serve`) is the third kind of the
drive's command sources: asked for the command at each tick, told each tick's outcome (`tick`),
and it may end the drive (`quit_reason`). With `DriveSettings.log_ticks` False the per-tick files (commands,
joints, state, attitude, feet) and the drive's Recording are not kept (a server that runs for
hours records on demand instead); events.jsonl, run.json and robot.toml still are. With
`DriveSettings.report` False the per-tick files are kept but the drive's Recording and the
report made from it (report.md, metrics.json, log.npz, log.mcap, the figures) are not: a walk
measured from its logs (`drive.ramp.run_ramp`, the terrain table) takes about a third less
time, and every file it does write is the same to the byte.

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
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

from ..errors import HexaposeError
from ..hardware.log import EventLog, present_positions
from ..outputs import write_text
from ..report import write_json
from ..runtime.loop import HOLD_AFTER_S, LoopEnd, RunResult, jitter, make_supervisor, run_loop, supervisor_summary
from ..runtime.record import DRIVE_REPORT_FILES, DriveRecorder
from ..runtime.sources import CommandSource, ControllerSource
from ..runtime.stops import StopSignals
from .script import CommandScript

if TYPE_CHECKING:
    from ..controller import Controller
    from ..progress import Steps
    from ..runtime.bodies import Body
    from ..runtime.supervisor import Supervisor, SupervisorSettings
    from .keyboard import KeySource, Teleop

__all__ = ["DriveSettings", "DriveResult", "drive", "DRIVE_FILES"]

DRIVE_FILES = ("run.json", *DRIVE_REPORT_FILES, "commands.csv", "joints.csv", "state.csv", "attitude.csv",
               "feet.csv", "events.jsonl", "robot.toml", "servo.csv", "loads.csv", "imu.csv")

DriveResult = RunResult
"""The drive's name for `RunResult` (one type)."""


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
    report: bool = True
    """with `log_ticks`, keep the Recording and write the report from it (report.md,
    metrics.json, log.npz, log.mcap, figures); False: the per-tick files only (module doc)"""
    contacts: bool | None = None
    """feed the feet's contact signal (a foot's load above `CONTACT_N`) to the controller's
    step; None: on with the simulated body when the controller levels and the ground is not
    flat (on flat ground the signal costs heading: docs/controller.md, touchdown sensing)"""
    loads: bool = False
    """with the contact signal, feed the feet's normal loads (N) instead of the flags (the
    controller's hand-over by force: docs/controller.md, "Loads and hand-over by force")"""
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
        checks.flag("report", self.report)
        checks.optional_flag("contacts", self.contacts)
        checks.flag("loads", self.loads)
        if self.loads and self.contacts is False:
            raise HexaposeError("the feet's loads (--loads) are the contact signal in newtons: not with --no-contacts")


def drive(controller: "Controller", body: "Body",
          source: "CommandScript | tuple[Teleop, KeySource] | CommandSource",
          settings: DriveSettings, out: pathlib.Path,
          status: Callable[[str], None] | None = None,
          echo: Callable[[str], None] | None = None,
          progress: Callable[[int, int], None] | None = None,
          writing: "Steps | None" = None) -> RunResult:
    """Drive `body` with `controller` from `source` (a script, or keyboard teleop) in real time
    or simulated time (`settings.sim_time`); writes the run folder `out` (module doc).
    `status(line)` draws the live status line; `progress(k, n_ticks)` is told how far a run of
    known length is, at the status line's rate; `writing` each step of writing the folder's
    report, figures and logs after the loop (`progress.Steps`)."""
    if settings.loads and not hasattr(body, "feet"):
        # a real robot: its servos' Present Load (`HardwareBody.foot_loads`), where they report it
        problem = getattr(body, "loads_problem", "this body measures no load")
        if problem is not None:
            raise HexaposeError(f"the feet's loads (--loads) cannot be read on this robot: {problem}")
        body.wants_loads = True  # type: ignore[attr-defined]  # the startup checks the models
    if settings.contacts and not hasattr(body, "feet"):
        raise HexaposeError("the contact signal (--contacts) needs the simulated robot (its feet's loads)")
    if settings.sim_time:
        if not hasattr(body, "feet"):
            raise HexaposeError("simulated time needs the simulated robot (not a real one)")
        if settings.duration is None and not isinstance(source, CommandScript):
            raise HexaposeError("simulated time needs --commands or --duration (the keyboard runs "
                                "on the wall clock)")
    with StopSignals() as signals:
        return _drive(controller, body, source, settings, out, status, echo, signals, progress, writing)


def real_robot_loads_warning(body: Any = None) -> str:
    """Said at the start of a real robot's `drive --loads` and `serve --loads` (docs/hardware.md:
    why the estimate is not yet one to walk on), with how often this run reads each servo where
    the body says (`HardwareBody.link`): every tick, or the setting that would make it so."""
    read = ""
    link = getattr(body, "link", None)
    if link is not None:
        k, n = link.budget().status_per_tick, link.n_servos
        if k:
            every_ms = 1e3 * math.ceil(n / k) / link.rate_hz
            read = (f" Here each servo is read every {every_ms:g} ms ({k} of {n} a tick)"
                    + ("." if k >= n else f"; every tick takes the robot file's [calibration] return_delay_us = 0 "
                                          f"and --heartbeat-ms {1e3 / link.rate_hz:g}, at the baud the link's budget "
                                          "asks for."))
    return ("warning: --loads on a real robot feeds the controller each foot's load estimated from its servos' "
            "Present Load by a static model, never yet walked on a robot: in the simulation it walks flat ground "
            "and ramps to 10 deg as on the contact forces only with every servo read every tick at 200 Hz, the "
            "robot file's [servo] goal_profile = \"linear\" and [controller] contact_load_n = 3, and on the "
            "virtual robot not yet (docs/hardware.md, \"Every servo every tick\")." + read
            + " Hold the robot on a stand or close to the ground first. With the loads the controller also holds "
            "the IMU's heading while walking: a sensor whose heading drifts (no magnetometer) turns the walk with "
            "it, at most max_heading_hold_rate (0.01 rad/s); set max_heading_hold_rate_deg_s = 0 in the robot "
            "file's [controller] to turn the hold off (docs/controller.md, \"The heading held\")")


def _drive(controller: "Controller", body: "Body", source: Any, settings: DriveSettings,
           out: pathlib.Path, status: Callable[[str], None] | None,
           echo: Callable[[str], None] | None, signals: StopSignals,
           progress: Callable[[int, int], None] | None = None,
           writing: "Steps | None" = None) -> RunResult:
    say = echo if echo is not None else (lambda _m: None)
    robot = controller.robot
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "robot.toml", robot.spec.text)
    events = EventLog(out / "events.jsonl")
    feed_contacts = settings.contacts if settings.contacts is not None else (
        hasattr(body, "feet") and controller.level and not getattr(body, "flat_ground", True))
    targets = ControllerSource(controller, source, body, out, settings.duration, settings.sim_time,
                               log_ticks=settings.log_ticks, report=settings.report,
                               contacts=feed_contacts or settings.loads,
                               loads=settings.loads,
                               scripted=isinstance(source, CommandScript))
    if settings.loads and not hasattr(body, "feet"):
        say(real_robot_loads_warning(body))
    supervisor = make_supervisor(settings.supervise, settings.supervisor, robot, body, targets, say)
    logged = asdict(settings)
    if settings.report:
        del logged["report"]  # said only when off: a reported drive's events as before, to the byte
    events.write({"event": "start", "body": body.name, "rate_Hz": controller.rate,
                  "duration_s": targets.duration, "correction": controller.correction,
                  "source": targets.source_name, "settings": logged,
                  "limits": controller.limits,
                  "supervisor": supervisor_summary(supervisor)})
    end = run_loop(targets, body, events, signals, overrun_s=settings.watchdog_s,
                   sim_time=settings.sim_time, hold_after_s=HOLD_AFTER_S, say=say, status=status,
                   status_every_s=settings.status_every_s, progress=progress, supervisor=supervisor)
    events.close()
    return _write_drive_summary(controller, body, targets, out, end, supervisor, writing)


def _held_late(held: np.ndarray) -> dict[str, Any]:
    """run.json's `held_late`: the stalls the loop held the gait through (`run_loop`'s
    `hold_after_s`)."""
    return {"times": int(held.size), "total_s": float(held.sum()),
            "longest_ms": float(held.max() * 1e3) if held.size else 0.0,
            "definition": f"ticks sent more than {HOLD_AFTER_S * 1e3:g} ms late, after which every later "
                          "deadline was moved on by that lateness (the robot held its targets "
                          "through the stall instead of being sent its catch-up at once)"}


def _write_drive_summary(controller: "Controller", body: "Body", targets: Any, out: pathlib.Path,
                         end: LoopEnd, supervisor: "Supervisor | None" = None,
                         writing: "Steps | None" = None) -> RunResult:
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
        **({} if targets.sim_time else {"held_late": _held_late(end.held)}),
        "clamps": {n: c for n, c in targets.clamp_counts.items() if c},
        "supervisor": supervisor_summary(supervisor),
        "final": {"position_m": p.tolist(), "heading_rad": state.heading[2], "margin_m": state.margin},
        "levelling": _levelling_summary(controller, state),
        "body_summary": end.body_summary,
        "keys": ({"seen": teleop.keys_seen, "unknown": teleop.unknown_keys} if teleop is not None else None),
        "files": [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"],
    }
    if getattr(targets, "refusals", None):
        # only when the controller refused a step (every other run.json as before)
        summary["step_refused"] = targets.refusals
    if getattr(state, "weighing", False) and state.loads_rejected:
        # only when a foot's load reading was refused (NaN, a pull, too large): each held the
        # foot's last load, and nothing was decided on it (docs/controller.md, "Pressing on late
        # readings")
        summary["loads_refused"] = {"count": int(state.loads_rejected),
                                    "definition": "foot load readings the controller refused and acted on none of"}
    write_json(out / "run.json", summary)  # first: the folder's core stands if the report fails
    if targets.recorder is not None:
        _write_report(out, targets.recorder, body, summary, writing)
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


def _write_report(out: pathlib.Path, recorder: DriveRecorder, body: "Body", summary: dict[str, Any],
                  writing: "Steps | None" = None) -> None:
    """The end of the drive: what the loop recorded becomes the run's Recording, and its
    report.md, metrics.json, log.npz, log.mcap and figures (`record.DriveRecorder.finish`);
    run.json then lists the files. A failure here is named in run.json, the logs stand."""
    try:
        q_meas = None
        mapping, bus = getattr(body, "mapping", None), getattr(body, "bus", None)
        if getattr(body, "sim", None) is None and mapping is not None and bus is not None and recorder.ticks:
            # servo.csv's times are from the bus's start: each tick's on that clock
            q_meas = present_positions(out / "servo.csv", mapping, recorder.wall_times() - bus.t0)
        recorder.finish(out, summary, q_meas, steps=writing)
    except Exception as exc:  # noqa: BLE001 - the logs and run.json are the drive's record
        summary["report_error"] = f"{type(exc).__name__}: {exc}"
    summary["files"] = [f for f in DRIVE_FILES if (out / f).exists() or f == "run.json"]
    write_json(out / "run.json", summary)
