"""Where a run's files go, without losing any: a run folder of its own for every run, and
every file a user keeps written whole or not at all.

- `new_run_folder(base)` creates and returns a folder no other run has: `base`, else
  `base-2`, `base-3`, ... It claims the name with one `os.mkdir`, which the file system does
  atomically, so two processes (or threads) started in the same second get two folders; a
  check-then-create (`exists()` then `mkdir`) would give both the same one.
- `replacing(path)` / `replacing_path(path)` / `write_text` / `write_bytes` write a file
  through a temporary in the same folder (`.<name>.<random>.tmp<suffix>`), flushed and
  fsynced, then `os.replace`d onto `path`: a reader sees the old file or the new one, never
  half of one. On any failure (a full disk, a bad value part-way, Ctrl-C) the temporary is
  removed and the previous file stands byte for byte.

Files that grow tick by tick (the CSV logs, events.jsonl) do not come here: they stream, so
that a crash loses nothing already written.
"""

from __future__ import annotations

import contextlib
import errno
import os
import pathlib
import secrets
import stat
from collections.abc import Iterator
from typing import IO, Any

# the opener of `replacing`'s temporaries (a name of its own so that a test can make it fail
# part-way, as a full disk does)
_open = open

# a run folder's name past this many tries is a sign of a loop, not of a busy second
_MAX_SUFFIX = 10_000


def new_run_folder(base: pathlib.Path | str) -> pathlib.Path:
    """Create a new folder `base` (its parents as needed), or `base-2`, `base-3`, ... when
    taken; the path created. Never returns a folder that existed before, whoever else creates
    folders of the same name at the same time."""
    base = pathlib.Path(base)
    base.parent.mkdir(parents=True, exist_ok=True)
    for i in range(1, _MAX_SUFFIX + 1):
        candidate = base if i == 1 else base.with_name(f"{base.name}-{i}")
        try:
            os.mkdir(candidate)
        except FileExistsError:
            continue
        return candidate
    raise FileExistsError(errno.EEXIST, f"{_MAX_SUFFIX} run folders named {base.name}[-N] exist already",
                          str(base))


def remove_if_empty(folder: pathlib.Path | str) -> None:
    """Remove `folder` if it is empty (a claimed run folder nothing was written into);
    a folder with files, or none, is left as it is."""
    with contextlib.suppress(OSError):
        os.rmdir(folder)  # refuses a folder that is not empty


@contextlib.contextmanager
def removed_if_left_empty(folder: pathlib.Path | None) -> Iterator[None]:
    """Around the work of a run whose folder `new_run_folder` just made (None: a folder the
    user named, left alone): when the work fails before writing anything into it, the empty
    folder goes too, so a refused argument leaves no trace; a folder with files stays."""
    try:
        yield
    except BaseException:
        if folder is not None:
            remove_if_empty(folder)
        raise


def _temporary_beside(path: pathlib.Path) -> pathlib.Path:
    """Create (empty, O_EXCL) and return a temporary file in `path`'s folder whose name ends
    in `path`'s suffix (np.savez adds `.npz` otherwise, matplotlib picks the format by it).
    Created with mode 0o666 less the umask, as `open(path, "w")` would."""
    for _ in range(100):
        tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp{path.suffix}")
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(errno.EEXIST, "no free temporary name", str(path))


def _fsync_file(path: pathlib.Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _fsync_folder(folder: pathlib.Path) -> None:
    """The rename itself on disk too; some file systems refuse a folder's fsync (then the
    rename is as durable as they make it)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def replacing_path(path: pathlib.Path | str) -> Iterator[pathlib.Path]:
    """A temporary path beside `path` for a writer that wants a file name (matplotlib's
    savefig, np.savez); when the block ends without an exception it is fsynced and renamed
    onto `path`, otherwise removed (the previous `path` stands). A `path` that is there and
    not a regular file (a device, a pipe) is given as it is."""
    path = pathlib.Path(path)
    if path.is_symlink():  # the file it names is replaced, as a plain write would, not the link
        path = pathlib.Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        # a device, a pipe (`--out /dev/stdout`): nothing to keep, and a rename would replace
        # the device node itself; written straight (a folder fails in the writer, as before)
        yield path
        return
    tmp = _temporary_beside(path)
    try:
        with contextlib.suppress(FileNotFoundError):  # a replaced file keeps its mode
            os.chmod(tmp, stat.S_IMODE(os.stat(path).st_mode))
        yield tmp
        _fsync_file(tmp)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_folder(path.parent)


@contextlib.contextmanager
def replacing(path: pathlib.Path | str, mode: str = "w", **open_kwargs: Any) -> Iterator[IO[Any]]:
    """`open(path, mode)` whose content replaces `path` only when the block ends without an
    exception (flushed, fsynced, renamed); `mode` "w" (text; encoding="utf-8" unless given)
    or "wb"."""
    if mode not in ("w", "wb"):
        raise ValueError(f"replacing: mode must be 'w' or 'wb', got {mode!r}")
    if mode == "w":
        open_kwargs.setdefault("encoding", "utf-8")
    with replacing_path(path) as tmp:
        with _open(tmp, mode, **open_kwargs) as f:
            yield f


def write_text(path: pathlib.Path | str, text: str, encoding: str = "utf-8") -> None:
    """`path.write_text(text)`, atomically (module doc)."""
    with replacing(path, "w", encoding=encoding) as f:
        f.write(text)


def save_figure(fig: Any, path: pathlib.Path | str, **savefig_kwargs: Any) -> None:
    """matplotlib's `fig.savefig(path, **savefig_kwargs)`, atomically (the format from
    `path`'s suffix, which the temporary keeps)."""
    with replacing_path(path) as tmp:
        fig.savefig(tmp, **savefig_kwargs)


def write_bytes(path: pathlib.Path | str, data: bytes) -> None:
    """`path.write_bytes(data)`, atomically (module doc)."""
    with replacing(path, "wb") as f:
        f.write(data)
