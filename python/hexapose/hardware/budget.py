"""The servo link's time budget: what one control tick puts on the bus, and which control
rate and baud rate carry it.

A servo bus is half duplex (DYNAMIXEL, LX-16A) or at least one wire per direction that the
run shares with nothing else, so the question is time, not bytes per second: in each tick
of 1 / rate s the link must carry the command and, on a bus that answers (DYNAMIXEL), the
status requests of that tick and every reply to them, and the replies must be over before
the next tick's command goes out, or the two collide on the wire. The run plans at most
`LOAD_LIMIT` of each tick.

DYNAMIXEL status requests (the run's heartbeat): after each tick's command, one Sync Read
of Present Position to the next `k` servos in turn, k = ceil(n * period / heartbeat), so
that every servo is asked at least every `heartbeat` s and answers in its own status packet
(15 bytes, after its Return Delay Time: `STATUS_DELAY_S`, the XL430's factory 500 us).
Per tick:

    bytes = command + (14 + k) + 15 k;   time = 10 bits * bytes / baud + k * STATUS_DELAY_S

10 bits per byte: 8N1. Byte stuffing (DYNAMIXEL) can add a byte now and then: the 20 %
margin covers it.

`refusal` explains a plan that does not fit and names settings that do; `fitting_rate` is
the run's default control rate when the scenario's is too fast for the link.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["LOAD_LIMIT", "STATUS_DELAY_S", "STATUS_BYTES", "STANDARD_BAUDS", "RATES",
           "TickBudget", "tick_budget", "heartbeat_share", "fitting_rate", "fitting_baud",
           "refusal"]

LOAD_LIMIT = 0.8
"""The share of each tick the run may plan to keep the link busy."""
STATUS_DELAY_S = 500e-6
"""A DYNAMIXEL servo's Return Delay Time before its status packet: the XL430's factory
value (250 x 2 us). Servos set to 0 answer sooner; the budget keeps the factory value."""
STATUS_BYTES = 15
"""A status packet carrying 4 bytes (Present Position)."""
SYNC_READ_BYTES = 14
"""A Sync Read instruction without its id list."""

STANDARD_BAUDS = {
    "dynamixel2": (57600, 115200, 1000000, 2000000, 3000000, 4000000),
    "ssc32": (9600, 38400, 57600, 115200),
    "maestro": (9600, 19200, 38400, 57600, 115200, 200000),
    "lx16a": (115200,),
}
"""Baud rates each controller can be set to (XL430: address 8; SSC-32U: its baud button;
Maestro: its serial settings, ignored on the USB Command Port; LX-16A: fixed)."""
RATES = (1000.0, 500.0, 400.0, 250.0, 200.0, 125.0, 100.0, 50.0, 40.0, 25.0, 20.0, 10.0)
"""Control rates offered in suggestions and as the default when the scenario's is too fast
(whole numbers of milliseconds or half-milliseconds per tick)."""


@dataclass(frozen=True)
class TickBudget:
    """What one tick puts on the link."""

    rate_hz: float
    baud: int
    command_bytes: int
    status_per_tick: int
    """k: servos asked for a status each tick (0 on a bus without replies)."""
    busy_s: float
    """Time the link is busy per tick, s."""

    @property
    def load(self) -> float:
        return self.busy_s * self.rate_hz

    @property
    def fits(self) -> bool:
        return self.load <= LOAD_LIMIT


def heartbeat_share(n_servos: int, rate_hz: float, heartbeat_s: float) -> int:
    """k: how many servos each tick asks, so that each is asked at least every heartbeat_s
    (every tick when ticks are further apart than that)."""
    return min(n_servos, max(1, math.ceil(n_servos / (rate_hz * heartbeat_s) - 1e-9)))


def tick_budget(protocol: str, n_servos: int, command_bytes: int, rate_hz: float, baud: int,
                heartbeat_s: float) -> TickBudget:
    k = heartbeat_share(n_servos, rate_hz, heartbeat_s) if protocol == "dynamixel2" else 0
    nbytes = command_bytes + ((SYNC_READ_BYTES + k + STATUS_BYTES * k) if k else 0)
    busy = 10.0 * nbytes / baud + k * STATUS_DELAY_S
    return TickBudget(rate_hz=rate_hz, baud=baud, command_bytes=command_bytes,
                      status_per_tick=k, busy_s=busy)


def fitting_rate(protocol: str, n_servos: int, command_bytes: int, baud: int,
                 heartbeat_s: float, below: float, min_rate_hz: float = 0.0) -> float | None:
    """The fastest of `RATES` at or below `below` Hz (and at least `min_rate_hz`) that fits."""
    for r in RATES:
        if min_rate_hz <= r <= below + 1e-9 and tick_budget(
                protocol, n_servos, command_bytes, r, baud, heartbeat_s).fits:
            return r
    return None


def fitting_baud(protocol: str, n_servos: int, command_bytes: int, rate_hz: float,
                 heartbeat_s: float, above: int) -> int | None:
    """The slowest of the protocol's `STANDARD_BAUDS` above `above` that carries `rate_hz`."""
    for b in STANDARD_BAUDS[protocol]:
        if b > above and tick_budget(protocol, n_servos, command_bytes, rate_hz, b,
                                     heartbeat_s).fits:
            return b
    return None


def refusal(budget: TickBudget, protocol: str, n_servos: int, heartbeat_s: float,
            min_rate_hz: float = 0.0) -> str:
    """One line: why `budget` does not fit and which --rate / --baud would."""
    b = budget
    what = f"{n_servos} servos' commands"
    if b.status_per_tick:
        what += f" and {b.status_per_tick} status repl{'y' if b.status_per_tick == 1 else 'ies'}"
    head = (f"the servo link cannot carry this run: at {b.rate_hz:g} Hz, {what} keep "
            f"{protocol} at {b.baud} baud busy {b.busy_s * 1e3:.2f} ms of each "
            f"{1e3 / b.rate_hz:.2f} ms tick ({100 * b.load:.0f} %, limit "
            f"{100 * LOAD_LIMIT:.0f} %)")
    options = []
    rate = fitting_rate(protocol, n_servos, b.command_bytes, b.baud, heartbeat_s, b.rate_hz,
                        min_rate_hz)
    if rate is not None:
        options.append(f"--rate {rate:g}")
    baud = fitting_baud(protocol, n_servos, b.command_bytes, b.rate_hz, heartbeat_s, b.baud)
    if baud is not None:
        options.append(f"--baud {baud} (and set the servos to it)")
    if not options:
        for faster in STANDARD_BAUDS[protocol]:
            if faster <= b.baud:
                continue
            r = fitting_rate(protocol, n_servos, b.command_bytes, faster, heartbeat_s,
                             b.rate_hz, min_rate_hz)
            if r is not None:
                options.append(f"--baud {faster} (and set the servos to it) with --rate {r:g}")
                break
    if not options:
        return head + "; no standard baud rate and control rate carry it: use fewer servos per bus"
    return head + "; use " + ", or ".join(options)
