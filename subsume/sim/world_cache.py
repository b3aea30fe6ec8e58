"""What planning builds once per world and keeps while the world lives: its map, its grids.

Keyed by the world object (dropped when it is collected) and checked against its segments
array, so a world whose geometry is replaced is planned afresh.
"""

from __future__ import annotations

import threading
import weakref
from typing import Any

import numpy as np

from subsume.sim.geometry import SegmentGrid, segment_grid
from subsume.sim.world import World

__all__ = ["LOCK", "cached", "disc_grid", "lookup"]

CACHE: dict[int, tuple[np.ndarray, dict[Any, Any]]] = {}
LOCK = threading.RLock()  # the map is borrowed for a query (start and goal nodes added, then removed)


def cached(world: World, key: Any, make: Any) -> Any:
    """``make()`` for ``world`` under ``key``, built on the first call and kept."""
    finger = world.segments
    with LOCK:
        entry = CACHE.get(id(world))
        if entry is None or entry[0] is not finger:
            fresh = entry is None
            entry = (finger, {})
            try:
                if fresh:
                    weakref.finalize(world, CACHE.pop, id(world), None)
                CACHE[id(world)] = entry
            except TypeError:  # not weak-referenceable: build every time
                return make()
        if key not in entry[1]:
            entry[1][key] = make()
        return entry[1][key]


def lookup(world: World, key: Any) -> Any:
    """What :func:`cached` keeps for ``world`` under ``key``, or None (nothing is built here)."""
    entry = CACHE.get(id(world))
    if entry is None or entry[0] is not world.segments:
        return None
    return entry[1].get(key)


def disc_grid(world: World, radius: float) -> SegmentGrid:
    """The roadmap's grid of the world's segments for a disc of ``radius`` (kept)."""
    return cached(world, ("grid", float(radius)), lambda: segment_grid(world.segments, reach=radius))
