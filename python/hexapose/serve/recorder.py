"""The page's record button: the ticks between start and stop, recorded as `hexapose drive` records them.

A recording is a `runtime.record.DriveRecorder` (the drive's own: the same Recording, kind
"drive", and the same report path) fed by `SessionRecorder.add` once a tick in the drive loop's
thread while recording. The DriveRecorder is made at the first tick after `start`, in that
thread, for the controller the loop steps and the body it drives (the controller's state is read
there, never from the web thread while the loop steps it); a new controller (a correction or
levelling change) is a new loop with a new `PageSource`, and its recorder, so a recording never
outlives its controller: the server ends it before the restart. `stop` hands the ticks over
(`RecordedTicks`) and `write_folder` writes the run folder:

  report.md, metrics.json, log.npz, log.mcap, attitude.png, joints.png, feet.png (the simulated
                body)   written by `DriveRecorder.finish`, as every drive's (docs/controller.md)
  joints.csv    k, t_s, <leg>.<joint>_rad: the targets of every tick (as drive's)
  state.csv     k, t_s, the controller's body in W (x, y, z m, heading rad), velocity after the
                clamps, margin (m), clamps (names joined by +)
  attitude.csv  k, t_s, measured (heading, roll, pitch) deg, paper convention (empty without a
                measurement); with the simulated robot also its true position (x, y, z m)
  robot.toml    the robot file; run.json: what was recorded, how long, clamps counted by name

The CSVs are written from the Recording (t_s its times: the controller's k / rate, the loop's
clock, so they match the loop's events and the page's frames) and the few columns it has no
place for (heading, velocity, margin, clamps). The loop tells the page of a tick after the
body's advance (`runtime.sources.ControllerSource.after`): in real time the simulation is then at
the wall clock of the tick's send, so its truth is sampled at that instant, not before the send
as in `hexapose drive`.

A recording stops itself at `max_ticks` (memory: about 2 kB a tick with the simulated body, so
120 000 ticks, the default, are about 250 MB: 10 minutes at 200 Hz, 2 at 1 kHz).
"""

from __future__ import annotations

import datetime
import json
import pathlib
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..controller import CLAMP_NAMES, Controller
from ..runtime.record import DRIVE_REPORT_FILES, DriveRecorder
from ..limits import MAX_SAMPLES
from ..outputs import replacing, write_text
from ..recording import Recording

__all__ = ["SessionRecorder", "RecordedTicks", "write_folder", "SERVE_RECORDING_FILES"]

SERVE_RECORDING_FILES = ("run.json", *DRIVE_REPORT_FILES, "joints.csv", "state.csv", "attitude.csv",
                         "robot.toml")
"""What `write_folder` may write (the figures and log.mcap as `DriveRecorder.finish` manages)."""


@dataclass
class RecordedTicks:
    """A recording's ticks (`SessionRecorder.stop`): the DriveRecorder that took them, the body's
    name, the tick indices and the columns a Recording has no place for (one row a tick)."""

    drive: DriveRecorder
    body: str
    heading: np.ndarray
    """(K,) rad, the heading frame's heading in W"""
    velocity: np.ndarray
    """(K, 3) forward, sideways (m/s), turn (rad/s) after the clamps"""
    margin: np.ndarray
    """(K,) m, the stability margin"""
    clamps: list[str]
    """what was clamped at each tick, names joined by +"""

    @property
    def ticks(self) -> int:
        return self.drive.ticks


class SessionRecorder:
    """Ticks between `start` and `stop` (module doc). Thread-safe start/stop."""

    def __init__(self, controller: Controller, max_ticks: int = 120_000) -> None:
        self.controller = controller
        self.max_ticks = min(max_ticks, MAX_SAMPLES)  # the DriveRecorder keeps no more
        self.active = False
        self.out: pathlib.Path | None = None
        self.stopped_reason: str | None = None
        self._lock = threading.Lock()
        self._drive: DriveRecorder | None = None
        self._body = ""
        self._side: dict[str, list[Any]] = {}

    def start(self, out: pathlib.Path) -> None:
        with self._lock:
            self._drive = None  # made at the first tick, in the loop's thread (module doc)
            self._side = {"heading": [], "velocity": [], "margin": [], "clamps": []}
            self.out = out
            self.stopped_reason = None
            self.active = True

    def add(self, k: int, q: np.ndarray, command: Any, attitude: np.ndarray | None, state: Any,
            body: Any) -> None:
        """Tick k (the loop's thread): the targets `q` sent, the `command` the controller
        stepped on with the measured `attitude` (R_WB or None), its `state` after the step, and
        the `body` driven."""
        with self._lock:
            if not self.active:
                return
            if self._drive is None:
                self._drive = DriveRecorder(self.controller, body)
                self._body = str(getattr(body, "name", type(body).__name__))
            if self._drive.ticks >= self.max_ticks:
                self.active = False
                self.stopped_reason = (f"recording stopped at its limit of {self.max_ticks} ticks "
                                       f"({self.max_ticks / self.controller.rate:g} s)")
                return
            self._drive.tick(k, q, command, attitude, state)
            s = self._side
            s["heading"].append(state.heading[2])
            s["velocity"].append(tuple(state.velocity))
            s["margin"].append(state.margin)
            s["clamps"].append("+".join(state.clamped))

    def stop(self) -> RecordedTicks | None:
        """End the recording; its ticks, or None when fewer than two were recorded (a Recording
        needs two)."""
        with self._lock:
            self.active = False
            drive, side, self._drive, self._side = self._drive, self._side, None, {}
        if drive is None or drive.ticks < 2:
            return None
        return RecordedTicks(drive=drive, body=self._body, heading=np.asarray(side["heading"], dtype=np.float64),
                             velocity=np.asarray(side["velocity"], dtype=np.float64).reshape(-1, 3),
                             margin=np.asarray(side["margin"], dtype=np.float64), clamps=side["clamps"])


def _csv(path: pathlib.Path, header: list[str], columns: list[np.ndarray | list[Any]]) -> None:
    n = len(columns[0])
    with replacing(path, "w", encoding="utf-8", newline="") as f:  # written at the end, whole
        f.write(",".join(header) + "\n")
        for i in range(n):
            f.write(",".join(_cell(c[i]) for c in columns) + "\n")


def _cell(v: Any) -> str:
    if isinstance(v, (float, np.floating)):
        return "" if np.isnan(v) else repr(float(v))
    return str(v)


def _write_csvs(rec: Recording, ticks: RecordedTicks, k: np.ndarray, out: pathlib.Path) -> None:
    robot = ticks.drive.robot
    t = rec.times
    K = len(t)
    q = rec.q_cmd.reshape(K, -1)  # type: ignore[union-attr]
    _csv(out / "joints.csv", ["k", "t_s", *(f"{n}_rad" for n in robot.joint_names)], [k, t, *q.T])
    p, v = rec.plan_positions, ticks.velocity
    _csv(out / "state.csv", ["k", "t_s", "x_m", "y_m", "z_m", "heading_rad", "forward_m_s",
                             "sideways_m_s", "turn_rad_s", "margin_m", "clamped"],
         [k, t, p[:, 0], p[:, 1], p[:, 2], ticks.heading, v[:, 0], v[:, 1], v[:, 2],  # type: ignore[index]
          ticks.margin, ticks.clamps])
    e = np.degrees(rec.euler)
    att_cols: list[Any] = [k, t, e[:, 0], e[:, 1], e[:, 2]]
    att_head = ["k", "t_s", "heading_deg", "roll_deg", "pitch_deg"]
    if rec.p_WB is not None:
        att_cols += [rec.p_WB[:, 0], rec.p_WB[:, 1], rec.p_WB[:, 2]]
        att_head += ["x_m", "y_m", "z_m"]
    _csv(out / "attitude.csv", att_head, att_cols)


def write_folder(ticks: RecordedTicks, out: pathlib.Path, reason: str | None = None) -> dict[str, Any]:
    """The run folder of a recording (module doc) in `out`; `reason`: why it ended (None: the
    page stopped it). Returns run.json's content; a report that fails is named there
    (`report_error`), the CSVs and run.json stand."""
    drive = ticks.drive
    robot = drive.robot
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "robot.toml", robot.spec.text)
    k = drive.k.array()
    wall = drive.wall_times()
    K = len(k)
    counts = {n: 0 for n in CLAMP_NAMES}
    for c in ticks.clamps:
        for name in filter(None, c.split("+")):
            counts[name] = counts.get(name, 0) + 1
    summary: dict[str, Any] = {
        "kind": "serve recording",
        "code": "recorded",
        "reason": reason or "stopped from the page",
        "on_stop": "the robot kept on under the page's commands",
        "robot": robot.name,
        "body": ticks.body,
        "correction": drive.correction,
        "levelling": drive.level,
        "source": "page",
        "clock": "wall",
        "control_rate_Hz": drive.rate,
        "ticks": K,
        "first_tick": int(k[0]),
        "controller_time_s": K / drive.rate,
        "wall_time_s": float(wall[-1] - wall[0]),
        "step_rate_Hz": (K - 1) / float(wall[-1] - wall[0]) if wall[-1] > wall[0] else None,
        "clamps": {n: c for n, c in counts.items() if c},
        "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }

    def write_run_json() -> None:
        summary["files"] = [f for f in SERVE_RECORDING_FILES if (out / f).exists() or f == "run.json"]
        write_text(out / "run.json", json.dumps(summary, indent=2) + "\n")

    rec = drive.recording()
    assert rec is not None  # stop hands over two ticks or more
    _write_csvs(rec, ticks, k, out)
    del rec
    write_run_json()  # first: the folder's core stands if the report fails
    try:
        drive.finish(out, summary, files_note=(
            "Files: `run.json` (what was recorded, clamps counted), `metrics.json` (every number here), "
            "`log.npz` and `log.mcap` (the recording's arrays), the CSV logs (`joints.csv`, `state.csv`, "
            "`attitude.csv`), `robot.toml`; the server's loop folder beside it has its events."))
    except Exception as exc:  # noqa: BLE001 - the CSVs and run.json are the recording's record
        summary["report_error"] = f"{type(exc).__name__}: {exc}"
    write_run_json()
    return summary
