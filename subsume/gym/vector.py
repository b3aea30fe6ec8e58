"""``NavigateVectorEnv``: ``num_envs`` robots in one batched simulator (a native ``VectorEnv``).

Autoreset mode: ``NEXT_STEP`` (declared in ``metadata["autoreset_mode"]``): the step after
an env's episode ended resets it, ignoring its action, and returns its first observation
with reward 0 and neither flag set. Env ``i`` of a vector reset with ``seed=s`` runs exactly
as ``NavigateEnv`` reset with ``seed=s + i`` (its own generator for starts and noise seeds,
its own ticks for the counter-based noise).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from subsume.gym.core import Batch
from subsume.gym.env import action_space, decode_actions, observation_space
from subsume.gym.render import Canvas

__all__ = ["NavigateVectorEnv"]

_INFO = ("n_steps", "n_stuck", "n_back", "reached")


class NavigateVectorEnv(VectorEnv):
    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        num_envs: int = 1,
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
        if int(num_envs) < 1:
            raise ValueError(f"num_envs must be >= 1, not {num_envs!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        self.num_envs = int(num_envs)
        self.sim = Batch(self.num_envs, world, robot, obs=obs, max_steps=max_steps, noise=noise, weights=weights)
        self.action_kind = action
        self.single_observation_space = observation_space(self.sim)
        self.single_action_space = action_space(action)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = render_mode
        self._rngs: list[np.random.Generator] | None = None
        self._done = np.zeros(self.num_envs, bool)
        self._all = np.arange(self.num_envs)
        self._canvas: Canvas | None = None

    def _reset_rows(self, rows: np.ndarray, options: Mapping[str, Any] | None) -> None:
        assert self._rngs is not None
        starts, seeds = [], []
        for i in rows.tolist():
            s, k = self.sim.choose(self._rngs[i], options)
            starts.append(s)
            seeds.append(k)
        self.sim.reset(rows, np.array(starts), np.array(seeds, np.uint64))

    def reset(
        self, *, seed: int | list[int] | None = None, options: Mapping[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed if isinstance(seed, int) else None)  # a list seeds the envs one by one, below
        if seed is None and self._rngs is not None:
            seeds: list[int | None] = [None] * self.num_envs
        elif seed is None or isinstance(seed, int):
            seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} envs")
        if self._rngs is None:
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
        else:
            self._rngs = [seeding.np_random(s)[0] if s is not None else r for s, r in zip(seeds, self._rngs)]
        self._reset_rows(self._all, options)
        self._done[:] = False
        return self.sim.observe(self._all), self._infos()

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        if self._rngs is None:
            raise RuntimeError("call reset() before step()")
        d, m = decode_actions(self.action_kind, actions, self.num_envs)
        reward = np.zeros(self.num_envs)
        term = np.zeros(self.num_envs, bool)
        trunc = np.zeros(self.num_envs, bool)
        again = np.flatnonzero(self._done)
        live = np.flatnonzero(~self._done)
        if len(again):
            self._reset_rows(again, None)
        if len(live):
            r, te, tr, _ = self.sim.act(live, d[live], m[live])
            reward[live], term[live], trunc[live] = r, te, tr
        self._done = term | trunc
        return self.sim.observe(self._all), reward, term, trunc, self._infos()

    def _infos(self) -> dict[str, Any]:
        state = self.sim.state
        info: dict[str, Any] = {k: getattr(state, k).copy() for k in _INFO}
        info["dist_dest"] = self.sim.dist(self._all)
        for k in list(info):
            info["_" + k] = np.ones(self.num_envs, bool)
        return info

    def render(self) -> np.ndarray | None:  # type: ignore[override]  # one frame, env 0's, as NavigateEnv gives
        """Env 0's frame (the world with every robot would hide which is which)."""
        if self.render_mode != "rgb_array":
            return None
        if self._canvas is None:
            self._canvas = Canvas(self.sim.world)
        return self._canvas.draw([], self.sim.poses[0], self.sim.robot.radius)
