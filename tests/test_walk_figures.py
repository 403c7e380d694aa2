"""The walk figures' own arithmetic, on synthetic series with known answers."""

from types import SimpleNamespace

import numpy as np

from hexapose.walking.figures import path_deviation


def test_path_deviation_recovers_known_along_and_cross_track_errors_on_a_curved_plan_ignoring_the_start_offset():
    # a planned arc of radius 2 m, heading tangent to it; the "simulated" body is ahead of the
    # plan by 3 mm * s and to its left by 1 mm * s (s: planned distance), plus a start offset
    phi = np.linspace(0.0, 0.4, 201)
    plan_xy = 2.0 * np.c_[np.sin(phi), 1.0 - np.cos(phi)]
    heading = phi
    s_expected = 2.0 * phi
    tangent, left = np.c_[np.cos(heading), np.sin(heading)], np.c_[-np.sin(heading), np.cos(heading)]
    along_true, lateral_true = 3e-3 * s_expected, 1e-3 * s_expected
    start_offset = np.array([0.004, -0.002])
    sim_xy = plan_xy + along_true[:, None] * tangent + lateral_true[:, None] * left + start_offset
    log = SimpleNamespace(
        plan_positions=np.c_[plan_xy, np.full(len(phi), 0.2)],
        plan_euler=np.c_[heading, np.zeros((len(phi), 2))],
        p_WB=np.c_[sim_xy, np.full(len(phi), 0.2)],
    )
    s, along, lateral = path_deviation(log)
    # the chord sum of a 201-point arc is its length to 1e-6 relative
    np.testing.assert_allclose(s, s_expected, rtol=1e-5, atol=1e-12)
    # a constant offset (where the robot settled) is no error of the walk
    np.testing.assert_allclose(along, along_true, atol=1e-12)
    np.testing.assert_allclose(lateral, lateral_true, atol=1e-12)
