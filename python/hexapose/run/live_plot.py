"""`hexapose run --live`: the measured attitude against the plan, drawn as the run goes.

A matplotlib window in a child process (spawned, so drawing never delays a command), fed the
sensor's samples through a queue (`hardware.sensor.SensorReader` puts each on it; a full queue
drops a point); the window stays open after the run until it is closed. Without a display
(`display_available`) the run goes on without it and says so.
"""

from __future__ import annotations

import os
import sys
from typing import Any

import numpy as np

from ..trajectory import Trajectory

__all__ = ["LivePlot", "display_available"]


def display_available() -> bool:
    if sys.platform.startswith("linux") or "bsd" in sys.platform:
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def _live_main(queue: Any, t_plan: list[float], plan_deg: list[list[float]]) -> None:
    """The live window (a child process, so drawing never delays a command)."""
    import matplotlib.pyplot as plt

    plt.ion()
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    plan = np.asarray(plan_deg)
    lines = []
    for j, name in enumerate(("heading", "roll", "pitch")):
        axes[j].plot(t_plan, plan[:, j], "k--", label="plan")
        (line,) = axes[j].plot([], [], color="tab:green", label="measured")
        lines.append(line)
        axes[j].set_ylabel(f"{name} (deg)")
        axes[j].grid(alpha=0.3)
    axes[0].legend(loc="upper left")
    axes[-1].set_xlabel("time from the start of the motion (s)")
    fig.suptitle("hexapose run: attitude vs plan (live)")
    ts: list[float] = []
    vs: list[list[float]] = []
    done = False
    while not done and plt.fignum_exists(fig.number):
        while True:
            try:
                item = queue.get_nowait()
            except Exception:  # noqa: BLE001 - empty
                break
            if item is None:
                done = True
                break
            ts.append(item[0])
            vs.append(item[1])
        if vs:
            v = np.asarray(vs)
            for j, line in enumerate(lines):
                line.set_data(ts, v[:, j])
                axes[j].relim()
                axes[j].autoscale_view()
        plt.pause(0.1)
    if plt.fignum_exists(fig.number):
        plt.ioff()
        plt.show()


class LivePlot:
    """The live window of a run: a child process fed the sensor's samples on `queue`."""

    def __init__(self, trajectory: Trajectory) -> None:
        import multiprocessing

        ctx = multiprocessing.get_context("spawn")
        self.queue = ctx.Queue(maxsize=10000)
        self.process = ctx.Process(target=_live_main, daemon=True, args=(
            self.queue, trajectory.times.tolist(), trajectory.euler("paper", degrees=True).tolist()))
        self.process.start()

    def close(self) -> None:
        try:
            self.queue.put_nowait(None)
        except Exception:  # noqa: BLE001
            pass
