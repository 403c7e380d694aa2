"""What the command line's subcommands share: argument types, option groups, file loading, exit statuses.

Every subcommand of `hexapose` (`hexapose.cli`'s modules) takes its argument types and the
option groups it has in common with another subcommand from here, never from another
subcommand's module: the ranges (`in_range`, whose message names its bound in
`hexapose.limits`), the numbers (`finite_float` and the like), `--robot` and `--scenario`
(`load_robot`, `load_scenario`), the simulated body's options (`drive` and `serve`), the real
robot's group, and the exit statuses of a stop.

A problem found here is a `CliError`: one line on stderr and an exit status (2, bad input,
unless it says otherwise).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import pathlib
from typing import Any, Iterator

from .errors import HexaposeError
from .robot import CORRECTIONS, Robot
from .robots import DEFAULT_ROBOT, packaged_robot_names
from .scenario import Scenario, load_scenario_file
from .scenarios import DEFAULT_SCENARIO, packaged_scenario_names, packaged_scenario_path

__all__ = [
    "EXIT_OK", "EXIT_FAILURE", "EXIT_BAD_INPUT", "EXIT_SUPERVISOR", "stop_exit", "CliError",
    "finite_float", "positive_float", "non_negative_float", "integer", "positive_int",
    "non_negative_int", "probability", "correction_list", "in_range", "ranges", "SERVO_PROTOCOLS",
    "FRICTION_RANGE", "friction", "SENSOR_DRIFT_MAX_DEG_S", "sensor_drift", "add_ground_options", "ground_from_args",
    "add_loads_option", "add_sim_body_options", "sim_body_options_used", "add_real_robot_group",
    "real_robot_settings", "ROBOT_HELP", "SCENARIO_HELP", "load_robot", "load_scenario",
    "scenario_hint", "RELATIVE_SCENARIO",
]

EXIT_OK = 0
EXIT_FAILURE = 1
"""A run that started from valid input but could not finish (e.g. missing outputs)."""
EXIT_BAD_INPUT = 2
"""Bad input of any kind, as argparse uses for usage errors."""
EXIT_SUPERVISOR = 3
"""`drive` and `run`: the supervisor stopped the robot (fell, dropped, unloaded, stuck,
levelling_bound; docs/controller.md, "Supervisor"), or the controller's own safety stop
(step_refused, stalled). 130: interrupted (Ctrl-C, SIGTERM)."""


def stop_exit(code: str) -> int:
    """The exit status of a `drive` or `run` that did not complete: 130 interrupted,
    `EXIT_SUPERVISOR` a safety stop (the supervisor's, or the controller's `step_refused` or
    `stalled`),
    else `EXIT_FAILURE`."""
    from .runtime.stops import CONTROLLER_STOPS, SUPERVISOR_STOPS

    safety = code in SUPERVISOR_STOPS or code in CONTROLLER_STOPS
    return 130 if code == "interrupted" else EXIT_SUPERVISOR if safety else EXIT_FAILURE


class CliError(Exception):
    """A problem to report in one line, with an exit status."""

    def __init__(self, message: str, status: int = EXIT_BAD_INPUT) -> None:
        super().__init__(message)
        self.status = status


# argument types -----------------------------------------------------------------------------


def finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def positive_float(text: str) -> float:
    value = finite_float(text)
    if value <= 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def non_negative_float(text: str) -> float:
    value = finite_float(text)
    if value < 0.0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text!r}")
    return value


def integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def positive_int(text: str) -> int:
    value = integer(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def non_negative_int(text: str) -> int:
    value = integer(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {text!r}")
    return value


def probability(text: str) -> float:
    value = finite_float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be a probability in [0, 1], got {text!r}")
    return value


def correction_list(text: str) -> list[str]:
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


def in_range(lo: float, hi: float, unit: str, limit: str, open_low: bool = False) -> Any:
    """An argument type: a finite number in [lo, hi] (with `open_low`, (lo, hi]); the message
    names the range and its name in `hexapose.limits`, where its why is."""
    low = f"({lo:g}" if open_low else f"{lo:g}"
    shown = f"{low} .. {hi:g} {unit}" if not open_low else f"({lo:g}, {hi:g}] {unit}"

    def parse(text: str) -> float:
        value = finite_float(text)
        if not ((lo < value if open_low else lo <= value) and value <= hi):
            raise argparse.ArgumentTypeError(f"{value:g} {unit} is outside {shown} ({limit}, "
                                             f"hexapose.limits says why)")
        return value
    return parse


def ranges() -> Any:
    """`hexapose.limits`, imported when the parser is built (it loads the core)."""
    from . import limits

    return limits


# the simulated robot's options (drive and serve) --------------------------------------------


FRICTION_RANGE = (0.05, 10.0)
"""The simulated ground's friction coefficient: from wet ice (0.05) to `SimSettings`' most (10;
rubber on concrete is about 1)."""


def friction(text: str) -> float:
    value = finite_float(text)
    lo, hi = FRICTION_RANGE
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"{value:g} is outside {lo:g} .. {hi:g} (below {lo:g} the feet "
                                         f"are on ice; {hi:g} is the simulation's most)")
    return value


SENSOR_DRIFT_MAX_DEG_S = 10.0
"""deg/s: the most heading drift a simulated sensor may be given (`--sensor-drift`). A gyro
without a magnetometer drifts about 0.01 to 1 deg/s; 10 is a broken one."""


def sensor_drift(text: str) -> float:
    value = finite_float(text)
    if not abs(value) <= SENSOR_DRIFT_MAX_DEG_S:
        raise argparse.ArgumentTypeError(f"{value:g} deg/s is outside -{SENSOR_DRIFT_MAX_DEG_S:g} .. "
                                         f"{SENSOR_DRIFT_MAX_DEG_S:g} (SENSOR_DRIFT_MAX_DEG_S: a gyro "
                                         f"without a magnetometer drifts about 0.01 to 1 deg/s)")
    return value


def add_sag_option(p: argparse.ArgumentParser) -> None:
    """--sag / --no-sag (walk, experiment, drive): None when neither is given, so that the robot
    file's [controller.sag] decides (`robot.sag_of`)."""
    p.add_argument("--sag", action=argparse.BooleanOptionalAction, default=None,
                   help="compensate the servos' sag (--no-sag: do not): add to every joint target the "
                        "deflection the robot's weight will cause; default: the robot file's "
                        "[controller.sag] compensate, off without it (docs/controller.md)")


def add_ground_options(p: argparse.ArgumentParser, slope_note: str = "") -> None:
    """The simulated ground's ramp, step and stones (`drive` and `serve`); `slope_note` ends the
    default of --slope-deg's help (serve: where levelling shows)."""
    p.add_argument("--slope-deg", type=non_negative_float, metavar="DEG", default=0.0,
                   help=f"simulated ground: a ramp rising along +x at this slope (default flat{slope_note})")
    p.add_argument("--ramp-start", type=finite_float, metavar="M", default=0.0,
                   help="x where the ramp leaves the flat ground, m (default %(default)g)")
    p.add_argument("--ledge-height", type=non_negative_float, metavar="M", default=0.0,
                   help="simulated ground: a step up of this height (default none)")
    p.add_argument("--ledge-start", type=finite_float, metavar="M", default=0.0,
                   help="x of the step's edge, m (default %(default)g)")
    p.add_argument("--stones-height", type=non_negative_float, metavar="M", default=0.0,
                   help="simulated ground: a path of paving stones, each of a random height up to "
                        "this (a garden path; default none)")
    p.add_argument("--stones-start", type=finite_float, metavar="M", default=0.35,
                   help="x where the stones begin, m (default %(default)g: 8 cm ahead of the front feet)")
    p.add_argument("--stones-length", type=finite_float, metavar="M", default=1.2,
                   help="how far the stones go along +x, m (default %(default)g)")
    p.add_argument("--stone-size", type=finite_float, metavar="M", default=0.1,
                   help="a stone's side, m (default %(default)g)")
    p.add_argument("--stones-seed", type=non_negative_int, metavar="N", default=0,
                   help="seed of the stones' heights (default %(default)s)")


def ground_options_used(args: argparse.Namespace) -> bool:
    """Whether `add_ground_options`' options ask for ground that is not flat."""
    return bool(args.slope_deg or args.ledge_height or args.stones_height)


def ground_from_args(args: argparse.Namespace) -> Any:
    """The `sim.ground.GroundSettings` of `add_ground_options`' options; a ground the
    simulation cannot build is a `CliError`."""
    from .sim.ground import GroundSettings

    try:
        return GroundSettings(slope=math.radians(args.slope_deg), ramp_start=args.ramp_start,
                              step_height=args.ledge_height, step_start=args.ledge_start,
                              stones_height=args.stones_height, stones_start=args.stones_start,
                              stones_length=args.stones_length, stone_size=args.stone_size,
                              stones_seed=args.stones_seed)
    except ValueError as exc:
        raise CliError(f"--slope-deg/--ledge-height/--stones-*: {exc}") from None


def add_loads_option(p: argparse.ArgumentParser) -> None:
    """--loads (`drive` and `serve`): the feet's loads in N as the controller's contact signal."""
    p.add_argument("--loads", action="store_true",
                   help="feed the feet's loads in N instead of the contact flags: "
                        "hand-overs by force, stance feet pressed towards their share, a "
                        "swing that meets a step's face rises (docs/controller.md); on a "
                        "real robot from its servos' Present Load (DYNAMIXEL XL430 at a "
                        "baud that carries it; a static estimate, not yet good enough "
                        "to walk on: docs/hardware.md; in simulation see --load-source)")


def add_sim_body_options(p: argparse.ArgumentParser) -> None:
    """The simulated robot's sensor and friction options (`drive` and `serve`)."""
    p.add_argument("--sensor", "--sensor-preset", dest="sensor", metavar="NAME", default="perfect",
                   choices=("perfect", "hardware-like", "paper-hardware"),
                   help="simulated attitude sensor: perfect (the truth, default) or hardware-like "
                        "(= paper-hardware: the paper-hardware scenario's WT901-like sensor, its bias, "
                        "noise, 200 Hz output, 5 ms latency and resolution)")
    p.add_argument("--sensor-seed", type=non_negative_int, metavar="N", default=0,
                   help="seed of the hardware-like sensor's bias and noise (default %(default)s)")
    p.add_argument("--sensor-drift", metavar="DEG/S", type=sensor_drift, default=0.0,
                   help="the simulated sensor's heading drifts at this rate, as a gyro's without a "
                        "magnetometer (with either sensor; default 0): what the controller's heading "
                        "hold does with it (docs/controller.md, \"The heading held\")")
    p.add_argument("--friction", metavar="MU", type=friction,
                   help="simulated ground: the feet's friction coefficient (default 1; "
                        f"{FRICTION_RANGE[0]:g} .. {FRICTION_RANGE[1]:g})")
    p.add_argument("--load-source", choices=("contacts", "servos"), default="contacts",
                   help="with --loads, the simulated feet's loads the controller is given: the "
                        "contact forces (the truth, default) or servos (what a real robot "
                        "estimates from its servos' Present Load: docs/hardware.md)")
    p.add_argument("--servos-per-tick", type=non_negative_int, metavar="K", default=0,
                   help="with --load-source servos, K servos read a tick in turn, as a real bus's "
                        "heartbeat reads them (4: the 50 ms heartbeat at 100 Hz on 1 Mbaud; default "
                        "0: every servo every tick)")


def sim_body_options_used(args: argparse.Namespace) -> bool:
    return args.sensor != "perfect" or args.sensor_seed != 0 or args.sensor_drift != 0.0 \
        or args.friction is not None or args.load_source != "contacts" or args.servos_per_tick != 0


def load_source_of(args: argparse.Namespace) -> str:
    """--load-source, which needs --loads (the flags are made from the contact forces)."""
    if args.load_source != "contacts" and not args.loads:
        raise CliError("--load-source is where the loads given to the controller come from: it needs --loads")
    if args.servos_per_tick and args.load_source != "servos":
        raise CliError("--servos-per-tick is how the simulated servos are read: it needs --load-source servos")
    return args.load_source


# the real robot's options (run, drive and serve) --------------------------------------------


SERVO_PROTOCOLS = ("dynamixel2", "ssc32", "maestro", "lx16a")


def add_real_robot_group(p: argparse.ArgumentParser, verb: str) -> None:
    """The real robot's ports and stops as one group (`drive` and `serve`: "`verb` a real robot
    instead of the simulation"); `run` has its own, with longer help."""
    lim = ranges()
    hw = p.add_argument_group("real robot", f"{verb} a real robot instead of the simulation")
    hw.add_argument("--servo-port", metavar="PORT", help="servo controller port")
    hw.add_argument("--servo", choices=SERVO_PROTOCOLS, help="servo protocol")
    hw.add_argument("--imu-port", metavar="PORT", help="attitude sensor port (optional)")
    hw.add_argument("--baud", type=positive_int, metavar="N", help="servo baud rate")
    hw.add_argument("--imu-baud", type=positive_int, metavar="N", default=9600,
                    help="sensor baud rate (default %(default)s)")
    hw.add_argument("--on-stop", choices=("hold", "torque-off"), default="hold",
                    help="on a fault or Ctrl-C (default %(default)s)")
    hw.add_argument("--start-tolerance-deg", metavar="DEG", default=5.0,
                    type=in_range(*lim.START_TOLERANCE_DEG_RANGE, "deg", "START_TOLERANCE_DEG_RANGE"),
                    help="refuse to start when a joint is further than this from the stance")
    hw.add_argument("--default-calibration", action="store_true",
                    help="the documented XL430 default mapping (virtual robot)")
    hw.add_argument("--heartbeat-ms", metavar="MS", type=heartbeat_ms(), help=HEARTBEAT_HELP)


HEARTBEAT_HELP = ("DYNAMIXEL: ask every servo for its status at least this often (default min(50, watchdog / "
                  "4)); one control period or less: every servo every tick, the freshest loads for --loads, "
                  "where the link's budget carries it")


def heartbeat_ms() -> Any:
    """--heartbeat-ms's type (`limits.HEARTBEAT_MS_RANGE`)."""
    return in_range(*ranges().HEARTBEAT_MS_RANGE, "ms", "HEARTBEAT_MS_RANGE")


def real_robot_options_used(args: argparse.Namespace) -> bool:
    """Whether options of `add_real_robot_group` that mean a real robot were given (the ones
    with a default, such as --imu-baud, aside): refused without --servo-port."""
    return any(getattr(args, name) is not None for name in ("imu_port", "servo", "baud", "heartbeat_ms"))


REAL_ROBOT_WITHOUT_PORT = ("--servo, --imu-port, --baud, --heartbeat-ms and the other real-robot options go with "
                           "--servo-port")


def real_robot_settings(args: argparse.Namespace, watchdog_s: float) -> Any:
    """The `RunSettings` of `add_real_robot_group`'s options (`drive` and `serve`)."""
    from .hardware.settings import RunSettings

    return RunSettings(servo=args.servo, servo_port=args.servo_port, imu_port=args.imu_port,
                       baud=args.baud, imu_baud=args.imu_baud, correction=args.correction,
                       watchdog_s=watchdog_s, on_stop=args.on_stop,
                       start_tolerance_deg=args.start_tolerance_deg,
                       default_calibration=args.default_calibration,
                       heartbeat_s=None if args.heartbeat_ms is None else args.heartbeat_ms / 1e3)


# --robot and --scenario ---------------------------------------------------------------------


ROBOT_HELP = f"packaged robot name or robot file (TOML); default {DEFAULT_ROBOT}"
SCENARIO_HELP = f"packaged scenario name or scenario file (TOML); default {DEFAULT_SCENARIO}"


def load_robot(arg: str | None) -> tuple[Robot, str]:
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


def load_scenario(arg: str | None) -> tuple[Scenario, str]:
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
