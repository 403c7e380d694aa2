"""A run: the one real-time loop, its sources of joint targets, the bodies it drives, the
supervisor and the one recorder. Every job that runs in real time (`hexapose drive`,
`hexapose run`, `hexapose serve`) composes one from these.

- `stops`: how the loop stops (`Stop`, the stop codes, `StopSignals`: Ctrl-C and SIGTERM as a
  flag), below everything else here;
- `loop`: the one real-time loop (`run_loop`: pacing on absolute deadlines, the watchdog on
  lateness, the status line, the send-time jitter, one `RunResult`);
- `sources`: what the loop plays (`TargetSource`): `ControllerSource`, the controller fed
  commands (a script, the keyboard, a live `CommandSource`), and `TrajectorySource`, a
  planned trajectory played sample by sample (`run`);
- `bodies`: what the loop drives, behind one small interface (`Body`): `SimBody`, MuJoCo in
  process stepped to the clock;
- `servo_readings`: the simulated servos read as a bus reads them (`ServoReadings`, the
  simulated body's `servos` load source);
- `hardware_body`: `HardwareBody`, the servo bus and attitude sensor over the serial links
  (`hardware`: the protocol's session, the sensor's reader, the watchdogs);
- `supervisor`: the rules that stop a body that does not do what it was commanded;
- `record`: the one recorder (`DriveRecorder`: the Recording, report, figures and exports).
"""

from .bodies import Body, SimBody
from .hardware_body import HardwareBody
from .loop import RunResult, TargetSource, run_loop
from .sources import ControllerSource, TrajectorySource

__all__ = ["Body", "SimBody", "HardwareBody", "RunResult", "TargetSource", "run_loop", "ControllerSource",
           "TrajectorySource"]
