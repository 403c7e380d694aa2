"""The progress bar of the long jobs (experiment, sweeps, seeds, walk, drive --sim-time), and the
line of the steps of writing a run folder (log, figures, mcap, report: `StepsLine`).

One rich `Progress` on stderr, drawn only when stderr is a terminal and the caller asks for it,
so that logs, pipes and tests get no control characters.
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

__all__ = ["progress_bar", "StepsLine", "Steps", "step_teller"]

Steps = Callable[[str, int, int], None]
"""`step(name, i, n)`: step i (from 0) of n begins, `name` saying what it writes (a file's name).
What a run folder's writer (`runtime.record.DriveRecorder.finish`, `report.write_run_folder`)
tells as it goes; it never waits on it."""


def step_teller(steps: Steps | None, names: Sequence[str]) -> Callable[[str], None]:
    """`tell(name)` for a writer whose steps are `names`, in order: tells `steps` (if any) the
    step's name, its index and their number (a name told twice, or one not planned, counts as
    the next step, never past the last)."""
    n = len(names)
    done = {"i": 0}

    def tell(name: str) -> None:
        if steps is not None:
            steps(name, min(done["i"], max(n - 1, 0)), n)
        done["i"] += 1

    return tell


def progress_bar(enabled: bool):
    """A rich Progress (a context manager) on stderr; disabled unless `enabled` and a terminal."""
    from rich.console import Console
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn)

    console = Console(stderr=True)
    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TimeElapsedColumn(), console=console,
                    disable=not (enabled and console.is_terminal), transient=False)


class StepsLine:
    """A `Steps` (call it) that draws `what: <step's name>` and the steps done of all on one
    line of stderr (`progress_bar`: only when `enabled` and stderr is a terminal), from its
    first step on (a job's earlier output, its own status line, stays as it was); `close` (or
    the end of a `with`) reads `what: done` with every step counted."""

    def __init__(self, enabled: bool, what: str) -> None:
        self.enabled = enabled
        self.what = what
        self._bar: Any = None
        self._task: Any = None
        self._n = 0

    def __call__(self, name: str, i: int, n: int) -> None:
        if self._bar is None:
            self._bar = progress_bar(self.enabled)
            self._bar.start()
            self._task = self._bar.add_task(self.what, total=n)
        self._n = n
        self._bar.update(self._task, description=f"{self.what}: {name}", completed=i, total=n)
        # drawn now, not at the next of rich's 10 refreshes a second: a step quicker than that
        # (a short run's log.mcap) would otherwise never be shown
        self._bar.refresh()

    def close(self) -> None:
        if self._bar is None:
            return
        self._bar.update(self._task, description=f"{self.what}: done", completed=self._n, total=self._n)
        self._bar.stop()
        self._bar = None

    def __enter__(self) -> "StepsLine":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
