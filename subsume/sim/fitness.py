"""The paper's fitness: one formula and one set of weights, for the GA and the gym.

Per episode (paper §III.2)::

    fitness = K1/(DistDest+1) + K2/nSteps + K3/(nStuck+1) + K4/(nBack+1) + K5·Path  [+ K6·reached]

DistDest is the distance from the last pose to the goal (m), nSteps the ticks used (until
the goal tolerance, else the step limit), nStuck the hits, nBack the backward moves, Path
the similarity in [0, 1] of the trajectory to a reference path from the same start
(:func:`subsume.sim.metrics.path_similarity`). K6 is ours: a bonus for ending inside the
goal tolerance, for users who want success itself to dominate.

The default :class:`Weights` are the paper experiment's (``examples/paper/evolve.yaml``:
K1 10, K2 200, K3 3, K4 0.5, K5 1) with K6 0, as in the paper: the one experiment whose
weights are published, so a config or an env that names no weights scores as the paper did.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np

__all__ = ["TERMS", "Weights", "best_possible", "combine", "potential", "weights_from"]

TERMS = ("dist", "steps", "stuck", "back", "path", "reached")


@dataclass(frozen=True)
class Weights:
    """The paper's K1..K5, plus K6 (ours, default 0): a bonus for ending inside the goal tolerance.

    fitness = K1/(DistDest+1) + K2/nSteps + K3/(nStuck+1) + K4/(nBack+1) + K5·Path + K6·reached
    """

    K1: float = 10.0
    K2: float = 200.0
    K3: float = 3.0
    K4: float = 0.5
    K5: float = 1.0
    K6: float = 0.0


WEIGHT_NAMES = tuple(f.name for f in fields(Weights))


def weights_from(given: Weights | Mapping[str, float] | None) -> Weights:
    """Weights as given, or the defaults with the given ones replaced (ValueError for an unknown name)."""
    if isinstance(given, Weights):
        return given
    given = dict(given or {})
    unknown = sorted(set(given) - set(WEIGHT_NAMES))
    if unknown:
        raise ValueError(f"unknown weight {unknown[0]!r} (one of {', '.join(WEIGHT_NAMES)})")
    return Weights(**{k: float(v) for k, v in given.items()})


def combine(weights: Weights, terms: Mapping[str, np.ndarray]) -> np.ndarray:
    """The formula on per-episode terms (the arrays named in :data:`TERMS`)."""
    return (
        weights.K1 / (terms["dist"] + 1.0)
        + weights.K2 / np.maximum(terms["steps"], 1.0)
        + weights.K3 / (terms["stuck"] + 1.0)
        + weights.K4 / (terms["back"] + 1.0)
        + weights.K5 * terms["path"]
        + weights.K6 * terms["reached"]
    )


def potential(weights: Weights, dist: np.ndarray, stuck: np.ndarray, back: np.ndarray) -> np.ndarray:
    """The terms that change along an episode: K1/(DistDest+1) + K3/(nStuck+1) + K4/(nBack+1).

    A reward of its change each step (plus K2/nSteps and K6·reached at the end) sums over
    an episode to its fitness without K5·Path, minus the start's potential."""
    return weights.K1 / (dist + 1.0) + weights.K3 / (stuck + 1.0) + weights.K4 / (back + 1.0)


def best_possible(weights: Weights) -> float:
    """An upper bound (DistDest 0, one step, no hits or backs, identical path, reached)."""
    return weights.K1 + weights.K2 + weights.K3 + weights.K4 + weights.K5 + weights.K6
