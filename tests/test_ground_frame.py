"""The body held relative to the ground its feet stand on (issue 17 items 1 and 3).

With the contact signal the controller's W drifts from the true ground: the feet's recorded
heights are where the controller commanded them when they were loaded, and the pressing, the
searches and the servos' lag lower them unevenly (the ripple on flat ground: 8-15 cm down in
20 s, 3.8 deg of roll and 3.1 deg of pitch of the true body with levelling off, before this).
The body's attitude is now held relative to the plane fitted to the feet's contacts (the
anchor), which is the true ground whatever W has drifted to. Simulated time throughout.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexapose.controller import Controller
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.ramp import _columns
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.robot import Robot
from hexapose.runtime.bodies import SimBody

def _entry(t: float, v: tuple[float, float, float]) -> ScriptEntry:
    return ScriptEntry(t, v, None, None, None, None, None, None)

@pytest.fixture(scope="module")
def flat_ripple(tmp_path_factory):
    """The ripple on flat ground, levelling off, the contact flags, 0.05 m/s for 20 s."""
    out = tmp_path_factory.mktemp("flat") / "ripple"
    robot = Robot.default()
    controller = Controller(robot, correction="rolling", gait="ripple", rate=200.0, level=False)
    script = CommandScript([_entry(0.0, (0.0, 0.0, 0.0)), _entry(0.5, (0.05, 0.0, 0.0)),
                            _entry(20.5, (0.0, 0.0, 0.0))], source="ripple on flat ground")
    # the supervisor off: the feet's load hand-over (issue 17 item 2) is not what is measured
    drive(controller, SimBody(robot), script,
          DriveSettings(report=False, duration=21.0, sim_time=True, contacts=True, supervise=False), out)
    return controller, out


def test_the_ripple_on_flat_ground_with_levelling_off_stays_level_while_its_w_drifts(flat_ripple):
    controller, tmp_path = flat_ripple
    att = _columns(tmp_path / "attitude.csv")
    settled = att["t_s"] >= 4.0
    # the true body: 0.44/0.50 deg measured; 3.82/3.09 deg when it was held level in W
    assert np.abs(att["roll_deg"][settled]).max() < 1.0
    assert np.abs(att["pitch_deg"][settled]).max() < 1.0
    # and W has drifted all the same (the feet 8-15 cm below where they started, unevenly):
    # the body is level because it follows the contacts' plane, not because W stayed put
    z = np.asarray(controller.state.contacts)[:, 2]
    assert z.max() - z.min() > 0.01


def test_with_its_feet_pressed_the_ripple_on_flat_ground_holds_its_heading_as_the_tripod_does(flat_ripple):
    # the pressed stance feet turn W in the world (+5.75 deg/m before; the feet do not slide,
    # benches/stance_slip.py): the heading held on the measured attitude takes it back. The
    # tripod on the same walk +0.01 deg/m; the ripple +0.06 measured; issue 17's criterion
    # is the tripod's with 0.05 deg/m of slack
    _controller, out = flat_ripple
    att = _columns(out / "attitude.csv")
    walked = float(np.hypot(att["x_m"][-1] - att["x_m"][0], att["y_m"][-1] - att["y_m"][0]))
    assert walked > 0.9
    heading = np.unwrap(np.radians(att["heading_deg"]))
    assert abs(math.degrees(heading[-1] - heading[0])) / walked < 0.1


def test_without_the_stance_feet_pressed_down_the_ripple_walks_straight_on_flat_ground(tmp_path):
    # where the ripple's heading drift comes from: the unloaded stance feet pressed down
    # (`press_speed`, the load hand-over), not W's tilt nor the levelling. The same walk with
    # the default 2 cm/s press turns +5.7 deg/m (the tripod, whose three stance feet are all
    # loaded and rarely pressed, +0.05); without it 0.10 deg/m measured
    robot = Robot.default()
    controller = Controller(robot, correction="rolling", gait="ripple", rate=200.0, level=False,
                            limits={"press_speed": 0.0})
    script = CommandScript([_entry(0.0, (0.0, 0.0, 0.0)), _entry(0.5, (0.05, 0.0, 0.0)),
                            _entry(20.5, (0.0, 0.0, 0.0))], source="ripple on flat ground, no press")
    drive(controller, SimBody(robot), script,
          DriveSettings(report=False, duration=21.0, sim_time=True, contacts=True, supervise=False), tmp_path)
    att = _columns(tmp_path / "attitude.csv")
    walked = float(np.hypot(att["x_m"][-1] - att["x_m"][0], att["y_m"][-1] - att["y_m"][0]))
    assert walked > 0.9
    heading = np.unwrap(np.radians(att["heading_deg"]))
    assert abs(math.degrees(heading[-1] - heading[0])) / walked < 0.5
    settled = att["t_s"] >= 4.0
    assert max(np.abs(att["roll_deg"][settled]).max(), np.abs(att["pitch_deg"][settled]).max()) < 1.0
