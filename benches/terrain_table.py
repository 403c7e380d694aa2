"""Regenerates the ramp and step table of docs/controller.md: every gait onto 5, 10 and 15 deg
ramps and 2 and 4 cm steps, with the perfect and the hardware-like attitude sensor side by side.

Each row is one closed-loop walk of `hexapose.drive.ramp` (`run_ramp`: `hexapose drive
--sim-time --loads` on the simulated robot, levelling on and the feet's loads in N fed to the
controller, `--flags` the contact flags instead; correction `rolling`):
0.5 s standing, 20 s walking (the ripple 30 s, the wave 55 s, `WALK_S`: every foot on the new ground and
settled; tripod and ripple at 0.05 m/s, wave at 0.035 m/s (its speed
limit without the slow landing, whatever the cycle); with the feet's loads or flags the controller lengthens the ripple's
1 s cycle to 1.5 s and the wave's to 3 s, `Limits::min_sensed_swing`), 3 s standing. Up: forward from flat ground onto the ramp or the step,
its bend or edge 8 cm ahead of the front feet. Down: the ground module builds rising ground
only (`sim/ground.py`), so the robot starts on the ramp or the step (its bend or edge 8 cm
behind the rear feet) and walks backwards off it onto the flat ground. Columns, per
sensor (perfect | hardware-like, the `paper-hardware` preset's WT901-like sensor, seed 0):

- levelled: the largest |roll|, |pitch| of the true body from 2 s after the first foot loads
  the ramp or step to the walk's end (deg);
- unloaded: the longest stretch a stance foot carried less than 1 N (ms);
- fewest: the fewest feet above 1 N at any tick of the walk;
- drift: the true heading's change per metre made good (deg/m);
- made good: the horizontal distance from the walk's start to its end (m);
- stop: the run's stop code (`completed`, or the supervisor's);
- meets: issue 17's four targets (`hexapose.drive.terrain_criteria`), in this order: levelled
  within 0.5 deg, heading drift no worse than the tripod's on the same ground (with the same
  sensor and friction), no stance foot below 1 N for longer than 25 ms, never fewer than three
  loaded feet; each "yes", "no" or "-" (not judged: never on the new ground, or no tripod row).

The friction column is the coefficient the row ran at (`--friction`, default 1) and the share
of loaded-foot time at the friction cone with each sensor; `pen.` the deepest a leg or the
body went into the terrain (mm: they collide with it, `sim/mjcf.py`, so this is MuJoCo's
contact depth).

Regenerates only the part of the file between the marker comments

    <!-- terrain-table:begin -->
    <!-- terrain-table:end -->

(appended at the end, markers and all, when the file has none).

    python benches/terrain_table.py [--jobs 2] [--flags] [--only ramp-10,step-4] [--gaits tripod,ripple,wave] [--directions up,down]
        [--sensors perfect,hardware-like] [--friction 1.0] [--shift MM] [--json out.json] [--from-json out.json]
        [--doc docs/controller.md] [--out DIR] [--no-doc]

A row (one walk, 23.5 s simulated at 200 Hz, the wave's 33.5 s) takes about 25-60 s of one core on a loaded
2-core machine; the 60 walks of the full table about 10 minutes with 2 workers.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from hexapose import options
from hexapose.drive.terrain_criteria import CRITERIA, judge, tripod_key
from hexapose.limits import CONTROLLER_RANGES
from hexapose.robot_file import GOAL_PROFILES
from hexapose.runtime.bodies import LOAD_SOURCES

ROOT = Path(__file__).resolve().parent.parent
BEGIN, END = "<!-- terrain-table:begin -->", "<!-- terrain-table:end -->"
GROUNDS = {"ramp-5": (5.0, 0.0, 0.0), "ramp-10": (10.0, 0.0, 0.0), "ramp-15": (15.0, 0.0, 0.0),
           "step-2": (0.0, 0.02, 0.0), "step-4": (0.0, 0.04, 0.0), "stones-2": (0.0, 0.0, 0.02)}
"""name: (slope deg, step height m, stones' height m: a garden path of 0.1 m paving stones, each
0 to 2 cm high, seed 0, from 8 cm ahead of the front feet for 1.2 m; walked forward only)"""
DIRECTIONS = ("up", "down")
EDGE_X = 0.35
"""m: going up, the bend or the edge this far ahead of the body (8 cm ahead of the front feet);
going down, this far behind it (8 cm behind the rear feet)"""
SHIFT_MM = 30.0
"""mm: the most `--shift` moves the new ground (the front feet stay 5 cm or more from it)"""
GAITS = ("tripod", "ripple", "wave")
SPEEDS_M_S = {"tripod": 0.05, "ripple": 0.05, "wave": 0.035}
SENSORS = ("perfect", "hardware-like")
WALK_S = {"tripod": 20.0, "ripple": 30.0, "wave": 55.0}
"""s of walking, per gait: long enough for every foot to be on the new ground and settled (2 s,
`levelled`'s) before the walk's end. The tripod and the ripple at 0.05 m/s have every foot there
by 16-18 s (the 4 cm step up: 16.0-16.6 s). The wave at 0.035 m/s, its speed limit, made 0.48-0.51
m in 20 s up the 4 cm step, its rear feet still 10.5 cm short of the face at the end (the row never
saw them climb), and on the 15 deg ramp down had its last foot off the ramp at 18.5 s, 2 s before
the end; in 30 s every foot stands on the step's top from 23.7-24.9 s. Since the slow landing is
the default (session 15) the ripple's and the wave's speed limits on sensed ground are about 3/4
and 1/2 of their commands (their swings go along in half of themselves): in 20 and 30 s several of
their rows still had a foot on the old ground at the end; the ripple walks 30 s, the wave 55 s."""


def walk_s_of(gait: str) -> float:
    """s of walking for a row of the table with this gait (`WALK_S`)."""
    return WALK_S[gait]


def jobs_of(grounds: list[str], gaits: list[str], sensors: list[str], friction: float,
            directions: list[str]) -> list[dict[str, Any]]:
    # (the stones are one path, walked forward: the ground module builds no path down onto them)
    return [{"ground": g, "direction": d, "gait": gait, "sensor": s, "friction": friction}
            for g in grounds for d in directions for gait in gaits for s in sensors
            if d == "up" or GROUNDS[g][2] == 0.0]


def walk_of(job: dict[str, Any]) -> Any:
    """The `drive.ramp.RampWalk` of one row."""
    from hexapose.drive.ramp import RampWalk

    slope, step, stones = GROUNDS[job["ground"]]
    down = job["direction"] == "down"
    # (`--shift`: the new ground that much further from the feet, the walk otherwise the same)
    edge = EDGE_X + job.get("shift_m", 0.0)
    edge = -edge if down else edge
    walk = RampWalk(correction="rolling", level=True, slope_deg=slope, ledge_height=step,
                    ramp_start=edge, ledge_start=edge, stones_height=stones, stones_start=edge,
                    gait=job["gait"], speed=(-1.0 if down else 1.0) * SPEEDS_M_S[job["gait"]],
                    sensor=job["sensor"], friction=job["friction"], loads=job.get("loads", False),
                    load_source=job.get("load_source", "contacts"),
                    goal_profile=job.get("goal_profile"), contact_load=job.get("contact_load"),
                    servos_per_tick=job.get("servos_per_tick", 0),
                    # a test's shorter walk (tests/test_terrain_criteria.py); the table's:
                    # `walk_s_of` (20 s; the ripple 30 s, the wave 55 s), 3 s
                    walk_s=job.get("walk_s", walk_s_of(job["gait"])), stand_s=job.get("stand_s", 3.0),
                    landing_lag=job.get("landing_lag"),
                    landing_share=job.get("landing_share"),
                    min_sensed_swing=job.get("min_sensed_swing"))
    return walk


def simulate(job: dict[str, Any]) -> dict[str, Any]:
    """One walk: its metrics (`drive.ramp.RampMetrics` as a dict) and wall time."""
    from dataclasses import asdict

    from hexapose.drive.ramp import run_ramp
    from hexapose.robot import Robot

    walk = walk_of(job)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(job["out"]) if job.get("out") else Path(tmp)
        name = f"{job['ground']}-{job['direction']}-{job['gait']}-{job['sensor']}-mu{job['friction']:g}"
        if job.get("shift_m"):
            name += f"-shift{job['shift_m'] * 1e3:g}mm"
        # (a walk's folder kept, `--out`, has its report and figures to look at; one in a
        # temporary folder is only measured, from its logs: a third less time)
        m = run_ramp(Robot.default(), walk, out / name, report=bool(job.get("out")))
    return {**job, "metrics": asdict(m), "wall_s": time.perf_counter() - t0}


def _cell(m: dict[str, Any] | None, met: dict[str, bool | None] | None) -> list[str]:
    if m is None or met is None:
        return ["not run"] * 7
    r, p = m["max_roll_after_2s_deg"], m["max_pitch_after_2s_deg"]
    levelled = "never on it" if r is None else f"{r:.2f} / {p:.2f}"
    meets = ", ".join("-" if met[c] is None else ("yes" if met[c] else "no") for c in CRITERIA)
    return [levelled, f"{m['longest_unloaded_s'] * 1e3:.0f}", str(m["fewest_loaded_feet"]),
            f"{m['heading_drift_deg_per_m']:+.2f} ({m.get('heading_wobble_deg', math.nan):.1f})", f"{m['walked_m']:.2f}", f"`{m['code']}`", meets]


def criteria(results: list[dict[str, Any]]) -> list[dict[str, bool | None]]:
    """Each row's `terrain_criteria.judge`, in the order of `results` (the drift against the
    tripod's row on the same ground, sensor and friction among `results`)."""
    by_key = {(r["ground"], r.get("direction", "up"), r["gait"], r["sensor"], r["friction"]): r["metrics"]
              for r in results}
    return [judge(r["metrics"], by_key.get(tripod_key(r))) for r in results]


def table(results: list[dict[str, Any]], sensors: list[str]) -> str:
    rows: dict[tuple[str, str, str, float], dict[str, dict[str, Any]]] = {}
    met: dict[tuple[str, str, str, float, str], dict[str, bool | None]] = {}
    for r, judged in zip(results, criteria(results)):
        key = (r["ground"], r.get("direction", "up"), r["gait"], r["friction"])
        rows.setdefault(key, {})[r["sensor"]] = r["metrics"]
        met[(*key, r["sensor"])] = judged
    cols = ["levelled roll / pitch deg", "longest stance foot < 1 N ms", "fewest loaded feet",
            "heading drift deg/m (wobble deg)", "made good m", "stop", "meets: levelled, drift, 25 ms, 3 feet"]
    head = ["ground", "gait", "friction (at the cone)", "pen. mm"]
    for s in sensors:
        head += [f"{c} ({s})" for c in cols]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    order = list(GROUNDS)
    for (ground, direction, gait, mu), by in sorted(
            rows.items(), key=lambda kv: (order.index(kv[0][0]), DIRECTIONS.index(kv[0][1]),
                                          GAITS.index(kv[0][2]), kv[0][3])):
        slope, step, stones = GROUNDS[ground]
        what = (f"{slope:g} deg ramp {direction}" if slope else f"{step * 100:g} cm step {direction}" if step
                else f"stones 0-{stones * 100:g} cm")
        cone = " / ".join(f"{100 * by[s]['friction_at_cone_share']:.0f} %" if s in by else "-" for s in sensors)
        pen = max(by[s]["limb_terrain_penetration_m"] for s in by) * 1e3
        line = [what, gait, f"{mu:g} ({cone})", f"{pen:.1f}"]
        for s in sensors:
            line += _cell(by.get(s), met.get((ground, direction, gait, mu, s)))
        lines.append("| " + " | ".join(line) + " |")
    return "\n".join(lines)


def write_doc(doc: Path, text: str) -> None:
    old = doc.read_text(encoding="utf-8")
    block = f"{BEGIN}\n{text}\n{END}"
    if BEGIN in old and END in old:
        a, b = old.index(BEGIN), old.index(END) + len(END)
        new = old[:a] + block + old[b:]
    else:
        new = old.rstrip("\n") + "\n\n" + block + "\n"
    doc.write_text(new, encoding="utf-8")


# the controller's own ranges (hexapose.limits, as the robot file's [controller] has them), so
# that a share of NaN or 1e308 is one line here, not a traceback from every worker
_LANDING_LAG_S = options.in_range(0.0, CONTROLLER_RANGES["landing_lag_ms"][1] * 1e-3, "s",
                                  "CONTROLLER_RANGES['landing_lag_ms']")
_LANDING_SHARE = options.in_range(*CONTROLLER_RANGES["landing_share"], "of the swing", "CONTROLLER_RANGES['landing_share']")
_CONTACT_LOAD_N = options.in_range(*CONTROLLER_RANGES["contact_load_n"], "N", "CONTROLLER_RANGES['contact_load_n']")


def _shift_mm(text: str) -> float:
    value = options.finite_float(text)
    if not -SHIFT_MM <= value <= SHIFT_MM:
        raise argparse.ArgumentTypeError(f"{value:g} mm is outside -{SHIFT_MM:g} .. {SHIFT_MM:g} mm "
                                         "(the new ground 5 to 11 cm from the feet)")
    return value


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--only", help=f"comma-separated grounds of {', '.join(GROUNDS)} (default all)")
    ap.add_argument("--gaits", default=",".join(GAITS))
    ap.add_argument("--directions", default=",".join(DIRECTIONS), help="up, down or both (default)")
    ap.add_argument("--sensors", default=",".join(SENSORS))
    ap.add_argument("--friction", type=options.friction, default=1.0, help="the feet's friction coefficient")
    ap.add_argument("--flags", dest="loads", action="store_false",
                    help="feed the feet's contact flags (a load above 1 N) instead of their loads in N "
                         "(the default: hand-over by force, docs/controller.md)")
    ap.add_argument("--load-source", choices=LOAD_SOURCES, default="contacts",
                    help="the loads fed to the controller: the simulated contact forces (default) or "
                         "the estimate a real robot makes from its servos' torques (servos)")
    ap.add_argument("--servos-per-tick", type=options.non_negative_int, default=0, metavar="K",
                    help="with --load-source servos, K servos read a tick in turn, as a heartbeat reads "
                         "them (4: the 50 ms heartbeat at 100 Hz; default 0: every servo every tick)")
    ap.add_argument("--goal-profile", choices=GOAL_PROFILES, default=None,
                    help="the robot file's [servo] goal_profile for every walk (default the file's, step; "
                         "linear: each goal at a constant speed over one period, for --load-source servos)")
    ap.add_argument("--contact-load", type=_CONTACT_LOAD_N, default=None, metavar="N",
                    help="N, the controller's contact_load (the loads' noise; default the core's, 1; "
                         "3 for --load-source servos)")
    ap.add_argument("--landing-lag", type=_LANDING_LAG_S, default=None,
                    help="s, the controller's landing_lag (with the loads: the servos' lag undone at a "
                         "landing; default the core's, 0.02, the simulated servos'; 0: off)")
    ap.add_argument("--landing-share", type=_LANDING_SHARE, default=None,
                    help="the controller's landing_share (with the loads: the share of a swing its last 15 mm "
                         "take, straight down and slowly; default the core's, 0.5; 0: off)")
    ap.add_argument("--min-sensed-swing", type=options.positive_float, default=None,
                    help="s, the controller's min_sensed_swing (the shortest swing on sensed ground: "
                         "a longer one lands slower; default the core's 0.5, the tripod's at its 1 s cycle)")
    ap.add_argument("--shift", type=_shift_mm, default=0.0, metavar="MM",
                    help="mm: every walk's new ground (the bend, the edge, the first stone) this much "
                         f"further from the feet (within {SHIFT_MM:g}; default 0): the same table a few "
                         "mm off, to see which cells a small change of phase decides")
    ap.add_argument("--json", type=Path, help="write every row's metrics here")
    ap.add_argument("--from-json", type=Path, help="make the table from a --json file, run nothing")
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "controller.md")
    ap.add_argument("--no-doc", action="store_true", help="print the table, leave the doc as it is")
    ap.add_argument("--out", type=Path, help="keep every run folder under this folder")
    args = ap.parse_args(argv)
    grounds = args.only.split(",") if args.only else list(GROUNDS)
    gaits, sensors, directions = args.gaits.split(","), args.sensors.split(","), args.directions.split(",")
    for name, given, known in (("ground", grounds, GROUNDS), ("gait", gaits, GAITS), ("sensor", sensors, SENSORS),
                               ("direction", directions, DIRECTIONS)):
        bad = [g for g in given if g not in known]
        if bad:
            ap.error(f"unknown {name} {', '.join(bad)} (known: {', '.join(known)})")
    if args.jobs < 1:
        ap.error("--jobs must be >= 1")
    if not args.loads and args.load_source != "contacts":
        ap.error("--load-source is where the loads come from: --flags feeds none")
    if args.servos_per_tick and args.load_source != "servos":
        ap.error("--servos-per-tick is how the servos are read: it needs --load-source servos")
    t_start = time.perf_counter()
    kept_note = None
    if args.from_json is not None:
        try:
            kept = json.loads(args.from_json.read_text())
        except (OSError, ValueError) as e:
            ap.error(f"--from-json {args.from_json}: {e}")
        if not (isinstance(kept, dict) and isinstance(kept.get("rows"), list)
                and all(isinstance(r, dict) and isinstance(r.get("metrics"), dict) for r in kept["rows"])):
            ap.error(f"--from-json {args.from_json}: not this script's --json (a 'rows' list of walks, "
                     f"each with its 'metrics')")
        results = kept["rows"]
        # (the note of the run that made the rows, if it kept one)
        kept_note = kept.get("note")
    else:
        jobs = jobs_of(grounds, gaits, sensors, args.friction, directions)
        for j in jobs:
            j["loads"] = args.loads
            j["load_source"] = args.load_source
            j["goal_profile"] = args.goal_profile
            j["servos_per_tick"] = args.servos_per_tick
            j["contact_load"] = args.contact_load
            j["landing_lag"] = args.landing_lag
            j["min_sensed_swing"] = args.min_sensed_swing
            j["landing_share"] = args.landing_share
            j["shift_m"] = args.shift * 1e-3
        if args.out is not None:
            args.out.mkdir(parents=True, exist_ok=True)
            for j in jobs:
                j["out"] = str(args.out)
        results = []
        ctx = multiprocessing.get_context("spawn")
        with ctx.Pool(min(args.jobs, len(jobs))) as pool:
            for i, r in enumerate(pool.imap_unordered(simulate, jobs), 1):
                m = r["metrics"]
                print(f"[{i}/{len(jobs)}] {r['ground']} {r['direction']} {r['gait']} {r['sensor']} "
                      f"mu {r['friction']:g}: "
                      f"{r['wall_s']:.0f} s, stop {m['code']}, made good {m['walked_m']:.2f} m, "
                      f"unloaded {m['longest_unloaded_s'] * 1e3:.0f} ms", flush=True)
                results.append(r)
        if args.json is not None:
            # (the rows kept at once: a table that fails to render loses none of the walks)
            args.json.write_text(json.dumps({"rows": results}, indent=1) + "\n")
    text = table(results, sensors)
    print(text)
    wall = time.perf_counter() - t_start
    note = (f"\n\n_Generated by `python benches/terrain_table.py"
            f"{' --only ' + args.only if args.only else ''}"
            f"{' --gaits ' + args.gaits if args.gaits != ','.join(GAITS) else ''}"
            f"{' --directions ' + args.directions if args.directions != ','.join(DIRECTIONS) else ''}"
            f"{' --friction %g' % args.friction if args.friction != 1.0 else ''}"
            f"{' --shift %g' % args.shift if args.shift else ''}"
            f"{' --flags' if not args.loads else ''}"
            f"{' --load-source ' + args.load_source if args.load_source != 'contacts' else ''}"
            f"{' --servos-per-tick %d' % args.servos_per_tick if args.servos_per_tick else ''}"
            f"{' --goal-profile ' + args.goal_profile if args.goal_profile is not None else ''}"
            f"{' --contact-load %g' % args.contact_load if args.contact_load is not None else ''}"
            f"{' --landing-lag %g' % args.landing_lag if args.landing_lag is not None else ''}"
            f"{' --landing-share %g' % args.landing_share if args.landing_share is not None else ''}"
            f"{' --min-sensed-swing %g' % args.min_sensed_swing if args.min_sensed_swing is not None else ''}` "
            f"({len(results)} walks, {wall / 60:.1f} min with {args.jobs} workers)._")
    if args.from_json is None and args.json is not None:
        # (and with the run's note, for a table written later `--from-json`)
        args.json.write_text(json.dumps({"rows": results, "note": note}, indent=1) + "\n")
    if not args.no_doc and args.from_json is None:
        write_doc(args.doc, text + note)
    elif not args.no_doc:
        write_doc(args.doc, text + (kept_note.replace(")._", "), written with `--from-json`._") if kept_note else ""))
    print(f"{len(results)} walks in {wall:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
