"""The automatic topological map's machinery: a uniform grid over the world's segments and
compiled visibility tests, so a map of a world with thousands of segments builds in a second.

A disc of radius ``r`` slides from ``a`` to ``b`` when no world segment comes closer than
``r`` to the segment ``a-b`` (the test :func:`subsume.sim.planning.visible` states with
numpy over every segment). Here the world's segment grid with reach ``r``
(:func:`subsume.sim.geometry.segment_grid`) lists each segment in every cell whose centre lies
within ``r + (half a cell diagonal) + (a quarter cell)`` of it; a query walks the cells
``a-b`` passes through and tests only the segments listed there, each once. A segment within
``r`` of a point of ``a-b`` is within ``r`` plus half a diagonal of the centre of the cell
holding that point (the quarter cell absorbs rounding where the walk passes a cell corner),
so the grid never skips a segment that could block: the answers are those of the
all-segments test (the same arithmetic per pair; ``tests/test_sim_planning.py`` compares).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from subsume.sim.geometry import pt_seg_d2, segment_grid

__all__ = ["clear_from", "clear_pairs"]


@njit(cache=True)
def _blocks(ax: float, ay: float, bx: float, by: float, s: np.ndarray, lim: float) -> bool:
    """True when world segment ``s`` (x1 y1 x2 y2) comes closer than sqrt(lim) to a-b."""
    c1x, c1y, c2x, c2y = s[0], s[1], s[2], s[3]
    ex, ey = bx - ax, by - ay
    fx, fy = c2x - c1x, c2y - c1y
    d1 = fx * (ay - c1y) - fy * (ax - c1x)
    d2 = fx * (by - c1y) - fy * (bx - c1x)
    d3 = ex * (c1y - ay) - ey * (c1x - ax)
    d4 = ex * (c2y - ay) - ey * (c2x - ax)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True  # they cross
    if pt_seg_d2(ax, ay, c1x, c1y, c2x, c2y) < lim or pt_seg_d2(bx, by, c1x, c1y, c2x, c2y) < lim:
        return True
    return pt_seg_d2(c1x, c1y, ax, ay, bx, by) < lim or pt_seg_d2(c2x, c2y, ax, ay, bx, by) < lim


@njit(cache=True)
def _clear(
    ax: float,
    ay: float,
    bx: float,
    by: float,
    segs: np.ndarray,
    x0: float,
    y0: float,
    h: float,
    nx: int,
    ny: int,
    starts: np.ndarray,
    items: np.ndarray,
    lim: float,
    stamp: np.ndarray,
    tag: int,
) -> bool:
    # the cells a-b passes through, each once, from a's to b's (Amanatides & Woo's walk); near a
    # cell corner rounding may pick the neighbour cell, which the margin's quarter cell covers
    fx, fy = (ax - x0) / h, (ay - y0) / h
    gx, gy = (bx - x0) / h, (by - y0) / h
    i, j = int(math.floor(fx)), int(math.floor(fy))
    i_end, j_end = int(math.floor(gx)), int(math.floor(gy))
    dx, dy = gx - fx, gy - fy
    si = 1 if i_end > i else -1
    sj = 1 if j_end > j else -1
    tdx = abs(1.0 / dx) if dx != 0 else math.inf
    tdy = abs(1.0 / dy) if dy != 0 else math.inf
    tx = ((i + 1 - fx) if dx > 0 else (fx - i)) * tdx if dx != 0 else math.inf
    ty = ((j + 1 - fy) if dy > 0 else (fy - j)) * tdy if dy != 0 else math.inf
    for _ in range(abs(i_end - i) + abs(j_end - j) + 1):
        if 0 <= i < nx and 0 <= j < ny:  # outside the grid no segment is within reach
            c = j * nx + i
            for q in range(starts[c], starts[c + 1]):
                k = items[q]
                if stamp[k] == tag:
                    continue
                stamp[k] = tag
                if _blocks(ax, ay, bx, by, segs[k], lim):
                    return False
        if j == j_end or (i != i_end and tx < ty):
            tx += tdx
            i += si
        else:
            ty += tdy
            j += sj
    return True


@njit(cache=True)
def _clear_pairs(
    pts: np.ndarray,
    segs: np.ndarray,
    x0: float,
    y0: float,
    h: float,
    nx: int,
    ny: int,
    starts: np.ndarray,
    items: np.ndarray,
    lim: float,
) -> np.ndarray:
    n = pts.shape[0]
    stamp = np.full(segs.shape[0], -1, np.int64)
    out = np.empty((max(min(n * (n - 1) // 2, 16 * n), 1), 2), np.int64)
    m = 0
    tag = 0
    for u in range(n):
        for v in range(u + 1, n):
            if _clear(
                pts[u, 0], pts[u, 1], pts[v, 0], pts[v, 1], segs, x0, y0, h, nx, ny, starts, items, lim, stamp, tag
            ):
                if m == out.shape[0]:  # grow: open worlds see far, cluttered ones do not
                    more = np.empty((2 * m, 2), np.int64)
                    more[:m] = out
                    out = more
                out[m, 0] = u
                out[m, 1] = v
                m += 1
            tag += 1
    return out[:m].copy()


@njit(cache=True)
def _clear_from(
    p: np.ndarray,
    pts: np.ndarray,
    segs: np.ndarray,
    x0: float,
    y0: float,
    h: float,
    nx: int,
    ny: int,
    starts: np.ndarray,
    items: np.ndarray,
    lim: float,
) -> np.ndarray:
    stamp = np.full(segs.shape[0], -1, np.int64)
    out = np.zeros(pts.shape[0], np.bool_)
    for v in range(pts.shape[0]):
        out[v] = _clear(p[0], p[1], pts[v, 0], pts[v, 1], segs, x0, y0, h, nx, ny, starts, items, lim, stamp, v)
    return out


def _args(segments: np.ndarray, radius: float) -> tuple:
    segs = np.ascontiguousarray(segments, dtype=np.float64).reshape(-1, 4)
    g = segment_grid(segs, reach=radius)
    return (segs, g.origin[0], g.origin[1], g.cell, g.nx, g.ny, g.starts, g.items, radius * radius)


def clear_pairs(segments: np.ndarray, radius: float, points: np.ndarray) -> np.ndarray:
    """(k, 2) index pairs ``u < v``, in order, of the points a disc of ``radius`` slides between."""
    pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    if len(pts) < 2:
        return np.zeros((0, 2), np.int64)
    return _clear_pairs(pts, *_args(segments, radius))


def clear_from(segments: np.ndarray, radius: float, p: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Which of ``points`` a disc of ``radius`` slides to from ``p``: (n,) bool."""
    pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    return _clear_from(np.asarray(p, np.float64)[:2].copy(), pts, *_args(segments, radius))
