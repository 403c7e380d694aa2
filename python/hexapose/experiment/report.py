"""The experiment's run folder through the one report path (`hexapose.report`): its own part of
report.md (the settings, the reductions against `none` next to the paper's, the point-foot
reference), its figures' captions and its summary columns; the shared sections, the warnings,
metrics.json, timeseries.csv, log.npz and the input copies are written by `hexapose.report`."""

from __future__ import annotations

import pathlib
from typing import Any

from ..metrics import AXES, FINAL_WINDOW_S
from ..recording import Recording
from ..report import (SATURATION_WARNING_SHARE, SLIP_WARNING_M, Column, Figure, attitude_section,
                      export_recordings as _export_recordings, feet_section,
                      figures_section, fmt, pct, position_section, report_md, simulation_notes, run_warnings, summary_table as
                      _summary_table, timeseries_columns, write_json, write_run_folder as _write_folder,
                      write_timeseries)
from ..robot import Robot
from ..scenario import Scenario
from .metrics import PAPER_REDUCTION_PERCENT

REFERENCE_PREFIX = "point_foot_reference"
"""log.npz names the point-foot reference run's arrays `<this>.<name>`."""

__all__ = ["write_run_folder", "write_exports", "write_json", "timeseries_columns", "write_timeseries",
           "summary_table", "sweep_summary_table", "seeds_summary_table", "run_warnings", "RUN_FILES",
           "SATURATION_WARNING_SHARE", "SLIP_WARNING_M"]

RUN_FILES = ("attitude.png", "snapshots.png", "joints.png", "feet.png", "report.md", "metrics.json",
             "timeseries.csv", "log.npz", "robot.toml", "scenario.toml", "log.mcap")
"""Every file a run folder holds."""


def _settings(metrics: dict[str, Any]) -> list[tuple[str, str]]:
    sc, rb = metrics["scenario"], metrics["robot"]
    return [
        ("motion", f"{sc['duration_s']:g} s, profile `{sc['profile']}`, rotation `{sc['rotation']}`"),
        ("control", f"{sc['control_rate_Hz']:g} Hz, {sc['physics_steps_per_control']} physics steps of "
                    f"{sc['timestep_s']:g} s each ({sc['integrator']}), servo setpoint `{sc['servo_setpoint']}`; "
                    "feed-forward velocity by central differences"),
        ("contact", f"`{sc['contact']}`" + (f" ({sc['noslip_iterations']} no-slip iterations, tolerance "
                                            f"{sc['noslip_tolerance']:g})" if sc["contact"] == "noslip" else "")),
        ("settle / hold", f"{sc['settle_s']:g} s / {sc['hold_s']:g} s"),
        ("feet", f"{rb['foot_shape']}, R = {rb['foot_radius_m'] * 1e3:g} mm"),
        ("servos", f"kp {rb['servo']['kp_Nm_per_rad']:g} N m/rad, damping {rb['servo']['damping_Nms_per_rad']:g} "
                   f"N m s/rad, armature {rb['servo']['armature_kgm2']:g} kg m^2, max "
                   f"{rb['servo']['max_torque_Nm']:g} N m"),
        ("friction", f"{sc['friction'][0]:g} (tangential)"),
        ("IMU", f"noise {sc['imu_noise_deg']} deg, bias {sc['imu_bias_deg']} deg, seed {sc['imu_seed']}"),
        ("corrections", ", ".join(metrics["corrections"])),
    ]


def _reduction_section(metrics: dict[str, Any]) -> list[str]:
    corr = metrics["corrections"]
    if not any("reduction_vs_none" in b for b in corr.values()):
        return []
    floor = "point_foot_reference" in metrics
    lines = ["## Attitude error reduction against `none` (%)", "",
             "Reduction = 1 - E_c / E_none per axis (heading / roll / pitch), with E the mean |error| "
             "over the motion (the paper's definition), the RMS error over the motion, or |final error| "
             f"(mean over the last {FINAL_WINDOW_S:g} s of the hold). Positive: the correction helps. "
             "Floor-referenced = 1 - rms(e_c - e_point) / rms(e_none - e_point) over the motion, e_point "
             "the error of the same plan on the robot with point feet: the share of the round feet's "
             "own error the correction removes (100 %: the body moves as on point feet).", "",
             "| correction | mean abs (paper def.) h / r / p | floor-referenced h / r / p | RMS h / r / p |"
             " final h / r / p | RMS, rel. to settled start h / r / p |",
             "| --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        if "reduction_vs_none" not in b:
            continue
        r, rr = b["reduction_vs_none"], b["reduction_vs_none_relative_to_settled_start"]
        fr = b.get("reduction_floor_referenced_percent", {})
        cells = [" / ".join(pct(r["mean_abs_percent"][a]) for a in AXES),
                 " / ".join(pct(fr.get(a)) for a in AXES) if floor else "- (point feet)"]
        cells += [" / ".join(pct(r[k][a]) for a in AXES) for k in ("rms_percent", "final_percent")]
        cells.append(" / ".join(pct(rr["rms_percent"][a]) for a in AXES))
        lines.append(f"| `{c}` | " + " | ".join(cells) + " |")
    p = PAPER_REDUCTION_PERCENT
    lines += [f"| the paper (hardware, its correction) | {p['heading']} / {p['roll']} / {p['pitch']} | - | - | - | - |",
              ""]
    return lines


def _attitude_section(metrics: dict[str, Any]) -> list[str]:
    corr = metrics["corrections"]
    motion = {c: {"stats": b["attitude"]["motion"], "final": b["attitude"]["final_deg"],
                  "relative": b["attitude_relative_to_settled_start"]["motion"]} for c, b in corr.items()}
    extra = []
    if "point_foot_reference" in metrics:
        ref = metrics["point_foot_reference"]["attitude"]
        extra = [["point-foot reference", a, fmt(ref["motion"][a]["mean_abs_deg"]), fmt(ref["motion"][a]["rms_deg"]),
                  fmt(ref["motion"][a]["max_abs_deg"]), fmt(ref["final_deg"][a]), "-"] for a in AXES]
    lines = attitude_section(motion, "Attitude errors over the motion (deg)",
                             "error = measured - plan, paper convention. `final` is signed.", extra)
    if "point_foot_reference" in metrics:
        lines += ["RMS of e_c - e_point over the motion (deg, heading / roll / pitch): " + "; ".join(
            f"`{c}` " + " / ".join(fmt(b["attitude_excess_over_point_foot_rms_deg"][a]) for a in AXES)
            for c, b in corr.items()), ""]
    lines += ["During the hold (RMS, deg): " + "; ".join(
        f"`{c}` " + " / ".join(fmt(b["attitude"]["hold"][a]["rms_deg"]) for a in AXES)
        for c, b in corr.items()), "",
        "Settled start (deg, heading / roll / pitch): " + "; ".join(
            f"`{c}` " + " / ".join(fmt(b["settled_start_deg"][a]) for a in AXES) for c, b in corr.items()), ""]
    return lines


def _figures(metrics: dict[str, Any], out: pathlib.Path) -> list[str]:
    fig = metrics.get("figures", {})
    return figures_section([
        Figure("attitude.png", "Attitude against the plan (paper Figure 6); panels (d-f) show error2 = |none - plan|, "
                               f"error3 = |{fig.get('attitude', {}).get('error_panels_correction')} - plan| and "
                               "error1 = error2 - error3."),
        Figure("snapshots.png", f"The `{fig.get('snapshots', {}).get('correction')}` run every 0.5 s (paper Figure 5), "
                                f"drawn by: {fig.get('snapshots', {}).get('method')}."),
        Figure("joints.png", "Joint tracking error (measured - commanded) and servo torque, per joint and leg, for "
                             + " and ".join(f"`{c}`" for c in fig.get("joints", {}).get("corrections", [])) + "."),
        Figure("feet.png", "Foot forces: the load on each foot and the share of friction it uses, per correction."),
    ], out)


def _report(metrics: dict[str, Any], robot: Robot, wall_s: float, out: pathlib.Path) -> str:
    sc, rb = metrics["scenario"], metrics["robot"]
    corr = metrics["corrections"]
    position = {c: (b["position"]["motion"]["rms_m"], b["position"]["motion"]["max_m"],
                    b["position_relative_to_settled_start"]["motion"]["rms_m"]) for c, b in corr.items()}
    final_position = ["Final position error (mm, x / y / z): " + "; ".join(
        f"`{c}` " + " / ".join(fmt(v, 3, 1e3) for v in b["position"]["final_xyz_m"]) for c, b in corr.items()), ""]
    warnings = {c: b["mujoco_warnings"] for c, b in corr.items() if b["mujoco_warnings"]}
    return report_md(
        f"Experiment: scenario `{sc['name']}` on robot `{rb['name']}`",
        "The paper's experiment (section 3) in MuJoCo: the body is moved from the start to the goal "
        "pose with each foot correction, and the attitude measured by the (simulated) attitude "
        "sensor is compared with the plan. Definitions: `docs/experiment.md`.",
        _settings(metrics),
        [_reduction_section(metrics), _attitude_section(metrics),
         position_section(position, "Body position error over the motion (mm)") + final_position,
         feet_section(corr, list(robot.leg_names))],
        warnings=metrics.get("warnings", ()),
        figures=_figures(metrics, out),
        notes=simulation_notes(corr, warnings, wall_s,
                               "`timeseries.csv` (plan and measured attitude and position, joint commands), "
                               "`robot.toml` and `scenario.toml` (the inputs, to repeat the run).")
        + ["Repeat: `hexapose experiment --robot robot.toml --scenario scenario.toml`"])


def write_run_folder(out: pathlib.Path, robot: Robot, scenario: Scenario,
                     logs: dict[str, Recording], metrics: dict[str, Any], wall_s: float,
                     reference: Recording | None = None, exports: bool = True) -> None:
    """Write every file of `RUN_FILES` but the figures (already drawn) into `out`;
    `reference`, the point-foot reference run, goes into log.npz. `exports` False leaves out
    timeseries.csv and the exports of the recordings (`write_exports` writes them)."""
    if exports:
        write_timeseries(out / "timeseries.csv", robot, logs)
    recordings = {**logs, **({REFERENCE_PREFIX: reference} if reference is not None else {})}
    _write_folder(out, recordings if exports else {}, metrics, _report(metrics, robot, wall_s, out),
                  inputs={"robot.toml": robot.spec.text, "scenario.toml": scenario.text}, robot=robot)


def write_exports(out: pathlib.Path, robot: Robot, logs: dict[str, Recording],
                  reference: Recording | None = None,
                  parts: tuple[str, ...] = ("timeseries", "npz", "mcap")) -> None:
    """The files of the run folder that its recordings alone make, the slow part: `parts` of
    timeseries.csv, log.npz and log.mcap (`report.export_recordings`; two worker processes
    can share them); the same bytes as `write_run_folder` writes."""
    if "timeseries" in parts:
        write_timeseries(out / "timeseries.csv", robot, logs)
    recordings = {**logs, **({REFERENCE_PREFIX: reference} if reference is not None else {})}
    _export_recordings(out, recordings, robot, mcap="mcap" in parts, npz="npz" in parts)


# --- summaries ----------------------------------------------------------------------------


def summary_table(metrics: dict[str, Any], wall_s: float = 0.0):
    """Per correction: RMS attitude errors (deg), reductions (mean |e|, the paper's, and
    floor-referenced, %), then the shared feet columns."""
    sc, rb = metrics["scenario"], metrics["robot"]
    p = PAPER_REDUCTION_PERCENT

    def reduction(b: dict[str, Any], a: str) -> str:
        red = b.get("reduction_vs_none", {}).get("mean_abs_percent", {})
        floor = b.get("reduction_floor_referenced_percent", {})
        return (pct(red.get(a)) + (f" / {pct(floor.get(a))}" if floor else "")) if red else "-"

    return _summary_table(
        metrics, f"{sc['name']} on {rb['name']} ({rb['foot_shape']} R = {rb['foot_radius_m'] * 1e3:g} mm, "
                 f"kp {rb['servo']['kp_Nm_per_rad']:g})",
        "red. = 1 - mean|e_c|/mean|e_none| over the motion (the paper's) / floor-referenced, "
        f"1 - rms(e_c - e_point)/rms(e_none - e_point); the paper: {p['heading']} / {p['roll']} / {p['pitch']} %",
        columns_after=[Column(f"red. {a}\n(%)", lambda b, a=a: reduction(b, a)) for a in AXES], wall_s=wall_s)


def sweep_summary_table(metrics: dict[str, Any]):
    """Per grid point and correction: RMS attitude errors (deg) and RMS-based reductions."""
    from rich.table import Table

    sw = metrics["sweep"]
    table = Table(title=f"sweep of {sw['key']} ({sw['robot']}, {sw['scenario']})",
                  caption="RMS errors over the motion; red. = 1 - mean|e_c|/mean|e_none| (the paper's)")
    table.add_column(sw["key"])
    table.add_column("correction")
    for a in AXES:
        table.add_column(f"RMS {a}\n(deg)", justify="right")
    for a in AXES:
        table.add_column(f"red. {a}\n(%)", justify="right")
    table.add_column("min load\n(N)", justify="right")
    for point in sw["points"]:
        if point.get("error"):
            table.add_row(str(point["value"]), "[red]failed[/red]", point["error"][:60])
            continue
        for c, row in point["corrections"].items():
            table.add_row(str(point["value"]), c,
                          *(f"{row['rms_deg'][a]:.4f}" for a in AXES),
                          *(pct(row["reduction_mean_abs_percent"].get(a)) if row["reduction_mean_abs_percent"]
                            else "-" for a in AXES),
                          f"{row['min_normal_force_any_N']:.2f}")
    return table


def seeds_summary_table(metrics: dict[str, Any]):
    """A rich Table: per grid point, correction and definition, each axis's mean reduction and
    its 95 % confidence interval, D = detectable in one run."""
    from rich.table import Table

    sd = metrics["seeds"]
    table = Table(title=f"{sd['scenario']} on {sd['robot']}, {sd['n']} sensor seeds",
                  caption="reduction %, mean [95 % CI of the mean]; D: the 95 % prediction "
                          "interval of one run excludes 0")
    for name in ("point", "correction", "reduction"):
        table.add_column(name)
    for a in AXES:
        table.add_column(f"{a} (%)", justify="right")
    for p in sd["points"]:
        for c, by_def in p["stats"].items():
            for d, by_axis in by_def.items():
                cells = []
                for a in AXES:
                    s = by_axis[a]
                    if s["ci95"] is None:
                        cells.append("-")
                        continue
                    cells.append(f"{s['mean']:.1f} [{s['ci95'][0]:.1f}, {s['ci95'][1]:.1f}]"
                                 + (" D" if s["detectable"] else ""))
                table.add_row(p["label"] or "-", c, d.replace("_", "-"), *cells)
    return table
