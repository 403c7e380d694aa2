"""The simulation's stepping fast paths give the general paths' numbers to the bit: commands
checked once for a block of physics steps (`SimRobot.step_commands`, `step_rows`) against a
`command` and a `step(1)` per row, and the playback's interpolated setpoints made a block of
control intervals at a time against one interval at a time; the feet's contacts, read once a
physics step, are that step's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hexapose.sim.playback as playback
from hexapose.robot import Robot
from hexapose.sim import Imu, SimRobot
from hexapose.sim.mjcf import SimSettings
from hexapose.sim.playback import feedforward_velocity, play
from hexapose.walking.runner import make_plan
from hexapose import walk

# the hardware-like servo (resolution, deadband, backlash, torque-speed line) sets ctrl from
# the state at every step: a path of its own in both
HARDWARE_SERVO = SimSettings(servo_ticks_per_turn=4096, servo_deadband=math.radians(0.1),
                             servo_backlash=math.radians(0.3), servo_stall_torque=1.4,
                             servo_no_load_speed=6.0)


def _standing(robot: Robot, settings: SimSettings) -> SimRobot:
    sim = SimRobot(robot.spec, settings)
    stance = robot.stance_pose
    sim.reset(robot.solve(stance), stance.position, stance.rotation)
    sim.settle(0.05)
    return sim


def _state(sim: SimRobot) -> bytes:
    d = sim.data
    return b"".join(np.asarray(a).tobytes() for a in (d.time, d.qpos, d.qvel, d.ctrl, d.actuator_force))


def _setpoint_rows(robot: Robot, n_steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(n_steps, n_legs, 3) rad and rad/s: the stance's angles swaying by up to 0.1 rad."""
    phase = np.linspace(0.0, 2.0 * math.pi, n_steps)[:, None, None]
    amplitude = 0.1 * np.ones((1, robot.n_legs, 3))
    return robot.solve(robot.stance_pose) + amplitude * np.sin(phase), amplitude * np.cos(phase)


@pytest.mark.parametrize("settings", [SimSettings(), HARDWARE_SERVO], ids=["ideal-servo", "hardware-servo"])
def test_step_commands_gives_the_numbers_of_a_command_and_a_step_per_row(settings):
    robot = Robot.default()
    q, qd = _setpoint_rows(robot, 40)
    general, fast = _standing(robot, settings), _standing(robot, settings)
    assert _state(general) == _state(fast)
    for j in range(len(q)):
        general.command(q[j], qd[j])
        general.step(1)
    fast.step_commands(q, qd)
    assert fast.time > 0.0 and _state(general) == _state(fast)


def test_step_commands_steps_up_to_a_non_finite_row_and_refuses_it_as_command_does():
    robot = Robot.default()
    q, qd = _setpoint_rows(robot, 10)
    qd[6, 2, 1] = np.nan
    general, fast = _standing(robot, SimSettings()), _standing(robot, SimSettings())
    t0 = fast.time
    with pytest.raises(ValueError, match="qd_des must be finite") as refused:
        for j in range(len(q)):
            general.command(q[j], qd[j])
            general.step(1)
    with pytest.raises(ValueError, match="qd_des must be finite") as refused_fast:
        fast.step_commands(q, qd)
    assert str(refused_fast.value) == str(refused.value)
    # the six rows before the bad one were stepped, in both
    assert fast.time == pytest.approx(t0 + 6 * fast.timestep, abs=1e-12)
    assert _state(general) == _state(fast)


def _played(robot: Robot, settings: SimSettings, q: np.ndarray, qd: np.ndarray, times: np.ndarray):
    sim = SimRobot(robot.spec, settings)
    sim.reset(q[0], robot.stance_pose.position, robot.stance_pose.rotation)
    sim.settle(0.05)
    return play(sim, Imu(), q, qd, times, n_hold=5, steps_per_control=10, contact_every=7)


@pytest.mark.parametrize("settings", [SimSettings(), HARDWARE_SERVO], ids=["ideal-servo", "hardware-servo"])
def test_play_gives_the_same_recording_with_its_setpoints_made_per_block_or_per_interval(settings, monkeypatch):
    robot = Robot.default()
    plan, _ = make_plan(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), duration=1.2, rate=200.0)
    q = walk.solve_walk(robot, plan, "rolling")[:120]
    times = np.asarray(plan.times, dtype=np.float64)[:120]
    qd = feedforward_velocity(q, times)
    # blocks of 7 intervals: a block ends inside the motion many times
    monkeypatch.setattr(playback, "_INTERVALS_PER_BLOCK", 7)
    blocks = _played(robot, settings, q, qd, times)
    # every block refused as if a setpoint were not finite: `command` then `step(1)` per step
    monkeypatch.setattr(SimRobot, "command_rows", lambda self, q_des, qd_des: None)
    intervals = _played(robot, settings, q, qd, times)
    assert np.ptp(blocks.p_WB[:, 0]) > 1e-4  # the body moved
    for name in ("sim_times", "p_WB", "R_WB", "R_WB_imu", "q_meas", "torques", "normal_force",
                 "tangential_force_W", "p_WA", "in_contact", "contact_normal_W", "slip_velocity_W"):
        a, b = getattr(blocks, name), getattr(intervals, name)
        assert a.shape == b.shape and a.tobytes() == b.tobytes(), name


def _contact_bytes(c) -> bytes:
    return b"".join(a.tobytes() for a in (c.normal_force, c.tangential_force_W, c.p_WA, c.in_contact, c.normal_W))


def test_foot_contacts_are_read_once_a_physics_step_and_each_call_gets_its_own_arrays():
    robot = Robot.default()
    sim = _standing(robot, SimSettings())
    first = sim.foot_contacts()
    assert first.in_contact.all()
    first.normal_force[:] = -1.0  # a caller's change reaches no other caller
    again = sim.foot_contacts()
    assert _contact_bytes(again) == _contact_bytes(sim._read_foot_contacts())
    # a step (the servos pushing the body up) is a new readout, the contacts of that step
    sim.command(robot.solve(robot.stance_pose) + np.array([0.0, -0.05, 0.05]))
    sim.step(5)
    stepped = sim.foot_contacts()
    assert _contact_bytes(stepped) == _contact_bytes(sim._read_foot_contacts())
    assert _contact_bytes(stepped) != _contact_bytes(again)
    q, qd = _setpoint_rows(robot, 4)
    sim.step_commands(q, qd)
    assert _contact_bytes(sim.foot_contacts()) == _contact_bytes(sim._read_foot_contacts())
    # and so is a reset, whose clock restarts at 0: two at different heights, two readouts
    stance = robot.stance_pose
    q0 = robot.solve(stance)
    sim.reset(q0, stance.position, stance.rotation)
    high = sim.foot_contacts()
    sim.reset(q0, stance.position + np.array([0.0, 0.0, -0.002]), stance.rotation)
    assert sim.time == 0.0
    low = sim.foot_contacts()
    assert _contact_bytes(low) == _contact_bytes(sim._read_foot_contacts())
    assert low.normal_force.sum() > high.normal_force.sum()
