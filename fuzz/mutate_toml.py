"""Mutants of a TOML document, for the robot-file fuzzer (fuzz/fuzz_robot_file.py).

A mutant is one to four mutations of a packaged robot file, drawn from a `random.Random`
seeded per mutant, so that mutant i of seed s is the same on every machine and can be made
again from (s, i) alone. Two kinds of mutation:

- structural, on the parsed document (then written back as TOML by `dumps`): delete a key
  or a table, duplicate a table under a new key, add an unknown key, change a value's type,
  change a number (0, -x, 1e308, 1e-300, NaN, inf, a huge or tiny scale, ...), scale every
  number of a table, grow or shrink an array, add, remove or swap legs, change a name or an
  enumerated string;
- textual, on the TOML text: truncate it, delete, duplicate or swap lines, replace a number
  literal, insert random bytes (not always UTF-8) or unusual unicode, flip a byte.

Only the standard library: the fuzzer's workers import this before hexapose.
"""

from __future__ import annotations

import copy
import datetime
import math
import random
import re
import tomllib
from typing import Any, Callable

__all__ = ["dumps", "mutate", "STRUCTURAL", "TEXTUAL"]

Path = tuple[Any, ...]  # keys (str) and array indices (int) from the document's root

# numbers that break arithmetic: limits of float64, signed zeros, non-finite values, and the
# extremes of TOML's 64-bit integers
_WEIRD_NUMBERS: tuple[Any, ...] = (
    0, 0.0, -0.0, 1, -1, 1e308, -1e308, 1.7976931348623157e308, 1e-300, -1e-300, 5e-324,
    math.nan, math.inf, -math.inf, 2**63 - 1, -(2**63), 1e20, -1e20, 1e5, 1e-9, 1e9,
)
_WEIRD_VALUES: tuple[Any, ...] = (
    "", "text", "0.1", True, False, [], [1, 2], [0.0, 0.0, 0.0, 0.0], [[0.1, 0.2], [0.3]],
    ["a", "b", "c"], {}, {"x": 1.0}, datetime.datetime(1979, 5, 27, 7, 32), datetime.date(2020, 1, 1),
    datetime.time(7, 32), 3, 0.5, [1, "a", True], [{"a": 1}],
)
_WEIRD_STRINGS = (
    "", " ", "1", "up", "down", "point", "sphere", "cylinder", "paper", "ypr", "Sphere", "UP",
    "dynamixel2", "lx16a", "x" * 300, "leg 1", "1.0", "-", "_", "\u00e9", "\u0661",
    "\U0001F980", "\u202e1", "a\u0301", "\ufeff1", "\x00", "\t", "a\nb", "\\", "\"",
    "<tag>", "&amp;", "'", "nan", "inf",
)
_WEIRD_LITERALS = (
    "1e999", "-1e999", "nan", "+inf", "-inf", "-0.0", "0x7fffffffffffffff", "0o777", "0b101",
    "1_000.5", "1e-400", "99999999999999999999", "1.", ".5", "007", "1e", "+1", "1__0",
    "true", "\"0.1\"", "[]", "{}", "1979-05-27", "",
)
_UNICODE = ("\ufeff", "\u200b", "\u202e", "\u00e9", "\U0001F980", "\u0000", "\u0301", "\u2028",
            "\uffff", "\u00a0", "\u3000", "\ud7ff")


# writing TOML ---------------------------------------------------------------------------------

def _key(k: str) -> str:
    return _string(str(k))


def _string(s: str) -> str:
    out = ['"']
    for ch in s:
        if ch == '"' or ch == "\\":
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, (datetime.datetime, datetime.date, datetime.time)):
        return v.isoformat()
    if isinstance(v, list):
        return "[" + ", ".join(_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(e)}" for k, e in v.items()) + "}"
    raise TypeError(f"no TOML for {type(v).__name__}")


def _is_array_of_tables(v: Any) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(e, dict) for e in v)


def dumps(doc: dict[str, Any]) -> str:
    """TOML text of `doc` (what tomllib.loads gives back), keys always quoted."""
    lines: list[str] = []
    _table(lines, (), doc)
    return "\n".join(lines) + "\n"


def _table(lines: list[str], path: tuple[str, ...], t: dict[str, Any]) -> None:
    for k, v in t.items():
        if not isinstance(v, dict) and not _is_array_of_tables(v):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in t.items():
        if isinstance(v, dict):
            lines.append("")
            lines.append("[" + ".".join(_key(p) for p in (*path, k)) + "]")
            _table(lines, (*path, k), v)
    for k, v in t.items():
        if _is_array_of_tables(v):
            for element in v:
                lines.append("")
                lines.append("[[" + ".".join(_key(p) for p in (*path, k)) + "]]")
                for kk, vv in element.items():  # nested tables inline: one header per element
                    lines.append(f"{_key(kk)} = {_value(vv)}")


# paths into a document ------------------------------------------------------------------------

def _paths(node: Any, path: Path = ()) -> list[Path]:
    """Every path below `node` (not the root itself), depth first."""
    out: list[Path] = []
    if isinstance(node, dict):
        items = list(node.items())
    elif isinstance(node, list):
        items = list(enumerate(node))
    else:
        return out
    for k, v in items:
        out.append((*path, k))
        out.extend(_paths(v, (*path, k)))
    return out


def _dotted(path: Path) -> str:
    out = ""
    for k in path:
        out += f"[{k}]" if isinstance(k, int) else (f".{k}" if out else str(k))
    return out


def _get(doc: Any, path: Path) -> Any:
    for k in path:
        doc = doc[k]
    return doc


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _legs(doc: dict[str, Any]) -> list[dict[str, Any]] | None:
    legs = doc.get("legs")
    if isinstance(legs, list) and legs and all(isinstance(x, dict) for x in legs):
        return legs
    return None


def _name(leg: dict[str, Any]) -> str | None:
    """A leg's name, None when a mutation made it something other than a string."""
    name = leg.get("name")
    return name if isinstance(name, str) else None


def _footholds(doc: dict[str, Any]) -> dict[str, Any] | None:
    stance = doc.get("stance")
    if isinstance(stance, dict) and isinstance(stance.get("footholds"), dict):
        return stance["footholds"]
    return None


def _calibration_legs(doc: dict[str, Any]) -> dict[str, Any] | None:
    cal = doc.get("calibration")
    if isinstance(cal, dict) and isinstance(cal.get("legs"), dict):
        return cal["legs"]
    return None


# structural mutations: each changes `doc` in place and says how, None when it found nothing --

def _weird_number(rng: random.Random, x: Any) -> Any:
    r = rng.random()
    if r < 0.35:
        return rng.choice(_WEIRD_NUMBERS)
    if not _is_number(x):
        x = 1.0
    if r < 0.5:
        return -x
    if r < 0.7:  # a huge or tiny scale
        return float(x) * 10.0 ** rng.choice((-300, -30, -9, -3, -1, 1, 3, 9, 30, 300))
    if r < 0.8:  # an integer for a float, a float for an integer
        return float(x) if isinstance(x, int) else (int(x) if math.isfinite(x) else 0)
    if r < 0.9:  # a near neighbour
        return float(x) * (1.0 + rng.choice((-1, 1)) * 10.0 ** rng.choice((-15, -6, -2)))
    return rng.uniform(-1e3, 1e3)


def mut_number(doc: dict, rng: random.Random) -> str | None:
    paths = [p for p in _paths(doc) if _is_number(_get(doc, p))]
    if not paths:
        return None
    p = rng.choice(paths)
    value = _get(doc, p[:-1])[p[-1]] = _weird_number(rng, _get(doc, p))
    return f"{_dotted(p)} = {value!r}"


def mut_delete(doc: dict, rng: random.Random) -> str | None:
    paths = _paths(doc)
    if not paths:
        return None
    p = rng.choice(paths)
    del _get(doc, p[:-1])[p[-1]]
    return f"del {_dotted(p)}"


def mut_retype(doc: dict, rng: random.Random) -> str | None:
    paths = _paths(doc)
    if not paths:
        return None
    p = rng.choice(paths)
    value = _get(doc, p[:-1])[p[-1]] = copy.deepcopy(rng.choice(_WEIRD_VALUES))
    return f"{_dotted(p)} = {value!r}"


def mut_scale_table(doc: dict, rng: random.Random) -> str | None:
    """Every number in one table (or the whole file) times one factor: a robot in other units,
    a giant or a microbe."""
    tables: list[Path] = [()] + [p for p in _paths(doc) if isinstance(_get(doc, p), (dict, list))]
    p = rng.choice(tables)
    factor = rng.choice((0.0, -1.0, 1e-3, 1e3, 1e-300, 1e300, 10.0, 0.1, 1e-9, 1e9))
    for q in _paths(_get(doc, p), p):
        v = _get(doc, q)
        if _is_number(v):
            _get(doc, q[:-1])[q[-1]] = v * factor
    return f"{_dotted(p) or 'everything'} * {factor!r}"


def mut_array(doc: dict, rng: random.Random) -> str | None:
    paths = [p for p in _paths(doc) if isinstance(_get(doc, p), list)]
    if not paths:
        return None
    p = rng.choice(paths)
    a = _get(doc, p)
    r = rng.random()
    if r < 0.3 and a:
        del a[rng.randrange(len(a))]
    elif r < 0.6 and a:
        a.insert(rng.randrange(len(a) + 1), copy.deepcopy(rng.choice(a)))
    elif r < 0.8:
        a.append(rng.choice(_WEIRD_NUMBERS))
    elif r < 0.9 and a:
        a.reverse()
    else:
        a.clear()
    return f"{_dotted(p)} -> {a!r}"


def mut_duplicate_table(doc: dict, rng: random.Random) -> str | None:
    """A table copied under a new key of its parent (an unknown key, or an extra leg name)."""
    paths = [p for p in _paths(doc) if isinstance(_get(doc, p), dict)]
    if not paths:
        return None
    p = rng.choice(paths)
    parent = _get(doc, p[:-1])
    if isinstance(parent, list):
        parent.insert(p[-1], copy.deepcopy(parent[p[-1]]))
        return f"{_dotted(p)} duplicated"
    key = rng.choice(("extra", "7", "legs", "foot", str(p[-1]) + "_copy"))
    parent[key] = copy.deepcopy(parent[p[-1]])
    return f"{_dotted(p)} copied to {_dotted((*p[:-1], key))}"


def mut_add_key(doc: dict, rng: random.Random) -> str | None:
    tables = [()] + [p for p in _paths(doc) if isinstance(_get(doc, p), dict)]
    p = rng.choice(tables)
    key = rng.choice(("radius", "mass", "unknown", "schema", "name", "", " ", "\u00e9", "legs"))
    value = _get(doc, p)[key] = copy.deepcopy(rng.choice(_WEIRD_VALUES + _WEIRD_NUMBERS))
    return f"{_dotted((*p, key))} = {value!r}"


def mut_add_leg(doc: dict, rng: random.Random) -> str | None:
    """One more leg, a copy of another under a new (maybe clashing) name, with its foothold
    and servos when the file has those: past 8 legs, duplicate names, odd names."""
    legs = _legs(doc)
    if legs is None:
        return None
    new = copy.deepcopy(rng.choice(legs))
    old_name = _name(new)
    name = rng.choice(("7", "8", "9", "L1", "1", "x" * 33, "leg-7", "\u00e9", "", "a b",
                       f"{old_name}x", "leg1", "01"))
    new["name"] = name
    at = rng.randrange(len(legs) + 1)
    legs.insert(at, new)
    for table in (_footholds(doc), _calibration_legs(doc)):
        if table is not None and old_name is not None and old_name in table:
            table[name] = copy.deepcopy(table[old_name])
    return f"leg {name!r} (a copy of {old_name!r}) added as legs[{at}]"


def mut_remove_leg(doc: dict, rng: random.Random) -> str | None:
    """One leg fewer, its foothold and servos removed too, so the file stays consistent."""
    legs = _legs(doc)
    if legs is None:
        return None
    at = rng.randrange(len(legs))
    leg = legs.pop(at)
    for table in (_footholds(doc), _calibration_legs(doc)):
        if table is not None and _name(leg) is not None:
            table.pop(_name(leg), None)
    return f"legs[{at}] ({leg.get('name')!r}) removed"


def mut_swap_legs(doc: dict, rng: random.Random) -> str | None:
    """Two legs' entries swapped: whole legs, one key of two legs, or two footholds."""
    legs = _legs(doc)
    if legs is None or len(legs) < 2:
        return None
    i, j = rng.sample(range(len(legs)), 2)
    r = rng.random()
    if r < 0.4:
        legs[i], legs[j] = legs[j], legs[i]
        return f"legs[{i}] and legs[{j}] swapped"
    if r < 0.8:
        keys = sorted(set(legs[i]) & set(legs[j]))
        if not keys:
            return None
        k = rng.choice(keys)
        legs[i][k], legs[j][k] = legs[j][k], legs[i][k]
        return f"legs[{i}].{k} and legs[{j}].{k} swapped"
    ft = _footholds(doc)
    a, b = _name(legs[i]), _name(legs[j])
    if ft is None or a not in ft or b not in ft:
        return None
    ft[a], ft[b] = ft[b], ft[a]
    return f"footholds of {a!r} and {b!r} swapped"


def mut_string(doc: dict, rng: random.Random) -> str | None:
    paths = [p for p in _paths(doc) if isinstance(_get(doc, p), str)]
    if not paths:
        return None
    p = rng.choice(paths)
    value = _get(doc, p[:-1])[p[-1]] = rng.choice(_WEIRD_STRINGS)
    return f"{_dotted(p)} = {value!r}"


STRUCTURAL: tuple[tuple[Callable[[dict, random.Random], str | None], float], ...] = (
    (mut_number, 6.0),
    (mut_delete, 2.0),
    (mut_retype, 1.5),
    (mut_scale_table, 1.5),
    (mut_array, 1.0),
    (mut_duplicate_table, 0.7),
    (mut_add_key, 0.5),
    (mut_add_leg, 0.8),
    (mut_remove_leg, 0.8),
    (mut_swap_legs, 1.0),
    (mut_string, 1.2),
)


# textual mutations: bytes in, bytes out ----------------------------------------------------

_NUMBER_RE = re.compile(rb"(?<![\w.])[-+]?\d[\d_]*(\.\d+)?([eE][-+]?\d+)?(?![\w.])")


def txt_truncate(data: bytes, rng: random.Random) -> bytes:
    return data[: rng.randrange(len(data) + 1)]


def txt_lines(data: bytes, rng: random.Random) -> bytes:
    lines = data.split(b"\n")
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    r = rng.random()
    if r < 0.4:
        del lines[i]
    elif r < 0.8:
        lines.insert(j, lines[i])
    else:
        lines[i], lines[j] = lines[j], lines[i]
    return b"\n".join(lines)


def txt_literal(data: bytes, rng: random.Random) -> bytes:
    spans = [m.span() for m in _NUMBER_RE.finditer(data)]
    if not spans:
        return data
    a, b = rng.choice(spans)
    return data[:a] + rng.choice(_WEIRD_LITERALS).encode() + data[b:]


def txt_bytes(data: bytes, rng: random.Random) -> bytes:
    at = rng.randrange(len(data) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
    return data[:at] + junk + data[at:]


def txt_unicode(data: bytes, rng: random.Random) -> bytes:
    at = 0 if rng.random() < 0.2 else rng.randrange(len(data) + 1)
    return data[:at] + rng.choice(_UNICODE).encode("utf-8") + data[at:]


def txt_flip(data: bytes, rng: random.Random) -> bytes:
    if not data:
        return data
    at = rng.randrange(len(data))
    return data[:at] + bytes([data[at] ^ (1 << rng.randrange(8))]) + data[at + 1:]


TEXTUAL: tuple[tuple[Callable[[bytes, random.Random], bytes], float], ...] = (
    (txt_truncate, 1.0),
    (txt_lines, 1.5),
    (txt_literal, 2.0),
    (txt_bytes, 0.7),
    (txt_unicode, 0.7),
    (txt_flip, 0.7),
)

_TEXTUAL_SHARE = 0.25  # of mutants that get text mutations (after any structural ones)


def _pick(rng: random.Random, table: tuple[tuple[Any, float], ...]) -> Any:
    return rng.choices([f for f, _ in table], weights=[w for _, w in table])[0]


def mutate(text: str, doc: dict[str, Any], rng: random.Random) -> tuple[bytes, list[str]]:
    """A mutant of the TOML `text` (parsed: `doc`), and what each mutation did.

    Structural mutants are written by `dumps` (without the file's comments); a mutant with
    text mutations only starts from the original text, comments and all."""
    n = 1
    while n < 4 and rng.random() < 0.45:
        n += 1
    textual = rng.random() < _TEXTUAL_SHARE
    n_structural = rng.randint(0, n - 1) if textual else n
    applied: list[str] = []
    if n_structural:
        mutant = copy.deepcopy(doc)
        for _ in range(n_structural):
            for _attempt in range(5):
                op = _pick(rng, STRUCTURAL)
                how = op(mutant, rng)
                if how is not None:
                    applied.append(how)
                    break
        data = dumps(mutant).encode("utf-8")
    else:
        data = text.encode("utf-8")
    for _ in range(n - n_structural):
        op = _pick(rng, TEXTUAL)
        data = op(data, rng)
        applied.append(op.__name__.removeprefix("txt_") + " (text)")
    return data, applied


def check_round_trip(doc: dict[str, Any]) -> None:
    """`dumps` must give back the document it was given (an AssertionError otherwise)."""
    again = tomllib.loads(dumps(doc))
    if again != doc:
        raise AssertionError("dumps(doc) does not parse back to doc")
