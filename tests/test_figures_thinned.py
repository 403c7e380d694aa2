"""The figures' long curves (`figures.thinned`): a float curve's envelope found for every
stretch at once (`_envelope`) keeps the very samples the stretch-by-stretch path keeps, on
curves with NaN gaps, whole stretches of NaN or of infinities, ties and signed zeros, so the
figures' PNG bytes stay what they were."""

from __future__ import annotations

import numpy as np
import pytest

from hexapose.figures import _envelope_by_stretch, thinned


def _curves(rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    y = np.cumsum(rng.normal(size=n))
    gaps = y.copy()
    gaps[rng.random(n) < 0.2] = np.nan
    gaps[100:400] = np.nan  # whole stretches with nothing measured
    infinite = gaps.copy()
    infinite[500:800] = np.inf
    infinite[900:1000] = -np.inf
    infinite[1000:1010] = [np.nan, np.inf] * 5
    steps = np.round(rng.normal(size=n) * 2.0) * 0.5  # many ties within a stretch
    steps[steps == 0.0] = -0.0
    return {"walk": y, "gaps": gaps, "infinite": infinite, "ties": steps, "flat": np.zeros(n),
            "float32": y.astype(np.float32)}


@pytest.mark.parametrize("n, max_points", [(12_001, 5000), (5001, 5000), (30_000, 999), (7000, 4)])
def test_the_envelope_of_every_stretch_at_once_keeps_the_samples_the_stretch_by_stretch_path_keeps(n, max_points):
    rng = np.random.default_rng(n)
    t = np.arange(n) * 1e-3
    for name, y in _curves(rng, n).items():
        edges = np.linspace(0, n, max_points // 2 + 1).astype(int)
        want_t, want_y = _envelope_by_stretch(t, y, edges)
        got_t, got_y = thinned(t, y, max_points)
        np.testing.assert_array_equal(got_t, want_t, err_msg=name)
        np.testing.assert_array_equal(got_y, want_y, err_msg=name)
        assert got_y.dtype == y.dtype and len(got_t) <= max_points + 1
        assert np.array_equal(np.signbit(got_y), np.signbit(want_y)), name


def test_a_curve_that_is_not_float_is_still_thinned_stretch_by_stretch():
    t = np.arange(9000) * 1e-3
    stance = (np.arange(9000) // 70) % 2 == 0
    got_t, got_y = thinned(t, stance, 1000)
    edges = np.linspace(0, 9000, 501).astype(int)
    want_t, want_y = _envelope_by_stretch(t, stance, edges)
    np.testing.assert_array_equal(got_t, want_t)
    np.testing.assert_array_equal(got_y, want_y)
