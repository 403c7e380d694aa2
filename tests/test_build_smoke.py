"""The native extension is built and versioned consistently."""

import tomllib
from pathlib import Path

import hexapose
from hexapose import _core

ROOT = Path(__file__).resolve().parents[1]


def _toml(relative: str) -> dict:
    with open(ROOT / relative, "rb") as f:
        return tomllib.load(f)


def test_extension_is_the_compiled_module():
    # the extension is a shared library, not a Python file standing in for it
    assert Path(_core.__file__).suffix in {".so", ".pyd"}
    assert hexapose.__version__ == _core.__version__


def _crate_version(manifest: str) -> str:
    version = _toml(manifest)["package"]["version"]
    if isinstance(version, dict) and version.get("workspace"):
        # `version.workspace = true`: the root manifest holds it
        version = _toml("Cargo.toml")["workspace"]["package"]["version"]
    return version


def test_version_matches_pyproject_and_cargo():
    pyproject = _toml("pyproject.toml")["project"]["version"]
    cargo_py = _crate_version("crates/hexapose-py/Cargo.toml")
    cargo_core = _crate_version("crates/hexapose/Cargo.toml")
    assert _core.__version__ == pyproject == cargo_py == cargo_core
