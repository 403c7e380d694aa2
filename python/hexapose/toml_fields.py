"""The typed getters of hexapose's TOML files (robot files, scenarios).

Every value is read with its dotted key (e.g. `legs[2].femur_length`) and checked for its
type, finiteness and range as it is read, so that every problem is one line naming the file,
the key and what is wrong: a builder editing the file by hand finds the line to fix without
reading code. The error raised is the file kind's (`FieldReader(label, error)`).
"""

from __future__ import annotations

import math
import tomllib
from typing import Any, NoReturn

import numpy as np

from .errors import HexaposeError
from .limits import ANGLE_MAX_DEG

__all__ = ["FieldReader", "frozen", "type_name"]

# a robot's name is the URDF's and the MJCF's robot name, an XML attribute: no control
# characters (XML 1.0 cannot carry most of them in any form) and no U+FFFE, U+FFFF
_NOT_XML = frozenset(chr(c) for c in (*range(0x20), *range(0x7F, 0xA0), 0xFFFE, 0xFFFF))


def frozen(a: np.ndarray) -> np.ndarray:
    out = np.array(a, dtype=np.float64)
    out.setflags(write=False)
    return out


def type_name(x: Any) -> str:
    names = {bool: "a boolean", int: "an integer", float: "a float", str: "a string",
             list: "an array", dict: "a table"}
    return names.get(type(x), type(x).__name__)


class FieldReader:
    """Typed getters of a TOML file labelled `label` that raise `error` (the file kind's
    HexaposeError: RobotFileError, ScenarioFileError) naming the file and the dotted key."""

    def __init__(self, label: str, error: type[HexaposeError] = HexaposeError) -> None:
        self.label = label
        self.error = error

    def fail(self, key: str, problem: str) -> NoReturn:
        where = f"{self.label}: {key}" if key else self.label
        raise self.error(f"{where}: {problem}")

    def document(self, text: str, schema_version: int, required: set[str],
                 optional: set[str]) -> dict[str, Any]:
        """The TOML document `text`, its top-level keys checked and its `schema` equal to
        `schema_version`."""
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            # tomllib's message ends with "(at line N, column M)"; failed outside this
            # handler, so that the error carries no chained TOML traceback
            syntax_error = f"TOML syntax error: {exc}"
        else:
            self.keys(doc, "", required=required, optional=optional)
            schema = self.integer(doc, "schema")
            if schema != schema_version:
                self.fail("schema", f"unsupported schema version {schema}; "
                                    f"this hexapose reads {schema_version}")
            return doc
        self.fail("", syntax_error)

    def per_leg_table(self, t: dict[str, Any], dotted: str, leg_names: tuple[str, ...],
                      need: str) -> dict[str, Any]:
        """The table at `dotted` with one key per leg name, no other and none missing
        (`need`: what every leg needs there, for the message)."""
        x = self.table(t, dotted)
        unknown = [key for key in x if key not in leg_names]
        if unknown:
            self.fail(f"{dotted}.{unknown[0]}", f"names no leg (legs are {', '.join(leg_names)})")
        missing = [n for n in leg_names if n not in x]
        if missing:
            self.fail(f"{dotted}.{missing[0]}", f"missing key (every leg needs {need})")
        return x

    def keys(self, t: dict[str, Any], where: str, required: set[str] = frozenset(),
             optional: set[str] = frozenset()) -> None:
        prefix = f"{where}." if where else ""
        for key in t:
            if key not in required and key not in optional:
                allowed = ", ".join(sorted(required | optional))
                self.fail(f"{prefix}{key}", f"unknown key (allowed here: {allowed})")
        for key in sorted(required):
            if key not in t:
                self.fail(f"{prefix}{key}", "missing key")

    @staticmethod
    def _leaf(dotted: str) -> str:
        return dotted.rsplit(".", 1)[-1]

    def table(self, t: dict[str, Any], dotted: str) -> dict[str, Any]:
        x = t[self._leaf(dotted)]
        if not isinstance(x, dict):
            self.fail(dotted, f"must be a table, got {type_name(x)}")
        return x

    def string(self, t: dict[str, Any], dotted: str) -> str:
        x = t[self._leaf(dotted)]
        if not isinstance(x, str):
            self.fail(dotted, f"must be a string, got {type_name(x)}")
        if dotted == "name" and not x.strip():
            self.fail(dotted, "must not be empty")
        if dotted == "name" and any(c in _NOT_XML for c in x):
            self.fail(dotted, f"{x!r} has a control character (or U+FFFE, U+FFFF), which a "
                              "URDF or MJCF robot name cannot carry")
        return x

    def integer(self, t: dict[str, Any], dotted: str) -> int:
        x = t[self._leaf(dotted)]
        if isinstance(x, bool) or not isinstance(x, int):
            self.fail(dotted, f"must be an integer, got {type_name(x)}")
        return x

    def choice(self, t: dict[str, Any], dotted: str, allowed: tuple[str, ...]) -> str:
        x = self.string(t, dotted)
        if x not in allowed:
            options = " | ".join(f'"{a}"' for a in allowed)
            self.fail(dotted, f"unknown value {x!r}, expected {options}")
        return x

    def _as_float(self, x: Any, dotted: str) -> float:
        # bool is an int in Python, but `true` is never a length
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            self.fail(dotted, f"must be a number, got {type_name(x)}")
        f = float(x)
        if not math.isfinite(f):
            self.fail(dotted, f"must be finite, got {x!r}")
        return f

    def number(self, t: dict[str, Any], dotted: str) -> float:
        return self._as_float(t[self._leaf(dotted)], dotted)

    def positive(self, t: dict[str, Any], dotted: str) -> float:
        f = self.number(t, dotted)
        if not f > 0.0:
            self.fail(dotted, f"must be > 0, got {f!r}")
        return f

    def in_range(self, t: dict[str, Any], dotted: str, lo: float, hi: float, unit: str,
                 also: str = "") -> float:
        """A number in [lo, hi] (`also`: what else is allowed, for the message)."""
        f = self.number(t, dotted)
        if not lo <= f <= hi:
            extra = f" {also}" if also else ""
            self.fail(dotted, f"{f!r} {unit} is outside the plausible range {lo:g} to {hi:g} {unit}{extra} "
                              "(hexapose.limits)")
        return f

    def angles(self, t: dict[str, Any], dotted: str, n: int) -> np.ndarray:
        """`n` angles in degrees, each within +-ANGLE_MAX_DEG."""
        return self.vector(t, dotted, n, bound=ANGLE_MAX_DEG, unit="deg")

    def non_negative(self, t: dict[str, Any], dotted: str) -> float:
        f = self.number(t, dotted)
        if not f >= 0.0:
            self.fail(dotted, f"must be >= 0, got {f!r}")
        return f

    def int_vector(self, t: dict[str, Any], dotted: str, n: int) -> tuple[int, ...]:
        x = t[self._leaf(dotted)]
        if not isinstance(x, list):
            self.fail(dotted, f"must be an array of {n} integers, got {type_name(x)}")
        if len(x) != n:
            self.fail(dotted, f"must be an array of {n} integers, got {len(x)}")
        for j, e in enumerate(x):
            if isinstance(e, bool) or not isinstance(e, int):
                self.fail(f"{dotted}[{j}]", f"must be an integer, got {type_name(e)}")
        return tuple(x)

    def vector(self, t: dict[str, Any], dotted: str, n: int, key: str | None = None,
               bound: float | None = None, unit: str = "m") -> np.ndarray:
        # `key` is given when the leaf itself contains dots or is a leg name; `bound`: the
        # largest |element| allowed (hexapose.limits)
        x = t[key if key is not None else self._leaf(dotted)]
        if not isinstance(x, list):
            self.fail(dotted, f"must be an array of {n} numbers, got {type_name(x)}")
        if len(x) != n:
            self.fail(dotted, f"must be an array of {n} numbers, got {len(x)}")
        out = np.array([self._as_float(e, f"{dotted}[{j}]") for j, e in enumerate(x)])
        if bound is not None:
            for j, e in enumerate(out):
                if not abs(e) <= bound:
                    self.fail(f"{dotted}[{j}]", f"{float(e)!r} {unit} is outside the plausible range -{bound:g} to "
                                                f"{bound:g} {unit} (hexapose.limits)")
        return out
