"""A stand-in for a drive loop's `Body` (drive/bodies.py) that keeps what it is sent and, on cue,
misbehaves: the tests of the one real-time loop (test_drive.py, test_run_loop.py) share it."""

from __future__ import annotations

from typing import Callable

import numpy as np


class CueBody:
    """Keeps every target sent (`sent`: (k, q) pairs) and counts its `advance` calls; once
    target `at` was sent, `what()` is done once, at the send itself (`when="send"`: the machine
    stalls, a signal comes) or at the advance after it (`when="advance"`: the body reports a
    fault)."""

    name = "cue"

    def __init__(self, at: int = -1, what: Callable[[], None] | None = None, when: str = "send") -> None:
        assert when in ("send", "advance")
        self.at, self.what, self.when = at, what, when
        self.started_at: np.ndarray | None = None
        self.sent: list[tuple[int, np.ndarray]] = []
        self.advanced = 0
        self.stopped_with: str | None = None

    @property
    def ticks(self) -> list[int]:
        """the ticks whose targets were sent, in order"""
        return [k for k, _ in self.sent]

    def _cue(self, when: str) -> None:
        if when == self.when and self.sent and self.sent[-1][0] == self.at and self.what is not None:
            what, self.what = self.what, None
            what()

    def start(self, q0, events, t0) -> None:
        self.started_at = np.array(q0)

    def send(self, q, k) -> None:
        self.sent.append((k, np.array(q)))
        self._cue("send")

    def advance(self, now) -> None:
        self.advanced += 1
        self._cue("advance")

    def attitude(self):
        return None

    unmeasured = {"attitude": "a stand-in body", "height": "a stand-in body", "loads": "a stand-in body",
                  "position": "a stand-in body"}

    def measure(self):
        from hexapose.runtime.supervisor import Measurement

        return Measurement()

    def stop(self, code: str) -> str:
        self.stopped_with = code
        return "hold"

    def close(self) -> None:
        pass

    def summary(self) -> dict:
        return {}
