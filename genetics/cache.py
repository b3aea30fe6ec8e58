"""The fitness cache: a table seen before under the current scenarios is never simulated twice.

Within one scoring context (a stage's scenarios, or one resampling of a training set) an
individual's fitness is a pure function of its chromosome, so the cache maps the packed
chromosome to its fitness and mean fitness terms. A new context empties it.
"""

from __future__ import annotations

from collections.abc import Hashable

import numpy as np

from subsume.genetics.encoding import Encoding
from subsume.genetics.fitness import TERMS
from subsume.genetics.parallel import Backend
from subsume.genetics.scoring import Context, Timing

__all__ = ["FitnessCache", "chromosome_key"]


def chromosome_key(c: np.ndarray) -> bytes:
    """A chromosome as bytes (its bits packed): the cache's key."""
    return np.packbits(c).tobytes()


class FitnessCache:
    """``evaluate(population) -> fitness`` for the GA, through a backend, with memory."""

    def __init__(self, encoding: Encoding, backend: Backend, timing: Timing | None = None):
        self.encoding = encoding
        self.backend = backend
        self.timing = timing if timing is not None else Timing()
        self.context: Context | None = None
        self.key: Hashable = None  # what the current context is (the schedule's key)
        self._memo: dict[bytes, tuple[float, dict[str, float]]] = {}
        self.new = 0  # tables simulated since the last reset_counter()

    def use(self, key: Hashable, ctx: Context) -> None:
        """Score under ``ctx`` from now on; the memory is kept only if ``key`` is unchanged."""
        if key == self.key and self.context is not None:
            return
        self.backend.set_context(ctx)
        self.context, self.key = ctx, key
        self._memo = {}

    def reset_counter(self) -> int:
        """Tables simulated since the last call."""
        n, self.new = self.new, 0
        return n

    def evaluate(self, population: np.ndarray) -> np.ndarray:
        """The fitness of every chromosome of ``population``, each new one simulated once."""
        if self.context is None:
            raise RuntimeError("FitnessCache.evaluate before use()")
        keys = [chromosome_key(c) for c in population]
        todo: dict[bytes, int] = {}
        for i, k in enumerate(keys):
            if k not in self._memo and k not in todo:
                todo[k] = i
        if todo:
            idx = np.fromiter(todo.values(), dtype=np.int64)
            res = self.backend.evaluate(self.encoding.decode(population[idx]))
            self.timing.add(res, len(idx) * self.context.size)
            for j, k in enumerate(todo):
                self._memo[k] = (float(res.fitness[j]), {t: float(res.terms[t][j]) for t in TERMS})
        self.new += len(todo)
        return np.array([self._memo[k][0] for k in keys], dtype=np.float64)

    def terms_of(self, chromosome: np.ndarray) -> dict[str, float]:
        """The mean fitness terms of one chromosome (scored now if it was not yet)."""
        k = chromosome_key(chromosome)
        if k not in self._memo:
            self.evaluate(chromosome[None, :])
        return self._memo[k][1]

    def __len__(self) -> int:
        return len(self._memo)
