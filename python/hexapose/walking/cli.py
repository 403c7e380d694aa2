"""The `hexapose walk` subcommand: plan a walk, simulate it with each correction, report.

`register(subparsers)` adds the subcommand to the main parser (`hexapose.cli`), whose
`main` calls `handle(args)` and turns a `HexaposeError` into one line and exit status 2.
Degrees (--turn) exist only here; everything handed to the library is SI.
"""

from __future__ import annotations

import argparse
import math
import pathlib
from typing import Any

from ..pose import Pose
from ..robot import CORRECTIONS, Robot
from ..scenario import Scenario
from ..walk import GAITS, Posture

__all__ = ["register", "handle", "walk_arguments", "posture_from_scenario",
           "DEFAULT_SPEED_M_PER_S", "DEFAULT_DURATION_S"]

DEFAULT_SPEED_M_PER_S = 0.05
DEFAULT_DURATION_S = 4.0


def register(subparsers: Any) -> argparse.ArgumentParser:
    """Add `walk` to the main parser's subparsers; its handler is `handle`."""
    from .. import cli as main_cli

    walk = subparsers.add_parser(
        "walk", help="simulate a walk with each correction: drift, slip, figures",
        description="Plan a statically stable walk (optionally with the posture change of a "
                    "scenario during it), play it in MuJoCo once per foot correction, and write "
                    "the path, attitude, gait and stability-margin figures, report.md, "
                    "metrics.json and timeseries.csv into one run folder.")
    walk.add_argument("--robot", metavar="FILE|NAME",
                      help="packaged robot name or robot file (TOML); default the paper's hexapod")
    walk.add_argument("--scenario", metavar="FILE|NAME",
                      help="packaged scenario name or scenario file: its goal pose relative to its "
                           "start is the posture change during the walk (over its motion.duration)")
    walk.add_argument("--gait", choices=GAITS, default="tripod", help="default %(default)s")
    length = walk.add_mutually_exclusive_group()
    length.add_argument("--distance", type=main_cli._positive_float, metavar="M",
                        help="walk this far (m) at --speed")
    length.add_argument("--duration", type=main_cli._positive_float, metavar="S",
                        help=f"walk for this long (s); default {DEFAULT_DURATION_S:g}")
    walk.add_argument("--speed", type=main_cli._finite_float, metavar="M/S",
                      default=DEFAULT_SPEED_M_PER_S, help="forward speed, m/s (default %(default)s)")
    walk.add_argument("--turn", type=main_cli._finite_float, metavar="DEG/S", default=0.0,
                      help="turn rate, deg/s, positive to the left (default 0)")
    walk.add_argument("--corrections", type=main_cli._corrections, metavar="LIST",
                      help=f"comma-separated, of {', '.join(CORRECTIONS)} (default: all)")
    walk.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    walk.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    walk.set_defaults(handler=handle)
    return walk


def posture_from_scenario(robot: Robot, scenario: Scenario) -> Posture:
    """The posture change of a scenario, for plan_walk: the body pose relative to the
    heading frame goes from the robot's stance to stance * (start^-1 goal), i.e. the
    scenario's goal relative to its start applied to the stance (for the paper's scenario,
    which starts at the stance: its goal), over `motion.duration` s from t = 0 with the
    scenario's profile and rotation interpolation."""
    s, g = scenario.start_pose(robot.spec), scenario.goal_pose(robot.spec)
    start = Pose.from_euler(s.position, s.attitude, s.convention)
    goal = Pose.from_euler(g.position, g.attitude, g.convention)
    stance = robot.stance_pose
    # the goal relative to the start, in the start's body frame, applied to the stance
    R_rel = start.rotation.T @ goal.rotation
    p_rel = start.rotation.T @ (goal.position - start.position)
    target = Pose(stance.position + stance.rotation @ p_rel, stance.rotation @ R_rel)
    m = scenario.motion
    return Posture(goal=target, start_time=0.0, duration=m.duration, profile=m.profile, rotation=m.rotation)


def walk_arguments(args: argparse.Namespace, robot: Robot, scenario: Scenario | None) -> dict[str, Any]:
    """plan_walk's keyword arguments from the command line."""
    kwargs: dict[str, Any] = {"gait": args.gait,
                              "velocity": (float(args.speed), 0.0, math.radians(float(args.turn)))}
    if args.distance is not None:
        kwargs["distance"] = float(args.distance)  # plan_walk checks the speed
    else:
        kwargs["duration"] = DEFAULT_DURATION_S if args.duration is None else float(args.duration)
    if scenario is not None:
        kwargs["posture"] = posture_from_scenario(robot, scenario)
    return kwargs


def handle(args: argparse.Namespace) -> int:
    """Run `hexapose walk`; the exit status."""
    from .. import cli as main_cli
    from .runner import run_walk

    robot, _ = main_cli._load_robot(args.robot)
    scenario = main_cli._load_scenario(args.scenario)[0] if args.scenario is not None else None
    kwargs = walk_arguments(args, robot, scenario)
    extra: dict[str, Any] = {}
    if scenario is not None:
        extra = {"sim": scenario.sim, "imu": scenario.sensor}
    result = run_walk(robot=robot, corrections=args.corrections, out=args.out,
                      progress=args.progress, **extra, **kwargs)
    main_cli._console().print(result.summary())
    print(f"run folder: {result.out}")
    return main_cli.EXIT_OK
