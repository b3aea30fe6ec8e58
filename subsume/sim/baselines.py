"""Baseline controllers: the paper's potential fields (§II.A) driving the robot's motors.

A baseline is not a stack: it reads the true pose and the world's segments (the planner's
view) and gives each robot a motor command ``(dir, mag)`` per tick. It runs through
:func:`subsume.sim.episodes.run_episodes` as a controller (:mod:`subsume.sim.control`), so it moves under the same
motion model, advance/turn noise, contact handling and hit counting as a stack, on the
same starts, goals and seeds: the comparison is the controllers', not the dice's.

* ``potential-fields``: F = attraction to the goal + repulsion from every obstacle within
  the influence distance (:func:`subsume.sim.planning.force`). Each tick the robot turns
  toward F when F is off its heading by more than half its smallest turn, by the
  magnitude whose angle is nearest the error; otherwise it drives forward, by the largest
  magnitude that does not overshoot the target. In front of a wide obstacle F vanishes or
  swings back and forth: the local minimum of paper Fig. 7, which this baseline keeps.
* ``potential-fields+map``: the same field toward Dijkstra waypoints over the world's
  topological map (:func:`subsume.sim.planning.dijkstra_waypoints`, paper Fig. 8), planned
  once per episode from its start; the robot heads for the furthest waypoint it can see.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.sim.episodes import Episodes, run_episodes
from subsume.sim.geometry import wrap_pi
from subsume.sim.planning import (
    EPS1,
    ETA,
    INFLUENCE,
    dijkstra_waypoints,
    force,
    topological_map,
    visible,
)
from subsume.sim.robot import Robot
from subsume.sim.world import World

__all__ = ["BASELINES", "PotentialFields", "PotentialFieldsMap", "baseline", "run_baseline"]

FORWARD, LEFT, RIGHT = 0, 1, 2


class PotentialFields:
    """The potential-field controller; see the module docstring."""

    name = "potential-fields"
    wants: tuple[str, ...] = ()  # reads no laser bits: the field comes from the world's segments

    def __init__(self, eps1: float = EPS1, eta: float = ETA, influence: float = INFLUENCE):
        self.eps1, self.eta, self.influence = eps1, eta, influence

    def reset(self, world: World, robot: Robot, starts: np.ndarray) -> None:
        self.world, self.robot = world, robot
        self.goal = np.asarray(world.goal, float)
        n = len(starts)
        self.dirs = np.zeros(n, np.int64)
        self.mags = np.zeros(n, np.int64)
        self.valid = np.ones(n, bool)
        self.turns = np.asarray(robot.turn, float)
        self.advances = np.asarray(robot.advance, float)
        self.deadband = 0.5 * float(np.min(self.turns[1:][self.turns[1:] > 0], initial=math.pi / 30))

    def target(self, b: int, q: np.ndarray) -> np.ndarray:
        return self.goal

    def command(self, b: int, pose: np.ndarray) -> tuple[int, int]:
        q = pose[:2]
        tgt = self.target(b, q)
        f = force(self.world, q, tgt, eps1=self.eps1, eta=self.eta, influence=self.influence)
        if not np.any(f):
            return FORWARD, 0  # the field vanished: the robot stands (a local minimum)
        err = math.atan2(f[1], f[0]) - pose[2]
        err = wrap_pi(err)
        if abs(err) > self.deadband:
            m = int(np.argmin(np.abs(self.turns[1:] - abs(err)))) + 1
            return (LEFT if err > 0 else RIGHT), m
        dist = float(np.hypot(*(tgt - q)))
        fits = np.flatnonzero(self.advances[1:] <= dist) + 1
        return FORWARD, int(fits[-1]) if len(fits) else 1

    def act(
        self, rows: np.ndarray, poses: np.ndarray, bits: np.ndarray, tick: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        for b in rows:
            self.dirs[b], self.mags[b] = self.command(int(b), poses[b])
        return self.dirs, self.mags, self.valid

    def probes(self) -> dict[str, np.ndarray]:
        """None: its state is the pose it reads."""
        return {}


class PotentialFieldsMap(PotentialFields):
    """Potential fields between Dijkstra waypoints over the topological map."""

    name = "potential-fields+map"

    def reset(self, world: World, robot: Robot, starts: np.ndarray) -> None:
        super().reset(world, robot, starts)
        graph = topological_map(world)
        self.paths = [dijkstra_waypoints(world, s[:2], self.goal, graph, robot.radius)[1:] for s in starts]
        self.next = np.zeros(len(starts), np.int64)

    def target(self, b: int, q: np.ndarray) -> np.ndarray:
        path, k = self.paths[b], int(self.next[b])
        # skip ahead to the furthest waypoint in sight (checked from the far end: fewest tests)
        for j in range(len(path) - 1, k, -1):
            if visible(self.world, q, path[j], self.robot.radius):
                k = j
                break
        if k < len(path) - 1 and np.hypot(*(path[k] - q)) < 0.1:
            k += 1  # close enough: on to the next one
        self.next[b] = k
        return path[k]


BASELINES: dict[str, Callable[[], Any]] = {
    "potential-fields": PotentialFields,
    "potential-fields+map": PotentialFieldsMap,
}


def baseline(name: str) -> PotentialFields:
    """A fresh controller by name (``potential-fields``, ``potential-fields+map``)."""
    if name not in BASELINES:
        raise UserError(f"unknown baseline {name!r} (one of {', '.join(BASELINES)})")
    return BASELINES[name]()


def run_baseline(
    name: str,
    world: World,
    robot: Robot | str | None,
    starts: np.ndarray,
    seeds: np.ndarray,
    *,
    max_steps: int,
    noise: bool = True,
    **kw: Any,
) -> Episodes:
    """``run_episodes`` with the named baseline as the controller."""
    return run_episodes(baseline(name), world, robot, starts, seeds, max_steps=max_steps, noise=noise, **kw)
