"""One robot stepped from outside: a hardware closed loop, or a plain ``Machine`` deciding.

``sense()`` gives every robot input bit for the current pose with this tick's noise;
``act(dir, mag, valid)`` carries out one command and advances the tick. The robot is row 0
of a :class:`~subsume.sim.batch.BatchState`, so driven by ``subsume.engine.Machine`` it
reproduces :func:`subsume.sim.episodes.run_episodes` step for step.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from subsume.sim.batch import BatchState
from subsume.sim.crew import new_ctrl
from subsume.sim.laser import entry_point
from subsume.sim.robot import Robot, load_robot
from subsume.sim.sensing import sense_rows
from subsume.sim.world import World

__all__ = ["RobotEnv"]


class RobotEnv:
    """One robot of ``robot`` in ``world`` from ``start`` with noise ``seed``; see the module docstring."""

    def __init__(self, world: World, robot: Robot | str | None, start: Any, seed: int, noise: bool = True):
        self.world, self.robot = world, load_robot(robot)
        # every ray cast and kept, so .rays shows the whole scan
        self.state = s = BatchState(world, self.robot, 1, noise=noise, all_rays=True, keep_rays=True)
        self.noise = s.noise
        s.reset(slice(None), np.array(start, dtype=np.float64).reshape(1, 3), [seed])
        assert s.rays is not None
        self._rows = np.zeros(1, np.int64)
        self._names = list(self.robot.input_names)
        self._cmd = (np.zeros(1, np.int64), np.zeros(1, np.int64), np.zeros(1, bool))
        # the kernels' arguments built once and called without numba's type dispatch: at
        # B = 1 the dispatch of two kernels was a large share of a step
        self._ctrl = new_ctrl()
        self._sense_args = s.laser.kernel_args(
            self._rows, self._ctrl, 1, s.poses, s.seeds, s.ticks, s.noise, s.rays, s.bits
        ) + (s.laser.scratch(), True)
        self._sense = entry_point(sense_rows, self._sense_args)
        self._move = s.motion.single(s.poses, s.seeds, s.ticks, *self._cmd, s.noise)
        self._goal = (float(s.goal[0]), float(s.goal[1]))
        self.trajectory = [tuple(s.poses[0])]

    @property
    def tick(self) -> int:
        """Commands carried out so far (the tick the next ``sense`` reads)."""
        return int(self.state.ticks[0])

    @property
    def counters(self) -> dict[str, Any]:
        """``n_steps``, ``n_stuck``, ``n_back`` (ints) and ``reached`` (bool) so far."""
        s = self.state
        return {
            "n_steps": int(s.n_steps[0]),
            "n_stuck": int(s.n_stuck[0]),
            "n_back": int(s.n_back[0]),
            "reached": bool(s.reached[0]),
        }

    @property
    def pose(self) -> tuple[float, float, float]:
        x, y, th = self.state.poses[0].tolist()
        return x, y, th

    @property
    def rays(self) -> np.ndarray:
        """The readings of the last ``sense()``."""
        assert self.state.rays is not None
        return self.state.rays[0].copy()

    def sense(self) -> dict[str, int]:
        s = self.state
        self._ctrl[0] = 0
        self._sense(*self._sense_args)
        s.laser.post(self._rows, s.poses, s.ticks, s.rays, s.bits)
        return dict(zip(self._names, s.bits[0].tolist()))

    def act(self, dir: int, mag: int, valid: bool = True) -> None:
        """Carry out one command (frozen once the goal is reached: then nothing happens)."""
        s = self.state
        if s.reached[0]:
            return
        d, m, v = self._cmd
        d[0], m[0], v[0] = dir, mag, bool(valid)
        hit, back = self._move()
        # the counts of BatchState.move, on Python scalars: a lone robot's step is ~1 us
        s.ticks[0] += 1
        s.n_steps[0] += 1
        s.n_stuck[0] += hit
        s.n_back[0] += back
        x, y, th = s.poses[0].tolist()
        s.reached[0] = math.hypot(x - self._goal[0], y - self._goal[1]) <= s.tolerance
        self.trajectory.append((x, y, th))

    @property
    def dist_dest(self) -> float:
        p = self.state.poses[0]
        return math.hypot(p[0] - self._goal[0], p[1] - self._goal[1])
