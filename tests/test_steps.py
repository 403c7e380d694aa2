"""Steps and ramps with the feet's contact signal, closed through the simulated robot in
simulated time (`drive/ramp.py`; issue 17 items 1 and 2): the figures the slow landing
(`swing_point_landing`, docs/controller.md "Touchdown sensing") reaches, each held with a
margin against what the controller did before it (in the comments)."""

from __future__ import annotations

import pytest

from hexapose import Robot
from hexapose.drive.ramp import HANDOVER_S, LEVEL_TOL_DEG, RampWalk, run_ramp

STEP_2CM = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.02)
# the robot starts on a 4 cm step, its edge 35 cm behind it, and walks backwards off it
STEP_DOWN_4CM = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.04,
                         ledge_start=-0.35, speed=-0.05)
RIPPLE_RAMP = RampWalk(correction="rolling", level=True, slope_deg=10.0, gait="ripple")


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


@pytest.fixture(scope="module")
def step_2cm(robot, tmp_path_factory):
    return run_ramp(robot, STEP_2CM, tmp_path_factory.mktemp("step") / "step-2cm", report=False)


@pytest.fixture(scope="module")
def ripple_ramp(robot, tmp_path_factory):
    return run_ramp(robot, RIPPLE_RAMP, tmp_path_factory.mktemp("ramp") / "ripple", report=False)


def test_the_ripple_onto_a_10_deg_ramp_drifts_in_heading_no_more_than_the_tripod(ripple_ramp):
    # the tripod on the same ramp: +0.1 deg/m (docs/controller.md's terrain table; -0.00 with
    # the heading held); issue 17 asks no worse than the tripod's, the table's criterion with
    # 0.05 deg/m of slack. The ripple's pressed feet turned it +4.5 deg/m before the heading
    # was held on the measured attitude (docs/controller.md, "The heading held"); +0.01 now
    assert abs(ripple_ramp.heading_drift_deg_per_m) < 0.15


def test_the_tripod_climbs_a_2cm_step_level_to_the_end_of_the_walk(step_2cm):
    m = step_2cm
    assert m.completed and m.code == "completed" and m.clamps == {}
    assert m.climbed_m == pytest.approx(0.02, abs=2e-3) and m.walked_m > 0.7
    # once every foot is on the step, the body is level (0.19 deg reached)
    assert m.max_tilt_all_on_ramp_deg is not None and m.max_tilt_all_on_ramp_deg < LEVEL_TOL_DEG


def test_on_a_2cm_step_slow_landings_unload_the_stance_feet_less_often_and_for_less_long(step_2cm):
    # before the slow landing: 59 stance stretches below 1 N longer than the hand-over, the
    # longest 265 ms; with it 46 and 215 ms (the target, none longer than 25 ms, is not met:
    # docs/controller.md)
    m = step_2cm
    assert m.unloaded_stretches < 53
    assert m.longest_unloaded_s < 0.245
    assert m.fewest_loaded_feet >= 1


def test_the_ripple_walks_onto_a_10_deg_ramp_levelled_with_its_stance_feet_unloaded_less_long(ripple_ramp):
    m = ripple_ramp
    assert m.completed and m.clamps == {}
    assert m.climbed_m > 0.08
    # levelled within 0.5 deg from 2 s after its first foot on the ramp (0.37, 0.35 deg
    # reached; 0.51, 0.51 before)
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    # the longest stance foot below 1 N: 390 ms before, 225 ms with the slow landing
    assert HANDOVER_S < m.longest_unloaded_s < 0.3


def test_the_tripod_walks_down_a_4cm_step_with_the_default_swing_levelled_within_half_a_degree(robot, tmp_path):
    # the search for the lower ground goes 1.6 step heights deep: at one step height (3 cm)
    # each foot was taken as down 1 cm above it and the walk was stopped `unloaded` at 0.41 m
    m = run_ramp(robot, STEP_DOWN_4CM, tmp_path / "down-4cm", report=False)
    assert m.completed and m.code == "completed" and m.clamps == {}
    assert m.climbed_m == pytest.approx(-0.04, abs=3e-3) and m.walked_m > 0.6
    assert max(abs(a) for a in m.tilt_end_deg) < LEVEL_TOL_DEG
    # levelled within 0.5 deg on the way down (issue 17), from 2 s after its first foot is
    # below: 0.18 / 0.19 deg. Before a line down the step's edge stopped being carried on as
    # the ground's slope (`walked_grade`), each foot's next foothold after it stepped down was
    # planned up to 1 cm under the lower ground, met it hard, and tilted the body 0.60 / 0.35
    # deg (0.67 / 0.55 with the loads) as its tripod took the load
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    # its longest unloaded stance 155 ms (205 ms before)
    assert m.longest_unloaded_s < 0.25 and m.fewest_loaded_feet >= 2


def test_the_ripple_walks_down_a_2cm_step_levelled_no_foot_landing_on_its_edge(robot, tmp_path):
    # the terrain table's row (the feet's loads, the default slow landing, perfect sensor): its
    # lines down the step fell 1.6-1.9 cm over its 6.4 cm stride, under the 0.3 grade that made
    # an edge band then, and its middle and front feet landed on the edge's corner and slid off
    # it: 0.67 / 0.62 deg. With `EDGE_GRADE` 0.2 the band is made, and a swing's foothold that
    # follows the prediction stays on the band's side it was planned on (`off_edge_beside`: the
    # front foot's crossed the band's middle in the air and landed on the corner): 0.26 / 0.28
    m = _ripple_down_a_step(robot, tmp_path, 0.02)
    assert m.walked_m > 0.9
    assert m.max_roll_after_2s_deg < 0.4 and m.max_pitch_after_2s_deg < 0.4


def test_the_ripple_walks_down_a_4cm_step_levelled_its_feet_kept_off_the_edge_they_stepped_off(robot, tmp_path):
    # the terrain table's row (the feet's loads, perfect sensor): its front left foot landed on
    # the step's very edge, slid off it at 16.75 s and carried nothing for 1.1 s, the body
    # pitched 1.19 deg (0.76 roll); with each swing's foothold kept off the band the feet that
    # stepped off before put the edge in (`controller::edges`): 0.16 / 0.13 deg, 60 ms
    m = _ripple_down_a_step(robot, tmp_path, 0.04)
    assert m.walked_m > 0.6
    assert m.max_roll_after_2s_deg < LEVEL_TOL_DEG and m.max_pitch_after_2s_deg < LEVEL_TOL_DEG
    assert m.longest_unloaded_s < 0.25


def _ripple_down_a_step(robot, tmp_path, height: float):
    """The terrain table's row for the ripple walking backwards down a step `height` m high (the
    feet's loads, perfect sensor), completed and all the way down. (30 s, the table's walk for
    the ripple since the slow landing is the default: its speed limit about 3/4 of its command;
    in 20 s its front feet were still on the 4 cm step.)"""
    walk = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=height,
                    ledge_start=-0.35, speed=-0.05, gait="ripple", loads=True, walk_s=30.0)
    m = run_ramp(robot, walk, tmp_path / f"ripple-down-{height * 100:g}cm", report=False)
    assert m.completed and m.code == "completed"
    assert m.climbed_m == pytest.approx(-height, abs=3e-3)
    return m
