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
file and scenario. `sweep=(key, values)` repeats the run over a grid (`sweep.SWEEP_KEYS`);
`seeds=N` repeats it over N sensor seeds and gives every reduction a confidence interval
(`seeds.py`, with the hardware-like `paper-hardware` scenario). See docs/experiment.md.
"""

from __future__ import annotations

from .metrics import PAPER_REDUCTION_PERCENT, compute_metrics
from .result import ExperimentResult
from .runner import run
from .simulation import Recording, simulate_correction
from .sweep import SWEEP_KEYS

__all__ = [
    "run",
    "ExperimentResult",
    "Recording",
    "simulate_correction",
    "compute_metrics",
    "PAPER_REDUCTION_PERCENT",
    "SWEEP_KEYS",
]
