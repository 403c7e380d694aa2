"""The simulated body's `servos` load source (`runtime.bodies.SimBody.foot_loads`): the estimate a
real robot makes of its feet's loads from its servos' Present Load, given to the controller in
simulated time instead of the contact forces (docs/hardware.md, "The feet's loads"). It matches
the contacts standing; in a swing it reads the servos' rotors accelerating the leg, which is
what the static model leaves out."""

from __future__ import annotations


import numpy as np
import pytest

from hexapose import Controller, Robot
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.errors import HexaposeError
from hexapose.runtime.bodies import SimBody
from hexapose.drive.job import DriveSettings, drive

from bench_scripts import load_bench


class _Events:
    def write(self, event):
        pass


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


def test_a_load_source_other_than_the_contacts_or_the_servos_is_refused(robot):
    with pytest.raises(HexaposeError, match="load_source must be one of contacts, servos"):
        SimBody(robot, load_source="strain gauges")


def test_the_servo_estimate_of_a_standing_robot_is_its_contact_forces(robot, tmp_path):
    body = SimBody(robot, load_source="servos")
    q0 = robot.solve(robot.stance_pose)
    body.start(q0, _Events(), 0.0)
    body.send(q0, 0)
    body.advance(1.0)
    truth, servos = body.feet()[0], body.foot_loads()
    m = robot.spec.masses
    weight = (m.body + robot.n_legs * (m.coxa + m.femur + m.tibia + m.foot)) * 9.80665
    assert truth.sum() == pytest.approx(weight, rel=0.02)
    # each foot within 0.3 N (Present Load's 0.1 % of 5 N m is 5 mN m, a few mN at the foot)
    np.testing.assert_allclose(servos, truth, atol=0.3)


def _walk_readings(robot, tmp_path):
    """A 3 s flat tripod walk in simulated time fed the contact forces, with at every tick each
    air foot's servo estimate, the same with the rotors' inertia taken off (the joints'
    accelerations MuJoCo computed, times `[servo] armature`), and the truth."""
    body = SimBody(robot, load_source="servos")
    rows = []
    advance = body.advance

    def advance_and_read(now):
        advance(now)
        sim = body.sim
        qdd = sim.data.qacc[sim._qvel_joints].reshape(sim.joint_angles().shape)
        tau = sim.joint_torques() - robot.spec.servo.armature * qdd
        rotor_off = robot.foot_forces(sim.body_rotation(), sim.joint_angles(), tau)[:, 2]
        rows.append((body.feet()[0], body.foot_loads(), rotor_off))

    body.advance = advance_and_read
    script = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), *(None,) * 6),
                            ScriptEntry(0.3, (0.05, 0.0, 0.0), *(None,) * 6)], source="test")
    controller = Controller(robot, correction="rolling", rate=100.0, level=True)
    drive(controller, body, script, DriveSettings(duration=3.0, sim_time=True, contacts=True, report=False),
          tmp_path)
    truth, servos, rotor_off = (np.array(x) for x in zip(*rows))
    return truth, servos, rotor_off


def test_a_swinging_legs_servo_reading_is_its_rotors_inertia_not_a_load(robot, tmp_path):
    truth, servos, rotor_off = _walk_readings(robot, tmp_path)
    air = truth <= 0.0
    assert air.sum() > 300  # every foot swung
    # read as a load, a swing is several N either way (the controller would take the ground
    # met, or a pull) ...
    assert servos[air].max() > 5.0 and servos[air].min() < -5.0
    # ... and it is the rotors: with I_a qdd taken off the torques the air reads 0 within 1.5 N,
    # and a loaded foot its contact force within 0.1 N (99 % of its ticks; the rest are
    # landings' impacts, up to 4 N, the foot's own mass stopped by the ground)
    assert np.abs(rotor_off[air]).max() < 1.5
    loaded = truth > 1.0
    assert np.percentile(np.abs(rotor_off[loaded] - truth[loaded]), 99) < 0.1


def _flat_walk(tmp_path, name, **kw):
    """A 6 s tripod walk of the terrain table's settings on flat ground: its metrics and the
    readings the controller refused."""
    import dataclasses
    import json

    from hexapose.drive.ramp import run_ramp

    tt = load_bench("terrain_table")
    walk = tt.walk_of({"ground": "ramp-10", "direction": "up", "gait": "tripod", "sensor": "perfect",
                       "friction": 1.0, "loads": True, "walk_s": 6.0, "stand_s": 1.0, **kw})
    out = tmp_path / name
    m = run_ramp(Robot.default(), dataclasses.replace(walk, slope_deg=0.0), out, report=False)
    refused = json.loads((out / "run.json").read_text()).get("loads_refused") or {}
    return m, refused.get("count", 0)


def test_goals_that_glide_and_a_3_n_contact_load_make_the_servo_estimate_walk_as_the_contacts_do(tmp_path):
    truth, _ = _flat_walk(tmp_path, "contacts")
    # the estimate as it comes (goals that jump, the 1 N of the contacts): the swings' rotors
    # read as pulls, refused by the thousand, and as faces met
    raw, raw_refused = _flat_walk(tmp_path, "raw", load_source="servos")
    fixed, fixed_refused = _flat_walk(tmp_path, "fixed", load_source="servos", goal_profile="linear",
                                      contact_load=3.0)
    assert truth.code == raw.code == fixed.code == "completed"
    assert raw_refused > 1000 and fixed_refused < raw_refused / 10
    assert fixed.walked_m == pytest.approx(truth.walked_m, rel=0.05)
    assert fixed.fewest_loaded_feet >= 2 and fixed.longest_unloaded_s <= 0.05


def test_the_terrain_tables_load_source_needs_the_loads():
    tt = load_bench("terrain_table")
    with pytest.raises(SystemExit):
        tt.main(["--flags", "--load-source", "servos", "--no-doc"])
    assert tt.walk_of({"ground": "ramp-10", "direction": "up", "gait": "tripod", "sensor": "perfect",
                       "friction": 1.0, "load_source": "servos"}).load_source == "servos"


FORWARD = """
[[command]]
t = 0.0
velocity = [0.05, 0.0, 0.0]
"""


def test_drive_takes_the_servo_estimate_with_the_loads_and_its_run_says_so(tmp_path, capsys):
    from hexapose.cli import main

    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "2", "--loads",
                 "--load-source", "servos", "--out", str(out)]) == 0
    import json

    run = json.loads((out / "run.json").read_text())
    assert run["body_summary"]["load_source"] == "servos"
    assert run["loads_refused"]["count"] > 0  # the swings' pulls
    # feet.csv has the loads the controller was given beside the contact forces: near them on
    # a loaded foot (a median within 0.5 N: a tick older, read before the step the contacts are
    # logged after), not in the air (a swing's rotors)
    import csv

    rows = list(csv.DictReader((out / "feet.csv").open()))
    loaded = [abs(float(r["1.given_N"]) - float(r["1.load_N"])) for r in rows
              if r["1.given_N"] and float(r["1.load_N"]) > 3.0]
    air = [abs(float(r["1.given_N"])) for r in rows if r["1.given_N"] and float(r["1.load_N"]) == 0.0]
    assert loaded and np.median(loaded) < 0.5
    assert air and max(air) > 3.0
    # the flags are made from the contact forces: a load source without --loads is refused
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1",
                 "--load-source", "servos", "--out", str(tmp_path / "no")]) == 2
    assert "--load-source" in capsys.readouterr().err


def _robot_with(goal_profile):
    import dataclasses

    base = Robot.default()
    return Robot(dataclasses.replace(base.spec, servo=dataclasses.replace(base.spec.servo, goal_profile=goal_profile)))


def test_a_linear_goal_profile_moves_the_setpoint_to_each_goal_at_a_constant_speed_over_the_tick():
    robot = _robot_with("linear")
    body = SimBody(robot)
    q0 = robot.solve(robot.stance_pose)
    body.start(q0, _Events(), 0.0)
    sent = []
    command = body.sim.command
    body.sim.command = lambda q, qd=None: (sent.append(np.array(q)), command(q, qd))
    q1 = q0 + 0.01
    body.send(q1, 0)
    body.advance(0.005)  # a 200 Hz tick: ten 0.5 ms physics steps
    assert len(sent) == 10
    for m, q in enumerate(sent, 1):
        np.testing.assert_allclose(q, q0 + 0.001 * m, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(sent[-1], q1)  # the goal itself at the tick's end
    body.advance(0.010)  # no new goal: held
    assert len(sent) == 10
    # the default, "step": the goal at once, when it is sent
    step = SimBody(Robot.default())
    step.start(q0, _Events(), 0.0)
    sent.clear()
    step.sim.command = lambda q, qd=None: sent.append(np.array(q))
    step.send(q1, 0)
    assert len(sent) == 1 and np.array_equal(sent[0], q1)


def test_a_heartbeats_share_reads_each_servo_in_turn_and_its_foot_only_once_all_three_answered():
    from hexapose.runtime.servo_readings import ServoReadings

    robot = Robot.default()
    q = robot.solve(robot.stance_pose)
    every = ServoReadings(robot)
    turn = ServoReadings(robot, 4)  # the 50 ms heartbeat's share at 100 Hz
    R = np.eye(3)
    for k in range(12):
        t = 0.01 * k
        qd = np.full((6, 3), 0.2 * k)  # every joint speeding up at 20 rad/s^2
        tau = np.full((6, 3), 0.01 * k)
        every.read(t, q, tau, qd)
        turn.read(t, q, tau, qd)
        turn.read(t, q, tau + 1.0, qd)  # a second call at the same instant reads nothing
        if k == 0:
            # servos 0-3 answered: leg 1 (0-2) known, leg 2 only its coxa
            assert np.isfinite(turn.loads(R)[0]) and np.isnan(turn.loads(R)[1:]).all()
            assert (turn.t[:4] == 0.0).all() and np.isnan(turn.t[4:]).all()
    # each servo's time that of its last turn (tick k reads servos 4k to 4k + 3, mod 18: every
    # 4 or 5 ticks); the acceleration between its own two readings
    assert np.isfinite(turn.loads(R)).all()
    last = [max(k for k in range(12) if (i - 4 * k) % 18 < 4) for i in range(18)]
    np.testing.assert_allclose(turn.t, 0.01 * np.array(last), atol=1e-12)
    np.testing.assert_allclose(turn.tau, 0.01 * np.array(last), atol=0.005)  # 0.1 % of 5 N m
    np.testing.assert_allclose(turn.qdd, 20.0, rtol=0.02)  # Present Velocity's 0.024 rad/s steps
    np.testing.assert_allclose(every.qdd, 20.0, rtol=0.1)
    assert (every.t == 0.11).all()
    with pytest.raises(ValueError, match="servos_per_tick must be a whole number from 0"):
        ServoReadings(robot, 19)
    with pytest.raises(HexaposeError, match="needs load_source"):
        SimBody(robot, servos_per_tick=4)


def test_the_rotors_share_comes_off_only_where_the_goals_glide():
    # with goals that jump a reading catches a part of the tick's sawtooth that two velocity
    # readings cannot give (docs/hardware.md): the rotors' term is for goals that glide only
    from hexapose.hardware.foot_loads import rotors_removed
    from hexapose.runtime.servo_readings import ServoReadings

    step, linear = Robot.default(), _robot_with("linear")
    assert not rotors_removed(step) and rotors_removed(linear)
    q = step.solve(step.stance_pose)
    tau = np.full((6, 3), 0.3)
    for robot in (step, linear):
        r = ServoReadings(robot)
        r.read(0.0, q, tau, np.zeros((6, 3)))
        r.read(0.01, q, tau, np.full((6, 3), 2.0))  # 200 rad/s^2 at every joint (a swing's)
        static = robot.foot_forces(np.eye(3), q, r.tau.reshape(6, 3))[:, 2]
        moving = robot.foot_forces(np.eye(3), q, r.tau.reshape(6, 3), r.qdd.reshape(6, 3))[:, 2]
        assert np.abs(moving - static).max() > 0.4  # the term matters at this acceleration
        np.testing.assert_array_equal(r.loads(np.eye(3)), moving if robot is linear else static)
