"""The run logs: CSV and JSON-lines files written as the run goes, so a crash loses nothing.

Every run folder's per-tick files are these (the drive's and the hardware run's: commands.csv
by the loop's target source, servo.csv and imu.csv by the hardware body, events.jsonl; the
columns are in docs/hardware.md and docs/controller.md).

Every row is handed to the operating system when it is written (line-buffered text files,
flushed per row), so a killed process or an unplugged cable loses no row already written;
`close()` flushes and fsyncs every file so the rows also survive a power cut after the
run. Writers may be called from several threads (the streaming loop and the sensor reader).

Read back: `present_positions`, the joints the servos reported (servo.csv) at given instants,
for the run's and the drive's Recording on the real robot.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import threading
from typing import Any, Sequence

import numpy as np

from .calibration import JointMapping

__all__ = ["CsvLog", "EventLog", "present_positions"]


def _cell(x: Any) -> str:
    if isinstance(x, float):  # numpy floats too; repr(float) round-trips
        return repr(float(x)) if math.isfinite(x) else ""
    return str(x)


_PLAIN_NUMBERS = frozenset((int, float))
"""the types whose rows `_row_text` joins in one pass (a list from `ndarray.tolist()`, counts)"""


def _row_text(values: Sequence[Any]) -> str:
    """The CSV row of `values`, each cell `_cell`'s text. A row of plain Python ints and floats
    (a drive's per-tick rows: about 4 a tick) is joined in one pass of repr, whose text for
    those types is `_cell`'s (an int's repr is its str; a non-finite float's, the only reprs
    with an "n" in them, "nan", "inf" and "-inf", becomes the empty cell); any other row (a
    numpy scalar, a bool, a string) goes cell by cell."""
    if _PLAIN_NUMBERS.issuperset(map(type, values)):
        cells = list(map(repr, values))
        line = ",".join(cells)
        if "n" not in line:
            return line
        return ",".join(["" if "n" in c else c for c in cells])
    return ",".join(_cell(v) for v in values)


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
        self._write_line(_row_text(values) + "\n")


class EventLog(_FlushedFile):
    """A JSON-lines file: one object per line, flushed per line."""

    @property
    def events(self) -> int:
        return self.lines

    def write(self, event: dict[str, Any]) -> None:
        self._write_line(json.dumps(event, default=str) + "\n")


def present_positions(servo_csv: pathlib.Path, mapping: JointMapping, times_s: np.ndarray) -> np.ndarray | None:
    """(K, n_legs, 3) rad: each joint's present position at each instant, the last status reply
    logged in `servo_csv` (servo.csv: the heartbeat's Sync Read of Present Position) at or
    before it, held between replies (NaN before a joint's first); None when no reply carried a
    position (a bus without replies)."""
    try:
        rows = np.genfromtxt(servo_csv, delimiter=",", skip_header=1, ndmin=2)
    except (OSError, ValueError):
        return None
    if rows.size == 0 or rows.shape[1] < 4:
        return None
    rows = rows[np.isfinite(rows[:, 3])]
    if not len(rows):
        return None
    K = len(times_s)
    device = np.full((K, *mapping.addresses.shape), np.nan)
    for (leg, j), servo_id in np.ndenumerate(mapping.addresses):
        mine = rows[rows[:, 1] == servo_id]
        if not len(mine):
            continue
        order = np.argsort(mine[:, 0], kind="stable")
        t, pos = mine[order, 0], mine[order, 3]
        idx = np.searchsorted(t, times_s, side="right") - 1
        ok = idx >= 0
        device[ok, leg, j] = pos[idx[ok]]
    q = np.full(device.shape, np.nan)
    known = np.isfinite(device)
    if not known.any():
        return None
    filled = np.where(known, device, 0.0)
    q[known] = mapping.from_device(filled)[known]
    return q
