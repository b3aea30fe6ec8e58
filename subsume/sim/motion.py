"""Motion: one tick's motor commands carried out for B robots of one model in one world.

Turns are in place (a circle cannot collide by turning). A translation is swept as a
circle of the robot's diameter, all in compiled code: the world's
:class:`~subsume.sim.geometry.SegmentGrid` gives the segments near the swept path, a
segment farther than the radius from the path is skipped, and each other one is asked for
the first contact with Chipmunk's segment query (:func:`subsume.sim.contact.sweep_alpha`,
pymunk's answer bit for bit). The robot stops at the earliest contact (1e-9 m short of it)
and counts a hit. A robot whose start touches a segment is free to move away from it or
along it (the query alone reports contact at alpha 0 whatever the direction). Advance and
turn noise are keyed by (seed, tick), so a robot moves the same alone or in any batch."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numba import njit

from subsume.sim.contact import NO_HIT, sweep_alpha
from subsume.sim.crew import Crew, claim, enter, leave, new_ctrl, share
from subsume.sim.geometry import pt_seg_d2, segment_grid, wrap_angle
from subsume.sim.laser import as_ticks, entry_point
from subsume.sim.noise import (
    GAUSS_KNOTS,
    STREAM_ADVANCE,
    STREAM_TURN,
    draw,
    tick_key,
    word32,
)
from subsume.sim.robot import Robot
from subsume.sim.world import World

__all__ = ["Motion"]

FREE_MARGIN = 1e-9  # m: a segment this much farther than the radius from the path is skipped
_CHUNK = 16  # robots a crew's thread claims at a time
BACKOFF = 1e-9  # m: a stopped robot stays this far short of contact (never starts inside a shape)


@njit(inline="always", cache=True)
def _seg_seg_d2(x1: float, y1: float, x2: float, y2: float, ax: float, ay: float, bx: float, by: float) -> float:
    d1 = (bx - ax) * (y1 - ay) - (by - ay) * (x1 - ax)
    d2 = (bx - ax) * (y2 - ay) - (by - ay) * (x2 - ax)
    d3 = (x2 - x1) * (ay - y1) - (y2 - y1) * (ax - x1)
    d4 = (x2 - x1) * (by - y1) - (y2 - y1) * (bx - x1)
    if ((d1 > 0.0 and d2 < 0.0) or (d1 < 0.0 and d2 > 0.0)) and ((d3 > 0.0 and d4 < 0.0) or (d3 < 0.0 and d4 > 0.0)):
        return 0.0
    return min(
        min(pt_seg_d2(x1, y1, ax, ay, bx, by), pt_seg_d2(x2, y2, ax, ay, bx, by)),
        min(pt_seg_d2(ax, ay, x1, y1, x2, y2), pt_seg_d2(bx, by, x1, y1, x2, y2)),
    )


@njit(cache=True, error_model="numpy")
def _contact(
    x: float,
    y: float,
    ex: float,
    ey: float,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    radius: float,
    lim: float,
    touch: float,
    best: float,
) -> float:
    """The earlier of ``best`` and segment a-b's first contact with the move (inf: none)."""
    if _seg_seg_d2(x, y, ex, ey, ax, ay, bx, by) > lim:
        return best
    if pt_seg_d2(x, y, ax, ay, bx, by) <= touch:
        # the start touches this segment (the query reports contact at alpha 0 whatever the
        # direction): distance to a segment is convex along the move, so a move whose start
        # does not head towards the nearest point never gets closer, and cannot be stopped by it
        ux, uy = bx - ax, by - ay
        l2 = ux * ux + uy * uy
        t = 0.0
        if l2 > 0.0:
            t = min(max(((x - ax) * ux + (y - ay) * uy) / l2, 0.0), 1.0)
        nx_, ny_ = x - (ax + t * ux), y - (ay + t * uy)
        if (nx_ != 0.0 or ny_ != 0.0) and (ex - x) * nx_ + (ey - y) * ny_ >= 0.0:
            return best
    return min(best, sweep_alpha(ax, ay, bx, by, x, y, ex, ey, radius))


@njit(cache=True, error_model="numpy")
def _first_contact(
    x: float, y: float, ex: float, ey: float, segs: np.ndarray, grid, radius: float, stamp: np.ndarray
) -> float:
    """Fraction of the move at which a circle of ``radius`` swept from (x, y) to (ex, ey) first touches a segment.

    ``inf`` if it never does. Only the segments the grid lists near the path are asked
    (each once: ``stamp`` marks them, its last entry is the current mark)."""
    lim = (radius + FREE_MARGIN) * (radius + FREE_MARGIN)
    touch = radius * radius
    ox, oy, cs, gnx, gny, cstart, citems = grid
    best = NO_HIT
    if gnx * gny == 1:
        for j in range(segs.shape[0]):
            best = _contact(x, y, ex, ey, segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3], radius, lim, touch, best)
        return best
    sid = stamp[stamp.shape[0] - 1] + 1
    stamp[stamp.shape[0] - 1] = sid
    pad = radius + 2.0 * FREE_MARGIN
    i0 = max(int(math.floor((min(x, ex) - pad - ox) / cs)), 0)
    i1 = min(int(math.floor((max(x, ex) + pad - ox) / cs)), gnx - 1)
    j0 = max(int(math.floor((min(y, ey) - pad - oy) / cs)), 0)
    j1 = min(int(math.floor((max(y, ey) + pad - oy) / cs)), gny - 1)
    for cj in range(j0, j1 + 1):
        for ci in range(i0, i1 + 1):
            c = cj * gnx + ci
            for q in range(cstart[c], cstart[c + 1]):
                j = citems[q]
                if stamp[j] != sid:
                    stamp[j] = sid
                    best = _contact(
                        x, y, ex, ey, segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3], radius, lim, touch, best
                    )
    return best


# nogil: with a Crew, several threads run this at once, each claiming chunks of robots
@njit(cache=True, nogil=True, error_model="numpy")
def _move(
    rows,
    ctrl,
    chunk,
    poses,
    seeds,
    ticks,
    dirs,
    mags,
    valids,
    adv,
    turn,
    adv_kind,
    adv_scale,
    turn_kind,
    turn_scale,
    knots,
    segs,
    grid,
    radius,
    hit,
    back,
    stamp,
    lead,
):  # pragma: no cover - compiled
    # the loop body is written out here, not in an inlined function: numba's inlining
    # keeps a reference count update per array argument per robot (~80 ns a robot)
    enter(ctrl, lead)
    n = rows.shape[0]
    lo = claim(ctrl, chunk)
    while lo < n:
        for r in range(lo, min(lo + chunk, n)):
            b = rows[r]
            hit[b] = False
            back[b] = False
            m = mags[b]
            if not valids[b] or m == 0:
                continue
            key = tick_key(seeds[b], np.uint64(ticks[b] if ticks.shape[0] > 1 else ticks[0]))
            d = dirs[b]
            if d == 1 or d == 2:
                a = turn[m] + draw(turn_kind, turn_scale, word32(key, np.uint64(STREAM_TURN), np.uint64(0)), knots)
                poses[b, 2] = wrap_angle(poses[b, 2] + a if d == 1 else poses[b, 2] - a)
                continue
            v = word32(key, np.uint64(STREAM_ADVANCE), np.uint64(0))
            dist = max(adv[m] + draw(adv_kind, adv_scale, v, knots), 0.0)
            if d == 3:
                dist = -dist
                back[b] = True
            if dist == 0.0:
                continue  # a calibration may map a magnitude to no movement
            x, y, th = poses[b, 0], poses[b, 1], poses[b, 2]
            ex, ey = x + dist * math.cos(th), y + dist * math.sin(th)
            a = _first_contact(x, y, ex, ey, segs, grid, radius, stamp)
            if a == NO_HIT:
                poses[b, 0], poses[b, 1] = ex, ey
            else:
                # stop just short of contact: a robot starting inside a shape could not leave it
                f = max(a - BACKOFF / math.hypot(ex - x, ey - y), 0.0)
                poses[b, 0], poses[b, 1] = x + f * (ex - x), y + f * (ey - y)
                hit[b] = True
        lo = claim(ctrl, chunk)
    leave(ctrl, lead)


class Motion:
    """Moves robots of one model in one world (compiled: the grid, then the contact query)."""

    def __init__(self, world: World, robot: Robot):
        self.world, self.robot = world, robot
        self.segs = np.ascontiguousarray(world.segments, dtype=np.float64)
        self.grid = segment_grid(self.segs).arrays()
        self._stamps: list[np.ndarray] = []  # per thread: which segments a move has tested
        self.adv = np.asarray(robot.advance, np.float64)
        an, tn = robot.advance_noise, robot.turn_noise
        self._noise = (an.code, an.scale, tn.code, tn.scale)
        self.turn = np.asarray(robot.turn, np.float64)
        self._hit = np.zeros(0, bool)
        self._back = np.zeros(0, bool)

    def _args(
        self,
        rows: np.ndarray,
        ctrl: np.ndarray,
        chunk: int,
        poses: np.ndarray,
        seeds: np.ndarray,
        ticks: np.ndarray,
        dirs: np.ndarray,
        mags: np.ndarray,
        valids: np.ndarray,
        noise: bool,
        hit: np.ndarray,
        back: np.ndarray,
    ) -> tuple:
        """The move kernel's arguments but a thread's segment stamps (``self._stamp(i)``) and ``lead``."""
        ak, asc, tk, tsc = self._noise if noise else (0, 0.0, 0, 0.0)
        return (
            rows,
            ctrl,
            chunk,
            poses,
            seeds,
            ticks,
            dirs,
            mags,
            valids,
            self.adv,
            self.turn,
            ak,
            asc,
            tk,
            tsc,
            GAUSS_KNOTS,
            self.segs,
            self.grid,
            self.robot.radius,
            hit,
            back,
        )

    def _stamp(self, thread: int) -> np.ndarray:
        while len(self._stamps) <= thread:
            self._stamps.append(np.zeros(len(self.segs) + 1, np.int64))
        return self._stamps[thread]

    def single(
        self,
        poses: np.ndarray,
        seeds: np.ndarray,
        ticks: np.ndarray,
        dirs: np.ndarray,
        mags: np.ndarray,
        valids: np.ndarray,
        noise: bool = True,
    ) -> Callable[[], tuple[bool, bool]]:
        """``step() -> (hit, back)``: one robot's move, the same as ``move`` on these (1,) arrays.

        The arrays are read at every call (set the command and tick in them first); the
        kernel's arguments are built once and it is called without numba's type dispatch,
        which is most of a lone robot's cost.
        """
        hit, back, ctrl = np.zeros(1, bool), np.zeros(1, bool), new_ctrl()
        args = self._args(np.zeros(1, np.int64), ctrl, 1, poses, seeds, ticks, dirs, mags, valids, noise, hit, back) + (
            self._stamp(0),
            True,
        )
        kernel = entry_point(_move, args)

        def step() -> tuple[bool, bool]:
            ctrl[0] = 0
            kernel(*args)
            return bool(hit[0]), bool(back[0])

        return step

    def move(
        self,
        rows: np.ndarray,
        poses: np.ndarray,
        seeds: np.ndarray,
        tick: int | np.ndarray,
        dirs: np.ndarray,
        mags: np.ndarray,
        valids: np.ndarray,
        noise: bool = True,
        crew: Crew | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Apply one tick's commands to ``poses`` in place for ``rows``; returns (hit, back) (B,) bools.

        ``tick`` is one tick for all robots or one per robot (B,). With a ``crew`` its threads
        share the robots (the moves do not change).
        """
        b = poses.shape[0]
        if self._hit.shape[0] != b:
            self._hit, self._back = np.zeros(b, bool), np.zeros(b, bool)
        self._hit[:] = False
        self._back[:] = False
        rows = np.ascontiguousarray(rows, dtype=np.int64)
        ticks, dirs = as_ticks(tick), np.asarray(dirs, np.int64)
        mags, valids = np.asarray(mags, np.int64), np.asarray(valids, np.bool_)
        share(
            crew,
            _move,
            len(rows),
            _CHUNK,
            lambda ctrl, chunk: self._args(
                rows, ctrl, chunk, poses, seeds, ticks, dirs, mags, valids, noise, self._hit, self._back
            ),
            lambda i: (self._stamp(i),),
        )
        return self._hit.copy(), self._back.copy()
