"""Compiled geometry shared by the simulator's laser, its motion and the path metrics.

:class:`SegmentGrid` is the spatial index over a world's segments: a uniform grid whose
cells list every segment that comes within half a cell diagonal of the cell's centre (a
superset of the segments crossing the cell). Queries only *skip* segments that cannot
matter; they test the rest with the same arithmetic as a loop over all segments, so
readings and moves are bit for bit those of the plain loop. A world with few segments gets
a single cell, and the kernels then loop over everything as before. :func:`chain_grid` is the
laser's form of it: the same cells listing runs of segments that continue each other.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from hashlib import blake2b
from typing import Any, TypeVar

import numpy as np
from numba import njit

from subsume.sim.kernel_cache import ensure_current

__all__ = [
    "TWO_PI",
    "closest_on_segments",
    "points_segments_d2",
    "SegmentGrid",
    "chain_grid",
    "near_d2",
    "per_segment_set",
    "pt_seg_d2",
    "segment_grid",
    "wrap_angle",
    "wrap_pi",
]

T = TypeVar("T")

GRID_MIN_SEGMENTS = 48  # below this a flat loop is as fast as any index
CHAIN_EDGES = 8  # segments per chain at most (a chain listed in a cell brings all of them)
_CACHE: OrderedDict[bytes, object] = OrderedDict()  # segment grids and chain grids
_CACHE_SIZE = 16


TWO_PI = 2.0 * math.pi


@njit(inline="always", cache=True)
def wrap_angle(a: float) -> float:
    """Angle in [-pi, pi): the compiled kernels' wrap (an angle already in range comes back as it is).

    :func:`wrap_pi` is the same rule for numpy arrays and Python floats; the two differ in the
    last bit for some angles, and each keeps the arithmetic its callers have always used."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


def wrap_pi(a: Any) -> Any:
    """Angle(s) in [-pi, pi), as ``(a + pi) % 2pi - pi``: start headings, a baseline's heading error."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def closest_on_segments(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The point of each segment a-b nearest p; p, a, b are (2,) or (N, 2) and broadcast."""
    e = b - a
    l2 = np.einsum("...i,...i->...", e, e)
    t = np.clip(np.einsum("...i,...i->...", p - a, e) / np.where(l2 > 0, l2, 1.0), 0.0, 1.0)
    return a + t[..., None] * e


def points_segments_d2(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Squared distance from p to segment a-b, broadcast as :func:`closest_on_segments` (numpy).

    :func:`pt_seg_d2` is the same arithmetic for one point and one segment, compiled."""
    d = closest_on_segments(p, a, b) - p
    return np.einsum("...i,...i->...", d, d)


@njit(inline="always", cache=True)
def pt_seg_d2(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Squared distance from point p to segment a-b."""
    ex, ey = bx - ax, by - ay
    l2 = ex * ex + ey * ey
    t = 0.0
    if l2 > 0.0:
        t = ((px - ax) * ex + (py - ay) * ey) / l2
        t = min(max(t, 0.0), 1.0)
    dx, dy = ax + t * ex - px, ay + t * ey - py
    return dx * dx + dy * dy


@njit(cache=True)
def near_d2(points: np.ndarray, r: float, segs: np.ndarray, grid: tuple) -> np.ndarray:
    """Per point, the squared distance to the nearest segment within ``r`` of it (inf if none)."""
    ox, oy, cs, nx, ny, cstart, citems = grid
    out = np.full(points.shape[0], np.inf)
    for k in range(points.shape[0]):
        px, py = points[k, 0], points[k, 1]
        # a segment within r of p crosses the box [p - r, p + r], so a cell over it lists it
        i0 = max(int(math.floor((px - r - ox) / cs)), 0)
        i1 = min(int(math.floor((px + r - ox) / cs)), nx - 1)
        j0 = max(int(math.floor((py - r - oy) / cs)), 0)
        j1 = min(int(math.floor((py + r - oy) / cs)), ny - 1)
        best = np.inf
        for cj in range(j0, j1 + 1):
            for ci in range(i0, i1 + 1):
                c = cj * nx + ci
                for q in range(cstart[c], cstart[c + 1]):
                    j = citems[q]
                    best = min(best, pt_seg_d2(px, py, segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3]))
        out[k] = best if best <= r * r else np.inf
    return out


@njit(cache=True)
def _fill(segs, ox, oy, cs, nx, ny, counts, starts, items, fill):  # pragma: no cover - compiled
    # two passes with one body: fill=False counts per cell, fill=True writes the items
    half2 = 0.5 * cs * cs * (1.0 + 1e-6)  # (half diagonal)^2, generous by ~1e-7 cell (see laser._INSET)
    for j in range(segs.shape[0]):
        ax, ay, bx, by = segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3]
        i0 = max(int(math.floor((min(ax, bx) - ox) / cs)), 0)
        i1 = min(int(math.floor((max(ax, bx) - ox) / cs)), nx - 1)
        j0 = max(int(math.floor((min(ay, by) - oy) / cs)), 0)
        j1 = min(int(math.floor((max(ay, by) - oy) / cs)), ny - 1)
        for cj in range(j0, j1 + 1):
            for ci in range(i0, i1 + 1):
                px, py = ox + (ci + 0.5) * cs, oy + (cj + 0.5) * cs
                if pt_seg_d2(px, py, ax, ay, bx, by) <= half2:
                    c = cj * nx + ci
                    if fill:
                        items[starts[c] + counts[c]] = j
                    counts[c] += 1


@dataclass(frozen=True, eq=False)
class SegmentGrid:
    """Cells of side ``cell`` from ``origin``; cell (i, j) lists ``items[starts[c]:starts[c+1]]``, c = j*nx+i."""

    origin: tuple[float, float]
    cell: float
    nx: int
    ny: int
    starts: np.ndarray  # (nx*ny + 1,) int64
    items: np.ndarray  # segment indices, ascending within a cell
    n_segments: int
    reach: float = 0.0  # 0: a cell lists the segments that touch it; > 0: also every one within reach of it

    def near(self, p: np.ndarray) -> np.ndarray:
        """The segments listed in ``p``'s cell (none outside the grid): with ``reach``, every
        segment within ``reach`` of ``p`` (and some farther)."""
        i = int(math.floor((p[0] - self.origin[0]) / self.cell))
        j = int(math.floor((p[1] - self.origin[1]) / self.cell))
        if not (0 <= i < self.nx and 0 <= j < self.ny):
            return self.items[:0]
        c = j * self.nx + i
        return self.items[self.starts[c] : self.starts[c + 1]]

    @property
    def flat(self) -> bool:
        """One cell holding everything: the kernels loop over all segments."""
        return self.nx * self.ny == 1

    def arrays(self) -> tuple[float, float, float, int, int, np.ndarray, np.ndarray]:
        """The tuple the compiled kernels take."""
        return (self.origin[0], self.origin[1], self.cell, self.nx, self.ny, self.starts, self.items)


def _build(segs: np.ndarray, cell: float | None) -> SegmentGrid:
    m = len(segs)
    if m == 0:
        return SegmentGrid((0.0, 0.0), 1.0, 1, 1, np.array([0, 0], np.int64), np.zeros(0, np.int64), 0)
    lo = np.minimum(segs[:, :2], segs[:, 2:]).min(axis=0)
    hi = np.maximum(segs[:, :2], segs[:, 2:]).max(axis=0)
    ext = np.maximum(hi - lo, 1e-9)
    if cell is None:
        if m < GRID_MIN_SEGMENTS:
            cell = float(max(ext)) * (1.0 + 1e-9) + 1e-9
        else:
            # about one segment per cell, but cells no smaller than 1/256 of the extent
            cell = max(math.sqrt(float(ext[0] * ext[1]) / m), float(max(ext)) / 256.0)
    cell = float(cell)
    nx = max(int(math.floor(ext[0] / cell)) + 1, 1)
    ny = max(int(math.floor(ext[1] / cell)) + 1, 1)
    if m < GRID_MIN_SEGMENTS and cell >= max(ext):
        nx = ny = 1
    ox, oy = float(lo[0]), float(lo[1])
    counts = np.zeros(nx * ny, np.int64)
    starts = np.zeros(nx * ny + 1, np.int64)
    segs = np.ascontiguousarray(segs, dtype=np.float64)
    if nx * ny == 1:
        counts[0] = m
        items = np.arange(m, dtype=np.int64)
    else:
        _fill(segs, ox, oy, cell, nx, ny, counts, starts, np.zeros(0, np.int64), False)
        starts[1:] = np.cumsum(counts)
        items = np.zeros(int(starts[-1]), np.int64)
        counts[:] = 0
        _fill(segs, ox, oy, cell, nx, ny, counts, starts, items, True)
    starts[1:] = np.cumsum(counts)
    return SegmentGrid((ox, oy), cell, nx, ny, starts, items, m)


def per_segment_set(cache: OrderedDict, size: int, segs: np.ndarray, extra: str, build: Callable[[], T]) -> T:
    """``build()``, kept in ``cache`` (the ``size`` most recent) under the segments' bytes and ``extra``.

    For what is built once per world geometry and only read afterwards (the grid): many
    calls (a GA's every evaluation) share one world's."""
    key = blake2b(np.ascontiguousarray(segs, dtype=np.float64).tobytes() + extra.encode(), digest_size=16).digest()
    hit = cache.get(key)
    if hit is None:
        hit = cache[key] = build()
        while len(cache) > size:
            cache.popitem(last=False)
    else:
        cache.move_to_end(key)
    return hit


@njit(cache=True)
def _fill_reach(segs, x0, y0, h, nx, ny, margin, count_only, starts, items, fill):  # pragma: no cover - compiled
    # two passes with one body: count_only counts per cell (into starts[c + 1]), else writes the items
    m2 = margin * margin
    for k in range(segs.shape[0]):
        ax, ay, bx, by = segs[k, 0], segs[k, 1], segs[k, 2], segs[k, 3]
        i0 = max(int(math.floor((min(ax, bx) - margin - x0) / h)), 0)
        i1 = min(int(math.floor((max(ax, bx) + margin - x0) / h)), nx - 1)
        j0 = max(int(math.floor((min(ay, by) - margin - y0) / h)), 0)
        j1 = min(int(math.floor((max(ay, by) + margin - y0) / h)), ny - 1)
        for i in range(i0, i1 + 1):
            cx = x0 + (i + 0.5) * h
            for j in range(j0, j1 + 1):
                cy = y0 + (j + 0.5) * h
                if pt_seg_d2(cx, cy, ax, ay, bx, by) <= m2:
                    c = j * nx + i
                    if count_only:
                        starts[c + 1] += 1
                    else:
                        items[starts[c] + fill[c]] = k
                        fill[c] += 1


def _build_reach(segs: np.ndarray, reach: float, cell: float | None) -> SegmentGrid:
    """A grid padded by ``reach`` and a cell, each cell listing every segment whose distance to
    its centre is at most ``reach`` + half a cell diagonal + a quarter cell (for rounding where a
    walk along a segment passes a cell corner): a segment within ``reach`` of any point of a cell
    is listed there."""
    if len(segs) == 0:
        lo, hi = np.zeros(2), np.ones(2)
    else:
        pts = segs.reshape(-1, 2)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
    extent = float(max(hi[0] - lo[0], hi[1] - lo[1], 1e-9))
    # about one segment per cell: the area over the count, bounded so the grid stays small
    h = float(cell if cell is not None else max(extent / math.sqrt(max(len(segs), 1)), 2 * reach, extent / 512))
    pad = reach + h
    x0, y0 = float(lo[0] - pad), float(lo[1] - pad)
    nx = int(math.ceil((hi[0] - lo[0] + 2 * pad) / h)) + 1
    ny = int(math.ceil((hi[1] - lo[1] + 2 * pad) / h)) + 1
    margin = reach + h * (math.sqrt(0.5) + 0.25) + 1e-9
    starts = np.zeros(nx * ny + 1, np.int64)
    empty = np.zeros(0, np.int64)
    _fill_reach(segs, x0, y0, h, nx, ny, margin, True, starts, empty, empty)
    np.cumsum(starts, out=starts)
    items = np.zeros(int(starts[-1]), np.int64)
    _fill_reach(segs, x0, y0, h, nx, ny, margin, False, starts, items, np.zeros(nx * ny, np.int64))
    return SegmentGrid((x0, y0), h, nx, ny, starts, items, len(segs), float(reach))


def segment_grid(segments: np.ndarray, cell: float | None = None, reach: float = 0.0) -> SegmentGrid:
    """The grid over ``segments`` (M, 4), built once per distinct segment set, cell size and reach (cached).

    ``reach`` 0 (the laser's and the motion's): each cell lists the segments that touch it.
    ``reach`` r > 0 (the roadmap's, for a disc of radius r): each cell also lists every segment
    within r of it, and the grid extends r and a cell beyond the segments."""
    ensure_current()  # the grid is what every kernel reads first
    segs = np.ascontiguousarray(segments, dtype=np.float64).reshape(-1, 4)
    if reach > 0.0:
        r = float(reach)
        return per_segment_set(_CACHE, _CACHE_SIZE, segs, f"reach {cell!r} {r!r}", lambda: _build_reach(segs, r, cell))
    return per_segment_set(_CACHE, _CACHE_SIZE, segs, repr(cell), lambda: _build(segs, cell))


def _chains(segs: np.ndarray, max_edges: int) -> tuple[np.ndarray, np.ndarray]:
    """(starts, closed): runs of consecutive segments each starting where the one before ends
    (bit for bit), at most ``max_edges`` long; closed where the last ends where the first starts."""
    m = len(segs)
    cont = (segs[1:, 0] == segs[:-1, 2]) & (segs[1:, 1] == segs[:-1, 3])
    starts = [0]
    run = 1
    for j in range(1, m):
        if cont[j - 1] and run < max_edges:
            run += 1
        else:
            starts.append(j)
            run = 1
    starts.append(m)
    gs = np.array(starts if m else [0], np.int64)
    first, last = gs[:-1], gs[1:] - 1
    closed = (segs[last, 2] == segs[first, 0]) & (segs[last, 3] == segs[first, 1])
    return gs, closed.astype(np.int64)


def _build_chains(segs: np.ndarray, cell: float | None, max_edges: int) -> tuple:
    g = segment_grid(segs, cell)
    gs, closed = _chains(segs, max_edges)
    ng, ncell = len(gs) - 1, g.nx * g.ny
    owner = np.repeat(np.arange(ng, dtype=np.int64), np.diff(gs))
    # (cell, chain) pairs of the segment grid's listings, each once, chains ascending per cell
    key = np.unique(np.repeat(np.arange(ncell, dtype=np.int64), np.diff(g.starts)) * max(ng, 1) + owner[g.items])
    starts = np.zeros(ncell + 1, np.int64)
    starts[1:] = np.cumsum(np.bincount(key // max(ng, 1), minlength=ncell))
    return (g.origin[0], g.origin[1], g.cell, g.nx, g.ny, starts, key % max(ng, 1), gs, closed)


def chain_grid(segments: np.ndarray, cell: float | None = None, max_edges: int = CHAIN_EDGES) -> tuple:
    """The laser's index: the segment grid with each cell listing chains of segments instead.

    A chain is a run of consecutive segments that continue each other (a polygon's edges,
    at most ``max_edges`` of them): the laser finds each shared vertex's direction once
    instead of once per edge, and lists a box once per cell instead of once per edge. A cell
    lists every chain with a segment listed there. The tuple the kernels take: (ox, oy, cell,
    nx, ny, cell starts, chain ids, chain starts (segment indices), chain closed (0/1))."""
    ensure_current()
    segs = np.ascontiguousarray(segments, dtype=np.float64).reshape(-1, 4)
    return per_segment_set(
        _CACHE, _CACHE_SIZE, segs, f"chains {cell!r} {max_edges}", lambda: _build_chains(segs, cell, max_edges)
    )
