"""Simulated walks (hexapose.walking.run_walk): a standing-still plan stays put, the drift
metrics measure known drifts of synthetic paths, the run folder holds every file, runs
repeat exactly, and (with the planner) a short tripod walk moves the body forward by about
the planned distance, identically for every correction on point feet."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import pathlib

import numpy as np
import pytest

from hexapose import HexaposeError, Pose, Robot, plan
from hexapose import walk as walk_module
from hexapose.walk import WalkPlan
from hexapose.walking import drift, run_walk
from hexapose.cli.walk import posture_from_scenario, register, walk_arguments
from hexapose.walking.figures import stance_intervals
from hexapose.walking.metrics import stance_contact_travel, stance_ends
from hexapose.walking.report import RUN_FILES, timeseries_columns
from hexapose.experiment.simulation import default_scenario

RATE_HZ = 500.0
# the default robot's stance footholds are (+-0.2635 or -0.0135, +-0.1855): the support
# polygon is the rectangle |x| <= 0.2635, |y| <= 0.1855 and the COG (0, 0) is 0.1855 m inside
STANDING_MARGIN_M = 0.1855


def standing_plan(robot: Robot, duration: float = 1.0, rate: float = RATE_HZ) -> WalkPlan:
    """The degenerate walk: every leg in stance on its stance foothold, the body still."""
    s = robot.stance_pose
    traj = plan(s, s, duration, rate)
    n = len(traj)
    touchdowns = np.array([[i, 0.0, duration, *robot.stance_footholds[i, :2]] for i in range(robot.n_legs)])
    return WalkPlan(gait="tripod", duty=1.0, cycle_time=duration, step_height=0.0, rate=rate,
                    times=traj.times, positions=traj.positions, rotations=traj.rotations,
                    stance=np.ones((n, robot.n_legs), dtype=bool),
                    groups=np.arange(robot.n_legs) % 2, touchdowns=touchdowns,
                    stability_margin=np.full(n, STANDING_MARGIN_M), min_margin=0.02)


def _planner_available() -> bool:
    """Whether the extension has the walking planner (the Python contract may land first)."""
    from hexapose import _core

    return hasattr(_core, "plan_walk")


PLANNER = _planner_available()
needs_planner = pytest.mark.skipif(not PLANNER, reason="hexapose.walk.plan_walk is not built yet")


_CORE_SOLVE_WALK = walk_module.solve_walk


def _solve_walk_or_standing(r, p, correction="none"):
    """The core's solve_walk for plans made by plan_walk; for the hand-made standing plan
    (which solve_walk does not take) the joint angles of its constant body trajectory."""
    if getattr(p, "_native", None) is not None:
        return _CORE_SOLVE_WALK(r, p, correction)
    s = Pose(p.positions[0], p.rotations[0])
    if not (np.allclose(p.positions, p.positions[0]) and p.stance.all()):
        raise AssertionError("hand-made plans here are standing plans only")
    return r.solve_trajectory(plan(s, s, float(p.times[-1]), p.rate), correction=correction)


@pytest.fixture(scope="module")
def solver():
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(walk_module, "solve_walk", _solve_walk_or_standing)
        yield


@pytest.fixture(scope="module")
def standing_run(tmp_path_factory, solver):
    robot = Robot.default()
    return run_walk(robot, standing_plan(robot), out=tmp_path_factory.mktemp("walk") / "stand",
                    progress=False, settle=0.3, hold=0.3)


def test_standing_still_stays_put_with_every_correction(standing_run):
    corr = standing_run.metrics["corrections"]
    assert list(corr) == ["none", "paper", "holonomic", "rolling"]
    for c, m in corr.items():
        assert m["min_body_height_m"] > 0.28, c       # did not fall (stance 0.29 m)
        assert m["max_tilt_deg"] < 0.01, c
        assert abs(m["heading_drift_deg"]) < 1e-4, c
        assert m["end_offset_m"] < 1e-5, c
        assert m["position"]["max_relative_to_settled_start_m"] < 2e-5, c
        assert m["heading_drift_deg_per_m"] is None, c   # no distance walked
        assert all(v == 0.0 for v in m["contacts"]["unloaded_share_per_foot"].values()), c
        assert all(v is None for v in m["contacts"]["swing_loaded_share_per_foot"].values()), c
        assert m["contacts"]["contact_travel_total_m"] < 2e-3, c
        assert not m["mujoco_warnings"], c
    assert standing_run.metrics["plan"]["min_stability_margin_m"] == STANDING_MARGIN_M
    assert standing_run.metrics["plan"]["distance_m"] == 0.0


def test_the_run_folder_holds_every_file(standing_run):
    out = standing_run.out
    for name in RUN_FILES:
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["corrections"]["rolling"]["contacts"]["contact_travel_m"].keys() == set(Robot.default().leg_names)
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header == timeseries_columns(Robot.default(), list(metrics["corrections"]))
    rows = np.loadtxt(out / "timeseries.csv", delimiter=",", skiprows=1)
    assert rows.shape == (len(standing_run.logs["none"].times), len(header))
    plan_json = json.loads((out / "plan.json").read_text())
    assert plan_json["gait"] == "tripod" and len(plan_json["touchdowns"]) == 6
    assert (out / "robot.toml").read_text() == Robot.default().spec.text
    assert "## Drift" in (out / "report.md").read_text()


def test_a_repeated_run_gives_identical_metrics(tmp_path, solver):
    robot = Robot.default()
    p = standing_plan(robot, duration=0.4)
    runs = [run_walk(robot, p, corrections=["none", "rolling"], out=tmp_path / f"r{i}", progress=False,
                     settle=0.2, hold=0.2) for i in range(2)]
    assert (runs[0].out / "metrics.json").read_bytes() == (runs[1].out / "metrics.json").read_bytes()
    np.testing.assert_array_equal(runs[0].logs["rolling"].p_WB, runs[1].logs["rolling"].p_WB)


# --- drift definitions on synthetic paths --------------------------------------------------


def _straight(length: float = 2.0, n: int = 401) -> tuple[np.ndarray, np.ndarray]:
    x = np.linspace(0.0, length, n)
    return np.c_[x, np.zeros(n)], np.zeros(n)


@pytest.mark.parametrize("angle_deg", [-3.0, 0.5, 7.0])
def test_a_path_that_turns_by_a_known_angle_gives_that_drift(angle_deg):
    # planned: 2 m straight along x; simulated: the same length on a circular arc whose
    # heading turns steadily by `angle_deg` (radius r = L / a): it ends at
    # (r sin a, r (1 - cos a)) with heading a
    length, n = 2.0, 2001
    plan_xy, plan_h = _straight(length, n)
    a = math.radians(angle_deg)
    r = length / a
    h = np.linspace(0.0, a, n)
    sim_xy = np.c_[r * np.sin(h), r * (1.0 - np.cos(h))]
    d = drift(plan_xy, plan_h, sim_xy, h)
    assert d["planned_distance_m"] == pytest.approx(length)
    assert d["heading_drift_deg"] == pytest.approx(angle_deg, abs=1e-12)
    assert d["heading_drift_deg_per_m"] == pytest.approx(angle_deg / length, abs=1e-12)
    assert d["lateral_drift_m"] == pytest.approx(r * (1.0 - math.cos(a)), abs=1e-12)
    assert d["lateral_drift_m_per_m"] == pytest.approx(r * (1.0 - math.cos(a)) / length, abs=1e-12)
    assert d["along_track_error_m"] == pytest.approx(r * math.sin(a) - length, abs=1e-12)


def test_a_settling_offset_is_not_drift_and_a_shortfall_is_along_track():
    plan_xy, plan_h = _straight(1.0)
    # the simulated walk starts 3 mm aside and turned by 2 deg, then walks 0.9 of the way
    # straight along its own heading: no heading or lateral drift, 0.1 m along-track shortfall
    a = math.radians(2.0)
    R = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    sim_xy = (0.9 * plan_xy) @ R.T + np.array([0.0, 0.003])
    d = drift(plan_xy, plan_h, sim_xy, plan_h + a)
    assert d["heading_drift_deg"] == pytest.approx(0.0, abs=1e-12)
    assert d["lateral_drift_m"] == pytest.approx(0.0, abs=1e-12)
    assert d["along_track_error_m_per_m"] == pytest.approx(-0.1, abs=1e-12)


def test_lateral_drift_is_measured_across_the_planned_direction_at_the_end():
    # planned: 1 m along x, then 1 m along y (a left turn); simulated: ends 5 cm further
    # in -x, which is to the left of the final direction of travel (+y)
    plan_xy = np.r_[np.c_[np.linspace(0, 1, 101), np.zeros(101)], np.c_[np.ones(100), np.linspace(0.01, 1, 100)]]
    plan_h = np.r_[np.zeros(101), np.full(100, math.pi / 2)]
    sim_xy = plan_xy.copy()
    sim_xy[-1] += (-0.05, 0.0)
    d = drift(plan_xy, plan_h, sim_xy, plan_h)
    assert d["lateral_drift_m"] == pytest.approx(0.05, abs=1e-12)
    assert d["along_track_error_m"] == pytest.approx(0.0, abs=1e-12)
    assert d["lateral_drift_m_per_m"] == pytest.approx(0.025, abs=1e-12)


def test_contact_travel_counts_planned_stance_on_the_ground_only():
    nan = np.nan
    # one foot: on the ground moving 1 mm per sample, then off (NaN), then down again
    p = np.array([[[0.0, 0, 0]], [[0.001, 0, 0]], [[0.002, 0, 0]], [[nan, nan, nan]], [[0.5, 0, 0]], [[0.5, 0.003, 0]]])
    stance = np.array([[True], [True], [False], [False], [True], [True]])
    # pairs (0,1): 1 mm counted; (1,2): planned swing at 2, not counted; (4,5): 3 mm
    np.testing.assert_allclose(stance_contact_travel(p, stance), [0.004], atol=1e-15)


def test_stance_ends_are_the_first_and_last_30_ms_of_each_planned_stance_between_swings():
    t = np.round(np.arange(0, 2.0, 0.01), 9)
    # leg 0: down from the start to 0.5 s, swing, down 1.0 .. 1.5 s; leg 1: down all along
    phases = np.array([[0, 0.0, 0.5, 0, 0], [0, 1.0, 1.5, 0, 0], [1, 0.0, np.inf, 0, 0]])
    ends = stance_ends(t, phases, 2, t_end=1.99)
    expected = ((t > 0.47) & (t <= 0.5)) | ((t >= 1.0) & (t < 1.03)) | ((t > 1.47) & (t <= 1.5))
    np.testing.assert_array_equal(ends[:, 0], expected)
    # the start (already down) and a stance lasting past the end have no ends
    assert not ends[:, 1].any()


def test_stance_intervals_are_the_runs_of_the_stance_table():
    t = np.arange(6) * 0.5
    stance = np.array([[1, 0], [1, 0], [0, 1], [1, 1], [1, 1], [1, 0]], dtype=bool)
    runs = stance_intervals(t, stance)
    assert runs[0] == [(0.0, 1.0), (1.5, 1.0)]
    assert runs[1] == [(1.0, 1.5)]


# --- bad input -----------------------------------------------------------------------------


def test_bad_arguments_are_one_line_hexapose_errors(tmp_path, solver):
    robot = Robot.default()
    p = standing_plan(robot, duration=0.2)
    with pytest.raises(HexaposeError, match="unknown correction"):
        run_walk(robot, p, corrections=["rollin"], out=tmp_path / "a", progress=False)
    with pytest.raises(HexaposeError, match="not both"):
        run_walk(robot, p, out=tmp_path / "b", progress=False, gait="wave")
    with pytest.raises(HexaposeError, match="whole number"):
        run_walk(robot, standing_plan(robot, 0.2, rate=300.0), out=tmp_path / "c", progress=False)
    with pytest.raises(HexaposeError, match="shape"):
        run_walk(robot, dataclasses.replace(p, stance=p.stance[:, :4]), out=tmp_path / "d", progress=False)
    assert not (tmp_path / "a").exists() and not (tmp_path / "c").exists()


# --- the command line ----------------------------------------------------------------------


def _parse(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers(dest="command"))
    return parser.parse_args(argv)


def test_the_papers_scenario_becomes_the_posture_change_of_the_walk():
    robot = Robot.default()
    posture = posture_from_scenario(robot, default_scenario())
    goal = posture.goal
    np.testing.assert_allclose(goal.position, [0.0, 0.0, 0.22], atol=1e-12)
    np.testing.assert_allclose(goal.euler("paper", degrees=True), [5.0, 8.0, 5.0], atol=1e-9)
    assert posture.duration == 4.0 and posture.start_time == 0.0
    assert (posture.profile, posture.rotation) == ("linear", "paper_euler")


def test_walk_arguments_from_the_command_line():
    robot = Robot.default()
    args = _parse(["walk", "--gait", "ripple", "--distance", "0.3", "--speed", "0.06", "--turn", "10"])
    kwargs = walk_arguments(args, robot, None)
    assert kwargs["gait"] == "ripple"
    assert kwargs["distance"] == pytest.approx(0.3) and "duration" not in kwargs
    assert kwargs["velocity"] == pytest.approx((0.06, 0.0, math.radians(10.0)))
    assert walk_arguments(_parse(["walk"]), robot, None)["duration"] == 4.0
    with pytest.raises(SystemExit):
        _parse(["walk", "--distance", "1", "--duration", "2"])


def test_the_gait_settings_of_the_command_line_reach_plan_walk():
    robot = Robot.default()
    args = _parse(["walk", "--gait", "wave", "--speed", "0.02", "--sideways", "-0.01", "--cycle-time", "1.5",
                   "--step-height", "0.02", "--duty", "0.9", "--duration", "5"])
    kwargs = walk_arguments(args, robot, None)
    assert kwargs["velocity"] == pytest.approx((0.02, -0.01, 0.0))
    assert (kwargs["cycle_time"], kwargs["step_height"], kwargs["duty"]) == (1.5, 0.02, 0.9)
    plan_ = walk_module.plan_walk(robot, rate=250.0, **kwargs)
    assert (plan_.cycle_time, plan_.step_height, plan_.duty) == (1.5, 0.02, 0.9)
    defaults = walk_arguments(_parse(["walk"]), robot, None)
    assert (defaults["cycle_time"], defaults["step_height"]) == (1.0, 0.03) and "duty" not in defaults
    for bad in (["--duty", "1"], ["--duty", "0"], ["--cycle-time", "0"], ["--step-height", "-0.01"],
                ["--sideways", "nan"]):
        with pytest.raises(SystemExit):
            _parse(["walk", *bad])


@pytest.mark.parametrize("argv, words", [
    (["--duration", "1"], ["does not move", "duration above 1 s", "e.g. 3 s"]),
    (["--duration", "0.5"], ["does not move"]),
    (["--speed", "0"], ["nothing to walk"]),
    (["--duty", "0.3"], ["duty factor in [0.5, 1)"]),
    (["--gait", "wave", "--speed", "0.2"], ["more than the legs allow", "a lower speed passes: 21%"]),
    (["--sideways", "0.5"], ["more than the legs allow", "a lower speed passes"]),
    (["--cycle-time", "0.001"], ["less than two control periods", "give cycle_time >= 0.004 s"]),
])
def test_walks_that_cannot_be_done_exit_2_before_any_simulation(capsys, tmp_path, argv, words):
    from hexapose.cli import main

    status = main(["walk", "--no-progress", "--out", str(tmp_path / "run"), *argv])
    out, err = capsys.readouterr()
    assert status == 2 and out == "" and err.startswith("hexapose: error: ") and err.count("\n") == 1, err
    for word in words:
        assert word in err, (word, err)
    assert not (tmp_path / "run").exists()


def test_run_folders_of_a_robot_named_with_a_slash_stay_one_folder(tmp_path, monkeypatch):
    from hexapose.experiment.runner import _default_out as experiment_out
    from hexapose.files import folder_name_part
    from hexapose.walking.runner import _default_out as walk_out

    assert folder_name_part("a/b") == "a_b" and folder_name_part("..") == "_"
    assert folder_name_part("my robot (v2)") == "my_robot_v2_"
    robot = Robot(dataclasses.replace(Robot.default().spec, name="a/../b"))
    monkeypatch.chdir(tmp_path)
    for out in (walk_out(robot, "tripod"), experiment_out(default_scenario(), robot)):
        assert out.parent == pathlib.Path("runs") and "/" not in out.name, out


# --- with the planner ----------------------------------------------------------------------


@needs_planner
def test_a_short_tripod_walk_moves_forward_about_the_planned_distance(tmp_path):
    result = run_walk(Robot.default(), out=tmp_path / "tripod", progress=False, gait="tripod",
                      velocity=(0.05, 0.0, 0.0), duration=2.0, settle=0.3, hold=0.3)
    planned = result.plan.positions[-1, 0] - result.plan.positions[0, 0]
    assert planned > 0.04   # 2 s at 0.05 m/s, less the ramps in and out (half a cycle each)
    for c, log in result.logs.items():
        moved = log.p_WB[-1, 0] - log.p_WB[0, 0]
        assert 0.7 * planned < moved < 1.3 * planned, (c, moved, planned)
        assert result.metrics["corrections"][c]["min_body_height_m"] > 0.2, c
        # the swing lifts the feet off at once and lands them in its last 5 %: a swinging
        # foot carries load in few samples (the former swing profile: about 11 %)
        swing_loaded = [v for v in result.metrics["corrections"][c]["contacts"]["swing_loaded_share_per_foot"].values()
                        if v is not None]
        assert np.mean(swing_loaded) < 0.06, (c, swing_loaded)


@needs_planner
def test_point_feet_walk_identically_with_every_correction(tmp_path):
    result = run_walk(Robot.packaged("paper-hexapod-point"), out=tmp_path / "point", progress=False,
                      gait="tripod", velocity=(0.05, 0.0, 0.0), duration=1.5, settle=0.3, hold=0.2)
    base = result.logs["none"]
    assert base.p_WB[-1, 0] - base.p_WB[0, 0] > 0.02   # it walked (1.5 s less the ramps), so agreement is not trivial
    for c, log in result.logs.items():
        np.testing.assert_allclose(log.q_cmd, base.q_cmd, rtol=0, atol=1e-12, err_msg=c)
        np.testing.assert_allclose(log.p_WB, base.p_WB, rtol=0, atol=1e-9, err_msg=c)
