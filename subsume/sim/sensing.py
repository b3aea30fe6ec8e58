"""The laser's compiled sensing: each robot's rays cast, noised and reduced to its input bits.

:func:`sense_rows` is the kernel :class:`subsume.sim.laser.Laser` runs (alone or shared by a
:class:`~subsume.sim.crew.Crew`'s threads, ``SENSE_CHUNK`` robots at a time): per robot it casts
the wanted spans of rays (:func:`subsume.sim.cast.cast_rays`), adds the range noise of its
(seed, tick), and computes the mean-region and goal bits. :func:`visit_order` orders the robots
along a Hilbert curve over the grid, so neighbours share cached segments.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from subsume.sim.cast import cast_rays, scratch_size
from subsume.sim.crew import claim, enter, leave
from subsume.sim.geometry import wrap_angle
from subsume.sim.noise import GAUSSIAN, STREAM_RANGE, UNIFORM, gauss32, splitmix64, tick_key, uniform32
from subsume.sim.robot_model import AT_GOAL, GOAL_LEFT, GOAL_RIGHT

__all__ = ["SENSE_CHUNK", "new_scratch", "sense_rows", "visit_order"]


@njit(cache=True, error_model="numpy")
def _add_noise(
    buf: np.ndarray,
    lo: int,
    hi: int,
    key: np.uint64,
    kind: int,
    scale: float,
    max_range: float,
    knots: np.ndarray,
    hbuf: np.ndarray,
    nbuf: np.ndarray,
) -> None:
    # three passes: the hashes (64 bits = draws 2p and 2p+1, vectorized), the draws (the
    # Gaussian's table lookups keep that loop scalar), then adding and clipping them
    # (vectorized; in the draws' loop it made that loop a third slower)
    stream = np.uint64(STREAM_RANGE) << np.uint64(32)
    p0 = lo >> 1
    npairs = ((hi + 1) >> 1) - p0
    h_ = hbuf[:npairs]
    for p in range(npairs):
        h_[p] = splitmix64(key ^ (stream | np.uint64(p0 + p)))
    n = hi - lo
    words = hbuf.view(np.uint32)[lo - 2 * p0 : lo - 2 * p0 + n]  # little-endian: draw 2p = low half
    d_ = nbuf[:n]
    if kind == GAUSSIAN:
        for k in range(n):
            d_[k] = gauss32(np.uint64(words[k]), knots)
    elif kind == UNIFORM:
        for k in range(n):
            d_[k] = 2.0 * uniform32(np.uint64(words[k])) - 1.0
    else:
        return
    b_ = buf[lo:hi]
    # "+ 0.0": see the ray loop of chains.hit_chains (a reading is never -0.0 or NaN, so r + 0.0 is r, bit for bit)
    for k in range(n):
        r = b_[k] + 0.0
        v = min(max(r + scale * d_[k], 0.0), max_range)
        b_[k] = v if r < max_range else r


@njit(inline="always", cache=True)
def _region_sum(buf: np.ndarray, start: int, count: int) -> float:
    # eight partial sums in a fixed order: deterministic, and not bound by the add latency
    a0 = a1 = a2 = a3 = a4 = a5 = a6 = a7 = 0.0
    r = buf[start : start + count]
    n8 = (count // 8) * 8
    for i in range(0, n8, 8):
        a0 += r[i]
        a1 += r[i + 1]
        a2 += r[i + 2]
        a3 += r[i + 3]
        a4 += r[i + 4]
        a5 += r[i + 5]
        a6 += r[i + 6]
        a7 += r[i + 7]
    for i in range(n8, count):
        a0 += r[i]
    return ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7))


@njit(cache=True)
def new_scratch(n_rays: int, n_spans: int, n_segments: int) -> tuple:
    """The sense kernel's work arrays: readings, ray directions, noise words, segment stamps, cast scratch, draws."""
    return (
        np.empty(n_rays),
        np.empty(n_rays),
        np.empty(n_rays),
        np.empty(n_rays // 2 + 2, np.uint64),
        np.zeros(n_segments + 1, np.int64),
        np.empty(scratch_size(n_rays, n_spans, n_segments), np.int64),
        np.empty(n_rays),
    )


@njit(inline="always", cache=True)
def _hilbert(side: int, i: int, j: int) -> int:
    """Index of cell (i, j) along a Hilbert curve over a side x side grid (side a power of 2)."""
    d = 0
    s = side >> 1
    while s > 0:
        ri = 1 if i & s else 0
        rj = 1 if j & s else 0
        d += s * s * ((3 * ri) ^ rj)
        if rj == 0:
            if ri == 1:
                i, j = side - 1 - i, side - 1 - j
            i, j = j, i
        s >>= 1
    return d


@njit(cache=True)
def visit_order(rows: np.ndarray, poses: np.ndarray, grid: tuple) -> np.ndarray:
    """``rows`` in the order their robots' cells come along a Hilbert curve over the grid.

    Robots near each other test mostly the same segments: cast one after another, those
    segments and cells are still in the L1 cache (at 2,000 segments ~7 % of the laser's
    time). Every robot's readings are its own, whatever the order."""
    ox, oy, cs, nx, ny = grid[0], grid[1], grid[2], grid[3], grid[4]
    n = rows.shape[0]
    if nx * ny == 1 or n < 3:
        return rows
    side = 1
    while side < max(nx, ny):
        side <<= 1
    keys = np.empty(n, np.int64)
    for r in range(n):
        b = rows[r]
        i = min(max(int(math.floor((poses[b, 0] - ox) / cs)), 0), nx - 1)
        j = min(max(int(math.floor((poses[b, 1] - oy) / cs)), 0), ny - 1)
        keys[r] = _hilbert(side, i, j)
    return rows[np.argsort(keys)]


# nogil: with a Crew, several threads run this at once, each claiming chunks of robots
@njit(cache=True, nogil=True, error_model="numpy")
def sense_rows(
    order,
    ctrl,
    chunk,
    poses,
    seeds,
    ticks,
    segs,
    grid,
    fan,
    rc,
    rs,
    a0,
    step,
    spans,
    max_range,
    noise_kind,
    noise_scale,
    knots,
    kinds,
    starts,
    counts,
    thresholds,
    want,
    goal,
    ahead,
    behind,
    rays_out,
    store_rays,
    bits_out,
    scratch,
    lead,
):  # pragma: no cover - compiled
    """Sense the robots ``order[i]``, ``chunk`` at a time from ``claim(ctrl, chunk)`` until none are left
    (``lead``: the calling thread; see :class:`~subsume.sim.crew.Crew`)."""
    enter(ctrl, lead)
    # one robot's sensing is written out in the loop: as an inlined function it cost a
    # reference count update per array argument per robot
    buf, dxs, dys, hbuf, stamp, todo, nbuf = scratch
    n = order.shape[0]
    lo = claim(ctrl, chunk)
    while lo < n:
        for r in range(lo, min(lo + chunk, n)):
            b = order[r]
            x, y, th = poses[b, 0], poses[b, 1], poses[b, 2]
            if spans.shape[0] > 0:
                cast_rays(x, y, th, segs, grid, fan, rc, rs, a0, step, spans, max_range, buf, dxs, dys, stamp, todo)
                key = tick_key(seeds[b], np.uint64(ticks[b] if ticks.shape[0] > 1 else ticks[0]))
                for m in range(spans.shape[0]):
                    s0, s1 = spans[m, 0], spans[m, 1]
                    if noise_kind != 0:
                        _add_noise(buf, s0, s1, key, noise_kind, noise_scale, max_range, knots, hbuf, nbuf)
                    if store_rays:
                        rays_out[b, s0:s1] = buf[s0:s1]
            # goal = (x, y, tolerance, has_goal)
            bearing = 0.0
            dist = math.inf
            if goal[3] != 0.0:
                gx, gy = goal[0] - x, goal[1] - y
                dist = math.sqrt(gx * gx + gy * gy)
                bearing = wrap_angle(math.atan2(gy, gx) - th)
            for k in range(kinds.shape[0]):
                if not want[k]:
                    continue
                kind = kinds[k]
                if kind == 0:
                    bits_out[b, k] = 1 if _region_sum(buf, starts[k], counts[k]) / counts[k] < thresholds[k] else 0
                elif kind == GOAL_LEFT:
                    bits_out[b, k] = 1 if goal[3] != 0.0 and (bearing > ahead or abs(bearing) > behind) else 0
                elif kind == GOAL_RIGHT:
                    bits_out[b, k] = 1 if goal[3] != 0.0 and (bearing < -ahead or abs(bearing) > behind) else 0
                elif kind == AT_GOAL:
                    bits_out[b, k] = 1 if dist <= goal[2] else 0
        lo = claim(ctrl, chunk)
    leave(ctrl, lead)


SENSE_CHUNK = 8  # robots a crew's thread claims at a time: 10-150 us of work, little left over at the end
