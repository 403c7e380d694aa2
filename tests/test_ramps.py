"""Every gait on a ramp (issue 17): levelling anchored to the plane of the feet's contacts.

The wave gait walks from flat ground onto a 10 deg ramp in simulated time, levelling and the
contact signal on. Its W drifts from level by far more than the ramp's slope (the feet's
recorded heights, docs/controller.md "Levelling"), which the levelling correction follows:
before the anchor, the correction's bound (17 deg) read that drift as a slope beyond reach, the
correction sat at the bound for 16 s and the body was left 15 deg nose up. Held here: the bound
is about the contacts' plane, never reached, and the body stays within 2.5 deg of level.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hexapose.controller import Controller
from hexapose.runtime.bodies import SimBody
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.ramp import RampWalk, _columns, run_ramp
from hexapose.errors import HexaposeError
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.robot import Robot
from hexapose.sim.ground import GroundSettings



def _entry(t: float, v: tuple[float, float, float]) -> ScriptEntry:
    return ScriptEntry(t, v, None, None, None, None, None, None)


def test_the_wave_onto_a_10_deg_ramp_never_sits_at_the_levelling_bound_and_stays_level(tmp_path):
    robot = Robot.default()
    controller = Controller(robot, correction="rolling", gait="wave", rate=200.0, level=True)
    body = SimBody(robot, ground=GroundSettings(slope=math.radians(10.0), ramp_start=0.35))
    script = CommandScript([_entry(0.0, (0.0, 0.0, 0.0)), _entry(0.5, (0.035, 0.0, 0.0)),
                            _entry(28.5, (0.0, 0.0, 0.0))], source="wave onto a ramp")
    # the supervisor off: the feet's load (issue 17 item 2) would stop the run; the levelling is measured
    drive(controller, body, script, DriveSettings(report=False, duration=29.0, sim_time=True, contacts=True, supervise=False),
          tmp_path)
    run = json.loads((tmp_path / "run.json").read_text())
    assert "levelling" not in run["clamps"]  # before the anchor: 3257 ticks at the bound
    att = _columns(tmp_path / "attitude.csv")
    late = att["t_s"] >= 4.5
    tilt = max(np.abs(att["roll_deg"][late]).max(), np.abs(att["pitch_deg"][late]).max())
    assert tilt < 2.5  # 1.9 deg measured; 15.4 deg before the anchor
    lv = run["levelling"]
    assert not lv["at_bound"]
    # the correction is the anchor (W's drift, the contacts' plane) plus the body's tilt to that
    # ground, which alone is bounded (W drifted 34 deg here before the slow landing, beyond the
    # bound; 5.5 deg with it)
    for c, a, r in zip(lv["correction_deg"], lv["anchor_deg"], lv["relative_deg"]):
        assert c == pytest.approx(a + r, abs=1e-9)
    assert max(abs(r) for r in lv["relative_deg"][:2]) < lv["max_correction_deg"]


def test_on_flat_ground_the_ripples_drifted_w_is_the_anchor_and_the_relative_correction_is_level(tmp_path):
    # the ripple with the contact signal tilts its W in 20 s on flat ground (the feet's
    # recorded heights: 5.5 deg of roll at its 1 s cycle, 1.2 deg at the 1.5 s of
    # `min_sensed_swing`); the correction follows, the anchor reads it from the contacts, and
    # the body's tilt to the ground (relative) is the true slope: zero
    robot = Robot.default()
    controller = Controller(robot, correction="rolling", gait="ripple", rate=200.0, level=True)
    script = CommandScript([_entry(0.0, (0.0, 0.0, 0.0)), _entry(0.5, (0.05, 0.0, 0.0)),
                            _entry(20.5, (0.0, 0.0, 0.0))], source="ripple on flat ground")
    drive(controller, SimBody(robot), script, DriveSettings(report=False, duration=21.0, sim_time=True, contacts=True), tmp_path)
    lv = json.loads((tmp_path / "run.json").read_text())["levelling"]
    # W has drifted (1.19 deg measured on main; the heading held changes it, the test needs it
    # drifted, not by how much)
    assert abs(lv["correction_deg"][0]) > 0.6
    assert max(abs(r) for r in lv["relative_deg"][:2]) < 0.5  # 0.00 deg measured
    assert not lv["at_bound"]


def test_the_pages_levelling_is_the_correction_less_the_anchor_and_none_when_off():
    from hexapose.serve.session import _levelling_frame

    robot = Robot.default()
    off = Controller(robot, rate=200.0)
    assert _levelling_frame(off.state.levelling, off) is None
    on = Controller(robot, rate=200.0, level=True)
    tilt = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(0.1), -math.sin(0.1)], [0.0, math.sin(0.1), math.cos(0.1)]])
    from hexapose.controller import Command
    for _ in range(50):
        on.step(Command(velocity=(0.0, 0.0, 0.0)), tilt, [True] * robot.n_legs)
    f = _levelling_frame(on.state.levelling, on)
    assert f["correction_deg"][0] != 0.0
    for c, a, r in zip(f["correction_deg"], f["anchor_deg"], f["relative_deg"]):
        assert c == pytest.approx(a + r, abs=1e-9)
    assert f["max_correction_deg"] == pytest.approx(math.degrees(on.levelling["max_correction"]))


@pytest.mark.parametrize("limit, value", [("landing_share", float("nan")), ("landing_share", -0.1),
                                          ("landing_share", 0.6), ("landing_lag", -0.01), ("landing_lag", float("inf"))])
def test_a_ramp_walk_with_a_landing_setting_out_of_range_is_refused_not_walked_without_it(limit, value, tmp_path):
    # a NaN or negative landing share or lag was dropped (only values above 0 reached the
    # controller) and the walk ran with the core's default: now the controller refuses it,
    # before anything is simulated or written
    with pytest.raises(HexaposeError, match="landing"):
        run_ramp(Robot.default(), RampWalk(**{limit: value}), tmp_path / "run")
    assert not (tmp_path / "run").exists()
