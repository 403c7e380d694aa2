"""What the loop plays (`loop.TargetSource`): the controller fed commands, or a planned trajectory.

- `ControllerSource`: `hexapose drive`. Tick k's targets are one `Controller.step` on the
  command in force at k / rate (the script's, or the keys read since the last tick), with the
  measured attitude when the controller levels; it writes the drive's per-tick files
  (commands.csv, joints.csv, state.csv, attitude.csv, and with the simulated robot feet.csv;
  `drive.job` module doc). Its commands come from a script, the keyboard, or a live
  `CommandSource` (the page of `hexapose serve`).
- `TrajectorySource`: `hexapose run`. `settle` s of ticks with no target (the sensor's
  reference is taken), then the plan's samples one a tick at their planned times (the plan's
  last interval may be shorter than a period), then `hold` s of ticks with no target; it
  writes run's commands.csv, the device value of every joint of every command, logged before
  it is handed to the port (`run`, docs/hardware.md).
"""

from __future__ import annotations

import math
import pathlib
from typing import TYPE_CHECKING, Any, Callable, Protocol, Sequence

import numpy as np

from ..controller import CLAMP_NAMES
from ..hardware.log import CsvLog
from ..pose import Pose
from .loop import Tick
from .record import DriveRecorder
from .stops import Stop
from .supervisor import CONTACT_N, Commanded

if TYPE_CHECKING:
    from ..controller import Command, Controller
    from .bodies import Body

__all__ = ["ControllerSource", "TrajectorySource", "CommandSource"]


_POSTURE_HELD = ("posture", "reach", "joint_limit", "margin")
"""clamps under which the body is held short of the commanded posture (`commanded`)"""


def _status_line(t: float, state: Any, clamped: list[str]) -> str:
    v = state.velocity
    p = state.pose.position
    h = state.heading[2]
    refused = state.step_refused
    return (f"t {t:6.2f} s | v {v[0]:+.3f} {v[1]:+.3f} m/s {math.degrees(v[2]):+5.1f} deg/s | "
            f"body {p[0]:+.3f} {p[1]:+.3f} {p[2]:.3f} m {math.degrees(h):+6.1f} deg | "
            f"margin {state.margin * 1e3:5.1f} mm | {'+'.join(clamped) if clamped else 'ok'}"
            + (f" | STEP REFUSED ({refused}): back off" if refused is not None else ""))


REFUSED_STAND_S = 0.5
"""s: a scripted drive whose controller refused a step stands this long with every foot down
before it stops `step_refused` (the body settles level on the ground it had)"""

STALLED_S = 0.5
"""s: a drive whose controller has done none of its walk this long in a row
(`ControllerState.stalled_s`: neither the body's motion nor the phase feasible at any share)
stops `stalled`, whatever its source (a script, the keyboard, the page): the gait would wait
for good, a foot in the air, deaf to the command to stop walking. Half a tripod cycle at the
default 1 s; a back-off at a joint's speed limit holds a tick or two (docs/controller.md,
"The gait that stalled")"""


class _NoLog:
    """Stands in for a per-tick CsvLog when the ticks are not logged (a live source)."""

    def row(self, _values: Any) -> None:
        pass

    def close(self) -> None:
        pass


class CommandSource(Protocol):
    """A live source of commands (module doc). `command` and `tick` run in the loop's thread,
    once a tick each: they must be quick."""

    quit_reason: str | None
    """set (from any thread) to end the drive at the next tick, code "quit", this reason"""

    def command(self, t: float, period: float) -> "Command": ...

    def tick(self, k: int, t: float, q: np.ndarray, state: Any, attitude: np.ndarray | None,
             body: "Body") -> None: ...


class ControllerSource:
    """The controller fed commands from a script, the keyboard or a live `CommandSource` (module doc)."""

    counted = "ticks"
    begin_event = "driving"

    def __init__(self, controller: "Controller", source: Any, body: "Body", out: pathlib.Path,
                 duration: float | None, sim_time: bool, log_ticks: bool = True, report: bool = True,
                 contacts: bool = False, scripted: bool = False, loads: bool = False) -> None:
        # source: a script of timed commands (`scripted`: `at(t)` and `end`, the drive's
        # `drive.script.CommandScript`), a (teleop, keys) pair, or a live `CommandSource`
        self.controller = controller
        self.body = body
        self.sim_time = sim_time
        self.rate = controller.rate
        self.period = 1.0 / self.rate
        self.script = source if scripted else None
        # a live CommandSource (the page of `hexapose serve`): neither a script nor (teleop, keys)
        self.live = source if self.script is None and not isinstance(source, tuple) else None
        self.teleop, self.keys = (None, None) if self.script is not None or self.live is not None else source
        self.source_name = "script" if self.script is not None else "live" if self.live is not None else "keyboard"
        if duration is None and self.script is not None:
            duration = self.script.end + 1.0
        self.duration = duration
        self.n_ticks = None if duration is None else int(math.floor(duration * self.rate + 1e-9))
        self.q0 = controller.state.joint_commands
        self.contacts = contacts  # feed the simulated feet's contact signal to the step
        self.loads = loads and contacts  # as their loads in N (`Controller.step`'s `loads`)
        # the simulated feet's loads, or a real robot's from its servos (`HardwareBody.foot_loads`:
        # NaN for a foot not heard from; fed from the tick every foot has been, before plain steps)
        self._foot_loads = getattr(body, "foot_loads", lambda: None)
        self._weighing = hasattr(body, "feet")
        # the run's Recording, written at the end (unless no report is wanted); a live source
        # records on demand instead
        self.recorder = DriveRecorder(controller, body) if log_ticks and report else None
        self.clamp_counts = {name: 0 for name in CLAMP_NAMES}
        # each step the controller refused (run.json's `step_refused`), in order
        self.refusals: list[dict[str, Any]] = []
        self._state: Any = None
        self._refused_down_s = 0.0
        self._last_command: Any = None
        self._clamped: list[str] = []
        self.uncommanded = {} if controller.level else {
            "levelling": "the controller does not level (--no-level)"}
        """what this source does not command of the supervisor's inputs, and why"""
        robot = controller.robot
        csv_log: Any = CsvLog if log_ticks else (lambda *_a: _NoLog())
        joints = [f"{n}_rad" for n in robot.joint_names]
        self.commands_log = csv_log(out / "commands.csv", ["k", "t_s", "forward_m_s", "sideways_m_s",
                                                          "turn_rad_s", "x_m", "y_m", "height_m",
                                                          "roll_rad", "pitch_rad", "yaw_rad", "gait"])
        self.joints_log = csv_log(out / "joints.csv", ["k", "t_s", *joints])
        self.state_log = csv_log(out / "state.csv", ["k", "t_s", "t_sent_s", "late_s", "x_m", "y_m", "z_m",
                                                    "heading_rad", "forward_m_s", "sideways_m_s",
                                                    "turn_rad_s", "margin_m", "clamped"])
        self.has_position = hasattr(body, "position")
        legs = robot.leg_names
        # the loads the controller was given beside the contact forces, where they are not those
        # (a simulated body's `servos` load source): the estimate, logged as read
        self._given: np.ndarray | None = None
        self.logs_given = self.loads and getattr(body, "load_source", "contacts") != "contacts"
        self.feet_log = csv_log(out / "feet.csv", ["k", "t_s", *(f"{n}.load_N" for n in legs),
                                                  *(f"{n}.contact_x_m" for n in legs),
                                                  *(f"{n}.stance" for n in legs),
                                                  *((f"{n}.given_N" for n in legs) if self.logs_given else ())]) \
            if hasattr(body, "feet") and log_ticks else None
        # a simulated body with a sensor that is not the truth: the truth beside the reading
        self.has_truth = getattr(body, "sensor", None) is not None and hasattr(body, "true_attitude")
        self.attitude_log = csv_log(out / "attitude.csv", ["k", "t_s", "heading_deg", "roll_deg", "pitch_deg",
                                                          *(("x_m", "y_m", "z_m") if self.has_position else ()),
                                                          *(("true_heading_deg", "true_roll_deg", "true_pitch_deg")
                                                            if self.has_truth else ())])

    def time_of(self, k: int) -> float:
        return k * self.period

    def begin_line(self) -> str:
        return (f"driving the {self.body.name} robot at {self.rate:g} Hz"
                + (f" for {self.duration:g} s" if self.duration is not None else "")
                + (" in simulated time" if self.sim_time else "")
                + ("" if self.script or self.live else ": w/s a/d q/e move, r/f height, arrows or i/k/j/l tilt, "
                   "u/o yaw, space stops, x quits"))

    def at(self, k: int, t: float, attitude: np.ndarray | None) -> Tick:
        last = self._state
        if last is not None and last.stalled_s >= STALLED_S:
            raise Stop("stalled", f"stalled: the controller has done none of its walk for {last.stalled_s:.2f} s "
                                  f"(neither the body's motion nor the gait's phase at any share: "
                                  f"{last.stalled_reason}); the gait cannot go on")
        if self.script is not None:
            # a script cannot back off: once the controller has refused a step and every foot is
            # back on its ground, the drive stops (a live drive stands, refused, until its
            # command walks away from the step), standing `REFUSED_STAND_S` first: the body
            # settles on its feet, level, before the loop's hold
            down = last is not None and last.step_refused is not None and bool(np.all(last.in_stance))
            self._refused_down_s = self._refused_down_s + self.period if down else 0.0
            if self._refused_down_s >= REFUSED_STAND_S:
                raise Stop("step_refused", "the controller stopped the walk before a step the legs "
                           f"cannot take: {last.step_refused_reason}")
            command = self.script.at(t)
        elif self.live is not None:
            if self.live.quit_reason is not None:
                raise Stop("quit", self.live.quit_reason)
            command = self.live.command(t, self.period)
        else:
            for key in self.keys.keys():
                self.teleop.press(key, t)
            if self.teleop.quit:
                raise Stop("quit", "quit (x)")
            command = self.teleop.command(t, self.period)
        self._command = command
        controller = self.controller
        # the attitude to the step: for levelling, and with the contact signal for the heading
        # the controller holds on it (docs/controller.md, "The heading held")
        level = attitude if controller.level or self.contacts else None
        if self.loads:
            loads = self._foot_loads()
            self._given = loads
            self._weighing = self._weighing or (loads is not None and bool(np.isfinite(loads).all()))
            q = controller.step(command, level, None, loads if self._weighing else None)
        else:
            loaded = self.body.feet()[0] > CONTACT_N if self.contacts else None  # type: ignore[attr-defined]
            q = controller.step(command, level, loaded)
        return Tick(index=k, q=q)

    def log(self, tick: Tick, t: float, sent_s: float, late_s: float,
            attitude: np.ndarray | None) -> None:
        k, command = tick.index, self._command
        state = self.controller.state
        self._state = state
        clamped = state.clamped
        self._clamped = clamped
        for name in clamped:
            self.clamp_counts[name] += 1
        at = state.step_refused_at
        if at is not None and (not self.refusals or self.refusals[-1]["at_m"] != list(at[1:4])):
            self.refusals.append({"t_s": t, "leg": at[0], "reason": state.step_refused,
                                  "why": state.step_refused_reason, "at_m": list(at[1:4]),
                                  "direction": list(at[4:6])})
        if command is not self._last_command:
            v = command.velocity
            posture = command.posture
            self.commands_log.row([k, t, *v, *(posture if posture is not None else ("",) * 6),
                                   command.gait or ""])
            self._last_command = command
        self.joints_log.row([k, t, *tick.q.reshape(-1).tolist()])
        p = state.pose.position
        vel = state.velocity
        self.state_log.row([k, t, sent_s, late_s, float(p[0]), float(p[1]), float(p[2]),
                            state.heading[2], *vel, state.margin, "+".join(clamped)])
        euler = None
        if attitude is not None:
            euler = Pose(np.zeros(3), attitude).euler("paper")  # rad, for the recorder too
            e = np.degrees(euler)
            extra = self.body.position().tolist() if self.has_position else []  # type: ignore[attr-defined]
            if self.has_truth:
                extra += np.degrees(Pose(np.zeros(3), self.body.true_attitude()).euler("paper")).tolist()  # type: ignore[attr-defined]
            self.attitude_log.row([k, t, float(e[0]), float(e[1]), float(e[2]), *extra])
        self._attitude = attitude
        if self.recorder is not None:
            self.recorder.tick(k, tick.q, command, attitude, state, euler)

    def sent(self, tick: Tick) -> None:
        pass

    def commanded(self) -> Commanded:
        """The tick's command as the supervisor compares it (`supervisor.Commanded`): the
        controller's body (its attitude in W, the levelling correction in it), its height,
        position and stance, the speed it walks at (after its filter and clamps), the levelling
        error (None while the posture is clamped)
        and whether the correction sits at its bound."""
        state = self._state
        pose = state.pose
        # the speed the controller walks the body at, after its acceleration filter and clamps:
        # a short tap on a key commands a few cm that the filter turns into a few mm, and a
        # clamped command is the controller's choice, said in state.clamped: neither is a body
        # that does not follow
        f, sd = (float(x) for x in state.velocity[:2])
        speed = math.hypot(f, sd) if math.isfinite(f + sd) else 0.0
        level = self.controller.level
        # while the posture is clamped the levelling error includes what was asked beyond the
        # legs' reach, which no correction can close: not a posture that fails to follow
        held = any(c in self._clamped for c in _POSTURE_HELD)
        error = math.hypot(*state.levelling.error[:2]) if level and not held else None
        return Commanded(R_WB=pose.rotation, up_W=np.asarray(state.levelling.up, dtype=np.float64),
                         levelling_error=error,
                         height=float(state.posture[2]), position=pose.position[:2],
                         speed=speed, needed_feet=min(3, int(np.sum(state.in_stance))),
                         levelling_at_bound=("levelling" in self._clamped) if level else None)

    def after(self, k: int, t: float, tick: Tick | None) -> None:
        if self.feet_log is not None:
            load, contact_x = self.body.feet()  # type: ignore[attr-defined]
            # plain floats and ints (a NaN contact point, a foot with no contact, is written
            # as the empty cell), so the row is joined in one pass (`hardware.log`)
            given = (np.asarray(self._given, dtype=np.float64).tolist() if self._given is not None
                     else [math.nan] * len(load)) if self.logs_given else []
            self.feet_log.row([k, t, *load.tolist(), *np.asarray(contact_x, dtype=np.float64).tolist(),
                               *np.asarray(self._state.in_stance, dtype=np.int64).tolist(), *given])
        if self.live is not None and tick is not None:
            self.live.tick(k, t, tick.q, self._state, self._attitude, self.body)

    def status_line(self, t: float) -> str:
        return _status_line(t, self._state, self._clamped)

    def close(self) -> None:
        for f in (self.commands_log, self.joints_log, self.state_log, self.attitude_log, self.feet_log):
            if f is not None:
                f.close()


class TrajectorySource:
    """A planned trajectory played sample by sample (module doc): `times` (N,) s, `q`
    (N, n_legs, 3) rad, `device` (N, n_legs, 3) the checked device values `q` is sent as (the
    log's columns, `joint_names`), `settle` and `hold` ticks with no target before and after.
    `on_step(j)` is called after sample j was handed to the body (tests interrupt from it)."""

    counted = "commands_sent"
    begin_event = "streaming"

    uncommanded = {"height": "a planned run's height is not compared", "gait": "a planned run has no gait's stance",
                   "motion": "a planned run is played as planned (no progress to judge)",
                   "levelling": "a planned run does not level"}
    """what this source does not command of the supervisor's inputs, and why"""

    def __init__(self, times: np.ndarray, q: np.ndarray, device: np.ndarray, rate: float,
                 n_settle: int, n_hold: int, out: pathlib.Path, joint_names: Sequence[str],
                 on_step: Callable[[int], None] | None = None,
                 rotations: np.ndarray | None = None) -> None:
        self.times = np.asarray(times, dtype=np.float64)
        self.q = q
        self.device = device
        self.rate = rate
        self.period = 1.0 / rate
        self.N = len(self.times)
        self.n_settle = n_settle
        self.n_hold = n_hold
        self.n_ticks = n_settle + self.N + n_hold
        self.q0 = q[0]
        self.on_step = on_step
        self.sent_error = np.full(self.N, np.nan)
        """s, each sample's send time after its deadline (NaN: not sent)"""
        self._R_WB = None if rotations is None else np.asarray(rotations, dtype=np.float64)
        if rotations is None:
            self.uncommanded = {**TrajectorySource.uncommanded, "attitude": "the plan's attitude was not given"}
        self._j = -1
        self.commands = CsvLog(out / "commands.csv", ["step", "t_plan_s", "t_sent_s", "send_error_s",
                                                      *(f"{n}.device" for n in joint_names)])

    def _sample(self, k: int) -> int:
        """tick k's sample: < 0 settling, N and beyond holding"""
        return k - self.n_settle

    def time_of(self, k: int) -> float:
        j = self._sample(k)
        if j < 0:
            return j * self.period
        if j < self.N:
            return float(self.times[j])
        return float(self.times[-1]) + (j - self.N + 1) * self.period

    def begin_line(self) -> str:
        return f"streaming {self.N} commands at {self.rate:g} Hz"

    def at(self, k: int, t: float, attitude: np.ndarray | None) -> Tick | None:
        j = self._sample(k)
        self._j = j
        return Tick(index=j, q=self.q[j]) if 0 <= j < self.N else None

    def log(self, tick: Tick, t: float, sent_s: float, late_s: float,
            attitude: np.ndarray | None) -> None:
        j = tick.index
        self.commands.row([j, float(self.times[j]), sent_s, late_s, *self.device[j].reshape(-1).tolist()])
        self.sent_error[j] = late_s

    def sent(self, tick: Tick) -> None:
        if self.on_step is not None:
            self.on_step(tick.index)

    def after(self, k: int, t: float, tick: Tick | None) -> None:
        pass

    def commanded(self) -> Commanded:
        """The plan's attitude at this tick (its first sample while settling, its last while
        holding); nothing else (`uncommanded`)."""
        if self._R_WB is None:
            return Commanded()
        return Commanded(R_WB=self._R_WB[min(max(self._j, 0), self.N - 1)])

    def status_line(self, t: float) -> str:
        j = self._j
        where = ("settling" if j < 0 else f"command {j + 1} of {self.N}" if j < self.N else "holding")
        return f"t {t:+7.3f} s | {where}"

    def close(self) -> None:
        self.commands.close()
