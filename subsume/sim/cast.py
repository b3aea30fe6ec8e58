"""Ray casting for the laser: every ray of one robot against a world's segments, compiled.

For each segment the kernel finds the rays whose angle falls between the segment's two end
points (plus 1e-12 rad of margin each side, so a ray through a vertex hits it) and
intersects only those, keeping 1/t so the inner loop is a multiply and a max that LLVM
vectorizes; the nearest hit is the largest 1/t. :func:`cast_rays` runs that test over every
segment (a world with few segments) or only over the segments that the world's
:class:`~subsume.sim.geometry.SegmentGrid` cannot rule out (:func:`_cast_grid`): the max of
1/t does not depend on the order, so both give the same readings, bit for bit.

A segment seen exactly edge-on (the robot on its line, to rounding) is skipped: a
zero-thickness segment has nothing to cross end-on, and the formula would divide rounding
by rounding (issue 11: a reading 0.25 m short). A polygon's edge seen end-on still shows
through its neighbours' shared vertex.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["cast_rays", "wrap_angle"]

_TWO_PI = 2.0 * math.pi


@njit(inline="always", cache=True)
def wrap_angle(a: float) -> float:
    """Angle in [-pi, pi)."""
    return a - _TWO_PI * math.floor((a + math.pi) / _TWO_PI)


_WEDGE_MARGIN = 1e-12  # rad: rays this close outside a segment's end still test it (hit error < 1e-11 m)


# Loops below run over slices from 0 so numba can drop negative-index wraparound and
# LLVM vectorizes them (4x faster than ``for i in range(i0, i1)`` on the arrays themselves).


_EDGE_ON2 = 1e-20  # sin^2 of the angle under which a segment is seen: below it, seen edge-on
_RING_SAFETY = 1e-9  # m: a ray is done once its hit is this much nearer than every cell not yet visited


@njit(inline="always", cache=True)
def _hit_segment(x: float, y: float, th: float, ax: float, ay: float, bx: float, by: float, a0: float, step: float,
                 spans: np.ndarray, buf: np.ndarray, dxs: np.ndarray, dys: np.ndarray) -> None:
    """buf[k] = max(buf[k], 1/t) for the rays of the spans that the segment a-b can meet."""
    ns = spans.shape[0]
    wx, wy = ax - x, ay - y
    ex, ey = bx - ax, by - ay
    cwe = wx * ey - wy * ex
    if cwe * cwe <= _EDGE_ON2 * ((wx * wx + wy * wy) * (ex * ex + ey * ey)):
        # the robot is on the segment's line (to rounding): seen edge-on, a zero-thickness
        # segment has nothing to cross; the formula below would divide rounding by rounding
        return
    inv = 1.0 / cwe
    # a segment not through the robot is seen under less than pi: the rays whose angle
    # lies between its ends' angles are exactly the rays that hit it, at t = cwe / (d x e)
    ang_a = math.atan2(wy, wx) - th
    diff = wrap_angle(math.atan2(by - y, bx - x) - th - ang_a)
    if diff >= 0.0:
        low, span = ang_a, diff
    else:
        low, span = ang_a + diff, -diff
    low = wrap_angle(low)
    for shift in (0.0, -_TWO_PI):
        if shift != 0.0 and low + span + _WEDGE_MARGIN - _TWO_PI < a0:
            break  # the wedge does not wrap onto the first rays: w1 <= 0 below
        w0 = int(math.ceil((low + shift - _WEDGE_MARGIN - a0) / step))
        w1 = int(math.floor((low + shift + span + _WEDGE_MARGIN - a0) / step)) + 1
        for m in range(ns):
            i0, i1 = max(w0, spans[m, 0]), min(w1, spans[m, 1])
            if i1 <= i0:
                continue
            bb, dx, dy = buf[i0:i1], dxs[i0:i1], dys[i0:i1]
            for k in range(i1 - i0):
                bb[k] = max(bb[k], (dx[k] * ey - dy[k] * ex) * inv)


@njit(inline="always", cache=True)
def _grid_cell(c: int, x: float, y: float, th: float, segs: np.ndarray, cstart: np.ndarray, citems: np.ndarray,
               a0: float, step: float, spans: np.ndarray, buf: np.ndarray, dxs: np.ndarray, dys: np.ndarray,
               stamp: np.ndarray, sid: int) -> None:
    for q in range(cstart[c], cstart[c + 1]):
        j = citems[q]
        if stamp[j] == sid:
            continue  # a segment listed in several cells is tested once (max is idempotent anyway)
        stamp[j] = sid
        _hit_segment(x, y, th, segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3], a0, step, spans, buf, dxs, dys)


_FULL_RINGS = 2      # rings of cells tested whole; beyond, only the cells the unresolved rays cross
_INSET = 1e-9       # m: the ends of a ray's path in a ring are taken this far inside it
_RUN_ANGLE = 0.5     # rad: a run of unresolved rays is walked as one cone at most this wide


@njit(inline="always", cache=True)
def _perimeter(px: float, py: float, ox: float, oy: float, cs: float, cx: int, cy: int, r: int) -> int:
    """Index (counter-clockwise from cell (r, -r)) of the ring-r cell nearest the point p."""
    i = int(math.floor((px - ox) / cs)) - cx
    j = int(math.floor((py - oy) / cs)) - cy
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
def _exit(x: float, y: float, ux: float, uy: float, x0: float, x1: float, y0: float, y1: float) -> float:
    """Distance along unit u from (x, y), inside the box, to the box's boundary."""
    tx = (x1 - x) / ux if ux > 0.0 else ((x0 - x) / ux if ux < 0.0 else math.inf)
    ty = (y1 - y) / uy if uy > 0.0 else ((y0 - y) / uy if uy < 0.0 else math.inf)
    return min(tx, ty)


@njit(inline="always", cache=True)
def _ring_spot(k: int, x: float, y: float, dxs: np.ndarray, dys: np.ndarray, ox: float, oy: float, cs: float,
               cx: int, cy: int, r: int) -> tuple[int, int]:
    """Perimeter indices of ray k's entry into and exit from ring r."""
    ux, uy = dxs[k], dys[k]
    ti = _exit(x, y, ux, uy, ox + (cx - r + 1) * cs, ox + (cx + r) * cs, oy + (cy - r + 1) * cs, oy + (cy + r) * cs)
    to = _exit(x, y, ux, uy, ox + (cx - r) * cs, ox + (cx + r + 1) * cs, oy + (cy - r) * cs, oy + (cy + r + 1) * cs)
    # just inside the ring at both ends, so rounding cannot put either end in a neighbour ring
    d = min(_INSET, 0.25 * (to - ti))
    ti, to = max(ti + d, 0.0), max(to - d, 0.0)
    return (_perimeter(x + ti * ux, y + ti * uy, ox, oy, cs, cx, cy, r),
            _perimeter(x + to * ux, y + to * uy, ox, oy, cs, cx, cy, r))


@njit(cache=True, error_model="numpy")
def _cast_grid(x: float, y: float, th: float, segs: np.ndarray, grid, a0: float, step: float, spans: np.ndarray,
               max_range: float, buf: np.ndarray, dxs: np.ndarray, dys: np.ndarray, stamp: np.ndarray) -> None:
    """The flat loop's 1/t maxima, testing only segments in cells that unresolved rays can reach.

    Rings of cells around the robot's cell, nearest first. A ray is resolved once its nearest
    hit is nearer than anything outside the rings done so far: no segment left could raise its
    1/t, so its reading is the flat loop's, bit for bit (max does not depend on the order).
    Beyond the first rings only the cells crossed by the cones of the unresolved rays are
    walked so a long ray costs about its own path of cells.
    """
    ox, oy, cs, nx, ny, cstart, citems = grid
    sid = stamp[stamp.shape[0] - 1] + 1
    stamp[stamp.shape[0] - 1] = sid
    cx, cy = int(math.floor((x - ox) / cs)), int(math.floor((y - oy) / cs))
    rmax = max(max(abs(cx), abs(nx - 1 - cx)), max(abs(cy), abs(ny - 1 - cy)))
    ns = spans.shape[0]
    todo = np.empty(buf.shape[0], np.int64)  # unresolved rays, ascending
    nt = 0
    for m in range(ns):
        for k in range(spans[m, 0], spans[m, 1]):
            todo[nt] = k
            nt += 1
    for r in range(rmax + 1):
        if r > 0:
            # anything not tested yet lies outside the square of rings < r
            dlow = min(min(x - (ox + (cx - r + 1) * cs), ox + (cx + r) * cs - x),
                       min(y - (oy + (cy - r + 1) * cs), oy + (cy + r) * cs - y)) - _RING_SAFETY
            if dlow >= max_range:
                break  # readings are clipped at max_range: farther segments change nothing
            n2 = 0
            for q in range(nt):
                k = todo[q]
                if not buf[k] * dlow > 1.0:
                    todo[n2] = k
                    n2 += 1
            nt = n2
            if nt == 0:
                break
        if r <= _FULL_RINGS:
            for cj in range(max(cy - r, 0), min(cy + r, ny - 1) + 1):
                if cj == cy - r or cj == cy + r:
                    for ci in range(max(cx - r, 0), min(cx + r, nx - 1) + 1):
                        _grid_cell(cj * nx + ci, x, y, th, segs, cstart, citems, a0, step, spans, buf, dxs, dys,
                                   stamp, sid)
                else:
                    if 0 <= cx - r < nx:
                        _grid_cell(cj * nx + cx - r, x, y, th, segs, cstart, citems, a0, step, spans, buf, dxs, dys,
                                   stamp, sid)
                    if 0 <= cx + r < nx:
                        _grid_cell(cj * nx + cx + r, x, y, th, segs, cstart, citems, a0, step, spans, buf, dxs, dys,
                                   stamp, sid)
            continue
        per = 8 * r
        q = 0
        while q < nt:
            k0 = todo[q]
            q1 = q
            while q1 + 1 < nt and todo[q1 + 1] == todo[q1] + 1 and (todo[q1 + 1] - k0) * step <= _RUN_ANGLE:
                q1 += 1
            k1 = todo[q1]
            q = q1 + 1
            s0i, s0o = _ring_spot(k0, x, y, dxs, dys, ox, oy, cs, cx, cy, r)
            s1i, s1o = _ring_spot(k1, x, y, dxs, dys, ox, oy, cs, cx, cy, r)
            # the cone's first and last perimeter cells (counter-clockwise)
            # (no margin cell needed: a cell lists every segment within its half diagonal of its
            # centre, so a segment near a cell's edge is listed in the cells on both sides)
            p0 = s0i if (s0o - s0i) % per <= 4 * r else s0o
            p1 = s1o if (s1o - s1i) % per <= 4 * r else s1i
            length = (p1 - p0) % per
            if length > 6 * r:  # a cone is under 0.5 rad: this is rounding across p0 == p1 + 1
                length = per - 1
            for d in range(length + 1):
                p = (p0 + d) % per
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
                    _grid_cell(cj * nx + ci, x, y, th, segs, cstart, citems, a0, step, spans, buf, dxs, dys,
                               stamp, sid)


@njit(cache=True, error_model="numpy")
def cast_rays(x: float, y: float, th: float, segs: np.ndarray, grid, rc: np.ndarray, rs: np.ndarray, a0: float,
              step: float, spans: np.ndarray, max_range: float, buf: np.ndarray, dxs: np.ndarray,
              dys: np.ndarray, stamp: np.ndarray) -> None:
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
    ox, oy, cs, nx, ny, cstart, citems = grid
    if nx * ny == 1:
        for j in range(segs.shape[0]):
            _hit_segment(x, y, th, segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3], a0, step, spans, buf, dxs, dys)
    else:
        _cast_grid(x, y, th, segs, grid, a0, step, spans, max_range, buf, dxs, dys, stamp)
    for m in range(ns):
        r_ = buf[spans[m, 0]:spans[m, 1]]
        for k in range(r_.shape[0]):
            r_[k] = min(1.0 / r_[k], max_range)  # 1/0 = inf: no hit
