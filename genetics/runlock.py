"""The run directory's lock: one run at a time in a directory, however the last one ended."""

from __future__ import annotations

import errno
import fcntl
import os
import socket
import time
from pathlib import Path

from subsume.errors import UserError

__all__ = ["LOCK", "RunLock"]

LOCK = ".lock"


class RunLock:
    """An exclusive lock on a run directory, held for the life of a run (``with RunLock(dir):``).

    ``flock`` on ``DIR/.lock``: the kernel releases it whenever the holder ends, however it
    ends (SIGKILL included), so a lock left by a killed run is simply taken: there is no
    stale state to judge. The file names the holder (pid, host, start) for the message a
    second run gets; it is never removed, because removing it would let two runs lock two
    different files of one name.
    """

    def __init__(self, run_dir: str | os.PathLike):
        self.path = Path(run_dir) / LOCK
        self.fd: int | None = None
        self.took_over: str | None = None  # the holder of a lock left by a run that ended without releasing

    def acquire(self) -> RunLock:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise UserError(f"{self.path.parent}: cannot lock the run directory: {exc.strerror or exc}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _read_holder(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise UserError(
                    f"{self.path.parent}: the run directory is in use by another run"
                    f"{' (' + holder + ')' if holder else ''}; wait for it to end, or use another --out"
                ) from None
            raise UserError(f"{self.path.parent}: cannot lock the run directory: {exc.strerror or exc}") from None
        self.took_over = _read_holder(fd) or None
        os.ftruncate(fd, 0)
        os.pwrite(
            fd, f"pid {os.getpid()} on {socket.gethostname()} since {time.strftime('%Y-%m-%d %H:%M:%S')}\n".encode(), 0
        )
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            try:
                os.ftruncate(self.fd, 0)
            finally:
                os.close(self.fd)  # closing releases the flock
                self.fd = None

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def _read_holder(fd: int) -> str:
    try:
        return os.pread(fd, 200, 0).decode("utf-8", "replace").strip()
    except OSError:
        return ""
