"""N robots in one world, stepped one command at a time: the engine under both envs.

The robots are a :class:`subsume.sim.batch.BatchState` (the simulator's one batch): sense at
the pose with the range noise of (seed, tick) -> the caller's command -> the move with the
advance or turn noise of (seed, tick). Every robot keeps its own tick, so robots reset at
different times still draw exactly the noise they would draw alone.

Reward (the fitness of :mod:`subsume.sim.fitness`, as a potential so that an episode's return
is its fitness): with ``phi = K1/(DistDest+1) + K3/(nStuck+1) + K4/(nBack+1)``, a step earns
``phi_t - phi_(t-1)``, and the step that ends the episode (goal reached, or ``max_steps``)
adds ``K2/nSteps`` and ``K6`` if the goal is reached. The return of an episode is then its
fitness minus ``phi_0`` (a constant of the start). ``K5 * Path`` is left out: it needs the
planner's reference path for every start, so an env takes no K5.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

import numpy as np

from subsume.sim.batch import BatchState
from subsume.sim.fitness import Weights, combine, potential, weights_from
from subsume.sim.robot import Robot, load_robot
from subsume.sim.world import World

__all__ = ["Batch", "resolve_world"]


def resolve_world(world: World | str | os.PathLike | None) -> World:
    """A World, a world file, or None for the paper's world."""
    if isinstance(world, World):
        return world
    from subsume.examples import example
    from subsume.sim.world_spec import load_world

    return load_world(example("paper", "world.yaml") if world is None else world)


class Batch:
    """N robots of one model in one world; rows are reset, observed and moved independently.

    ``weights``: :class:`~subsume.sim.fitness.Weights` or a mapping of some of K1, K2, K3,
    K4, K6 (the rest keep the defaults of :mod:`subsume.sim.fitness`)."""

    def __init__(
        self,
        n: int,
        world: World | str | None,
        robot: Robot | str | None,
        *,
        obs: str = "bits",
        max_steps: int = 300,
        noise: bool = True,
        weights: Weights | Mapping[str, float] | None = None,
    ):
        if obs not in ("bits", "ranges"):
            raise ValueError(f"obs must be 'bits' or 'ranges', not {obs!r}")
        if int(max_steps) < 1:
            raise ValueError(f"max_steps must be >= 1, not {max_steps!r}")
        if isinstance(weights, Mapping) and "K5" in weights:
            raise ValueError("K5 weighs the path similarity, which an env does not compute: leave it out")
        self.weights = weights_from(weights)
        self.world, self.robot = resolve_world(world), load_robot(robot)
        self.n, self.obs_kind, self.max_steps = int(n), obs, int(max_steps)
        # every bit, and with "ranges" every ray (the bits do not change)
        self.state = BatchState(self.world, self.robot, self.n, noise=noise, all_rays=obs == "ranges", keep_rays=True)
        self.noise = self.state.noise
        self.phi = np.zeros(self.n)
        self._valid = np.ones(self.n, bool)

    @property
    def poses(self) -> np.ndarray:
        return self.state.poses

    def dist(self, rows: np.ndarray) -> np.ndarray:
        return self.state.dist(rows)

    def _phi(self, rows: np.ndarray) -> np.ndarray:
        s = self.state
        return potential(self.weights, s.dist(rows), s.n_stuck[rows], s.n_back[rows])

    def reset(self, rows: np.ndarray, starts: np.ndarray, seeds: np.ndarray) -> None:
        self.state.reset(rows, starts, seeds)
        self.phi[rows] = self._phi(rows)

    def observe(self, rows: np.ndarray) -> np.ndarray:
        """Observations of ``rows`` at their current ticks: (len(rows), n_inputs) int8 or (len(rows), rays) float32."""
        s = self.state
        s.sense(rows)
        if self.obs_kind == "bits":
            return s.bits[rows].astype(np.int8)
        assert s.rays is not None
        return s.rays[rows].astype(np.float32)

    def act(
        self, rows: np.ndarray, dirs: np.ndarray, mags: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """One command for each of ``rows``: (reward, terminated, truncated, hit) per row."""
        s = self.state
        d = np.zeros(self.n, np.int64)
        m = np.zeros(self.n, np.int64)
        d[rows], m[rows] = dirs, mags
        hit, _, _ = s.move(np.ascontiguousarray(rows, dtype=np.int64), d, m, self._valid)
        phi = self._phi(rows)
        reward = phi - self.phi[rows]
        self.phi[rows] = phi
        terminated = s.reached[rows].copy()
        truncated = ~terminated & (s.n_steps[rows] >= self.max_steps)
        done = terminated | truncated
        w = self.weights
        reward[done] += w.K2 / s.n_steps[rows][done]
        if w.K6:
            reward[terminated] += w.K6
        return reward, terminated, truncated, hit[rows]

    def info(self, i: int) -> dict[str, Any]:
        s = self.state
        return {
            "n_steps": int(s.n_steps[i]),
            "n_stuck": int(s.n_stuck[i]),
            "n_back": int(s.n_back[i]),
            "dist_dest": float(s.dist(np.array([i]))[0]),
            "reached": bool(s.reached[i]),
            "tick": int(s.ticks[i]),
            "pose": tuple(s.poses[i].tolist()),
        }

    def fitness(self, i: int) -> float:
        """Robot i's fitness of its episode so far (:func:`subsume.sim.fitness.combine`, without K5 * Path)."""
        s, rows = self.state, np.array([i])
        terms = {
            "dist": s.dist(rows),
            "steps": s.n_steps[rows].astype(np.float64),
            "stuck": s.n_stuck[rows].astype(np.float64),
            "back": s.n_back[rows].astype(np.float64),
            "path": np.zeros(1),
            "reached": s.reached[rows].astype(np.float64),
        }
        return float(combine(self.weights, terms)[0])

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
