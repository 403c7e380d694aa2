"""The README's examples run as written: its Python blocks execute, and its command-line
examples name real subcommands and options."""

from __future__ import annotations

import pathlib
import re
import shlex

import pytest

from hexapose import cli

README = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()


def _blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def test_readme_python_examples_run():
    blocks = _blocks("python")
    assert blocks, "the README has no Python example"
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_readme_first_screen_shows_the_two_commands_and_the_pip_install():
    first_screen = "\n".join(README.splitlines()[:20])
    assert "make demo" in first_screen and "make test" in first_screen
    assert "pip install ." in first_screen and "make page" in first_screen


@pytest.mark.parametrize(
    "line",
    [line for block in _blocks("sh") for line in block.splitlines() if line.startswith("hexapose ")],
)
def test_readme_command_examples_parse(line):
    command = line.split("#")[0].split(">")[0]
    args = shlex.split(command)[1:]
    # parse only: the parser accepts every subcommand and option the README shows
    cli.build_parser().parse_args(args)
