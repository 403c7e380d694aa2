"""The real-time loop's supervisor in runs (runtime/supervisor.py; issue 16, item 3): the loop's
stop path, closed through the simulated robot (a 4 cm step, a slope too steep to level, servos
gone limp) and the virtual robot over its serial links (a fall seen by the sensor), the page told
of a stop, and the exit status. Its rules one by one: tests/test_supervisor.py."""

from __future__ import annotations

import json
import math
import threading

import numpy as np
import pytest

from hexapose import Controller, Robot
from hexapose.cli import main
from hexapose.options import EXIT_SUPERVISOR
from hexapose.runtime import SimBody
from hexapose.drive.job import DriveSettings, drive
from hexapose.runtime.loop import run_loop
from hexapose.runtime.stops import StopSignals
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.runtime.supervisor import SUPERVISOR_CODES, Measurement, Supervisor, SupervisorSettings
from hexapose.hardware.log import EventLog
from hexapose.robot_file import parse_robot_toml
from hexapose.sim.ground import GroundSettings

from cue_body import CueBody
from test_supervisor import RATE, DT, _R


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


def test_without_the_supervisor_the_4cm_step_runs_to_its_end_within_5_deg_and_the_run_says_it_was_off(tmp_path, capsys):
    # the same walk with --no-supervisor (the contact flags, on by default on a step). Until
    # issue 17's step4 branch it pitched far from the level command on the way (24 deg while
    # the shins passed through the step's edge, before the slow landing; 5 deg and more after
    # it) and "completed" all the same. With a foothold no longer planned high along a step's
    # rise (`footholds::foothold_height`) it stays within 3.6 deg of level and runs to its end
    # (its body 1 cm up: with the flags, not the loads, a swing that meets the face does not
    # rise, so it does not climb: the supervisor's test above catches that as a stop)
    code, _out, run, att = _drive_onto_a_step(tmp_path, 0.04, "--no-supervisor")
    assert (code, run["code"]) in ((0, "completed"), (3, "step_refused")), run["reason"]
    assert np.maximum(np.abs(att["roll_deg"]), np.abs(att["pitch_deg"])).max() < 5.0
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
                             DriveSettings(report=False, duration=seconds, sim_time=True), out)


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
    # the XL430s at 1 Mbaud report their load, but without --loads the estimate is not judged
    assert sup["guarded"] == ["fell", "stuck", "levelling_bound"]
    assert set(sup["not_checked"]) == {"dropped", "unloaded"}
    assert "judged only with --loads" in sup["not_checked"]["unloaded"]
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
                       script, DriveSettings(report=False, duration=1.5, sim_time=True, supervise=on), out)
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
                   DriveSettings(report=False, duration=3.0, sim_time=True), tmp_path / "limp")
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
                 DriveSettings(report=False, duration=seconds, sim_time=True), out)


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
