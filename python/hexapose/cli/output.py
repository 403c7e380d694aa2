"""What the `hexapose` command prints beside its results: the console, warnings, one-line messages.

Every subcommand's module prints through these, so that a table is as wide in a CI log as on
a terminal, a warning or an error is one `hexapose: ...` line, and a file is written whole or
not at all.
"""

from __future__ import annotations

import pathlib
import sys
from typing import Any

__all__ = ["PROG", "console", "one_line", "print_warnings", "write_output"]

PROG = "hexapose"


def console() -> Any:
    from rich.console import Console

    # made per call so that it writes to the sys.stdout of the moment; written to a file or a
    # pipe (a CI log), rich would cut the tables to 80 columns: give them room, a terminal
    # keeps its own width
    width = None if sys.stdout.isatty() else 120
    return Console(file=sys.stdout, highlight=False, width=width)


def one_line(message: str) -> str:
    return " ".join(part.strip() for part in str(message).splitlines() if part.strip())


def print_warnings(result: Any) -> None:
    """The run's warnings (report.md has them at its top), one `hexapose: warning:` line each."""
    for warning in getattr(result, "metrics", {}).get("warnings", []):
        print(f"{PROG}: warning: {one_line(warning)}", file=sys.stderr)


def write_output(text: str, out: pathlib.Path | None) -> None:
    """`text` to stdout, or (`out`) to that file."""
    if out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        from ..outputs import write_text

        write_text(out, text)  # whole or not at all: a full disk leaves the previous file
