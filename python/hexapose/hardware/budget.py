"""The servo link's time budget: what one control tick puts on the bus, and which control
rate and baud rate carry it.

A servo bus is half duplex (DYNAMIXEL, LX-16A) or at least one wire per direction that the
run shares with nothing else, so the question is time, not bytes per second: in each tick
of 1 / rate s the link must carry the command and, on a bus that answers (DYNAMIXEL), the
status requests of that tick and every reply to them, and the replies must be over before
the next tick's command goes out, or the two collide on the wire. The run plans at most
`LOAD_LIMIT` of each tick.

DYNAMIXEL status requests (the run's heartbeat): after each tick's command, one Sync Read
of Present Load, Velocity and Position (addresses 126-135, `dynamixel2.HEARTBEAT_READ`) to the
next `k` servos in turn, k = ceil(n * period / heartbeat), so that every servo is asked at
least every `heartbeat` s and answers in its own status packet (21 bytes, after its Return
Delay Time: `Link.return_delay_s`, the robot file's or the XL430's factory 500 us,
`STATUS_DELAY_S`). Reading the load with the position
costs 6 bytes a reply: 60 us a tick at 1 Mbaud for the 2 replies of 18 servos at 200 Hz. Where
the link cannot carry that (`Link.loads`; the factory 57600 baud), the heartbeat reads Present
Position alone (15 bytes a reply, `POSITION_STATUS_BYTES`), and the run's budget, refusals and
default rate are those of the position-only heartbeat (`settings.link_for` chooses).
Per tick:

    bytes = command + (14 + k) + 15 k;   time = 10 bits * bytes / baud + k * return delay

10 bits per byte: 8N1. Byte stuffing (DYNAMIXEL) can add a byte now and then: the 20 %
margin covers it.

A `Link` also passes only when its ticks are at most watchdog / 2 apart (replies are
checked once a tick). `Link.problem` explains a link that does not pass and names settings
(--rate, --baud, --watchdog-ms, as few as will do) that do; `fitting_rate` is the run's
default control rate when the scenario's is too fast for the link.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

__all__ = ["LOAD_LIMIT", "STATUS_DELAY_S", "STATUS_BYTES", "STANDARD_BAUDS", "RATES",
           "TickBudget", "Link", "tick_budget", "heartbeat_share", "heartbeat_for",
           "min_rate_for", "fitting_rate"]

LOAD_LIMIT = 0.8
"""The share of each tick the run may plan to keep the link busy."""
STATUS_DELAY_S = 500e-6
"""A DYNAMIXEL servo's Return Delay Time before its status packet: the XL430's factory
value (250 x 2 us), which the budget takes unless the robot file sets the servos' own
([calibration] return_delay_us, which the startup writes: `Link.return_delay_s`)."""
STATUS_BYTES = 21
"""A status packet carrying the heartbeat's 10 bytes (Present Load, Velocity, Position)."""
POSITION_STATUS_BYTES = 15
"""A status packet carrying Present Position alone (4 bytes)."""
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
RATES = (1000.0, 500.0, 400.0, 250.0, 200.0, 125.0, 100.0, 50.0, 40.0, 25.0, 20.0, 10.0, 5.0)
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
    (every tick when ticks are further apart than that). Asking k of n in turn, a servo
    waits ceil(n / k) ticks between two requests at most: k = ceil(n / m) for the m whole
    ticks of a heartbeat keeps that within m."""
    ticks = max(1, math.floor(rate_hz * heartbeat_s + 1e-9))
    return min(n_servos, math.ceil(n_servos / ticks))


def tick_budget(protocol: str, n_servos: int, command_bytes: int, rate_hz: float, baud: int,
                heartbeat_s: float, loads: bool = True, return_delay_s: float = STATUS_DELAY_S) -> TickBudget:
    k = heartbeat_share(n_servos, rate_hz, heartbeat_s) if protocol == "dynamixel2" else 0
    status = STATUS_BYTES if loads else POSITION_STATUS_BYTES
    nbytes = command_bytes + ((SYNC_READ_BYTES + k + status * k) if k else 0)
    busy = 10.0 * nbytes / baud + k * return_delay_s
    return TickBudget(rate_hz=rate_hz, baud=baud, command_bytes=command_bytes,
                      status_per_tick=k, busy_s=busy)


def min_rate_for(protocol: str, watchdog_s: float) -> float:
    """A bus that answers is checked once a tick: ticks at most watchdog / 2 apart, so a
    reply to one tick's request is seen well before the watchdog runs out."""
    return 2.0 / watchdog_s if protocol == "dynamixel2" else 0.0


WATCHDOGS_MS = (100.0, 200.0, 500.0, 1000.0)
"""Watchdogs offered when the one asked for leaves no room."""


def heartbeat_for(watchdog_s: float) -> float:
    """The run's default heartbeat: min(50 ms, watchdog / 4)."""
    return min(0.05, watchdog_s / 4)


@dataclass(frozen=True)
class Link:
    """What the budget needs of a run: the bus, and the settings a suggestion may change."""

    protocol: str
    n_servos: int
    command_bytes: int
    rate_hz: float
    baud: int
    watchdog_s: float
    heartbeat_s: float | None = None
    """An explicit heartbeat; None: `heartbeat_for(watchdog_s)` (then a longer watchdog is
    also a way out)."""
    loads: bool = True
    """The heartbeat reads Present Load with the position (DYNAMIXEL); False: the position alone."""
    return_delay_s: float = STATUS_DELAY_S
    """Each servo's Return Delay Time before its reply (DYNAMIXEL; the robot file's [calibration]
    return_delay_us, else the factory 500 us)."""

    @property
    def heartbeat(self) -> float:
        return self.heartbeat_s if self.heartbeat_s is not None else heartbeat_for(self.watchdog_s)

    def budget(self) -> TickBudget:
        return tick_budget(self.protocol, self.n_servos, self.command_bytes, self.rate_hz,
                           self.baud, self.heartbeat, self.loads, self.return_delay_s)

    @property
    def passes(self) -> bool:
        return (self.rate_hz >= min_rate_for(self.protocol, self.watchdog_s) - 1e-9
                and self.budget().fits)

    def problem(self) -> str | None:
        """One line saying why this link does not pass, and the settings that would; None
        when it passes."""
        if self.passes:
            return None
        lo = min_rate_for(self.protocol, self.watchdog_s)
        if self.rate_hz < lo - 1e-9:
            head = (f"control rate {self.rate_hz:g} Hz is too slow for the "
                    f"{self.watchdog_s * 1e3:g} ms watchdog: servo replies are checked once a "
                    f"tick, so ticks must be at most watchdog / 2 apart (>= {lo:g} Hz)")
        else:
            b = self.budget()
            what = f"{self.n_servos} servos' commands"
            if b.status_per_tick:
                what += (f" and {b.status_per_tick} status "
                         f"repl{'y' if b.status_per_tick == 1 else 'ies'} (each after the servo's "
                         f"{self.return_delay_s * 1e6:g} us return delay: [calibration] return_delay_us)")
            head = (f"the servo link cannot carry this run: at {b.rate_hz:g} Hz, {what} keep "
                    f"{self.protocol} at {b.baud} baud busy {b.busy_s * 1e3:.2f} ms of each "
                    f"{1e3 / b.rate_hz:.2f} ms tick ({100 * b.load:.0f} %, limit "
                    f"{100 * LOAD_LIMIT:.0f} %)")
        options = [_words(self, o) for o in self.ways_out()]
        if not options:
            return head + "; no standard baud rate, control rate and watchdog carry it: use " \
                          "fewer servos per bus"
        return head + "; use " + ", or ".join(options)

    def ways_out(self) -> list["Link"]:
        """Settings that pass, changing as few as possible: the fastest rate; the slowest
        faster baud; the shortest longer watchdog; then two of them; at most three."""
        rates = sorted(set(RATES) | {self.rate_hz}, reverse=True)
        bauds = [b for b in STANDARD_BAUDS[self.protocol] if b > self.baud]
        watchdogs = []
        if self.heartbeat_s is None and self.protocol == "dynamixel2":
            lo_ms = math.ceil(2e3 / self.rate_hz)
            watchdogs = sorted({w / 1e3 for w in (*WATCHDOGS_MS, lo_ms)
                                if w / 1e3 > self.watchdog_s})

        # a heartbeat asked for (every servo that often) that does not fit: the servos'
        # return delay set to 0 (the robot file's, which the startup writes), at this baud or
        # the slowest faster one that carries it
        quick = []
        if self.heartbeat_s is not None and self.protocol == "dynamixel2" and self.return_delay_s > 0:
            quick = [replace(self, return_delay_s=0.0, baud=b) for b in (self.baud, *bauds)]
        singles = [
            next((replace(self, rate_hz=r) for r in rates if r != self.rate_hz
                  and replace(self, rate_hz=r).passes), None),
            next((replace(self, baud=b) for b in bauds if replace(self, baud=b).passes), None),
            next((replace(self, watchdog_s=w) for w in watchdogs
                  if replace(self, watchdog_s=w).passes), None),
            next((o for o in quick if o.passes), None),
        ]
        found = [o for o in singles if o is not None]
        if found:
            return found
        pairs = (
            [replace(self, baud=b, rate_hz=r) for b in bauds for r in rates],
            [replace(self, watchdog_s=w, rate_hz=r) for w in watchdogs for r in rates],
            [replace(self, baud=b, watchdog_s=w) for b in bauds for w in watchdogs],
            [replace(self, baud=b, watchdog_s=w, rate_hz=r)
             for b in bauds for w in watchdogs for r in rates],
        )
        for group in pairs:
            o = next((x for x in group if x.passes), None)
            if o is not None:
                return [o]
        return []


def _words(link: Link, option: Link) -> str:
    parts = []
    if option.rate_hz != link.rate_hz:
        parts.append(f"--rate {option.rate_hz:g}")
    if option.baud != link.baud:
        device = "servos" if link.protocol in ("dynamixel2", "lx16a") else "controller"
        parts.append(f"--baud {option.baud} (and set the {device} to it)")
    if option.watchdog_s != link.watchdog_s:
        parts.append(f"--watchdog-ms {option.watchdog_s * 1e3:g}")
    if option.return_delay_s != link.return_delay_s:
        parts.append(f"return_delay_us = {option.return_delay_s * 1e6:g} in the robot file's [calibration] "
                     "(the startup sets the servos to it)")
    return " with ".join(parts)


def fitting_rate(link: Link) -> float | None:
    """The fastest of `RATES` at or below the link's rate that passes (the default rate)."""

    for r in RATES:
        if r <= link.rate_hz + 1e-9 and replace(link, rate_hz=r).passes:
            return r
    return None
