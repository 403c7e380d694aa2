"""The experiment's command: `run` chooses between one run, a sweep and seeds, makes the run
folder and the progress bar, and hands over to `single`, `sweep` or `seeds`."""

from __future__ import annotations

import datetime
import pathlib
import sys
from typing import Any

from ..errors import HexaposeError
from ..files import folder_name_part
from ..outputs import new_run_folder, removed_if_left_empty
from ..progress import progress_bar
from ..checks import optional_flag
from ..robot import Robot, check_corrections
from ..scenario import Scenario
from .result import ExperimentResult
from .seeds import run_seeds
from .simulation import check_run_size, default_scenario
from .single import run_single
from .sweep import parse_sweep, run_sweep

__all__ = ["run"]


def _default_out(scenario: Scenario, robot: Robot, suffix: str = "") -> pathlib.Path:
    """Create the default run folder, `runs/<scenario>-<robot><suffix>-<UTC stamp>[-N]`, a new
    one even for two runs started in the same second (`outputs.new_run_folder`)."""
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    return new_run_folder(pathlib.Path("runs") / f"{folder_name_part(scenario.name)}-"
                          f"{folder_name_part(robot.name)}{suffix}-{stamp}")


def run(robot: Robot | None = None, scenario: Scenario | None = None,
        out: pathlib.Path | str | None = None, sweep: tuple[str, list[Any]] | None = None,
        corrections: list[str] | None = None, progress: bool = True, seeds: int | None = None,
        grid: list[tuple[str, list[Any]]] | None = None, sag: bool | None = None) -> ExperimentResult:
    """Run the experiment and write the run folder.

    robot: default `Robot.default()`; scenario: default the packaged `paper`;
    out: the run folder, default `runs/<scenario>-<robot>-<UTC timestamp>`;
    sweep: (key, values), e.g. ("foot_radius", ["0", "0.005", "0.01"]), see `SWEEP_KEYS`;
    corrections: default the scenario's; progress: a rich progress bar on a terminal;
    seeds: repeat over this many sensor seeds, every reduction with a confidence interval
    (`seeds.py`), over the grid of every combination of `grid`'s (key, values) (or `sweep`);
    sag: the servos' sag compensated (docs/controller.md, "Sag compensation"); None (the
    default): as the robot file's `[controller.sag] compensate` says, for every run, sweeps and
    seeds too; True or False other than the file's: a single run only.
    Raises HexaposeError on bad arguments (unknown correction, sweep key or value).
    """
    robot = Robot.default() if robot is None else robot
    scenario = default_scenario() if scenario is None else scenario
    chosen = check_corrections(corrections, default=scenario.motion.corrections)
    check_run_size(scenario, len(chosen))  # a simulation too long fails before any folder or work
    parsed = parse_sweep(sweep) if sweep is not None else None  # fail before any work
    if (parsed is not None or seeds is not None) and optional_flag("sag", sag) not in (None, robot.spec.controller.sag):
        raise HexaposeError(f"sag={sag} for a sweep or seeds: their runs compensate the sag as the robot "
                            f"file says ([controller.sag] compensate = {str(robot.spec.controller.sag).lower()}); "
                            "sag= is for a single run")
    if seeds is not None:
        parsed_grid = [parse_sweep(g) for g in (grid or [])] + ([parsed] if parsed else [])
        made = _default_out(scenario, robot, f"-seeds{seeds}") if out is None else None
        with removed_if_left_empty(made), progress_bar(progress and sys.stderr is not None) as bar:
            return run_seeds(robot, scenario, pathlib.Path(out if out is not None else made), seeds, chosen,
                             parsed_grid, bar)
    if grid:
        raise HexaposeError("grid needs seeds (one sweep key at a time otherwise: sweep=)")
    made = _default_out(scenario, robot, f"-sweep-{parsed[0]}" if parsed else "") if out is None else None
    out = pathlib.Path(out if out is not None else made)
    with removed_if_left_empty(made), progress_bar(progress and sys.stderr is not None) as bar:
        if parsed is not None:
            return run_sweep(robot, scenario, out, parsed, chosen, bar)
        return run_single(robot, scenario, out, chosen, bar, sag=sag)
