"""``--dask local`` or ``--dask tcp://HOST:PORT``: fitness scored on a Dask distributed cluster."""

from __future__ import annotations

import concurrent.futures
import logging
import os
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.genetics.scoring import ChunkResult, Context, empty_result, evaluate_words, merge, split

__all__ = ["DASK_CONNECT_S", "DASK_WORKERS_S", "EVAL_RETRIES", "DaskBackend"]


def _dask_eval(ctx: Context, words: np.ndarray) -> ChunkResult:
    return evaluate_words(ctx, words)


DASK_CONNECT_S = 8.0  # s: an unreachable scheduler is reported after this, not after dask's 30 s
DASK_WORKERS_S = 30.0  # s: how long a reachable scheduler may take to show its first worker
EVAL_RETRIES = 2  # a generation's chunks run again this often after a cancellation, the scheduler up


def _quiet_dask_logs() -> None:
    # once the scheduler is gone, distributed logs its reconnect attempts with tracebacks;
    # the user gets one clear error line instead
    for name in ("distributed", "distributed.client", "distributed.comm", "distributed.batched"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


class _StripTraceback(logging.Filter):
    """Keeps a log line, drops its traceback."""

    def filter(self, record: logging.LogRecord) -> bool:
        record.exc_info, record.exc_text, record.stack_info = None, None, None
        return True


def _no_dask_tracebacks() -> None:
    # distributed logs some connection errors with a traceback from a background thread
    # before this process notices anything (a scheduler killed mid-send, say): the lines stay,
    # their tracebacks go, so the user sees no traceback, only our error
    for logger in (logging.getLogger("distributed"), logging.getLogger()):
        for h in logger.handlers:
            if not any(isinstance(f, _StripTraceback) for f in h.filters):
                h.addFilter(_StripTraceback())


class DaskBackend:
    """``--dask local`` (a LocalCluster of this machine's cores) or ``--dask tcp://HOST:PORT``.

    A worker lost mid-generation is survived: the scheduler runs its tasks again elsewhere
    (the context is broadcast to every worker, and a chunk's fitness does not depend on
    where it ran, so the run is bit for bit the in-process one). The scheduler lost, or never
    reached, is a :class:`~subsume.errors.UserError`; the last checkpoint stays valid for
    ``--resume``.
    """

    name = "dask"

    def __init__(self, address: str | None = None, client: Any = None, chunk: int = 0, workers: int | None = None):
        from distributed import Client, LocalCluster

        self.cluster = None
        self.address = address or "local"
        if client is not None:
            self.client = client
            self.own_client = False
        elif address in (None, "local"):
            n = workers or min(2, os.cpu_count() or 1)
            self.cluster = LocalCluster(
                n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
            )
            self.client = Client(self.cluster)
            self.own_client = True
        else:
            try:
                self.client = Client(address, timeout=DASK_CONNECT_S)
            except (OSError, TimeoutError, ValueError) as e:
                _quiet_dask_logs()
                raise UserError(
                    f"cannot reach the Dask scheduler at {address}: {e} (start one with "
                    f"`dask scheduler`, and workers with `dask worker {address}`)"
                ) from None
            self.own_client = True
            try:
                self.client.wait_for_workers(1, timeout=DASK_WORKERS_S)
            except (OSError, TimeoutError) as e:
                self.close()
                raise UserError(
                    f"the Dask scheduler at {address} has no workers after {DASK_WORKERS_S:g} s "
                    f"(start some with `dask worker {address}`): {e}"
                ) from None
        _no_dask_tracebacks()
        self.chunk = chunk
        self.ctx_future: Any = None
        self._ctx: Any = None

    @property
    def n_workers(self) -> int:
        return max(1, len(self.client.scheduler_info().get("workers", {})))

    def _lost(self, e: BaseException) -> Exception:
        _quiet_dask_logs()
        return UserError(
            f"lost the Dask scheduler at {self.address} ({type(e).__name__}: {e}); the run stopped "
            f"after its last checkpoint: continue it with `subsume evolve --resume RUN_DIR`"
        )

    def _connected(self) -> bool:
        return self.client.status == "running"

    def set_context(self, ctx: Context) -> None:
        # ship the context once per stage; every task then refers to it by key
        self._ctx = ctx
        try:
            self.ctx_future = self.client.scatter(ctx, broadcast=True, hash=False)
        except Exception as e:
            if self._connected() and not isinstance(e, OSError):
                raise
            raise self._lost(e) from None

    def evaluate(self, words: np.ndarray) -> ChunkResult:
        if len(words) == 0:
            return empty_result()
        for attempt in range(EVAL_RETRIES + 1):
            try:
                slices = split(len(words), self.n_workers, self.chunk)
                futures = [self.client.submit(_dask_eval, self.ctx_future, words[sl], pure=False) for sl in slices]
                return merge(self.client.gather(futures))
            except (OSError, TimeoutError) as e:
                raise self._lost(e) from None
            except Exception as e:
                cancelled = isinstance(e, concurrent.futures.CancelledError)
                if not self._connected() or (cancelled and attempt == EVAL_RETRIES):
                    raise self._lost(e) from None
                if not cancelled:
                    raise
            # a worker killed mid-chunk can leave a task "already forgotten" by a scheduler that
            # is still there: a chunk's result does not depend on where it runs, so ship the
            # context again and run the chunks again
            try:
                self.ctx_future = self.client.scatter(self._ctx, broadcast=True, hash=False)
            except Exception as e:
                raise self._lost(e) from None
        raise AssertionError("unreachable")  # pragma: no cover

    def close(self) -> None:
        if not self._connected():
            _quiet_dask_logs()
        try:
            if self.own_client:
                self.client.close(timeout=5)
            if self.cluster is not None:
                self.cluster.close()
        except Exception:
            if self._connected():
                raise
