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

A command holds from its time until the next one. The command of control step k is the one in
force at k / rate: the script is sampled on the controller's own clock, never on the wall clock,
so two drives of one script give the same commands and the same joint targets to the bit.
"""

from __future__ import annotations

import math
import pathlib
import tomllib
from dataclasses import dataclass

from ..controller import Command
from ..errors import HexaposeError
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
    for i, c in enumerate(raw):
        where = f"commands file {path}: command {i + 1}"
        bad = sorted(set(c) - set(KEYS_ALLOWED))
        if bad:
            raise HexaposeError(f"{where}: unknown key {bad[0]!r}; expected {', '.join(KEYS_ALLOWED)}")
        if "t" not in c:
            raise HexaposeError(f"{where}: no t (s from the start)")
        t = _number(where, "t", c["t"])
        if t < 0 or (entries and t <= entries[-1].t):
            after = f" after the previous command's {entries[-1].t:g} s" if entries else " >= 0"
            raise HexaposeError(f"{where}: t = {t:g} s must come{after}: commands are in time order")
        v = _numbers(where, "velocity", c.get("velocity", [0.0, 0.0, 0.0]), 3)
        attitude = c.get("attitude_deg")
        gait = c.get("gait")
        if gait is not None and gait not in GAITS:
            raise HexaposeError(f"{where}: unknown gait {gait!r}; expected {', '.join(GAITS)}")
        entries.append(ScriptEntry(
            t=t,
            velocity=(v[0], v[1], math.radians(v[2])),
            height=_number(where, "height", c["height"], positive=True) if "height" in c else None,
            attitude=(tuple(math.radians(a) for a in _numbers(where, "attitude_deg", attitude, 3))  # type: ignore[arg-type]
                      if attitude is not None else None),
            offset=_numbers(where, "offset", c["offset"], 2) if "offset" in c else None,  # type: ignore[arg-type]
            gait=gait,
            step_height=_number(where, "step_height", c["step_height"]) if "step_height" in c else None,
            cycle_time=(_number(where, "cycle_time", c["cycle_time"], positive=True)
                        if "cycle_time" in c else None),
        ))
    return CommandScript(entries, source=f"commands file {path}")
