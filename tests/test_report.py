"""The one report path (`hexapose.report`) and the one definition of the contact statistics
(`hexapose.metrics.contact_block`), on hand-made recordings whose answers are known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexapose import Robot
from hexapose.hardware.log import present_positions
from hexapose.hardware.calibration import mapping_for
from hexapose.metrics import contact_block, joint_tracking_block, slip_steps
from hexapose.recording import Recording
from hexapose.report import (SLIP_WARNING_M, Figure, figures_section, report_md, run_warnings,
                             write_run_folder)

LEGS = ("a", "b")


def _feet_recording(plan_stance=None, n_motion=8) -> Recording:
    """Two feet, 10 contact samples 0.01 s apart (one per instant), the last two the hold.
    Foot a: on the ground throughout, sliding at 0.1 m/s along x (its contact point moving
    with it). Foot b: off the ground in samples 3-5 (NaN contact), loaded 2 N elsewhere,
    its material point still."""
    K = 10
    times = np.arange(K) * 0.01
    p_WA = np.zeros((K, 2, 3))
    p_WA[:, 0, 0] = 0.1 * times
    p_WA[3:6, 1] = np.nan
    slip = np.zeros((K, 2, 3))
    slip[:, 0, 0] = 0.1
    slip[3:6, 1] = np.nan
    fn = np.full((K, 2), 5.0)
    fn[:, 1] = 2.0
    fn[3:6, 1] = 0.0
    return Recording(kind="test", correction="none", times=times, n_motion=n_motion,
                     plan_euler=np.zeros((K, 3)), euler=np.zeros((K, 3)), plan_stance=plan_stance,
                     contact_index=np.arange(K), normal_force=fn, tangential_force_W=np.zeros((K, 2, 3)),
                     p_WA=p_WA, in_contact=np.isfinite(p_WA[:, :, 0]), slip_velocity_W=slip)


def test_a_body_move_counts_every_foot_in_stance_as_a_plan_with_all_feet_down_does():
    body_move = contact_block(_feet_recording(), LEGS)
    all_down = contact_block(_feet_recording(np.ones((10, 2), dtype=bool)), LEGS)
    assert body_move == all_down
    # over the motion (8 samples): foot a slid 0.1 m/s for 8 samples of 0.01 s
    assert body_move["slip_distance_m"]["a"] == pytest.approx(0.008)
    assert body_move["contact_travel_m"]["a"] == pytest.approx(0.007)   # 7 steps of 1 mm
    # foot b in stance without load in 3 of the 8 samples
    assert body_move["unloaded_share_per_foot"] == {"a": 0.0, "b": pytest.approx(3 / 8)}
    assert body_move["swing_loaded_share_per_foot"] == {"a": None, "b": None}
    assert body_move["min_normal_force_N"]["b"] == 0.0
    # the hold's slip speed apart: foot a's 0.1 m/s and foot b's 0
    assert body_move["slip_hold_mean_m_per_s"] == pytest.approx(0.05)


def test_a_foot_in_planned_swing_counts_no_slip_no_travel_and_no_lost_load():
    stance = np.ones((10, 2), dtype=bool)
    stance[2:5, 0] = False          # foot a planned in the air, but still on the ground: a scuff
    stance[3:6, 1] = False          # foot b planned in the air where it is
    block = contact_block(_feet_recording(stance), LEGS)
    assert block["slip_distance_m"]["a"] == pytest.approx(0.005)        # 8 samples less 3 in swing
    assert block["contact_travel_m"]["a"] == pytest.approx(0.003)       # steps 0-1, 5-6, 6-7
    assert block["unloaded_share_per_foot"] == {"a": 0.0, "b": 0.0}
    assert block["swing_loaded_share_per_foot"] == {"a": 1.0, "b": 0.0}
    # each stance phase's net displacement, summed: foot a 1 mm (0-1) + 2 mm (5-7)
    assert block["contact_displacement_m"]["a"] == pytest.approx(0.003)
    assert slip_steps(_feet_recording(stance))[2:5, 0].tolist() == [0.0, 0.0, 0.0]


def test_joint_tracking_skips_instants_without_a_measurement():
    robot = Robot.default()
    K = 4
    q_cmd = np.zeros((K, robot.n_legs, 3))
    q_meas = np.full((K, robot.n_legs, 3), np.nan)
    q_meas[2:] = 0.0
    q_meas[3, 1, 2] = math.radians(2.0)
    rec = Recording(kind="test", correction="none", times=np.arange(K) * 0.1, n_motion=K,
                    plan_euler=np.zeros((K, 3)), euler=np.zeros((K, 3)), q_cmd=q_cmd, q_meas=q_meas)
    block = joint_tracking_block(rec, robot)
    assert block["instants"] == 2
    assert block["max_abs_deg"] == pytest.approx(2.0)
    assert block["max_abs_joint"] == f"{robot.leg_names[1]}.tibia"


def test_warnings_read_any_kind_of_runs_blocks_and_skip_what_it_lacks():
    robot = Robot.default()
    metrics = {"corrections": {
        "hardware": {"attitude": {}},                                    # no torques, no contacts
        "walk": {"contacts": {"slip_distance_m": {"1": 2 * SLIP_WARNING_M, "2": None}}},
    }}
    (slip,) = run_warnings(metrics, robot)
    assert "`walk` 6.0 mm (foot 1)" in slip


def test_the_report_opens_with_its_warnings_and_names_only_figures_it_has(tmp_path):
    (tmp_path / "there.png").write_bytes(b"png")
    figures = figures_section([Figure("there.png", "shown"), Figure("missing.png", "not shown")], tmp_path)
    text = report_md("T", "intro", [("a", "b")], [["## S", "", "body"]], warnings=["w1", "w2"],
                     figures=figures, notes=["n"])
    lines = text.splitlines()
    assert lines[0] == "# T" and lines[2] == "> **Warning: this run's numbers are doubtful.**"
    assert lines[4:6] == ["> - w1", "> - w2"]
    assert "![there](there.png)" in text and "missing.png" not in text
    assert text.index("## Settings") < text.index("\n## S\n") < text.index("## Figures") < text.index("## Notes")


def test_the_folder_writer_writes_metrics_report_exports_and_inputs(tmp_path):
    rec = _feet_recording()
    written = write_run_folder(tmp_path / "out", {"none": rec}, {"x": float("nan")}, "# r\n",
                               inputs={"robot.toml": "name = 'r'\n"}, json_files={"plan.json": {"a": 1}})
    assert set(written) == {"metrics.json", "plan.json", "log.npz", "robot.toml", "report.md", "log.mcap"}
    assert written[-2:] == ["log.npz", "log.mcap"]  # the exports last: the rest stands without them
    assert (tmp_path / "out" / "metrics.json").read_text() == '{\n  "x": null\n}\n'
    with np.load(tmp_path / "out" / "log.npz") as log:
        np.testing.assert_array_equal(log["none.slip_velocity_W"], rec.slip_velocity_W)


def test_present_positions_hold_each_servos_last_reply(tmp_path):
    robot = Robot.default()
    mapping, _ = mapping_for(robot.spec, allow_default=True)
    first = int(mapping.addresses[0, 0])
    centre = mapping.to_device(np.zeros((robot.n_legs, 3)))[0, 0]
    (tmp_path / "servo.csv").write_text("t_s,id,error,present_position\n"
                                        f"0.05,{first},0,{centre}\n"
                                        f"0.15,{first},0,\n"                  # a reply without position
                                        f"0.25,{first},0,{centre + 100}\n")
    q = present_positions(tmp_path / "servo.csv", mapping, np.array([0.0, 0.1, 0.2, 0.3]))
    assert q.shape == (4, robot.n_legs, 3)
    assert np.isnan(q[0, 0, 0]) and np.isnan(q[:, 1:]).all()          # before the reply; never asked
    assert q[1, 0, 0] == q[2, 0, 0] == pytest.approx(mapping.from_device(
        np.full((robot.n_legs, 3), centre))[0, 0])
    assert q[3, 0, 0] != q[2, 0, 0]
    (tmp_path / "none.csv").write_text("t_s,id,error,present_position\n0.1,1,0,\n")
    assert present_positions(tmp_path / "none.csv", mapping, np.array([0.2])) is None


def test_a_long_curve_is_drawn_by_its_envelope_and_keeps_every_peak():
    from hexapose.figures import thinned

    t = np.arange(100_000) * 0.005
    y = np.sin(t)
    y[54_321] = 7.0                                           # one spike among 10^5 samples
    y[77_777] = -5.0
    tt, yy = thinned(t, y, 1000)
    assert len(tt) <= 1000 and np.all(np.diff(tt) >= 0)
    assert yy.max() == 7.0 and yy.min() == -5.0
    short_t, short_y = thinned(t[:500], y[:500], 1000)      # few enough: drawn whole
    np.testing.assert_array_equal(short_t, t[:500])
    np.testing.assert_array_equal(short_y, y[:500])


@pytest.mark.rendered  # the figure's file size: drawn
def test_joints_figure_draws_the_commands_where_no_joint_was_measured(tmp_path):
    from hexapose.figures import joints_figure, run_figures

    robot = Robot.default()
    K = 50
    q_cmd = np.tile(robot.solve(robot.stance_pose, correction="none"), (K, 1, 1))
    rec = Recording(kind="hardware", correction="rolling", times=np.arange(K) * 0.01, n_motion=40,
                    plan_euler=np.zeros((K, 3)), euler=np.full((K, 3), np.nan), q_cmd=q_cmd)
    info = joints_figure(tmp_path / "joints.png", robot, {"rolling": rec})
    assert info["rows"] == ["rolling.command"] and (tmp_path / "joints.png").stat().st_size > 10_000
    # the figures a run has: no attitude sensor, no contacts: joints.png only
    drawn = run_figures(tmp_path, robot, {"rolling": rec}, {"corrections": {"rolling": {}}}, attitude_title="t")
    assert set(drawn) == {"joints"}
    assert not (tmp_path / "attitude.png").exists() and not (tmp_path / "feet.png").exists()
    rec.euler[10:] = 0.0                           # a sensor from t = 0.1 s on
    assert set(run_figures(tmp_path, robot, {"rolling": rec}, {"corrections": {"rolling": {}}},
                           attitude_title="t")) == {"attitude", "joints"}
