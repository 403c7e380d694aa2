"""The figures every kind of run's folder has, drawn from its `Recording`s: the attitude
against the plan (the paper's Figure 6, `attitude.png`), joint tracking and servo torques
(`joints.png`), and the foot forces (`feet.png`, where the run has contacts). The experiment,
the walk, the hardware run and the drive draw them through `run_figures`; what only one kind
of run draws (snapshots, the walk's path and gait, sweeps) stays in its own figures module.
Degrees appear only here, on the axes.
"""

from __future__ import annotations

import dataclasses
import pathlib
from typing import Any, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

from .metrics import AXES, attitude_errors  # noqa: E402
from .outputs import save_figure  # noqa: E402
from .recording import Recording  # noqa: E402
from .robot import Robot  # noqa: E402

__all__ = ["attitude_figure", "joints_figure", "feet_figure", "run_figures", "run_figure", "run_figure_names",
           "figure_correction", "thinned", "from_start", "time_label", "margins_in",
           "COLOURS", "FIGURE_FILES", "MAX_POINTS"]

MAX_POINTS = 5000
"""Samples drawn per curve at most: a longer series (a drive of minutes) is drawn as the
minimum and maximum of each of MAX_POINTS / 2 stretches, which keeps every peak and costs no
more than a short run to draw (the experiment's 1301 samples and a 4 s walk are drawn whole)."""
FIGURE_FILES = ("attitude.png", "joints.png", "feet.png")
"""The figures `run_figures` draws (feet.png only for a run with contacts, joints.png only for
one with joint commands)."""

def time_label(log: Recording) -> str:
    """The time axis of a run's figures, from the recording's first sample (`from_start`): the
    start of the motion (the experiment, the walk, the hardware run), or of the drive or the
    page's recording."""
    if log.kind == "drive":
        return "time from the recording's start (s)"
    return "time from the start of the motion (s)"

COLOURS = {"none": "tab:red", "paper": "tab:orange", "holonomic": "tab:blue", "rolling": "tab:green"}


def thinned(t: np.ndarray, y: np.ndarray, max_points: int = MAX_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """(t, y) of a curve with at most `max_points` samples: `MAX_POINTS`'s envelope, the
    samples themselves when there are few enough. t, y: (K,)."""
    n = len(t)
    if n <= max_points:
        return t, y
    edges = np.linspace(0, n, max_points // 2 + 1).astype(int)
    if y.ndim == 1 and y.dtype.kind == "f" and len(edges) > 1 and bool(np.all(np.diff(edges) > 0)):
        idx = _envelope(y, edges)
        return t[idx], y[idx]
    return _envelope_by_stretch(t, y, edges)


def _envelope(y: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """The samples `thinned` keeps of a float curve `y` (K,) cut at `edges` (increasing, every
    stretch a sample or more), found for all stretches at once: per stretch with a finite
    value its first minimum and first maximum as nanargmin and nanargmax find them (NaN
    counted as +inf, -inf), in order; its first sample where it has none. The samples
    `_envelope_by_stretch` keeps (tests/test_figures_thinned.py), without its 2500 numpy calls
    a curve: the default walk's 144 curves took most of its folder's 15 s CPU that way."""
    starts = edges[:-1]
    nan = np.isnan(y)
    has_finite = np.logical_or.reduceat(np.isfinite(y), starts)
    position = np.arange(len(y))
    beyond = len(y)  # never a stretch's first position: the stretch's own samples are smaller

    def first_where(values: np.ndarray, reduce: np.ufunc) -> np.ndarray:
        extreme = reduce.reduceat(values, starts)
        stretch = np.repeat(np.arange(len(starts)), np.diff(edges))
        return np.minimum.reduceat(np.where(values == extreme[stretch], position, beyond), starts)

    lo = first_where(np.where(nan, np.inf, y), np.minimum)
    hi = first_where(np.where(nan, -np.inf, y), np.maximum)
    pairs = np.column_stack([np.where(has_finite, np.minimum(lo, hi), starts), np.maximum(lo, hi)])
    return pairs[np.column_stack([np.ones(len(starts), dtype=bool), has_finite])]


def _envelope_by_stretch(t: np.ndarray, y: np.ndarray, edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`thinned`'s envelope one stretch at a time (any curve: `_envelope` takes the float ones)."""
    keep = []
    for a, b in zip(edges[:-1], edges[1:]):
        seg = y[a:b]
        if not np.isfinite(seg).any():
            keep.append(a)
            continue
        lo, hi = a + int(np.nanargmin(seg)), a + int(np.nanargmax(seg))
        keep += [lo, hi] if lo <= hi else [hi, lo]
    idx = np.asarray(keep)
    return t[idx], y[idx]


def from_start(logs: dict[str, Recording]) -> dict[str, Recording]:
    """`logs` with their times from the first one's first sample: a drive's and a page
    recording's times are the loop's clock (k / rate since the server's loop began: 91.6 s
    into a session), the experiment's and the walk's already start at 0 (unchanged)."""
    t0 = float(next(iter(logs.values())).times[0])
    if t0 == 0.0:
        return logs
    return {c: dataclasses.replace(log, times=log.times - t0) for c, log in logs.items()}


def margins_in(fig, left: float, right: float, bottom: float, top: float, **spacing: float) -> None:
    """`fig.subplots_adjust` with the margins in inches: the room of the axis labels and tick
    labels, which does not shrink with a narrower figure (a fraction of the width did: feet.png
    of one correction cut its y labels off). `spacing`: wspace, hspace as subplots_adjust's.
    (matplotlib's constrained layout finds the margins itself, at twice the drawing's time.)"""
    w, h = fig.get_size_inches()
    fig.subplots_adjust(left=left / w, right=1.0 - right / w, bottom=bottom / h, top=1.0 - top / h, **spacing)


def _plot(ax, t: np.ndarray, y: np.ndarray, *args: Any, **kwargs: Any) -> None:
    ax.plot(*thinned(np.asarray(t), np.asarray(y)), *args, **kwargs)


def figure_correction(corrections: Sequence[str]) -> str | None:
    """The correction the error panels and snapshots show: `rolling` if run, else the last
    corrected one, else None."""
    if "rolling" in corrections:
        return "rolling"
    corrected = [c for c in corrections if c != "none"]
    return corrected[-1] if corrected else None


def attitude_figure(path: pathlib.Path, logs: dict[str, Recording],
                    metrics: dict[str, Any], title: str | None = None) -> dict[str, Any]:
    """The paper's Figure 6: (a-c) heading, roll, pitch vs time, plan dashed and every
    correction; (d-f) error2 = |none - plan|, error3 = |corrected - plan|, error1 = error2 -
    error3 for one corrected run (`figure_correction`). `title` replaces the experiment's
    title (which reads metrics["scenario"] and metrics["robot"])."""
    chosen = figure_correction(list(logs))
    logs = from_start(logs)
    any_log = next(iter(logs.values()))
    t = any_log.times
    duration = t[any_log.n_motion - 1]
    held = any_log.n_motion < len(t)  # a hold after the motion (not in a drive)
    fig, axes = plt.subplots(2, 3, figsize=(15, 7.5), sharex=True)
    margins_in(fig, left=1.0, right=0.22, bottom=0.75, top=0.9, wspace=0.25, hspace=0.2)
    letters = "abcdef"
    for j, axis in enumerate(AXES):
        ax = axes[0, j]
        _plot(ax, t, np.degrees(any_log.plan_euler[:, j]), "k--", lw=1.4, label="plan")
        for c, log in logs.items():
            _plot(ax, log.times, np.degrees(log.euler[:, j]), color=COLOURS.get(c), lw=1.0, label=c)
        ax.set_title(f"({letters[j]}) {axis}")
        ax.set_ylabel(f"{axis} (deg)")
        ax.grid(alpha=0.3)
        if held:
            ax.axvline(duration, color="0.6", lw=0.8, ls=":")
            _end_of_motion_inset(ax, j, any_log, logs, duration)
        ax = axes[1, j]
        if chosen is not None and "none" in logs:
            e2 = np.degrees(np.abs(attitude_errors(logs["none"])[:, j]))
            e3 = np.degrees(np.abs(attitude_errors(logs[chosen])[:, j]))
            _plot(ax, t, e2, color=COLOURS["none"], lw=1.0, label="error2 = |none - plan|")
            _plot(ax, logs[chosen].times, e3, color=COLOURS.get(chosen), lw=1.0,
                    label=f"error3 = |{chosen} - plan|")
            _plot(ax, t, e2 - e3, color="k", lw=1.0, label="error1 = error2 - error3")
            red = metrics["corrections"][chosen].get("reduction_vs_none", {}).get("mean_abs_percent", {})
            if red.get(axis) is not None:
                ax.text(0.02, 0.95, f"reduction (mean|e|) {red[axis]:.1f} %", transform=ax.transAxes,
                        va="top", fontsize=9, bbox=dict(fc="white", ec="0.8", alpha=0.9))
        else:
            for c, log in logs.items():
                _plot(ax, log.times, np.degrees(np.abs(attitude_errors(log)[:, j])),
                        color=COLOURS.get(c), lw=1.0, label=f"|{c} - plan|")
        ax.axhline(0.0, color="0.5", lw=0.6)
        if held:
            ax.axvline(duration, color="0.6", lw=0.8, ls=":")
        ax.set_title(f"({letters[3 + j]}) {axis} errors")
        ax.set_ylabel(f"{axis} error (deg)")
        ax.set_xlabel(time_label(any_log))
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="upper left")
    axes[1, 0].legend(fontsize=8, loc="center left")
    which = f"errors of '{chosen}' vs 'none'" if chosen and "none" in logs else "absolute errors"
    if held:
        fig.supxlabel("dotted line: end of the motion, the goal is held after it; insets: the "
                      "last 10 % of the motion and the hold, magnified", fontsize=9, color="0.3")
    if title is not None:
        fig.suptitle(f"{title}; {which}", fontsize=11, wrap=True)
        save_figure(fig, path, dpi=110)
        plt.close(fig)
        return {"file": path.name, "error_panels_correction": chosen}
    scen, rob = metrics["scenario"], metrics["robot"]
    fig.suptitle(f"Attitude during the position-posture adjustment (paper Fig. 6), paper convention; "
                 f"{which}\nscenario {scen['name']}, robot {rob['name']} "
                 f"({rob['foot_shape']} feet, R = {rob['foot_radius_m'] * 1e3:g} mm, "
                 f"servo kp {rob['servo']['kp_Nm_per_rad']:g} N m/rad)", fontsize=11, wrap=True)
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return {"file": path.name, "error_panels_correction": chosen}


def _end_of_motion_inset(ax, j: int, plan_log: Recording, logs: dict[str, Recording],
                         duration: float) -> None:
    """An inset magnifying the end of the motion and the hold, where the corrections' curves,
    hundredths of a degree apart, separate from the plan and from each other."""
    t = plan_log.times
    t0 = 0.9 * duration
    window = t >= t0
    if window.sum() < 2:
        return
    inset = ax.inset_axes((0.56, 0.08, 0.42, 0.42))
    series = [np.degrees(plan_log.plan_euler[window, j])]
    inset.plot(t[window], series[0], "k--", lw=1.2)
    for c, log in logs.items():
        w = log.times >= t0
        y = np.degrees(log.euler[w, j])
        series.append(y)
        inset.plot(log.times[w], y, color=COLOURS.get(c), lw=1.0)
    inset.axvline(duration, color="0.6", lw=0.8, ls=":")
    # the hold's values set the scale: around the goal, a few hundredths of a degree
    hold = np.concatenate([y[-max(2, len(y) // 3):] for y in series])
    if not np.isfinite(hold).any():
        inset.remove()
        return
    lo, hi = float(np.nanmin(hold)), float(np.nanmax(hold))
    pad = max(0.25 * (hi - lo), 2e-3)
    inset.set_ylim(lo - pad, hi + pad)
    inset.set_xlim(t0, t[-1])
    inset.tick_params(labelsize=7)
    inset.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.3f"))
    inset.grid(alpha=0.3)
    ax.indicate_inset_zoom(inset, edgecolor="0.5")


# --- joints and feet ------------------------------------------------------------------------

_JOINT_NAMES = ("coxa", "femur", "tibia")


def _leg_colours(n_legs: int) -> list:
    return [plt.get_cmap("tab10")(i % 10) for i in range(n_legs)]


def joints_figure(path: pathlib.Path, robot: Robot, logs: dict[str, Recording]) -> dict[str, Any]:
    """Joint tracking and torques: for `none` and the figure's corrected run, the servo's
    tracking error (measured - commanded, deg) and its torque (N m, the torque limit dashed),
    per joint, one line per leg. A run whose servos report no position (hardware without
    replies) shows the commanded angles instead of the error; one without torques (hardware)
    has no torque row."""
    shown = [c for c in ("none", figure_correction(list(logs))) if c in logs] or [next(iter(logs))]
    shown = list(dict.fromkeys(shown))
    logs = from_start(logs)
    n = robot.n_legs
    colours = _leg_colours(n)
    max_torque = robot.spec.servo.max_torque
    rows = [(c, what) for c in shown
            for what in ("error" if logs[c].q_meas is not None else "command",
                         *(("torque",) if logs[c].torques is not None else ()))]
    fig, axes = plt.subplots(len(rows), 3, figsize=(15, 3.1 * len(rows) + 0.6), sharex=True, squeeze=False)
    fig.subplots_adjust(left=0.06, right=0.985, bottom=0.5 / (3.1 * len(rows) + 0.6) + 0.04,
                        top=1.0 - 0.55 / (3.1 * len(rows) + 0.6), wspace=0.22, hspace=0.32)
    for r, (c, what) in enumerate(rows):
        log = logs[c]
        ended = log.n_motion < len(log.times)
        duration = log.times[log.n_motion - 1]
        for j, joint in enumerate(_JOINT_NAMES):
            ax = axes[r, j]
            if what == "error":
                y = np.degrees(log.q_meas - log.q_cmd)  # (K, n_legs, 3)
                ax.set_title(f"'{c}': {joint} tracking error", fontsize=10)
                ax.set_ylabel("measured - commanded (deg)", fontsize=9)
            elif what == "command":
                y = np.degrees(log.q_cmd)
                ax.set_title(f"'{c}': {joint} commanded (no position reported)", fontsize=10)
                ax.set_ylabel("commanded (deg)", fontsize=9)
            else:
                y = log.torques
                ax.set_title(f"'{c}': {joint} torque", fontsize=10)
                ax.set_ylabel("N m", fontsize=9)
                for lim in (-max_torque, max_torque):
                    ax.axhline(lim, color="0.4", lw=0.8, ls="--")
                top = float(np.nanmax(np.abs(y[:, :, j]))) if np.isfinite(y[:, :, j]).any() else 0.0
                ax.set_ylim(-max(1.15 * top, 0.05 * max_torque), max(1.15 * top, 0.05 * max_torque))
            for i, leg in enumerate(robot.spec.legs):
                _plot(ax, log.times, y[:, i, j], color=colours[i], lw=0.9, label=leg.name)
            if ended:
                ax.axvline(duration, color="0.6", lw=0.8, ls=":")
            ax.grid(alpha=0.3)
    for j in range(3):
        axes[-1, j].set_xlabel(time_label(logs[shown[-1]]))
    axes[0, 0].legend(fontsize=7, ncol=2, loc="best")
    held = any(logs[c].n_motion < len(logs[c].times) for c in shown)
    torque = any(what == "torque" for _, what in rows)
    fig.suptitle(f"Joint tracking{' and servo torque' if torque else ''}, {robot.name} (servo kp "
                 f"{robot.spec.servo.kp:g} N m/rad"
                 + (f", torque limit +-{max_torque:g} N m, dashed where in range" if torque else
                    "; no torque measured")
                 + ("; dotted: end of motion)" if held else ")"), fontsize=11, wrap=True)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
    return {"file": path.name, "corrections": shown, "rows": [f"{c}.{what}" for c, what in rows]}


def feet_figure(path: pathlib.Path, robot: Robot, logs: dict[str, Recording],
                friction: float | None = None) -> dict[str, Any]:
    """Foot forces: per correction, each foot's normal force (N) and its friction use
    |f_t| / f_n (the friction coefficient dashed, if given), one line per leg."""
    n = robot.n_legs
    colours = _leg_colours(n)
    logs = from_start(logs)
    corrections = list(logs)
    # one correction (a drive) as wide as two: the title's lines and the axes' labels fit
    fig, axes = plt.subplots(2, len(corrections), figsize=(3.9 * max(2, len(corrections)) + 1, 6.4),
                             sharex=True, sharey="row", squeeze=False)
    margins_in(fig, left=0.85, right=0.1, bottom=0.58, top=0.77, wspace=0.08, hspace=0.25)
    for col, c in enumerate(corrections):
        log = logs[c]
        t = log.times[log.contact_index]
        duration = log.times[log.n_motion - 1]
        f_n = log.normal_force  # (M, n_legs) N
        f_t = np.linalg.norm(log.tangential_force_W, axis=2)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(f_n > 1e-6, f_t / f_n, np.nan)
        for i, leg in enumerate(robot.spec.legs):
            _plot(axes[0, col], t, f_n[:, i], color=colours[i], lw=0.9, label=leg.name)
            _plot(axes[1, col], t, ratio[:, i], color=colours[i], lw=0.9)
        axes[0, col].set_title(f"'{c}'", fontsize=10)
        if friction is not None:
            axes[1, col].axhline(friction, color="0.4", lw=0.8, ls="--")
        for ax in axes[:, col]:
            if log.n_motion < len(log.times):
                ax.axvline(duration, color="0.6", lw=0.8, ls=":")
            ax.grid(alpha=0.3)
        axes[1, col].set_xlabel(time_label(log))
    axes[0, 0].set_ylabel("normal force (N)")
    axes[1, 0].set_ylabel("|tangential| / normal")
    axes[0, 0].set_ylim(bottom=0.0)
    axes[1, 0].set_ylim(0.0, None)
    axes[0, -1].legend(fontsize=7, ncol=2, loc="lower right")
    note = f"; friction coefficient {friction:g} dashed" if friction is not None else ""
    fig.suptitle(f"Foot forces, {robot.name}: load on each foot and the share of friction it uses"
                 f"{note} (dotted: end of motion)", fontsize=11, wrap=True)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
    return {"file": path.name}


def run_figure_names(logs: dict[str, Recording]) -> list[str]:
    """The figures of `run_figures` that the recordings allow, in order: attitude (with a
    measured attitude), joints (with joint commands), feet (with contacts)."""
    first = next(iter(logs.values()))
    names = []
    if np.isfinite(first.euler).all(axis=1).sum() >= 2:  # a real robot may have no attitude sensor
        names.append("attitude")
    if first.q_cmd is not None:
        names.append("joints")
    if first.normal_force is not None and len(first.contact_index) >= 2:
        names.append("feet")
    return names


def run_figure(name: str, out: pathlib.Path, robot: Robot, logs: dict[str, Recording],
               metrics: dict[str, Any] | None, friction: float | None = None,
               attitude_title: str | None = None) -> dict[str, Any]:
    """One figure of `run_figures` drawn into `out` (`<name>.png`); what `metrics["figures"]`
    keeps of it. Only attitude reads `metrics` (joints and feet need the recordings alone)."""
    if name == "attitude":
        return attitude_figure(out / "attitude.png", logs, metrics, title=attitude_title)
    if name == "joints":
        return joints_figure(out / "joints.png", robot, logs)
    if name == "feet":
        return feet_figure(out / "feet.png", robot, logs, friction)
    raise ValueError(f"no run figure {name!r}")


def run_figures(out: pathlib.Path, robot: Robot, logs: dict[str, Recording], metrics: dict[str, Any],
                friction: float | None = None, attitude_title: str | None = None) -> dict[str, Any]:
    """Draw the figures every run folder has into `out`, those its recordings allow
    (`run_figure_names`): attitude.png, joints.png, feet.png. Returns, per figure drawn, what
    `metrics["figures"]` keeps of it. `attitude_title` replaces the experiment's title (which
    reads metrics["scenario"] and metrics["robot"])."""
    return {name: run_figure(name, out, robot, logs, metrics, friction, attitude_title)
            for name in run_figure_names(logs)}
