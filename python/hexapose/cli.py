"""The `hexapose` command: robots, solve, plan, export, experiment, demo, walk, run, virtual-robot.

Degrees exist only here, at the edge: attitudes on the command line and joint angles in
tables are in degrees, named so; everything handed to the library is SI (m, rad, s).
The kinematics are the library's (`Robot.solve`, `Robot.solve_trajectory`, `plan`); this
module parses arguments, loads files and formats results.

Bad input (an unknown robot or scenario, a missing or invalid file, an unreachable pose, a
joint limit, a malformed number) ends with exit status 2 and one line on stderr that starts
`hexapose: error: `, never a traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import json
import math
import pathlib
import re
import shutil
import sys
from typing import Any, Iterator, NoReturn, Sequence

import numpy as np

from . import __version__
from .errors import HexaposeError
from .pose import CONVENTIONS, Pose
from .robot import CORRECTIONS, JOINTS, Robot
from .robots import DEFAULT_ROBOT, packaged_robot_names
from .scenario import Scenario, ScenarioFileError, load_scenario_file
from .scenarios import DEFAULT_SCENARIO, packaged_scenario_names, packaged_scenario_path
from .trajectory import Trajectory, plan
from .walk import GAITS

__all__ = ["main", "build_parser"]

PROG = "hexapose"
EXIT_OK = 0
EXIT_FAILURE = 1
"""A run that started from valid input but could not finish (e.g. missing outputs)."""
EXIT_BAD_INPUT = 2
"""Bad input of any kind, as argparse uses for usage errors."""
EXIT_SUPERVISOR = 3
"""`drive` and `run`: the supervisor stopped the robot (fell, dropped, unloaded, stuck,
levelling_bound; docs/controller.md, "Supervisor"). 130: interrupted (Ctrl-C, SIGTERM)."""

# `solve` without --position or --attitude takes them from the robot's stance
DEFAULT_CONVENTION = "paper"
DEFAULT_PLAN_CORRECTION = "rolling"
DEMO_OUT = pathlib.Path("runs") / "demo"
DEMO_FIGURES = ("attitude.png", "snapshots.png")
DOCS_IMAGES = pathlib.Path("docs") / "images"

_ATTITUDE_NAMES = {"paper": "heading roll pitch", "ypr": "yaw pitch roll"}
_SWEEP_KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.-]*$")


class CliError(Exception):
    """A problem to report in one line, with an exit status."""

    def __init__(self, message: str, status: int = EXIT_BAD_INPUT) -> None:
        super().__init__(message)
        self.status = status


class _Parser(argparse.ArgumentParser):
    """argparse with usage errors reported in one line, like every other error."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{PROG}: error: {_one_line(message)} (see '{self.prog} --help')\n")


# argument types -----------------------------------------------------------------------------


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def _positive_float(text: str) -> float:
    value = _finite_float(text)
    if value <= 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def _in_range(lo: float, hi: float, unit: str, limit: str, open_low: bool = False) -> Any:
    """An argument type: a finite number in [lo, hi] (with `open_low`, (lo, hi]); the message
    names the range and its name in `hexapose.limits`, where its why is."""
    low = f"({lo:g}" if open_low else f"{lo:g}"
    shown = f"{low} .. {hi:g} {unit}" if not open_low else f"({lo:g}, {hi:g}] {unit}"

    def parse(text: str) -> float:
        value = _finite_float(text)
        if not ((lo < value if open_low else lo <= value) and value <= hi):
            raise argparse.ArgumentTypeError(f"{value:g} {unit} is outside {shown} ({limit}, "
                                             f"hexapose.limits says why)")
        return value
    return parse


def _ranges() -> Any:
    """`hexapose.limits`, imported when the parser is built (it loads the core)."""
    from . import limits

    return limits


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def _seed_count(text: str) -> int:
    n = _integer(text)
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


def _corrections(text: str) -> list[str]:
    """`none,rolling` -> ["none", "rolling"]; `all` -> every correction."""
    names = [c.strip() for c in text.split(",")]
    if names == ["all"]:
        return list(CORRECTIONS)
    for name in names:
        if name not in CORRECTIONS:
            raise argparse.ArgumentTypeError(
                f"unknown correction {name!r}; expected a comma-separated list of "
                f"{', '.join(CORRECTIONS)} (or all)")
    if len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(f"corrections repeat in {text!r}")
    return names


# the parser ---------------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    lim = _ranges()
    robot_watchdog = _in_range(*lim.WATCHDOG_MS_RANGE, "ms", "WATCHDOG_MS_RANGE")
    loop_watchdog = _in_range(*lim.LOOP_WATCHDOG_MS_RANGE, "ms", "LOOP_WATCHDOG_MS_RANGE")
    start_tolerance = _in_range(*lim.START_TOLERANCE_DEG_RANGE, "deg", "START_TOLERANCE_DEG_RANGE")
    loop_rate = _in_range(*lim.RATE_RANGE_HZ, "Hz", "RATE_RANGE_HZ")
    cycle_time = _in_range(0.0, lim.CYCLE_TIME_MAX_S, "s", "CYCLE_TIME_MAX_S", open_low=True)
    step_height = _in_range(*lim.STEP_HEIGHT_RANGE_M, "m", "STEP_HEIGHT_RANGE_M")
    speed_limit = _in_range(0.0, lim.SPEED_MAX_M_S, "m/s", "SPEED_MAX_M_S", open_low=True)
    turn_limit = _in_range(0.0, lim.TURN_MAX_DEG_S, "deg/s", "TURN_MAX_DEG_S", open_low=True)
    speed = _in_range(-lim.SPEED_MAX_M_S, lim.SPEED_MAX_M_S, "m/s", "SPEED_MAX_M_S")
    turn = _in_range(-lim.TURN_MAX_DEG_S, lim.TURN_MAX_DEG_S, "deg/s", "TURN_MAX_DEG_S")
    duration = _in_range(0.0, lim.DURATION_MAX_S, "s", "DURATION_MAX_S", open_low=True)
    """The `hexapose` argument parser."""
    parser = _Parser(
        prog=PROG,
        description="Position-posture control of multilegged walking robots, with inverse "
                    "kinematics corrected for round feet rolling on the ground.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    robots = commands.add_parser("robots", help="list the packaged robots")
    robots.set_defaults(handler=_cmd_robots)

    robot_help = f"packaged robot name or robot file (TOML); default {DEFAULT_ROBOT}"
    scenario_help = f"packaged scenario name or scenario file (TOML); default {DEFAULT_SCENARIO}"

    solve = commands.add_parser(
        "solve", help="joint angles of every leg at one body pose",
        description="Joint angles of every leg at one body pose. Without --position and "
                    "--attitude the pose is the robot's stance (its robot file's [stance]); "
                    "the paper's goal is --position 0 0 0.22 --attitude 5 8 5.")
    solve.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    solve.add_argument("--position", nargs=3, type=_finite_float, metavar=("X", "Y", "Z"),
                       help="body COG in the world, m (default: the robot's stance)")
    solve.add_argument("--attitude", nargs=3, type=_finite_float, metavar=("A", "B", "C"),
                       help="Euler angles in deg, in --convention order: paper = heading roll "
                            "pitch, ypr = yaw pitch roll (default: the robot's stance)")
    solve.add_argument("--convention", choices=CONVENTIONS, default=DEFAULT_CONVENTION,
                       help="Euler convention of --attitude (default %(default)s)")
    solve.add_argument("--correction", choices=(*CORRECTIONS, "all"), default="all",
                       help="foot correction (default %(default)s: every one)")
    solve.add_argument("--json", action="store_true", help="JSON (rad and deg) instead of a table")
    solve.set_defaults(handler=_cmd_solve)

    plan_cmd = commands.add_parser(
        "plan", help="a scenario's trajectory in joint angles, as CSV or JSON",
        description="Plan the scenario's body motion and solve it with one foot correction: "
                    "a CSV with t (s) and one column per joint (rad).")
    plan_cmd.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    plan_cmd.add_argument("--scenario", metavar="FILE|NAME", help=scenario_help)
    plan_cmd.add_argument("--correction", choices=CORRECTIONS, default=DEFAULT_PLAN_CORRECTION,
                          help="foot correction (default %(default)s)")
    plan_cmd.add_argument("--rate", type=_positive_float, metavar="HZ",
                          help="control rate, Hz (default: the scenario's motion.control_rate)")
    plan_cmd.add_argument("--out", metavar="FILE", type=pathlib.Path,
                          help="write here instead of stdout")
    plan_cmd.add_argument("--json", action="store_true", help="JSON instead of CSV")
    plan_cmd.set_defaults(handler=_cmd_plan)

    export = commands.add_parser("export", help="URDF or MJCF generated from a robot file")
    export.add_argument("format", choices=("urdf", "mjcf"))
    export.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    export.add_argument("--out", metavar="FILE", type=pathlib.Path,
                        help="write here instead of stdout")
    export.set_defaults(handler=_cmd_export)

    experiment = commands.add_parser(
        "experiment", help="simulate a scenario with every correction; metrics and figures",
        description="Run the scenario in simulation with each foot correction and write the "
                    "trajectories, logs, metrics and figures into one run folder.")
    experiment.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    experiment.add_argument("--scenario", metavar="FILE|NAME", help=scenario_help)
    experiment.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    experiment.add_argument("--sweep", type=_sweep, metavar="KEY=V1,V2,...", action="append",
                            help="run once per value of one setting, e.g. foot_radius=0,0.005,0.01; "
                                 "with --seeds it may be given again: every combination is run")
    experiment.add_argument("--seeds", type=_seed_count, metavar="N",
                            help="repeat over N sensor seeds (20 is a good start) and give every "
                                 "reduction a 95 %% confidence interval")
    experiment.add_argument("--corrections", type=_corrections, metavar="LIST",
                            help=f"comma-separated, of {', '.join(CORRECTIONS)} "
                                 "(default: the scenario's motion.corrections)")
    experiment.add_argument("--no-progress", dest="progress", action="store_false",
                            help="no progress bar")
    experiment.add_argument("--sag", action="store_true",
                            help="compensate the servos' sag: add to every joint target the "
                                 "deflection the robot's weight will cause (docs/controller.md)")
    experiment.set_defaults(handler=_cmd_experiment)

    demo = commands.add_parser(
        "demo", help="the paper's experiment on the default robot",
        description=f"Run the experiment on the default robot ({DEFAULT_ROBOT}) and scenario "
                    f"({DEFAULT_SCENARIO}), copy its figures to docs/images/ when a docs/ "
                    "folder exists here, and print the summary.")
    demo.add_argument("--out", metavar="DIR", type=pathlib.Path, default=DEMO_OUT,
                      help="run folder (default %(default)s)")
    demo.set_defaults(handler=_cmd_demo)

    run_cmd = commands.add_parser(
        "run", help="play a scenario on a robot over serial ports, with a watchdog",
        description="Plan the scenario, solve and check the whole joint trajectory (refusing "
                    "before any port is opened), then stream it to the servos at the control "
                    "rate, read the attitude sensor, log everything as it goes, and write the "
                    "run folder: run.json (why it ended), report.md, attitude.png. "
                    "See docs/hardware.md.")
    run_cmd.add_argument("--robot", metavar="FILE|NAME", help=robot_help + "; needs [calibration]")
    run_cmd.add_argument("--scenario", metavar="FILE|NAME", help=scenario_help)
    run_cmd.add_argument("--servo-port", required=True, metavar="PORT",
                         help="servo controller port: /dev/ttyUSB0, COM3, a virtual-robot pty")
    run_cmd.add_argument("--servo", required=True, choices=_SERVO_PROTOCOLS,
                         help="servo protocol (must match the robot file's calibration.protocol)")
    run_cmd.add_argument("--imu-port", metavar="PORT", help="attitude sensor port (optional)")
    run_cmd.add_argument("--imu", choices=("witmotion",), default="witmotion",
                         help="attitude sensor (default %(default)s)")
    run_cmd.add_argument("--baud", type=_positive_int, metavar="N",
                         help="servo baud rate (default: dynamixel2 1000000, the rate a bus of "
                              "many servos is set to, not the XL430's factory 57600; ssc32 9600, "
                              "maestro 9600, lx16a 115200)")
    run_cmd.add_argument("--imu-baud", type=_positive_int, metavar="N", default=9600,
                         help="sensor baud rate (default %(default)s, the WT901's)")
    run_cmd.add_argument("--correction", choices=CORRECTIONS, default=DEFAULT_PLAN_CORRECTION,
                         help="foot correction (default %(default)s)")
    run_cmd.add_argument("--rate", type=loop_rate, metavar="HZ",
                         help="control rate, Hz (default: the scenario's motion.control_rate, "
                              "or the fastest the servo link carries when that is too fast)")
    run_cmd.add_argument("--watchdog-ms", type=robot_watchdog, metavar="MS", default=200.0,
                         help="stop when the servo link or the sensor is silent this long "
                              "(default %(default)g)")
    run_cmd.add_argument("--on-stop", choices=("hold", "torque-off"), default="hold",
                         help="on a fault or Ctrl-C: hold the last pose, or switch torque off "
                              "(dynamixel2, lx16a) (default %(default)s)")
    run_cmd.add_argument("--start-tolerance-deg", type=start_tolerance, metavar="DEG", default=5.0,
                         help="dynamixel2: refuse to start when a joint is further than this "
                              "from the plan's first pose (default %(default)g)")
    run_cmd.add_argument("--no-tare", dest="tare", action="store_false",
                         help="keep the sensor's own heading zero (default: its first heading "
                              "is taken as the plan's start heading)")
    run_cmd.add_argument("--default-calibration", action="store_true",
                         help="for a robot file without [calibration]: the documented XL430 "
                              "default mapping (meant for the virtual robot)")
    run_cmd.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    run_cmd.add_argument("--live", action="store_true",
                         help="a window of attitude vs plan while running (needs a display)")
    run_cmd.add_argument("--no-supervisor", dest="supervise", action="store_false",
                         help="do not stop when the body tilts beyond the plan (the supervisor; on "
                              "by default, exit 3 when it stops the robot): a warning is printed")
    walking = run_cmd.add_argument_group(
        "walking", "play a planned walk instead of the scenario's motion (the scenario then "
                   "gives the control rate, settle and hold times only)")
    walking.add_argument("--walk", dest="gait", choices=GAITS, metavar="GAIT",
                         help=f"walk with this gait: {', '.join(GAITS)}")
    walk_length = walking.add_mutually_exclusive_group()
    walk_length.add_argument("--distance", type=_positive_float, metavar="M", help="walk this far (m)")
    walk_length.add_argument("--duration", type=_positive_float, metavar="S",
                             help="walk for this long (s; default 4)")
    walking.add_argument("--speed", type=speed, metavar="M/S", default=0.05,
                         help="forward speed, m/s (default %(default)s)")
    walking.add_argument("--turn", type=turn, metavar="DEG/S", default=0.0,
                         help="turn rate, deg/s (default 0)")
    from .walking.cli import add_gait_settings

    add_gait_settings(walking)
    run_cmd.set_defaults(handler=_cmd_run)

    drive_cmd = commands.add_parser(
        "drive", help="walk and pose the robot live: the online controller in real time",
        description="Run the online controller (hexapose.Controller) in real time against the "
                    "simulated robot (MuJoCo in this process, stepped to the wall clock; the "
                    "default) or, with --servo-port, a real robot over its servo and sensor "
                    "links with the checks, watchdogs and safe stops of `run`. Commands come "
                    "from the keyboard (w/s forward/back, a/d sideways, q/e turn, r/f height, "
                    "arrows or i/k/j/l pitch and roll, u/o yaw, c centre, space stop, x quit) "
                    "or from --commands FILE for runs that repeat exactly. Writes a run folder "
                    "(commands, joint targets, state, measured attitude, events, run.json).")
    drive_cmd.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    drive_cmd.add_argument("--commands", metavar="FILE", type=pathlib.Path,
                           help="a TOML file of [[command]] tables (t, velocity, height, "
                                "attitude_deg, offset, gait, step_height, cycle_time); "
                                "default: the keyboard")
    drive_cmd.add_argument("--duration", type=duration, metavar="S",
                           help="stop after this long (default: x or Ctrl-C; with --commands, "
                                "1 s after the last command)")
    drive_cmd.add_argument("--correction", choices=CORRECTIONS, default="rolling",
                           help="foot correction (default %(default)s)")
    drive_cmd.add_argument("--gait", choices=GAITS, default="tripod",
                           help="gait at the start (default %(default)s)")
    drive_cmd.add_argument("--rate", type=loop_rate, metavar="HZ", default=200.0,
                           help="control rate, Hz (default %(default)g)")
    drive_cmd.add_argument("--cycle-time", type=cycle_time, metavar="S", default=1.0,
                           help="gait cycle, s (default %(default)g)")
    drive_cmd.add_argument("--step-height", type=step_height, metavar="M", default=0.03,
                           help="swing height, m (default %(default)g)")
    drive_cmd.add_argument("--max-speed", type=speed_limit, metavar="M/S",
                           help="forward and sideways speed limit, m/s (default: the most the "
                                "robot's legs allow at the gait and cycle)")
    drive_cmd.add_argument("--max-turn", type=turn_limit, metavar="DEG/S",
                           help="turn rate limit, deg/s (default: the most the legs allow)")
    drive_cmd.add_argument("--sag", action="store_true",
                           help="compensate the servos' sag: add to every joint target the "
                                "deflection the robot's weight will cause (docs/controller.md)")
    drive_cmd.add_argument("--no-level", dest="level", action="store_false",
                           help="open loop: do not level the body on the measured attitude "
                                "(levelling is on by default when driving)")
    drive_cmd.add_argument("--contacts", dest="contacts", action="store_true", default=None,
                           help="feed the simulated feet's contact signal to the controller "
                                "(touchdowns from the feet's load, per-foot ground heights; on by "
                                "default on the simulated robot when levelling on a ramp or step)")
    drive_cmd.add_argument("--no-contacts", dest="contacts", action="store_false",
                           help="plan every foothold on the controller's plane, landing on time")
    drive_cmd.add_argument("--watchdog-ms", type=loop_watchdog, metavar="MS", default=200.0,
                           help="stop when a tick is this late, or the servo link or the sensor "
                                "is silent this long (default %(default)g; at most "
                                f"{lim.WATCHDOG_MS_RANGE[1]:g} with --servo-port)")
    drive_cmd.add_argument("--sim-time", action="store_true",
                           help="the simulated robot on the controller's clock, not the wall clock: "
                                "one control period of physics a tick, as fast as the machine goes, "
                                "a closed-loop run repeats to the bit (needs --commands or --duration)")
    drive_cmd.add_argument("--slope-deg", type=_non_negative_float, metavar="DEG", default=0.0,
                           help="simulated ground: a ramp rising along +x at this slope (default flat)")
    drive_cmd.add_argument("--ramp-start", type=_finite_float, metavar="M", default=0.0,
                           help="x where the ramp leaves the flat ground, m (default %(default)g)")
    drive_cmd.add_argument("--ledge-height", type=_non_negative_float, metavar="M", default=0.0,
                           help="simulated ground: a step up of this height (default none)")
    drive_cmd.add_argument("--ledge-start", type=_finite_float, metavar="M", default=0.0,
                           help="x of the step's edge, m (default %(default)g)")
    add_sim_body_options(drive_cmd)
    drive_cmd.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    drive_cmd.add_argument("--no-status", dest="status", action="store_false",
                           help="no live status line")
    hw = drive_cmd.add_argument_group("real robot", "drive a real robot instead of the simulation")
    hw.add_argument("--servo-port", metavar="PORT", help="servo controller port")
    hw.add_argument("--servo", choices=_SERVO_PROTOCOLS, help="servo protocol")
    hw.add_argument("--imu-port", metavar="PORT", help="attitude sensor port (optional)")
    hw.add_argument("--baud", type=_positive_int, metavar="N", help="servo baud rate")
    hw.add_argument("--imu-baud", type=_positive_int, metavar="N", default=9600,
                    help="sensor baud rate (default %(default)s)")
    hw.add_argument("--on-stop", choices=("hold", "torque-off"), default="hold",
                    help="on a fault or Ctrl-C (default %(default)s)")
    hw.add_argument("--start-tolerance-deg", type=start_tolerance, metavar="DEG", default=5.0,
                    help="refuse to start when a joint is further than this from the stance")
    hw.add_argument("--default-calibration", action="store_true",
                    help="the documented XL430 default mapping (virtual robot)")
    drive_cmd.add_argument("--no-supervisor", dest="supervise", action="store_false",
                           help="do not stop when the body falls, drops, stands on too few feet, makes "
                                "no progress or cannot be levelled (the supervisor; on by default, exit "
                                "3 when it stops the robot): a warning is printed")
    drive_cmd.set_defaults(handler=_cmd_drive)

    from .serve.cli import add_serve_command

    add_serve_command(commands, robot_help)

    virtual = commands.add_parser(
        "virtual-robot", help="a simulated robot behind pseudo-terminals, to try `run` on",
        description="Open two pseudo-terminals and behave as the robot's servo bus and "
                    "attitude sensor, driven by the MuJoCo simulation in real time. Prints "
                    "'servo-port: PATH' and 'imu-port: PATH', then runs until Ctrl-C.")
    virtual.add_argument("--servo", choices=("dynamixel2",), default="dynamixel2",
                         help="servo bus to emulate (default %(default)s)")
    virtual.add_argument("--imu", choices=("witmotion",), default="witmotion",
                         help="attitude sensor to emulate (default %(default)s)")
    virtual.add_argument("--robot", metavar="FILE|NAME", help=robot_help)
    virtual.add_argument("--imu-rate", type=_positive_float, metavar="HZ", default=100.0,
                         help="sensor frames per second (default %(default)g)")
    virtual.add_argument("--noise-deg", type=_non_negative_float, metavar="X", default=0.0,
                         help="sensor noise, standard deviation per axis, deg (default 0)")
    virtual.add_argument("--drop-bytes", type=_probability, metavar="P", default=0.0,
                         help="probability of losing each sensor byte (default 0)")
    virtual.add_argument("--corrupt-frames", type=_probability, metavar="P", default=0.0,
                         help="probability of corrupting each sensor frame (default 0)")
    virtual.add_argument("--seed", type=_non_negative_int, metavar="N", default=0,
                         help="seed of the noise and faults (default 0)")
    virtual.add_argument("--duration", type=_positive_float, metavar="S",
                         help="stop after this many seconds (default: run until Ctrl-C)")
    virtual.set_defaults(handler=_cmd_virtual_robot)

    # walking keeps its command next to its code (hexapose/walking/cli.py)
    from .walking.cli import register as register_walk

    register_walk(commands)
    return parser


_SERVO_PROTOCOLS = ("dynamixel2", "ssc32", "maestro", "lx16a")


def _positive_int(text: str) -> int:
    value = _integer(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def _non_negative_int(text: str) -> int:
    value = _integer(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text!r}")
    return value


def _non_negative_float(text: str) -> float:
    value = _finite_float(text)
    if value < 0.0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text!r}")
    return value


def _probability(text: str) -> float:
    value = _finite_float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be a probability in [0, 1], got {text!r}")
    return value


def main(argv: Sequence[str] | None = None) -> int:
    """Run the `hexapose` command with `argv` (default: sys.argv[1:]); the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, usage errors
        return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
    try:
        return args.handler(args)
    except CliError as exc:
        return _fail(str(exc), exc.status)
    except (HexaposeError, ScenarioFileError) as exc:
        return _fail(str(exc), EXIT_BAD_INPUT)
    except BrokenPipeError:
        # the reader of stdout went away (`hexapose plan | head`): not an error of ours
        _silence_stdout()
        return EXIT_FAILURE
    except OSError as exc:
        return _fail(_os_error_message(exc), EXIT_BAD_INPUT)
    except KeyboardInterrupt:
        return 130


# subcommands --------------------------------------------------------------------------------


def _cmd_robots(args: argparse.Namespace) -> int:
    from rich.table import Table

    table = Table(title="packaged robots", caption=f"default: {DEFAULT_ROBOT}")
    table.add_column("name", no_wrap=True)
    table.add_column("legs", justify="right")
    table.add_column("foot")
    table.add_column("radius (mm)", justify="right")
    table.add_column("description")
    for name in packaged_robot_names():
        robot = Robot.packaged(name)
        table.add_row(name, str(robot.n_legs), robot.foot_shape, f"{robot.foot_radius * 1e3:g}",
                      robot.spec.description)
    _console().print(table)
    return EXIT_OK


def _cmd_solve(args: argparse.Namespace) -> int:
    robot, _ = _load_robot(args.robot)
    stance = robot.stance_pose
    position = stance.position if args.position is None else np.array(args.position, dtype=np.float64)
    rotation = (stance.rotation if args.attitude is None
                else Pose.from_euler(np.zeros(3), args.attitude, args.convention, degrees=True).rotation)
    pose = Pose(position, rotation)
    attitude_deg = (np.array(args.attitude, dtype=np.float64) if args.attitude is not None
                    else pose.euler(args.convention, degrees=True))
    corrections = list(CORRECTIONS) if args.correction == "all" else [args.correction]
    q_rad = {}  # each (n_legs, 3) rad
    for c in corrections:
        try:
            q_rad[c] = robot.solve(pose, correction=c)
        except HexaposeError as exc:
            where = " ".join(_fixed(x, 4) for x in _tidy(pose.position))
            angles = " ".join(f"{x:.3f}" for x in _tidy(pose.euler("paper", degrees=True)))
            raise CliError(f"{c} correction at pose {where} m, heading/roll/pitch {angles} deg "
                           f"({'the stance of ' + robot.name if args.position is None and args.attitude is None else 'as given'}): "
                           f"{exc}") from None

    if args.json:
        document = {
            "hexapose_version": __version__,
            "robot": robot.name,
            "pose": {
                "position_m": [float(x) for x in pose.position],
                "attitude_deg": attitude_deg.tolist(),
                "attitude_rad": np.radians(attitude_deg).tolist(),
                "convention": args.convention,
                "attitude_order": _ATTITUDE_NAMES[args.convention].split(),
                "R_WB": pose.rotation.tolist(),
            },
            "legs": list(robot.leg_names),
            "joints": list(JOINTS),
            "solutions": {
                c: {"q_rad": q.tolist(), "q_deg": np.degrees(q).tolist()} for c, q in q_rad.items()
            },
        }
        sys.stdout.write(json.dumps(document, indent=2) + "\n")
        return EXIT_OK

    from rich.table import Table

    position_text = ", ".join(f"{x:g}" for x in pose.position)
    attitude = ", ".join(f"{x:g}" for x in _tidy(attitude_deg, 1e-6))
    table = Table(
        title=f"{robot.name}: joint angles (deg)",
        caption=f"body position ({position_text}) m, {_ATTITUDE_NAMES[args.convention]} "
                f"({attitude}) deg, {args.convention} convention",
    )
    table.add_column("leg", no_wrap=True)
    table.add_column("correction")
    for joint in JOINTS:
        table.add_column(f"{joint} (deg)", justify="right")
    for i, leg in enumerate(robot.leg_names):
        for j, c in enumerate(corrections):
            q_deg = _tidy(np.degrees(q_rad[c][i]))
            table.add_row(leg if j == 0 else "", c, *(f"{x:.4f}" for x in q_deg),
                          end_section=(j == len(corrections) - 1 and len(corrections) > 1))
    _console().print(table)
    return EXIT_OK


def _cmd_plan(args: argparse.Namespace) -> int:
    robot, robot_label = _load_robot(args.robot)
    scenario, scenario_label = _load_scenario(args.scenario)
    rate = scenario.motion.control_rate if args.rate is None else args.rate
    trajectory = _scenario_trajectory(robot, scenario, rate)
    with scenario_hint(robot, scenario):
        q = robot.solve_trajectory(trajectory, correction=args.correction)  # (N, n_legs, 3) rad
    q_flat = q.reshape(len(trajectory), -1)  # (N, n_legs * 3), joint order

    if args.json:
        document = {
            "hexapose_version": __version__,
            "robot": robot.name,
            "scenario": scenario.name,
            "correction": args.correction,
            "joint_names": list(robot.joint_names),
            "t": trajectory.times.tolist(),
            "q_rad": q_flat.tolist(),
        }
        text = json.dumps(document) + "\n"
    else:
        text = _plan_csv(robot, robot_label, scenario, scenario_label, args.correction,
                         trajectory, q_flat)
    _write(text, args.out)
    if args.out is not None:
        print(f"wrote {args.out}: {len(trajectory)} samples x {q_flat.shape[1]} joints, "
              f"{args.correction} correction")
    return EXIT_OK


def _cmd_export(args: argparse.Namespace) -> int:
    robot, _ = _load_robot(args.robot)
    try:
        if args.format == "urdf":
            from .export.urdf import robot_to_urdf

            text = robot_to_urdf(robot.spec)
        else:
            from .sim.mjcf import robot_to_mjcf

            text = robot_to_mjcf(robot.spec)
    except ValueError as exc:  # a robot the format cannot name (clashing leg prefixes)
        raise CliError(str(exc)) from None
    _write(text, args.out)
    if args.out is not None:
        print(f"wrote {args.out}: {args.format.upper()} of {robot.name}")
    return EXIT_OK


def _cmd_experiment(args: argparse.Namespace) -> int:
    robot, _ = _load_robot(args.robot)
    scenario, _ = _load_scenario(args.scenario)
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
    _console().print(result.summary())
    _print_warnings(result)
    print(f"run folder: {result.out}")
    return EXIT_OK


def _cmd_demo(args: argparse.Namespace) -> int:
    robot, _ = _load_robot(None)
    scenario, _ = _load_scenario(None)
    result = _run_experiment(robot, scenario, args.out, None, None, True)
    copied = _copy_demo_figures(pathlib.Path(result.out))
    _console().print(result.summary())
    _print_warnings(result)
    print(f"run folder: {result.out}")
    for path in copied:
        print(f"updated {path}")
    return EXIT_OK


def _cmd_run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from .hardware.settings import RunSettings
    from .run import choose_rate, prepare, stream
    from .experiment.runner import _default_out

    robot, _ = _load_robot(args.robot)
    scenario, _ = _load_scenario(args.scenario)
    settings = RunSettings(servo=args.servo, servo_port=args.servo_port, imu_port=args.imu_port,
                           imu=args.imu, baud=args.baud, imu_baud=args.imu_baud,
                           correction=args.correction, watchdog_s=args.watchdog_ms / 1e3,
                           on_stop=args.on_stop, start_tolerance_deg=args.start_tolerance_deg,
                           tare=args.tare, default_calibration=args.default_calibration,
                           live=args.live)
    rate, rate_note = (args.rate, None) if args.rate is not None else choose_rate(robot, scenario, settings)
    scenario = replace(scenario, motion=replace(scenario.motion, control_rate=rate))
    if rate_note is not None:
        print(rate_note)
    walk = None
    if args.gait is not None:
        from .walk import plan_walk
        from .walking.cli import walk_arguments

        kwargs = walk_arguments(args, robot, None)
        walk = plan_walk(robot, rate=scenario.motion.control_rate, check=[args.correction], **kwargs)
    elif args.distance is not None or args.duration is not None:
        raise CliError("--distance and --duration go with --walk GAIT")
    prepared = prepare(robot, scenario, settings, walk=walk)  # refuses (exit 2) before any port opens
    out = args.out if args.out is not None else _default_out(scenario, robot, "-run")
    if prepared.calibration_is_default:
        print("calibration: the documented default (XL430, ids 1-18), not the robot file's")
    elif prepared.calibration_is_example:
        print(f"calibration: robot {robot.name}: its [calibration] is the documented example bus (XL430, ids "
              "1-18, no zero offsets), right for the virtual robot: measure yours before "
              "driving a real robot (docs/hardware.md)")
    result = stream(prepared, settings, out, echo=print, supervise=args.supervise)
    jitter = result.summary["jitter"]
    if jitter.get("samples"):
        print(f"send-time error: median {jitter['median_ms']:.3f} ms, p99 {jitter['p99_ms']:.3f} "
              f"ms, max {jitter['max_ms']:.3f} ms")
    print(f"run folder: {result.out}")
    if result.code == "completed":
        return EXIT_OK
    print(f"{PROG}: run stopped: {result.reason}", file=sys.stderr)
    return _stop_exit(result.code)


def _stop_exit(code: str) -> int:
    """The exit status of a `drive` or `run` that did not complete: 130 interrupted,
    `EXIT_SUPERVISOR` the supervisor's stop, else `EXIT_FAILURE`."""
    from .runtime.stops import SUPERVISOR_STOPS

    return 130 if code == "interrupted" else EXIT_SUPERVISOR if code in SUPERVISOR_STOPS else EXIT_FAILURE


FRICTION_RANGE = (0.05, 10.0)
"""The simulated ground's friction coefficient: from wet ice (0.05) to `SimSettings`' most (10;
rubber on concrete is about 1)."""


def _friction(text: str) -> float:
    value = _finite_float(text)
    lo, hi = FRICTION_RANGE
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"{value:g} is outside {lo:g} .. {hi:g} (below {lo:g} the feet "
                                         f"are on ice; {hi:g} is the simulation's most)")
    return value


def add_sim_body_options(p: argparse.ArgumentParser) -> None:
    """The simulated robot's sensor and friction options (`drive` and `serve`)."""
    p.add_argument("--sensor", "--sensor-preset", dest="sensor", metavar="NAME", default="perfect",
                   choices=("perfect", "hardware-like", "paper-hardware"),
                   help="simulated attitude sensor: perfect (the truth, default) or hardware-like "
                        "(= paper-hardware: the paper-hardware scenario's WT901-like sensor, its bias, "
                        "noise, 200 Hz output, 5 ms latency and resolution)")
    p.add_argument("--sensor-seed", type=_non_negative_int, metavar="N", default=0,
                   help="seed of the hardware-like sensor's bias and noise (default %(default)s)")
    p.add_argument("--friction", metavar="MU", type=_friction,
                   help="simulated ground: the feet's friction coefficient (default 1; "
                        f"{FRICTION_RANGE[0]:g} .. {FRICTION_RANGE[1]:g})")


def sim_body_options_used(args: argparse.Namespace) -> bool:
    return args.sensor != "perfect" or args.sensor_seed != 0 or args.friction is not None


def _cmd_drive(args: argparse.Namespace) -> int:
    import datetime
    import math
    import os

    from .controller import Controller
    from .drive import DriveSettings, KeySource, Teleop, drive, load_script
    from .drive.keyboard import TeleopSettings

    robot, _ = _load_robot(args.robot)
    script = load_script(args.commands) if args.commands is not None else None
    limits: dict[str, float] = {}
    if args.max_speed is not None:
        limits["max_forward"] = limits["max_sideways"] = args.max_speed
    if args.max_turn is not None:
        limits["max_turn"] = math.radians(args.max_turn)
    controller = Controller(robot, correction=args.correction, gait=args.gait, rate=args.rate,
                            level=args.level, cycle_time=args.cycle_time,
                            step_height=args.step_height, limits=limits or None, sag=args.sag)
    if args.sim_time and script is None:
        raise CliError("--sim-time needs --commands FILE (the keyboard runs on the wall clock)")
    settings = DriveSettings(duration=args.duration, watchdog_s=args.watchdog_ms / 1e3,
                             sim_time=args.sim_time, contacts=args.contacts, supervise=args.supervise)
    if args.out is not None:
        out = args.out
    else:
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        from .files import folder_name_part
        from .outputs import new_run_folder

        out = new_run_folder(pathlib.Path("runs") / f"drive-{folder_name_part(robot.name)}-{stamp}")
    if args.servo_port is not None:
        from .hardware.settings import RunSettings
        from .runtime.bodies import HardwareBody

        if args.servo is None:
            raise CliError("--servo-port needs --servo (the protocol)")
        run_settings = RunSettings(servo=args.servo, servo_port=args.servo_port, imu_port=args.imu_port,
                                   baud=args.baud, imu_baud=args.imu_baud, correction=args.correction,
                                   watchdog_s=args.watchdog_ms / 1e3, on_stop=args.on_stop,
                                   start_tolerance_deg=args.start_tolerance_deg,
                                   default_calibration=args.default_calibration)
        if args.sim_time or args.slope_deg or args.ledge_height or sim_body_options_used(args):
            raise CliError("--sim-time, --slope-deg, --ledge-height, --sensor, --sensor-seed and "
                           "--friction are for the simulated robot, not with --servo-port")
        body = HardwareBody(robot, run_settings, args.rate, out)
    else:
        if args.imu_port is not None or args.servo is not None:
            raise CliError("--servo, --imu-port and the other real-robot options go with --servo-port")
        from .runtime.bodies import SimBody
        from .sim.ground import GroundSettings

        try:
            ground = GroundSettings(slope=math.radians(args.slope_deg), ramp_start=args.ramp_start,
                                    step_height=args.ledge_height, step_start=args.ledge_start)
        except ValueError as exc:
            raise CliError(f"--slope-deg/--ledge-height: {exc}") from None
        from .runtime.bodies import sensor_settings

        body = SimBody(robot, ground=ground, sensor=sensor_settings(args.sensor, args.sensor_seed),
                       friction=args.friction)
        if args.sim_time:
            # simulated time runs as fast as the machine goes: bounded before the first tick by
            # its physics steps and its recording's samples (hexapose.limits)
            from .limits import check_samples, check_sim_steps

            seconds = args.duration if args.duration is not None else script.end + 1.0
            check_sim_steps("hexapose drive --sim-time", seconds, body.sim.timestep)
            check_samples(f"hexapose drive --sim-time of {seconds:g} s at {args.rate:g} Hz",
                          seconds * args.rate,
                          f"drive at most {_longest_recording_s(args.rate):g} s at this rate")
    status_out = sys.stderr
    status = None
    if args.status and status_out.isatty():
        def status(line: str) -> None:
            status_out.write("\r\x1b[K" + line)
            status_out.flush()
    restore = None
    if script is not None:
        source = script
    else:
        fd = sys.stdin.fileno()
        if os.isatty(fd):
            import termios
            import tty

            saved = termios.tcgetattr(fd)
            tty.setcbreak(fd)  # keys one by one, no echo; Ctrl-C still signals
            restore = lambda: termios.tcsetattr(fd, termios.TCSADRAIN, saved)  # noqa: E731
        lim = controller.limits
        source = (Teleop(TeleopSettings(speed=(float(lim["max_forward"]), float(lim["max_sideways"]),
                                               float(lim["max_turn"]))),
                         height=float(robot.stance_pose.position[2])), KeySource(fd))
    bar = None
    progress = None
    if args.sim_time:
        from .progress import progress_bar

        status = None  # the bar instead: simulated time runs faster than a status line is read
        bar = progress_bar(args.status)
        task = bar.add_task("simulating", total=None)

        def progress(k: int, n: int) -> None:
            bar.update(task, completed=k + 1, total=n)
    try:
        if bar is not None:
            bar.start()
        result = drive(controller, body, source, settings, out, status=status, echo=print,
                       progress=progress)
    finally:
        if bar is not None:
            bar.stop()
        if restore is not None:
            restore()
        if status is not None:
            status_out.write("\n")
    s = result.summary
    print(f"{s['ticks']} ticks in {s['wall_time_s']:.2f} s ({s['step_rate_Hz'] or 0:.1f} Hz of "
          f"{s['control_rate_Hz']:g}), {s['late_ticks']} late; body moved "
          + (" ".join(f"{x:+.3f}" for x in s['body_summary'].get('moved_m', [])) or "-") + " m")
    print(f"run folder: {result.out}")
    if result.code in ("completed", "quit"):
        return EXIT_OK
    print(f"{PROG}: drive stopped: {result.reason}", file=sys.stderr)
    return _stop_exit(result.code)


def _longest_recording_s(rate: float) -> float:
    """s: the longest recording of `rate` Hz that `MAX_SAMPLES` allows."""
    from .limits import MAX_SAMPLES

    return MAX_SAMPLES / rate


def _cmd_virtual_robot(args: argparse.Namespace) -> int:
    import shlex
    import signal
    import threading

    from .hardware.virtual import VirtualRobot, VirtualSettings

    robot, _ = _load_robot(args.robot)
    try:
        settings = VirtualSettings(imu_rate_hz=args.imu_rate, noise_deg=args.noise_deg,
                                   drop_bytes=args.drop_bytes, corrupt_frames=args.corrupt_frames,
                                   seed=args.seed)
        virtual = VirtualRobot(robot.spec, settings)
    except ValueError as exc:
        raise CliError(str(exc)) from None
    done = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: done.set())
    virtual.start()
    try:
        print(f"servo-port: {virtual.servo_port}")
        print(f"imu-port: {virtual.imu_port}")
        if virtual.calibration_is_default:
            print(f"calibration: default (robot {robot.name!r} has no [calibration]: XL430, "
                  "4096 ticks/turn, centre 2048, ids 1-18 in leg order, left femur and tibia "
                  "mirrored); use --default-calibration with `hexapose run`")
        run_line = ["hexapose", "run", "--servo", "dynamixel2", "--servo-port", virtual.servo_port,
                    "--imu-port", virtual.imu_port]
        if args.robot is not None:
            run_line[2:2] = ["--robot", args.robot]
        if virtual.calibration_is_default:
            run_line.append("--default-calibration")
        print(f"in another terminal: {shlex.join(run_line)}")
        print("ready (Ctrl-C to stop)", flush=True)
        try:
            done.wait(args.duration)
        except KeyboardInterrupt:
            pass
    finally:
        virtual.stop()
        signal.signal(signal.SIGTERM, previous)
    if virtual.error is not None:
        raise CliError(f"virtual robot failed: {virtual.error}", EXIT_FAILURE)
    print(f"stopped; {virtual.counters['sync_writes']} sync writes, "
          f"{virtual.counters['imu_frames']} sensor frames")
    return EXIT_OK


# helpers ------------------------------------------------------------------------------------


def _load_robot(arg: str | None) -> tuple[Robot, str]:
    """The robot named by --robot: an existing file, else a packaged name; and its label."""
    if arg is None:
        return Robot.default(), DEFAULT_ROBOT
    path = pathlib.Path(arg)
    if path.is_file():
        robot = Robot.load(path)
        return robot, f"{robot.name} (file {arg})"
    names = packaged_robot_names()
    if arg in names or (arg.endswith(".toml") and arg[:-5] in names):
        return Robot.packaged(arg), arg.removesuffix(".toml")
    if _looks_like_path(arg):
        return Robot.load(path), arg  # raises RobotFileError: not found, or a directory
    raise CliError(f"unknown robot {arg!r}: not a robot file and not a packaged robot "
                   f"({', '.join(names)})")


def _load_scenario(arg: str | None) -> tuple[Scenario, str]:
    """The scenario named by --scenario: an existing file, else a packaged name; and its label."""
    if arg is None:
        return load_scenario_file(packaged_scenario_path(DEFAULT_SCENARIO)), DEFAULT_SCENARIO
    path = pathlib.Path(arg)
    if path.is_file():
        scenario = load_scenario_file(path)
        return scenario, f"{scenario.name} (file {arg})"
    names = packaged_scenario_names()
    if arg in names or (arg.endswith(".toml") and arg[:-5] in names):
        return load_scenario_file(packaged_scenario_path(arg)), arg.removesuffix(".toml")
    if _looks_like_path(arg):
        return load_scenario_file(path), arg  # raises ScenarioFileError
    raise CliError(f"unknown scenario {arg!r}: not a scenario file and not a packaged scenario "
                   f"({', '.join(names)})")


RELATIVE_SCENARIO = "lower-and-tilt"
"""The packaged scenario whose poses are relative to the robot's stance."""


@contextlib.contextmanager
def scenario_hint(robot: Robot, scenario: Scenario) -> Iterator[None]:
    """Adds to an error at one pose of a scenario's motion (it has `step`), when the scenario
    gives absolute poses made for another robot's stance, that the relative packaged
    scenario is the same motion for this robot."""
    try:
        yield
    except HexaposeError as exc:
        if getattr(exc, "step", None) is None or scenario.is_relative or not exc.args:
            raise
        start, goal = scenario.start_pose(robot.spec), scenario.goal_pose(robot.spec)
        stance_z = float(robot.stance_pose.position[2])
        if abs(float(start.position[2]) - stance_z) > 1e-6 or scenario.start is None:
            exc.args = (f"{exc.args[0]}; scenario {scenario.name!r} gives absolute poses (COG "
                        f"{float(start.position[2]):g} m -> {float(goal.position[2]):g} m), "
                        f"{robot.name} stands at {stance_z:g} m: --scenario {RELATIVE_SCENARIO} "
                        "is the same motion relative to the robot's stance",)
        raise


def _looks_like_path(arg: str) -> bool:
    return arg.endswith(".toml") or "/" in arg or "\\" in arg or pathlib.Path(arg).exists()


def _scenario_trajectory(robot: Robot, scenario: Scenario, rate: float) -> Trajectory:
    """The scenario's body motion from its start (default: the robot's stance) to its goal."""
    start = scenario.start_pose(robot.spec)
    goal = scenario.goal_pose(robot.spec)
    return plan(
        Pose.from_euler(start.position, start.attitude, start.convention),
        Pose.from_euler(goal.position, goal.attitude, goal.convention),
        scenario.motion.duration,
        rate,
        profile=scenario.motion.profile,
        rotation=scenario.motion.rotation,
    )


def _fixed(x: float, digits: int) -> str:
    """`x` with `digits` decimals, or in exponent form when that would print more than a dozen
    digits before the point (a position of 1e308 m is a valid float, and a message about it
    should fit on a line)."""
    return f"{x:.{digits}f}" if abs(x) < 1e6 else f"{x:.{digits}g}"


def _tidy(values: Any, below: float = 5e-5) -> np.ndarray:
    """Values with round-off below `below` set to 0, so that they print as 0, not -0.000."""
    a = np.asarray(values, dtype=np.float64)
    return np.where(np.abs(a) < below, 0.0, a)


def _plan_csv(robot: Robot, robot_label: str, scenario: Scenario, scenario_label: str,
              correction: str, trajectory: Trajectory, q_flat: np.ndarray) -> str:
    """CSV text: `#` header comments, then `t` and one column per joint; floats round-trip."""
    motion = scenario.motion
    lines = [
        f"# hexapose {__version__}: planned joint trajectory",
        f"# robot: {robot_label}",
        f"# scenario: {scenario_label}",
        f"# correction: {correction}",
        f"# motion: duration {motion.duration:g} s, profile {trajectory.profile}, "
        f"rotation {trajectory.rotation}, rate {trajectory.rate:g} Hz, {len(trajectory)} samples",
        "# units: t in s, joint angles in rad; columns: legs in robot-file order, "
        "joints coxa, femur, tibia",
        ",".join(("t", *robot.joint_names)),
    ]
    for t, row in zip(trajectory.times.tolist(), q_flat.tolist()):
        lines.append(",".join(map(repr, (t, *row))))
    return "\n".join(lines) + "\n"


def _run_experiment(robot: Robot, scenario: Scenario, out: pathlib.Path | None,
                    sweep: tuple[str, list[Any]] | None, corrections: list[str] | None,
                    progress: bool, seeds: int | None = None,
                    grid: list[tuple[str, list[Any]]] | None = None, sag: bool = False) -> Any:
    try:
        experiment = importlib.import_module("hexapose.experiment")
    except ModuleNotFoundError as exc:
        if exc.name != "hexapose.experiment":
            raise
        raise CliError("this hexapose has no experiment module (hexapose.experiment)",
                       EXIT_FAILURE) from None
    try:
        extra: dict[str, Any] = {} if seeds is None else {"seeds": seeds, "grid": grid}
        if sag:
            extra["sag"] = True
        return experiment.run(robot=robot, scenario=scenario, out=out, sweep=sweep,
                              corrections=corrections, progress=progress, **extra)
    except (HexaposeError, ScenarioFileError, OSError):
        raise
    except ValueError as exc:  # e.g. a sweep key or value the experiment does not accept
        raise CliError(str(exc)) from None


def _print_warnings(result: Any) -> None:
    """The run's warnings (report.md has them at its top), one `hexapose: warning:` line each."""
    for warning in getattr(result, "metrics", {}).get("warnings", []):
        print(f"{PROG}: warning: {_one_line(warning)}", file=sys.stderr)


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


def _write(text: str, out: pathlib.Path | None) -> None:
    if out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        from .outputs import write_text

        write_text(out, text)  # whole or not at all: a full disk leaves the previous file


def _console() -> Any:
    from rich.console import Console

    # made per call so that it writes to the sys.stdout of the moment; written to a file or a
    # pipe (a CI log), rich would cut the tables to 80 columns: give them room, a terminal
    # keeps its own width
    width = None if sys.stdout.isatty() else 120
    return Console(file=sys.stdout, highlight=False, width=width)


def _fail(message: str, status: int) -> int:
    print(f"{PROG}: error: {_one_line(message)}", file=sys.stderr)
    return status


def _one_line(message: str) -> str:
    return " ".join(part.strip() for part in str(message).splitlines() if part.strip())


def _os_error_message(exc: OSError) -> str:
    if exc.filename is not None and exc.strerror:
        return f"{exc.filename}: {exc.strerror}"
    return str(exc) or type(exc).__name__


def _silence_stdout() -> None:
    # point stdout at devnull so the interpreter's final flush does not raise again
    try:
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


if __name__ == "__main__":  # pragma: no cover - `python -m hexapose` goes through __main__
    raise SystemExit(main())
