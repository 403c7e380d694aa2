"""Levelling closed through the simulated robot on ground that is not flat, in simulated time
(`hexapose drive --sim-time`, drive/ramp.py; issue 11, items 6 and 8)."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from hexapose import Robot
from hexapose.cli import main
from hexapose.controller import Controller
from hexapose.runtime import SimBody
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.ramp import LEVEL_TOL_DEG, UNLOADED_N, RampWalk, run_ramp
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.sim.ground import GroundSettings

SLOPE = math.radians(10.0)
ON_THE_RAMP = GroundSettings(slope=SLOPE, ramp_start=-20.0)  # every foot on the ramp


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


def _stand() -> CommandScript:
    return CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)])


def _rows(path):
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) if r[k] != "" else math.nan for r in rows]) for k in rows[0]}


def _stand_on_the_slope(robot, tmp_path, level: bool, seconds: float = 3.0):
    controller = Controller(robot, correction="rolling", rate=200.0, level=level)
    out = tmp_path / f"level-{level}"
    result = drive(controller, SimBody(robot, ground=ON_THE_RAMP), _stand(),
                   DriveSettings(report=False, duration=seconds, sim_time=True), out)
    assert result.code == "completed", result.reason
    return out, controller


@pytest.mark.parametrize("ground, level, fed", [(ON_THE_RAMP, True, True), (None, True, False),
                                               (ON_THE_RAMP, False, False)])
def test_the_drive_feeds_the_contact_signal_by_default_only_when_levelling_on_uneven_ground(
        robot, tmp_path, ground, level, fed):
    # on flat ground the signal costs heading (docs/controller.md), so it is off there by default
    controller = Controller(robot, correction="rolling", rate=200.0, level=level)
    result = drive(controller, SimBody(robot, ground=ground), _stand(),
                   DriveSettings(report=False, duration=0.2, sim_time=True), tmp_path / "d")
    assert result.code == "completed", result.reason
    assert controller.state.sensing is fed


@pytest.mark.parametrize("level", [True, False])
def test_standing_on_a_10_deg_slope_levelling_brings_the_simulated_body_level_within_2_s(robot, tmp_path, level):
    out, controller = _stand_on_the_slope(robot, tmp_path, level)
    att = _rows(out / "attitude.csv")  # the simulated body's true attitude against gravity
    t, roll, pitch = att["t_s"], att["roll_deg"], att["pitch_deg"]
    # it starts on the slope, nose up by it
    assert pitch[0] == pytest.approx(10.0, abs=0.3) and abs(roll[0]) < 0.2
    late = t >= 2.0
    if level:
        assert np.abs(pitch[late]).max() < LEVEL_TOL_DEG and np.abs(roll[late]).max() < LEVEL_TOL_DEG
        # the controller's W is the ramp: the body it holds there is nose down by the slope
        R_WB = controller.state.pose.rotation
        assert math.degrees(math.asin(R_WB[2, 0])) == pytest.approx(-10.0, abs=0.5)
    else:  # open loop: the body stays as the slope tilts it
        assert np.abs(pitch[late] - 10.0).max() < 0.3
    feet = _rows(out / "feet.csv")
    legs = robot.leg_names
    for n in legs:  # every foot carries load and stays put on the ramp (no slide)
        assert np.all(feet[f"{n}.load_N"][t >= 0.5] > UNLOADED_N), n
        x = feet[f"{n}.contact_x_m"]
        assert np.ptp(x[t >= 2.0]) < 5e-3, n
    assert json.loads((out / "run.json").read_text())["clamps"] == {}


def test_a_levelled_drive_in_simulated_time_repeats_to_the_bit(robot, tmp_path):
    a, _ = _stand_on_the_slope(robot, tmp_path / "a", True, seconds=1.0)
    b, _ = _stand_on_the_slope(robot, tmp_path / "b", True, seconds=1.0)
    assert (a / "joints.csv").read_bytes() == (b / "joints.csv").read_bytes()
    assert (a / "attitude.csv").read_bytes() == (b / "attitude.csv").read_bytes()
    run = json.loads((a / "run.json").read_text())
    assert run["clock"] == "simulated" and run["late_ticks"] == 0 and run["ticks"] == 200
    # one control period of physics a tick
    assert run["body_summary"]["sim_time_s"] == pytest.approx(1.0, abs=1e-9)


@pytest.fixture(scope="module")
def ramp_walk(robot, tmp_path_factory):
    # flat ground, then a 10 deg ramp 8 cm ahead of the front feet; 0.05 m/s for 20 s, the
    # feet's contact signal fed to the controller (touchdowns found from it, per-foot heights)
    return run_ramp(robot, RampWalk(correction="rolling", level=True), tmp_path_factory.mktemp("ramp") / "ramp", report=False)


def test_walking_onto_a_10_deg_ramp_with_touchdown_sensing_roll_and_pitch_stay_within_half_a_degree(ramp_walk):
    m = ramp_walk
    assert m.completed and m.clamps == {}
    assert m.first_leg in ("3", "6") and m.t_on_ramp_s is not None  # a front foot first
    # issue 11 item 6: roll and pitch within 0.5 deg of level 2 s after the slope starts (and
    # here from the first foot on it: no roll across the bend any more), to the walk's end
    assert m.time_to_level_s is not None and m.time_to_level_s <= 2.0
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    assert m.t_all_on_ramp_s is not None and m.max_tilt_all_on_ramp_deg < LEVEL_TOL_DEG
    assert m.climbed_m > 0.09 and m.walked_m > 0.85  # the whole robot up the ramp
    # a swinging foot's stance begins at its measured contact: loaded in the air for the one
    # control period the signal takes, never for the 120-165 ms of feet landing on the ramp
    # ahead of the controller's plane
    assert max(lead for _, lead in m.early_touchdowns.values()) <= 1.5 / RampWalk().rate
    # what does not hold yet (docs/controller.md): a foot that lands early on the ramp
    # unloads the stance feet beside it for longer than the tripod's hand-over (25 ms); pinned
    # below the 190 ms of the controller without the signal so that a change shows
    assert 0.025 < m.longest_unloaded_s < 0.15


def test_on_the_ramp_the_slow_landing_halves_the_stance_feet_unloaded_longer_than_a_hand_over(ramp_walk):
    # a foot's first step onto the ramp meets it up to 9 mm early; landing at full swing speed
    # the servos' lag pressed it in, lifting its neighbours: 49 stance stretches below 1 N
    # longer than 25 ms (2.2 s in all). The last 12 mm of the descent slow: 23 (1.1 s)
    m = ramp_walk
    assert m.unloaded_stretches < 32
    assert m.fewest_loaded_feet >= 2


def test_drive_sim_time_on_a_slope_from_the_command_line(tmp_path, capsys):
    script = tmp_path / "stand.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.0, 0.0, 0.0]\n")
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "2.5",
                 "--slope-deg", "10", "--ramp-start", "-20", "--no-status", "--out", str(out)]) == 0
    att = _rows(out / "attitude.csv")
    assert abs(att["pitch_deg"][-1]) < LEVEL_TOL_DEG and att["pitch_deg"][0] > 9.5
    assert json.loads((out / "run.json").read_text())["clock"] == "simulated"


@pytest.mark.parametrize("argv, words", [
    (["--sim-time"], "--sim-time needs --commands"),
    (["--slope-deg", "40"], "slope"),
    (["--slope-deg", "10", "--ramp-start", "0.0"], "across the ramp's bend at x = 0 m"),
    (["--ledge-height", "0.05", "--ledge-start", "0.1"], "step's edge at x = 0.1 m"),
])
def test_bad_simulated_ground_or_sim_time_options_are_one_line_and_exit_2(tmp_path, capsys, argv, words):
    assert main(["drive", "--out", str(tmp_path / "o"), *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hexapose: error:") and words in err, err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()
