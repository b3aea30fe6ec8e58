"""N robots in one world, stepped one command at a time: the engine under both envs.

One robot's tick is the simulator's (``subsume.sim.episodes``): sense at the pose with the
range noise of (seed, tick) -> the caller's command -> the move with the advance or turn
noise of (seed, tick). Every robot keeps its own tick, so robots reset at different times
still draw exactly the noise they would draw alone.

Reward (the paper's fitness terms, as a potential so that an episode's return is its
fitness): with ``phi = K1/(DistDest+1) + K3/(nStuck+1) + K4/(nBack+1)``, a step earns
``phi_t - phi_(t-1)``, and the step that ends the episode (goal reached, or ``max_steps``)
adds ``K2/nSteps``. The return of an episode is then the paper's fitness minus ``phi_0``
(a constant of the start). ``K5 * Path`` is left out: it needs the planner's reference path
for every start (``genetics`` computes it); K6 is ours and not in the paper.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from subsume.sim.episodes import check_starts
from subsume.sim.laser import Laser
from subsume.sim.motion import Motion
from subsume.sim.robot import Robot, load_robot
from subsume.sim.world import World

__all__ = ["PAPER_WEIGHTS", "Batch", "resolve_world"]

PAPER_WEIGHTS = {"K1": 10.0, "K2": 200.0, "K3": 3.0, "K4": 0.5}  # examples/paper/evolve.yaml


def resolve_world(world: World | str | os.PathLike | None) -> World:
    """A World, a world file, or None for the paper's world."""
    if isinstance(world, World):
        return world
    from subsume.examples import example
    from subsume.sim.world_spec import load_world

    return load_world(example("paper", "world.yaml") if world is None else world)


@dataclass
class _Counters:
    n_steps: np.ndarray
    n_stuck: np.ndarray
    n_back: np.ndarray
    reached: np.ndarray


class Batch:
    """N robots of one model in one world; rows are reset, observed and moved independently."""

    def __init__(
        self,
        n: int,
        world: World | str | None,
        robot: Robot | str | None,
        *,
        obs: str = "bits",
        max_steps: int = 300,
        noise: bool = True,
        weights: Mapping[str, float] | None = None,
    ):
        if obs not in ("bits", "ranges"):
            raise ValueError(f"obs must be 'bits' or 'ranges', not {obs!r}")
        if int(max_steps) < 1:
            raise ValueError(f"max_steps must be >= 1, not {max_steps!r}")
        self.world, self.robot = resolve_world(world), load_robot(robot)
        if self.world.goal is None:
            raise ValueError(f"world {self.world.name} has no goal")
        self.n, self.obs_kind, self.max_steps, self.noise = int(n), obs, int(max_steps), bool(noise)
        w = dict(PAPER_WEIGHTS)
        for k, v in (weights or {}).items():
            if k not in PAPER_WEIGHTS:
                raise ValueError(f"unknown weight {k!r} (one of {', '.join(PAPER_WEIGHTS)})")
            w[k] = float(v)
        self.weights = w
        self.laser = Laser(self.world, self.robot, cull=True)
        if obs == "ranges":
            self.laser.set_span((0, self.robot.rays))
        self.motion = Motion(self.world, self.robot)
        self.poses = np.zeros((self.n, 3))
        self.seeds = np.zeros(self.n, np.uint64)
        self.ticks = np.zeros(self.n, np.int64)
        self.rays = np.full((self.n, self.robot.rays), self.robot.max_range)
        self.bits = np.zeros((self.n, len(self.robot.inputs)), np.int64)
        self.c = _Counters(
            np.zeros(self.n, np.int64), np.zeros(self.n, np.int64), np.zeros(self.n, np.int64), np.zeros(self.n, bool)
        )
        self.phi = np.zeros(self.n)
        self._goal = np.asarray(self.world.goal, dtype=np.float64)
        self._valid = np.ones(self.n, bool)

    # -- state -----------------------------------------------------------------------
    def dist(self, rows: np.ndarray) -> np.ndarray:
        p = self.poses[rows]
        return np.hypot(p[:, 0] - self._goal[0], p[:, 1] - self._goal[1])

    def _phi(self, rows: np.ndarray) -> np.ndarray:
        w, c = self.weights, self.c
        return w["K1"] / (self.dist(rows) + 1.0) + w["K3"] / (c.n_stuck[rows] + 1.0) + w["K4"] / (c.n_back[rows] + 1.0)

    def reset(self, rows: np.ndarray, starts: np.ndarray, seeds: np.ndarray) -> None:
        starts = np.array(starts, dtype=np.float64).reshape(-1, 3)
        check_starts(self.world, self.robot, starts)
        starts[:, 2] = (starts[:, 2] + math.pi) % (2 * math.pi) - math.pi
        self.poses[rows] = starts
        self.seeds[rows] = np.asarray(seeds, dtype=np.uint64)
        self.ticks[rows] = 0
        for a in (self.c.n_steps, self.c.n_stuck, self.c.n_back):
            a[rows] = 0
        self.c.reached[rows] = self.dist(rows) <= self.world.goal_tolerance
        self.phi[rows] = self._phi(rows)

    def observe(self, rows: np.ndarray) -> np.ndarray:
        """Observations of ``rows`` at their current ticks: (len(rows), n_inputs) int8 or (len(rows), rays) float32."""
        self.laser.sense(
            self.poses, self.seeds, self.ticks, noise=self.noise, rows=rows, rays_out=self.rays, bits_out=self.bits
        )
        if self.obs_kind == "bits":
            return self.bits[rows].astype(np.int8)
        return self.rays[rows].astype(np.float32)

    def act(
        self, rows: np.ndarray, dirs: np.ndarray, mags: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """One command for each of ``rows``: (reward, terminated, truncated, hit) per row."""
        d = np.zeros(self.n, np.int64)
        m = np.zeros(self.n, np.int64)
        d[rows], m[rows] = dirs, mags
        hit, back = self.motion.move(rows, self.poses, self.seeds, self.ticks, d, m, self._valid, self.noise)
        self.ticks[rows] += 1
        c = self.c
        c.n_steps[rows] += 1
        c.n_stuck[rows] += hit[rows]
        c.n_back[rows] += back[rows]
        c.reached[rows] = self.dist(rows) <= self.world.goal_tolerance
        phi = self._phi(rows)
        reward = phi - self.phi[rows]
        self.phi[rows] = phi
        terminated = c.reached[rows].copy()
        truncated = ~terminated & (c.n_steps[rows] >= self.max_steps)
        done = terminated | truncated
        reward[done] += self.weights["K2"] / c.n_steps[rows][done]
        return reward, terminated, truncated, hit[rows]

    def info(self, i: int) -> dict[str, Any]:
        c = self.c
        return {
            "n_steps": int(c.n_steps[i]),
            "n_stuck": int(c.n_stuck[i]),
            "n_back": int(c.n_back[i]),
            "dist_dest": float(self.dist(np.array([i]))[0]),
            "reached": bool(c.reached[i]),
            "tick": int(self.ticks[i]),
            "pose": tuple(self.poses[i].tolist()),
        }

    def fitness(self, i: int) -> float:
        """The paper's fitness of robot i's episode so far (without K5 * Path)."""
        c, w = self.c, self.weights
        rows = np.array([i])
        return float(self._phi(rows)[0] + w["K2"] / max(int(c.n_steps[i]), 1))

    def choose(self, rng: np.random.Generator, options: Mapping[str, Any] | None) -> tuple[np.ndarray, int]:
        """(start, noise seed) for one reset: from ``options`` or drawn from ``rng``."""
        options = options or {}
        if "start" in options:
            start = np.asarray(options["start"], dtype=np.float64).reshape(3)
        else:
            if not self.world.starts:
                raise ValueError(f"world {self.world.name} has no starts: pass options={{'start': (x, y, theta)}}")
            start = np.asarray(self.world.starts[int(rng.integers(len(self.world.starts)))], dtype=np.float64)
        seed = int(options["noise_seed"]) if "noise_seed" in options else int(rng.integers(0, 2**63 - 1))
        return start, seed
