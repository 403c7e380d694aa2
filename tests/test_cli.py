"""The `hexapose` command: its numbers are the library's, its files parse, and every bad
input ends with exit status 2 and one `hexapose: error:` line, never a traceback."""

from __future__ import annotations

import io
import json
import pathlib
import subprocess
import sys
import types
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

import hexapose
from hexapose import Pose, Robot, plan
from hexapose.cli import main
from hexapose.export import urdf_joint_names
from hexapose.robots import DEFAULT_ROBOT, packaged_robot_names, packaged_robot_path
from hexapose.scenarios import packaged_scenario_path

PAPER_GOAL = Pose.from_euler([0.0, 0.0, 0.22], [5.0, 8.0, 5.0], convention="paper", degrees=True)
PAPER_START = Pose.from_euler([0.0, 0.0, 0.29], [0.0, 0.0, 0.0], convention="paper", degrees=True)
ROBOT_TEXT = packaged_robot_path(DEFAULT_ROBOT).read_text(encoding="utf-8")
SCENARIO_TEXT = packaged_scenario_path("paper").read_text(encoding="utf-8")

# a short scenario of our own: no [start] (so the robot's stance), a ypr goal, min-jerk, slerp
SHORT_SCENARIO = """\
schema = 1
name = "short-ypr"

[goal]
position = [0.01, -0.005, 0.25]
attitude_deg = [4.0, -3.0, 2.0]
convention = "ypr"

[motion]
duration = 0.5
profile = "min_jerk"
rotation = "slerp"
control_rate = 100.0
settle = 0.1
hold = 0.1
corrections = ["none", "rolling"]
"""


def run(capsys, *argv: str) -> tuple[int, str, str]:
    """`main(argv)` in-process: (exit status, stdout, stderr)."""
    status = main(list(argv))
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def run_json(capsys, *argv: str) -> dict:
    status, out, err = run(capsys, *argv)
    assert status == 0, err
    return json.loads(out)


def assert_one_line_error(status: int, out: str, err: str) -> None:
    assert status == 2
    assert "Traceback" not in err and "Traceback" not in out
    assert err.startswith("hexapose: error: ")
    assert err.endswith("\n") and err.count("\n") == 1, repr(err)
    assert len(err.strip()) > len("hexapose: error: ") + 5  # says something


def robot_file_with_stance_height(tmp_path: pathlib.Path, z_m: float) -> pathlib.Path:
    """The default robot, standing at another height: a stance unlike the paper's start."""
    old = "body_position = [0.0, 0.0, 0.29]"
    assert old in ROBOT_TEXT
    path = tmp_path / "lower.toml"
    path.write_text(ROBOT_TEXT.replace(old, f"body_position = [0.0, 0.0, {z_m!r}]"), encoding="utf-8")
    return path


def read_plan_csv(text: str) -> tuple[list[str], list[str], np.ndarray]:
    """(comment lines, column names, values (N, columns))."""
    lines = text.splitlines()
    comments = [line for line in lines if line.startswith("#")]
    body = [line for line in lines if not line.startswith("#")]
    assert lines[: len(comments)] == comments, "comments come first"
    columns = body[0].split(",")
    values = np.array([[float(x) for x in line.split(",")] for line in body[1:]])
    return comments, columns, values


# solve ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("correction", hexapose.CORRECTIONS)
def test_solve_json_default_pose_is_the_robots_stance_and_equals_robot_solve(capsys, robot, correction):
    doc = run_json(capsys, "solve", "--json", "--correction", correction)
    expected_rad = robot.solve(robot.stance_pose, correction=correction)
    solution = doc["solutions"][correction]
    np.testing.assert_array_equal(solution["q_rad"], expected_rad)
    np.testing.assert_allclose(solution["q_deg"], np.degrees(expected_rad), rtol=0, atol=1e-12)
    assert list(doc["solutions"]) == [correction]
    assert doc["robot"] == DEFAULT_ROBOT
    assert doc["legs"] == list(robot.leg_names) and doc["joints"] == ["coxa", "femur", "tibia"]
    np.testing.assert_allclose(doc["pose"]["R_WB"], robot.stance_pose.rotation, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(doc["pose"]["position_m"], robot.stance_pose.position)


def test_solve_default_pose_is_each_robots_own_stance_and_the_papers_goal_is_given(capsys, tmp_path):
    text = (DEFAULT_ROBOT_TEXT := hexapose.Robot.default().spec.text).replace(
        "body_position = [0.0, 0.0, 0.29]", "body_position = [0.0, 0.0, 0.25]")
    assert text != DEFAULT_ROBOT_TEXT
    path = tmp_path / "lower.toml"
    path.write_text(text, encoding="utf-8")
    lower = hexapose.Robot.load(path)
    doc = run_json(capsys, "solve", "--json", "--robot", str(path), "--correction", "none")
    assert doc["pose"]["position_m"] == [0.0, 0.0, 0.25]
    np.testing.assert_array_equal(doc["solutions"]["none"]["q_rad"], lower.solve(lower.stance_pose))
    paper = run_json(capsys, "solve", "--json", "--correction", "none", "--position", "0", "0", "0.22",
                     "--attitude", "5", "8", "5")
    np.testing.assert_array_equal(paper["solutions"]["none"]["q_rad"],
                                  hexapose.Robot.default().solve(PAPER_GOAL))


def test_solve_error_names_the_pose_and_the_correction(capsys):
    status, out, err = run(capsys, "solve", "--position", "0", "0", "0.5", "--correction", "holonomic")
    assert status == 2 and out == ""
    assert err.startswith("hexapose: error: holonomic correction at pose 0.0000 0.0000 0.5000 m, "
                          "heading/roll/pitch 0.000 0.000 0.000 deg (as given): leg 1: target out of reach by"), err


def test_solve_json_given_pose_in_degrees_equals_robot_solve_of_that_pose(capsys, robot):
    doc = run_json(capsys, "solve", "--json", "--position", "0.01", "-0.02", "0.25",
                   "--attitude", "-3", "4", "2.5")
    pose = Pose.from_euler([0.01, -0.02, 0.25], [-3.0, 4.0, 2.5], convention="paper", degrees=True)
    assert list(doc["solutions"]) == list(hexapose.CORRECTIONS)  # default: all of them
    for correction, solution in doc["solutions"].items():
        expected = robot.solve(pose, correction=correction)
        np.testing.assert_array_equal(solution["q_rad"], expected)
        np.testing.assert_allclose(solution["q_deg"], np.degrees(expected), rtol=0, atol=1e-12)
    assert doc["pose"]["attitude_deg"] == [-3.0, 4.0, 2.5]
    np.testing.assert_allclose(doc["pose"]["attitude_rad"], np.radians([-3.0, 4.0, 2.5]))


def test_solve_convention_ypr_reads_the_same_numbers_as_yaw_pitch_roll(capsys, robot):
    angles = ["5", "8", "5"]
    paper = run_json(capsys, "solve", "--json", "--correction", "none", "--attitude", *angles)
    ypr = run_json(capsys, "solve", "--json", "--correction", "none", "--attitude", *angles,
                   "--convention", "ypr")
    q_paper = np.array(paper["solutions"]["none"]["q_rad"])
    q_ypr = np.array(ypr["solutions"]["none"]["q_rad"])
    # the two Euler sequences give different rotations, hence clearly different joints
    assert np.abs(q_paper - q_ypr).max() > np.radians(1.0)
    expected = robot.solve(Pose.from_euler([0, 0, 0.29], [5, 8, 5], convention="ypr", degrees=True))
    np.testing.assert_array_equal(q_ypr, expected)
    assert ypr["pose"]["convention"] == "ypr"


def test_solve_table_lists_every_leg_with_each_correction_in_degrees(capsys, robot):
    status, out, err = run(capsys, "solve", "--position", "0", "0", "0.22", "--attitude", "5", "8", "5")
    assert status == 0, err
    rows = [[cell.strip() for cell in line.split("│")[1:-1]] for line in out.splitlines()
            if line.startswith("│")]
    assert len(rows) == robot.n_legs * len(hexapose.CORRECTIONS)
    legs = [row[0] for row in rows if row[0]]
    assert legs == list(robot.leg_names)
    for k, row in enumerate(rows):
        leg = k // len(hexapose.CORRECTIONS)
        correction = hexapose.CORRECTIONS[k % len(hexapose.CORRECTIONS)]
        assert row[1] == correction
        q_deg = np.degrees(robot.solve(PAPER_GOAL, correction=correction)[leg])
        np.testing.assert_allclose([float(x) for x in row[2:5]], q_deg, rtol=0, atol=5.1e-5)
    assert "coxa (deg)" in out and "femur (deg)" in out and "tibia (deg)" in out
    status, out, err = run(capsys, "solve", "--correction", "none")  # the stance: coxae at 0
    assert status == 0 and "-0.0000" not in out and " 0.0000 " in out


def test_solve_robot_accepts_a_packaged_name_and_a_file_path(capsys, tmp_path):
    by_name = run_json(capsys, "solve", "--json", "--robot", "paper-hexapod-point")
    path = tmp_path / "my-robot.toml"
    path.write_text(packaged_robot_path("paper-hexapod-point").read_text(encoding="utf-8"),
                    encoding="utf-8")
    by_file = run_json(capsys, "solve", "--json", "--robot", str(path))
    assert by_name == by_file
    assert by_name["robot"] == "paper-hexapod-point"
    # point feet: every correction gives the tip on the foothold, the same joints
    q = [np.array(s["q_rad"]) for s in by_name["solutions"].values()]
    for other in q[1:]:
        np.testing.assert_allclose(other, q[0], rtol=0, atol=1e-9)
    # and the round-footed default robot's corrections do differ
    default = run_json(capsys, "solve", "--json")
    q_none = np.array(default["solutions"]["none"]["q_rad"])
    q_rolling = np.array(default["solutions"]["rolling"]["q_rad"])
    assert np.abs(q_none - q_rolling).max() > 1e-3


# plan ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("correction", ["none", "rolling"])
def test_plan_csv_has_header_comments_t_first_and_equals_solve_trajectory(capsys, robot, correction):
    rate = 50.0
    status, out, err = run(capsys, "plan", "--correction", correction, "--rate", "50")
    assert status == 0, err
    comments, columns, values = read_plan_csv(out)
    header = "\n".join(comments)
    assert f"hexapose {hexapose.__version__}" in header
    assert "robot: paper-hexapod" in header
    assert "scenario: paper" in header
    assert f"correction: {correction}" in header
    assert "units:" in header and "rad" in header and " s" in header
    assert columns == ["t", *robot.joint_names] and len(columns) == 1 + 18
    assert columns[1:4] == ["1.coxa", "1.femur", "1.tibia"] and columns[-1] == "6.tibia"
    duration = 4.0
    assert values.shape == (int(duration * rate) + 1, 19)
    assert values[0, 0] == 0.0 and values[-1, 0] == duration
    assert np.all(np.diff(values[:, 0]) > 0)
    # the paper scenario: linear profile, linear in the paper's Euler angles
    trajectory = plan(PAPER_START, PAPER_GOAL, duration, rate, profile="linear", rotation="paper_euler")
    expected = robot.solve_trajectory(trajectory, correction=correction)
    np.testing.assert_array_equal(values[:, 0], trajectory.times)
    np.testing.assert_array_equal(values[:, 1:], expected.reshape(len(trajectory), 18))


def test_plan_default_rate_is_the_scenarios_control_rate(capsys):
    status, out, err = run(capsys, "plan", "--correction", "none")
    assert status == 0, err
    _, _, values = read_plan_csv(out)
    assert values.shape == (4 * 1000 + 1, 19)  # paper.toml: 4 s at 1000 Hz
    np.testing.assert_allclose(values[:, 0], np.arange(4001) / 1000.0, rtol=0, atol=1e-12)


def test_plan_without_start_starts_from_the_robot_stance_and_reads_the_goal_convention(capsys, tmp_path):
    robot_path = robot_file_with_stance_height(tmp_path, 0.27)
    lower = Robot.load(robot_path)
    scenario_path = tmp_path / "short.toml"
    scenario_path.write_text(SHORT_SCENARIO, encoding="utf-8")
    status, out, err = run(capsys, "plan", "--robot", str(robot_path), "--scenario",
                           str(scenario_path), "--correction", "holonomic")
    assert status == 0, err
    comments, _, values = read_plan_csv(out)
    assert any("scenario: short-ypr" in line for line in comments)
    goal = Pose.from_euler([0.01, -0.005, 0.25], [4.0, -3.0, 2.0], convention="ypr", degrees=True)
    trajectory = plan(lower.stance_pose, goal, 0.5, 100.0, profile="min_jerk", rotation="slerp")
    np.testing.assert_array_equal(values[:, 1:], lower.solve_trajectory(
        trajectory, correction="holonomic").reshape(len(trajectory), -1))
    assert values.shape[0] == 51 and values[-1, 0] == 0.5
    # the first row is the stance (0.27 m), not the paper's 0.29 m start
    np.testing.assert_allclose(values[0, 1:], lower.solve(lower.stance_pose, correction="holonomic")
                               .ravel(), rtol=0, atol=1e-12)
    assert np.abs(values[0, 1:] - lower.solve(PAPER_START, correction="holonomic").ravel()).max() > 1e-3
    # and the last row is the goal read as yaw, pitch, roll
    np.testing.assert_allclose(values[-1, 1:], lower.solve(goal, correction="holonomic").ravel(),
                               rtol=0, atol=1e-12)


def test_plan_with_a_start_in_the_scenario_ignores_the_robot_stance(capsys, tmp_path):
    robot_path = robot_file_with_stance_height(tmp_path, 0.27)
    lower = Robot.load(robot_path)
    status, out, err = run(capsys, "plan", "--robot", str(robot_path), "--correction", "none",
                           "--rate", "10")
    assert status == 0, err
    _, _, values = read_plan_csv(out)
    np.testing.assert_allclose(values[0, 1:], lower.solve(PAPER_START).ravel(), rtol=0, atol=1e-12)


def test_plan_json_holds_the_same_trajectory_as_the_csv(capsys, tmp_path):
    csv_path = tmp_path / "plan.csv"
    json_path = tmp_path / "plan.json"
    status, out, err = run(capsys, "plan", "--rate", "20", "--out", str(csv_path))
    assert status == 0, err
    assert str(csv_path) in out
    status, _, err = run(capsys, "plan", "--rate", "20", "--json", "--out", str(json_path))
    assert status == 0, err
    doc = json.loads(json_path.read_text(encoding="utf-8"))
    assert {"robot", "scenario", "correction", "joint_names", "t", "q_rad"} <= set(doc)
    assert (doc["robot"], doc["scenario"], doc["correction"]) == ("paper-hexapod", "paper", "rolling")
    _, columns, values = read_plan_csv(csv_path.read_text(encoding="utf-8"))
    assert doc["joint_names"] == columns[1:]
    np.testing.assert_array_equal(doc["t"], values[:, 0])
    np.testing.assert_array_equal(doc["q_rad"], values[:, 1:])
    assert np.array(doc["q_rad"]).shape == (4 * 20 + 1, 18)


# export, robots ------------------------------------------------------------------------------


def test_export_urdf_is_xml_with_every_joint_of_the_robot(capsys, robot, tmp_path):
    status, out, err = run(capsys, "export", "urdf")
    assert status == 0, err
    root = ET.fromstring(out.split("\n", 1)[1] if out.startswith("<?xml") else out)
    assert root.tag == "robot" and root.get("name") == DEFAULT_ROBOT
    revolute = [j.get("name") for j in root.iter("joint") if j.get("type") == "revolute"]
    assert revolute == urdf_joint_names(robot.spec) and len(revolute) == 18
    path = tmp_path / "robot.urdf"
    status, _, err = run(capsys, "export", "urdf", "--robot", "paper-hexapod-cylinder", "--out", str(path))
    assert status == 0, err
    assert ET.parse(path).getroot().get("name") == "paper-hexapod-cylinder"


@pytest.mark.parametrize("name", packaged_robot_names())
def test_export_mjcf_loads_in_mujoco_with_one_actuator_per_joint(capsys, name):
    status, out, err = run(capsys, "export", "mjcf", "--robot", name)
    assert status == 0, err
    model = mujoco.MjModel.from_xml_string(out)
    assert model.nu == 18
    assert [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in range(model.nu)] == \
        urdf_joint_names(Robot.packaged(name).spec)


def test_robots_lists_every_packaged_robot_with_legs_foot_and_radius(capsys):
    status, out, err = run(capsys, "robots")
    assert status == 0, err
    for name in packaged_robot_names():
        assert name in out
    rows = {cells[0]: cells for cells in
            ([c.strip() for c in line.split("│")[1:-1]] for line in out.splitlines()
             if line.startswith("│")) if cells[0]}
    assert rows["paper-hexapod"][1:4] == ["6", "sphere", "10"]
    assert rows["paper-hexapod-point"][1:4] == ["6", "point", "0"]
    assert rows["paper-hexapod-cylinder"][1:4] == ["6", "cylinder", "10"]


def test_help_and_version_return_zero_without_raising(capsys):
    status, out, _ = run(capsys, "--help")
    assert status == 0
    for command in ("robots", "solve", "plan", "export", "experiment", "demo"):
        assert command in out
    status, out, _ = run(capsys, "--version")
    assert status == 0 and out.strip() == f"hexapose {hexapose.__version__}"


# bad input -----------------------------------------------------------------------------------


def _bad_cases(tmp: pathlib.Path, write_files: bool = True) -> dict[str, list[str]]:
    bad_robot = tmp / "bad-robot.toml"
    not_toml = tmp / "not-toml.toml"
    bad_scenario = tmp / "bad-scenario.toml"
    if write_files:
        bad_robot.write_text(ROBOT_TEXT.replace("femur_length = 0.12", "femur_length = -0.12", 1),
                             encoding="utf-8")
        not_toml.write_text("schema = = 1\n", encoding="utf-8")
        bad_scenario.write_text(SCENARIO_TEXT.replace("duration = 4.0", "duration = -4.0"),
                                encoding="utf-8")
    return {
        "unknown robot name": ["solve", "--robot", "no-such-robot"],
        "missing robot file": ["solve", "--robot", str(tmp / "missing.toml")],
        "robot file is a directory": ["solve", "--robot", str(tmp)],
        "invalid robot file": ["solve", "--robot", str(bad_robot)],
        "robot file not TOML": ["export", "urdf", "--robot", str(not_toml)],
        "unknown scenario name": ["plan", "--scenario", "no-such-scenario"],
        "missing scenario file": ["plan", "--scenario", str(tmp / "missing-scenario.toml")],
        "invalid scenario file": ["plan", "--scenario", str(bad_scenario)],
        "unreachable pose": ["solve", "--position", "0", "0", "0.9"],
        "joint limit": ["solve", "--attitude", "60", "0", "0"],
        "unknown correction": ["solve", "--correction", "magic"],
        "plan correction all": ["plan", "--correction", "all"],
        "unknown convention": ["solve", "--convention", "xyz"],
        "malformed number": ["solve", "--position", "0", "0", "abc"],
        "nan number": ["solve", "--attitude", "nan", "0", "0"],
        "too few numbers": ["solve", "--position", "0", "0"],
        "zero rate": ["plan", "--rate", "0"],
        "malformed rate": ["plan", "--rate", "fast"],
        "output folder missing": ["plan", "--rate", "10", "--out", str(tmp / "no" / "dir" / "p.csv")],
        "unknown export format": ["export", "sdf"],
        "sweep without =": ["experiment", "--sweep", "foot_radius"],
        "sweep without values": ["experiment", "--sweep", "foot_radius="],
        "sweep empty value": ["experiment", "--sweep", "foot_radius=0,,0.01"],
        "sweep bad key": ["experiment", "--sweep", "=0,1"],
        "sweep key with a space": ["experiment", "--sweep", "foot radius=0,0.01"],
        "sweep repeated value": ["experiment", "--sweep", "foot_radius=0,0"],
        "unknown correction in list": ["experiment", "--corrections", "none,magic"],
        "repeated correction in list": ["experiment", "--corrections", "none,none"],
        "experiment unknown robot": ["experiment", "--robot", "no-such-robot"],
        "one seed": ["experiment", "--seeds", "1"],
        "seeds not a number": ["experiment", "--seeds", "many"],
        "two sweeps without seeds": ["experiment", "--sweep", "foot_radius=0,0.01", "--sweep", "servo_kp=200,1000"],
        "no command": [],
        "unknown command": ["fly"],
    }


BAD_CASE_NAMES = list(_bad_cases(pathlib.Path("unused"), write_files=False))


@pytest.mark.parametrize("case", BAD_CASE_NAMES)
def test_bad_input_exits_2_with_one_error_line_and_no_traceback(capsys, tmp_path, case):
    argv = _bad_cases(tmp_path)[case]
    status, out, err = run(capsys, *argv)
    assert_one_line_error(status, out, err)
    assert out == ""


def test_error_lines_say_what_is_wrong(capsys, tmp_path):
    cases = _bad_cases(tmp_path)
    expectations = {
        "unknown robot name": ["no-such-robot", "paper-hexapod"],
        "missing robot file": ["missing.toml", "not found"],
        "invalid robot file": ["bad-robot.toml", "femur_length"],
        "invalid scenario file": ["bad-scenario.toml", "motion.duration"],
        "unknown scenario name": ["no-such-scenario", "paper"],
        "unreachable pose": ["reach"],
        "joint limit": ["limit"],
        "malformed number": ["--position", "abc"],
        "sweep without =": ["--sweep", "KEY=V1,V2"],
        "one seed": ["--seeds", ">= 2"],
        "two sweeps without seeds": ["--seeds"],
    }
    for case, words in expectations.items():
        status, _, err = run(capsys, *cases[case])
        assert status == 2
        for word in words:
            assert word in err, (case, err)


# experiment and demo (hexapose.experiment is another module; a stand-in records the call) -----


class FakeExperiment:
    """Stands in for `hexapose.experiment`: records `run`'s arguments, writes a run folder."""

    def __init__(self, tmp: pathlib.Path, figures: tuple[str, ...] = ("attitude.png", "snapshots.png")):
        self.calls: list[dict] = []
        self.tmp = tmp
        self.figures = figures

    def module(self) -> types.ModuleType:
        module = types.ModuleType("hexapose.experiment")
        module.run = self.run  # type: ignore[attr-defined]
        return module

    def run(self, *, robot, scenario, out, sweep, corrections, progress, **seeds):
        self.calls.append(dict(robot=robot, scenario=scenario, out=out, sweep=sweep,
                               corrections=corrections, progress=progress, **seeds))
        folder = pathlib.Path(out) if out is not None else self.tmp / "runs" / "auto"
        folder.mkdir(parents=True, exist_ok=True)
        for name in self.figures:
            (folder / name).write_bytes(b"\x89PNG fake " + name.encode())
        return types.SimpleNamespace(out=folder, summary=lambda: "FAKE SUMMARY heading -55 %")


def test_experiment_passes_parsed_arguments_to_experiment_run(capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path)
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    scenario_path = tmp_path / "short.toml"
    scenario_path.write_text(SHORT_SCENARIO, encoding="utf-8")
    status, out, err = run(capsys, "experiment", "--robot", "paper-hexapod-point", "--scenario",
                           str(scenario_path), "--out", str(tmp_path / "run1"),
                           "--sweep", "foot_radius=0,0.005,0.01", "--corrections", "none,rolling",
                           "--no-progress")
    assert status == 0, err
    (call,) = fake.calls
    assert isinstance(call["robot"], Robot) and call["robot"].name == "paper-hexapod-point"
    assert isinstance(call["scenario"], hexapose.scenario.Scenario)
    assert call["scenario"].name == "short-ypr"
    assert call["out"] == tmp_path / "run1"
    assert call["sweep"] == ("foot_radius", ["0", "0.005", "0.01"])
    assert call["corrections"] == ["none", "rolling"]
    assert call["progress"] is False
    assert "FAKE SUMMARY" in out and str(tmp_path / "run1") in out


def test_experiment_seeds_pass_the_count_and_every_sweep_as_the_grid(capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path)
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    status, _, err = run(capsys, "experiment", "--scenario", "paper-hardware", "--seeds", "20",
                         "--sweep", "foot_radius=0.005,0.01", "--sweep", "servo_kp=200,1000")
    assert status == 0, err
    (call,) = fake.calls
    assert call["scenario"].name == "paper-hardware" and call["seeds"] == 20 and call["sweep"] is None
    assert call["grid"] == [("foot_radius", ["0.005", "0.01"]), ("servo_kp", ["200", "1000"])]


def test_experiment_defaults_are_the_default_robot_and_paper_scenario(capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path)
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    status, _, err = run(capsys, "experiment", "--sweep", "profile=linear,min_jerk",
                         "--corrections", "all")
    assert status == 0, err
    (call,) = fake.calls
    assert call["robot"].name == DEFAULT_ROBOT and call["scenario"].name == "paper"
    assert call["out"] is None and call["progress"] is True
    assert call["sweep"] == ("profile", ["linear", "min_jerk"])
    assert call["corrections"] == list(hexapose.CORRECTIONS)


def test_experiment_without_the_experiment_module_fails_in_one_line(capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "hexapose.experiment", None)  # import fails
    status, out, err = run(capsys, "experiment")
    assert status == 1
    assert err.startswith("hexapose: error: ") and err.count("\n") == 1 and "Traceback" not in err


def test_demo_runs_the_defaults_into_runs_demo_and_copies_figures_to_docs_images(
        capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path)
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    monkeypatch.chdir(tmp_path)
    (tmp_path / "docs").mkdir()
    status, out, err = run(capsys, "demo")
    assert status == 0, err
    (call,) = fake.calls
    assert call["robot"].name == DEFAULT_ROBOT and call["scenario"].name == "paper"
    assert call["out"] == pathlib.Path("runs") / "demo"
    assert call["sweep"] is None and call["corrections"] is None
    for name in ("attitude.png", "snapshots.png"):
        copied = tmp_path / "docs" / "images" / name
        assert copied.read_bytes() == (tmp_path / "runs" / "demo" / name).read_bytes()
    assert "FAKE SUMMARY" in out


def test_demo_without_a_docs_folder_copies_nothing(capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path)
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    monkeypatch.chdir(tmp_path)
    status, out, err = run(capsys, "demo", "--out", "elsewhere")
    assert status == 0, err
    assert fake.calls[0]["out"] == pathlib.Path("elsewhere")
    assert not (tmp_path / "docs").exists()
    assert "FAKE SUMMARY" in out


def test_demo_fails_in_one_line_when_the_run_wrote_no_figures(capsys, tmp_path, monkeypatch):
    fake = FakeExperiment(tmp_path, figures=("attitude.png",))
    monkeypatch.setitem(sys.modules, "hexapose.experiment", fake.module())
    monkeypatch.chdir(tmp_path)
    (tmp_path / "docs").mkdir()
    status, _, err = run(capsys, "demo")
    assert status == 1
    assert "snapshots.png" in err and err.count("\n") == 1 and "Traceback" not in err


def test_experiment_end_to_end_writes_a_run_folder(capsys, tmp_path):
    pytest.importorskip("hexapose.experiment")
    scenario_path = tmp_path / "short.toml"
    scenario_path.write_text(SHORT_SCENARIO.replace("control_rate = 100.0", "control_rate = 500.0"),
                             encoding="utf-8")
    out_dir = tmp_path / "run"
    status, out, err = run(capsys, "experiment", "--scenario", str(scenario_path), "--out",
                           str(out_dir), "--corrections", "none,rolling", "--no-progress")
    assert status == 0, err
    assert out_dir.is_dir() and any(out_dir.iterdir())
    assert out.strip()


# the installed entry points ------------------------------------------------------------------


def _console_script() -> pathlib.Path:
    script = pathlib.Path(sys.executable).parent / "hexapose"
    if not script.exists():
        pytest.skip("the hexapose console script is not installed next to this python")
    return script


def test_installed_console_script_solves_like_the_library(robot):
    result = subprocess.run([str(_console_script()), "solve", "--json", "--correction", "paper",
                             "--position", "0", "0", "0.22", "--attitude", "5", "8", "5"],
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stderr
    doc = json.load(io.StringIO(result.stdout))
    np.testing.assert_array_equal(doc["solutions"]["paper"]["q_rad"],
                                  robot.solve(PAPER_GOAL, correction="paper"))


def test_installed_console_script_reports_bad_input_in_one_line_with_status_2():
    result = subprocess.run([str(_console_script()), "solve", "--robot", "no-such-robot"],
                            capture_output=True, text=True, timeout=120, check=False)
    assert_one_line_error(result.returncode, result.stdout, result.stderr)


def test_python_dash_m_hexapose_runs_the_cli():
    result = subprocess.run([sys.executable, "-m", "hexapose", "--version"],
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"hexapose {hexapose.__version__}"


class _ClosedPipe(io.StringIO):
    """A stdout whose reader has gone away, as with `hexapose plan | head`."""

    def write(self, text: str) -> int:
        raise BrokenPipeError(32, "Broken pipe")


def test_a_closed_stdout_pipe_ends_quietly_without_a_traceback(capsys, monkeypatch):
    monkeypatch.setattr(sys, "stdout", _ClosedPipe())
    status = main(["plan", "--rate", "10"])
    err = capsys.readouterr().err
    assert status == 1
    assert err == ""
