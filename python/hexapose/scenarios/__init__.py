"""The scenario files packaged with hexapose (`<name>.toml` in this folder).

`paper` is the default: the paper's experiment (section 3), the body lowered
from 0.29 m to 0.22 m and turned to heading 5, roll 8, pitch 5 deg in 4 s,
linearly as the paper does. `paper-min-jerk` is the same motion with a
minimum-jerk time scaling and geodesic (slerp) rotation.
"""

from __future__ import annotations

import importlib.resources
import pathlib

__all__ = ["DEFAULT_SCENARIO", "packaged_scenario_names", "packaged_scenario_path"]

DEFAULT_SCENARIO = "paper"
_SUFFIX = ".toml"


def packaged_scenario_names() -> list[str]:
    """Names of the packaged scenarios (file names without `.toml`), sorted."""
    root = importlib.resources.files(__name__)
    return sorted(
        entry.name[: -len(_SUFFIX)]
        for entry in root.iterdir()
        if entry.is_file() and entry.name.endswith(_SUFFIX)
    )


def packaged_scenario_path(name: str) -> pathlib.Path:
    """Path of the packaged scenario `name` (with or without `.toml`).

    Raises KeyError naming the available scenarios when there is no such file.
    """
    stem = name[: -len(_SUFFIX)] if name.endswith(_SUFFIX) else name
    names = packaged_scenario_names()
    if stem not in names:
        raise KeyError(f"no packaged scenario {name!r}; packaged scenarios: {', '.join(names)}")
    # package data is installed as plain files (never zipped), so a real path exists
    return pathlib.Path(str(importlib.resources.files(__name__) / f"{stem}{_SUFFIX}"))
