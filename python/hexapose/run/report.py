"""`hexapose run`, 3: the end, whatever the way the run ended.

`run.json` (why it ended, counters, send-time jitter), the run's `Recording` (kind
"hardware": the plan, the joint commands sent, the measured attitude, and the joints the
servos reported, `hardware.log.present_positions`) read by the shared metrics
(`hexapose.metrics`: the attitude against the plan, the joint tracking), and through the one
report path (`hexapose.report`, `hexapose.figures`) `report.md`, `metrics.json`, `log.npz`,
`attitude.png` (the experiment's Figure 6) and `joints.png`. Measured attitude at the control
instants: the last sample received at or before each instant
(`hardware.sensor.measured_at_instants`).
"""

from __future__ import annotations

import dataclasses

import math
import pathlib
from typing import Any, Callable

import numpy as np

from ..hardware.log import present_positions
from ..hardware.sensor import SensorReader, measured_at_instants
from ..hardware.session import ServoSession
from ..hardware.settings import RunSettings, link_for
from ..metrics import attitude_block, joint_tracking_block
from ..progress import Steps, step_teller
from ..recording import Recording
from ..report import (Figure, attitude_section, figures_section, report_md, run_warnings, table, write_json,
                      write_run_folder)
from ..robot import Robot
from ..runtime.loop import RunResult, jitter
from ..runtime.stops import Stop
from ..runtime.supervisor import report_words
from .preparation import Prepared

__all__ = ["finish", "RUN_FILES"]

RUN_FILES = ("run.json", "report.md", "metrics.json", "log.npz", "attitude.png", "joints.png", "commands.csv",
             "imu.csv", "servo.csv", "events.jsonl", "plan.csv", "robot.toml", "scenario.toml", "log.mcap")


def finish(prepared: Prepared, settings: RunSettings, out: pathlib.Path, log: Any,
            stop: Stop, action: str, t_stop: float, k_sent: int, sent_error: np.ndarray,
            reader: SensorReader | None, bus: ServoSession | None, n_hold: int,
            supervisor: dict[str, Any] | None = None, start_unix_ns: int | None = None,
            steps: Steps | None = None) -> RunResult:
    """The run folder after the loop: run.json, report.md, the figures and the logs, each step
    told to `steps` as it begins (`progress.StepsLine` draws them on a terminal)."""
    tick = link_for(settings, prepared.scenario.motion.control_rate, prepared.mapping).budget()
    k_status, link_load = tick.status_per_tick, tick.load
    robot, scenario, traj = prepared.robot, prepared.scenario, prepared.trajectory
    period = 1.0 / scenario.motion.control_rate
    N = len(traj)
    plan_euler = traj.euler("paper")
    times = np.concatenate([traj.times, traj.times[-1] + period * np.arange(1, n_hold + 1)])
    plan_all = np.concatenate([plan_euler, np.repeat(plan_euler[-1:], n_hold, axis=0)])
    attitude: dict[str, Any] | None = None
    mlog: Recording | None = None
    if reader is not None and reader.times:
        t_s = np.asarray(reader.times)
        e_s = np.asarray(reader.euler)
        measured = measured_at_instants(times, t_s, e_s)
        keep = np.isfinite(measured).all(axis=1) & (times <= t_stop)
        if keep.sum() >= 2:
            # the attitude metrics read the instants with a sensor sample
            mlog = Recording(kind="hardware", correction=settings.correction, times=times[keep],
                             n_motion=int(np.sum(keep[:N])), plan_euler=plan_all[keep],
                             euler=measured[keep])
            attitude = attitude_block(mlog, relative=False)
            attitude["relative_to_settled_start"] = attitude_block(mlog, relative=True)
            attitude["instants"] = int(keep.sum())
            attitude["final_measured_deg"] = np.degrees(mlog.euler[-1]).tolist()
            attitude["goal_deg"] = np.degrees(plan_euler[-1]).tolist()
    rec = _recording(prepared, settings, out, times, plan_all, n_hold, k_sent, t_stop, reader)
    if rec is not None:
        rec = dataclasses.replace(rec, start_unix_ns=start_unix_ns)
    tracking = joint_tracking_block(rec, robot) if rec is not None and rec.q_meas is not None else None

    errors = sent_error[np.isfinite(sent_error)]
    summary: dict[str, Any] = {
        "code": stop.code,
        "reason": stop.reason,
        "t_stop_s": t_stop,
        "on_stop": action,
        "commands_planned": N,
        "commands_sent": k_sent,
        "samples_received": len(reader.times) if reader is not None else 0,
        "robot": robot.name,
        "scenario": scenario.name,
        "correction": settings.correction,
        "servo": {"protocol": settings.servo, "port": settings.servo_port,
                  "baud": settings.baud_rate,
                  "calibration_is_default": prepared.calibration_is_default,
                  "calibration_is_example": prepared.calibration_is_example},
        "sensor": ({"type": settings.imu, "port": settings.imu_port, "baud": settings.imu_baud,
                    "tare": settings.tare} if settings.imu_port else None),
        "control_rate_Hz": scenario.motion.control_rate,
        "watchdog_s": settings.watchdog_s,
        "heartbeat_s": settings.heartbeat_period if bus is not None and bus.has_replies else None,
        "status_requests_per_tick": k_status,
        "link_load": link_load,
        "jitter": jitter(errors, period),
        "counters": {
            "servo": ({**bus.counters, **bus.parser_counters(),
                       "bytes_written": bus.link.bytes_written} if bus is not None else {}),
            "sensor": reader.counters() if reader is not None else {},
        },
        "attitude": attitude,
        "joint_tracking": tracking,
        "supervisor": supervisor,
        "figure": None,
        "figures": {},
        "files": [],
    }
    metrics: dict[str, Any] = {
        "schema": 1, "run": {"code": stop.code, "scenario": scenario.name, "robot": robot.name,
                             "servo": settings.servo, "control_rate_Hz": scenario.motion.control_rate},
        "definitions": {"attitude": "measured - plan, paper convention, the experiment's definitions "
                                    "(docs/experiment.md); measured = the last sample received at or "
                                    "before each control instant",
                        "joint_tracking": "present position (the last status reply at or before each "
                                          "instant) - commanded, over the commands sent"},
        "corrections": {settings.correction: {
            **({"attitude": {k: v for k, v in attitude.items() if k != "relative_to_settled_start"},
                "attitude_relative_to_settled_start": attitude["relative_to_settled_start"]}
               if attitude is not None else {}),
            **({"joint_tracking": tracking} if tracking is not None else {})}},
    }
    # the shared warnings (saturation, slip) read blocks a hardware run does not measure: empty
    # until it does, but from the same rule as every other run's
    summary["warnings"] = metrics["warnings"] = run_warnings(metrics, robot)
    # run.json and report.md first, the figures (the slow part) after: a second Ctrl-C while
    # they render still leaves both
    tell = step_teller(steps, ["report.md"] + (["attitude.png", "joints.png", "log.npz", "log.mcap"]
                                               if rec is not None else []))
    tell("report.md")
    _write_folder(out, summary, metrics, rec, mcap=False)
    if rec is not None:
        # here, not at the top: `hexapose.figures` sets matplotlib's Agg backend, and the live
        # plot's window (`live_plot`, a child process that imports this package) needs its own
        from ..figures import attitude_figure, joints_figure

        figures: dict[str, Any] = {}
        fig_metrics = {"corrections": {settings.correction: {}}}
        title = run_attitude_title(scenario.name, robot.name, settings.servo)
        try:
            tell("attitude.png")
            if mlog is not None:
                figures["attitude"] = attitude_figure(out / "attitude.png", {settings.correction: mlog},
                                                      fig_metrics, title=title)
            tell("joints.png")
            figures["joints"] = joints_figure(out / "joints.png", robot, {settings.correction: rec})
        except Exception as exc:  # noqa: BLE001 - the report stands without them
            figures["error"] = f"{type(exc).__name__}: {exc}"
        summary["figures"] = figures
        summary["figure"] = figures.get("attitude") or ({"error": figures["error"]} if "error" in figures else None)
        metrics["figures"] = figures
        _write_folder(out, summary, metrics, rec, robot=robot, before=tell)
    return RunResult(out=out, code=stop.code, reason=stop.reason, summary=summary)


def _recording(prepared: Prepared, settings: RunSettings, out: pathlib.Path, times: np.ndarray,
               plan_all: np.ndarray, n_hold: int, k_sent: int, t_stop: float,
               reader: "SensorReader | None") -> Recording | None:
    """The run's Recording (kind "hardware") over the instants whose command was sent (and
    the hold's, up to the stop): the plan, the joint commands, the measured attitude (NaN
    before the first sample, or without a sensor) and the joints the servos reported
    (`present_positions`, None on a bus without replies)."""
    N = len(prepared.trajectory)
    sent = np.arange(len(times)) < k_sent
    if k_sent >= N:
        sent |= times <= t_stop
    keep = np.flatnonzero(sent)
    if len(keep) < 2:
        return None
    q_all = np.concatenate([prepared.q, np.repeat(prepared.q[-1:], n_hold, axis=0)])
    euler = (measured_at_instants(times, np.asarray(reader.times), np.asarray(reader.euler))
             if reader is not None and reader.times else np.full((len(times), 3), np.nan))
    q_meas = present_positions(out / "servo.csv", prepared.mapping, times[keep])
    return Recording(kind="hardware", correction=settings.correction, times=times[keep],
                     n_motion=int(np.sum(keep < N)), plan_euler=plan_all[keep], euler=euler[keep],
                     plan_positions=np.concatenate([prepared.trajectory.positions,
                                                    np.repeat(prepared.trajectory.positions[-1:], n_hold,
                                                              axis=0)])[keep],
                     q_cmd=q_all[keep], q_meas=q_meas)


def _write_folder(out: pathlib.Path, summary: dict[str, Any], metrics: dict[str, Any],
                  rec: Recording | None, robot: Robot | None = None, mcap: bool = True,
                  before: Callable[[str], None] | None = None) -> None:
    """run.json, metrics.json, report.md and the recording's exports (log.npz, and log.mcap
    unless `mcap` is False), through the one report path (`hexapose.report`; `before(name)` as
    each export begins)."""
    summary["files"] = sorted(set([f for f in RUN_FILES if (out / f).exists()]
                                  + ["run.json", "report.md", "metrics.json"] + (["log.npz"] if rec else [])
                                  + (["log.mcap"] if rec and mcap else [])),
                              key=lambda f: RUN_FILES.index(f) if f in RUN_FILES else len(RUN_FILES))
    write_json(out / "run.json", summary)
    write_run_folder(out, {summary["correction"]: rec} if rec is not None else {}, metrics, _report_md(summary, out),
                     robot=robot, mcap=mcap, before=before)


def _f(x: Any, digits: int = 3) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}f}"


def _calibration_words(servo: dict[str, Any]) -> str:
    if servo["calibration_is_default"]:
        return "the documented default (--default-calibration)"
    if servo.get("calibration_is_example"):
        return "the robot file's, which is the documented example bus (virtual robot), not a measured one"
    return "the robot file's"


def _report_md(s: dict[str, Any], out: pathlib.Path) -> str:
    j = s["jitter"]
    sections: list[list[str]] = [[
        f"**Ended: {s['reason']}** (code `{s['code']}`, at t = {s['t_stop_s']:.3f} s; on stop: {s['on_stop']}).",
        "", *table(["", ""], [
            ["commands sent", f"{s['commands_sent']} of {s['commands_planned']} at {s['control_rate_Hz']:g} Hz, "
                              f"correction `{s['correction']}`"],
            ["attitude samples received", f"{s['samples_received']}"],
            ["send-time error (ms)", f"median {_f(j.get('median_ms'))}, p99 {_f(j.get('p99_ms'))}, "
                                     f"max {_f(j.get('max_ms'))}"],
            ["watchdog", f"{s['watchdog_s'] * 1e3:g} ms"],
            ["supervisor", report_words(s.get("supervisor"))],
            ["calibration", _calibration_words(s["servo"])]]), ""]]
    a = s["attitude"]
    if a is not None:
        sections.append(attitude_section(
            {s["correction"]: {"stats": a["motion"], "final": a["final_deg"],
                               "relative": a["relative_to_settled_start"]["motion"]}},
            "Attitude against the plan (deg, paper convention)",
            "error = measured - plan, with the experiment's definitions (docs/experiment.md); "
            "measured = the last sample received at or before each control instant."))
    else:
        sections.append(["No attitude measured (no sensor, or no sample before the stop).", ""])
    jt = s.get("joint_tracking")
    if jt is not None and jt["instants"]:
        sections.append(["## Joint tracking (deg)", "",
                         f"present position - commanded over the commands sent: RMS {_f(jt['rms_deg'])}, max abs "
                         f"{_f(jt['max_abs_deg'])} (joint {jt['max_abs_joint']}), {jt['instants']} instants; "
                         "the position is the last status reply at or before each instant, held between replies "
                         "(each servo is asked in turn, every `heartbeat_s`), so the error includes how far the "
                         "command moved since the reply: the sawtooth of joints.png.", ""])
    figures = s.get("figures") or {}
    shown = figures_section([Figure("attitude.png", "Attitude against the plan (the experiment's Figure 6):"),
                             Figure("joints.png", "Joint commands, and the servos' tracking error where they "
                                                  "report their position:")], out)
    if not shown:
        shown = ["(No figure" + (f": {figures['error']}" if "error" in figures else " yet") + ".)", ""]
    c = s["counters"]
    sections.append(["## Counters", "", f"- servo: {c['servo']}", f"- sensor: {c['sensor']}", ""])
    return report_md(f"Run: scenario `{s['scenario']}` on robot `{s['robot']}` ({s['servo']['protocol']})", "",
                     None, sections, warnings=s.get("warnings", ()), figures=shown,
                     notes=["Files: `commands.csv` (every command sent), `imu.csv` (every sample), `servo.csv` "
                            "(every status reply), `events.jsonl`, `plan.csv`, `run.json`, `metrics.json`, "
                            "`log.npz` (the run's recording), `robot.toml`, `scenario.toml`."])


def run_attitude_title(scenario: str, robot: str, servo: str) -> str:
    """attitude.png's title for a run of `scenario` on `robot` with `servo`s (two lines: the
    figure is as wide as the experiment's)."""
    return (f"Attitude of the run: scenario {scenario}, robot {robot} ({servo})\n"
            f"measured vs plan, paper convention")
