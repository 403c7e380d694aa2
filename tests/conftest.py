"""Test-session setup shared by every test file."""

import os
import sys

import pytest

# MuJoCo fixes its GL backend when first imported, and test files import it before hexapose
# gets the chance to ask for EGL (hexapose/sim/__init__.py): ask here, so the experiment's
# off-screen snapshots render in-process as they do from the command line
if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="module")
def robot():
    """The default robot (the paper's hexapod), once per test module."""
    from hexapose import Robot

    return Robot.default()


@pytest.fixture
def make_virtual(robot):
    """Start virtual robots of `robot` (the fixture above, or a module's own) with VirtualSettings(**kw);
    all are stopped at the end, and none may have failed."""
    from hexapose.hardware.virtual import VirtualRobot, VirtualSettings

    started = []

    def make(**kw):
        v = VirtualRobot(robot.spec, VirtualSettings(**kw)).start()
        started.append(v)
        return v

    try:
        yield make
    finally:
        for v in started:
            v.stop()
    for v in started:
        assert v.error is None, v.error
