"""The page's messages at the server's boundary: what each kind holds, the range of each value,
and how many of each a connection may send.

Every message from a tab is untrusted (another program can speak to the WebSocket as well as
the page). `decode` turns a frame into a message or says, in one `HexaposeError`, why not: a
binary frame, a text longer than `MAX_TEXT`, not JSON (NaN and Infinity are not JSON), nested
deeper than the JSON reader goes, not an object, a type not in `FIELDS`, a field the kind does
not have. The value readers (`number`, `integer`, `flag`, `choice`) refuse a value of the wrong
JSON type (`"level": "false"` is a string, not false; `true` is not a number) and a number that
is not finite or is beyond its range, saying the range. The ranges of the body's pose are the
controller's limits' order of magnitude (`PageBounds`, ten times each limit): a value beyond
them is no slider's and no sane program's, it is refused; one within them but beyond the
controller's own limits is the controller's to clamp, and the page shows that clamp in words.

`BUDGETS`: per connection, the messages of each kind a second (a token bucket: rate and
burst). Kinds that set a state (velocity, pose, step height, solve) are coalesced beyond their
rate: the latest waits and is taken when the budget allows, the ones it replaced are dropped
(only the latest matters); the others (record, configure, gait, take_control, ping) are refused
beyond it with an error message.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any, Iterable

from ..errors import HexaposeError

__all__ = ["decode", "number", "integer", "flag", "choice", "PageBounds", "FIELDS", "DRIVING",
           "COALESCED", "BUDGETS", "READ_BUDGET", "FLOOD_CLOSE_S", "WATCH_READ_BUDGET", "ERROR_BUDGET", "MAX_TEXT",
           "MAX_FRAME", "POSE_FIELDS", "fields_of", "SEQ_MAX"]

MAX_TEXT = 4096
"""characters: the longest message answered (the page's longest is about 200)"""
MAX_FRAME = 65536
"""bytes: a WebSocket frame longer than this closes the connection (1009, websockets' own
check, before the message is read); one between MAX_TEXT and this is refused in words"""

FIELDS: dict[str, tuple[str, ...]] = {
    "velocity": ("axes", "seq"),
    "pose": ("pose",),
    "gait": ("gait",),
    "step_height": ("m",),
    "configure": ("correction", "level"),
    "record": ("on",),
    "take_control": (),
    "solve": ("pose", "correction", "seq"),
    "ping": ("seq",),
}
"""Each kind of message a tab may send, and its fields (besides "type")."""

POSE_FIELDS = ("x", "y", "height", "angles_deg", "convention")

DRIVING = frozenset({"velocity", "pose", "gait", "step_height", "configure", "record"})
"""The kinds that command the robot (or its recordings): the driving tab's alone."""

COALESCED = frozenset({"velocity", "pose", "step_height", "solve"})
"""The kinds whose latest alone matters: beyond their rate, the latest waits (module doc)."""

BUDGETS: dict[str, tuple[float, float]] = {
    "velocity": (120.0, 60.0),  # the page: 20 a second while held, and each change (one a frame)
    "pose": (120.0, 60.0),  # one a frame while a slider is dragged
    "step_height": (120.0, 60.0),
    "solve": (60.0, 20.0),  # one a frame in the kinematics mode; a rolling solve is 0.4 ms
    "gait": (5.0, 5.0),
    "configure": (1.0, 3.0),  # each change restarts the controller
    "record": (2.0, 4.0),  # each stop writes a folder (seconds of work, in a writer thread)
    "take_control": (2.0, 4.0),
    "ping": (20.0, 20.0),
}
"""Messages a second and burst, per connection and kind."""
READ_BUDGET = (400.0, 400.0)
"""Frames a second and burst, per connection, of any kind: beyond, that connection is not
read until its budget allows (the WebSocket and then TCP push back on that client alone)."""
WATCH_READ_BUDGET = (100.0, 100.0)
"""The same for a tab that does not drive while another does (it may solve, ping, take
control: a page sends far fewer), so that watchers cannot take the web thread's time from the
driving tab."""
FLOOD_CLOSE_S = 3.0
"""A connection held back by its read budget this long without a break is closed (WebSocket
code 1008, policy violation). A page never sends that much (the budgets above are several
times its rates); a flood's sender fills the socket buffers with tens of thousands of
messages in its first seconds, and without this the server would go on reading them, at the
budget, for a minute or more after the sender stopped or went away."""
ERROR_BUDGET = (10.0, 40.0)
"""Error messages a second and burst, per connection: beyond, they are counted and the count
said with the next one that goes out."""


def _reject_constant(name: str) -> Any:
    raise HexaposeError(f"{name} is not a JSON number: numbers must be finite")


def decode(data: str | bytes) -> dict[str, Any]:
    """One WebSocket frame as a message (module doc); a frame that is not one raises
    HexaposeError saying why."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        raise HexaposeError(f"a binary frame ({len(data)} bytes) is refused: messages are JSON text")
    if len(data) > MAX_TEXT:
        raise HexaposeError(f"a message of {len(data)} characters is refused: at most {MAX_TEXT}")
    try:
        msg = json.loads(data, parse_constant=_reject_constant)
    except RecursionError:
        raise HexaposeError("a message nested deeper than the JSON reader goes is refused") from None
    except ValueError as exc:  # JSONDecodeError, and an integer of more digits than Python reads
        raise HexaposeError(f"not a JSON message: {str(exc)[:120]}") from None
    if not isinstance(msg, dict):
        raise HexaposeError(f"a message must be a JSON object with a \"type\", not {_json_type(msg)}")
    kind = msg.get("type")
    if not isinstance(kind, str) or kind not in FIELDS:
        raise HexaposeError(f"unknown message type {_shown(kind)}; expected one of {', '.join(FIELDS)}")
    _only(msg, ("type", *FIELDS[kind]), f"a {kind} message")
    return msg


def _only(obj: dict[str, Any], allowed: Iterable[str], what: str) -> None:
    allowed = tuple(allowed)
    extra = [k for k in obj if k not in allowed]
    if extra:
        names = ", ".join(_shown(k) for k in extra[:3]) + (" ..." if len(extra) > 3 else "")
        raise HexaposeError(f"unknown field {names} in {what}; it has {', '.join(allowed)}")


def fields_of(obj: Any, allowed: Iterable[str], what: str) -> dict[str, Any]:
    """`obj` as an object with no field but `allowed` (what: its name in the error)."""
    if not isinstance(obj, dict):
        raise HexaposeError(f"{what} must be a JSON object, not {_json_type(obj)}")
    _only(obj, allowed, what)
    return obj


def _json_type(v: Any) -> str:
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "an object"
    return "null" if v is None else type(v).__name__


def _shown(v: Any) -> str:
    text = repr(v)
    return text if len(text) <= 40 else text[:37] + "..."


def number(v: Any, what: str, lo: float, hi: float, unit: str = "") -> float:
    """`v` as a float in [lo, hi]; a non-number (a boolean, a string), a non-finite or an
    out-of-range one raises HexaposeError with the range."""
    unit_s = f" {unit}" if unit else ""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise HexaposeError(f"{what} must be a number ({lo:g} to {hi:g}{unit_s}), not {_json_type(v)} "
                            f"{_shown(v)}")
    try:
        x = float(v)
    except OverflowError:  # an integer beyond a float's range
        x = math.inf if v > 0 else -math.inf
    if not math.isfinite(x) or not lo <= x <= hi:
        raise HexaposeError(f"{what} {x:g}{unit_s} is out of range: {lo:g} to {hi:g}{unit_s}")
    return x


def integer(v: Any, what: str, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise HexaposeError(f"{what} must be a whole number ({lo} to {hi}), not {_json_type(v)} {_shown(v)}")
    if not lo <= v <= hi:
        raise HexaposeError(f"{what} {_shown(v)} is out of range: {lo} to {hi}")
    return v


def flag(v: Any, what: str) -> bool:
    """`v` as a boolean: JSON true or false only (the string "false" is not false)."""
    if not isinstance(v, bool):
        raise HexaposeError(f"{what} must be true or false (a JSON boolean), not {_json_type(v)} {_shown(v)}")
    return v


def choice(v: Any, what: str, options: Iterable[str]) -> str:
    options = tuple(options)
    if not isinstance(v, str) or v not in options:
        raise HexaposeError(f"unknown {what} {_shown(v)}; expected one of {', '.join(options)}")
    return v


SEQ_MAX = 2 ** 53
"""a page's sequence numbers are JavaScript's exact integers"""


@dataclass(frozen=True)
class PageBounds:
    """The range of each value of a page's pose and step height (module doc): the controller's
    limits times `FACTOR` (its offset, its height range's top, its highest step), attitudes
    within a turn either way."""

    offset_m: float = 1.0
    height_m: float = 5.0
    step_height_m: float = 1.0
    angle_deg: float = 180.0

    FACTOR = 10.0

    @classmethod
    def from_limits(cls, limits: dict[str, Any]) -> "PageBounds":
        f = cls.FACTOR
        return cls(offset_m=f * float(limits["max_offset"]), height_m=f * float(limits["height_range"][1]),
                   step_height_m=f * float(limits["max_step_height"]))

    @classmethod
    def for_robot(cls, robot: Any) -> "PageBounds":
        """From the controller's limits for `robot` (its robot file's [controller] table)."""
        from ..controller import Controller

        return cls.from_limits(Controller(robot).limits)
