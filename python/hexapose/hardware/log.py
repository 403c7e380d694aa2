"""The run logs: CSV and JSON-lines files written as the run goes, so a crash loses nothing.

Every run folder's per-tick files are these (the drive's and the hardware run's: commands.csv
by the loop's target source, servo.csv and imu.csv by the hardware body, events.jsonl; the
columns are in docs/hardware.md and docs/controller.md).

Every row is handed to the operating system when it is written (line-buffered text files,
flushed per row), so a killed process or an unplugged cable loses no row already written;
`close()` flushes and fsyncs every file so the rows also survive a power cut after the
run. Writers may be called from several threads (the streaming loop and the sensor reader).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import threading
from typing import Any, Sequence

__all__ = ["CsvLog", "EventLog"]


def _cell(x: Any) -> str:
    if isinstance(x, float):  # numpy floats too; repr(float) round-trips
        return repr(float(x)) if math.isfinite(x) else ""
    return str(x)


class _FlushedFile:
    """A text file written line by line from any thread, each line flushed; `close` fsyncs.
    Lines written after `close` are dropped (a late sensor sample after the stop)."""

    def __init__(self, path: pathlib.Path, newline: str | None = None) -> None:
        self.path = path
        self.lines = 0
        self._lock = threading.Lock()
        self._file = open(path, "w", encoding="utf-8", newline=newline, buffering=1)

    def _write_line(self, line: str) -> None:
        with self._lock:
            if self._file.closed:
                return
            self._file.write(line)
            self._file.flush()
            self.lines += 1

    def close(self) -> None:
        with self._lock:
            if self._file.closed:
                return
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()


class CsvLog(_FlushedFile):
    """One CSV file with a header row; `row(values)` writes and flushes one row."""

    def __init__(self, path: pathlib.Path, columns: Sequence[str]) -> None:
        super().__init__(path, newline="")
        self.columns = tuple(columns)
        self._file.write(",".join(self.columns) + "\n")

    @property
    def rows(self) -> int:
        """data rows written (the header not counted)"""
        return self.lines

    def row(self, values: Sequence[Any]) -> None:
        if len(values) != len(self.columns):
            raise ValueError(f"{self.path.name}: {len(values)} values for "
                             f"{len(self.columns)} columns")
        self._write_line(",".join(_cell(v) for v in values) + "\n")


class EventLog(_FlushedFile):
    """A JSON-lines file: one object per line, flushed per line."""

    @property
    def events(self) -> int:
        return self.lines

    def write(self, event: dict[str, Any]) -> None:
        self._write_line(json.dumps(event, default=str) + "\n")
