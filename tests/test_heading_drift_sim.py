"""What a drifting heading does to a walk with the feet's loads (docs/controller.md, "The heading
held"): the simulated sensor's heading drifts (`ImuSettings.drift_deg_s`, a gyro-only sensor
with no magnetometer), the controller holds the measured heading while walking, so the robot
itself turns with the drift (within `max_heading_hold_rate`); with the hold off
(`max_heading_hold_rate` 0) it walks straight. In simulated time."""

from __future__ import annotations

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
    result = drive(controller, body, script, DriveSettings(duration=WALK_S + 2.0, sim_time=True,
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
