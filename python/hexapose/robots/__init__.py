"""The robot files packaged with hexapose (`<name>.toml` in this folder).

`paper-hexapod` is the default robot; the `-point` and `-cylinder` variants are
the same robot with point feet (R = 0) and cylindrical feet (R = 0.010 m).
Files are found through importlib.resources so this also works from a wheel.
"""

from __future__ import annotations

import pathlib

from ..files import packaged_names, packaged_path

__all__ = ["DEFAULT_ROBOT", "packaged_robot_names", "packaged_robot_path"]

DEFAULT_ROBOT = "paper-hexapod"


def packaged_robot_names() -> list[str]:
    """Names of the packaged robots (file names without `.toml`), sorted."""
    return packaged_names(__name__)


def packaged_robot_path(name: str) -> pathlib.Path:
    """Path of the packaged robot `name` (with or without `.toml`).

    Raises KeyError naming the available robots when there is no such file.
    """
    return packaged_path(__name__, name, "robots")
