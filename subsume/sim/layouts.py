"""The obstacle layouts of the world families: each fills a :class:`Layout` with walls and boxes,
a start area on the left and a goal area on the right (:mod:`subsume.sim.families` turns the
result into a checked, seeded :class:`~subsume.sim.world.World`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = ["LAYOUTS", "Layout", "THICK"]

THICK = 0.05  # m: thickness of generated walls


# -------------------------------------------------------------------------------------
# a small layout builder: every family fills one of these


class Layout:
    def __init__(self, w: float, h: float):
        self.w, self.h = w, h
        self.rects: list[tuple[str, list[float]]] = []
        self.start_box = [0.2, 0.2, 0.55, h - 0.2]  # x0 y0 x1 y1 where starts are drawn
        self.goal_box = [w - 0.55, 0.2, w - 0.2, h - 0.2]

    def rect(self, name: str, x0: float, y0: float, x1: float, y1: float) -> None:
        x0, x1 = max(0.0, min(x0, x1)), min(self.w, max(x0, x1))
        y0, y1 = max(0.0, min(y0, y1)), min(self.h, max(y0, y1))
        if x1 - x0 > 1e-3 and y1 - y0 > 1e-3:
            self.rects.append((name, [x0, y0, x1, y1]))


def _clutter(L: Layout, rng: np.random.Generator, p: dict) -> None:
    lo, hi = p["box"]
    x0, x1 = 0.75, L.w - 0.75
    area, target = 0.0, p["density"] * (x1 - x0) * L.h
    k = 0
    while area < target and k < 200:
        sw, sh = rng.uniform(lo, hi, 2)
        cx, cy = rng.uniform(x0, x1), rng.uniform(0.0, L.h)
        L.rect(f"box{k}", cx - sw / 2, cy - sh / 2, cx + sw / 2, cy + sh / 2)
        area += sw * sh
        k += 1


def _baffles(L: Layout, rng: np.random.Generator, p: dict) -> None:
    n, gap = int(p["count"]), float(p["gap"])
    xs = np.linspace(0.9, L.w - 0.9, n) if n > 1 else np.array([L.w / 2])
    jitter = 0.25 * (xs[1] - xs[0]) if n > 1 else 0.3
    side = int(rng.integers(2))
    for k, x in enumerate(xs):
        x = float(x + rng.uniform(-jitter, jitter))
        reach = L.h - gap - rng.uniform(0.0, 0.3 * gap)
        if (k + side) % 2 == 0:
            L.rect(f"baffle{k}", x - THICK / 2, 0.0, x + THICK / 2, reach)
        else:
            L.rect(f"baffle{k}", x - THICK / 2, L.h - reach, x + THICK / 2, L.h)


def _doors(L: Layout, rng: np.random.Generator, p: dict) -> None:
    n, door = int(p["walls"]), float(p["door"])
    xs = np.linspace(0.9, L.w - 0.9, n) if n > 1 else np.array([rng.uniform(0.4, 0.6) * L.w])
    for k, x in enumerate(xs):
        y = float(rng.uniform(0.1 + door / 2, L.h - 0.1 - door / 2))
        L.rect(f"wall{k}a", x - THICK / 2, 0.0, x + THICK / 2, y - door / 2)
        L.rect(f"wall{k}b", x - THICK / 2, y + door / 2, x + THICK / 2, L.h)


def _rooms(L: Layout, rng: np.random.Generator, p: dict) -> None:
    nc, nr = (int(v) for v in p["grid"])
    door = float(p["door"])
    cw, ch = L.w / nc, L.h / nr
    # walls between neighbouring rooms: ("v", i, j) is the wall east of room (i, j)
    walls = [("v", i, j) for i in range(nc - 1) for j in range(nr)] + [
        ("h", i, j) for i in range(nc) for j in range(nr - 1)
    ]
    parent = {(i, j): (i, j) for i in range(nc) for j in range(nr)}

    def root(a):
        while parent[a] != a:
            a = parent[a]
        return a

    doors = set()
    for idx in rng.permutation(len(walls)):
        kind, i, j = walls[idx]
        a, b = (i, j), ((i + 1, j) if kind == "v" else (i, j + 1))
        if root(a) != root(b):
            parent[root(a)] = root(b)
            doors.add(walls[idx])
        elif rng.uniform() < p["extra"]:
            doors.add(walls[idx])
    for kind, i, j in walls:
        if kind == "v":
            x, y0, y1 = (i + 1) * cw, j * ch, (j + 1) * ch
            if (kind, i, j) in doors:
                y = float(rng.uniform(y0 + 0.08 + door / 2, y1 - 0.08 - door / 2))
                L.rect(f"v{i}{j}a", x - THICK / 2, y0, x + THICK / 2, y - door / 2)
                L.rect(f"v{i}{j}b", x - THICK / 2, y + door / 2, x + THICK / 2, y1)
            else:
                L.rect(f"v{i}{j}", x - THICK / 2, y0, x + THICK / 2, y1)
        else:
            y, x0, x1 = (j + 1) * ch, i * cw, (i + 1) * cw
            if (kind, i, j) in doors:
                x = float(rng.uniform(x0 + 0.08 + door / 2, x1 - 0.08 - door / 2))
                L.rect(f"h{i}{j}a", x0, y - THICK / 2, x - door / 2, y + THICK / 2)
                L.rect(f"h{i}{j}b", x + door / 2, y - THICK / 2, x1, y + THICK / 2)
            else:
                L.rect(f"h{i}{j}", x0, y - THICK / 2, x1, y + THICK / 2)
    # start in the west column, goal in the east column, in different rows when there are two
    rs = int(rng.integers(nr))
    rg = (rs + int(rng.integers(1, nr))) % nr if nr > 1 else 0
    m = 0.12
    L.start_box = [m, rs * ch + m, cw - m, (rs + 1) * ch - m]
    L.goal_box = [L.w - cw + m, rg * ch + m, L.w - m, (rg + 1) * ch - m]


def _u_trap(L: Layout, rng: np.random.Generator, p: dict) -> None:
    width, depth = float(p["width"]), float(p["depth"])
    cx = float(rng.uniform(0.42, 0.58) * L.w)
    cy = float(rng.uniform(0.5 * width + 0.35, L.h - 0.5 * width - 0.35))
    back = cx + depth / 2
    mouth = cx - depth / 2  # the open side faces the start area (west)
    y0, y1 = cy - width / 2, cy + width / 2
    L.rect("u_back", back, y0 - THICK, back + THICK, y1 + THICK)
    L.rect("u_south", mouth, y0 - THICK, back, y0)
    L.rect("u_north", mouth, y1, back, y1 + THICK)
    # starts in front of the mouth, goals behind the back: the straight way runs into the U
    L.start_box = [0.2, max(0.2, y0 + 0.05), min(0.6, mouth - 0.2), min(L.h - 0.2, y1 - 0.05)]
    L.goal_box = [min(back + 0.35, L.w - 0.35), max(0.2, y0), L.w - 0.2, min(L.h - 0.2, y1)]


def _maze(L: Layout, rng: np.random.Generator, p: dict) -> None:
    cell = float(p["cell"])
    nc, nr = max(1, int(L.w // cell)), max(1, int(L.h // cell))
    cw, ch = L.w / nc, L.h / nr
    seen = {(0, 0)}
    open_walls = set()
    stack = [(0, 0)]
    while stack:  # depth-first carving: a perfect maze (one way between any two cells)
        i, j = stack[-1]
        nbrs = [
            (i + di, j + dj)
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= i + di < nc and 0 <= j + dj < nr and (i + di, j + dj) not in seen
        ]
        if not nbrs:
            stack.pop()
            continue
        n = nbrs[int(rng.integers(len(nbrs)))]
        open_walls.add(frozenset([(i, j), n]))
        seen.add(n)
        stack.append(n)
    for i in range(nc):
        for j in range(nr):
            if i + 1 < nc and frozenset([(i, j), (i + 1, j)]) not in open_walls:
                x = (i + 1) * cw
                L.rect(f"mv{i}_{j}", x - THICK / 2, j * ch - THICK / 2, x + THICK / 2, (j + 1) * ch + THICK / 2)
            if j + 1 < nr and frozenset([(i, j), (i, j + 1)]) not in open_walls:
                y = (j + 1) * ch
                L.rect(f"mh{i}_{j}", i * cw - THICK / 2, y - THICK / 2, (i + 1) * cw + THICK / 2, y + THICK / 2)
    m = 0.12
    rs, rg = int(rng.integers(nr)), int(rng.integers(nr))
    L.start_box = [m, rs * ch + m, cw - m, (rs + 1) * ch - m]
    L.goal_box = [L.w - cw + m, rg * ch + m, L.w - m, (rg + 1) * ch - m]


LAYOUTS: dict[str, tuple[Callable[[Layout, np.random.Generator, dict], None], dict[str, Any]]] = {
    "clutter": (_clutter, {"density": 0.12, "box": [0.10, 0.40]}),
    "baffles": (_baffles, {"count": 3, "gap": 0.45}),
    "doors": (_doors, {"walls": 2, "door": 0.35}),
    "rooms": (_rooms, {"size": [3.0, 3.0], "grid": [2, 2], "door": 0.40, "extra": 0.3}),
    "u-trap": (_u_trap, {"width": 0.6, "depth": 0.5}),
    "maze": (_maze, {"cell": 0.5, "blocked": 0.0}),
}
