"""Every servo read every tick on a DYNAMIXEL bus (docs/hardware.md, "Every servo every tick"):
the robot file's `[calibration] return_delay_us`, which the startup writes into the servos
safely (never under a torqued robot) and the link's budget counts, and `--heartbeat-ms`, which
asks every servo at least that often. With the factory's 500 us return delay no baud carries
18 servos' replies every tick; with 0, 2 Mbaud carries them at 200 Hz."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from hexapose import Robot
from hexapose.errors import HexaposeError
from hexapose.hardware import dynamixel2
from hexapose.hardware.calibration import default_calibration, mapping_for
from hexapose.hardware.session import SessionStop
from hexapose.hardware.settings import RunSettings, command_bytes, link_for
from hexapose.hardware.virtual import VirtualRobot, VirtualSettings
from hexapose.runtime.hardware_body import HardwareBody
from virtual_bus import session_on, torque_off


def _robot(return_delay_us: int | None) -> Robot:
    """The default robot with its documented XL430 calibration in its file, the servos' return
    delay set there (None: left out)."""
    spec = Robot.default().spec
    calibration = dataclasses.replace(default_calibration(spec), return_delay_us=return_delay_us)
    return Robot(dataclasses.replace(spec, calibration=calibration))


def _every_tick(rate: float, baud: int, return_delay_us: int | None):
    robot = _robot(return_delay_us)
    settings = RunSettings(servo="dynamixel2", servo_port="/dev/null-not-opened", baud=baud,
                           heartbeat_s=1.0 / rate)
    mapping, _ = mapping_for(robot.spec, allow_default=False)
    return link_for(settings, rate, mapping), mapping


def test_a_return_delay_of_zero_lets_2_mbaud_carry_every_servos_reply_every_tick_at_200_hz():
    link, mapping = _every_tick(200.0, 2_000_000, 0)
    b = link.budget()
    assert link.passes and link.loads and b.status_per_tick == 18
    # the budget by hand, from the protocol's packets (DYNAMIXEL 2.0: a header of 4 bytes, an
    # id, a length of 2, an instruction, its parameters, a CRC of 2): the Sync Write of 18 goals
    # (address 2, length 2, and id + 4 bytes each: 104), the Sync Read (address 2, length 2, the
    # 18 ids: 14 + 18), 18 status packets (their error byte and the 10 bytes of Present Load,
    # Velocity and Position: 21 each); 10 bits a byte, no delay before each reply
    assert command_bytes(mapping) == 4 + 1 + 2 + 1 + (2 + 2 + 18 * 5) + 2 == 104
    nbytes = 104 + (4 + 1 + 2 + 1 + 2 + 2 + 18 + 2) + 18 * (4 + 1 + 2 + 1 + 1 + 10 + 2)
    assert b.busy_s == pytest.approx(10 * nbytes / 2_000_000, rel=1e-12)
    assert 0.5 < b.load < 0.52


def test_with_the_factory_return_delay_no_baud_carries_every_servo_every_tick_and_the_refusal_names_it():
    for baud in (1_000_000, 2_000_000, 4_000_000):
        link, _ = _every_tick(100.0, baud, None)
        assert link.budget().status_per_tick == 18 and not link.passes, baud
    problem = _every_tick(200.0, 2_000_000, None)[0].problem()
    assert "each after the servo's 500 us return delay: [calibration] return_delay_us" in problem, problem
    # the robot file's own return delay is the one counted
    assert "each after the servo's 100 us return delay" in _every_tick(200.0, 1_000_000, 100)[0].problem()


def test_a_heartbeat_the_link_cannot_carry_is_refused_with_the_return_delay_that_carries_it():
    link, _ = _every_tick(200.0, 1_000_000, None)
    problem = link.problem()
    assert "--baud 2000000 (and set the servos to it) with return_delay_us = 0 in the robot file's " \
           "[calibration]" in problem, problem
    ways = link.ways_out()
    assert all(w.passes for w in ways)
    quick = [w for w in ways if w.return_delay_s == 0.0]
    assert quick and quick[0].baud == 2_000_000 and quick[0].rate_hz == 200.0
    assert quick[0].budget().status_per_tick == 18


def test_the_default_heartbeat_is_unchanged_by_the_return_delay_setting():
    # without --heartbeat-ms each servo is asked every 50 ms as before: 2 a tick at 200 Hz
    robot = _robot(0)
    settings = RunSettings(servo="dynamixel2", servo_port="/dev/null-not-opened", baud=1_000_000)
    mapping, _ = mapping_for(robot.spec, allow_default=False)
    assert link_for(settings, 200.0, mapping).budget().status_per_tick == 2


def _events(tmp_path) -> list[dict]:
    return [json.loads(x) for x in (tmp_path / "events.jsonl").read_text().splitlines()]


def test_the_session_writes_the_return_delay_with_the_torque_off_reads_it_back_and_logs_each_change(tmp_path):
    robot = _robot(0)
    with VirtualRobot(robot.spec, VirtualSettings(return_delay=250)) as virtual:
        virtual._return_delay[2, 1] = 0  # one servo already set: not written again
        torque_off(virtual)
        with session_on(virtual, tmp_path) as session:
            writes = virtual.counters["writes"]
            session.set_return_delay(0.0, 1.0)
            assert virtual.counters["writes"] - writes == 17
        assert (virtual._return_delay == 0).all()
    changes = [e for e in _events(tmp_path) if e["event"] == "return_delay"]
    assert len(changes) == 17 and all(e["was_us"] == 500 and e["now_us"] == 0 for e in changes)
    assert {e["id"] for e in changes} == set(range(1, 19)) - {8}  # leg 3's femur was set


def test_the_session_never_switches_a_torqued_servos_torque_off_to_write_its_return_delay(tmp_path):
    with VirtualRobot(_robot(0).spec) as virtual:  # standing, torque on, the factory's 500 us
        with session_on(virtual, tmp_path) as session, \
                pytest.raises(SessionStop, match="its Return Delay Time must be written .* its torque is on: "
                                                 "hexapose writes Return Delay Time only with the torque off"):
            session.set_return_delay(0.0, 1.0)
        assert virtual.torque_enabled().all()
        assert (virtual._return_delay == 250).all()


def test_a_virtual_servo_refuses_an_eeprom_write_with_its_torque_on_as_a_real_one_does(tmp_path):
    with VirtualRobot(_robot(0).spec) as virtual, session_on(virtual, tmp_path) as session:
        reply = session._request(dynamixel2.write(5, dynamixel2.ADDR_RETURN_DELAY_TIME, bytes([0])), 5, 1.0)
        assert reply.error == 0x07  # access error
        assert virtual._return_delay[1, 1] == 250


@pytest.mark.realtime  # a drive on the virtual robot on the wall clock
def test_a_drive_asks_every_servo_every_tick_and_reads_every_foots_load(tmp_path):
    from hexapose import Controller
    from hexapose.drive.job import DriveSettings, drive
    from hexapose.drive.script import CommandScript, ScriptEntry

    robot = _robot(0)
    rate = 200.0
    with VirtualRobot(robot.spec, VirtualSettings(return_delay=0)) as virtual:
        settings = RunSettings(servo="dynamixel2", servo_port=virtual.servo_port, baud=2_000_000,
                               heartbeat_s=1.0 / rate)
        body = HardwareBody(robot, settings, rate, tmp_path)
        assert body.k_status == 18
        script = CommandScript([ScriptEntry(0.0, (0.0, 0.0, 0.0), None, None, None, None, None, None)])
        said: list[str] = []
        result = drive(Controller(robot, correction="rolling", rate=rate), body, script,
                       DriveSettings(duration=1.5, loads=True), tmp_path, echo=said.append)
        assert result.code == "completed", result
        asked = virtual.counters["reads"]
    assert any("Here each servo is read every 5 ms (18 of 18 a tick)." in line for line in said), said
    run = json.loads((tmp_path / "run.json").read_text())
    servo_summary = run["body_summary"]["servo"]
    assert servo_summary["status_requests_per_tick"] == 18 and servo_summary["return_delay_us"] == 0.0
    assert servo_summary["heartbeat_s"] == pytest.approx(0.005) and 0.5 < servo_summary["link_load"] < 0.52
    # one Sync Read of all 18 a tick (the startup's reads of single registers besides)
    assert asked >= run["ticks"]
    servo = np.genfromtxt(tmp_path / "servo.csv", delimiter=",", names=True)
    loads = np.genfromtxt(tmp_path / "loads.csv", delimiter=",", names=True)
    # every servo's load every tick: 18 a tick, where the default heartbeat asks 2. Counted with
    # room for a starved machine: replies the drive did not read in time are lost, as a USB
    # adapter's buffer loses them (four CPU hogs on the two cores: 79 % came)
    assert np.isfinite(servo["present_load"]).sum() > 0.5 * 18 * run["ticks"]
    standing = np.array([[row[f"load_{leg}_N"] for leg in range(1, 7)] for row in loads[len(loads) // 2:]])
    m = robot.spec.masses
    weight = 9.81 * (m.body + robot.n_legs * (m.coxa + m.femur + m.tibia + m.foot))
    # (a foot's load unknown only where one of its servos went unheard for the watchdog's 200 ms:
    # on a loaded machine, a rare row)
    assert np.isfinite(standing).mean() > 0.99
    assert np.nanmedian(standing.sum(axis=1)) == pytest.approx(weight, rel=0.1)


def test_heartbeat_ms_is_refused_without_a_servo_port_and_beyond_half_the_watchdog(capsys, tmp_path):
    from hexapose.cli import main

    assert main(["drive", "--heartbeat-ms", "5", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "--heartbeat-ms and the other real-robot options go with --servo-port" in err and err.count("\n") == 1
    with pytest.raises(HexaposeError, match=r"heartbeat \(--heartbeat-ms\) 300 ms must be more than 0 and at most "
                                            r"half the watchdog \(--watchdog-ms 200\): 100 ms"):
        RunSettings(servo="dynamixel2", servo_port="/dev/null-not-opened", heartbeat_s=0.3)
    # a real robot's baud rate given to the simulated robot: refused, not ignored
    assert main(["drive", "--baud", "1000000", "--out", str(tmp_path / "o")]) == 2
    assert "--baud, --heartbeat-ms and the other real-robot options go with --servo-port" in capsys.readouterr().err


def test_run_takes_heartbeat_ms_into_its_links_budget_before_any_port_opens(capsys, tmp_path):
    from hexapose.cli import main

    # every servo every tick at 200 Hz on 1 Mbaud with the factory return delay: refused before
    # the port (which does not exist) is opened, with the settings that carry it
    argv = ["run", "--servo-port", str(tmp_path / "no-such-port"), "--servo", "dynamixel2", "--default-calibration",
            "--rate", "200", "--heartbeat-ms", "5", "--out", str(tmp_path / "run")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "18 status replies (each after the servo's 500 us return delay" in err, err
    assert "--baud 2000000 (and set the servos to it) with return_delay_us = 0" in err, err
    assert not (tmp_path / "run").exists()
