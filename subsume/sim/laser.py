"""The laser and the input bits: every robot's rays cast at once, in compiled code.

The kernel is :func:`subsume.sim.sensing.sense_rows`; the rays are cast by :mod:`subsume.sim.cast`
(the world's segment grid limits each robot's tests to the segments near its rays, with the
readings bit for bit those of a test of every segment); :func:`reference_scan` gives the same
readings with one pymunk segment query per ray (the tests hold the two to 1e-9).

A reading is the distance from the robot centre to the first hit, ``max_range`` when
nothing is hit within range. Range noise is added to hits only (a laser reports "no
return" as such), then clipped to ``[0, max_range]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from subsume.sim.chains import ray_fan
from subsume.sim.crew import Crew, share
from subsume.sim.geometry import chain_grid
from subsume.sim.noise import GAUSS_KNOTS, as_seeds
from subsume.sim.robot import INPUT_KINDS, Robot
from subsume.sim.sensing import SENSE_CHUNK, new_scratch, sense_rows, visit_order
from subsume.sim.world import World

__all__ = [
    "SENSE_CHUNK",
    "Laser",
    "as_ticks",
    "entry_point",
    "pymunk_space",
    "reference_scan",
    "region_means",
    "region_values",
    "scan",
]


@dataclass
class Laser:
    """The laser and input bits of one robot model in one world, ready for the kernels."""

    world: World
    robot: Robot
    # which inputs to compute; None: all (__post_init__ sets the array)
    want: np.ndarray = None  # type: ignore[assignment]  # None is taken as every input
    # skip back faces (the readings do not change): only for poses a robot of positive radius
    # can take (outside every closed obstacle and off every segment), which check_starts and
    # Motion keep to; scan() senses any pose and does not cull
    cull: bool = False

    def __post_init__(self) -> None:
        r = self.robot
        ang = r.ray_angles()
        self.rc, self.rs = np.cos(ang), np.sin(ang)
        self.a0 = float(ang[0])
        self.grid = chain_grid(self.world.segments)
        # a fifth column: which side of each segment is inside its polygon (0 = test it always)
        self.cull = bool(self.cull and self.robot.radius > 0.0)
        sides = self.world.segment_sides if self.cull else np.zeros(len(self.world.segments))
        self.segs = np.ascontiguousarray(np.column_stack([self.world.segments, sides]), dtype=np.float64)
        self.fan = ray_fan(self.rc, self.rs)
        self.kinds = np.array([INPUT_KINDS.index(i.kind) for i in r.inputs], np.int64)
        self.starts = np.array([i.start for i in r.inputs], np.int64)
        self.counts = np.array([max(i.count, 1) for i in r.inputs], np.int64)
        self.thresholds = np.array([i.threshold for i in r.inputs], np.float64)
        g = self.world.goal
        self.goal = np.array([g[0], g[1], self.world.goal_tolerance, 1.0] if g is not None else [0, 0, 0, 0.0])
        if self.want is None:
            self.want = np.ones(len(r.inputs), bool)
        self.want = np.asarray(self.want, bool)
        # min and quantile regions: the kernel casts their rays (and computes a mean that is
        # then overwritten); the statistic itself is taken here, over the stored readings
        self._post = [
            (k, i.start, i.count, i.reduce, i.q, i.threshold)
            for k, i in enumerate(r.inputs)
            if i.kind == "region" and i.reduce != "mean"
        ]
        self._rays: np.ndarray | None = None
        self._scratch: list[tuple[np.ndarray, ...]] = []
        self._scratch_spans = -1  # the span count it was made for (its size depends on it)
        self._closer = [k for k, i in enumerate(r.inputs) if i.kind == "goal_closer"]
        self._memory: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.set_span(None)

    def set_span(self, span: tuple[int, int] | None) -> None:
        """Cast rays lo..hi-1; None = only the rays of the wanted regions (merged into spans)."""
        if span is None:
            regs = sorted(
                (i.start, i.start + i.count) for i, w in zip(self.robot.inputs, self.want) if w and i.kind == "region"
            )
            merged: list[list[int]] = []
            for a, b in regs:
                if merged and a <= merged[-1][1]:
                    merged[-1][1] = max(merged[-1][1], b)
                else:
                    merged.append([a, b])
            self.spans = np.array(merged, np.int64).reshape(-1, 2)
        else:
            self.spans = np.array([span], np.int64).reshape(-1, 2)

    @property
    def n_cast(self) -> int:
        """How many rays a sense() casts per robot."""
        return int(np.sum(self.spans[:, 1] - self.spans[:, 0]))

    def sense(
        self,
        poses: np.ndarray,
        seeds: np.ndarray,
        tick: int | np.ndarray,
        *,
        noise: bool = True,
        rows: np.ndarray | None = None,
        rays_out: np.ndarray | None = None,
        bits_out: np.ndarray | None = None,
        crew: Crew | None = None,
    ) -> np.ndarray:
        """Input bits (B, n_inputs) for the robots in ``rows`` (default all); rays into ``rays_out``.

        ``tick`` is one tick for all robots or one per robot (B,): noise is keyed by (seed, tick).
        With a ``crew`` its threads share the robots (the bits and rays do not change).
        """
        poses = np.ascontiguousarray(poses, dtype=np.float64)
        b = poses.shape[0]
        if rows is None:
            rows = np.arange(b, dtype=np.int64)
        if bits_out is None:
            bits_out = np.zeros((b, len(self.robot.inputs)), np.int64)
        if rays_out is None and self._post and self.want[[k for k, *_ in self._post]].any():
            if self._rays is None or self._rays.shape[0] < b:
                self._rays = np.zeros((b, self.robot.rays))
            rays_out = self._rays[:b]
        ticks = as_ticks(tick)
        order = visit_order(np.ascontiguousarray(rows, dtype=np.int64), poses, self.grid)
        share(
            crew,
            sense_rows,
            len(order),
            SENSE_CHUNK,
            lambda ctrl, chunk: self.kernel_args(order, ctrl, chunk, poses, seeds, ticks, noise, rays_out, bits_out),
            lambda i: (self.scratch(i),),
        )
        self.post(rows, poses, ticks, rays_out, bits_out)
        return bits_out

    def scratch(self, thread: int = 0) -> tuple[np.ndarray, ...]:
        """A thread's work arrays for the kernel, kept between calls (a lone robot's sense
        allocated seven arrays a tick); the segment stamps stay valid, each cast takes a new stamp."""
        n, ns, m = self.robot.rays, self.spans.shape[0], len(self.segs)
        if self._scratch_spans != ns:
            self._scratch, self._scratch_spans = [], ns
        while len(self._scratch) <= thread:
            self._scratch.append(new_scratch(n, ns, m))
        return self._scratch[thread]

    def kernel_args(
        self,
        order: np.ndarray,
        ctrl: np.ndarray,
        chunk: int,
        poses: np.ndarray,
        seeds: np.ndarray,
        ticks: np.ndarray,
        noise: bool,
        rays_out: np.ndarray | None,
        bits_out: np.ndarray,
    ) -> tuple:
        """The sense kernel's arguments but the work arrays and ``lead`` (a caller that senses the
        same arrays again can keep them, and must zero ``ctrl[0]``, the claims, before each call)."""
        store = rays_out is not None
        if rays_out is None:
            rays_out = np.empty((0, 0))
        nk = self.robot.range_noise.code if noise else 0
        r = self.robot
        return (
            order,
            ctrl,
            chunk,
            poses,
            seeds,
            ticks,
            self.segs,
            self.grid,
            self.fan,
            self.rc,
            self.rs,
            self.a0,
            r.ray_step,
            self.spans,
            r.max_range,
            nk,
            r.range_noise.scale,
            GAUSS_KNOTS,
            self.kinds,
            self.starts,
            self.counts,
            self.thresholds,
            self.want,
            self.goal,
            r.goal_ahead,
            r.goal_behind,
            rays_out,
            store,
            bits_out,
        )

    def post(
        self, rows: np.ndarray, poses: np.ndarray, ticks: np.ndarray, rays_out: np.ndarray | None, bits_out: np.ndarray
    ) -> None:
        """The bits the kernel leaves: min and quantile regions (from the stored readings), goal_closer."""
        for k, start, count, red, q, thr in self._post:
            if self.want[k] and len(rows):
                assert rays_out is not None, "min and quantile regions need the readings"
                seg = rays_out[rows, start : start + count]
                v = seg.min(axis=1) if red == "min" else np.quantile(seg, q, axis=1)
                bits_out[rows, k] = v < thr
        if self._closer and len(rows) and self.want[self._closer].any():
            self._goal_closer(poses, rows, ticks, bits_out)

    def _goal_closer(self, poses: np.ndarray, rows: np.ndarray, ticks: np.ndarray, bits_out: np.ndarray) -> None:
        """goal_closer bits: nearer than the best distance of the earlier ticks, by the robot's margin.

        Per robot: the best distance of the ticks before the last one sensed, and the last
        tick's distance and number. Tick 0 starts an episode (the gym resets ticks per
        robot); sensing a tick again (RobotEnv.sense twice) gives the same bit."""
        b = poses.shape[0]
        if self._memory is None or self._memory[0].shape[0] < b:
            self._memory = (np.full(b, np.inf), np.full(b, np.inf), np.full(b, -1, np.int64))
        best, cur, last = self._memory
        t = ticks[rows] if ticks.shape[0] > 1 else np.full(len(rows), ticks[0])
        if self.goal[3] == 0.0:
            bit = np.zeros(len(rows), np.int64)
        else:
            d = np.hypot(poses[rows, 0] - self.goal[0], poses[rows, 1] - self.goal[1])
            lt = last[rows]
            fresh = (t == 0) | (t < lt)
            prev = np.where(fresh, np.inf, np.where(t > lt, np.minimum(best[rows], cur[rows]), best[rows]))
            best[rows], cur[rows], last[rows] = prev, d, t
            bit = (np.isfinite(prev) & (d < prev - self.robot.goal_closer)).astype(np.int64)
        for k in self._closer:
            if self.want[k]:
                bits_out[rows, k] = bit


def entry_point(fn: Any, args: tuple) -> Callable[..., Any]:
    """``fn``'s compiled entry for exactly these argument types: a call skips numba's type dispatch.

    For a caller that calls a kernel many times with the same arrays (``RobotEnv``, B = 1),
    where the dispatch is a large share of the call. The result is ``fn`` itself if the
    compiled entry is not found.
    """
    try:
        sig = tuple(fn.typeof_pyval(a) for a in args)
        fn.compile(sig)  # or load it from the cache; nothing runs
        return fn.overloads[sig].entry_point
    except (AttributeError, KeyError, TypeError):  # pragma: no cover - another numba
        return fn


def as_ticks(tick: int | np.ndarray) -> np.ndarray:
    """One tick for all robots as a (1,) array, or one per robot (B,), for the kernels."""
    if isinstance(tick, (int, np.integer)):
        return np.array([tick], np.int64)
    return np.ascontiguousarray(np.asarray(tick, dtype=np.int64).reshape(-1))


def scan(
    world: World,
    robot: Robot,
    poses: np.ndarray,
    *,
    seeds: np.ndarray | int | None = None,
    tick: int = 0,
    noise: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """(rays (B, n_rays), bits (B, n_inputs)) for poses (B, 3) or one pose (3,), all rays cast."""
    poses = np.asarray(poses, dtype=np.float64)
    one = poses.ndim == 1
    poses = np.atleast_2d(poses)
    seeds = as_seeds(0 if seeds is None else seeds)
    if len(seeds) == 1 and len(poses) > 1:
        seeds = np.repeat(seeds, len(poses))
    las = Laser(world, robot)
    las.set_span((0, robot.rays))
    rays = np.empty((len(poses), robot.rays))
    bits = las.sense(poses, seeds, tick, noise=noise, rays_out=rays)
    return (rays[0], bits[0]) if one else (rays, bits)


def region_values(robot: Robot, rays: np.ndarray) -> dict[str, float]:
    """Each region input's statistic (its ``reduce``: mean, min or quantile) of one scan."""
    out = {}
    for i in robot.inputs:
        if i.kind == "region":
            seg = rays[..., i.start : i.start + i.count]
            out[i.name] = float(
                np.mean(seg, axis=-1)
                if i.reduce == "mean"
                else np.min(seg, axis=-1)
                if i.reduce == "min"
                else np.quantile(seg, i.q, axis=-1)
            )
    return out


def region_means(robot: Robot, rays: np.ndarray) -> dict[str, float]:
    return {
        i.name: float(np.mean(rays[..., i.start : i.start + i.count], axis=-1))
        for i in robot.inputs
        if i.kind == "region"
    }


def pymunk_space(world: World, with_shapes: bool = False) -> Any:  # pymunk.Space, or (space, shapes)
    """A pymunk space holding the world's segments as static shapes (radius 0), in segment order."""
    import pymunk

    space = pymunk.Space()
    shapes = [
        pymunk.Segment(space.static_body, (float(x1), float(y1)), (float(x2), float(y2)), 0.0)
        for x1, y1, x2, y2 in world.segments
    ]
    space.add(*shapes)
    return (space, shapes) if with_shapes else space


def reference_scan(space: Any, robot: Robot, pose: np.ndarray) -> np.ndarray:
    """Noiseless readings from one pymunk segment query per ray: the plain reference."""
    import pymunk

    x, y, th = (float(v) for v in pose)
    flt = pymunk.ShapeFilter()
    out = np.empty(robot.rays)
    for i, a in enumerate(robot.ray_angles()):
        ex, ey = x + robot.max_range * math.cos(th + a), y + robot.max_range * math.sin(th + a)
        hit = space.segment_query_first((x, y), (ex, ey), 0.0, flt)
        out[i] = robot.max_range if hit is None else hit.alpha * robot.max_range
    return out
