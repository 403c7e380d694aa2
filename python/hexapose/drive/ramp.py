"""The walk from flat ground onto a ramp, closed loop in simulated time (issue 11, item 6).

The controller walks forward from flat ground onto the simulated ramp (`sim/ground.py`) with
`hexapose drive`'s loop on the controller's clock (`DriveSettings.sim_time`): the simulated
body's true attitude is fed back to the levelling law each tick, and (`RampWalk.contacts`, on
by default) the feet's contact signal: the controller finds its touchdowns from the feet's
load and keeps each foot's height (docs/controller.md, "Touchdown sensing"); without it every
foothold is on the controller's W plane. What each run measures, from its run folder:

- roll and pitch of the body against gravity (the simulation's truth, attitude.csv) against
  time from the moment the first foot loads the ramp (feet.csv: a stance foot with load whose
  contact point is past the bend); the time after which both stay within `LEVEL_TOL_DEG` to
  the end of the walk, and the largest tilt from 2 s after that moment on;
- the feet's loads in stance (the controller's stance flags): the least load away from the
  ends of a stance (`EDGE_S` either side: lift-off and touchdown pass through zero), and the
  longest stretch of stance with less than `UNLOADED_N`, which leg and when;
- the feet in the air with load (early touchdowns on ground higher than W's plane, or a foot
  dragged), per leg, in s;
- heading drift per metre: the true heading's change over the walk over the horizontal
  distance made good (deg/m), and the sideways drift per metre (mm/m);
- the clamps the controller reported (run.json).

`python -m hexapose.drive.ramp --out DIR [--figure PNG]` runs the four runs of the report
(`none` and `rolling`, levelling on and off) and prints the table docs/controller.md holds;
`--no-contacts` without the contact signal, `--ledge-height H --slope-deg 0` onto a step,
`--ledge-start -0.35 --speed -0.05` backwards down it (the robot starts on the step), `--gait`
and `--swing-height` the gait and the swing's step height, `--correction` and `--level-only`
fewer runs. Each run also counts the stance stretches below `UNLOADED_N` longer than
`HANDOVER_S` and the fewest loaded feet at any tick of the walk (`RampMetrics`).
"""

from __future__ import annotations

import csv
import json
import math
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from ..controller import Controller
from ..errors import HexaposeError
from ..robot import Robot
from .job import DriveSettings, drive
from .script import CommandScript, ScriptEntry

__all__ = ["RampWalk", "RampMetrics", "ramp_script", "run_ramp", "analyse", "main",
           "LEVEL_TOL_DEG", "UNLOADED_N", "EDGE_S", "HANDOVER_S"]

LEVEL_TOL_DEG = 0.5
UNLOADED_N = 1.0
"""N: a stance foot with less than this has lost its load (the paper hexapod's feet carry
about 4.6 N each standing)."""
EDGE_S = 0.05
HANDOVER_S = 0.025
"""s: the tripod's hand-over; a stance foot unloaded longer than this has lost its load"""
"""s: the ends of a stance left out of its least load (the load passes through zero there)."""


@dataclass(frozen=True)
class RampWalk:
    """One walk: the ground, the command and the controller's settings."""

    correction: str = "rolling"
    level: bool = True
    slope_deg: float = 10.0
    ramp_start: float = 0.35
    """m: 8 cm ahead of the front feet of the paper's hexapod at the stance"""
    speed: float = 0.05
    start_s: float = 0.5
    """s standing before the walk"""
    walk_s: float = 20.0
    """s of walking: 1 m at 0.05 m/s, the whole robot onto the ramp"""
    stand_s: float = 3.0
    """s standing after the walk"""
    rate: float = 200.0
    contacts: bool = True
    """feed the feet's contact signal to the controller (touchdowns from the feet's load,
    per-foot ground heights); False: every foothold on the controller's W plane, on time"""
    loads: bool = False
    """with `contacts`, feed the feet's loads in N instead of the flags (hand-over by force)"""
    load_source: str = "contacts"
    """with `loads`, where they come from (`runtime.bodies.LOAD_SOURCES`): the simulated contact
    forces, or the estimate a real robot makes from its servos' torques (`SimBody.foot_loads`)"""
    servos_per_tick: int = 0
    """with the servos' estimate, how many servos a tick are read, in turn (a heartbeat's share:
    4 at 100 Hz on 1 Mbaud); 0: every servo every tick"""
    goal_profile: str | None = None
    """the robot file's `[servo] goal_profile` for this walk (None: the file's, "step"); with the
    servos' estimate, "linear" (docs/hardware.md, "The estimate in simulated time")"""
    contact_load: float | None = None
    """N: the controller's `contact_load` (the loads' noise; None: the core's default, 1 N); with
    the servos' estimate, 3"""
    ledge_height: float = 0.0
    """m: a step up instead of (or beside) the ramp (0: none)"""
    ledge_start: float = 0.35
    """m: x of the step's edge (negative with a negative `speed`: the robot starts on the step
    and walks backwards down it)"""
    gait: str = "tripod"
    swing_height: float | None = None
    """m: the swing's step height commanded (None: the controller's default)"""
    sensor: str = "perfect"
    """the simulated attitude sensor (`runtime.bodies.SENSORS`): the truth or hardware-like"""
    sensor_seed: int = 0
    friction: float = 1.0
    """the feet's friction coefficient"""
    limb_collision: str = "terrain"
    """the legs and the body collide with the ramp or step ("terrain") or pass through ("off")"""
    stones_height: float = 0.0
    """m: instead of a ramp or a step, a path of paving stones of random heights up to this
    (`sim.ground.GroundSettings`' stones, 1.2 m of 0.1 m stones; 0: none)"""
    stones_start: float = 0.35
    """m: x where the stones begin (8 cm ahead of the front feet)"""
    stones_seed: int = 0
    landing_lag: float | None = None
    """s: the controller's `landing_lag` (with `loads`: the servos' lag undone at a landing,
    docs/controller.md "Loads and hand-over by force"; 0: off); None: the core's default, 0.02 s"""
    landing_share: float | None = None
    """the controller's `landing_share` (with `loads`: the share of a swing its last 15 mm take,
    straight down and slowly, docs/controller.md "A slower landing"; 0: off); None: the core's
    default, 0.5"""
    min_sensed_swing: float | None = None
    """s: the controller's `min_sensed_swing` (with the contact signal, the shortest swing:
    a longer one lands slower, docs/controller.md "A slower landing"); None: the core's
    default, 0.5 s"""

    @property
    def down(self) -> bool:
        """walking down (a negative `speed`): the robot starts on the ramp or the step (its bend
        or edge, `ramp_start` / `ledge_start`, behind every foot) and walks backwards off it onto
        the flat ground; the new ground is then x < rise_x"""
        return self.speed < 0.0

    @property
    def rise_x(self) -> float:
        """m: x where the ground first rises (the bend, the step's edge, or the first stone)"""
        if self.stones_height > 0:
            return self.stones_start
        if self.slope_deg > 0 and self.ledge_height > 0:
            return min(self.ramp_start, self.ledge_start)
        return self.ramp_start if self.slope_deg > 0 else self.ledge_start

    @property
    def duration(self) -> float:
        return self.start_s + self.walk_s + self.stand_s


@dataclass(frozen=True)
class RampMetrics:
    completed: bool
    t_on_ramp_s: float | None
    """s (drive time): the first foot loaded past the bend"""
    first_leg: str | None
    time_to_level_s: float | None
    """s after t_on_ramp_s after which roll and pitch stay within LEVEL_TOL_DEG to the walk's end
    (None: never)"""
    max_tilt_after_2s_deg: float | None
    """largest of |roll|, |pitch| from t_on_ramp_s + 2 s to the walk's end"""
    max_roll_after_2s_deg: float | None
    max_pitch_after_2s_deg: float | None
    t_all_on_ramp_s: float | None
    """s (drive time): from then on every stance foot with load is past the bend"""
    max_tilt_all_on_ramp_deg: float | None
    """largest of |roll|, |pitch| from t_all_on_ramp_s + 2 s to the walk's end"""
    tilt_end_deg: tuple[float, float]
    """(roll, pitch) at the end of the walk"""
    min_stance_load_N: float
    min_stance_load_leg: str
    min_stance_load_t_s: float
    longest_unloaded_s: float
    longest_unloaded_leg: str
    longest_unloaded_t_s: float
    """s: when that stretch began"""
    swing_loaded_s: dict[str, float]
    """per leg, s of swing with load above UNLOADED_N"""
    early_touchdowns: dict[str, tuple[int, float]]
    """per leg: how many swings loaded the foot before their planned touchdown, and the
    longest lead (s from the first loaded tick to the touchdown)"""
    walked_m: float
    heading_drift_deg_per_m: float
    """deg/m: the true heading's change over the walk, averaged over a gait cycle at each end,
    per metre made good (`heading_drift`): what accumulates with distance, not the yaw a gait
    rocks by within its cycle"""
    sideways_drift_mm_per_m: float
    climbed_m: float
    clamps: dict[str, int]
    fewest_loaded_feet: int = 6
    """the fewest feet with load above UNLOADED_N at any tick from the walk's start to its end"""
    fewest_loaded_t_s: float = 0.0
    unloaded_stretches: int = 0
    """stance stretches with less than UNLOADED_N longer than HANDOVER_S (every leg)"""
    code: str = "completed"
    """the drive's stop code (a supervisor's stop: "unloaded", "fell", "stuck", ...)"""
    friction: float = 1.0
    friction_at_cone_share: float = 0.0
    """the share of loaded-foot ticks at the friction cone (run.json's body summary)"""
    limb_terrain_penetration_m: float = 0.0
    """the deepest a leg link or the body went into the ramp or step"""
    heading_change_deg: float = 0.0
    """deg: the true heading at the walk's end less at its start (the net change, which the
    wobble below makes differ from the drift times the distance)"""
    heading_wobble_deg: float = 0.0
    """deg: the true heading's peak-to-peak about the drift's line over the walk (the wave rocks
    +-0.6 deg at its 3 s cycle on a 15 deg ramp)"""


def ramp_script(walk: RampWalk) -> CommandScript:
    still = ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)
    go = ScriptEntry(walk.start_s, (walk.speed, 0.0, 0.0), None, None, None, None, walk.swing_height, None)
    stop = ScriptEntry(walk.start_s + walk.walk_s, (0.0, 0.0, 0.0), None, None, None, None, None, None)
    return CommandScript([still, go, stop], source="ramp walk")


def run_ramp(robot: Robot, walk: RampWalk, out: pathlib.Path, report: bool = True) -> RampMetrics:
    """Run `walk` into the run folder `out` and measure it (module doc). The measures come
    from the per-tick logs: `report` False leaves out the drive's report, its figures and
    exports (`DriveSettings.report`), a third of the walk's time."""
    from ..sim.ground import GroundSettings
    from ..runtime.bodies import SimBody

    from ..runtime.bodies import sensor_settings

    ground = GroundSettings(slope=math.radians(walk.slope_deg), ramp_start=walk.ramp_start,
                            step_height=walk.ledge_height, step_start=walk.ledge_start,
                            stones_height=walk.stones_height, stones_start=walk.stones_start,
                            stones_seed=walk.stones_seed)

    # (the core's limits as they are unless a landing lag, share or shortest swing is asked
    # for: any value given goes to the controller, which refuses one out of its range, a NaN or
    # a negative one too, rather than running the walk without it)
    given = {"landing_lag": walk.landing_lag, "landing_share": walk.landing_share,
             "min_sensed_swing": walk.min_sensed_swing, "contact_load": walk.contact_load}
    limits = {k: v for k, v in given.items() if v is not None}
    if walk.goal_profile is not None:
        import dataclasses

        from ..robot_file import GOAL_PROFILES

        if walk.goal_profile not in GOAL_PROFILES:
            raise HexaposeError(f"goal_profile must be one of {', '.join(GOAL_PROFILES)}, got {walk.goal_profile!r}")
        robot = Robot(dataclasses.replace(robot.spec, servo=dataclasses.replace(robot.spec.servo,
                                                                                goal_profile=walk.goal_profile)))
    controller = Controller(robot, correction=walk.correction, gait=walk.gait, rate=walk.rate, level=walk.level,
                            limits=limits or None)
    body = SimBody(robot, ground=ground, sensor=sensor_settings(walk.sensor, walk.sensor_seed),
                   friction=walk.friction, limb_collision=walk.limb_collision,
                   load_source=walk.load_source, servos_per_tick=walk.servos_per_tick)
    result = drive(controller, body, ramp_script(walk),
                   DriveSettings(duration=walk.duration, sim_time=True, contacts=walk.contacts,
                                 loads=walk.loads and walk.contacts, report=report), out)
    metrics = analyse(out, walk, completed=result.code == "completed", code=result.code)
    (out / "ramp.json").write_text(json.dumps({"walk": asdict(walk), "metrics": asdict(metrics)},
                                              indent=2) + "\n", encoding="utf-8")
    return metrics


def _columns(path: pathlib.Path) -> dict[str, np.ndarray]:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) if r[i] != "" else math.nan for r in body])
            for i, name in enumerate(head)}


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, end) index ranges (end exclusive) where mask is true."""
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def analyse(out: pathlib.Path, walk: RampWalk, completed: bool = True, code: str = "completed") -> RampMetrics:
    """The measures of the module doc, from the run folder `out`."""
    att = _columns(out / "attitude.csv")
    feet = _columns(out / "feet.csv")
    run = json.loads((out / "run.json").read_text())
    body_sum = run.get("body_summary") or {}
    legs = [n[:-len(".load_N")] for n in feet if n.endswith(".load_N")]
    t = feet["t_s"]
    dt = 1.0 / walk.rate
    load = np.stack([feet[f"{n}.load_N"] for n in legs], axis=1)
    x = np.stack([feet[f"{n}.contact_x_m"] for n in legs], axis=1)
    stance = np.stack([feet[f"{n}.stance"] for n in legs], axis=1) > 0.5
    # attitude.csv is the attitude measured before each tick's step: the same ticks
    # the truth: with a sensor that is not perfect attitude.csv has it beside the reading
    roll = att.get("true_roll_deg", att["roll_deg"])
    pitch = att.get("true_pitch_deg", att["pitch_deg"])
    walk_end = walk.start_s + walk.walk_s
    # the new ground: past the bend or the edge going up, behind it going down
    sign = -1.0 if walk.down else 1.0
    past = sign * (x - walk.rise_x) > 1e-3
    on_ramp = stance & (load > UNLOADED_N) & past
    hits = np.flatnonzero(on_ramp.any(axis=1))
    t_ramp = first_leg = time_to_level = max_after = max_roll = max_pitch = None
    t_all = max_all = None
    if hits.size:
        k0 = int(hits[0])
        t_ramp = float(t[k0])
        first_leg = legs[int(np.flatnonzero(on_ramp[k0])[0])]
        during = (t >= t_ramp) & (t <= walk_end)
        off = during & ((np.abs(roll) > LEVEL_TOL_DEG) | (np.abs(pitch) > LEVEL_TOL_DEG))
        if not off[during].any():
            time_to_level = 0.0
        elif not off[np.flatnonzero(during)[-1]]:
            time_to_level = float(t[np.flatnonzero(off)[-1]] + dt - t_ramp)
        late = (t >= t_ramp + 2.0) & (t <= walk_end)
        if late.any():
            max_roll = float(np.abs(roll[late]).max())
            max_pitch = float(np.abs(pitch[late]).max())
            max_after = max(max_roll, max_pitch)
        on_flat = stance & (load > UNLOADED_N) & ~past
        flat_ticks = np.flatnonzero(on_flat.any(axis=1) & (t <= walk_end))
        if flat_ticks.size and flat_ticks[-1] + 1 < len(t):
            t_all = float(t[flat_ticks[-1] + 1])
            settled = (t >= t_all + 2.0) & (t <= walk_end)
            if settled.any():
                max_all = float(max(np.abs(roll[settled]).max(), np.abs(pitch[settled]).max()))
    k_end = int(np.searchsorted(t, walk_end))
    k_end = min(k_end, len(t) - 1)
    # the fewest loaded feet over the walk (a run stopped early: to where it stopped)
    k_go0 = int(np.searchsorted(t, walk.start_s))
    n_loaded = np.sum(load > UNLOADED_N, axis=1)
    span = slice(k_go0, max(k_go0 + 1, k_end + 1))
    k_few = k_go0 + int(np.argmin(n_loaded[span])) if n_loaded[span].size else k_go0
    fewest = (int(n_loaded[k_few]), float(t[k_few])) if n_loaded.size else (0, 0.0)
    # least load away from the ends of each stance; longest unloaded stretch in stance
    edge = int(round(EDGE_S / dt))
    best = (math.inf, legs[0], 0.0)
    longest = (0.0, legs[0], 0.0)
    stretches = 0
    swing_loaded: dict[str, float] = {}
    early: dict[str, tuple[int, float]] = {}
    for j, n in enumerate(legs):
        for a, b in _runs(stance[:, j]):
            if b - a > 2 * edge:
                i = a + edge + int(np.argmin(load[a + edge:b - edge, j]))
                if load[i, j] < best[0]:
                    best = (float(load[i, j]), n, float(t[i]))
            for c, d in _runs(load[a:b, j] < UNLOADED_N):
                stretches += int((d - c) * dt > HANDOVER_S + 1e-9)
                if (d - c) * dt > longest[0]:
                    longest = ((d - c) * dt, n, float(t[a + c]))
        swing_loaded[n] = float(np.sum(~stance[:, j] & (load[:, j] > UNLOADED_N)) * dt)
        count, lead = 0, 0.0
        for a, b in _runs(~stance[:, j]):
            if b >= len(t):
                continue  # a swing the run cut off
            # the swing's loaded ticks after its first half (the lift-off's own are not early)
            loaded = np.flatnonzero(load[(a + b) // 2:b, j] > UNLOADED_N)
            if loaded.size:
                count += 1
                lead = max(lead, (b - ((a + b) // 2 + int(loaded[0]))) * dt)
        early[n] = (count, lead)
    # drift over the walk (from its start to its end), from the truth
    k_go = int(np.searchsorted(t, walk.start_s))
    p = np.stack([att["x_m"], att["y_m"], att["z_m"]], axis=1)
    # the distance made good (start to end, horizontal): a path length would count the rocking
    walked = float(np.linalg.norm(p[k_end, :2] - p[k_go, :2]))
    heading = np.unwrap(np.radians(att.get("true_heading_deg", att["heading_deg"])))
    # (attitude.csv and feet.csv are sampled alike, at every tick)
    drift, wobble = heading_drift(p[k_go:k_end + 1, :2], np.degrees(heading[k_go:k_end + 1]),
                                  _cycle_ticks(stance[k_go:k_end + 1]))
    change = math.degrees(heading[k_end] - heading[k_go])
    sideways = 1e3 * (p[k_end, 1] - p[k_go, 1]) / walked if walked > 0 else math.nan
    return RampMetrics(
        completed=completed, t_on_ramp_s=t_ramp, first_leg=first_leg, time_to_level_s=time_to_level,
        max_tilt_after_2s_deg=max_after, max_roll_after_2s_deg=max_roll, max_pitch_after_2s_deg=max_pitch,
        t_all_on_ramp_s=t_all, max_tilt_all_on_ramp_deg=max_all, tilt_end_deg=(float(roll[k_end]), float(pitch[k_end])),
        min_stance_load_N=best[0], min_stance_load_leg=best[1], min_stance_load_t_s=best[2],
        longest_unloaded_s=longest[0], longest_unloaded_leg=longest[1], longest_unloaded_t_s=longest[2],
        swing_loaded_s=swing_loaded, early_touchdowns=early, walked_m=walked, heading_drift_deg_per_m=drift,
        sideways_drift_mm_per_m=sideways, climbed_m=float(p[k_end, 2] - p[k_go, 2]),
        clamps=dict(run.get("clamps", {})), fewest_loaded_feet=fewest[0], fewest_loaded_t_s=fewest[1],
        unloaded_stretches=stretches, code=code, friction=float(body_sum.get("friction", 1.0)),
        friction_at_cone_share=float(body_sum.get("friction_at_cone_share", 0.0)),
        limb_terrain_penetration_m=float(body_sum.get("limb_terrain_penetration_m", 0.0)),
        heading_change_deg=change, heading_wobble_deg=wobble)


def heading_drift(xy: np.ndarray, heading_deg: np.ndarray, window: int) -> tuple[float, float]:
    """(deg/m, deg): the heading's drift over a walk and its wobble. The drift is the change of
    the heading averaged over one gait cycle (`window` samples), from the walk's first cycle to
    its last, over the distance made good between them (the positions `xy` (n, 2) m projected
    on the line from the first to the last); the wobble is the peak-to-peak of the heading about
    that drift's line. A gait rocks its yaw within its cycle (the wave on 15 deg +-0.6 deg at its
    3 s cycle): the change from the first sample to the last, per metre, read that rocking as
    drift at whichever phase the walk ended on (-0.5 deg/m), and so would a least-squares slope
    over a few cycles; a cycle's mean does not see it. With fewer than two cycles of samples,
    the first and the last sample. (nan, nan) for a walk under 1 mm."""
    n = len(xy)
    chord = xy[-1] - xy[0] if n else np.zeros(2)
    length = float(np.linalg.norm(chord))
    if n < 2 or not length > 1e-3:
        return math.nan, math.nan
    along = (xy - xy[0]) @ (chord / length)
    w = window if 1 <= window <= n // 2 else 1
    a0, a1 = float(along[:w].mean()), float(along[-w:].mean())
    h0, h1 = float(heading_deg[:w].mean()), float(heading_deg[-w:].mean())
    if not a1 - a0 > 1e-3:
        return math.nan, math.nan
    drift = (h1 - h0) / (a1 - a0)
    residual = heading_deg - (h0 + drift * (along - a0))
    return drift, float(residual.max() - residual.min())


def _cycle_ticks(stance: np.ndarray) -> int:
    """The gait's cycle in ticks over `stance` (ticks, legs): the median time from a foot's
    lift-off to its next (0 without two lift-offs of one foot)."""
    gaps: list[int] = []
    for j in range(stance.shape[1]):
        lifts = np.flatnonzero(np.diff(stance[:, j].astype(np.int8)) == -1)
        gaps.extend(int(g) for g in np.diff(lifts))
    return int(np.median(gaps)) if gaps else 0
