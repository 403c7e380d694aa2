"""The `hexapose` command: robots, solve, plan, export, experiment, demo, run, drive, serve,
virtual-robot, walk.

One module per group of subcommands, each with its options (`register`) and its handlers:
`model` (robots, solve, plan, export), `experiment` (experiment, demo), `run` (run,
virtual-robot), `drive`, `serve`, `walk`. What two subcommands share (argument types, option
groups, --robot and --scenario, exit statuses) is `hexapose.options`'; what they print beside
their results, `output`. This module builds the parser from them and runs a command.

Degrees exist only here, at the edge: attitudes on the command line and joint angles in
tables are in degrees, named so; everything handed to the library is SI (m, rad, s).
The kinematics are the library's (`Robot.solve`, `Robot.solve_trajectory`, `plan`); these
modules parse arguments, load files and format results.

Bad input (an unknown robot or scenario, a missing or invalid file, an unreachable pose, a
joint limit, a malformed number) ends with exit status 2 and one line on stderr that starts
`hexapose: error: `, never a traceback.
"""

from __future__ import annotations

import argparse
import sys
from typing import NoReturn, Sequence

from .. import __version__
from ..errors import HexaposeError
from ..options import EXIT_BAD_INPUT, EXIT_FAILURE, CliError
from ..scenario import ScenarioFileError
from . import drive, experiment, model, run, serve, walk
from .output import PROG, one_line

__all__ = ["main", "build_parser"]


class _Parser(argparse.ArgumentParser):
    """argparse with usage errors reported in one line, like every other error."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{PROG}: error: {one_line(message)} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    """The `hexapose` argument parser."""
    parser = _Parser(
        prog=PROG,
        description="Position-posture control of multilegged walking robots, with inverse "
                    "kinematics corrected for round feet rolling on the ground.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    # the order of `hexapose --help`
    model.register(commands)
    experiment.register(commands)
    run.register_run(commands)
    drive.register(commands)
    serve.register(commands)
    run.register_virtual_robot(commands)
    walk.register(commands)
    return parser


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


def _fail(message: str, status: int) -> int:
    print(f"{PROG}: error: {one_line(message)}", file=sys.stderr)
    return status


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
