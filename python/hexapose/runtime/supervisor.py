"""The supervisor of the one real-time loop: it stops the robot when the body does not do what it
was commanded (issue 16, item 3; docs/controller.md, "Supervisor").

At each tick, once the body has caught up with the clock (`loop.run_loop`), `Supervisor.check`
compares what the body measures (`Measurement`: its attitude against gravity, and where the
body measures them its height above the ground, its position and each foot's load) with what
the source commanded at that tick (`Commanded`), and returns a `Trip` (a `stops.Stop`) when a
rule has held long enough. The loop raises it: the body is stopped as on every other stop (no
further target, hold, then the torque policy: `Body.stop`), and the run's code names the rule:

- `fell`: the body's up (against gravity, in the body frame) is more than `tilt_margin` from
  both what was commanded and where the legs put it, for `debounce_s`. Commanded: the
  controller's body attitude in its W (its posture's roll and pitch, the levelling correction
  included) seen through the controller's own estimate of up (levelling: the command's
  attitude against gravity; open loop: W taken as level), or the plan's attitude. Where the
  legs put it: the same attitude in W seen against gravity as it was at the start (the first
  measurement: the body starts standing on its feet where the source starts it, so whatever
  tilt it has then is the ground's, and W is fixed for the run). So a commanded tilt is never a
  fall, nor is starting on a slope (levelling has not closed its error yet, open loop it never
  does), nor is the body levelled while its legs cross a step (the controller's body then
  differs from the true one by a few degrees): a body that is neither where it was asked to be
  nor where its legs hold it has fallen;
- `dropped`: the body's height above the ground is below the commanded height by more than
  `drop_margin` for `debounce_s` (only where the body measures its height: the simulated
  robot; a real robot does not);
- `unloaded`: fewer feet carry load than the gait needs (three, or the feet the controller has
  in stance when fewer) for longer than `handover_s` (only where the body measures the feet's
  loads: the simulated robot's normal forces, a real robot's estimated from its servos' Present
  Load where they report it, `HardwareBody.foot_loads`);
- `stuck`: over the last `stuck_s`, the controller walked its body at least `stuck_distance`
  (its velocity after its filter and clamps: a key tapped for 0.2 s is a few mm, not the
  command's few cm) and the measured body made less than `stuck_progress` of it (only where
  the body measures its position: against the controller's own body it always follows); where
  the body measures its position, of the controller's own body's displacement over the window
  when that is less (a posture that moves the body against its walk, as levelling does on a
  ramp, takes the walk's progress back, and the measured body that follows it is not stuck); or,
  levelling, the levelling error (the commanded attitude against gravity less the measured)
  stayed above `stuck_tilt` for `stuck_s` while the correction was not at its bound and the
  posture not clamped (a posture asked beyond the legs' reach is a clamp, not a body that
  does not follow);
- `levelling_bound`: the levelling correction sat at its size bound (the controller's clamp
  `levelling`) for `levelling_bound_s`.

A condition must hold at every tick of its time: one tick without it starts the time again. A
rule whose inputs the body does not measure, or the source does not command, is not checked,
and the run says so (`Supervisor.summary`, run.json's `supervisor`). The thresholds are the
robot file's `[supervisor]` table (`SupervisorSettings.of`), each range-checked at load
(`limits.SUPERVISOR_RANGES`); the defaults and why each is what it is are on the fields.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np

from ..errors import HexaposeError
from ..robot_file import SUPERVISOR_KEYS
from .stops import SUPERVISOR_STOPS, Stop

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["SupervisorSettings", "Supervisor", "Commanded", "Measurement", "Trip", "SUPERVISOR_CODES",
           "QUANTITIES", "OFF", "report_words", "CONTACT_N"]

CONTACT_N = 1.0
"""N: a simulated foot whose normal force is above this is loaded (the contact signal, which the
drive's controller may be fed, and the `unloaded` rule's count of loaded feet)"""

SUPERVISOR_CODES = SUPERVISOR_STOPS
"""The stop codes of the supervisor (`stops.SUPERVISOR_STOPS`), in the order its rules are
checked: when two trip at one tick, the first is named."""

MAX_START_TILT_DEG = 45.0
"""deg: a body whose first measured tilt from its commanded attitude is beyond this is not
standing on its feet (no hexapod stands on ground that steep): `fell` at once."""

QUANTITIES = ("attitude", "height", "loads", "position")
"""What a body may measure (`Body.unmeasured` names those it does not, and why)."""

# what each rule needs measured by the body and commanded by the source (stuck works on the
# controller's own position where the body measures none)
_MEASURED = {"fell": "attitude", "dropped": "height", "unloaded": "loads", "stuck": None,
             "levelling_bound": None}
_COMMANDED = {"fell": "attitude", "dropped": "height", "unloaded": "gait", "stuck": "motion",
              "levelling_bound": "levelling"}


@dataclass(frozen=True)
class SupervisorSettings:
    """The supervisor's thresholds, SI (the robot file's `[supervisor]` keys in degrees where
    they end in `_deg`). Each default is what a user of the paper's hexapod would pick, and why
    is on its field; every one has a range (`limits.SUPERVISOR_RANGES`), so none switches a
    rule off."""

    tilt_margin: float = math.radians(15.0)
    """rad (`tilt_margin_deg`, 15): `fell` beyond this. Walking and levelling keep the body
    within 1-3 deg of its command (docs/controller.md, the ramp and step tables), a 10 deg
    slope open loop is 10 deg off (the controller takes its ground as level); 15 deg is past
    both and well before a hexapod tips over its feet (the paper's support at 0.29 m tips at
    about 40 deg)."""
    debounce_s: float = 0.25
    """s (`debounce_s`, 0.25): how long `fell` and `dropped` must hold. Longer than a foot's
    landing jolt or a sensor spike (tens of ms), short enough that a falling body is held
    within a few degrees of where it was caught."""
    drop_margin: float = 0.05
    """m (`drop_margin`, 0.05): `dropped` when the body is this far below its commanded
    height. A 2-4 cm step changes the ground under the body by that much for a moment (the
    controller's ground is the plane of its feet); 5 cm, 17 % of the paper's 0.29 m, is a
    body sagging onto its belly, not a step."""
    handover_s: float = 0.2
    """s (`handover_s`, 0.2): `unloaded` when fewer feet than the gait needs carry load for
    longer. A tripod's hand-over takes about 25 ms, but stepping onto new ground a foot that
    lands early unloads its neighbours: on a 2 cm step the simulated robot stands on fewer than
    three feet for up to 0.125 s (`none`; 0.095 s `rolling`, 0.06-0.095 s onto a 10 deg ramp)
    and walks on. On two feet, a line, a body is tipping: 0.2 s is past every walk that goes on
    (and the 4 cm step, where the body rests on two feet at 3.1 s and never climbs, is caught
    there)."""
    stuck_s: float = 3.0
    """s (`stuck_s`, 3): the window of `stuck`. Three tripod cycles at the default 1 s: a body
    that made no progress for that long is caught, not slowed by a step's hand-over."""
    stuck_progress: float = 0.25
    """(`stuck_progress`, 0.25): `stuck` when the body made less than this share of the
    commanded distance over `stuck_s`. The simulated body makes 80-97 % of it on a ramp or a
    step (docs/controller.md); a quarter leaves room for slip and the start's acceleration."""
    stuck_distance: float = 0.03
    """m (`stuck_distance`, 0.03): the least commanded distance over `stuck_s` for which
    progress is judged (below it the sway and the feet's slip are as large as the motion)."""
    stuck_tilt: float = math.radians(8.0)
    """rad (`stuck_tilt_deg`, 8): levelling, `stuck` when the body stays this far from the
    commanded attitude for `stuck_s` with the correction inside its bound (levelling brings
    10 deg to 0.5 deg in about 1.2 s: a body still 8 deg off after 3 s is held by something)."""
    levelling_bound_s: float = 2.0
    """s (`levelling_bound_s`, 2): `levelling_bound` when the correction sits at its bound this
    long. The correction moves at most 17 deg/s (`max_rate`) and reaches its bound only on
    ground steeper than the body can be levelled on; 2 s lets a passing jolt go and stops the
    robot before it walks far on ground it cannot level on."""

    def __post_init__(self) -> None:
        from ..limits import SUPERVISOR_RANGES

        for key, (name, to_si, unit) in SUPERVISOR_KEYS.items():
            lo, hi = SUPERVISOR_RANGES[key]
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and not isinstance(value, bool)
                    and lo * to_si <= value <= hi * to_si):
                raise HexaposeError(f"supervisor {key} must be in [{lo:g}, {hi:g}] {unit}, got "
                                    f"{value / to_si if isinstance(value, (int, float)) else value!r}")

    @classmethod
    def of(cls, robot: "Robot") -> "SupervisorSettings":
        """The robot file's `[supervisor]` table, the defaults for the keys it does not set."""
        return cls(**dict(robot.spec.supervisor))

    def as_file_keys(self) -> dict[str, float]:
        """The settings by the robot file's keys and units (run.json)."""
        return {key: getattr(self, name) / to_si for key, (name, to_si, _u) in SUPERVISOR_KEYS.items()}




@dataclass(frozen=True, eq=False)
class Commanded:
    """What the source commanded at a tick, as the supervisor compares it (None: not
    commanded by this source)."""

    R_WB: np.ndarray | None = None
    """(3, 3): the commanded body's attitude in the source's W (the controller's body, the
    levelling correction in it; or the plan's)"""
    up_W: np.ndarray | None = None
    """(3,) unit: the source's own estimate of up in its W (the controller's levelling estimate;
    +z open loop and for a plan: W taken as level); None: +z"""
    levelling_error: float | None = None
    """rad: the levelling law's error (commanded attitude against gravity less the measured,
    roll and pitch together); None: the controller does not level"""
    height: float | None = None
    """m: the COG's commanded height above the ground (the posture's height)"""
    position: np.ndarray | None = None
    """(2,) m: the source's own body x, y (the controller's, in its W)"""
    speed: float | None = None
    """m/s: the horizontal speed the source walks its body at (the controller's velocity after
    its filter and clamps; a plan's own)"""
    needed_feet: int | None = None
    """feet the gait needs loaded now: three, or those the controller has in stance when fewer"""
    levelling_at_bound: bool | None = None
    """the levelling correction sits at its size bound (the clamp `levelling`); None: no levelling"""


@dataclass(frozen=True, eq=False)
class Measurement:
    """What the body measured after a tick (None: not measured)."""

    attitude: np.ndarray | None = None
    """(3, 3) R: the body against gravity (z up); the heading does not matter here"""
    height: float | None = None
    """m: the body's COG above the ground under it, vertically"""
    position: np.ndarray | None = None
    """(2,) m: the body's x, y in the body's world"""
    loads: np.ndarray | None = None
    """(n_legs,) N: each foot's load along the ground's normal"""


class Trip(Stop):
    """A supervisor's stop: `code` one of `SUPERVISOR_CODES`, `reason` one line, `details` the
    numbers behind it (the events' `supervisor` line)."""

    def __init__(self, code: str, reason: str, details: dict[str, Any]) -> None:
        super().__init__(code, reason)
        self.details = details


class _Timer:
    """How long a condition has held at every tick in a row (0 when it does not hold)."""

    __slots__ = ("since", "longest")

    def __init__(self) -> None:
        self.since: float | None = None
        self.longest = 0.0

    def update(self, holds: bool, t: float) -> float:
        if not holds:
            self.since = None
            return 0.0
        if self.since is None:
            self.since = t
        held = t - self.since
        self.longest = max(self.longest, held)
        return held


def _deg(x: float) -> float:
    return math.degrees(x)


_Z = np.array([0.0, 0.0, 1.0])


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    """rad between `a` (unit) and `b` (normalised here: a source's estimate may be off by
    round-off)."""
    ax, ay, az = a.tolist()
    bx, by, bz = b.tolist()
    nb = math.sqrt(bx * bx + by * by + bz * bz)
    return math.acos(max(-1.0, min(1.0, (ax * bx + ay * by + az * bz) / nb))) if nb > 0.0 else math.pi


class Supervisor:
    """The rules of the module doc over one run. `unmeasured`: what the body does not measure
    and why (`Body.unmeasured`); `uncommanded`: what the source does not command and why
    (`TargetSource.uncommanded`)."""

    def __init__(self, settings: SupervisorSettings, unmeasured: Mapping[str, str] | None = None,
                 uncommanded: Mapping[str, str] | None = None) -> None:
        self.settings = settings
        self.uncommanded = dict(uncommanded or {})
        self.not_checked: dict[str, str] = {}
        """rule: why it is not checked in this run"""
        self.remeasure(unmeasured or {})
        self._tilt = _Timer()
        self._drop = _Timer()
        self._unloaded = _Timer()
        self._stuck_tilt = _Timer()
        self._bound = _Timer()
        self.up_W: np.ndarray | None = None
        """(3,) up against gravity in the source's W, from the first measurement (`check`)"""
        self.start_tilt_deg: float | None = None
        # the stuck window: (t, commanded distance so far, position, the source's own body's
        # position or None) a tick
        self._window: deque[tuple[float, float, tuple[float, float], tuple[float, float] | None]] = deque()
        self._distance = 0.0
        self._t_last: float | None = None
        self.worst = {"tilt_error_deg": 0.0, "drop_m": 0.0, "fewest_feet_loaded": None}
        self.tripped: Trip | None = None

    def remeasure(self, unmeasured: Mapping[str, str]) -> bool:
        """What the body does not measure, again (a real robot knows once its servos answered
        whether they report load); True when the rules guarded changed."""
        self.unmeasured = dict(unmeasured)
        before = dict(self.not_checked)
        self.not_checked = {}
        for rule in SUPERVISOR_CODES:
            m, c = _MEASURED[rule], _COMMANDED[rule]
            if m is not None and m in self.unmeasured:
                self.not_checked[rule] = self.unmeasured[m]
            elif c in self.uncommanded:
                self.not_checked[rule] = self.uncommanded[c]
        self.guarded = tuple(r for r in SUPERVISOR_CODES if r not in self.not_checked)
        return self.not_checked != before

    def line(self) -> str:
        """One line for the console at the start: what is guarded, what is not."""
        off = "; ".join(f"not {r} ({why})" for r, why in self.not_checked.items())
        return "supervisor: " + ", ".join(self.guarded) + (f"; {off}" if off else "")

    def check(self, t: float, cmd: Commanded, meas: Measurement) -> Trip | None:
        """The rules at tick time `t` s; a `Trip` when one has held its time (the first of
        `SUPERVISOR_CODES` that has), else None."""
        s = self.settings
        trips: list[Trip] = []
        dt = 0.0 if self._t_last is None else max(0.0, t - self._t_last)
        self._t_last = t

        # fell: the measured up against the commanded body's
        error = None
        R = meas.attitude
        if R is not None and cmd.R_WB is not None:
            up_meas = np.asarray(R, dtype=np.float64)[2, :]  # R^T e_z: up in the body frame
            x, y, z = up_meas.tolist()
            norm = math.sqrt(x * x + y * y + z * z)  # NaN for a reading that is not finite
            if norm > 0.0:
                up_meas = up_meas / norm
                if self.up_W is None:  # the start: the body stands on its feet as commanded
                    self.up_W = cmd.R_WB @ up_meas
                    self.start_tilt_deg = _deg(math.acos(max(-1.0, min(1.0, float(self.up_W[2])))))
                # where the legs put it (gravity as at the start), and what was commanded
                # (gravity as the source estimates it): a fall is far from both
                placed = _angle(up_meas, cmd.R_WB.T @ self.up_W)
                asked = _angle(up_meas, cmd.R_WB.T @ (_Z if cmd.up_W is None else cmd.up_W))
                error = min(placed, asked)
                self.worst["tilt_error_deg"] = max(self.worst["tilt_error_deg"], _deg(error))
        held = self._tilt.update(error is not None and error > s.tilt_margin, t)
        if error is not None and self.start_tilt_deg is not None and self.start_tilt_deg > MAX_START_TILT_DEG:
            roll, pitch = _roll_pitch_deg(R)
            trips.append(Trip("fell", f"fell: the body started {self.start_tilt_deg:.0f} deg from its commanded "
                                      f"attitude against gravity, more than any robot stands at on its feet "
                                      f"({MAX_START_TILT_DEG:g} deg): it is not standing, or its attitude "
                                      "reading is wrong",
                              {"start_tilt_deg": self.start_tilt_deg, "roll_deg": roll, "pitch_deg": pitch}))
        elif error is not None and held >= s.debounce_s:
            roll, pitch = _roll_pitch_deg(R)
            trips.append(Trip("fell", f"fell: the body is {_deg(asked):.1f} deg from its commanded attitude and "
                                      f"{_deg(placed):.1f} deg from where its legs hold it (roll {roll:+.1f}, pitch "
                                      f"{pitch:+.1f} deg against gravity) for {held:.2f} s, beyond the "
                                      f"supervisor's tilt_margin_deg {_deg(s.tilt_margin):g} for debounce_s "
                                      f"{s.debounce_s:g}",
                              {"tilt_error_deg": _deg(error), "from_commanded_deg": _deg(asked),
                               "from_legs_deg": _deg(placed), "roll_deg": roll, "pitch_deg": pitch,
                               "held_s": held}))

        # dropped: below the commanded height
        drop = None
        if meas.height is not None and cmd.height is not None and math.isfinite(meas.height):
            drop = cmd.height - meas.height
            self.worst["drop_m"] = max(self.worst["drop_m"], drop)
        held = self._drop.update(drop is not None and drop > s.drop_margin, t)
        if drop is not None and held >= s.debounce_s:
            trips.append(Trip("dropped", f"dropped: the body is {meas.height * 1e3:.0f} mm above the ground, "
                                         f"{drop * 1e3:.0f} mm below its commanded {cmd.height * 1e3:.0f} mm "
                                         f"for {held:.2f} s, beyond the supervisor's drop_margin "
                                         f"{s.drop_margin:g} m for debounce_s {s.debounce_s:g}",
                              {"height_m": meas.height, "commanded_height_m": cmd.height, "held_s": held}))

        # unloaded: fewer feet loaded than the gait needs (a NaN load is no load)
        loaded = short = None
        if meas.loads is not None and cmd.needed_feet is not None:
            loaded = sum(1 for f in meas.loads.tolist() if f > CONTACT_N)  # NaN > x is False
            short = loaded < cmd.needed_feet
            f = self.worst["fewest_feet_loaded"]
            self.worst["fewest_feet_loaded"] = loaded if f is None else min(f, loaded)
        held = self._unloaded.update(bool(short), t)
        if short and held > s.handover_s:
            # (none at all: the robot is off its feet, which the person should hear as such)
            what = (f"no foot carries load (the robot is lifted, or fell onto its body; the gait needs "
                    f"{cmd.needed_feet})" if loaded == 0 else
                    f"{loaded} of {len(meas.loads)} feet carry load (the gait needs {cmd.needed_feet})")  # type: ignore[arg-type]
            trips.append(Trip("unloaded", f"unloaded: {what} for {held:.2f} s, longer than the "
                                          f"supervisor's handover_s {s.handover_s:g}",
                              {"feet_loaded": loaded, "feet_needed": cmd.needed_feet, "held_s": held,
                               "loads_N": [float(x) for x in meas.loads]}))  # type: ignore[union-attr]

        # stuck: progress over the last stuck_s, and (levelling) a tilt that does not close
        stuck = self._stuck(t, dt, cmd, meas)
        if stuck is not None:
            trips.append(stuck)
        e = cmd.levelling_error
        held = self._stuck_tilt.update(e is not None and e > s.stuck_tilt and not cmd.levelling_at_bound, t)
        if e is not None and held >= s.stuck_s:
            trips.append(Trip("stuck", f"stuck: the levelling error stayed above {_deg(s.stuck_tilt):g} deg "
                                       f"({_deg(e):.1f} deg now) for {held:.2f} s with the correction inside its "
                                       f"bound: the posture does not follow it (supervisor's stuck_tilt_deg "
                                       f"{_deg(s.stuck_tilt):g} for stuck_s {s.stuck_s:g})",
                              {"levelling_error_deg": _deg(e), "held_s": held}))

        # levelling_bound
        held = self._bound.update(bool(cmd.levelling_at_bound), t)
        if cmd.levelling_at_bound and held >= s.levelling_bound_s:
            trips.append(Trip("levelling_bound", f"levelling_bound: the levelling correction sat at its bound "
                                                 f"for {held:.2f} s (supervisor's levelling_bound_s "
                                                 f"{s.levelling_bound_s:g}): the ground is steeper than the "
                                                 "body can be levelled on, or the attitude reading is wrong",
                              {"held_s": held}))
        if not trips:
            return None
        trip = min(trips, key=lambda x: SUPERVISOR_CODES.index(x.code))
        trip.details.update({"code": trip.code, "reason": trip.reason, "t_s": t})
        self.tripped = trip
        return trip

    def _stuck(self, t: float, dt: float, cmd: Commanded, meas: Measurement) -> Trip | None:
        s = self.settings
        position = meas.position if meas.position is not None else cmd.position
        if cmd.speed is None or position is None:
            self._window.clear()
            return None
        px, py = (float(v) for v in position)
        if not math.isfinite(px + py):
            self._window.clear()
            return None
        self._distance += cmd.speed * dt
        # the source's own body, where the body measures its own position: what the measured
        # one is to follow
        own = None
        if meas.position is not None and cmd.position is not None:
            ox, oy = (float(v) for v in cmd.position)
            own = (ox, oy) if math.isfinite(ox + oy) else None
        w = self._window
        w.append((t, self._distance, (px, py), own))
        while len(w) > 1 and t - w[1][0] >= s.stuck_s - 1e-9:
            w.popleft()  # the oldest entry still at least stuck_s back
        t0, d0, p0, own0 = w[0]
        span = t - t0
        if span < s.stuck_s - 1e-9:
            return None
        asked = self._distance - d0
        made = math.hypot(px - p0[0], py - p0[1])
        if asked < s.stuck_distance:
            return None
        if own is not None and own0 is not None:
            # the progress asked of the measured body is the source's own body's, whose posture
            # may move it against its walk (levelling on a 15 deg ramp sets the body over the
            # ground along gravity: the wave's controller moved its body 6 cm uphill while it
            # stood and began to walk down, and 3 s of walking later it was back where it
            # started, followed by the measured body to 2 mm: not stuck)
            asked = min(asked, math.hypot(own[0] - own0[0], own[1] - own0[1]))
            if asked < s.stuck_distance:
                return None
        if made >= s.stuck_progress * asked:
            return None
        whose = "the body" if meas.position is not None else "the controller's body"
        return Trip("stuck", f"stuck: commanded {asked:.3f} m in the last {span:.2f} s, {whose} moved "
                             f"{made:.3f} m ({100 * made / asked:.0f} %, below the supervisor's stuck_progress "
                             f"{s.stuck_progress:g} over stuck_s {s.stuck_s:g})",
                    {"commanded_m": asked, "moved_m": made, "window_s": span, "measured_by": whose})

    def summary(self) -> dict[str, Any]:
        """run.json's `supervisor`: on, its settings (the robot file's keys), the rules guarded
        and those not (why), what it tripped on, and how close the run came."""
        return {"enabled": True, "settings": self.settings.as_file_keys(), "guarded": list(self.guarded),
                "not_checked": self.not_checked,
                "tripped": None if self.tripped is None else {"code": self.tripped.code,
                                                              "reason": self.tripped.reason,
                                                              "t_s": self.tripped.details.get("t_s")},
                "start_tilt_deg": self.start_tilt_deg,
                "worst": {**self.worst, "longest_unloaded_s": self._unloaded.longest,
                          "longest_at_levelling_bound_s": self._bound.longest},
                "definitions": "tilt error: the smaller of the angles between the measured body's up and "
                               "the commanded body's, seen through the source's estimate of up and through "
                               "gravity as at the start (start_tilt_deg: the ground's tilt then); drop: "
                               "commanded height - measured height (docs/controller.md, Supervisor)"}


OFF = {"enabled": False, "note": "switched off (--no-supervisor): nothing stopped the robot for a fall, a drop, "
                                 "unloaded feet, no progress or levelling at its bound"}
"""run.json's `supervisor` when it is off."""


def report_words(sup: dict[str, Any] | None) -> str:
    """report.md's line on the supervisor, from run.json's `supervisor`."""
    if not sup:
        return "-"
    if not sup.get("enabled"):
        return "off (--no-supervisor)"
    words = "on: " + (", ".join(f"`{r}`" for r in sup["guarded"]) or "nothing measured to guard")
    if sup.get("not_checked"):
        words += "; not checked: " + "; ".join(f"`{r}` ({why})" for r, why in sup["not_checked"].items())
    t = sup.get("tripped")
    return words + (f"; **stopped the robot: `{t['code']}`**" if t else "")


def _roll_pitch_deg(R: np.ndarray) -> tuple[float, float]:
    """roll, pitch (deg, paper convention) of R against gravity."""
    from ..pose import Pose

    try:
        e = Pose(np.zeros(3), np.asarray(R, dtype=np.float64)).euler("paper")
    except (HexaposeError, ValueError):  # a reading that is no rotation: its tilt error stands
        return math.nan, math.nan
    return math.degrees(float(e[1])), math.degrees(float(e[2]))
