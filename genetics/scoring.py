"""Scoring tables: a context (what is scored, on which scenarios) and a chunk of tables scored in it.

The unit of work is a chunk of tables: every table of the chunk × every scenario of the
context run as one simulator batch (robot b = table b // S, scenario b % S). The simulator
seeds each episode from its own seed, so a table's fitness does not depend on which chunk,
process or Dask worker ran it: the backends of :mod:`subsume.genetics.parallel` agree bit for bit.
A context over many worlds (:class:`MultiContext`) scores each world's part alone and weighs
every episode alike.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from subsume.genetics.fitness import TERMS, ScenarioSet, combine, episode_terms
from subsume.genetics.model import Weights
from subsume.sim.control import StackController
from subsume.sim.episodes import run_episodes
from subsume.sim.robot import Robot
from subsume.sim.world import World
from subsume.stack import Stack

__all__ = [
    "MAX_BATCH",
    "ChunkResult",
    "Context",
    "EvalContext",
    "MultiContext",
    "Timing",
    "empty_result",
    "evaluate_words",
    "merge",
    "split",
]

# robots in one simulator batch: each costs a laser scan and its state per step, so a population of
# 100,000 x 25 scenarios is scored in pieces instead of allocating gigabytes (results are the same:
# a table's fitness does not depend on its batch)
MAX_BATCH = 50_000


@dataclass
class EvalContext:
    """What a worker needs to score tables in one world: the stack to evolve, robot, scenarios, weights."""

    stack: Stack
    layer: str
    world: World
    robot: Robot
    scenarios: ScenarioSet
    weights: Weights
    token: str = ""  # identifies the context, so workers unpickle it once

    @property
    def size(self) -> int:
        """Episodes per table."""
        return self.scenarios.size


@dataclass
class MultiContext:
    """One scoring context over several worlds: ``parts`` are single-world contexts; the
    fitness of a table is the mean over every scenario of every part (each episode counts once)."""

    parts: list[EvalContext]
    token: str = ""
    names: list[str] = field(default_factory=list)

    @property
    def size(self) -> int:
        """Episodes per table, over every world."""
        return sum(p.size for p in self.parts)


Context = EvalContext | MultiContext


@dataclass
class ChunkResult:
    """A chunk's scores: fitness and the mean of each raw term per table, and what it cost."""

    fitness: np.ndarray  # (P,)
    terms: dict[str, np.ndarray]  # (P,) mean of each raw term over the scenarios
    sim_seconds: float = 0.0
    fitness_seconds: float = 0.0
    robot_steps: int = 0


@dataclass
class Timing:
    """Where a run's time went (summed over chunks)."""

    sim_seconds: float = 0.0
    fitness_seconds: float = 0.0
    robot_steps: int = 0
    episodes: int = 0

    def add(self, r: ChunkResult, episodes: int) -> None:
        self.sim_seconds += r.sim_seconds
        self.fitness_seconds += r.fitness_seconds
        self.robot_steps += r.robot_steps
        self.episodes += episodes


def evaluate_words(ctx: Context, words: np.ndarray, max_batch: int = MAX_BATCH) -> ChunkResult:
    """Score tables ``words`` (P, W) of the context's layer on every scenario of the context."""
    if isinstance(ctx, MultiContext):  # one batch per world, episodes weighted alike
        return _merge_parts([evaluate_words(part, words, max_batch) for part in ctx.parts], [p.size for p in ctx.parts])
    words = np.asarray(words, dtype=np.int64)
    p, s = len(words), ctx.size
    if p > 1 and p * s > max_batch:
        step = max(1, max_batch // max(s, 1))
        return merge([evaluate_words(ctx, words[i : i + step], max_batch) for i in range(0, p, step)])
    sc = ctx.scenarios
    t0 = time.perf_counter()
    eps = run_episodes(
        StackController(ctx.stack, {ctx.layer: np.repeat(words, s, axis=0)}),
        ctx.world,
        ctx.robot,
        np.tile(sc.starts, (p, 1)),
        np.tile(sc.seeds, p),
        max_steps=sc.max_steps,
        noise=sc.noise,
    )
    t1 = time.perf_counter()
    terms = episode_terms(eps, np.tile(np.arange(s), p), sc)
    per_episode = combine(ctx.weights, terms)
    fit = per_episode.reshape(p, s).mean(axis=1)
    means = {k: terms[k].reshape(p, s).mean(axis=1) for k in TERMS}
    t2 = time.perf_counter()
    return ChunkResult(
        fitness=fit,
        terms=means,
        sim_seconds=t1 - t0,
        fitness_seconds=t2 - t1,
        robot_steps=int(np.asarray(eps.lengths).sum()),
    )


def merge(results: list[ChunkResult]) -> ChunkResult:
    """Chunks of one population, in order, as one result."""
    return ChunkResult(
        fitness=np.concatenate([r.fitness for r in results]),
        terms={k: np.concatenate([r.terms[k] for r in results]) for k in TERMS},
        sim_seconds=sum(r.sim_seconds for r in results),
        fitness_seconds=sum(r.fitness_seconds for r in results),
        robot_steps=sum(r.robot_steps for r in results),
    )


def _weighted(w: np.ndarray, parts: list[np.ndarray]) -> np.ndarray:
    # added in order, from 0 (as sum() would): the same bits for one world as for its own batch
    out = np.zeros_like(parts[0], dtype=np.float64)
    for wi, x in zip(w, parts):
        out = out + wi * x
    return out


def _merge_parts(results: list[ChunkResult], sizes: list[int]) -> ChunkResult:
    w = np.asarray(sizes, dtype=np.float64) / max(sum(sizes), 1)
    return ChunkResult(
        fitness=_weighted(w, [r.fitness for r in results]),
        terms={k: _weighted(w, [r.terms[k] for r in results]) for k in TERMS},
        sim_seconds=sum(r.sim_seconds for r in results),
        fitness_seconds=sum(r.fitness_seconds for r in results),
        robot_steps=sum(r.robot_steps for r in results),
    )


def empty_result() -> ChunkResult:
    """The result of scoring no tables."""
    return ChunkResult(fitness=np.zeros(0), terms={k: np.zeros(0) for k in TERMS})


def split(n: int, parts: int, chunk: int) -> list[slice]:
    """Slices of ``n`` items: of size ``chunk`` if given, else ``parts`` nearly equal pieces."""
    size = chunk if chunk > 0 else max(1, -(-n // max(parts, 1)))
    return [slice(i, min(i + size, n)) for i in range(0, n, size)]
