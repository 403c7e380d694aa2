"""`hexapose drive`: the online controller in real time, against the simulated or a real robot.

Commands come from the keyboard (`Teleop` over `KeySource`) or a commands file
(`hexapose.drive.load_script`); the body is the simulation (`runtime.bodies.SimBody`: its ground,
sensor and friction from `hexapose.options`' shared groups) or, with --servo-port, the real
robot (`HardwareBody`). The loop is `hexapose.drive.drive`; its run folder and exit status (an
incomplete drive: `hexapose.options.stop_exit`) are said at the end.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
from typing import Any

from ..options import (EXIT_OK, ROBOT_HELP, CliError, add_ground_options, add_real_robot_group, ground_options_used,
                       add_loads_option, add_sag_option, add_sim_body_options, ground_from_args, in_range, load_robot, load_source_of, ranges,
                       REAL_ROBOT_WITHOUT_PORT, real_robot_options_used, real_robot_settings, sim_body_options_used, stop_exit)
from ..robot import CORRECTIONS
from ..walk import GAITS
from .output import PROG

__all__ = ["register"]


def register(commands: Any) -> None:
    """Add drive to the main parser's subcommands."""
    lim = ranges()
    loop_watchdog = in_range(*lim.LOOP_WATCHDOG_MS_RANGE, "ms", "LOOP_WATCHDOG_MS_RANGE")
    loop_rate = in_range(*lim.RATE_RANGE_HZ, "Hz", "RATE_RANGE_HZ")
    cycle_time = in_range(0.0, lim.CYCLE_TIME_MAX_S, "s", "CYCLE_TIME_MAX_S", open_low=True)
    step_height = in_range(*lim.STEP_HEIGHT_RANGE_M, "m", "STEP_HEIGHT_RANGE_M")
    speed_limit = in_range(0.0, lim.SPEED_MAX_M_S, "m/s", "SPEED_MAX_M_S", open_low=True)
    turn_limit = in_range(0.0, lim.TURN_MAX_DEG_S, "deg/s", "TURN_MAX_DEG_S", open_low=True)
    duration = in_range(0.0, lim.DURATION_MAX_S, "s", "DURATION_MAX_S", open_low=True)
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
    drive_cmd.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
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
    add_sag_option(drive_cmd)
    drive_cmd.add_argument("--no-level", dest="level", action="store_false",
                           help="open loop: do not level the body on the measured attitude "
                                "(levelling is on by default when driving)")
    drive_cmd.add_argument("--contacts", dest="contacts", action="store_true", default=None,
                           help="feed the simulated feet's contact signal to the controller "
                                "(touchdowns from the feet's load, per-foot ground heights; on by "
                                "default on the simulated robot when levelling on a ramp or step)")
    drive_cmd.add_argument("--no-contacts", dest="contacts", action="store_false",
                           help="plan every foothold on the controller's plane, landing on time")
    add_loads_option(drive_cmd)
    drive_cmd.add_argument("--watchdog-ms", type=loop_watchdog, metavar="MS", default=200.0,
                           help="stop when a tick is this late, or the servo link or the sensor "
                                "is silent this long (default %(default)g; at most "
                                f"{lim.WATCHDOG_MS_RANGE[1]:g} with --servo-port)")
    drive_cmd.add_argument("--sim-time", action="store_true",
                           help="the simulated robot on the controller's clock, not the wall clock: "
                                "one control period of physics a tick, as fast as the machine goes, "
                                "a closed-loop run repeats to the bit (needs --commands or --duration)")
    add_ground_options(drive_cmd)
    add_sim_body_options(drive_cmd)
    drive_cmd.add_argument("--out", metavar="DIR", type=pathlib.Path, help="run folder")
    drive_cmd.add_argument("--no-status", dest="status", action="store_false",
                           help="no live status line")
    add_real_robot_group(drive_cmd, "drive")
    drive_cmd.add_argument("--no-supervisor", dest="supervise", action="store_false",
                           help="do not stop when the body falls, drops, stands on too few feet, makes "
                                "no progress or cannot be levelled (the supervisor; on by default, exit "
                                "3 when it stops the robot): a warning is printed")
    drive_cmd.set_defaults(handler=_cmd_drive)


def _cmd_drive(args: argparse.Namespace) -> int:
    import datetime
    import math

    from ..controller import Controller
    from ..drive import DriveSettings, load_script

    robot, _ = load_robot(args.robot)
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
                             sim_time=args.sim_time, contacts=args.contacts, loads=args.loads,
                             supervise=args.supervise)
    made = None
    if args.out is not None:
        out = args.out
    else:
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        from ..files import folder_name_part
        from ..outputs import new_run_folder

        out = made = new_run_folder(pathlib.Path("runs") / f"drive-{folder_name_part(robot.name)}-{stamp}")
    from ..outputs import removed_if_left_empty

    # a drive refused before it wrote anything (its options, the link's budget, a port that
    # does not open) leaves no empty folder of its own behind
    with removed_if_left_empty(made):
        return _drive_into(args, robot, script, controller, settings, out)


def _drive_into(args: argparse.Namespace, robot: Any, script: Any, controller: Any, settings: Any,
                out: pathlib.Path) -> int:
    """`_cmd_drive` from its run folder on: the body, the source, the loop, the summary."""
    import os

    from ..drive import KeySource, Teleop, drive
    from ..drive.keyboard import TeleopSettings

    if args.servo_port is not None:
        from ..runtime.hardware_body import HardwareBody

        if args.servo is None:
            raise CliError("--servo-port needs --servo (the protocol)")
        run_settings = real_robot_settings(args, args.watchdog_ms / 1e3)
        if args.sim_time or ground_options_used(args) or sim_body_options_used(args):
            raise CliError("--sim-time, --slope-deg, --ledge-height, --stones-height, --sensor, --sensor-seed, "
                           "--sensor-drift, --friction, --load-source and --servos-per-tick are for the simulated robot, not with --servo-port")
        body = HardwareBody(robot, run_settings, args.rate, out)
    else:
        if real_robot_options_used(args):
            raise CliError(REAL_ROBOT_WITHOUT_PORT)
        from ..runtime.bodies import SimBody, sensor_settings

        ground = ground_from_args(args)

        body = SimBody(robot, ground=ground, sensor=sensor_settings(args.sensor, args.sensor_seed, args.sensor_drift),
                       friction=args.friction, load_source=load_source_of(args),
                       servos_per_tick=args.servos_per_tick)
        if args.sim_time:
            # simulated time runs as fast as the machine goes: bounded before the first tick by
            # its physics steps and its recording's samples (hexapose.limits)
            from ..limits import check_samples, check_sim_steps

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
        from ..progress import progress_bar

        status = None  # the bar instead: simulated time runs faster than a status line is read
        bar = progress_bar(args.status)
        task = bar.add_task("simulating", total=None)

        def progress(k: int, n: int) -> None:
            bar.update(task, completed=k + 1, total=n)
    from ..progress import StepsLine

    # after the loop the folder's report, figures and logs take seconds (12.6 s after a
    # minute's drive): one line of their steps on a terminal, where the status line or the
    # bar was (both ended at the first step: one live line at a time)
    line = StepsLine(args.status, f"writing {out.name}")
    ended = {"loop": False}

    def end_loop_lines() -> None:
        if ended["loop"]:
            return
        ended["loop"] = True
        if bar is not None:
            bar.stop()
        if status is not None:
            status_out.write("\n")
            status_out.flush()

    def writing(name: str, i: int, n: int) -> None:
        end_loop_lines()
        line(name, i, n)

    try:
        if bar is not None:
            bar.start()
        result = drive(controller, body, source, settings, out, status=status, echo=print,
                       progress=progress, writing=writing)
    finally:
        line.close()
        end_loop_lines()
        if restore is not None:
            restore()
    s = result.summary
    print(f"{s['ticks']} ticks in {s['wall_time_s']:.2f} s ({s['step_rate_Hz'] or 0:.1f} Hz of "
          f"{s['control_rate_Hz']:g}), {s['late_ticks']} late; body moved "
          + (" ".join(f"{x:+.3f}" for x in s['body_summary'].get('moved_m', [])) or "-") + " m")
    print(f"run folder: {result.out}")
    if result.code in ("completed", "quit"):
        return EXIT_OK
    print(f"{PROG}: drive stopped: {result.reason}", file=sys.stderr)
    return stop_exit(result.code)


def _longest_recording_s(rate: float) -> float:
    """s: the longest recording of `rate` Hz that `MAX_SAMPLES` allows."""
    from ..limits import MAX_SAMPLES

    return MAX_SAMPLES / rate


