"""No figure a run draws has a label cut off at its edge: every text matplotlib draws while a
figure is saved (titles, axis labels, tick labels, legends, notes) has its extent inside the
saved canvas, for the figures of the experiment (one run, a sweep, seeds), the walk, the drive
(and so the page's recordings, drawn by the same recorder) and the hardware run's titles.

The extents are taken in the draw of the save itself (`Text.draw` wrapped: the renderer's
own canvas, at the save's dpi), so what is checked is what is written.
"""

from __future__ import annotations

import contextlib
import io
import dataclasses
import pathlib
from typing import Iterator

import matplotlib

matplotlib.use("Agg")
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from hexapose import Robot  # noqa: E402
from hexapose.cli import main  # noqa: E402
from hexapose.experiment import run  # noqa: E402
from hexapose.experiment.simulation import default_scenario  # noqa: E402

# every test here measures the text of figures drawn into pixels (tests/conftest.py)
pytestmark = pytest.mark.rendered

SLACK_PX = 0.5


@contextlib.contextmanager
def drawn_texts() -> Iterator[list[dict]]:
    """Every non-empty text drawn while a figure is saved, with its extent and its canvas."""
    texts: list[dict] = []
    saving = {"file": ""}
    draw, savefig = Text.draw, Figure.savefig

    def draw_and_measure(self, renderer, *args, **kwargs):
        draw(self, renderer, *args, **kwargs)
        if self.get_visible() and self.get_text().strip() and hasattr(renderer, "width"):
            box = self.get_window_extent(renderer)
            texts.append({"file": saving["file"], "text": self.get_text(), "box": box,
                          "canvas": (renderer.width, renderer.height)})

    def save_and_name(self, fname, *args, **kwargs):
        saving["file"] = pathlib.Path(str(fname)).name
        return savefig(self, fname, *args, **kwargs)

    Text.draw, Figure.savefig = draw_and_measure, save_and_name  # type: ignore[method-assign]
    try:
        yield texts
    finally:
        Text.draw, Figure.savefig = draw, savefig  # type: ignore[method-assign]


def outside(texts: list[dict]) -> list[str]:
    bad = []
    for t in texts:
        b, (w, h) = t["box"], t["canvas"]
        if b.x0 < -SLACK_PX or b.y0 < -SLACK_PX or b.x1 > w + SLACK_PX or b.y1 > h + SLACK_PX:
            bad.append(f"{t['file']}: {t['text'][:70]!r} at x {b.x0:.0f}..{b.x1:.0f}, y {b.y0:.0f}..{b.y1:.0f} "
                       f"of {w:.0f} x {h:.0f}")
    return bad


def files(texts: list[dict]) -> set[str]:
    """The figures saved: their file names (`outputs.save_figure` saves to `.<name>.<tmp>.png`)."""
    return {t["file"].lstrip(".").split(".")[0] for t in texts}


def short_scenario(duration: float = 0.5, settle: float = 0.1, hold: float = 0.1):
    s = default_scenario()
    return dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=duration, settle=settle, hold=hold))


def test_the_check_sees_a_clipped_title():
    # the check itself: a title wider than its figure is found, one that fits is not
    import matplotlib.pyplot as plt

    with drawn_texts() as texts:
        fig, ax = plt.subplots(figsize=(4, 3), layout="constrained")
        ax.set_title("a title far too long for a figure three inches wide, cut at both sides")
        ax.set_ylabel("fits")
        fig.savefig(io.BytesIO(), format="png")
        plt.close(fig)
    bad = outside(texts)
    assert bad and all("far too long" in b for b in bad), bad  # (a layout pass may draw it twice)


@pytest.fixture(scope="module")
def experiment_texts(tmp_path_factory):
    """The texts of the figures of a short experiment (none and rolling, and the point-foot
    reference) and of a sweep of the foot's radius; the experiment's recordings. Drawn in this
    process (one core seen: the pieces are the same to the bit side by side,
    tests/test_experiment_workers.py), where `drawn_texts` sees them."""
    import os

    mp = pytest.MonkeyPatch()
    mp.setattr(os, "sched_getaffinity", lambda pid: {0}, raising=False)
    tmp = tmp_path_factory.mktemp("figures")
    try:
        with drawn_texts() as texts:
            result = run(scenario=short_scenario(), out=tmp / "one", corrections=["none", "rolling"], progress=False)
            run(scenario=short_scenario(), out=tmp / "sweep", sweep=("foot.radius", [0, 0.01]),
                corrections=["rolling"], progress=False)
    finally:
        mp.undo()
    return texts, result.logs


def test_no_text_of_the_experiments_figures_nor_of_the_hardware_runs_attitude_is_cut_off(experiment_texts,
                                                                                        tmp_path):
    texts, logs = experiment_texts
    assert {"attitude", "joints", "feet", "snapshots", "sweep"} <= files(texts), files(texts)
    # the hardware run draws the shared attitude figure of its one correction under its own,
    # longer title (here on the experiment's recording: a hardware run needs the virtual robot)
    from hexapose.figures import attitude_figure
    from hexapose.run.report import run_attitude_title

    title = run_attitude_title("paper-hardware", Robot.default().name, "dynamixel2")
    with drawn_texts() as hardware:
        attitude_figure(tmp_path / "attitude.png", {"rolling": logs["rolling"]}, {"corrections": {"rolling": {}}},
                        title=title)
    bad = outside(texts) + outside(hardware)
    assert not bad, "\n".join(bad)


def test_no_text_of_the_seeds_figure_is_cut_off(tmp_path, monkeypatch):
    import os

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0}, raising=False)  # in this process
    with drawn_texts() as texts:
        run(scenario=short_scenario(), out=tmp_path / "seeds", seeds=2, corrections=["none", "rolling"],
            progress=False)
    assert "reductions" in files(texts), files(texts)
    bad = outside(texts)
    assert not bad, "\n".join(bad)


def test_no_text_of_the_walks_figures_is_cut_off(tmp_path):
    with drawn_texts() as texts:
        assert main(["walk", "--duration", "1.5", "--corrections", "none,rolling", "--no-progress",
                     "--out", str(tmp_path / "walk")]) == 0
    assert {"path", "attitude", "joints", "feet", "gait", "margin"} <= files(texts), files(texts)
    bad = outside(texts)
    assert not bad, "\n".join(bad)


@pytest.fixture(scope="module")
def drive_texts(tmp_path_factory):
    """A 1 s drive's folder (simulated time), and the texts of its figures."""
    tmp = tmp_path_factory.mktemp("drive")
    script = tmp / "fwd.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.1, 0.0, 0.0]\n")
    with drawn_texts() as texts:
        assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1", "--no-status",
                     "--out", str(tmp / "drive")]) == 0
    return tmp / "drive", texts


def test_no_text_of_the_drives_figures_is_cut_off(drive_texts):
    _, texts = drive_texts
    assert {"attitude", "joints", "feet"} == files(texts), files(texts)
    bad = outside(texts)
    assert not bad, "\n".join(bad)


def test_a_recording_on_the_servers_clock_is_drawn_from_its_own_start(drive_texts, monkeypatch, tmp_path):
    # a page's recording is the drive's Recording with times k / rate of the server's loop,
    # 91.6 s into the session: its figures' time axes start at 0, the recording's start
    import dataclasses as dc

    import numpy as np

    from hexapose.figures import run_figures
    from hexapose.recording import Recording

    folder, _ = drive_texts
    with np.load(folder / "log.npz") as npz:
        fields = {f.name for f in dc.fields(Recording)}
        arrays = {k.split(".", 1)[1]: npz[k] for k in npz.files if k.split(".", 1)[1] in fields}
    arrays["times"] = arrays["times"] + 91.6
    rec = Recording(kind="drive", correction="rolling", n_motion=len(arrays["times"]), **arrays)
    starts: dict[str, float] = {}
    savefig = Figure.savefig

    def first_time(self, fname, *args, **kwargs):
        curves = [line.get_xdata() for ax in self.axes for line in ax.get_lines() if len(line.get_xdata()) > 2]
        starts[pathlib.Path(str(fname)).name.lstrip(".").split(".")[0]] = min(float(np.min(x)) for x in curves)
        return savefig(self, fname, *args, **kwargs)

    monkeypatch.setattr(Figure, "savefig", first_time)
    run_figures(tmp_path, Robot.default(), {"rolling": rec}, {}, None, "a page's recording")
    assert set(starts) == {"attitude", "joints", "feet"}
    for name, t0 in starts.items():
        assert abs(t0) < 0.02, (name, t0)  # the first sample (feet: the first contact readout, every 10 ms)


@pytest.mark.parametrize("width_px", [700])
def test_the_check_measures_at_the_saved_dpi(tmp_path, width_px):
    # a figure saved at another dpi than its own is measured on the canvas written
    import matplotlib.pyplot as plt

    with drawn_texts() as texts:
        fig, ax = plt.subplots(figsize=(7, 3), dpi=50)
        ax.set_xlabel("x")
        fig.savefig(tmp_path / "f.png", dpi=width_px / 7)
        plt.close(fig)
    assert {t["canvas"] for t in texts} == {(width_px, 300)}
