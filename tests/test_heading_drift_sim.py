"""What a drifting heading does to a walk with the feet's loads (docs/controller.md, "The heading
held"): the simulated sensor's heading drifts (`ImuSettings.drift_deg_s`, a gyro-only sensor
with no magnetometer), the controller holds the measured heading while walking, so the robot
itself turns with the drift (within `max_heading_hold_rate`); with the hold off
(`max_heading_hold_rate` 0) it walks straight. In simulated time."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hexapose import Controller
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.runtime.bodies import SimBody
from hexapose.sim.imu import ImuSettings

DRIFT_DEG_S = 0.2
"""deg/s: the sensor's heading drift (0.0035 rad/s, within the hold's 0.01 rad/s bound)"""
WALK_S = 10.0


def _true_heading_change_deg(robot, tmp_path, max_rate: float) -> float:
    controller = Controller(robot, gait="tripod", rate=200.0, level=True,
                            limits={"max_heading_hold_rate": max_rate})
    body = SimBody(robot, sensor=ImuSettings(drift_deg_s=(DRIFT_DEG_S, 0.0, 0.0)))
    still = (None,) * 6
    script = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), *still),
                            ScriptEntry(0.5, (0.05, 0.0, 0.0), *still),
                            ScriptEntry(0.5 + WALK_S, (0.0, 0.0, 0.0), *still)], source="test")
    start = body.start_pose()[1]
    result = drive(controller, body, script, DriveSettings(report=False, duration=WALK_S + 2.0, sim_time=True,
                                                            contacts=True, loads=True), tmp_path)
    assert result.code == "completed", result.reason
    end = body.sim.body_rotation()
    return math.degrees(math.atan2(end[1, 0], end[0, 0]) - math.atan2(start[1, 0], start[0, 0]))


def test_a_drifting_sensor_heading_turns_the_held_walk_with_it_and_with_the_hold_off_not(robot, tmp_path):
    held = _true_heading_change_deg(robot, tmp_path / "held", 0.01)
    off = _true_heading_change_deg(robot, tmp_path / "off", 0.0)
    print(f"true heading change: held {held:+.2f} deg, hold off {off:+.2f} deg "
          f"(the sensor drifted {DRIFT_DEG_S * (WALK_S + 2.0):.1f} deg)")
    # held: the robot turns against the sensor's drift while it walks, most of the walk's
    # 2 deg (the hold acts while walking; standing, the error is kept), never faster than the bound
    assert -0.01 * math.degrees(1.0) * (WALK_S + 1.0) <= held < -0.6 * DRIFT_DEG_S * WALK_S
    # off: the walk is the tripod's own, straight
    assert abs(off) < 0.3


def test_drive_sensor_drift_makes_the_reading_drift_at_its_rate_and_is_refused_out_of_range(tmp_path, capsys):
    """`hexapose drive --sensor-drift`: the logged heading minus the true one grows at the rate
    asked (the perfect sensor otherwise), run.json says so; a non-finite or absurd rate, or one
    with a real robot, is refused in one line before anything runs."""
    from hexapose.cli import main

    script = tmp_path / "fwd.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.05, 0.0, 0.0]\n")
    out = tmp_path / "drift"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "3", "--no-status",
                 "--sensor-drift", "-0.5", "--out", str(out)]) == 0
    a = np.genfromtxt(out / "attitude.csv", delimiter=",", names=True)
    error = a["heading_deg"] - a["true_heading_deg"]
    rate = np.polyfit(a["t_s"], error, 1)[0]
    assert rate == pytest.approx(-0.5, abs=1e-3)
    # the heading alone drifts: roll and pitch differ from the truth only as much as the heading's
    # error turns one into the other (0.05 deg of walking roll x sin 1.5 deg = 0.0013 deg)
    assert np.allclose(a["roll_deg"], a["true_roll_deg"], atol=5e-3)
    assert np.allclose(a["pitch_deg"], a["true_pitch_deg"], atol=5e-3)
    sensor = json.loads((out / "run.json").read_text())["body_summary"]["sensor"]
    assert sensor["drift_deg_s"] == [-0.5, 0.0, 0.0] and sensor["noise_deg"] == [0.0, 0.0, 0.0]
    capsys.readouterr()
    for bad, words in (("nan", "finite"), ("10.5", "SENSOR_DRIFT_MAX_DEG_S"), ("-1e308", "SENSOR_DRIFT_MAX_DEG_S")):
        assert main(["drive", "--sim-time", "--commands", str(script), f"--sensor-drift={bad}",
                     "--out", str(tmp_path / "x")]) == 2
        err = capsys.readouterr().err
        assert "--sensor-drift" in err and words in err, err
        assert not (tmp_path / "x").exists()
    assert main(["drive", "--servo-port", "/dev/null", "--servo", "dynamixel2", "--commands", str(script),
                 "--sensor-drift", "0.2", "--out", str(tmp_path / "x")]) == 2
    assert "--sensor-drift" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
