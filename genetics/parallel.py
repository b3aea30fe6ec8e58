"""Where fitness is computed: in this process (batched), in local processes, or on Dask.

The unit of work is a chunk of tables: every table of the chunk × every scenario of
the stage run as one simulator batch (robot b = table b // S, scenario b % S). The
simulator seeds each episode from its own seed, so a table's fitness does not depend
on which chunk, process or Dask worker ran it — the backends agree bit for bit.
"""

from __future__ import annotations

import logging
import os
import pickle
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from subsume.genetics.config import Weights
from subsume.genetics.fitness import TERMS, ScenarioSet, combine, episode_terms


@dataclass
class EvalContext:
    """What a worker needs to score tables: the stack to evolve, world, robot, scenarios, weights."""

    stack: Any
    layer: str
    world: Any
    robot: Any
    scenarios: ScenarioSet
    weights: Weights
    token: str = ""  # identifies the context, so workers unpickle it once


@dataclass
class ChunkResult:
    fitness: np.ndarray  # (P,)
    terms: dict[str, np.ndarray]  # (P,) mean of each raw term over the scenarios
    sim_seconds: float = 0.0
    fitness_seconds: float = 0.0
    robot_steps: int = 0


@dataclass
class Timing:
    sim_seconds: float = 0.0
    fitness_seconds: float = 0.0
    robot_steps: int = 0
    episodes: int = 0
    extra: dict = field(default_factory=dict)

    def add(self, r: ChunkResult, episodes: int) -> None:
        self.sim_seconds += r.sim_seconds
        self.fitness_seconds += r.fitness_seconds
        self.robot_steps += r.robot_steps
        self.episodes += episodes


# robots in one simulator batch: each costs a laser scan and its state per step, so a population of
# 100,000 x 25 scenarios is scored in pieces instead of allocating gigabytes (results are the same:
# a table's fitness does not depend on its batch)
MAX_BATCH = 50_000


def evaluate_words(ctx: EvalContext, words: np.ndarray, max_batch: int = MAX_BATCH) -> ChunkResult:
    """Score tables ``words`` (P, W) of ``ctx.layer`` on every scenario of ``ctx.scenarios``."""
    from subsume.sim.episodes import run_episodes

    parts = getattr(ctx, "parts", None)
    if parts is not None:  # a subsume.genetics.worldsets.MultiContext: one batch per world, episodes weighted alike
        return _merge_parts(
            [evaluate_words(part, words, max_batch) for part in parts], [p.scenarios.size for p in parts]
        )
    words = np.asarray(words, dtype=np.int64)
    p, s = len(words), ctx.scenarios.size
    if p > 1 and p * s > max_batch:
        step = max(1, max_batch // max(s, 1))
        return _merge([evaluate_words(ctx, words[i : i + step], max_batch) for i in range(0, p, step)])
    sc = ctx.scenarios
    t0 = time.perf_counter()
    eps = run_episodes(
        ctx.stack,
        ctx.world,
        ctx.robot,
        np.tile(sc.starts, (p, 1)),
        np.tile(sc.seeds, p),
        max_steps=sc.max_steps,
        tables={ctx.layer: np.repeat(words, s, axis=0)},
        noise=sc.noise,
    )
    t1 = time.perf_counter()
    terms = episode_terms(eps, np.tile(np.arange(s), p), sc)
    per_episode = combine(ctx.weights, terms)
    fit = per_episode.reshape(p, s).mean(axis=1)
    means = {k: terms[k].reshape(p, s).mean(axis=1) for k in TERMS}
    t2 = time.perf_counter()
    return ChunkResult(fit, means, t1 - t0, t2 - t1, int(np.asarray(eps.lengths).sum()))


def _merge(results: list[ChunkResult]) -> ChunkResult:
    return ChunkResult(
        np.concatenate([r.fitness for r in results]),
        {k: np.concatenate([r.terms[k] for r in results]) for k in TERMS},
        sum(r.sim_seconds for r in results),
        sum(r.fitness_seconds for r in results),
        sum(r.robot_steps for r in results),
    )


def _merge_parts(results: list[ChunkResult], sizes: list[int]) -> ChunkResult:
    w = np.asarray(sizes, dtype=np.float64) / max(sum(sizes), 1)
    return ChunkResult(
        sum(wi * r.fitness for wi, r in zip(w, results)),
        {k: sum(wi * r.terms[k] for wi, r in zip(w, results)) for k in TERMS},
        sum(r.sim_seconds for r in results),
        sum(r.fitness_seconds for r in results),
        sum(r.robot_steps for r in results),
    )


def split(n: int, parts: int, chunk: int) -> list[slice]:
    """Slices of ``n`` items: of size ``chunk`` if given, else ``parts`` nearly equal pieces."""
    size = chunk if chunk > 0 else max(1, -(-n // max(parts, 1)))
    return [slice(i, min(i + size, n)) for i in range(0, n, size)]


class Backend(Protocol):
    name: str

    def set_context(self, ctx: EvalContext) -> None: ...
    def evaluate(self, words: np.ndarray) -> ChunkResult: ...
    def close(self) -> None: ...


class InProcess:
    """The default: one process, the whole population in big simulator batches."""

    name = "in-process"

    def __init__(self, chunk: int = 0):
        self.chunk = chunk
        self.ctx: EvalContext | None = None

    def set_context(self, ctx: EvalContext) -> None:
        self.ctx = ctx

    def evaluate(self, words: np.ndarray) -> ChunkResult:
        assert self.ctx is not None
        if len(words) == 0:
            return _empty()
        # cap a batch near 4000 robots: bigger batches gain little and cost memory (poses)
        chunk = self.chunk or max(1, 4000 // max(self.ctx.scenarios.size, 1))
        return _merge([evaluate_words(self.ctx, words[sl]) for sl in split(len(words), 1, chunk)])

    def close(self) -> None:
        pass


_WORKER_CTX: dict[str, EvalContext] = {}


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

    def set_context(self, ctx: EvalContext) -> None:
        self.token = ctx.token or str(id(ctx))
        self.blob = pickle.dumps(ctx, protocol=pickle.HIGHEST_PROTOCOL)

    def evaluate(self, words: np.ndarray) -> ChunkResult:
        if len(words) == 0:
            return _empty()
        futures = [
            self.pool.submit(_worker_eval, self.token, self.blob, words[sl])
            for sl in split(len(words), self.workers, self.chunk)
        ]
        return _merge([f.result() for f in futures])

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)


def _dask_eval(ctx: EvalContext, words: np.ndarray) -> ChunkResult:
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

        from subsume.errors import UserError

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
        from subsume.errors import UserError

        _quiet_dask_logs()
        return UserError(
            f"lost the Dask scheduler at {self.address} ({type(e).__name__}: {e}); the run stopped "
            f"after its last checkpoint: continue it with `subsume evolve --resume RUN_DIR`"
        )

    def _connected(self) -> bool:
        return self.client.status == "running"

    def set_context(self, ctx: EvalContext) -> None:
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
            return _empty()
        import concurrent.futures

        for attempt in range(EVAL_RETRIES + 1):
            try:
                slices = split(len(words), self.n_workers, self.chunk)
                futures = [self.client.submit(_dask_eval, self.ctx_future, words[sl], pure=False) for sl in slices]
                return _merge(self.client.gather(futures))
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


def _empty() -> ChunkResult:
    return ChunkResult(np.zeros(0), {k: np.zeros(0) for k in TERMS})


def make_backend(workers: int = 0, dask: str | None = None, chunk: int = 0) -> Backend:
    if dask:
        return DaskBackend(dask, chunk=chunk)
    if workers and workers > 1:
        return Processes(workers, chunk)
    return InProcess(chunk)
