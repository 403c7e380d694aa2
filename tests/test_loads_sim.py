"""The feet's loads in newtons fed to the controller (`RampWalk.loads`: `hexapose drive
--loads`), closed through the simulated robot in simulated time (issue 17 items 1-2): the
figures the hand-over by force and the rising swing reach, each held with a margin against
the contact flag's (in the comments; docs/controller.md "Loads and hand-over by force")."""

from __future__ import annotations

import dataclasses

import pytest

from hexapose import Robot
from hexapose.drive.ramp import LEVEL_TOL_DEG, RampWalk, run_ramp

RAMP_10 = RampWalk(correction="rolling", level=True, slope_deg=10.0, loads=True)
STEP_4CM = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.04, loads=True)
# the wave at the terrain table's 0.035 m/s (its speed limit, whatever the cycle: its swing's
# horizontal speed is the body's over the swing's share of the cycle)
# (the slow landing off, `landing_share` 0: with it, the default, the wave's speed limit is about
# half, below)
WAVE_FLAT = RampWalk(correction="rolling", level=True, slope_deg=0.0, gait="wave", speed=0.035, loads=True,
                     landing_share=0.0)
WAVE_RAMP_10 = RampWalk(correction="rolling", level=True, slope_deg=10.0, gait="wave", speed=0.035, loads=True,
                        landing_share=0.0)


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


@pytest.fixture(scope="module")
def ramp_10(robot, tmp_path_factory):
    return run_ramp(robot, RAMP_10, tmp_path_factory.mktemp("loads") / "ramp-10", report=False)


@pytest.fixture(scope="module")
def step_4cm(robot, tmp_path_factory):
    return run_ramp(robot, STEP_4CM, tmp_path_factory.mktemp("loads") / "step-4cm", report=False)


def test_with_loads_by_default_the_tripod_onto_10_deg_has_no_stance_foot_unloaded_past_a_handover(ramp_10):
    # issue 17 item 2's 25 ms, with the core's defaults (session 15): the slow vertical landing
    # (`landing_share` 0.5) and the servos' lag undone (`landing_lag` 0.02 s). With the contact
    # flag: the longest stance stretch below 1 N 75 ms, 23 stretches over the 25 ms hand-over;
    # with the loads and neither 45 ms and 10 (session 10); with both 20 ms and none, levelled
    # 0.04 deg (neither: 0.17)
    _up_the_ramp_with_no_stance_foot_unloaded_past_a_handover(ramp_10, walked_m=0.93, level_deg=0.1)


@pytest.fixture(scope="module")
def ramp_10_landing_slowly(robot, tmp_path_factory):
    # the last 15 mm of every swing straight down over half the swing (`landing_share`, 0.5 by
    # default), the servos' lag not undone (`landing_lag` 0, off)
    walk = dataclasses.replace(RAMP_10, landing_share=0.5, landing_lag=0.0)
    return run_ramp(robot, walk, tmp_path_factory.mktemp("loads") / "ramp-10-landing", report=False)


def test_with_loads_and_a_slow_vertical_landing_alone_the_tripod_onto_10_deg_has_no_stance_foot_unloaded_past_a_handover(ramp_10_landing_slowly):
    # issue 17 item 2's 25 ms: a landing foot meets the ramp straight down, slowest at its
    # foothold (0.022 m/s there, the band's mean 0.048 m/s in the same 0.5 s swing; the default
    # path 0.096), its first reading lower, and the old feet beside it keep their load: the
    # longest stance stretch below 1 N 25 ms, none over 25 ms (the default path: 45 ms and 10;
    # the band at one speed, session 11: 20 ms); levelled 0.11 / 0.06 deg (0.17 / 0.13); three
    # loaded feet still not (2); 0.92 m made good since the footholds are raised to the ground
    # the feet found (`controller::found`; 0.93 before)
    _up_the_ramp_with_no_stance_foot_unloaded_past_a_handover(ramp_10_landing_slowly, walked_m=0.9, level_deg=0.12)


def _up_the_ramp_with_no_stance_foot_unloaded_past_a_handover(m, walked_m: float, level_deg: float) -> None:
    assert m.completed and m.code == "completed" and m.clamps == {}
    assert m.walked_m > walked_m and m.climbed_m > 0.09
    assert m.longest_unloaded_s <= 0.025 + 1e-9
    assert m.unloaded_stretches == 0
    assert m.fewest_loaded_feet >= 2
    assert m.max_roll_after_2s_deg < level_deg and m.max_pitch_after_2s_deg < level_deg


@pytest.fixture(scope="module")
def ramp_10_lag_undone(robot, tmp_path_factory):
    # the controller told its feet lag their targets by the simulated servos' 20 ms (the limit
    # `landing_lag`, 0.02 s by default), the landing along the default path (`landing_share` 0)
    walk = dataclasses.replace(RAMP_10, landing_lag=0.02, landing_share=0.0)
    return run_ramp(robot, walk, tmp_path_factory.mktemp("loads") / "ramp-10-lag", report=False)


def test_with_loads_and_the_lag_undone_alone_the_tripod_onto_10_deg_has_no_stance_foot_unloaded_past_a_handover(ramp_10_lag_undone):
    # issue 17 item 2's 25 ms: with the lag undone (`landing_lag` 0.02 s) a foot that met the
    # ramp early rises back to where it met it, and the old feet beside it keep their load:
    # the longest stance stretch below 1 N 25 ms, none over 25 ms (at the last target, above:
    # 45 ms and 10); levelled 0.06 / 0.07 deg (0.17 / 0.13)
    _up_the_ramp_with_no_stance_foot_unloaded_past_a_handover(ramp_10_lag_undone, walked_m=0.9, level_deg=0.15)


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
    # every stance foot loaded within a hand-over (issue 17 item 2's 25 ms; session 20): the
    # left front foot, lifting off as its right neighbour landed on the top, narrows the face's
    # band with where it stood and plans its foothold on the top (`edges`); before, that foot
    # swung into the face at 110 N and a rear foot carried nothing for 85 ms
    assert m.longest_unloaded_s <= 0.025 + 1e-9


@pytest.fixture(scope="module")
def wave_flat(robot, tmp_path_factory):
    return run_ramp(robot, WAVE_FLAT, tmp_path_factory.mktemp("loads") / "wave-flat", report=False)


@pytest.fixture(scope="module")
def wave_ramp_10(robot, tmp_path_factory):
    return run_ramp(robot, WAVE_RAMP_10, tmp_path_factory.mktemp("loads") / "wave-ramp-10", report=False)


def test_with_loads_the_wave_on_flat_ground_makes_nine_tenths_of_its_distance_level_never_on_no_foot(wave_flat):
    # at the commanded 1 s cycle (a 167 ms swing) the wave made 0.35 of 0.70 m: its swings ran
    # into the joints' speed (the back-off stopped the body 60 times) and landed at 0.29 m/s,
    # 70-140 N, the body bounced off every other foot (no foot above 1 N at 10 ticks), rolled
    # 3.0 deg; with the contact signal its swing lasts `min_sensed_swing` (a 3 s cycle)
    m = wave_flat
    commanded = WAVE_FLAT.speed * WAVE_FLAT.walk_s
    assert m.completed and m.code == "completed"
    assert m.walked_m >= 0.9 * commanded
    assert m.fewest_loaded_feet >= 1
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    assert abs(m.heading_drift_deg_per_m) < 1.0
    assert "joint_speed" not in m.clamps


def test_with_loads_the_wave_walks_onto_a_10_deg_ramp_making_nine_tenths_of_its_distance_level(wave_ramp_10):
    # at the 1 s cycle: 0.28 of 0.70 m, levelled 1.46 / 0.90 deg, heading -10.9 deg/m (the
    # terrain table of session 7). (With the default slow landing its speed limit is about half:
    # 0.36 m in these 20 s, 1.8 cm up; the 4 cm step below holds the wave with it)
    m = wave_ramp_10
    commanded = WAVE_RAMP_10.speed * WAVE_RAMP_10.walk_s
    assert m.completed and m.code == "completed"
    assert m.walked_m >= 0.9 * commanded and m.climbed_m > 0.04
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    assert abs(m.heading_drift_deg_per_m) < 1.5


# (each walks the terrain table's time, `benches/terrain_table.py` WALK_S: with the default slow
# landing the ripple's speed limit is about 3/4 of its 0.05 m/s and the wave's about half its
# 0.035: in 20 and 30 s their rear feet were not up yet, the body 3.4 and 2.8 cm up)
# (the wave with the hardware-like sensor since session 22: its right middle foot landed on the
# step's corner, kept off the left front foot's slanted band, 355 ms and 0.58 deg; a foothold
# now takes the band of the climb on its own side, `controller::edge_bands`: 65 ms, 0.12 deg)
@pytest.mark.parametrize("gait, speed, walk_s, sensor", [("ripple", 0.05, 30.0, "perfect"),
                                                         ("wave", 0.035, 55.0, "hardware-like")])
def test_with_loads_the_ripple_and_the_wave_climb_a_4cm_step_as_the_tripod_does(robot, tmp_path, gait, speed, walk_s, sensor):
    # the terrain table's 4 cm step up for these gaits; session 7's code got
    # the ripple 0.61 m on (then `unloaded`) and the wave through (0.29 m); session 10's
    # stopped the ripple `unloaded` at 0.62 m, 2.06 / 3.93 deg, its left rear foot pushed on up
    # the step's face at 22-42 N by its risen swing (`controller::faces`: it now goes back
    # from the face as it rises; 0.29 / 0.41 deg, completed); the wave's right middle foot,
    # its foothold at the face at the lower ground's height, was caught on the step's edge and
    # landed on it (0.58 deg): `controller::edges` now keeps a foothold off a face a foot met
    # and climbed and plans one beyond it on the top (0.36 / 0.12 deg)
    walk = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.04, gait=gait,
                    speed=speed, loads=True, walk_s=walk_s, sensor=sensor)
    m = run_ramp(robot, walk, tmp_path / f"step-4cm-{gait}", report=False)
    assert m.completed and m.code == "completed", m.code
    assert m.climbed_m == pytest.approx(0.04, abs=4e-3)
    # half its commanded distance at least (the wave's speed limit with the default slow
    # landing is about half its command: 0.4)
    assert m.walked_m > (0.4 if gait == "wave" else 0.5) * speed * walk.walk_s
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    # (session 21) the first front foot onto the step meets its face blind, and its risen swing
    # slid on up the face pressed on it, its friction pulling the body's front down off both
    # rear feet for 80-120 ms (`controller::faces`: now back from the face at once, its rise
    # waiting): no stance foot unloaded past 80 ms (the table's 50 and 60 ms; 125 and 135 before)
    assert m.longest_unloaded_s <= 0.08 + 1e-9, m.longest_unloaded_s
