"""The real-time loop's supervisor (drive/supervisor.py; issue 16, item 3): each rule on synthetic
measurement sequences, its settings and the robot file's [supervisor] table, the loop's stop
path, and closed through the simulated robot (a 4 cm step, a slope too steep to level) and the
virtual robot over its serial links (a fall seen by the sensor)."""

from __future__ import annotations

import json
import math
import re
import threading

import numpy as np
import pytest

from hexapose import Controller, Pose, Robot
from hexapose.cli import main
from hexapose.options import EXIT_SUPERVISOR
from hexapose.runtime import SimBody
from hexapose.drive.job import DriveSettings, drive
from hexapose.runtime.loop import run_loop
from hexapose.runtime.stops import STOP_CODES, SUPERVISOR_STOPS, StopSignals
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.runtime.supervisor import (SUPERVISOR_CODES, Commanded, Measurement, Supervisor,
                                       SupervisorSettings)
from hexapose.errors import HexaposeError
from hexapose.hardware.log import EventLog
from hexapose.robot_file import RobotFileError, parse_robot_toml
from hexapose.robots import DEFAULT_ROBOT, packaged_robot_path
from hexapose.sim.ground import GroundSettings

from cue_body import CueBody

RATE = 200.0
DT = 1.0 / RATE
LEVEL = np.eye(3)


def _R(roll_deg: float = 0.0, pitch_deg: float = 0.0, heading_deg: float = 0.0) -> np.ndarray:
    return Pose.from_euler(np.zeros(3), [heading_deg, roll_deg, pitch_deg], "paper", degrees=True).rotation


def _run(sup: Supervisor, seconds: float, cmd, meas, t0: float = 0.0):
    """Tick `sup` at RATE for `seconds` from t0 with `cmd(t)` and `meas(t)`: (the trip or None,
    the time after the last tick)."""
    n = int(round(seconds * RATE))
    for k in range(n):
        t = t0 + k * DT
        trip = sup.check(t, cmd(t), meas(t))
        if trip is not None:
            return trip, t
    return None, t0 + n * DT


def _level_cmd(**kw):
    return lambda t: Commanded(R_WB=LEVEL, **kw)


# --- fell ----------------------------------------------------------------------------------------


def test_a_tilt_beyond_the_margin_for_less_than_the_debounce_does_not_stop_and_for_longer_does():
    s = SupervisorSettings()
    sup = Supervisor(s)
    # level, then 20 deg for 0.2 s (< 0.25 s debounce), then level again: no stop
    trip, t = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=_R(20.0) if 0.5 <= t < 0.7 else LEVEL))
    assert trip is None
    # 20 deg from then on: a stop once it has held the debounce, not before
    trip, t_trip = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=_R(20.0)), t0=t)
    assert trip is not None and trip.code == "fell" and trip.code in STOP_CODES
    assert t_trip - t == pytest.approx(s.debounce_s, abs=DT + 1e-9)
    assert "fell:" in trip.reason and "20.0 deg from its commanded attitude" in trip.reason
    assert trip.details["tilt_error_deg"] == pytest.approx(20.0, abs=1e-6)


def test_a_tilt_within_the_margin_never_stops():
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 2.0, _level_cmd(), lambda t: Measurement(attitude=LEVEL))
    trip, _ = _run(sup, 10.0, _level_cmd(), lambda t: Measurement(attitude=_R(0.0, 14.0)), t0=2.0)
    assert trip is None
    assert sup.worst["tilt_error_deg"] == pytest.approx(14.0, abs=1e-6)


def test_a_commanded_tilt_is_not_a_fall_and_the_heading_does_not_matter():
    sup = Supervisor(SupervisorSettings())
    # the controller tilts the body 25 deg (roll) at 10 deg/s and the body follows, turned about
    # its heading by 90 deg (the sensor's own heading zero)
    cmd = lambda t: Commanded(R_WB=_R(min(25.0, 10.0 * t)))  # noqa: E731
    trip, _ = _run(sup, 4.0, cmd, lambda t: Measurement(attitude=_R(min(25.0, 10.0 * t), heading_deg=90.0)))
    assert trip is None and sup.worst["tilt_error_deg"] < 1e-6
    # commanded 25 deg, measured level: that is 25 deg from the command
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 1.0, lambda t: Commanded(R_WB=_R(25.0) if t > 0.1 else LEVEL),
                   lambda t: Measurement(attitude=LEVEL))
    assert trip is not None and trip.code == "fell"


def test_starting_on_a_slope_is_not_a_fall_levelled_or_open_loop():
    # the body starts 20 deg nose up (standing on a 20 deg slope): open loop the controller takes
    # its W as level (its estimate of up +z), so the command is 20 deg off gravity; where the legs
    # hold it is the start's own tilt: not a fall
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 3.0, lambda t: Commanded(R_WB=LEVEL, up_W=np.array([0.0, 0.0, 1.0])),
                   lambda t: Measurement(attitude=_R(0.0, -20.0)))
    assert trip is None and sup.start_tilt_deg == pytest.approx(20.0, abs=1e-6)
    # ... but a body that then turns away from its legs by 25 deg has fallen
    trip, _ = _run(sup, 1.0, lambda t: Commanded(R_WB=LEVEL), lambda t: Measurement(attitude=_R(25.0, -20.0)),
                   t0=3.0)
    assert trip is not None and trip.code == "fell"


def test_a_body_that_starts_beyond_any_standing_tilt_is_stopped_at_once():
    sup = Supervisor(SupervisorSettings())
    trip = sup.check(0.0, Commanded(R_WB=LEVEL), Measurement(attitude=_R(170.0)))  # upside down
    assert trip is not None and trip.code == "fell" and "started 170 deg" in trip.reason


def test_a_non_finite_attitude_is_no_measurement_for_the_supervisor():
    sup = Supervisor(SupervisorSettings())
    nan = np.full((3, 3), np.nan)
    trip, _ = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=nan))
    assert trip is None and sup.up_W is None  # and it takes no reference from it


# --- dropped -------------------------------------------------------------------------------------


def test_a_body_below_its_height_by_more_than_the_margin_for_the_debounce_is_dropped():
    s = SupervisorSettings()
    cmd = lambda t: Commanded(height=0.29)  # noqa: E731
    sup = Supervisor(s)
    trip, _ = _run(sup, 5.0, cmd, lambda t: Measurement(height=0.29 - 0.04))  # 4 cm: a step, not a drop
    assert trip is None
    trip, _ = _run(sup, 1.0, cmd, lambda t: Measurement(height=0.29 - 0.06 if t < 5.2 else 0.29), t0=5.0)
    assert trip is None  # 6 cm for 0.2 s: within the debounce
    trip, t = _run(sup, 1.0, cmd, lambda t: Measurement(height=0.29 - 0.06), t0=6.0)
    assert trip is not None and trip.code == "dropped" and t - 6.0 == pytest.approx(s.debounce_s, abs=DT + 1e-9)
    assert "60 mm below its commanded 290 mm" in trip.reason


# --- unloaded ------------------------------------------------------------------------------------


def _loads(n_loaded: int) -> np.ndarray:
    return np.array([10.0] * n_loaded + [0.0] * (6 - n_loaded))


def test_fewer_feet_loaded_than_the_gait_needs_for_longer_than_a_hand_over_is_unloaded():
    s = SupervisorSettings()
    sup = Supervisor(s)
    # a tripod's hand-overs: two feet loaded for 0.1 s every 0.5 s, for 5 s: walking
    trip, _ = _run(sup, 5.0, lambda t: Commanded(needed_feet=3),
                   lambda t: Measurement(loads=_loads(2 if (t % 0.5) < 0.1 else 3)))
    assert trip is None
    # three feet in stance but NaN loads count as none
    trip, t = _run(sup, 1.0, lambda t: Commanded(needed_feet=3),
                   lambda t: Measurement(loads=np.array([10.0, 10.0, np.nan, 0.0, 0.0, 0.0])), t0=5.0)
    assert trip is not None and trip.code == "unloaded" and t - 5.0 > s.handover_s
    assert "2 of 6 feet carry load (the gait needs 3)" in trip.reason


def test_the_feet_needed_follow_the_gait_stance_when_fewer_than_three():
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 2.0, lambda t: Commanded(needed_feet=2), lambda t: Measurement(loads=_loads(2)))
    assert trip is None


# --- stuck ---------------------------------------------------------------------------------------


def test_a_commanded_motion_the_body_does_not_follow_is_stuck_after_the_window():
    s = SupervisorSettings()
    sup = Supervisor(s)
    cmd = lambda t: Commanded(speed=0.05, position=np.array([0.05 * t, 0.0]))  # noqa: E731
    # the body follows at 80 % of the speed: progress
    trip, _ = _run(sup, 6.0, cmd, lambda t: Measurement(position=np.array([0.04 * t, 0.0])))
    assert trip is None
    # then it stops where it is while the command goes on
    trip, t = _run(sup, 5.0, cmd, lambda t: Measurement(position=np.array([0.24, 0.0])), t0=6.0)
    assert trip is not None and trip.code == "stuck" and "the body moved" in trip.reason
    # the window still holds some of the walk: stuck once the progress in it fell below the share
    assert 6.0 < t < 6.0 + s.stuck_s + DT


def test_no_motion_commanded_or_too_little_to_judge_is_never_stuck():
    sup = Supervisor(SupervisorSettings())
    frozen = lambda t: Measurement(position=np.zeros(2))  # noqa: E731
    trip, _ = _run(sup, 10.0, lambda t: Commanded(speed=0.0, position=np.zeros(2)), frozen)
    assert trip is None
    trip, _ = _run(sup, 10.0, lambda t: Commanded(speed=0.005, position=np.zeros(2)), frozen, t0=10.0)
    assert trip is None  # 15 mm in 3 s: below stuck_distance


def test_without_a_measured_position_the_controllers_own_progress_is_judged():
    # no measured position (a real robot): the source's own body is judged against its speed
    sup = Supervisor(SupervisorSettings(), unmeasured={"position": "a real robot"})
    trip, _ = _run(sup, 5.0, lambda t: Commanded(speed=0.05, position=np.array([0.1, 0.0])),
                   lambda t: Measurement(attitude=LEVEL))
    assert trip is not None and trip.code == "stuck" and "the controller's body moved" in trip.reason


def test_a_levelling_error_that_does_not_close_is_stuck_but_not_while_at_the_bound():
    s = SupervisorSettings()
    sup = Supervisor(s)
    at_bound = lambda t: Commanded(levelling_error=math.radians(10.0), levelling_at_bound=True)  # noqa: E731
    # at the bound the error is the bound's (its own rule): 1.9 s there is neither
    trip, _ = _run(sup, 1.9, at_bound, lambda t: Measurement())
    assert trip is None
    inside = lambda t: Commanded(levelling_error=math.radians(10.0), levelling_at_bound=False)  # noqa: E731
    trip, t = _run(sup, 5.0, inside, lambda t: Measurement(), t0=1.9)
    assert trip is not None and trip.code == "stuck" and "levelling error" in trip.reason
    assert t - 1.9 == pytest.approx(s.stuck_s, abs=DT + 1e-9)


# --- levelling_bound -----------------------------------------------------------------------------


def test_levelling_at_its_bound_for_the_set_time_stops_and_a_shorter_spell_does_not():
    s = SupervisorSettings()
    sup = Supervisor(s)
    trip, t = _run(sup, 3.0, lambda t: Commanded(levelling_at_bound=t < s.levelling_bound_s - 0.1),
                   lambda t: Measurement())
    assert trip is None
    trip, t = _run(sup, 3.0, lambda t: Commanded(levelling_at_bound=True), lambda t: Measurement(), t0=3.0)
    assert trip is not None and trip.code == "levelling_bound"
    assert t - 3.0 == pytest.approx(s.levelling_bound_s, abs=DT + 1e-9)


def test_when_two_rules_trip_at_one_tick_the_first_of_the_codes_is_named():
    sup = Supervisor(SupervisorSettings(debounce_s=0.0, levelling_bound_s=0.0))
    sup.check(0.0, Commanded(R_WB=LEVEL), Measurement(attitude=LEVEL))
    trip = sup.check(DT, Commanded(R_WB=LEVEL, levelling_at_bound=True), Measurement(attitude=_R(30.0)))
    assert trip.code == "fell" == SUPERVISOR_CODES[0]


# --- what is guarded, the settings, the robot file -----------------------------------------------


def test_a_rule_whose_input_is_not_measured_is_not_checked_and_says_why():
    sup = Supervisor(SupervisorSettings(),
                     unmeasured={"height": "a real robot does not measure its height", "loads": "not read"},
                     uncommanded={"levelling": "--no-level"})
    assert sup.guarded == ("fell", "stuck")
    assert sup.not_checked == {"dropped": "a real robot does not measure its height", "unloaded": "not read",
                               "levelling_bound": "--no-level"}
    assert "not dropped (a real robot does not measure its height)" in sup.line()


def test_the_supervisors_codes_are_stop_codes_of_the_loop_and_of_run():
    from hexapose.run import STOP_CODES as RUN_CODES

    assert SUPERVISOR_STOPS == SUPERVISOR_CODES and set(SUPERVISOR_CODES) <= set(STOP_CODES)
    assert "fell" in RUN_CODES  # the only rule a planned run on a real robot can check


@pytest.mark.parametrize("field, value, words", [
    ("tilt_margin", math.radians(90.0), "tilt_margin_deg must be in [1, 60] deg"),
    ("debounce_s", 1e308, "debounce_s must be in [0, 2] s"),
    ("handover_s", float("nan"), "handover_s must be in [0.01, 2] s"),
    ("levelling_bound_s", -1.0, "levelling_bound_s must be in [0, 60] s"),
    ("stuck_progress", True, "stuck_progress must be in [0.01, 1]"),
])
def test_a_setting_outside_its_range_is_refused_with_the_range(field, value, words):
    with pytest.raises(HexaposeError, match=re.escape(words)):
        SupervisorSettings(**{field: value})


BASE = packaged_robot_path(DEFAULT_ROBOT).read_text()


def test_every_robot_file_key_sets_one_setting_and_has_a_range():
    import dataclasses

    from hexapose.limits import SUPERVISOR_RANGES
    from hexapose.robot_file import SUPERVISOR_KEYS

    assert {name for name, _f, _u in SUPERVISOR_KEYS.values()} == {
        f.name for f in dataclasses.fields(SupervisorSettings)}
    assert set(SUPERVISOR_KEYS) == set(SUPERVISOR_RANGES)
    # every default inside its range (the defaults load)
    for key, value in SupervisorSettings().as_file_keys().items():
        lo, hi = SUPERVISOR_RANGES[key]
        assert lo <= value <= hi, key


def test_the_robot_files_supervisor_table_sets_the_thresholds_in_si():
    spec = parse_robot_toml(BASE + "\n[supervisor]\ntilt_margin_deg = 20.0\nhandover_s = 0.3\nstuck_s = 5\n", "my.toml")
    s = SupervisorSettings.of(Robot(spec))
    assert s.tilt_margin == math.radians(20.0) and s.handover_s == 0.3 and s.stuck_s == 5.0
    assert s.debounce_s == SupervisorSettings().debounce_s  # unset keys keep the default
    assert s.as_file_keys()["tilt_margin_deg"] == pytest.approx(20.0)


@pytest.mark.parametrize("table, words", [
    ("tilt_margin_deg = 1e308", "supervisor.tilt_margin_deg: 1e+308 deg is outside the plausible range 1 to 60 deg"),
    ("debounce_s = -0.1", "supervisor.debounce_s: -0.1 s is outside the plausible range 0 to 2 s"),
    ("stuck_s = nan", "supervisor.stuck_s"),
    ("tilt_margin = 15", "tilt_margin"),
    ("drop_margin = \"5 cm\"", "supervisor.drop_margin"),
])
def test_a_bad_supervisor_table_is_refused_at_load_naming_the_key(table, words):
    with pytest.raises(RobotFileError, match=re.escape(words)):
        parse_robot_toml(BASE + f"\n[supervisor]\n{table}\n", "my.toml")


def test_the_packaged_robot_files_commented_table_is_the_defaults():
    # the table the packaged file documents, uncommented, loads and is SupervisorSettings()
    lines = BASE.splitlines()
    start = lines.index("# [supervisor]")
    table = ["[supervisor]"]
    for line in lines[start + 1:]:
        if not line.startswith("# ") or "=" not in line:
            break
        table.append(line[2:].split("#")[0].strip())
    assert len(table) == 1 + 9, table
    spec = parse_robot_toml(BASE + "\n" + "\n".join(table) + "\n", "uncommented.toml")
    assert SupervisorSettings.of(Robot(spec)) == SupervisorSettings()


# --- in the loop ---------------------------------------------------------------------------------


class TiltedCueBody(CueBody):
    """A stand-in body whose attitude sensor reports `tilt_deg` of roll from target `at` on."""

    def __init__(self, at: int, tilt_deg: float) -> None:
        super().__init__()
        self.at_k, self.tilt = at, tilt_deg

    unmeasured = {"height": "stand-in", "loads": "stand-in", "position": "stand-in"}

    def measure(self):
        k = self.sent[-1][0] if self.sent else -1
        return Measurement(attitude=_R(self.tilt if k >= self.at_k else 0.0))


def test_a_trip_stops_the_loop_through_the_bodys_stop_with_its_code_in_the_events(robot, tmp_path):
    from hexapose.hardware.settings import RunSettings
    from hexapose.run import prepare
    from hexapose.runtime.sources import TrajectorySource
    from hexapose.scenario import parse_scenario_toml
    import pathlib

    scenario = parse_scenario_toml((pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text(), "s")
    prepared = prepare(robot, scenario, RunSettings(servo="dynamixel2", servo_port="unused"))
    rate = scenario.motion.control_rate
    source = TrajectorySource(prepared.trajectory.times, prepared.q, prepared.commands.device, rate, 0, 0,
                              tmp_path, robot.joint_names, rotations=prepared.trajectory.rotations)
    body = TiltedCueBody(at=10, tilt_deg=40.0)
    events = EventLog(tmp_path / "events.jsonl")
    sup = Supervisor(SupervisorSettings(), body.unmeasured, source.uncommanded)
    assert sup.guarded == ("fell",)  # a plan on a body that measures its attitude only
    with StopSignals() as signals:
        end = run_loop(source, body, events, signals, overrun_s=None, supervisor=sup)
    events.close()
    assert end.stop.code == "fell" and body.stopped_with == "fell"
    debounce_ticks = int(round(SupervisorSettings().debounce_s * rate))
    # stopped once the tilt held the debounce (a tick more when the plan's times round below it)
    assert 10 + debounce_ticks + 1 <= end.n_sent <= 10 + debounce_ticks + 2
    lines = [json.loads(x) for x in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert lines[-2]["event"] == "supervisor" and lines[-2]["code"] == "fell"
    assert lines[-1]["event"] == "stop" and lines[-1]["code"] == "fell" and lines[-1]["reason"].startswith("fell:")


# --- closed through the simulated robot, in simulated time ---------------------------------------

STEP_WALK = """
[[command]]
t = 0.0
velocity = [0.0, 0.0, 0.0]
[[command]]
t = 0.5
velocity = [0.05, 0.0, 0.0]
[[command]]
t = 20.5
velocity = [0.0, 0.0, 0.0]
"""
"""drive/ramp.py's walk: 0.5 s standing, 0.05 m/s for 20 s (1 m), then standing"""


def _columns(path):
    import csv

    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) if r[k] != "" else math.nan for r in rows]) for k in rows[0]}


def _drive_onto_a_step(tmp_path, height: float, *extra: str):
    script = tmp_path / "walk.toml"
    script.write_text(STEP_WALK)
    out = tmp_path / f"step-{height}"
    code = main(["drive", "--sim-time", "--commands", str(script), "--duration", "23.5", "--ledge-height",
                 str(height), "--ledge-start", "0.35", "--no-status", "--out", str(out), *extra])
    return code, out, json.loads((out / "run.json").read_text()), _columns(out / "attitude.csv")


def test_the_4cm_step_with_the_default_swing_ends_climbed_or_stopped_never_completed_tipped(tmp_path, capsys):
    # issue 16: walking onto a 4 cm step with the default 3 cm swing, the body pitched 24 deg
    # nose down and stayed stuck for 16 s, and the run ended "completed", exit 0
    code, out, run, att = _drive_onto_a_step(tmp_path, 0.04)
    tilt = np.maximum(np.abs(att["roll_deg"]), np.abs(att["pitch_deg"]))
    if run["code"] == "completed":  # climbed: on the step, level
        assert code == 0
        assert att["z_m"][-1] - att["z_m"][0] > 0.035 and tilt[-1] < 5.0
    else:
        assert run["code"] in ("fell", "stuck", "unloaded"), run["reason"]
        assert code == EXIT_SUPERVISOR == 3
        assert run["reason"].startswith(run["code"] + ":")
        assert run["supervisor"]["tripped"]["code"] == run["code"]
        assert "drive stopped: " + run["code"] in capsys.readouterr().err
        # stopped before the body tipped past the margin (it went to 24 deg without)
        assert tilt.max() < math.degrees(SupervisorSettings().tilt_margin)
        assert run["controller_time_s"] < 10.0 and run["on_stop"].startswith("hold")
        report = (out / "report.md").read_text()
        assert f"code `{run['code']}`" in report and "stopped the robot" in report
        events = [json.loads(x) for x in (out / "events.jsonl").read_text().splitlines()]
        assert [e["code"] for e in events if e["event"] == "supervisor"] == [run["code"]]
        assert events[-1]["event"] == "stop" and events[-1]["code"] == run["code"]


def test_without_the_supervisor_the_4cm_step_completes_tipped_and_the_run_says_it_was_off(tmp_path, capsys):
    # the same walk with --no-supervisor: the run, as it was (so the test above holds
    # because the supervisor stops it, not because the walk got better)
    code, _out, run, att = _drive_onto_a_step(tmp_path, 0.04, "--no-supervisor")
    assert code == 0 and run["code"] == "completed"
    # pitched far from the level command on the way (24 deg while the shins passed through the
    # step's edge, before the slow landing), and "completed" all the same
    assert np.abs(att["pitch_deg"]).max() > 5.0
    assert run["supervisor"]["enabled"] is False
    assert "warning: the supervisor is off (--no-supervisor)" in capsys.readouterr().out


def test_the_2cm_step_climbs_with_the_supervisor_on(tmp_path, capsys):
    # the closest call of the documented walks (fewer than three feet loaded for 95 ms): no
    # false stop
    code, _out, run, att = _drive_onto_a_step(tmp_path, 0.02)
    assert code == 0 and run["code"] == "completed", run["reason"]
    assert att["z_m"][-1] - att["z_m"][0] > 0.015
    sup = run["supervisor"]
    assert sup["enabled"] and sup["tripped"] is None
    assert sup["guarded"] == list(SUPERVISOR_CODES) and sup["not_checked"] == {}
    assert sup["worst"]["longest_unloaded_s"] < SupervisorSettings().handover_s


def _stand(robot, slope_deg: float, out, seconds: float):
    controller = Controller(robot, correction="rolling", rate=RATE, level=True)
    script = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)])
    ground = GroundSettings(slope=math.radians(slope_deg), ramp_start=-20.0)  # every foot on the ramp
    return controller, drive(controller, SimBody(robot, ground=ground), script,
                             DriveSettings(duration=seconds, sim_time=True), out)


def test_levelling_at_its_bound_is_a_clamp_in_state_and_run_json_then_a_levelling_bound_stop(robot, tmp_path):
    # 20 deg of slope against the 17.2 deg correction bound: the body cannot be levelled
    _, result = _stand(robot, 20.0, tmp_path / "a", 6.0)
    assert result.code == "levelling_bound", result.reason
    clamped = [row for row in _rows(tmp_path / "a" / "state.csv") if "levelling" in row["clamped"].split("+")]
    assert clamped, "the levelling clamp never reported"
    first = float(clamped[0]["t_s"])
    s = SupervisorSettings()
    # stopped once the correction sat at its bound for the supervisor's time (the clamp on each tick)
    assert result.summary["controller_time_s"] == pytest.approx(first + s.levelling_bound_s + DT, abs=2 * DT)
    assert result.summary["clamps"]["levelling"] == len(clamped) == int(round(s.levelling_bound_s * RATE)) + 1
    # the body was not falling: within a degree of where levelling and its legs put it
    assert result.summary["supervisor"]["worst"]["tilt_error_deg"] < 1.0
    # with the robot file's time raised the stand completes, the clamp counted and in the state
    spec = parse_robot_toml(robot.spec.text + "\n[supervisor]\nlevelling_bound_s = 60\n", "patient.toml")
    controller, result = _stand(Robot(spec), 20.0, tmp_path / "b", 4.0)
    assert result.code == "completed" and "levelling" in controller.state.clamped
    assert result.summary["clamps"]["levelling"] > 2 * RATE
    assert result.summary["supervisor"]["settings"]["levelling_bound_s"] == 60.0


def test_levelling_within_its_bound_on_10_deg_is_no_clamp_and_no_stop(robot, tmp_path):
    _, result = _stand(robot, 10.0, tmp_path / "a", 4.0)
    assert result.code == "completed" and "levelling" not in result.summary["clamps"]
    assert result.summary["supervisor"]["worst"]["longest_at_levelling_bound_s"] == 0.0


def _rows(path):
    import csv

    with path.open(newline="") as f:
        return list(csv.DictReader(f))


# --- the virtual robot over its serial links -----------------------------------------------------

FORWARD = """
[[command]]
t = 0.0
velocity = [0.05, 0.0, 0.0]
"""


@pytest.fixture
def virtual(make_virtual):
    return make_virtual(imu_rate_hz=100.0)


@pytest.mark.parametrize("on_stop", ["hold", "torque-off"])
def test_a_fall_the_sensor_reports_stops_the_real_robots_drive_fell_with_the_torque_policy(
        tmp_path, virtual, capsys, on_stop):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "hw"
    # 1 s into the drive the sensor reports the body rolled 35 deg more than it is
    timer = threading.Timer(1.0, virtual.tilt_imu, args=(35.0, 0.0))
    timer.start()
    try:
        code = main(["drive", "--servo-port", virtual.servo_port, "--servo", "dynamixel2", "--imu-port",
                     virtual.imu_port, "--default-calibration", "--rate", "100", "--out", str(out),
                     "--commands", str(script), "--duration", "10", "--on-stop", on_stop])
    finally:
        timer.cancel()
    assert code == EXIT_SUPERVISOR
    run = json.loads((out / "run.json").read_text())
    assert run["code"] == "fell" and run["reason"].startswith("fell:"), run["reason"]
    # stopped once the fall held the debounce (the ticks' measured roll says when it came), not
    # before, and long before the end
    roll = _columns(out / "attitude.csv")["roll_deg"]
    k_fall = int(np.flatnonzero(np.abs(roll) > 15.0)[0])
    debounce_ticks = SupervisorSettings().debounce_s * 100
    assert debounce_ticks - 1 <= run["ticks"] - k_fall <= debounce_ticks + 10
    assert run["ticks"] < 400
    assert "drive stopped: fell:" in capsys.readouterr().err
    sup = run["supervisor"]
    assert sup["guarded"] == ["fell", "stuck", "levelling_bound"]
    assert set(sup["not_checked"]) == {"dropped", "unloaded"}
    assert "does not measure its height" in sup["not_checked"]["dropped"]
    # as every stop: no target after it (one goal Sync Write a tick; torque off is one more
    # Sync Write, of Torque Enable), and the torque policy
    assert virtual.counters["goal_updates"] == run["ticks"]
    torque = virtual.torque_enabled()
    if on_stop == "hold":
        assert run["on_stop"].startswith("hold") and torque.all()
    else:
        assert run["on_stop"] == "torque off" and not torque.any()
    stop = json.loads((out / "events.jsonl").read_text().splitlines()[-1])
    assert stop["event"] == "stop" and stop["code"] == "fell"


def test_a_planned_run_on_the_virtual_robot_is_stopped_fell_when_the_sensor_reports_a_fall(
        robot, tmp_path, virtual):
    from hexapose.hardware.settings import RunSettings
    from hexapose.run import run
    from hexapose.scenario import parse_scenario_toml
    import pathlib

    scenario = parse_scenario_toml((pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text(), "s")
    settings = RunSettings(servo="dynamixel2", servo_port=virtual.servo_port, imu_port=virtual.imu_port,
                           baud=1_000_000, default_calibration=True)
    result = run(robot, scenario, settings, tmp_path, on_step=lambda j: j == 5 and virtual.tilt_imu(0.0, 40.0))
    assert result.code == "fell", result.reason
    run_json = json.loads((tmp_path / "run.json").read_text())
    assert run_json["code"] == "fell" and run_json["supervisor"]["tripped"]["code"] == "fell"
    assert run_json["supervisor"]["guarded"] == ["fell"]
    assert "fell" in (tmp_path / "report.md").read_text()
    assert virtual.counters["sync_writes"] == run_json["commands_sent"] < len(scenario_samples(scenario))


def scenario_samples(scenario):
    return range(int(round(scenario.motion.duration * scenario.motion.control_rate)) + 1)


def test_a_run_the_supervisor_does_not_stop_is_the_same_to_the_bit_with_it_off(robot, tmp_path):
    # it only reads: the joint targets and the simulated body's attitude are the same bytes
    ground = GroundSettings(slope=math.radians(10.0), ramp_start=-20.0)
    script = CommandScript([ScriptEntry(0.0, (0.05, 0.0, 0.0), None, None, None, None, None, None)])
    outs = []
    for on in (True, False):
        out = tmp_path / f"on-{on}"
        result = drive(Controller(robot, correction="rolling", rate=RATE, level=True), SimBody(robot, ground=ground),
                       script, DriveSettings(duration=1.5, sim_time=True, supervise=on), out)
        assert result.code == "completed"
        outs.append(out)
    for name in ("joints.csv", "attitude.csv", "feet.csv", "state.csv"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name


# --- on the page ---------------------------------------------------------------------------------


@pytest.mark.realtime  # a server's loop on the wall clock
def test_the_page_is_told_the_supervisors_stop_by_its_code_and_the_simulated_robot_starts_again(robot, tmp_path):
    import time

    from hexapose.serve.server import ServeSettings, Server

    class FallingSimBody(SimBody):
        """The simulated robot whose measurement turns 40 deg of roll away after 1 s of ticks."""

        def __init__(self) -> None:
            super().__init__(robot)
            self.measured = 0

        def measure(self):
            m = super().measure()
            self.measured += 1
            if self.measured <= 200:
                return m
            return Measurement(attitude=_R(40.0) @ m.attitude, height=m.height, position=m.position, loads=m.loads)

    server = Server(robot, ServeSettings(port=0, publish_hz=20.0, watchdog_s=5.0), tmp_path, FallingSimBody)
    said: list[str] = []
    server.say = said.append
    stop = threading.Event()

    def page() -> None:
        try:
            end = time.monotonic() + 60.0
            while server.loop_runs < 2 and time.monotonic() < end:
                time.sleep(0.02)
        finally:
            stop.set()

    threading.Thread(target=page, daemon=True).start()
    server.serve_forever(stop)
    stopped = [m for m in server.messages if m["text"].startswith("the drive stopped: ")]
    assert stopped and stopped[0]["level"] == "error" and stopped[0]["text"].startswith("the drive stopped: fell:")
    assert any("starts again at its stance" in m["text"] for m in server.messages)
    run = json.loads((tmp_path / "loop-1" / "run.json").read_text())
    assert run["code"] == "fell" and run["supervisor"]["tripped"]["code"] == "fell"


def test_servos_gone_limp_let_the_body_sink_and_it_is_stopped_dropped(robot, tmp_path):
    class LimpSimBody(SimBody):
        """The simulated robot whose servos lose their torque after target 100 (power lost)."""

        def send(self, q, k):
            super().send(q, k)
            if k == 100:
                self.sim.model.actuator_gainprm[:, 0] = 0.0
                self.sim.model.actuator_biasprm[:, :3] = 0.0

    script = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)])
    result = drive(Controller(robot, rate=RATE), LimpSimBody(robot), script,
                   DriveSettings(duration=3.0, sim_time=True), tmp_path / "limp")
    assert result.code == "dropped", result.reason
    # within half a second of the loss: the sink past the 5 cm margin, then the debounce
    assert 0.5 + SupervisorSettings().debounce_s < result.summary["controller_time_s"] < 1.0
    assert result.summary["supervisor"]["worst"]["drop_m"] > SupervisorSettings().drop_margin


def test_the_exit_status_of_a_stop_says_the_supervisor_apart_from_other_failures():
    from hexapose.options import EXIT_FAILURE, stop_exit as _stop_exit

    assert [_stop_exit(c) for c in SUPERVISOR_CODES] == [EXIT_SUPERVISOR] * len(SUPERVISOR_CODES)
    assert _stop_exit("interrupted") == 130
    assert {_stop_exit(c) for c in ("servo_silent", "sensor_silent", "overrun", "failed", "not_at_start")} == {EXIT_FAILURE}
    assert EXIT_SUPERVISOR not in (0, EXIT_FAILURE, 2, 130)


def _drive_flat(robot, entries, out, seconds: float):
    controller = Controller(robot, correction="rolling", rate=RATE, level=True)
    return drive(controller, SimBody(robot), CommandScript(entries),
                 DriveSettings(duration=seconds, sim_time=True), out)


def test_taps_on_the_walk_key_are_not_stuck_the_controllers_filtered_speed_is_judged(robot, tmp_path):
    # 0.1 s at the forward limit every 0.5 s: the commands ask for 1.5 cm a tap, the controller's
    # acceleration filter walks a few mm of it; judged against the command, a 3 s window read
    # "stuck" (commanded 0.090 m, moved 0.015 m: found in serve, where a page's key taps did it)
    top = float(Controller(robot, rate=RATE).limits["max_forward"])
    entries = []
    for i in range(14):
        entries += [ScriptEntry(0.5 * i, (top, 0.0, 0.0), None, None, None, None, None, None),
                    ScriptEntry(0.5 * i + 0.1, (0.0, 0.0, 0.0), None, None, None, None, None, None)]
    result = _drive_flat(robot, entries, tmp_path / "taps", 7.5)
    assert result.code == "completed", result.reason
    # the commands did ask for more than the stuck rule's least distance in a window
    assert 6 * 0.1 * top > SupervisorSettings().stuck_distance


def test_a_posture_beyond_the_legs_reach_held_for_seconds_is_a_clamp_not_stuck(robot, tmp_path):
    # the highest body with 25 deg of pitch, each within its own range, beyond the reach
    # together: the controller holds the body short of it (clamped) and levelling's error
    # stays above stuck_tilt; that is not a posture that fails to follow (found in serve: this
    # slider pose stopped the robot "stuck")
    entries = [ScriptEntry(0.0, (0.0, 0.0, 0.0), 0.397, (0.0, math.radians(25.0), 0.0), None, None, None, None)]
    result = _drive_flat(robot, entries, tmp_path / "beyond", 3.0 + SupervisorSettings().stuck_s + 1.0)
    assert result.code == "completed", result.reason
    assert {"posture", "reach", "joint_limit", "margin"} & set(result.summary["clamps"]), result.summary["clamps"]
