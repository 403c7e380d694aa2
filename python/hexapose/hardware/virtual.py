"""The virtual robot: the simulated robot behind a DYNAMIXEL bus and a WitMotion sensor.

`VirtualRobot` opens two pseudo-terminals, one per serial device, and behaves as the
hardware behind them would, so `hexapose run` can be tried (and tested) without a robot:

- servo port: a DYNAMIXEL Protocol 2.0 bus of one servo per joint, ids from the robot's
  calibration. Sync Write of Goal Position sets the simulated servos' targets (ticks ->
  joint angles through the calibration mapping -> `SimRobot.command`), with no reply, as on
  a real bus. Ping, Read (Present Position, Torque Enable, Hardware Error Status, Return Delay
  Time, Drive Mode and the profile; anything else reads as zeros) and Write (Torque Enable,
  Goal Position, the profile; Return Delay Time and Drive Mode, EEPROM, only with the torque
  off, else an access error) to one id answer with a
  status packet; to the broadcast id, Ping (every servo, in id order) and Sync Read (every
  listed servo, in the listed order) answer. A read of a block of the control table returns
  every register it covers: Present Load (the simulated servo's torque against the robot
  file's [servo] max_torque, in 0.1 %), Present Velocity and Present Position.
  Torque Enable 0 makes that joint's simulated servo limp.
- sensor port: WitMotion WT901 angle frames (0x53), each followed by an acceleration frame
  (0x51) as the real sensor sends by default, at `imu_rate_hz`, reporting the simulated
  body attitude (the sensor mounted with its axes along the body's), with optional
  Gaussian noise, dropped bytes and corrupted frames.

Timing: the simulation is paced to the wall clock (it advances to "now" on every pass of
its loop, in physics steps of the robot's timestep), so the run sees the latencies a real
robot has and a late command acts late. The servos start with torque on, holding the
stance the simulation settled into (a real bus starts with torque off and the robot lying
down; here it stands, so a run can start at once).

Calibration: the robot file's [calibration] table; a robot without one gets
`calibration.default_calibration` (the 18-servo XL430 example of paper-hexapod.toml, generalised: ids
1, 2, 3 for the first leg's coxa, femur, tibia and so on, femur and tibia servos mirrored on
the left legs), and `VirtualRobot.calibration_is_default` says so.

Faults for tests: `silence_imu()`, `silence_servos()` (stop answering and reading),
`silence_servo_ids(ids)` (those servos stop answering, the others go on),
`inject_servo_error(id, error, hardware_error)` (every later status of that servo carries
the error byte; Hardware Error Status reads `hardware_error`), `send_servo_bytes(data)`
(bytes on the bus from nowhere: noise, another device), `tilt_imu(roll_deg, pitch_deg)` (the
sensor reports the body tilted by that much more than it is: a fall as the sensor sees it, or
a sensor knocked askew).
"""

from __future__ import annotations

import math
import os
import select
import threading
import time
import tty
from dataclasses import dataclass

import numpy as np

from ..pose import Pose
from ..robot import Robot
from ..robot_file import RobotSpec
from ..sim import Imu, ImuSettings, SimRobot, SimSettings
from . import dynamixel2, witmotion
from .calibration import mapping_for
from .foot_loads import present_load, present_velocity

__all__ = ["VirtualRobot", "VirtualSettings", "XL430_MODEL_NUMBER"]

XL430_MODEL_NUMBER = 1060
"""Model number an XL430-W250 reports to Ping (e-Manual, XL430-W250, Control Table)."""
FIRMWARE_VERSION = 46

_GRAVITY = 9.80665
_ACC_FULL_SCALE = 16.0 * _GRAVITY  # m/s^2 at 32768 counts


@dataclass(frozen=True)
class VirtualSettings:
    """How the virtual devices behave."""

    imu_rate_hz: float = 100.0
    """Hz, angle frames per second."""
    noise_deg: float = 0.0
    """deg, standard deviation of the reported heading, roll and pitch, per sample."""
    drop_bytes: float = 0.0
    """Probability that each byte sent by the sensor is lost."""
    corrupt_frames: float = 0.0
    """Probability that a sensor frame has one byte changed (its checksum then fails)."""
    seed: int = 0
    settle_s: float = 0.3
    """s simulated at start, servos holding the stance, before the ports answer."""
    drive_mode: int = 0
    """Drive Mode every servo starts with (0: velocity-based profile, the factory's; 0x04:
    time-based, as a robot set up once for `[servo] goal_profile = "linear"`)."""
    return_delay: int = 250
    """Return Delay Time every servo starts with, in its 2 us units (250: the factory's 500 us).
    A register only: the virtual bus answers at once whatever it holds."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.imu_rate_hz) and self.imu_rate_hz > 0):
            raise ValueError(f"imu_rate_hz must be > 0, got {self.imu_rate_hz!r}")
        for name in ("drop_bytes", "corrupt_frames"):
            p = getattr(self, name)
            if not (0.0 <= p <= 1.0):
                raise ValueError(f"{name} must be a probability in [0, 1], got {p!r}")
        if not (math.isfinite(self.noise_deg) and self.noise_deg >= 0):
            raise ValueError(f"noise_deg must be >= 0, got {self.noise_deg!r}")


class _Pty:
    """One pseudo-terminal: the master end is ours, the slave path is the device."""

    def __init__(self) -> None:
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        os.set_blocking(self.master, False)
        self.path = os.ttyname(self.slave)

    def write(self, data: bytes) -> int:
        """Write what the pty takes now; the rest is lost, as on a wire nobody reads."""
        try:
            return os.write(self.master, data)
        except (BlockingIOError, InterruptedError):
            return 0
        except OSError:
            return 0

    def read(self) -> bytes:
        try:
            return os.read(self.master, 4096)
        except (BlockingIOError, InterruptedError):
            return b""
        except OSError:
            return b""

    def close(self) -> None:
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass


MAX_CATCHUP_S = 0.005
"""s of simulated time the virtual robot steps at once when it is behind the wall clock, between
two looks at the bus."""

REALTIME_SIM = SimSettings(integrator="implicitfast", contact="soft")
"""The virtual robot's physics unless told otherwise: it must keep up with the wall clock while
it answers the bus, on a small machine that also runs `hexapose run`. The experiment's defaults
(RK4 with MuJoCo's no-slip solver, about 210 us a physics step for the paper's hexapod) take
40 % of a core at 0.5 ms steps and fall behind under load; these take about 40 us. The virtual
robot tests the link, the timing and the safe stops; measurements of the feet belong to
`hexapose experiment` (docs/experiment.md)."""


class VirtualRobot:
    """The simulated robot behind virtual serial devices; `start()`, then give
    `servo_port` and `imu_port` to `hexapose run`; `stop()` (or use it as a context
    manager). The simulation runs in its own thread."""

    def __init__(self, spec: RobotSpec, settings: VirtualSettings | None = None,
                 sim: SimSettings | None = None, start_pose: Pose | None = None) -> None:
        self.spec = spec
        self.settings = VirtualSettings() if settings is None else settings
        self.mapping, self.calibration_is_default = mapping_for(spec, allow_default=True)
        if self.mapping.protocol != "dynamixel2":
            raise ValueError(f"the virtual robot is a dynamixel2 bus; robot {spec.name!r} is "
                             f"calibrated for {self.mapping.protocol}")
        self.robot = Robot(spec)
        self.start_pose = self.robot.stance_pose if start_pose is None else start_pose
        self.sim = SimRobot(spec, REALTIME_SIM if sim is None else sim)
        self._imu_model = Imu(ImuSettings(noise_deg=(self.settings.noise_deg,) * 3,
                                          seed=self.settings.seed))
        self._rng = np.random.default_rng(self.settings.seed + 1)
        ids = self.mapping.addresses
        self._where = {int(ids[leg, j]): (leg, j) for leg in range(ids.shape[0]) for j in range(3)}
        self._goal = np.zeros(ids.shape, dtype=np.int64)
        self._torque = np.ones(ids.shape, dtype=bool)
        # the profile registers (Drive Mode, Profile Acceleration and Velocity), and where each
        # servo's setpoint moves from and to, from when, over how long (s; 0: at once): a
        # time-based rectangular profile moves it at a constant speed to each new goal
        self._drive_mode = np.full(ids.shape, int(self.settings.drive_mode), dtype=np.int64)
        self._return_delay = np.full(ids.shape, int(self.settings.return_delay), dtype=np.int64)
        self._profile_acceleration = np.zeros(ids.shape, dtype=np.int64)
        self._profile_velocity = np.zeros(ids.shape, dtype=np.int64)
        self._ramp_from = np.zeros(ids.shape)
        self._ramp_to = np.zeros(ids.shape)
        self._ramp_t0 = np.zeros(ids.shape)
        self._ramp_s = np.zeros(ids.shape)
        self._errors: dict[int, tuple[int, int]] = {}  # id -> (error byte, hardware error)
        self._silent_ids: set[int] = set()
        m = self.sim.model
        self._gain = m.actuator_gainprm[:, 0].copy()
        self._bias = m.actuator_biasprm[:, :3].copy()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._servo: _Pty | None = None
        self._imu: _Pty | None = None
        self._imu_silent = False
        self._imu_tilt: np.ndarray | None = None  # R_W'W: the tilt the sensor adds (tilt_imu)
        self._servo_silent = False
        self.error: BaseException | None = None
        """An exception that ended the simulation thread, if any."""
        self.model_numbers: dict[int, int] = {}
        """id -> the model number a servo reports to Ping (default the XL430's): tests set
        another to play a foreign servo."""
        self.firmware_versions: dict[int, int] = {}
        """id -> the firmware version a servo reports to Ping (default `FIRMWARE_VERSION`)."""
        self.counters = {"sync_writes": 0, "goal_updates": 0, "status_sent": 0,
                         "pings": 0, "reads": 0, "writes": 0, "bad_packets": 0,
                         "imu_frames": 0, "imu_frames_corrupted": 0, "imu_bytes_dropped": 0,
                         "imu_bytes_unsent": 0, "sim_steps": 0, "sim_catchup_max_steps": 0}

    # --- lifecycle ---------------------------------------------------------------------

    @property
    def servo_port(self) -> str:
        if self._servo is None:
            raise RuntimeError("virtual robot not started")
        return self._servo.path

    @property
    def imu_port(self) -> str:
        if self._imu is None:
            raise RuntimeError("virtual robot not started")
        return self._imu.path

    def start(self) -> "VirtualRobot":
        q0 = self.robot.solve(self.start_pose)
        self.sim.reset(q0, self.start_pose.position, self.start_pose.rotation)
        self.sim.settle(self.settings.settle_s)
        self._goal[:] = self.mapping.to_device(q0)
        self._ramp_from = self._ramp_to = self.mapping.from_device(self._goal)  # no profile under way
        self._servo, self._imu = _Pty(), _Pty()
        self._thread = threading.Thread(target=self._loop, name="virtual-robot", daemon=True)
        self._thread.start()
        return self

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)
        for p in (self._servo, self._imu):
            if p is not None:
                p.close()

    def __enter__(self) -> "VirtualRobot":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # --- faults --------------------------------------------------------------------------

    def silence_imu(self) -> None:
        """The sensor stops sending (a loose cable)."""
        self._imu_silent = True

    def tilt_imu(self, roll_deg: float, pitch_deg: float = 0.0) -> None:
        """From now on the sensor reports the body's attitude tilted by `roll_deg` about the
        world's x and `pitch_deg` about its y (paper convention: nose down positive), on top of
        what the simulated body does: what a fall looks like to the sensor, or a sensor knocked
        askew. (0, 0) reports the truth again."""
        R = Pose.from_euler(np.zeros(3), [0.0, roll_deg, pitch_deg], "paper", degrees=True).rotation
        with self._lock:
            self._imu_tilt = None if roll_deg == 0.0 and pitch_deg == 0.0 else R

    def silence_servos(self) -> None:
        """The bus stops answering and taking bytes (servo power lost, adapter unplugged)."""
        self._servo_silent = True

    def silence_servo_ids(self, ids: "list[int] | set[int]") -> None:
        """Those servos stop answering (their power or cable lost), the others go on."""
        with self._lock:
            self._silent_ids |= {int(i) for i in ids}

    def send_servo_bytes(self, data: bytes) -> None:
        """Put `data` on the servo line now, as noise or a foreign device would."""
        with self._lock:
            assert self._servo is not None
            self._servo.write(bytes(data))

    def inject_servo_error(self, servo_id: int, error: int = dynamixel2.ALERT_BIT,
                           hardware_error: int = 0x20) -> None:
        """From now on servo `servo_id` answers every instruction with `error` in its status
        (default the hardware alert bit) and Hardware Error Status reads `hardware_error`
        (default overload)."""
        with self._lock:
            self._errors[int(servo_id)] = (int(error), int(hardware_error))

    # --- readouts ------------------------------------------------------------------------

    def goal_angles(self) -> np.ndarray:
        """(n_legs, 3) rad: the servos' goal positions as joint angles."""
        with self._lock:
            return self.mapping.from_device(self._goal)

    def body_attitude_paper(self) -> np.ndarray:
        """(3,) rad: the simulated body's (heading, roll, pitch), truth."""
        with self._lock:
            return Pose(np.zeros(3), self.sim.body_rotation()).euler("paper")

    def torque_enabled(self) -> np.ndarray:
        """(n_legs, 3) bool."""
        with self._lock:
            return self._torque.copy()

    # --- the loop ------------------------------------------------------------------------

    def _loop(self) -> None:
        try:
            self._run()
        except BaseException as exc:  # noqa: BLE001 - reported through `error`
            self.error = exc

    def _run(self) -> None:
        assert self._servo is not None and self._imu is not None
        parser = dynamixel2.PacketParser()
        dt = self.sim.timestep
        imu_period = 1.0 / self.settings.imu_rate_hz
        t0 = time.perf_counter()
        sim0 = self.sim.time
        next_imu = t0
        servo_fd = self._servo.master
        # the simulation catches up with the wall clock in chunks of at most this many steps,
        # the bus answered between them: after the thread was starved (another thread held the
        # GIL for a second, say, drawing a report) one catch-up of thousands of steps would keep
        # every reply back for longer than a run's watchdog
        chunk = max(1, int(round(MAX_CATCHUP_S / dt)))
        behind = False
        while not self._stop.is_set():
            now = time.perf_counter()
            wait = 0.0 if behind else max(0.0, min(next_imu - now, 0.002))
            readable = []
            if not self._servo_silent:
                readable, _, _ = select.select([servo_fd], [], [], wait)
            elif wait > 0:
                time.sleep(wait)
            if readable:
                data = self._servo.read()
                if data:
                    with self._lock:
                        for packet in parser.feed(data):
                            self._handle(packet)
                        self.counters["bad_packets"] = parser.crc_errors + parser.frame_errors
            # the simulation catches up with the wall clock
            due = int((time.perf_counter() - t0) / dt) - int(round((self.sim.time - sim0) / dt))
            behind = due > chunk
            if due > 0:
                n = min(due, chunk)
                with self._lock:
                    if self._ramping():
                        # a profile under way: its setpoint at every physics step
                        for _ in range(n):
                            self.sim.command(self._setpoints(self.sim.time + dt))
                            self.sim.step(1)
                    else:
                        self.sim.step(n)
                self.counters["sim_steps"] += n
                self.counters["sim_catchup_max_steps"] = max(
                    self.counters["sim_catchup_max_steps"], due)
            now = time.perf_counter()
            if now >= next_imu:
                if not self._imu_silent:
                    self._send_imu()
                next_imu += imu_period
                if next_imu < now:  # fell behind: skip, as a sensor does not queue frames
                    next_imu = now + imu_period

    # --- servo bus -----------------------------------------------------------------------

    def _reply(self, servo_id: int, params: bytes = b"", error: int | None = None) -> None:
        if servo_id in self._silent_ids:
            return
        err = self._errors.get(servo_id, (0, 0))[0] if error is None else error
        assert self._servo is not None
        self._servo.write(dynamixel2.status_packet(servo_id, err, params))
        self.counters["status_sent"] += 1

    def _apply_goals(self) -> None:
        q = self.mapping.from_device(self._goal)
        t = self.sim.time
        # a servo with a time-based rectangular profile (Drive Mode bit 2, Profile Velocity ms,
        # Profile Acceleration 0) moves from where its setpoint is now to the goal at a constant
        # speed over Profile Velocity; one without, at once
        profiled = ((self._drive_mode & dynamixel2.DRIVE_MODE_TIME_BASED) != 0) & (self._profile_velocity > 0) \
            & (self._profile_acceleration == 0)
        self._ramp_from = np.where(profiled, self._setpoints(t), q)
        self._ramp_to = q
        self._ramp_t0 = np.full(q.shape, t)
        self._ramp_s = np.where(profiled, self._profile_velocity * 1e-3, 0.0)
        self.sim.command(self._setpoints(t))

    def _setpoints(self, t: float) -> np.ndarray:
        """(n_legs, 3) rad: the servos' setpoints at sim time `t` (their profiles)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            f = np.where(self._ramp_s > 0.0, np.clip((t - self._ramp_t0) / self._ramp_s, 0.0, 1.0), 1.0)
        return np.where(f >= 1.0, self._ramp_to, self._ramp_from + f * (self._ramp_to - self._ramp_from))

    def _ramping(self) -> bool:
        return bool(np.any((self._ramp_s > 0.0) & (self.sim.time < self._ramp_t0 + self._ramp_s)))

    def _set_torque(self, servo_id: int, on: bool) -> None:
        leg, j = self._where[servo_id]
        self._torque[leg, j] = on
        a = 3 * leg + j  # actuator i drives joint i
        m = self.sim.model
        if on:
            m.actuator_gainprm[a, 0] = self._gain[a]
            m.actuator_biasprm[a, :3] = self._bias[a]
        else:
            m.actuator_gainprm[a, 0] = 0.0
            m.actuator_biasprm[a, :3] = 0.0

    def _present_ticks(self, servo_id: int) -> int:
        leg, j = self._where[servo_id]
        q = self.sim.joint_angles()
        raw = self.mapping._raw_device(q)  # the calibration's own formula, unchecked
        return int(np.rint(raw[leg, j]))

    def _handle(self, p: dynamixel2.Packet) -> None:
        inst, sid, params = p.instruction, p.servo_id, p.params
        if inst == dynamixel2.STATUS:
            return  # our own replies echoed back, or another master: not for a servo
        if inst == dynamixel2.SYNC_WRITE and sid == dynamixel2.BROADCAST_ID:
            self._sync_write(params)
            return
        if inst == dynamixel2.SYNC_READ and sid == dynamixel2.BROADCAST_ID and len(params) >= 5:
            # one reply per listed servo, in the listed order (absent ids stay silent)
            self.counters["reads"] += 1
            address = int.from_bytes(params[:2], "little")
            length = int.from_bytes(params[2:4], "little")
            for i in params[4:]:
                if i in self._where:
                    self._reply(i, self._read(i, address, length))
            return
        if sid == dynamixel2.BROADCAST_ID:
            if inst == dynamixel2.PING:
                self.counters["pings"] += 1
                for i in sorted(self._where):
                    self._reply(i, self._ping_params(i))
            return  # broadcast writes are executed by nobody here, and never answered
        if sid not in self._where:
            return  # no such servo on the bus: silence, as on a real bus
        if inst == dynamixel2.PING:
            self.counters["pings"] += 1
            self._reply(sid, self._ping_params(sid))
        elif inst == dynamixel2.READ and len(params) == 4:
            self.counters["reads"] += 1
            address = int.from_bytes(params[:2], "little")
            length = int.from_bytes(params[2:4], "little")
            self._reply(sid, self._read(sid, address, length))
        elif inst == dynamixel2.WRITE and len(params) >= 3:
            self.counters["writes"] += 1
            address = int.from_bytes(params[:2], "little")
            data = params[2:]
            leg, j = self._where[sid]
            eeprom = {dynamixel2.ADDR_DRIVE_MODE: self._drive_mode,
                      dynamixel2.ADDR_RETURN_DELAY_TIME: self._return_delay}
            if address in eeprom and len(data) == 1:
                if self._torque[leg, j]:
                    self._reply(sid, error=0x07)  # access error: EEPROM with the torque on
                    return
                eeprom[address][leg, j] = data[0]
            elif address == dynamixel2.ADDR_PROFILE_ACCELERATION and len(data) == 4:
                self._profile_acceleration[leg, j] = int.from_bytes(data, "little")
            elif address == dynamixel2.ADDR_PROFILE_VELOCITY and len(data) == 4:
                self._profile_velocity[leg, j] = int.from_bytes(data, "little")
            elif address == dynamixel2.ADDR_TORQUE_ENABLE and len(data) == 1:
                self._set_torque(sid, bool(data[0]))
            elif address == dynamixel2.ADDR_GOAL_POSITION and len(data) == 4:
                leg, j = self._where[sid]
                self._goal[leg, j] = int.from_bytes(data, "little", signed=True)
                self._apply_goals()
            self._reply(sid)
        else:
            self._reply(sid, error=0x02)  # instruction error

    def _ping_params(self, servo_id: int) -> bytes:
        model = self.model_numbers.get(servo_id, XL430_MODEL_NUMBER)
        return model.to_bytes(2, "little") + bytes([self.firmware_versions.get(servo_id, FIRMWARE_VERSION)])

    def _present_load(self, servo_id: int) -> int:
        """Present Load (0.1 %): the simulated servo's torque on its joint against the robot
        file's [servo] max_torque, the torque at 100 % (the sign the device's: its direction)."""
        leg, j = self._where[servo_id]
        tau = float(self.sim.joint_torques()[leg, j]) * float(self.mapping.direction[leg, j])
        return int(present_load(np.array(tau), self.spec.servo.max_torque))

    def _present_velocity(self, servo_id: int) -> int:
        """Present Velocity (0.229 rev/min) of the simulated joint, in the device's direction."""
        leg, j = self._where[servo_id]
        qd = float(self.sim.joint_velocities()[leg, j]) * float(self.mapping.direction[leg, j])
        return int(present_velocity(np.array(qd)))

    def _read(self, sid: int, address: int, length: int) -> bytes:
        """`length` bytes of the control table from `address`: the registers the virtual servo
        has (Return Delay Time, Drive Mode, the profile, Torque Enable, Hardware Error Status,
        Present Load, Velocity, Position) where the
        block covers them whole, zeros elsewhere, as a block read of a real servo returns."""
        leg, j = self._where[sid]
        registers = (
            (dynamixel2.ADDR_RETURN_DELAY_TIME, 1, lambda: int(self._return_delay[leg, j])),
            (dynamixel2.ADDR_DRIVE_MODE, 1, lambda: int(self._drive_mode[leg, j])),
            (dynamixel2.ADDR_PROFILE_ACCELERATION, 4, lambda: int(self._profile_acceleration[leg, j])),
            (dynamixel2.ADDR_PROFILE_VELOCITY, 4, lambda: int(self._profile_velocity[leg, j])),
            (dynamixel2.ADDR_TORQUE_ENABLE, 1, lambda: int(self._torque[leg, j])),
            (dynamixel2.ADDR_HARDWARE_ERROR_STATUS, 1, lambda: self._errors.get(sid, (0, 0))[1]),
            (dynamixel2.ADDR_PRESENT_LOAD, 2, lambda: self._present_load(sid)),
            (dynamixel2.ADDR_PRESENT_VELOCITY, 4, lambda: self._present_velocity(sid)),
            (dynamixel2.ADDR_PRESENT_POSITION, 4, lambda: self._present_ticks(sid)),
        )
        data = bytearray(length)
        for start, size, value in registers:
            at = start - address
            if 0 <= at and at + size <= length:
                data[at:at + size] = value().to_bytes(size, "little", signed=size > 1)
        return bytes(data)

    def _sync_write(self, params: bytes) -> None:
        if len(params) < 4:
            self.counters["bad_packets"] += 1
            return
        address = int.from_bytes(params[:2], "little")
        n = int.from_bytes(params[2:4], "little")
        items = params[4:]
        if n == 0 or len(items) % (n + 1):
            self.counters["bad_packets"] += 1
            return
        self.counters["sync_writes"] += 1
        changed = False
        for k in range(0, len(items), n + 1):
            sid, data = items[k], items[k + 1:k + 1 + n]
            if sid not in self._where:
                continue
            if address == dynamixel2.ADDR_GOAL_POSITION and n == 4:
                leg, j = self._where[sid]
                self._goal[leg, j] = int.from_bytes(data, "little", signed=True)
                changed = True
            elif address == dynamixel2.ADDR_TORQUE_ENABLE and n == 1:
                self._set_torque(sid, bool(data[0]))
        if changed:
            self.counters["goal_updates"] += 1
            self._apply_goals()

    # --- attitude sensor -----------------------------------------------------------------

    def _send_imu(self) -> None:
        with self._lock:
            R_WB = self._imu_model.read(self.sim).R_WB
            if self._imu_tilt is not None:
                R_WB = self._imu_tilt @ R_WB
        # sensor axes along the body's: R_W_S = R_WB; its angles are our ypr convention
        yaw, pitch, roll = Pose(np.zeros(3), R_WB).euler("ypr")
        g_S = R_WB.T @ np.array([0.0, 0.0, _GRAVITY])  # an accelerometer at rest reads +g up
        acc = [int(np.clip(round(a / _ACC_FULL_SCALE * 32768), -32768, 32767)) for a in g_S]
        data = bytearray()
        for frame in (witmotion.angle_frame(roll, pitch, yaw),
                      witmotion.frame(witmotion.ACCELERATION, (*acc, 2500))):
            f = bytearray(frame)
            s = self.settings
            if s.corrupt_frames and self._rng.random() < s.corrupt_frames:
                k = int(self._rng.integers(2, witmotion.FRAME_LENGTH))
                f[k] ^= int(self._rng.integers(1, 256))
                self.counters["imu_frames_corrupted"] += 1
            data += f
            self.counters["imu_frames"] += 1
        if self.settings.drop_bytes:
            keep = self._rng.random(len(data)) >= self.settings.drop_bytes
            self.counters["imu_bytes_dropped"] += int(len(data) - keep.sum())
            data = bytearray(b for b, k in zip(data, keep) if k)
        assert self._imu is not None
        sent = self._imu.write(bytes(data))
        self.counters["imu_bytes_unsent"] += len(data) - sent
