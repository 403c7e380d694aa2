"""The walk run folder's files: report.md, metrics.json, timeseries.csv, log.npz, robot.toml,
plan.json; and the one-screen summary table (rich)."""

from __future__ import annotations

import pathlib
from typing import Any

import numpy as np

from ..experiment.report import timeseries_columns as experiment_timeseries_columns
from ..experiment.report import write_json, write_timeseries
from ..metrics import AXES, UNLOADED_N
from ..mcap_export import write_run_mcap
from ..recording import Recording, save_npz
from ..robot import Robot
from ..walk import WalkPlan
from .metrics import STANCE_END_S
from .runner import plan_parameters

__all__ = ["write_run_folder", "timeseries_columns", "summary_table", "RUN_FILES"]

RUN_FILES = ("path.png", "attitude.png", "gait.png", "margin.png", "joints.png", "feet.png", "report.md",
             "metrics.json", "timeseries.csv", "log.npz", "robot.toml", "plan.json", "log.mcap")
"""Every file a walk run folder holds."""


def _stance_columns(robot: Robot) -> tuple[str, ...]:
    return tuple(f"{leg}.stance" for leg in robot.leg_names)


def timeseries_columns(robot: Robot, corrections: list[str]) -> list[str]:
    """The columns of timeseries.csv, in order: the experiment's, with each leg's planned
    stance (1 on the ground, 0 in the air) after the planned pose."""
    return experiment_timeseries_columns(robot, corrections, _stance_columns(robot))


def _write_timeseries(path: pathlib.Path, robot: Robot, logs: dict[str, Recording]) -> None:
    stance = next(iter(logs.values())).plan_stance
    write_timeseries(path, robot, logs, dict(zip(_stance_columns(robot), stance.T)))


def _f(x: float | None, digits: int = 4, scale: float = 1.0, sign: bool = False) -> str:
    if x is None:
        return "-"
    return f"{x * scale:+.{digits}f}" if sign else f"{x * scale:.{digits}f}"


def _report_md(metrics: dict[str, Any], wall_s: float) -> str:
    w, rb, pl = metrics["walk"], metrics["robot"], metrics["plan"]
    corr = metrics["corrections"]
    legs = rb["legs"]
    lines = [f"# Walk: {w['gait']} gait on robot `{rb['name']}`", "",
             "A planned walk played in MuJoCo once per foot correction; the simulated body path and "
             "attitude are compared with the plan. Definitions: `docs/walking.md`.", "",
             "## Settings", "", "| setting | value |", "| --- | --- |",
             f"| gait | {w['gait']}, duty {w['duty']:.3g}, cycle {w['cycle_time_s']:.3g} s, "
             f"step height {w['step_height_m'] * 1e3:.3g} mm |",
             f"| walk | {w['duration_s']:g} s, {pl['distance_m']:.4f} m planned path, "
             f"{pl['displacement_m']:.4f} m displacement |",
             f"| control | {w['rate_Hz']:g} Hz, {w['physics_steps_per_control']} physics steps of "
             f"{w['timestep_s']:g} s; feed-forward velocity by central differences |",
             f"| settle / hold | {w['settle_s']:g} s / {w['hold_s']:g} s |",
             f"| feet | {rb['foot_shape']}, R = {rb['foot_radius_m'] * 1e3:g} mm |",
             f"| servos | kp {rb['servo']['kp_Nm_per_rad']:g} N m/rad, damping "
             f"{rb['servo']['damping_Nms_per_rad']:g} N m s/rad, max {rb['servo']['max_torque_Nm']:g} N m |",
             f"| friction | {w['friction'][0]:g} |",
             f"| IMU | noise {w['imu_noise_deg']} deg, bias {w['imu_bias_deg']} deg, seed {w['imu_seed']} |",
             f"| stability margin of the plan | min {pl['min_stability_margin_m'] * 1e3:.1f} mm at "
             f"t = {pl['min_stability_margin_time_s']:.2f} s (required {pl['required_margin_m'] * 1e3:.1f} mm) |",
             ""]
    lines += ["## Drift (end of the hold against the plan's end)", "",
              "Heading drift: simulated minus planned heading change; lateral: the end offset to the left "
              "of the planned direction of travel; along-track: along it (negative: fell short). Per metre: "
              "divided by the planned path length.", "",
              "| correction | distance sim / plan (m) | heading drift (deg) | (deg/m) | lateral (mm) | (mm/m) |"
              " along-track (mm) | (mm/m) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        d = b["distance_m"]
        lines.append(f"| `{c}` | {d['simulated_displacement']:.4f} / {d['planned_displacement']:.4f} | "
                     f"{_f(b['heading_drift_deg'], 3, sign=True)} | {_f(b['heading_drift_deg_per_m'], 3, sign=True)} | "
                     f"{_f(b['lateral_drift_m'], 2, 1e3, True)} | {_f(b['lateral_drift_m_per_m'], 2, 1e3, True)} | "
                     f"{_f(b['along_track_error_m'], 2, 1e3, True)} | {_f(b['along_track_error_m_per_m'], 2, 1e3, True)} |")
    lines += ["", "## Attitude and position against the plan, over the walk", "",
              "| correction | RMS heading / roll / pitch (deg) | max abs h / r / p (deg) | position RMS (mm) |"
              " position RMS rel. to settled start (mm) |",
              "| --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        a = b["attitude"]
        lines.append(f"| `{c}` | " + " / ".join(_f(a[x]["rms_deg"]) for x in AXES) + " | "
                     + " / ".join(_f(a[x]["max_abs_deg"]) for x in AXES)
                     + f" | {_f(b['position']['rms_m'], 2, 1e3)} | "
                     f"{_f(b['position']['rms_relative_to_settled_start_m'], 2, 1e3)} |")
    lines += ["", "## Feet", "",
              f"Contact travel: path length of the contact point on the ground during planned stance; slip: "
              f"the ground speed of the foot's material point at its contact, integrated over planned stance: "
              f"how far the feet slid, which a rolling foot does not (a foot held by friction does not slide "
              f"whatever the correction: a wrong command makes its leg push instead); at stance ends: the part "
              f"within {STANCE_END_S * 1e3:g} ms after a planned touchdown or before a planned lift-off. "
              f"Load lost: share of planned-stance time with less than {UNLOADED_N:g} N on the foot; swing "
              f"loaded: share of planned-swing time with {UNLOADED_N:g} N or more (a late lift-off, an early "
              f"touchdown), mean over the feet.", "",
              "| correction | contact travel total (mm) | slip total (mm) | slip at stance ends (mm) | "
              "swing loaded (%) | min body height (m) | max tilt (deg) |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        s = b["foot_slip"]
        swing = [v for v in b["swing_loaded_share_per_foot"].values() if v is not None]
        swing_text = f"{100.0 * sum(swing) / len(swing):.1f}" if swing else "-"
        lines.append(f"| `{c}` | {s['contact_travel_total_m'] * 1e3:.2f} | {s['slip_distance_total_m'] * 1e3:.2f} | "
                     f"{s['slip_at_stance_ends_m'] * 1e3:.2f} | {swing_text} | "
                     f"{b['min_body_height_m']:.4f} | {b['max_tilt_deg']:.2f} |")
    for title, key, scale, unit in (("Contact travel per foot (mm)", "contact_travel_m", 1e3, ""),
                                    ("Load lost per foot (% of planned stance)", None, 100.0, "")):
        lines += ["", f"{title}:", "", "| correction | " + " | ".join(legs) + " |",
                  "| --- |" + " --- |" * len(legs)]
        for c, b in corr.items():
            values = b["foot_slip"][key] if key else b["load_lost_share_per_foot"]
            lines.append(f"| `{c}` | " + " | ".join(_f(values[leg], 2, scale) for leg in legs) + " |")
    lines += ["", "## Figures", "",
              "Body path from above, planned (dashed) and simulated, with the planned footholds:", "",
              "![path](path.png)", "", "Attitude against the plan (IMU, paper convention) and its errors:", "",
              "![attitude](attitude.png)", "", "Gait diagram (from the plan):", "", "![gait](gait.png)", "",
              "Static stability margin of the plan:", "", "![margin](margin.png)", "",
              "Joint tracking error (measured - commanded) and servo torque, per joint and leg:", "",
              "![joints](joints.png)", "",
              "Foot forces: the load on each foot and the share of friction it uses (swing feet carry none):",
              "", "![feet](feet.png)", ""]
    warnings = {c: b["mujoco_warnings"] for c, b in corr.items() if b["mujoco_warnings"]}
    lines += ["## Notes", "",
              "- Settling: " + "; ".join(f"`{c}` still after {_f(b['settle']['still_after_s'], 3)} s"
                                         for c, b in corr.items()),
              f"- MuJoCo warnings: {warnings if warnings else 'none'}.",
              f"- Wall time of this run: {wall_s:.1f} s (not in metrics.json, which depends on the inputs only).",
              "- Files: `metrics.json` (every number), `timeseries.csv` (plan and measured attitude and position, "
              "planned stance, joint commands), `log.npz` (every sampled array), `plan.json` (the plan's parameters, phase table, footholds and "
              "the arguments it was planned with), `robot.toml` (the robot file).", ""]
    return "\n".join(lines)


def write_run_folder(out: pathlib.Path, robot: Robot, plan: WalkPlan, plan_kwargs: dict[str, Any] | None,
                     logs: dict[str, Recording], metrics: dict[str, Any], wall_s: float) -> None:
    """Write every file of `RUN_FILES` but the figures (already drawn) into `out`."""
    write_json(out / "metrics.json", metrics)
    write_json(out / "plan.json", plan_parameters(plan, plan_kwargs))
    _write_timeseries(out / "timeseries.csv", robot, logs)
    save_npz(out / "log.npz", logs)
    (out / "robot.toml").write_text(robot.spec.text, encoding="utf-8")
    (out / "report.md").write_text(_report_md(metrics, wall_s), encoding="utf-8")
    write_run_mcap(out, logs, robot)


def summary_table(metrics: dict[str, Any], wall_s: float = 0.0):
    """Per correction: distance, heading and lateral drift per metre, attitude RMS, slip and
    the largest share of planned stance a foot spent unloaded."""
    from rich.table import Table

    w, rb = metrics["walk"], metrics["robot"]
    table = Table(title=f"walk: {w['gait']} on {rb['name']} ({rb['foot_shape']} R = "
                        f"{rb['foot_radius_m'] * 1e3:g} mm), {metrics['plan']['distance_m']:.3f} m planned",
                  caption="drift per metre of planned path; RMS vs plan over the walk; travel: "
                          "stance feet's contact travel, all feet; unloaded: worst foot's share of stance"
                          + (f"; {wall_s:.1f} s wall" if wall_s else ""))
    table.add_column("correction", no_wrap=True)
    table.add_column("moved\n(m)", justify="right")
    table.add_column("heading\n(deg/m)", justify="right")
    table.add_column("lateral\n(mm/m)", justify="right")
    table.add_column("along\n(mm/m)", justify="right")
    table.add_column("RMS h / r / p\n(deg)", justify="right", no_wrap=True)
    table.add_column("travel\n(mm)", justify="right")
    table.add_column("unloaded\nmax (%)", justify="right")
    for c, b in metrics["corrections"].items():
        lost = [v for v in b["load_lost_share_per_foot"].values() if v is not None]
        table.add_row(c, f"{b['distance_m']['simulated_displacement']:.4f}",
                      _f(b["heading_drift_deg_per_m"], 3, sign=True),
                      _f(b["lateral_drift_m_per_m"], 2, 1e3, True),
                      _f(b["along_track_error_m_per_m"], 2, 1e3, True),
                      " / ".join(_f(b["attitude"][a]["rms_deg"], 3) for a in AXES),
                      f"{b['foot_slip']['contact_travel_total_m'] * 1e3:.2f}",
                      f"{100 * max(lost):.1f}" if lost else "-")
    return table
