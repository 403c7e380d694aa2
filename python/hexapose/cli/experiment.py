"""`hexapose experiment` and `hexapose demo`: the paper's experiment, a sweep, seeds.

Both run `hexapose.experiment` (each foot correction simulated, one run folder of
trajectories, logs, metrics and figures); `demo` on the default robot and scenario, with its
figures copied to docs/images/ when a docs/ folder is here.
"""

from __future__ import annotations

import argparse
import importlib
import pathlib
import re
import shutil
from typing import Any

from ..errors import HexaposeError
from ..options import (EXIT_FAILURE, EXIT_OK, ROBOT_HELP, SCENARIO_HELP, CliError, add_sag_option,
                       correction_list, integer, load_robot, load_scenario, scenario_hint)
from ..robot import CORRECTIONS, Robot
from ..robots import DEFAULT_ROBOT
from ..scenario import Scenario, ScenarioFileError
from ..scenarios import DEFAULT_SCENARIO
from .output import console, print_warnings

__all__ = ["register"]

DEMO_OUT = pathlib.Path("runs") / "demo"
DEMO_FIGURES = ("attitude.png", "snapshots.png")
DOCS_IMAGES = pathlib.Path("docs") / "images"

_SWEEP_KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.-]*$")


def register(commands: Any) -> None:
    """Add experiment and demo to the main parser's subcommands."""
    experiment = commands.add_parser(
        "experiment", help="simulate a scenario with every correction; metrics and figures",
        description="Run the scenario in simulation with each foot correction and write the "
                    "trajectories, logs, metrics and figures into one run folder.")
    experiment.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
    experiment.add_argument("--scenario", metavar="FILE|NAME", help=SCENARIO_HELP)
    experiment.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    experiment.add_argument("--sweep", type=_sweep, metavar="KEY=V1,V2,...", action="append",
                            help="run once per value of one setting, e.g. foot_radius=0,0.005,0.01; "
                                 "with --seeds it may be given again: every combination is run")
    experiment.add_argument("--seeds", type=_seed_count, metavar="N",
                            help="repeat over N sensor seeds (20 is a good start) and give every "
                                 "reduction a 95 %% confidence interval")
    experiment.add_argument("--corrections", type=correction_list, metavar="LIST",
                            help=f"comma-separated, of {', '.join(CORRECTIONS)} "
                                 "(default: the scenario's motion.corrections)")
    experiment.add_argument("--no-progress", dest="progress", action="store_false",
                            help="no progress bar")
    add_sag_option(experiment)
    experiment.set_defaults(handler=_cmd_experiment)

    demo = commands.add_parser(
        "demo", help="the paper's experiment on the default robot",
        description=f"Run the experiment on the default robot ({DEFAULT_ROBOT}) and scenario "
                    f"({DEFAULT_SCENARIO}), copy its figures to docs/images/ when a docs/ "
                    "folder exists here, and print the summary.")
    demo.add_argument("--out", metavar="DIR", type=pathlib.Path, default=DEMO_OUT,
                      help="run folder (default %(default)s)")
    demo.set_defaults(handler=_cmd_demo)


def _seed_count(text: str) -> int:
    n = integer(text)
    if n < 2:
        raise argparse.ArgumentTypeError(f"must be >= 2 (an interval needs two seeds), got {text!r}")
    return n


def _sweep(text: str) -> tuple[str, list[str]]:
    """`KEY=V1,V2,...` -> (KEY, ["V1", "V2", ...]). The values stay text: what a value means
    (a length, a name) depends on the key, which `hexapose.experiment` knows and checks."""
    key, sep, values_text = text.partition("=")
    key = key.strip()
    if not sep:
        raise argparse.ArgumentTypeError(f"expected KEY=V1,V2,..., got {text!r} (no '=')")
    if not _SWEEP_KEY_RE.match(key):
        raise argparse.ArgumentTypeError(
            f"sweep key {key!r} must be a name such as foot_radius, in {text!r}")
    parts = [v.strip() for v in values_text.split(",")]
    if not values_text.strip() or any(not v for v in parts):
        raise argparse.ArgumentTypeError(f"expected KEY=V1,V2,... with no empty value, got {text!r}")
    if len(set(parts)) != len(parts):
        raise argparse.ArgumentTypeError(f"sweep values repeat in {text!r}")
    return key, parts


def _cmd_experiment(args: argparse.Namespace) -> int:
    robot, _ = load_robot(args.robot)
    scenario, _ = load_scenario(args.scenario)
    with scenario_hint(robot, scenario):
        sweeps = args.sweep or []
        if len(sweeps) > 1 and args.seeds is None:
            raise CliError("--sweep given more than once needs --seeds (one key at a time otherwise)")
        if args.seeds is not None:
            result = _run_experiment(robot, scenario, args.out, None, args.corrections, args.progress,
                                     seeds=args.seeds, grid=sweeps)
        else:
            result = _run_experiment(robot, scenario, args.out, sweeps[0] if sweeps else None,
                                     args.corrections, args.progress, sag=args.sag)
    console().print(result.summary())
    print_warnings(result)
    print(f"run folder: {result.out}")
    return EXIT_OK


def _cmd_demo(args: argparse.Namespace) -> int:
    robot, _ = load_robot(None)
    scenario, _ = load_scenario(None)
    result = _run_experiment(robot, scenario, args.out, None, None, True)
    copied = _copy_demo_figures(pathlib.Path(result.out))
    console().print(result.summary())
    print_warnings(result)
    print(f"run folder: {result.out}")
    for path in copied:
        print(f"updated {path}")
    return EXIT_OK



def _run_experiment(robot: Robot, scenario: Scenario, out: pathlib.Path | None,
                    sweep: tuple[str, list[Any]] | None, corrections: list[str] | None,
                    progress: bool, seeds: int | None = None,
                    grid: list[tuple[str, list[Any]]] | None = None, sag: bool | None = None) -> Any:
    try:
        experiment = importlib.import_module("hexapose.experiment")
    except ModuleNotFoundError as exc:
        if exc.name != "hexapose.experiment":
            raise
        raise CliError("this hexapose has no experiment module (hexapose.experiment)",
                       EXIT_FAILURE) from None
    try:
        extra: dict[str, Any] = {} if seeds is None else {"seeds": seeds, "grid": grid}
        if sag is not None:
            extra["sag"] = sag
        return experiment.run(robot=robot, scenario=scenario, out=out, sweep=sweep,
                              corrections=corrections, progress=progress, **extra)
    except (HexaposeError, ScenarioFileError, OSError):
        raise
    except ValueError as exc:  # e.g. a sweep key or value the experiment does not accept
        raise CliError(str(exc)) from None




def _copy_demo_figures(run_folder: pathlib.Path) -> list[pathlib.Path]:
    """Copy the demo's figures into ./docs/images/ when ./docs/ exists; the paths written."""
    if not pathlib.Path("docs").is_dir():
        return []
    missing = [name for name in DEMO_FIGURES if not (run_folder / name).is_file()]
    if missing:
        raise CliError(f"{run_folder}: the run wrote no {', '.join(missing)}", EXIT_FAILURE)
    DOCS_IMAGES.mkdir(exist_ok=True)
    copied = []
    for name in DEMO_FIGURES:
        copied.append(pathlib.Path(shutil.copyfile(run_folder / name, DOCS_IMAGES / name)))
    return copied


