"""Threads that share one tick's robots: each takes the next few robots when it is free.

Splitting a batch into one fixed share per thread runs at the pace of the slowest core. On
a shared machine (a virtual CPU whose sibling is busy with somebody else's job, a laptop
with a browser open) one core is often much slower than the other, and a fixed split then
gives about one core's throughput. Here the threads take chunks of a few robots from a
shared counter (an atomic add) until none are left, so a fast core simply takes more of
them. Which thread senses or moves a robot does not change its result: each robot's
readings, noise and move depend on its own pose, seed and tick only.

A call is handed to a helper without waking a sleeping thread: the helper finishes its part
of one call, then spins (with the CPU's pause hint, ~0.2 ms) until the caller's kernel,
already running without the GIL, announces the next one; the caller likewise spins briefly
for the helpers' last chunks. So neither thread waits on the other for the GIL or for the
kernel to wake it up (that cost ≈ 20 µs a call, twice a tick). The spins are short because
a spinning thread holds a core: when the machine has more runnable threads than cores, a
helper that has spun in vain sleeps on its lock until the next call, and a caller that has
waited in vain polls every ~50 µs, sleeping in between.
"""

from __future__ import annotations

import platform
import threading
import time
from collections.abc import Callable

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["Crew", "claim", "share", "enter", "leave", "new_ctrl"]

# the words of a crew's control array: robots claimed, calls announced, helpers' parts done,
# how long a helper spins for the next call
_CLAIMS, _CALLS, _DONE, _SPIN = 0, 1, 2, 3
_SPINS = 8_000  # pause hints a thread waits before it sleeps (~0.2 ms: ~25 ns a hint on AMD Zen 3)
_POLL = 50e-6  # s: a caller's sleep between looks at helpers that are late


def new_ctrl() -> np.ndarray:
    """A control array for a kernel run alone (or a crew's, reset)."""
    return np.zeros(4, np.int64)


def _item(context, builder, sig, args):
    arr = context.make_array(sig.args[0])(context, builder, args[0])
    idx = context.cast(builder, args[1], sig.args[1], types.intp)
    return cgutils.get_item_pointer(context, builder, sig.args[0], arr, [idx])


def _int64_array(a) -> bool:
    return isinstance(a, types.Array) and a.dtype == types.int64


@intrinsic
def fetch_add(typingctx, arr, index, n):
    """``arr[index] += n`` as one atomic operation, in compiled code; returns the old value."""
    if not (_int64_array(arr) and isinstance(index, types.Integer) and isinstance(n, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        step = context.cast(builder, args[2], sig.args[2], types.int64)
        return builder.atomic_rmw("add", _item(context, builder, sig, args), step, "seq_cst")

    return types.int64(arr, index, n), codegen


@intrinsic
def load_acquire(typingctx, arr, index):
    """``arr[index]`` read as an atomic load: a loop that waits on it sees other threads' writes."""
    if not (_int64_array(arr) and isinstance(index, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        return builder.load_atomic(_item(context, builder, sig, args), "acquire", 8)

    return types.int64(arr, index), codegen


_X86 = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686")


@intrinsic
def cpu_relax(typingctx):
    """The CPU's spin-wait hint (x86 ``pause``; nothing elsewhere): a spinning thread leaves the
    core's other hardware thread its share."""

    def codegen(context, builder, sig, args):
        if _X86:
            fn = cgutils.get_or_insert_function(
                builder.module, ir.FunctionType(ir.VoidType(), []), "llvm.x86.sse2.pause"
            )
            builder.call(fn, [])
        return context.get_dummy_value()

    return types.none(), codegen


@njit(inline="always", cache=True)
def claim(ctrl: np.ndarray, n: int) -> int:
    """The first of the next ``n`` robots: ``ctrl``'s claim counter goes up by n, atomically."""
    return fetch_add(ctrl, _CLAIMS, n)  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context


@njit(inline="always", cache=True)
def enter(ctrl: np.ndarray, lead: bool) -> None:
    """The start of a claiming kernel: the caller's (``lead``) announces the call to the helpers."""
    if lead:
        fetch_add(ctrl, _CALLS, 1)  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context


@njit(inline="always", cache=True)
def leave(ctrl: np.ndarray, lead: bool) -> None:
    """The end of a claiming kernel: a helper counts its part done, then waits for the next call."""
    if not lead:
        calls: int = load_acquire(ctrl, _CALLS)  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context
        fetch_add(ctrl, _DONE, 1)
        for _ in range(ctrl[_SPIN]):
            if load_acquire(ctrl, _CALLS) != calls:
                break
            cpu_relax()


@njit(cache=True, nogil=True)
def _done(ctrl: np.ndarray, target: int, spins: int) -> bool:
    """Whether the helpers' parts done reach ``target``, waiting up to ``spins`` pause hints."""
    for _ in range(spins):
        if load_acquire(ctrl, _DONE) >= target:  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context
            return True
        cpu_relax()
    return load_acquire(ctrl, _DONE) >= target  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context


@njit(cache=True, nogil=True)
def _count(ctrl: np.ndarray, word: int) -> None:
    fetch_add(ctrl, word, 1)  # type: ignore[call-arg]  # an intrinsic: numba passes the typing context


class Crew:
    """``n`` threads for a kernel that claims its robots in chunks: the caller and ``n - 1`` helpers.

    ``run(kernel, args)`` calls ``kernel(*args(i))`` on thread i = 0 .. n-1 at once (the
    caller is thread 0) and returns when all are done. A kernel takes ``ctrl`` (this crew's
    control array) and ``lead`` (i == 0) and calls ``enter(ctrl, lead)`` first and
    ``leave(ctrl, lead)`` last; it releases the GIL. Each thread gets its own work arrays
    through ``args(i)``.
    """

    def __init__(self, n: int):
        self.n = max(int(n), 1)
        self.ctrl = new_ctrl()
        self._spins = _SPINS
        self.ctrl[_SPIN] = self._spins
        self._expect = 0
        self._job: tuple[Callable[..., object], Callable[[int], tuple]] | None = None
        self._errors: list[BaseException] = []
        self._go = [threading.Lock() for _ in range(self.n - 1)]
        for lock in self._go:
            lock.acquire()
        self._threads = [
            threading.Thread(target=self._helper, args=(i,), daemon=True, name=f"subsume-crew-{i + 1}")
            for i in range(self.n - 1)
        ]
        for t in self._threads:
            t.start()

    def _helper(self, i: int) -> None:
        # one token of _go[i] per call: taken at once after a spin that saw the call, or
        # slept on after a spin in vain
        while True:
            self._go[i].acquire()
            job = self._job
            if job is None:
                return
            kernel, args = job
            try:
                kernel(*args(i + 1))
            except BaseException as e:  # handed to the caller of run()
                self._errors.append(e)
                _count(self.ctrl, _DONE)

    def run(self, kernel: Callable[..., object], args: Callable[[int], tuple]) -> None:
        self.ctrl[_CLAIMS] = 0
        self._job = (kernel, args)
        for go in self._go:
            go.release()
        self._expect += self.n - 1
        try:
            kernel(*args(0))
        finally:
            if _done(self.ctrl, self._expect, self._spins):
                self._spins = min(2 * self._spins + 16, _SPINS)
            else:
                # late helpers: on a machine with more runnable threads than cores, spinning
                # takes a core from the thread it waits for; spin less from now on
                self._spins //= 4
                while not _done(self.ctrl, self._expect, 0):
                    time.sleep(_POLL)
            self.ctrl[_SPIN] = self._spins
            errors, self._errors = self._errors, []
        if errors:
            raise errors[0]

    def close(self) -> None:
        self._job = None
        for go in self._go:
            go.release()
        _count(self.ctrl, _CALLS)  # ends the helpers' spins at once
        for t in self._threads:
            t.join()
        self._threads, self._go, self.n = [], [], 1  # a later call runs on its caller alone

    def __enter__(self) -> Crew:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def share(
    crew: Crew | None,
    kernel: Callable[..., object],
    n: int,
    chunk: int,
    args: Callable[[np.ndarray, int], tuple],
    own: Callable[[int], tuple],
) -> None:
    """Run a claiming kernel over ``n`` robots: ``kernel(*args(ctrl, chunk), *own(i), i == 0)`` on thread i.

    Without a crew (or with one thread, or no more than a chunk of robots) the caller runs it
    alone and claims everything at once; ``own(i)`` gives thread i's work arrays. So does a
    kernel's first call in a process, which compiles it or loads it from numba's cache: a
    crew waiting on a compiling thread cost as much CPU again as the compile.
    """
    if crew is None or crew.n == 1 or n <= chunk or not getattr(kernel, "signatures", True):
        kernel(*args(new_ctrl(), max(n, 1)), *own(0), True)
        return
    common = args(crew.ctrl, chunk)
    crew.run(kernel, lambda i: common + own(i) + (i == 0,))
