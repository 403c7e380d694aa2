"""Which stance feet slide, by how much and when (issue 17 item 1, the ripple's heading drift).

One walk of `drive.ramp` (simulated time, the perfect sensor) with the simulated body read at
every physics step: each foot's slip, the velocity of the foot's own material point at its
MuJoCo contact point (v_centre + omega x (p_contact - centre): zero for a foot that rolls
without sliding), integrated over the step while the foot touches the ground, and at every
control tick the foot's load and whether the controller lowered its stance foothold (the
press: its recorded contact went down in W while in stance). Printed per leg: the slip while
pressed and while not, split by the foot's load (below 1 N, 1-5 N, above 5 N), and each slip's
yaw about the body's centre (r x slip, divided by |r|^2: the body's turn that foot's slip
alone would make, in deg), summed over the walk, against the walk's true heading change.

    python benches/stance_slip.py [--gait ripple] [--slope 0] [--loads] [--press-speed V]
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
import tempfile

import mujoco
import numpy as np

from hexapose import Robot
from hexapose.controller import Controller
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.ramp import RampWalk, analyse, ramp_script
from hexapose.runtime.bodies import SimBody
from hexapose.sim.ground import GroundSettings

LOAD_BANDS = (1.0, 5.0)
"""N: the load bands the slip is split by (below 1 N: unloaded, the supervisor's and the
table's "loaded" threshold)"""


class SlipBody(SimBody):
    """`SimBody` that steps its physics one step at a time and integrates each foot's slip."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        n = self.robot.n_legs
        self.tick_slip = np.zeros((n, 2))  # slip of the current control tick, world xy m
        self.rows: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        self._vel = np.zeros(6)
        self.yaw_W: list[tuple[float, float]] = []
        self.frames: list = []

    def _foot_slip(self) -> np.ndarray:
        sim = self.sim
        c = sim.foot_contacts()
        slip = np.zeros((sim.n_legs, 2))
        for i, g in enumerate(sim.foot_geom_ids.tolist()):
            if not c.in_contact[i] or not np.isfinite(c.p_WA[i]).all():
                continue
            mujoco.mj_objectVelocity(sim.model, sim.data, mujoco.mjtObj.mjOBJ_GEOM, g, self._vel, 0)
            w, v = self._vel[:3], self._vel[3:]
            r = c.p_WA[i] - sim.data.geom_xpos[g]
            slip[i] = (v + np.cross(w, r))[:2]
        return slip

    def advance(self, now: float) -> None:
        dt = self.sim.timestep
        due = int((now - self._wall0) / dt + 1e-9) - int(round((self.sim.time - self._sim0) / dt))
        for _ in range(max(due, 0)):
            self.sim.step(1)
            self.tick_slip += self._foot_slip() * dt
        if due > 0:
            self.steps += due
            self.sim.check_stable("while driving")
            self._hard_ground_stats()


def run(walk: RampWalk, limits: dict[str, float], out: pathlib.Path) -> dict:
    from hexapose.runtime.bodies import sensor_settings

    robot = Robot.default()
    ground = GroundSettings(slope=math.radians(walk.slope_deg), ramp_start=walk.ramp_start,
                            step_height=walk.ledge_height, step_start=walk.ledge_start)
    controller = Controller(robot, correction=walk.correction, gait=walk.gait, rate=walk.rate,
                            level=walk.level, limits=limits or None)
    body = SlipBody(robot, ground=ground, sensor=sensor_settings(walk.sensor, walk.sensor_seed),
                    friction=walk.friction, limb_collision=walk.limb_collision)
    n = robot.n_legs
    last_z = [None]
    # per control tick, after the controller's step (send): the slip of the physics since the
    # last tick, the feet's loads, the controller's stance flags and contacts' heights in W
    send = body.send

    def recording_send(q, k):
        s = controller.state
        z = np.asarray(s.contacts)[:, 2].copy()
        stance = np.asarray(s.in_stance, dtype=bool).copy()
        pressed = np.zeros(n, dtype=bool) if last_z[0] is None else stance & (z < last_z[0] - 1e-9)
        last_z[0] = z
        loads = body.feet()[0]
        p = body.sim.body_position()[:2].copy()
        contact_W = np.asarray(s.contacts)[:, :2].copy()
        R = np.asarray(s.pose.rotation)
        Rt = body.sim.body_rotation()
        pt = body.sim.body_position()
        cw3 = body.sim.foot_contacts().p_WA
        body.frames.append((math.atan2(Rt[1, 0], Rt[0, 0]), (Rt.T @ (cw3 - pt).T).T[:, :2].copy(),
                            (R.T @ (np.asarray(s.contacts) - np.asarray(s.pose.position)).T).T[:, :2].copy()))
        body.yaw_W.append((math.atan2(R[1, 0], R[0, 0]), float(np.asarray(s.heading)[2]) if hasattr(s, "heading") else math.nan))
        contact_world = body.sim.foot_contacts().p_WA[:, :2].copy()
        body.rows.append((body.tick_slip.copy(), loads, stance, pressed, p, contact_W, contact_world))
        body.tick_slip[:] = 0.0
        send(q, k)

    body.send = recording_send  # type: ignore[method-assign]
    result = drive(controller, body, ramp_script(walk),
                   DriveSettings(duration=walk.duration, sim_time=True, contacts=walk.contacts,
                                 loads=walk.loads and walk.contacts, supervise=False), out)
    metrics = analyse(out, walk, completed=result.code == "completed", code=result.code)
    slip = np.array([r[0] for r in body.rows])  # (ticks, n, 2)
    loads = np.array([r[1] for r in body.rows])
    stance = np.array([r[2] for r in body.rows])
    pressed = np.array([r[3] for r in body.rows])
    centre = np.array([r[4] for r in body.rows])
    contact_W = np.array([r[5] for r in body.rows])
    contact_world = np.array([r[6] for r in body.rows])
    return {"slip": slip, "loads": loads, "stance": stance, "pressed": pressed, "centre": centre, "contact_W": contact_W, "contact_world": contact_world,
            "metrics": metrics, "body": body}


def yaw_of_slip(slip: np.ndarray, centre: np.ndarray, feet_xy: np.ndarray) -> np.ndarray:
    """rad per tick and leg: (r x slip)_z / |r|^2 with r the foot from the body's centre."""
    r = feet_xy - centre[:, None, :]
    cross = r[..., 0] * slip[..., 1] - r[..., 1] * slip[..., 0]
    return cross / np.maximum(np.sum(r * r, axis=-1), 1e-6)


def _stretches(mask: np.ndarray) -> list[tuple[int, int]]:
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def _turn(a: np.ndarray, b: np.ndarray) -> float:
    """rad: the rigid 2D turn (least squares) taking the points a onto b."""
    a = a - a.mean(axis=0)
    b = b - b.mean(axis=0)
    return math.atan2(float(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])), float(np.sum(a * b)))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gait", default="ripple")
    ap.add_argument("--slope", type=float, default=0.0, help="deg (0: flat ground, levelling off)")
    ap.add_argument("--loads", action="store_true")
    ap.add_argument("--friction", type=float, default=1.0)
    ap.add_argument("--press-speed", type=float, default=None)
    ap.add_argument("--walk-s", type=float, default=20.0)
    args = ap.parse_args(argv)
    walk = RampWalk(correction="rolling", level=args.slope > 0, slope_deg=args.slope, gait=args.gait,
                    loads=args.loads, friction=args.friction, walk_s=args.walk_s)
    limits = {} if args.press_speed is None else {"press_speed": args.press_speed}
    with tempfile.TemporaryDirectory() as tmp:
        res = run(walk, limits, pathlib.Path(tmp) / "walk")
        feet = np.genfromtxt(pathlib.Path(tmp) / "walk" / "feet.csv", delimiter=",", names=True)
    m = res["metrics"]
    slip, loads, stance, pressed, centre = res["slip"], res["loads"], res["stance"], res["pressed"], res["centre"]
    n = slip.shape[1]
    # the feet's positions for the yaw: the contact x of feet.csv and the stance's y are not
    # logged per tick here: use the body's stance footholds turned with the body (the yaw is
    # a lever: a few mm of error in r do not change it)
    robot = Robot.default()
    holds = np.asarray(robot.stance_footholds)[:, :2]
    k = min(len(slip), len(feet))
    yaw = yaw_of_slip(slip[:k], centre[:k], centre[:k, None, :] + holds[None, :, :])
    mag = np.linalg.norm(slip[:k], axis=-1)
    print(f"walk: {args.gait} slope {args.slope} loads {args.loads} friction {args.friction} "
          f"press {limits or 'default'}: drift {m.heading_drift_deg_per_m:+.2f} deg/m over {m.walked_m:.2f} m, "
          f"longest unloaded stance {m.longest_unloaded_s * 1e3:.0f} ms")
    lo, hi = LOAD_BANDS
    bands = {"<1N": loads[:k] < lo, "1-5N": (loads[:k] >= lo) & (loads[:k] < hi), ">5N": loads[:k] >= hi}
    print("leg | slip mm: pressed / not | <1N / 1-5N / >5N | yaw deg: pressed / not | <1N / 1-5N / >5N")
    total = np.zeros(2)
    for i in range(n):
        st = stance[:k, i]
        pr = pressed[:k, i] & st
        row = [mag[pr, i].sum(), mag[st & ~pr, i].sum()]
        row += [mag[b[:, i] & st, i].sum() for b in bands.values()]
        y = [yaw[pr, i].sum(), yaw[st & ~pr, i].sum()] + [yaw[b[:, i] & st, i].sum() for b in bands.values()]
        total += y[:2]
        print(f"{i} | {row[0] * 1e3:.1f} / {row[1] * 1e3:.1f} | {row[2] * 1e3:.1f} / {row[3] * 1e3:.1f} / "
              f"{row[4] * 1e3:.1f} | {math.degrees(y[0]):+.2f} / {math.degrees(y[1]):+.2f} | "
              f"{math.degrees(y[2]):+.2f} / {math.degrees(y[3]):+.2f} / {math.degrees(y[4]):+.2f}")
    # the body's turn the slip makes: per tick the least-squares rigid turn of the feet in
    # contact, sum(r x slip) / sum(|r|^2)
    r = holds[None, :, :]
    touching = loads[:k] > 0.0
    cross = (r[..., 0] * slip[:k, :, 1] - r[..., 1] * slip[:k, :, 0]) * touching
    lever = np.sum(np.sum(r * r, axis=-1) * touching, axis=1)
    body_yaw = np.sum(cross, axis=1) / np.maximum(lever, 1e-6)
    per_leg = cross / np.maximum(lever, 1e-6)[:, None]
    print("the body's turn from each foot's slip, deg: " + ", ".join(
        f"{i} {math.degrees(per_leg[:, i].sum()):+.2f} (pressed {math.degrees(per_leg[pressed[:k, i], i].sum()):+.2f}, "
        f"<1N {math.degrees(per_leg[loads[:k, i] < lo, i].sum()):+.2f})" for i in range(n)))
    print(f"the body's turn from the slip {math.degrees(body_yaw.sum()):+.2f} deg")
    # the yaw of W in the world: per tick the rigid turn of the controller's stance contacts
    # (W) onto the simulated ones (world) over the feet that are in stance and loaded at both
    # this tick and the last; its increments summed where the set of such feet is the same as
    # the last tick's ("within stance") and where a foot joined or left ("exchange")
    cW, cw = res["contact_W"][:k], res["contact_world"][:k]
    ok = stance[:k] & (loads[:k] > lo) & np.isfinite(cw).all(axis=-1)
    parts = {"within": 0.0, "exchange": 0.0, "pressing": 0.0}
    for t in range(1, k):
        both = ok[t] & ok[t - 1]
        if both.sum() < 2:
            continue
        dpsi = _turn(cW[t, both], cw[t, both]) - _turn(cW[t - 1, both], cw[t - 1, both])
        same = np.array_equal(ok[t], ok[t - 1])
        parts["within" if same else "exchange"] += dpsi
        if (pressed[t] & stance[t]).any():
            parts["pressing"] += dpsi
    print("W's turn in the world, deg: " + ", ".join(f"{a} {math.degrees(v):+.2f}" for a, v in parts.items()))
    yw = np.array(res["body"].yaw_W)
    print(f"the controller's body yaw in W: {math.degrees(yw[-1, 0] - yw[0, 0]):+.2f} deg, its heading {math.degrees(yw[-1, 1] - yw[0, 1]):+.2f} deg")
    fr = res["body"].frames[:k]
    true_yaw = np.unwrap([f[0] for f in fr])
    # the feet in the body frame: the simulated ones against the commanded ones, the turn
    # between them over the loaded stance feet (the legs' deflection, or a command that does
    # not put the feet where the controller holds them)
    defl = np.full(k, np.nan)
    for t in range(k):
        sel = ok[t]
        if sel.sum() >= 3:
            defl[t] = _turn(fr[t][2][sel], fr[t][1][sel])
    wfit = np.full(k, np.nan)
    for t in range(k):
        sel = ok[t]
        if sel.sum() >= 3:
            wfit[t] = _turn(cW[t, sel], cw[t, sel])
    # the W fit's changes, tick by tick (where it is defined at both), put to what happened at
    # that tick: a foot's load crossed 1 N up (landed or took load) or down (lost it), or none
    events = {}
    valid = np.flatnonzero(np.isfinite(wfit))
    for a, b in zip(valid[:-1], valid[1:]):
        d = wfit[b] - wfit[a]
        up = np.flatnonzero(ok[b] & ~ok[a])
        down = np.flatnonzero(ok[a] & ~ok[b])
        key = ("loaded " + ",".join(map(str, up)) if up.size else "") + (" unloaded " + ",".join(map(str, down)) if down.size else "")
        kind = "landed" if any(not stance[a, j] or not stance[max(a - 20, 0), j] for j in up) else "pressed/loaded"
        key = (kind + ": " + key) if up.size else (key or "same feet")
        events[key] = events.get(key, 0.0) + d
    for key, v in sorted(events.items(), key=lambda kv: -abs(kv[1]))[:14]:
        print(f"  W fit turn at '{key}': {math.degrees(v):+.3f} deg")
    # each foot's placement when it takes load (1 N up) in stance: its world contact against
    # the W map fitted to the other loaded stance feet, in the body's frame (x forward, y left),
    # mean per leg and kind (after a swing, or a stance foot taking load back)
    place: dict = {}
    for t in range(1, k):
        new = np.flatnonzero(ok[t] & ~ok[t - 1])
        others = ok[t] & ok[t - 1]
        if others.sum() < 3:
            continue
        a, b = cW[t, others], cw[t, others]
        psi = _turn(a, b)
        c, s_ = math.cos(psi), math.sin(psi)
        Rm = np.array([[c, -s_], [s_, c]])
        off = b.mean(axis=0) - Rm @ a.mean(axis=0)
        for j in new:
            e = cw[t, j] - (Rm @ cW[t, j] + off)
            yb = true_yaw[t]
            eb = np.array([math.cos(yb) * e[0] + math.sin(yb) * e[1], -math.sin(yb) * e[0] + math.cos(yb) * e[1]])
            kind = "swing" if not stance[max(t - 20, 0), j] else "stance"
            place.setdefault((j, kind), []).append(eb)
    for (j, kind), es in sorted(place.items()):
        es = np.array(es)
        print(f"  leg {j} {kind}: {len(es)} times, placement error mean x {es[:, 0].mean() * 1e3:+.2f} y {es[:, 1].mean() * 1e3:+.2f} mm"
              f" (rms {np.sqrt((es ** 2).sum(axis=1).mean()) * 1e3:.2f})")
    # each stance stretch (controller's stance and loaded at its start): how far its contact
    # moved in W (the controller's) and in the world (MuJoCo's), per leg summed |moves|
    for j in range(n):
        mv_W, mv_w, mv_rel = [], [], []
        for a, b in _stretches(stance[:k, j]):
            idx = np.arange(a, b)
            idx = idx[np.isfinite(cw[idx, j]).all(axis=1)]
            if idx.size < 2:
                continue
            dW = cW[idx[-1], j] - cW[idx[0], j]
            dw = cw[idx[-1], j] - cw[idx[0], j]
            ywo = true_yaw[idx[0]]
            rot = np.array([[math.cos(ywo), math.sin(ywo)], [-math.sin(ywo), math.cos(ywo)]])
            mv_W.append(dW)
            mv_w.append(rot @ dw)
            mv_rel.append(rot @ dw - dW)
        if mv_W:
            mW, mw, mr = np.mean(mv_W, axis=0), np.mean(mv_w, axis=0), np.mean(mv_rel, axis=0)
            print(f"  leg {j}: {len(mv_W)} stances, contact moved in W x {mW[0] * 1e3:+.2f} y {mW[1] * 1e3:+.2f}, "
                  f"in the world (body axes) x {mw[0] * 1e3:+.2f} y {mw[1] * 1e3:+.2f}, difference x {mr[0] * 1e3:+.2f} y {mr[1] * 1e3:+.2f} mm")
    # when the true body turns: its yaw's change tick by tick, summed over the ticks at which
    # a given foot is pressed (only that one), several are, or none is; and by how many
    # stance feet are loaded
    dy = np.diff(true_yaw)
    pr = pressed[1:k] & stance[1:k]
    by = {}
    cnt: dict = {}
    for t in range(k - 1):
        w = np.flatnonzero(pr[t])
        key = "none pressed" if w.size == 0 else (f"only {w[0]} pressed" if w.size == 1 else "several pressed")
        by[key] = by.get(key, 0.0) + dy[t]
        key2 = f"{int((stance[t + 1] & (loads[t + 1] > lo)).sum())} loaded stance feet"
        by[key2] = by.get(key2, 0.0) + dy[t]
        cnt[key2] = cnt.get(key2, 0) + 1
    for key, v in sorted(by.items()):
        print(f"  true turn while {key}: {math.degrees(v):+.3f} deg" + (f" ({cnt[key] / walk.rate:.2f} s)" if key in cnt else ""))
    for t in range(0, k, max(k // 20, 1)):
        print(f"t {t / walk.rate:6.2f} s: true yaw {math.degrees(true_yaw[t] - true_yaw[0]):+.2f}, W fit {math.degrees(wfit[t]):+.2f}, "
              f"feet in B sim vs commanded {math.degrees(defl[t]):+.2f} deg")
    print(f"sum of the feet's slip yaw: pressed {math.degrees(total[0]):+.2f} deg, not {math.degrees(total[1]):+.2f} deg; "
          f"true heading change {m.heading_drift_deg_per_m * m.walked_m:+.2f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
