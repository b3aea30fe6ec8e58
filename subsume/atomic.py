"""Writing files a person will read: whole or not at all, and only over a regular file.

:func:`atomic_write` (one file) and :func:`atomic_write_many` (a set that belongs together)
write to a temporary beside the target and rename it into place, so a reader sees the old
content or the new, never half; a problem with the path is one
:class:`~subsume.errors.UserError` naming it. A device, FIFO, socket or directory is never
replaced, and a symbolic link is written through (its target is replaced, the link stays).
"""

from __future__ import annotations

import glob
import os
import stat
import tempfile
from collections.abc import Mapping
from pathlib import Path

from subsume.errors import UserError

__all__ = ["atomic_write", "atomic_write_many"]


def _temp_prefix(path: Path) -> str:
    # the pid in the name lets a later write to the same path remove a temp file a killed process left
    return f".{path.name}.{os.getpid()}."


def _sweep_stale_temps(path: Path) -> None:
    try:
        leftovers = list(path.parent.glob(f".{glob.escape(path.name)}.*.*.tmp"))
    except OSError:
        return
    for tmp in leftovers:
        pid_text = tmp.name[len(path.name) + 2 :].split(".", 1)[0]
        if not pid_text.isdigit() or int(pid_text) == os.getpid() or _alive(int(pid_text)):
            continue
        try:
            tmp.unlink()
        except OSError:
            pass


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # it exists, under another user
    return True


def _check_target(path: Path, make_parents: bool) -> None:
    if path.is_dir():
        raise UserError(f"{path}: is a directory; give a file name")
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        mode = None  # a new file (or a link to one not made yet)
    except OSError as exc:
        raise UserError(f"{path}: cannot write: {exc.strerror or exc}") from None
    if mode is not None and not stat.S_ISREG(mode):
        # renaming over a device, a FIFO or a socket would replace it with a plain file
        raise UserError(f"{path}: is not a regular file (a device, FIFO or socket); give a file name")
    parent = path.parent
    if not parent.exists():
        if not make_parents:
            raise UserError(f"{path}: the directory {parent} does not exist")
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UserError(f"{path}: cannot create the directory {parent}: {exc.strerror or exc}") from None
    elif not parent.is_dir():
        raise UserError(f"{path}: {parent} is not a directory")


def _write_temp(path: Path, data: str | bytes) -> str:
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=_temp_prefix(path), suffix=".tmp")
    except OSError as exc:
        raise UserError(f"{path}: cannot write here: {exc.strerror or exc}") from None
    try:
        # text is written as its UTF-8 bytes: the same file as text mode on POSIX, one code path
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
            fh.flush()
            os.fsync(fh.fileno())
        # mkstemp makes 0600 files; a written result should have the mode any new file gets
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
    except BaseException as exc:
        _unlink(tmp)
        if isinstance(exc, OSError):
            raise UserError(f"{path}: cannot write: {exc.strerror or exc}") from None
        raise
    return tmp


def _unlink(tmp: str) -> None:
    try:
        os.unlink(tmp)
    except FileNotFoundError:
        pass


def atomic_write(path: str | os.PathLike, data: str | bytes, *, make_parents: bool = True) -> Path:
    """Write a file so a reader sees either the old or the new content, never half of one.

    A problem with the path (a directory, a missing or read-only directory) is a
    :class:`~subsume.errors.UserError` naming ``path``. No temporary file is left behind:
    on any failure it is removed, and one left by a killed process is removed by the next
    write to the same path. ``make_parents=False`` refuses a missing directory instead of
    creating it (for paths a user typed).
    """
    return atomic_write_many({path: data}, make_parents=make_parents)[0]


def atomic_write_many(files: Mapping[str | os.PathLike, str | bytes], *, make_parents: bool = True) -> list[Path]:
    """Write several files so that either every one is replaced or, on a failure, none is.

    Every file is written to a temporary beside it first; only when all are written are
    they renamed into place (renames in one directory do not fail for lack of space).
    Two entries naming one file are refused. Only a regular file, or a path where nothing
    is yet, is replaced: a device, FIFO, socket or directory is refused, and a symbolic
    link is written through (the file it points to is replaced; the link stays).
    """
    given = [Path(p) for p in files]
    # the rename goes to the link's target, so the link is kept and what it names is written
    paths = [Path(os.path.realpath(p)) if p.is_symlink() else p for p in given]
    seen: dict[str, Path] = {}
    for p in paths:
        key = os.path.realpath(p)
        if key in seen:
            raise UserError(f"{p}: two outputs would be written to one file ({seen[key]} and {p})")
        seen[key] = p
    for p in paths:
        _check_target(p, make_parents)
        _sweep_stale_temps(p)
    temps: list[str] = []
    try:
        for p, data in zip(paths, files.values()):
            temps.append(_write_temp(p, data))
        for i, (tmp, p) in enumerate(zip(temps, paths)):
            try:
                os.replace(tmp, p)
            except OSError as exc:
                raise UserError(f"{p}: cannot write: {exc.strerror or exc}") from None
            temps[i] = ""
    finally:
        for tmp in temps:
            if tmp:
                _unlink(tmp)
    return given
