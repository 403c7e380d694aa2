"""The house's rules (docs/architecture.md): import-linter's contracts hold (layers read
top-down, no upward import), no module imports another in a circle, and no source file is over
600 lines."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import grimp
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
MAX_LINES = 600
# the source trees whose files must stay short (what a reader opens to change the program)
SOURCE_TREES = [("python/hexapose", "*.py"), ("crates", "*.rs"), ("web/src", "*.js"),
                ("benches", "*.py"), ("fuzz", "*.py"), ("tests", "*.py")]


def _strongly_connected(edges: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's components of more than one module (iterative: no recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    counter = 0
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, children = work[-1]
            for w in children:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(edges.get(w, ())))))
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    component = []
                    while True:
                        w = stack.pop()
                        on_stack.discard(w)
                        component.append(w)
                        if w == v:
                            break
                    if len(component) > 1:
                        found.append(sorted(component))
    return found


def test_the_circle_finder_finds_a_planted_circle_and_none_in_a_tree():
    assert _strongly_connected({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _strongly_connected({"a": {"b", "c"}, "b": {"c"}, "c": set()}) == []


def test_no_module_of_the_package_imports_another_in_a_circle():
    graph = grimp.build_graph("hexapose")
    # `from . import _core` is an import of the extension module, which grimp sees as one of the
    # package itself: the root package's own re-exports (hexapose/__init__.py) are its public
    # face, above everything, so the edges into the root package are left out
    edges = {m: {i for i in graph.find_modules_directly_imported_by(m) if i != "hexapose"}
             for m in graph.modules}
    circles = _strongly_connected(edges)
    assert circles == [], "modules that import each other in a circle: " + "; ".join(
        " <-> ".join(c) for c in circles)


def test_import_linter_contracts_hold():
    lint = pathlib.Path(sys.executable).with_name("lint-imports")
    done = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def _source_files() -> list[pathlib.Path]:
    files = []
    for tree, pattern in SOURCE_TREES:
        files += [p for p in (ROOT / tree).rglob(pattern) if "node_modules" not in p.parts
                  and "target" not in p.parts]
    return sorted(files)


def test_no_source_file_is_over_600_lines():
    long = {str(p.relative_to(ROOT)): n for p in _source_files()
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert long == {}, f"files over {MAX_LINES} lines: {long}"


@pytest.mark.parametrize("tree,pattern", SOURCE_TREES)
def test_each_source_tree_is_found(tree, pattern):
    # the rule above passes vacuously if a tree moved: each must still hold files
    assert any((ROOT / tree).rglob(pattern)), f"no {pattern} under {tree}"
