"""The one recorder of the real-time loop: the drive's `Recording` (kind "drive") and its run
folder's report, figures and log.npz (the page's recordings are one too, `serve.recorder`).

The loop's controller source (`sources.ControllerSource`) hands each tick to a `DriveRecorder`
(`tick`, after the send, before the body advances: everything is sampled at t_k = k / rate,
the instant whose measured attitude the controller stepped on) and at the end calls `finish`, which makes the Recording and writes,
through the one report path (`hexapose.report`), metrics.json, report.md, log.npz and the
figures (`hexapose.figures`: attitude.png, joints.png, feet.png with the simulated body).

What a drive records, per tick:
- `times` k / rate s; the whole drive is the motion (no hold);
- `q_cmd`: the joint targets sent;
- `plan_euler`: the commanded attitude against level, (heading, roll, pitch) of
  Rz(h) Ypr(yaw, pitch, roll): h the heading frame's heading, (roll, pitch, yaw) the
  controller's filtered posture (open loop: what the joints command) or, with levelling on, the
  command's own (the law's target: the posture then holds the correction too);
  `plan_positions`: the controller's body position; `plan_stance`: the controller's stance;
- `euler`: the measured attitude given to the step (NaN where the body had none);
- with the simulated body: the truth (`p_WB`, `R_WB`, `euler_true`), the measured joints and
  servo torques, and every `CONTACT_PERIOD_S` the contacts and the feet's slip velocity (its
  horizontal part: on a ramp, of a foot that slides, slightly less than the slip);
- with the real robot: the joints its servos report (`hardware.log.present_positions`), where
  they report any.
A drive's length is not known before (the keyboard): the Recording keeps the first
`limits.MAX_SAMPLES` ticks (83 min at 200 Hz; with the simulated body about 0.9 kB a tick of
arrays, which grow by doubling, so up to twice that: measured 1.8 kB a tick over 2000), the CSV
logs all of them, and metrics.json says how many were left out.
"""

from __future__ import annotations

import pathlib
import time
from typing import Any

import numpy as np

from .. import _core
from ..controller import Controller
from ..limits import MAX_SAMPLES
from ..metrics import (CONTACT_DEFINITIONS, attitude_block, contact_block, joint_tracking_block,
                       position_block, torque_block)
from ..pose import Pose
from ..progress import Steps, step_teller
from ..recording import Recording, run_start_unix_ns
from ..report import (Figure, attitude_section, feet_section, figures_section, fmt, position_section,
                      report_md, run_warnings, table, write_run_folder)
from .supervisor import report_words

__all__ = ["DriveRecorder", "DRIVE_REPORT_FILES", "METRICS_SCHEMA"]

METRICS_SCHEMA = 1
DRIVE_REPORT_FILES = ("report.md", "metrics.json", "log.npz", "attitude.png", "joints.png", "feet.png", "log.mcap")
"""The files `DriveRecorder.finish` writes (feet.png with the simulated body only)."""
_ORIGIN = np.zeros(3)
"""the position of the poses made only for their rotation's angles (never written to)"""
_ORIGIN.flags.writeable = False
CONTACT_PERIOD_S = 0.01
"""s between contact readouts of the simulated body (the experiment's and the walk's period)."""


class _Series:
    """One recorded quantity, a row a tick, kept in one growing array (doubling: a drive's
    length is not known before), not as one small array a tick."""

    def __init__(self, shape: tuple[int, ...] = (), dtype: Any = np.float64) -> None:
        self._buf = np.empty((256, *shape), dtype=dtype)
        self.n = 0

    def append(self, row: Any) -> None:
        if self.n == len(self._buf):
            self._buf = np.concatenate([self._buf, np.empty_like(self._buf)])
        self._buf[self.n] = row
        self.n += 1

    def array(self) -> np.ndarray:
        return self._buf[:self.n].copy()


class DriveRecorder:
    """Collects a drive's ticks (module doc) for `controller` driving `body`."""

    def __init__(self, controller: Controller, body: Any) -> None:
        self.robot = controller.robot
        self.correction = controller.correction
        self.rate = controller.rate
        self.level = bool(controller.level)
        self.sag = bool(controller.sag)
        self.body = body
        self.sim = getattr(body, "sim", None)  # the simulated body's SimRobot
        self.contact_every = max(1, int(round(CONTACT_PERIOD_S * self.rate)))
        self._posture_cmd = tuple(controller.state.posture)
        self._velocity6 = np.empty(6)
        n = self.robot.n_legs
        self._q_shape = (n, 3)
        self.k = _Series(dtype=np.int64)
        self.wall = _Series()
        """perf_counter time of each tick's record (a real robot's logs are on this clock)"""
        self.series = {"q_cmd": _Series((n, 3)), "plan_euler": _Series((3,)), "plan_positions": _Series((3,)),
                       "plan_stance": _Series((n,), bool), "euler": _Series((3,))}
        self.truth = {"sim_times": _Series(), "p_WB": _Series((3,)), "R_WB": _Series((3, 3)),
                      "q_meas": _Series((n, 3)), "torques": _Series((n, 3))}
        self.contacts = {"contact_index": _Series(dtype=np.int64), "normal_force": _Series((n,)),
                         "tangential_force_W": _Series((n, 3)), "p_WA": _Series((n, 3)),
                         "in_contact": _Series((n,), bool), "contact_normal_W": _Series((n, 3)),
                         "slip_velocity_W": _Series((n, 3))}
        self._sim0: float | None = None
        self._start_ns: int | None = None
        self.ticks_not_recorded = 0
        """ticks after the first `limits.MAX_SAMPLES` (the CSV logs have them, the Recording not)"""

    @property
    def ticks(self) -> int:
        """ticks recorded"""
        return self.k.n

    def tick(self, k: int, q: np.ndarray, command: Any, attitude: np.ndarray | None, state: Any,
             euler: np.ndarray | None = None) -> None:
        """Tick k: the targets `q` sent, the `command` and measured `attitude` (R_WB or None)
        the controller stepped on, its `state` after the step; `euler`: the attitude's paper
        angles (3,) rad when the caller has them already (`Pose(0, attitude).euler("paper")`,
        which also checked it is a rotation), else they are made here."""
        if command.posture is not None:
            self._posture_cmd = tuple(command.posture)
        if self.k.n >= MAX_SAMPLES:  # a keyboard drive has no length known before
            self.ticks_not_recorded += 1
            return
        posture = self._posture_cmd if self.level else tuple(state.posture)
        heading = state.heading[2]
        # a rotation by construction: its paper angles straight from the core (`Pose.euler`'s own
        # call, without a Pose that would check it again)
        R_cmd = Pose.from_euler(_ORIGIN, (heading + posture[5], posture[4], posture[3]), "ypr").rotation
        i = self.k.n
        if i == 0:  # the wall clock at tick 0 (the run's start, or SOURCE_DATE_EPOCH's)
            self._start_ns = run_start_unix_ns(k / self.rate)
        self.k.append(k)
        self.wall.append(time.perf_counter())
        s = self.series
        s["q_cmd"].append(np.reshape(q, self._q_shape))
        s["plan_euler"].append(_core.matrices_to_euler(R_cmd[None], "paper")[0])
        s["plan_positions"].append(state.pose.position)
        s["plan_stance"].append(state.in_stance)
        if attitude is not None and euler is None:
            euler = Pose(_ORIGIN, attitude).euler("paper")
        s["euler"].append(euler if attitude is not None else np.nan)
        sim = self.sim
        if sim is None:
            return
        if self._sim0 is None:
            self._sim0 = sim.time
        t = self.truth
        t["sim_times"].append(sim.time - self._sim0)
        t["p_WB"].append(sim.body_position())
        t["R_WB"].append(sim.body_rotation())
        t["q_meas"].append(sim.joint_angles())
        t["torques"].append(sim.joint_torques())
        if i % self.contact_every == 0:
            from ..sim.playback import slip_velocities

            c = sim.foot_contacts()
            cs = self.contacts
            cs["contact_index"].append(i)
            cs["normal_force"].append(c.normal_force)
            cs["tangential_force_W"].append(c.tangential_force_W)
            cs["p_WA"].append(c.p_WA)
            cs["in_contact"].append(c.in_contact)
            cs["contact_normal_W"].append(c.normal_W)
            cs["slip_velocity_W"].append(slip_velocities(sim, c.p_WA, self._velocity6))

    # --- the end ---------------------------------------------------------------------------

    def times(self) -> np.ndarray:
        """(K,) s, the recorded ticks' controller times k / rate."""
        return self.k.array().astype(np.float64) / self.rate

    def wall_times(self) -> np.ndarray:
        """(K,) s, perf_counter at each recorded tick."""
        return self.wall.array()

    def recording(self, q_meas: np.ndarray | None = None) -> Recording | None:
        """The drive's Recording (None before its second tick); `q_meas` (K, n_legs, 3) rad,
        the joints a real robot reported, for a body without its own."""
        K = self.k.n
        if K < 2:
            return None
        times = self.times()
        truth: dict[str, Any] = {}
        if self.sim is not None:
            t = {name: x.array() for name, x in self.truth.items()}
            truth = dict(t, sim_times=t["sim_times"] - t["sim_times"][0] + times[0],
                         euler_true=_core.matrices_to_euler(np.ascontiguousarray(t["R_WB"]), "paper"),
                         **{name: x.array() for name, x in self.contacts.items()},
                         warnings=self.sim.warnings())
        elif q_meas is not None:
            truth = dict(q_meas=q_meas)
        return Recording(kind="drive", correction=self.correction, times=times, n_motion=K,
                         **{name: x.array() for name, x in self.series.items()}, **truth,
                         start_unix_ns=self._start_ns)

    def finish(self, out: pathlib.Path, summary: dict[str, Any], q_meas: np.ndarray | None = None,
               files_note: str | None = None, steps: Steps | None = None) -> dict[str, Any]:
        """Write the folder's report.md, metrics.json, log.npz and figures into `out` from
        what was recorded and the loop's `summary` (run.json's); returns metrics.json's
        content (with `figures` and `warnings`). Whatever fails to draw is named in the
        report, which stands without it. `files_note`: the report's line on the folder's
        other files (None: a drive's, its CSV logs written tick by tick). `steps` is told each
        step as it begins (`progress.Steps`: the metrics, each figure, the report, log.npz,
        log.mcap), for a progress line: a long drive's folder takes seconds."""
        from ..figures import run_figure, run_figure_names

        rec = self.recording(q_meas)
        recordings = {self.correction: rec} if rec is not None else {}
        names = run_figure_names(recordings) if rec is not None else []
        tell = step_teller(steps, ["metrics", *(f"{name}.png" for name in names), "report.md",
                                   *(("log.npz", "log.mcap") if rec is not None else ())])
        tell("metrics")
        metrics = self.metrics(rec, summary)
        if rec is not None:
            title = (f"Attitude while driving ({summary.get('body')} body, correction '{self.correction}'): "
                     f"measured vs commanded, paper convention\nrobot {self.robot.name}")
            try:
                metrics["figures"] = {}
                for name in names:  # `figures.run_figures`, one figure a step
                    tell(f"{name}.png")
                    metrics["figures"][name] = run_figure(name, out, self.robot, recordings, metrics, None, title)
            except Exception as exc:  # noqa: BLE001 - the report stands without them
                metrics["figures"] = {"error": f"{type(exc).__name__}: {exc}"}
        metrics["warnings"] = run_warnings(metrics, self.robot) if rec is not None else []
        tell("report.md")
        write_run_folder(out, recordings, metrics, self._report(metrics, summary, out, files_note), robot=self.robot,
                         before=tell)
        return metrics

    def metrics(self, rec: Recording | None, summary: dict[str, Any]) -> dict[str, Any]:
        robot = self.robot
        out: dict[str, Any] = {
            "schema": METRICS_SCHEMA,
            "drive": {"body": summary.get("body"), "source": summary.get("source"), "clock": summary.get("clock"),
                      "control_rate_Hz": self.rate, "ticks": summary.get("ticks"), "levelling": self.level,
                      "sag_compensation": self.sag,
                      "code": summary.get("code"), "contact_period_s": self.contact_every / self.rate,
                      "ticks_recorded": self.ticks, "ticks_not_recorded": self.ticks_not_recorded},
            "robot": {"name": robot.name, "n_legs": robot.n_legs, "legs": list(robot.leg_names),
                      "foot_shape": robot.foot_shape, "foot_radius_m": robot.foot_radius,
                      "servo": {"kp_Nm_per_rad": robot.spec.servo.kp, "max_torque_Nm": robot.spec.servo.max_torque}},
            "definitions": {
                "motion": "the whole drive, tick 0 to the last tick sent (a drive has no hold)",
                "plan": "what the controller commands: its body position and stance, and the attitude "
                        "Rz(heading) Ypr(posture yaw, pitch, roll) against level (with levelling on, the "
                        "command's posture, the levelling law's target; else the controller's filtered one)",
                "attitude": "measured - commanded, paper convention (heading, roll, pitch), over the ticks "
                            "with a measurement",
                "position": "|p_sim - p_controller| (the simulated body only), each relative to its start",
                **CONTACT_DEFINITIONS,
            },
            "corrections": {},
        }
        if rec is None:
            return out
        block: dict[str, Any] = {}
        measured = np.isfinite(rec.euler).all(axis=1)
        if measured.sum() >= 2:
            keep = np.flatnonzero(measured)
            sub = Recording(kind="drive", correction=rec.correction, times=rec.times[keep], n_motion=len(keep),
                            plan_euler=rec.plan_euler[keep], euler=rec.euler[keep])
            block["attitude"] = attitude_block(sub, relative=False)
            block["attitude_relative_to_settled_start"] = attitude_block(sub, relative=True)
            block["attitude"]["instants"] = int(len(keep))
        if rec.p_WB is not None:
            block["position_relative_to_start"] = position_block(rec, relative=True)
            block["moved_m"] = [float(v) for v in rec.p_WB[-1] - rec.p_WB[0]]
            block["commanded_moved_m"] = [float(v) for v in rec.plan_positions[-1] - rec.plan_positions[0]]
        if rec.q_meas is not None:
            block["joint_tracking"] = joint_tracking_block(rec, robot)
        if rec.torques is not None:
            block["torques"] = torque_block(rec, robot)
        if rec.normal_force is not None and len(rec.contact_index) >= 2:
            block["contacts"] = contact_block(rec, robot.leg_names)
        if rec.warnings is not None:
            block["mujoco_warnings"] = dict(rec.warnings)
        out["corrections"][rec.correction] = block
        return out

    def _report(self, metrics: dict[str, Any], s: dict[str, Any], out: pathlib.Path,
                files_note: str | None = None) -> str:
        d = metrics["drive"]
        j = s.get("jitter", {})
        sections: list[list[str]] = [[
            f"**Ended: {s.get('reason')}** (code `{s.get('code')}`; on stop: {s.get('on_stop')}).", "",
            *table(["", ""], [["ticks sent", f"{s.get('ticks')} at {self.rate:g} Hz ({d['clock']} clock), "
                                             f"correction `{self.correction}`, levelling {'on' if self.level else 'off'}"],
                              ["step rate achieved", f"{fmt(s.get('step_rate_Hz'), 1)} Hz"
                               + (f", {s['late_ticks']} late ticks (> half a period)"
                                  if s.get("late_ticks") is not None else "")],
                              *([["send-time error (ms)", f"median {fmt(j.get('median_ms'), 3)}, p99 "
                                                          f"{fmt(j.get('p99_ms'), 3)}, max {fmt(j.get('max_ms'), 3)}"]]
                                if "jitter" in s else []),
                              ["clamps", ", ".join(f"{n} {c}" for n, c in s.get("clamps", {}).items()) or "none"],
                              ["supervisor", report_words(s.get("supervisor"))],
                              *_sim_rows(s.get("body_summary") or {})]),
            ""]]
        corr = metrics["corrections"]
        b = corr.get(self.correction, {})
        if "attitude" in b:
            sections.append(attitude_section(
                {self.correction: {"stats": b["attitude"]["motion"], "final": b["attitude"]["final_deg"],
                                   "relative": b["attitude_relative_to_settled_start"]["motion"]}},
                "Attitude against the command (deg)",
                "error = measured - commanded (module `drive.record`), paper convention; final: the mean "
                "over the last 0.2 s."))
        if "position_relative_to_start" in b:
            p = b["position_relative_to_start"]["motion"]
            sections.append(position_section({self.correction: (p["rms_m"], p["max_m"], None)},
                                             "Simulated body against the controller's, each from its start (mm)")
                            + ["Moved (m, x / y / z): simulated " + " / ".join(fmt(v, 4) for v in b["moved_m"])
                               + ", commanded " + " / ".join(fmt(v, 4) for v in b["commanded_moved_m"]), ""])
        if "joint_tracking" in b:
            jt = b["joint_tracking"]
            sections.append(["## Joint tracking (deg)", "",
                             f"measured - commanded over the drive: RMS {fmt(jt['rms_deg'], 3)}, max abs "
                             f"{fmt(jt['max_abs_deg'], 3)} (joint {jt['max_abs_joint']}); "
                             f"{jt['instants']} instants with a measurement.", ""])
        sections.append(feet_section(corr, list(self.robot.leg_names)))
        fig = metrics.get("figures", {})
        figures = figures_section([
            Figure("attitude.png", "Attitude measured against the command (paper convention) and its error:"),
            Figure("joints.png", "Joint tracking error (measured - commanded) and servo torque, per joint and leg:"),
            Figure("feet.png", "Foot forces: the load on each foot and the share of friction it uses:"),
        ], out)
        notes = ([f"The recording keeps the first {self.ticks} ticks; {self.ticks_not_recorded} later ones "
                  "are in the CSV logs only (`limits.MAX_SAMPLES`)."] if self.ticks_not_recorded else [])
        notes.append(files_note if files_note is not None else
                     "Files: `run.json` (why it ended, timing, clamps), `metrics.json` (every number here), "
                     "`log.npz` (the recording's arrays), the CSV logs written tick by tick (`commands.csv`, "
                     "`joints.csv`, `state.csv`, `attitude.csv`, `feet.csv` with the simulated body, `servo.csv`, "
                     "`imu.csv` with the real one), `events.jsonl`, `robot.toml`.")
        if "error" in fig:
            notes.insert(0, f"The figures failed: {fig['error']}.")
        return report_md(f"Drive: the {d['body']} robot `{self.robot.name}` ({d['source']})",
                         "The online controller stepped at the control rate (docs/controller.md), "
                         "its commands and the body's measurements recorded at every tick.",
                         None, sections, warnings=metrics.get("warnings", ()), figures=figures, notes=notes)



def _sim_rows(b: dict[str, Any]) -> list[list[str]]:
    """The simulated body's ground and sensor (`bodies.SimBody.summary`), for the report."""
    if b.get("body") != "sim" or "friction" not in b:
        return []
    sensor = b.get("sensor")
    rows = [["simulated ground", f"friction {b['friction']:g}; loaded feet at the friction cone "
                                 f"{100 * b['friction_at_cone_share']:.1f} % of the time (peak use "
                                 f"{b['friction_use_peak']:.2f} of the cone); legs and body against the "
                                 f"terrain: {b['limb_collision']}, deepest {1e3 * b['limb_terrain_penetration_m']:.1f} mm"
                                 + (f" ({b['limb_terrain_penetration_geom']})" if b['limb_terrain_penetration_geom'] else "")],
            ["simulated sensor", "perfect (the truth)" if sensor == "perfect" else
             f"hardware-like: seed {sensor['seed']}, noise {sensor['noise_deg']} deg, bias sigma "
             f"{sensor['bias_sigma_deg']} deg, {sensor['rate']:g} Hz, latency {1e3 * sensor['latency']:g} ms, "
             f"resolution {sensor['resolution_deg']:g} deg"]]
    return rows
