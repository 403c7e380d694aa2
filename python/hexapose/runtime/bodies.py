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
  tangential friction coefficient (default the simulation's, 1). `load_source` "servos" gives
  the controller the feet's loads a real robot would estimate from its servos instead of the
  contact forces (`foot_loads`); the robot file's `[servo] goal_profile = "linear"` moves each
  servo's setpoint to its goal at a constant speed over the tick (`send`, `advance`).
- `HardwareBody` (`runtime.hardware_body`): the real robot over its serial links.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from ..errors import HexaposeError
from ..robot import Robot
from ..hardware.log import EventLog
from .servo_readings import ServoReadings
from .supervisor import Measurement

if TYPE_CHECKING:  # the simulation (mujoco) is imported only when a SimBody is made
    from ..sim.ground import GroundSettings
    from ..sim.imu import ImuSettings

__all__ = ["Body", "SimBody", "LOAD_SOURCES", "SENSORS", "sensor_settings"]

LOAD_SOURCES = ("contacts", "servos")
"""What the simulated body's `foot_loads` gives the controller: the contact forces (the truth),
or the estimate a real robot makes from its servos' torques (`SimBody.foot_loads`)."""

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
                 limb_collision: str = "terrain", load_source: str = "contacts",
                 servos_per_tick: int = 0) -> None:
        import dataclasses

        from ..hardware.virtual import REALTIME_SIM
        from ..sim.robot import SimRobot

        if load_source not in LOAD_SOURCES:
            raise HexaposeError(f"load_source must be one of {', '.join(LOAD_SOURCES)}, got {load_source!r}")
        self.robot = robot
        self.load_source = load_source
        # the simulated servos read as a bus reads them (`load_source` "servos"): every servo a
        # tick, or `servos_per_tick` in turn (a heartbeat's share)
        if servos_per_tick and load_source != "servos":
            raise HexaposeError("servos_per_tick is how the simulated servos are read: it needs load_source \"servos\"")
        try:
            self._readings = ServoReadings(robot, servos_per_tick) if load_source == "servos" else None
        except ValueError as exc:
            raise HexaposeError(str(exc)) from None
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
        # [servo] goal_profile "linear" (else "step": each goal at once): the goal the setpoint
        # moves from and to, and whether the next `advance` moves it
        self._linear = robot.spec.servo.goal_profile == "linear"
        self._goal_from = self._goal = np.zeros((robot.n_legs, 3))
        self._ramp = False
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
        if self._readings is not None:
            self._readings.reset()
        self._friction_ticks = self._friction_at_cone = 0
        self._friction_peak = 0.0
        self._penetration = (0.0, "", 0.0)
        self.sim.reset(q0, p_WB, R_WB)
        if self._linear:
            self._goal_from, self._goal, self._ramp = q0.copy(), np.array(q0, dtype=np.float64), False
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
        if not self._linear:  # the goal at once
            self.sim.command(q)
            return
        # "linear": from the last goal to this one over the steps to the next tick (`advance`)
        self._goal_from, self._goal, self._ramp = self._goal, np.array(q, dtype=np.float64), True

    def advance(self, now: float) -> None:
        dt = self.sim.timestep
        # (+1e-9: a clock that is a whole number of physics steps, the simulated one, is not
        # floored one step short by round-off)
        due = int((now - self._wall0) / dt + 1e-9) - int(round((self.sim.time - self._sim0) / dt))
        if due > 0:
            ramp, self._ramp = self._ramp, False
            if not ramp and self._stream is None:
                self.sim.step(due)
            else:
                # step by step: a goal that glides moves its setpoint to the goal at a constant
                # speed over this tick's steps (as a DYNAMIXEL's time-based profile of one
                # period), and the sensor sees every physics step (its latency and output
                # instants are finer than a control tick)
                rate = (self._goal - self._goal_from) / due if ramp else None
                for m in range(1, due + 1):
                    if ramp:
                        self.sim.command(self._goal_from + rate * m if m < due else self._goal)
                    self.sim.step(1)
                    if self._stream is not None:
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

    def foot_loads(self) -> np.ndarray:
        """(n_legs,) N: each foot's load as the controller is given it (drive --loads): with
        `load_source` "contacts" the simulated contact forces (`feet`, the truth); with "servos"
        what a real robot's `HardwareBody.foot_loads` makes of its servos' Present Load: the
        simulated servos' torques as Present Load reports them (`hardware.foot_loads.present_load`:
        0.1 % of `[servo] max_torque`) with its joint's angle and velocity, through the static
        model at the sensor's attitude, the rotors' inertia taken off
        with the joints' accelerations between two velocity readings (`hardware.foot_loads`;
        docs/hardware.md, "The estimate in simulated time"); every servo read every tick, or
        `servos_per_tick` in turn as a heartbeat reads them (`servo_readings.ServoReadings`).
        The supervisor judges the truth either way (`measure`)."""
        if self._readings is None:
            return self.feet()[0]
        sim = self.sim
        self._readings.read(sim.time, sim.joint_angles(), sim.joint_torques(), sim.joint_velocities())
        return self._readings.loads(self.attitude())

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
                "sensor": "perfect" if self.sensor is None else dataclasses_asdict(self.sensor),
                # (said only where the controller's loads were not the contact forces, so that
                # every earlier run's summary stays as it was)
                **({"load_source": self.load_source, "servos_per_tick": self._readings.per_tick}
                   if self._readings is not None else {})}


def dataclasses_asdict(x: Any) -> dict[str, Any]:
    import dataclasses

    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in dataclasses.asdict(x).items()}
