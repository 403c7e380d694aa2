"""Lynxmotion SSC-32 / SSC-32U servo controller: ASCII group moves.

Command (Lynxmotion "SSC-32U USB Servo Controller Board User Guide", section "Servo Move or
Group Move"): `# <ch> P <pw> ... T <time> <cr>`, one `#<ch>P<pw>` per servo, all servos of one
command starting and arriving together. Channels 0-31, pulse width 500-2500 us, time in ms
(at most 65535). Spaces are optional; the encoder writes none unless asked.

`CommandParser` reads the same commands back (for the virtual controller and tests).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from .errors import FrameError, _int_in_range

__all__ = [
    "N_CHANNELS",
    "PULSE_RANGE_US",
    "MAX_TIME_MS",
    "GroupMove",
    "group_move",
    "parse_group_move",
    "CommandParser",
]

N_CHANNELS = 32
PULSE_RANGE_US = (500, 2500)
MAX_TIME_MS = 65535


@dataclass(frozen=True)
class GroupMove:
    """One group move: channel -> pulse width (us), and the move time in ms (None: as fast
    as possible)."""

    pulses_us: dict[int, int]
    time_ms: int | None


def group_move(pulses_us: Mapping[int, int] | Iterable[tuple[int, int]],
               time_ms: int | None = None, spaced: bool = False,
               limits_us: tuple[int, int] = PULSE_RANGE_US) -> bytes:
    """Encode a group move, e.g. {5: 1600, 10: 750}, 2500 -> b"#5P1600#10P750T2500\\r".

    Every value is checked again: channels 0-31 and unique, pulse widths integers within
    `limits_us` (itself within 500-2500), time 1-65535 ms."""
    lo = _int_in_range("ssc32 pulse limit", limits_us[0], *PULSE_RANGE_US)
    hi = _int_in_range("ssc32 pulse limit", limits_us[1], lo, PULSE_RANGE_US[1])
    pairs = pulses_us.items() if isinstance(pulses_us, Mapping) else pulses_us
    sep = " " if spaced else ""
    parts = []
    seen: set[int] = set()
    for channel, pulse in pairs:
        ch = _int_in_range("ssc32 channel", channel, 0, N_CHANNELS - 1)
        if ch in seen:
            raise FrameError(f"ssc32 group move: channel {ch} appears twice")
        seen.add(ch)
        pw = _int_in_range(f"ssc32 pulse width of channel {ch} (us)", pulse, lo, hi)
        parts.append(f"#{ch}{sep}P{pw}")
    if not parts:
        raise FrameError("ssc32 group move: no servos")
    if time_ms is not None:
        t = _int_in_range("ssc32 move time (ms)", time_ms, 1, MAX_TIME_MS)
        parts.append(f"T{t}")
    return (sep.join(parts) + "\r").encode("ascii")


_TOKEN = re.compile(r"\s*(#|P|T)\s*(\d{1,5})", re.IGNORECASE)


def parse_group_move(line: bytes) -> GroupMove:
    """Parse one group move (with or without the final CR). Raises `FrameError` on
    anything else, including values out of range."""
    try:
        text = bytes(line).decode("ascii")
    except UnicodeDecodeError:
        raise FrameError("ssc32 command is not ASCII") from None
    text = text.rstrip("\r")
    pos = 0
    pulses: dict[int, int] = {}
    time_ms: int | None = None
    channel: int | None = None
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = _TOKEN.match(text, pos)
        if m is None:
            raise FrameError(f"ssc32 command: unexpected text at column {pos}: {text[pos:pos + 8]!r}")
        pos = m.end()
        letter, value = m.group(1).upper(), int(m.group(2))
        if time_ms is not None:
            raise FrameError("ssc32 command: nothing may follow T<time>")
        if letter == "#":
            if channel is not None:
                raise FrameError(f"ssc32 command: channel {channel} has no P<pulse>")
            if value >= N_CHANNELS or value in pulses:
                raise FrameError(f"ssc32 command: bad or repeated channel {value}")
            channel = value
        elif letter == "P":
            if channel is None:
                raise FrameError("ssc32 command: P<pulse> without #<channel>")
            if not PULSE_RANGE_US[0] <= value <= PULSE_RANGE_US[1]:
                raise FrameError(f"ssc32 command: pulse width {value} us outside 500-2500")
            pulses[channel] = value
            channel = None
        else:
            if channel is not None or not pulses:
                raise FrameError("ssc32 command: T<time> before a complete servo move")
            if not 1 <= value <= MAX_TIME_MS:
                raise FrameError(f"ssc32 command: time {value} ms outside 1-65535")
            time_ms = value
    if channel is not None:
        raise FrameError(f"ssc32 command: channel {channel} has no P<pulse>")
    if not pulses:
        raise FrameError("ssc32 command: no servo move")
    return GroupMove(pulses_us=pulses, time_ms=time_ms)


class CommandParser:
    """Streaming reader of CR-terminated group moves: `feed(chunk)` returns the moves
    completed so far. A line that does not parse is counted in `bad_lines` and skipped; a
    line longer than `max_line` bytes is dropped up to its CR (counted too)."""

    def __init__(self, max_line: int = 512) -> None:
        self.max_line = max_line
        self._line = bytearray()
        self._overflow = False
        self.moves = 0
        self.bad_lines = 0

    def feed(self, chunk: bytes) -> list[GroupMove]:
        out: list[GroupMove] = []
        data = bytes(chunk)
        while data:
            cr = data.find(b"\r")
            if cr < 0:
                self._append(data)
                break
            self._append(data[:cr])
            data = data[cr + 1:]
            line, overflow = bytes(self._line), self._overflow
            self._line.clear()
            self._overflow = False
            if overflow:
                self.bad_lines += 1
                continue
            if line.strip() == b"":
                continue
            try:
                out.append(parse_group_move(line))
                self.moves += 1
            except FrameError:
                self.bad_lines += 1
        return out

    def _append(self, data: bytes) -> None:
        if self._overflow:
            return
        self._line += data
        if len(self._line) > self.max_line:
            self._line.clear()
            self._overflow = True
