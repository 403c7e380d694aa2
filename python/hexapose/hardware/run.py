"""The streaming run: a scenario played on a real (or virtual) robot over serial ports.

1. `prepare`: plan the scenario, solve the whole joint trajectory with one correction and
   check all of it (`JointMapping.check_commands`: finite, within every servo's limits, no
   joint faster than the calibration's max speed; the solver itself refuses unreachable
   poses, joint limits and invalid contacts), and check that the servo link can carry each
   tick (`budget`: the command and the status traffic within 80 % of the tick). Nothing is
   opened before this passes. `choose_rate` is the default control rate: the scenario's, or
   when the link cannot carry that, the fastest of `budget.RATES` that it can.
2. `stream`: the plan played on the drive's real-time loop (`drive.loop.run_loop`, the one
   loop of `hexapose drive` too), a `drive.sources.TrajectorySource` sent to a
   `drive.bodies.HardwareBody`. The body opens the ports; on a DYNAMIXEL bus it pings every
   servo (naming any id that does not answer, and saying when what came back was not
   DYNAMIXEL 2.0), reads its present position (refusing to start when the robot is more than
   `start_tolerance_deg` from the plan's first pose) and enables torque. Then the loop ticks
   at the control rate on absolute deadlines t0 + t_k (the k-th planned time; sleep errors
   never accumulate): `settle` s of ticks with no command (the sensor reference is taken),
   the N commands of the plan (one `CheckedCommands.encode(k)` each, the only path from
   angles to bytes), then `hold` s of ticks. A reader thread parses the attitude
   sensor continuously. Every command (logged before it is handed to the port, so the log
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
4. The end, whatever the way the run ended: `run.json` (why it ended, counters, send-time
   jitter), the run's `Recording` (kind "hardware": the plan, the joint commands sent, the
   measured attitude, and the joints the servos reported, `present_positions`) read by the
   shared metrics (`hexapose.metrics`: the attitude against the plan, the joint tracking), and
   through the one report path (`hexapose.report`, `hexapose.figures`) `report.md`,
   `metrics.json`, `log.npz`, `attitude.png` (the experiment's Figure 6) and `joints.png`;
   events.jsonl ends with the stop event.

Measured attitude at the control instants: the last sample received at or before each
instant (zero-order hold on the receive times; no latency compensation).
"""

from __future__ import annotations

import math
import os
import pathlib
import sys
import threading
import time
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

from .. import checks, limits
from ..errors import HexaposeError
from ..outputs import write_text
from ..pose import Pose
from ..recording import Recording
from ..robot import Robot
from ..scenario import Scenario
from ..trajectory import Trajectory
from . import CommandCheckError, budget, dynamixel2, lx16a, witmotion
from .calibration import CheckedCommands, JointMapping
from .link import LinkError, LinkTimeoutError, SerialLink
from .log import EventLog
from .virtual import ADDR_HARDWARE_ERROR_STATUS, HARDWARE_ERROR_BITS, default_calibration, mapping_for
# the one real-time loop and its stops (drive/loop.py), and the planned trajectory as its source
from ..drive.loop import RunResult, Stop as _Stop, StopSignals as _StopSignals, jitter as _jitter, run_loop
from ..drive.sources import TrajectorySource

if TYPE_CHECKING:
    from ..walk import WalkPlan

__all__ = ["RunSettings", "Prepared", "RunResult", "prepare", "stream", "run", "choose_rate",
           "DEFAULT_BAUD", "FACTORY_BAUD", "ON_STOP", "TORQUE_OFF_PROTOCOLS", "STOP_CODES"]

DEFAULT_BAUD = {"dynamixel2": 1000000, "ssc32": 9600, "maestro": 9600, "lx16a": 115200}
"""The baud rate a run assumes without --baud. DYNAMIXEL: 1 Mbaud, the rate a bus of many
servos is set to (and the virtual robot's), because the XL430's factory 57600 baud carries
18 servos' commands and status replies at 10 Hz at most; the others: their factory rates
(SSC-32U 9600, Maestro serial mode 9600 (its USB Command Port ignores it), LX-16A 115200)."""
FACTORY_BAUD = {"dynamixel2": 57600, "ssc32": 9600, "maestro": 9600, "lx16a": 115200}
DEFAULT_IMU_BAUD = 9600
"""The WT901's factory baud rate."""
ON_STOP = ("hold", "torque-off")
TORQUE_OFF_PROTOCOLS = ("dynamixel2", "lx16a")
STOP_CODES = ("completed", "servo_silent", "sensor_silent", "servo_error", "interrupted",
              "servo_link_error", "sensor_link_error", "servo_missing", "not_at_start", "failed",
              "fell")
"""Every way a run ends; `fell` is the supervisor's (the plan's attitude against the sensor's;
its other rules need what a planned run does not command or a real robot does not measure)."""
RUN_FILES = ("run.json", "report.md", "metrics.json", "log.npz", "attitude.png", "joints.png", "commands.csv",
             "imu.csv", "servo.csv", "events.jsonl", "plan.csv", "robot.toml", "scenario.toml", "log.mcap")


@dataclass(frozen=True)
class RunSettings:
    """How to run; times in s."""

    servo: str
    """Servo protocol: dynamixel2 | ssc32 | maestro | lx16a (must match the calibration)."""
    servo_port: str
    imu_port: str | None = None
    imu: str = "witmotion"
    baud: int | None = None
    """Servo link baud rate; None: `DEFAULT_BAUD` of the protocol."""
    imu_baud: int = DEFAULT_IMU_BAUD
    correction: str = "rolling"
    watchdog_s: float = 0.2
    heartbeat_s: float | None = None
    """DYNAMIXEL: each servo is asked for a status at least this often (s); None:
    min(0.05, watchdog_s / 4)."""
    on_stop: str = "hold"
    start_tolerance_deg: float = 5.0
    tare: bool = True
    """Make the sensor's first heading the plan's start heading (its yaw zero is its own)."""
    default_calibration: bool = False
    """Use `virtual.default_calibration` when the robot file has no [calibration]."""
    live: bool = False

    def __post_init__(self) -> None:
        if self.servo not in DEFAULT_BAUD:
            raise HexaposeError(f"unknown servo protocol {self.servo!r}; expected one of "
                                f"{', '.join(DEFAULT_BAUD)}")
        if self.imu != "witmotion":
            raise HexaposeError(f"unknown attitude sensor {self.imu!r}; expected witmotion")
        if self.on_stop not in ON_STOP:
            raise HexaposeError(f"unknown --on-stop {self.on_stop!r}; expected hold or torque-off")
        if self.on_stop == "torque-off" and self.servo not in TORQUE_OFF_PROTOCOLS:
            raise HexaposeError(f"--on-stop torque-off: {self.servo} has no torque-off command; "
                                f"use hold (or a bus of {', '.join(TORQUE_OFF_PROTOCOLS)})")
        # a watchdog or a tolerance out of range switches the check off (`hexapose.limits`)
        watchdog_ms = checks.number("watchdog (--watchdog-ms)", self.watchdog_s, "s") * 1e3
        checks.in_range("watchdog (--watchdog-ms)", watchdog_ms, *limits.WATCHDOG_MS_RANGE, "ms",
                        "WATCHDOG_MS_RANGE")
        checks.in_range("start tolerance (--start-tolerance-deg)", self.start_tolerance_deg,
                        *limits.START_TOLERANCE_DEG_RANGE, "deg", "START_TOLERANCE_DEG_RANGE")
        for name in ("tare", "default_calibration", "live"):
            checks.flag(name, getattr(self, name))
        if self.imu_port is not None and os.path.realpath(self.imu_port) == os.path.realpath(
                self.servo_port):
            raise HexaposeError(f"--servo-port and --imu-port are the same port "
                                f"({self.servo_port}): the servo bus and the sensor need one each")
        if self.heartbeat_s is not None and not (
                math.isfinite(self.heartbeat_s) and 0 < self.heartbeat_s <= self.watchdog_s / 2):
            raise HexaposeError(f"heartbeat must be in (0, watchdog / 2 = {self.watchdog_s / 2:g}] s, "
                                f"got {self.heartbeat_s!r}")

    @property
    def baud_rate(self) -> int:
        return self.baud if self.baud is not None else DEFAULT_BAUD[self.servo]


    @property
    def heartbeat_period(self) -> float:
        return self.heartbeat_s if self.heartbeat_s is not None else budget.heartbeat_for(self.watchdog_s)


@dataclass(frozen=True, eq=False)
class Prepared:
    """A checked plan, ready to stream."""

    robot: Robot
    scenario: Scenario
    trajectory: Trajectory
    q: np.ndarray
    """(N, n_legs, 3) rad."""
    commands: CheckedCommands
    mapping: JointMapping
    calibration_is_default: bool
    calibration_is_example: bool = False
    """The robot file's [calibration] is the documented example bus (`default_calibration`):
    right for the virtual robot, not a measurement of a real one."""


# --- 1. plan, solve, check -------------------------------------------------------------------


def prepare(robot: Robot, scenario: Scenario, settings: RunSettings, walk: "WalkPlan | None" = None) -> Prepared:
    """Plan, solve and check the whole run; raises `HexaposeError` (one line) on any problem.
    Opens nothing. With `walk` (from `hexapose.plan_walk`, at the scenario's control rate) the
    walk is played instead of the scenario's motion; the scenario gives settle and hold."""
    from dataclasses import replace

    from ..scenario import plan_for

    mapping, is_default = _mapping(robot, settings)
    if walk is None:
        _, _, trajectory = plan_for(robot, scenario)
        q = robot.solve_trajectory(trajectory, correction=settings.correction)
    else:
        if abs(walk.rate - scenario.motion.control_rate) > 1e-9:
            raise HexaposeError(f"the walk is planned at {walk.rate:g} Hz but the scenario runs at "
                                f"{scenario.motion.control_rate:g} Hz")
        trajectory = Trajectory(walk.times, walk.positions, walk.rotations, "walk", walk.gait, walk.rate)
        q = robot.solve_walk(walk, settings.correction)
        # the run's report covers the whole walk
        scenario = replace(scenario, motion=replace(scenario.motion, duration=float(walk.times[-1])))
    rate = scenario.motion.control_rate
    try:
        commands = mapping.check_commands(q, rate)
        # check_commands takes every interval as 1 / rate; the plan's last one may be shorter
        if len(trajectory) > 1:
            last_dt = float(trajectory.times[-1] - trajectory.times[-2])
            if last_dt < 1.0 / rate - 1e-12 and mapping.max_speed is not None:
                speed = np.abs(q[-1] - q[-2]) / last_dt
                if np.any(speed > mapping.max_speed * (1 + 1e-12)):
                    leg, j = (int(x) for x in np.argwhere(speed > mapping.max_speed)[0])
                    raise CommandCheckError(
                        f"leg {robot.leg_names[leg]} {('coxa', 'femur', 'tibia')[j]} at "
                        f"t={trajectory.times[-1]:.4f} s (sample {len(trajectory) - 1}): "
                        f"joint speed {math.degrees(speed[leg, j]):.1f} deg/s exceeds the maximum "
                        f"{math.degrees(mapping.max_speed):.1f} deg/s", reason="speed")
    except CommandCheckError as exc:
        if getattr(exc, "reason", None) != "speed" or mapping.max_speed is None:
            raise
        # joint speeds scale as 1 / duration (the motion is a path in normalised time):
        # name the duration, or the slowdown of a walk, that brings the fastest one under
        ratio = float(np.max(np.abs(np.diff(q, axis=0)) / np.diff(trajectory.times)[:, None, None])
                      / mapping.max_speed)
        if walk is None:
            need = math.ceil(scenario.motion.duration * ratio * 1.05 * 10) / 10
            hint = (f"; the fastest joint is {ratio:.2f} x the maximum over the whole motion: "
                    f"make motion.duration {need:g} s or more")
        else:
            hint = (f"; the fastest joint is {ratio:.2f} x the maximum over the whole walk: walk "
                    f"at least {ratio * 1.05:.2f} x slower (--speed, --turn)")
        raise CommandCheckError(str(exc) + hint, **vars(exc)) from None
    problem = _link(settings, rate, mapping).problem()
    if problem is not None:
        raise HexaposeError(problem)
    is_example = (not is_default and robot.spec.calibration is not None
                  and robot.spec.calibration == default_calibration(robot.spec))
    return Prepared(robot=robot, scenario=scenario, trajectory=trajectory, q=q,
                    commands=commands, mapping=mapping, calibration_is_default=is_default,
                    calibration_is_example=is_example)


def _mapping(robot: Robot, settings: RunSettings) -> tuple[JointMapping, bool]:
    try:
        mapping, is_default = mapping_for(robot.spec, settings.default_calibration)
    except CommandCheckError:
        raise HexaposeError(
            f"robot {robot.name!r} has no [calibration] table: add one (docs/hardware.md), or "
            "pass --default-calibration to use the documented XL430 default (virtual robot)"
        ) from None
    if mapping.protocol != settings.servo:
        raise HexaposeError(f"--servo {settings.servo} but robot {robot.name!r} is calibrated for "
                            f"{mapping.protocol}; use --servo {mapping.protocol}")
    return mapping, is_default


def _command_bytes(mapping: JointMapping) -> int:
    """The longest command of the protocol for this robot: every servo at its upper limit
    (the ASCII protocols' commands grow with the digits)."""
    hi = np.full((1, *mapping.addresses.shape), mapping.device_limits_overall[1], dtype=np.int64)
    return len(CheckedCommands(mapping=mapping, device=hi, rate_hz=1.0).encode(0))


def _link(settings: RunSettings, rate: float, mapping: JointMapping) -> budget.Link:
    return budget.Link(protocol=settings.servo, n_servos=mapping.addresses.size,
                       command_bytes=_command_bytes(mapping), rate_hz=rate,
                       baud=settings.baud_rate, watchdog_s=settings.watchdog_s,
                       heartbeat_s=settings.heartbeat_s)


def choose_rate(robot: Robot, scenario: Scenario, settings: RunSettings) -> tuple[float, str | None]:
    """The control rate of a run without --rate: the scenario's, or when the servo link
    cannot carry that (`budget`), the fastest of `budget.RATES` below it that it can, with a
    one-line note saying so. Raises `HexaposeError` naming the calibration problem, or when
    no rate fits (the message names a --baud that does)."""
    mapping, _ = _mapping(robot, settings)
    rate = scenario.motion.control_rate
    link = _link(settings, rate, mapping)
    if link.passes:
        return rate, None
    fit = budget.fitting_rate(link)
    if fit is None:
        raise HexaposeError(link.problem())
    return fit, (f"control rate {fit:g} Hz: the scenario's {rate:g} Hz is more than "
                 f"{settings.servo} at {settings.baud_rate} baud carries for "
                 f"{mapping.addresses.size} servos (--rate to choose, docs/hardware.md)")


# --- servo buses -----------------------------------------------------------------------------


OTHER_CONTROL_TABLES = {350: "XL-320"}
"""DYNAMIXEL models that speak Protocol 2.0 with a control table other than the X series'
(the run's addresses would write other registers): refused at the startup ping."""


class _Bus:
    """A servo protocol's side of the run: what it can ask and what its replies mean."""

    has_replies = False

    def __init__(self, link: SerialLink, mapping: JointMapping, log: Any, t0: float) -> None:
        # log: the run folder's servo.csv and events.jsonl (`log.servo`, `log.events`)
        self.link = link
        self.mapping = mapping
        self.log = log
        self.t0 = t0
        self.ids = [int(i) for i in mapping.addresses.reshape(-1)]
        self.counters: dict[str, int] = {"heartbeats_sent": 0, "status_replies": 0}
        self.last_reply = {i: time.perf_counter() for i in self.ids}
        """servo id -> perf_counter time of its last status reply"""

    def startup(self, q0: np.ndarray, tolerance: float, timeout: float) -> None:
        """Before streaming."""

    def heartbeat(self, k: int) -> None:
        """Ask the next `k` servos for a status (protocols that give one)."""

    def poll(self) -> None:
        """Read what arrived; raise `_Stop` on a servo error."""
        self.link.read_available()

    def restart_watch(self) -> None:
        now = time.perf_counter()
        for i in self.last_reply:
            self.last_reply[i] = now

    def silent(self, now: float, watchdog_s: float) -> list[int]:
        """The servos that gave no status for longer than `watchdog_s` (empty on a bus
        without replies)."""
        if not self.has_replies:
            return []
        return [i for i, t in self.last_reply.items() if now - t > watchdog_s]

    def torque_off(self) -> None:
        raise HexaposeError("no torque-off command")

    def parser_counters(self) -> dict[str, int]:
        return {}


class _Dynamixel(_Bus):
    has_replies = True

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.parser = dynamixel2.StatusParser()
        self._cursor = 0
        self.pending_since: dict[int, float] = {}
        """servo id -> perf_counter time of its oldest status request not answered yet"""

    def _now(self) -> float:
        return time.perf_counter() - self.t0

    def _statuses(self) -> list[dynamixel2.StatusPacket]:
        out = self.parser.feed(self.link.read_available())
        now = time.perf_counter()
        for s in out:
            self.counters["status_replies"] += 1
            if s.servo_id in self.last_reply:
                self.last_reply[s.servo_id] = now
                self.pending_since.pop(s.servo_id, None)
            else:  # a servo on the bus that the calibration does not list
                self.counters["unexpected_ids"] = self.counters.get("unexpected_ids", 0) + 1
            position = s.u32() if len(s.params) >= 4 else ""
            self.log.servo.row([now - self.t0, s.servo_id, s.error, position])
        return out

    def _what_came_back(self) -> str:
        """What the bus answered so far, for a message about a servo that did not."""
        p = self.parser
        if self.link.bytes_read == 0:
            return ("nothing came back at all: check the servos' power and wiring, the port, "
                    "and --baud (the servos' own baud rate)")
        if p.packets == 0 or p.packets == p.skipped:
            return (f"{self.link.bytes_read} bytes came back but no DYNAMIXEL 2.0 status packet "
                    f"({p.crc_errors} CRC errors, {p.discarded_bytes} bytes discarded): is it "
                    "a DYNAMIXEL Protocol 2.0 bus (--servo), at --baud?")
        return ""

    def _request(self, packet: bytes, servo_id: int, timeout: float) -> dynamixel2.StatusPacket:
        self.link.write(packet)
        end = time.perf_counter() + timeout
        while True:
            for s in self._statuses():
                if s.servo_id == servo_id:
                    return s
            if time.perf_counter() > end:
                hint = self._what_came_back()
                raise _Stop("servo_silent", f"watchdog: servo link silent (no reply from "
                                            f"dynamixel id {servo_id} within {timeout * 1e3:.0f} ms"
                                            + (f"; {hint}" if hint else "") + ")")
            time.sleep(0.0005)

    def _find_servos(self, timeout: float) -> None:
        """Broadcast Ping: every listed servo must answer; name the ones that do not."""
        self.link.write(dynamixel2.ping(dynamixel2.BROADCAST_ID))
        answered: set[int] = set()
        models: dict[int, int] = {}
        want = set(self.ids)
        # servos answer a broadcast ping one after another, each after its return delay
        end = time.perf_counter() + timeout + len(self.ids) * budget.STATUS_DELAY_S
        while not want <= answered and time.perf_counter() < end:
            for s in self._statuses():
                answered.add(s.servo_id)
                if len(s.params) >= 2:
                    models[s.servo_id] = int.from_bytes(s.params[:2], "little")
                if s.error and s.servo_id in want:
                    self._raise_error(s)
            time.sleep(0.0005)
        missing = sorted(want - answered)
        self.log.events.write({"event": "ping", "t_s": self._now(), "answered": sorted(answered),
                               "missing": missing, "model_numbers": models})
        other_table = sorted(i for i in want & answered if models.get(i) in OTHER_CONTROL_TABLES)
        if other_table:
            i = other_table[0]
            raise _Stop("servo_error",
                        f"dynamixel id{'s' if len(other_table) > 1 else ''} {_id_list(other_table)}: "
                        f"model {models[i]} ({OTHER_CONTROL_TABLES[models[i]]}) has another "
                        "control table than the X series hexapose drives (Goal Position 116, "
                        "Present Position 132); use X-series servos (XL430, XM430, XC430, ...)")
        if not missing:
            return
        hint = self._what_came_back()
        if hint:
            raise _Stop("servo_silent", f"no servo answered a ping within {timeout * 1e3:.0f} ms: "
                                        f"{hint}")
        where = {int(i): (self.mapping.leg_names[leg], ("coxa", "femur", "tibia")[j])
                 for (leg, j), i in np.ndenumerate(self.mapping.addresses)}
        named = ", ".join(f"{i} (leg {where[i][0]} {where[i][1]})" for i in missing[:6])
        more = f" and {len(missing) - 6} more" if len(missing) > 6 else ""
        others = sorted(answered - want)
        raise _Stop("servo_missing",
                    f"dynamixel id{'s' if len(missing) > 1 else ''} {named}{more} did not answer "
                    f"a ping ({len(answered & want)} of {len(want)} listed servos did"
                    + (f"; ids not in the calibration answered: {others}" if others else "")
                    + "): check the id set on each servo and calibration.legs.<leg>.ids")

    def _raise_error(self, s: dynamixel2.StatusPacket) -> None:
        parts = []
        if s.error_number:
            parts.append(s.error_name)
        if s.alert:
            hw = None
            try:
                reply = self._request(dynamixel2.read(s.servo_id, ADDR_HARDWARE_ERROR_STATUS, 1),
                                      s.servo_id, 0.05)
                hw = reply.params[0] if reply.params else None
            except (_Stop, LinkError):
                pass
            names = ([n for bit, n in HARDWARE_ERROR_BITS.items() if hw & bit] if hw else [])
            parts.append("hardware alert" + (f": {', '.join(names)}" if names else "")
                         + (f" (hardware error status 0x{hw:02X})" if hw is not None else ""))
        raise _Stop("servo_error", f"servo error: dynamixel id {s.servo_id}: {'; '.join(parts)} "
                                   f"(error byte 0x{s.error:02X})")

    def startup(self, q0: np.ndarray, tolerance: float, timeout: float) -> None:
        self._find_servos(timeout)
        ticks = np.zeros(self.mapping.addresses.shape, dtype=np.int64)
        for (leg, j), i in np.ndenumerate(self.mapping.addresses):
            s = self._request(dynamixel2.read(int(i), dynamixel2.ADDR_PRESENT_POSITION, 4),
                              int(i), timeout)
            if s.error:
                self._raise_error(s)
            ticks[leg, j] = s.u32()
        q_now = self.mapping.from_device(ticks)
        self.log.events.write({"event": "present_position", "t_s": self._now(),
                               "q_deg": np.degrees(q_now).round(3).tolist()})
        off = np.abs(q_now - q0)
        if np.max(off) > tolerance:
            leg, j = (int(x) for x in np.unravel_index(np.argmax(off), off.shape))
            raise _Stop("not_at_start",
                        f"refused: the robot is not at the plan's start pose: leg "
                        f"{self.mapping.leg_names[leg]} {('coxa', 'femur', 'tibia')[j]} is at "
                        f"{math.degrees(q_now[leg, j]):.1f} deg, the plan starts at "
                        f"{math.degrees(q0[leg, j]):.1f} deg (tolerance "
                        f"{math.degrees(tolerance):.1f} deg); move it there first")
        for i in self.ids:
            s = self._request(dynamixel2.torque_enable(i, True), i, timeout)
            if s.error:
                self._raise_error(s)
        self.restart_watch()

    def heartbeat_packet(self, ids: list[int]) -> bytes:
        """Sync Read (0x82) of Present Position from `ids`: one reply per servo, in the
        order of the ids, each carrying that servo's error byte."""
        params = (dynamixel2.ADDR_PRESENT_POSITION.to_bytes(2, "little")
                  + (4).to_bytes(2, "little") + bytes(ids))
        return dynamixel2.instruction_packet(dynamixel2.BROADCAST_ID, dynamixel2.SYNC_READ, params)

    def heartbeat(self, k: int) -> None:
        """Ask the next `k` servos in turn (the run's `budget.heartbeat_share`)."""
        start = self._cursor
        ids = [self.ids[(start + m) % len(self.ids)] for m in range(k)]
        self._cursor = (start + k) % len(self.ids)
        self.link.write(self.heartbeat_packet(ids))
        now = time.perf_counter()
        for i in ids:
            self.pending_since.setdefault(i, now)
        self.counters["heartbeats_sent"] += 1

    def unanswered(self, now: float, grace_s: float) -> list[int]:
        """Servos with a status request older than `grace_s` still unanswered."""
        return [i for i, t in self.pending_since.items() if now - t > grace_s]

    def poll(self) -> None:
        for s in self._statuses():
            if s.error:
                self._raise_error(s)

    def torque_off(self) -> None:
        self.link.write(dynamixel2.sync_torque_enable(self.ids, False))

    def parser_counters(self) -> dict[str, int]:
        p = self.parser
        return {"packets": p.packets, "crc_errors": p.crc_errors, "frame_errors": p.frame_errors,
                "discarded_bytes": p.discarded_bytes, "skipped_instruction_packets": p.skipped}


class _Lx16a(_Bus):
    def torque_off(self) -> None:
        self.link.write(b"".join(lx16a.load_or_unload(i, False) for i in self.ids))


def _bus(protocol: str, *args: Any) -> _Bus:
    if protocol == "dynamixel2":
        return _Dynamixel(*args)
    if protocol == "lx16a":
        return _Lx16a(*args)
    return _Bus(*args)


# --- the attitude sensor ---------------------------------------------------------------------


class _SensorReader:
    """Reads and parses the sensor in a thread; logs every sample as it arrives."""

    def __init__(self, link: SerialLink, log: Any, t0: float, heading0: float,
                 tare: bool, live_queue: Any = None) -> None:
        self.link = link
        self.log = log
        self.t0 = t0
        self.heading0 = heading0
        self.tare = tare
        self.parser = witmotion.FrameParser()
        self.converter = witmotion.AttitudeConverter()
        self.times: list[float] = []
        self.euler: list[np.ndarray] = []
        self.last_sample = time.perf_counter()
        self.error: str | None = None
        self._tared = not tare
        self._offset = Pose.from_euler(np.zeros(3), [heading0, 0.0, 0.0], "ypr").rotation
        self._live = live_queue
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="sensor-reader", daemon=True)

    def start(self) -> None:
        self.last_sample = time.perf_counter()
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(2.0)

    def _loop(self) -> None:
        try:
            self._read_loop()
        except Exception as exc:  # noqa: BLE001 - reported through `error`, the run stops on it
            self.error = f"software error in the sensor reader: {type(exc).__name__}: {exc}"

    def _read_loop(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.link.read(0.01)
            except LinkError as exc:
                self.error = str(exc)
                return
            if not data:
                continue
            now = time.perf_counter()
            for sample in self.parser.feed(data):
                if not self._tared:
                    self.converter.tare(sample)
                    self._tared = True
                R_WB = self._offset @ self.converter.R_WB(sample)
                euler = Pose(np.zeros(3), R_WB).euler("paper")
                t = now - self.t0
                self.times.append(t)
                self.euler.append(euler)
                self.last_sample = now
                d = np.degrees(euler)
                self.log.imu.row([t, float(d[0]), float(d[1]), float(d[2]),
                                  math.degrees(sample.roll), math.degrees(sample.pitch),
                                  math.degrees(sample.yaw)])
                if self._live is not None:
                    try:
                        self._live.put_nowait((t, d.tolist()))
                    except Exception:  # noqa: BLE001 - a full queue drops a plot point
                        pass

    def what_came(self) -> str:
        """When no sample ever came: what the port gave instead, for the silent message."""
        if self.times:
            return ""
        p = self.parser
        if self.link.bytes_read == 0:
            return ("nothing came from the sensor at all: check --imu-port, its power, and "
                    "--imu-baud (the sensor's own baud rate)")
        if p.frames == 0 or p.frames == sum(p.other_frames.values()):
            return (f"{self.link.bytes_read} bytes came but no WitMotion angle frame "
                    f"({p.checksum_errors} checksum errors, {p.discarded_bytes} bytes discarded): "
                    "is --imu-port the sensor (not the servo bus), at --imu-baud?")
        return ""

    def counters(self) -> dict[str, Any]:
        p = self.parser
        return {"frames": p.frames, "angle_samples": len(self.times),
                "checksum_errors": p.checksum_errors, "discarded_bytes": p.discarded_bytes,
                "other_frames": {f"0x{k:02X}": v for k, v in sorted(p.other_frames.items())}}


# --- the live plot ---------------------------------------------------------------------------


def _display_available() -> bool:
    if sys.platform.startswith("linux") or "bsd" in sys.platform:
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def _live_main(queue: Any, t_plan: list[float], plan_deg: list[list[float]]) -> None:
    """The live window (a child process, so drawing never delays a command)."""
    import matplotlib.pyplot as plt

    plt.ion()
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    plan = np.asarray(plan_deg)
    lines = []
    for j, name in enumerate(("heading", "roll", "pitch")):
        axes[j].plot(t_plan, plan[:, j], "k--", label="plan")
        (line,) = axes[j].plot([], [], color="tab:green", label="measured")
        lines.append(line)
        axes[j].set_ylabel(f"{name} (deg)")
        axes[j].grid(alpha=0.3)
    axes[0].legend(loc="upper left")
    axes[-1].set_xlabel("time from the start of the motion (s)")
    fig.suptitle("hexapose run: attitude vs plan (live)")
    ts: list[float] = []
    vs: list[list[float]] = []
    done = False
    while not done and plt.fignum_exists(fig.number):
        while True:
            try:
                item = queue.get_nowait()
            except Exception:  # noqa: BLE001 - empty
                break
            if item is None:
                done = True
                break
            ts.append(item[0])
            vs.append(item[1])
        if vs:
            v = np.asarray(vs)
            for j, line in enumerate(lines):
                line.set_data(ts, v[:, j])
                axes[j].relim()
                axes[j].autoscale_view()
        plt.pause(0.1)
    if plt.fignum_exists(fig.number):
        plt.ioff()
        plt.show()


class _LivePlot:
    def __init__(self, trajectory: Trajectory) -> None:
        import multiprocessing

        ctx = multiprocessing.get_context("spawn")
        self.queue = ctx.Queue(maxsize=10000)
        self.process = ctx.Process(target=_live_main, daemon=True, args=(
            self.queue, trajectory.times.tolist(), trajectory.euler("paper", degrees=True).tolist()))
        self.process.start()

    def close(self) -> None:
        try:
            self.queue.put_nowait(None)
        except Exception:  # noqa: BLE001
            pass


# --- 2. stream -------------------------------------------------------------------------------


def _link_stop(exc: LinkError) -> _Stop:
    if isinstance(exc, LinkTimeoutError):
        return _Stop("servo_silent", f"watchdog: servo link silent ({exc})")
    return _Stop("servo_link_error", f"servo link error: {exc}")


def stream(prepared: Prepared, settings: RunSettings, out: pathlib.Path,
           on_step: Callable[[int], None] | None = None,
           echo: Callable[[str], None] | None = None, supervise: bool = True) -> RunResult:
    """Open the ports and play `prepared`; writes the run folder `out`. `on_step(k)` is
    called after command k is sent (tests use it to interrupt). `echo` prints progress
    lines (the CLI passes print). `supervise`: the loop's supervisor (`fell` against the
    plan's attitude; False: `--no-supervisor`, with a warning)."""
    with _StopSignals() as signals:
        return _stream(prepared, settings, out, on_step, echo, signals, supervise)


def _stream(prepared: Prepared, settings: RunSettings, out: pathlib.Path,
            on_step: Callable[[int], None] | None, echo: Callable[[str], None] | None,
            signals: _StopSignals, supervise: bool = True) -> RunResult:
    """The plan played on the drive's loop: a `TrajectorySource` (settle, the plan's samples,
    hold) sent to a `HardwareBody` (the ports, the startup, the watchdogs), then the end."""
    from ..drive.bodies import HardwareBody  # (drive.bodies imports this module)

    say = echo if echo is not None else (lambda _msg: None)
    robot, scenario, traj = prepared.robot, prepared.scenario, prepared.trajectory
    motion = scenario.motion
    rate = motion.control_rate
    n_settle = int(round(motion.settle * rate))
    n_hold = int(round(motion.hold * rate))
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "robot.toml", robot.spec.text)
    write_text(out / "scenario.toml", scenario.text)
    plan_euler = traj.euler("paper")
    _write_plan(out / "plan.csv", robot, traj, plan_euler, prepared.q)
    events = EventLog(out / "events.jsonl")
    source = TrajectorySource(traj.times, prepared.q, prepared.commands.device, rate, n_settle, n_hold,
                              out, robot.joint_names, on_step, rotations=traj.rotations)
    tick = _link(settings, rate, prepared.mapping).budget()
    events.write({"event": "start", "settings": asdict(settings),
                  "calibration_is_default": prepared.calibration_is_default,
                  "calibration_is_example": prepared.calibration_is_example,
                  "commands_planned": len(traj), "rate_Hz": rate,
                  "link_load": tick.load, "status_requests_per_tick": tick.status_per_tick})
    live: _LivePlot | None = None
    if settings.live:
        if _display_available():
            live = _LivePlot(traj)
            say("live plot: opened")
        else:
            say("live plot skipped: no display (DISPLAY is not set)")
            events.write({"event": "live_plot_skipped", "why": "no display"})
    body = HardwareBody(robot, settings, rate, out, heading0=float(plan_euler[0, 0]),
                        live_queue=live.queue if live is not None else None,
                        planned=prepared.commands)
    from ..drive.loop import make_supervisor, supervisor_summary

    supervisor = make_supervisor(supervise, None, robot, body, source, say)
    events.write({"event": "supervisor_settings", "supervisor": supervisor_summary(supervisor)})
    try:
        # no overrun stop: the plan was checked whole, a late command is still the plan's
        end = run_loop(source, body, events, signals, overrun_s=None, say=say, supervisor=supervisor)
    finally:
        if live is not None:
            live.close()
        events.close()
    result = _finish(prepared, settings, out, events, end.stop, end.action, end.t_end - end.t0,
                     end.n_sent, source.sent_error, body.reader, body.bus, n_hold,
                     supervisor_summary(supervisor))
    if end.pending is not None:
        raise end.pending
    return result



def _id_list(ids: list[int]) -> str:
    """1, 2, 3, 5, 7, 8, 9 -> "1-3, 5, 7-9"."""
    ids = sorted(ids)
    parts, start = [], 0
    for k in range(1, len(ids) + 1):
        if k == len(ids) or ids[k] != ids[k - 1] + 1:
            a, b = ids[start], ids[k - 1]
            parts.append(f"{a}" if a == b else f"{a}-{b}")
            start = k
    return ", ".join(parts)


def _write_plan(path: pathlib.Path, robot: Robot, traj: Trajectory, plan_euler: np.ndarray,
                q: np.ndarray) -> None:
    cols = ["t_s", "plan.heading_deg", "plan.roll_deg", "plan.pitch_deg", "plan.x_m", "plan.y_m",
            "plan.z_m", *(f"{n}_rad" for n in robot.joint_names)]
    table = np.hstack([traj.times[:, None], np.degrees(plan_euler), traj.positions,
                       q.reshape(len(traj), -1)])
    np.savetxt(path, table, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")


# --- 3. the end: metrics, figure, run.json ----------------------------------------------------


def measured_at_instants(times_s: np.ndarray, sample_t: np.ndarray,
                         sample_euler: np.ndarray) -> np.ndarray:
    """(K, 3): for each instant, the last sample received at or before it (NaN before the
    first sample)."""
    out = np.full((len(times_s), 3), np.nan)
    if len(sample_t) == 0:
        return out
    idx = np.searchsorted(sample_t, times_s, side="right") - 1
    ok = idx >= 0
    out[ok] = sample_euler[idx[ok]]
    return out


def present_positions(servo_csv: pathlib.Path, mapping: JointMapping, times_s: np.ndarray) -> np.ndarray | None:
    """(K, n_legs, 3) rad: each joint's present position at each instant, the last status reply
    logged in `servo_csv` (servo.csv: the heartbeat's Sync Read of Present Position) at or
    before it, held between replies (NaN before a joint's first); None when no reply carried a
    position (a bus without replies)."""
    try:
        rows = np.genfromtxt(servo_csv, delimiter=",", skip_header=1, ndmin=2)
    except (OSError, ValueError):
        return None
    if rows.size == 0 or rows.shape[1] < 4:
        return None
    rows = rows[np.isfinite(rows[:, 3])]
    if not len(rows):
        return None
    K = len(times_s)
    device = np.full((K, *mapping.addresses.shape), np.nan)
    for (leg, j), servo_id in np.ndenumerate(mapping.addresses):
        mine = rows[rows[:, 1] == servo_id]
        if not len(mine):
            continue
        order = np.argsort(mine[:, 0], kind="stable")
        t, pos = mine[order, 0], mine[order, 3]
        idx = np.searchsorted(t, times_s, side="right") - 1
        ok = idx >= 0
        device[ok, leg, j] = pos[idx[ok]]
    q = np.full(device.shape, np.nan)
    known = np.isfinite(device)
    if not known.any():
        return None
    filled = np.where(known, device, 0.0)
    q[known] = mapping.from_device(filled)[known]
    return q


def _finish(prepared: Prepared, settings: RunSettings, out: pathlib.Path, log: Any,
            stop: _Stop, action: str, t_stop: float, k_sent: int, sent_error: np.ndarray,
            reader: _SensorReader | None, bus: _Bus | None, n_hold: int,
            supervisor: dict[str, Any] | None = None) -> RunResult:
    tick = _link(settings, prepared.scenario.motion.control_rate, prepared.mapping).budget()
    k_status, link_load = tick.status_per_tick, tick.load
    from ..metrics import attitude_block, joint_tracking_block
    from ..report import write_json

    robot, scenario, traj = prepared.robot, prepared.scenario, prepared.trajectory
    period = 1.0 / scenario.motion.control_rate
    N = len(traj)
    plan_euler = traj.euler("paper")
    times = np.concatenate([traj.times, traj.times[-1] + period * np.arange(1, n_hold + 1)])
    plan_all = np.concatenate([plan_euler, np.repeat(plan_euler[-1:], n_hold, axis=0)])
    attitude: dict[str, Any] | None = None
    mlog: Recording | None = None
    if reader is not None and reader.times:
        t_s = np.asarray(reader.times)
        e_s = np.asarray(reader.euler)
        measured = measured_at_instants(times, t_s, e_s)
        keep = np.isfinite(measured).all(axis=1) & (times <= t_stop)
        if keep.sum() >= 2:
            # the attitude metrics read the instants with a sensor sample
            mlog = Recording(kind="hardware", correction=settings.correction, times=times[keep],
                             n_motion=int(np.sum(keep[:N])), plan_euler=plan_all[keep],
                             euler=measured[keep])
            attitude = attitude_block(mlog, relative=False)
            attitude["relative_to_settled_start"] = attitude_block(mlog, relative=True)
            attitude["instants"] = int(keep.sum())
            attitude["final_measured_deg"] = np.degrees(mlog.euler[-1]).tolist()
            attitude["goal_deg"] = np.degrees(plan_euler[-1]).tolist()
    rec = _recording(prepared, settings, out, times, plan_all, n_hold, k_sent, t_stop, reader)
    tracking = joint_tracking_block(rec, robot) if rec is not None and rec.q_meas is not None else None

    errors = sent_error[np.isfinite(sent_error)]
    summary: dict[str, Any] = {
        "code": stop.code,
        "reason": stop.reason,
        "t_stop_s": t_stop,
        "on_stop": action,
        "commands_planned": N,
        "commands_sent": k_sent,
        "samples_received": len(reader.times) if reader is not None else 0,
        "robot": robot.name,
        "scenario": scenario.name,
        "correction": settings.correction,
        "servo": {"protocol": settings.servo, "port": settings.servo_port,
                  "baud": settings.baud_rate,
                  "calibration_is_default": prepared.calibration_is_default,
                  "calibration_is_example": prepared.calibration_is_example},
        "sensor": ({"type": settings.imu, "port": settings.imu_port, "baud": settings.imu_baud,
                    "tare": settings.tare} if settings.imu_port else None),
        "control_rate_Hz": scenario.motion.control_rate,
        "watchdog_s": settings.watchdog_s,
        "heartbeat_s": settings.heartbeat_period if bus is not None and bus.has_replies else None,
        "status_requests_per_tick": k_status,
        "link_load": link_load,
        "jitter": _jitter(errors, period),
        "counters": {
            "servo": ({**bus.counters, **bus.parser_counters(),
                       "bytes_written": bus.link.bytes_written} if bus is not None else {}),
            "sensor": reader.counters() if reader is not None else {},
        },
        "attitude": attitude,
        "joint_tracking": tracking,
        "supervisor": supervisor,
        "figure": None,
        "figures": {},
        "files": [],
    }
    metrics: dict[str, Any] = {
        "schema": 1, "run": {"code": stop.code, "scenario": scenario.name, "robot": robot.name,
                             "servo": settings.servo, "control_rate_Hz": scenario.motion.control_rate},
        "definitions": {"attitude": "measured - plan, paper convention, the experiment's definitions "
                                    "(docs/experiment.md); measured = the last sample received at or "
                                    "before each control instant",
                        "joint_tracking": "present position (the last status reply at or before each "
                                          "instant) - commanded, over the commands sent"},
        "corrections": {settings.correction: {
            **({"attitude": {k: v for k, v in attitude.items() if k != "relative_to_settled_start"},
                "attitude_relative_to_settled_start": attitude["relative_to_settled_start"]}
               if attitude is not None else {}),
            **({"joint_tracking": tracking} if tracking is not None else {})}},
    }
    from ..report import run_warnings

    # the shared warnings (saturation, slip) read blocks a hardware run does not measure: empty
    # until it does, but from the same rule as every other run's
    summary["warnings"] = metrics["warnings"] = run_warnings(metrics, robot)
    # run.json and report.md first, the figures (the slow part) after: a second Ctrl-C while
    # they render still leaves both
    _write_folder(out, summary, metrics, rec, mcap=False)
    if rec is not None:
        from ..figures import attitude_figure, joints_figure

        figures: dict[str, Any] = {}
        fig_metrics = {"corrections": {settings.correction: {}}}
        title = (f"Attitude of the run: scenario {scenario.name}, robot {robot.name} ({settings.servo}), "
                 f"measured vs plan, paper convention")
        try:
            if mlog is not None:
                figures["attitude"] = attitude_figure(out / "attitude.png", {settings.correction: mlog},
                                                      fig_metrics, title=title)
            figures["joints"] = joints_figure(out / "joints.png", robot, {settings.correction: rec})
        except Exception as exc:  # noqa: BLE001 - the report stands without them
            figures["error"] = f"{type(exc).__name__}: {exc}"
        summary["figures"] = figures
        summary["figure"] = figures.get("attitude") or ({"error": figures["error"]} if "error" in figures else None)
        metrics["figures"] = figures
        _write_folder(out, summary, metrics, rec, robot=robot)
    return RunResult(out=out, code=stop.code, reason=stop.reason, summary=summary)


def _recording(prepared: Prepared, settings: RunSettings, out: pathlib.Path, times: np.ndarray,
               plan_all: np.ndarray, n_hold: int, k_sent: int, t_stop: float,
               reader: "_SensorReader | None") -> Recording | None:
    """The run's Recording (kind "hardware") over the instants whose command was sent (and
    the hold's, up to the stop): the plan, the joint commands, the measured attitude (NaN
    before the first sample, or without a sensor) and the joints the servos reported
    (`present_positions`, None on a bus without replies)."""
    N = len(prepared.trajectory)
    sent = np.arange(len(times)) < k_sent
    if k_sent >= N:
        sent |= times <= t_stop
    keep = np.flatnonzero(sent)
    if len(keep) < 2:
        return None
    q_all = np.concatenate([prepared.q, np.repeat(prepared.q[-1:], n_hold, axis=0)])
    euler = (measured_at_instants(times, np.asarray(reader.times), np.asarray(reader.euler))
             if reader is not None and reader.times else np.full((len(times), 3), np.nan))
    q_meas = present_positions(out / "servo.csv", prepared.mapping, times[keep])
    return Recording(kind="hardware", correction=settings.correction, times=times[keep],
                     n_motion=int(np.sum(keep < N)), plan_euler=plan_all[keep], euler=euler[keep],
                     plan_positions=np.concatenate([prepared.trajectory.positions,
                                                    np.repeat(prepared.trajectory.positions[-1:], n_hold,
                                                              axis=0)])[keep],
                     q_cmd=q_all[keep], q_meas=q_meas)


def _write_folder(out: pathlib.Path, summary: dict[str, Any], metrics: dict[str, Any],
                  rec: Recording | None, robot: Robot | None = None, mcap: bool = True) -> None:
    """run.json, metrics.json, report.md and the recording's exports (log.npz, and log.mcap
    unless `mcap` is False), through the one report path (`hexapose.report`)."""
    from ..report import write_json, write_run_folder

    summary["files"] = sorted(set([f for f in RUN_FILES if (out / f).exists()]
                                  + ["run.json", "report.md", "metrics.json"] + (["log.npz"] if rec else [])
                                  + (["log.mcap"] if rec and mcap else [])),
                              key=lambda f: RUN_FILES.index(f) if f in RUN_FILES else len(RUN_FILES))
    write_json(out / "run.json", summary)
    write_run_folder(out, {summary["correction"]: rec} if rec is not None else {}, metrics, _report_md(summary, out),
                     robot=robot, mcap=mcap)


def _f(x: Any, digits: int = 3) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}f}"


def _calibration_words(servo: dict[str, Any]) -> str:
    if servo["calibration_is_default"]:
        return "the documented default (--default-calibration)"
    if servo.get("calibration_is_example"):
        return "the robot file's, which is the documented example bus (virtual robot), not a measured one"
    return "the robot file's"


def _report_md(s: dict[str, Any], out: pathlib.Path) -> str:
    from ..drive.supervisor import report_words
    from ..report import Figure, attitude_section, figures_section, report_md, table

    j = s["jitter"]
    sections: list[list[str]] = [[
        f"**Ended: {s['reason']}** (code `{s['code']}`, at t = {s['t_stop_s']:.3f} s; on stop: {s['on_stop']}).",
        "", *table(["", ""], [
            ["commands sent", f"{s['commands_sent']} of {s['commands_planned']} at {s['control_rate_Hz']:g} Hz, "
                              f"correction `{s['correction']}`"],
            ["attitude samples received", f"{s['samples_received']}"],
            ["send-time error (ms)", f"median {_f(j.get('median_ms'))}, p99 {_f(j.get('p99_ms'))}, "
                                     f"max {_f(j.get('max_ms'))}"],
            ["watchdog", f"{s['watchdog_s'] * 1e3:g} ms"],
            ["supervisor", report_words(s.get("supervisor"))],
            ["calibration", _calibration_words(s["servo"])]]), ""]]
    a = s["attitude"]
    if a is not None:
        sections.append(attitude_section(
            {s["correction"]: {"stats": a["motion"], "final": a["final_deg"],
                               "relative": a["relative_to_settled_start"]["motion"]}},
            "Attitude against the plan (deg, paper convention)",
            "error = measured - plan, with the experiment's definitions (docs/experiment.md); "
            "measured = the last sample received at or before each control instant."))
    else:
        sections.append(["No attitude measured (no sensor, or no sample before the stop).", ""])
    jt = s.get("joint_tracking")
    if jt is not None and jt["instants"]:
        sections.append(["## Joint tracking (deg)", "",
                         f"present position - commanded over the commands sent: RMS {_f(jt['rms_deg'])}, max abs "
                         f"{_f(jt['max_abs_deg'])} (joint {jt['max_abs_joint']}), {jt['instants']} instants; "
                         "the position is the last status reply at or before each instant, held between replies "
                         "(each servo is asked in turn, every `heartbeat_s`), so the error includes how far the "
                         "command moved since the reply: the sawtooth of joints.png.", ""])
    figures = s.get("figures") or {}
    shown = figures_section([Figure("attitude.png", "Attitude against the plan (the experiment's Figure 6):"),
                             Figure("joints.png", "Joint commands, and the servos' tracking error where they "
                                                  "report their position:")], out)
    if not shown:
        shown = ["(No figure" + (f": {figures['error']}" if "error" in figures else " yet") + ".)", ""]
    c = s["counters"]
    sections.append(["## Counters", "", f"- servo: {c['servo']}", f"- sensor: {c['sensor']}", ""])
    return report_md(f"Run: scenario `{s['scenario']}` on robot `{s['robot']}` ({s['servo']['protocol']})", "",
                     None, sections, warnings=s.get("warnings", ()), figures=shown,
                     notes=["Files: `commands.csv` (every command sent), `imu.csv` (every sample), `servo.csv` "
                            "(every status reply), `events.jsonl`, `plan.csv`, `run.json`, `metrics.json`, "
                            "`log.npz` (the run's recording), `robot.toml`, `scenario.toml`."])


def run(robot: Robot, scenario: Scenario, settings: RunSettings, out: pathlib.Path,
        on_step: Callable[[int], None] | None = None,
        echo: Callable[[str], None] | None = None, walk: "WalkPlan | None" = None) -> RunResult:
    """`prepare` then `stream`."""
    return stream(prepare(robot, scenario, settings, walk=walk), settings, out, on_step, echo)
