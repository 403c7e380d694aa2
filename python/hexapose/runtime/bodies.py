"""What the one real-time loop drives: one small interface, two bodies.

A `Body` is started at the source's first joint targets (`start`, the clock's origin still
provisional; a body with a `begin(t0)` is then told the origin the loop's ticks are timed from),
then once per control tick is sent the joint targets (`send`), catches up with the wall clock
and checks itself (`advance`: it raises `stops.Stop` on a fault its watchdog sees), and gives the
last measured attitude R_WB (`attitude`, or None). After each tick the loop's supervisor reads
what the body measures (`measure`: a `supervisor.Measurement`; `unmeasured` names what the body
does not measure, and why, so that the run can say which rules were not checked). On any stop
the loop calls `stop(code)`: no further target is sent, and a body that can switches torque
off when asked to. The same bodies serve `hexapose drive` and `hexapose run` (`loop.run_loop`).

- `SimBody`: MuJoCo in this process (`sim.SimRobot`, the virtual robot's real-time physics, on
  the flat ground or the `sim.ground` given), stepped to the clock the loop gives at each tick
  (the wall clock, or with `DriveSettings.sim_time` the controller's own: one control period a
  tick); the attitude is the simulated body's own, and `feet()` reads each foot's load; it
  measures everything the supervisor reads (attitude, height above the ground under its feet,
  position, the feet's loads), from the simulation's truth. With `sensor` (an `ImuSettings`, e.g.
  `sensor_settings("hardware-like", seed)`, the `paper-hardware` scenario's WT901-like sensor)
  the attitude the controller levels on is that sensor's reading (`sim.imu.ImuStream`: random
  bias of the seed, noise, 200 Hz sample and hold, 5 ms latency, 16-bit resolution), the truth
  stays what the supervisor measures and `true_attitude` gives; without it (the default) the
  attitude is the truth itself, bit for bit. `friction` sets the feet's and the ground's
  tangential friction coefficient (default the simulation's, 1).
- `HardwareBody`: the servo bus and the attitude sensor over the serial links, with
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
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from ..errors import HexaposeError
from ..pose import Pose
from ..robot import Robot
from ..hardware.dynamixel2_session import DynamixelSession
from ..hardware.errors import CommandCheckError
from ..hardware.dynamixel2_session import models_without_load
from ..hardware.foot_loads import foot_loads, joint_angles, joint_torques, loads_problem, stale_feet
from ..hardware.link import LinkError, LinkTimeoutError, SerialLink
from ..hardware.log import CsvLog, EventLog
from ..hardware.lx16a_session import Lx16aSession
from ..hardware.sensor import SensorReader
from ..hardware.session import ServoSession, SessionStop, id_list
from ..hardware.settings import RunSettings, link_for, run_mapping
from .stops import Stop
from .supervisor import Measurement

if TYPE_CHECKING:  # the simulation (mujoco) is imported only when a SimBody is made
    from ..hardware.calibration import CheckedCommands
    from ..sim.ground import GroundSettings
    from ..sim.imu import ImuSettings

__all__ = ["Body", "SimBody", "HardwareBody", "SENSORS", "sensor_settings"]

SENSORS = ("perfect", "hardware-like")
"""The simulated body's attitude sensors: the truth, or the `paper-hardware` scenario's."""


def sensor_settings(name: str, seed: int = 0, heading_drift_deg_s: float = 0.0) -> "ImuSettings | None":
    """The `ImuSettings` of sensor `name` (one of `SENSORS`; "paper-hardware" is the same as
    "hardware-like") with noise seed `seed` (>= 0) and a heading drifting at
    `heading_drift_deg_s` (a gyro without a magnetometer; 0: none), or None for the perfect one
    that does not drift."""
    from ..sim import ImuSettings

    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise HexaposeError(f"sensor seed must be an integer >= 0, got {seed!r}")
    if not (isinstance(heading_drift_deg_s, (int, float)) and math.isfinite(heading_drift_deg_s)):
        raise HexaposeError(f"sensor heading drift must be a finite number of deg/s, got {heading_drift_deg_s!r}")
    drift = (float(heading_drift_deg_s), 0.0, 0.0)
    if name == "perfect":
        return ImuSettings(drift_deg_s=drift) if heading_drift_deg_s else None
    if name not in ("hardware-like", "paper-hardware"):
        raise HexaposeError(f"sensor {name!r} is not one of {', '.join(SENSORS)} (or paper-hardware)")
    from ..scenario import load_scenario_file
    from ..scenarios import packaged_scenario_path

    preset = load_scenario_file(packaged_scenario_path("paper-hardware")).sensor
    return replace(preset, seed=seed, drift_deg_s=drift)


class Body(Protocol):
    name: str

    def start(self, q0: np.ndarray, events: EventLog, t0: float) -> None: ...
    # optional: def begin(self, t0: float) -> None, the clock's origin once started
    def send(self, q: np.ndarray, k: int) -> None: ...
    def advance(self, now: float) -> None: ...
    def attitude(self) -> np.ndarray | None: ...
    def measure(self) -> Measurement: ...
    unmeasured: dict[str, str]
    """what the body does not measure of `supervisor.QUANTITIES`, and why"""
    def stop(self, code: str) -> str: ...
    def close(self) -> None: ...
    def summary(self) -> dict[str, Any]: ...


class SimBody:
    """The simulated robot in real time, in process (module doc)."""

    name = "sim"
    unmeasured: dict[str, str] = {}
    """the simulation measures all the supervisor reads"""

    def __init__(self, robot: Robot, settle_s: float = 0.3, ground: "GroundSettings | None" = None,
                 sensor: "ImuSettings | None" = None, friction: float | None = None,
                 limb_collision: str = "terrain") -> None:
        import dataclasses

        from ..hardware.virtual import REALTIME_SIM
        from ..sim.robot import SimRobot

        self.robot = robot
        # flat unless a ramp, a step or stones rise (the drive's contact signal is on by default then)
        self.flat_ground = ground is None or ground.is_flat
        sim = REALTIME_SIM if ground is None else dataclasses.replace(REALTIME_SIM, ground=ground)
        if limb_collision != sim.limb_collision:
            sim = dataclasses.replace(sim, limb_collision=limb_collision)
        if friction is not None:
            try:
                sim = dataclasses.replace(sim, friction=(float(friction), *sim.friction[1:]))
            except (ValueError, TypeError) as exc:
                raise HexaposeError(f"friction: {exc}") from None
        self.sim = SimRobot(robot.spec, sim)
        self.friction = float(sim.friction[0])
        self.sensor = sensor
        self._stream: Any = None  # the sensor's live state (sim.imu.ImuStream), made at start
        self._friction_ticks = self._friction_at_cone = 0
        self._friction_peak = 0.0
        self._penetration: tuple[float, str, float] = (0.0, "", 0.0)  # depth m, geom, drive time s
        self.settle_s = settle_s
        self._wall0 = 0.0
        self._sim0 = 0.0
        self.steps = 0
        self.max_catchup = 0
        self._feet: tuple[float, np.ndarray, np.ndarray] | None = None  # (sim time, loads, contact x)
        self.start_pose()  # a start the ground cannot hold is refused here, before anything runs

    def start_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The body's start (p_WB, R_WB) in the simulation's world: the stance, on the ground
        under its feet. On a ramp whose bend is behind every foot the stance is turned rigidly
        about the bend (nose up), on a step ahead of every foot's edge it is raised; a stance
        whose feet are on different pieces of the ground (across the bend or the edge) is
        refused, as the controller's ground is one plane under its feet, and so is one on the
        stones (they start ahead of the feet, or end behind them)."""
        stance = self.robot.stance_pose
        p_WB, R_WB = stance.position.copy(), stance.rotation.copy()
        g = self.sim.settings.ground
        x_feet = self.robot.stance_footholds[:, 0]
        lo, hi = float(x_feet.min()), float(x_feet.max())
        if g.slope > 0.0 and hi > g.ramp_start:
            if lo <= g.ramp_start:
                raise HexaposeError(f"the stance's feet (x {lo:+.3f} to {hi:+.3f} m) are across the ramp's "
                                    f"bend at x = {g.ramp_start:g} m: start the ramp ahead of them "
                                    f"(ramp_start > {hi:.3f}) or behind them (< {lo:.3f})")
            c, s = math.cos(g.slope), math.sin(g.slope)
            R_y = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])  # nose up by the slope
            bend = np.array([g.ramp_start, 0.0, 0.0])
            p_WB, R_WB = bend + R_y @ (p_WB - bend), R_y @ R_WB
            x_feet = bend[0] + c * (x_feet - bend[0])
            lo, hi = float(x_feet.min()), float(x_feet.max())
        if g.step_height > 0.0 and hi >= g.step_start:
            if lo < g.step_start or g.slope > 0.0:
                raise HexaposeError(f"the stance's feet (x {lo:+.3f} to {hi:+.3f} m) are not all on one "
                                    f"piece of the ground (the step's edge at x = {g.step_start:g} m"
                                    f"{', a ramp' if g.slope > 0.0 else ''}): put the edge ahead of them "
                                    f"(step_start > {hi:.3f})")
            p_WB = p_WB + np.array([0.0, 0.0, g.step_height])
        if g.stones_height > 0.0 and not (hi < g.stones_start or lo >= g.stones_start + g.stones_length):
            raise HexaposeError(f"the stance's feet (x {lo:+.3f} to {hi:+.3f} m) are on the stones (x "
                                f"{g.stones_start:g} to {g.stones_start + g.stones_length:g} m): start them "
                                f"ahead of the feet (stones_start > {hi:.3f}) or behind them")
        return p_WB, R_WB

    def start(self, q0: np.ndarray, events: EventLog, t0: float) -> None:
        p_WB, R_WB = self.start_pose()
        self._feet = None  # a body started again (serve's restarts) reads its feet afresh
        self._friction_ticks = self._friction_at_cone = 0
        self._friction_peak = 0.0
        self._penetration = (0.0, "", 0.0)
        self.sim.reset(q0, p_WB, R_WB)
        self.sim.settle(self.settle_s)  # the feet take the weight before the clock starts
        if self.sensor is not None:
            from ..sim.imu import ImuStream

            self._stream = ImuStream(self.sensor)
            self._stream.observe(self.sim.time, self.sim.body_rotation())
        self.start_position = self.sim.body_position().copy()
        self._wall0 = t0
        self._sim0 = self.sim.time
        events.write({"event": "sim_start", "position_m": self.start_position.tolist(),
                      "timestep_s": self.sim.timestep, "settled_s": self.settle_s})

    def send(self, q: np.ndarray, k: int) -> None:
        self.sim.command(q)

    def advance(self, now: float) -> None:
        dt = self.sim.timestep
        # (+1e-9: a clock that is a whole number of physics steps, the simulated one, is not
        # floored one step short by round-off)
        due = int((now - self._wall0) / dt + 1e-9) - int(round((self.sim.time - self._sim0) / dt))
        if due > 0:
            if self._stream is None:
                self.sim.step(due)
            else:
                # the sensor sees every physics step (its latency and output instants are
                # finer than a control tick)
                for _ in range(due):
                    self.sim.step(1)
                    self._stream.observe(self.sim.time, self.sim.body_rotation())
            self.steps += due
            self.max_catchup = max(self.max_catchup, due)
            self.sim.check_stable("while driving")
            self._hard_ground_stats()

    FRICTION_AT_CONE = 0.95
    """A loaded foot using at least this share of its friction cone is at the cone (sliding or
    about to)."""

    def _hard_ground_stats(self) -> None:
        """Once a tick: the feet at the friction cone (the share of loaded-foot ticks, a foot
        loaded above 1 N, at `FRICTION_AT_CONE`), and on a ramp or step the deepest a leg or the
        body went into it."""
        sim = self.sim
        loads = self.feet()[0]
        loaded = loads > 1.0
        if loaded.any():
            use = sim.foot_friction_use()
            self._friction_ticks += int(loaded.sum())
            self._friction_at_cone += int(np.sum(loaded & (use >= self.FRICTION_AT_CONE)))
            self._friction_peak = max(self._friction_peak, float(use[loaded].max()))
        if sim.limb_geom_ids.size:
            depth, geom = sim.limb_terrain_penetration()
            if depth > self._penetration[0]:
                self._penetration = (depth, geom, sim.time - self._sim0)

    def attitude(self) -> np.ndarray | None:
        """R_WB as the body's sensor reads it: the truth (perfect sensor) or `sensor`'s reading."""
        if self._stream is None:
            return self.sim.body_rotation()
        return self._stream.reading(self.sim.time)

    def true_attitude(self) -> np.ndarray:
        """R_WB, the simulation's truth (what a perfect sensor reads)."""
        return self.sim.body_rotation()

    def position(self) -> np.ndarray:
        return self.sim.body_position()

    def feet(self) -> tuple[np.ndarray, np.ndarray]:
        """Each foot's load along the ground's normal (n_legs,) N, and its contact point's x
        in the simulation's world (n_legs,) m, NaN off the ground; of the last physics step."""
        # read once per physics state: the contact signal, the feet's log and the supervisor
        # all ask after the same step
        if self._feet is None or self._feet[0] != self.sim.time:
            c = self.sim.foot_contacts()
            self._feet = (self.sim.time, c.normal_force.copy(), c.p_WA[:, 0].copy())
        return self._feet[1].copy(), self._feet[2].copy()

    def measure(self) -> Measurement:
        """The truth after the last physics step: the body's attitude and x, y in the
        simulation's world, its COG's height above the ground under it (vertically, above the
        mean height of the ground under its feet: the ground the feet stand on, as the
        controller's height is above the plane of its feet; on a 10 deg ramp the sway's few cm
        between the COG and the feet's centre make 5 mm of it), and the feet's loads."""
        sim = self.sim
        p = sim.body_position()
        g = sim.settings.ground
        if g.is_flat:
            ground_z = 0.0
        else:
            feet = sim.data.geom_xpos[sim.foot_geom_ids]
            heights = [g.height_at(x, y) for x, y in feet[:, :2].tolist()]
            ground_z = sum(heights) / len(heights)
        return Measurement(attitude=sim.body_rotation(), height=float(p[2]) - ground_z,
                           position=p[:2].copy(), loads=self.feet()[0])

    def stop(self, code: str) -> str:
        return "hold (the simulated servos keep the last target)"

    def close(self) -> None:
        pass

    def summary(self) -> dict[str, Any]:
        p = self.sim.body_position()
        return {"body": "sim", "sim_time_s": self.sim.time - self._sim0, "physics_steps": self.steps,
                "max_catchup_steps": self.max_catchup, "start_position_m": self.start_position.tolist(),
                "final_position_m": p.tolist(),
                "moved_m": (p - self.start_position).tolist(),
                "friction": self.friction,
                "friction_at_cone_share": (self._friction_at_cone / self._friction_ticks
                                           if self._friction_ticks else 0.0),
                "friction_use_peak": self._friction_peak,
                "limb_collision": self.sim.settings.limb_collision,
                "limb_terrain_penetration_m": self._penetration[0],
                "limb_terrain_penetration_geom": self._penetration[1],
                "limb_terrain_penetration_t_s": self._penetration[2],
                "sensor": "perfect" if self.sensor is None else dataclasses_asdict(self.sensor)}


def dataclasses_asdict(x: Any) -> dict[str, Any]:
    import dataclasses

    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in dataclasses.asdict(x).items()}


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
        Position and the sensor's attitude (level without a sensor), `hardware.foot_loads`;
        NaN for a foot whose servos were not heard from yet or not within the watchdog (a load
        that old is no load: the supervisor counts it unloaded, the controller holds the foot's
        last and does not press or rise it on that, and the watchdog stops the run); None on a bus that reports no load. For drive
        --loads (the controller's per-foot load input) and the supervisor's `unloaded`."""
        bus = self.bus
        if not self.read_loads or not isinstance(bus, DynamixelSession):
            return None
        q = joint_angles(bus.present_ticks, self.mapping)
        tau = joint_torques(bus.present_load, self.mapping, self.robot.spec.servo.max_torque)
        R_WB = self.attitude()
        loads = np.array(foot_loads(self.robot, np.eye(3) if R_WB is None else R_WB, q, tau), dtype=np.float64)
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
        return {"body": "hardware", "servo": {"protocol": s.servo, "port": s.servo_port, "baud": s.baud_rate,
                                              "calibration_is_default": self.calibration_is_default},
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
