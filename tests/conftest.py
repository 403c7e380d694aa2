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
# `make test` runs the tests in parallel (pytest-xdist), then these alone, one at a time: they
# run on the wall clock (the virtual robot over its pty links, drives in real time, watchdogs,
# the server and the browser), and the load of parallel workers would make them late and fail
# for no fault of the code. Marked here rather than in each file so that a new test in these
# modules, or a new test on the virtual robot anywhere, is kept serial without anyone
# remembering to mark it; mark others with @pytest.mark.realtime.
REALTIME_MODULES = frozenset({
    "test_drive.py",          # real-time drives, keyboard teleop over a pty, watchdogs, Ctrl-C
    "test_hw_faults.py",      # the virtual robot's links failing, the watchdogs that notice
    "test_hw_readme.py",      # `hexapose virtual-robot` then `hexapose run`, two processes
    "test_hw_run.py",         # runs streamed to the virtual robot in real time
    "test_hw_virtual.py",     # the virtual robot's pty links
    "test_serve.py",          # the server's real-time loop and its clients
    "test_serve_browser.py",  # chromium driving the page
    "test_serve_browser_posture.py",  # chromium: the pose sliders, the held roll, a walk
})
# a test that takes one of these runs the virtual robot (a real-time thread on pty links)
REALTIME_FIXTURES = frozenset({"make_virtual", "virtual"})


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.path.name in REALTIME_MODULES or REALTIME_FIXTURES.intersection(item.fixturenames):
            item.add_marker(pytest.mark.realtime)
