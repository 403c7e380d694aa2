"""Issue 17's targets for a walk on a ramp or a step (docs/controller.md, the terrain table),
judged on one walk's `ramp.RampMetrics` (as a dict: the terrain table's rows are JSON):

- `levelled`: the body within `LEVELLED_DEG` of level (the largest |roll| and |pitch| of the
  true body from 2 s after the first foot loaded the new ground to the walk's end);
- `drift`: the heading's drift no worse than the tripod's on the same ground (the same
  ramp or step, direction, sensor and friction): |drift| <= |tripod's| + `DRIFT_SLACK_DEG_PER_M`;
- `unloaded`: no stance foot below 1 N (`ramp.UNLOADED_N`) for longer than
  `LONGEST_UNLOADED_S`, one hand-over;
- `loaded_feet`: never fewer than `FEWEST_LOADED_FEET` feet above 1 N.

Each is True (met), False (not met) or None (cannot be judged: a walk that never reached the
new ground has no levelled figure; a drift without the tripod's on the same ground has
nothing to be compared with). `judge` is shared by benches/terrain_table.py, which prints them
beside each row, and tests/test_terrain_criteria.py, which holds the ones the code meets.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

__all__ = ["CRITERIA", "LEVELLED_DEG", "DRIFT_SLACK_DEG_PER_M", "LONGEST_UNLOADED_S",
           "FEWEST_LOADED_FEET", "judge", "tripod_key"]

LEVELLED_DEG = 0.5
"""deg: issue 17 item 1, levelled within 0.5 deg after settling."""
DRIFT_SLACK_DEG_PER_M = 0.05
"""deg/m the drift may exceed the tripod's by and still count as no worse: the table prints
the drift to 0.1 deg/m, and two runs of one walk with another sensor seed differ by a few
hundredths."""
LONGEST_UNLOADED_S = 0.025
"""s: issue 17 item 2, no stance foot below 1 N for longer than one hand-over (about 25 ms)."""
FEWEST_LOADED_FEET = 3
"""issue 17 item 2: never fewer than three loaded feet."""

CRITERIA = ("levelled", "drift", "unloaded", "loaded_feet")
"""The criteria's names, in the table's order."""


def tripod_key(row: Mapping[str, Any]) -> tuple[Any, ...]:
    """The row whose tripod walk `row`'s drift is compared with: the same ground, direction,
    sensor and friction (a row of the terrain table: ground, direction, gait, sensor, friction)."""
    return (row["ground"], row.get("direction", "up"), "tripod", row["sensor"], row["friction"])


def judge(metrics: Mapping[str, Any], tripod: Mapping[str, Any] | None) -> dict[str, bool | None]:
    """Each criterion of `CRITERIA` for one walk's metrics (`RampMetrics` as a dict), `tripod`
    the tripod's metrics on the same ground (None: not run; the drift is then not judged)."""
    roll, pitch = metrics["max_roll_after_2s_deg"], metrics["max_pitch_after_2s_deg"]
    # plain bools (the metrics may hold numpy numbers): the rows are written as JSON
    levelled = None if roll is None or pitch is None else bool(max(abs(roll), abs(pitch)) <= LEVELLED_DEG)
    drift = metrics["heading_drift_deg_per_m"]
    if tripod is None or not math.isfinite(drift) or not math.isfinite(tripod["heading_drift_deg_per_m"]):
        no_worse = None
    else:
        no_worse = bool(abs(drift) <= abs(tripod["heading_drift_deg_per_m"]) + DRIFT_SLACK_DEG_PER_M)
    return {"levelled": levelled,
            "drift": no_worse,
            "unloaded": bool(metrics["longest_unloaded_s"] <= LONGEST_UNLOADED_S),
            "loaded_feet": bool(metrics["fewest_loaded_feet"] >= FEWEST_LOADED_FEET)}
