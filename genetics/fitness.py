"""The paper's fitness, averaged over a scenario set.

Per episode (paper §III.2)::

    fitness = K1/(DistDest+1) + K2/nSteps + K3/(nStuck+1) + K4/(nBack+1) + K5·Path  [+ K6·reached]

DistDest is the distance from the last pose to the goal (m), nSteps the ticks used
(until the goal tolerance, else the step limit), nStuck the hits, nBack the backward
moves, Path the similarity in [0, 1] of the trajectory to the potential-fields +
Dijkstra reference path from the same start (``subsume.metrics.path_similarity``: a
symmetric, arc-length weighted mean closest-point distance d, as 1/(1 + d/0.10 m)). K6
is ours, 0 in the paper's config: a bonus for ending inside the goal tolerance, for
users who want success itself to dominate.

An individual's fitness is the mean over its scenario set: every start pose of the
stage × ``noise_draws`` noise seeds. The seeds are drawn once per stage from the run's
seed, so within a stage an individual's fitness is a pure function of its table —
parents keep their fitness from one generation to the next without re-running, and a
table seen before is never simulated twice.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from subsume.sim.fitness import TERMS, Weights, best_possible, combine

__all__ = ["TERMS", "ScenarioSet", "Weights", "best_possible", "combine", "episode_terms", "make_scenarios"]


@dataclass
class ScenarioSet:
    """Start poses × noise seeds for one stage, with each start's reference path."""

    starts: np.ndarray  # (S, 3) one row per scenario
    seeds: np.ndarray  # (S,) int64
    start_index: np.ndarray  # (S,) which unique start each scenario uses
    references: list[np.ndarray] = field(default_factory=list)  # per unique start, (m, 2)
    max_steps: int = 100
    noise: bool = True

    @property
    def size(self) -> int:
        return len(self.seeds)


def make_scenarios(
    world: Any, starts: np.ndarray, noise_draws: int, seed_key: list[int], max_steps: int, noise: bool
) -> ScenarioSet:
    """Every start × ``noise_draws`` seeds, seeds derived from ``seed_key`` (run seed, stage, ...)."""
    from subsume.sim.planning import reference_path

    starts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    seeds = np.random.SeedSequence(seed_key).generate_state(len(starts) * noise_draws, dtype=np.uint32)
    idx = np.repeat(np.arange(len(starts)), noise_draws)
    goal = np.asarray(world.goal, dtype=np.float64)[:2]
    refs = [np.asarray(reference_path(world, s[:2], goal), dtype=np.float64) for s in starts]
    return ScenarioSet(starts[idx], seeds.astype(np.int64), idx, refs, max_steps, noise)


def episode_terms(episodes: Any, scenario_index: np.ndarray, scenarios: ScenarioSet) -> dict[str, np.ndarray]:
    """The formula's raw quantities per episode; ``scenario_index[b]`` is episode b's scenario."""
    from subsume.sim.metrics import path_similarity_batch

    lengths = np.asarray(episodes.lengths)  # valid rows of poses (n_steps + 1)
    poses = np.asarray(episodes.poses)
    start_of = scenarios.start_index[np.asarray(scenario_index)]
    path = np.zeros(len(lengths))  # no reference paths (K5 = 0): Path is 0
    for k, ref in enumerate(scenarios.references):  # one batched call per reference path
        rows = np.flatnonzero(start_of == k)
        if len(rows):
            path[rows] = path_similarity_batch(poses[rows], lengths[rows], ref)
    return {
        "dist": np.asarray(episodes.dist_dest, dtype=np.float64),
        "steps": np.asarray(episodes.n_steps, dtype=np.float64),
        "stuck": np.asarray(episodes.n_stuck, dtype=np.float64),
        "back": np.asarray(episodes.n_back, dtype=np.float64),
        "path": path,
        "reached": np.asarray(episodes.reached, dtype=np.float64),
    }
