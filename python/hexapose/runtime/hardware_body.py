"""The real robot as a body of the one real-time loop (`runtime.bodies.Body`).

`HardwareBody`: the servo bus and the attitude sensor over the serial links, with
`hardware`'s pieces: the calibration and its per-command checks (device limits, joint
speed), the link budget (`hardware.settings`), the protocol's session (`hardware.session`,
`dynamixel2_session`, `lx16a_session`: the startup (ping, present position against the first
targets, torque on), the heartbeat, the replies' errors, the torque-off on stop), the sensor's
reader (`hardware.sensor`), and the watchdogs. A session's stop (`SessionStop`) is the loop's
`Stop` with its code and reason. Its logs (servo.csv,
imu.csv) have times from the loop's origin (`begin`). It measures its attitude (with a
sensor) and, where the servos report load (DYNAMIXEL XL430 at a baud that carries it:
`foot_loads`), the feet's loads, which `unloaded` then judges; not its height or position (a
real robot does not know them).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import HexaposeError
from ..pose import Pose
from ..robot import Robot
from ..hardware.dynamixel2_session import DynamixelSession, models_without_load
from ..hardware.errors import CommandCheckError
from ..hardware.dynamixel2 import VELOCITY_UNIT_RAD_S
from ..hardware.foot_loads import (foot_loads, joint_accelerations, joint_angles, joint_torques, loads_problem,
                                   stale_feet)
from ..hardware.link import LinkError, LinkTimeoutError, SerialLink
from ..hardware.log import CsvLog, EventLog
from ..hardware.lx16a_session import Lx16aSession
from ..hardware.sensor import SensorReader
from ..hardware.session import ServoSession, SessionStop, id_list
from ..hardware.settings import RunSettings, link_for, run_mapping
from .stops import Stop
from .supervisor import Measurement

if TYPE_CHECKING:
    from ..hardware.calibration import CheckedCommands

__all__ = ["HardwareBody"]


class _Logs:
    """The servo and sensor logs the hardware body's session and sensor reader write into."""

    def __init__(self, out: Any, events: EventLog, load_legs: tuple[str, ...] = ()) -> None:
        self.servo = CsvLog(out / "servo.csv", ["t_s", "id", "error", "present_position", "present_load"])
        # the feet's loads estimated from the servos' Present Load (`hardware.foot_loads`), a
        # row a tick, where the bus reports loads (DYNAMIXEL)
        self.loads = (CsvLog(out / "loads.csv", ["t_s", *(f"load_{leg}_N" for leg in load_legs)])
                      if load_legs else None)
        self.imu = CsvLog(out / "imu.csv", ["t_s", "heading_deg", "roll_deg", "pitch_deg",
                                            "sensor_roll_deg", "sensor_pitch_deg", "sensor_yaw_deg"])
        self.events = events

    def close(self) -> None:
        self.servo.close()
        self.imu.close()
        if self.loads is not None:
            self.loads.close()


class HardwareBody:
    """The real robot over its servo and sensor links (module doc). `settings` as for `run`;
    `heading0` rad the heading the sensor's first sample is tared to (with `settings.tare`);
    `live_queue` a queue the sensor's samples are also put on (run's live plot); `planned`
    the commands of a plan checked whole (`run.preparation.prepare`): target k is then sent as its
    `planned.encode(k)`, the check done once for the whole plan (run), instead of each target
    checked as it comes (drive)."""

    name = "hardware"

    def __init__(self, robot: Robot, settings: RunSettings, rate: float, out: Any,
                 heading0: float = 0.0, live_queue: Any = None,
                 planned: "CheckedCommands | None" = None) -> None:
        if robot.spec.servo.goal_profile != "step" and settings.servo != "dynamixel2":
            # the simulation would move to each goal over a period that these servos take at
            # once: refused before any port is opened
            raise HexaposeError(f"the robot file's [servo] goal_profile = \"{robot.spec.servo.goal_profile}\" "
                                f"needs servos hexapose can set to it: a DYNAMIXEL X's time-based profile "
                                f"(--servo dynamixel2), not {settings.servo} (docs/hardware.md, \"The estimate "
                                "in simulated time\"); use \"step\" (the default) here")
        self.robot = robot
        self.settings = settings
        self.rate = rate
        self.out = out
        self.heading0 = heading0
        self.live_queue = live_queue
        self.planned = planned
        self.events: EventLog | None = None
        self.t0 = 0.0
        self.mapping, self.calibration_is_default = run_mapping(robot, settings)
        link = link_for(settings, rate, self.mapping)
        problem = link.problem()
        if problem is not None:
            raise HexaposeError(problem)
        self.link = link
        """the servo link's budget (`budget.Link`): what a tick puts on the bus"""
        self.k_status = link.budget().status_per_tick
        # the heartbeat reads the servos' loads where the link carries them (DYNAMIXEL)
        self.read_loads = settings.servo == "dynamixel2" and link.loads
        self.loads_problem = loads_problem(settings.servo, settings.baud_rate, self.read_loads,
                                           replace(link, loads=True).problem())
        """why the feet's loads are not read (None: they are; the models are checked at `start`)"""
        self.wants_loads = False
        """drive --loads: the startup refuses servos whose model reports no load"""
        self.servo_link: SerialLink | None = None
        self.imu_link: SerialLink | None = None
        self.bus: Any = None
        self.reader: Any = None
        self.logs: _Logs | None = None
        self._q_last: np.ndarray | None = None
        self._replies_logged = 0

    def start(self, q0: np.ndarray, events: EventLog, t0: float) -> None:
        """Open the ports (exclusively), ping and check the servos against `q0`, torque on;
        the sensor's reader is made but reads from `begin`. `t0`: the provisional origin of the
        logs' times."""
        s = self.settings
        self.events = events
        self.t0 = t0
        self.logs = _Logs(self.out, events, self.robot.leg_names if self.read_loads else ())
        try:
            self.servo_link = SerialLink(s.servo_port, s.baud_rate, write_timeout=s.watchdog_s, name="servo")
            if s.imu_port is not None:
                self.imu_link = SerialLink(s.imu_port, s.imu_baud, write_timeout=s.watchdog_s, name="sensor")
        except LinkError as exc:
            raise Stop("servo_link_error" if self.servo_link is None else "sensor_link_error",
                       str(exc)) from None
        self.bus = _session(s.servo, self.servo_link, self.mapping, self.logs, t0)
        if isinstance(self.bus, DynamixelSession):
            self.bus.read_loads = self.read_loads
            self.bus.needs_loads = self.wants_loads
            if self.robot.spec.servo.goal_profile == "linear":
                # each goal over one control period (whole ms, the register's unit)
                self.bus.goal_profile_ms = max(1, int(round(1e3 / self.rate)))
        if self.imu_link is not None:
            try:
                self.imu_link.reset_input()
            except LinkError as exc:
                raise Stop("sensor_link_error", f"sensor link error: {exc}") from None
            self.reader = SensorReader(self.imu_link, self.logs, t0, self.heading0, s.tare,
                                             self.live_queue)
        try:
            self.servo_link.reset_input()
            self.bus.startup(q0, math.radians(s.start_tolerance_deg), max(s.watchdog_s, 0.05))
        except LinkError as exc:
            raise _link_stop(exc) from None
        except SessionStop as exc:
            raise Stop(exc.code, exc.reason) from None
        self._q_last = np.asarray(q0, dtype=np.float64)
        missing = models_without_load(self.bus.model_numbers) if self.read_loads else None
        if missing is not None:  # their 126 is no load: the feet's loads are not measured
            self.read_loads, self.loads_problem = False, missing
            events.write({"event": "loads_not_measured", "reason": missing})

    def begin(self, t0: float) -> None:
        """The loop's clock starts, its origin `t0`: the logs' times from it, the sensor read,
        every servo's watchdog restarted."""
        assert self.bus is not None and self.events is not None
        self.events.write({"event": "clock", "t0_shift_s": t0 - self.t0,
                           "note": "times logged before this event are from a provisional "
                                   "origin; subtract t0_shift_s to put them on the run's clock"})
        self.t0 = t0
        self.bus.t0 = t0
        if self.reader is not None:
            self.reader.t0 = t0
            self.reader.start()
        self.bus.restart_watch()

    def send(self, q: np.ndarray, k: int) -> None:
        # the run's checks, per command: finite, within the servos' limits, no joint faster
        # than the calibration's maximum from the last target; a plan's were done whole
        if self.planned is not None:
            packet = self.planned.encode(k)
        else:
            try:
                packet = self.mapping.check_commands(q[None], self.rate, q_start=self._q_last).encode(0)
            except CommandCheckError as exc:
                raise Stop("failed", f"command {k} refused: {exc}") from None
        try:
            self.servo_link.write(packet)  # type: ignore[union-attr]
        except LinkError as exc:
            if self.events is not None:
                self.events.write({"event": "write_failed", "step": k,
                                   "t_s": time.perf_counter() - self.t0, "error": str(exc),
                                   "note": "this command may have reached the bus in part or whole"})
            raise _link_stop(exc) from None
        self._q_last = q

    def advance(self, now: float) -> None:
        """The replies to the last tick's requests, then this tick's requests (the heartbeat);
        the watchdogs: every servo's status, the sensor's samples."""
        wd = self.settings.watchdog_s
        bus = self.bus
        try:
            bus.poll()
            if self.k_status:
                bus.heartbeat(self.k_status)
        except LinkError as exc:
            raise _link_stop(exc) from None
        except SessionStop as exc:
            raise Stop(exc.code, exc.reason) from None
        t = time.perf_counter()
        self._log_loads(t)
        silent = bus.silent(t, wd)
        if silent:
            worst = max(t - bus.last_reply[i] for i in silent)
            newest = min(t - r for r in bus.last_reply.values())
            if newest > wd / 2:  # every servo is asked within a heartbeat << watchdog / 2
                raise Stop("servo_silent",
                           f"watchdog: servo link silent (no status from any servo for "
                           f"{newest * 1e3:.0f} ms; dynamixel ids {id_list(silent)} for "
                           f"more than {wd * 1e3:.0f} ms)")
            late = (sorted(set(bus.unanswered(t, 2.0 / self.rate)) - set(silent))
                    if hasattr(bus, "unanswered") else [])
            raise Stop("servo_silent",
                       f"watchdog: {len(silent)} of {len(bus.ids)} servos silent: dynamixel "
                       f"id{'s' if len(silent) > 1 else ''} {id_list(silent)} gave no status "
                       f"for up to {worst * 1e3:.0f} ms > {wd * 1e3:.0f} ms while the others "
                       "answer" + (f"; id{'s' if len(late) > 1 else ''} {id_list(late)} "
                                   "did not answer their last request either" if late else ""))
        r = self.reader
        if r is not None:
            if r.error is not None:
                raise Stop("sensor_link_error", f"sensor link error: {r.error}")
            if t - r.last_sample > wd:
                hint = r.what_came()
                raise Stop("sensor_silent", f"watchdog: sensor silent (no attitude sample for "
                                            f"{(t - r.last_sample) * 1e3:.0f} ms > {wd * 1e3:.0f} ms"
                                            + (f"; {hint}" if hint else "") + ")")

    def foot_loads(self) -> np.ndarray | None:
        """(n_legs,) N: each foot's load estimated from the servos' latest Present Load and
        Position and the sensor's attitude (level without a sensor), with goals that glide the
        rotors' share taken off with each joint's acceleration between its last two Present
        Velocity readings (`foot_loads.foot_loads`; docs/hardware.md, "The estimate in
        simulated time"), `hardware.foot_loads`;
        NaN for a foot whose servos were not heard from yet or not within the watchdog (a load
        that old is no load: the supervisor counts it unloaded, the controller holds the foot's
        last and does not press or rise it on that, and the watchdog stops the run); None on a bus that reports no load. For drive
        --loads (the controller's per-foot load input) and the supervisor's `unloaded`."""
        bus = self.bus
        if not self.read_loads or not isinstance(bus, DynamixelSession):
            return None
        q = joint_angles(bus.present_ticks, self.mapping)
        tau = joint_torques(bus.present_load, self.mapping, self.robot.spec.servo.max_torque)
        # each joint's acceleration between its servo's last two replies, for the rotors' share
        # of its torque where the goals glide (`foot_loads`; NaN until a servo answered twice:
        # its foot's load unknown until then)
        unit = self.mapping.direction * VELOCITY_UNIT_RAD_S
        qdd = joint_accelerations(bus.present_velocity * unit, bus.velocity_time,
                                  bus.velocity_before * unit, bus.velocity_time_before)
        R_WB = self.attitude()
        loads = np.array(foot_loads(self.robot, np.eye(3) if R_WB is None else R_WB, q, tau, qdd), dtype=np.float64)
        loads[stale_feet(self.mapping.addresses, bus.last_reply, time.perf_counter(),
                         self.settings.watchdog_s)] = np.nan
        return loads

    def _log_loads(self, t: float) -> None:
        """A row of loads.csv when a reply with a load came since the last (at most one a tick)."""
        if self.logs is None or self.logs.loads is None or self.bus.present_replies == self._replies_logged:
            return
        self._replies_logged = self.bus.present_replies
        loads = self.foot_loads()
        if loads is not None:
            self.logs.loads.row([t - self.t0, *(float(x) for x in loads)])

    def attitude(self) -> np.ndarray | None:
        r = self.reader
        if r is None or not r.euler:
            return None
        return Pose.from_euler(np.zeros(3), r.euler[-1], "paper").rotation

    def measure(self) -> Measurement:
        """The sensor's last attitude, and the feet's loads where read and asked for (`drive
        --loads`): the static estimate while walking is too rough to stop a robot on unasked
        (-40 to +28 N a foot on the virtual robot, where MuJoCo's are 0-13 N), so without
        --loads it is logged (loads.csv) and not judged (`unmeasured`)."""
        return Measurement(attitude=self.attitude(), loads=self.foot_loads() if self.wants_loads else None)

    @property
    def unmeasured(self) -> dict[str, str]:
        out = {"height": "a real robot does not measure its height above the ground",
               "position": "a real robot does not measure where it is (stuck judges the controller's own "
                           "progress)",
               **({} if self.read_loads and self.wants_loads else
                  {"loads": f"the feet's loads are not measured: {self.loads_problem}" if not self.read_loads
                   else "the feet's loads are estimated (loads.csv) but judged only with --loads"})}
        if self.settings.imu_port is None:
            out["attitude"] = "no attitude sensor (--imu-port)"
        return out

    def stop(self, code: str) -> str:
        if code == "completed" or self.bus is None:
            return "none"
        if self.settings.on_stop == "torque-off":
            try:
                self.bus.torque_off()
                return "torque off"
            except Exception as exc:  # noqa: BLE001 - say it, hold
                return f"torque off failed ({exc}); no further targets sent"
        return "hold (no further targets sent)"

    def close(self) -> None:
        if self.reader is not None:
            self.reader.stop()
        for link in (self.servo_link, self.imu_link):
            if link is not None:
                link.close()
        if self.logs is not None:
            self.logs.close()

    def summary(self) -> dict[str, Any]:
        s = self.settings
        tick = self.link.budget()
        return {"body": "hardware", "servo": {"protocol": s.servo, "port": s.servo_port, "baud": s.baud_rate,
                                              "calibration_is_default": self.calibration_is_default,
                                              "link_load": tick.load, "status_requests_per_tick": tick.status_per_tick,
                                              "heartbeat_s": self.link.heartbeat,
                                              "return_delay_us": self.link.return_delay_s * 1e6},
                "sensor": {"port": s.imu_port, "baud": s.imu_baud} if s.imu_port else None,
                "counters": {"servo": dict(self.bus.counters) if self.bus is not None else {},
                             "sensor": self.reader.counters() if self.reader is not None else {}}}


def _session(protocol: str, *args: Any) -> ServoSession:
    """The servo protocol's session: DYNAMIXEL 2.0 and LX-16A their own, the others the base
    (no replies)."""
    if protocol == "dynamixel2":
        return DynamixelSession(*args)
    if protocol == "lx16a":
        return Lx16aSession(*args)
    return ServoSession(*args)


def _link_stop(exc: LinkError) -> Stop:
    if isinstance(exc, LinkTimeoutError):
        return Stop("servo_silent", f"watchdog: servo link silent ({exc})")
    return Stop("servo_link_error", f"servo link error: {exc}")
