"""``render_mode="rgb_array"``: the world, the path and the robot as an (H, W, 3) uint8 array."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from subsume.sim.world import World

__all__ = ["Canvas"]

_WALL, _PATH, _GOAL, _ROBOT, _HEAD = (40, 40, 40), (120, 160, 230), (60, 170, 80), (210, 60, 50), (255, 255, 255)


class Canvas:
    """The static world drawn once; each frame adds the path, the goal and the robot."""

    def __init__(self, world: World, longest: int = 480, margin: int = 8):
        self.world = world
        self.scale = (longest - 2 * margin) / max(world.width, world.height)
        self.margin = margin
        self.w = int(math.ceil(world.width * self.scale)) + 2 * margin
        self.h = int(math.ceil(world.height * self.scale)) + 2 * margin
        self.base = np.full((self.h, self.w, 3), 255, np.uint8)
        for x1, y1, x2, y2 in world.segments:
            self._line(self.base, (x1, y1), (x2, y2), _WALL)

    def _px(self, x: float, y: float) -> tuple[int, int]:
        return (int(round(self.margin + x * self.scale)), int(round(self.h - 1 - self.margin - y * self.scale)))

    def _line(self, img: np.ndarray, a: Sequence[float], b: Sequence[float], colour: tuple[int, int, int]) -> None:
        (c0, r0), (c1, r1) = self._px(*a), self._px(*b)
        n = max(abs(c1 - c0), abs(r1 - r0), 1)
        cs = np.clip(np.round(np.linspace(c0, c1, n + 1)).astype(int), 0, self.w - 1)
        rs = np.clip(np.round(np.linspace(r0, r1, n + 1)).astype(int), 0, self.h - 1)
        img[rs, cs] = colour

    def _disc(self, img: np.ndarray, x: float, y: float, radius: float, colour: tuple[int, int, int]) -> None:
        c, r = self._px(x, y)
        rad = max(radius * self.scale, 1.5)
        r0, r1 = max(int(r - rad), 0), min(int(r + rad) + 1, self.h)
        c0, c1 = max(int(c - rad), 0), min(int(c + rad) + 1, self.w)
        rr, cc = np.mgrid[r0:r1, c0:c1]
        img[r0:r1, c0:c1][(rr - r) ** 2 + (cc - c) ** 2 <= rad * rad] = colour

    def draw(self, path: Sequence[tuple[float, float]], pose: Sequence[float], radius: float) -> np.ndarray:
        img = self.base.copy()
        if self.world.goal is not None:
            self._disc(img, *self.world.goal, self.world.goal_tolerance, _GOAL)
        for a, b in zip(path[:-1], path[1:]):
            self._line(img, a, b, _PATH)
        x, y, th = (float(v) for v in pose)
        self._disc(img, x, y, radius, _ROBOT)
        self._line(img, (x, y), (x + radius * math.cos(th), y + radius * math.sin(th)), _HEAD)
        return img
