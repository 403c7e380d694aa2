"""The real-time loop (`hexapose drive`, and `hexapose run` on it), against the simulated robot or a real one.

- `loop`: the one real-time loop of `drive` and `run` (pacing on absolute deadlines, the stop
  signals, the watchdog on lateness, the status line, the send-time jitter, one `RunResult`),
  and `drive`, the controller's run folder;
- `sources`: what the loop plays (`TargetSource`): `ControllerSource`, the controller fed
  commands, and `TrajectorySource`, a planned trajectory played sample by sample (`run`);
- `bodies`: what the loop drives, behind one small interface (`Body`): `SimBody`, MuJoCo in
  process stepped to the wall clock, and `HardwareBody`, the servo bus and attitude sensor over
  the serial links with run's startup checks and watchdogs;
- `script`: `--commands FILE`, times and commands for runs that repeat exactly;
- `keyboard`: teleop in the terminal (raw mode), keys read from any file descriptor.
"""

from .bodies import Body, HardwareBody, SimBody
from .keyboard import KEYS, KeySource, Teleop
from .loop import DriveResult, DriveSettings, RunResult, TargetSource, drive, run_loop
from .script import CommandScript, load_script
from .sources import ControllerSource, TrajectorySource

__all__ = ["Body", "SimBody", "HardwareBody", "KEYS", "KeySource", "Teleop", "DriveSettings",
           "DriveResult", "RunResult", "TargetSource", "drive", "run_loop", "ControllerSource",
           "TrajectorySource", "CommandScript", "load_script"]
