"""The README's first-use path runs exactly as written: `hexapose virtual-robot` in one
terminal, the `hexapose run ...` line it shows in another, at every default (robot, scenario,
baud rate, control rate, calibration). The lines are read from README.md, so the README
cannot drift from what works."""

from __future__ import annotations

import json
import os
import pathlib
import queue
import re
import shlex
import signal
import subprocess
import sys
import threading

import pytest

README = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()
SECTION = "## Drive the robot, first the virtual one"


def readme_lines() -> tuple[list[str], list[str]]:
    """The section's two command lines, as argument lists (without the program name)."""
    assert SECTION in README
    body = README.split(SECTION, 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```sh\n(.*?)```", body, flags=re.S)
    commands = [shlex.split(line.split("#")[0]) for b in blocks for line in b.splitlines()
                if line.startswith("hexapose ")]
    (virtual,) = [c for c in commands if c[1] == "virtual-robot"]
    (run,) = [c for c in commands if c[1] == "run"]
    return virtual[1:], run[1:]


def with_ports(args: list[str], servo: str, imu: str) -> list[str]:
    out = list(args)
    out[out.index("--servo-port") + 1] = servo
    out[out.index("--imu-port") + 1] = imu
    return out


@pytest.mark.realtime  # the virtual robot of another process, streamed to in real time
def test_readme_virtual_robot_then_run_works_as_written(tmp_path):
    virtual_args, run_args = readme_lines()
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    exe = [sys.executable, "-m", "hexapose"]
    proc = subprocess.Popen(exe + virtual_args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, cwd=tmp_path, env=env)
    lines: queue.Queue = queue.Queue()
    reader = threading.Thread(target=lambda: [lines.put(ln) for ln in proc.stdout], daemon=True)
    reader.start()
    try:
        printed: dict[str, str] = {}
        while "ready (Ctrl-C to stop)" not in printed:
            line = lines.get(timeout=120).rstrip("\n")
            key, _, value = line.partition(": ")
            printed[key] = value
        servo, imu = printed["servo-port"], printed["imu-port"]
        # the line it tells the user to type is the README's, with its ports
        assert shlex.split(printed["in another terminal"])[1:] == with_ports(run_args, servo, imu)

        run = subprocess.run(exe + with_ports(run_args, servo, imu), capture_output=True,
                             text=True, cwd=tmp_path, env=env, timeout=300)
        assert run.returncode == 0, run.stderr
        assert run.stderr == ""
        assert "stopped: completed" in run.stdout
        (folder,) = (tmp_path / "runs").iterdir()
        s = json.loads((folder / "run.json").read_text())
        assert s["code"] == "completed" and s["commands_sent"] == s["commands_planned"]
        assert s["samples_received"] > 0 and s["attitude"] is not None
        # the README's claims about it: the paper scenario at 400 Hz, the example calibration
        assert s["scenario"] == "paper" and s["control_rate_Hz"] == 400.0
        assert "400 Hz" in README.split(SECTION, 1)[1].split("\n## ", 1)[0]
        assert s["servo"]["calibration_is_example"] and not s["servo"]["calibration_is_default"]
        assert "Ended: completed" in (folder / "report.md").read_text()
    finally:
        proc.send_signal(signal.SIGINT)  # Ctrl-C, as the README says
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        reader.join(5)
        err = proc.stderr.read()
        proc.stdout.close()
        proc.stderr.close()
    assert proc.returncode == 0, err
    rest = []
    while not lines.empty():
        rest.append(lines.get())
    assert any(line.startswith("stopped;") for line in rest), rest
