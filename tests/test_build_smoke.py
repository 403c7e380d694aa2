"""The native extension is built, versioned consistently, and moves numpy arrays."""

import tomllib
from pathlib import Path

import numpy as np
import pytest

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


def test_echo_points_round_trip_preserves_values_shape_dtype():
    rng = np.random.default_rng(7)
    points = rng.normal(size=(17, 3))
    out = _core._echo_points(points)
    assert isinstance(out, np.ndarray)
    assert out.shape == (17, 3)
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out, points)
    # a copy: the caller's array is not aliased
    assert not np.shares_memory(out, points)


def test_echo_points_reads_strided_views_in_logical_order():
    base = np.arange(60, dtype=np.float64).reshape(10, 6)
    view = base[::2, ::2]  # (5, 3), non-contiguous
    out = _core._echo_points(view)
    np.testing.assert_array_equal(out, view)
    assert out.flags["C_CONTIGUOUS"]
    transposed = np.asfortranarray(base[:, :3])
    np.testing.assert_array_equal(_core._echo_points(transposed), base[:, :3])


def test_echo_points_accepts_zero_points():
    out = _core._echo_points(np.empty((0, 3)))
    assert out.shape == (0, 3)
    assert out.dtype == np.float64


@pytest.mark.parametrize("shape", [(4, 2), (3, 4), (3,), (2, 3, 3)])
def test_echo_points_rejects_wrong_shape(shape):
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        _core._echo_points(np.zeros(shape))


def test_echo_points_rejects_wrong_dtype():
    with pytest.raises(TypeError):
        _core._echo_points(np.zeros((2, 3), dtype=np.int64))
