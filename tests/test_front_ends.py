"""The command line's shape: its subcommands in their order, and subcommand modules that share
only through hexapose.options and cli.output (the layers themselves: tests/test_architecture.py)."""

from __future__ import annotations

import ast
import pathlib

import hexapose
from hexapose import cli

PACKAGE = pathlib.Path(hexapose.__file__).parent
SUBCOMMANDS = ["robots", "solve", "plan", "export", "experiment", "demo", "run", "drive", "serve",
               "virtual-robot", "walk"]


def _imports(path: pathlib.Path) -> set[str]:
    """Every module `path` imports, at any depth of its code, as a dotted hexapose path."""
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    package = list(rel.parts[:-1])
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - (node.level - 1)]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            found.add(module)
            found.update(f"{module}.{a.name}" for a in node.names)
    return found


def test_the_subcommands_are_registered_in_the_order_hexapose_help_lists_them():
    parser = cli.build_parser()
    commands = next(a for a in parser._actions if a.dest == "command")
    assert list(commands.choices) == SUBCOMMANDS


def test_no_subcommand_module_takes_another_subcommands_helpers():
    # what two subcommands share is hexapose.options' (or what they print, cli.output's); `run`
    # takes `run --walk`'s walking options from cli.walk and plan's default correction from
    # cli.model: the only imports between subcommand modules
    allowed = {"run": {"output", "walk", "model"}}
    for path in sorted((PACKAGE / "cli").glob("*.py")):
        if path.name == "__init__.py":
            continue
        others = {m.split(".")[2] for m in _imports(path) if m.startswith("hexapose.cli.")}
        assert others <= allowed.get(path.stem, {"output"}), f"cli/{path.name} imports {sorted(others)}"

