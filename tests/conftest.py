"""Test-session setup shared by every test file."""

import json
import os
import pathlib
import signal
import sys

import pytest

# MuJoCo fixes its GL backend when first imported, and test files import it before hexapose
# gets the chance to ask for EGL (hexapose/sim/__init__.py): ask here, so the experiment's
# off-screen snapshots render in-process as they do from the command line
if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")


# Ctrl-C as in a terminal: a shell starts a background job (`make test &`, a CI runner's step)
# with SIGINT ignored, and a child inherits that through exec, so the tests' Ctrl-C to a
# `hexapose` process they started (tests/test_hw_readme.py's virtual robot, which stops on
# KeyboardInterrupt) would be ignored and the process killed after its wait. A handler here makes
# the children start with SIGINT at its default, as a user's terminal gives it.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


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
    if hasattr(config, "workerinput"):  # an xdist worker of the parallel run (below)
        _order_longest_modules_first(config, items)


# --- the experiment in-process in the parallel run ----------------------------------------
# An experiment's run plays its simulations side by side in a pool of spawned processes, one per
# core (hexapose.experiment.workers). In the parallel run every core already runs a pytest-xdist
# worker, so the pool gains no time there and costs its start: each spawned interpreter imports
# numpy, MuJoCo and hexapose again (the short paper run, none + rolling: 10.6 s of CPU with the
# pool of 2, 7.9 s in-process). So in an xdist worker the experiment's default is one process,
# as on a one-core machine. The pool's own path is still tested: test_experiment_workers.py
# asks for workers=1 and workers=2 by argument and compares the two run folders byte for byte,
# a failing worker, Ctrl-C; and every command-line experiment (a subprocess) keeps the pool.
_IN_PROCESS_MODULES = ("hexapose.experiment.single", "hexapose.experiment.simulation",
                       "hexapose.experiment.seeds")


@pytest.fixture(scope="session", autouse=True)
def _experiment_in_process_under_xdist(request):
    if not hasattr(request.config, "workerinput"):
        yield
        return
    import importlib

    with pytest.MonkeyPatch.context() as mp:
        for name in _IN_PROCESS_MODULES:
            mp.setattr(importlib.import_module(name), "worker_count", lambda n_jobs: 1)
        yield


# --- the parallel phase's order: the longest modules first ----------------------------------
# pytest-xdist (`make test`: `--dist worksteal`) hands each worker a share of the tests in
# collection order and lets an idle worker take the not-yet-started tail of another's; a phase
# that starts one of its longest modules last ends with one worker busy and the other idle. So
# each xdist worker orders whole modules (a module's tests stay together, in their order, so
# that its module-scoped fixtures are set up once per worker as before) by the time they took in
# the last run this checkout recorded (pytest's cache, below), longest first, or in a fresh
# clone, which has no cache (CI's every run), by the times kept in tests/module_seconds.json (a
# fresh clone's parallel run, copied from its .pytest_cache/v/hexapose/module_seconds; only the
# order matters, so it is renewed now and then, not at every change); modules without a time (a
# new module) keep their places after them. The order is the same on every worker (xdist
# refuses workers that collected differently), since each reads the same files, which only the
# controller writes, at the end of the session. Only the order changes: every test still runs,
# with the same fixtures. The serial run (`-p no:xdist`, the `realtime` tests) keeps the
# collection order.
MODULE_SECONDS_KEY = "hexapose/module_seconds"
KEPT_MODULE_SECONDS = pathlib.Path(__file__).with_name("module_seconds.json")


def _module_of(nodeid: str) -> str:
    return nodeid.split("::", 1)[0]


def _order_longest_modules_first(config, items) -> None:
    cache = getattr(config, "cache", None)  # None with -p no:cacheprovider
    seconds = cache.get(MODULE_SECONDS_KEY, {}) if cache is not None else {}
    if (not isinstance(seconds, dict) or not seconds) and KEPT_MODULE_SECONDS.exists():
        seconds = json.loads(KEPT_MODULE_SECONDS.read_text())
    if not isinstance(seconds, dict) or not seconds:
        return
    first_index: dict[str, int] = {}
    for i, item in enumerate(items):
        first_index.setdefault(_module_of(item.nodeid), i)

    def key(item):
        module = _module_of(item.nodeid)
        recorded = seconds.get(module)
        known = isinstance(recorded, (int, float)) and recorded >= 0
        # known modules first, longest first; then the others in collection order
        return (0 if known else 1, -float(recorded) if known else 0.0, first_index[module])

    items.sort(key=key)  # stable: the tests of one module keep their order


_MODULE_SECONDS_RUN: dict[str, float] = {}


def pytest_runtest_logreport(report):
    # on the controller (xdist sends it every worker's reports) and in a serial run alike
    _MODULE_SECONDS_RUN[_module_of(report.nodeid)] = (
        _MODULE_SECONDS_RUN.get(_module_of(report.nodeid), 0.0) + float(report.duration))


def pytest_sessionfinish(session):
    config = session.config
    if hasattr(config, "workerinput") or getattr(config, "cache", None) is None or not _MODULE_SECONDS_RUN:
        return
    if config.pluginmanager.getplugin("dsession") is None:
        return  # only the parallel run's times order the parallel run
    seconds = config.cache.get(MODULE_SECONDS_KEY, {})
    seconds = dict(seconds) if isinstance(seconds, dict) else {}
    seconds.update({m: round(s, 3) for m, s in _MODULE_SECONDS_RUN.items()})  # a -k run updates its own
    config.cache.set(MODULE_SECONDS_KEY, seconds)



# --- figures drawn where a test looks at them -------------------------------------------------
# Drawing a run folder's figures into PNG pixels (matplotlib's Agg: tick and text layout, the
# raster, the PNG encoding) was two thirds of a short walk's run in a test (3.5 of 5.3 s) and
# about a fifth of the parallel phase. Every test still builds every figure it writes (our
# plotting code runs, its data and its axes), and the file is written through
# `outputs.save_figure` as ever; only the rasterising of it is left out, for a 1 x 1 PNG,
# except in the tests marked `rendered` (pyproject.toml), which look at the pixels or the
# bytes: tests/test_figures_fit.py renders every kind of figure (the experiment's, the
# hardware run's, the seeds', the walks', the drives') and measures its text, and the
# byte-for-byte comparisons of two run folders draw theirs. The program's own runs from the
# command line in tests (subprocesses) draw everything. Decided per test before its fixtures
# are made (`pytest_runtest_setup`), so that a module's fixture that writes a run folder draws
# its figures when a rendered test is the one that makes it.
def _tiny_png() -> bytes:
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.new("RGBA", (1, 1)).save(buffer, format="PNG")
    return buffer.getvalue()


_RENDERED = [True]
"""Whether the test being set up or run draws its figures (`rendered`)."""


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    _RENDERED[0] = item.get_closest_marker("rendered") is not None


@pytest.fixture(scope="session", autouse=True)
def _figures_drawn_only_where_looked_at():
    import matplotlib.figure

    savefig = matplotlib.figure.Figure.savefig
    tiny = _tiny_png()

    def savefig_unless_rendered(fig, fname, *args, **kwargs):
        if _RENDERED[0]:
            return savefig(fig, fname, *args, **kwargs)
        if hasattr(fname, "write"):
            fname.write(tiny)
        else:
            pathlib.Path(fname).write_bytes(tiny)
        return None

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(matplotlib.figure.Figure, "savefig", savefig_unless_rendered)
        yield
