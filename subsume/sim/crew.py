"""Threads that share one tick's robots: each takes the next few robots when it is free.

Splitting a batch into one fixed share per thread runs at the pace of the slowest core. On
a shared machine (a virtual CPU whose sibling is busy with somebody else's job, a laptop
with a browser open) one core is often much slower than the other, and a fixed split then
gives about one core's throughput. Here the threads take chunks of a few robots from a
shared counter (an atomic add) until none are left, so a fast core simply takes more of
them. Which thread senses or moves a robot does not change its result: each robot's
readings, noise and move depend on its own pose, seed and tick only.
"""

from __future__ import annotations

import threading
from typing import Callable

import numpy as np
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["Crew", "claim", "share"]


@intrinsic
def claim(typingctx, counter, n):  # type: ignore[no-untyped-def]
    """``counter[0] += n`` as one atomic operation, in compiled code; returns the old value."""
    if not (isinstance(counter, types.Array) and counter.dtype == types.int64 and isinstance(n, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        arr = context.make_array(sig.args[0])(context, builder, args[0])
        ptr = cgutils.get_item_pointer(context, builder, sig.args[0], arr, [context.get_constant(types.intp, 0)])
        step = context.cast(builder, args[1], sig.args[1], types.int64)
        return builder.atomic_rmw("add", ptr, step, "seq_cst")

    return types.int64(counter, n), codegen


class Crew:
    """``n`` threads for a kernel that claims its robots in chunks: the caller and ``n - 1`` helpers.

    ``run(kernel, args)`` calls ``kernel(*args(i))`` on thread i = 0 .. n-1 at once (the
    caller is thread 0) and returns when all are done. The kernels release the GIL; each
    thread gets its own work arrays through ``args(i)``, and all of them share one counter
    (reset here) to claim robots from. The helpers wait on a lock of their own each (a
    thread pool's queue and futures cost twice as much a call: ~35 us, at every tick).
    """

    def __init__(self, n: int):
        self.n = max(int(n), 1)
        self.counter = np.zeros(1, np.int64)
        self._job: tuple[Callable[..., object], Callable[[int], tuple]] | None = None
        self._error: BaseException | None = None
        self._go = [threading.Lock() for _ in range(self.n - 1)]
        self._done = [threading.Lock() for _ in range(self.n - 1)]
        for lock in self._go + self._done:
            lock.acquire()
        self._threads = [threading.Thread(target=self._helper, args=(i,), daemon=True, name=f"subsume-crew-{i + 1}")
                         for i in range(self.n - 1)]
        for t in self._threads:
            t.start()

    def _helper(self, i: int) -> None:
        while True:
            self._go[i].acquire()
            if self._job is None:
                return
            kernel, args = self._job
            try:
                kernel(*args(i + 1))
            except BaseException as e:  # handed to the caller of run()
                self._error = e
            finally:
                self._done[i].release()

    def run(self, kernel: Callable[..., object], args: Callable[[int], tuple]) -> None:
        self.counter[0] = 0
        self._job = (kernel, args)
        for go in self._go:
            go.release()
        try:
            kernel(*args(0))
        finally:
            for done in self._done:
                done.acquire()
            self._job = None
        if self._error is not None:
            error, self._error = self._error, None
            raise error

    def close(self) -> None:
        self._job = None
        for go in self._go:
            go.release()
        for t in self._threads:
            t.join()
        self._threads, self._go, self._done = [], [], []

    def __enter__(self) -> "Crew":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def share(crew: Crew | None, kernel: Callable[..., object], n: int, chunk: int,
          args: Callable[[np.ndarray, int], tuple], own: Callable[[int], tuple]) -> None:
    """Run a claiming kernel over ``n`` robots: ``kernel(*args(counter, chunk), *own(i))`` on thread i.

    Without a crew (or with one thread, or no more than a chunk of robots) the caller runs it
    alone and claims everything at once; ``own(i)`` gives thread i's work arrays.
    """
    if crew is None or crew.n == 1 or n <= chunk:
        kernel(*args(np.zeros(1, np.int64), max(n, 1)), *own(0))
        return
    common = args(crew.counter, chunk)
    crew.run(kernel, lambda i: common + own(i))
