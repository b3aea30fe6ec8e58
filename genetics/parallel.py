"""Where fitness is computed: in this process (batched), in local processes, or on Dask.

Each backend scores chunks of tables with :func:`subsume.genetics.scoring.evaluate_words`; a
table's fitness does not depend on which chunk, process or Dask worker ran it, so the
backends agree bit for bit.
"""

from __future__ import annotations

import os
import pickle
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Protocol

import numpy as np

from subsume.genetics.dask_backend import DaskBackend
from subsume.genetics.scoring import ChunkResult, Context, empty_result, evaluate_words, merge, split

__all__ = ["Backend", "DaskBackend", "InProcess", "Processes", "die_with_parent", "make_backend"]


class Backend(Protocol):
    name: str

    def set_context(self, ctx: Context) -> None: ...
    def evaluate(self, words: np.ndarray) -> ChunkResult: ...
    def close(self) -> None: ...


class InProcess:
    """The default: one process, the whole population in big simulator batches."""

    name = "in-process"

    def __init__(self, chunk: int = 0):
        self.chunk = chunk
        self.ctx: Context | None = None

    def set_context(self, ctx: Context) -> None:
        self.ctx = ctx

    def evaluate(self, words: np.ndarray) -> ChunkResult:
        assert self.ctx is not None
        if len(words) == 0:
            return empty_result()
        # cap a batch near 4000 robots: bigger batches gain little and cost memory (poses)
        chunk = self.chunk or max(1, 4000 // max(self.ctx.size, 1))
        return merge([evaluate_words(self.ctx, words[sl]) for sl in split(len(words), 1, chunk)])

    def close(self) -> None:
        pass


_WORKER_CTX: dict[str, Context] = {}


def _worker_eval(token: str, blob: bytes | None, words: np.ndarray) -> ChunkResult:
    ctx = _WORKER_CTX.get(token)
    if ctx is None:
        if blob is None:
            raise RuntimeError("worker has no context")  # pragma: no cover - guarded by the caller
        ctx = pickle.loads(blob)
        _WORKER_CTX.clear()
        _WORKER_CTX[token] = ctx
    return evaluate_words(ctx, words)


def die_with_parent(parent: int, poll_s: float = 0.5) -> None:
    """Make this (worker) process end when ``parent`` does, however the parent ends.

    A SIGKILLed parent runs no clean-up, so a worker cannot rely on being told. On Linux
    the kernel signals it (``PR_SET_PDEATHSIG``); everywhere, a daemon thread sees the
    parent id change (the worker is re-parented) and exits.
    """
    import signal
    import threading

    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:  # the parent died before the call above took effect
        os._exit(1)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(poll_s)
        os._exit(1)

    threading.Thread(target=watch, name="die-with-parent", daemon=True).start()


class Processes:
    """``--workers N``: N local processes, each scoring a share of the population."""

    name = "processes"

    def __init__(self, workers: int, chunk: int = 0):
        import multiprocessing as mp

        self.workers = workers
        self.chunk = chunk
        # spawn: a fresh interpreter per worker, no inherited threads or locks
        self.pool = ProcessPoolExecutor(
            max_workers=workers,
            mp_context=mp.get_context("spawn"),
            initializer=die_with_parent,
            initargs=(os.getpid(),),
        )
        self.token = ""
        self.blob: bytes | None = None

    def set_context(self, ctx: Context) -> None:
        self.token = ctx.token or str(id(ctx))
        self.blob = pickle.dumps(ctx, protocol=pickle.HIGHEST_PROTOCOL)

    def evaluate(self, words: np.ndarray) -> ChunkResult:
        if len(words) == 0:
            return empty_result()
        futures = [
            self.pool.submit(_worker_eval, self.token, self.blob, words[sl])
            for sl in split(len(words), self.workers, self.chunk)
        ]
        return merge([f.result() for f in futures])

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)


def make_backend(workers: int = 0, dask: str | None = None, chunk: int = 0) -> Backend:
    if dask:
        return DaskBackend(dask, chunk=chunk)
    if workers and workers > 1:
        return Processes(workers, chunk)
    return InProcess(chunk)
