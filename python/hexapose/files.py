"""Reading the project's TOML files (robots, scenarios), finding the packaged ones, and
naming the run folders made from their names.

Shared by `robot_file`, `scenario` and the `robots` / `scenarios` packages, so that every
kind of file fails the same way: one line naming the file and what is wrong.
"""

from __future__ import annotations

import importlib.resources
import pathlib
import re

__all__ = ["read_text_file", "packaged_names", "packaged_path", "folder_name_part"]

_SUFFIX = ".toml"


def read_text_file(path: str | pathlib.Path, error: type[Exception], kind: str) -> tuple[str, pathlib.Path]:
    """The UTF-8 text of `path` and its resolved path; `error` (one line) if unreadable.
    `kind` names the file in messages ("robot file", "scenario file")."""
    file_path = pathlib.Path(path)
    try:
        raw = file_path.read_bytes()
    except FileNotFoundError:
        raise error(f"{file_path}: file not found") from None
    except IsADirectoryError:
        raise error(f"{file_path}: is a directory, not a {kind}") from None
    except OSError as exc:
        raise error(f"{file_path}: cannot read: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{file_path}: not UTF-8 text (byte {exc.start}); TOML files must be UTF-8") from None
    return text, file_path.resolve()


def packaged_names(package: str) -> list[str]:
    """Names (without `.toml`) of the TOML files packaged in `package`, sorted."""
    root = importlib.resources.files(package)
    return sorted(
        entry.name[: -len(_SUFFIX)] for entry in root.iterdir() if entry.is_file() and entry.name.endswith(_SUFFIX)
    )


def packaged_path(package: str, name: str, kind: str) -> pathlib.Path:
    """Path of the packaged file `name` (with or without `.toml`) in `package`.

    Raises KeyError naming the available ones when there is no such file; `kind` is the
    plural used in the message ("robots", "scenarios")."""
    stem = name[: -len(_SUFFIX)] if name.endswith(_SUFFIX) else name
    names = packaged_names(package)
    if stem not in names:
        raise KeyError(f"no packaged {kind[:-1]} {name!r}; packaged {kind}: {', '.join(names)}")
    # package data is installed as plain files (never zipped), so a real path exists
    return pathlib.Path(str(importlib.resources.files(package) / f"{stem}{_SUFFIX}"))


_UNSAFE_IN_FOLDER_NAME = re.compile(r"[^A-Za-z0-9._-]+")


def folder_name_part(name: str) -> str:
    """`name` (a robot's or scenario's, free text) as one part of a run folder's name: every
    run of characters other than letters, digits, `.`, `_` and `-` becomes one `_`, so that
    "a/b" is not a folder inside another and ".." is not the parent; never empty."""
    part = _UNSAFE_IN_FOLDER_NAME.sub("_", name).strip(".")
    return part or "_"
