"""`hexapose serve` in a process of its own, for the tests that talk to it over HTTP and the
WebSocket (the browser tests, the installed wheel's): started on a free port, its URL read from
the first line it prints, every later line kept as it comes (a full pipe would hold the
server), stopped with Ctrl-C (then killed if it does not stop within 15 s)."""

from __future__ import annotations

import contextlib
import pathlib
import re
import signal
import subprocess
import threading
from typing import Any, Iterator

import pytest


@contextlib.contextmanager
def serving(hexapose: pathlib.Path, out: pathlib.Path, *args: str, **popen: Any) -> Iterator[dict[str, Any]]:
    """`hexapose serve --no-browser --port 0 --out OUT ARGS...`: yields its "url", "out", "proc"
    and "lines" (everything it printed so far)."""
    proc = subprocess.Popen([str(hexapose), "serve", "--no-browser", "--port", "0", "--out", str(out), *args],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **popen)
    try:
        line = proc.stdout.readline()  # type: ignore[union-attr]
        m = re.search(r"at (http://127\.0\.0\.1:\d+/)", line)
        if m is None:
            proc.kill()
            pytest.fail(f"hexapose serve did not print its URL: {line!r} {proc.stdout.read()!r}")  # type: ignore[union-attr]
        lines = [line]
        threading.Thread(target=lambda: lines.extend(proc.stdout), daemon=True).start()  # type: ignore[arg-type]
        yield {"url": m.group(1), "out": out, "proc": proc, "lines": lines}
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(15)
            except subprocess.TimeoutExpired:
                proc.kill()
