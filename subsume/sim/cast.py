"""Ray casting for the laser: every ray of one robot against a world's segments, compiled.

For each segment the kernel finds the rays whose angle falls between the segment's two end
points (plus 1e-12 rad of margin each side, so a ray through a vertex hits it) and
intersects only those, keeping 1/t so the inner loop is a multiply and a max that LLVM
vectorizes; the nearest hit is the largest 1/t. The rays are found from the ends'
pseudo-angles and a table per robot model (:func:`ray_fan`); only an end within 1e-10 of a
ray's direction needs the two ``atan2`` of the exact angles, so the window, and the
readings, are the same bit for bit. Segments go in batches (a ring of grid cells, or the
whole world) of chains (runs of segments that continue each other, see
:func:`~subsume.sim.geometry.chain_grid`; a vertex two of them share is looked up once):
first every window in one loop without branches (:mod:`subsume.sim.chains`), then the rays of those
that have any. :func:`cast_rays` runs that over every segment (a world with few segments) or
only over the chains that the world's grid cannot rule out (:func:`_cast_grid`): the max of
1/t does not depend on the order, so both give the same readings, bit for bit.

A segment seen exactly edge-on (the robot on its line, to rounding) is skipped: a
zero-thickness segment has nothing to cross end-on, and the formula would divide rounding
by rounding (a reading 0.25 m short). A polygon's edge seen end-on still shows
through its neighbours' shared vertex. With ``segs[:, 4]`` (``World.segment_sides``) a
polygon's edges seen from its inside are skipped too, except near their ends: from a pose
outside every polygon their hits are never the nearest (the laser passes that column only
for such poses; a test holds the readings to those of every edge).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from subsume.sim.chains import RING_SAFETY, hit_chains

__all__ = ["cast_rays", "scratch_size"]
_FULL_RINGS = 2  # rings of cells tested whole; beyond, only the cells the unresolved rays cross
_INSET = 1e-9  # m: the ends of a ray's path in a ring are taken this far inside it
_RUN_ANGLE = 0.5  # rad: a run of unresolved rays is walked as one cone at most this wide


@njit(inline="always", cache=True)
def _perimeter(px: float, py: float, ox: float, oy: float, ics: float, cx: int, cy: int, r: int) -> int:
    """Index (counter-clockwise from cell (r, -r)) of the ring-r cell nearest the point p (ics = 1 / cell)."""
    # times 1/cell, not over it: a point within rounding of a cell edge may land in either
    # cell, and a cell lists every segment within its half diagonal of its centre
    i = int(math.floor((px - ox) * ics)) - cx
    j = int(math.floor((py - oy) * ics)) - cy
    i, j = min(max(i, -r), r), min(max(j, -r), r)
    if abs(i) != r and abs(j) != r:  # rounding put p inside the ring: push it out to the nearest side
        if abs(i) >= abs(j):
            i = r if i >= 0 else -r
        else:
            j = r if j >= 0 else -r
    if i == r and j < r:
        return j + r
    if j == r and i > -r:
        return 3 * r - i
    if i == -r and j > -r:
        return 5 * r - j
    return 7 * r + i


@njit(inline="always", cache=True)
def _exit(
    x: float, y: float, ux: float, uy: float, iux: float, iuy: float, x0: float, x1: float, y0: float, y1: float
) -> float:
    """Distance along unit u (1/u: iux, iuy) from (x, y), inside the box, to the box's boundary."""
    tx = (x1 - x) * iux if ux > 0.0 else ((x0 - x) * iux if ux < 0.0 else math.inf)
    ty = (y1 - y) * iuy if uy > 0.0 else ((y0 - y) * iuy if uy < 0.0 else math.inf)
    return min(tx, ty)


@njit(inline="always", cache=True)
def _ring_spot(
    k: int,
    x: float,
    y: float,
    dxs: np.ndarray,
    dys: np.ndarray,
    ox: float,
    oy: float,
    cs: float,
    ics: float,
    cx: int,
    cy: int,
    r: int,
) -> tuple[int, int]:
    """Perimeter indices of ray k's entry into and exit from ring r."""
    ux, uy = dxs[k], dys[k]
    # reciprocals, not divisions: the ends are taken _INSET inside the ring, far more than
    # the rounding this adds (the ring walk was bound by its divisions)
    iux, iuy = 1.0 / (ux if ux != 0.0 else 1.0), 1.0 / (uy if uy != 0.0 else 1.0)
    ti = _exit(
        x, y, ux, uy, iux, iuy, ox + (cx - r + 1) * cs, ox + (cx + r) * cs, oy + (cy - r + 1) * cs, oy + (cy + r) * cs
    )
    to = _exit(
        x, y, ux, uy, iux, iuy, ox + (cx - r) * cs, ox + (cx + r + 1) * cs, oy + (cy - r) * cs, oy + (cy + r + 1) * cs
    )
    # just inside the ring at both ends, so rounding cannot put either end in a neighbour ring
    d = min(_INSET, 0.25 * (to - ti))
    ti, to = max(ti + d, 0.0), max(to - d, 0.0)
    return (
        _perimeter(x + ti * ux, y + ti * uy, ox, oy, ics, cx, cy, r),
        _perimeter(x + to * ux, y + to * uy, ox, oy, ics, cx, cy, r),
    )


@njit(inline="always", cache=True)
def _farthest(buf: np.ndarray, k0: int, k1: int) -> float:
    """The smallest 1/t of rays k0..k1-1 (their farthest hit so far)."""
    # four running minima: a block of 16 is too short for a vector loop, and one chain of
    # 15 dependent mins waits on each; buf holds no NaN or -0.0, so the grouping does not
    # change the result
    b_ = buf[k0:k1]
    n = k1 - k0
    n4 = n & ~3
    lo0 = lo1 = lo2 = lo3 = b_[0]
    for k in range(0, n4, 4):
        lo0 = min(lo0, b_[k])
        lo1 = min(lo1, b_[k + 1])
        lo2 = min(lo2, b_[k + 2])
        lo3 = min(lo3, b_[k + 3])
    for k in range(n4, n):
        lo0 = min(lo0, b_[k])
    return min(min(lo0, lo1), min(lo2, lo3))


_BLOCK = 16  # rays resolved together: one vectorized min per block and ring instead of a test per ray


@njit(inline="always", cache=True)
def _collect(
    c: int, cstart: np.ndarray, citems: np.ndarray, stamp: np.ndarray, sid: int, cand: np.ndarray, nc: int
) -> int:
    """Append cell c's chains not seen yet to cand[nc:]; returns the new count."""
    for q in range(cstart[c], cstart[c + 1]):
        # a chain listed in several cells is tested once (written without a branch: whether
        # it was seen is as good as random)
        j = citems[q]
        cand[nc] = j
        nc += 1 if stamp[j] != sid else 0
        stamp[j] = sid
    return nc


@njit(cache=True, error_model="numpy")
def _cast_grid(
    x: float,
    y: float,
    th: float,
    ct: float,
    st: float,
    segs: np.ndarray,
    grid,
    fan,
    a0: float,
    step: float,
    spans: np.ndarray,
    max_range: float,
    buf: np.ndarray,
    dxs: np.ndarray,
    dys: np.ndarray,
    stamp: np.ndarray,
    todo: np.ndarray,
) -> None:
    """The flat loop's 1/t maxima, testing only the chains in cells that unresolved rays can reach.

    Rings of cells around the robot's cell, nearest first. A ray is resolved once its nearest
    hit is nearer than anything outside the rings done so far: no segment left could raise its
    1/t, so its reading is the flat loop's, bit for bit (max does not depend on the order).
    Rays go in blocks of _BLOCK: a block is dropped once all of its rays are resolved. Beyond
    the first rings only the cells crossed by the cones of the unresolved blocks are walked,
    so a long ray costs about its own path of cells. ``grid`` is :func:`~subsume.sim.geometry.chain_grid`'s
    tuple; ``todo`` is scratch (:func:`scratch_size`).
    """
    ox, oy, cs, nx, ny, cstart, citems, gstart, gclosed = grid
    m_ = segs.shape[0]
    nb = todo.shape[0] - 6 * m_
    cand = todo[nb : nb + m_]  # one ring's chains, tested together after the ring's cells are listed
    work, winv = todo[nb + m_ : nb + 5 * m_], todo[nb + 5 * m_ :].view(np.float64)
    sid = stamp[stamp.shape[0] - 1] + 1
    stamp[stamp.shape[0] - 1] = sid
    cx, cy = int(math.floor((x - ox) / cs)), int(math.floor((y - oy) / cs))
    ics = 1.0 / cs
    rmax = max(max(abs(cx), abs(nx - 1 - cx)), max(abs(cy), abs(ny - 1 - cy)))
    bl = max(min(_BLOCK, int(_RUN_ANGLE / step)), 1)  # a block's cone stays within a run's
    nt = 0  # unresolved blocks [todo[2q], todo[2q+1]), ascending
    for m in range(spans.shape[0]):
        for k in range(spans[m, 0], spans[m, 1], bl):
            todo[2 * nt], todo[2 * nt + 1] = k, min(k + bl, spans[m, 1])
            nt += 1
    for r in range(rmax + 1):
        if r > 0:
            # anything not tested yet lies outside the square of rings < r
            dlow = (
                min(
                    min(x - (ox + (cx - r + 1) * cs), ox + (cx + r) * cs - x),
                    min(y - (oy + (cy - r + 1) * cs), oy + (cy + r) * cs - y),
                )
                - RING_SAFETY
            )
            if dlow >= max_range:
                break  # readings are clipped at max_range: farther segments change nothing
            n2 = 0
            for q in range(nt):
                k0, k1 = todo[2 * q], todo[2 * q + 1]
                if not _farthest(buf, k0, k1) * dlow > 1.0:
                    todo[2 * n2], todo[2 * n2 + 1] = k0, k1
                    n2 += 1
            nt = n2
            if nt == 0:
                break
        nc = 0
        if r <= _FULL_RINGS:
            for cj in range(max(cy - r, 0), min(cy + r, ny - 1) + 1):
                if cj == cy - r or cj == cy + r:
                    for ci in range(max(cx - r, 0), min(cx + r, nx - 1) + 1):
                        nc = _collect(cj * nx + ci, cstart, citems, stamp, sid, cand, nc)
                else:
                    if 0 <= cx - r < nx:
                        nc = _collect(cj * nx + cx - r, cstart, citems, stamp, sid, cand, nc)
                    if 0 <= cx + r < nx:
                        nc = _collect(cj * nx + cx + r, cstart, citems, stamp, sid, cand, nc)
        else:
            nc = _cones(
                r, nt, todo, step, x, y, dxs, dys, ox, oy, cs, ics, nx, ny, cx, cy, cstart, citems, stamp, sid, cand
            )
        hit_chains(x, y, th, ct, st, segs, (gstart, gclosed), cand, nc, fan, a0, step, spans, buf, dxs, dys, work, winv)


@njit(inline="always", cache=True)
def _ccw(a: int, b: int, per: int) -> int:
    """(b - a) % per for a, b in [0, per), without an integer division."""
    d = b - a
    return d + per if d < 0 else d


@njit(inline="always", cache=True)
def _cones(
    r: int,
    nt: int,
    todo: np.ndarray,
    step: float,
    x: float,
    y: float,
    dxs: np.ndarray,
    dys: np.ndarray,
    ox: float,
    oy: float,
    cs: float,
    ics: float,
    nx: int,
    ny: int,
    cx: int,
    cy: int,
    cstart: np.ndarray,
    citems: np.ndarray,
    stamp: np.ndarray,
    sid: int,
    cand: np.ndarray,
) -> int:
    """List the segments of the ring-r cells that the cones of the unresolved blocks cross."""
    nc = 0
    per = 8 * r
    q = 0
    while q < nt:
        k0 = todo[2 * q]
        q1 = q
        while q1 + 1 < nt and todo[2 * q1 + 2] == todo[2 * q1 + 1] and (todo[2 * q1 + 3] - 1 - k0) * step <= _RUN_ANGLE:
            q1 += 1
        k1 = todo[2 * q1 + 1] - 1
        q = q1 + 1
        s0i, s0o = _ring_spot(k0, x, y, dxs, dys, ox, oy, cs, ics, cx, cy, r)
        s1i, s1o = _ring_spot(k1, x, y, dxs, dys, ox, oy, cs, ics, cx, cy, r)
        # the cone's first and last perimeter cells (counter-clockwise)
        # (no margin cell needed: a cell lists every segment within its half diagonal of its
        # centre, so a segment near a cell's edge is listed in the cells on both sides)
        p0 = s0i if _ccw(s0i, s0o, per) <= 4 * r else s0o
        p1 = s1o if _ccw(s1i, s1o, per) <= 4 * r else s1i
        length = _ccw(p0, p1, per)
        if length > 6 * r:  # a cone is under 0.5 rad: this is rounding across p0 == p1 + 1
            length = per - 1
        p = p0 - 1
        for _ in range(length + 1):
            p = p + 1 if p + 1 < per else 0  # (p0 + d) % per, without a division per cell
            if p < 2 * r:
                ci, cj = r, p - r
            elif p < 4 * r:
                ci, cj = 3 * r - p, r
            elif p < 6 * r:
                ci, cj = -r, 5 * r - p
            else:
                ci, cj = p - 7 * r, -r
            ci += cx
            cj += cy
            if 0 <= ci < nx and 0 <= cj < ny:
                nc = _collect(cj * nx + ci, cstart, citems, stamp, sid, cand, nc)
    return nc


@njit(cache=True)
def scratch_size(n_rays: int, n_spans: int, n_segments: int) -> int:
    """Length of the int64 scratch ``todo`` that :func:`cast_rays` takes."""
    # the unresolved blocks, then per segment: a ring's list of chains (at most one per segment), its window (4)
    # and its 1/cwe
    return 2 * (n_rays + n_spans + 1) + 6 * n_segments


@njit(cache=True, error_model="numpy")
def cast_rays(
    x: float,
    y: float,
    th: float,
    segs: np.ndarray,
    grid,
    fan,
    rc: np.ndarray,
    rs: np.ndarray,
    a0: float,
    step: float,
    spans: np.ndarray,
    max_range: float,
    buf: np.ndarray,
    dxs: np.ndarray,
    dys: np.ndarray,
    stamp: np.ndarray,
    todo: np.ndarray,
) -> None:
    """Readings into buf for the rays of each (lo, hi) span (sorted, disjoint)."""
    # buf holds 1/t while segments are tested: the nearest hit is the largest 1/t, which
    # needs a multiply per test instead of a division
    ct, st = math.cos(th), math.sin(th)
    ns = spans.shape[0]
    for m in range(ns):
        lo, hi = spans[m, 0], spans[m, 1]
        b_, c_, s_, x_, y_ = buf[lo:hi], rc[lo:hi], rs[lo:hi], dxs[lo:hi], dys[lo:hi]
        for k in range(hi - lo):
            b_[k] = 0.0
            x_[k] = c_[k] * ct - s_[k] * st
            y_[k] = s_[k] * ct + c_[k] * st
    if grid[3] * grid[4] == 1:
        m_ = segs.shape[0]
        nb = todo.shape[0] - 6 * m_
        cand = todo[nb : nb + m_]
        ng = grid[7].shape[0] - 1
        for g in range(ng):
            cand[g] = g
        hit_chains(
            x,
            y,
            th,
            ct,
            st,
            segs,
            (grid[7], grid[8]),
            cand,
            ng,
            fan,
            a0,
            step,
            spans,
            buf,
            dxs,
            dys,
            todo[nb + m_ : nb + 5 * m_],
            todo[nb + 5 * m_ :].view(np.float64),
        )
    else:
        _cast_grid(x, y, th, ct, st, segs, grid, fan, a0, step, spans, max_range, buf, dxs, dys, stamp, todo)
    for m in range(ns):
        r_ = buf[spans[m, 0] : spans[m, 1]]
        for k in range(r_.shape[0]):
            r_[k] = min(1.0 / r_[k], max_range)  # 1/0 = inf: no hit
