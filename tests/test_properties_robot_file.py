"""Property tests of the robot file: whatever a robot file says, loading it and the actions a
user takes next (solve, URDF, MJCF compiled by MuJoCo, a few simulation steps) give a result
or a HexaposeError with a one-line message (naming the file, for the load), never another
exception, a non-finite result or a model MuJoCo refuses (tests/contract.py).

The robot files are the packaged ones with one to three edits drawn by hypothesis: a number
replaced by an extreme (0, -0, 1e308, 1e-300, NaN, inf, ...) or any float or integer, a value
of another type, a key or table deleted, a leg removed or added. fuzz/fuzz_robot_file.py
does the same at scale (`make fuzz`).

LISTED keeps the reproducers of the crashes issue 9 listed and those these tests and the fuzzer
found (all fixed): each is held to the contract on its own.
"""

from __future__ import annotations

import copy
import math
import tomllib
import xml.etree.ElementTree as ET
from typing import Any, Callable

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from contract import PROPERTY, Violation, attempt, dumps, finite_or_violation, run_cli_subprocess
from hexapose import CORRECTIONS, HexaposeError, Pose, Robot
from hexapose.export.urdf import robot_to_urdf
from hexapose.robot_file import parse_robot_toml
from hexapose.robots import packaged_robot_names, packaged_robot_path
from hexapose.sim.mjcf import robot_to_mjcf
from hexapose.sim.robot import SimRobot

LABEL = "fuzzed.toml"
BASES = {name: tomllib.loads(packaged_robot_path(name).read_text(encoding="utf-8"))
         for name in packaged_robot_names()}
GOAL = Pose.from_euler([0.0, 0.0, 0.22], [5.0, 8.0, 5.0], "paper", degrees=True)
SIM_STEPS = 20




# strategies -------------------------------------------------------------------------------------

EXTREMES = (0, 0.0, -0.0, 1, -1, 1e308, -1e308, 1e-300, -1e-300, 5e-324, math.nan, math.inf,
            -math.inf, 2**63 - 1, -(2**63), 1e20, 1e-9, 1e9)
numbers = st.one_of(st.sampled_from(EXTREMES), st.floats(), st.integers(-(2**63), 2**63 - 1))
odd_values = st.one_of(
    numbers, st.text(max_size=12), st.booleans(), st.lists(numbers, max_size=4),
    st.just({}), st.dictionaries(st.text(max_size=4), numbers, max_size=2),
)


def _paths(node: Any, path: tuple = ()) -> list[tuple]:
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        out.append((*path, k))
        out.extend(_paths(v, (*path, k)))
    return out


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


@st.composite
def robot_documents(draw: st.DrawFn) -> dict[str, Any]:
    """A packaged robot's document with one to three edits."""
    doc = copy.deepcopy(BASES[draw(st.sampled_from(sorted(BASES)))])
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(("number", "number", "number", "scale", "value", "delete", "leg")))
        paths = _paths(doc)
        if kind in ("number", "scale"):
            paths = [p for p in paths if _is_number(_node(doc, p))]
        if not paths:
            continue
        if kind == "leg" and isinstance(doc.get("legs"), list) and doc["legs"]:
            _edit_legs(draw, doc)
            continue
        p = draw(st.sampled_from(paths))
        parent = _node(doc, p[:-1])
        if kind == "number":
            parent[p[-1]] = draw(numbers)
        elif kind == "scale":
            parent[p[-1]] = parent[p[-1]] * draw(st.sampled_from((1e-300, 1e-9, 1e3, 1e9, 1e300, -1.0)))
        elif kind == "value":
            parent[p[-1]] = draw(odd_values)
        else:
            del parent[p[-1]]
    return doc


def _edit_legs(draw: st.DrawFn, doc: dict[str, Any]) -> None:
    """Remove a leg with its foothold, or add a copy of one under a drawn name."""
    legs = doc["legs"]
    stance = doc.get("stance")
    footholds = stance.get("footholds") if isinstance(stance, dict) else None
    i = draw(st.integers(0, len(legs) - 1))
    if draw(st.booleans()):
        gone = legs.pop(i)
        if isinstance(gone, dict) and isinstance(footholds, dict):
            footholds.pop(gone.get("name"), None)
        return
    new = copy.deepcopy(legs[i])
    if not isinstance(new, dict):
        return
    name = draw(st.one_of(st.sampled_from(("7", "8", "9", "1", "L1", "x" * 33)), st.text(max_size=8)))
    if isinstance(footholds, dict) and new.get("name") in footholds:
        footholds[name] = copy.deepcopy(footholds[new["name"]])
    new["name"] = name
    legs.insert(draw(st.integers(0, len(legs))), new)


def _node(doc: Any, path: tuple) -> Any:
    for k in path:
        doc = doc[k]
    return doc


# the actions ---------------------------------------------------------------------------------------

def first_violation(text: str) -> Violation | None:
    """Load `text` and take the next actions; the first break of the contract, if any."""
    robot, v, refused = attempt("load", lambda: Robot(parse_robot_toml(text, LABEL)), label=LABEL)
    if v is not None or refused:
        return v
    q_stance = None
    for pose_name, pose in (("stance", robot.stance_pose), ("goal", GOAL)):
        for c in CORRECTIONS:
            if c == "rolling" and pose_name == "goal" and \
                    np.linalg.norm(robot.stance_pose.position - GOAL.position) > 1.0:
                continue  # a rolling path of 10^4 steps per metre: kept small in pytest's process
            q, v, _ = attempt(f"solve {pose_name} {c}", lambda: robot.solve(pose, correction=c))
            v = v or (finite_or_violation(f"solve {pose_name} {c}", q) if q is not None else None)
            if v is not None:
                return v
            if pose_name == "stance" and c == "none":
                q_stance = q
    urdf, v, _ = attempt("urdf", lambda: robot_to_urdf(robot.spec))
    if v is not None:
        return v
    if urdf is not None:
        _, v, _ = attempt("urdf", lambda: ET.fromstring(urdf))
        if v is not None:
            return v
        if any(w in urdf.lower().replace('"', " ").split() for w in ("nan", "inf", "-inf")):
            return Violation("urdf", "non-finite", text="a non-finite number in the URDF")
    try:
        robot_to_mjcf(robot.spec)
    except ValueError:
        pass  # a robot MJCF cannot name (clashing leg prefixes): the CLI reports it in one line
    else:
        sim, v, _ = attempt("mjcf", lambda: SimRobot(robot.spec))
        if v is not None:
            return v
        if q_stance is not None:
            def stand() -> np.ndarray:
                sim.reset(q_stance, robot.stance_pose.position, robot.stance_pose.rotation)
                sim.step(SIM_STEPS)
                return sim.data.qpos
            qpos, v, _ = attempt("sim", stand)
            return v or (finite_or_violation("sim", qpos) if qpos is not None else None)
    return None


def assert_keeps_the_contract(text: str) -> None:
    v = first_violation(text)
    if v is not None:
        raise AssertionError(f"{v}\n--- robot file ---\n{text}")


@PROPERTY(max_examples=150)
@given(robot_documents())
def test_an_edited_robot_file_loads_and_works_or_is_refused_in_one_line(doc):
    assert_keeps_the_contract(dumps(doc))


@PROPERTY(max_examples=100)
@given(robot_documents(), st.data())
def test_a_damaged_robot_file_text_is_refused_in_one_line_naming_the_file(doc, data):
    """Truncated text, a line dropped, random bytes (decoded as the loader would, with
    replacement characters) or a stray character: refused or loaded, never a crash."""
    text = dumps(doc)
    cut = data.draw(st.integers(0, len(text)))
    how = data.draw(st.sampled_from(("truncate", "drop line", "insert")))
    if how == "truncate":
        text = text[:cut]
    elif how == "drop line":
        lines = text.splitlines()
        del lines[data.draw(st.integers(0, len(lines) - 1))]
        text = "\n".join(lines)
    else:
        junk = data.draw(st.one_of(st.binary(min_size=1, max_size=6).map(lambda b: b.decode("utf-8", "replace")),
                                   st.sampled_from(("\ufeff", "\u0000", "[", "]", "=", "\"", "[[legs]]\n", "\n"))))
        text = text[:cut] + junk + text[cut:]
    assert_keeps_the_contract(text)


# listed cases: the and the fuzzer's, each a robot file that once broke the contract -------

def _edited(base: str, edit: Callable[[dict[str, Any]], None]) -> str:
    doc = copy.deepcopy(BASES[base])
    edit(doc)
    return dumps(doc)


def _set(path: tuple, value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        _node(doc, path[:-1])[path[-1]] = value
    return edit


LISTED = {
    # the issue's
    "urdf-overflow": _edited("paper-hexapod", _set(("legs", 0, "tibia_length"), 1e308)),
    "rolling-far-stance": _edited("paper-hexapod", _set(("stance", "body_position"), [1e20, 0.0, 0.29])),
    "masses-huge": _edited("paper-hexapod", _set(("masses", "foot"), 1e308)),
    "masses-tiny": _edited("paper-hexapod", _set(("masses", "coxa"), 1e-300)),
    "positions-huge": _edited("paper-hexapod-point", _set(("legs", 5, "root_position"), [0.0, 0.1, 1.7976931348623157e308])),
    # found by the fuzzer and fixed on this branch
    "name-control-character": _edited("paper-hexapod", _set(("name",), "robot\u0000")),
    "femur-a-nanometre": _edited("paper-hexapod-point", _set(("legs", 2, "femur_length"), 1e-9)),
    "coxa-a-nanometre": _edited("paper-hexapod", _set(("legs", 2, "coxa_length"), 1e-9)),
    "root-position-1e8-m": _edited("paper-hexapod", _set(("legs", 0, "root_position"), [-2.635e8, -1e8, 0.0])),
    "tibia-a-picometre": _edited("paper-hexapod-point", _set(("legs", 2, "tibia_length"), 1e-12)),
    "femur-a-picometre": _edited("paper-hexapod", _set(("legs", 0, "femur_length"), 1.2e-10)),
}


# listed cases run through the command line (in a child process: a Rust abort must not end
# the test session) instead of first_violation's actions
LISTED_CLI = {
    "rolling-far-stance": ["solve", "--robot", "{robot}", "--correction", "rolling", "--json"],
}


@pytest.mark.parametrize("case", list(LISTED))
def test_listed_case_keeps_the_contract(case, tmp_path):
    if case in LISTED_CLI:
        path = tmp_path / "robot.toml"
        path.write_text(LISTED[case], encoding="utf-8")
        v = run_cli_subprocess([a.format(robot=path) for a in LISTED_CLI[case]])
    else:
        v = first_violation(LISTED[case])
    assert v is None, str(v)


def test_a_stance_whose_feet_cannot_reach_the_ground_is_refused_at_load():
    """Issue 9: a stance the legs cannot stand in (the body 1 m up, legs of 0.44 m) loaded,
    and only the first solve failed. A robot file's stance must be one the robot can take."""
    text = _edited("paper-hexapod", _set(("stance", "body_position"), [0.0, 0.0, 1.0]))
    with pytest.raises(HexaposeError) as info:
        Robot(parse_robot_toml(text, LABEL))
    assert str(info.value).startswith(f"{LABEL}: stance")
