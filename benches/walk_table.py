"""Regenerates the table of simulated walks in docs/walking.md: every gait, straight and on a
curve, at two speeds, and the tilted-body walk, each simulated with the chosen corrections.

Regenerates only the part of the file between the marker comments

    <!-- walk-table:begin -->
    <!-- walk-table:end -->

(appended at the end, markers and all, when the file has none). Each walk is 0.6 m on the
default robot at the defaults of `hexapose walk` (1 s cycle, 30 mm step, 1 kHz, the
simulator's defaults) but for the speeds and turn rates below; the wave gait walks slower,
because its 1/6-cycle swings move its joints fastest (on the curve at 0.03 m/s the
controller's speed limit refuses it: its row says so). The tilted walk is the paper's posture change (to 0.22 m, heading / roll /
pitch 5 / 8 / 5 deg in 4 s from t = 0) while walking straight, tripod, 0.05 m/s, 15 mm step.
The spread is the range (least .. most) over the walks of a group: a gait's two speeds, straight
or on the curve, and every gait's.

    python benches/walk_table.py [--corrections none,paper,holonomic,rolling] [--jobs 2] [--json out.json]
        [--doc docs/walking.md] [--only tripod-0.05-4] [--from-json out.json] [--sag] [--robot paper-hexapod-point]
        [--floor-json point.json] [--sag-handover 0.03]

--sag walks every row with the servos' sag compensated (`simulate_walk(..., sag=True)`,
docs/controller.md "Sag compensation") and writes docs/walking.md's sag table (between
`<!-- sag-table:begin -->` and `<!-- sag-table:end -->`): `none` against `rolling`, and with
--floor-json the point feet's drift from a former run

    python benches/walk_table.py --sag --robot paper-hexapod-point --corrections none --json point.json
    python benches/walk_table.py --sag --corrections none,rolling --floor-json point.json

--sag-handover S walks them with the robot file's `[controller.sag] handover = S` (the doc is
not written).

One simulation of a 0.6 m walk at 0.05 m/s takes about 15-25 s on a 2-core machine.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
BEGIN, END = "<!-- walk-table:begin -->", "<!-- walk-table:end -->"
SAG_BEGIN, SAG_END = "<!-- sag-table:begin -->", "<!-- sag-table:end -->"
DISTANCE_M = 0.6
SPEEDS_M_S = {"tripod": (0.03, 0.05), "ripple": (0.03, 0.05), "wave": (0.02, 0.03)}
TURNS_DEG_S = (0.0, 4.0)
TILTED = "tilted"


def walks() -> list[dict[str, Any]]:
    """Every walk of the table: name, gait, forward speed m/s, turn deg/s, tilted or not."""
    out = [{"name": f"{g}-{v:g}-{w:g}", "gait": g, "speed": v, "turn": w, "tilted": False}
           for g, speeds in SPEEDS_M_S.items() for v in speeds for w in TURNS_DEG_S]
    out.append({"name": TILTED, "gait": "tripod", "speed": 0.05, "turn": 0.0, "tilted": True})
    return out


def simulate(job: tuple[dict[str, Any], str]) -> dict[str, Any]:
    """One walk with one correction: its metrics block (walking/metrics.py) and wall time."""
    import hexapose
    from hexapose.options import load_scenario as _load_scenario
    from hexapose.sim import ImuSettings, SimSettings
    from hexapose.cli.walk import posture_from_scenario
    from hexapose.walking.metrics import compute_walk_metrics
    from hexapose.walking.runner import DEFAULT_HOLD_S, DEFAULT_SETTLE_S, make_plan, simulate_walk

    walk, correction, sag, robot_name, handover = job
    wall0 = time.perf_counter()
    robot = hexapose.Robot.packaged(robot_name) if robot_name else hexapose.Robot.default()
    if handover:
        robot = with_sag_handover(robot, handover)
    kwargs: dict[str, Any] = dict(gait=walk["gait"], distance=DISTANCE_M,
                                  velocity=(walk["speed"], 0.0, math.radians(walk["turn"])),
                                  check=[correction])
    if walk["tilted"]:
        kwargs.update(step_height=0.015, posture=posture_from_scenario(robot, _load_scenario("paper")[0]))
    try:
        plan, _ = make_plan(robot, **kwargs)
    except hexapose.HexaposeError as exc:
        # the walk cannot be done as asked: its row says why (the message after the instant)
        why = str(exc).split("): ", 1)[-1].split(";")[0]
        if isinstance(exc, hexapose.SpeedLimitError):
            why = f"above the controller's speed limit, {100 * exc.share:.1f} % of the velocity passes"
        return {"walk": walk["name"], "correction": correction, "refused": why, "wall_s": time.perf_counter() - wall0}
    log = simulate_walk(robot, plan, correction, sag=sag)
    m = compute_walk_metrics(robot, plan, {correction: log}, SimSettings(), ImuSettings(),
                             DEFAULT_SETTLE_S, DEFAULT_HOLD_S)
    return {"walk": walk["name"], "correction": correction, "metrics": m["corrections"][correction],
            "plan_distance_m": m["plan"]["distance_m"], "wall_s": time.perf_counter() - wall0}


def with_sag_handover(robot: Any, handover_s: float) -> Any:
    """`robot` with `[controller.sag] handover = handover_s` added to its robot file (the
    feed-forward's hand-over ramp, docs/controller.md "Sag compensation")."""
    import hexapose
    from hexapose.robot_file import parse_robot_toml

    text = robot.spec.source.read_text()
    return hexapose.Robot(parse_robot_toml(text + f"\n[controller.sag]\nhandover = {handover_s!r}\n", str(robot.spec.source)))


def _row_values(block: dict[str, Any]) -> dict[str, float]:
    slip, contacts = block["stance_slip"], block["contacts"]
    total = contacts["slip_distance_total_m"]
    worst_unloaded = max(v for v in contacts["unloaded_share_per_foot"].values() if v is not None)
    swing = [v for v in contacts["swing_loaded_share_per_foot"].values() if v is not None]
    return {"heading": block["heading_drift_deg_per_m"],
            "lateral": 1e3 * block["lateral_drift_m_per_m"],
            "along": 1e3 * block["along_track_error_m_per_m"],
            "slip": 1e3 * total,
            "slip_ends": 100.0 * slip["slip_at_stance_ends_m"] / total if total > 0 else 0.0,
            "swing_loaded": 100.0 * sum(swing) / len(swing),
            "unloaded": 100.0 * worst_unloaded}


COLUMNS = [("heading", "heading drift (deg/m)", "{:+.3f}"),
           ("lateral", "lateral (mm/m)", "{:+.2f}"),
           ("along", "along-track (mm/m)", "{:+.1f}"),
           ("slip", "slip, all feet (mm)", "{:.2f}"),
           ("slip_ends", "of it at stance ends (%)", "{:.0f}"),
           ("swing_loaded", "swing samples loaded (%)", "{:.1f}"),
           ("unloaded", "worst foot unloaded (% of stance)", "{:.1f}")]


def _describe(walk: dict[str, Any]) -> str:
    if walk["tilted"]:
        return "tripod, tilted 5/8/5 deg at 0.22 m, 0.05 m/s straight, 15 mm step"
    path = "straight" if walk["turn"] == 0 else f"curve {walk['turn']:g} deg/s"
    return f"{walk['gait']}, {walk['speed']:g} m/s, {path}"


def _range(values: list[float], fmt: str) -> str:
    return f"{fmt.format(min(values))} .. {fmt.format(max(values))}"


def markdown(results: list[dict[str, Any]], corrections: list[str]) -> str:
    by = {(r["walk"], r["correction"]): _row_values(r["metrics"]) for r in results if "refused" not in r}
    refused = {(r["walk"], r["correction"]): r["refused"] for r in results if "refused" in r}
    table = walks()
    head = "| walk | correction | " + " | ".join(c[1] for c in COLUMNS) + " |"
    lines = ["Generated by `python benches/walk_table.py` (" + ", ".join(f"`{c}`" for c in corrections)
             + "); each walk 0.6 m on the default robot, simulator defaults, one run each.", "",
             head, "|" + " --- |" * (len(COLUMNS) + 2)]
    for w in table:
        for c in corrections:
            v = by.get((w["name"], c))
            if (w["name"], c) in refused:
                lines.append(f"| {_describe(w)} | `{c}` | refused: {refused[(w['name'], c)]} |" + " |" * (len(COLUMNS) - 1))
            if v is not None:
                lines.append(f"| {_describe(w)} | `{c}` | " + " | ".join(f.format(v[k]) for k, _, f in COLUMNS) + " |")
    lines += ["", "Spread: the range (least .. most) over the walks of each group (the walks above).", "",
              "| walks | correction | " + " | ".join(c[1] for c in COLUMNS) + " |",
              "|" + " --- |" * (len(COLUMNS) + 2)]
    groups = []
    for turn in TURNS_DEG_S:
        path = "straight" if turn == 0 else f"curve {turn:g} deg/s"
        groups += [(f"{g}, {path}, both speeds", [w["name"] for w in table if w["gait"] == g and w["turn"] == turn
                                                   and not w["tilted"]]) for g in SPEEDS_M_S]
        groups.append((f"every gait, {path}", [w["name"] for w in table if w["turn"] == turn and not w["tilted"]]))
    for label, names in groups:
        for c in corrections:
            rows = [by[(n, c)] for n in names if (n, c) in by]
            if rows:
                lines.append(f"| {label} | `{c}` | "
                             + " | ".join(_range([r[k] for r in rows], f) for k, _, f in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def sag_markdown(results: list[dict[str, Any]], floor: list[dict[str, Any]] | None) -> str:
    """The sag-compensated table of docs/walking.md: each walk's heading drift with `none`
    and `rolling` to 1e-4 deg/m, whether `rolling` drifts no more than `none` (|drift|), and,
    from `floor` (a `--sag --robot paper-hexapod-point --corrections none` run's --json), the
    point feet's drift: the floor no foot correction changes."""
    heading = {(r["walk"], r["correction"]): r["metrics"]["heading_drift_deg_per_m"] for r in results if "metrics" in r}
    points = {r["walk"]: r["metrics"]["heading_drift_deg_per_m"] for r in floor or [] if "metrics" in r}
    refused = {r["walk"] for r in results if "refused" in r}
    head = "| walk | `none` | `rolling` | `rolling` no worse than `none` |" + (" point feet |" if floor else "")
    lines = ["Generated by `python benches/walk_table.py --sag --corrections none,rolling"
             + (" --floor-json point.json`" if floor else "`")
             + " (heading drift, deg/m, sag compensated; each walk 0.6 m on the default robot, one run each).", "",
             head, "|" + " --- |" * (4 + bool(floor))]
    for w in walks():
        name = w["name"]
        if name in refused:
            cell = (f" {points[name]:+.4f} |" if name in points else " refused |") if floor else ""
            lines.append(f"| {_describe(w)} | refused | refused | |" + cell)
            continue
        n, r = heading.get((name, "none")), heading.get((name, "rolling"))
        if n is None or r is None:
            continue
        verdict = "yes" if abs(r) <= abs(n) else f"no, by {abs(r) - abs(n):.4f}"
        row = f"| {_describe(w)} | {n:+.4f} | {r:+.4f} | {verdict} |"
        if floor:
            row += f" {points[name]:+.4f} |" if name in points else " |"
        lines.append(row)
    return "\n".join(lines) + "\n"


def write_doc(doc: Path, text: str, begin: str = BEGIN, end: str = END) -> None:
    old = doc.read_text() if doc.exists() else ""
    block = f"{begin}\n{text}{end}"
    if begin in old and end in old:
        new = old[:old.index(begin)] + block + old[old.index(end) + len(end):]
    else:
        new = old.rstrip("\n") + "\n\n" + block + "\n"
    doc.write_text(new)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corrections", default="none,paper,holonomic,rolling")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", type=Path, help="also write every walk's metrics here")
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "walking.md")
    ap.add_argument("--from-json", type=Path, help="write the table from a former --json, simulating nothing")
    ap.add_argument("--only", help="comma-separated walk names (e.g. tripod-0.05-4, tilted); the doc is not written")
    ap.add_argument("--sag", action="store_true",
                    help="the servos' sag compensated on every walk (writes the doc's sag table, between its own markers)")
    ap.add_argument("--floor-json", type=Path,
                    help="with --sag: a former `--sag --robot paper-hexapod-point --corrections none --json` run, the point feet's column")
    ap.add_argument("--robot", help="a packaged robot's name instead of the default (the doc is not written)")
    ap.add_argument("--sag-handover", type=float, default=0.0,
                    help="s, the robot file's [controller.sag] handover for every walk (with --sag)")
    args = ap.parse_args(argv)
    corrections = [c.strip() for c in args.corrections.split(",") if c.strip()]
    chosen = walks()
    if args.only:
        names = set(args.only.split(","))
        chosen = [w for w in chosen if w["name"] in names]
    jobs = [(w, c, args.sag, args.robot, args.sag_handover) for w in chosen for c in corrections]
    results = []
    if args.from_json:
        results = [r for r in json.loads(args.from_json.read_text()) if r["correction"] in corrections]
        jobs = []
    with multiprocessing.Pool(max(1, min(args.jobs, len(jobs) or 1))) as pool:
        for r in pool.imap_unordered(simulate, jobs):
            if "refused" in r:
                print(f"{r['walk']:>16} {r['correction']:>9}: refused: {r['refused']}", file=sys.stderr, flush=True)
                results.append(r)
                continue
            v = _row_values(r["metrics"])
            print(f"{r['walk']:>16} {r['correction']:>9}: heading {v['heading']:+.3f} deg/m, slip {v['slip']:.2f} mm, "
                  f"swing loaded {v['swing_loaded']:.1f} % ({r['wall_s']:.0f} s)", file=sys.stderr, flush=True)
            results.append(r)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    text = markdown(results, corrections)
    print(text)
    if args.only or args.robot or args.sag_handover:
        return 0
    if args.sag:
        floor = json.loads(args.floor_json.read_text()) if args.floor_json else None
        sag_text = sag_markdown(results, floor)
        print(sag_text)
        write_doc(args.doc, sag_text, SAG_BEGIN, SAG_END)
    else:
        write_doc(args.doc, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
