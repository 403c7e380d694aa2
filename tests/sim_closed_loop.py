"""The controller closed through the simulated robot in simulated time, tick by tick, as the
served loop runs it: a simulated body started at a controller's joint targets, and the page's
stance posture. Shared by the tests that drive it so (test_stalled.py, test_step_refused.py,
test_serve_overlays.py)."""

from __future__ import annotations

from typing import Any

from hexapose import Controller, Robot
from hexapose.pose import Pose
from hexapose.runtime.bodies import SimBody

STANCE_POSE = Pose.from_euler([0.0, 0.0, 0.29], [0.0, 0.0, 0.0], "ypr")
"""the page's posture: the stance height, level"""


class NoEvents:
    """An event log that keeps nothing (the drive's log is not under test here)."""

    def write(self, *_args: Any, **_kw: Any) -> None:
        pass


def started_body(robot: Robot, controller: Controller, **settings: Any) -> SimBody:
    """A simulated body (`SimBody(robot, **settings)`) started at `controller`'s joint targets
    at time 0."""
    body = SimBody(robot, **settings)
    body.start(controller.state.joint_commands, NoEvents(), 0.0)
    return body
