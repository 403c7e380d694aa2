"""The one report path: what every kind of run (the experiment, the walk, the hardware run, the
drive) writes into its run folder from its `Recording`s and its metrics.

- `write_run_folder`: metrics.json, report.md, the exports of the recordings
  (`export_recordings`: log.npz, and the place where every other export of a Recording is
  written), and the run's input files;
- `report_md`: report.md's frame, the same for every kind: the title, the warnings block
  (`run_warnings`: servos at their torque limit, slipping feet; it is the first thing after the
  title whenever the numbers are doubtful), what the run is, a settings table, then the
  sections: the kind's own (the experiment's reductions, the walk's drift, the run's ending)
  and the shared ones, made here from the shared metrics (`hexapose.metrics`):
  `attitude_section`, `position_section`, `feet_section`, then the figures and the notes;
- `summary_table`: the one-screen table (rich) of a run, its shared columns (attitude RMS, the
  feet) and the kind's own.

A new kind of run fills a Recording, calls the shared metrics and writes its folder here; it
only adds what it alone measures.
"""

from __future__ import annotations

import json
import math
import pathlib
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from .metrics import AXES, UNLOADED_N
from .outputs import replacing, write_text
from .recording import Recording, save_npz
from .robot import Robot

__all__ = ["simulation_notes", "write_run_folder", "export_recordings", "timeseries_columns", "write_timeseries", "write_json", "jsonable", "report_md", "Figure",
           "run_warnings", "warnings_block", "table", "attitude_section", "position_section",
           "feet_section", "figures_section", "summary_table", "Column", "fmt", "pct",
           "SATURATION_WARNING_SHARE", "SLIP_WARNING_M", "EXPORT_FILES"]

SATURATION_WARNING_SHARE = 0.01
"""A run whose servos sit at their torque limit for more than this share of the samples is
flagged at the top of report.md: a saturated servo does not hold its command, so the attitude
errors then measure the servos, not the correction (the default robot: 0 %)."""
SLIP_WARNING_M = 0.003
"""m: a foot that slips more than this over the motion is flagged at the top of report.md:
the corrections assume feet that roll without slipping (the default robot's body move: at most
0.6 mm)."""
EXPORT_FILES = ("log.npz", "log.mcap")
"""The files `export_recordings` writes (log.mcap last, and only when it could be written)."""


# --- files ---------------------------------------------------------------------------------


def jsonable(x: Any) -> Any:
    """`x` with numpy scalars made plain and non-finite floats made None (JSON has no NaN)."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def write_json(path: pathlib.Path, data: dict[str, Any]) -> None:
    # the text first (a NaN or a bad value fails here), then one atomic write: a failure
    # leaves the previous file
    write_text(path, json.dumps(jsonable(data), indent=2, allow_nan=False) + "\n")


def export_recordings(out: pathlib.Path, recordings: dict[str, Recording], robot: Robot | None = None,
                      mcap: bool = True, npz: bool = True,
                      before: Callable[[str], None] | None = None) -> list[str]:
    """Every export of the run's recordings (keyed by name: the correction, or a reference
    run) into `out`; the files written. log.npz (`recording.save_npz`) for every kind of run
    unless `npz` is False, then log.mcap (`mcap_export.write_run_mcap`, Foxglove's schemas,
    the robot's URDF attached when `robot` is given) unless `mcap` is False (a quick first
    write that a second one completes; or each written by its own worker process). A failed
    log.mcap is one warning line, never a lost folder. `before(name)` is told each file's name
    before it is written (a progress line)."""
    from .mcap_export import write_run_mcap

    tell = before or (lambda name: None)
    written = []
    if npz:
        tell("log.npz")
        save_npz(out / "log.npz", recordings)
        written.append("log.npz")
    if mcap:
        tell("log.mcap")
    if mcap and write_run_mcap(out, recordings, robot) is not None:
        written.append("log.mcap")
    return written


def write_run_folder(out: pathlib.Path, recordings: dict[str, Recording], metrics: dict[str, Any],
                     report: str, inputs: dict[str, str] | None = None,
                     json_files: dict[str, dict[str, Any]] | None = None,
                     metrics_file: str = "metrics.json", robot: Robot | None = None,
                     mcap: bool = True, before: Callable[[str], None] | None = None) -> list[str]:
    """Write a run folder's shared files into `out` (created): `metrics_file` (metrics.json),
    report.md, the exports of `recordings` (`export_recordings`; none if empty), `inputs`
    (file name -> text: the robot file, the scenario, verbatim) and `json_files` (file name
    -> data: plan.json). The figures are drawn before (`hexapose.figures.run_figures`), so
    that report.md and metrics.json name them; the exports come last, the slow part
    (`robot`, `mcap` and `before` as in `export_recordings`). Returns the files written."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    write_json(out / metrics_file, metrics)
    written.append(metrics_file)
    for name, data in (json_files or {}).items():
        write_json(out / name, data)
        written.append(name)
    for name, text in (inputs or {}).items():
        write_text(out / name, text)
        written.append(name)
    write_text(out / "report.md", report)
    written.append("report.md")
    if recordings:  # the exports last: the slow part, and the rest stands without them
        written += export_recordings(out, recordings, robot, mcap, before=before)
    return written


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
    with replacing(path, "w") as f:
        np.savetxt(f, np.hstack(blocks), delimiter=",", header=header, comments="", fmt="%.10g")


# --- warnings ------------------------------------------------------------------------------


def run_warnings(metrics: dict[str, Any], robot: Robot) -> list[str]:
    """One line per problem that makes the run's numbers doubtful (saturated servos, slipping
    feet), with what to change; empty for a sound run. Reads each correction's shared
    `torques` and `contacts` blocks, where the run has them."""
    corr = metrics["corrections"]
    out = []
    saturated = {c: b["torques"]["saturated_share"] for c, b in corr.items()
                 if b.get("torques") and b["torques"]["saturated_share"] > SATURATION_WARNING_SHARE}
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
        if not b.get("contacts"):
            continue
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


def warnings_block(warnings: Sequence[str]) -> list[str]:
    """report.md's warning block (empty for none)."""
    if not warnings:
        return []
    return ["> **Warning: this run's numbers are doubtful.**", ">", *(f"> - {w}" for w in warnings), ""]


# --- markdown pieces -----------------------------------------------------------------------


def fmt(x: float | None, digits: int = 4, scale: float = 1.0, sign: bool = False) -> str:
    """A number for a table: `digits` decimals of x * scale ("-" for None or NaN)."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x * scale:+.{digits}f}" if sign else f"{x * scale:.{digits}f}"


def pct(x: float | None) -> str:
    return fmt(x, 1)


def table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    """A markdown table's lines."""
    return (["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
            + ["| " + " | ".join(r) + " |" for r in rows])


@dataclass(frozen=True)
class Figure:
    """A figure of report.md: its file in the run folder and what it shows."""

    file: str
    caption: str


def figures_section(figures: Sequence[Figure], out: pathlib.Path | None = None) -> list[str]:
    """The figures, each with its caption; a figure whose file is missing from `out` (if
    given) is left out."""
    shown = [f for f in figures if out is None or (out / f.file).is_file()]
    if not shown:
        return []
    lines = ["## Figures", ""]
    for f in shown:
        lines += [f.caption, "", f"![{pathlib.Path(f.file).stem}]({f.file})", ""]
    return lines


def attitude_section(motion: dict[str, dict[str, Any]], title: str, explanation: str,
                     extra_rows: Sequence[Sequence[str]] = ()) -> list[str]:
    """The attitude errors per run and axis. `motion`: name -> {"stats": the axes' stats
    (`metrics.stats_deg`), "final": axis -> signed final error deg or None, "relative":
    the axes' stats relative to the settled start or None}."""
    rows = []
    for c, m in motion.items():
        for a in AXES:
            s = m["stats"][a]
            final = (m.get("final") or {}).get(a)
            rel = (m.get("relative") or {}).get(a, {}).get("rms_deg")
            rows.append([f"`{c}`", a, fmt(s["mean_abs_deg"]), fmt(s["rms_deg"]), fmt(s["max_abs_deg"]),
                         fmt(final), fmt(rel)])
    rows += [list(r) for r in extra_rows]
    return [f"## {title}", "", explanation, "",
            *table(["correction", "axis", "mean abs", "RMS", "max abs", "final", "RMS rel. to settled start"],
                   rows), ""]


def position_section(position: dict[str, tuple[float | None, float | None, float | None]],
                     title: str = "Body position against the plan (mm)") -> list[str]:
    """name -> (RMS, max, RMS relative to the settled start) of |p_measured - p_plan|, m."""
    rows = [[f"`{c}`", fmt(rms, 2, 1e3), fmt(mx, 2, 1e3), fmt(rel, 2, 1e3)]
            for c, (rms, mx, rel) in position.items()]
    return [f"## {title}", "", *table(["correction", "RMS", "max", "RMS rel. to settled start"], rows), ""]


def _mean(values: dict[str, float | None]) -> float | None:
    v = [x for x in values.values() if x is not None]
    return sum(v) / len(v) if v else None


def _max(values: dict[str, float | None]) -> float | None:
    v = [x for x in values.values() if x is not None]
    return max(v) if v else None


def feet_section(blocks: dict[str, dict[str, Any]], legs: Sequence[str]) -> list[str]:
    """The feet (the shared `contacts` block) and the servos' torques (`torques`, where the run
    has them) per correction, then per foot."""
    lines = ["## Feet and servos (over the motion)", "",
             f"Stance: where the plan (or the controller) has the foot on the ground; in a body move "
             f"always. Unloaded: a stance foot with less than {UNLOADED_N:g} N (worst foot's share of its "
             f"stance); swing loaded: a swing foot with {UNLOADED_N:g} N or more (mean over the feet, a "
             f"late lift-off or an early touchdown). Tangential: sum over feet of |friction force| (mean), "
             f"the magnitude of their vector sum (net, what moves the body), and the difference "
             f"(internal: legs fighting each other). Travel: path length of a stance foot's contact point "
             f"on the ground; slip: the ground speed of the foot's material point at its contact, "
             f"integrated over stance (0 when rolling). Definitions: metrics.json `definitions`.", ""]
    rows = []
    for c, b in blocks.items():
        ct, tq = b.get("contacts"), b.get("torques")
        if not ct:
            continue
        rows.append([f"`{c}`", fmt(ct["min_normal_force_any_N"], 2),
                     fmt(_max(ct["unloaded_share_per_foot"]), 1, 100.0),
                     fmt(_mean(ct["swing_loaded_share_per_foot"]), 1, 100.0),
                     " / ".join(fmt(ct[k], 2) for k in ("tangential_sum_mean_N", "tangential_net_mean_N",
                                                         "tangential_internal_mean_N")),
                     fmt(_max(ct["contact_travel_m"]), 2, 1e3), fmt(ct["slip_distance_total_m"], 2, 1e3),
                     fmt(_max(ct["slip_distance_m"]), 2, 1e3),
                     fmt(max(tq["peak_abs_Nm"].values()), 2) if tq else "-",
                     fmt(tq["saturated_share"], 1, 100.0) if tq else "-"])
    if not rows:
        return []
    lines += table(["correction", "min load (N)", "unloaded max (% of stance)", "swing loaded (%)",
                    "tangential sum / net / internal (N)", "contact travel max (mm)", "slip total (mm)",
                    "slip max (mm)", "peak torque (N m)", "saturated (%)"], rows)
    for title, key, digits, scale in (("Minimum load per foot in stance (N)", "min_normal_force_N", 2, 1.0),
                                      ("Unloaded share of stance per foot (%)", "unloaded_share_per_foot", 1, 100.0),
                                      ("Contact travel per foot (mm)", "contact_travel_m", 2, 1e3),
                                      ("Slip per foot (mm)", "slip_distance_m", 2, 1e3)):
        lines += ["", f"{title}:", ""]
        lines += table(["correction", *legs],
                       [[f"`{c}`", *(fmt(b["contacts"][key].get(leg), digits, scale) for leg in legs)]
                        for c, b in blocks.items() if b.get("contacts")])
    lines.append("")
    return lines


def simulation_notes(blocks: dict[str, dict[str, Any]], warnings: Any, wall_s: float,
                     files: str) -> list[str]:
    """The notes a simulated run's report.md ends with: each run's settling, MuJoCo's warnings,
    the wall time, and `files` (what the folder's files are, after metrics.json, ending in
    what repeats the run) with the exports every folder has."""
    return ["Settling: " + "; ".join(f"`{c}` still after {fmt(b['settle']['still_after_s'], 3)} s"
                                    for c, b in blocks.items()),
            f"MuJoCo warnings: {warnings if warnings else 'none'}.",
            f"Wall time of this run: {wall_s:.1f} s (not in metrics.json, which depends on the inputs only).",
            f"Files: `metrics.json` (every number), `log.npz` (every sampled array), `log.mcap` (the same "
            f"for Foxglove: poses, joints, attitudes, contacts, the URDF attached), {files}"]


def report_md(title: str, intro: str, settings: Sequence[tuple[str, str]] | None,
              sections: Sequence[Sequence[str]], warnings: Sequence[str] = (),
              figures: Sequence[str] = (), notes: Sequence[str] = ()) -> str:
    """report.md: `# title`, the warnings block, the intro paragraph, the settings table, the
    sections (each a list of lines, in order), the figures' lines (`figures_section`) and the
    notes (a list)."""
    lines = [f"# {title}", "", *warnings_block(warnings)]
    if intro:
        lines += [intro, ""]
    if settings:
        lines += ["## Settings", "", *table(["setting", "value"], [list(r) for r in settings]), ""]
    for s in sections:
        lines += list(s)
        if s and s[-1] != "":
            lines.append("")
    lines += list(figures)
    if notes:
        lines += ["## Notes", "", *(f"- {n}" for n in notes), ""]
    return "\n".join(lines)


# --- the one-screen summary ----------------------------------------------------------------


@dataclass(frozen=True)
class Column:
    header: str
    cell: Callable[[dict[str, Any]], str]
    no_wrap: bool = False


def summary_table(metrics: dict[str, Any], title: str, caption: str,
                  columns_before: Sequence[Column] = (), columns_after: Sequence[Column] = (),
                  wall_s: float = 0.0):
    """A rich Table, one row per correction of metrics["corrections"]: the kind's
    `columns_before`, the RMS attitude errors over the motion (deg), the kind's
    `columns_after`, then the feet where the run has contacts (least stance load, worst foot's
    unloaded share, slip of the worst foot)."""
    from rich.table import Table

    corr = metrics["corrections"]
    table_ = Table(title=title, caption=caption + (f"; {wall_s:.1f} s wall" if wall_s else ""))
    table_.add_column("correction", no_wrap=True)
    shared = [Column(f"RMS {a}\n(deg)", lambda b, a=a: fmt(_motion_stats(b)[a]["rms_deg"])) for a in AXES]
    if any(b.get("contacts") for b in corr.values()):
        shared_after = [
            Column("min load\n(N)", lambda b: fmt((b.get("contacts") or {}).get("min_normal_force_any_N"), 2)),
            Column("unloaded\n(% stance)", lambda b: fmt(_max(b["contacts"]["unloaded_share_per_foot"]), 1, 100.0)
                   if b.get("contacts") else "-"),
            Column("slip max\n(mm)", lambda b: fmt(_max(b["contacts"]["slip_distance_m"]), 2, 1e3)
                   if b.get("contacts") else "-")]
    else:
        shared_after = []
    columns = [*columns_before, *shared, *columns_after, *shared_after]
    for col in columns:
        table_.add_column(col.header, justify="right", no_wrap=col.no_wrap)
    for c, b in corr.items():
        table_.add_row(c, *(col.cell(b) for col in columns))
    return table_


def _motion_stats(block: dict[str, Any]) -> dict[str, Any]:
    """The attitude stats over the motion, per axis, of a correction's block (the experiment
    keeps them under attitude.motion, the walk under attitude)."""
    a = block["attitude"]
    return a["motion"] if "motion" in a else a
