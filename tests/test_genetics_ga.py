"""The GA engine: Vasconcelos pairing and survival, roulette/tournament, stopping, determinism."""

from __future__ import annotations

import json

import numpy as np
import pytest

from subsume.genetics.ga import GA, GAParams, GAState, diversity, rank, vasconcelos_pairs


def onemax(pop: np.ndarray) -> np.ndarray:
    return pop.sum(axis=1).astype(float)


def run(params: GAParams, seed: int, length: int = 64, gens: int = 6) -> list[GAState]:
    rng = np.random.default_rng(seed)
    ga = GA(params, length)
    init = rng.integers(0, 2, size=(params.population, length)).astype(np.uint8)
    s = ga.start(rng, init, onemax)
    out = [s]
    for _ in range(gens):
        s = ga.step(s, onemax)
        out.append(s)
    return out


def test_pairs_rank_i_with_rank_n_minus_i_plus_1():
    assert vasconcelos_pairs(6).tolist() == [[0, 5], [1, 4], [2, 3]]
    assert vasconcelos_pairs(5).tolist() == [[0, 4], [1, 3], [2, 2]]


def test_vasconcelos_offspring_come_from_paired_ranks():
    n, length = 10, 40
    rng = np.random.default_rng(3)
    pop = rng.integers(0, 2, size=(n, length)).astype(np.uint8)
    seen = {}

    def capture(children):
        seen["children"] = children.copy()
        return onemax(children)

    # no crossover, no mutation: the children are the pairs' parents, pair by pair
    ga = GA(GAParams(population=n, crossover=0.0, mutation=0.0), length)
    s = ga.start(rng, pop, onemax)
    ga.step(s, capture)
    ranked = s.population
    expect = np.concatenate([ranked[[i, n - 1 - i]] for i in range(n // 2)])
    assert np.array_equal(seen["children"], expect)

    # crossover always: each child pair is a one-point cross of ranks i and N-1-i
    ga = GA(GAParams(population=n, crossover=1.0, mutation=0.0), length)
    ga.step(s, capture)
    kids = seen["children"]
    for i in range(n // 2):
        a, b = ranked[i], ranked[n - 1 - i]
        c, d = kids[2 * i], kids[2 * i + 1]
        ok = any(
            np.array_equal(c, np.r_[a[:k], b[k:]]) and np.array_equal(d, np.r_[b[:k], a[k:]]) for k in range(1, length)
        )
        assert ok, f"pair {i} is not a one-point cross of ranks {i} and {n - 1 - i}"


def test_vasconcelos_keeps_the_best_n_of_parents_and_offspring():
    n, length = 20, 50
    rng = np.random.default_rng(5)
    ga = GA(GAParams(population=n, crossover=0.8, mutation=0.05), length)
    s = ga.start(rng, rng.integers(0, 2, size=(n, length)).astype(np.uint8), onemax)
    seen = {}

    def capture(children):
        seen["c"] = children.copy()
        return onemax(children)

    s2 = ga.step(s, capture)
    union = np.concatenate([onemax(s.population), onemax(seen["c"])])
    assert np.array_equal(np.sort(s2.fitness)[::-1], np.sort(union)[::-1][:n])
    assert np.all(np.diff(s2.fitness) <= 0)  # ranked best first
    assert s2.fitness[0] >= s.fitness[0]  # full elitism: the best never gets worse


@pytest.mark.parametrize("selection", ["vasconcelos", "roulette", "tournament"])
def test_same_seed_same_run_bit_for_bit(selection):
    p = GAParams(population=16, selection=selection, crossover_kind="two_point", mutation=0.02)
    a, b = run(p, 11), run(p, 11)
    for x, y in zip(a, b):
        assert np.array_equal(x.population, y.population) and np.array_equal(x.fitness, y.fitness)
        assert x.rng_state == y.rng_state
    c = run(p, 12)
    assert not np.array_equal(a[-1].population, c[-1].population)


@pytest.mark.parametrize("selection", ["vasconcelos", "roulette", "tournament"])
def test_state_through_json_continues_identically(selection):
    p = GAParams(population=12, selection=selection, mutation=0.03)
    straight = run(p, 7, gens=6)
    mid = run(p, 7, gens=3)[-1]
    # what a checkpoint does to the state: JSON for the RNG, copies for arrays
    mid = GAState(
        mid.generation,
        mid.population.copy(),
        mid.fitness.copy(),
        json.loads(json.dumps(mid.rng_state)),
        list(mid.best_history),
        mid.evaluations,
    )
    ga = GA(p, 64)
    for _ in range(3):
        mid = ga.step(mid, onemax)
    assert np.array_equal(mid.population, straight[-1].population)
    assert mid.best_history == straight[-1].best_history


@pytest.mark.parametrize("selection", ["vasconcelos", "roulette", "tournament"])
def test_each_selection_improves_onemax(selection):
    p = GAParams(population=30, selection=selection, mutation=0.01, elitism=2)
    states = run(p, 1, length=80, gens=25)
    assert states[-1].fitness.mean() > states[0].fitness.mean() + 5
    if selection != "vasconcelos":
        # elitism: the best parent survives
        assert all(b.fitness[0] >= a.fitness[0] for a, b in zip(states, states[1:]))


def test_roulette_and_tournament_favour_the_fit():
    ga = GA(GAParams(population=10, selection="roulette"), 8)
    fit = np.array([9.0, 1, 1, 1, 1, 1, 1, 1, 1, 1])
    picks = ga._select(np.random.default_rng(0), fit, 10000)
    assert abs(np.mean(picks == 0) - 0.5) < 0.03
    ga = GA(GAParams(population=10, selection="tournament", tournament=2), 8)
    picks = ga._select(np.random.default_rng(0), fit, 10000)
    # rank 0 wins whenever drawn: 1 - 0.9^2
    assert abs(np.mean(picks == 0) - 0.19) < 0.02


def test_mutation_rate_per_bit():
    ga = GA(GAParams(population=200, crossover=0.0, mutation=0.05), 500)
    parents = np.zeros((100, 2, 500), np.uint8)
    kids = ga._offspring(np.random.default_rng(2), parents)
    assert abs(kids.mean() - 0.05) < 0.003
    ga = GA(GAParams(population=200, crossover=0.0, mutation=0.5, mutation_mode="individual"), 500)
    kids = ga._offspring(np.random.default_rng(2), parents)
    flipped = kids.sum(axis=1)
    assert set(np.unique(flipped)) <= {0, 1} and abs(flipped.mean() - 0.5) < 0.08


def test_stop_on_generations_or_small_gain():
    ga = GA(GAParams(population=4, generations=5, epsilon=0.1, patience=2), 8)
    s = GAState(3, np.zeros((4, 8), np.uint8), np.zeros(4), {}, [1.0, 1.5, 1.55, 1.58])
    assert ga.should_stop(s)  # gained 0.08 < 0.1 over the last 2 generations
    s.best_history = [1.0, 1.5, 1.55, 1.7]
    assert not ga.should_stop(s)
    s.generation = 5
    assert ga.should_stop(s)


def test_rank_is_stable_and_diversity_bounds():
    pop = np.array([[0, 0], [1, 1], [0, 1]], np.uint8)
    p, f = rank(pop, np.array([1.0, 2.0, 1.0]))
    assert p.tolist() == [[1, 1], [0, 0], [0, 1]] and f.tolist() == [2.0, 1.0, 1.0]
    assert diversity(np.zeros((5, 10), np.uint8)) == 0.0
    assert diversity(np.array([[0] * 10, [1] * 10], np.uint8)) == 1.0


def test_bad_params_are_refused():
    with pytest.raises(ValueError):
        GAParams(selection="lottery")
    with pytest.raises(ValueError):
        GAParams(crossover=1.5)
