"""Simulate a planned walk in MuJoCo, once per foot correction (docs/walking.md).

Per correction c:
1. q (N, n_legs, 3) rad = `solve_walk(robot, plan, c)`; feed-forward joint velocities
   qd = `np.gradient(q, plan.times)` (central differences inside, one-sided at the ends,
   zero from the last instant on), as the experiment does (docs/experiment.md).
2. A fresh `SimRobot`: reset at the plan's first body pose with q[0], settle `settle` s
   holding q[0], play q at the plan's rate (each command held for the physics steps up to
   the next control instant), then hold q[-1] (zero velocity) for `hold` s.
3. Sampled at every control instant t_k (t = 0 at the end of settling), before the command
   of t_k acts: body position and rotation (MuJoCo state), the IMU reading, the measured
   joint angles. Every `CONTACT_PERIOD_S` the foot contacts (normal force, contact point)
   and each foot's slip velocity as well.
"""

from __future__ import annotations

import datetime
import pathlib
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from .. import _core, walk
from ..errors import HexaposeError
from ..figures import run_figure, run_figure_names
from ..files import folder_name_part
from ..outputs import new_run_folder
from ..robot import Robot, check_corrections, sag_of
from ..sim import Imu, ImuSettings, SettleReport, SimRobot, SimSettings
from ..progress import StepsLine, progress_bar, step_teller
from ..recording import Recording, run_start_unix_ns, with_start
from ..sim.playback import CONTACT_PERIOD_S, feedforward_velocity, play, recording_of
from ..report import run_warnings
from ..walk import WalkPlan
from .figures import attitude_walk_title, gait_figure, margin_figure, path_figure
from .metrics import compute_walk_metrics
from .report import summary_table, write_run_folder

__all__ = ["Recording", "WalkResult", "run_walk", "simulate_walk", "make_plan",
           "DEFAULT_PLAN", "DEFAULT_SETTLE_S", "DEFAULT_HOLD_S", "CONTACT_PERIOD_S"]

DEFAULT_PLAN: dict[str, Any] = {"gait": "tripod", "velocity": (0.05, 0.0, 0.0), "duration": 4.0}
"""plan_walk's arguments when `run_walk` is given neither a plan nor any of them."""
DEFAULT_SETTLE_S = 0.5
"""s, servos hold q[0] before the walk."""
DEFAULT_HOLD_S = 0.5
"""s, servos hold q[-1] after it; the drift is read at the end of the hold."""


def make_plan(robot: Robot, **plan_kwargs: Any) -> tuple[WalkPlan, dict[str, Any]]:
    """`plan_walk(robot, **kwargs)` with `DEFAULT_PLAN` under the given keys; the plan and
    the arguments it was made with."""
    kwargs = dict(DEFAULT_PLAN)
    if "distance" in plan_kwargs:  # plan_walk takes one of duration and distance
        kwargs.pop("duration")
    kwargs.update(plan_kwargs)
    return walk.plan_walk(robot, **kwargs), kwargs


def _check_plan(robot: Robot, plan: WalkPlan) -> None:
    n = len(plan.times)
    if n < 2:
        raise HexaposeError(f"the walk plan has {n} sample(s); it needs at least 2")
    shapes = {"positions": (n, 3), "rotations": (n, 3, 3), "stance": (n, robot.n_legs),
              "stability_margin": (n,), "groups": (robot.n_legs,)}
    for name, shape in shapes.items():
        got = np.shape(getattr(plan, name))
        if got != shape:
            raise HexaposeError(f"the walk plan's {name} has shape {got}, expected {shape} "
                                f"for robot {robot.name!r} ({robot.n_legs} legs)")
    if np.shape(plan.touchdowns)[1:] != (5,):
        raise HexaposeError(f"the walk plan's touchdowns have shape {np.shape(plan.touchdowns)}, "
                            "expected (M, 5)")
    if not np.all(np.diff(plan.times) > 0):
        raise HexaposeError("the walk plan's times do not increase")


def _steps_per_period(plan: WalkPlan, sim: SimSettings) -> int:
    ratio = 1.0 / (plan.rate * sim.timestep)
    steps = int(round(ratio))
    if steps < 1 or abs(ratio - steps) > 1e-9 * ratio:
        raise HexaposeError(f"the walk plan's rate {plan.rate:g} Hz gives a control period of "
                            f"{ratio:g} physics steps of {sim.timestep:g} s; it must be a whole "
                            "number >= 1")
    return steps


def simulate_walk(robot: Robot, plan: WalkPlan, correction: str, sim: SimSettings | None = None,
                  imu: ImuSettings | None = None, settle: float = DEFAULT_SETTLE_S,
                  hold: float = DEFAULT_HOLD_S, q: np.ndarray | None = None,
                  on_progress: Callable[[int], None] | None = None, sag: bool | None = None) -> Recording:
    """Solve `plan` with `correction` (unless its joint angles `q` (N, n_legs, 3) rad are
    given) and play it on a fresh simulated robot; with `sag` (None: the robot file's
    `[controller.sag] compensate`, `sag_of`), the joint targets carry the sag feed-forward
    (`Robot.sag_deflections`)."""
    wall0 = time.perf_counter()
    settings = SimSettings() if sim is None else sim
    _check_plan(robot, plan)
    steps_per_control = _steps_per_period(plan, settings)
    if q is None:
        q = walk.solve_walk(robot, plan, correction)
    q = np.asarray(q, dtype=np.float64)
    times_plan = np.asarray(plan.times, dtype=np.float64)
    N, n = len(times_plan), robot.n_legs
    if q.shape != (N, n, 3):
        raise HexaposeError(f"joint angles of shape {q.shape} for a plan of {N} samples and "
                            f"{n} legs; expected ({N}, {n}, 3)")
    # the servos' velocity reference is the kinematics' (docs/controller.md, "Sag compensation"):
    # the deflection is held by the servo's stiffness, the joint does not move with it, and the
    # rate of a deflection that steps at a touchdown would kick the servo through its damping
    qd = feedforward_velocity(q, times_plan)
    if sag_of(robot, sag):
        q = q + robot.sag_deflections(plan.positions, plan.rotations, q, plan.stance, plan.times)

    robot_sim = SimRobot(robot.spec, settings)
    sensor = Imu(ImuSettings() if imu is None else imu)
    robot_sim.reset(q[0], plan.positions[0], plan.rotations[0])
    settle_report = robot_sim.settle(settle)
    t0 = robot_sim.time

    period = 1.0 / plan.rate
    n_hold = int(round(hold * plan.rate))
    times = np.concatenate([times_plan - times_plan[0],
                            times_plan[-1] - times_plan[0] + period * np.arange(1, n_hold + 1)])
    played = play(robot_sim, sensor, q, qd, times_plan, n_hold, steps_per_control,
                  contact_every=max(1, int(round(CONTACT_PERIOD_S * plan.rate))), on_progress=on_progress)

    plan_euler = _core.matrices_to_euler(np.ascontiguousarray(plan.rotations, dtype=np.float64), "paper")
    return recording_of("walk", correction, played, times, np.asarray(plan.positions, dtype=np.float64),
                        plan_euler, q, qd, t0, settle_report, robot_sim.warnings(),
                        time.perf_counter() - wall0, plan_stance=np.asarray(plan.stance, dtype=bool))


# --- the run -------------------------------------------------------------------------------


@dataclass(eq=False)
class WalkResult:
    """What `run_walk` returns: the run folder, the metrics (as in metrics.json), the plan
    and the raw measurements per correction."""

    out: pathlib.Path
    metrics: dict[str, Any]
    plan: WalkPlan | None = field(default=None, repr=False)
    logs: dict[str, Recording] = field(default_factory=dict, repr=False)
    wall_time_s: float = 0.0
    """s of wall clock for the whole run, figures included (not in the metrics)."""

    def summary(self):
        """A rich Table fitting one screen."""
        return summary_table(self.metrics, self.wall_time_s)


def _default_out(robot: Robot, gait: str) -> pathlib.Path:
    """Create the default run folder, `runs/walk-<gait>-<robot>-<UTC stamp>[-N]`, a new one
    even for two walks started in the same second (`outputs.new_run_folder`)."""
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    return new_run_folder(pathlib.Path("runs") / f"walk-{gait}-{folder_name_part(robot.name)}-{stamp}")


def run_walk(robot: Robot | None = None, plan: WalkPlan | None = None,
             corrections: Sequence[str] | None = None, out: pathlib.Path | str | None = None,
             progress: bool = True, sim: SimSettings | None = None, *,
             imu: ImuSettings | None = None, settle: float = DEFAULT_SETTLE_S,
             hold: float = DEFAULT_HOLD_S, plan_arguments: dict[str, Any] | None = None,
             sag: bool | None = None, **plan_kwargs: Any) -> WalkResult:
    """Simulate a walk with each foot correction and write the run folder.

    robot: default `Robot.default()`; plan: a `WalkPlan`, else `plan_walk(robot,
    **plan_kwargs)` with `DEFAULT_PLAN` for the keys not given (a tripod walk at 0.05 m/s
    for 4 s); corrections: default all four; out: the run folder, default
    `runs/walk-<gait>-<robot>-<UTC timestamp>`; progress: a rich progress bar on a
    terminal; sim: MuJoCo settings (default `SimSettings()`); imu: the attitude sensor's
    error model (default exact); settle, hold: s before and after the walk; plan_arguments:
    for a given plan, the plan_walk arguments it was made with (for plan.json); sag: the
    servos' sag compensated (docs/controller.md, "Sag compensation"; None: as the robot file
    says, `sag_of`).
    Raises HexaposeError on bad arguments.
    """
    wall0 = time.perf_counter()
    start = run_start_unix_ns()  # the wall clock at the walk's 0 s: the logs' time base
    robot = Robot.default() if robot is None else robot
    chosen = check_corrections(corrections)
    for name, value in (("settle", settle), ("hold", hold)):
        if not (np.isfinite(value) and value >= 0.0):
            raise HexaposeError(f"{name} must be a number of seconds >= 0, got {value!r}")
    settings = SimSettings() if sim is None else sim
    if plan is None:
        plan, used_kwargs = make_plan(robot, **plan_kwargs)
    else:
        if plan_kwargs:
            raise HexaposeError("give either a plan or plan_walk's arguments ("
                                + ", ".join(sorted(plan_kwargs)) + "), not both")
        used_kwargs = plan_arguments
    _check_plan(robot, plan)
    _steps_per_period(plan, settings)  # fail before any work
    out = _default_out(robot, plan.gait) if out is None else pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)

    n_samples = len(plan.times) + int(round(hold * plan.rate))
    logs: dict[str, Recording] = {}
    with progress_bar(progress and sys.stderr is not None) as bar:
        for c in chosen:
            task = bar.add_task(f"walk {plan.gait} {c:>9}", total=n_samples)
            logs[c] = simulate_walk(robot, plan, c, settings, imu, settle, hold, sag=sag,
                                    on_progress=lambda k, task=task: bar.update(task, advance=k))
    logs = with_start(logs, start)
    # the folder after the simulations: seconds of figures and logs, one line of their steps
    names = run_figure_names(logs)
    with StepsLine(progress and sys.stderr is not None, f"writing {out.name}") as line:
        tell = step_teller(line, ["metrics", "path.png", *(f"{n}.png" for n in names), "gait.png", "margin.png",
                                  "timeseries.csv", "report.md", "log.npz", "log.mcap"])
        tell("metrics")
        metrics = compute_walk_metrics(robot, plan, logs, settings, imu or ImuSettings(), settle, hold)
        tell("path.png")
        figures = {"path": path_figure(out / "path.png", robot, plan, logs, metrics)}
        for name in names:  # `figures.run_figures`, one figure a step
            tell(f"{name}.png")
            figures[name] = run_figure(name, out, robot, logs, metrics, settings.friction[0],
                                       attitude_walk_title(robot, plan))
        tell("gait.png")
        figures["gait"] = gait_figure(out / "gait.png", robot, plan)
        tell("margin.png")
        figures["margin"] = margin_figure(out / "margin.png", plan)
        metrics["figures"] = figures
        metrics["warnings"] = run_warnings(metrics, robot)  # also at the top of report.md
        wall = time.perf_counter() - wall0
        write_run_folder(out, robot, plan, used_kwargs, logs, metrics, wall, before=tell)
    return WalkResult(out=out, metrics=metrics, plan=plan, logs=logs,
                      wall_time_s=time.perf_counter() - wall0)
