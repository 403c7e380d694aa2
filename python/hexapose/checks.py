"""The checks of what a person, a file or a program asks of a run: flags that must be bools and
numbers that must be in a range (the ranges are `hexapose.limits`', each defined there once
with why). One place, so that the command line, the commands file, the settings objects, the
Python API and the page refuse the same values in the same words.

- `flag(name, value)`: a Python bool or a numpy bool, else `FlagError` naming `name` (a string
  "false" is truthy, a NaN too: never taken by its truth value; 0 and 1 are refused as well,
  as a number in a flag's place is a load, a count or a typo more often than a bool);
- `in_range(name, value, lo, hi, unit, limit)`: a finite number in [lo, hi], else `LimitError`
  whose message names the value, the range, the unit and the limit's name (its why is in
  `hexapose.limits`), e.g. "watchdog 1e+308 ms is outside 1 .. 1000 ms (WATCHDOG_MS_RANGE)";
- `at_most(name, value, hi, unit, limit)`: a finite number in (0, hi].

The command line's argument types (`hexapose.options.in_range`) check the same ranges; the
page's messages can call these directly.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .errors import FlagError, LimitError

__all__ = ["flag", "optional_flag", "in_range", "at_most", "number"]


def flag(name: str, value: Any) -> bool:
    """`value` as a bool when it is a Python bool or a numpy bool; else `FlagError` naming
    `name` and what was given."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise FlagError(f"{name} must be True or False, got {value!r} ({type(value).__name__})",
                    argument=name, value=value)


def optional_flag(name: str, value: Any) -> bool | None:
    """As `flag`, None allowed (the default chosen elsewhere)."""
    return None if value is None else flag(name, value)


def number(name: str, value: Any, unit: str = "") -> float:
    """`value` as a finite float (a bool, a string or a NaN refused, `LimitError`)."""
    suffix = f" {unit}" if unit else ""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise LimitError(f"{name} must be a number{(' (' + unit + ')') if unit else ''}, got {value!r}",
                         limit=name, value=value, maximum=None)
    x = float(value)
    if not math.isfinite(x):
        raise LimitError(f"{name} must be a finite number, got {x!r}{suffix}", limit=name, value=x,
                         maximum=None)
    return x


def in_range(name: str, value: Any, lo: float, hi: float, unit: str, limit: str) -> float:
    """`value` as a float in [lo, hi] (`unit` for the message, `limit` the range's name in
    `hexapose.limits`); else `LimitError` naming the value and the range."""
    x = number(name, value, unit)
    if not lo <= x <= hi:
        raise LimitError(f"{name} {x:g} {unit} is outside {lo:g} .. {hi:g} {unit} ({limit}, "
                         f"hexapose.limits says why)", limit=limit, value=x, minimum=lo, maximum=hi)
    return x


def at_most(name: str, value: Any, hi: float, unit: str, limit: str) -> float:
    """`value` as a float in (0, hi]; else `LimitError` naming the value and the range."""
    x = number(name, value, unit)
    if not 0.0 < x <= hi:
        raise LimitError(f"{name} {x:g} {unit} is outside (0, {hi:g}] {unit} ({limit}, "
                         f"hexapose.limits says why)", limit=limit, value=x, minimum=0.0, maximum=hi)
    return x
