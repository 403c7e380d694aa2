"""The paper's experiment (section 3) in physics simulation, as a reproducible run.

    >>> from hexapose.experiment import run
    >>> result = run()                      # default robot, packaged `paper` scenario
    >>> result.out                          # runs/paper-paper-hexapod-<UTC time>/
    >>> result.metrics["corrections"]["rolling"]["reduction_vs_none"]

For each foot correction the body trajectory is planned, solved into joint angles by the
core, played on a fresh MuJoCo robot and measured; `metrics` compares the measured attitude
(paper convention: heading, roll, pitch) and position with the plan, and the feet's
contact forces between corrections. The run folder holds the figures (the paper's Figures
5 and 6), `report.md`, `metrics.json`, `timeseries.csv`, `log.npz` and copies of the robot
file and scenario. `sweep=(key, values)` repeats the run over a grid (`sweep.SWEEP_KEYS`).
See docs/experiment.md.
"""

from __future__ import annotations

import os
import sys

# off-screen rendering for the snapshots: MuJoCo picks its GL backend when it is first
# imported, so ask for EGL before anything below imports it (a user's choice is kept);
# figures.py falls back to a subprocess with EGL, then to a line drawing
if sys.platform.startswith("linux") and "mujoco" not in sys.modules:
    os.environ.setdefault("MUJOCO_GL", "egl")

from .metrics import PAPER_REDUCTION_PERCENT, compute_metrics  # noqa: E402
from .runner import CorrectionLog, ExperimentResult, run, simulate_correction  # noqa: E402
from .sweep import SWEEP_KEYS  # noqa: E402

__all__ = [
    "run",
    "ExperimentResult",
    "CorrectionLog",
    "simulate_correction",
    "compute_metrics",
    "PAPER_REDUCTION_PERCENT",
    "SWEEP_KEYS",
]
