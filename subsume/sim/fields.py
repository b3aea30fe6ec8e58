"""Potential fields (paper §II-A, eqs. (1)-(3)): the force on a point, and the path it drives.

See :mod:`subsume.sim.planning` for the model; :func:`force` is also the baselines'
controller (:mod:`subsume.sim.baselines`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from subsume.sim.geometry import closest_on_segments
from subsume.sim.world import World
from subsume.sim.world_cache import disc_grid

__all__ = ["EPS1", "ETA", "INFLUENCE", "STEP", "FieldPath", "force", "potential_field_path"]

EPS1 = 1.0  # attraction gain
ETA = 0.0025  # repulsion gain: balances the attraction 1.4 m out at 0.12 m from a face
INFLUENCE = 0.25  # m, repulsion range
STEP = 0.02  # m, delta of eq. (3)


@dataclass
@dataclass
class FieldPath:
    path: np.ndarray  # (n, 2) positions, start first
    reached: bool
    stuck: bool  # stopped in a local minimum (oscillating or zero force)


def _owner_slices(world: World) -> list[slice]:
    own = world.segment_owner
    if len(own) == 0:
        return []
    cuts = np.flatnonzero(np.diff(own)) + 1
    bounds = np.concatenate([[0], cuts, [len(own)]])
    return [slice(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:])]


def force(
    world: World,
    q: np.ndarray,
    target: np.ndarray,
    *,
    eps1: float = EPS1,
    eta: float = ETA,
    influence: float | None = INFLUENCE,
    _slices: list[slice] | None = None,
) -> np.ndarray:
    """F(q) = F_attr + F_rep (paper eq. 1) toward ``target``."""
    q = np.asarray(q, float)
    f = -eps1 * (q - np.asarray(target, float))
    if len(world.segments) == 0:
        return f
    if influence is not None:
        # only obstacles with a segment within reach push, and the grid lists every segment within
        # reach of q's cell; each obstacle's nearest segment among those is its nearest of all, and
        # the obstacles come in order: the sums of the loop below, from a few segments
        idx = disc_grid(world, influence).near(q)
        if len(idx) == 0:
            return f
        cps = closest_on_segments(q, world.segments[idx, :2], world.segments[idx, 2:])
        d2 = np.einsum("ij,ij->i", q - cps, q - cps)
        near = np.flatnonzero(np.sqrt(d2) < influence)
        if len(near) == 0:
            return f
        own = world.segment_owner[idx[near]]
        cuts = np.flatnonzero(np.diff(own)) + 1
        for grp in np.split(near, cuts):
            k = int(grp[np.argmin(d2[grp])])
            d = math.sqrt(d2[k])
            if d == 0:
                continue
            f = f + eta * (q - cps[k]) / d**4
        return f
    cps = closest_on_segments(q, world.segments[:, :2], world.segments[:, 2:])
    d2 = np.einsum("ij,ij->i", q - cps, q - cps)
    for sl in _slices if _slices is not None else _owner_slices(world):
        k = sl.start + int(np.argmin(d2[sl]))
        d = math.sqrt(d2[k])
        if d == 0 or (influence is not None and d >= influence):
            continue
        f = f + eta * (q - cps[k]) / d**4
    return f


def potential_field_path(
    world: World,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    eps1: float = EPS1,
    eta: float = ETA,
    influence: float | None = INFLUENCE,
    step: float = STEP,
    tol: float | None = None,
    max_steps: int = 4000,
    window: int = 60,
) -> FieldPath:
    """Follow unit gradient steps from ``start`` until within ``tol`` of ``goal`` (default one step).

    Stops as stuck when the force vanishes or the last ``window`` positions stay within
    two steps of their mean (the oscillation of Fig. 7).
    """
    q = np.asarray(start, float)[:2].copy()
    goal = np.asarray(goal, float)[:2]
    tol = step if tol is None else tol
    sl = _owner_slices(world)
    path = [q.copy()]
    for _ in range(max_steps):
        if np.hypot(*(q - goal)) <= tol:
            return FieldPath(np.array(path), True, False)
        f = force(world, q, goal, eps1=eps1, eta=eta, influence=influence, _slices=sl)
        n = math.hypot(f[0], f[1])
        if n == 0:
            return FieldPath(np.array(path), False, True)
        q = q + step * f / n
        path.append(q.copy())
        if len(path) > window:
            recent = np.array(path[-window:])
            if np.max(np.hypot(*(recent - recent.mean(axis=0)).T)) < 2 * step:
                return FieldPath(np.array(path), False, True)
    return FieldPath(np.array(path), False, False)


# -------------------------------------------------------------------------------------
# topological maps
