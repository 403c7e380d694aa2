"""One correction of the experiment simulated, and a run's simulations side by side.

Per correction (docs/experiment.md, MATH.md section 6):
1. q (N, n_legs, 3) rad = `robot.solve_trajectory(plan(start, goal, ...), correction=c)`;
   feed-forward joint velocities qd = `np.gradient(q, t)`: second-order central
   differences at the control instants, first-order one-sided at the two ends (so the
   linear profile's start velocity is commanded at once, as the paper's servos see it).
2. A fresh `SimRobot`: reset at the start pose with q[0], settle `motion.settle` s holding
   q[0], play q at the control rate (the servo setpoint between two commands as
   `[sim] servo_setpoint` says, `sim/playback.py`), then hold q[-1] (zero velocity) for
   `motion.hold` s.
3. Sampled at every control instant t_k (s from the start of the motion), before the
   command of t_k is applied: body position and rotation (MuJoCo state, exact at t_k), the
   IMU reading (the scenario's noise model, seeded), measured joint angles, and the servo
   torques of the step that ended at t_k. Every `CONTACT_PERIOD_S` the foot contacts
   (costly) and each foot's slip velocity are read as well.
4. The point-foot reference: unless the robot already has point feet, the same plan is
   solved and played in the same way on the robot with point feet (`point_foot_robot`),
   the floor the floor-referenced reductions are measured from (metrics.py).

Each simulation depends on its inputs only (a fresh SimRobot, the sensor seeded by the
scenario and the run's index), so `simulate_all` plays a run's simulations side by side in
worker processes (`workers.py`), one per core, and returns them in the order they were asked
for: the same recordings, bit for bit, as one after another (tested).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from ..errors import HexaposeError
from ..limits import check_samples, check_sim_steps
from ..robot import Robot, sag_of
from ..robot_file import FootSpec, RobotSpec
from ..scenario import Scenario, load_scenario_file, plan_for
from ..scenarios import DEFAULT_SCENARIO, packaged_scenario_path
from ..sim import Imu, SimRobot, UnstableSimulationError
from ..recording import Recording
from ..sim.playback import CONTACT_PERIOD_S, feedforward_velocity, play, recording_of
from ..trajectory import Trajectory
from .workers import Workers, worker_count, worker_progress

__all__ = ["Recording", "simulate_correction", "point_foot_robot", "REFERENCE_CORRECTION",
           "MAX_SNAPSHOTS", "CONTACT_PERIOD_S", "SNAPSHOT_PERIOD_S", "default_scenario",
           "check_run_size", "Simulation", "simulate_all", "simulate_in_worker"]

SNAPSHOT_PERIOD_S = 0.5
"""s, the paper's Figure 5 shows the robot this often."""
MAX_SNAPSHOTS = 15
"""The most snapshots a run keeps for snapshots.png; a longer motion spreads them evenly over
it. Why: the figure is one mosaic of 320 x 240 px frames, and a 1000 s motion at 0.5 s would be
2000 of them, an image 100 000 px tall whose drawing took 20 GB of memory (measured)."""
REFERENCE_CORRECTION = "none"
"""The point-foot reference is solved with this; with point feet every correction gives the
same joint angles (tested), so the choice does not matter."""


def default_scenario() -> Scenario:
    """The packaged `paper` scenario."""
    return load_scenario_file(packaged_scenario_path(DEFAULT_SCENARIO))


def point_foot_robot(robot: Robot) -> Robot | None:
    """`robot` with point feet, everything else the same (the reference of the
    floor-referenced reductions); None when its feet are points already."""
    spec = robot.spec
    if spec.foot.shape == "point":
        return None
    note = "# the point-foot reference of this robot: [foot] replaced by a point foot\n"
    return Robot(dataclasses.replace(spec, foot=FootSpec(shape="point", radius=0.0),
                                     text=note + spec.text))


def _snapshot_every(n_motion: int, period: float) -> int:
    """Samples between snapshots: every `SNAPSHOT_PERIOD_S`, fewer if that makes more than
    `MAX_SNAPSHOTS` over the motion's `n_motion` samples."""
    every = max(1, int(round(SNAPSHOT_PERIOD_S / period)))
    return max(every, math.ceil(n_motion / MAX_SNAPSHOTS))


def check_run_size(scenario: Scenario, n_corrections: int = 1) -> None:
    """Refuse (`LimitError`) a scenario whose simulation would take more than
    `MAX_SIM_STEPS` physics steps per correction, or whose `n_corrections` recordings, all
    kept until the run folder is written (about 2 kB a sample each, measured), would hold more
    than `MAX_SAMPLES` samples; and (`HexaposeError`) one whose motion is shorter than a
    control period; before anything is planned or simulated."""
    m = scenario.motion
    if m.duration < m.control_period:
        raise HexaposeError(f"scenario {scenario.name!r}: motion.duration {m.duration:g} s is shorter than one "
                            f"control period ({m.control_period:g} s at motion.control_rate {m.control_rate:g} "
                            "Hz): the servos would be sent the goal at once; make it at least one period")
    check_sim_steps(f"scenario {scenario.name!r}: motion.settle + motion.duration + motion.hold per correction",
                    m.settle + m.duration + m.hold, scenario.sim.timestep)
    recordings = "the recording" if n_corrections == 1 else f"the {n_corrections} corrections' recordings"
    check_samples(f"scenario {scenario.name!r}: {recordings} of motion.duration + motion.hold at "
                  f"motion.control_rate {m.control_rate:g} Hz",
                  n_corrections * ((m.duration + m.hold) * m.control_rate + 1),
                  "shorten the motion or the hold, lower motion.control_rate, or run fewer corrections")


def simulate_correction(robot: Robot, scenario: Scenario, trajectory: Trajectory,
                        correction: str,
                        on_progress: Callable[[int], None] | None = None,
                        sensor_run: int = 0, sag: bool | None = None) -> Recording:
    """Solve `trajectory` with `correction` and play it on a fresh simulated robot (with
    `sag`, or with None when the robot file's `[controller.sag] compensate` says so
    (`sag_of`), the joint targets carry the sag feed-forward, `Robot.sag_deflections`, every
    foot down);
    `sensor_run` numbers the run for the sensor's noise (`Imu.measure_series`).
    Raises `UnstableSimulationError` naming the correction if the simulation goes unstable."""
    check_run_size(scenario)
    try:
        return _simulate_correction(robot, scenario, trajectory, correction, on_progress, sensor_run, sag)
    except UnstableSimulationError as exc:
        settle = scenario.motion.settle
        raise UnstableSimulationError(f"correction {correction!r}: {exc} (the motion starts at t = {settle:g} s, "
                                      "after settling)", time_s=exc.time_s) from None


def _simulate_correction(robot: Robot, scenario: Scenario, trajectory: Trajectory, correction: str,
                         on_progress: Callable[[int], None] | None, sensor_run: int,
                         sag: bool | None = None) -> Recording:
    wall0 = time.perf_counter()
    motion = scenario.motion
    q = robot.solve_trajectory(trajectory, correction=correction)  # (N, n_legs, 3) rad
    times_plan = trajectory.times
    N = len(times_plan)
    # the servos' velocity reference is the kinematics' (docs/controller.md, "Sag compensation"):
    # the deflection is held by the servo's stiffness, the joint does not move with it
    qd = feedforward_velocity(q, times_plan)
    if sag_of(robot, sag):
        q = q + robot.sag_deflections(trajectory.positions, trajectory.rotations, q, np.ones(q.shape[:2], dtype=bool))

    sim = SimRobot(robot.spec, scenario.sim)
    start = trajectory.pose(0)
    sim.reset(q[0], start.position, start.rotation)
    settle = sim.settle(motion.settle)
    t_motion0 = sim.time

    period = motion.control_period
    n_hold = int(round(motion.hold / period))
    times = np.concatenate([times_plan, times_plan[-1] + period * np.arange(1, n_hold + 1)])
    # the sensor reads the recorded motion afterwards (it cannot act on the motion, and its
    # rate and latency need the motion's history): the exact Imu() during the play
    played = play(sim, Imu(), q, qd, times_plan, n_hold, scenario.physics_steps_per_control,
                  contact_every=max(1, int(round(CONTACT_PERIOD_S / period))),
                  snapshot_every=_snapshot_every(N, period), on_progress=on_progress)

    R_WB_imu = Imu(scenario.sensor).measure_series(played.sim_times, played.R_WB, run=sensor_run)
    return recording_of("experiment", correction, played, times, trajectory.positions,
                        trajectory.euler("paper"), q, qd, t_motion0, settle, sim.warnings(),
                        R_WB_imu=R_WB_imu, mjcf=sim.mjcf, wall_time_s=time.perf_counter() - wall0)


# --- a run's simulations, side by side -----------------------------------------------------


@dataclass(frozen=True)
class Simulation:
    """One simulation of a run, as a worker process receives it: `correction` on the robot
    of `spec` in `scenario` (planned there with `plan_for`), read by the sensor as run
    `sensor_run`; `sag` as `simulate_correction`'s; `snapshots` False drops the snapshot
    frames (for runs that draw none)."""

    spec: RobotSpec
    scenario: Scenario
    correction: str
    sensor_run: int = 0
    sag: bool | None = None
    snapshots: bool = True


def _simulate(job: Simulation, trajectory: Trajectory | None,
              on_progress: Callable[[int], None] | None) -> Recording:
    robot = Robot(job.spec)
    if trajectory is None:
        _, _, trajectory = plan_for(robot, job.scenario)
    log = simulate_correction(robot, job.scenario, trajectory, job.correction, on_progress,
                              sensor_run=job.sensor_run, sag=job.sag)
    if not job.snapshots:
        log = dataclasses.replace(log, snapshot_index=log.snapshot_index[:0],
                                  snapshot_qpos=log.snapshot_qpos[:0])
    return log


def simulate_in_worker(index: int, job: Simulation) -> Recording:
    """`job` in a worker process (`Workers.submit`), its progress reported under `index`."""
    return _simulate(job, None, worker_progress(index))


def simulate_all(jobs: Sequence[Simulation], workers: int | None = None,
                 progress: Callable[[int, int], None] | None = None,
                 trajectory: Trajectory | None = None,
                 on_done: Callable[[], None] | None = None) -> list[Recording]:
    """The recordings of `jobs`, in their order: in `workers` processes side by side (default
    `worker_count`), or in this one when that is 1. `progress(i, k)`: job i played k more
    samples; `on_done()`: one more job finished. `trajectory`: every job's plan, when the
    caller has it (used in this process only; a worker plans its own, the same). A job's error
    is raised as one after another would have raised it: the first failing job's, once every
    job before it has finished; Ctrl-C or an error stops the workers (none is left running)
    before it propagates."""
    n = worker_count(len(jobs)) if workers is None else max(1, min(workers, len(jobs)))
    if n <= 1:
        results = []
        for i, job in enumerate(jobs):
            results.append(_simulate(job, trajectory, None if progress is None else
                                     (lambda k, i=i: progress(i, k))))
            if on_done is not None:
                on_done()
        return results
    with Workers(n, progress) as pool:
        pending = [pool.submit(simulate_in_worker, i, job, on_done=on_done) for i, job in enumerate(jobs)]
        # in order: the first failing job's error, raised once every job before it has finished
        return [pool.result(p) for p in pending]
