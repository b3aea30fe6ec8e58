"""Episodes: B robots, each with its own stack state (and table), sensing and moving together.

One tick ``t`` of a robot, the same in :func:`run_episodes` and :class:`RobotEnv`:

1. **sense**: the laser at the current pose, range noise keyed by (seed, t), gives the
   region bits; the goal bits come from the true pose;
2. **decide**: the stack steps once on the sensor bits it declares (``BatchMachine``
   for a batch, ``Machine`` when a caller drives a ``RobotEnv``);
3. **act**: the motor message (``dir``, ``mag``, ``valid``) is carried out, with advance
   or turn noise keyed by (seed, t). No valid message or magnitude 0 = stand still.
   Turns are in place (a circle cannot collide by turning). A translation (forward, or
   backward, which counts in ``n_back``) is swept as a circle of the robot's diameter:
   compiled code asks each segment near the swept path for its first contact (Chipmunk's
   segment query, :mod:`subsume.sim.contact`), stops the robot at the earliest one (1e-9 m
   short of it) and counts a hit in ``n_stuck``. A robot at a wall can still move away
   from it or along it.
4. **goal**: a robot within the goal tolerance is frozen; ``n_steps`` counts its ticks up
   to and including that one (``max_steps`` if it never gets there).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numba
import numpy as np
from numba import njit

from subsume.engine import BatchMachine
from subsume.layer import unpack_fields
from subsume.sim.crew import Crew, new_ctrl
from subsume.sim.geometry import near_d2, segment_grid
from subsume.sim.laser import SENSE_CHUNK, Laser, _sense_rows, entry_point
from subsume.sim.motion import Motion
from subsume.sim.noise import as_seeds
from subsume.sim.robot import Robot, load_robot
from subsume.sim.world import World, point_in_polygon
from subsume.stack import Stack, motor_actuator
from subsume.yamlio import SpecError


class _NoStack:
    """What a controller run has instead of a stack: no layers, no nodes (for record=True)."""

    layers: dict = {}
    nodes: dict = {}


_NO_STACK = _NoStack()


def require_motor(stack: Stack) -> str:
    """The motor actuator the simulator drives (:func:`subsume.stack.motor_actuator`)."""
    motor = motor_actuator(stack)
    if motor is None:
        raise SpecError(f"stack {stack.name} has no motor actuator (type motor: dir[2] + mag[4])", stack.source)
    return motor


def check_starts(world: World, robot: Robot, starts: np.ndarray) -> None:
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


@dataclass
class Episodes:
    """Results of B episodes; row b of every array is robot b."""

    dist_dest: np.ndarray  # (B,) final distance to the goal (m)
    n_steps: np.ndarray  # (B,) ticks until the goal, or max_steps
    n_stuck: np.ndarray  # (B,) translations stopped by contact
    n_back: np.ndarray  # (B,) backward moves commanded (magnitude > 0)
    reached: np.ndarray  # (B,) bool
    poses: np.ndarray  # (B, K+1, 3) pose before each tick and after the last; frozen rows repeat
    lengths: np.ndarray  # (B,) valid rows of poses = n_steps + 1
    starts: np.ndarray  # (B, 3)
    seeds: np.ndarray  # (B,) uint64
    max_steps: int
    input_names: list[str] = field(default_factory=list)
    ticks: dict[str, np.ndarray] | None = None  # record=True: per-tick arrays (B, K, ...)

    @property
    def batch(self) -> int:
        return len(self.dist_dest)

    def trajectory(self, b: int) -> np.ndarray:
        """Robot b's valid (x, y) rows."""
        return self.poses[b, : self.lengths[b], :2]

    def rows(self) -> list[dict[str, Any]]:
        return [
            dict(
                robot=b,
                reached=bool(self.reached[b]),
                dist_dest=float(self.dist_dest[b]),
                n_steps=int(self.n_steps[b]),
                n_stuck=int(self.n_stuck[b]),
                n_back=int(self.n_back[b]),
            )
            for b in range(self.batch)
        ]


@njit(cache=True, nogil=True)
def _tally(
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


def run_episodes(
    stack: Stack | None,
    world: World,
    robot: Robot | str | None,
    starts: np.ndarray,
    seeds: np.ndarray,
    *,
    max_steps: int,
    tables: Mapping[str, np.ndarray] | None = None,
    noise: bool = True,
    record: bool = False,
    parallel: bool = False,
    cast_all: bool = False,
    progress: Callable[[int, int], None] | None = None,
    controller: Any = None,
) -> Episodes:
    """Run B = len(starts) episodes of at most ``max_steps`` ticks; see the module docstring.

    ``tables`` goes to ``BatchMachine(stack, B, tables)`` (a (B, W) array gives each robot
    its own table for that layer). ``record`` keeps per-tick rays (all of them), input
    bits, motor commands, hits, each layer's state and message and each node's winner.
    ``parallel`` shares each tick's sensing and moving among numba's threads, each taking a
    few robots at a time until none are left, so a slower core takes fewer (:mod:`subsume.sim.crew`);
    the results do not change. Only the rays of regions the stack
    reads are cast unless ``record`` or ``cast_all`` (the bits do not change: each reading
    depends on its own ray and noise draw only). ``progress(tick, max_steps)`` is called
    after every tick.

    ``controller`` replaces the stack (pass ``stack=None``): an object with
    ``reset(world, robot, starts)``, ``wants`` (robot input names it reads, may be empty) and
    ``act(rows, poses, bits, tick) -> (dir, mag, valid)`` arrays over all B robots (only
    ``rows`` are read). It moves under the same motion model, noise draws and hit counting
    as a stack: a baseline on the same starts, goals and seeds (:mod:`subsume.sim.baselines`).
    """
    robot = load_robot(robot)
    if world.goal is None:
        raise ValueError(f"world {world.name} has no goal")
    starts = np.array(starts, dtype=np.float64).reshape(-1, 3)
    bsz = len(starts)
    seeds = as_seeds(seeds)
    if seeds.shape != (bsz,):
        raise ValueError(f"seeds must be ({bsz},), got {seeds.shape}")
    check_starts(world, robot, starts)
    k = int(max_steps)
    motor = require_motor(stack) if controller is None else None
    if controller is not None:
        controller.reset(world, robot, starts)
    # no more threads than the laser has chunks of robots to hand out
    with Crew(max(min(numba.get_num_threads(), bsz // SENSE_CHUNK), 1) if parallel else 1) as crew:
        return _episodes(
            stack, motor, world, robot, starts, seeds, k, tables, noise, record, cast_all, progress, controller, crew
        )


def _episodes(
    stack: Stack | None,
    motor: str | None,
    world: World,
    robot: Robot,
    starts: np.ndarray,
    seeds: np.ndarray,
    k: int,
    tables: Mapping[str, np.ndarray] | None,
    noise: bool,
    record: bool,
    cast_all: bool,
    progress: Callable[[int, int], None] | None,
    controller: Any,
    crew: Crew,
) -> Episodes:
    """The tick loop of :func:`run_episodes` for checked starts and seeds (a reset controller)."""
    bsz = len(starts)
    if controller is None:
        cols = robot.input_columns(stack)
    else:
        cols = [robot.input_names.index(n) for n in controller.wants]
        stack = _NO_STACK
    want = np.zeros(len(robot.inputs), bool)
    want[cols] = True
    if record:
        want[:] = True
    laser = Laser(world, robot, want, cull=True)
    if record or cast_all:
        laser.set_span((0, robot.rays))
    motion = Motion(world, robot)
    if controller is None:
        machine = BatchMachine(stack, bsz, tables)
        sensor_names = list(stack.sensors)
        fields = stack.actuators[motor]

    poses = starts.copy()
    poses[:, 2] = (poses[:, 2] + math.pi) % (2 * math.pi) - math.pi
    # tick-major while running (a tick's poses are one contiguous write, not one cache line
    # per robot: ~4 % of a paper-world tick at B = 300), robot-major in the result
    traj = np.empty((k + 1, bsz, 3))
    traj[0] = poses
    goal = np.asarray(world.goal)
    tol = world.goal_tolerance
    reached = np.hypot(poses[:, 0] - goal[0], poses[:, 1] - goal[1]) <= tol
    n_steps = np.zeros(bsz, np.int64)
    n_stuck = np.zeros(bsz, np.int64)
    n_back = np.zeros(bsz, np.int64)
    bits = np.zeros((bsz, len(robot.inputs)), np.int64)
    active = np.flatnonzero(~reached)
    ticks: dict[str, np.ndarray] | None = None
    rays = None
    if record:
        rays = np.full((bsz, robot.rays), robot.max_range)
        ticks = {
            "rays": np.zeros((bsz, k, robot.rays), np.float32),
            "bits": np.zeros((bsz, k, len(robot.inputs)), np.int8),
            "dir": np.zeros((bsz, k), np.int8),
            "mag": np.zeros((bsz, k), np.int8),
            "valid": np.zeros((bsz, k), bool),
            "hit": np.zeros((bsz, k), bool),
        }
        for n in stack.layers:
            ticks[f"state/{n}"] = np.zeros((bsz, k), np.int16)
            ticks[f"data/{n}"] = np.zeros((bsz, k), np.int32)
            ticks[f"valid/{n}"] = np.zeros((bsz, k), bool)
        for n in stack.nodes:
            ticks[f"won/{n}"] = np.zeros((bsz, k), np.int8)

    for t in range(k):
        if active.size == 0:
            traj[t + 1 :] = poses
            break
        laser.sense(poses, seeds, t, noise=noise, rows=active, rays_out=rays, bits_out=bits, crew=crew)
        if controller is None:
            out = machine.step({n: bits[:, c] for n, c in zip(sensor_names, cols)})[motor]
            f = unpack_fields(fields, out.data)
            dirs, mags, valid = f["dir"], f["mag"], out.valid
        else:
            dirs, mags, valid = controller.act(active, poses, bits, t)
        hit, back = motion.move(active, poses, seeds, t, dirs, mags, valid, noise, crew=crew)
        n_now = _tally(active, poses, goal[0], goal[1], tol, hit, back, n_steps, n_stuck, n_back, reached)
        traj[t + 1] = poses
        if progress is not None:
            progress(t + 1, k)
        if ticks is not None:
            ticks["rays"][:, t] = rays
            ticks["bits"][:, t] = bits
            ticks["dir"][:, t], ticks["mag"][:, t], ticks["valid"][:, t] = dirs, mags, valid
            ticks["hit"][:, t] = hit
            for n in stack.layers:
                ticks[f"state/{n}"][:, t] = machine.state[n]
                ticks[f"data/{n}"][:, t] = machine.data[n]
                ticks[f"valid/{n}"][:, t] = machine.valid[n]
            for n in stack.nodes:
                ticks[f"won/{n}"][:, t] = machine.won[n]
        if n_now:
            active = active[~reached[active]]
    dist = np.hypot(poses[:, 0] - goal[0], poses[:, 1] - goal[1])
    return Episodes(
        dist,
        n_steps,
        n_stuck,
        n_back,
        reached,
        np.ascontiguousarray(traj.transpose(1, 0, 2)),
        n_steps + 1,
        starts,
        seeds,
        k,
        robot.input_names,
        ticks,
    )


class RobotEnv:
    """One robot stepped from outside (a hardware closed loop, a plain ``Machine``).

    ``sense()`` gives every robot input bit for the current pose with this tick's noise;
    ``act(dir, mag, valid)`` carries out one command and advances the tick. Driven by
    ``subsume.engine.Machine`` it reproduces :func:`run_episodes` step for step.
    """

    def __init__(self, world: World, robot: Robot | str | None, start: Any, seed: int, noise: bool = True):
        self.world, self.robot = world, load_robot(robot)
        if world.goal is None:
            raise ValueError(f"world {world.name} has no goal")
        self.noise = noise
        self._laser = Laser(world, self.robot, cull=True)
        self._laser.set_span((0, self.robot.rays))  # every ray, so .rays shows the whole scan
        self._motion = Motion(world, self.robot)
        p = np.array(start, dtype=np.float64).reshape(1, 3)
        check_starts(world, self.robot, p)
        p[:, 2] = (p[:, 2] + math.pi) % (2 * math.pi) - math.pi
        self._poses = p
        self._seeds = as_seeds([seed])
        self._rows = np.zeros(1, np.int64)
        self._rays = np.full((1, self.robot.rays), self.robot.max_range)
        self._bits = np.zeros((1, len(self.robot.inputs)), np.int64)
        self._names = list(self.robot.input_names)
        self._cmd = (np.zeros(1, np.int64), np.zeros(1, np.int64), np.zeros(1, bool))
        self._ticks = np.zeros(1, np.int64)
        # the kernels' arguments built once and called without numba's type dispatch: at
        # B = 1 the dispatch of two kernels was a large share of a step
        self._ctrl = new_ctrl()
        self._sense_args = self._laser.kernel_args(
            self._rows, self._ctrl, 1, self._poses, self._seeds, self._ticks, noise, self._rays, self._bits
        ) + (self._laser.scratch(), True)
        self._sense = entry_point(_sense_rows, self._sense_args)
        self._move = self._motion.single(self._poses, self._seeds, self._ticks, *self._cmd, noise)
        self.tick = 0
        self.counters = {"n_steps": 0, "n_stuck": 0, "n_back": 0, "reached": self._at_goal()}
        self.trajectory = [tuple(self._poses[0])]

    @property
    def pose(self) -> tuple[float, float, float]:
        return tuple(float(v) for v in self._poses[0])  # type: ignore[return-value]

    @property
    def rays(self) -> np.ndarray:
        """The readings of the last ``sense()``."""
        return self._rays[0].copy()

    def _at_goal(self) -> bool:
        g = self.world.goal
        return bool(math.hypot(self._poses[0, 0] - g[0], self._poses[0, 1] - g[1]) <= self.world.goal_tolerance)

    def sense(self) -> dict[str, int]:
        self._ticks[0] = self.tick
        self._ctrl[0] = 0
        self._sense(*self._sense_args)
        self._laser.post(self._rows, self._poses, self._ticks, self._rays, self._bits)
        return dict(zip(self._names, self._bits[0].tolist()))

    def act(self, dir: int, mag: int, valid: bool = True) -> None:
        """Carry out one command (frozen once the goal is reached: then nothing happens)."""
        if self.counters["reached"]:
            return
        d, m, v = self._cmd
        d[0], m[0], v[0] = dir, mag, bool(valid)
        self._ticks[0] = self.tick
        hit, back = self._move()
        self.tick += 1
        c = self.counters
        c["n_steps"] += 1
        c["n_stuck"] += hit
        c["n_back"] += back
        x, y, th = self._poses[0].tolist()
        g = self.world.goal
        c["reached"] = math.hypot(x - g[0], y - g[1]) <= self.world.goal_tolerance  # _at_goal, on the floats
        self.trajectory.append((x, y, th))

    @property
    def dist_dest(self) -> float:
        g = self.world.goal
        return math.hypot(self._poses[0, 0] - g[0], self._poses[0, 1] - g[1])
