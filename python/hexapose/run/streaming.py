"""`hexapose run`, 2: the plan played on the one real-time loop.

`stream` opens nothing itself: a `runtime.sources.TrajectorySource` (settle, the plan's
samples, hold) is played by `runtime.loop.run_loop` on a `runtime.hardware_body.HardwareBody` (the
ports, the protocol's startup, the watchdogs), under the loop's supervisor, then the run folder
is written (`report.finish`). `run` is `prepare` then `stream`.
"""

from __future__ import annotations

import pathlib
import time
from dataclasses import asdict
from typing import TYPE_CHECKING, Callable

import numpy as np

from ..hardware.log import EventLog
from ..hardware.settings import RunSettings, link_for
from ..outputs import write_text
from ..progress import Steps
from ..recording import run_start_unix_ns
from ..robot import Robot
from ..runtime.hardware_body import HardwareBody
from ..runtime.loop import RunResult, make_supervisor, run_loop, supervisor_summary
from ..runtime.sources import TrajectorySource
# the run's stops and signals are the loop's own (one type each, as `RunResult`)
from ..runtime.stops import Stop as _Stop, StopSignals as _StopSignals  # noqa: F401
from ..scenario import Scenario
from ..trajectory import Trajectory
from .live_plot import LivePlot, display_available
from .preparation import Prepared, prepare
from .report import finish

if TYPE_CHECKING:
    from ..walk import WalkPlan

__all__ = ["stream", "run", "STOP_CODES", "RunResult"]

STOP_CODES = ("completed", "servo_silent", "sensor_silent", "servo_error", "interrupted",
              "servo_link_error", "sensor_link_error", "servo_missing", "not_at_start", "failed",
              "fell")
"""Every way a run ends; `fell` is the supervisor's (the plan's attitude against the sensor's;
its other rules need what a planned run does not command or a real robot does not measure)."""


def stream(prepared: Prepared, settings: RunSettings, out: pathlib.Path,
           on_step: Callable[[int], None] | None = None,
           echo: Callable[[str], None] | None = None, supervise: bool = True,
           steps: Steps | None = None) -> RunResult:
    """Open the ports and play `prepared`; writes the run folder `out`. `on_step(k)` is
    called after command k is sent (tests use it to interrupt). `echo` prints progress
    lines (the CLI passes print). `supervise`: the loop's supervisor (`fell` against the
    plan's attitude; False: `--no-supervisor`, with a warning). `steps`: told each step of
    writing the folder after the loop (`report.finish`)."""
    with _StopSignals() as signals:
        return _stream(prepared, settings, out, on_step, echo, signals, supervise, steps)


def _stream(prepared: Prepared, settings: RunSettings, out: pathlib.Path,
            on_step: Callable[[int], None] | None, echo: Callable[[str], None] | None,
            signals: _StopSignals, supervise: bool = True, steps: Steps | None = None) -> RunResult:
    """The plan played on the drive's loop: a `TrajectorySource` (settle, the plan's samples,
    hold) sent to a `HardwareBody` (the ports, the startup, the watchdogs), then the end."""
    say = echo if echo is not None else (lambda _msg: None)
    robot, scenario, traj = prepared.robot, prepared.scenario, prepared.trajectory
    motion = scenario.motion
    rate = motion.control_rate
    n_settle = int(round(motion.settle * rate))
    n_hold = int(round(motion.hold * rate))
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "robot.toml", robot.spec.text)
    write_text(out / "scenario.toml", scenario.text)
    plan_euler = traj.euler("paper")
    _write_plan(out / "plan.csv", robot, traj, plan_euler, prepared.q)
    events = EventLog(out / "events.jsonl")
    source = TrajectorySource(traj.times, prepared.q, prepared.commands.device, rate, n_settle, n_hold,
                              out, robot.joint_names, on_step, rotations=traj.rotations)
    tick = link_for(settings, rate, prepared.mapping).budget()
    events.write({"event": "start", "settings": asdict(settings),
                  "calibration_is_default": prepared.calibration_is_default,
                  "calibration_is_example": prepared.calibration_is_example,
                  "commands_planned": len(traj), "rate_Hz": rate,
                  "link_load": tick.load, "status_requests_per_tick": tick.status_per_tick})
    live: LivePlot | None = None
    if settings.live:
        if display_available():
            live = LivePlot(traj)
            say("live plot: opened")
        else:
            say("live plot skipped: no display (DISPLAY is not set)")
            events.write({"event": "live_plot_skipped", "why": "no display"})
    body = HardwareBody(robot, settings, rate, out, heading0=float(plan_euler[0, 0]),
                        live_queue=live.queue if live is not None else None,
                        planned=prepared.commands)
    supervisor = make_supervisor(supervise, None, robot, body, source, say)
    events.write({"event": "supervisor_settings", "supervisor": supervisor_summary(supervisor)})
    try:
        # no overrun stop: the plan was checked whole, a late command is still the plan's
        end = run_loop(source, body, events, signals, overrun_s=None, say=say, supervisor=supervisor)
    finally:
        if live is not None:
            live.close()
        events.close()
    # the wall clock at the loop's origin t0 (perf_counter's): the log's time base
    start = run_start_unix_ns(time.perf_counter() - end.t0)
    result = finish(prepared, settings, out, events, end.stop, end.action, end.t_end - end.t0,
                     end.n_sent, source.sent_error, body.reader, body.bus, n_hold,
                     supervisor_summary(supervisor), start, steps)
    if end.pending is not None:
        raise end.pending
    return result


def _write_plan(path: pathlib.Path, robot: Robot, traj: Trajectory, plan_euler: np.ndarray,
                q: np.ndarray) -> None:
    cols = ["t_s", "plan.heading_deg", "plan.roll_deg", "plan.pitch_deg", "plan.x_m", "plan.y_m",
            "plan.z_m", *(f"{n}_rad" for n in robot.joint_names)]
    table = np.hstack([traj.times[:, None], np.degrees(plan_euler), traj.positions,
                       q.reshape(len(traj), -1)])
    np.savetxt(path, table, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")


def run(robot: Robot, scenario: Scenario, settings: RunSettings, out: pathlib.Path,
        on_step: Callable[[int], None] | None = None,
        echo: Callable[[str], None] | None = None, walk: "WalkPlan | None" = None) -> RunResult:
    """`prepare` then `stream`."""
    return stream(prepare(robot, scenario, settings, walk=walk), settings, out, on_step, echo)
