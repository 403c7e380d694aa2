"""The job `hexapose drive`: the controller driven in real time from commands, on the simulated
robot or a real one, into a run folder.

- `job`: `drive` and its `DriveSettings`: a `runtime.sources.ControllerSource` on a body
  (`runtime.bodies`), played by the one real-time loop (`runtime.loop.run_loop`), then the
  drive's run.json and report;
- `script`: `--commands FILE`, times and commands for runs that repeat exactly;
- `keyboard`: teleop in the terminal (raw mode), keys read from any file descriptor;
- `ramp`: the closed-loop walk onto a ramp or a step and its table (`python -m
  hexapose.drive.ramp`);
- `terrain_criteria`: issue 17's targets judged on one such walk (benches/terrain_table.py).
"""

from .job import DriveResult, DriveSettings, drive
from .keyboard import KEYS, KeySource, Teleop
from .script import CommandScript, load_script

__all__ = ["KEYS", "KeySource", "Teleop", "DriveSettings", "DriveResult", "drive", "CommandScript",
           "load_script"]
