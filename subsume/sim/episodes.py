"""Episodes: B robots, each with its own controller state, sensing and moving together.

One tick ``t`` of a robot, the same here, in :class:`~subsume.sim.robot_env.RobotEnv` and in
the gym (all three keep their robots in a :class:`~subsume.sim.batch.BatchState`):

1. **sense**: the laser at the current pose, range noise keyed by (seed, t), gives the
   region bits; the goal bits come from the true pose;
2. **decide**: the controller (:mod:`subsume.sim.control`: a stack, potential fields, a
   Python policy) gives each robot a motor message (``dir``, ``mag``, ``valid``);
3. **act**: the message is carried out, with advance or turn noise keyed by (seed, t). No
   valid message or magnitude 0 = stand still. Turns are in place (a circle cannot collide
   by turning). A translation (forward, or backward, which counts in ``n_back``) is swept
   as a circle of the robot's diameter: compiled code asks each segment near the swept path
   for its first contact (Chipmunk's segment query, :mod:`subsume.sim.contact`), stops the
   robot at the earliest one (1e-9 m short of it) and counts a hit in ``n_stuck``. A robot
   at a wall can still move away from it or along it.
4. **goal**: a robot within the goal tolerance is frozen; ``n_steps`` counts its ticks up
   to and including that one (``max_steps`` if it never gets there).

Observers (:class:`Observer`) are told about each tick: :class:`Recorder` keeps every
tick's rays, bits, commands, hits and the controller's internal state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numba
import numpy as np

from subsume.sim.batch import BatchState, check_starts
from subsume.sim.control import Command, Controller, as_controller
from subsume.sim.crew import Crew
from subsume.sim.noise import as_seeds
from subsume.sim.robot import Robot, load_robot
from subsume.sim.sensing import SENSE_CHUNK
from subsume.sim.world import World
from subsume.stack import Stack

__all__ = ["Episodes", "Observer", "Recorder", "ScanAll", "run_episodes"]


@dataclass(kw_only=True)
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
    ticks: dict[str, np.ndarray] | None = None  # per-tick arrays (B, K, ...) when a Recorder observed the run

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


class Observer(Protocol):
    """Told about a run of :func:`run_episodes`: its start, each tick, its result."""

    all_rays: bool  # it reads every ray and input bit (then all are cast and kept)

    def begin(self, state: BatchState, controller: Controller, max_steps: int) -> None: ...

    def tick(self, t: int, state: BatchState, controller: Controller, command: Command, hit: np.ndarray) -> None: ...

    def end(self, episodes: Episodes) -> None: ...


# a recording's dtypes: the probes of a StackController by their prefix
PROBE_DTYPES = {"state": np.int16, "data": np.int32, "valid": np.bool_, "won": np.int8}


class Recorder:
    """Keeps every tick: ``rays``, ``bits``, ``dir``, ``mag``, ``valid``, ``hit`` and the controller's probes.

    After the run, :attr:`ticks` (also set as the episodes' ``ticks``) maps each name to a
    (B, max_steps, ...) array; a robot's rows after its last tick stay 0. A stack's probes
    are ``state/<layer>``, ``data/<layer>``, ``valid/<layer>`` and ``won/<node>``."""

    all_rays = True

    def __init__(self) -> None:
        self.ticks: dict[str, np.ndarray] = {}

    def begin(self, state: BatchState, controller: Controller, max_steps: int) -> None:
        b, k, r = state.n, max_steps, state.robot
        self.ticks = {
            "rays": np.zeros((b, k, r.rays), np.float32),
            "bits": np.zeros((b, k, len(r.inputs)), np.int8),
            "dir": np.zeros((b, k), np.int8),
            "mag": np.zeros((b, k), np.int8),
            "valid": np.zeros((b, k), bool),
            "hit": np.zeros((b, k), bool),
        }
        for name, arr in controller.probes().items():
            self.ticks[name] = np.zeros((b, k), PROBE_DTYPES.get(name.split("/")[0], arr.dtype))

    def tick(self, t: int, state: BatchState, controller: Controller, command: Command, hit: np.ndarray) -> None:
        ticks = self.ticks
        ticks["rays"][:, t] = state.rays
        ticks["bits"][:, t] = state.bits
        ticks["dir"][:, t], ticks["mag"][:, t], ticks["valid"][:, t] = command
        ticks["hit"][:, t] = hit
        for name, arr in controller.probes().items():
            ticks[name][:, t] = arr

    def end(self, episodes: Episodes) -> None:
        episodes.ticks = self.ticks


class ScanAll:
    """An observer that only has every ray cast and every input computed (what the laser benchmarks time)."""

    all_rays = True

    def begin(self, state: BatchState, controller: Controller, max_steps: int) -> None:
        pass

    def tick(self, t: int, state: BatchState, controller: Controller, command: Command, hit: np.ndarray) -> None:
        pass

    def end(self, episodes: Episodes) -> None:
        pass


def run_episodes(
    controller: Controller | Stack,
    world: World,
    robot: Robot | str | None,
    starts: np.ndarray,
    seeds: np.ndarray | Sequence[int],
    *,
    max_steps: int,
    noise: bool = True,
    parallel: bool = False,
    observers: Sequence[Observer] = (),
    progress: Callable[[int, int], None] | None = None,
) -> Episodes:
    """Run B = len(starts) episodes of at most ``max_steps`` ticks; see the module docstring.

    ``controller`` decides the commands (a Stack stands for ``StackController(stack)``; a
    stack with per-robot tables is ``StackController(stack, tables)``). Only the rays of
    regions the controller reads are cast unless an observer reads them all (the bits do
    not change: each reading depends on its own ray and noise draw only). ``parallel``
    shares each tick's sensing and moving among numba's threads, each taking a few robots
    at a time until none are left, so a slower core takes fewer (:mod:`subsume.sim.crew`);
    the results do not change. ``progress(tick, max_steps)`` is called after every tick.
    """
    ctrl = as_controller(controller)
    robot = load_robot(robot)
    if world.goal is None:
        raise ValueError(f"world {world.name} has no goal")
    starts = np.array(starts, dtype=np.float64).reshape(-1, 3)
    bsz = len(starts)
    seeds = as_seeds(seeds)
    if seeds.shape != (bsz,):
        raise ValueError(f"seeds must be ({bsz},), got {seeds.shape}")
    check_starts(world, robot, starts)
    ctrl.reset(world, robot, starts)
    full = any(o.all_rays for o in observers)
    want = np.zeros(len(robot.inputs), bool)
    want[[robot.input_names.index(n) for n in ctrl.wants]] = True
    state = BatchState(world, robot, bsz, noise=noise, want=want | full, all_rays=full, keep_rays=full)
    state.reset(slice(None), starts, seeds, check=False)
    # no more threads than the laser has chunks of robots to hand out
    with Crew(max(min(numba.get_num_threads(), bsz // SENSE_CHUNK), 1) if parallel else 1) as crew:
        poses = _loop(state, ctrl, int(max_steps), observers, progress, crew)
    ep = Episodes(
        dist_dest=state.dist(),
        n_steps=state.n_steps,
        n_stuck=state.n_stuck,
        n_back=state.n_back,
        reached=state.reached,
        poses=poses,
        lengths=state.n_steps + 1,
        starts=starts,
        seeds=seeds,
        max_steps=int(max_steps),
        input_names=robot.input_names,
    )
    for o in observers:
        o.end(ep)
    return ep


def _loop(
    state: BatchState,
    ctrl: Controller,
    k: int,
    observers: Sequence[Observer],
    progress: Callable[[int, int], None] | None,
    crew: Crew,
) -> np.ndarray:
    """The tick loop of a reset state and controller: every pose, (B, k + 1, 3)."""
    # tick-major while running (a tick's poses are one contiguous write, not one cache line
    # per robot: ~4 % of a paper-world tick at B = 300), robot-major in the result
    traj = np.empty((k + 1, state.n, 3))
    traj[0] = state.poses
    active = np.flatnonzero(~state.reached)
    for o in observers:
        o.begin(state, ctrl, k)
    for t in range(k):
        if active.size == 0:
            traj[t + 1 :] = state.poses
            break
        state.sense(active, crew)
        command = ctrl.act(active, state.poses, state.bits, t)
        hit, _, n_now = state.move(active, *command, crew=crew)
        traj[t + 1] = state.poses
        if progress is not None:
            progress(t + 1, k)
        for o in observers:
            o.tick(t, state, ctrl, command, hit)
        if n_now:
            active = active[~state.reached[active]]
    return np.ascontiguousarray(traj.transpose(1, 0, 2))
