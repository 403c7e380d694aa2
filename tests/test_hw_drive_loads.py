"""The servos' loads into the controller and the supervisor on a real robot (docs/hardware.md,
"The feet's loads"): `drive --loads` on the virtual robot at 1 Mbaud feeds the feet's loads its
servos report to the controller, the supervisor judges `unloaded` on them (servos gone limp),
and links or servos that report no load are refused naming why and what would do. The drives
here run on the wall clock (the virtual robot over its pty); they are kept short."""

from __future__ import annotations

import json

import numpy as np

from hexapose import Controller
from hexapose.cli import main
from hexapose.drive.job import DriveSettings, drive, real_robot_loads_warning
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.hardware.foot_loads import loads_problem, stale_feet
from hexapose.hardware.settings import RunSettings
from hexapose.runtime.hardware_body import HardwareBody
from hexapose.runtime.supervisor import SupervisorSettings

RATE = 100.0
STAND = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)])


def _body(robot, v, out, **kw):
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, baud=1_000_000,
                           default_calibration=True, **kw)
    return HardwareBody(robot, settings, RATE, out)


def test_drive_loads_on_the_virtual_robot_at_1_mbaud_gives_the_controller_the_simulated_contact_forces(
        robot, make_virtual, tmp_path):
    v = make_virtual()
    given: list[np.ndarray] = []

    controller = Controller(robot, rate=RATE)
    core_step = controller.step  # the core's, bound per instance

    def recording_step(command, attitude=None, contacts=None, loads=None):
        if loads is not None:
            given.append(np.array(loads, dtype=np.float64))
        return core_step(command, attitude, contacts, loads)

    controller.step = recording_step  # type: ignore[method-assign]
    body = _body(robot, v, tmp_path)
    said: list[str] = []
    # (1.5 s: in 0.6 s, with four CPU hogs on the two cores, the virtual robot's simulation had
    # not settled by the end, two feet below 0.5 N; and in two fresh clones' real-time runs its
    # start gave pulls; 8 of 8 pass so with the hogs)
    result = drive(controller, body, STAND, DriveSettings(duration=1.5, loads=True), tmp_path, echo=said.append)
    assert result.code == "completed", result.reason
    # the person is told, before the loop, that the estimate is not yet one to walk on
    warning = real_robot_loads_warning(body)
    assert said.index(warning) < said.index(next(m for m in said if m.startswith("stopped")))
    # with how often this run reads each servo (the default heartbeat: 4 of 18 a tick at 100 Hz)
    # and the settings that would read every one every tick
    assert "Here each servo is read every 50 ms (4 of 18 a tick); every tick takes the robot file's " \
           "[calibration] return_delay_us = 0 and --heartbeat-ms 10" in warning, warning
    state = controller.state
    # every reading the controller refused was a stale one (a servo not heard from within the
    # watchdog, NaN: on a loaded machine a heartbeat can be late) or a pull below the
    # controller's 1 N slack (`LOAD_SLACK`), and every such reading was refused: on a loaded
    # machine (beside the browser tests, or four CPU hogs) the virtual robot's simulation settles
    # late at its start and its Present Load estimate gives pulls of -1 to -10 N for a few ticks
    # (-3.98 N in session 12, -1.25 and -10.4 N in session 15), which the controller must not
    # take as loads
    stale = sum(int(np.count_nonzero(~np.isfinite(f))) for f in given)
    pulls = [float(x) for f in given for x in f if np.isfinite(x) and x < -1.0]
    assert state.weighing and len(given) > 30
    assert state.loads_rejected == stale + len(pulls), (state.loads_rejected, stale, pulls, state.load_rejected_reason)
    with v._lock:  # the simulation's thread steps it under this lock
        truth = v.sim.foot_contacts().normal_force.copy()
    loads = np.asarray(state.loads)
    print("controller's loads", loads.round(2), "simulated", truth.round(2))
    # every foot carries load, about a sixth of the weight (4.6 N; a start disturbed on a
    # loaded machine settles within the band between pressing and rising: 2.4-7.7 N in 4 of 30
    # runs with ten CPU hogs, where session 17's controller rocked at 0-19 N in 1 of 12), and
    # the controller has each one within 0.5 N of MuJoCo's contact force (the Present Load's
    # 5 mN m steps, a heartbeat old)
    assert np.all(truth > 1.0), truth
    np.testing.assert_allclose(loads, truth, atol=0.5)
    run = json.loads((tmp_path / "run.json").read_text())
    assert "unloaded" in run["supervisor"]["guarded"]
    # the run says how many readings were refused (absent when none was)
    assert run.get("loads_refused", {"count": 0})["count"] == state.loads_rejected
    assert (tmp_path / "loads.csv").read_text().count("\n") > 10


def test_servos_gone_limp_on_the_virtual_robot_are_stopped_unloaded(robot, make_virtual, tmp_path):
    v = make_virtual()
    # with --loads (the estimate judged only then), after target 50 (0.5 s) the femur and tibia
    # servos of four legs lose their torque: those feet read no load, two stand, fewer than the
    # three the supervisor needs
    limp = [int(i) for i in v.mapping.addresses[:4, 1:].reshape(-1)]

    class LimpAt50(HardwareBody):
        def send(self, q, k):
            super().send(q, k)
            if k == 50:
                with v._lock:  # the simulation's thread steps it under this lock
                    for servo_id in limp:
                        v._set_torque(servo_id, False)

    body = LimpAt50(robot, RunSettings(servo="dynamixel2", servo_port=v.servo_port, baud=1_000_000,
                                       default_calibration=True), RATE, tmp_path)
    result = drive(Controller(robot, rate=RATE), body, STAND, DriveSettings(duration=3.0, loads=True), tmp_path)
    assert result.code == "unloaded", result.reason
    # (two feet carry load; on a loaded machine the stop can come after the body has sunk onto
    # its limp legs and none does: seen once beside a Rust build, session 18)
    assert "of 6 feet carry load" in result.reason or "no foot carries load" in result.reason, result.reason
    # the loss, the hand-over time held, then the stop: not before, and well before the end
    t_stop = result.summary["controller_time_s"]
    assert 0.5 + SupervisorSettings().handover_s <= t_stop < 1.5, t_stop


def test_drive_loads_is_refused_at_the_factory_57600_baud_naming_the_baud_that_would_do(robot, tmp_path, capsys):
    script = tmp_path / "stand.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.0, 0.0, 0.0]\n")
    code = main(["drive", "--servo-port", str(tmp_path / "no-port"), "--servo", "dynamixel2",
                 "--baud", "57600", "--rate", "10", "--default-calibration", "--loads",
                 "--commands", str(script), "--out", str(tmp_path / "run")])
    err = capsys.readouterr().err
    assert code != 0
    assert "--loads" in err and "57600 baud" in err and "position alone" in err
    assert "--baud" in err  # the way out the link budget names


def test_buses_without_a_load_register_are_said_to_report_no_load_and_what_would():
    lx = loads_problem("lx16a", 115200, True, None)
    assert "lx16a servos report no load" in lx and "no load register" in lx and "XL430" in lx
    assert "ssc32 servos report no load" in loads_problem("ssc32", 115200, True, None)
    assert loads_problem("dynamixel2", 1_000_000, True, None) is None
    slow = loads_problem("dynamixel2", 57600, False, "...; use --baud 1000000")
    assert "57600 baud" in slow and "position alone" in slow and "--baud 1000000" in slow


def test_drive_loads_refuses_servos_of_a_model_without_present_load_before_the_torque_goes_on(
        robot, make_virtual, tmp_path):
    v = make_virtual()
    v.model_numbers[7] = 1020  # an XM430-W350: Present Current at 126
    body = _body(robot, v, tmp_path)
    result = drive(Controller(robot, rate=RATE), body, STAND, DriveSettings(duration=1.0, loads=True), tmp_path)
    assert result.code == "servo_error"
    assert "id 7 (model 1020)" in result.reason and "XL430" in result.reason
    assert v.counters["sync_writes"] == 0 and v.counters["writes"] == 0


def test_a_foot_whose_servo_was_not_heard_from_within_the_watchdog_has_no_load():
    addresses = np.arange(1, 19).reshape(6, 3)
    last = {i: 10.0 for i in range(1, 19)}
    last[8] = 10.0 - 0.25  # leg 3's femur: 250 ms ago
    del last[16]  # leg 6's coxa: never
    stale = stale_feet(addresses, last, now=10.0, watchdog_s=0.2)
    np.testing.assert_array_equal(stale, [False, False, True, False, False, True])
    assert not stale_feet(addresses, {i: 9.81 for i in range(1, 19)}, 10.0, 0.2).any()
