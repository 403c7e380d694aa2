"""Figures of a walk run: the body path from above, attitude against the plan (the
experiment's figure), the gait diagram and the stability margin. Degrees only on axes."""

from __future__ import annotations

import pathlib
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..experiment.figures import COLOURS, attitude_figure  # noqa: E402
from ..robot import Robot  # noqa: E402
from ..walk import WalkPlan  # noqa: E402
from .runner import WalkLog  # noqa: E402

__all__ = ["path_figure", "attitude_walk_figure", "gait_figure", "margin_figure", "stance_intervals"]


def _robot_label(robot: Robot) -> str:
    return f"{robot.name} ({robot.foot_shape} feet, R = {robot.foot_radius * 1e3:g} mm)"


def path_figure(path: pathlib.Path, robot: Robot, plan: WalkPlan, logs: dict[str, WalkLog],
                metrics: dict[str, Any]) -> dict[str, Any]:
    """Top view: the planned COG path (dashed), each correction's simulated one, the plan's
    footholds (dots) and the start and end; equal axis scales."""
    fig, ax = plt.subplots(figsize=(12, 6.5))
    td = np.asarray(plan.touchdowns, dtype=np.float64)
    if td.size:
        ax.scatter(td[:, 3], td[:, 4], s=14, color="0.55", zorder=1, label="planned footholds")
    xy = np.asarray(plan.positions)[:, :2]
    ax.plot(xy[:, 0], xy[:, 1], "k--", lw=1.4, zorder=3, label="plan")
    ax.plot(*xy[0], "ko", ms=5, zorder=4)
    for c, log in logs.items():
        m = metrics["corrections"][c]
        per_m = m["heading_drift_deg_per_m"]
        label = c if per_m is None else (f"{c}: heading {per_m:+.2f} deg/m, "
                                         f"lateral {m['lateral_drift_m_per_m'] * 1e3:+.1f} mm/m, "
                                         f"along {m['along_track_error_m_per_m'] * 1e3:+.1f} mm/m")
        ax.plot(log.p_WB[:, 0], log.p_WB[:, 1], color=COLOURS.get(c), lw=1.1, zorder=2, label=label)
        ax.plot(*log.p_WB[-1, :2], "o", color=COLOURS.get(c), ms=4, zorder=4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, world)")
    ax.set_ylabel("y (m, world)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(f"Body (COG) path from above: {plan.gait} gait, {plan.distance:.3f} m planned\n"
                 f"{_robot_label(robot)}; dots: start, ends", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {"file": path.name}


def attitude_walk_figure(path: pathlib.Path, robot: Robot, plan: WalkPlan, logs: dict[str, WalkLog],
                         metrics: dict[str, Any]) -> dict[str, Any]:
    """The experiment's attitude figure (heading, roll, pitch vs plan; errors below)."""
    return attitude_figure(path, logs, metrics,  # type: ignore[arg-type]
                           title=f"Attitude while walking ({plan.gait} gait), paper convention, "
                                 f"IMU vs plan\nrobot {_robot_label(robot)}")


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
    fig.savefig(path, dpi=110)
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
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {"file": path.name, "min_margin_m": float(margin[k])}
