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

import importlib
from typing import Any

__all__ = [
    "run",
    "ExperimentResult",
    "Recording",
    "simulate_correction",
    "compute_metrics",
    "PAPER_REDUCTION_PERCENT",
    "SWEEP_KEYS",
]

_HOMES = {"run": "runner", "ExperimentResult": "result", "Recording": "simulation",
          "simulate_correction": "simulation", "compute_metrics": "metrics",
          "PAPER_REDUCTION_PERCENT": "metrics", "SWEEP_KEYS": "sweep"}
"""Each public name's module, imported on first use: a worker process that simulates one
correction (`workers.py`) then imports `simulation` and what it needs, not the figures and
matplotlib of the whole experiment (about a second of its start on a busy machine)."""


def __getattr__(name: str) -> Any:
    if name in _HOMES:
        return getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
