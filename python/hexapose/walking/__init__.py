"""Walking with posture control, simulated: a planned walk played in MuJoCo per correction.

    >>> from hexapose.walking import run_walk
    >>> result = run_walk(gait="tripod", velocity=(0.05, 0.0, 0.0), duration=4.0)
    >>> result.out                          # runs/walk-tripod-paper-hexapod-<UTC time>/
    >>> result.metrics["corrections"]["rolling"]["heading_drift_deg_per_m"]

For each foot correction the plan (`hexapose.walk.plan_walk`) is solved into joint angles by
the core (`solve_walk`), played on a fresh simulated robot and measured: drift of the body
path and heading against the plan, attitude and position errors, foot slip and feet that
lost their load. The run folder holds path.png, attitude.png, gait.png, margin.png,
report.md, metrics.json, timeseries.csv, log.npz, plan.json and the robot file. See docs/walking.md.
"""

from __future__ import annotations

from .metrics import compute_walk_metrics, drift
from .runner import Recording, WalkResult, run_walk, simulate_walk

__all__ = ["run_walk", "WalkResult", "Recording", "simulate_walk", "compute_walk_metrics", "drift"]
