"""Figures of a walk run: the body path from above, attitude against the plan (the
experiment's figure), the gait diagram and the stability margin. Degrees only on axes."""

from __future__ import annotations

import pathlib
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..figures import COLOURS, attitude_figure  # noqa: E402
from ..outputs import save_figure  # noqa: E402
from ..recording import Recording  # noqa: E402
from ..robot import Robot  # noqa: E402
from ..walk import WalkPlan  # noqa: E402

__all__ = ["path_figure", "path_deviation", "attitude_walk_figure", "attitude_walk_title", "gait_figure", "margin_figure", "stance_intervals"]


def _robot_label(robot: Robot) -> str:
    return f"{robot.name} ({robot.foot_shape} feet, R = {robot.foot_radius * 1e3:g} mm)"


def path_deviation(log: Recording) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """How the simulated COG's displacement since the start differs from the plan's, at each
    sample: (planned distance along the path m, along-track m, cross-track m, positive to the
    left), in the plan's heading frame at that sample. Displacements, not positions: where
    the robot settled before the walk is not an error of the walk."""
    h = log.plan_euler[:, 0]  # paper convention: heading first
    d = (log.p_WB[:, :2] - log.p_WB[0, :2]) - (log.plan_positions[:, :2] - log.plan_positions[0, :2])
    along = np.cos(h) * d[:, 0] + np.sin(h) * d[:, 1]
    lateral = -np.sin(h) * d[:, 0] + np.cos(h) * d[:, 1]
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(log.plan_positions[:, :2], axis=0), axis=1))]
    return s, along, lateral


def path_figure(path: pathlib.Path, robot: Robot, plan: WalkPlan, logs: dict[str, Recording],
                metrics: dict[str, Any]) -> dict[str, Any]:
    """Left, the top view: the planned COG path (dashed), each correction's simulated one, the
    plan's footholds (dots), start and ends, equal axis scales. Right, what the top view cannot
    show at its scale: each run's along-track and cross-track deviation from the plan (mm)
    against the planned distance."""
    fig = plt.figure(figsize=(13, 6.2))
    grid = fig.add_gridspec(2, 2, width_ratios=(1.0, 1.05), left=0.06, right=0.985, bottom=0.22,
                            top=0.9, wspace=0.2, hspace=0.3)
    ax = fig.add_subplot(grid[:, 0])
    td = np.asarray(plan.touchdowns, dtype=np.float64)
    if td.size:
        ax.scatter(td[:, 3], td[:, 4], s=12, color="0.6", zorder=1, label="planned footholds")
    xy = np.asarray(plan.positions)[:, :2]
    ax.plot(xy[:, 0], xy[:, 1], "k--", lw=1.4, zorder=3, label="plan")
    ax.plot(*xy[0], "ko", ms=5, zorder=4)
    ax_along, ax_lateral = fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    handles = []
    for c, log in logs.items():
        m = metrics["corrections"][c]
        per_m = m["heading_drift_deg_per_m"]
        label = c if per_m is None else (f"{c}: heading {per_m:+.2f} deg/m, "
                                         f"lateral {m['lateral_drift_m_per_m'] * 1e3:+.1f} mm/m, "
                                         f"along {m['along_track_error_m_per_m'] * 1e3:+.1f} mm/m")
        colour = COLOURS.get(c)
        line, = ax.plot(log.p_WB[:, 0], log.p_WB[:, 1], color=colour, lw=1.1, zorder=2)
        ax.plot(*log.p_WB[-1, :2], "o", color=colour, ms=4, zorder=4)
        s, along, lateral = path_deviation(log)
        ax_along.plot(s, along * 1e3, color=colour, lw=1.0)
        ax_lateral.plot(s, lateral * 1e3, color=colour, lw=1.0)
        line.set_label(label)
        handles.append(line)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, world)")
    ax.set_ylabel("y (m, world)")
    ax.grid(alpha=0.3)
    ax.set_title(f"COG path from above: {plan.gait} gait, {plan.distance:.3f} m planned", fontsize=10)
    for a, what in ((ax_along, "along-track (ahead +)"), (ax_lateral, "cross-track (left +)")):
        a.axhline(0.0, color="k", lw=1.0, ls="--")
        a.set_ylabel(f"{what}, mm", fontsize=9)
        a.grid(alpha=0.3)
    ax_along.set_title("displacement error against the plan", fontsize=10)
    ax_lateral.set_xlabel("planned distance along the path (m)")
    fig.legend(handles=ax.get_legend_handles_labels()[0], fontsize=8, loc="lower center", ncol=2,
               frameon=False, bbox_to_anchor=(0.5, 0.0))
    fig.suptitle(f"{_robot_label(robot)}; dots: start, ends; drift per metre of planned path",
                 fontsize=10)
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return {"file": path.name}


def attitude_walk_title(robot: Robot, plan: WalkPlan) -> str:
    """The title of the walk's attitude figure (`hexapose.figures.attitude_figure`)."""
    return (f"Attitude while walking ({plan.gait} gait), paper convention, IMU vs plan\n"
            f"robot {_robot_label(robot)}")


def attitude_walk_figure(path: pathlib.Path, robot: Robot, plan: WalkPlan, logs: dict[str, Recording],
                         metrics: dict[str, Any]) -> dict[str, Any]:
    """The shared attitude figure (heading, roll, pitch vs plan; errors below), titled for a walk."""
    return attitude_figure(path, logs, metrics, title=attitude_walk_title(robot, plan))


def stance_intervals(times: np.ndarray, stance: np.ndarray) -> list[list[tuple[float, float]]]:
    """Per leg, the (start s, length s) of each run of samples with the foot down; a run
    lasts from its first sample to the sample after its last (or the last sample)."""
    times = np.asarray(times, dtype=np.float64)
    out = []
    for leg in range(stance.shape[1]):
        s = np.asarray(stance[:, leg], dtype=np.int8)
        edges = np.diff(np.r_[0, s, 0])
        starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
        runs = []
        for a, b in zip(starts, ends):
            t_end = times[min(b, len(times) - 1)]
            runs.append((float(times[a]), float(t_end - times[a])))
        out.append(runs)
    return out


def gait_figure(path: pathlib.Path, robot: Robot, plan: WalkPlan) -> dict[str, Any]:
    """The gait diagram: one row per leg (robot-file order, top to bottom), a bar where the
    plan has the foot on the ground; bars coloured by swing group."""
    t = np.asarray(plan.times) - plan.times[0]
    runs = stance_intervals(t, np.asarray(plan.stance, dtype=bool))
    n = robot.n_legs
    fig, ax = plt.subplots(figsize=(11, 0.45 * n + 1.6))
    cmap = plt.get_cmap("tab10")
    for leg, leg_runs in enumerate(runs):
        y = n - 1 - leg
        ax.broken_barh(leg_runs, (y - 0.35, 0.7), color=cmap(int(plan.groups[leg]) % 10))
    ax.set_yticks(range(n), [f"{name} (group {int(plan.groups[i])})"
                             for i, name in reversed(list(enumerate(robot.leg_names)))])
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("time (s); bars: foot on the ground (stance), gaps: swing")
    ax.grid(axis="x", alpha=0.3)
    ax.set_title(f"Gait diagram: {plan.gait}, duty {plan.duty:.3g}, cycle {plan.cycle_time:.3g} s "
                 f"({robot.name})", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return {"file": path.name}


def margin_figure(path: pathlib.Path, plan: WalkPlan) -> dict[str, Any]:
    """The plan's static stability margin over time, its minimum and the required margin."""
    t = np.asarray(plan.times) - plan.times[0]
    margin = np.asarray(plan.stability_margin, dtype=np.float64)
    k = int(np.argmin(margin))
    fig, ax = plt.subplots(figsize=(10, 3.8))
    ax.plot(t, margin * 1e3, color="tab:blue", lw=1.2, label="stability margin")
    ax.axhline(margin[k] * 1e3, color="tab:red", lw=1.0, ls="--",
               label=f"minimum {margin[k] * 1e3:.1f} mm at t = {t[k]:.2f} s")
    ax.axhline(plan.min_margin * 1e3, color="0.3", lw=1.0, ls=":",
               label=f"required by the planner {plan.min_margin * 1e3:.1f} mm")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("margin (mm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(f"Static stability margin of the plan ({plan.gait}): distance of the COG's ground "
                 "projection inside the support polygon", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return {"file": path.name, "min_margin_m": float(margin[k])}
