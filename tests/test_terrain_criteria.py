"""The terrain table's criteria (issue 17 items 1-2; `hexapose.drive.terrain_criteria`,
benches/terrain_table.py): each judged right at its bound, printed beside each row, and held on
a few short walks in simulated time where the code meets them today, so they cannot regress.

`ROWS` lists the walks and the criteria each must meet. When a branch makes another row meet
another criterion (landing: `unloaded`, `loaded_feet`; world-frame drift: `drift`), add the
criterion to its row, or a row: the walks are the terrain table's (`terrain_table.simulate`),
shortened (`WALK_S`) so that the module stays cheap."""

from __future__ import annotations

import dataclasses

import pytest

from bench_scripts import load_bench
from hexapose.drive.ramp import heading_drift
from hexapose.drive.terrain_criteria import (CRITERIA, FEWEST_LOADED_FEET, LEVELLED_DEG,
                                             LONGEST_UNLOADED_S, judge, tripod_key)


def _bench():
    return load_bench("terrain_table")


def _metrics(**changes):
    """A walk that meets every criterion, with `changes`."""
    m = {"max_roll_after_2s_deg": 0.2, "max_pitch_after_2s_deg": -0.3, "heading_drift_deg_per_m": 0.3,
         "longest_unloaded_s": 0.02, "fewest_loaded_feet": 3, "walked_m": 0.9, "code": "completed",
         "friction_at_cone_share": 0.0, "limb_terrain_penetration_m": 0.0}
    return {**m, **changes}


def test_the_drift_is_the_cycle_averaged_headings_change_per_metre_and_a_gaits_rocking_its_wobble():
    # a walk of 0.63 m along a diagonal that drifts -0.04 deg/m while rocking +-0.6 deg at its
    # 3 s gait cycle (the wave at 0.035 m/s on 15 deg): the drift and the peak-to-peak come back
    # whichever phase the walk ends on, where the change from end to end per metre, or a
    # least-squares slope over its six cycles, reads the rocking as drift
    import numpy as np
    rate = 200.0
    t = np.arange(0.0, 18.0 + 0.5 / rate, 1.0 / rate)
    along = 0.035 * t
    xy = np.stack([along * np.cos(0.3), along * np.sin(0.3)], axis=1) + 1e-4 * np.sin(7.0 * t)[:, None]
    cycle = int(3.0 * rate)
    for phase in (0.0, 0.8, 1.9, 4.0):
        heading = 2.0 - 0.04 * along + 0.6 * np.sin(2 * np.pi * t / 3.0 + phase)
        drift, wobble = heading_drift(xy, heading, cycle)
        assert drift == pytest.approx(-0.04, abs=0.005), phase
        assert wobble == pytest.approx(1.2, abs=0.05), phase
        end_to_end, _ = heading_drift(xy, heading, 1)
        fitted = np.polyfit(along, heading, 1)[0]
        assert abs(end_to_end + 0.04) > 0.05 or abs(fitted + 0.04) > 0.05, phase  # what the cycle mean is for
    # no walk, no drift
    assert all(np.isnan(heading_drift(np.zeros((5, 2)), np.arange(5.0), 1)))


def test_each_criterion_is_met_at_its_bound_and_not_beyond():
    tripod = _metrics(heading_drift_deg_per_m=0.4)
    assert judge(_metrics(), tripod) == dict.fromkeys(CRITERIA, True)
    assert judge(_metrics(max_pitch_after_2s_deg=-LEVELLED_DEG), tripod)["levelled"] is True
    assert judge(_metrics(max_roll_after_2s_deg=LEVELLED_DEG + 0.01), tripod)["levelled"] is False
    assert judge(_metrics(max_pitch_after_2s_deg=-(LEVELLED_DEG + 0.01)), tripod)["levelled"] is False
    assert judge(_metrics(longest_unloaded_s=LONGEST_UNLOADED_S), tripod)["unloaded"] is True
    assert judge(_metrics(longest_unloaded_s=LONGEST_UNLOADED_S + 0.005), tripod)["unloaded"] is False
    assert judge(_metrics(fewest_loaded_feet=FEWEST_LOADED_FEET - 1), tripod)["loaded_feet"] is False


def test_the_drift_is_judged_by_its_size_against_the_tripods_on_the_same_ground():
    tripod = _metrics(heading_drift_deg_per_m=0.4)
    assert judge(_metrics(heading_drift_deg_per_m=-0.42), tripod)["drift"] is True
    assert judge(_metrics(heading_drift_deg_per_m=-0.5), tripod)["drift"] is False
    assert judge(_metrics(heading_drift_deg_per_m=4.4), tripod)["drift"] is False
    # without the tripod's row, or a walk that never reached the ramp: not judged, not met
    assert judge(_metrics(), None)["drift"] is None
    assert judge(_metrics(max_roll_after_2s_deg=None, max_pitch_after_2s_deg=None), tripod)["levelled"] is None


def test_the_table_compares_each_row_with_the_tripod_of_its_own_ground_and_sensor():
    tt = _bench()
    row = {"ground": "ramp-10", "direction": "up", "friction": 1.0}
    results = [
        {**row, "gait": "tripod", "sensor": "perfect", "metrics": _metrics(heading_drift_deg_per_m=0.2)},
        {**row, "gait": "tripod", "sensor": "hardware-like", "metrics": _metrics(heading_drift_deg_per_m=5.0)},
        {**row, "gait": "ripple", "sensor": "perfect", "metrics": _metrics(heading_drift_deg_per_m=4.4)},
        {**row, "gait": "ripple", "sensor": "hardware-like", "metrics": _metrics(heading_drift_deg_per_m=4.4)},
        {**row, "ground": "ramp-5", "gait": "wave", "sensor": "perfect", "metrics": _metrics()},
    ]
    assert tripod_key(results[2]) == ("ramp-10", "up", "tripod", "perfect", 1.0)
    judged = tt.criteria(results)
    # the ripple's 4.4 deg/m is worse than the perfect sensor's tripod, not the hardware-like one's
    assert [j["drift"] for j in judged] == [True, True, False, True, None]
    text = tt.table(results, ["perfect", "hardware-like"])
    ripple = next(line for line in text.splitlines() if "| ripple |" in line)
    assert ripple.count("yes, no, yes, yes") == 1 and ripple.count("yes, yes, yes, yes") == 1
    assert "meets: levelled, drift, 25 ms, 3 feet (perfect)" in text


def test_a_shift_moves_only_the_new_grounds_start_away_from_the_feet_and_a_wild_one_is_refused():
    tt = _bench()
    row = {"ground": "step-4", "gait": "ripple", "sensor": "perfect", "friction": 1.0}
    for direction, sign in (("up", 1.0), ("down", -1.0)):
        plain = tt.walk_of({**row, "direction": direction})
        shifted = tt.walk_of({**row, "direction": direction, "shift_m": 0.007})
        assert plain.ledge_start == sign * tt.EDGE_X
        assert shifted.ledge_start == pytest.approx(sign * (tt.EDGE_X + 0.007), abs=1e-15)
        assert shifted.rise_x == pytest.approx(plain.rise_x + sign * 0.007, abs=1e-15)
        # nothing else of the walk changes
        assert dataclasses.replace(shifted, ledge_start=plain.ledge_start, ramp_start=plain.ramp_start,
                                   stones_start=plain.stones_start) == plain
    for bad in ("31", "-40", "nan", "inf"):
        with pytest.raises(SystemExit):
            tt.main(["--shift", bad, "--no-doc"])


WALK_S = 6.0
"""s walked in each row here (the table's: 20 s): the front feet reach the new ground in about
1.6 s, and the levelled figure is taken from 2 s after the first foot loads it."""

ROWS = [
    # (ground, direction, gait, sensor): the criteria the walk meets today, with the table's
    # input (the feet's loads in N, the core's default slow landing with the lag undone: session
    # 15; with the contact flags and no slow landing these rows met `levelled` alone, the ripple
    # drifting +3 deg/m and every row 50-90 ms on an unloaded stance foot, two loaded feet)
    (("ramp-10", "up", "tripod", "perfect"), {"levelled", "drift", "unloaded", "loaded_feet"}),  # 20 ms, 3 feet
    (("ramp-10", "up", "tripod", "hardware-like"), {"levelled", "drift", "unloaded"}),  # 15 ms, 2 feet
    (("ramp-10", "up", "ripple", "perfect"), {"levelled", "drift", "unloaded", "loaded_feet"}),  # 10 ms, 4 feet
    (("stones-2", "up", "tripod", "hardware-like"), {"levelled", "drift"}),  # a garden path of 0-2 cm stones
    # the rear feet onto the 15 deg rise: with the 12 mm band (before session 17) one met it
    # 15.8 mm above its foothold at 40 N and two stance feet read 0 N for 50 ms; 15 ms now
    (("ramp-15", "down", "tripod", "perfect"), {"levelled", "drift", "unloaded"}),
]


@pytest.mark.parametrize("row, meets", ROWS, ids=["-".join(r) for r, _ in ROWS])
def test_a_short_walk_of_the_terrain_table_meets_what_the_code_meets_today(row, meets, tmp_path):
    tt = _bench()
    ground, direction, gait, sensor = row
    job = {"ground": ground, "direction": direction, "gait": gait, "sensor": sensor, "friction": 1.0,
           "walk_s": WALK_S, "stand_s": 0.5, "out": str(tmp_path), "loads": True}
    results = [tt.simulate(job)]
    if gait != "tripod" and "drift" in meets:
        results.append(tt.simulate({**job, "gait": "tripod"}))
    judged = tt.criteria(results)[0]
    m = results[0]["metrics"]
    print(row, {k: m[k] for k in ("max_roll_after_2s_deg", "max_pitch_after_2s_deg", "heading_drift_deg_per_m",
                                  "longest_unloaded_s", "fewest_loaded_feet", "walked_m", "code")}, judged)
    assert m["code"] == "completed"
    if ground.startswith("stones"):
        # on the stones, not beside them: the body climbed onto them (their mean height 1 cm)
        assert m["climbed_m"] > 0.003, m["climbed_m"]
    assert {c for c in meets if judged[c] is not True} == set(), judged
