"""What the experiment returns: `ExperimentResult`, a run folder and its metrics."""

from __future__ import annotations

import pathlib
from dataclasses import dataclass, field
from typing import Any

from ..recording import Recording
from .report import seeds_summary_table, summary_table, sweep_summary_table

__all__ = ["ExperimentResult"]


@dataclass(eq=False)
class ExperimentResult:
    """What `run` returns: the run folder, the metrics (as in metrics.json), and for a sweep
    the result of every grid point."""

    out: pathlib.Path
    metrics: dict[str, Any]
    logs: dict[str, Recording] = field(default_factory=dict, repr=False)
    """Per correction, the raw measurements (empty for a sweep)."""
    reference: Recording | None = field(default=None, repr=False)
    """The point-foot reference run (None for a sweep or a point-foot robot)."""
    points: list["ExperimentResult"] = field(default_factory=list, repr=False)
    """A sweep's grid points, in order (empty for a single run)."""
    wall_time_s: float = 0.0
    """s of wall clock for the whole run, figures included (not in the metrics)."""
    timing: dict[str, float] = field(default_factory=dict)
    """s of wall clock per phase (simulation, figures, files); not in the metrics."""

    def summary(self):
        """A rich Table fitting one screen."""
        if "sweep" in self.metrics:
            return sweep_summary_table(self.metrics)
        if "seeds" in self.metrics:
            return seeds_summary_table(self.metrics)
        return summary_table(self.metrics, self.wall_time_s)
