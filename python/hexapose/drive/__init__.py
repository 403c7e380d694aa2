"""`hexapose drive`: the online controller in real time, against the simulated robot or a real one.

- `loop`: the one real-time loop (pacing on absolute deadlines, the stop signals, the watchdog
  on lateness, the run folder, the status line), written so that `hardware.run`'s streaming
  loop can move onto it later (it already shares run's deadline sleep, stop signals and jitter
  summary);
- `bodies`: what the loop drives, behind one small interface (`Body`): `SimBody`, MuJoCo in
  process stepped to the wall clock, and `HardwareBody`, the servo bus and attitude sensor over
  the serial links with run's startup checks and watchdogs;
- `script`: `--commands FILE`, times and commands for runs that repeat exactly;
- `keyboard`: teleop in the terminal (raw mode), keys read from any file descriptor.
"""

from .bodies import Body, HardwareBody, SimBody
from .keyboard import KEYS, KeySource, Teleop
from .loop import DriveResult, DriveSettings, drive
from .script import CommandScript, load_script

__all__ = ["Body", "SimBody", "HardwareBody", "KEYS", "KeySource", "Teleop", "DriveSettings",
           "DriveResult", "drive", "CommandScript", "load_script"]
