"""The job `hexapose run`: a scenario played on a real (or virtual) robot over serial ports.

1. `prepare` (`run.preparation`): plan the scenario (`scenario.plan_for`), solve the whole joint trajectory with one correction and
   check all of it (`JointMapping.check_commands`: finite, within every servo's limits, no
   joint faster than the calibration's max speed; the solver itself refuses unreachable
   poses, joint limits and invalid contacts), and check that the servo link can carry each
   tick (`hardware.budget`: the command and the status traffic within 80 % of the tick). Nothing is
   opened before this passes. `choose_rate` is the default control rate: the scenario's, or
   when the link cannot carry that, the fastest of `budget.RATES` that it can.
2. `stream` (`run.streaming`): the plan played on the one real-time loop (`runtime.loop.run_loop`,
   the loop of `hexapose drive` too), a `runtime.sources.TrajectorySource` sent to a
   `runtime.hardware_body.HardwareBody`. The body opens the ports; on a DYNAMIXEL bus (its session,
   `hardware.dynamixel2_session`) it pings every
   servo (naming any id that does not answer, and saying when what came back was not
   DYNAMIXEL 2.0), reads its present position (refusing to start when the robot is more than
   `start_tolerance_deg` from the plan's first pose) and enables torque. Then the loop ticks
   at the control rate on absolute deadlines t0 + t_k (the k-th planned time; sleep errors
   never accumulate): `settle` s of ticks with no command (the sensor reference is taken),
   the N commands of the plan (one `CheckedCommands.encode(k)` each, the only path from
   angles to bytes), then `hold` s of ticks. A reader thread parses the attitude
   sensor continuously (`hardware.sensor`). Every command (logged before it is handed to the port, so the log
   holds every command that may have reached the bus), every sample, every status reply and
   every event is logged as it happens (commands.csv by the source, servo.csv and imu.csv by
   the body, events.jsonl).
3. Safety, checked on every tick: a servo is silent when it gave no status reply for
   `watchdog_s` (DYNAMIXEL: after each tick's command, a Sync Read of Present Position asks
   the next `budget.heartbeat_share` servos in turn, so each is asked at least every
   `heartbeat_period` s and its error byte is seen within that; every servo is watched, not
   the bus as a whole), or when a write does not complete within `watchdog_s`; the sensor is
   silent when no valid angle frame came for `watchdog_s`. A servo status with an error stops
   the run naming it (for a hardware alert, the servo's Hardware Error Status is read and
   named). Ctrl-C (SIGINT) and SIGTERM stop it at the next tick: the handler only sets a
   flag, so no write or log row is cut in half. A port that fails (an adapter unplugged) is a
   `LinkError` and stops the run like the others; an unexpected exception stops it with code
   `failed` and its traceback in events.jsonl. On a stop, no further target is sent: the
   servos hold the last one, or with `on_stop="torque-off"` torque is switched off
   (DYNAMIXEL, LX-16A). Corrupted and unexpected frames are counted and dropped.
4. The end (`run.report`), whatever the way the run ended: `run.json` (why it ended,
   counters, send-time jitter), the run's `Recording` (kind "hardware": the plan, the joint
   commands sent, the measured attitude, and the joints the servos reported,
   `hardware.log.present_positions`) read by the
   shared metrics (`hexapose.metrics`: the attitude against the plan, the joint tracking), and
   through the one report path (`hexapose.report`, `hexapose.figures`) `report.md`,
   `metrics.json`, `log.npz`, `attitude.png` (the experiment's Figure 6) and `joints.png`;
   events.jsonl ends with the stop event.

Measured attitude at the control instants: the last sample received at or before each
instant (zero-order hold on the receive times; no latency compensation).

`--live` draws the attitude against the plan as the run goes (`run.live_plot`). How the run
reaches the robot (`RunSettings`, the calibration's mapping, the link budget) is
`hardware.settings`, shared with `hexapose drive` on the real robot.
"""

from .preparation import Prepared, choose_rate, prepare
from .streaming import STOP_CODES, run, stream

__all__ = ["Prepared", "prepare", "choose_rate", "stream", "run", "STOP_CODES"]
