"""The simulation as an instrument (issue 10, items 1-4): its numbers do not depend on the
physics step, a point foot is a point, the servo sweep holds the damping ratio, and the
floor-referenced reduction is the formula docs/experiment.md states."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hexapose import HexaposeError, Robot
from hexapose.experiment.metrics import AXES, compute_metrics, floor_referenced_reduction
from hexapose.experiment.simulation import default_scenario, point_foot_robot, simulate_correction
from hexapose.scenario import plan_for
from hexapose.experiment.sweep import apply_sweep_value, parse_sweep
from hexapose.robot_file import FootSpec, load_robot_file, parse_robot_toml
from hexapose.robots import packaged_robot_path
from hexapose.scenario import ScenarioFileError, parse_scenario_toml
from hexapose.sim import SimRobot, SimSettings
from hexapose.sim.mjcf import POINT_FOOT_RADIUS, foot_tip_site_names

HEADLINE = ("paper", "holonomic", "rolling")


def _headline(robot: Robot, scenario) -> dict[str, dict[str, float]]:
    """Per correction of the headline table, per axis: (paper's reduction, floor-referenced)."""
    _, _, trajectory = plan_for(robot, scenario)
    logs = {c: simulate_correction(robot, scenario, trajectory, c) for c in ("none",) + HEADLINE}
    reference = simulate_correction(point_foot_robot(robot), scenario, trajectory, "none")
    m = compute_metrics(robot, scenario, logs, reference)["corrections"]
    return {c: {a: (m[c]["reduction_vs_none"]["mean_abs_percent"][a],
                    m[c]["reduction_floor_referenced_percent"][a]) for a in AXES} for c in HEADLINE}


def test_halving_the_timestep_moves_every_headline_reduction_by_less_than_one_point():
    # the paper's start and goal in 1.5 s (a faster move than the paper's 4 s, so any lag
    # that scales with the step shows more, not less); every correction of the README's
    # table, both definitions
    s = default_scenario()
    short = dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=1.5, settle=0.3,
                                                              hold=0.1))
    robot = Robot.default()
    coarse = _headline(robot, short)
    fine = _headline(robot, dataclasses.replace(short, sim=dataclasses.replace(
        short.sim, timestep=short.sim.timestep / 2)))
    moved = {(c, a, d): abs(coarse[c][a][d] - fine[c][a][d])
             for c in HEADLINE for a in AXES for d in (0, 1)}
    worst = max(moved, key=moved.get)
    assert moved[worst] < 1.0, f"{worst} moved {moved[worst]:.2f} points: {moved}"


def _settled_contacts(spec):
    robot = Robot(spec)
    sim = SimRobot(spec)
    q = robot.solve(robot.stance_pose, correction="none")
    sim.reset(q, spec.stance.body_position, np.eye(3))
    sim.settle(0.5)
    tips = sim.data.site_xpos[[sim.model.site(n).id for n in foot_tip_site_names(spec)]]
    return sim.foot_contacts().p_WA, tips


def test_a_point_foot_touches_the_ground_at_its_tip_where_a_1_mm_sphere_does_not():
    # the stance tibias are 15 deg off vertical: a sphere of radius r touches r sin(15 deg)
    # to the side of the tip, so the old 1 mm "point" foot touched 0.26 mm away from it
    point = load_robot_file(packaged_robot_path("paper-hexapod-point"))
    p_WA, tips = _settled_contacts(point)
    np.testing.assert_allclose(p_WA[:, :2], tips[:, :2], rtol=0, atol=2 * POINT_FOOT_RADIUS)
    sphere = dataclasses.replace(point, foot=FootSpec(shape="sphere", radius=0.001))
    p_WA_1mm, tips_1mm = _settled_contacts(sphere)
    off = np.linalg.norm(p_WA_1mm[:, :2] - tips_1mm[:, :2], axis=1)
    np.testing.assert_allclose(off, 0.001 * math.sin(math.radians(15.0)), atol=5e-5)


def test_the_servo_kp_sweep_keeps_the_damping_ratio_of_the_robot_file():
    robot, scenario = Robot.default(), default_scenario()
    inertia = 0.02  # kg m^2, the joint inertia the default robot's damping is critical for
    ratios = []
    for kp in (50.0, 200.0, 1000.0, 5000.0):
        variant, _ = apply_sweep_value(robot, scenario, "servo_kp", kp)
        servo = variant.spec.servo
        assert servo.kp == kp
        ratios.append(servo.damping / (2.0 * math.sqrt(servo.kp * inertia)))
        # and the point's robot.toml says so, to repeat the run
        assert parse_robot_toml(variant.spec.text).servo == servo
    np.testing.assert_allclose(ratios, 1.0, rtol=1e-12)


def test_floor_referenced_reduction_of_synthetic_series_is_the_hand_computed_value():
    e_point = np.array([0.1, -0.1, 0.1, -0.1])
    e_none = e_point + np.array([0.3, 0.4, 0.3, 0.4])     # rms of the excess: sqrt(0.125)
    e_c = e_point + np.array([0.1, 0.0, -0.1, 0.0])       # rms of the excess: sqrt(0.005)
    # 1 - sqrt(0.005 / 0.125) = 1 - 0.2
    assert floor_referenced_reduction(e_c, e_none, e_point) == pytest.approx(80.0, abs=1e-12)
    # a correction exactly on the floor scores 100 % even where `none` is below the floor,
    # which the paper's mean |e| ratio calls -300 %
    floor = np.full(4, 0.004)
    below = np.full(4, 0.001)
    assert floor_referenced_reduction(floor, below, floor) == pytest.approx(100.0)
    assert 100 * (1 - np.mean(np.abs(floor)) / np.mean(np.abs(below))) == pytest.approx(-300.0)
    # `none` on the floor: nothing to reduce
    assert floor_referenced_reduction(e_c, e_point, e_point) is None


def test_point_foot_reference_is_the_robot_with_point_feet_and_none_for_a_point_robot():
    robot = Robot.default()
    ref = point_foot_robot(robot)
    assert ref.spec.foot == FootSpec(shape="point", radius=0.0)
    for f in dataclasses.fields(robot.spec):
        if f.name not in ("foot", "text"):
            assert getattr(ref.spec, f.name) is getattr(robot.spec, f.name), f.name
    assert point_foot_robot(ref) is None


def test_sim_settings_keys_parse_and_bad_values_name_the_key():
    base = default_scenario().text
    s = parse_scenario_toml(base.replace("timestep = 0.0005",
                                         'timestep = 0.0005\ncontact = "soft"\n'
                                         'servo_setpoint = "hold"\nnoslip_iterations = 7\n'
                                         'noslip_tolerance = 1e-5'))
    assert (s.sim.contact, s.sim.servo_setpoint, s.sim.noslip_iterations,
            s.sim.noslip_tolerance) == ("soft", "hold", 7, 1e-5)
    for line, key in (('contact = "rigid"', "sim.contact"), ("noslip_iterations = 0",
                      "sim.noslip_iterations"), ("noslip_iterations = 2.5", "sim.noslip_iterations"),
                      ('servo_setpoint = "zoh"', "sim.servo_setpoint"),
                      ("noslip_tolerance = -1.0", "sim.noslip_tolerance")):
        with pytest.raises(ScenarioFileError, match=key):
            parse_scenario_toml(base.replace("timestep = 0.0005", f"timestep = 0.0005\n{line}"))


def test_the_contact_model_reaches_mujoco():
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    assert SimRobot(spec).model.opt.noslip_iterations == SimSettings().noslip_iterations > 0
    assert SimRobot(spec, SimSettings(contact="soft")).model.opt.noslip_iterations == 0
    tuned = SimRobot(spec, SimSettings(noslip_iterations=7, noslip_tolerance=1e-5)).model.opt
    assert (tuned.noslip_iterations, tuned.noslip_tolerance) == (7, 1e-5)


def test_sim_sweep_keys_rewrite_the_scenario_and_refuse_what_it_refuses():
    robot, scenario = Robot.default(), default_scenario()
    key, values, _ = parse_sweep(("sim.timestep", ["0.00025"]))
    _, finer = apply_sweep_value(robot, scenario, key, values[0])
    assert finer.sim.timestep == 0.00025 and parse_scenario_toml(finer.text).sim == finer.sim
    _, soft = apply_sweep_value(robot, scenario, "contact", "soft")
    assert parse_scenario_toml(soft.text).sim.contact == "soft"
    with pytest.raises(HexaposeError, match="timestep"):
        apply_sweep_value(robot, scenario, "timestep", 0.0003)  # 3.33 steps per period
    with pytest.raises(HexaposeError, match="contact"):
        parse_sweep(("contact", ["rigid"]))
