"""The experiment (hexapose.experiment.run): point feet make every correction the same,
`rolling` beats `none` on the paper's scenario, runs repeat exactly, the run folder holds
what docs/experiment.md says, and sweeps reject what they cannot do."""

from __future__ import annotations

import csv
import dataclasses
import json

import numpy as np
import pytest

from hexapose import HexaposeError, Robot
from hexapose.experiment import run
from hexapose.experiment.metrics import AXES, PAPER_REDUCTION_PERCENT
from hexapose.experiment.report import RUN_FILES, timeseries_columns
from hexapose.experiment.simulation import default_scenario
from hexapose.experiment.sweep import SWEEP_FILES, apply_sweep_value
from hexapose.robot_file import parse_robot_toml
from hexapose.scenario import parse_scenario_toml


def short_scenario(duration: float = 1.0, settle: float = 0.3, hold: float = 0.3):
    """The paper's scenario, shortened (same start and goal, so a faster motion)."""
    s = default_scenario()
    return dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=duration, settle=settle,
                                                             hold=hold))


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "short"
    return run(scenario=short_scenario(), out=out, corrections=["none", "rolling"], progress=False)


def test_point_feet_make_every_correction_give_the_same_attitude(tmp_path):
    robot = Robot.packaged("paper-hexapod-point")
    result = run(robot=robot, scenario=short_scenario(), out=tmp_path / "point", progress=False)
    logs = result.logs
    assert list(logs) == ["none", "paper", "holonomic", "rolling"]
    base = logs["none"]
    # the body really moved, so agreement is not trivial
    assert np.degrees(np.ptp(base.euler[:, 0])) > 4.0
    for c, log in logs.items():
        np.testing.assert_allclose(log.q_cmd, base.q_cmd, rtol=0, atol=1e-12, err_msg=c)
        np.testing.assert_allclose(log.euler, base.euler, rtol=0, atol=1e-9, err_msg=c)
        np.testing.assert_allclose(log.p_WB, base.p_WB, rtol=0, atol=1e-9, err_msg=c)


def test_rolling_lowers_the_rms_heading_error_of_the_papers_experiment(tmp_path):
    result = run(out=tmp_path / "paper", corrections=["none", "rolling"], progress=False)
    corr = result.metrics["corrections"]
    none = corr["none"]["attitude"]["motion"]["heading"]["rms_deg"]
    rolling = corr["rolling"]["attitude"]["motion"]["heading"]["rms_deg"]
    # the uncorrected error is really there (round feet of 10 mm), and rolling cuts it by
    # at least a fifth (measured: about two thirds)
    assert none > 1e-3
    assert rolling < 0.8 * none, (rolling, none)
    assert corr["rolling"]["reduction_vs_none"]["rms_percent"]["heading"] > 20.0


def test_a_repeated_run_gives_identical_metrics(short_run, tmp_path):
    again = run(scenario=short_scenario(), out=tmp_path / "again", corrections=["none", "rolling"],
                progress=False)
    first = json.loads((short_run.out / "metrics.json").read_text())
    second = json.loads((again.out / "metrics.json").read_text())
    assert first == second
    np.testing.assert_array_equal(short_run.logs["rolling"].euler, again.logs["rolling"].euler)


def test_a_sound_run_has_no_warning(short_run):
    # moved from test_bounds.py (which ran the same short paper run of the default robot, none and
    # rolling, 0.1 s less hold, for this alone): the module's run is that sound run
    assert short_run.metrics["warnings"] == []
    assert "Warning" not in (short_run.out / "report.md").read_text()


def test_the_run_folder_has_every_file_and_documented_columns(short_run):
    out = short_run.out
    for name in RUN_FILES:
        assert (out / name).is_file(), name
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["schema"] == 1
    assert set(metrics["corrections"]) == {"none", "rolling"}
    assert metrics["paper_reduction_percent"] == PAPER_REDUCTION_PERCENT
    rolling = metrics["corrections"]["rolling"]
    for axis in AXES:
        stats = rolling["attitude"]["motion"][axis]
        assert set(stats) == {"mean_abs_deg", "rms_deg", "max_abs_deg"}
        assert 0.0 <= stats["mean_abs_deg"] <= stats["rms_deg"] <= stats["max_abs_deg"]
        assert axis in rolling["reduction_vs_none"]["mean_abs_percent"]
    robot = Robot.default()
    with (out / "timeseries.csv").open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == timeseries_columns(robot, ["none", "rolling"])
    assert "rolling.1.coxa_rad" in rows[0] and "none.heading_deg" in rows[0]
    log = short_run.logs["rolling"]
    assert len(rows) - 1 == len(log.times)
    table = np.array(rows[1:], dtype=float)
    np.testing.assert_allclose(table[:, 0], log.times, atol=1e-9)
    np.testing.assert_allclose(table[:, rows[0].index("rolling.pitch_deg")], np.degrees(log.euler[:, 2]),
                               rtol=1e-8, atol=1e-9)
    # the copies of the inputs are the inputs
    assert parse_robot_toml((out / "robot.toml").read_text()).name == robot.name
    assert parse_scenario_toml((out / "scenario.toml").read_text()).name == "paper"
    report = (out / "report.md").read_text()
    assert "55.46" in report and "attitude.png" in report and "snapshots.png" in report
    assert "joints.png" in report and "feet.png" in report
    # sampled at the control rate, aligned with MuJoCo's clock, motion then hold
    assert rolling["sim_clock_misalignment_s"] < 1e-9
    assert log.n_motion == 1001 and len(log.times) == 1001 + 300


def test_unknown_sweep_key_or_value_is_a_clear_error_before_any_work(tmp_path):
    with pytest.raises(HexaposeError, match="unknown sweep key 'foot_size'.*foot_radius"):
        run(out=tmp_path / "a", sweep=("foot_size", ["0.01"]), progress=False)
    with pytest.raises(HexaposeError, match="profile"):
        run(out=tmp_path / "b", sweep=("profile", ["cubic"]), progress=False)
    with pytest.raises(HexaposeError, match="must be >= 0"):
        run(out=tmp_path / "c", sweep=("foot_radius", ["-0.01"]), progress=False)
    with pytest.raises(HexaposeError, match="unknown correction"):
        run(out=tmp_path / "d", corrections=["rolling", "magic"], progress=False)
    assert not any(tmp_path.iterdir())


def test_a_sweep_value_the_robot_file_would_refuse_is_refused_before_any_work(tmp_path):
    # servo kp 1e9 N m/rad is beyond the plausible range a robot file is checked against at load
    # (the sweep once ran such variants unchecked, with a NOTE in their copied files)
    with pytest.raises(HexaposeError, match=r"sweep servo_kp = 1e\+09: .*kp"):
        run(out=tmp_path / "a", sweep=("servo_kp", ["200", "1e9"]), progress=False)
    assert not any(tmp_path.iterdir())


def test_sweep_variants_change_only_the_swept_setting_and_their_files_say_so():
    robot, scenario = Robot.default(), default_scenario()
    point, _ = apply_sweep_value(robot, scenario, "foot_radius", 0.0)
    assert (point.foot_shape, point.foot_radius) == ("point", 0.0)
    small, _ = apply_sweep_value(robot, scenario, "foot_radius", 0.005)
    assert (small.foot_shape, small.foot_radius) == ("sphere", 0.005)
    assert parse_robot_toml(small.spec.text).foot.radius == 0.005
    stiff, _ = apply_sweep_value(robot, scenario, "servo_kp", 1000.0)
    assert stiff.spec.servo.kp == 1000.0 and parse_robot_toml(stiff.spec.text).servo.kp == 1000.0
    # the damping follows at the same ratio (test_sim_fidelity.py), armature and limit do not
    assert (stiff.spec.servo.armature, stiff.spec.servo.max_torque) == \
        (robot.spec.servo.armature, robot.spec.servo.max_torque)
    _, slippery = apply_sweep_value(robot, scenario, "friction", 0.5)
    assert parse_scenario_toml(slippery.text).sim.friction == (0.5, 0.0, 0.0)
    _, smooth = apply_sweep_value(robot, scenario, "profile", "min_jerk")
    assert parse_scenario_toml(smooth.text).motion.profile == "min_jerk"
    assert smooth.motion.duration == scenario.motion.duration


def test_a_foot_radius_sweep_writes_its_grid(tmp_path):
    result = run(scenario=short_scenario(0.5, 0.2, 0.1), out=tmp_path / "sweep",
                 sweep=("foot.radius", [0, 0.01]), corrections=["none", "rolling"], progress=False)
    for name in SWEEP_FILES:
        assert (result.out / name).is_file(), name
    points = result.metrics["sweep"]["points"]
    assert [p["label"] for p in points] == ["0", "0.01"]
    for p in points:
        assert (result.out / p["folder"] / "metrics.json").is_file()
    at_zero = points[0]["corrections"]
    # a point foot: the two corrections are one
    for axis in AXES:
        assert at_zero["rolling"]["rms_deg"][axis] == pytest.approx(at_zero["none"]["rms_deg"][axis], abs=1e-9)
    with (result.out / "sweep.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and {r["foot_radius"] for r in rows} == {"0", "0.01"}
    assert parse_robot_toml((result.out / "foot_radius=0.01" / "robot.toml").read_text()).foot.radius == 0.01


@pytest.mark.rendered  # the figure's file size: drawn
def test_snapshots_fall_back_to_a_line_drawing_from_the_kinematics(short_run, tmp_path):
    from hexapose.experiment.figures import snapshots_figure

    info = snapshots_figure(tmp_path / "lines.png", Robot.default(), short_run.logs, method="lines")
    assert info["method"] == "lines" and info["correction"] == "rolling"
    assert (tmp_path / "lines.png").stat().st_size > 10_000
    # one frame per 0.5 s of the 1 s motion: t = 0, 0.5, 1.0
    np.testing.assert_allclose(short_run.logs["rolling"].times[short_run.logs["rolling"].snapshot_index],
                               [0.0, 0.5, 1.0], atol=1e-9)


def test_snapshot_frames_show_no_sky_and_the_start_pose_as_a_ghost(short_run):
    from hexapose.experiment.figures import render_frames

    pytest.importorskip("mujoco")
    log = short_run.logs["rolling"]
    lookat = np.array([0.0, 0.0, 0.12])
    last = log.snapshot_qpos[-1:]
    try:
        plain = render_frames(log.mjcf, last, lookat)
    except Exception as exc:  # no off-screen GL in this process
        pytest.skip(f"MuJoCo cannot render here: {exc}")
    ghosted = render_frames(log.mjcf, last, lookat, ghost_qpos=log.snapshot_qpos[0])
    # the camera looks down past half its field of view: the top rows are floor, not black sky
    assert plain[0, :8].mean() > 60
    # the body was lowered since t = 0: drawing the start pose changes pixels above it
    changed = np.abs(ghosted.astype(int) - plain.astype(int)).max(axis=-1) > 8
    assert changed.mean() > 0.005
    # and nothing else: the ghost is translucent, the frame keeps the current pose
    assert changed.mean() < 0.3


def test_every_run_simulates_the_point_foot_reference_and_reports_both_reductions(short_run):
    m = json.loads((short_run.out / "metrics.json").read_text())
    ref = short_run.reference
    assert ref is not None and np.array_equal(ref.times, short_run.logs["rolling"].times)
    assert "point_foot_reference" in m
    floor = m["corrections"]["rolling"]["reduction_floor_referenced_percent"]
    paper_def = m["corrections"]["rolling"]["reduction_vs_none"]["mean_abs_percent"]
    assert set(floor) == set(paper_def) == set(AXES)
    # rolling moves the body as point feet would: nearly all of the feet's own error is gone
    assert all(floor[a] > 90.0 for a in AXES), floor
    with np.load(short_run.out / "log.npz") as log:
        np.testing.assert_array_equal(log["point_foot_reference.euler"], ref.euler)
    report = (short_run.out / "report.md").read_text()
    assert "floor-referenced" in report and "point-foot reference" in report
