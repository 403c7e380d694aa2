"""Property tests of the command line's numbers: whatever numbers (or not-numbers) a user types
after --position, --attitude, --rate, --speed, --turn, --distance or --duration, `hexapose`
ends with status 0 and its output, or status 2 and one `hexapose: error:` line on stderr;
never a traceback, a killed process or a hang (tests/contract.py).

Most examples run the CLI in this process (`cli.main(argv)`, fast); their sizes are bounded
(a plan of at most MAX_SAMPLES poses) so that pytest's own process stays small. The sizes
that are not (a rate of 1e9 Hz, a walk of 1e9 m) run as child processes under a memory limit,
where a Rust abort or a runaway allocation shows as a signal instead of ending the session.

`hexapose walk` simulates each correction in MuJoCo, seconds per run: here its simulation is
replaced by what run_walk does before simulating (make the plan, check it, solve it with
each correction), the part the numbers reach.
"""

from __future__ import annotations

import math
import pathlib
import tempfile
import types
import unittest.mock
from typing import Any

import pytest
from hypothesis import Phase, event, given, settings
from hypothesis import strategies as st

from contract import PROPERTY, Violation, cli_violation, run_cli, run_cli_subprocess
from hexapose.robot import check_corrections
from hexapose.sim.mjcf import SimSettings

MAX_SAMPLES = 20_000
SHORT_SCENARIO_S = 0.2



def check(argv: list[str], v: Violation | None) -> None:
    if v is not None:
        raise AssertionError(f"hexapose {' '.join(argv)}\n{v}")


# numbers as typed ------------------------------------------------------------------------------

ODD_TEXTS = ("1e999", "-1e999", "nan", "inf", "-inf", "0x10", "", "abc", "1_0", "-0", " 1 ", "\u0661",
             "1e-400", "+1", "1e308", "-1e308", "5e-324", "1,5", "--", "-", "1e", "0.5.5")


def number_texts(lo: float | None = None, hi: float | None = None) -> st.SearchStrategy[str]:
    """What a user may type for a number: any float or integer (in [lo, hi] when given),
    written as Python would or with an exponent, or text that is no number at all."""
    if lo is None:
        floats = st.floats()
        ints = st.integers(-(10**30), 10**30)
        odd = st.one_of(st.sampled_from(ODD_TEXTS), st.text(max_size=5))
    else:
        floats = st.floats(lo, hi)
        ints = st.integers(math.ceil(lo), math.floor(hi))
        odd = st.sampled_from(("abc", "", "nan", "inf", "1,5"))
    return st.one_of(floats.map(repr), floats.map(lambda x: f"{x:e}"), ints.map(str), odd)


def three(texts: st.SearchStrategy[str]) -> st.SearchStrategy[list[str]]:
    return st.lists(texts, min_size=3, max_size=3)


@pytest.fixture(scope="module")
def short_scenario() -> Any:
    """A 0.2 s scenario file, so that a plan at rate R has 0.2 R + 1 poses."""
    from hexapose.scenarios import packaged_scenario_path

    text = packaged_scenario_path("paper").read_text(encoding="utf-8").replace(
        "duration = 4.0 ", f"duration = {SHORT_SCENARIO_S!r} ", 1)
    assert f"duration = {SHORT_SCENARIO_S!r}" in text
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "short.toml"
        path.write_text(text, encoding="utf-8")
        yield path


# solve -----------------------------------------------------------------------------------------

@PROPERTY(max_examples=150)
@given(position=three(number_texts()), attitude=three(number_texts()),
       convention=st.sampled_from(("paper", "ypr")),
       correction=st.sampled_from(("none", "paper", "holonomic")))
def test_solve_with_any_numbers_gives_angles_or_one_error_line(position, attitude, convention, correction):
    argv = ["solve", "--position", *position, "--attitude", *attitude, "--convention", convention,
            "--correction", correction, "--json"]
    check(argv, cli_violation(argv, *run_cli(argv)))


@PROPERTY(max_examples=60)
@given(position=three(number_texts(-3.0, 3.0)), attitude=three(number_texts()),
       correction=st.sampled_from(("rolling", "all")))
def test_solve_rolling_with_any_numbers_gives_angles_or_one_error_line(position, attitude, correction):
    """`rolling` steps a path from the stance, 10^4 steps per metre: positions within 3 m
    here (the rolling path of a far pose is test_huge_numbers_...)."""
    argv = ["solve", "--position", *position, "--attitude", *attitude, "--correction", correction, "--json"]
    check(argv, cli_violation(argv, *run_cli(argv)))


# plan ------------------------------------------------------------------------------------------

@PROPERTY(max_examples=60)
@given(rate=st.one_of(number_texts(-1e3, MAX_SAMPLES / SHORT_SCENARIO_S), st.sampled_from(ODD_TEXTS)),
       correction=st.sampled_from(("none", "paper", "holonomic", "rolling")))
def test_plan_with_any_rate_gives_a_trajectory_or_one_error_line(short_scenario, rate, correction):
    try:
        if float(rate) > MAX_SAMPLES / SHORT_SCENARIO_S:
            event("a text above the rate bound: not run here")
            return  # "1e308" and the like: test_huge_numbers_... runs those
    except ValueError:
        pass
    argv = ["plan", "--scenario", str(short_scenario), "--rate", rate, "--correction", correction, "--json"]
    check(argv, cli_violation(argv, *run_cli(argv)))


# walk ------------------------------------------------------------------------------------------

def _planned_only(robot=None, plan=None, corrections=None, out=None, progress=True, sim=None, *,
                  imu=None, settle=0.5, hold=0.5, **plan_kwargs):
    """run_walk up to its simulation: the same plan, checks and solves, no MuJoCo."""
    from hexapose.walking.runner import _check_plan, _steps_per_period, make_plan

    chosen = check_corrections(corrections)
    plan, _ = make_plan(robot, **plan_kwargs)
    _check_plan(robot, plan)
    _steps_per_period(plan, SimSettings() if sim is None else sim)
    for c in chosen:
        robot.solve_walk(plan, c)
    return types.SimpleNamespace(summary=lambda: "planned, not simulated", out=out)


@PROPERTY(max_examples=60)
@given(speed=number_texts(), turn=number_texts(), length=st.sampled_from(("--distance", "--duration")),
       value=number_texts(), gait=st.sampled_from(("tripod", "ripple", "wave")),
       correction=st.sampled_from(("none", "rolling")))
def test_walk_with_any_numbers_plans_or_gives_one_error_line(speed, turn, length, value, gait, correction):
    try:
        seconds = float(value) if length == "--duration" else float(value) / abs(float(speed))
        if seconds > MAX_SAMPLES / 1000.0:  # walks are planned at 1 kHz
            event("a walk longer than MAX_SAMPLES: not run here")
            return
    except (ValueError, ZeroDivisionError, OverflowError):
        pass  # not numbers (or a zero speed): the command line must refuse them in one line
    argv = ["walk", "--gait", gait, "--speed", speed, "--turn", turn, length, value,
            "--corrections", correction, "--no-progress", "--out", "unused-run-folder"]
    with unittest.mock.patch("hexapose.walking.runner.run_walk", _planned_only):
        result = run_cli(argv)
    check(argv, cli_violation(argv, *result))


# huge sizes, in child processes ---------------------------------------------------------------

huge = st.one_of(st.sampled_from(("1e9", "1e12", "1e308", "1.7976931348623157e308")),
                 st.floats(1e7, 1e300).map(repr))


@settings(PROPERTY(max_examples=6), phases=(Phase.explicit, Phase.generate))  # no shrinking:
@given(command=st.sampled_from(("plan", "walk", "solve")), number=huge)  # a child process each
def test_huge_numbers_are_refused_in_one_line_without_a_crash(tmp_path_factory, command, number):
    """A plan of 10^7 samples and more does not fit: refused in one line, not an abort."""
    argv = {
        "plan": ["plan", "--rate", number],
        "walk": ["walk", "--distance", number, "--corrections", "none", "--no-progress"],
        "solve": ["solve", "--position", number, "0", "0.29", "--correction", "rolling", "--json"],
    }[command]
    check(argv, run_cli_subprocess(argv, cwd=tmp_path_factory.mktemp("huge")))


# listed cases ----------------------------------------------------------------------------------

LISTED: dict[str, tuple[list[str], bool]] = {  # argv, in a child process
    "solve-rolling-overflow": (["solve", "--position", "0", "0", "1e308", "--correction", "rolling"], False),
    "solve-rolling-oom": (["solve", "--position", "1e5", "0", "0.29", "--correction", "rolling"], True),
    "plan-rate-oom": (["plan", "--rate", "1e9"], True),
    "plan-rate-overflow": (["plan", "--rate", "1e308"], False),
    "walk-distance-oom": (["walk", "--distance", "1e9", "--corrections", "none", "--no-progress"], True),
}


@pytest.mark.parametrize("case", list(LISTED))
def test_listed_case_keeps_the_contract(case, tmp_path):
    argv, child = LISTED[case]
    v = (run_cli_subprocess(argv, cwd=tmp_path) if child
         else cli_violation(argv, *run_cli(argv)))
    assert v is None, str(v)
