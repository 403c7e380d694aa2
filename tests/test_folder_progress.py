"""The progress line while a run folder is written (`hexapose.progress.StepsLine`, told by
`runtime.record.DriveRecorder.finish`): after the drive's loop the report, figures and logs take
seconds, and the line says which file is being written."""

from __future__ import annotations

import pathlib

from hexapose.cli import main
from hexapose.progress import StepsLine

FORWARD = """
[[command]]
t = 0.0
velocity = [0.1, 0.0, 0.0]
"""


def _script(tmp_path: pathlib.Path) -> pathlib.Path:
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    return script


def test_each_step_of_writing_a_drive_folder_is_told_before_its_file_is_written_and_after_the_last(
        tmp_path, monkeypatch, capsys):
    seen: list[tuple[str, int, int, set[str]]] = []
    out = tmp_path / "run"

    def record(self, name: str, i: int, n: int) -> None:
        seen.append((name, i, n, {p.name for p in out.iterdir()}))

    monkeypatch.setattr(StepsLine, "__call__", record)
    assert main(["drive", "--sim-time", "--commands", str(_script(tmp_path)), "--duration", "1",
                 "--out", str(out)]) == 0
    names = [s[0] for s in seen]
    assert names == ["metrics", "attitude.png", "joints.png", "feet.png", "report.md", "log.npz", "log.mcap"]
    assert [s[1] for s in seen] == list(range(7)) and {s[2] for s in seen} == {7}
    for k, (name, _i, _n, files) in enumerate(seen):
        # the step named is the one about to be written: not there yet, every earlier one is
        # (metrics.json is written with report.md, by the one report path)
        assert name not in files, (name, files)
        for earlier in names[:k]:
            if earlier.endswith(".png"):
                assert earlier in files, (name, earlier)
    assert {"log.mcap", "report.md", "metrics.json"} <= {p.name for p in out.iterdir()}


def test_the_line_names_the_file_being_written_on_a_terminal_and_says_done(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FORCE_COLOR", "1")  # rich draws as on a terminal
    monkeypatch.setenv("COLUMNS", "200")
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--commands", str(_script(tmp_path)), "--duration", "1",
                 "--out", str(out)]) == 0
    err = capsys.readouterr().err
    for name in ("attitude.png", "log.mcap", "done"):
        assert f"writing run: {name}" in err, err[-2000:]
    assert "7/7" in err


def test_the_line_draws_nothing_off_a_terminal_or_when_asked_not_to(tmp_path, monkeypatch, capsys):
    with StepsLine(True, "writing x") as line:  # pytest's captured stderr is no terminal
        line("log.npz", 0, 2)
        line("log.mcap", 1, 2)
    assert capsys.readouterr().err == ""
    monkeypatch.setenv("FORCE_COLOR", "1")  # a terminal, and --no-status
    out = tmp_path / "run"
    assert main(["drive", "--sim-time", "--no-status", "--commands", str(_script(tmp_path)), "--duration", "1",
                 "--out", str(out)]) == 0
    assert "writing" not in capsys.readouterr().err and (out / "log.mcap").is_file()


def test_each_step_of_writing_a_walk_folder_is_told_before_its_file_is_written(tmp_path, monkeypatch):
    seen: list[tuple[str, int, int, set[str]]] = []
    out = tmp_path / "walk"

    def record(self, name: str, i: int, n: int) -> None:
        seen.append((name, i, n, {p.name for p in out.iterdir()}))

    monkeypatch.setattr(StepsLine, "__call__", record)
    assert main(["walk", "--duration", "1.5", "--corrections", "rolling", "--no-progress", "--out", str(out)]) == 0
    names = [s[0] for s in seen]
    assert names == ["metrics", "path.png", "attitude.png", "joints.png", "feet.png", "gait.png", "margin.png",
                     "timeseries.csv", "report.md", "log.npz", "log.mcap"]
    assert [s[1] for s in seen] == list(range(11)) and {s[2] for s in seen} == {11}
    for k, (name, _i, _n, files) in enumerate(seen):
        assert name not in files, (name, files)
        assert {e for e in names[:k] if "." in e} <= files, (name, files)
    assert {"log.mcap", "report.md", "timeseries.csv"} <= {p.name for p in out.iterdir()}
