"""The page on a ramp at three window sizes, in one tab (a fresh tab costs 4-6 s): the view fills
its box, the boxes over it do not cover each other, the panel's controls stay inside it, the
overlays are drawn on the ramp under the feet, the camera resets and follows, the gait controls
show the controller's limits and reach the controller, the status box lives in both modes.
Takes a screenshot at each size (into the test's temporary folder; into docs/images/serve-WxH.png,
the pictures of docs/serve.md and the README, only with HEXAPOSE_DOCS_IMAGES=1: `make
docs-images`, so that a test run leaves the checkout as it was) and prints the frame rate at each
size (not asserted: the machine is shared)."""

from __future__ import annotations

import json
import math
import os
import pathlib
import time

import numpy as np
import pytest

from served import serving
from test_serve_browser import HEXAPOSE, Tab, _hold_key, browser  # noqa: F401 - fixtures

pytestmark = pytest.mark.realtime  # chromium against a live server in real time

SLOPE_DEG, RAMP_START = 10.0, -0.6  # every foot on the ramp from the start
SIZES = [(800, 600), (1280, 800), (1920, 1080)]
# s: a hang guard on a walk's end after W is let go (the gait ends its cycle: a second or two
# here, many more on a loaded machine, where the served loop holds its gait through stalls)
WALK_ENDS_S = 40.0
DOCS_IMAGES = pathlib.Path(__file__).resolve().parents[1] / "docs" / "images"


@pytest.fixture(scope="module")
def images(tmp_path_factory) -> pathlib.Path:
    """Where the screenshots go: docs/images with HEXAPOSE_DOCS_IMAGES=1, else a temporary folder."""
    return DOCS_IMAGES if os.environ.get("HEXAPOSE_DOCS_IMAGES") == "1" else tmp_path_factory.mktemp("images")


@pytest.fixture(scope="module")
def ramp_server(tmp_path_factory):
    # (--log-ticks: each loop's per-tick logs, to see what the served robot did if a test fails)
    with serving(HEXAPOSE, tmp_path_factory.mktemp("serve-ramp"),
                 "--slope-deg", str(SLOPE_DEG), "--ramp-start", str(RAMP_START), "--loads",
                 "--log-ticks") as served:
        yield served


@pytest.fixture(scope="module")
def ramp_tab(browser, ramp_server):  # noqa: F811 - the fixture of test_serve_browser
    t = Tab(browser, ramp_server["url"])
    try:
        yield t
    finally:
        t.close()


def _box(tab: Tab, selector: str) -> dict:
    return tab.js(f"(() => {{ const r = document.querySelector('{selector}').getBoundingClientRect(); "
                  f"return {{l: r.left, t: r.top, r: r.right, b: r.bottom, w: r.width, h: r.height}}; }})()")


def _overlap(a: dict, b: dict) -> bool:
    return a["l"] < b["r"] and b["l"] < a["r"] and a["t"] < b["b"] and b["t"] < a["b"]


def _height_at(x: float) -> float:
    return max(0.0, (x - RAMP_START) * math.tan(math.radians(SLOPE_DEG)))


@pytest.mark.parametrize("size", SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_at_each_size_the_view_fills_its_box_nothing_covers_the_status_and_the_overlays_are_on_the_ramp(ramp_tab, size, images):
    tab = ramp_tab
    tab.page.set_viewport_size({"width": size[0], "height": size[1]})
    tab.page.mouse.move(5, 5)
    tab.js("window.hexapose.scene.resetCamera()")
    time.sleep(1.0)
    drawn = tab.js("window.hexapose.drawn")
    tab.wait(f"window.hexapose.drawn > {drawn + 5}")
    # the canvas fills the view's box, and its drawing buffer has the box's shape
    sizes = tab.js("window.hexapose.scene.sizes()")
    view = _box(tab, "#view")
    assert abs(sizes["box"][0] - view["w"]) <= 1 and abs(sizes["box"][1] - view["h"]) <= 1, (sizes, view)
    bw, bh = sizes["buffer"]
    assert abs(bw / bh - view["w"] / view["h"]) < 0.02, (sizes, view)
    assert bw * bh <= 320000 * 1.02, sizes  # the pixel budget (scene.js MAX_PIXELS)
    # the boxes over the view: the status line is not covered by the camera's buttons or the fps
    status, corner, stick = _box(tab, "#status"), _box(tab, "#corner"), _box(tab, "#joystick")
    assert not _overlap(status, corner) and not _overlap(stick, corner), (status, corner, stick)
    # the panel's controls inside the panel (no slider off its right edge), one element a name
    panel = _box(tab, "#panel")
    for sel in ("#step-height", "#cycle-time", "#duty", "#pose-z", "#record"):
        el = _box(tab, sel)
        assert panel["l"] <= el["l"] and el["r"] <= panel["r"], (sel, el, panel)
    assert tab.js("document.querySelectorAll('[id=control]').length") == 1
    assert tab.js("(() => { const p = document.getElementById('panel'); return p.scrollWidth <= p.clientWidth; })()")
    # the overlays on the ramp under the feet: the stance feet's markers on its surface (the
    # controller's plane is 100 mm and more below it here), the polygon's corners at them
    f = tab.frame()
    contacts = np.array(f["contacts"])
    stance = np.array(f["in_stance"])
    for x, _y, z in contacts[stance].tolist():
        assert abs(z - _height_at(x)) < 4e-3, (x, z, _height_at(x))
    # drawn there too: each stance foot's marker on the ramp (its lowest point is 50 mm above
    # the flat plane and more)
    drawn_markers = np.array(tab.js("window.hexapose.scene.markers.map(m => m.position.toArray())"))
    for x, _y, z in drawn_markers[stance].tolist():
        assert abs(z - _height_at(x)) < 4e-3 and z > 0.04, (x, z)
    poly = tab.js("(() => { const g = window.hexapose.scene.polygon.geometry; const a = g.attributes.position; "
                  "const out = []; for (let i = 0; i < g.drawRange.count && i < 16; i++) out.push([a.getX(i), a.getY(i), a.getZ(i)]); "
                  "return out; })()")
    assert len(poly) >= 3 and all(abs(z - 0.002 - _height_at(x)) < 6e-3 for x, _y, z in poly), poly
    cog_z = tab.js("window.hexapose.scene.cog.position.z")
    assert abs(cog_z - _height_at(f["cog"][0])) < 6e-3
    # the frame rate at this size while the frames stream in (reported, not asserted): once a
    # second over 4 s for docs/serve.md's table (`make docs-images`), one reading in a test run
    # (the 3 s more at each size were 9 s of the page's real-time run, `make test`'s longest)
    fps = []
    for _ in range(4 if os.environ.get("HEXAPOSE_DOCS_IMAGES") == "1" else 1):
        time.sleep(1.0)
        fps.append(tab.js("window.hexapose.fps"))
    sizes = tab.js("window.hexapose.scene.sizes()")
    frame_ms = tab.js("window.hexapose.scene.frameMs(5)")  # one frame drawn and waited for
    print(f"\nview at {size[0]}x{size[1]} (load {os.getloadavg()[0]:.1f}): box {view['w']:.0f}x{view['h']:.0f}, "
          f"buffer {sizes['buffer'][0]}x{sizes['buffer'][1]} (scale {sizes['scale']:.2f}), "
          f"fps {', '.join(f'{v:.1f}' for v in fps)}, a frame drawn and waited for {frame_ms:.0f} ms")
    # the docs' picture at every pixel of the view (the page itself draws at the scale above)
    tab.js("(() => { const h = window.hexapose; h.fixedResolution = true; h.scene.maxPixels = Infinity; h.scene.setScale(1); })()")
    drawn = tab.js("window.hexapose.drawn")
    tab.wait(f"window.hexapose.drawn > {drawn + 2}")
    shot = images / f"serve-{size[0]}x{size[1]}.png"
    tab.page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000  # a drawn view, not an empty one
    tab.js("(() => { const h = window.hexapose; h.scene.maxPixels = 320000; h.scene.setScale(0.5); h.fixedResolution = false; })()")


def test_the_camera_resets_and_follows_the_body_and_stays_put_when_not_following(ramp_tab):
    tab = ramp_tab
    tab.page.set_viewport_size({"width": 1280, "height": 800})
    offset = "(() => { const s = window.hexapose.scene; return s.camera.position.clone().sub(s.controls.target).toArray(); })()"
    # moved away (as a drag would), then C: back behind the body, looking at it
    tab.js("window.hexapose.scene.camera.position.add({x: 0.7, y: 0.4, z: -0.5}); window.hexapose.scene.controls.update()")
    tab.page.keyboard.press("c")
    assert np.allclose(tab.js(offset), [1.0, 0.6, 1.15], atol=1e-9)
    # following: after walking, the body is at the view's centre
    _hold_key(tab, "w", 2.0)
    tab.wait("window.hexapose.frame.walking === false", WALK_ENDS_S)
    time.sleep(1.0)  # the camera glides to the body
    assert np.allclose(tab.js("window.hexapose.scene.bodyOnScreen()"), [0.5, 0.5], atol=0.03)
    # F: no longer following; the camera stays where it is while the body walks away
    tab.page.keyboard.press("f")
    assert tab.js("document.getElementById('camera-follow').checked") is False
    target = tab.js("window.hexapose.scene.controls.target.toArray()")
    _hold_key(tab, "w", 2.0)
    tab.wait("window.hexapose.frame.walking === false", WALK_ENDS_S)
    time.sleep(0.5)
    assert np.allclose(tab.js("window.hexapose.scene.controls.target.toArray()"), target, atol=1e-9)
    assert np.linalg.norm(np.subtract(tab.js("window.hexapose.scene.bodyOnScreen()"), [0.5, 0.5])) > 0.03
    tab.page.keyboard.press("f")
    assert tab.js("document.getElementById('camera-follow').checked") is True


def test_the_gait_controls_show_the_controllers_limits_and_reach_the_controller(ramp_tab, ramp_server):
    tab = ramp_tab
    g = tab.js("window.hexapose.hello.gait_limits")
    assert tab.js("+document.getElementById('step-height').max") == math.floor(g["max_step_height"] * 1000)
    assert tab.js("+document.getElementById('cycle-time').max") == g["max_cycle_time"]
    assert f"{g['max_cycle_time']:g} s (max_cycle_time" in tab.js("document.getElementById('cycle-time-ends').textContent")
    lo, hi = g["duty"]["tripod"]
    assert tab.js("[+document.getElementById('duty').min, +document.getElementById('duty').max]") == [lo, hi]
    assert "0.50 to 0.95 for tripod" in tab.js("document.getElementById('duty-ends').textContent")
    # a cycle time reaches the controller (it takes it at a cycle's start: a few steps walk it)
    tab.set_slider("cycle-time", 1.6)
    tab.page.keyboard.down("w")
    try:
        tab.wait("Math.abs(window.hexapose.frame.cycle_time - 1.6) < 1e-9", WALK_ENDS_S)
    finally:
        tab.page.keyboard.up("w")
    tab.wait("window.hexapose.frame.walking === false", WALK_ENDS_S)
    # a duty is a new controller's: the configuration in force says it, and the cycle carries over
    tab.page.evaluate("() => { const d = document.getElementById('duty'); d.value = 0.6; "
                      "d.dispatchEvent(new Event('change', {bubbles: true})); }")
    tab.wait("window.hexapose.config.duty === 0.6", 20.0)
    tab.wait("window.hexapose.frame && Math.abs(window.hexapose.frame.cycle_time - 1.6) < 1e-9", 20.0)
    assert tab.js("document.getElementById('duty-v').value") == "0.60"
    # `serve --loads` reaches every loop's controller, the new duty's too (each loop's start
    # event), and the page says it. The page hears of the new configuration before the new loop
    # writes its start event (and the old loop's frames already had the cycle time), so the
    # second start is waited for, not expected at once
    starts = _loop_starts(ramp_server["out"], at_least=2, timeout_s=20.0)
    assert len(starts) >= 2 and all(e["settings"]["loads"] is True for e in starts), starts
    assert tab.js("document.getElementById('body-kind').textContent") == "simulated, feet's loads"
    # `serve --log-ticks`: the first loop (ended by the duty's restart) kept its per-tick logs,
    # a row a tick, the stop in its run.json
    first = ramp_server["out"] / "loop-1"
    ticks = json.loads((first / "run.json").read_text())["ticks"]
    for name in ("joints.csv", "state.csv", "feet.csv", "attitude.csv"):
        assert len((first / name).read_text().splitlines()) == ticks + 1, name


def _loop_starts(out: pathlib.Path, at_least: int, timeout_s: float) -> list[dict]:
    """The start events of the served loops' run folders, read until there are `at_least` of them
    or `timeout_s` has passed (a loop writes its start event a moment after it begins)."""
    deadline = time.monotonic() + timeout_s
    while True:
        starts = []
        for path in sorted(out.glob("loop-*/events.jsonl")):
            lines = path.read_text().splitlines()
            events = [json.loads(line) for line in lines[:-1]]  # the last line may be half written
            if lines:
                try:
                    events.append(json.loads(lines[-1]))
                except json.JSONDecodeError:
                    pass
            starts += [e for e in events if e["event"] == "start"][:1]
        if len(starts) >= at_least or time.monotonic() > deadline:
            return starts
        time.sleep(0.1)


def test_the_status_box_is_live_in_the_kinematics_mode_and_the_plot_ticks_read_apart(ramp_tab):
    tab = ramp_tab
    tab.page.check("input[name=mode][value=kinematics]")
    tab.wait("window.hexapose.solved !== null")
    first = tab.page.inner_text("#status")
    time.sleep(0.6)
    second = tab.page.inner_text("#status")
    assert "kinematics: solved" in second and first != second  # the live robot's time moves on
    tab.page.check("input[name=mode][value=live]")
    labels = tab.js("[window.hexapose.tickLabels([-0.1, -0.05, 0, 0.05, 0.1]), window.hexapose.tickLabels([0, 0.25, 0.5]),"
                    " window.hexapose.tickLabels([0, 20, 40]), window.hexapose.tickLabels([-1e-17, 0.001, 0.002])]")
    assert labels == [["-0.10", "-0.05", "0.00", "0.05", "0.10"], ["0.00", "0.25", "0.50"], ["0", "20", "40"],
                      ["0.000", "0.001", "0.002"]]
