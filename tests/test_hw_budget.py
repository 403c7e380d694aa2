"""The servo link's time budget: its byte counts are the real packets', every refusal names
settings that then pass, the default rate is the fastest that fits, and the status requests
reach every servo within the heartbeat."""

from __future__ import annotations

import csv
import math
import pathlib
import re
from collections import defaultdict
from dataclasses import replace
from types import SimpleNamespace

import pytest

from hexapose.errors import HexaposeError
from hexapose.hardware import budget, dynamixel2
from hexapose.hardware.dynamixel2_session import DynamixelSession as _Dynamixel
from hexapose.hardware.settings import DEFAULT_BAUD, RunSettings, command_bytes as _command_bytes
from hexapose.run import choose_rate, prepare, stream
from hexapose.scenario import parse_scenario_toml

SHORT = (pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text()


@pytest.fixture(scope="module")
def scenario():
    return parse_scenario_toml(SHORT, "short.toml")


def at_rate(scenario, rate):
    return replace(scenario, motion=replace(scenario.motion, control_rate=rate))


def test_budget_bytes_are_the_real_packets(robot, scenario):
    settings = RunSettings(servo="dynamixel2", servo_port="unused")
    prepared = prepare(robot, at_rate(scenario, 100.0), settings)
    assert _command_bytes(prepared.mapping) == len(prepared.commands.encode(0))
    for k in (1, 4, 18):
        request = dynamixel2.instruction_packet(
            dynamixel2.BROADCAST_ID, dynamixel2.SYNC_READ,
            (126).to_bytes(2, "little") + (10).to_bytes(2, "little") + bytes(range(1, k + 1)))
        assert len(request) == budget.SYNC_READ_BYTES + k
        reads_loads = SimpleNamespace(read_loads=True)  # a session's heartbeat, as configured
        assert request == _Dynamixel.heartbeat_packet(reads_loads, list(range(1, k + 1)))
    # the heartbeat's reply: Present Load, Velocity and Position, 10 bytes
    assert len(dynamixel2.status_packet(1, 0, bytes(10))) == budget.STATUS_BYTES


def test_the_heartbeat_reads_the_loads_where_the_link_carries_them_and_the_position_alone_where_not(robot, scenario):
    from hexapose.hardware.settings import link_for

    fast = RunSettings(servo="dynamixel2", servo_port="unused")  # 1 Mbaud
    prepared = prepare(robot, at_rate(scenario, 100.0), fast)
    link = link_for(fast, 100.0, prepared.mapping)
    assert link.loads and link.passes
    # at the factory 57600 baud the load block does not fit at 10 Hz, the position alone does:
    # the run goes as it did before loads were read
    slow = replace(fast, baud=57600)
    link = link_for(slow, 10.0, prepared.mapping)
    assert not link.loads and link.passes
    assert not replace(link, loads=True).passes
    # the budget is the real packets': 6 bytes a reply more with the loads
    k = link.budget().status_per_tick
    assert replace(link, loads=True).budget().busy_s - link.budget().busy_s == pytest.approx(10 * 6 * k / 57600)
    assert len(dynamixel2.status_packet(1, 0, bytes(4))) == budget.POSITION_STATUS_BYTES
    request = _Dynamixel.heartbeat_packet(SimpleNamespace(read_loads=False), [1, 2])
    assert dynamixel2.decode_packet(request).params[:4] == (132).to_bytes(2, "little") + (4).to_bytes(2, "little")


def test_each_servo_is_asked_at_least_every_heartbeat():
    for n in (1, 6, 18, 24):
        for rate in budget.RATES:
            for hb in (0.0125, 0.05, 0.25):
                k = budget.heartbeat_share(n, rate, hb)
                assert 1 <= k <= n
                # asked every ceil(n / k) ticks: within the heartbeat, or every tick
                assert math.ceil(n / k) / rate <= max(hb, 1 / rate) + 1e-12


SUGGESTION = re.compile(r"--(rate|baud|watchdog-ms) (\d+)")


def suggestions(message):
    """Each option the message offers ("use A, or B, or C with D") as {flag: value}."""
    offered = message.split("; use ", 1)[1]
    return [dict(SUGGESTION.findall(part)) for part in offered.split(", or ")]


@pytest.mark.parametrize("baud, rate, watchdog_ms", [
    (57600, 100.0, 200.0), (57600, 1000.0, 200.0), (115200, 50.0, 200.0),
    (1000000, 1000.0, 200.0), (1000000, 500.0, 200.0), (2000000, 1000.0, 200.0),
    (57600, 100.0, 50.0), (1000000, 5.0, 200.0), (1000000, 100.0, 20.0),
])
def test_every_refusal_names_settings_that_pass(robot, scenario, baud, rate, watchdog_ms):
    settings = RunSettings(servo="dynamixel2", servo_port="unused", baud=baud,
                           watchdog_s=watchdog_ms / 1e3)
    with pytest.raises(HexaposeError) as info:
        prepare(robot, at_rate(scenario, rate), settings)
    message = str(info.value)
    assert "\n" not in message
    options = suggestions(message)
    assert options and all(options), message
    for option in options:
        s = replace(settings, baud=int(option.get("baud", baud)),
                    watchdog_s=float(option.get("watchdog-ms", watchdog_ms)) / 1e3)
        prepare(robot, at_rate(scenario, float(option.get("rate", rate))), s)  # passes


def test_default_rate_is_the_scenarios_when_it_fits_else_the_fastest_that_does(robot, scenario):
    settings = RunSettings(servo="dynamixel2", servo_port="unused")
    assert settings.baud_rate == DEFAULT_BAUD["dynamixel2"] == 1000000
    assert choose_rate(robot, at_rate(scenario, 100.0), settings) == (100.0, None)
    rate, note = choose_rate(robot, at_rate(scenario, 1000.0), settings)
    assert rate == 400.0 and "the scenario's 1000 Hz" in note
    prepare(robot, at_rate(scenario, rate), settings)
    with pytest.raises(HexaposeError):  # and it is the fastest
        prepare(robot, at_rate(scenario, 500.0), settings)
    # at the factory baud rate the run goes slowly, but it goes
    slow = replace(settings, baud=57600)
    rate, _ = choose_rate(robot, at_rate(scenario, 1000.0), slow)
    prepare(robot, at_rate(scenario, rate), slow)


class _RecordingLink:
    def __init__(self):
        self.packets = []
        self.bytes_read = 0

    def write(self, data):
        self.packets.append(bytes(data))

    def read_available(self):
        return b""


def test_status_requests_rotate_through_every_servo(robot, scenario, tmp_path):
    from hexapose.runtime.hardware_body import _Logs
    from hexapose.hardware.log import EventLog

    prepared = prepare(robot, at_rate(scenario, 100.0),
                       RunSettings(servo="dynamixel2", servo_port="unused"))
    link = _RecordingLink()
    log = _Logs(tmp_path, EventLog(tmp_path / "events.jsonl"))  # the run's servo.csv and events
    bus = _Dynamixel(link, prepared.mapping, log, 0.0)
    k = budget.heartbeat_share(18, 100.0, 0.05)
    assert k == 4
    for _ in range(9):
        bus.heartbeat(k)
    log.close()
    asked = []
    for packet in link.packets:
        p = dynamixel2.decode_packet(packet)
        assert p.instruction == dynamixel2.SYNC_READ and p.servo_id == dynamixel2.BROADCAST_ID
        asked.append(list(p.params[4:]))
    flat = [i for ids in asked for i in ids]
    assert all(len(ids) == k for ids in asked)
    # in order, round and round: every 18 consecutive requests ask all 18 servos once
    for start in range(len(flat) - 18):
        assert sorted(flat[start:start + 18]) == list(range(1, 19))


def test_every_servo_answers_its_share_of_requests_on_the_virtual_robot(robot, scenario,
                                                                         make_virtual, tmp_path):
    """Counted, not timed: over the run's ticks each servo is asked, and answers, once every
    18 / k ticks, the same number of times as every other servo."""
    v = make_virtual()
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port)
    prepared = prepare(robot, at_rate(scenario, 100.0), settings)
    result = stream(prepared, settings, tmp_path)
    assert result.code == "completed", result.reason
    k = result.summary["status_requests_per_tick"]
    assert k == 4 and math.ceil(18 / k) / 100.0 <= settings.heartbeat_period
    m = scenario.motion
    ticks = round(m.settle * 100) + len(prepared.trajectory) + round(m.hold * 100)
    assert result.summary["counters"]["servo"]["heartbeats_sent"] == ticks
    counts = defaultdict(int)
    streaming = False
    with open(tmp_path / "servo.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    # the startup's Ping, Present Position, Profile Velocity (goals at once, `clear_goal_profile`)
    # and Torque Enable replies come first, one of each per servo
    for row in rows[4 * 18:]:
        counts[int(row["id"])] += 1
        streaming = True
    assert streaming and sorted(counts) == list(range(1, 19))
    # k * ticks requests; the last tick's replies come after the run stopped reading
    assert k * ticks - k <= sum(counts.values()) <= k * ticks
    assert max(counts.values()) - min(counts.values()) <= 2
    assert min(counts.values()) >= k * ticks // 18 - 1


def ssc32_robot(robot):
    """The default robot on an SSC-32: channels 0-17, 500-2500 us, centre 1500 us (the tibia
    servos at centre with the tibia at -90 deg)."""
    from hexapose import Robot

    cal = robot.spec.calibration
    legs = tuple(replace(leg, ids=tuple(i - 1 for i in leg.ids), centre=(1500, 1500, 1500),
                         zero_offset=(0.0, 0.0, math.radians(-90.0)))
                 for leg in cal.legs)
    ssc = replace(cal, protocol="ssc32", units_per_turn=4000.0, device_limits=(500, 2500),
                  legs=legs)
    return Robot(replace(robot.spec, calibration=ssc))


@pytest.mark.parametrize("baud, rate", [(9600, 100.0), (9600, 1000.0), (115200, 1000.0)])
def test_ascii_controller_refusals_name_settings_that_pass(robot, scenario, baud, rate):
    ssc = ssc32_robot(robot)
    settings = RunSettings(servo="ssc32", servo_port="unused", baud=baud)
    with pytest.raises(HexaposeError, match="cannot carry this run") as info:
        prepare(ssc, at_rate(scenario, rate), settings)
    for option in suggestions(str(info.value)):
        prepare(ssc, at_rate(scenario, float(option.get("rate", rate))),
                replace(settings, baud=int(option.get("baud", baud))))


def test_a_joint_speed_refusal_names_a_duration_that_passes(robot, scenario):
    fast = replace(scenario, motion=replace(scenario.motion, duration=0.05))
    settings = RunSettings(servo="dynamixel2", servo_port="unused")
    with pytest.raises(HexaposeError, match="joint speed") as info:
        prepare(robot, fast, settings)
    message = str(info.value)
    assert "\n" not in message and info.value.reason == "speed"
    need = float(re.search(r"make motion.duration ([\d.]+) s or more", message).group(1))
    assert 0.05 < need < scenario.motion.duration
    prepare(robot, replace(fast, motion=replace(fast.motion, duration=need)), settings)
