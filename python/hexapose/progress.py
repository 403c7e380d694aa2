"""The progress bar of the long jobs (experiment, sweeps, seeds, walk, drive --sim-time).

One rich `Progress` on stderr, drawn only when stderr is a terminal and the caller asks for it,
so that logs, pipes and tests get no control characters.
"""

from __future__ import annotations


def progress_bar(enabled: bool):
    """A rich Progress (a context manager) on stderr; disabled unless `enabled` and a terminal."""
    from rich.console import Console
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn)

    console = Console(stderr=True)
    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TimeElapsedColumn(), console=console,
                    disable=not (enabled and console.is_terminal), transient=False)
