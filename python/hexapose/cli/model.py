"""`hexapose robots`, `solve`, `plan` and `export`: the robot model's commands, no simulation.

`solve` gives the joint angles of every leg at one body pose, `plan` a scenario's whole joint
trajectory (CSV or JSON), `export` the robot file as URDF or MJCF. Attitudes on the command
line and joint angles in tables are in degrees, named so; what is handed to the library is SI.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
from typing import Any

import numpy as np

from .. import __version__
from ..errors import HexaposeError
from ..options import (EXIT_OK, ROBOT_HELP, SCENARIO_HELP, CliError, finite_float, load_robot,
                       load_scenario, positive_float, scenario_hint)
from ..pose import CONVENTIONS, Pose
from ..robot import CORRECTIONS, JOINTS, Robot
from ..robots import DEFAULT_ROBOT, packaged_robot_names
from ..scenario import Scenario
from ..trajectory import Trajectory, plan
from .output import console, write_output

__all__ = ["register", "DEFAULT_PLAN_CORRECTION"]

# `solve` without --position or --attitude takes them from the robot's stance
DEFAULT_CONVENTION = "paper"
DEFAULT_PLAN_CORRECTION = "rolling"

_ATTITUDE_NAMES = {"paper": "heading roll pitch", "ypr": "yaw pitch roll"}


def register(commands: Any) -> None:
    """Add robots, solve, plan and export to the main parser's subcommands."""
    robots = commands.add_parser("robots", help="list the packaged robots")
    robots.set_defaults(handler=_cmd_robots)

    solve = commands.add_parser(
        "solve", help="joint angles of every leg at one body pose",
        description="Joint angles of every leg at one body pose. Without --position and "
                    "--attitude the pose is the robot's stance (its robot file's [stance]); "
                    "the paper's goal is --position 0 0 0.22 --attitude 5 8 5.")
    solve.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
    solve.add_argument("--position", nargs=3, type=finite_float, metavar=("X", "Y", "Z"),
                       help="body COG in the world, m (default: the robot's stance)")
    solve.add_argument("--attitude", nargs=3, type=finite_float, metavar=("A", "B", "C"),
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
    plan_cmd.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
    plan_cmd.add_argument("--scenario", metavar="FILE|NAME", help=SCENARIO_HELP)
    plan_cmd.add_argument("--correction", choices=CORRECTIONS, default=DEFAULT_PLAN_CORRECTION,
                          help="foot correction (default %(default)s)")
    plan_cmd.add_argument("--rate", type=positive_float, metavar="HZ",
                          help="control rate, Hz (default: the scenario's motion.control_rate)")
    plan_cmd.add_argument("--out", metavar="FILE", type=pathlib.Path,
                          help="write here instead of stdout")
    plan_cmd.add_argument("--json", action="store_true", help="JSON instead of CSV")
    plan_cmd.set_defaults(handler=_cmd_plan)

    export = commands.add_parser("export", help="URDF or MJCF generated from a robot file, or a run "
                                                "folder as a ROS 2 bag")
    export.add_argument("format", choices=("urdf", "mjcf", "ros2bag"))
    export.add_argument("run_folder", nargs="?", type=pathlib.Path, metavar="RUN_FOLDER",
                        help="ros2bag: the run folder to convert (its log.npz and robot.toml)")
    export.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP + " (urdf, mjcf)")
    export.add_argument("--out", metavar="FILE", type=pathlib.Path,
                        help="write here instead of stdout (ros2bag: the bag's folder, default "
                             "RUN_FOLDER/rosbag2, replaced if there)")
    export.set_defaults(handler=_cmd_export)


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
    console().print(table)
    return EXIT_OK


def _cmd_solve(args: argparse.Namespace) -> int:
    robot, _ = load_robot(args.robot)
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
    console().print(table)
    return EXIT_OK


def _cmd_plan(args: argparse.Namespace) -> int:
    robot, robot_label = load_robot(args.robot)
    scenario, scenario_label = load_scenario(args.scenario)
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
    write_output(text, args.out)
    if args.out is not None:
        print(f"wrote {args.out}: {len(trajectory)} samples x {q_flat.shape[1]} joints, "
              f"{args.correction} correction")
    return EXIT_OK


def _cmd_export(args: argparse.Namespace) -> int:
    if args.format == "ros2bag":
        return _cmd_export_bag(args)
    if args.run_folder is not None:
        raise CliError(f"export {args.format} takes no RUN_FOLDER (only export ros2bag does)")
    robot, _ = load_robot(args.robot)
    try:
        if args.format == "urdf":
            from ..export.urdf import robot_to_urdf

            text = robot_to_urdf(robot.spec)
        else:
            from ..sim.mjcf import robot_to_mjcf

            text = robot_to_mjcf(robot.spec)
    except ValueError as exc:  # a robot the format cannot name (clashing leg prefixes)
        raise CliError(str(exc)) from None
    write_output(text, args.out)
    if args.out is not None:
        print(f"wrote {args.out}: {args.format.upper()} of {robot.name}")
    return EXIT_OK



def _cmd_export_bag(args: argparse.Namespace) -> int:
    from ..errors import HexaposeError
    from ..ros2bag import write_run_bag

    if args.run_folder is None:
        raise CliError("export ros2bag needs the RUN_FOLDER to convert")
    if args.robot is not None:
        raise CliError("export ros2bag takes the robot from the run folder's robot.toml, not --robot")
    try:
        bag = write_run_bag(args.run_folder, args.out)
    except HexaposeError as exc:
        raise CliError(str(exc)) from None
    print(f"wrote {bag}: ROS 2 bag (rosbag2, MCAP storage, CDR) of {args.run_folder}")
    return EXIT_OK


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


