"""`--commands FILE`: a timed list of commands, so that a drive repeats exactly.

The file is TOML, one `[[command]]` table per change, in time order:

    [[command]]
    t = 0.0                       # s from the start of the drive
    velocity = [0.1, 0.0, 0.0]    # forward m/s, sideways m/s, turn deg/s, in the heading frame
    [[command]]
    t = 2.0
    velocity = [0.0, 0.0, 0.0]
    height = 0.27                 # m, COG height (optional: keeps the last)
    attitude_deg = [0, 5, 0]      # roll, pitch, yaw deg of the body in the heading frame (optional)
    gait = "ripple"               # optional; also step_height (m) and cycle_time (s)

Every number is range-checked at load (`hexapose.limits`: speeds within `SPEED_MAX_M_S` and
`TURN_MAX_DEG_S`, attitudes within `COMMAND_ATTITUDE_MAX_DEG`, heights, offsets, step heights,
cycle times up to `CYCLE_TIME_MAX_S`, times up to `DURATION_MAX_S`); a value outside is refused
naming the file, the line, the command, the key, the value and the range. Within them, the
controller still bounds each command to what the robot can do (`state.clamped`).

A command holds from its time until the next one. The command of control step k is the one in
force at k / rate: the script is sampled on the controller's own clock, never on the wall clock,
so two drives of one script give the same commands and the same joint targets to the bit.
"""

from __future__ import annotations

import math
import pathlib
import re
import tomllib
from dataclasses import dataclass

from .. import limits
from ..controller import Command
from ..errors import HexaposeError, LimitError
from ..pose import Pose
from ..walk import GAITS

__all__ = ["CommandScript", "ScriptEntry", "load_script", "KEYS_ALLOWED"]

KEYS_ALLOWED = ("t", "velocity", "height", "attitude_deg", "offset", "gait", "step_height",
                "cycle_time")


@dataclass(frozen=True)
class ScriptEntry:
    t: float
    velocity: tuple[float, float, float]
    """forward m/s, sideways m/s, turn rad/s"""
    height: float | None
    attitude: tuple[float, float, float] | None
    """roll, pitch, yaw rad"""
    offset: tuple[float, float] | None
    gait: str | None
    step_height: float | None
    cycle_time: float | None


class CommandScript:
    """The commands of a script, each a `Command`, looked up by control step."""

    def __init__(self, entries: list[ScriptEntry], source: str = "script") -> None:
        if not entries:
            raise HexaposeError(f"{source}: no [[command]] entries")
        self.entries = entries
        self.source = source
        self._k = 0
        self._height: float | None = None
        self._attitude = (0.0, 0.0, 0.0)
        self._offset = (0.0, 0.0)
        self._commands = [self._command(e) for e in entries]

    def _command(self, e: ScriptEntry) -> Command:
        # posture fields not given keep the script's last ones (the controller keeps them too,
        # but a Command's pose is whole: height, offset and attitude together)
        if e.height is not None:
            self._height = e.height
        if e.attitude is not None:
            self._attitude = e.attitude
        if e.offset is not None:
            self._offset = e.offset
        pose = None
        if e.height is not None or e.attitude is not None or e.offset is not None:
            if self._height is None:
                raise HexaposeError(f"{self.source}: the command at t = {e.t:g} s sets the attitude or "
                                    "offset before any height: give height (m) in it or earlier")
            roll, pitch, yaw = self._attitude
            pose = Pose.from_euler([self._offset[0], self._offset[1], self._height],
                                   [yaw, pitch, roll], "ypr")
        return Command(velocity=e.velocity, pose=pose, gait=e.gait, step_height=e.step_height,
                       cycle_time=e.cycle_time)

    @property
    def end(self) -> float:
        """s, the time of the last command."""
        return self.entries[-1].t

    def at(self, t: float) -> Command:
        """The command in force at `t` s (the first one before its time: the drive starts at
        the first entry's command)."""
        k = self._k
        if k > 0 and self.entries[k].t > t:  # asked for an earlier time: search from the start
            k = 0
        while k + 1 < len(self.entries) and self.entries[k + 1].t <= t:
            k += 1
        self._k = k
        return self._commands[k]


_TABLE_RE = re.compile(r"^\s*\[\[\s*command\s*\]\]")
_KEY_RE = re.compile(r"^\s*([A-Za-z0-9_-]+)\s*=")


def _key_lines(text: str) -> list[dict[str, int]]:
    """For each [[command]] table in order, the 1-based line of each of its keys (tables
    written inline, as an array of tables in one line, get none: their messages name the
    command only)."""
    tables: list[dict[str, int]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if _TABLE_RE.match(line):
            tables.append({"[[command]]": number})
        elif tables:
            m = _KEY_RE.match(line)
            if m and m.group(1) not in tables[-1]:
                tables[-1][m.group(1)] = number
    return tables


def _bounded(where: str, key: str, values: tuple[float, ...], lo: float, hi: float, unit: str,
             limit: str) -> None:
    """Refuse (`LimitError`) the first of `values` outside [lo, hi], naming it and the range."""
    for j, x in enumerate(values):
        if not lo <= x <= hi:
            name = key if len(values) == 1 else f"{key}[{j}]"
            raise LimitError(f"{where}: {name} = {x:g} {unit} is outside {lo:g} .. {hi:g} {unit} "
                             f"({limit}, hexapose.limits says why)", limit=limit, value=x,
                             minimum=lo, maximum=hi)


def _numbers(where: str, key: str, value: object, n: int) -> tuple[float, ...]:
    if not (isinstance(value, list) and len(value) == n
            and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value)):
        raise HexaposeError(f"{where}: {key} must be a list of {n} numbers, got {value!r}")
    out = tuple(float(x) for x in value)
    if not all(math.isfinite(x) for x in out):
        raise HexaposeError(f"{where}: {key} must be finite, got {value!r}")
    return out


def _number(where: str, key: str, value: object, positive: bool = False) -> float:
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise HexaposeError(f"{where}: {key} must be a finite number, got {value!r}")
    if positive and not value > 0:
        raise HexaposeError(f"{where}: {key} must be > 0, got {value!r}")
    return float(value)


def load_script(path: str | pathlib.Path) -> CommandScript:
    """Read and check a commands file (module doc); raises `HexaposeError` naming the file,
    the entry and the key."""
    path = pathlib.Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise HexaposeError(f"commands file {path}: {exc.strerror or exc}") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise HexaposeError(f"commands file {path}: not valid TOML: {exc}") from None
    unknown = sorted(set(doc) - {"command"})
    if unknown:
        raise HexaposeError(f"commands file {path}: unknown top-level key {unknown[0]!r}; "
                            "expected [[command]] tables")
    raw = doc.get("command")
    if not isinstance(raw, list) or not raw:
        raise HexaposeError(f"commands file {path}: no [[command]] tables")
    entries: list[ScriptEntry] = []
    lines = _key_lines(text)
    lim = limits
    for i, c in enumerate(raw):
        if not isinstance(c, dict):
            raise HexaposeError(f"commands file {path}: command {i + 1} is not a table")
        keys = lines[i] if i < len(lines) else {}

        def at(key: str | None = None, i: int = i, keys: dict[str, int] = keys) -> str:
            line = keys.get(key) if key is not None else None
            line = line if line is not None else keys.get("[[command]]")
            return (f"commands file {path}, line {line}: command {i + 1}" if line is not None
                    else f"commands file {path}: command {i + 1}")

        where = at()
        bad = sorted(set(c) - set(KEYS_ALLOWED))
        if bad:
            raise HexaposeError(f"{where}: unknown key {bad[0]!r}; expected {', '.join(KEYS_ALLOWED)}")
        if "t" not in c:
            raise HexaposeError(f"{where}: no t (s from the start)")
        t = _number(at("t"), "t", c["t"])
        if t < 0 or (entries and t <= entries[-1].t):
            after = f" after the previous command's {entries[-1].t:g} s" if entries else " >= 0"
            raise HexaposeError(f"{at('t')}: t = {t:g} s must come{after}: commands are in time order")
        _bounded(at("t"), "t", (t,), 0.0, lim.DURATION_MAX_S, "s", "DURATION_MAX_S")
        v = _numbers(at("velocity"), "velocity", c.get("velocity", [0.0, 0.0, 0.0]), 3)
        _bounded(at("velocity"), "velocity", v[:2], -lim.SPEED_MAX_M_S, lim.SPEED_MAX_M_S, "m/s",
                 "SPEED_MAX_M_S")
        _bounded(at("velocity"), "velocity[2] (turn)", v[2:], -lim.TURN_MAX_DEG_S, lim.TURN_MAX_DEG_S,
                 "deg/s", "TURN_MAX_DEG_S")
        attitude = None
        if c.get("attitude_deg") is not None:
            attitude = _numbers(at("attitude_deg"), "attitude_deg", c["attitude_deg"], 3)
            _bounded(at("attitude_deg"), "attitude_deg", attitude, -lim.COMMAND_ATTITUDE_MAX_DEG,
                     lim.COMMAND_ATTITUDE_MAX_DEG, "deg", "COMMAND_ATTITUDE_MAX_DEG")
        height = None
        if "height" in c:
            height = _number(at("height"), "height", c["height"], positive=True)
            _bounded(at("height"), "height", (height,), *lim.COMMAND_HEIGHT_RANGE_M, "m",
                     "COMMAND_HEIGHT_RANGE_M")
        offset = None
        if "offset" in c:
            offset = _numbers(at("offset"), "offset", c["offset"], 2)
            _bounded(at("offset"), "offset", offset, -lim.COMMAND_OFFSET_MAX_M, lim.COMMAND_OFFSET_MAX_M,
                     "m", "COMMAND_OFFSET_MAX_M")
        step_height = None
        if "step_height" in c:
            step_height = _number(at("step_height"), "step_height", c["step_height"])
            _bounded(at("step_height"), "step_height", (step_height,), *lim.STEP_HEIGHT_RANGE_M, "m",
                     "STEP_HEIGHT_RANGE_M")
        cycle_time = None
        if "cycle_time" in c:
            cycle_time = _number(at("cycle_time"), "cycle_time", c["cycle_time"], positive=True)
            _bounded(at("cycle_time"), "cycle_time", (cycle_time,), 0.0, lim.CYCLE_TIME_MAX_S, "s",
                     "CYCLE_TIME_MAX_S")
        gait = c.get("gait")
        if gait is not None and gait not in GAITS:
            raise HexaposeError(f"{at('gait')}: unknown gait {gait!r}; expected {', '.join(GAITS)}")
        entries.append(ScriptEntry(
            t=t,
            velocity=(v[0], v[1], math.radians(v[2])),
            height=height,
            attitude=(tuple(math.radians(a) for a in attitude)  # type: ignore[arg-type]
                      if attitude is not None else None),
            offset=offset,  # type: ignore[arg-type]
            gait=gait,
            step_height=step_height,
            cycle_time=cycle_time,
        ))
    return CommandScript(entries, source=f"commands file {path}")
