"""Motion: one tick's motor commands carried out for B robots of one model in one world.

Turns are in place (a circle cannot collide by turning). A translation is swept as a
circle of the robot's diameter: compiled code proves most moves free (the swept path
stays farther than the radius from every segment near it in the world's
:class:`~subsume.sim.geometry.SegmentGrid`); any other move is resolved by pymunk (a
circle-radius segment query against each static segment it comes near), which stops the
robot at contact (1e-9 m short of it) and counts a hit. A robot whose start touches a
segment is free to move away from it or along it (pymunk alone would report contact at
alpha 0 whatever the direction). Advance and turn noise are keyed by (seed, tick), so a
robot moves the same alone or in any batch."""

from __future__ import annotations

import math
from collections import OrderedDict
from typing import Any, Callable

import numpy as np
from numba import njit

from subsume.sim.geometry import per_segment_set, pt_seg_d2, segment_grid
from subsume.sim.laser import as_ticks, entry_point, pymunk_space, wrap_angle
from subsume.sim.noise import (
    GAUSS_SLOPE,
    GAUSS_TABLE,
    STREAM_ADVANCE,
    STREAM_TURN,
    draw,
    tick_key,
    word32,
)
from subsume.sim.robot import Robot
from subsume.sim.world import World

__all__ = ["Motion", "sweep_query"]

# motion status per robot and tick
ST_IDLE, ST_MOVED, ST_CHECK, ST_TURNED = 0, 1, 2, 3
FREE_MARGIN = 1e-9     # m: a move this close to a segment goes to pymunk
BACKOFF = 1e-9         # m: a stopped robot stays this far short of contact (never starts inside a shape)
MAX_CANDIDATES = 16    # segments a blocked move is tested against before testing them all
FEW_CHECKS = 4         # up to this many contact checks in a tick take the per-robot path


@njit(inline="always", cache=True)
def _seg_seg_d2(x1: float, y1: float, x2: float, y2: float, ax: float, ay: float, bx: float, by: float) -> float:
    d1 = (bx - ax) * (y1 - ay) - (by - ay) * (x1 - ax)
    d2 = (bx - ax) * (y2 - ay) - (by - ay) * (x2 - ax)
    d3 = (x2 - x1) * (ay - y1) - (y2 - y1) * (ax - x1)
    d4 = (x2 - x1) * (by - y1) - (y2 - y1) * (bx - x1)
    if ((d1 > 0.0 and d2 < 0.0) or (d1 < 0.0 and d2 > 0.0)) and ((d3 > 0.0 and d4 < 0.0) or (d3 < 0.0 and d4 > 0.0)):
        return 0.0
    return min(min(pt_seg_d2(x1, y1, ax, ay, bx, by), pt_seg_d2(x2, y2, ax, ay, bx, by)),
               min(pt_seg_d2(ax, ay, x1, y1, x2, y2), pt_seg_d2(bx, by, x1, y1, x2, y2)))


@njit(inline="always", cache=True)
def _consider(j: int, x: float, y: float, ex: float, ey: float, segs: np.ndarray, lim: float, touch: float,
              out: np.ndarray, nc: int) -> int:
    ax, ay, bx, by = segs[j, 0], segs[j, 1], segs[j, 2], segs[j, 3]
    if _seg_seg_d2(x, y, ex, ey, ax, ay, bx, by) > lim:
        return nc
    if pt_seg_d2(x, y, ax, ay, bx, by) <= touch:
        # the start touches this segment (pymunk reports contact at alpha 0 whatever the
        # direction): distance to a segment is convex along the move, so a move whose start
        # does not head towards the nearest point never gets closer, and cannot be stopped by it
        ux, uy = bx - ax, by - ay
        l2 = ux * ux + uy * uy
        t = 0.0
        if l2 > 0.0:
            t = min(max(((x - ax) * ux + (y - ay) * uy) / l2, 0.0), 1.0)
        nx_, ny_ = x - (ax + t * ux), y - (ay + t * uy)
        if (nx_ != 0.0 or ny_ != 0.0) and (ex - x) * nx_ + (ey - y) * ny_ >= 0.0:
            return nc
    if nc < out.shape[0]:
        out[nc] = j
    return nc + 1


@njit(cache=True)
def _collect(x: float, y: float, ex: float, ey: float, segs: np.ndarray, grid, radius: float, out: np.ndarray,
             stamp: np.ndarray) -> int:
    """Segments a circle of ``radius`` swept from (x, y) to (ex, ey) may touch, into out; returns how many."""
    lim = (radius + FREE_MARGIN) * (radius + FREE_MARGIN)
    touch = radius * radius
    ox, oy, cs, gnx, gny, cstart, citems = grid
    nc = 0
    if gnx * gny == 1:
        for j in range(segs.shape[0]):
            nc = _consider(j, x, y, ex, ey, segs, lim, touch, out, nc)
        return nc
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
                    nc = _consider(j, x, y, ex, ey, segs, lim, touch, out, nc)
    return nc


@njit(cache=True)
def _plan_motion(rows, poses, seeds, ticks, dirs, mags, valids, adv, turn, adv_kind, adv_scale, turn_kind, turn_scale,
                 table, slope, segs, grid, radius, ends, status, back, cand, ncand, stamp):  # pragma: no cover
    n_check = 0
    for r in range(rows.shape[0]):
        b = rows[r]
        status[b] = ST_IDLE
        back[b] = False
        m = mags[b]
        if not valids[b] or m == 0:
            continue
        key = tick_key(seeds[b], np.uint64(ticks[b] if ticks.shape[0] > 1 else ticks[0]))
        d = dirs[b]
        if d == 1 or d == 2:
            a = turn[m] + draw(turn_kind, turn_scale, word32(key, np.uint64(STREAM_TURN), np.uint64(0)), table, slope)
            poses[b, 2] = wrap_angle(poses[b, 2] + a if d == 1 else poses[b, 2] - a)
            status[b] = ST_TURNED
            continue
        v = word32(key, np.uint64(STREAM_ADVANCE), np.uint64(0))
        dist = max(adv[m] + draw(adv_kind, adv_scale, v, table, slope), 0.0)
        if d == 3:
            dist = -dist
            back[b] = True
        if dist == 0.0:
            continue  # a calibration may map a magnitude to no movement
        x, y, th = poses[b, 0], poses[b, 1], poses[b, 2]
        ex, ey = x + dist * math.cos(th), y + dist * math.sin(th)
        ends[b, 0], ends[b, 1] = ex, ey
        nc = _collect(x, y, ex, ey, segs, grid, radius, cand[b], stamp)
        ncand[b] = nc
        if nc == 0:
            poses[b, 0], poses[b, 1] = ex, ey
            status[b] = ST_MOVED
        else:
            status[b] = ST_CHECK
            n_check += 1
    return n_check


def sweep_query(shapes: list) -> Callable[[tuple, tuple, float, Any], float | None]:
    """``first(a, b, radius, indices) -> alpha or None``: first hit of a circle swept from a to b.

    Each candidate is tested with pymunk's per-shape query (Chipmunk's
    ``cpShapeSegmentQuery``, through pymunk's cffi binding with one reused result struct;
    the public ``Shape.segment_query`` is the same call at five times the cost, and a test
    holds them equal). Per shape, not ``Space.segment_query_first``: the space's index
    culls shapes by the query segment's bounding box without the radius, so it misses a
    short move that ends within a radius of a wall it does not reach.
    """
    try:
        from pymunk._chipmunk import ffi, lib

        info = ffi.new("cpSegmentQueryInfo *")
        ptrs = [sh._shape for sh in shapes]
        query = lib.cpShapeSegmentQuery

        def first(a: tuple, b: tuple, radius: float, indices: Any) -> float | None:
            best = None
            for j in indices:
                if query(ptrs[j], a, b, radius, info) and (best is None or info.alpha < best):
                    best = info.alpha
            return best

        first((0.0, 0.0), (0.0, 0.0), 0.0, range(min(len(ptrs), 1)))  # fail here, not mid-run
    except (ImportError, AttributeError, TypeError):  # pragma: no cover - older or newer pymunk
        def first(a: tuple, b: tuple, radius: float, indices: Any) -> float | None:
            hits = [q.alpha for q in (shapes[j].segment_query(a, b, radius) for j in indices) if q is not None]
            return min(hits) if hits else None
    return first


_SPACES: OrderedDict[bytes, tuple[Any, list]] = OrderedDict()
_SPACES_SIZE = 8


def _contact_space(world: World) -> tuple[Any, list]:
    """(space, shapes) of the world's segments, built once per segment set (cached).

    Building 10,000 pymunk shapes takes 0.15 s, and every ``run_episodes`` call (a GA
    evaluates many) builds a Motion; the contact queries only read the shapes."""
    return per_segment_set(_SPACES, _SPACES_SIZE, world.segments, "pymunk",
                           lambda: pymunk_space(world, with_shapes=True))


class Motion:
    """Moves robots of one model in one world: compiled free-path test, pymunk for contacts."""

    def __init__(self, world: World, robot: Robot):
        self.world, self.robot = world, robot
        self.space, self.shapes = _contact_space(world)
        self._first = sweep_query(self.shapes)   # per Motion: it owns the query's result struct
        self.segs = np.ascontiguousarray(world.segments, dtype=np.float64)
        self.grid = segment_grid(self.segs).arrays()
        self._stamp = np.zeros(len(self.segs) + 1, np.int64)
        self.adv = np.asarray(robot.advance, np.float64)
        an, tn = robot.advance_noise, robot.turn_noise
        self._noise = (an.code, an.scale, tn.code, tn.scale)
        self.turn = np.asarray(robot.turn, np.float64)
        self._ends = np.zeros((0, 2))
        self._status = np.zeros(0, np.int8)
        self._back = np.zeros(0, bool)
        self._cand = np.zeros((0, MAX_CANDIDATES), np.int64)
        self._ncand = np.zeros(0, np.int64)

    def _candidates(self, x: float, y: float, ex: float, ey: float) -> list[int]:
        out = np.zeros(len(self.segs), np.int64)
        n = _collect(x, y, ex, ey, self.segs, self.grid, self.robot.radius, out, self._stamp)
        return out[:n].tolist()

    def _resolve(self, i: int, poses: np.ndarray, ends: np.ndarray, cand: np.ndarray, ncand: np.ndarray) -> bool:
        """Carry out robot i's checked move with pymunk; True if it stopped at a contact."""
        x, y = poses[i, 0].item(), poses[i, 1].item()
        ex, ey = ends[i, 0].item(), ends[i, 1].item()
        nc = int(ncand[i])
        a = self._first((x, y), (ex, ey), self.robot.radius,
                        cand[i, :nc].tolist() if nc <= MAX_CANDIDATES else self._candidates(x, y, ex, ey))
        if a is None:
            poses[i, 0], poses[i, 1] = ex, ey
            return False
        # stop just short of contact: a robot starting inside a shape could not leave it
        length = math.hypot(ex - x, ey - y)
        f = max(a - BACKOFF / length, 0.0)
        poses[i, 0], poses[i, 1] = x + f * (ex - x), y + f * (ey - y)
        return True

    def single(self, poses: np.ndarray, seeds: np.ndarray, ticks: np.ndarray, dirs: np.ndarray, mags: np.ndarray,
               valids: np.ndarray, noise: bool = True) -> Callable[[], tuple[bool, bool]]:
        """``step() -> (hit, back)``: one robot's move, the same as ``move`` on these (1,) arrays.

        The arrays are read at every call (set the command and tick in them first); the
        kernel's arguments are built once and it is called without numba's type dispatch,
        which is most of a lone robot's cost.
        """
        ends, status, back = np.zeros((1, 2)), np.zeros(1, np.int8), np.zeros(1, bool)
        cand, ncand = np.zeros((1, MAX_CANDIDATES), np.int64), np.zeros(1, np.int64)
        ak, asc, tk, tsc = self._noise if noise else (0, 0.0, 0, 0.0)
        args = (np.zeros(1, np.int64), poses, seeds, ticks, dirs, mags, valids, self.adv, self.turn, ak, asc, tk, tsc,
                GAUSS_TABLE, GAUSS_SLOPE, self.segs, self.grid, self.robot.radius, ends, status, back, cand, ncand,
                self._stamp)
        plan = entry_point(_plan_motion, args)

        def step() -> tuple[bool, bool]:
            hit = plan(*args) > 0 and self._resolve(0, poses, ends, cand, ncand)
            return hit, bool(back[0])
        return step

    def move(self, rows: np.ndarray, poses: np.ndarray, seeds: np.ndarray, tick: int | np.ndarray, dirs: np.ndarray,
             mags: np.ndarray, valids: np.ndarray, noise: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Apply one tick's commands to ``poses`` in place for ``rows``; returns (hit, back) (B,) bools.

        ``tick`` is one tick for all robots or one per robot (B,).
        """
        b = poses.shape[0]
        if self._ends.shape[0] != b:
            self._ends = np.zeros((b, 2))
            self._status = np.zeros(b, np.int8)
            self._back = np.zeros(b, bool)
            self._cand = np.zeros((b, MAX_CANDIDATES), np.int64)
            self._ncand = np.zeros(b, np.int64)
        self._status[:] = ST_IDLE
        self._back[:] = False
        r = self.robot
        ak, asc, tk, tsc = self._noise if noise else (0, 0.0, 0, 0.0)
        n_check = _plan_motion(rows, poses, seeds, as_ticks(tick), np.asarray(dirs, np.int64), np.asarray(mags, np.int64),
                     np.asarray(valids, np.bool_), self.adv, self.turn, ak, asc, tk, tsc, GAUSS_TABLE, GAUSS_SLOPE,
                     self.segs, self.grid, r.radius, self._ends, self._status, self._back, self._cand, self._ncand,
                     self._stamp)
        hit = np.zeros(b, bool)
        if n_check and n_check <= FEW_CHECKS:
            # a few robots (a single RobotEnv, say): element access is cheaper than fancy
            # indexing; the same arithmetic on the same doubles as the batched branch below
            rows_to_check = (i for i in range(b) if self._status[i] == ST_CHECK) if b <= 16 else \
                np.flatnonzero(self._status == ST_CHECK).tolist()
            for i in rows_to_check:
                hit[i] = self._resolve(i, poses, self._ends, self._cand, self._ncand)
        elif n_check:
            check = np.flatnonzero(self._status == ST_CHECK)
            first, rad = self._first, r.radius
            out = []
            for (x, y), (ex, ey), nc, cands in zip(poses[check, :2].tolist(), self._ends[check].tolist(),
                                                   self._ncand[check].tolist(), self._cand[check].tolist()):
                a = first((x, y), (ex, ey), rad, cands[:nc] if nc <= MAX_CANDIDATES else self._candidates(x, y, ex, ey))
                if a is None:
                    out.append((ex, ey, False))
                else:
                    # stop just short of contact: a robot starting inside a shape could not leave it
                    length = math.hypot(ex - x, ey - y)
                    f = max(a - BACKOFF / length, 0.0)
                    out.append((x + f * (ex - x), y + f * (ey - y), True))
            res = np.array(out, dtype=np.float64)
            poses[check, 0], poses[check, 1] = res[:, 0], res[:, 1]
            hit[check] = res[:, 2] != 0
        return hit, self._back.copy()
