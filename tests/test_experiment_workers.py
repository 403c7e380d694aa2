"""The experiment's pieces side by side (hexapose.experiment.workers): a run in worker processes
writes the same files, bit for bit, as one after another; a failing worker raises the error one
after another raises and leaves no process running and nothing written; Ctrl-C stops the
workers and leaves no run folder."""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import pytest

from hexapose import HexaposeError, Robot
from hexapose.experiment.simulation import Simulation, default_scenario, simulate_all
from hexapose.experiment.single import run_single
from hexapose.experiment import workers
from hexapose.experiment.workers import worker_count
from hexapose.recording import START_ENV


def short_scenario(duration: float = 0.5, settle: float = 0.1, hold: float = 0.1):
    """The paper's scenario, shortened (same start and goal, so a faster motion)."""
    s = default_scenario()
    return dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=duration, settle=settle,
                                                             hold=hold))


def _files(folder: pathlib.Path) -> dict[str, bytes]:
    """Every file of a run folder, report.md without its wall-time line (the one line that
    depends on the clock)."""
    out = {}
    for path in sorted(folder.iterdir()):
        data = path.read_bytes()
        if path.name == "report.md":
            data = b"".join(line for line in data.splitlines(True) if b"Wall time" not in line)
        out[path.name] = data
    return out


@pytest.mark.rendered  # the two folders' figures compared byte for byte
def test_a_run_side_by_side_writes_the_files_of_one_after_another(tmp_path, monkeypatch):
    # one start for both (the logs' times are the run's start plus its own): the same bytes
    monkeypatch.setenv(START_ENV, "1766000000")
    robot, scenario = Robot.default(), short_scenario()
    corrections = ["none", "paper", "rolling"]
    serial = run_single(robot, scenario, tmp_path / "serial", corrections, workers=1)
    parallel = run_single(robot, scenario, tmp_path / "parallel", corrections, workers=2)
    one, two = _files(serial.out), _files(parallel.out)
    assert sorted(one) == sorted(two)
    assert "snapshots.png" in one and "log.mcap" in one and "timeseries.csv" in one
    for name in one:
        assert one[name] == two[name], name
    assert list(parallel.logs) == corrections and parallel.reference is not None
    for c in corrections:
        assert (parallel.logs[c].q_meas == serial.logs[c].q_meas).all()
        assert (parallel.logs[c].R_WB_imu == serial.logs[c].R_WB_imu).all()  # each run's own sensor noise
    assert (parallel.reference.p_WB == serial.reference.p_WB).all()


def test_a_failing_worker_raises_the_first_failing_jobs_error_and_leaves_no_process(tmp_path):
    robot, scenario = Robot.default(), short_scenario()
    jobs = [Simulation(robot.spec, scenario, "none"), Simulation(robot.spec, scenario, "bogus"),
            Simulation(robot.spec, scenario, "also-bogus")]
    with pytest.raises(HexaposeError) as serial:
        simulate_all(jobs, workers=1)
    with pytest.raises(HexaposeError) as parallel:
        simulate_all(jobs, workers=2)
    assert type(parallel.value) is type(serial.value)
    assert str(parallel.value) == str(serial.value) and "'bogus'" in str(serial.value)
    assert multiprocessing.active_children() == []
    # a whole run: its folder stays as it was made, empty (nothing is written before every
    # simulation is back), and no worker outlives it
    out = tmp_path / "failed"
    with pytest.raises(HexaposeError, match="'bogus'"):
        run_single(robot, scenario, out, ["none", "bogus"], workers=2)
    assert list(out.iterdir()) == []
    assert multiprocessing.active_children() == []


def _children(pid: int) -> list[int]:
    """The processes whose parent is `pid` (from /proc)."""
    found = []
    for entry in pathlib.Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        # pid (comm) state ppid ...: comm may hold spaces, so split after its closing paren
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
            found.append(int(entry.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signals reach Python's main thread only")
def test_a_ctrl_c_while_the_pool_starts_is_raised_once_it_has_started_not_lost(monkeypatch):
    """The Ctrl-C comes at the worst moment: while the pool's processes are being started
    (sent to this process from inside the pool's construction). It must be raised as soon as
    the pool exists, and the pool stopped with it: before, Ctrl-C was ignored for that while
    and a run went on to its end."""
    real = multiprocessing.get_context("spawn")

    class InterruptedWhileStarting:
        def __getattr__(self, name: str):
            return getattr(real, name)

        def Pool(self, *args, **kwargs):  # noqa: N802 (multiprocessing's name)
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.2)  # the signal has arrived, and waits
            return real.Pool(*args, **kwargs)

    monkeypatch.setattr(workers.multiprocessing, "get_context", lambda method: InterruptedWhileStarting())
    # Python's own Ctrl-C handler, whatever this process was started with (a background job of
    # a shell that is not interactive starts with SIGINT ignored, and so do its children)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    before = set(multiprocessing.active_children())
    try:
        with pytest.raises(KeyboardInterrupt):
            workers.Workers(2)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert [p for p in multiprocessing.active_children() if p not in before] == []
    assert signal.pthread_sigmask(signal.SIG_BLOCK, set()) == set()  # nothing left blocked


@pytest.mark.skipif(not pathlib.Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.skipif(worker_count(5) < 2, reason="one core: the experiment runs in one process")
def test_ctrl_c_stops_the_workers_and_leaves_no_run_folder(tmp_path):
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    # its own session, so that the SIGINT goes to its process group as a terminal's Ctrl-C does
    # Ctrl-C's default action in it, whatever this process was started with (a background job
    # of a shell that is not interactive starts with SIGINT ignored, and its children inherit it)
    proc = subprocess.Popen([sys.executable, "-m", "hexapose", "experiment", "--no-progress"], cwd=tmp_path,
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        workers: list[int] = []
        deadline = time.monotonic() + 120.0
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            workers = [p for p in _children(proc.pid) if _alive(p)]
        assert len(workers) >= 2, "the experiment started no workers"
        time.sleep(1.0)  # the workers are simulating
        assert proc.poll() is None
        os.killpg(proc.pid, signal.SIGINT)
        assert proc.wait(timeout=60) == 130, proc.stderr.read().decode()
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    deadline = time.monotonic() + 60.0
    while any(_alive(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [p for p in workers if _alive(p)], "workers left running"
    runs = tmp_path / "runs"
    assert not runs.exists() or list(runs.iterdir()) == []
    assert b"Traceback" not in proc.stderr.read()


def test_a_script_without_the_main_guard_runs_its_experiment_in_one_process(tmp_path):
    # a spawned worker imports the main module anew: an unguarded script would run in every
    # worker again, so its experiment stays in one process, as before workers existed
    probe = "from hexapose.experiment.workers import worker_count\nprint(worker_count(5))\n"
    (tmp_path / "unguarded.py").write_text(probe)
    (tmp_path / "guarded.py").write_text("if __name__ == '__main__':\n" + "".join(
        f"    {line}\n" for line in probe.splitlines()))
    run = lambda name: subprocess.run([sys.executable, str(tmp_path / name)], capture_output=True,  # noqa: E731
                                      text=True, check=True).stdout.strip()
    assert run("unguarded.py") == "1"
    assert run("guarded.py") == str(worker_count(5))
