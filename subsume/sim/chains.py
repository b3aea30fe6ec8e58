"""The ray tests of the laser's caster: which rays each segment of a chain can hit, and where.

:func:`ray_fan` builds a robot model's table of ray pseudo-angles; :func:`hit_chains`
intersects a batch of chains (runs of segments that continue each other) with the rays
between each segment's ends, keeping the nearest hit per ray as 1/t. The caster
(:mod:`subsume.sim.cast`) decides which chains to test: every one, or those the world's grid
cannot rule out.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from subsume.sim.geometry import wrap_angle

__all__ = ["RING_SAFETY", "hit_chains", "ray_fan"]

_TWO_PI = 2.0 * math.pi


_WEDGE_MARGIN = 1e-12  # rad: rays this close outside a segment's end still test it (hit error < 1e-11 m)


# Loops below run over slices from 0 so numba can drop negative-index wraparound and
# LLVM vectorizes them (4x faster than ``for i in range(i0, i1)`` on the arrays themselves).


_EDGE_ON2 = 1e-20  # sin^2 of the angle under which a segment is seen: below it, seen edge-on
RING_SAFETY = 1e-9  # m: a ray is done once its hit is this much nearer than every cell not yet visited


_GUARD = 1e-10  # pseudo-angle units (<= rad): a segment end this near a ray's direction takes the atan2 path
_BUCKET_PAD = 1e-9  # each bucket of the ray table also claims the rays this near its edges


@njit(inline="always", cache=True)
def _pseudo(u: float, v: float) -> float:
    """A pseudo-angle of (u, v) in (-2, 2]: increasing with the angle, slope between 1/2 and 1.

    (0, 0) gives a finite value (the laser meets it only for an end at the robot, which is
    edge-on and not used)."""
    s = abs(u) + abs(v)
    q = u / (s if s > 0.0 else 1.0)
    return 1.0 - q if v >= 0.0 else q - 1.0


def ray_fan(rc: np.ndarray, rs: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """The table that turns a segment end's pseudo-angle into a ray index, built once per robot model.

    Buckets of equal pseudo-angle, narrower than the rays' spacing, each with the one ray
    inside it (padded by _BUCKET_PAD; +inf if none) and how many rays lie below that ray
    (or below the bucket). A scale of 0 means the fan does not suit the table (it reaches
    round to the back, or the rays are too dense) and every window takes the atan2 path.
    """
    u, v = np.asarray(rc, np.float64), np.asarray(rs, np.float64)
    s = np.abs(u) + np.abs(v)
    pk = np.where(v >= 0.0, 1.0 - u / s, u / s - 1.0)
    gaps = np.diff(pk)
    width = 0.9 * float(gaps.min()) - 2 * _BUCKET_PAD if len(pk) > 1 else 0.5
    nb = int(math.ceil(4.0 / width)) + 1 if width > 0.0 else 0
    if len(pk) == 0 or width <= 0.0 or nb > 1 << 18 or pk[0] <= -2.0 + 1e-3 or pk[-1] >= 2.0 - 1e-3:
        return np.full(1, np.inf), np.zeros(1, np.int64), 0.0
    lo = -2.0 + np.arange(nb) * width
    k = np.searchsorted(pk, lo - _BUCKET_PAD, side="left")  # first ray at or above the padded bucket
    inside = (k < len(pk)) & (pk[np.minimum(k, len(pk) - 1)] <= lo + width + _BUCKET_PAD)
    ray = np.where(inside, pk[np.minimum(k, len(pk) - 1)], np.inf)
    below = np.where(inside, k, np.searchsorted(pk, lo, side="left"))
    return ray, below.astype(np.int64), 1.0 / width


@njit(inline="always", cache=True)
def _rank(p: float, ray: np.ndarray, below: np.ndarray, scale: float) -> tuple[int, bool]:
    """(how many rays have a pseudo-angle below p, whether a ray is within _GUARD of p)."""
    i = min(max(int((p + 2.0) * scale), 0), ray.shape[0] - 1)
    r = ray[i]
    return below[i] + (1 if r < p else 0), abs(p - r) < _GUARD


# what a segment needs, from _window: nothing (seen edge-on, or a back face), the rays of one
# window, of a window across the back of the robot, or the exact atan2 window
_SKIP, _PLAIN, _WRAP, _EXACT = 0, 1, 2, 3


@njit(inline="always", cache=True)
def _end(
    x: float, y: float, ct: float, st: float, px: float, py: float, ray: np.ndarray, below: np.ndarray, scale: float
) -> tuple[float, int, bool]:
    """(pseudo-angle, rank, near) of the segment end p in the robot's frame (see _rank)."""
    wx, wy = px - x, py - y
    p = _pseudo(wx * ct + wy * st, wy * ct - wx * st)
    r, near = _rank(p, ray, below, scale)
    return p, r, near


@njit(inline="always", cache=True)
def _window(
    x: float,
    y: float,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    side: float,
    pa: float,
    ra: int,
    na: bool,
    pb: float,
    rb: int,
    nb: bool,
    scale: float,
) -> tuple[int, int, int, float]:
    """(what, w0, w1, 1/cwe) for the segment a-b, its ends from _end: which rays it can meet (see _SKIP...).

    Written without branches (selects): the segments of a ring go through this in one loop,
    and a mispredicted branch costs more than the sums."""
    wx, wy = ax - x, ay - y
    ex, ey = bx - ax, by - ay
    cwe = wx * ey - wy * ex
    # the robot on the segment's line (to rounding): seen edge-on, a zero-thickness segment
    # has nothing to cross; the formula would divide rounding by rounding
    edge = cwe * cwe <= _EDGE_ON2 * ((wx * wx + wy * wy) * (ex * ex + ey * ey))
    # a segment not through the robot is seen under less than pi: the rays whose angle lies
    # between its ends' angles are exactly the rays that hit it, at t = cwe / (d x e). The
    # window comes from the ends' pseudo-angles in the robot's frame: where no ray is within
    # _GUARD of an end, every ray falls clearly in or out, so it is the window the angles
    # give (their 1e-12 margin and rounding are far smaller); otherwise _EXACT
    ccw = cwe > 0.0  # b lies counter-clockwise of a
    plo = pa if ccw else pb
    phi = pb if ccw else pa
    w0 = ra if ccw else rb
    w1 = rb if ccw else ra
    # a back face (side * cwe > 0, see World.segment_sides) is seen from its polygon's inside:
    # every ray that meets it met a nearer edge of the polygon first; only a ray near one of
    # its ends (a silhouette vertex, where both hits are one point) can tie, and is tested
    what = _EXACT if (na or nb or scale <= 0.0) else (_SKIP if side * cwe > 0.0 else (_PLAIN if plo <= phi else _WRAP))
    return (_SKIP if edge else what), w0, w1, 1.0 / (cwe if cwe != 0.0 else 1.0)


@njit(inline="always", cache=True)
def _exact_windows(
    x: float, y: float, th: float, ax: float, ay: float, bx: float, by: float, a0: float, step: float
) -> tuple[int, int, int, int]:
    """The segment's rays from its ends' exact angles, with _WEDGE_MARGIN each side: up to two
    windows [w0, w1) (the second when the wedge wraps round onto the first rays, else empty)."""
    ang_a = math.atan2(ay - y, ax - x) - th
    diff = wrap_angle(math.atan2(by - y, bx - x) - th - ang_a)
    if diff >= 0.0:
        low, span = ang_a, diff
    else:
        low, span = ang_a + diff, -diff
    low = wrap_angle(low)
    w0 = int(math.ceil((low - _WEDGE_MARGIN - a0) / step))
    w1 = int(math.floor((low + span + _WEDGE_MARGIN - a0) / step)) + 1
    if low + span + _WEDGE_MARGIN - _TWO_PI < a0:
        return w0, w1, 0, 0  # the wedge does not wrap onto the first rays
    return (
        w0,
        w1,
        int(math.ceil((low - _TWO_PI - _WEDGE_MARGIN - a0) / step)),
        int(math.floor((low - _TWO_PI + span + _WEDGE_MARGIN - a0) / step)) + 1,
    )


@njit(inline="always", cache=True)
def hit_chains(
    x: float,
    y: float,
    th: float,
    ct: float,
    st: float,
    segs: np.ndarray,
    chains,
    cand: np.ndarray,
    nc: int,
    fan,
    a0: float,
    step: float,
    spans: np.ndarray,
    buf: np.ndarray,
    dxs: np.ndarray,
    dys: np.ndarray,
    work: np.ndarray,
    winv: np.ndarray,
) -> None:
    """buf[k] = max(buf[k], 1/t) over the segments of the chains cand[:nc], for the rays of the spans.

    Two passes: every segment's window (_window; a vertex that two segments of a chain
    share is found once), keeping only those with rays to test, then the rays of each.
    ``work`` (4 * segments ints) and ``winv`` (segments) are scratch."""
    ray, below, scale = fan
    gstart, gclosed = chains
    n = 0
    for q in range(nc):
        g = cand[q]
        s, e = gstart[g], gstart[g + 1]
        ax, ay = segs[s, 0], segs[s, 1]
        pa, ra, na = _end(x, y, ct, st, ax, ay, ray, below, scale)
        p0, r0, n0 = pa, ra, na
        for j in range(s, e):
            bx, by = segs[j, 2], segs[j, 3]
            # the chain's segments continue each other bit for bit: b is the next one's a
            if j == e - 1 and gclosed[g] != 0:
                pb, rb, nb = p0, r0, n0
            else:
                pb, rb, nb = _end(x, y, ct, st, bx, by, ray, below, scale)
            what, w0, w1, inv = _window(x, y, ax, ay, bx, by, segs[j, 4], pa, ra, na, pb, rb, nb, scale)
            work[4 * n], work[4 * n + 1], work[4 * n + 2], work[4 * n + 3] = j, what, w0, w1
            winv[n] = inv
            n += 1 if what != _SKIP else 0
            ax, ay, pa, ra, na = bx, by, pb, rb, nb
    nr = buf.shape[0]
    for q in range(n):
        j, what, w0, w1, inv = work[4 * q], work[4 * q + 1], work[4 * q + 2], work[4 * q + 3], winv[q]
        ax, ay, bx, by = segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3]
        ex, ey = bx - ax, by - ay
        if what == _PLAIN:
            v0, v1 = 0, 0
        elif what == _WRAP:  # the segment spans the back of the robot
            w0, w1, v0, v1 = w0, nr, 0, w1
        else:
            w0, w1, v0, v1 = _exact_windows(x, y, th, ax, ay, bx, by, a0, step)
        # the ray loop is written out here: as an inlined function it cost a reference count
        # update of each array it took, per segment (numba did not prune them)
        for part in range(2):
            p0, p1 = (w0, w1) if part == 0 else (v0, v1)
            for m in range(spans.shape[0]):
                i0, i1 = max(p0, spans[m, 0]), min(p1, spans[m, 1])
                if i1 <= i0:
                    continue
                bb, dx, dy = buf[i0:i1], dxs[i0:i1], dys[i0:i1]
                for k in range(i1 - i0):
                    # "+ 0.0" keeps LLVM from turning the max into a masked store (slow on AMD:
                    # 2-3x on a long window); buf starts at +0.0 and only ever takes a larger v,
                    # so it never holds -0.0 or NaN and b + 0.0 is b, bit for bit
                    b = bb[k] + 0.0
                    v = (dx[k] * ey - dy[k] * ex) * inv
                    bb[k] = v if v > b else b
