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


# --- the real-time tests ----------------------------------------------------------------------
# `make test` runs the tests in parallel (pytest-xdist), then those marked `realtime` alone, one
# at a time: they run on the wall clock (the virtual robot over its pty links, drives in real
# time, watchdogs, the server's loop and the browser), and the load of parallel workers would
# make them late and fail for no fault of the code. Each such test is marked where it is written
# (@pytest.mark.realtime, or a module's `pytestmark` when every test of it is one); the others of
# the same modules (refused arguments, file checks, the kinematics mode, --sim-time drives) run
# in parallel. A test that takes one of these fixtures runs the virtual robot (a real-time
# thread on pty links) and is marked here, so that a new one is kept serial without anyone
# remembering to mark it.
REALTIME_FIXTURES = frozenset({"make_virtual", "virtual"})


def pytest_collection_modifyitems(config, items):
    for item in items:
        if REALTIME_FIXTURES.intersection(item.fixturenames):
            item.add_marker(pytest.mark.realtime)
