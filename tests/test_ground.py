"""Ground that is not flat (issue 11, item 6): the ramp and the step in the generated MJCF are
where `GroundSettings` says (MuJoCo's own ray casts), the robot stands on a 10 deg slope on six
loaded feet without sliding, and a scenario's [ground] table is read and checked."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from hexapose.robot_file import load_robot_file
from hexapose.robots import packaged_robot_path
from hexapose.scenario import ScenarioFileError, parse_scenario_toml
from hexapose.scenarios import packaged_scenario_path
from hexapose.sim import GroundSettings, SimRobot, SimSettings
from hexapose.sim.ground import GROUND_RAMP_GEOM, GROUND_STEP_GEOM, GROUND_STONE_GEOM

from test_sim_robot import paper_stance_q

GRAVITY = 9.81


def _spec():
    return load_robot_file(packaged_robot_path("paper-hexapod"))


def _ray_height(model: mujoco.MjModel, data: mujoco.MjData, x: float, y: float) -> tuple[float, str]:
    """The ground's height at (x, y) by a ray cast straight down from 10 m, and the geom hit."""
    geomid = np.array([-1], dtype=np.int32)
    # group 0 only (the ground's and the feet's geoms; the visual capsules are group 1)
    groups = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)
    start = np.array([x, y, 10.0])
    distance = mujoco.mj_ray(model, data, start, np.array([0.0, 0.0, -1.0]), groups, 1, -1, geomid)
    return 10.0 - distance, model.geom(int(geomid[0])).name


def test_the_generated_ramp_and_step_are_where_the_ground_settings_say():
    ground = GroundSettings(slope=math.radians(10.0), ramp_start=0.5, step_height=0.05, step_start=-1.0)
    robot = SimRobot(_spec(), SimSettings(ground=ground))
    model, data = robot.model, robot.data
    mujoco.mj_forward(model, data)  # the geoms' poses
    # cast beside the robot (y = 2 m), so that the ray meets only the ground
    for x in (-3.0, -1.5, -1.0 + 1e-6, -0.2, 0.5, 0.6, 0.9, 1.5, 3.0):
        z, geom = _ray_height(model, data, x, 2.0)
        assert z == pytest.approx(ground.height_at(x, 2.0), abs=1e-9), (x, geom)
        expected = GROUND_RAMP_GEOM if ground.height_at(x) > ground.step_height else (
            GROUND_STEP_GEOM if x >= ground.step_start else "ground")
        assert geom == expected, (x, geom)
    # the ramp plane's normal (its z axis) is the one GroundSettings gives
    ramp = model.geom(GROUND_RAMP_GEOM).id
    np.testing.assert_allclose(data.geom_xmat[ramp].reshape(3, 3)[:, 2], ground.ramp_normal(), atol=1e-12)
    # and flat ground adds no geom (on terrain: the ramp, the step and the limbs' collision
    # geoms against them, one per leg link and the body, sim/mjcf.py)
    flat = SimRobot(_spec())
    assert flat.model.ngeom == robot.model.ngeom - 2 - (1 + 3 * flat.n_legs)
    assert flat.ground_geom_ids == {flat.ground_geom_id}


def test_the_robot_stands_on_a_10_deg_slope_on_six_loaded_feet_without_sliding():
    slope = math.radians(10.0)
    # the whole robot on the ramp: it starts 20 m behind
    ground = GroundSettings(slope=slope, ramp_start=-20.0)
    spec = _spec()
    robot = SimRobot(spec, SimSettings(ground=ground))
    # the stance, rigidly turned onto the ramp (nose up: about y by -slope)
    c, s = math.cos(slope), math.sin(slope)
    R_WG = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    on_ramp = np.array([0.0, 0.0, ground.height_at(0.0)])
    p_WB = on_ramp + R_WG @ np.asarray(spec.stance.body_position)
    robot.reset(paper_stance_q(), p_WB, R_WG)
    report = robot.settle(1.5)
    assert report.still_after is not None and report.still_after < 1.0, report
    contacts = robot.foot_contacts()
    assert contacts.in_contact.all()
    weight = robot.total_mass * GRAVITY
    # the ramp carries the weight's normal part, friction the part along the slope
    assert np.all(contacts.normal_force > 1.0), contacts.normal_force
    assert contacts.normal_force.sum() == pytest.approx(weight * c, rel=0.02)
    along = contacts.tangential_force_W.sum(axis=0)
    np.testing.assert_allclose(along, weight * s * np.array([c, 0.0, s]), atol=0.02 * weight)
    # friction holds it (tan 10 deg = 0.18 against 1): it has not slid, and stays at the slope
    np.testing.assert_allclose(robot.body_position(), p_WB, atol=3e-3)
    nose_up = math.asin(robot.body_rotation()[2, 0])  # the body's x axis above horizontal
    assert nose_up == pytest.approx(slope, abs=math.radians(0.3))
    # every contact is on the ramp
    for p in contacts.p_WA:
        assert (p - on_ramp) @ ground.ramp_normal() == pytest.approx(0.0, abs=1e-3)
    assert robot.warnings() == {}


def test_a_scenario_ground_table_sets_the_simulated_ground():
    text = packaged_scenario_path("paper").read_text()
    scenario = parse_scenario_toml(text + "\n[ground]\nslope_deg = 10.0\nramp_start = 0.6\n")
    assert scenario.sim.ground == GroundSettings(slope=math.radians(10.0), ramp_start=0.6)
    assert parse_scenario_toml(text).sim.ground.is_flat
    for table, key in (("slope_deg = 40.0", "ground.slope_deg"), ("slope_deg = -1.0", "ground.slope_deg"),
                       ("step_height = 0.5", "ground.step_height"), ("hill = 1", "ground")):
        with pytest.raises(ScenarioFileError, match=key.replace(".", r"\.")):
            parse_scenario_toml(text + f"\n[ground]\n{table}\n")
    # the ground is not a [sim] key
    with pytest.raises(ScenarioFileError, match="sim"):
        parse_scenario_toml(text + "\n[sim]\nground = 1\n")


def test_ground_settings_refuse_what_they_cannot_build():
    with pytest.raises(ValueError, match="slope"):
        GroundSettings(slope=-0.1)
    with pytest.raises(ValueError, match="step_height"):
        GroundSettings(step_height=0.3)
    with pytest.raises(ValueError, match="ramp_start"):
        GroundSettings(ramp_start=float("nan"))
    with pytest.raises(ValueError, match="ground"):
        SimSettings(ground="flat")  # type: ignore[arg-type]
    ramp = GroundSettings(slope=math.radians(10.0), ramp_start=1.0)
    assert dataclasses.replace(ramp, slope=0.0).is_flat
    assert ramp.height_at(0.0) == 0.0 and ramp.height_at(2.0) == pytest.approx(math.tan(math.radians(10.0)))
    np.testing.assert_allclose(ramp.normal_at(0.0), [0.0, 0.0, 1.0])
    np.testing.assert_allclose(ramp.normal_at(2.0), ramp.ramp_normal())


def test_the_generated_stones_are_where_the_ground_settings_say_and_the_seed_draws_them():
    ground = GroundSettings(stones_height=0.03, stones_start=0.4, stones_length=0.5, stone_size=0.1, stones_seed=7)
    heights = ground.stone_heights()
    assert heights.shape == (5, 7)  # 0.5 m along x, 0.7 m across, of 0.1 m stones
    assert heights.min() >= 0.0 and heights.max() <= 0.03 and heights.std() > 0.005
    # the seed draws them: the same seed the same path, another another
    np.testing.assert_array_equal(heights, dataclasses.replace(ground).stone_heights())
    assert not np.array_equal(heights, dataclasses.replace(ground, stones_seed=8).stone_heights())
    robot = SimRobot(_spec(), SimSettings(ground=ground))
    model, data = robot.model, robot.data
    mujoco.mj_forward(model, data)
    # MuJoCo's ray casts at the centre of every stone and off the path (y = 2 m and x < 0.4)
    # meet the heights height_at gives, on the geom of that stone
    for (i, j), h in np.ndenumerate(heights):
        x, y = 0.4 + (i + 0.5) * 0.1, -0.35 + (j + 0.5) * 0.1
        z, geom = _ray_height(model, data, x, y)
        assert z == pytest.approx(h, abs=1e-9) and z == pytest.approx(ground.height_at(x, y), abs=1e-12)
        assert geom == f"{GROUND_STONE_GEOM}_{i}_{j}"
        np.testing.assert_allclose(ground.normal_at(x, y), [0.0, 0.0, 1.0])
    for x, y in ((0.3, 0.0), (0.6, 2.0), (1.0, 0.0)):
        assert _ray_height(model, data, x, y) == (pytest.approx(0.0, abs=1e-9), "ground")
        assert ground.height_at(x, y) == 0.0
    assert not ground.is_flat and GroundSettings(stones_start=0.4).is_flat
    # the limbs collide with the stones as with a step (their geoms are terrain)
    assert len(robot.terrain_geom_ids) == heights.size


@pytest.mark.parametrize("changes, words", [
    ({"stones_height": 0.2}, "stones_height must be in"),
    ({"stones_height": -0.01}, "stones_height must be in"),
    ({"stone_size": 0.005}, "stone_size must be in"),
    ({"stones_length": 0.0}, "stones_length must be > 0"),
    ({"stones_seed": -1}, "stones_seed must be an integer"),
    ({"stones_seed": 1.5}, "stones_seed must be an integer"),
    ({"stones_start": math.inf}, "stones_start must be a finite number"),
    ({"stones_length": 100.0, "stone_size": 0.02}, "more than 4000"),
    ({"stones_length": 1e308}, "more than 4000"),
])
def test_stones_the_simulation_cannot_build_are_refused_naming_the_setting(changes, words):
    with pytest.raises(ValueError, match=words):
        GroundSettings(**{"stones_height": 0.02, **changes})


def test_the_page_is_sent_the_stones_the_simulation_drew():
    # the hello's ground (serve): the settings, and the heights the seed drew (the page draws
    # them; it cannot draw numpy's numbers again), as JSON
    import json

    from hexapose.serve.server import ground_message

    ground = GroundSettings(stones_height=0.03, stones_start=0.4, stones_seed=3)
    sent = json.loads(json.dumps(ground_message(ground)))
    np.testing.assert_array_equal(np.array(sent["stone_heights"]), ground.stone_heights())
    assert sent["stone_size"] == 0.1 and sent["stones_start"] == 0.4 and sent["stones_half_width"] == 0.35
    assert ground_message(None) is None
    assert ground_message(GroundSettings(slope=0.1))["stone_heights"] == []
