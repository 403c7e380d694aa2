"""Nothing lost (issue 16 item 6): every run gets a folder of its own, even two started in the
same second, and a file a user keeps is replaced whole or not at all (a full disk part-way
leaves the previous file byte for byte and no temporary behind)."""

from __future__ import annotations

import datetime
import errno
import json
import multiprocessing
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from hexapose import outputs
from hexapose.cli import main
from hexapose.outputs import new_run_folder, replacing, write_text

FORWARD = """
[[command]]
t = 0.0
velocity = [0.05, 0.0, 0.0]
"""


def _no_temporaries(folder: pathlib.Path) -> None:
    left = [p.name for p in folder.iterdir() if ".tmp" in p.name]
    assert not left, left


class _FullDisk:
    """A file object that takes `room` bytes (written for real) and then fails as a full disk
    does: OSError(ENOSPC) from write()."""

    def __init__(self, f, room: int):
        self._f, self.room = f, room

    def write(self, data):
        raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
        if len(raw) > self.room:
            part = data[:self.room] if isinstance(data, bytes) else raw[:self.room].decode("utf-8", "ignore")
            self._f.write(part)
            self._f.flush()
            self.room = 0
            raise OSError(errno.ENOSPC, "No space left on device")
        self.room -= len(raw)
        return self._f.write(data)

    def __getattr__(self, name):
        return getattr(self._f, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._f.close()
        return False


def _full_disk_after(monkeypatch, room: int) -> None:
    real_open = outputs._open
    monkeypatch.setattr(outputs, "_open", lambda *a, **kw: _FullDisk(real_open(*a, **kw), room))


# --- run folders ------------------------------------------------------------------------------


def _claim(base: str, barrier, results) -> None:
    barrier.wait()
    results.put(str(new_run_folder(pathlib.Path(base))))


def test_processes_racing_for_one_run_folder_name_each_get_their_own(tmp_path):
    base = tmp_path / "runs" / "drive-paper-hexapod-20261223T160000Z"
    ctx = multiprocessing.get_context("fork")
    n = 6
    barrier, results = ctx.Barrier(n), ctx.Queue()
    procs = [ctx.Process(target=_claim, args=(str(base), barrier, results)) for _ in range(n)]
    for p in procs:
        p.start()
    got = [results.get(timeout=60) for _ in range(n)]
    for p in procs:
        p.join(timeout=60)
        assert p.exitcode == 0
    assert len(set(got)) == n, got
    assert sorted(got) == sorted([str(base)] + [f"{base}-{i}" for i in range(2, n + 1)])
    assert all(pathlib.Path(g).is_dir() for g in got)


def test_threads_racing_for_one_run_folder_name_each_get_their_own(tmp_path):
    base = tmp_path / "serve-x"
    n = 16
    barrier = threading.Barrier(n)
    got: list[pathlib.Path] = []
    lock = threading.Lock()

    def claim() -> None:
        barrier.wait()
        folder = new_run_folder(base)
        with lock:
            got.append(folder)

    threads = [threading.Thread(target=claim) for _ in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(got)) == n and all(g.is_dir() for g in got)


def test_a_run_folder_is_never_one_that_existed_even_with_files_in_it(tmp_path):
    base = tmp_path / "walk-tripod-r-20260101T000000Z"
    base.mkdir()
    (base / "metrics.json").write_text("{}")
    (tmp_path / f"{base.name}-2").mkdir()
    assert new_run_folder(base) == tmp_path / f"{base.name}-3"
    assert (base / "metrics.json").read_text() == "{}"


class _Frozen(datetime.datetime):
    """datetime.datetime whose now() is one fixed second: two runs "in the same second"."""

    @classmethod
    def now(cls, tz=None):
        return cls(2026, 12, 23, 16, 0, 0, tzinfo=datetime.timezone.utc)


def test_two_drives_in_the_same_second_write_two_folders(tmp_path, monkeypatch, capsys):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(datetime, "datetime", _Frozen)
    for _ in range(2):
        assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "0.3"]) == 0
    folders = re.findall(r"run folder: (\S+)", capsys.readouterr().out)
    base = "runs/drive-paper-hexapod-20261223T160000Z"
    assert folders == [base, base + "-2"]
    for f in folders:
        assert json.loads((tmp_path / f / "run.json").read_text())["ticks"] > 0


def test_two_experiments_in_the_same_second_write_two_folders(tmp_path, monkeypatch):
    from hexapose.experiment.runner import _default_out
    from hexapose.experiment.simulation import default_scenario
    from hexapose import Robot

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(datetime, "datetime", _Frozen)
    robot, scenario = Robot.default(), default_scenario()
    a, b = _default_out(scenario, robot, "-run"), _default_out(scenario, robot, "-run")
    assert a != b and b.name == a.name + "-2" and a.is_dir() and b.is_dir()


def test_a_refused_seeds_run_leaves_no_empty_default_folder(tmp_path, monkeypatch):
    from hexapose.errors import HexaposeError
    from hexapose.experiment import run

    monkeypatch.chdir(tmp_path)
    with pytest.raises(HexaposeError, match="give no interval"):
        run(seeds=1, progress=False)
    assert not any((tmp_path / "runs").iterdir())  # (runs/ itself may stay)


@pytest.mark.parametrize("argv", [
    ["drive", "--heartbeat-ms", "5"],                            # a real robot's option, no port
    ["drive", "--servo-port", "/dev/null", "--slope-deg", "5"],  # the simulation's, with one
    ["serve", "--servo", "dynamixel2"],
])
def test_a_refused_drive_or_serve_leaves_no_empty_default_folder(tmp_path, monkeypatch, argv):
    from hexapose.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())


@pytest.mark.realtime  # the server's loop on the wall clock
def test_a_serve_started_when_its_folder_exists_gets_its_own_and_its_loop_too(tmp_path):
    """The second's folder (and the next few) taken as by another `hexapose serve` started
    in the same second: this one writes beside them, never into them."""
    now = datetime.datetime.now(datetime.timezone.utc)
    taken = []
    for s in range(0, 300):  # the next 5 minutes: however long this serve takes to start
        stamp = (now + datetime.timedelta(seconds=s)).strftime("%Y%m%dT%H%M%SZ")
        folder = tmp_path / "runs" / f"serve-paper-hexapod-{stamp}"
        (folder / "loop-1").mkdir(parents=True)
        (folder / "loop-1" / "run.json").write_text('{"theirs": true}')
        taken.append(folder)
    proc = subprocess.Popen([sys.executable, "-m", "hexapose", "serve", "--no-browser", "--port", "0"],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = proc.stdout.readline()  # type: ignore[union-attr]
        assert "serving" in line, line
        # the loop's first tick writes its folder; wait for it rather than for a fixed time
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline:
            mine = [p for p in (tmp_path / "runs").iterdir() if p not in taken]
            if mine and (mine[0] / "loop-1" / "events.jsonl").exists():
                break
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 0, out
    (mine,) = [p for p in (tmp_path / "runs").iterdir() if p not in taken]
    assert re.fullmatch(r"serve-paper-hexapod-\d{8}T\d{6}Z-2", mine.name), mine.name
    assert f"session folder: {pathlib.Path('runs') / mine.name}" in out
    assert (mine / "loop-1" / "run.json").is_file()
    for folder in taken:
        assert [p.name for p in folder.iterdir()] == ["loop-1"]
        assert (folder / "loop-1" / "run.json").read_text() == '{"theirs": true}'


@pytest.mark.realtime  # the server's loop on the wall clock
def test_a_server_in_a_reused_folder_writes_its_loop_beside_the_old_one(robot, tmp_path):
    from hexapose.runtime import SimBody
    from hexapose.serve.server import Server, ServeSettings

    (tmp_path / "loop-1").mkdir()
    (tmp_path / "loop-1" / "run.json").write_text("old")
    server = Server(robot, ServeSettings(port=0, watchdog_s=5.0), tmp_path, lambda: SimBody(robot))
    stop = threading.Event()

    def stop_when_running() -> None:
        while server.source is None:
            stop.wait(0.02)
        stop.set()

    threading.Thread(target=stop_when_running, daemon=True).start()
    server.serve_forever(stop)
    assert (tmp_path / "loop-1" / "run.json").read_text() == "old"
    assert "ticks" in json.loads((tmp_path / "loop-1-2" / "run.json").read_text())


# --- atomic files -----------------------------------------------------------------------------


def test_plan_out_on_a_full_disk_leaves_the_previous_file_byte_for_byte(tmp_path, monkeypatch, capsys):
    out = tmp_path / "q.csv"
    assert main(["plan", "--out", str(out)]) == 0
    good = out.read_bytes()
    assert len(good) > 10_000
    _full_disk_after(monkeypatch, 4096)
    code = main(["plan", "--correction", "none", "--out", str(out)])
    assert code != 0
    assert "No space left on device" in capsys.readouterr().err
    assert out.read_bytes() == good
    _no_temporaries(tmp_path)


def test_plan_out_replaces_the_file_with_what_stdout_gets_and_keeps_its_mode(tmp_path, capsys):
    assert main(["plan"]) == 0
    printed = capsys.readouterr().out
    out = tmp_path / "q.csv"
    out.write_text("old contents\n")
    out.chmod(0o640)
    assert main(["plan", "--out", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == printed
    assert (out.stat().st_mode & 0o777) == 0o640
    _no_temporaries(tmp_path)


def test_plan_out_to_a_device_writes_through_it_and_leaves_the_device(tmp_path, capsys):
    import os
    import stat

    assert main(["plan", "--out", os.devnull]) == 0
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)
    assert not [p for p in pathlib.Path(os.devnull).parent.iterdir() if p.name.startswith(".null.")]


def test_export_out_on_a_full_disk_leaves_the_previous_urdf(tmp_path, monkeypatch, capsys):
    out = tmp_path / "robot.urdf"
    assert main(["export", "urdf", "--out", str(out)]) == 0
    good = out.read_bytes()
    _full_disk_after(monkeypatch, 100)
    assert main(["export", "mjcf", "--out", str(out)]) != 0
    assert out.read_bytes() == good
    _no_temporaries(tmp_path)


def test_write_json_on_a_full_disk_leaves_the_previous_metrics(tmp_path, monkeypatch):
    from hexapose.report import write_json

    path = tmp_path / "metrics.json"
    write_json(path, {"a": 1.0, "b": list(range(100))})
    good = path.read_bytes()
    _full_disk_after(monkeypatch, 50)
    with pytest.raises(OSError) as exc:
        write_json(path, {"a": 2.0, "b": list(range(1000))})
    assert exc.value.errno == errno.ENOSPC
    assert path.read_bytes() == good
    _no_temporaries(tmp_path)


def test_write_json_of_a_value_json_cannot_hold_leaves_the_previous_file(tmp_path):
    from hexapose.report import write_json

    path = tmp_path / "run.json"
    write_json(path, {"code": "completed"})
    good = path.read_bytes()
    with pytest.raises(TypeError):
        write_json(path, {"code": object()})
    assert path.read_bytes() == good
    _no_temporaries(tmp_path)


def _write_half_then_fail(real):
    """A writer that writes through `real` to its path, keeps half of it (as a disk that filled
    part-way would) and raises ENOSPC."""
    def writer(target, *args, **kwargs):
        real(target, *args, **kwargs)
        path = pathlib.Path(target)
        data = path.read_bytes()
        path.write_bytes(data[: len(data) // 2])
        raise OSError(errno.ENOSPC, "No space left on device")
    return writer


def test_log_npz_on_a_full_disk_leaves_the_previous_log(tmp_path, monkeypatch):
    from hexapose.recording import Recording, save_npz

    rec = Recording(kind="walk", correction="none", times=np.arange(50) * 0.01, n_motion=50,
                    plan_euler=np.zeros((50, 3)), euler=np.ones((50, 3)))
    path = tmp_path / "log.npz"
    save_npz(path, {"none": rec})
    good = path.read_bytes()
    monkeypatch.setattr(np, "savez_compressed", _write_half_then_fail(np.savez_compressed))
    with pytest.raises(OSError):
        save_npz(path, {"rolling": rec})
    assert path.read_bytes() == good
    _no_temporaries(tmp_path)


def test_a_figure_on_a_full_disk_leaves_the_previous_png(tmp_path, monkeypatch):
    import matplotlib.figure

    from hexapose.outputs import save_figure

    path = tmp_path / "attitude.png"
    fig = matplotlib.figure.Figure()
    fig.add_subplot().plot([0, 1], [1, 0])
    save_figure(fig, path, dpi=50)
    good = path.read_bytes()
    assert good.startswith(b"\x89PNG")
    monkeypatch.setattr(fig, "savefig", _write_half_then_fail(fig.savefig))
    fig.add_subplot().plot([0, 1], [0, 1])
    with pytest.raises(OSError):
        save_figure(fig, path, dpi=50)
    assert path.read_bytes() == good
    _no_temporaries(tmp_path)


def test_a_replaced_file_keeps_the_umask_mode_a_plain_write_gives(tmp_path):
    plain = tmp_path / "plain.txt"
    plain.write_text("x")
    atomic = tmp_path / "atomic.txt"
    write_text(atomic, "x")
    assert (atomic.stat().st_mode & 0o777) == (plain.stat().st_mode & 0o777)


def test_an_interrupted_write_leaves_the_previous_file(tmp_path):
    path = tmp_path / "report.md"
    write_text(path, "# good\n")
    with pytest.raises(KeyboardInterrupt):
        with replacing(path) as f:
            f.write("# half")
            raise KeyboardInterrupt
    assert path.read_text() == "# good\n"
    _no_temporaries(tmp_path)
