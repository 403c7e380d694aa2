"""A drive without its report (`DriveSettings.report` False: the terrain table's walks and the
simulated tests that measure a walk from its logs) writes every file it keeps to the byte as
the reported drive does, and leaves out only the report, its figures and exports; either way
a simulated-time drive's events are on the controller's clock."""

from __future__ import annotations

import json
import math

import pytest

from hexapose import Controller, Robot
from hexapose.drive.job import DRIVE_REPORT_FILES, DriveSettings, drive
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.runtime import SimBody
from hexapose.sim.ground import GroundSettings


def _walk_up_a_ramp(robot: Robot, report: bool, out):
    # 2 s of the tripod walking onto a 10 deg ramp with levelling and the feet's loads: the
    # contact signal, the sensed touchdowns and the loads' hand-over are all in the logs
    script = CommandScript([ScriptEntry(0.0, (0.05, 0.0, 0.0), None, None, None, None, None, None)])
    ground = GroundSettings(slope=math.radians(10.0), ramp_start=0.28)  # 1.5 cm ahead of the front feet
    return drive(Controller(robot, correction="rolling", rate=200.0, level=True), SimBody(robot, ground=ground),
                 script, DriveSettings(duration=DURATION_S, sim_time=True, loads=True, report=report), out)


DURATION_S = 2.0


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """The same walk's folder with its report and without it."""
    robot, tmp = Robot.default(), tmp_path_factory.mktemp("report")
    with_report, without = tmp / "report", tmp / "logs-only"
    assert _walk_up_a_ramp(robot, True, with_report).code == "completed"
    assert _walk_up_a_ramp(robot, False, without).code == "completed"
    return with_report, without


def _events(folder) -> list[dict]:
    # the machine's clock left out (each event's wall time)
    return [{k: v for k, v in json.loads(x).items() if k != "wall_time"}
            for x in (folder / "events.jsonl").read_text().splitlines()]


def test_a_drive_without_its_report_writes_every_file_it_keeps_to_the_byte_and_no_report(folders):
    with_report, without = folders
    kept = {p.name for p in without.iterdir()}
    reported = {p.name for p in with_report.iterdir()}
    # only the report's files are left out, and the report had them all
    assert reported - kept == set(DRIVE_REPORT_FILES) and kept <= reported
    for name in sorted(kept - {"run.json", "events.jsonl"}):
        assert (without / name).read_bytes() == (with_report / name).read_bytes(), name
    # run.json lists the files there are; nothing else in it differs but the machine's time
    runs = [json.loads((d / "run.json").read_text()) for d in (with_report, without)]
    assert sorted(runs[1].pop("files")) == sorted(kept) and runs[0].pop("files")
    for run in runs:
        assert run["clock"] == "simulated" and run.pop("wall_time_s") > 0 and run.pop("step_rate_Hz") > 0
    assert runs[0] == runs[1]
    # the start event says the report was not asked for (a reported drive's says nothing, as
    # before the setting); every other event is the same but for the machine's clock
    events = [_events(d) for d in (with_report, without)]
    start = [e for e in events[1] if e["event"] == "start"][0]
    assert start["settings"].pop("report") is False
    assert "report" not in [e for e in events[0] if e["event"] == "start"][0]["settings"]
    assert events[0] == events[1]


def test_a_simulated_time_drives_begin_and_stop_events_are_on_the_controllers_clock(folders):
    # the stop's t_s was the wall clock's end less the simulated clock's start: the machine's
    # uptime, in every simulated-time drive's events
    for folder in folders:
        events = {e["event"]: e for e in _events(folder)}
        assert events["driving"]["t_s"] == 0.0
        assert events["stop"]["code"] == "completed" and events["stop"]["ticks"] == 400
        assert events["stop"]["t_s"] == pytest.approx(DURATION_S, abs=1e-9)
