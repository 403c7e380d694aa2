"""The page's overlays on the simulated ground (serve/overlays.py), and the gait controls' limits
and refusals at the server's boundary: no browser, simulated time only."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hexapose.controller import Controller
from hexapose.errors import HexaposeError
from hexapose.runtime import SimBody
from hexapose.serve.messages import MAX_DUTY, PageBounds, duty_ranges
from hexapose.serve.overlays import cog_on_plane
from hexapose.serve.session import PageSource
from hexapose.sim.ground import GroundSettings
from sim_closed_loop import started_body


def _frame_on(robot, ground: GroundSettings, settle_s: float = 0.4) -> tuple[dict, SimBody, Controller]:
    """The page's frame of the stance on `ground` (the simulated body settled, simulated time)."""
    controller = Controller(robot, rate=200.0, level=True)
    body = started_body(robot, controller, ground=ground)
    body.advance(settle_s)
    source = PageSource(controller, lambda _f: None)
    state = controller.state
    frame = source.frame(0, 0.0, state.joint_commands, state, body.attitude(), body, body.feet()[0])
    return frame, body, controller


def test_on_a_ramp_the_contacts_polygon_and_cog_lie_on_the_ramp_not_the_controllers_plane(robot):
    ground = GroundSettings(slope=math.radians(10.0), ramp_start=-0.6)  # every foot on the ramp
    frame, body, controller = _frame_on(robot, ground)
    contacts = np.array(frame["contacts"])
    touching = body.sim.foot_contacts()
    loaded = touching.normal_force > 0.5
    assert loaded.sum() >= 5, touching.normal_force
    # each loaded foot's marker is where MuJoCo has its contact, to 3 mm
    err = np.linalg.norm(contacts[loaded] - touching.p_WA[loaded], axis=1)
    assert err.max() < 3e-3, err
    # and on the ramp's surface (the controller's own contacts are on its flat plane, 50 mm
    # and more below the ramp here: the bug this replaces)
    surface = np.array([ground.height_at(x, y) for x, y in contacts[:, :2].tolist()])
    assert np.abs(contacts[loaded, 2] - surface[loaded]).max() < 3e-3
    below = surface - np.asarray(controller.state.contacts)[:, 2]
    assert below.min() > 0.04, below
    support = np.array(frame["support"])
    assert support.shape[1] == 3 and len(support) >= 3
    for v in support:
        # each vertex is a stance foot's contact, on the ramp
        assert np.linalg.norm(contacts - v, axis=1).min() == 0.0
        assert v[2] == pytest.approx(ground.height_at(v[0], v[1]), abs=3e-3)
    # the COG: the simulated body's, straight down onto the feet's plane (here the ramp's)
    cog = frame["cog"]
    p = body.position()
    assert cog[:2] == pytest.approx(p[:2].tolist(), abs=1e-12)
    assert len(cog) == 3 and cog[2] == pytest.approx(ground.height_at(cog[0], cog[1]), abs=3e-3)


def test_on_flat_ground_the_overlays_stay_at_zero_height(robot):
    frame, _body, _c = _frame_on(robot, GroundSettings(), settle_s=0.2)
    # the feet's contacts on the ground within a millimetre (a simulated foot sinks a little)
    assert np.abs(np.array(frame["support"])[:, 2]).max() < 1e-3 and abs(frame["cog"][2]) < 1e-3
    stance = np.array(frame["in_stance"])
    assert np.abs(np.array(frame["contacts"])[stance, 2]).max() < 1e-3


def test_the_cog_is_projected_vertically_onto_the_plane_fitted_to_the_support():
    plane = lambda x, y: 0.1 * x - 0.05 * y + 0.2  # noqa: E731
    pts = np.array([[0.3, 0.1], [-0.2, 0.25], [-0.25, -0.2], [0.2, -0.3]])
    vertices = np.column_stack([pts, [plane(x, y) for x, y in pts]])
    assert cog_on_plane(np.array([0.01, 0.02]), vertices) == pytest.approx(plane(0.01, 0.02), abs=1e-12)
    # two vertices (or a line): their mean height, not a plane through nothing
    assert cog_on_plane(np.array([5.0, 5.0]), vertices[:2]) == pytest.approx(vertices[:2, 2].mean())
    line = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.1], [2.0, 0.0, 0.2]])
    assert cog_on_plane(np.array([0.0, 3.0]), line) == pytest.approx(0.1)


def test_the_gait_controls_ranges_are_the_cores_and_beyond_them_is_refused_with_the_range(robot):
    lim = Controller(robot).limits
    ranges = duty_ranges(robot)
    # one group in the air at a time: tripod 2 groups, ripple 3 (legs a side), wave 6
    assert ranges == {"tripod": [0.5, MAX_DUTY], "ripple": [pytest.approx(2 / 3), MAX_DUTY],
                      "wave": [pytest.approx(5 / 6), MAX_DUTY]}
    # each gait's least duty is one the core takes, and one below it the core refuses
    for gait, (lo, hi) in ranges.items():
        Controller(robot, gait=gait, duty=lo)
        Controller(robot, gait=gait, duty=hi)
        with pytest.raises(HexaposeError):
            Controller(robot, gait=gait, duty=lo - 0.01)
    b = PageBounds.from_limits(lim)
    assert b.cycle_time_s == pytest.approx(10 * lim["max_cycle_time"])


def test_the_server_refuses_a_cycle_time_or_duty_beyond_its_range_saying_the_range(robot, tmp_path):
    from hexapose.serve.server import Server, ServeSettings

    server = Server(robot, ServeSettings(port=0), tmp_path, None)  # not started: its checks only
    server.controller = Controller(robot)
    check = server.tabs._driving
    for bad, words in ((0, "cycle time 0 s is out of range: 0.001 to 100 s"),
                       (-1, "out of range"), (101, "out of range: 0.001 to 100 s"),
                       ("1", "must be a number"), (True, "must be a number")):
        with pytest.raises(HexaposeError, match=words):
            check({"type": "cycle_time", "s": bad}, "cycle_time")
    check({"type": "cycle_time", "s": 2.5}, "cycle_time")  # within: the controller's to clamp
    for bad in (0.49, 0.96, 1.0, float("nan")):
        with pytest.raises(HexaposeError, match=r"the tripod gait's duty factor .*0\.5 to 0\.95"):
            check({"type": "configure", "duty": bad}, "configure")
    check({"type": "configure", "duty": 0.5}, "configure")
    hello_limits = server._hello()["gait_limits"]
    assert hello_limits == {"max_cycle_time": pytest.approx(lim_of(robot)["max_cycle_time"]),
                            "max_step_height": pytest.approx(lim_of(robot)["max_step_height"]),
                            "duty": duty_ranges(robot)}


def lim_of(robot):
    return Controller(robot).limits


def test_on_a_step_the_overlays_are_on_its_top(robot):
    ground = GroundSettings(step_height=0.05, step_start=-0.6)  # every foot on the step's top
    frame, body, _c = _frame_on(robot, ground)
    stance = np.array(frame["in_stance"])
    contacts = np.array(frame["contacts"])
    assert np.abs(contacts[stance, 2] - 0.05).max() < 1e-3
    assert np.abs(np.array(frame["support"])[:, 2] - 0.05).max() < 1e-3
    assert abs(frame["cog"][2] - 0.05) < 1e-3 and frame["cog"][:2] == pytest.approx(body.position()[:2].tolist())
