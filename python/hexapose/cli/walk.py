"""The `hexapose walk` subcommand: plan a walk, simulate it with each correction, report.

`register(subparsers)` adds the subcommand to the main parser (`hexapose.cli`), whose
`main` calls `handle(args)` and turns a `HexaposeError` into one line and exit status 2.
`run --walk` takes its walking options from here too (`add_gait_settings`, `walk_arguments`).
Degrees (--turn) exist only here; everything handed to the library is SI.
"""

from __future__ import annotations

import argparse
import math
import pathlib
from typing import Any

from ..options import (EXIT_OK, add_sag_option, correction_list, finite_float, in_range, load_robot, load_scenario,
                       positive_float, ranges, scenario_hint)
from ..pose import Pose
from ..robot import CORRECTIONS, Robot
from ..scenario import Scenario
from ..walk import GAITS, Posture
from .output import console, print_warnings

__all__ = ["register", "handle", "walk_arguments", "posture_from_scenario", "add_gait_settings",
           "DEFAULT_SPEED_M_PER_S", "DEFAULT_DURATION_S", "DEFAULT_CYCLE_TIME_S",
           "DEFAULT_STEP_HEIGHT_M"]

DEFAULT_SPEED_M_PER_S = 0.05
DEFAULT_DURATION_S = 4.0
DEFAULT_CYCLE_TIME_S = 1.0
DEFAULT_STEP_HEIGHT_M = 0.03


def _duty(text: str) -> float:
    """A duty factor: a number in (0, 1); plan_walk checks the gait's own lower bound."""
    value = finite_float(text)
    if not 0.0 < value < 1.0:
        raise argparse.ArgumentTypeError(f"must be in (0, 1) (the share of a cycle a foot is down), got {text!r}")
    return value


def register(subparsers: Any) -> argparse.ArgumentParser:
    """Add `walk` to the main parser's subparsers; its handler is `handle`."""
    walk = subparsers.add_parser(
        "walk", help="simulate a walk with each correction: drift, slip, figures",
        description="Plan a statically stable walk (optionally with the posture change of a "
                    "scenario during it), play it in MuJoCo once per foot correction, and write "
                    "the path, attitude, gait and stability-margin figures, report.md, "
                    "metrics.json, timeseries.csv and log.npz into one run folder.")
    walk.add_argument("--robot", metavar="FILE|NAME",
                      help="packaged robot name or robot file (TOML); default the paper's hexapod")
    walk.add_argument("--scenario", metavar="FILE|NAME",
                      help="packaged scenario name or scenario file: its goal pose relative to its "
                           "start is the posture change during the walk (over its motion.duration)")
    walk.add_argument("--gait", choices=GAITS, default="tripod", help="default %(default)s")
    length = walk.add_mutually_exclusive_group()
    length.add_argument("--distance", type=positive_float, metavar="M",
                        help="walk this far (m) at --speed (the ramps are added to the time)")
    length.add_argument("--duration", type=positive_float, metavar="S",
                        help=f"walk for this long (s; default {DEFAULT_DURATION_S:g}), the ramp from "
                             "rest up to --speed and back down (one cycle each) included: the body "
                             "covers speed * (duration - cycle time); the robot then steps home and stands")
    lim = ranges()
    walk.add_argument("--speed", type=in_range(-lim.SPEED_MAX_M_S, lim.SPEED_MAX_M_S, "m/s",
                                               "SPEED_MAX_M_S"), metavar="M/S",
                      default=DEFAULT_SPEED_M_PER_S, help="forward speed, m/s (default %(default)s)")
    walk.add_argument("--turn", type=in_range(-lim.TURN_MAX_DEG_S, lim.TURN_MAX_DEG_S, "deg/s",
                                              "TURN_MAX_DEG_S"), metavar="DEG/S", default=0.0,
                      help="turn rate, deg/s, positive to the left (default 0)")
    add_gait_settings(walk)
    walk.add_argument("--corrections", type=correction_list, metavar="LIST",
                      help=f"comma-separated, of {', '.join(CORRECTIONS)} (default: all)")
    walk.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    walk.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    add_sag_option(walk)
    walk.set_defaults(handler=handle)
    return walk


def add_gait_settings(parser: Any) -> None:
    """--sideways, --cycle-time, --step-height and --duty (plan_walk's gait settings) on a
    parser or argument group: `walk`'s, and `run`'s walking group."""
    lim = ranges()
    parser.add_argument("--sideways", type=in_range(-lim.SPEED_MAX_M_S, lim.SPEED_MAX_M_S, "m/s",
                                                    "SPEED_MAX_M_S"), metavar="M/S", default=0.0,
                        help="sideways speed, m/s, positive to the left (default 0)")
    parser.add_argument("--cycle-time", type=in_range(0.0, lim.CYCLE_TIME_MAX_S, "s", "CYCLE_TIME_MAX_S",
                                                      open_low=True), metavar="S",
                        default=DEFAULT_CYCLE_TIME_S,
                        help="one gait cycle, s; also the ramp time (default %(default)g)")
    parser.add_argument("--step-height", type=in_range(*lim.STEP_HEIGHT_RANGE_M, "m",
                                                       "STEP_HEIGHT_RANGE_M"), metavar="M",
                        default=DEFAULT_STEP_HEIGHT_M,
                        help="how high a swinging foot rises, m (default %(default)g)")
    parser.add_argument("--duty", type=_duty, metavar="D",
                        help="duty factor, the share of a cycle each foot is down: from 1 - 1/groups "
                             "(tripod 0.5, ripple 2/3, wave 5/6 on six legs; the default) to below 1")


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
    """plan_walk's keyword arguments from the command line (`walk`, or `run --walk`, which
    has no gait settings: their defaults)."""
    sideways = float(getattr(args, "sideways", 0.0))
    if args.speed == 0.0 and sideways == 0.0 and args.turn == 0.0:
        from ..errors import HexaposeError

        raise HexaposeError("nothing to walk: --speed, --sideways and --turn are all 0")
    kwargs: dict[str, Any] = {"gait": args.gait,
                              "velocity": (float(args.speed), sideways, math.radians(float(args.turn))),
                              "cycle_time": float(getattr(args, "cycle_time", DEFAULT_CYCLE_TIME_S)),
                              "step_height": float(getattr(args, "step_height", DEFAULT_STEP_HEIGHT_M))}
    if getattr(args, "duty", None) is not None:
        kwargs["duty"] = float(args.duty)
    if args.distance is not None:
        kwargs["distance"] = float(args.distance)  # plan_walk checks the speed
    else:
        kwargs["duration"] = DEFAULT_DURATION_S if args.duration is None else float(args.duration)
    if scenario is not None:
        kwargs["posture"] = posture_from_scenario(robot, scenario)
    return kwargs


def handle(args: argparse.Namespace) -> int:
    """Run `hexapose walk`; the exit status."""
    from ..walking.runner import run_walk

    from ..robot import check_corrections
    from ..walk import plan_walk

    robot, _ = load_robot(args.robot)
    scenario = load_scenario(args.scenario)[0] if args.scenario is not None else None
    kwargs = walk_arguments(args, robot, scenario)
    extra: dict[str, Any] = {}
    if scenario is not None:
        extra = {"sim": scenario.sim, "imu": scenario.sensor}
    corrections = check_corrections(args.corrections)
    # planned (and checked with the corrections to be simulated) before any simulation
    if scenario is not None:
        with scenario_hint(robot, scenario):
            plan = plan_walk(robot, check=corrections, **kwargs)
    else:
        plan = plan_walk(robot, check=corrections, **kwargs)
    print(f"plan: {plan.describe()}")
    result = run_walk(robot=robot, plan=plan, corrections=corrections, out=args.out,
                      progress=args.progress, plan_arguments=kwargs, sag=args.sag, **extra)
    console().print(result.summary())
    print_warnings(result)
    print(f"run folder: {result.out}")
    return EXIT_OK
