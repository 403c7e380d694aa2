"""The page's record button: the ticks between start and stop, as a `Recording` and a run folder.

`SessionRecorder.add` runs in the drive loop's thread once a tick while recording (a few array
copies); `stop` builds one `hexapose.recording.Recording` (kind "drive": the same run as
`hexapose drive`'s, its commands from the page) and `write_folder` writes the run folder from
that Recording alone, so every other writer of a Recording (log.npz here, MCAP and the report
when they take a Recording) can be handed the same object:

  joints.csv    k, t_s, <leg>.<joint>_rad: the targets of every tick (as drive's)
  state.csv     k, t_s, the controller's body in W (x, y, z m, heading rad), velocity after the
                clamps, margin (m), clamps (names joined by +)
  attitude.csv  k, t_s, measured (heading, roll, pitch) deg, paper convention; with the
                simulated robot also its true position (x, y, z m)
  feet.csv      k, t_s, each foot's load (N) and whether the controller has it in stance
                (the simulated robot)
  log.npz       the Recording's arrays (`recording.save_npz`, keyed by the correction)
  robot.toml    the robot file; run.json: what was recorded, how long, clamps counted by name

A recording stops itself at `max_ticks` (memory: about 2 kB a tick, so 120 000 ticks, the
default, are about 250 MB: 10 minutes at 200 Hz, 2 at 1 kHz).
"""

from __future__ import annotations

import datetime
import json
import pathlib
import threading
from typing import Any

import numpy as np

from ..controller import CLAMP_NAMES, Controller
from ..pose import Pose
from ..recording import Recording, save_npz

__all__ = ["SessionRecorder", "write_folder"]


def _paper_euler(R: np.ndarray) -> np.ndarray:
    return Pose(np.zeros(3), R).euler("paper")


class SessionRecorder:
    """Ticks between `start` and `stop` (module doc). Thread-safe start/stop."""

    def __init__(self, controller: Controller, max_ticks: int = 120_000) -> None:
        self.controller = controller
        self.max_ticks = max_ticks
        self.active = False
        self.out: pathlib.Path | None = None
        self.stopped_reason: str | None = None
        self._lock = threading.Lock()
        self._rows: dict[str, list[Any]] = {}

    def start(self, out: pathlib.Path) -> None:
        with self._lock:
            self._rows = {n: [] for n in ("k", "t", "q", "p", "R", "heading", "velocity", "margin",
                                          "clamps", "stance", "meas", "true_p", "true_R", "q_meas",
                                          "loads")}
            self.out = out
            self.stopped_reason = None
            self.active = True

    def add(self, k: int, t: float, q: np.ndarray, state: Any, attitude: np.ndarray | None,
            body: Any, loads: np.ndarray | None) -> None:
        with self._lock:
            if not self.active:
                return
            r = self._rows
            if len(r["t"]) >= self.max_ticks:
                self.active = False
                self.stopped_reason = (f"recording stopped at its limit of {self.max_ticks} ticks "
                                       f"({self.max_ticks / self.controller.rate:g} s)")
                return
            pose = state.pose
            r["k"].append(k)
            r["t"].append(t)
            r["q"].append(np.array(q, dtype=np.float64))
            r["p"].append(pose.position)
            r["R"].append(pose.rotation)
            r["heading"].append(state.heading[2])
            r["velocity"].append(state.velocity)
            r["margin"].append(state.margin)
            r["clamps"].append("+".join(state.clamped))
            r["stance"].append(np.array(state.in_stance, dtype=bool))
            r["meas"].append(attitude)
            sim = getattr(body, "sim", None)
            r["true_p"].append(sim.body_position().copy() if sim is not None else None)
            r["true_R"].append(sim.body_rotation().copy() if sim is not None else None)
            r["q_meas"].append(sim.joint_angles().copy() if sim is not None else None)
            r["loads"].append(loads)

    def stop(self) -> tuple[Recording, dict[str, Any]] | None:
        """End the recording; the Recording and the side columns (margin, clamps, velocity,
        heading, k) the folder writes, or None when no tick was recorded."""
        with self._lock:
            self.active = False
            rows, self._rows = self._rows, {}
        if not rows or not rows["t"]:
            return None
        return _recording(self.controller, rows), {
            "k": np.asarray(rows["k"]), "heading": np.asarray(rows["heading"]),
            "velocity": np.asarray(rows["velocity"]), "margin": np.asarray(rows["margin"]),
            "clamps": rows["clamps"]}


def _stack(values: list[Any]) -> np.ndarray | None:
    if any(v is None for v in values):
        return None
    return np.stack([np.asarray(v, dtype=np.float64) for v in values])


def _recording(controller: Controller, r: dict[str, list[Any]]) -> Recording:
    times = np.asarray(r["t"]) - r["t"][0]
    R = np.stack(r["R"])
    meas = _stack(r["meas"])
    true_R = _stack(r["true_R"])
    loads = _stack(r["loads"])
    K = len(times)
    return Recording(
        kind="drive",
        correction=controller.correction,
        times=times,
        n_motion=K,
        plan_euler=np.stack([_paper_euler(m) for m in R]),
        euler=(np.stack([_paper_euler(m) for m in meas]) if meas is not None
               else np.full((K, 3), np.nan)),
        plan_positions=np.stack(r["p"]),
        plan_stance=np.stack(r["stance"]),
        q_cmd=np.stack(r["q"]),
        p_WB=_stack(r["true_p"]),
        R_WB=true_R,
        R_WB_imu=meas,
        euler_true=np.stack([_paper_euler(m) for m in true_R]) if true_R is not None else None,
        q_meas=_stack(r["q_meas"]),
        contact_index=np.arange(K) if loads is not None else None,
        normal_force=loads,
    )


def _csv(path: pathlib.Path, header: list[str], columns: list[np.ndarray | list[Any]]) -> None:
    n = len(columns[0])
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(",".join(header) + "\n")
        for i in range(n):
            f.write(",".join(_cell(c[i]) for c in columns) + "\n")


def _cell(v: Any) -> str:
    if isinstance(v, (bool, np.bool_)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return "" if np.isnan(v) else repr(float(v))
    return str(v)


def write_folder(rec: Recording, side: dict[str, Any], controller: Controller, out: pathlib.Path) -> pathlib.Path:
    """The run folder of a recording (module doc); returns `out`."""
    robot = controller.robot
    out.mkdir(parents=True, exist_ok=True)
    (out / "robot.toml").write_text(robot.spec.text, encoding="utf-8")
    k, t = side["k"], rec.times
    K = len(t)
    q = rec.q_cmd.reshape(K, -1)  # type: ignore[union-attr]
    _csv(out / "joints.csv", ["k", "t_s", *(f"{n}_rad" for n in robot.joint_names)],
         [k, t, *q.T])
    p = rec.plan_positions
    v = side["velocity"]
    _csv(out / "state.csv", ["k", "t_s", "x_m", "y_m", "z_m", "heading_rad", "forward_m_s",
                             "sideways_m_s", "turn_rad_s", "margin_m", "clamped"],
         [k, t, p[:, 0], p[:, 1], p[:, 2], side["heading"], v[:, 0], v[:, 1], v[:, 2],  # type: ignore[index]
          side["margin"], side["clamps"]])
    e = np.degrees(rec.euler)
    att_cols: list[Any] = [k, t, e[:, 0], e[:, 1], e[:, 2]]
    att_head = ["k", "t_s", "heading_deg", "roll_deg", "pitch_deg"]
    if rec.p_WB is not None:
        att_cols += [rec.p_WB[:, 0], rec.p_WB[:, 1], rec.p_WB[:, 2]]
        att_head += ["x_m", "y_m", "z_m"]
    _csv(out / "attitude.csv", att_head, att_cols)
    legs = robot.leg_names
    if rec.normal_force is not None:
        _csv(out / "feet.csv", ["k", "t_s", *(f"{n}.load_N" for n in legs), *(f"{n}.stance" for n in legs)],
             [k, t, *rec.normal_force.T, *rec.plan_stance.T])  # type: ignore[union-attr]
    save_npz(out / "log.npz", {rec.correction: rec})
    counts = {n: 0 for n in CLAMP_NAMES}
    for c in side["clamps"]:
        for name in filter(None, c.split("+")):
            counts[name] = counts.get(name, 0) + 1
    summary = {
        "kind": "serve recording",
        "robot": robot.name,
        "correction": controller.correction,
        "control_rate_Hz": controller.rate,
        "ticks": K,
        "controller_time_s": float(t[-1]) if K else 0.0,
        "first_tick": int(k[0]),
        "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "clamps": {n: c for n, c in counts.items() if c},
        "files": sorted(f.name for f in out.iterdir()) + ["run.json"],
    }
    (out / "run.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    return out
