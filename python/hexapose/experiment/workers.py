"""Worker processes for the pieces of a run that do not depend on each other.

A run's simulations (one per correction, and the point-foot reference) each start from a fresh
SimRobot and depend on their inputs only; so do its snapshot figure and its exports. On a
machine with several cores `Workers` plays them side by side: a pool of spawned processes
(fresh interpreters: nothing forked from this one, MuJoCo, rich or threads), one per core. A
result is taken in the order the caller asks for it, so the run folder is the same, bit for
bit, as one piece after another (tested). Ctrl-C is the parent's alone (the workers ignore
it); leaving the `with` block for any reason, an error or Ctrl-C included, terminates the
workers, so none is left running."""

from __future__ import annotations

import multiprocessing
import os
import pathlib
import re
import signal
import sys
import threading
import time
from multiprocessing.pool import AsyncResult
from typing import Any, Callable

__all__ = ["Workers", "worker_count", "worker_progress", "main_module_reimportable"]

_POLL_S = 0.05
"""s between two looks at the workers' progress while a result is awaited."""


def worker_count(n_jobs: int) -> int:
    """Worker processes for `n_jobs` pieces: one per core this process may run on, no more
    than there are pieces; 1 (everything in this process) where the main module cannot be
    imported again safely (`main_module_reimportable`)."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    if not main_module_reimportable():
        return 1
    return max(1, min(cores, n_jobs))


_GUARD = re.compile(r"""^if\s+__name__\s*==\s*['"]__main__['"]\s*:""", re.M)


def main_module_reimportable() -> bool:
    """Whether a spawned worker can start without running the program again: a worker
    imports the program's main module anew (Python's spawn start method), so a script that
    calls `hexapose.experiment.run()` at its top level, without the
    `if __name__ == "__main__":` guard, would run in every worker again. True for the
    `hexapose` command (a console script with the guard, or `python -m hexapose`), an
    interactive session, `python -c`, a notebook, a module run with -m whose name ends in
    `.__main__` (never imported again), and any main file that has the guard."""
    main = sys.modules.get("__main__")
    spec = getattr(main, "__spec__", None)
    if spec is not None and (spec.name == "__main__" or spec.name.endswith(".__main__")):
        return True
    path = getattr(main, "__file__", None)
    if path is None:
        return True
    try:
        text = pathlib.Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False
    return _GUARD.search(text) is not None


_progress_queue: Any = None
"""In a worker process: where its progress goes (None: nobody watches)."""


def _start_worker(queue: Any) -> None:
    # Ctrl-C is the parent's to handle: it stops the pool (a worker interrupted on its own
    # would be replaced by a fresh one, and print a traceback)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # it started with Ctrl-C blocked (the parent's mask, kept across exec: `Workers`); one that
    # came meanwhile is pending, and now ignored, so it is dropped on unblocking
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    global _progress_queue
    _progress_queue = queue


def worker_progress(key: Any) -> Callable[[int], None] | None:
    """In a worker: the callback that reports k more samples of the piece `key` to the
    parent's `progress(key, k)`; None when the parent gave none."""
    queue = _progress_queue
    return None if queue is None else (lambda k: queue.put((key, k)))


class Workers:
    """`n` worker processes; `progress(key, k)` is called in this process with what the
    workers report through `worker_progress`. Use as a context manager."""

    def __init__(self, n: int, progress: Callable[[Any, int], None] | None = None) -> None:
        context = multiprocessing.get_context("spawn")
        self._progress = progress
        self._queue = context.SimpleQueue() if progress is not None else None
        self._watched: list[tuple[AsyncResult, Callable[[], None]]] = []
        # the workers must not take Ctrl-C from their first instruction (one while a worker
        # still imports would print its traceback): they start with it blocked, as a blocked
        # signal stays blocked across exec, until their initializer ignores it. Blocked here
        # and not ignored: a Ctrl-C while the pool starts is held, not lost, and raised when
        # it is unblocked below (ignoring it for that while lost a Ctrl-C sent as the second
        # worker started on a loaded machine: the run went on to its end)
        main = threading.current_thread() is threading.main_thread()
        if main:
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        try:
            self._pool = context.Pool(n, initializer=_start_worker, initargs=(self._queue,))
        finally:
            if main:
                try:
                    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # a held Ctrl-C raises here
                except BaseException:
                    if hasattr(self, "_pool"):
                        self.__exit__()
                    raise

    def __enter__(self) -> "Workers":
        return self

    def __exit__(self, *exc: object) -> None:
        self._pool.terminate()
        self._pool.join()

    def submit(self, function: Callable[..., Any], *args: Any,
               on_done: Callable[[], None] | None = None) -> AsyncResult:
        """Start `function(*args)` (a module-level function, its arguments picklable) in a
        worker as soon as one is free; `on_done()` is called in this process once it finished."""
        result = self._pool.apply_async(function, args)
        if on_done is not None:
            self._watched.append((result, on_done))
        return result

    def result(self, pending: AsyncResult) -> Any:
        """What `pending` returned (its own error raised here), reporting progress meanwhile."""
        while not pending.ready():
            # a sleep, not `pending.wait`: Ctrl-C raised inside the Event's Condition, between
            # its lock's re-acquiring and release, left a RuntimeError ("release unlocked lock")
            # and a traceback in place of KeyboardInterrupt (a CI run); a sleep is left cleanly
            time.sleep(_POLL_S)
            self.poll()
        self.poll()
        return pending.get()

    def poll(self) -> None:
        """Report the workers' progress and the pieces finished since the last look."""
        while self._queue is not None and not self._queue.empty():
            self._progress(*self._queue.get())  # type: ignore[misc]
        done = [(r, f) for r, f in self._watched if r.ready()]
        self._watched = [(r, f) for r, f in self._watched if not r.ready()]
        for _, on_done in done:
            on_done()
