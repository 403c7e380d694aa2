"""A servo bus's session during a run: the protocol's side of it, what it can ask and what its
replies mean (startup, heartbeat, the replies' errors), behind one interface.

`ServoSession` is the base, and the whole session of a bus without replies (SSC-32, Maestro):
no startup, no heartbeat, no torque-off. One module per protocol that does more
(`dynamixel2_session`, `lx16a_session`). A session that must stop the run raises `SessionStop`
(the run's stop code and one line of reason), which the body the run drives
(`runtime.hardware_body.HardwareBody`) hands on to the loop as its stop.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from ..errors import HexaposeError
from .calibration import JointMapping
from .link import SerialLink

__all__ = ["ServoSession", "SessionStop", "id_list"]


class SessionStop(Exception):
    """The session stops the run: `code` (one of the run's stop codes) and one line of `reason`."""

    def __init__(self, code: str, reason: str) -> None:
        super().__init__(reason)
        self.code = code
        self.reason = reason


class ServoSession:
    """A servo protocol's side of the run: what it can ask and what its replies mean (this
    base: a bus without replies, SSC-32 and Maestro)."""

    has_replies = False

    def __init__(self, link: SerialLink, mapping: JointMapping, log: Any, t0: float) -> None:
        # log: the run folder's servo.csv and events.jsonl (`log.servo`, `log.events`)
        self.link = link
        self.mapping = mapping
        self.log = log
        self.t0 = t0
        self.ids = [int(i) for i in mapping.addresses.reshape(-1)]
        self.counters: dict[str, int] = {"heartbeats_sent": 0, "status_replies": 0}
        self.last_reply = {i: time.perf_counter() for i in self.ids}
        """servo id -> perf_counter time of its last status reply"""

    def startup(self, q0: np.ndarray, tolerance: float, timeout: float) -> None:
        """Before streaming."""

    def heartbeat(self, k: int) -> None:
        """Ask the next `k` servos for a status (protocols that give one)."""

    def poll(self) -> None:
        """Read what arrived; raise `SessionStop` on a servo error."""
        self.link.read_available()

    def restart_watch(self) -> None:
        now = time.perf_counter()
        for i in self.last_reply:
            self.last_reply[i] = now

    def silent(self, now: float, watchdog_s: float) -> list[int]:
        """The servos that gave no status for longer than `watchdog_s` (empty on a bus
        without replies)."""
        if not self.has_replies:
            return []
        return [i for i, t in self.last_reply.items() if now - t > watchdog_s]

    def torque_off(self) -> None:
        raise HexaposeError("no torque-off command")

    def parser_counters(self) -> dict[str, int]:
        return {}


def id_list(ids: list[int]) -> str:
    """1, 2, 3, 5, 7, 8, 9 -> "1-3, 5, 7-9"."""
    ids = sorted(ids)
    parts, start = [], 0
    for k in range(1, len(ids) + 1):
        if k == len(ids) or ids[k] != ids[k - 1] + 1:
            a, b = ids[start], ids[k - 1]
            parts.append(f"{a}" if a == b else f"{a}-{b}")
            start = k
    return ", ".join(parts)
