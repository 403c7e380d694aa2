"""One run of the experiment into its folder: every correction and the point-foot reference
simulated (side by side, `simulation.simulate_all`), measured, drawn and written."""

from __future__ import annotations

import pathlib
import time

from ..figures import run_figures
from ..recording import Recording
from ..report import run_warnings
from ..robot import Robot
from ..scenario import Scenario, plan_for
from .figures import snapshots_figure
from .metrics import compute_metrics
from .report import write_run_folder
from .result import ExperimentResult
from .simulation import REFERENCE_CORRECTION, Simulation, check_run_size, point_foot_robot, simulate_all

__all__ = ["run_single"]


def run_single(robot: Robot, scenario: Scenario, out: pathlib.Path, corrections: list[str],
               progress=None, label: str = "", sag: bool = False,
               workers: int | None = None) -> ExperimentResult:
    """One run into `out` (created); `progress` is a rich Progress or None; `sag`: every
    correction's joint targets, and the point-foot reference's, carry the sag feed-forward;
    `workers`: processes for the simulations (default one per core, `simulate_all`)."""
    wall0 = time.perf_counter()
    # before the run folder exists; the point-foot reference is one more recording
    check_run_size(scenario, len(corrections) + 1)
    out.mkdir(parents=True, exist_ok=True)
    _, _, trajectory = plan_for(robot, scenario)
    n_samples = len(trajectory) + int(round(scenario.motion.hold / scenario.motion.control_period))
    jobs = [Simulation(robot.spec, scenario, c, sensor_run=j, sag=sag) for j, c in enumerate(corrections)]
    names = [f"{c:>9}" for c in corrections]
    point_robot = point_foot_robot(robot)
    if point_robot is not None:
        jobs.append(Simulation(point_robot.spec, scenario, REFERENCE_CORRECTION,
                               sensor_run=len(corrections), sag=sag))
        names.append(f"{'point ref':>9}")
    advance = None
    if progress is not None:
        tasks = [progress.add_task(f"{label}{name}", total=n_samples) for name in names]
        advance = lambda i, k: progress.update(tasks[i], advance=k)  # noqa: E731
    played = simulate_all(jobs, workers, advance, trajectory)
    logs: dict[str, Recording] = dict(zip(corrections, played))
    reference = played[len(corrections)] if point_robot is not None else None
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
