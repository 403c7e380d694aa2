"""The page's recordings written by one thread of their own, one at a time, at a lower priority.

A recording is handed over when the page stops it, when it stops itself at its cap, or when
its loop ends (a restart for a new correction or levelling, a fault): `RecordingWriter.end`,
from the web thread or the loop's, never waits for the writing. The writer thread writes the
run folder (`recorder.write_folder`) at nice 10, below the loop's thread, and says what it
wrote, or why not, on the page. While one is being written (`busy`) a new recording is refused.
"""

from __future__ import annotations

import concurrent.futures
import os
import pathlib
import threading
from typing import Any, Callable

from ..outputs import remove_if_empty
from .recorder import SessionRecorder, write_folder

__all__ = ["RecordingWriter"]


class RecordingWriter:
    """The writer thread of one server (module doc): `say(level, text)` and `broadcast(msg)`
    tell every tab what was written."""

    def __init__(self, say: Callable[[str, str], None], broadcast: Callable[[dict[str, Any]], None]) -> None:
        self._say = say
        self._broadcast = broadcast
        self._lock = threading.Lock()
        self._writes = 0  # recordings handed to the writer, not yet written
        self._pool = concurrent.futures.ThreadPoolExecutor(
            max_workers=1, thread_name_prefix="serve-recording", initializer=_lower_priority)

    @property
    def busy(self) -> bool:
        """A recording is handed over and not yet written."""
        return self._writes > 0

    def shutdown(self) -> None:
        """Wait for a recording being written (it is written); later ones are written by the caller."""
        self._pool.shutdown(wait=True)

    def end(self, rec: SessionRecorder, ended: str | None = None) -> None:
        """Hand `rec`'s recording (if one is under way or stopped at its cap, unwritten) to
        the writer thread; `ended`: why, when not the page's stop nor the recording's cap."""
        with self._lock:  # the web thread and the loop's end may race
            out, reason = rec.out, rec.stopped_reason or ended
            rec.out = None
            if out is None:
                return
            self._writes += 1
        try:
            self._pool.submit(self._write, rec, out, reason)
        except RuntimeError:  # shut down: the process is ending, written here
            self._write(rec, out, reason)

    def _write(self, rec: SessionRecorder, out: pathlib.Path, reason: str | None) -> None:
        said: list[tuple[str, str]] = []
        recorded: dict[str, Any] | None = None
        try:
            ticks = rec.stop()
            if ticks is None:
                remove_if_empty(out)  # the folder claimed at the start
                said.append(("error", "nothing was recorded (fewer than two ticks between start and stop)"))
            else:
                try:
                    summary = write_folder(ticks, out, reason)
                except OSError as exc:
                    said.append(("error", f"the recording could not be written to {out}: {exc}"))
                else:
                    if "report_error" in summary:
                        said.append(("error", f"the recording's report failed ({summary['report_error']}); "
                                              f"its CSVs are in {out}"))
                    said.append(("info", (f"{reason}; " if reason else "") +
                                 f"recorded {ticks.ticks} ticks ({summary['controller_time_s']:.1f} s): "
                                 f"run folder {out}"))
                    recorded = {"type": "recorded", "folder": str(out), "ticks": ticks.ticks}
        except Exception as exc:  # noqa: BLE001 - said, never a traceback in the writer thread
            said.append(("error", f"the recording {out} failed: {type(exc).__name__}: {exc}"))
        finally:
            with self._lock:  # written: the next may start (before it is said)
                self._writes -= 1
        for level, text in said:
            self._say(level, text)
        if recorded is not None:
            self._broadcast(recorded)


def _lower_priority() -> None:
    """The writer thread at nice 10 (Linux: per thread), below the loop's."""
    try:
        os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), 10)
    except (AttributeError, OSError):
        pass
