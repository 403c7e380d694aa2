"""The walk's run folder through the one report path (`hexapose.report`): its own part of
report.md (the settings, the drift, the slip at the stance ends), plan.json, its figures'
captions and its summary columns; the shared sections, the warnings, metrics.json,
timeseries.csv, log.npz and the robot file are written by `hexapose.report`."""

from __future__ import annotations

import dataclasses
import pathlib
from typing import Any, Callable

import numpy as np

from ..recording import Recording
from ..report import (Column, Figure, attitude_section, feet_section, figures_section, fmt, position_section,
                      report_md, simulation_notes, summary_table as _summary_table, write_run_folder as _write_folder,
                      write_timeseries)
from ..report import timeseries_columns as _timeseries_columns
from ..robot import Robot
from ..walk import WalkPlan
from .metrics import STANCE_END_S

__all__ = ["write_run_folder", "timeseries_columns", "summary_table", "plan_parameters", "RUN_FILES"]

RUN_FILES = ("path.png", "attitude.png", "gait.png", "margin.png", "joints.png", "feet.png", "report.md",
             "metrics.json", "timeseries.csv", "log.npz", "robot.toml", "plan.json", "log.mcap")
"""Every file a walk run folder holds."""


def _stance_columns(robot: Robot) -> tuple[str, ...]:
    return tuple(f"{leg}.stance" for leg in robot.leg_names)


def timeseries_columns(robot: Robot, corrections: list[str]) -> list[str]:
    """The columns of timeseries.csv, in order: the experiment's, with each leg's planned
    stance (1 on the ground, 0 in the air) after the planned pose."""
    return _timeseries_columns(robot, corrections, _stance_columns(robot))


def _write_timeseries(path: pathlib.Path, robot: Robot, logs: dict[str, Recording]) -> None:
    stance = next(iter(logs.values())).plan_stance
    write_timeseries(path, robot, logs, dict(zip(_stance_columns(robot), stance.T)))


def _settings(metrics: dict[str, Any]) -> list[tuple[str, str]]:
    w, rb, pl = metrics["walk"], metrics["robot"], metrics["plan"]
    return [
        ("gait", f"{w['gait']}, duty {w['duty']:.3g}, cycle {w['cycle_time_s']:.3g} s, "
                 f"step height {w['step_height_m'] * 1e3:.3g} mm"),
        ("walk", f"{w['duration_s']:g} s, {pl['distance_m']:.4f} m planned path, {pl['displacement_m']:.4f} m "
                 "displacement"),
        ("control", f"{w['rate_Hz']:g} Hz, {w['physics_steps_per_control']} physics steps of "
                    f"{w['timestep_s']:g} s; feed-forward velocity by central differences"),
        ("settle / hold", f"{w['settle_s']:g} s / {w['hold_s']:g} s"),
        ("feet", f"{rb['foot_shape']}, R = {rb['foot_radius_m'] * 1e3:g} mm"),
        ("servos", f"kp {rb['servo']['kp_Nm_per_rad']:g} N m/rad, damping "
                   f"{rb['servo']['damping_Nms_per_rad']:g} N m s/rad, max {rb['servo']['max_torque_Nm']:g} N m"),
        ("friction", f"{w['friction'][0]:g}"),
        ("IMU", f"noise {w['imu_noise_deg']} deg, bias {w['imu_bias_deg']} deg, seed {w['imu_seed']}"),
        ("stability margin of the plan", f"min {pl['min_stability_margin_m'] * 1e3:.1f} mm at "
                                         f"t = {pl['min_stability_margin_time_s']:.2f} s (required "
                                         f"{pl['required_margin_m'] * 1e3:.1f} mm)"),
    ]


def _drift_section(corr: dict[str, Any]) -> list[str]:
    lines = ["## Drift (end of the hold against the plan's end)", "",
             "Heading drift: simulated minus planned heading change; lateral: the end offset to the left "
             "of the planned direction of travel; along-track: along it (negative: fell short). Per metre: "
             "divided by the planned path length.", "",
             "| correction | distance sim / plan (m) | heading drift (deg) | (deg/m) | lateral (mm) | (mm/m) |"
             " along-track (mm) | (mm/m) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        d = b["distance_m"]
        lines.append(f"| `{c}` | {d['simulated_displacement']:.4f} / {d['planned_displacement']:.4f} | "
                     f"{fmt(b['heading_drift_deg'], 3, sign=True)} | {fmt(b['heading_drift_deg_per_m'], 3, sign=True)} | "
                     f"{fmt(b['lateral_drift_m'], 2, 1e3, True)} | {fmt(b['lateral_drift_m_per_m'], 2, 1e3, True)} | "
                     f"{fmt(b['along_track_error_m'], 2, 1e3, True)} | {fmt(b['along_track_error_m_per_m'], 2, 1e3, True)} |")
    return lines + [""]


def _stance_slip_section(corr: dict[str, Any]) -> list[str]:
    lines = ["## Where the feet slip, and did the body fall", "",
             f"At stance ends: the part of the slip within {STANCE_END_S * 1e3:g} ms after a planned touchdown "
             "or before a planned lift-off (where the real and the planned contact differ in time); mid "
             "stance: the rest. A foot held by friction does not slide whatever the correction: a wrong "
             "command makes its leg push instead.", "",
             "| correction | slip total (mm) | at stance ends (mm) | mid stance (mm) | hold slip speed (mm/s) |"
             " min body height (m) | max tilt (deg) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        s, ct = b["stance_slip"], b["contacts"]
        lines.append(f"| `{c}` | {fmt(ct['slip_distance_total_m'], 2, 1e3)} | {fmt(s['slip_at_stance_ends_m'], 2, 1e3)} | "
                     f"{fmt(s['slip_mid_stance_m'], 2, 1e3)} | {fmt(ct['slip_hold_mean_m_per_s'], 4, 1e3)} | "
                     f"{b['min_body_height_m']:.4f} | {b['max_tilt_deg']:.2f} |")
    return lines + [""]


def _report(metrics: dict[str, Any], wall_s: float, out: pathlib.Path) -> str:
    w, rb = metrics["walk"], metrics["robot"]
    corr = metrics["corrections"]
    motion = {c: {"stats": b["attitude"], "relative": b["attitude_relative_to_settled_start"]}
              for c, b in corr.items()}
    position = {c: (b["position"]["rms_m"], b["position"]["max_m"], b["position"]["rms_relative_to_settled_start_m"])
                for c, b in corr.items()}
    warnings = {c: b["mujoco_warnings"] for c, b in corr.items() if b["mujoco_warnings"]}
    figures = figures_section([
        Figure("path.png", "Body path from above, planned (dashed) and simulated, with the planned footholds; "
                           "right, the displacement error against the plan:"),
        Figure("attitude.png", "Attitude against the plan (IMU, paper convention) and its errors:"),
        Figure("gait.png", "Gait diagram (from the plan):"),
        Figure("margin.png", "Static stability margin of the plan:"),
        Figure("joints.png", "Joint tracking error (measured - commanded) and servo torque, per joint and leg:"),
        Figure("feet.png", "Foot forces: the load on each foot and the share of friction it uses (swing feet "
                           "carry none):"),
    ], out)
    return report_md(
        f"Walk: {w['gait']} gait on robot `{rb['name']}`",
        "A planned walk played in MuJoCo once per foot correction; the simulated body path and "
        "attitude are compared with the plan. Definitions: `docs/walking.md`.",
        _settings(metrics),
        [_drift_section(corr),
         attitude_section(motion, "Attitude against the plan over the walk (deg)",
                          "error = IMU - plan, paper convention, over the walk (the hold excluded: where "
                          "the walk ended up is the drift, above)."),
         position_section(position, "Body position against the plan over the walk (mm)"),
         feet_section(corr, rb["legs"]), _stance_slip_section(corr)],
        warnings=metrics.get("warnings", ()), figures=figures,
        notes=simulation_notes(corr, warnings, wall_s,
                               "`timeseries.csv` (plan and measured attitude and position, planned stance, "
                               "joint commands), `plan.json` (the plan's parameters, phase table, footholds and "
                               "the arguments it was planned with), `robot.toml` (the robot file)."))


def write_run_folder(out: pathlib.Path, robot: Robot, plan: WalkPlan, plan_kwargs: dict[str, Any] | None,
                     logs: dict[str, Recording], metrics: dict[str, Any], wall_s: float,
                     before: Callable[[str], None] | None = None) -> None:
    """Write every file of `RUN_FILES` but the figures (already drawn) into `out`; `before(name)`
    is told timeseries.csv, report.md and each export before it is written (a progress line)."""
    tell = before or (lambda name: None)
    tell("timeseries.csv")
    _write_timeseries(out / "timeseries.csv", robot, logs)
    tell("report.md")
    _write_folder(out, logs, metrics, _report(metrics, wall_s, out), inputs={"robot.toml": robot.spec.text},
                  json_files={"plan.json": plan_parameters(plan, plan_kwargs)}, robot=robot, before=before)


def summary_table(metrics: dict[str, Any], wall_s: float = 0.0):
    """Per correction: distance, heading, lateral and along-track drift per metre, attitude
    RMS, then the shared feet columns."""
    w, rb = metrics["walk"], metrics["robot"]
    return _summary_table(
        metrics, f"walk: {w['gait']} on {rb['name']} ({rb['foot_shape']} R = {rb['foot_radius_m'] * 1e3:g} mm), "
                 f"{metrics['plan']['distance_m']:.3f} m planned",
        "drift per metre of planned path; RMS vs plan over the walk; feet over the walk: least stance "
        "load, worst foot's unloaded share of stance, worst foot's slip",
        columns_before=[
            Column("moved\n(m)", lambda b: f"{b['distance_m']['simulated_displacement']:.4f}"),
            Column("heading\n(deg/m)", lambda b: fmt(b["heading_drift_deg_per_m"], 3, sign=True)),
            Column("lateral\n(mm/m)", lambda b: fmt(b["lateral_drift_m_per_m"], 2, 1e3, True)),
            Column("along\n(mm/m)", lambda b: fmt(b["along_track_error_m_per_m"], 2, 1e3, True))],
        wall_s=wall_s)


def plan_parameters(plan: WalkPlan, plan_kwargs: dict[str, Any] | None) -> dict[str, Any]:
    """plan.json: the plan's parameters, its phase table and footholds, and the arguments
    plan_walk was called with (None for a plan given ready-made)."""
    def plain(x: Any) -> Any:
        if dataclasses.is_dataclass(x) and not isinstance(x, type):
            return {"type": type(x).__name__,
                    **{f.name: plain(getattr(x, f.name)) for f in dataclasses.fields(x)}}
        if isinstance(x, dict):
            return {str(k): plain(v) for k, v in x.items()}
        if isinstance(x, (list, tuple, np.ndarray)):
            return [plain(v) for v in x]
        if isinstance(x, (np.floating, np.integer, np.bool_)):
            return x.item()
        if hasattr(x, "position") and hasattr(x, "rotation"):  # a Pose
            return {"position_m": plain(x.position),
                    "heading_roll_pitch_deg": plain(np.degrees(x.euler("paper")))}
        return x

    td = np.asarray(plan.touchdowns, dtype=np.float64)
    return {
        "gait": plan.gait, "duty": plan.duty, "cycle_time_s": plan.cycle_time,
        "step_height_m": plan.step_height, "rate_Hz": plan.rate, "samples": len(plan.times),
        "duration_s": float(plan.times[-1] - plan.times[0]), "distance_m": plan.distance,
        "walk_duration_s": plan.walk_duration, "ramp_s": plan.ramp,
        "max_joint_speed_rad_s": plan.max_joint_speed if np.isfinite(plan.max_joint_speed) else None,
        "min_margin_m": plan.min_margin,
        "lowest_stability_margin_m": float(np.min(plan.stability_margin)),
        "groups": [int(g) for g in plan.groups],
        "touchdowns": [{"leg": int(r[0]), "touchdown_s": float(r[1]), "liftoff_s": float(r[2]),
                        "foothold_xy_m": [float(r[3]), float(r[4])]} for r in td],
        "plan_walk_arguments": None if plan_kwargs is None else plain(plan_kwargs),
    }
