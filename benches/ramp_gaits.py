"""Every gait on a ramp, measured as issue 17's table (docs/controller.md, "Ground that is not flat").

    python benches/ramp_gaits.py GAIT SLOPE_DEG DIRECTION SPEED WALK_S [APPROACH_S] OUT_DIR

GAIT tripod | ripple | wave; DIRECTION up | down | across | diag (down and across: after
APPROACH_S of walking up onto the ramp and 1 s standing); `rolling`, levelling on, the contact
signal, simulated time at 200 Hz; SUP=0 in the environment runs without the supervisor. Prints
one JSON row: the largest roll and pitch from 4 s after the walk's start (2 s after an approach)
to its end, the heading drift (deg per m made good), the levelling's correction, relative
correction and integral at the end (deg, roll and pitch), the contacts' plane in W (deg), the
distance made good and commanded (m), the fewest loaded feet (> 1 N) while walking, the clamps.
"""
import os, json, math, pathlib, sys, time
import numpy as np
from hexapose.controller import Controller
from hexapose.robot import Robot
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.drive.ramp import _columns
from hexapose.sim.ground import GroundSettings
from hexapose.runtime.bodies import SimBody

def run(gait, slope, direction, speed, walk_s, out, start=0.5, stand=3.0, approach_s=0.0):
    robot = Robot.default()
    g = GroundSettings(slope=math.radians(slope), ramp_start=0.35)
    c = Controller(robot, correction="rolling", gait=gait, rate=200.0, level=True)
    body = SimBody(robot, ground=g)
    still = ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)
    v = {"up": (speed, 0, 0), "down": (-speed, 0, 0), "across": (0, speed, 0),
         "diag": (speed / math.sqrt(2), speed / math.sqrt(2), 0)}[direction]
    entries = [still]
    t = start
    if approach_s:
        entries.append(ScriptEntry(t, (speed, 0.0, 0.0), None, None, None, None, None, None)); t += approach_s
        entries.append(ScriptEntry(t, (0.0, 0.0, 0.0), None, None, None, None, None, None)); t += 1.0
    t_go = t
    entries.append(ScriptEntry(t, v, None, None, None, None, None, None)); t += walk_s
    t_stop = t
    entries.append(ScriptEntry(t, (0.0, 0.0, 0.0), None, None, None, None, None, None)); t += stand
    w0 = time.time()
    res = drive(c, body, CommandScript(entries, source="ramps"), DriveSettings(duration=t, sim_time=True, contacts=True, supervise=os.environ.get("SUP", "1") == "1"), out)
    att = _columns(out / "attitude.csv")
    feet = _columns(out / "feet.csv")
    tt = att["t_s"]
    roll, pitch = att["roll_deg"], att["pitch_deg"]
    k_go, k_end = int(np.searchsorted(tt, t_go)), min(int(np.searchsorted(tt, t_stop)), len(tt) - 1)
    # settled: from 4 s after the go (or after approach) to the stop
    late = (tt >= t_go + (4.0 if not approach_s else 2.0)) & (tt <= t_stop)
    p = np.stack([att["x_m"], att["y_m"]], axis=1)
    walked = float(np.linalg.norm(p[k_end] - p[k_go]))
    hd = np.unwrap(np.radians(att["heading_deg"]))
    drift = math.degrees(hd[k_end] - hd[k_go]) / walked if walked > 0 else float("nan")
    lv = c.state.levelling
    legs = [n[:-len(".load_N")] for n in feet if n.endswith(".load_N")]
    load = np.stack([feet[f"{n}.load_N"] for n in legs], axis=1)
    loaded = (load > 1.0).sum(axis=1)
    run = json.loads((out / "run.json").read_text())
    P = np.asarray(c.state.contacts)
    A = np.c_[P[:, 0], P[:, 1], np.ones(len(P))]
    a, b, _ = np.linalg.lstsq(A, P[:, 2], rcond=None)[0]
    planeW = [round(math.degrees(math.atan(b)), 2), round(math.degrees(math.atan(a)), 2)]
    row = dict(gait=gait, slope=slope, dir=direction, speed=speed, code=res.code,
               roll=float(np.abs(roll[late]).max()) if late.any() else None,
               pitch=float(np.abs(pitch[late]).max()) if late.any() else None,
               drift=drift, corr=[round(math.degrees(x), 2) for x in lv.correction[:2]],
               rel=[round(math.degrees(x), 2) for x in lv.relative[:2]], integ=[round(math.degrees(x), 2) for x in lv.integral[:2]],
               planeW=planeW, made=walked, cmd=abs(speed) * walk_s, minloaded=int(loaded[k_go:k_end].min()),
               clamps=run.get("clamps", {}), wall=round(time.time() - w0, 1))
    return row

if __name__ == "__main__":
    gait, slope, d, speed, walk_s = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
    appr = float(sys.argv[6]) if len(sys.argv) > 7 else 0.0
    out = pathlib.Path(sys.argv[-1]) / f"{gait}-{slope:g}-{d}-{speed:g}-{walk_s:g}"
    print(json.dumps(run(gait, slope, d, speed, walk_s, out, approach_s=appr)), flush=True)
