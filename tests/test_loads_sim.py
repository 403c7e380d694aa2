"""The feet's loads in newtons fed to the controller (`RampWalk.loads`: `hexapose drive
--loads`), closed through the simulated robot in simulated time (issue 17 items 1-2): the
figures the hand-over by force and the rising swing reach, each held with a margin against
the contact flag's (in the comments; docs/controller.md "Loads and hand-over by force")."""

from __future__ import annotations

import pytest

from hexapose import Robot
from hexapose.drive.ramp import LEVEL_TOL_DEG, RampWalk, run_ramp

RAMP_10 = RampWalk(correction="rolling", level=True, slope_deg=10.0, loads=True)
STEP_4CM = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.04, loads=True)


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


@pytest.fixture(scope="module")
def ramp_10(robot, tmp_path_factory):
    return run_ramp(robot, RAMP_10, tmp_path_factory.mktemp("loads") / "ramp-10")


@pytest.fixture(scope="module")
def step_4cm(robot, tmp_path_factory):
    return run_ramp(robot, STEP_4CM, tmp_path_factory.mktemp("loads") / "step-4cm")


def test_with_loads_the_tripod_onto_a_10_deg_ramp_keeps_its_stance_feet_loaded_longer(ramp_10):
    # with the contact flag: the longest stance stretch below 1 N 75 ms, 23 stretches over
    # the 25 ms hand-over; with the loads 50 ms and 12 (the 25 ms target is not met)
    m = ramp_10
    assert m.completed and m.code == "completed" and m.clamps == {}
    assert m.walked_m > 0.9 and m.climbed_m > 0.09
    assert m.longest_unloaded_s <= 0.065
    assert m.unloaded_stretches <= 18
    assert m.fewest_loaded_feet >= 2
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG


def test_with_loads_the_tripod_climbs_a_4cm_step_with_the_default_3cm_swing(step_4cm):
    # with the contact flag every gait was stopped `unloaded` after about 0.1 m, the front
    # feet landing on the step's face; with the loads a swing that meets the face rises from
    # there and the whole robot climbs: 0.70 m made good, 4.0 cm up, level within 0.34 deg
    m = step_4cm
    assert m.completed and m.code == "completed"
    assert m.climbed_m == pytest.approx(0.04, abs=4e-3) and m.walked_m > 0.6
    assert m.max_tilt_all_on_ramp_deg is not None and m.max_tilt_all_on_ramp_deg < LEVEL_TOL_DEG
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    # the legs no deeper into the step than MuJoCo's contact depth
    assert m.limb_terrain_penetration_m < 5e-4
