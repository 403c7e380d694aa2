"""The one recording: the experiment, the walk and the hardware run fill the same `Recording`,
and the shared metrics (`hexapose.metrics`) read it, so a metric is computed one way for all."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hexapose import Robot
from hexapose.experiment.simulation import default_scenario, simulate_correction
from hexapose.scenario import plan_for
from hexapose.metrics import attitude_block, contact_block, position_block, torque_block
from hexapose.recording import NPZ_FIELDS, Recording, save_npz
from hexapose.sim import ImuSettings, SimSettings
from hexapose.walking import simulate_walk
from hexapose.walking.metrics import compute_walk_metrics
from hexapose.walking.runner import make_plan


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


@pytest.fixture(scope="module")
def experiment_recording(robot):
    s = default_scenario()
    scenario = dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=0.5, settle=0.2, hold=0.2))
    _, _, trajectory = plan_for(robot, scenario)
    return simulate_correction(robot, scenario, trajectory, "rolling")


@pytest.fixture(scope="module")
def walk_run(robot):
    plan, _ = make_plan(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), duration=1.5)
    return plan, simulate_walk(robot, plan, "rolling", settle=0.2, hold=0.2)


def _check_shapes(rec: Recording, n_legs: int) -> None:
    K = len(rec.times)
    assert rec.plan_euler.shape == rec.euler.shape == rec.euler_true.shape == (K, 3)
    assert rec.plan_positions.shape == rec.p_WB.shape == (K, 3)
    assert rec.R_WB.shape == rec.R_WB_imu.shape == (K, 3, 3)
    for a in (rec.q_cmd, rec.qd_cmd, rec.q_meas, rec.torques):
        assert a.shape == (K, n_legs, 3)
    M = len(rec.contact_index)
    assert M >= 2 and rec.contact_index.max() < K
    assert rec.normal_force.shape == rec.in_contact.shape == (M, n_legs)
    assert rec.p_WA.shape == rec.tangential_force_W.shape == rec.slip_velocity_W.shape == (M, n_legs, 3)
    # the hold: the last command held, at zero feed-forward velocity
    assert 0 < rec.n_motion < K
    np.testing.assert_array_equal(rec.q_cmd[rec.n_motion:], np.repeat(rec.q_cmd[rec.n_motion - 1:rec.n_motion],
                                                                       K - rec.n_motion, axis=0))
    assert not rec.qd_cmd[rec.n_motion:].any()
    # the samples are at the control instants of the simulator's clock
    assert np.max(np.abs(rec.sim_times - rec.times)) < 1e-9


def test_the_experiment_and_the_walk_fill_one_recording_with_the_same_shapes(robot, experiment_recording,
                                                                               walk_run):
    _, walk = walk_run
    assert type(experiment_recording) is Recording and type(walk) is Recording
    assert (experiment_recording.kind, walk.kind) == ("experiment", "walk")
    _check_shapes(experiment_recording, robot.n_legs)
    _check_shapes(walk, robot.n_legs)
    assert walk.plan_stance.shape == (len(walk.times), robot.n_legs)
    assert experiment_recording.plan_stance is None          # a body move has no stance plan
    assert len(experiment_recording.snapshot_index) >= 1 and len(walk.snapshot_index) == 0


def test_the_walks_metrics_are_the_shared_metrics_of_its_recording(robot, walk_run):
    plan, rec = walk_run
    block = compute_walk_metrics(robot, plan, {"rolling": rec}, SimSettings(), ImuSettings(), 0.2, 0.2)
    walk = block["corrections"]["rolling"]
    assert walk["attitude"] == attitude_block(rec, relative=False)["motion"]
    assert walk["position"]["rms_m"] == position_block(rec, relative=False)["motion"]["rms_m"]
    # the servos' saturation, new to the walk: the experiment's numbers on the walk's torques
    assert walk["torques"] == torque_block(rec, robot)
    peak = float(np.abs(rec.torques).max())
    assert max(walk["torques"]["peak_abs_Nm"].values()) == peak
    assert 0.0 < peak <= robot.spec.servo.max_torque * (1 + 1e-9)
    assert 0.0 <= walk["torques"]["saturated_share"] <= 1.0


def test_the_walk_and_the_experiment_count_contacts_and_slip_by_one_definition(robot, experiment_recording,
                                                                              walk_run):
    from hexapose.experiment.metrics import compute_metrics

    plan, rec = walk_run
    walk = compute_walk_metrics(robot, plan, {"rolling": rec}, SimSettings(), ImuSettings(), 0.2, 0.2)
    assert walk["corrections"]["rolling"]["contacts"] == contact_block(rec, robot.leg_names)
    s = default_scenario()
    scenario = dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=0.5, settle=0.2, hold=0.2))
    experiment = compute_metrics(robot, scenario, {"rolling": experiment_recording})
    block = experiment["corrections"]["rolling"]["contacts"]
    assert block == contact_block(experiment_recording, robot.leg_names)
    # a body move has every foot in stance: none is ever counted as swinging
    assert all(v is None for v in block["swing_loaded_share_per_foot"].values())
    # the walk's stance-end slip is a part of the shared slip total
    ends = walk["corrections"]["rolling"]["stance_slip"]
    assert ends["slip_at_stance_ends_m"] + ends["slip_mid_stance_m"] == \
        pytest.approx(walk["corrections"]["rolling"]["contacts"]["slip_distance_total_m"], rel=1e-12)


def test_a_recording_with_only_the_attitude_gets_the_attitude_metrics():
    # what a hardware run has: instants, plan and measured attitude, nothing simulated
    times = np.arange(0.0, 1.0, 0.01)
    plan = np.zeros((len(times), 3))
    plan[:, 0] = np.linspace(0.0, 0.2, len(times))
    measured = plan.copy()
    measured[:, 1] += math.radians(1.0)                     # 1 deg off in roll throughout
    measured[50:, 2] -= math.radians(2.0)                   # 2 deg off in pitch over the hold
    rec = Recording(kind="hardware", correction="rolling", times=times, n_motion=50,
                    plan_euler=plan, euler=measured)
    block = attitude_block(rec, relative=False)
    assert block["motion"]["heading"]["max_abs_deg"] == pytest.approx(0.0, abs=1e-12)
    assert block["motion"]["roll"]["mean_abs_deg"] == pytest.approx(1.0)
    assert block["motion"]["pitch"]["rms_deg"] == pytest.approx(0.0, abs=1e-12)
    assert block["hold"]["pitch"]["mean_abs_deg"] == pytest.approx(2.0)
    assert block["final_deg"]["pitch"] == pytest.approx(-2.0)
    relative = attitude_block(rec, relative=True)              # the start's 1 deg roll is removed
    assert relative["motion"]["roll"]["max_abs_deg"] == pytest.approx(0.0, abs=1e-9)


def test_log_npz_keeps_every_array_a_recording_has_under_the_same_names(tmp_path, experiment_recording,
                                                                      walk_run):
    _, walk = walk_run
    save_npz(tmp_path / "log.npz", {"rolling": experiment_recording, "walk": walk})
    with np.load(tmp_path / "log.npz") as log:
        names = set(log.files)
        for field in NPZ_FIELDS:
            assert (f"walk.{field}" in names) is (getattr(walk, field) is not None), field
            assert (f"rolling.{field}" in names) is (getattr(experiment_recording, field) is not None), field
        np.testing.assert_array_equal(log["walk.plan_stance"], walk.plan_stance)
        np.testing.assert_array_equal(log["rolling.slip_velocity_W"], experiment_recording.slip_velocity_W)
    assert "rolling.plan_stance" not in names and "rolling.euler" in names
