"""Run the experiment: plan, solve, simulate and measure each foot correction.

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
"""

from __future__ import annotations

import dataclasses
import datetime
import math
import pathlib
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from ..errors import HexaposeError
from ..files import folder_name_part
from ..limits import check_samples, check_sim_steps
from ..outputs import new_run_folder, removed_if_left_empty
from ..progress import progress_bar
from ..robot import Robot, check_corrections
from ..robot_file import FootSpec
from ..scenario import Scenario, load_scenario_file, plan_for
from ..scenarios import DEFAULT_SCENARIO, packaged_scenario_path
from ..sim import Imu, SettleReport, SimRobot, UnstableSimulationError
from ..recording import Recording
from ..sim.playback import CONTACT_PERIOD_S, feedforward_velocity, play, recording_of
from ..trajectory import Trajectory

__all__ = ["Recording", "ExperimentResult", "run", "simulate_correction",
           "point_foot_robot", "REFERENCE_CORRECTION", "MAX_SNAPSHOTS",
           "CONTACT_PERIOD_S", "SNAPSHOT_PERIOD_S", "default_scenario"]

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
                        sensor_run: int = 0, sag: bool = False) -> Recording:
    """Solve `trajectory` with `correction` and play it on a fresh simulated robot (with
    `sag`, the joint targets carry the sag feed-forward, `Robot.sag_deflections`, every foot
    down);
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
                         sag: bool = False) -> Recording:
    wall0 = time.perf_counter()
    motion = scenario.motion
    q = robot.solve_trajectory(trajectory, correction=correction)  # (N, n_legs, 3) rad
    if sag:
        q = q + robot.sag_deflections(trajectory.positions, trajectory.rotations, q, np.ones(q.shape[:2], dtype=bool))
    times_plan = trajectory.times
    N = len(times_plan)
    qd = feedforward_velocity(q, times_plan)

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


# --- the run -------------------------------------------------------------------------------


@dataclass(eq=False)
class ExperimentResult:
    """What `run` returns: the run folder, the metrics (as in metrics.json), and for a sweep
    the result of every grid point."""

    out: pathlib.Path
    metrics: dict[str, Any]
    logs: dict[str, Recording] = field(default_factory=dict, repr=False)
    """Per correction, the raw measurements (empty for a sweep)."""
    reference: Recording | None = field(default=None, repr=False)
    """The point-foot reference run (None for a sweep or a point-foot robot)."""
    points: list["ExperimentResult"] = field(default_factory=list, repr=False)
    """A sweep's grid points, in order (empty for a single run)."""
    wall_time_s: float = 0.0
    """s of wall clock for the whole run, figures included (not in the metrics)."""
    timing: dict[str, float] = field(default_factory=dict)
    """s of wall clock per phase (simulation, figures, files); not in the metrics."""

    def summary(self):
        """A rich Table fitting one screen."""
        from .report import summary_table, sweep_summary_table

        if "sweep" in self.metrics:
            return sweep_summary_table(self.metrics)
        if "seeds" in self.metrics:
            from .seeds import seeds_summary_table

            return seeds_summary_table(self.metrics)
        return summary_table(self.metrics, self.wall_time_s)


def _default_out(scenario: Scenario, robot: Robot, suffix: str = "") -> pathlib.Path:
    """Create the default run folder, `runs/<scenario>-<robot><suffix>-<UTC stamp>[-N]`, a new
    one even for two runs started in the same second (`outputs.new_run_folder`)."""
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    return new_run_folder(pathlib.Path("runs") / f"{folder_name_part(scenario.name)}-"
                          f"{folder_name_part(robot.name)}{suffix}-{stamp}")


def run_single(robot: Robot, scenario: Scenario, out: pathlib.Path, corrections: list[str],
               progress=None, label: str = "", sag: bool = False) -> ExperimentResult:
    """One run into `out` (created); `progress` is a rich Progress or None; `sag`: every
    correction's joint targets, and the point-foot reference's, carry the sag feed-forward."""
    from ..figures import run_figures
    from ..report import run_warnings
    from .figures import snapshots_figure
    from .metrics import compute_metrics
    from .report import write_run_folder

    wall0 = time.perf_counter()
    # before the run folder exists; the point-foot reference is one more recording
    check_run_size(scenario, len(corrections) + 1)
    out.mkdir(parents=True, exist_ok=True)
    _, _, trajectory = plan_for(robot, scenario)
    n_samples = len(trajectory) + int(round(scenario.motion.hold / scenario.motion.control_period))
    logs: dict[str, Recording] = {}
    for j, c in enumerate(corrections):
        task = None
        if progress is not None:
            task = progress.add_task(f"{label}{c:>9}", total=n_samples)
        advance = (lambda k, task=task: progress.update(task, advance=k)) if task is not None else None
        logs[c] = simulate_correction(robot, scenario, trajectory, c, advance, sensor_run=j, sag=sag)
    reference = None
    point_robot = point_foot_robot(robot)
    if point_robot is not None:
        task = None
        if progress is not None:
            task = progress.add_task(f"{label}{'point ref':>9}", total=n_samples)
        advance = (lambda k, task=task: progress.update(task, advance=k)) if task is not None else None
        reference = simulate_correction(point_robot, scenario, trajectory, REFERENCE_CORRECTION, advance,
                                        sensor_run=len(corrections), sag=sag)
    t_sim = time.perf_counter()
    metrics = compute_metrics(robot, scenario, logs, reference)
    figures = run_figures(out, robot, logs, metrics, scenario.sim.friction[0])
    t_fig = time.perf_counter()
    figures["snapshots"] = snapshots_figure(out / "snapshots.png", robot, logs)
    t_snap = time.perf_counter()
    metrics["figures"] = figures
    metrics["warnings"] = run_warnings(metrics, robot)  # also at the top of report.md
    write_run_folder(out, robot, scenario, logs, metrics, t_snap - wall0, reference)
    t_end = time.perf_counter()
    timing = {"simulation_s": t_sim - wall0, "attitude_figure_s": t_fig - t_sim,
              "snapshots_s": t_snap - t_fig, "files_s": t_end - t_snap, "total_s": t_end - wall0}
    return ExperimentResult(out=out, metrics=metrics, logs=logs, reference=reference,
                            wall_time_s=t_end - wall0, timing=timing)


def run(robot: Robot | None = None, scenario: Scenario | None = None,
        out: pathlib.Path | str | None = None, sweep: tuple[str, list[Any]] | None = None,
        corrections: list[str] | None = None, progress: bool = True, seeds: int | None = None,
        grid: list[tuple[str, list[Any]]] | None = None, sag: bool = False) -> ExperimentResult:
    """Run the experiment and write the run folder.

    robot: default `Robot.default()`; scenario: default the packaged `paper`;
    out: the run folder, default `runs/<scenario>-<robot>-<UTC timestamp>`;
    sweep: (key, values), e.g. ("foot_radius", ["0", "0.005", "0.01"]), see `SWEEP_KEYS`;
    corrections: default the scenario's; progress: a rich progress bar on a terminal;
    seeds: repeat over this many sensor seeds, every reduction with a confidence interval
    (`seeds.py`), over the grid of every combination of `grid`'s (key, values) (or `sweep`);
    sag: the servos' sag compensated (docs/controller.md, "Sag compensation"; a single run
    only).
    Raises HexaposeError on bad arguments (unknown correction, sweep key or value).
    """
    from .sweep import parse_sweep, run_sweep

    robot = Robot.default() if robot is None else robot
    scenario = default_scenario() if scenario is None else scenario
    chosen = check_corrections(corrections, default=scenario.motion.corrections)
    check_run_size(scenario, len(chosen))  # a simulation too long fails before any folder or work
    parsed = parse_sweep(sweep) if sweep is not None else None  # fail before any work
    if seeds is not None:
        from .seeds import run_seeds

        parsed_grid = [parse_sweep(g) for g in (grid or [])] + ([parsed] if parsed else [])
        made = _default_out(scenario, robot, f"-seeds{seeds}") if out is None else None
        with removed_if_left_empty(made), progress_bar(progress and sys.stderr is not None) as bar:
            return run_seeds(robot, scenario, pathlib.Path(out if out is not None else made), seeds, chosen,
                             parsed_grid, bar)
    if grid:
        raise HexaposeError("grid needs seeds (one sweep key at a time otherwise: sweep=)")
    if sag and (parsed is not None or seeds is not None):
        raise HexaposeError("sag compensation is for a single run, not a sweep or seeds")
    made = _default_out(scenario, robot, f"-sweep-{parsed[0]}" if parsed else "") if out is None else None
    out = pathlib.Path(out if out is not None else made)
    with removed_if_left_empty(made), progress_bar(progress and sys.stderr is not None) as bar:
        if parsed is not None:
            return run_sweep(robot, scenario, out, parsed, chosen, bar)
        return run_single(robot, scenario, out, chosen, bar, sag=sag)
