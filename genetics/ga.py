"""The genetic algorithm: Vasconcelos (the lab's), roulette and tournament selection.

Vasconcelos, after Kuri-Morales, as the lab runs it (its public code, StochasticRobotBehaviorsHMM_IO): the N
parents are ranked best first; rank i is paired with rank N−i+1 (best with worst,
second with second-worst, ...); each pair is crossed with probability Pc, every child
is mutated; then parents and offspring, 2N in all, are sorted by fitness and the best
N survive (full elitism). Roulette and tournament are generational: N parents drawn
by selection, paired in draw order, crossed and mutated; the ``elitism`` best parents
take the places of the worst offspring.

The engine knows nothing of robots: it asks an ``evaluate(chromosomes) -> fitness``
callable for the fitness of new individuals. Every random draw comes from one
``numpy.random.Generator`` whose state is part of :class:`GAState`, so a run resumed
from a checkpoint continues bit for bit as if it had never stopped.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

SELECTIONS = ("vasconcelos", "roulette", "tournament")
CROSSOVERS = ("one_point", "two_point", "uniform", "segment")
MUTATIONS = ("bit", "individual")

Evaluate = Callable[[np.ndarray], np.ndarray]
Canonical = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class GAParams:
    """The GA's settings; the defaults are the paper's (N = 100, Pc = 0.8, Pm = 0.01, 20 generations)."""

    population: int = 100
    generations: int = 20
    crossover: float = 0.8  # Pc, per pair
    mutation: float = 0.01  # Pm: per bit ("bit") or per child ("individual": one bit flips)
    mutation_mode: str = "bit"
    crossover_kind: str = "one_point"
    selection: str = "vasconcelos"
    tournament: int = 3  # tournament size
    elitism: int = 1  # roulette/tournament: parents kept over the worst offspring
    epsilon: float | None = None  # stop when the best gains less than this ...
    patience: int = 5  # ... over this many generations

    def __post_init__(self) -> None:
        if self.selection not in SELECTIONS:
            raise ValueError(f"selection must be one of {', '.join(SELECTIONS)}")
        if self.crossover_kind not in CROSSOVERS:
            raise ValueError(f"crossover kind must be one of {', '.join(CROSSOVERS)}")
        if self.mutation_mode not in MUTATIONS:
            raise ValueError(f"mutation mode must be one of {', '.join(MUTATIONS)}")
        if self.population < 2:
            raise ValueError("population must be at least 2")
        if not 0.0 <= self.crossover <= 1.0 or not 0.0 <= self.mutation <= 1.0:
            raise ValueError("crossover and mutation are probabilities in [0, 1]")
        if self.tournament < 1 or not 0 <= self.elitism <= self.population:
            raise ValueError("tournament size must be >= 1 and elitism within the population")
        if self.patience < 1:
            raise ValueError("patience must be at least 1 generation")


@dataclass
class GAState:
    """Everything needed to continue a run: population (best first), its fitness, the RNG."""

    generation: int
    population: np.ndarray  # (N, L) uint8, sorted best first
    fitness: np.ndarray  # (N,) float64
    rng_state: dict
    best_history: list[float] = field(default_factory=list)
    evaluations: int = 0

    @property
    def best(self) -> np.ndarray:
        return self.population[0]


def rank(population: np.ndarray, fitness: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sort best first; ties keep their order (stable), so a run never depends on sort internals."""
    order = np.argsort(-np.asarray(fitness, dtype=np.float64), kind="stable")
    return population[order], fitness[order]


def vasconcelos_pairs(n: int) -> np.ndarray:
    """Pairs (i, n−1−i) of 0-based ranks: best with worst, and so on inward. With odd n the
    middle individual is paired with itself (its children are mutated copies)."""
    half = (n + 1) // 2
    i = np.arange(half)
    return np.stack([i, n - 1 - i], axis=1)


def diversity(population: np.ndarray) -> float:
    """Mean pairwise Hamming distance as a fraction of the length (0 = all alike, 0.5 = random)."""
    n, length = population.shape
    if n < 2 or length == 0:
        return 0.0
    ones = population.sum(axis=0, dtype=np.int64)
    # pairs differing at bit j: ones_j * (n - ones_j), over all n(n-1)/2 pairs
    return float((ones * (n - ones)).sum() / (n * (n - 1) / 2) / length)


class GA:
    """One GA run's operators; :meth:`start` and :meth:`step` move a :class:`GAState` on."""

    def __init__(self, params: GAParams, length: int, canonical: Canonical | None = None, segment: int = 1):
        self.params = params
        self.length = length
        self.canonical = canonical or (lambda c: c)
        self.segment = max(1, segment)  # bits per memory word: "segment" crossover cuts only between words

    # the run ------------------------------------------------------------------------
    def start(self, rng: np.random.Generator, initial: np.ndarray, evaluate: Evaluate) -> GAState:
        """Generation 0 from ``initial`` chromosomes (N, L), evaluated and ranked."""
        pop = self.canonical(np.asarray(initial, dtype=np.uint8))
        if pop.shape != (self.params.population, self.length):
            raise ValueError(f"initial population {pop.shape}, expected ({self.params.population}, {self.length})")
        fit = np.asarray(evaluate(pop), dtype=np.float64)
        pop, fit = rank(pop, fit)
        return GAState(0, pop, fit, dict(rng.bit_generator.state), [float(fit[0])], len(pop))

    def restart(self, state: GAState, evaluate: Evaluate) -> GAState:
        """The same population scored by a new fitness (the next curriculum stage)."""
        fit = np.asarray(evaluate(state.population), dtype=np.float64)
        pop, fit = rank(state.population, fit)
        return GAState(0, pop, fit, state.rng_state, [float(fit[0])], state.evaluations + len(pop))

    def step(self, state: GAState, evaluate: Evaluate) -> GAState:
        """One generation: offspring from ``state``, evaluated, survivors ranked."""
        rng = np.random.Generator(np.random.PCG64())
        rng.bit_generator.state = state.rng_state
        p = self.params
        if p.selection == "vasconcelos":
            parents = state.population[vasconcelos_pairs(p.population)]  # (pairs, 2, L)
            children = self._offspring(rng, parents)[: p.population]
            child_fit = np.asarray(evaluate(children), dtype=np.float64)
            pop = np.concatenate([state.population, children])
            fit = np.concatenate([state.fitness, child_fit])
            pop, fit = rank(pop, fit)
            pop, fit = pop[: p.population], fit[: p.population]
        else:
            idx = self._select(rng, state.fitness, p.population + (p.population % 2))
            parents = state.population[idx].reshape(-1, 2, self.length)
            children = self._offspring(rng, parents)[: p.population]
            child_fit = np.asarray(evaluate(children), dtype=np.float64)
            children, child_fit = rank(children, child_fit)
            e = p.elitism
            if e:
                # the best parents replace the worst offspring; ties favour the parents (placed first)
                pop = np.concatenate([state.population[:e], children[: p.population - e]])
                fit = np.concatenate([state.fitness[:e], child_fit[: p.population - e]])
            else:
                pop, fit = children, child_fit
            pop, fit = rank(pop, fit)
        return GAState(
            state.generation + 1,
            pop,
            fit,
            rng.bit_generator.state,
            state.best_history + [float(fit[0])],
            state.evaluations + len(children),
        )

    def rescore(self, state: GAState, evaluate: Evaluate) -> GAState:
        """The same population, generation and RNG, scored by a resampled fitness (a new training set).

        The best-so-far history is kept: the stop rule then compares scores across samples,
        which is what a user asks of "no gain over G generations" on a moving target.
        """
        fit = np.asarray(evaluate(state.population), dtype=np.float64)
        pop, fit = rank(state.population, fit)
        return GAState(
            state.generation,
            pop,
            fit,
            state.rng_state,
            state.best_history[:-1] + [float(fit[0])],
            state.evaluations + len(pop),
        )

    def should_stop(
        self,
        state: GAState,
        generations: int | None = None,
        epsilon: float | None | object = ...,
        patience: int | None = None,
    ) -> bool:
        """After ``generations``, or when the best gained < ``epsilon`` over ``patience`` generations.

        The one stop rule of a run: the driver passes each curriculum stage's own budget and
        settings; left out, they are this GA's parameters.
        """
        p = self.params
        eps = p.epsilon if epsilon is ... else epsilon
        assert eps is None or isinstance(eps, (int, float)), "epsilon is a number or None"
        pat = p.patience if patience is None else patience
        if state.generation >= (p.generations if generations is None else generations):
            return True
        if eps is not None and len(state.best_history) > pat:
            gain = state.best_history[-1] - state.best_history[-1 - pat]
            return gain < eps
        return False

    # operators ------------------------------------------------------------------------
    def _select(self, rng: np.random.Generator, fitness: np.ndarray, n: int) -> np.ndarray:
        p = self.params
        if p.selection == "roulette":
            f = np.asarray(fitness, dtype=np.float64)
            w = f - min(0.0, float(f.min()))  # negative fitness would break proportions
            total = w.sum()
            prob = w / total if total > 0 else np.full(len(f), 1.0 / len(f))
            return rng.choice(len(f), size=n, p=prob)
        # tournament: the best-ranked of k uniform draws (population is sorted, so the minimum index)
        draws = rng.integers(0, len(fitness), size=(n, p.tournament))
        return draws.min(axis=1)

    def _offspring(self, rng: np.random.Generator, parents: np.ndarray) -> np.ndarray:
        """Children (2·pairs, L) from parent pairs (pairs, 2, L): crossover with Pc, then mutation."""
        p = self.params
        pairs, _, length = parents.shape
        a = parents[:, 0].copy()
        b = parents[:, 1].copy()
        cross = np.asarray(rng.random(pairs)) < p.crossover
        mask: np.ndarray
        if p.crossover_kind == "one_point":
            cut = np.asarray(rng.integers(1, length, size=pairs))
            mask = np.arange(length)[None, :] >= cut[:, None]
        elif p.crossover_kind == "segment":
            words = max(length // self.segment, 1)
            cut = np.asarray(rng.integers(1, max(words, 2), size=pairs)) * self.segment
            mask = np.arange(length)[None, :] >= cut[:, None]
        elif p.crossover_kind == "two_point":
            cuts = np.sort(np.asarray(rng.integers(0, length + 1, size=(pairs, 2))), axis=1)
            pos = np.arange(length)[None, :]
            mask = (pos >= cuts[:, :1]) & (pos < cuts[:, 1:])
        else:
            mask = np.asarray(rng.random((pairs, length))) < 0.5
        mask &= cross[:, None]
        a[mask], b[mask] = parents[:, 1][mask], parents[:, 0][mask]
        children = np.empty((2 * pairs, length), dtype=np.uint8)
        children[0::2], children[1::2] = a, b
        flips: np.ndarray
        if p.mutation_mode == "bit":
            flips = np.asarray(rng.random(children.shape)) < p.mutation
        else:
            flips = np.zeros(children.shape, dtype=bool)
            hit = np.nonzero(np.asarray(rng.random(len(children))) < p.mutation)[0]
            flips[hit, rng.integers(0, length, size=len(hit))] = True
        children ^= flips.astype(np.uint8)
        return self.canonical(children)
