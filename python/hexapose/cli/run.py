"""`hexapose run` and `hexapose virtual-robot`: a scenario (or a planned walk) played on a real
robot over its serial ports, and the simulated robot behind pseudo-terminals to try it on.

`run` plans and checks the whole joint trajectory before any port is opened
(`hexapose.run.prepare`), then streams it (`hexapose.run.stream`); its exit status says why it
ended (`hexapose.options.stop_exit`).
"""

from __future__ import annotations

import argparse
import pathlib
import sys
from typing import Any

from ..options import (EXIT_FAILURE, EXIT_OK, HEARTBEAT_HELP, ROBOT_HELP, SCENARIO_HELP, SERVO_PROTOCOLS,
                       CliError, heartbeat_ms, in_range, load_robot, load_scenario, non_negative_float, non_negative_int,
                       positive_float, positive_int, probability, ranges, stop_exit)
from ..robot import CORRECTIONS
from ..walk import GAITS
from .model import DEFAULT_PLAN_CORRECTION
from .output import PROG
from .walk import add_gait_settings, walk_arguments

__all__ = ["register_run", "register_virtual_robot"]


def register_run(commands: Any) -> None:
    """Add run to the main parser's subcommands."""
    lim = ranges()
    robot_watchdog = in_range(*lim.WATCHDOG_MS_RANGE, "ms", "WATCHDOG_MS_RANGE")
    start_tolerance = in_range(*lim.START_TOLERANCE_DEG_RANGE, "deg", "START_TOLERANCE_DEG_RANGE")
    loop_rate = in_range(*lim.RATE_RANGE_HZ, "Hz", "RATE_RANGE_HZ")
    speed = in_range(-lim.SPEED_MAX_M_S, lim.SPEED_MAX_M_S, "m/s", "SPEED_MAX_M_S")
    turn = in_range(-lim.TURN_MAX_DEG_S, lim.TURN_MAX_DEG_S, "deg/s", "TURN_MAX_DEG_S")
    run_cmd = commands.add_parser(
        "run", help="play a scenario on a robot over serial ports, with a watchdog",
        description="Plan the scenario, solve and check the whole joint trajectory (refusing "
                    "before any port is opened), then stream it to the servos at the control "
                    "rate, read the attitude sensor, log everything as it goes, and write the "
                    "run folder: run.json (why it ended), report.md, attitude.png. "
                    "See docs/hardware.md.")
    run_cmd.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP + "; needs [calibration]")
    run_cmd.add_argument("--scenario", metavar="FILE|NAME", help=SCENARIO_HELP)
    run_cmd.add_argument("--servo-port", required=True, metavar="PORT",
                         help="servo controller port: /dev/ttyUSB0, COM3, a virtual-robot pty")
    run_cmd.add_argument("--servo", required=True, choices=SERVO_PROTOCOLS,
                         help="servo protocol (must match the robot file's calibration.protocol)")
    run_cmd.add_argument("--imu-port", metavar="PORT", help="attitude sensor port (optional)")
    run_cmd.add_argument("--imu", choices=("witmotion",), default="witmotion",
                         help="attitude sensor (default %(default)s)")
    run_cmd.add_argument("--baud", type=positive_int, metavar="N",
                         help="servo baud rate (default: dynamixel2 1000000, the rate a bus of "
                              "many servos is set to, not the XL430's factory 57600; ssc32 9600, "
                              "maestro 9600, lx16a 115200)")
    run_cmd.add_argument("--imu-baud", type=positive_int, metavar="N", default=9600,
                         help="sensor baud rate (default %(default)s, the WT901's)")
    run_cmd.add_argument("--correction", choices=CORRECTIONS, default=DEFAULT_PLAN_CORRECTION,
                         help="foot correction (default %(default)s)")
    run_cmd.add_argument("--rate", type=loop_rate, metavar="HZ",
                         help="control rate, Hz (default: the scenario's motion.control_rate, "
                              "or the fastest the servo link carries when that is too fast)")
    run_cmd.add_argument("--watchdog-ms", type=robot_watchdog, metavar="MS", default=200.0,
                         help="stop when the servo link or the sensor is silent this long "
                              "(default %(default)g)")
    run_cmd.add_argument("--heartbeat-ms", metavar="MS", type=heartbeat_ms(), help=HEARTBEAT_HELP)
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
    walk_length.add_argument("--distance", type=positive_float, metavar="M", help="walk this far (m)")
    walk_length.add_argument("--duration", type=positive_float, metavar="S",
                             help="walk for this long (s; default 4)")
    walking.add_argument("--speed", type=speed, metavar="M/S", default=0.05,
                         help="forward speed, m/s (default %(default)s)")
    walking.add_argument("--turn", type=turn, metavar="DEG/S", default=0.0,
                         help="turn rate, deg/s (default 0)")
    add_gait_settings(walking)
    run_cmd.set_defaults(handler=_cmd_run)


def register_virtual_robot(commands: Any) -> None:
    """Add virtual-robot to the main parser's subcommands."""
    virtual = commands.add_parser(
        "virtual-robot", help="a simulated robot behind pseudo-terminals, to try `run` on",
        description="Open two pseudo-terminals and behave as the robot's servo bus and "
                    "attitude sensor, driven by the MuJoCo simulation in real time. Prints "
                    "'servo-port: PATH' and 'imu-port: PATH', then runs until Ctrl-C.")
    virtual.add_argument("--servo", choices=("dynamixel2",), default="dynamixel2",
                         help="servo bus to emulate (default %(default)s)")
    virtual.add_argument("--imu", choices=("witmotion",), default="witmotion",
                         help="attitude sensor to emulate (default %(default)s)")
    virtual.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
    virtual.add_argument("--imu-rate", type=positive_float, metavar="HZ", default=100.0,
                         help="sensor frames per second (default %(default)g)")
    virtual.add_argument("--noise-deg", type=non_negative_float, metavar="X", default=0.0,
                         help="sensor noise, standard deviation per axis, deg (default 0)")
    virtual.add_argument("--drop-bytes", type=probability, metavar="P", default=0.0,
                         help="probability of losing each sensor byte (default 0)")
    virtual.add_argument("--corrupt-frames", type=probability, metavar="P", default=0.0,
                         help="probability of corrupting each sensor frame (default 0)")
    virtual.add_argument("--seed", type=non_negative_int, metavar="N", default=0,
                         help="seed of the noise and faults (default 0)")
    virtual.add_argument("--duration", type=positive_float, metavar="S",
                         help="stop after this many seconds (default: run until Ctrl-C)")
    virtual.set_defaults(handler=_cmd_virtual_robot)


def _cmd_run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from ..hardware.settings import RunSettings
    from ..progress import StepsLine
    from ..run import choose_rate, prepare, stream
    from ..experiment.runner import _default_out

    robot, _ = load_robot(args.robot)
    scenario, _ = load_scenario(args.scenario)
    settings = RunSettings(servo=args.servo, servo_port=args.servo_port, imu_port=args.imu_port,
                           imu=args.imu, baud=args.baud, imu_baud=args.imu_baud,
                           correction=args.correction, watchdog_s=args.watchdog_ms / 1e3,
                           on_stop=args.on_stop, start_tolerance_deg=args.start_tolerance_deg,
                           tare=args.tare, default_calibration=args.default_calibration,
                           live=args.live,
                           heartbeat_s=None if args.heartbeat_ms is None else args.heartbeat_ms / 1e3)
    rate, rate_note = (args.rate, None) if args.rate is not None else choose_rate(robot, scenario, settings)
    scenario = replace(scenario, motion=replace(scenario.motion, control_rate=rate))
    if rate_note is not None:
        print(rate_note)
    walk = None
    if args.gait is not None:
        from ..walk import plan_walk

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
    # after the loop the folder's figures and logs take seconds: one line of their steps on a
    # terminal (`progress.StepsLine`; nothing in a pipe or a log)
    with StepsLine(True, f"writing {out.name}") as line:
        result = stream(prepared, settings, out, echo=print, supervise=args.supervise, steps=line)
    jitter = result.summary["jitter"]
    if jitter.get("samples"):
        print(f"send-time error: median {jitter['median_ms']:.3f} ms, p99 {jitter['p99_ms']:.3f} "
              f"ms, max {jitter['max_ms']:.3f} ms")
    print(f"run folder: {result.out}")
    if result.code == "completed":
        return EXIT_OK
    print(f"{PROG}: run stopped: {result.reason}", file=sys.stderr)
    return stop_exit(result.code)



def _cmd_virtual_robot(args: argparse.Namespace) -> int:
    import shlex
    import signal
    import threading
    import time

    from ..hardware.virtual import VirtualRobot, VirtualSettings

    robot, _ = load_robot(args.robot)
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
        # sleeps, not `done.wait`: Ctrl-C raised inside an Event's Condition can leave a
        # RuntimeError ("release unlocked lock") in place of KeyboardInterrupt
        end = None if args.duration is None else time.monotonic() + args.duration
        try:
            while not done.is_set() and (end is None or time.monotonic() < end):
                time.sleep(0.05)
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


