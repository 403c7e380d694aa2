"""The tilted-body walk straight on flat ground through `drive` in simulated time (attitude
3/4/3 deg roll/pitch/yaw from t = 0, 0.05 m/s from 3 s for 16 s, levelling and contacts on),
with or without sag compensation (docs/controller.md, "Sag compensation").

    python benches/sag_drive.py OUT_DIR ROBOT CORRECTION SAG(0|1)

Prints one JSON line: distance walked, heading drift deg/m, sideways mm/m, RMS roll and pitch
error deg while walking (4 s to the stop)."""
import json, math, pathlib, sys
import numpy as np
from hexapose import Robot
from hexapose.controller import Controller
from hexapose.drive import DriveSettings, drive
from hexapose.runtime.bodies import SimBody
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.drive.ramp import RampWalk, analyse, _columns
from hexapose.sim.ground import GroundSettings

out_dir, robot_name, correction, sag = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4] == "1"
robot = Robot.packaged(robot_name)
att = tuple(math.radians(a) for a in (3.0, 4.0, 3.0))
walk = RampWalk(correction=correction, slope_deg=0.0, start_s=3.0, walk_s=16.0, stand_s=2.0)
script = CommandScript([
    ScriptEntry(0.0, (0.0, 0.0, 0.0), 0.29, att, None, None, None, None),
    ScriptEntry(walk.start_s, (walk.speed, 0.0, 0.0), 0.29, att, None, None, None, None),
    ScriptEntry(walk.start_s + walk.walk_s, (0.0, 0.0, 0.0), 0.29, att, None, None, None, None)], source="tilted")
controller = Controller(robot, correction=correction, rate=walk.rate, level=True, sag=sag)
body = SimBody(robot, ground=GroundSettings(slope=0.0))
out = out_dir / f"{robot_name}-{correction}-sag{int(sag)}"
result = drive(controller, body, script, DriveSettings(duration=walk.duration, sim_time=True, contacts=True), out)
m = analyse(out, walk, completed=result.code == "completed")
a = _columns(out / "attitude.csv")
w = (a["t_s"] >= walk.start_s + 1.0) & (a["t_s"] <= walk.start_s + walk.walk_s)
roll_err = float(np.sqrt(np.mean((a["roll_deg"][w] - 3.0) ** 2)))
# attitude.csv's pitch reads -4 deg for the 4 deg commanded (measured: its sign convention)
pitch_err = float(np.sqrt(np.mean((a["pitch_deg"][w] + 4.0) ** 2)))
print(json.dumps({"robot": robot_name, "correction": correction, "sag": sag, "walked_m": m.walked_m,
                  "heading_drift_deg_per_m": m.heading_drift_deg_per_m, "sideways_mm_per_m": m.sideways_drift_mm_per_m,
                  "rms_roll_err_deg": roll_err, "rms_pitch_err_deg": pitch_err}))
