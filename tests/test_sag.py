"""The servos' sag compensated (docs/controller.md, "Sag compensation"): off, the joints are
today's to the bit; on, a standing robot in the simulation settles nearer the commanded
height and attitude, by what the model predicts."""

from __future__ import annotations

import numpy as np
import pytest

from hexapose import Command, Controller, Robot
from hexapose.robot import sag_model_of
from hexapose.sim import SimRobot


def test_sag_off_returns_the_joints_to_the_bit():
    robot = Robot.default()
    plain, off = Controller(robot, rate=200.0), Controller(robot, rate=200.0, sag=False)
    walk = Command(velocity=(0.05, 0.0, 0.1))
    for _ in range(300):
        a, b = plain.step(walk), off.step(walk)
        assert a.tobytes() == b.tobytes()
        assert a.tobytes() == off.state.joints.tobytes() == off.state.joint_commands.tobytes()


def test_sag_on_keeps_the_kinematic_joints_and_lowers_the_stance_femurs():
    robot = Robot.default()
    off, on = Controller(robot, rate=200.0), Controller(robot, rate=200.0, sag=True)
    walk = Command(velocity=(0.05, 0.0, 0.1))
    for _ in range(300):
        a, b = off.step(walk), on.step(walk)
        assert on.state.joints.tobytes() == a.tobytes()
        d = b - on.state.joints
        stance = on.state.in_stance
        assert np.all(d[stance, 1] < 0.0), d


def test_sag_flag_must_be_a_bool():
    with pytest.raises(Exception):
        Controller(Robot.default(), sag="yes")


def test_sag_model_is_the_robot_files_masses_and_servo_kp():
    spec = Robot.default().spec
    body, links, stiffness, gravity = sag_model_of(Robot.default())
    assert body == spec.masses.body and links == (spec.masses.coxa, spec.masses.femur, spec.masses.tibia, spec.masses.foot)
    assert stiffness == (spec.servo.kp,) * 3 and gravity == 9.81


def _settled(robot: Robot, sag: bool, seconds: float = 1.0):
    controller = Controller(robot, correction="rolling", sag=sag)
    state = controller.state
    sim = SimRobot(robot.spec)
    sim.reset(state.joints, state.pose.position, state.pose.rotation)
    sim.command(state.joint_commands)
    sim.settle(seconds)
    return controller, sim


def test_a_standing_robot_settles_nearer_the_commanded_height_with_sag_compensation():
    robot = Robot.default()
    controller, plain = _settled(robot, sag=False)
    _, compensated = _settled(robot, sag=True)
    state = controller.state
    height = state.pose.position[2]
    # the sag the model predicts: the feet rise in the body by the deflection q_ik - (q_ik - dq)
    dq = Controller(robot, correction="rolling", sag=True).state.joint_commands - state.joints
    rise = (robot.forward(state.pose, state.joints - dq).tips[:, 2] - robot.forward(state.pose, state.joints).tips[:, 2]).mean()
    error_plain = height - plain.body_position()[2]
    error_on = height - compensated.body_position()[2]
    print(f"predicted sag {rise * 1e3:.3f} mm; height error off {error_plain * 1e3:.3f} mm, on {error_on * 1e3:.3f} mm")
    assert rise > 0.0
    # the simulated body sinks by the predicted sag (measured: 0.148 mm of 0.148 predicted),
    # and with the feed-forward by a tenth of it (0.012 mm)
    assert 0.8 * rise < error_plain < 1.25 * rise
    assert abs(error_on) < 0.25 * abs(error_plain)


def test_the_offline_feed_forward_is_the_controllers_at_the_stance():
    robot = Robot.default()
    controller = Controller(robot, correction="rolling", sag=True)
    state = controller.state
    online = state.joint_commands - state.joints
    offline = robot.sag_deflections(state.pose.position[None], state.pose.rotation[None], state.joints[None],
                                    np.ones((1, robot.n_legs), dtype=bool))[0]
    np.testing.assert_allclose(offline, online, atol=1e-12)
    assert np.abs(online).max() > 1e-4


def test_the_offline_feed_forward_refuses_arrays_of_the_wrong_shape():
    robot = Robot.default()
    with pytest.raises(ValueError):
        robot.sag_deflections(np.zeros((2, 3)), np.tile(np.eye(3), (2, 1, 1)), np.zeros((2, 5, 3)), np.ones((2, 6), dtype=bool))


def test_sag_compensation_is_refused_with_a_sweep():
    from hexapose.errors import HexaposeError
    from hexapose.experiment import run

    with pytest.raises(HexaposeError, match="single run"):
        run(sweep=("foot_radius", ["0", "0.01"]), sag=True, progress=False, out=None)


def test_the_walk_feed_forward_lowers_the_stance_femurs_and_raises_the_swinging_ones():
    from hexapose import plan_walk

    robot = Robot.default()
    plan = plan_walk(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), distance=0.1)
    q = robot.solve_walk(plan, "rolling")
    dq = robot.sag_deflections(plan.positions, plan.rotations, q, plan.stance)
    stance = np.asarray(plan.stance, dtype=bool)
    # a stance femur is pushed up by the ground; a swinging one hangs by its own links' weight
    assert np.all(dq[..., 1][stance] < 0.0)
    assert np.all(dq[..., 1][~stance] > 0.0)


def test_a_drive_with_sag_sends_the_compensated_joints_and_says_so(tmp_path):
    import json

    from hexapose.cli import main

    script = tmp_path / "stand.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.0, 0.0, 0.0]\n")
    runs = {}
    for sag in (False, True):
        out = tmp_path / f"sag{int(sag)}"
        args = ["drive", "--sim-time", "--no-level", "--commands", str(script), "--duration", "0.2", "--out", str(out)]
        assert main(args + (["--sag"] if sag else [])) == 0
        assert json.loads((out / "metrics.json").read_text())["drive"]["sag_compensation"] is sag
        runs[sag] = np.loadtxt(out / "joints.csv", delimiter=",", skiprows=1)[:, 2:]
    # standing: the targets sent differ by the controller's feed-forward, every femur lower
    robot = Robot.default()
    controller = Controller(robot, sag=True)
    expected = (controller.state.joint_commands - controller.state.joints).reshape(-1)
    np.testing.assert_allclose(runs[True][-1] - runs[False][-1], expected, atol=1e-9)
    assert np.all(expected[1::3] < 0.0)


def _walk_drift(correction: str, sag: bool, robot_name: str = "paper-hexapod", tilted: bool = True,
                gait: str = "tripod") -> float:
    """deg/m: the heading drift of one of docs/walking.md's walks as benches/walk_table.py
    makes it: the tilted walk (the paper's posture change while walking a tripod 0.6 m at 0.05
    m/s, 15 mm step), or `gait` straight at 0.05 m/s."""
    from hexapose.options import load_scenario as _load_scenario
    from hexapose.sim import ImuSettings, SimSettings
    from hexapose.cli.walk import posture_from_scenario
    from hexapose.walking.metrics import compute_walk_metrics
    from hexapose.walking.runner import DEFAULT_HOLD_S, DEFAULT_SETTLE_S, make_plan, simulate_walk

    robot = Robot.packaged(robot_name)
    kwargs = dict(gait=gait, distance=0.6, velocity=(0.05, 0.0, 0.0), check=[correction])
    if tilted:
        kwargs.update(step_height=0.015, posture=posture_from_scenario(robot, _load_scenario("paper")[0]))
    plan, _ = make_plan(robot, **kwargs)
    log = simulate_walk(robot, plan, correction, sag=sag)
    m = compute_walk_metrics(robot, plan, {correction: log}, SimSettings(), ImuSettings(), DEFAULT_SETTLE_S, DEFAULT_HOLD_S)
    return m["corrections"][correction]["heading_drift_deg_per_m"]


def test_on_the_tilted_walk_the_compensated_rolling_drifts_less_than_none_and_the_point_feet():
    # measured (docs/walking.md, "With the sag compensated"): rolling -0.033 deg/m, none
    # -0.403, the compensated point feet -0.089 (uncompensated: rolling +0.533, points +0.440)
    rolling, none = _walk_drift("rolling", True), _walk_drift("none", True)
    points = _walk_drift("none", True, "paper-hexapod-point")
    print(f"tilted walk with sag compensation: rolling {rolling:+.4f}, none {none:+.4f}, point feet {points:+.4f} deg/m")
    assert abs(rolling) < 0.06
    assert abs(rolling) < abs(none)
    assert abs(rolling) <= abs(points)


def test_straight_on_the_ripple_the_compensated_rolling_drifts_as_the_point_feet_and_none_less():
    # docs/walking.md's sag table, ripple 0.05 m/s straight: rolling -0.0059, the point feet
    # -0.0058, none -0.0002 deg/m: rolling reproduces the point feet (what is left is the
    # servos' compliance, no round-foot error) and none's round-foot error cancels part of it
    rolling, none = _walk_drift("rolling", True, tilted=False, gait="ripple"), _walk_drift("none", True, tilted=False, gait="ripple")
    points = _walk_drift("none", True, "paper-hexapod-point", tilted=False, gait="ripple")
    print(f"ripple straight with sag compensation: rolling {rolling:+.5f}, none {none:+.5f}, point feet {points:+.5f} deg/m")
    assert abs(rolling - points) < 0.0005
    assert abs(none) < abs(rolling) < 0.01


def test_on_the_papers_move_the_compensated_rolling_keeps_the_attitude_ten_times_closer():
    # measured (docs/controller.md, "Sag compensation"): RMS roll 0.0035 -> 0.0002 deg, pitch
    # 0.0034 -> 0.0002, position 0.149 -> 0.029 mm
    from hexapose.experiment.metrics import compute_metrics
    from hexapose.experiment.simulation import default_scenario, simulate_correction
    from hexapose.scenario import plan_for

    robot, scenario = Robot.default(), default_scenario()
    trajectory = plan_for(robot, scenario)[2]
    rms = {}
    for sag in (False, True):
        logs = {c: simulate_correction(robot, scenario, trajectory, c, sag=sag) for c in ("none", "rolling")}
        block = compute_metrics(robot, scenario, logs)["corrections"]["rolling"]
        rms[sag] = [block["attitude"]["motion"][a]["rms_deg"] for a in ("roll", "pitch")] + \
            [block["position"]["motion"]["rms_m"]]
    print(f"paper's move, rolling: RMS roll, pitch deg, position m: off {rms[False]}, on {rms[True]}")
    assert rms[True][0] < 0.2 * rms[False][0] and rms[True][1] < 0.2 * rms[False][1]
    assert rms[True][2] < 0.5 * rms[False][2]


def _short_tripod_walk(sag: bool):
    from hexapose.walking.runner import make_plan, simulate_walk

    robot = Robot.default()
    plan, _ = make_plan(robot, gait="tripod", distance=0.15, velocity=(0.05, 0.0, 0.0), check=["rolling"])
    return robot, plan, simulate_walk(robot, plan, "rolling", sag=sag)


def test_a_compensated_walk_lands_without_the_deflections_kick():
    # the servos' velocity reference is the kinematics': the deflection, which steps at each
    # touchdown, is held by kp; its rate given as a velocity (as before) kicked the landing
    # feet through the damping (docs/controller.md "Sag compensation": 37 N on average at a
    # tripod's touchdown sample against 9.3 N of stance load; 7.6 N now)
    from hexapose import walk as walkmod
    from hexapose.sim.playback import feedforward_velocity
    from hexapose.walking.runner import simulate_walk

    robot, plan, log = _short_tripod_walk(True)
    n = len(plan.times)
    q_ik = walkmod.solve_walk(robot, plan, "rolling")
    np.testing.assert_array_equal(log.qd_cmd[:n], feedforward_velocity(q_ik, np.asarray(plan.times)))
    assert np.abs(log.q_cmd[:n] - q_ik).max() > 1e-3  # the targets do carry the deflection
    # the same targets with their own rate as the velocity: the kick
    kicked = simulate_walk(robot, plan, "rolling", q=log.q_cmd[:n], sag=False)
    peaks = [float(r.normal_force[r.contact_index < n].max()) for r in (log, kicked)]
    body, links, _, gravity = sag_model_of(robot)
    stance_load = (body + robot.n_legs * sum(links)) * gravity / 3
    print(f"peak foot load walking, sag compensated: {peaks[0]:.2f} N, with the deflection's rate as "
          f"velocity {peaks[1]:.2f} N ({stance_load:.2f} N a tripod foot)")
    assert peaks[1] > 3.0 * stance_load
    assert peaks[0] < 0.5 * peaks[1] and peaks[0] < 2.0 * stance_load
