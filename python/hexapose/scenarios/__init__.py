"""The scenario files packaged with hexapose (`<name>.toml` in this folder).

`paper` is the default: the paper's experiment (section 3), the body lowered
from 0.29 m to 0.22 m and turned to heading 5, roll 8, pitch 5 deg in 4 s,
linearly as the paper does. `paper-min-jerk` is the same motion with a
minimum-jerk time scaling and geodesic (slerp) rotation. Both give absolute poses, the
paper robot's. `lower-and-tilt` is the paper's motion relative to the robot's own stance
(to 76 % of its standing height, heading 5, roll 8, pitch 5 deg), for any robot.
"""

from __future__ import annotations

import pathlib

from ..files import packaged_names, packaged_path

__all__ = ["DEFAULT_SCENARIO", "packaged_scenario_names", "packaged_scenario_path"]

DEFAULT_SCENARIO = "paper"


def packaged_scenario_names() -> list[str]:
    """Names of the packaged scenarios (file names without `.toml`), sorted."""
    return packaged_names(__name__)


def packaged_scenario_path(name: str) -> pathlib.Path:
    """Path of the packaged scenario `name` (with or without `.toml`).

    Raises KeyError naming the available scenarios when there is no such file.
    """
    return packaged_path(__name__, name, "scenarios")
