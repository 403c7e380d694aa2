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

from hexapose import Robot
from hexapose.drive.ramp import UNLOADED_N, RampWalk, run_ramp
from hexapose.runtime.stops import CONTROLLER_STOPS, SUPERVISOR_STOPS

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


# each gait with the edge 35 cm behind the body; and the ripple with it 5 mm nearer, where the
# refused foot searched down 1.1 cm past the edge (its face 1 mm from the foot's side): its swing
# back went along while it rose, into the face 4.7 cm below the top, and the leg levered the
# body off every foot (the supervisor's `unloaded` stop, before `swing_point_back`)
@pytest.mark.parametrize("gait, edge_m", [("tripod", -0.35), ("ripple", -0.35), ("ripple", -0.345)])
def test_a_7cm_step_down_is_refused_by_the_controller_before_the_supervisor_level_and_every_foot_loaded(
        robot, tmp_path, gait, edge_m):
    walk = RampWalk(**{**STEP_DOWN_7CM.__dict__, "gait": gait, "ledge_start": edge_m})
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
    assert abs(m.climbed_m) < 0.003
    # the walk got to the edge (its rear feet 8 cm from it) and no further
    assert 0.05 < m.walked_m < 0.15
