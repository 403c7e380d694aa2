"""The page's pose controls offer what the robot can do (issue 16), in a real browser against
`hexapose serve` with the simulated robot (the fixtures of tests/test_serve_browser.py):
the sliders span each axis's reachable range (the hello's `posture_ranges`), a 29 deg roll
sent to the server anyway is held at the reach and said beside the roll slider, and after
centring the robot levels and walks on a held W: the jam of issue 16 is gone.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from test_serve_browser import Tab, browser, server, tab  # noqa: F401 - fixtures

# chromium driving the page of a live server (its loop in real time): every test here
pytestmark = pytest.mark.realtime

ROLL = "pose-a2"  # the ypr convention's third angle


def _roll_deg(R_flat: list[float]) -> float:
    R = np.asarray(R_flat).reshape(3, 3)
    return math.degrees(math.atan2(R[2, 1], R[2, 2]))


def test_the_pose_sliders_span_the_reachable_ranges_of_the_live_correction(tab):
    hello = tab.js("window.hexapose.hello")
    correction = tab.js("window.hexapose.config.correction")
    ranges = hello["posture_ranges"][correction]
    for element, axis, scale, step in (("pose-z", "height", 1000, 1), ("pose-x", "x", 1000, 1),
                                       (ROLL, "roll", 180 / math.pi, 0.5), ("pose-a0", "yaw", 180 / math.pi, 0.5),
                                       ("pose-a1", "pitch", 180 / math.pi, 0.5)):
        lo, hi = (v * scale for v in ranges[axis])
        got = tab.js(f"[+document.getElementById('{element}').min, +document.getElementById('{element}').max]")
        # the ends are inside the reach, within one step of it
        assert lo <= got[0] < lo + step + 1e-9 and hi - step - 1e-9 < got[1] <= hi, (axis, got, lo, hi)
        assert tab.js(f"document.getElementById('{element}-ends').textContent") == f"{got[0]:g}\u2026{got[1]:g}"
    # the numbers the page used to offer and the robot did not reach: height 145-435 mm, yaw 29
    assert tab.js("+document.getElementById('pose-z').min") >= 156
    assert tab.js("+document.getElementById('pose-z').max") <= 398
    assert tab.js("+document.getElementById('pose-a0').max") < 20
    # the slider's end is reached, and nothing is said to be limited
    tab.set_slider(ROLL, 1000)
    end = tab.js(f"+document.getElementById('{ROLL}').value")
    tab.wait(f"Math.abs(window.hexapose.frame.posture[3] * 180 / Math.PI - {end}) < 0.3", 10.0)
    time.sleep(0.5)
    assert tab.js(f"document.getElementById('{ROLL}-limit').textContent") == ""
    tab.page.click("#centre")
    tab.wait("Math.abs(window.hexapose.frame.posture[3]) < 0.01", 10.0)


def _hold_key_seen(tab, key: str, seconds: float) -> list[tuple]:
    """`key` held for `seconds`; every quarter second what the page held (its axes) and the
    robot's frame said (velocity, walking, clamps)"""
    tab.page.keyboard.down(key)
    seen, until = [], time.monotonic() + seconds
    try:
        while time.monotonic() < until:
            time.sleep(0.25)
            f = tab.frame()
            seen.append((tab.js("window.hexapose.heldAxes()"), f["velocity"], f["walking"], f["clamps"]))
    finally:
        tab.page.keyboard.up(key)
    return seen


def test_a_29_deg_roll_is_held_at_the_reach_said_and_after_centre_the_robot_levels_and_walks(tab):
    tab.wait("window.hexapose.frame.walking === false")
    reach = tab.js("window.hexapose.hello.posture_ranges[window.hexapose.config.correction].roll[1]")
    # 29 deg of roll sent on the page's own connection, as the old page's slider sent it
    tab.js("window.hexapose.send({type: 'pose', pose: {x: 0, y: 0, height: 0.29, "
           "angles_deg: [0, 0, 29], convention: 'ypr'}})")
    rolls = []
    for _ in range(40):  # the roll rises at its rate limit to the reach, then holds there
        time.sleep(0.25)
        rolls.append(tab.frame()["posture"][3])
        if len(rolls) > 4 and max(rolls[-4:]) - min(rolls[-4:]) < 1e-4:
            break
    held = rolls[-1]
    assert abs(held - reach) < math.radians(1.5), (math.degrees(held), math.degrees(reach))
    f = tab.frame()
    assert f["clamps"] and "hold" not in f["clamps"], f["clamps"]
    # said beside the roll slider, in degrees
    tab.wait(f"document.getElementById('{ROLL}-limit').textContent.startsWith('roll limited to')", 5.0)
    said = float(tab.js(f"document.getElementById('{ROLL}-limit').textContent").split()[3])
    assert abs(said - math.degrees(tab.frame()["posture"][3])) < 0.2
    # centre, then a held W: the body levels (the simulated body's own roll, and the
    # controller's) and the robot walks forward
    tab.page.click("#centre")
    tab.wait("Math.abs(window.hexapose.frame.posture[3]) < 0.5 * Math.PI / 180", 3.0)
    # the simulated body follows its servos a moment later (1.3 deg when the controller's roll
    # passed 0.5 deg, once): its own roll within a degree soon after
    tab.wait("Math.abs(Math.atan2(window.hexapose.frame.shown.R[7], window.hexapose.frame.shown.R[8]))"
             " < Math.PI / 180", 3.0)
    tab.wait(f"document.getElementById('{ROLL}-limit').textContent === ''", 5.0)
    start = tab.frame()
    seen = _hold_key_seen(tab, "w", 3.0)
    tab.wait("window.hexapose.frame.velocity[0] === 0 && window.hexapose.frame.walking === false", 10.0)
    end = tab.frame()
    moved = np.subtract(end["shown"]["p"], start["shown"]["p"])
    heading = math.radians(start["body"]["heading_deg"])
    forward = moved[0] * math.cos(heading) + moved[1] * math.sin(heading)
    # 3 s at up to 0.149 m/s, as a W held on a fresh robot (once, on a fresh clone, 0 m: what
    # the page held and the robot did through the hold say where it stopped)
    assert forward > 0.15, (moved, seen)
    assert abs(_roll_deg(end["shown"]["R"])) < 1.0
    assert "hold" not in end["clamps"]
    assert tab.errors == []


def test_the_status_shows_levellings_correction_to_the_ground_and_its_bound_only_while_on(tab):
    # issue 17 item 3: the correction's state and its bound visible on the page (the frame's
    # `levelling`, tests/test_ramps.py), not only in run.json
    was_on = tab.js("document.getElementById('level').checked")
    if not was_on:
        tab.page.click("#level")
    try:
        tab.wait("window.hexapose.frame.levelling !== null", 10.0)
        lv = tab.frame()["levelling"]
        tab.wait("document.getElementById('status').textContent.includes('levelling roll')", 5.0)
        text = tab.js("document.getElementById('status').textContent")
        assert f"(bound \u00b1{lv['max_correction_deg']:.1f}" in text, text
        assert "to the ground" in text and "AT BOUND" not in text, text
        tab.page.click("#level")
        tab.wait("window.hexapose.frame.levelling === null", 10.0)
        tab.wait("!document.getElementById('status').textContent.includes('levelling')", 5.0)
    finally:
        if tab.js("document.getElementById('level').checked") != was_on:
            tab.page.click("#level")
