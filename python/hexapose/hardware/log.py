"""The run log: CSV and JSON-lines files written as the run goes, so a crash loses nothing.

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

__all__ = ["CsvLog", "EventLog", "RunLog"]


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


class RunLog:
    """The streaming run's files in its folder (docs/hardware.md, "The run folder"):

    commands.csv  every command handed to the port (logged just before the write, so it
                  holds every command that may have reached the bus): step, planned time,
                  send time, send-time error,
                  then the device value of every joint (`<leg>.<joint>`)
    imu.csv       every attitude sample received: receive time, the body's heading, roll,
                  pitch (deg, paper convention) and the sensor's own roll, pitch, yaw (deg)
    servo.csv     every status reply: receive time, id, error byte, present position
    events.jsonl  everything else, in order: phases, heartbeats missed, faults, the stop
    Times are s from the start of the motion (negative before it).
    """

    def __init__(self, out: pathlib.Path, joint_names: Sequence[str]) -> None:
        out.mkdir(parents=True, exist_ok=True)
        self.out = out
        self.commands = CsvLog(out / "commands.csv",
                               ["step", "t_plan_s", "t_sent_s", "send_error_s",
                                *(f"{n}.device" for n in joint_names)])
        self.imu = CsvLog(out / "imu.csv",
                          ["t_s", "heading_deg", "roll_deg", "pitch_deg",
                           "sensor_roll_deg", "sensor_pitch_deg", "sensor_yaw_deg"])
        self.servo = CsvLog(out / "servo.csv",
                            ["t_s", "id", "error", "present_position"])
        self.events = EventLog(out / "events.jsonl")

    def close(self) -> None:
        for f in (self.commands, self.imu, self.servo, self.events):
            f.close()
