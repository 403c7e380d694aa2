"""How the one real-time loop stops: `Stop` (a code and one line of reason), the codes
(`STOP_CODES`, the supervisor's `SUPERVISOR_STOPS` among them) and `StopSignals` (Ctrl-C and
SIGTERM as a flag the loop reads once a tick).

Below the loop, the sources, the bodies and the supervisor, which all raise or read these, so
that none of them imports another for its stop.
"""

from __future__ import annotations

import signal
import threading
from typing import Any

__all__ = ["Stop", "StopSignals", "STOP_CODES", "SUPERVISOR_STOPS", "CONTROLLER_STOPS"]

SUPERVISOR_STOPS = ("fell", "dropped", "unloaded", "stuck", "levelling_bound")
"""The supervisor's stop codes (`supervisor.SUPERVISOR_CODES`, the same)."""
CONTROLLER_STOPS = ("step_refused", "stalled")
"""The controller's own safety stops: `step_refused`, a scripted drive whose controller stopped
the walk before a step the legs cannot take (`ControllerState.step_refused`), every foot back
on its ground (a live drive stands instead, until its command walks away from the step);
`stalled`, any drive whose controller has done none of its walk for `sources.STALLED_S`
(`ControllerState.stalled_s`)."""
STOP_CODES = ("completed", "quit", "interrupted", "overrun", "servo_silent", "sensor_silent",
              "servo_error", "servo_link_error", "sensor_link_error", "servo_missing",
              "not_at_start", "failed", *CONTROLLER_STOPS, *SUPERVISOR_STOPS)
"""Every way the loop ends (`quit`: the keyboard's x, drive only; the supervisor's last)."""


class Stop(Exception):
    """The loop stops: `code` (one of `STOP_CODES`) and one line of `reason`."""

    def __init__(self, code: str, reason: str) -> None:
        super().__init__(reason)
        self.code = code
        self.reason = reason


class StopSignals:
    """Ctrl-C (SIGINT) and SIGTERM during a run only set a flag, which the loop reads once a
    tick: a KeyboardInterrupt raised anywhere would cut a write or a log row in half. A
    second Ctrl-C raises KeyboardInterrupt as usual (a run stuck writing its report can still
    be left). Installed only in the main thread (Python delivers signals there)."""

    def __init__(self) -> None:
        self.received: str | None = None
        self._previous: dict[int, Any] = {}

    def _handler(self, signum: int, _frame: Any) -> None:
        if self.received is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.received = "interrupted (Ctrl-C)" if signum == signal.SIGINT else \
            f"interrupted ({signal.Signals(signum).name})"

    def __enter__(self) -> "StopSignals":
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handler)
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)

    def check(self) -> None:
        if self.received is not None:
            raise Stop("interrupted", self.received)
