"""The run's rooms import downwards only: hardware/ (the robot's protocols and I/O) below runtime/
(the one loop, its sources, bodies, supervisor and recorder), below the jobs drive/ and run/.

Read from the source with `ast` (no import-graph package needed), every import counted: at the
top of a module, in a function, under `if TYPE_CHECKING:`. Two tests: nothing in these rooms
imports a room above it, and nothing in them imports in a circle.
"""

from __future__ import annotations

import ast
import pathlib

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "python" / "hexapose"

LEVEL = {"hardware": 1, "runtime": 2, "drive": 3, "run": 3, "experiment": 3, "walking": 3,
         "serve": 4, "cli": 4}
"""The rooms this test knows, bottom to top (jobs side by side at one level)."""
ROOMS = ("hardware", "runtime", "drive", "run")
"""The rooms whose imports are checked."""


def _module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: pathlib.Path) -> set[str]:
    """Every hexapose module `path` imports, as dotted names (a name imported from a package
    that is a submodule counts as that submodule)."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("hexapose"))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if not target.startswith("hexapose"):
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                as_path = PACKAGE.parent.joinpath(*sub.split("."))
                out.add(sub if as_path.with_suffix(".py").exists() or as_path.is_dir() else target)
    out.discard(name)
    out.discard("hexapose")  # `from . import _core` and the like: the root's own names
    return out


def _graph() -> dict[str, set[str]]:
    return {_module_name(p): _imports(p) for room in ROOMS for p in sorted((PACKAGE / room).rglob("*.py"))}


def _level(module: str) -> int | None:
    parts = module.split(".")
    return LEVEL.get(parts[1]) if len(parts) > 1 else None


def test_the_runs_rooms_import_no_room_above_them():
    upward = sorted(f"{m} -> {t}" for m, targets in _graph().items() for t in targets
                    if _level(t) is not None and _level(t) > _level(m))
    assert upward == []


def test_the_runs_rooms_import_in_no_circle():
    graph = _graph()
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles: list[list[str]] = []

    def visit(v: str) -> None:  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph.get(v, ()):
            if w not in graph:
                continue  # outside these rooms: only circles among them are looked for here
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                circles.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    assert circles == []
