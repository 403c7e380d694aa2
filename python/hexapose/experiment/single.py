"""One run of the experiment into its folder: every correction and the point-foot reference
simulated, measured, drawn and written.

On several cores the pieces that do not depend on each other run side by side (`workers.py`):
the simulations, one per worker; the figures that need the corrections' runs alone
(snapshots.png, joints.png, feet.png) while the point-foot reference plays; the exports
(timeseries.csv and log.npz, log.mcap) while this process draws attitude.png and writes
metrics.json and report.md. Every file is the same, bit for bit, as one piece after another
(tested); the files are written into a hidden folder and moved into the run folder at the end,
so that a failing worker or Ctrl-C leaves it as it was. On one core they run one after another,
in this process."""

from __future__ import annotations

import contextlib
import os
import pathlib
import shutil
import signal
import stat
import tempfile
import threading
import time
from typing import Any, Iterator

from ..figures import figure_correction, run_figure, run_figure_names, run_figures
from ..recording import Recording
from ..report import run_warnings
from ..robot import Robot
from ..robot_file import RobotSpec
from ..scenario import Scenario, plan_for
from .figures import snapshots_figure
from .metrics import compute_metrics
from .report import write_exports, write_run_folder
from .result import ExperimentResult
from .simulation import (REFERENCE_CORRECTION, Simulation, check_run_size, point_foot_robot, simulate_all,
                         simulate_in_worker)
from .workers import Workers, worker_count

__all__ = ["run_single"]


def run_single(robot: Robot, scenario: Scenario, out: pathlib.Path, corrections: list[str],
               progress=None, label: str = "", sag: bool | None = None,
               workers: int | None = None) -> ExperimentResult:
    """One run into `out` (created); `progress` is a rich Progress or None; `sag`: every
    correction's joint targets, and the point-foot reference's, carry the sag feed-forward
    (None: as the robot file says, `sag_of`);
    `workers`: processes side by side (default one per core, `workers.worker_count`; 1: all
    in this process)."""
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
    n = worker_count(len(jobs)) if workers is None else max(1, min(workers, len(jobs)))
    if n <= 1:
        played = simulate_all(jobs, 1, advance, trajectory)
        logs, reference = _split(corrections, played, point_robot)
        t_sim = time.perf_counter()
        metrics = compute_metrics(robot, scenario, logs, reference)
        figures = run_figures(out, robot, logs, metrics, scenario.sim.friction[0])
        t_fig = time.perf_counter()
        figures["snapshots"] = snapshots_figure(out / "snapshots.png", robot, logs)
        t_snap = time.perf_counter()
        metrics["figures"] = figures
        metrics["warnings"] = run_warnings(metrics, robot)  # also at the top of report.md
        write_run_folder(out, robot, scenario, logs, metrics, t_snap - wall0, reference)
    else:
        with _staging(out) as staged, Workers(n, advance) as pool:
            logs, reference, metrics, figures, t_sim, t_fig, t_snap = _side_by_side(
                pool, staged, robot, scenario, out, corrections, jobs, point_robot, wall0)
    t_end = time.perf_counter()
    timing = {"simulation_s": t_sim - wall0, "attitude_figure_s": t_fig - t_sim,
              "snapshots_s": t_snap - t_fig, "files_s": t_end - t_snap, "total_s": t_end - wall0}
    return ExperimentResult(out=out, metrics=metrics, logs=logs, reference=reference,
                            wall_time_s=t_end - wall0, timing=timing)


def _side_by_side(pool: Workers, staged: pathlib.Path, robot: Robot, scenario: Scenario, out: pathlib.Path,
                  corrections: list[str], jobs: list[Simulation], point_robot: Robot | None, wall0: float):
    """`run_single`'s pieces in `pool`, every file written into `staged` and moved into `out`
    at the end: a failing simulation or Ctrl-C leaves `out` as it was. What needs the
    corrections' runs alone (snapshots.png, joints.png, feet.png) is drawn while the
    point-foot reference plays."""
    friction = scenario.sim.friction[0]
    shown = figure_correction(corrections) or corrections[0]  # the run snapshots.png shows
    pending = [pool.submit(simulate_in_worker, i, job) for i, job in enumerate(jobs)]
    # in order: the first failing simulation's error, as one after another raises it
    logs = dict(zip(corrections, [pool.result(p) for p in pending[:len(corrections)]]))
    names = run_figure_names(logs)
    snapshots = pool.submit(_draw_snapshots, staged / "snapshots.png", robot.spec, shown, logs[shown])
    drawn = {name: pool.submit(_draw_figure, name, staged, robot.spec, logs, friction)
             for name in names if name != "attitude"}  # the attitude figure needs the metrics
    reference = pool.result(pending[-1]) if point_robot is not None else None
    t_sim = time.perf_counter()
    metrics = compute_metrics(robot, scenario, logs, reference)
    exports = [pool.submit(_write_exports, staged, robot.spec, logs, reference, parts)
               for parts in (("mcap",), ("timeseries", "npz"))]  # log.mcap is the longest
    figures = {name: run_figure(name, staged, robot, logs, metrics, friction) if name == "attitude"
               else pool.result(drawn[name]) for name in names}
    t_fig = time.perf_counter()
    figures["snapshots"] = pool.result(snapshots)
    t_snap = time.perf_counter()
    metrics["figures"] = figures
    metrics["warnings"] = run_warnings(metrics, robot)  # also at the top of report.md
    write_run_folder(staged, robot, scenario, logs, metrics, t_snap - wall0, reference, exports=False)
    for e in exports:
        pool.result(e)
    _move_into(staged, out)
    return logs, reference, metrics, figures, t_sim, t_fig, t_snap


@contextlib.contextmanager
def _staging(out: pathlib.Path) -> Iterator[pathlib.Path]:
    """A hidden folder in `out` for the run's files until every one is written; removed on
    leaving, with whatever is left in it (entered before the workers start, so left after
    they are stopped)."""
    staged = pathlib.Path(tempfile.mkdtemp(prefix=".run-", dir=out))
    try:
        yield staged
    finally:
        shutil.rmtree(staged, ignore_errors=True)


def _move_into(staged: pathlib.Path, out: pathlib.Path) -> None:
    """Every file of `staged` renamed into `out` (replacing a file of the same name, whose
    mode it keeps, as `outputs.replacing` does), with Ctrl-C held off for the few renames, so
    that the folder gets all of them or none."""
    main = threading.current_thread() is threading.main_thread()
    if main:
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        for path in sorted(staged.iterdir()):
            with contextlib.suppress(FileNotFoundError):  # a replaced file keeps its mode
                os.chmod(path, stat.S_IMODE(os.stat(out / path.name).st_mode))
            os.replace(path, out / path.name)
    finally:
        if main:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def _split(corrections: list[str], played: list[Recording], point_robot: Robot | None
           ) -> tuple[dict[str, Recording], Recording | None]:
    """The corrections' recordings by name, and the point-foot reference's (None without one)."""
    return dict(zip(corrections, played)), (played[len(corrections)] if point_robot is not None else None)


def _draw_snapshots(path: pathlib.Path, spec: RobotSpec, correction: str, log: Recording) -> dict[str, Any]:
    """snapshots.png in a worker: `snapshots_figure` of the one run it shows."""
    return snapshots_figure(path, Robot(spec), {correction: log})


def _draw_figure(name: str, out: pathlib.Path, spec: RobotSpec, logs: dict[str, Recording],
                 friction: float) -> dict[str, Any]:
    """joints.png or feet.png in a worker (`figures.run_figure`; neither reads the metrics)."""
    return run_figure(name, out, Robot(spec), logs, None, friction)


def _write_exports(out: pathlib.Path, spec: RobotSpec, logs: dict[str, Recording],
                   reference: Recording | None, parts: tuple[str, ...]) -> None:
    """`parts` of timeseries.csv, log.npz and log.mcap in a worker (`report.write_exports`)."""
    write_exports(out, Robot(spec), logs, reference, parts)
