"""The run folder's files: report.md, metrics.json, timeseries.csv, log.npz, the robot file
and scenario used; and the one-screen summary tables (rich)."""

from __future__ import annotations

import json
import math
import pathlib
from typing import Any

import numpy as np

from ..metrics import AXES, FINAL_WINDOW_S, UNLOADED_N
from ..mcap_export import write_run_mcap
from ..recording import Recording, save_npz
from ..robot import JOINTS, Robot
from ..scenario import Scenario
from .metrics import PAPER_REDUCTION_PERCENT

REFERENCE_PREFIX = "point_foot_reference"
"""log.npz names the point-foot reference run's arrays `<this>.<name>`."""

__all__ = ["write_run_folder", "write_json", "timeseries_columns", "write_timeseries",
           "summary_table", "sweep_summary_table", "run_warnings", "RUN_FILES",
           "SATURATION_WARNING_SHARE", "SLIP_WARNING_M"]

RUN_FILES = ("attitude.png", "snapshots.png", "joints.png", "feet.png", "report.md", "metrics.json",
             "timeseries.csv", "log.npz", "robot.toml", "scenario.toml", "log.mcap")
"""Every file a run folder holds."""

SATURATION_WARNING_SHARE = 0.01
"""A run whose servos sit at their torque limit for more than this share of the samples is
flagged at the top of report.md: a saturated servo does not hold its command, so the attitude
errors then measure the servos, not the correction (the default robot: 0 %)."""
SLIP_WARNING_M = 0.003
"""m: a foot that slips more than this over the motion is flagged at the top of report.md:
the corrections assume feet that roll without slipping (the default robot: at most 0.6 mm)."""


def run_warnings(metrics: dict[str, Any], robot: Robot) -> list[str]:
    """One line per problem that makes the run's numbers doubtful (saturated servos, slipping
    feet), with what to change; empty for a sound run."""
    corr = metrics["corrections"]
    out = []
    saturated = {c: b["torques"]["saturated_share"] for c, b in corr.items()
                 if b["torques"]["saturated_share"] > SATURATION_WARNING_SHARE}
    if saturated:
        m, n = robot.spec.masses, robot.n_legs
        total = m.body + n * (m.coxa + m.femur + m.tibia + m.foot)
        listed = ", ".join(f"`{c}` {100 * share:.0f} %" for c, share in saturated.items())
        out.append(f"servos saturate at max_torque {robot.spec.servo.max_torque:g} N m for more than "
                   f"{100 * SATURATION_WARNING_SHARE:g} % of the run ({listed}): the servos do not hold "
                   f"their commands, so the errors below are not the corrections'; the robot weighs "
                   f"{total:g} kg: raise servo.max_torque or lighten the robot")
    slips = {}
    for c, b in corr.items():
        per_foot = {leg: v for leg, v in b["contacts"]["slip_distance_m"].items() if v is not None}
        if per_foot:
            leg = max(per_foot, key=per_foot.get)
            if per_foot[leg] > SLIP_WARNING_M:
                slips[c] = (leg, per_foot[leg])
    if slips:
        listed = ", ".join(f"`{c}` {1e3 * v:.1f} mm (foot {leg})" for c, (leg, v) in slips.items())
        out.append(f"feet slip more than {1e3 * SLIP_WARNING_M:g} mm over the motion ({listed}): the "
                   "corrections assume feet that roll without slipping; check the friction, the servos' "
                   "torque and the masses")
    return out


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def write_json(path: pathlib.Path, data: dict[str, Any]) -> None:
    path.write_text(json.dumps(_jsonable(data), indent=2, allow_nan=False) + "\n", encoding="utf-8")


def timeseries_columns(robot: Robot, corrections: list[str],
                       plan_extra: tuple[str, ...] = ()) -> list[str]:
    """The columns of timeseries.csv, in order; `plan_extra` names more plan columns
    (`plan.<name>`) after the planned pose (walking adds each leg's stance)."""
    cols = ["time_s"] + [f"plan.{a}_deg" for a in AXES] + [f"plan.{v}_m" for v in "xyz"]
    cols += [f"plan.{name}" for name in plan_extra]
    for c in corrections:
        cols += [f"{c}.{a}_deg" for a in AXES] + [f"{c}.{v}_m" for v in "xyz"]
        cols += [f"{c}.{name}_rad" for name in robot.joint_names]
    return cols


def write_timeseries(path: pathlib.Path, robot: Robot, logs: dict[str, Any],
                     plan_extra: dict[str, np.ndarray] | None = None) -> None:
    """timeseries.csv: the plan, then each correction's measured attitude, COG and joint
    command, one row per sample. `logs` hold `times`, `plan_euler`, `plan_positions`,
    `euler`, `p_WB` and `q_cmd` (an experiment's or a walk's `Recording`); `plan_extra`
    maps more plan column names to (K,) values."""
    plan_extra = plan_extra or {}
    first = next(iter(logs.values()))
    for log in logs.values():
        if not np.array_equal(log.times, first.times):
            raise AssertionError("corrections were sampled at different times")
    blocks = [first.times[:, None], np.degrees(first.plan_euler), first.plan_positions]
    blocks += [np.asarray(values, dtype=float)[:, None] for values in plan_extra.values()]
    for log in logs.values():
        blocks += [np.degrees(log.euler), log.p_WB, log.q_cmd.reshape(len(log.times), -1)]
    header = ",".join(timeseries_columns(robot, list(logs), tuple(plan_extra)))
    np.savetxt(path, np.hstack(blocks), delimiter=",", header=header, comments="", fmt="%.10g")


def _write_log(path: pathlib.Path, logs: dict[str, Recording],
               reference: Recording | None = None) -> None:
    save_npz(path, {**logs, **({REFERENCE_PREFIX: reference} if reference is not None else {})})


def _fmt(x: float | None, digits: int = 4) -> str:
    if x is None:
        return "-"
    return f"{x:.{digits}f}"


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{x:.1f}"


def _report_md(metrics: dict[str, Any], wall_s: float) -> str:
    sc, rb = metrics["scenario"], metrics["robot"]
    corr = metrics["corrections"]
    names = list(corr)
    lines = [f"# Experiment: scenario `{sc['name']}` on robot `{rb['name']}`", ""]
    if metrics.get("warnings"):
        lines += ["> **Warning: this run's numbers are doubtful.**", ">"]
        lines += [f"> - {w}" for w in metrics["warnings"]]
        lines.append("")
    lines += ["The paper's experiment (section 3) in MuJoCo: the body is moved from the start to the goal "
              "pose with each foot correction, and the attitude measured by the (simulated) attitude "
              "sensor is compared with the plan. Definitions: `docs/experiment.md`.", ""]
    lines += ["## Settings", "",
              "| setting | value |", "| --- | --- |",
              f"| motion | {sc['duration_s']:g} s, profile `{sc['profile']}`, rotation `{sc['rotation']}` |",
              f"| control | {sc['control_rate_Hz']:g} Hz, {sc['physics_steps_per_control']} physics steps of "
              f"{sc['timestep_s']:g} s each ({sc['integrator']}), servo setpoint `{sc['servo_setpoint']}`; "
              "feed-forward velocity by central differences |",
              f"| contact | `{sc['contact']}`"
              + (f" ({sc['noslip_iterations']} no-slip iterations, tolerance {sc['noslip_tolerance']:g})"
                 if sc['contact'] == 'noslip' else "") + " |",
              f"| settle / hold | {sc['settle_s']:g} s / {sc['hold_s']:g} s |",
              f"| feet | {rb['foot_shape']}, R = {rb['foot_radius_m'] * 1e3:g} mm |",
              f"| servos | kp {rb['servo']['kp_Nm_per_rad']:g} N m/rad, damping "
              f"{rb['servo']['damping_Nms_per_rad']:g} N m s/rad, armature {rb['servo']['armature_kgm2']:g} "
              f"kg m^2, max {rb['servo']['max_torque_Nm']:g} N m |",
              f"| friction | {sc['friction'][0]:g} (tangential) |",
              f"| IMU | noise {sc['imu_noise_deg']} deg, bias {sc['imu_bias_deg']} deg, seed {sc['imu_seed']} |",
              f"| corrections | {', '.join(names)} |", ""]

    if any("reduction_vs_none" in b for b in corr.values()):
        floor = "point_foot_reference" in metrics
        lines += ["## Attitude error reduction against `none` (%)", "",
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
            cells = [" / ".join(_pct(r["mean_abs_percent"][a]) for a in AXES),
                     " / ".join(_pct(fr.get(a)) for a in AXES) if floor else "- (point feet)"]
            cells += [" / ".join(_pct(r[k][a]) for a in AXES) for k in ("rms_percent", "final_percent")]
            cells.append(" / ".join(_pct(rr["rms_percent"][a]) for a in AXES))
            lines.append(f"| `{c}` | " + " | ".join(cells) + " |")
        p = PAPER_REDUCTION_PERCENT
        lines += [f"| the paper (hardware, its correction) | {p['heading']} / {p['roll']} / {p['pitch']} | - | - | - | - |",
                  ""]

    lines += ["## Attitude errors over the motion (deg)", "",
              "error = measured - plan, paper convention. `final` is signed.", "",
              "| correction | axis | mean abs | RMS | max abs | final | RMS rel. to settled start | settled start |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        for a in AXES:
            s, s_rel = b["attitude"]["motion"][a], b["attitude_relative_to_settled_start"]["motion"][a]
            lines.append(f"| `{c}` | {a} | {_fmt(s['mean_abs_deg'])} | {_fmt(s['rms_deg'])} | "
                         f"{_fmt(s['max_abs_deg'])} | {_fmt(b['attitude']['final_deg'][a])} | "
                         f"{_fmt(s_rel['rms_deg'])} | {_fmt(b['settled_start_deg'][a])} |")
    if "point_foot_reference" in metrics:
        ref = metrics["point_foot_reference"]["attitude"]
        for a in AXES:
            st = ref["motion"][a]
            lines.append(f"| point-foot reference | {a} | {_fmt(st['mean_abs_deg'])} | {_fmt(st['rms_deg'])} | "
                         f"{_fmt(st['max_abs_deg'])} | {_fmt(ref['final_deg'][a])} | - | - |")
        lines += ["", "RMS of e_c - e_point over the motion (deg, heading / roll / pitch): " + "; ".join(
            f"`{c}` " + " / ".join(_fmt(b["attitude_excess_over_point_foot_rms_deg"][a]) for a in AXES)
            for c, b in corr.items())]
    lines += ["", "During the hold (RMS, deg): " + "; ".join(
        f"`{c}` " + " / ".join(_fmt(b["attitude"]["hold"][a]["rms_deg"]) for a in AXES)
        for c, b in corr.items()), ""]

    lines += ["## Body position error (m)", "",
              "| correction | mean | RMS | max | final | final x / y / z | RMS rel. to settled start |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        p = b["position"]
        lines.append(f"| `{c}` | {_fmt(p['motion']['mean_m'], 5)} | {_fmt(p['motion']['rms_m'], 5)} | "
                     f"{_fmt(p['motion']['max_m'], 5)} | {_fmt(p['final_m'], 5)} | "
                     + " / ".join(_fmt(v, 5) for v in p["final_xyz_m"])
                     + f" | {_fmt(b['position_relative_to_settled_start']['motion']['rms_m'], 5)} |")
    lines.append("")

    lines += ["## Feet (over the motion)", "",
              f"Unloaded: normal force below {UNLOADED_N:g} N. Tangential: sum over feet of |friction force| "
              "(mean), the magnitude of their vector sum (net, what moves the body), and the difference "
              "(internal: legs fighting each other). Travel: path length of the contact point on the "
              "ground; slip: integral of the foot's material-point speed at the contact (0 when rolling).", "",
              "| correction | min load (N) | unloaded share (%) | tangential sum / net / internal (N) |"
              " contact travel max (mm) | slip max (mm) | peak torque (N m) | saturated (%) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c, b in corr.items():
        ct, tq = b["contacts"], b["torques"]
        travel = max(v for v in ct["contact_travel_m"].values())
        slip = max(v for v in ct["slip_distance_m"].values())
        lines.append(f"| `{c}` | {ct['min_normal_force_any_N']:.2f} | {100 * ct['unloaded_share_any']:.1f} | "
                     f"{ct['tangential_sum_mean_N']:.2f} / {ct['tangential_net_mean_N']:.2f} / "
                     f"{ct['tangential_internal_mean_N']:.2f} | {1e3 * travel:.2f} | {1e3 * slip:.2f} | "
                     f"{max(tq['peak_abs_Nm'].values()):.2f} | {100 * tq['saturated_share']:.1f} |")
    lines += ["", "Minimum load per foot (N):", "",
              "| correction | " + " | ".join(next(iter(corr.values()))["contacts"]["min_normal_force_N"]) + " |",
              "| --- |" + " --- |" * len(next(iter(corr.values()))["contacts"]["min_normal_force_N"])]
    for c, b in corr.items():
        lines.append(f"| `{c}` | " + " | ".join(f"{v:.2f}" for v in b["contacts"]["min_normal_force_N"].values())
                     + " |")
    lines.append("")

    fig = metrics.get("figures", {})
    lines += ["## Figures", "",
              f"Attitude against the plan (paper Figure 6); panels (d-f) show error2 = |none - plan|, "
              f"error3 = |{fig.get('attitude', {}).get('error_panels_correction')} - plan| and error1 = "
              "error2 - error3.", "", "![attitude](attitude.png)", "",
              f"The `{fig.get('snapshots', {}).get('correction')}` run every 0.5 s (paper Figure 5), "
              f"drawn by: {fig.get('snapshots', {}).get('method')}.", "", "![snapshots](snapshots.png)", "",
              "Joint tracking error (measured - commanded) and servo torque, per joint and leg, for "
              + " and ".join(f"`{c}`" for c in fig.get("joints", {}).get("corrections", [])) + ".", "",
              "![joints](joints.png)", "",
              "Foot forces: the load on each foot and the share of friction it uses, per correction.", "",
              "![feet](feet.png)", ""]

    warnings = {c: b["mujoco_warnings"] for c, b in corr.items() if b["mujoco_warnings"]}
    lines += ["## Notes", "",
              f"- Settling: " + "; ".join(
                  f"`{c}` still after {_fmt(b['settle']['still_after_s'], 3)} s" for c, b in corr.items()),
              f"- MuJoCo warnings: {warnings if warnings else 'none'}.",
              f"- Wall time of this run: {wall_s:.1f} s (not in metrics.json, which depends on the inputs only).",
              "- Files: `metrics.json` (every number), `timeseries.csv` (plan and measured attitude and "
              "position, joint commands), `log.npz` (every sampled array), `robot.toml` and "
              "`scenario.toml` (the inputs, to repeat the run).", "",
              "Repeat: `hexapose experiment --robot robot.toml --scenario scenario.toml`", ""]
    return "\n".join(lines)


def write_run_folder(out: pathlib.Path, robot: Robot, scenario: Scenario,
                     logs: dict[str, Recording], metrics: dict[str, Any], wall_s: float,
                     reference: Recording | None = None) -> None:
    """Write every file of `RUN_FILES` but the figures (already drawn) into `out`;
    `reference`, the point-foot reference run, goes into log.npz."""
    write_json(out / "metrics.json", metrics)
    write_timeseries(out / "timeseries.csv", robot, logs)
    _write_log(out / "log.npz", logs, reference)
    (out / "robot.toml").write_text(robot.spec.text, encoding="utf-8")
    (out / "scenario.toml").write_text(scenario.text, encoding="utf-8")
    (out / "report.md").write_text(_report_md(metrics, wall_s), encoding="utf-8")
    write_run_mcap(out, {**logs, **({REFERENCE_PREFIX: reference} if reference is not None else {})}, robot)


# --- summaries ----------------------------------------------------------------------------


def summary_table(metrics: dict[str, Any], wall_s: float = 0.0):
    """Per correction: RMS attitude errors (deg), reductions (mean |e|, the paper's, %),
    minimum foot load and the share of time a foot was unloaded."""
    from rich.table import Table

    sc, rb = metrics["scenario"], metrics["robot"]
    p = PAPER_REDUCTION_PERCENT
    table = Table(title=f"{sc['name']} on {rb['name']} ({rb['foot_shape']} R = {rb['foot_radius_m'] * 1e3:g} mm, "
                        f"kp {rb['servo']['kp_Nm_per_rad']:g})",
                  caption=f"red. = 1 - mean|e_c|/mean|e_none| over the motion (the paper's) / floor-referenced, "
                          f"1 - rms(e_c - e_point)/rms(e_none - e_point); the paper: "
                          f"{p['heading']} / {p['roll']} / {p['pitch']} %"
                          + (f"; {wall_s:.1f} s wall" if wall_s else ""))
    table.add_column("correction")
    for a in AXES:
        table.add_column(f"RMS {a}\n(deg)", justify="right")
    for a in AXES:
        table.add_column(f"red. {a}\n(%)", justify="right")
    table.add_column("min load\n(N)", justify="right")
    table.add_column(f"unloaded\n(% time)", justify="right")
    for c, b in metrics["corrections"].items():
        rms = [f"{b['attitude']['motion'][a]['rms_deg']:.4f}" for a in AXES]
        red = b.get("reduction_vs_none", {}).get("mean_abs_percent", {})
        floor = b.get("reduction_floor_referenced_percent", {})
        reds = [(_pct(red.get(a)) + (f" / {_pct(floor.get(a))}" if floor else "")) if red else "-"
                for a in AXES]
        ct = b["contacts"]
        table.add_row(c, *rms, *reds, f"{ct['min_normal_force_any_N']:.2f}",
                      f"{100 * ct['unloaded_share_any']:.1f}")
    return table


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
                          *(_pct(row["reduction_mean_abs_percent"].get(a)) if row["reduction_mean_abs_percent"]
                            else "-" for a in AXES),
                          f"{row['min_normal_force_any_N']:.2f}")
    return table
