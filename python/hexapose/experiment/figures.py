"""The experiment's own figures: the paper's Figure 5 (snapshots), a sweep's and the seeds'
(the figures every run folder has, attitude, joints and feet, are `hexapose.figures`'s,
re-exported here).

Degrees appear only here, on the axes. Snapshots are rendered off-screen by MuJoCo (EGL)
in this process when its GL backend allows, else in a subprocess started with
MUJOCO_GL=egl, else drawn as 3-D lines from the core's forward kinematics
(`Robot.forward`) at the measured body pose and joint angles.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import tempfile
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..figures import COLOURS, attitude_figure, feet_figure, figure_correction, joints_figure, margins_in  # noqa: E402
from ..metrics import AXES  # noqa: E402
from ..outputs import save_figure  # noqa: E402
from ..pose import Pose  # noqa: E402
from ..recording import Recording  # noqa: E402
from ..robot import Robot  # noqa: E402
from .simulation import SNAPSHOT_PERIOD_S  # noqa: E402

__all__ = ["attitude_figure", "snapshots_figure", "joints_figure", "feet_figure", "sweep_figure",
           "seeds_figure", "figure_correction", "render_frames", "COLOURS"]

_FRAME_W, _FRAME_H = 320, 240  # px per snapshot


# --- snapshots (Figure 5) -----------------------------------------------------------------


def _in_process_rendering_possible() -> bool:
    """Whether this process can render off-screen: MuJoCo fixed its GL backend at import;
    EGL and OSMesa need no display, GLFW does. Trying GLFW without a display fails, and a
    second failing try can abort the whole process, so do not try it."""
    import mujoco

    backend = getattr(getattr(mujoco, "GLContext", None), "__module__", "")
    return backend in ("mujoco.egl", "mujoco.osmesa") or bool(os.environ.get("DISPLAY"))


GHOST_ALPHA = 0.28
"""Opacity of the start pose drawn into every snapshot, so that the motion (a 7 cm drop on the
paper's robot) shows against it."""


def render_frames(mjcf: str, qpos: np.ndarray, lookat: np.ndarray, ghost_qpos: np.ndarray | None = None,
                  width: int = _FRAME_W, height: int = _FRAME_H) -> np.ndarray:
    """(S, height, width, 3) uint8: MuJoCo's off-screen images of the model at each qpos, with
    the robot at `ghost_qpos` (nq,) drawn translucent into each, if given.

    The camera looks down steeply enough (26 deg, more than half the 45 deg field of view)
    that the horizon, and the model's black sky above it, stay out of the frame; shadows are
    off, since the shadow map's resolution speckles the body's top."""
    import mujoco

    model = mujoco.MjModel.from_xml_string(mjcf)
    data = mujoco.MjData(model)
    ghost = None
    if ghost_qpos is not None:
        ghost = mujoco.MjData(model)
        ghost.qpos[:] = ghost_qpos
        mujoco.mj_forward(model, ghost)
    renderer = mujoco.Renderer(model, height, width)
    try:
        camera = mujoco.MjvCamera()
        camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        camera.lookat[:] = lookat
        camera.distance, camera.azimuth, camera.elevation = 1.15, 215.0, -26.0
        option, perturb = mujoco.MjvOption(), mujoco.MjvPerturb()
        frames = np.empty((len(qpos), height, width, 3), dtype=np.uint8)
        for i, q in enumerate(qpos):
            data.qpos[:] = q
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=camera, scene_option=option)
            scene = renderer.scene
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            if ghost is not None:
                first = scene.ngeom
                mujoco.mjv_addGeoms(model, ghost, option, perturb, mujoco.mjtCatBit.mjCAT_DYNAMIC, scene)
                for g in range(first, scene.ngeom):
                    scene.geoms[g].rgba[3] *= GHOST_ALPHA
            frames[i] = renderer.render()
    finally:
        renderer.close()
    return frames


def _render_in_subprocess(mjcf: str, qpos: np.ndarray, lookat: np.ndarray,
                         ghost_qpos: np.ndarray) -> np.ndarray:
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = pathlib.Path(tmp, "in.npz"), pathlib.Path(tmp, "out.npy")
        np.savez(src, mjcf=np.array(mjcf), qpos=qpos, lookat=lookat, ghost_qpos=ghost_qpos)
        env = dict(os.environ, MUJOCO_GL="egl")
        subprocess.run([sys.executable, "-m", "hexapose.experiment._render", str(src), str(dst)],
                       env=env, check=True, capture_output=True, timeout=120)
        return np.load(dst)


def _line_drawings(fig, n_rows: int, n_cols: int, robot: Robot, log: Recording,
                   idx: np.ndarray) -> None:
    """3-D line drawings from `Robot.forward` at the measured pose and joint angles."""
    z_B = np.array([0.0, 0.0, 1.0])
    for i, k in enumerate(idx):
        ax = fig.add_subplot(n_rows, n_cols, i + 1, projection="3d")
        pose = Pose(log.p_WB[k], log.R_WB[k])
        fk = robot.forward(pose, log.q_meas[k])
        R = pose.rotation
        roots = pose.position + (R @ np.array([leg.p_BO for leg in robot.spec.legs]).T).T
        for leg_i, leg in enumerate(robot.spec.legs):
            # knee from the tip back along the tibia; the coxa link is horizontal in B,
            # in the leg's plane, whose normal is the knee axis (tibia frame y)
            knee = fk.tips[leg_i] - leg.tibia_length * fk.tibia_rotations[leg_i][:, 0]
            d = np.cross(fk.tibia_rotations[leg_i][:, 1], R @ z_B)
            d /= np.linalg.norm(d)
            if d @ (knee - roots[leg_i]) < 0:
                d = -d
            hip = roots[leg_i] + leg.coxa_length * d
            chain = np.array([roots[leg_i], hip, knee, fk.tips[leg_i]])
            ax.plot(chain[:, 0], chain[:, 1], chain[:, 2], color="0.2", lw=1.5)
            ax.scatter(*fk.centres[leg_i], color="tab:orange", s=12)
        order = np.argsort(np.arctan2(roots[:, 1] - pose.position[1], roots[:, 0] - pose.position[0]))
        ring = roots[np.r_[order, order[:1]]]
        ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], color="tab:blue", lw=2)
        ax.plot(*np.array([pose.position, pose.position + 0.12 * R[:, 0]]).T, color="tab:red", lw=1.5)
        g = np.linspace(-0.35, 0.35, 8)
        for v in g:
            ax.plot([v, v], [-0.35, 0.35], [0, 0], color="0.85", lw=0.5)
            ax.plot([-0.35, 0.35], [v, v], [0, 0], color="0.85", lw=0.5)
        ax.set_xlim(-0.35, 0.35), ax.set_ylim(-0.35, 0.35), ax.set_zlim(0, 0.4)
        ax.set_box_aspect((0.7, 0.7, 0.4))
        ax.view_init(elev=18, azim=-125)
        ax.set_xticks([]), ax.set_yticks([]), ax.set_zticks([])
        ax.set_title(f"t = {log.times[k]:.1f} s", fontsize=10)


def _lines(text: str, fontsize: float, width_px: float, dpi: float = 100) -> int:
    """Lines `text` takes at `fontsize` pt wrapped to `width_px` (its one line's width, with a
    tenth more for the words' breaks)."""
    from matplotlib.textpath import TextPath

    one_line_px = TextPath((0, 0), text, size=fontsize).get_extents().width * dpi / 72
    return max(1, int(np.ceil(1.1 * one_line_px / max(width_px, 1.0))))


def snapshots_figure(path: pathlib.Path, robot: Robot, logs: dict[str, Recording],
                     method: str = "auto") -> dict[str, Any]:
    """The paper's Figure 5: the robot every 0.5 s of the motion of one run (`rolling` if
    run), tiled with time labels. method: "auto" | "mujoco" | "subprocess" | "lines"."""
    chosen = figure_correction(list(logs)) or next(iter(logs))
    log = logs[chosen]
    idx = log.snapshot_index
    n_cols = min(len(idx), 5 if len(idx) > 9 else 3)
    n_rows = int(np.ceil(len(idx) / n_cols))
    lookat = np.array([0.0, 0.0, 0.12]) + np.r_[log.p_WB[0, :2], 0.0]
    ghost = log.snapshot_qpos[0]  # the start pose, translucent in every frame

    frames, used, problems = None, "lines", []
    if method == "mujoco" or (method == "auto" and _in_process_rendering_possible()):
        try:
            frames, used = render_frames(log.mjcf, log.snapshot_qpos, lookat, ghost), "mujoco"
        except Exception as exc:  # no GL in this process: try the next way
            problems.append(f"in-process rendering: {type(exc).__name__}: {exc}")
    if frames is None and method in ("auto", "subprocess"):
        try:
            frames, used = (_render_in_subprocess(log.mjcf, log.snapshot_qpos, lookat, ghost),
                            "mujoco-egl-subprocess")
        except Exception as exc:
            problems.append(f"subprocess rendering: {type(exc).__name__}: {str(exc)[:200]}")
    if frames is None:
        used = "lines"

    how = ("MuJoCo render, the start pose translucent" if frames is not None
           else "line drawing from Robot.forward")
    # every SNAPSHOT_PERIOD_S, or sparser over a long motion (runner.MAX_SNAPSHOTS)
    every_s = float(log.times[idx[1]] - log.times[idx[0]]) if len(idx) > 1 else SNAPSHOT_PERIOD_S
    title = f"The robot every {every_s:g} s of the motion (paper Fig. 5): '{chosen}' run, {robot.name}; {how}"
    if frames is not None:
        # one image at the frames' own resolution: a grid with a label strip over each frame,
        # under the title's lines (a few frames are narrower than its one line: wrapped)
        h, w = frames.shape[1:3]
        gap, strip = 6, 22
        width = n_cols * (w + gap) + gap
        top = 34 + 17 * (_lines(title, 11, width - 2 * gap) - 1)
        mosaic = np.full((top + n_rows * (strip + h + gap), width, 3), 255, np.uint8)
        dpi = 100
        fig = plt.figure(figsize=(mosaic.shape[1] / dpi, mosaic.shape[0] / dpi), dpi=dpi)
        ax = fig.add_axes((0, 0, 1, 1))
        for i, k in enumerate(idx):
            r, c = divmod(i, n_cols)
            y, x = top + r * (strip + h + gap) + strip, gap + c * (w + gap)
            mosaic[y:y + h, x:x + w] = frames[i]
            ax.text(x + w / 2, y - 4, f"t = {log.times[k]:.1f} s", ha="center", va="bottom", fontsize=10)
        ax.imshow(mosaic, interpolation="none")
        ax.set_axis_off()
    else:
        fig = plt.figure(figsize=(3.6 * n_cols, 2.85 * n_rows + 0.5))
        fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=1 - 0.5 / (2.85 * n_rows + 0.5),
                            wspace=0.03, hspace=0.12)
        _line_drawings(fig, n_rows, n_cols, robot, log, idx)
    fig.suptitle(title, fontsize=11, y=0.995, va="top", wrap=True)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
    return {"file": path.name, "correction": chosen, "method": used, "problems": problems}


# --- sweeps ---------------------------------------------------------------------------------


def sweep_figure(path: pathlib.Path, key: str, labels: list[str], x: list[float] | None,
                 x_label: str, rms: dict[str, np.ndarray]) -> None:
    """RMS attitude error (deg) per axis vs the swept value, one line per correction.
    rms: correction -> (n_values, 3) deg (NaN where a grid point failed); x None: categorical."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.14, top=0.86, wspace=0.28)
    xs = np.arange(len(labels)) if x is None else np.asarray(x, dtype=float)
    for j, axis in enumerate(AXES):
        ax = axes[j]
        for c, values in rms.items():
            ax.plot(xs, values[:, j], "o-", color=COLOURS.get(c), label=c)
        ax.set_title(f"RMS {axis} error over the motion")
        ax.set_xlabel(x_label)
        ax.set_ylabel(f"RMS {axis} error (deg)")
        if x is None:
            ax.set_xticks(xs, labels)
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=9)
    fig.suptitle(f"Sweep of {key}", fontsize=11)
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def seeds_figure(path: pathlib.Path, points: list[dict], corrections: list[str]) -> None:
    """Each correction's reductions over the seeds, per axis and grid point: the mean (dot),
    the 95 % confidence interval of the mean (thick bar) and the 95 % prediction interval of
    one run (thin bar); one panel per definition (the paper's, the paper's from the settled
    start, floor-referenced)."""
    definitions = ("paper", "paper_from_start", "floor_referenced")
    shown = [c for c in corrections if c != "none"]
    fig, axes = plt.subplots(len(definitions), 1, figsize=(max(8.0, 1.6 * len(points) * 3), 10.5),
                             squeeze=False)
    margins_in(fig, left=0.8, right=0.1, bottom=0.63, top=1.05, hspace=0.45)
    width = 0.8 / max(1, len(shown))
    for r, d in enumerate(definitions):
        ax = axes[r, 0]
        ticks, labels = [], []
        for i, p in enumerate(points):
            for j, axis in enumerate(AXES):
                x0 = (i * 3 + j) * 1.0
                ticks.append(x0)
                labels.append(f"{axis}\n{p['label']}" if p["label"] else axis)
                for k, c in enumerate(shown):
                    st = p["stats"].get(c, {}).get(d, {}).get(axis)
                    if not st or st["mean"] is None or st["ci95"] is None:
                        continue
                    x = x0 - 0.4 + width * (k + 0.5)
                    ax.plot([x, x], st["pi95"], "-", color=COLOURS.get(c), lw=1)
                    ax.plot([x, x], st["ci95"], "-", color=COLOURS.get(c), lw=5, alpha=0.6)
                    ax.plot([x], [st["mean"]], "o", color=COLOURS.get(c), ms=4,
                            label=c if (i == 0 and j == 0) else None)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xticks(ticks, labels, fontsize=7)
        ax.set_ylabel("reduction (%)")
        ax.set_title({"paper": "reduction vs none, the paper's definition (1 - mean|e_c|/mean|e_none|)",
                      "paper_from_start": "the paper's definition, errors relative to each run's settled start",
                      "floor_referenced": "floor-referenced reduction (1 - rms(e_c - e_pt)/rms(e_none - e_pt))"}[d],
                     fontsize=10)
        ax.grid(alpha=0.3, axis="y")
        bottom, top = ax.get_ylim()
        ax.set_ylim(max(bottom, -300.0), min(top, 110.0))
    axes[0, 0].legend(fontsize=8, loc="lower left")
    fig.suptitle("Reductions over sensor seeds: mean (dot), 95 % CI of the mean (thick),\n"
                 "95 % prediction interval of one run (thin)", fontsize=10)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
