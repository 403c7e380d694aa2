"""A step the legs cannot take is refused, never walked into (issue 17 item 1): the
controller, fed the feet's loads, stops the walk before a step down deeper than its search
reaches (`max_search_depth`, 1.6 times the 3 cm swing: 4.8 cm) with every foot back on the
ground it had, level, before the supervisor has anything to stop; closed through the
simulated robot in simulated time (`drive/ramp.py`; docs/controller.md "A step the legs
cannot take"). Before it the searching foot was taken as down 4.8 cm below the step, in the
air, and the walk went on over it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hexapose import Command, Controller, Robot
from hexapose.drive.ramp import UNLOADED_N, RampWalk, run_ramp
from hexapose.runtime.stops import CONTROLLER_STOPS, SUPERVISOR_STOPS
from hexapose.sim.ground import GroundSettings
from sim_closed_loop import STANCE_POSE, started_body

# the robot starts on a 7 cm step, its edge 35 cm behind it, and walks backwards towards it;
# 8 s of walking take it there
STEP_DOWN_7CM = RampWalk(correction="rolling", level=True, slope_deg=0.0, ledge_height=0.07,
                         ledge_start=-0.35, speed=-0.05, loads=True, walk_s=8.0)
# deg: the body at the end (0.02 and 0.03 deg reached, tripod and ripple)
LEVEL_AT_END_DEG = 0.2


def _csv(path):
    with path.open() as f:
        head = f.readline().strip().split(",")
        rows = [[float(x) if x != "" else np.nan for x in line.strip().split(",")] for line in f]
    return {h: np.array([r[i] for r in rows]) for i, h in enumerate(head)}


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


# each gait with the edge 35 cm behind the body; the ripple with it 5 mm nearer, where the
# refused foot searched down 1.1 cm past the edge (its face 1 mm from the foot's side): its swing
# back went along while it rose, into the face 4.7 cm below the top, and the leg levered the
# body off every foot (the supervisor's `unloaded` stop, before `swing_point_back`); and the
# wave (at its 3.5 cm/s) with it 5 mm further and the hardware-like sensor, where a rear foot
# had slid 5 cm down the edge's corner before the refusal: stepped off it with its swing's peak
# a step's height above where it stood, it went along through the top's edge at 112 N and
# tipped the body over the edge (`unloaded`, before the step off's height from the top). Its
# refusal comes as its walk's command stops (8.54 s of 8.5)
@pytest.mark.parametrize("gait, edge_m, speed, sensor", [("tripod", -0.35, -0.05, "perfect"),
                                                         ("ripple", -0.35, -0.05, "perfect"),
                                                         ("ripple", -0.345, -0.05, "perfect"),
                                                         ("wave", -0.355, -0.035, "hardware-like")])
def test_a_7cm_step_down_is_refused_by_the_controller_before_the_supervisor_level_and_every_foot_loaded(
        robot, tmp_path, gait, edge_m, speed, sensor):
    walk = RampWalk(**{**STEP_DOWN_7CM.__dict__, "gait": gait, "ledge_start": edge_m, "speed": speed, "sensor": sensor})
    out = tmp_path / gait
    m = run_ramp(robot, walk, out, report=False)
    # the controller's own stop (once every foot is back down and has stood 0.5 s), not the
    # supervisor's
    assert m.code == "step_refused" and m.code in CONTROLLER_STOPS and m.code not in SUPERVISOR_STOPS
    run = json.loads((out / "run.json").read_text())
    refused = run["step_refused"]
    assert refused[0]["reason"] == "too_deep" and "max_search_depth" in refused[0]["why"]
    assert refused[0]["direction"][0] < -0.99  # the walk's direction, backwards
    assert "cannot take" in run["reason"]
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    assert any(e.get("event") == "stop" and e.get("code") == "step_refused" for e in events)
    assert not any(e.get("event") == "supervisor" for e in events)
    # it stopped on the step: every foot on it, the whole foot (its contact a foot's radius in
    # from the edge: a foot the walk left on the edge's corner, at the edge itself, steps off
    # it once every foot is down) and loaded at the end, the body level, as high as it started
    feet = _csv(out / "feet.csv")
    legs = [n[:-len(".load_N")] for n in feet if n.endswith(".load_N")]
    radius = robot.foot_radius
    for n in legs:
        assert feet[f"{n}.load_N"][-1] > UNLOADED_N, f"{n} carries {feet[f'{n}.load_N'][-1]:.2f} N at the end"
        x = feet[f"{n}.contact_x_m"][-1]
        assert x > walk.ledge_start + radius, f"{n} at x {x:.4f}, on the edge at {walk.ledge_start} or off the step"
    assert max(abs(a) for a in m.tilt_end_deg) < LEVEL_AT_END_DEG
    # as high at the stop as at the walk's start (`climbed_m` is at the walk's end, before the
    # wave's stop: the foot on the corner had lowered it 1.3 cm by then)
    body = _csv(out / "attitude.csv")
    start = int(np.searchsorted(body["t_s"], walk.start_s))
    assert abs(body["z_m"][-1] - body["z_m"][start]) < 0.003, (body["z_m"][start], body["z_m"][-1])
    # the walk got to the edge (its rear feet 8 cm from it) and no further
    assert 0.05 < m.walked_m < 0.15


# what a person at the keyboard asks once refused: to turn in place (the command still
# backwards, towards the step, and 0.2 rad/s), or to walk along the step (0.03 m/s sideways)
AFTER_REFUSAL = {"turns in place": (-0.05, 0.0, 0.2), "walks along the step": (0.0, 0.03, 0.0)}


@pytest.mark.parametrize("gait", ["tripod", "ripple"])
@pytest.mark.parametrize("motion", list(AFTER_REFUSAL))
def test_refused_at_a_7cm_step_down_the_robot_turns_or_walks_along_it_every_foot_kept_off_the_edge(
        robot, gait, motion):
    # the controller with the simulated robot's loads and attitude, simulated time. The part
    # of the command towards the step is refused, the turn or the walk along it is walked, and
    # the refusal holds. Every stance foot stays a foot's radius and `EDGE_MARGIN` (5 mm) in
    # from the edge: the edge the refused foot found is kept off, and a foot the walk left on
    # its corner stepped off it first. Before, a stance foot stood on the corner (x -0.350, or
    # 6.6 mm past the radius with the tripod); and walking along the step, 0.1 mm/s of the
    # ripple's 0.03 m/s away from it lifted the refusal: its rear foot was planned 5.6 cm past
    # the edge, searched and was refused again (0.027 m along in 6 s). The body stays level,
    # on three loaded feet or more
    rate, edge = 200.0, STEP_DOWN_7CM.ledge_start
    forward, sideways, turn = AFTER_REFUSAL[motion]
    controller = Controller(robot, correction="rolling", gait=gait, rate=rate, level=True)
    body = started_body(robot, controller, ground=GroundSettings(step_height=0.07, step_start=edge))
    k = 0

    def tick(velocity):
        nonlocal k
        command = Command(velocity=velocity, pose=STANCE_POSE, gait=gait, step_height=0.03)
        q = controller.step(command, body.attitude(), None, body.feet()[0])
        body.send(q, k)
        k += 1
        body.advance(k / rate)
        return controller.state, np.asarray(body.feet()[0])

    for _ in range(100):
        tick((0.0, 0.0, 0.0))
    while controller.state.step_refused is None and k < 12 * rate:
        tick((-0.05, 0.0, 0.0))
    assert controller.state.step_refused == "too_deep"
    for _ in range(int(2 * rate)):
        tick((-0.05, 0.0, 0.0))
    heading, y = controller.state.heading[2], float(body.position()[1])
    nearest, fewest, tilt = np.inf, 6, 0.0
    for _ in range(int(6 * rate)):
        state, loads = tick((forward, sideways, turn))
        contacts = np.asarray(state.contacts)
        stance = np.asarray(state.in_stance)
        nearest = min(nearest, float(np.min(contacts[stance, 0])) - edge)
        fewest = min(fewest, int(np.sum(loads > UNLOADED_N)))
        tilt = max(tilt, float(np.degrees(np.arccos(np.clip(np.asarray(body.attitude())[2, 2], -1.0, 1.0)))))
        assert state.step_refused == "too_deep", f"the refusal lifted at {state.time:.3f} s"
    # it did what was asked: turned (10.6 and 13.9 deg of the 69 in these 6 s), or walked
    # along the step (0.175 and 0.167 m of the 0.18)
    turned = np.degrees(controller.state.heading[2] - heading)
    along = float(body.position()[1]) - y
    assert (turned > 5.0) if turn else (along > 0.5 * sideways * 6.0), (turned, along)
    assert nearest > robot.foot_radius + 0.005 - 1e-3, f"a stance foot {nearest * 1e3:.1f} mm in from the edge"
    assert fewest >= 3 and tilt < 0.3, (fewest, tilt)
