"""Property tests of the scenario file: whatever a scenario says, loading it and what a run
does first (plan the body motion, solve it with the scenario's corrections, build the MuJoCo
model with its [sim] settings and take a few steps) give a result or a HexaposeError with a
one-line message (naming the file, for the load), never another exception or a non-finite
result (tests/contract.py).

The scenarios are the packaged ones with one to three edits drawn by hypothesis (numbers to
extremes or any float, values of another type, keys or tables deleted). Plans are kept to
MAX_SAMPLES poses in pytest's process; longer ones, and the simulation's run time, are the
listed cases' business (in a child process, with a timeout).
"""

from __future__ import annotations

import copy
import math
import tomllib
from typing import Any, Callable

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st

from contract import PROPERTY, Violation, attempt, dumps, finite_or_violation, run_cli_subprocess
from hexapose import Robot
from hexapose.cli.model import _scenario_trajectory
from hexapose.scenario import parse_scenario_toml
from hexapose.scenarios import packaged_scenario_names, packaged_scenario_path
from hexapose.sim.robot import SimRobot

LABEL = "fuzzed-scenario.toml"
BASES = {name: tomllib.loads(packaged_scenario_path(name).read_text(encoding="utf-8"))
         for name in packaged_scenario_names()}
MAX_SAMPLES = 20_000
SIM_STEPS = 20
ROBOT = Robot.default()



EXTREMES = (0, 0.0, -0.0, 1, -1, 1e308, -1e308, 1e-300, 5e-324, math.nan, math.inf, -math.inf,
            2**63 - 1, -(2**63), 1e9, 1e-9, 0.5, 3)
numbers = st.one_of(st.sampled_from(EXTREMES), st.floats(), st.integers(-(2**63), 2**63 - 1))
odd_values = st.one_of(numbers, st.text(max_size=12), st.booleans(), st.lists(numbers, max_size=6),
                       st.just({}), st.lists(st.sampled_from(("none", "paper", "rolling", "magic", "")),
                                             max_size=5))


def _paths(node: Any, path: tuple = ()) -> list[tuple]:
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        out.append((*path, k))
        out.extend(_paths(v, (*path, k)))
    return out


def _node(doc: Any, path: tuple) -> Any:
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def scenario_documents(draw: st.DrawFn) -> dict[str, Any]:
    doc = copy.deepcopy(BASES[draw(st.sampled_from(sorted(BASES)))])
    if draw(st.booleans()):  # the commented-out [sim] keys too, so that they get edited
        doc.setdefault("sim", {}).update(integrator="implicitfast", solref=[0.002, 1.0],
                                         solimp=[0.95, 0.99, 0.001, 0.5, 2.0],
                                         friction=[1.0, 0.0, 0.0], condim=3)
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(("number", "number", "number", "value", "delete")))
        paths = _paths(doc)
        if kind == "number":
            paths = [p for p in paths if isinstance(_node(doc, p), (int, float))
                     and not isinstance(_node(doc, p), bool)]
        if not paths:
            continue
        p = draw(st.sampled_from(paths))
        parent = _node(doc, p[:-1])
        if kind == "number":
            parent[p[-1]] = draw(numbers)
        elif kind == "value":
            parent[p[-1]] = draw(odd_values)
        else:
            del parent[p[-1]]
    return doc


def first_violation(text: str) -> Violation | None:
    scenario, v, refused = attempt("load", lambda: parse_scenario_toml(text, LABEL), label=LABEL)
    if v is not None or refused:
        return v
    m = scenario.motion
    if m.duration * m.control_rate <= MAX_SAMPLES:
        trajectory, v, refused = attempt("plan", lambda: _scenario_trajectory(ROBOT, scenario, m.control_rate))
        if v is not None:
            return v
        for c in ([] if refused else m.corrections):
            q, v, _ = attempt(f"plan {c}", lambda: ROBOT.solve_trajectory(trajectory, correction=c))
            v = v or (finite_or_violation(f"plan {c}", q) if q is not None else None)
            if v is not None:
                return v
    else:
        event("plan longer than MAX_SAMPLES: not run here")
    sim, v, refused = attempt("mjcf", lambda: SimRobot(ROBOT.spec, scenario.sim))
    if v is not None or refused:
        return v
    start = scenario.start_pose(ROBOT.spec)

    def stand() -> np.ndarray:
        from hexapose import Pose

        pose = Pose.from_euler(start.position, start.attitude, start.convention)
        q = ROBOT.solve(pose)
        sim.reset(q, pose.position, pose.rotation)
        sim.step(SIM_STEPS)
        return sim.data.qpos

    qpos, v, _ = attempt("sim", stand)
    return v or (finite_or_violation("sim", qpos) if qpos is not None else None)


@PROPERTY(max_examples=150)
@given(scenario_documents())
def test_an_edited_scenario_plans_and_builds_its_simulation_or_is_refused_in_one_line(doc):
    text = dumps(doc)
    v = first_violation(text)
    if v is not None:
        raise AssertionError(f"{v}\n--- scenario ---\n{text}")


# listed cases: each a scenario and the command it broke, run in a child process ----------------

def _edited(edit: Callable[[dict[str, Any]], None]) -> str:
    doc = copy.deepcopy(BASES["paper"])
    edit(doc)
    return dumps(doc)


def _set(path: tuple, value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        _node(doc, path[:-1])[path[-1]] = value
    return edit


EXPERIMENT = ["experiment", "--scenario", "{scenario}", "--corrections", "none", "--out", "{out}",
              "--no-progress"]
LISTED: dict[str, tuple[str, list[str]]] = {
    "duration-huge": (_edited(_set(("motion", "duration"), 1e9)), ["plan", "--scenario", "{scenario}"]),
    "settle-huge": (_edited(_set(("motion", "settle"), 1e9)), EXPERIMENT),
    "timestep-tiny": (_edited(_set(("sim", "timestep"), 1e-9)), EXPERIMENT),
    "control-rate-tiny": (_edited(_set(("motion", "control_rate"), 5e-324)), ["plan", "--scenario", "{scenario}"]),
}
# each listed case must be refused before any simulation starts (about a second); before the
# fixes the hangs would have run for years. The bound only tells a hang from an end, on a machine
# however loaded (the contract's own default, not a second's margin: 8 s failed all three cases
# beside the real-time tests and two other sessions' walks)
LISTED_TIMEOUT_S = 60.0


@pytest.mark.parametrize("case", list(LISTED))
def test_listed_case_keeps_the_contract(case, tmp_path):
    text, argv = LISTED[case]
    path = tmp_path / "scenario.toml"
    path.write_text(text, encoding="utf-8")
    argv = [a.format(scenario=path, out=tmp_path / "run") for a in argv]
    v = run_cli_subprocess(argv, timeout_s=LISTED_TIMEOUT_S, cwd=tmp_path)
    assert v is None, str(v)
