"""Is a world solvable for a robot of a given diameter? A grid search over free space.

The arena is cut into square cells of ``res`` metres. A cell is free when its centre lies
in the arena, outside every closed obstacle, and farther than ``radius + margin`` from
every segment (the configuration space of a disc). A breadth-first wave from the start's
cell over 8-connected free cells tells whether some cell within the goal tolerance of the
goal can be reached, and how long the grid path is. The wave is numpy array shifts, not a
Python queue, so a 3 x 2 m arena at 2 cm takes milliseconds.

The margin (default 1 cm) keeps a path that only just fits out of the result: the robot's
moves are noisy, and a gap as wide as the robot is not a gap for it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from subsume.sim.world import World

__all__ = ["MARGIN", "RES", "Grid", "free_grid", "grid_path_length", "reach", "solvable"]

RES = 0.02  # m per cell
MARGIN = 0.01  # m of clearance beyond the robot radius


@dataclass(frozen=True)
class Grid:
    free: np.ndarray  # (ny, nx) bool
    res: float
    xs: np.ndarray  # (nx,) cell centre x
    ys: np.ndarray  # (ny,) cell centre y

    def cell(self, p: Any) -> tuple[int, int]:
        """(row, col) of the cell holding point p, clipped into the grid."""
        c = int(np.clip(math.floor(float(p[0]) / self.res), 0, len(self.xs) - 1))
        r = int(np.clip(math.floor(float(p[1]) / self.res), 0, len(self.ys) - 1))
        return r, c


def _inside_polygon(px: np.ndarray, py: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule for many points at once."""
    inside = np.zeros(px.shape, bool)
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if y1 == y2:
            continue
        cross = (y1 > py) != (y2 > py)
        xc = x1 + (py - y1) * (x2 - x1) / (y2 - y1)
        inside ^= cross & (px < xc)
    return inside


def _clearance(px: np.ndarray, py: np.ndarray, segs: np.ndarray, chunk: int = 4096) -> np.ndarray:
    out = np.full(px.shape, np.inf)
    if len(segs) == 0:
        return out
    a, e = segs[:, :2], segs[:, 2:] - segs[:, :2]
    l2 = np.maximum(np.einsum("ij,ij->i", e, e), 1e-300)
    flat_x, flat_y, res = px.ravel(), py.ravel(), out.ravel()
    for s in range(0, len(flat_x), chunk):
        qx = flat_x[s : s + chunk, None] - a[None, :, 0]
        qy = flat_y[s : s + chunk, None] - a[None, :, 1]
        t = np.clip((qx * e[:, 0] + qy * e[:, 1]) / l2, 0.0, 1.0)
        dx, dy = qx - t * e[:, 0], qy - t * e[:, 1]
        res[s : s + chunk] = np.sqrt((dx * dx + dy * dy).min(axis=1))
    return out


def free_grid(world: World, radius: float, res: float = RES, margin: float = MARGIN) -> Grid:
    """The cells a disc of ``radius`` (plus ``margin``) can stand in."""
    nx_, ny_ = max(1, math.ceil(world.width / res)), max(1, math.ceil(world.height / res))
    xs, ys = (np.arange(nx_) + 0.5) * res, (np.arange(ny_) + 0.5) * res
    px, py = np.meshgrid(xs, ys)
    free = _clearance(px, py, world.segments) > radius + margin
    inner = radius if world.walls else 0.0
    free &= (px >= inner) & (px <= world.width - inner) & (py >= inner) & (py <= world.height - inner)
    for ob in world.obstacles:
        if ob.closed and len(ob.points) >= 3:
            free &= ~_inside_polygon(px, py, ob.points)
    return Grid(free, res, xs, ys)


def reach(grid: Grid, start: Any) -> np.ndarray:
    """(ny, nx) int: 8-connected steps from the start's cell to each free cell, -1 where unreachable."""
    dist = np.full(grid.free.shape, -1, np.int64)
    r, c = grid.cell(start)
    if not grid.free[r, c]:
        # the start may sit a hair inside the margin: take the nearest free cell next to it
        rr, cc = np.nonzero(grid.free[max(r - 1, 0) : r + 2, max(c - 1, 0) : c + 2])
        if len(rr) == 0:
            return dist
        r, c = max(r - 1, 0) + int(rr[0]), max(c - 1, 0) + int(cc[0])
    front = np.zeros_like(grid.free)
    front[r, c] = True
    seen = front.copy()
    step = 0
    dist[r, c] = 0
    while front.any():
        step += 1
        grown = front.copy()
        grown[1:, :] |= front[:-1, :]
        grown[:-1, :] |= front[1:, :]
        g2 = grown.copy()
        g2[:, 1:] |= grown[:, :-1]
        g2[:, :-1] |= grown[:, 1:]  # row then column shifts: the 8 neighbours
        front = g2 & grid.free & ~seen
        seen |= front
        dist[front] = step
    return dist


def _goal_cells(grid: Grid, goal: Any, tol: float) -> np.ndarray:
    px, py = np.meshgrid(grid.xs, grid.ys)
    return np.hypot(px - goal[0], py - goal[1]) <= tol


def grid_path_length(
    world: World,
    diameter: float,
    start: Any,
    goal: Any | None = None,
    *,
    tol: float | None = None,
    res: float = RES,
    margin: float = MARGIN,
    grid: Grid | None = None,
) -> float:
    """Length (m) of the shortest 8-connected grid path from start to the goal region; inf if none."""
    goal = world.goal if goal is None else goal
    if goal is None:
        raise ValueError(f"world {world.name} has no goal")
    tol = world.goal_tolerance if tol is None else tol
    grid = free_grid(world, diameter / 2, res, margin) if grid is None else grid
    d = reach(grid, start)
    hit = d[_goal_cells(grid, goal, tol) & (d >= 0)]
    return float(hit.min() * grid.res) if len(hit) else math.inf


def solvable(
    world: World,
    diameter: float,
    starts: Any | None = None,
    goal: Any | None = None,
    *,
    res: float = RES,
    margin: float = MARGIN,
) -> bool:
    """True when every start (default: the world's) can reach the goal region with the disc."""
    starts = world.starts if starts is None else starts
    if goal is None and world.goal is None:
        return False
    if len(starts) == 0:
        return False
    grid = free_grid(world, diameter / 2, res, margin)
    goal = world.goal if goal is None else goal
    d = reach(grid, starts[0])
    if not (_goal_cells(grid, goal, world.goal_tolerance) & (d >= 0)).any():
        return False
    # the other starts only need to join the first one's component
    return all(_reached(grid, d, s) for s in starts[1:])


def _reached(grid: Grid, d: np.ndarray, p: Any) -> bool:
    r, c = grid.cell(p)
    return bool((d[max(r - 1, 0) : r + 2, max(c - 1, 0) : c + 2] >= 0).any())
