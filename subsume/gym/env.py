"""``subsume/Navigate-v0``: one robot in a world, reach the goal.

Observations (``obs=``): ``"bits"`` the robot's input bits (``MultiBinary``, the bits a stack
reads) or ``"ranges"`` the laser's readings in metres (``Box``). Actions (``action=``):
``"multidiscrete"`` ``[dir, mag]`` (``MultiDiscrete([4, 16])``: dir 0 forward, 1 left, 2 right,
3 back; mag 0..15 on the robot's scale) or ``"discrete"`` ``dir * 16 + mag`` (``Discrete(64)``).
Rewards: see :mod:`subsume.gym.core` (the paper's fitness terms; an episode's return is its
fitness minus a constant of the start). ``terminated`` = the goal is reached; ``truncated`` =
``max_steps`` commands without reaching it. ``reset(seed=, options={"start": (x, y, th),
"noise_seed": s})``: the start is one of the world's starts (drawn) unless given; the noise
seed is drawn unless given. ``render_mode="rgb_array"`` draws the world, the path and the robot.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from subsume.gym.core import Batch
from subsume.gym.render import Canvas
from subsume.sim.robot import Robot
from subsume.sim.world import World

__all__ = ["ENV_ID", "NavigateEnv", "action_space", "decode_actions", "observation_space"]

ENV_ID = "subsume/Navigate-v0"
N_DIRS, N_MAGS = 4, 16


def observation_space(batch: Batch) -> spaces.Space:
    if batch.obs_kind == "bits":
        return spaces.MultiBinary(len(batch.robot.inputs))
    return spaces.Box(0.0, float(batch.robot.max_range), (batch.robot.rays,), np.float32)


def action_space(action: str) -> spaces.Space:
    if action == "multidiscrete":
        return spaces.MultiDiscrete([N_DIRS, N_MAGS])
    if action == "discrete":
        return spaces.Discrete(N_DIRS * N_MAGS)
    raise ValueError(f"action must be 'multidiscrete' or 'discrete', not {action!r}")


def decode_actions(action: str, a: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(dirs, mags) of n actions in the given action space's format."""
    a = np.asarray(a, dtype=np.int64)
    if action == "discrete":
        a = a.reshape(n)
        d, m = a // N_MAGS, a % N_MAGS
    else:
        a = a.reshape(n, 2)
        d, m = a[:, 0], a[:, 1]
    if (d < 0).any() or (d >= N_DIRS).any() or (m < 0).any() or (m >= N_MAGS).any():
        raise ValueError(f"action out of range: {a.tolist()}")
    return d, m


class NavigateEnv(gym.Env):
    """One robot of ``robot`` (a preset name, a file or a Robot) in ``world`` (a file or a World)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        world: Any = None,
        robot: Any = "paper",
        *,
        obs: str = "bits",
        action: str = "multidiscrete",
        max_steps: int = 300,
        noise: bool = True,
        weights: Mapping[str, float] | None = None,
        render_mode: str | None = None,
    ):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        self.sim = Batch(1, world, robot, obs=obs, max_steps=max_steps, noise=noise, weights=weights)
        self.action_kind = action
        self.observation_space = observation_space(self.sim)
        self.action_space = action_space(action)
        self.render_mode = render_mode
        self._rows = np.zeros(1, np.int64)
        self._canvas: Canvas | None = None
        self._path: list[tuple[float, float]] = []
        self._started = False

    @property
    def world(self) -> World:
        return self.sim.world

    @property
    def robot(self) -> Robot:
        return self.sim.robot

    def reset(
        self, *, seed: int | None = None, options: Mapping[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        start, noise_seed = self.sim.choose(self.np_random, options)
        self.sim.reset(self._rows, start[None], np.array([noise_seed], np.uint64))
        self._started = True
        self._path = [tuple(self.sim.poses[0, :2].tolist())]
        info = self.sim.info(0)
        info["noise_seed"] = noise_seed
        return self.sim.observe(self._rows)[0], info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not self._started:
            raise RuntimeError("call reset() before step()")
        d, m = decode_actions(self.action_kind, action, 1)
        reward, term, trunc, hit = self.sim.act(self._rows, d, m)
        self._path.append(tuple(self.sim.poses[0, :2].tolist()))
        info = self.sim.info(0)
        info["hit"] = bool(hit[0])
        if term[0] or trunc[0]:
            info["fitness"] = self.sim.fitness(0)
        return self.sim.observe(self._rows)[0], float(reward[0]), bool(term[0]), bool(trunc[0]), info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        if self._canvas is None:
            self._canvas = Canvas(self.sim.world)
        return self._canvas.draw(self._path, self.sim.poses[0], self.sim.robot.radius)
