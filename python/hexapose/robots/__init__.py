"""The robot files packaged with hexapose (`<name>.toml` in this folder).

`paper-hexapod` is the default robot; the `-point` and `-cylinder` variants are
the same robot with point feet (R = 0) and cylindrical feet (R = 0.010 m).
Files are found through importlib.resources so this also works from a wheel.
"""

from __future__ import annotations

import importlib.resources
import pathlib

__all__ = ["DEFAULT_ROBOT", "packaged_robot_names", "packaged_robot_path"]

DEFAULT_ROBOT = "paper-hexapod"
_SUFFIX = ".toml"


def packaged_robot_names() -> list[str]:
    """Names of the packaged robots (file names without `.toml`), sorted."""
    root = importlib.resources.files(__name__)
    return sorted(
        entry.name[: -len(_SUFFIX)]
        for entry in root.iterdir()
        if entry.is_file() and entry.name.endswith(_SUFFIX)
    )


def packaged_robot_path(name: str) -> pathlib.Path:
    """Path of the packaged robot file `name` (with or without `.toml`).

    Raises KeyError naming the available robots when there is no such file.
    """
    stem = name[: -len(_SUFFIX)] if name.endswith(_SUFFIX) else name
    names = packaged_robot_names()
    if stem not in names:
        raise KeyError(f"no packaged robot {name!r}; packaged robots: {', '.join(names)}")
    # package data is installed as plain files (never zipped), so a real path exists
    return pathlib.Path(str(importlib.resources.files(__name__) / f"{stem}{_SUFFIX}"))
