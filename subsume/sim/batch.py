"""The one batch of robots every simulation loop steps: poses, seeds, ticks, readings, counters.

:class:`BatchState` is B robots of one model in one world. Rows are reset, sensed and moved
independently, each with its own tick, so the noise a robot draws (keyed by its seed and
tick) is the same alone, in a batch, or reset at another time than its neighbours. The
episode loop (:func:`subsume.sim.episodes.run_episodes`), :class:`subsume.sim.robot_env.RobotEnv`
and the gym's :class:`subsume.gym.core.Batch` all keep their robots here.

One tick of a row: :meth:`BatchState.sense` (the laser at the current pose with the range
noise of (seed, tick), and the goal bits from the true pose), then :meth:`BatchState.move`
(the command carried out with the advance or turn noise of (seed, tick); the tick advances,
``n_steps``, ``n_stuck`` and ``n_back`` count, and a row within the goal tolerance is
``reached``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from subsume.sim.crew import Crew
from subsume.sim.geometry import near_d2, segment_grid, wrap_pi
from subsume.sim.laser import Laser
from subsume.sim.motion import Motion
from subsume.sim.noise import as_seeds
from subsume.sim.robot import Robot
from subsume.sim.world import World, point_in_polygon

__all__ = ["BatchState", "check_starts", "tally", "wrap_headings"]


def wrap_headings(poses: np.ndarray) -> None:
    """Headings (column 2) into [-pi, pi), in place, as numpy wraps them."""
    poses[:, 2] = wrap_pi(poses[:, 2])


def check_starts(world: World, robot: Robot, starts: np.ndarray) -> None:
    """Raise ValueError for a start that is not finite, lies inside an obstacle or overlaps one."""
    starts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    # each distinct start once (a GA batch repeats its scenarios' starts for every table), and
    # only the polygons whose bounding box holds it: outside the box the crossing count is even
    _, first = np.unique(starts, axis=0, return_index=True)
    closed, lo, hi = world.closed_boxes
    lo, hi = lo - 1e-9, hi + 1e-9
    order = sorted(first.tolist())
    finite = np.all(np.isfinite(starts[order]), axis=1)
    # only a segment within the radius matters, and the grid lists those near each start
    segs = np.ascontiguousarray(world.segments, dtype=np.float64)
    clear = np.sqrt(
        near_d2(
            np.where(finite[:, None], starts[order], 0.0)[:, :2].copy(), robot.radius, segs, segment_grid(segs).arrays()
        )
    )
    for k, ok, c in zip(order, finite, clear):
        p = starts[k]
        if not ok:
            raise ValueError(f"start {k} has a NaN or infinite coordinate: {p}")
        near = np.flatnonzero(np.all((lo <= p[:2]) & (p[:2] <= hi), axis=1))
        name = next((closed[j].name for j in near if point_in_polygon(p, closed[j].points)), None)
        if name is not None:
            raise ValueError(f"start {k} ({p[0]:g}, {p[1]:g}) is inside obstacle {name}")
        if c < robot.radius - 1e-9:
            raise ValueError(
                f"start {k} ({p[0]:g}, {p[1]:g}) overlaps an obstacle: clearance "
                f"{c:.3f} m < robot radius {robot.radius:g} m"
            )


@njit(cache=True, nogil=True)
def tally(
    rows: np.ndarray,
    poses: np.ndarray,
    gx: float,
    gy: float,
    tol: float,
    hit: np.ndarray,
    back: np.ndarray,
    n_steps: np.ndarray,
    n_stuck: np.ndarray,
    n_back: np.ndarray,
    reached: np.ndarray,
) -> int:
    """One tick's counts for the robots in ``rows``, and which of them are now at the goal (how many)."""
    # one compiled pass instead of six numpy calls a tick (a batch of 300 spent ~10% there)
    n = 0
    for r in range(rows.shape[0]):
        b = rows[r]
        n_steps[b] += 1
        n_stuck[b] += hit[b]
        n_back[b] += back[b]
        if math.hypot(poses[b, 0] - gx, poses[b, 1] - gy) <= tol:  # np.hypot's value, bit for bit
            reached[b] = True
            n += 1
    return n


class BatchState:
    """B robots of one model in one world: their poses, seeds, ticks, last readings and counters.

    ``want`` (one bool per robot input, default all) is which input bits :meth:`sense`
    computes; only the rays of the wanted regions are cast unless ``all_rays``. ``keep_rays``
    keeps every cast reading in :attr:`rays` (else only the bits are kept). Neither changes
    a bit: each reading depends on its own ray and noise draw only.
    """

    def __init__(
        self,
        world: World,
        robot: Robot,
        n: int,
        *,
        noise: bool = True,
        want: np.ndarray | None = None,
        all_rays: bool = False,
        keep_rays: bool = False,
    ):
        if world.goal is None:
            raise ValueError(f"world {world.name} has no goal")
        self.world, self.robot, self.n, self.noise = world, robot, int(n), bool(noise)
        self.laser = Laser(world, robot, np.ones(len(robot.inputs), bool) if want is None else want, cull=True)
        if all_rays:
            self.laser.set_span((0, robot.rays))
        self.motion = Motion(world, robot)
        self.goal = np.asarray(world.goal, dtype=np.float64)
        self.tolerance = float(world.goal_tolerance)
        self.poses = np.zeros((self.n, 3))
        self.seeds = np.zeros(self.n, np.uint64)
        self.ticks = np.zeros(self.n, np.int64)
        self.rays: np.ndarray | None = np.full((self.n, robot.rays), robot.max_range) if keep_rays else None
        self.bits = np.zeros((self.n, len(robot.inputs)), np.int64)
        self.n_steps = np.zeros(self.n, np.int64)
        self.n_stuck = np.zeros(self.n, np.int64)
        self.n_back = np.zeros(self.n, np.int64)
        self.reached = np.zeros(self.n, bool)

    def dist(self, rows: np.ndarray | slice = slice(None)) -> np.ndarray:
        """Distance from each of ``rows`` to the goal (m)."""
        p = self.poses[rows]
        return np.hypot(p[:, 0] - self.goal[0], p[:, 1] - self.goal[1])

    def reset(
        self, rows: np.ndarray | slice, starts: np.ndarray, seeds: np.ndarray | list[int], *, check: bool = True
    ) -> None:
        """Put ``rows`` at ``starts`` (headings wrapped) with noise ``seeds``, tick 0, counters 0.

        The starts are checked (:func:`check_starts`) unless ``check`` is false (the caller did)."""
        starts = np.array(starts, dtype=np.float64).reshape(-1, 3)
        if check:
            check_starts(self.world, self.robot, starts)
        wrap_headings(starts)
        self.poses[rows] = starts
        self.seeds[rows] = as_seeds(seeds)
        self.ticks[rows] = 0
        for a in (self.n_steps, self.n_stuck, self.n_back):
            a[rows] = 0
        self.reached[rows] = self.dist(rows) <= self.tolerance

    def sense(self, rows: np.ndarray, crew: Crew | None = None) -> None:
        """The input bits (and kept rays) of ``rows`` at their poses and ticks."""
        self.laser.sense(
            self.poses,
            self.seeds,
            self.ticks,
            noise=self.noise,
            rows=rows,
            rays_out=self.rays,
            bits_out=self.bits,
            crew=crew,
        )

    def move(
        self, rows: np.ndarray, dirs: np.ndarray, mags: np.ndarray, valid: np.ndarray, crew: Crew | None = None
    ) -> tuple[np.ndarray, np.ndarray, int]:
        """Carry out one command (arrays over all B, read at ``rows``) and count it.

        Returns (hit, back) over all B (only ``rows`` are set) and how many of ``rows`` are now
        at the goal."""
        hit, back = self.motion.move(rows, self.poses, self.seeds, self.ticks, dirs, mags, valid, self.noise, crew=crew)
        self.ticks[rows] += 1
        g = self.goal
        n = tally(
            rows,
            self.poses,
            g[0],
            g[1],
            self.tolerance,
            hit,
            back,
            self.n_steps,
            self.n_stuck,
            self.n_back,
            self.reached,
        )
        return hit, back, n
