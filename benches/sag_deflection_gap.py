"""What the static sag model misses while walking (docs/walking.md, "With the sag
compensated"): per stance joint, the simulated servo's deflection (command minus measured
angle) against the feed-forward's prediction, binned by the time since the planned touchdown
and before the planned lift-off, and the feet's measured load around both.

    python benches/sag_deflection_gap.py WALK CORRECTION [--kick]

WALK a name of benches/walk_table.py (tripod-0.05-0, ripple-0.03-0, ...). --kick plays the
compensated targets with their own rate as the servos' velocity (as before session 8), not
the kinematics'. Prints the mean [RMS] error, mrad, coxa femur tibia, and the walk's
heading drift."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))


def _bins(stance: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(N, n_legs) s since the planned touchdown and to the planned lift-off, NaN outside a
    whole stance (one with both)."""
    N = stance.shape[0]
    since, until = np.full(stance.shape, np.nan), np.full(stance.shape, np.nan)
    for i in range(stance.shape[1]):
        k = 0
        while k < N:
            if not stance[k, i]:
                k += 1
                continue
            j = k
            while j < N and stance[j, i]:
                j += 1
            if k > 0 and j < N:
                since[k:j, i] = np.arange(j - k) * dt
                until[k:j, i] = (j - 1 - np.arange(k, j)) * dt
            k = j
    return since, until


def main() -> int:
    import hexapose
    from hexapose import walk as walkmod
    from hexapose.cli.walk import posture_from_scenario
    from hexapose.options import load_scenario
    from hexapose.sim import ImuSettings, SimSettings
    from hexapose.walking.metrics import compute_walk_metrics
    from hexapose.walking.runner import DEFAULT_HOLD_S, DEFAULT_SETTLE_S, make_plan, simulate_walk
    from walk_table import DISTANCE_M, walks

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("walk")
    ap.add_argument("correction")
    ap.add_argument("--kick", action="store_true")
    args = ap.parse_args()
    w = {x["name"]: x for x in walks()}[args.walk]
    robot = hexapose.Robot.default()
    kw = dict(gait=w["gait"], distance=DISTANCE_M, velocity=(w["speed"], 0.0, math.radians(w["turn"])),
              check=[args.correction])
    if w["tilted"]:
        kw.update(step_height=0.015, posture=posture_from_scenario(robot, load_scenario("paper")[0]))
    plan, _ = make_plan(robot, **kw)
    q = walkmod.solve_walk(robot, plan, args.correction)
    dq = robot.sag_deflections(plan.positions, plan.rotations, q, plan.stance)
    rec = (simulate_walk(robot, plan, args.correction, q=q + dq, sag=False) if args.kick
           else simulate_walk(robot, plan, args.correction, q=q, sag=True))
    m = compute_walk_metrics(robot, plan, {args.correction: rec}, SimSettings(), ImuSettings(),
                             DEFAULT_SETTLE_S, DEFAULT_HOLD_S)["corrections"][args.correction]
    N = len(plan.times)
    e = (rec.q_cmd[:N] - rec.q_meas[:N]) - dq
    stance = np.asarray(plan.stance, dtype=bool)
    since, until = _bins(stance, 1.0 / plan.rate)

    def line(label: str, mask: np.ndarray) -> None:
        mean, rms = np.mean(e[mask], axis=0) * 1e3, np.sqrt(np.mean(e[mask] ** 2, axis=0)) * 1e3
        print(f"  {label:28} " + " ".join(f"{a:+.3f} [{b:.3f}]" for a, b in zip(mean, rms)))

    print(f"{args.walk} {args.correction}{' --kick' if args.kick else ''}: heading drift "
          f"{m['heading_drift_deg_per_m']:+.5f} deg/m")
    print(f"  predicted |dq| in stance, mrad: {np.mean(np.abs(dq[stance]), axis=0) * 1e3}")
    print("  deflection error (measured - predicted), mrad, mean [RMS], coxa femur tibia:")
    bins = [(0.0, 0.01), (0.01, 0.03), (0.03, 0.06), (0.06, 0.1)]
    for lo, hi in bins:
        line(f"after touchdown {1e3 * lo:.0f}-{1e3 * hi:.0f} ms", (since >= lo) & (since < hi))
    line("mid-stance", (since >= 0.1) & (until >= 0.1))
    for lo, hi in bins[::-1]:
        line(f"before lift-off {1e3 * lo:.0f}-{1e3 * hi:.0f} ms", (until >= lo) & (until < hi))
    line("swing", ~stance)
    ci, nf = np.asarray(rec.contact_index), np.asarray(rec.normal_force)
    keep = ci < N
    ci, nf = ci[keep], nf[keep]
    for label, sign in (("touchdown", 1), ("lift-off", -1)):
        events = [(k + 1, i) for i in range(stance.shape[1])
                  for k in np.nonzero(np.diff(stance[:, i].astype(int)) == sign)[0]]
        cells = []
        for off in range(-20, 61, 10):
            vals = [nf[j, i] for k, i in events
                    if (j := int(np.searchsorted(ci, k + off))) < len(ci) and abs(ci[j] - (k + off)) < 5]
            if vals:
                cells.append(f"{off:+d} ms {np.mean(vals):.1f}")
        print(f"  load around the planned {label}, N (contact samples): " + ", ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
