"""The reachable posture ranges (`Controller.posture_ranges`, the core's `reach`) checked
independently: each end is solved by `Robot.solve` with every solved point clear of its coxa
axis (the clearance computed here from the angles, not by the core), and a little beyond an
end that is not the controller's own bound is refused by one or the other; and the jam of
issue 16 (a 29 deg roll held, then centre and walk) no longer happens, every correction and
gait, open loop and levelled.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import hexapose
from hexapose import Command, Pose
from hexapose.errors import HexaposeError

ROBOT = hexapose.Robot.default()
RATE = 200.0
ANGLES = ("roll", "pitch", "yaw")


def _pose(stance_h: float, axis: str, value: float) -> Pose:
    p = {"x": 0.0, "y": 0.0, "height": stance_h, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
    p[axis] = value
    return Pose.from_euler([p["x"], p["y"], p["height"]], [p["yaw"], p["pitch"], p["roll"]], "ypr")


def _nearest_to_coxa_axis(q: np.ndarray, corrected: bool) -> float:
    """The least horizontal distance (m) of any leg's solved point (the foot's centre with a
    correction, the tip without) from its coxa axis, from the joint angles alone."""
    r = ROBOT.foot_radius if corrected else 0.0
    nearest = math.inf
    for leg, (q1, q2, q3) in zip(ROBOT.spec.legs, q):
        s = leg.tibia_length - r
        rho = leg.coxa_length + leg.femur_length * math.cos(q2) + s * math.cos(q2 + q3)
        nearest = min(nearest, abs(rho))
    return nearest


def _reachable(pose: Pose, correction: str, clearance: float) -> bool:
    try:
        q = ROBOT.solve(pose, correction=correction)
    except HexaposeError:
        return False
    return _nearest_to_coxa_axis(q, correction != "none") >= clearance * (1 - 1e-9)


@pytest.mark.parametrize("correction", ["rolling", "none", "paper", "holonomic"])
def test_each_posture_range_end_is_solvable_and_just_beyond_is_not(correction):
    c = hexapose.Controller(ROBOT, correction=correction, rate=RATE)
    ranges = c.posture_ranges()
    lim = c.limits
    clearance = lim["min_coxa_clearance"]
    h0 = float(ROBOT.stance_pose.position[2])
    bounds = {"x": (-lim["max_offset"], lim["max_offset"]), "y": (-lim["max_offset"], lim["max_offset"]),
              "height": tuple(lim["height_range"]), **{a: (-lim["max_tilt"], lim["max_tilt"]) for a in ANGLES}}
    assert set(ranges) == set(bounds)
    beyond_checked = 0
    for axis, (lo, hi) in ranges.items():
        assert bounds[axis][0] <= lo < (h0 if axis == "height" else 0.0) < hi <= bounds[axis][1], (axis, lo, hi)
        for end, value, outward in ((0, lo, -1.0), (1, hi, 1.0)):
            assert _reachable(_pose(h0, axis, value), correction, clearance), (axis, value)
            if value != bounds[axis][end]:
                beyond = value + outward * 1e-4
                assert not _reachable(_pose(h0, axis, beyond), correction, clearance), (axis, beyond)
                beyond_checked += 1
    # height, roll, pitch and yaw end inside the controller's bounds (the legs limit them);
    # the offsets at the bound (61 mm, the stride)
    assert beyond_checked == 8
    # the numbers the page used to offer and the robot did not reach (issue 16)
    assert 0.150 < ranges["height"][0] < 0.160 and 0.395 < ranges["height"][1] < 0.400
    assert math.degrees(ranges["yaw"][1]) < 20.0


def _hold_then_centre_and_walk(correction: str, gait: str, level: bool, pose: Pose) -> tuple[float | None, float]:
    c = hexapose.Controller(ROBOT, correction=correction, gait=gait, rate=RATE, level=level)
    attitude = np.eye(3)
    hold = Command(velocity=(0.0, 0.0, 0.0), pose=pose)
    for _ in range(int(3.0 * RATE)):
        c.step(hold, attitude=attitude if level else None)
        attitude = c.state.pose.rotation
    v = 0.5 * c.limits["max_forward"]
    h0 = float(ROBOT.stance_pose.position[2])
    walk = Command(velocity=(v, 0.0, 0.0), pose=Pose.from_euler([0, 0, h0], [0, 0, 0], "ypr"))
    x0 = c.state.heading[0]
    back = None
    for k in range(int(5.0 * RATE)):
        c.step(walk, attitude=attitude if level else None)
        attitude = c.state.pose.rotation
        p = c.state.posture
        home = max(abs(a) for a in p[3:]) < math.radians(0.1) and abs(p[2] - h0) < 1e-3 and abs(p[0]) < 1e-3 and abs(p[1]) < 1e-3
        back = (back if back is not None else k / RATE) if home else None
    return back, (c.state.heading[0] - x0) / (v * 5.0)


@pytest.mark.parametrize("level", [False, True], ids=["open-loop", "levelled"])
@pytest.mark.parametrize("gait", ["tripod", "ripple", "wave"])
@pytest.mark.parametrize("correction", ["rolling", "none", "paper", "holonomic"])
def test_a_29_deg_roll_held_then_centred_levels_within_3_s_and_walks(correction, gait, level):
    h0 = float(ROBOT.stance_pose.position[2])
    for roll in (29.0, -29.0):
        back, share = _hold_then_centre_and_walk(correction, gait, level,
                                                 Pose.from_euler([0, 0, h0], [0, 0, roll], "ypr", degrees=True))
        assert back is not None and back <= 3.0, (roll, back)
        assert share >= 0.7, (roll, share)  # of the distance commanded over 5 s, the start included


@pytest.mark.parametrize("correction", ["rolling", "none"])
def test_every_posture_axis_at_its_old_slider_end_then_centred_walks(correction):
    c = hexapose.Controller(ROBOT, correction=correction, rate=RATE)
    lim = c.limits
    h0 = float(ROBOT.stance_pose.position[2])
    t, o = lim["max_tilt"], lim["max_offset"]
    cases = [([0, 0, lim["height_range"][0]], [0, 0, 0]), ([0, 0, lim["height_range"][1]], [0, 0, 0]),
             ([o, 0, h0], [0, 0, 0]), ([0, -o, h0], [0, 0, 0]), ([0, 0, h0], [t, 0, 0]),
             ([0, 0, h0], [0, -t, 0]), ([o, o, lim["height_range"][1]], [t, t, math.radians(29)])]
    for position, ypr in cases:
        back, share = _hold_then_centre_and_walk(correction, "tripod", True, Pose.from_euler(position, ypr, "ypr"))
        assert back is not None and back <= 3.0, (position, ypr, back)
        assert share >= 0.7, (position, ypr, share)


def test_computing_the_ranges_does_not_hold_up_a_loop_in_another_thread():
    # the server computes them for the first tab while the control loop runs in the main
    # thread: the core works without the interpreter's lock (about 0.75 s with `rolling`)
    import threading
    import time

    c = hexapose.Controller(ROBOT, correction="rolling", rate=RATE)
    worker = threading.Thread(target=c.posture_ranges)
    t0 = time.monotonic()
    worker.start()
    last, gap = t0, 0.0
    while worker.is_alive():
        time.sleep(0.002)
        now = time.monotonic()
        gap, last = max(gap, now - last), now
    elapsed = last - t0
    assert elapsed > 0.2, "too quick to tell"
    assert gap < 0.5 * elapsed, (gap, elapsed)  # held, the loop would wait the whole computation
