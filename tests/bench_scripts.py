"""A script of `benches/` as a module, for the tests that hold what it measures or writes (the
benches are scripts, not a package)."""

from __future__ import annotations

import importlib.util
import pathlib
from types import ModuleType

BENCHES = pathlib.Path(__file__).resolve().parent.parent / "benches"


def load_bench(name: str) -> ModuleType:
    """`benches/<name>.py`, imported afresh."""
    spec = importlib.util.spec_from_file_location(name, BENCHES / f"{name}.py")
    assert spec is not None and spec.loader is not None, name
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
