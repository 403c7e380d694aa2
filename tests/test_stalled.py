"""A gait that cannot go on is stopped, never left waiting (docs/controller.md, "The gait that
stalled"): a controller that has done none of its walk for `STALLED_S` in a row stops the drive
`stalled`, naming why; and the walks that did not end under the served loop's late ticks and
holds now end, closed through the simulated robot in simulated time: on the 10 deg ramp a face
swing met just short of its foothold, whose set-back turned with the foothold's retarget; on a
2 cm step feet whose nominal places lay on the edge that the climbed band keeps feet off; on
the 15 deg ramp a stance foot pressed beyond its leg's reach."""

from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest

from hexapose import Command, Controller, Robot
from hexapose.drive.job import DriveSettings, drive
from hexapose.drive.script import CommandScript, ScriptEntry
from hexapose.options import EXIT_SUPERVISOR, stop_exit
from hexapose.runtime.bodies import SimBody
from hexapose.runtime.sources import STALLED_S
from hexapose.runtime.stops import CONTROLLER_STOPS
from hexapose.sim.ground import GroundSettings
from sim_closed_loop import STANCE_POSE, started_body

RATE = 200.0
PERIOD = 1.0 / RATE


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


def _entry(t, forward):
    return ScriptEntry(t, (forward, 0.0, 0.0), None, None, None, None, None, None)


def test_a_drive_whose_controller_can_do_none_of_its_walk_stops_stalled_naming_the_joint(robot, tmp_path):
    # the joints' speed checked at 0.001 rad/s (the walk planned at the default 6): once the
    # first legs swing, no share of a step is within it
    controller = Controller(robot, rate=RATE, limits={"max_joint_speed": 1e-3})
    walk = CommandScript([_entry(0.0, 0.0), _entry(0.2, 0.1)])
    result = drive(controller, SimBody(robot), walk, DriveSettings(duration=4.0, sim_time=True, report=False), tmp_path)
    assert result.code == "stalled" and result.code in CONTROLLER_STOPS
    assert stop_exit(result.code) == EXIT_SUPERVISOR
    assert "done none of its walk for 0.50 s" in result.reason and "joint speed" in result.reason
    # stopped STALLED_S after its last walking step, not at the end of the 4 s
    t_stop = result.summary["controller_time_s"]
    assert 0.2 + STALLED_S <= t_stop < 1.5, t_stop
    events = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert any(e.get("event") == "stop" and e.get("code") == "stalled" for e in events)
    # the same walk under the default limit walks on to its end
    free = drive(Controller(robot, rate=RATE), SimBody(robot), CommandScript([_entry(0.0, 0.0), _entry(0.2, 0.1)]),
                 DriveSettings(duration=1.5, sim_time=True, report=False), tmp_path / "free")
    assert free.code == "completed", free.reason


# the page's W: the tripod's speed limit at the page's 1 s cycle; the wave's at its 3 s sensed
# cycle (as `hexapose serve` gives it)
PAGE_TRIPOD_W = ("tripod", 0.14923636363636367)
WAVE_W = ("wave", 0.035)

# the grounds of the served robot's walks, each with a seed whose walks did not end before
# (the walk numbered, 1 first), how many walks to run, the gait and its speed, and how soon
# after its release each walk must end (s). The seeds were found with the landing as it was
# then (`OLD_LANDING`: the slow landing and the lag undone off, the defaults since session 15),
# which these walks keep so that each still meets what it was chosen for
OLD_LANDING = {"landing_share": 0.0, "landing_lag": 0.0}

LATE_TICK_WALKS = {
    # a face swing's set-back turned with its foothold: walk 3 stalled at 13.9 s, three feet
    # in the air, for good (controller/faces.rs)
    "ramp-10deg": (GroundSettings(slope=math.radians(10.0), ramp_start=-0.6), 6, 3, PAGE_TRIPOD_W, 4.0),
    # the rear feet's nominal places on the step's edge, which the climbed band keeps feet off:
    # walk 4 stepped beside them for good (controller/footholds.rs, `place_of`)
    "step-2cm": (GroundSettings(step_height=0.02, step_start=0.35), 3, 4, PAGE_TRIPOD_W, 4.0),
    # a stance foot pressed past its leg's reach while the clock waited for a searching foot:
    # every share of the step out of reach, walk 6 stalled (controller/touchdown.rs)
    "ramp-15deg": (GroundSettings(slope=math.radians(15.0), ramp_start=-0.6), 2, 6, PAGE_TRIPOD_W, 4.0),
    # the wave: walk 5 stood 5 mm short of a place an edge band moved at each of its landings
    # and stepped on for good, one lift-off a cycle (controller/footholds.rs, `HOME_STEPS`);
    # its walks end within three of its 3 s cycles. The longest end after a release, over
    # seeds 1-12 (five walks each): 4.3-7.3 s before the lift-off's wait for a lost load
    # (`LOST_LOAD_WAIT_S`), 4.3-8.7 s with it (this seed's first walk 8.655 s: a risen swing
    # at the face, the clock held 1.25 s for it; the bound was 8.5 s)
    "step-4cm-wave": (GroundSettings(step_height=0.04, step_start=0.35), 5, 5, WAVE_W, 9.0),
}


@pytest.mark.parametrize("ground", list(LATE_TICK_WALKS))
def test_under_the_served_loops_late_ticks_and_holds_every_walk_ends_soon_after_its_release(robot, ground):
    # the served loop's wall clock in simulated time: the controller is fed the simulated
    # body's attitude and loads each tick, as `serve --loads` does; 3 % of ticks late by 5-45 ms
    # (the physics waits, then catches up in one go: the ticks after it find it unmoved), 0.3 %
    # holds of 50-100 ms (the later deadlines move on by it); W held 0.3-2.5 s at random. Seeded
    settings, seed, walks, (gait, speed), end_s = LATE_TICK_WALKS[ground]
    rng = random.Random(seed)
    controller = Controller(robot, correction="rolling", rate=RATE, level=True, limits=OLD_LANDING)
    body = started_body(robot, controller, ground=settings)
    # the page's posture and its W: the speed limit at the page's 1 s cycle
    stand = Command(velocity=(0.0, 0.0, 0.0), pose=STANCE_POSE, gait=gait, step_height=0.03, cycle_time=1.0)
    forward = Command(velocity=(speed, 0.0, 0.0), pose=STANCE_POSE, gait=gait, step_height=0.03, cycle_time=1.0)
    k, held_s, worst_stall = 0, 0.0, 0.0

    def tick(command):
        nonlocal k, held_s, worst_stall
        q = controller.step(command, body.attitude(), None, body.feet()[0])
        body.send(q, k)
        k += 1
        late, r = 0.0, rng.random()
        if r < 0.003:
            held_s += rng.uniform(0.05, 0.1)
        elif r < 0.03:
            late = rng.uniform(0.005, 0.045)
        body.advance(k * PERIOD + held_s + late)
        worst_stall = max(worst_stall, controller.state.stalled_s)

    for _ in range(int(rng.uniform(0.5, 5.0) / PERIOD)):
        tick(stand)
    ends = []
    walked_ticks = 0
    for _walk in range(walks):
        n_forward = int(rng.uniform(0.3, 2.5) / PERIOD)
        walked_ticks += n_forward
        for _ in range(n_forward):
            tick(forward)
        released = k
        while controller.state.walking and k - released < (end_s + 2.0) / PERIOD:
            tick(stand)
        ends.append((k - released) * PERIOD)
        assert not controller.state.walking, (f"walk {_walk + 1} still walking {end_s + 2.0:g} s after its release "
                                              f"(stalled {controller.state.stalled_s:.2f} s: "
                                              f"{controller.state.stalled_reason})")
        for _ in range(int(rng.uniform(0.2, 3.0) / PERIOD)):
            tick(stand)
    # each walk ends within a cycle or three (the tripod: 0.8-3.0 s over 64 seeds of the
    # ramp), never stalled for long
    assert max(ends) < end_s and worst_stall < STALLED_S, (ends, worst_stall)
    # and it walked: at least half the way it was commanded (0.58-0.92 of it in these walks:
    # each starts and stops through the command's filters, and the ground sensed slows the
    # tripod). Its walks' lengths follow the seed's stream, which the ticks each walk takes to
    # end move: a fixed distance, 0.25 m once, failed on the wave's 4 cm step after a change to
    # the risen swing that left it 91 % of its 0.27 m, as before 92 % of 0.37 m
    commanded = speed * walked_ticks * PERIOD
    assert float(body.position()[0]) > 0.5 * commanded, (float(body.position()[0]), commanded)
