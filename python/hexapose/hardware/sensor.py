"""The attitude sensor during a run: its frames read and parsed in a thread (`SensorReader`), and
the measured attitude at the control instants (`measured_at_instants`).

The reader logs every sample as it arrives (imu.csv: the paper convention's heading, roll,
pitch, and the sensor's own angles), tares the heading to the plan's (`tare`), and feeds the
live plot's queue when there is one. The attitude at an instant is the last sample received at
or before it (zero-order hold on the receive times; no latency compensation).
"""

from __future__ import annotations

import math
import threading
import time
from typing import Any

import numpy as np

from ..pose import Pose
from . import witmotion
from .link import LinkError, SerialLink

__all__ = ["SensorReader", "measured_at_instants"]


class SensorReader:
    """Reads and parses the sensor in a thread; logs every sample as it arrives."""

    def __init__(self, link: SerialLink, log: Any, t0: float, heading0: float,
                 tare: bool, live_queue: Any = None) -> None:
        self.link = link
        self.log = log
        self.t0 = t0
        self.heading0 = heading0
        self.tare = tare
        self.parser = witmotion.FrameParser()
        self.converter = witmotion.AttitudeConverter()
        self.times: list[float] = []
        self.euler: list[np.ndarray] = []
        self.last_sample = time.perf_counter()
        self.error: str | None = None
        self._tared = not tare
        self._offset = Pose.from_euler(np.zeros(3), [heading0, 0.0, 0.0], "ypr").rotation
        self._live = live_queue
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="sensor-reader", daemon=True)

    def start(self) -> None:
        self.last_sample = time.perf_counter()
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(2.0)

    def _loop(self) -> None:
        try:
            self._read_loop()
        except Exception as exc:  # noqa: BLE001 - reported through `error`, the run stops on it
            self.error = f"software error in the sensor reader: {type(exc).__name__}: {exc}"

    def _read_loop(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.link.read(0.01)
            except LinkError as exc:
                self.error = str(exc)
                return
            if not data:
                continue
            now = time.perf_counter()
            for sample in self.parser.feed(data):
                if not self._tared:
                    self.converter.tare(sample)
                    self._tared = True
                R_WB = self._offset @ self.converter.R_WB(sample)
                euler = Pose(np.zeros(3), R_WB).euler("paper")
                t = now - self.t0
                self.times.append(t)
                self.euler.append(euler)
                self.last_sample = now
                d = np.degrees(euler)
                self.log.imu.row([t, float(d[0]), float(d[1]), float(d[2]),
                                  math.degrees(sample.roll), math.degrees(sample.pitch),
                                  math.degrees(sample.yaw)])
                if self._live is not None:
                    try:
                        self._live.put_nowait((t, d.tolist()))
                    except Exception:  # noqa: BLE001 - a full queue drops a plot point
                        pass

    def what_came(self) -> str:
        """When no sample ever came: what the port gave instead, for the silent message."""
        if self.times:
            return ""
        p = self.parser
        if self.link.bytes_read == 0:
            return ("nothing came from the sensor at all: check --imu-port, its power, and "
                    "--imu-baud (the sensor's own baud rate)")
        if p.frames == 0 or p.frames == sum(p.other_frames.values()):
            return (f"{self.link.bytes_read} bytes came but no WitMotion angle frame "
                    f"({p.checksum_errors} checksum errors, {p.discarded_bytes} bytes discarded): "
                    "is --imu-port the sensor (not the servo bus), at --imu-baud?")
        return ""

    def counters(self) -> dict[str, Any]:
        p = self.parser
        return {"frames": p.frames, "angle_samples": len(self.times),
                "checksum_errors": p.checksum_errors, "discarded_bytes": p.discarded_bytes,
                "other_frames": {f"0x{k:02X}": v for k, v in sorted(p.other_frames.items())}}


def measured_at_instants(times_s: np.ndarray, sample_t: np.ndarray,
                         sample_euler: np.ndarray) -> np.ndarray:
    """(K, 3): for each instant, the last sample received at or before it (NaN before the
    first sample)."""
    out = np.full((len(times_s), 3), np.nan)
    if len(sample_t) == 0:
        return out
    idx = np.searchsorted(sample_t, times_s, side="right") - 1
    ok = idx >= 0
    out[ok] = sample_euler[idx[ok]]
    return out
