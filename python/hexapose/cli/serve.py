"""`hexapose serve`: its options, and the handler that starts the page's server (`hexapose.serve`).

The options become a `ServeSettings`, a `ControllerChoice` and the body the loop drives (the
simulation, or with --servo-port the real robot: the groups `drive` has too, from
`hexapose.options`); `hexapose.serve.Server` does the rest until Ctrl-C.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
from typing import Any

from ..options import (EXIT_OK, ROBOT_HELP, CliError, add_ground_options, add_real_robot_group,
                       add_loads_option, add_sim_body_options, ground_from_args, ground_options_used, in_range, load_robot, load_source_of,
                       non_negative_float, non_negative_int, positive_float, ranges,
                       REAL_ROBOT_WITHOUT_PORT, real_robot_options_used, real_robot_settings, sim_body_options_used)
from ..robot import CORRECTIONS
from ..walk import GAITS

__all__ = ["register"]


def register(commands: Any) -> None:
    """Add serve to the main parser's subcommands."""
    p = commands.add_parser(
        "serve", help="a 3D page to pose, drive and watch the robot live, in a browser",
        description="Serve a page (loopback by default) that shows the robot in 3D from its robot "
                    "file and drives it live: the online controller against the simulated robot in "
                    "real time (the default) or, with --servo-port, a real robot. Pose sliders, "
                    "correction, gait, step height, levelling; WASD/QE held keys, an on-screen "
                    "joystick or a gamepad; live plots, the joint table, clamps in words; a "
                    "kinematics-only mode; a record button that writes a run folder. Ctrl-C stops.")
    p.add_argument("--robot", metavar="FILE|NAME", help=ROBOT_HELP)
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default %(default)s: this machine only); beyond "
                        "loopback ('', 0.0.0.0 and :: are every interface) the URL printed carries a "
                        "secret token, and whoever has it can drive the robot")
    p.add_argument("--token", action="store_true",
                   help="need the secret token on loopback too (other users of this machine)")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="another name this machine is reached by (a DNS name, a proxy's): the page "
                        "answers requests whose Host is NAME:PORT; repeatable")
    p.add_argument("--port", type=non_negative_int, default=8765,
                   help="port (default %(default)s; 0: any free port)")
    p.add_argument("--no-browser", dest="browser", action="store_false",
                   help="do not open a browser (print the URL only)")
    p.add_argument("--kinematics", action="store_true",
                   help="kinematics only: no simulation and no controller")
    p.add_argument("--correction", choices=CORRECTIONS, default="rolling",
                   help="foot correction at the start (default %(default)s; the page changes it)")
    p.add_argument("--gait", choices=GAITS, default="tripod", help="gait at the start")
    p.add_argument("--rate", type=positive_float, metavar="HZ", default=200.0,
                   help="control rate, Hz (default %(default)g)")
    p.add_argument("--step-height", type=non_negative_float, metavar="M", default=0.03,
                   help="swing height at the start, m (default %(default)g)")
    p.add_argument("--no-level", dest="level", action="store_false",
                   help="start with levelling off (the page switches it)")
    add_loads_option(p)
    p.add_argument("--log-ticks", action="store_true",
                   help="keep each loop's per-tick logs (commands, joints, state, attitude, feet "
                        "CSVs) in its folder under --out, as drive's")
    lim = ranges()
    p.add_argument("--watchdog-ms", type=in_range(*lim.LOOP_WATCHDOG_MS_RANGE, "ms", "LOOP_WATCHDOG_MS_RANGE"),
                   metavar="MS",
                   help="stop the loop when a tick is this late (default 5000 with the simulation, "
                        "which then starts again; 200 with a real robot, as drive)")
    add_ground_options(p, "; levelling shows here")
    add_sim_body_options(p)
    p.add_argument("--out", metavar="DIR", type=pathlib.Path,
                   help="folder of the session's loop logs and recordings (default runs/serve-ROBOT-TIME)")
    add_real_robot_group(p, "serve")
    p.set_defaults(handler=_cmd_serve)


def _cmd_serve(args: argparse.Namespace) -> int:
    import datetime

    from ..files import folder_name_part

    robot, _ = load_robot(args.robot)
    watchdog_s = (args.watchdog_ms if args.watchdog_ms is not None
                  else 200.0 if args.servo_port is not None else 5000.0) / 1e3
    if args.out is not None:
        out = args.out
    else:
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
        out = pathlib.Path("runs") / f"serve-{folder_name_part(robot.name)}-{stamp}"
        if not args.kinematics:  # (the kinematics mode writes nothing)
            from ..outputs import new_run_folder

            out = new_run_folder(out)
    from ..outputs import removed_if_left_empty

    # a session refused before it wrote anything (its options, the robot's link, the port in
    # use) leaves no empty folder of its own behind
    with removed_if_left_empty(out if args.out is None and not args.kinematics else None):
        return _serve_into(args, robot, out, watchdog_s)


def _serve_into(args: argparse.Namespace, robot: Any, out: pathlib.Path, watchdog_s: float) -> int:
    """`_cmd_serve` from its session folder on: the body, the server, serving until Ctrl-C."""
    import os
    import webbrowser

    from ..serve.guard import is_loopback
    from ..serve.server import ControllerChoice, Server, ServeSettings

    make_body: Any = None
    ground = None
    if ground_options_used(args):
        if args.servo_port is not None or args.kinematics:
            raise CliError("--slope-deg, --ledge-height and --stones-height are for the simulated robot")
        ground = ground_from_args(args)
    if sim_body_options_used(args) and (args.servo_port is not None or args.kinematics):
        raise CliError("--sensor, --sensor-seed, --sensor-drift, --friction, --load-source and --servos-per-tick are for the simulated robot")
    if args.loads and args.kinematics:
        raise CliError("--loads feeds the feet's loads to the controller: the kinematics mode has none")
    if args.log_ticks and args.kinematics:
        raise CliError("--log-ticks keeps the loops' per-tick logs: the kinematics mode runs no loop")
    if args.servo_port is not None:
        if args.kinematics:
            raise CliError("--kinematics runs no robot: not with --servo-port")
        if args.servo is None:
            raise CliError("--servo-port needs --servo (the protocol)")
        from ..runtime.hardware_body import HardwareBody

        run_settings = real_robot_settings(args, watchdog_s)

        def make_body() -> Any:
            (out / "hardware").mkdir(parents=True, exist_ok=True)  # the servo and sensor logs
            return HardwareBody(robot, run_settings, args.rate, out / "hardware")
        make_body.simulated = False
    elif real_robot_options_used(args):
        raise CliError(REAL_ROBOT_WITHOUT_PORT)
    elif not args.kinematics:
        from ..runtime.bodies import SimBody

        from ..runtime.bodies import sensor_settings

        # a start the ground cannot hold is refused here
        body = SimBody(robot, ground=ground, sensor=sensor_settings(args.sensor, args.sensor_seed, args.sensor_drift),
                       friction=args.friction, load_source=load_source_of(args),
                       servos_per_tick=args.servos_per_tick)

        def make_body() -> Any:
            return body
        make_body.simulated = True
    settings = ServeSettings(host=args.host, port=args.port, rate=args.rate,
                             kinematics_only=args.kinematics, watchdog_s=watchdog_s,
                             step_height=args.step_height, ground=ground,
                             require_token=True if args.token else None, loads=args.loads, log_ticks=args.log_ticks,
                             allow_hosts=tuple(args.allow_host))
    server = Server(robot, settings, out, make_body,
                    ControllerChoice(correction=args.correction, level=args.level, gait=args.gait))
    if make_body is not None:
        server._new_controller(server.choice)  # a bad configuration is refused before serving
    server.start_web()
    print(f"serving {robot.name} at {server.url}  (Ctrl-C stops)", flush=True)
    for line in server.start_lines():
        print(line, flush=True)
    if args.browser:
        # on Linux without a display, webbrowser would start a console browser in this terminal
        if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            # beyond loopback the start lines above already gave the address for another computer
            hint = "" if not is_loopback(args.host) else " (on another computer: --host 0.0.0.0)"
            print(f"no display here: open the URL in a browser{hint}")
        else:
            webbrowser.open(server.url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    print(f"stopped; session folder: {out}" if out.exists() else "stopped", file=sys.stderr)
    return EXIT_OK

