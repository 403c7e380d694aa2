"""The bad-input contract, shared by the property tests (tests/test_properties_*.py).

Whatever a user feeds hexapose (a robot file, a scenario file, numbers on the command line),
every outcome is a result or a clean refusal: from the library a `HexaposeError` with a
message on one line, from the command line exit status 2 and one `hexapose: error:` line on
stderr. Never another exception (a traceback), a non-finite result, a model MuJoCo refuses,
a killed process (a Rust abort: panic, out of memory) or a hang.

A `Violation` says how an outcome broke the contract, in a form the known-open lists of the
test modules match against (`exc_type`, `where`: the innermost frame in hexapose).
"""

from __future__ import annotations

import contextlib
import io
import os
import pathlib
import re
import signal
import subprocess
import sys
import traceback
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np
from hypothesis import HealthCheck, settings

import hexapose
from hexapose.cli import main

ROOT = pathlib.Path(__file__).resolve().parents[1]
_PACKAGE = pathlib.Path(hexapose.__file__).resolve().parent

# the fuzzer's TOML writer (stdlib only), so a test can edit a parsed document and write it back
sys.path.insert(0, str(ROOT / "fuzz"))
from mutate_toml import dumps  # noqa: E402

__all__ = ["ROOT", "Violation", "PROPERTY", "dumps", "attempt", "violation_of", "run_cli",
           "cli_violation", "run_cli_subprocess", "finite_or_violation", "clean_refusal_violation"]


# HEXAPOSE_PROPERTY_SCALE=20 pytest tests/test_properties_*.py: 20 times the examples, drawn
# afresh on each run (not derandomized), for a deeper search by hand; make test leaves it unset
_SCALE = float(os.environ.get("HEXAPOSE_PROPERTY_SCALE", "1"))


def PROPERTY(max_examples: int) -> Any:  # noqa: N802 - reads as a decorator constant
    """Hypothesis settings for `make test`: the same examples on every run and machine
    (derandomize, no example database), bounded, no per-example deadline (a shared CI
    machine is slow at times; speed is never asserted)."""
    return settings(max_examples=max(1, round(max_examples * _SCALE)), derandomize=_SCALE == 1.0,
                    database=None, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                           HealthCheck.data_too_large],
                    print_blob=False)


@dataclass(frozen=True)
class Violation:
    """How one outcome broke the contract."""

    action: str
    """What was run: "load", "urdf", "solve rolling", "cli plan", ..."""
    kind: str
    """"exception" | "non-finite" | "unclean refusal" | "bad exit" | "signal" | "timeout"."""
    exc_type: str = ""
    where: str = ""
    """The innermost frame inside the hexapose package, `module/path.py:function`."""
    text: str = ""

    def __str__(self) -> str:
        at = f" at {self.where}" if self.where else ""
        return f"{self.action}: {self.kind} {self.exc_type}{at}: {self.text[:500]}"


def _innermost_hexapose_frame(exc: BaseException) -> str:
    where = ""
    for frame in traceback.extract_tb(exc.__traceback__):
        path = pathlib.Path(frame.filename).resolve()
        if _PACKAGE in path.parents:
            where = f"{path.relative_to(_PACKAGE).as_posix()}:{frame.name}"
    return where


def violation_of(action: str, exc: BaseException) -> Violation:
    """The violation of an exception that is not a HexaposeError."""
    return Violation(action, "exception", type(exc).__name__, _innermost_hexapose_frame(exc),
                     "".join(traceback.format_exception(exc))[-1500:])


# a number printed with numpy's repr, `np.float64(-1.0)`, reads as code, not as a value
_NUMPY_REPR = re.compile(r"\bnp\.(float|int|uint|bool)\w*\(")


def clean_refusal_violation(action: str, exc: hexapose.HexaposeError,
                            label: str | None = None) -> Violation | None:
    """None if `exc` is a clean refusal: a non-empty message on one line, starting with
    `label: ` (the file's name) when given, its numbers printed as numbers (no `np.float64(`)."""
    message = str(exc)
    ok = bool(message.strip()) and "\n" not in message and (label is None or message.startswith(f"{label}: ")) \
        and not _NUMPY_REPR.search(message)
    return None if ok else Violation(action, "unclean refusal", type(exc).__name__,
                                     _innermost_hexapose_frame(exc), repr(message))


def attempt(action: str, call: Callable[[], Any], label: str | None = None) -> tuple[Any, Violation | None, bool]:
    """Run `call`: (its result, None, False), or (None, None, True) if it refused cleanly,
    or (None, the violation, False)."""
    try:
        return call(), None, False
    except hexapose.HexaposeError as exc:
        return None, clean_refusal_violation(action, exc, label), True
    except BaseException as exc:  # a PyO3 panic is a BaseException
        if isinstance(exc, (KeyboardInterrupt, SystemExit)):
            raise
        return None, violation_of(action, exc), False


def finite_or_violation(action: str, a: Any) -> Violation | None:
    if np.all(np.isfinite(np.asarray(a, dtype=np.float64))):
        return None
    return Violation(action, "non-finite", text=f"a result with NaN or infinity: {np.asarray(a)!r}"[:500])


# the command line -------------------------------------------------------------------------------

def run_cli(argv: Sequence[str]) -> tuple[int | None, str, str, BaseException | None]:
    """`hexapose argv` in this process: (status, stdout, stderr, the exception that escaped
    main, if any: what would be a traceback)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(list(argv))
        except BaseException as exc:
            if isinstance(exc, KeyboardInterrupt):
                raise
            return None, out.getvalue(), err.getvalue(), exc
    return status, out.getvalue(), err.getvalue(), None


def cli_violation(argv: Sequence[str], status: int | None, out: str, err: str,
                  exc: BaseException | None = None) -> Violation | None:
    """None if (status, stdout, stderr) keep the command line's contract: status 0, or
    status 2 with exactly one `hexapose: error: ` line on stderr; no traceback."""
    action = "cli " + " ".join(argv[:1])
    if exc is not None:
        return violation_of(action, exc)
    if "Traceback (most recent call last)" in err or "panicked at" in err:
        # a child process's traceback: its last line names the exception
        names = re.findall(r"^([A-Za-z_][\w.]*)(?::|$)", err, flags=re.MULTILINE)
        return Violation(action, "exception", names[-1].rsplit(".", 1)[-1] if names else "", text=err[-1500:])
    if status == 0:
        return None
    if status == 2 and err.startswith("hexapose: error: ") and err.count("\n") == 1 \
            and err.endswith("\n") and len(err) > len("hexapose: error: ") + 5 and not _NUMPY_REPR.search(err):
        return None
    if status is not None and status < 0:
        return Violation(action, "signal", signal.Signals(-status).name, text=err[-1500:])
    return Violation(action, "bad exit", str(status), text=err[-1500:])


def _limit_memory(mb: int) -> Callable[[], None] | None:
    if os.name != "posix":
        return None  # no address-space limit there: the timeout still ends a runaway child

    def apply() -> None:
        import resource

        limit = mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return apply


def run_cli_subprocess(argv: Sequence[str], timeout_s: float = 60.0, memory_mb: int = 2048,
                       cwd: pathlib.Path | None = None) -> Violation | None:
    """`python -m hexapose argv` in a child process under an address-space limit (a runaway
    allocation then fails at once instead of taking the machine's memory): None if it kept
    the contract, else how it broke it (a signal such as SIGABRT from a Rust abort, a
    timeout, a traceback, a bad exit)."""
    env = dict(os.environ, RUST_BACKTRACE="0")
    try:
        result = subprocess.run([sys.executable, "-m", "hexapose", *argv], capture_output=True, text=True,
                                timeout=timeout_s, env=env, cwd=cwd, preexec_fn=_limit_memory(memory_mb),
                                check=False)
    except subprocess.TimeoutExpired:
        return Violation("cli " + " ".join(argv[:1]), "timeout", text=f"no end within {timeout_s:g} s")
    return cli_violation(argv, result.returncode, result.stdout, result.stderr)
