"""Worlds: a rectangular arena, obstacles as polygons or segments, start poses, a goal.

Everything the laser and the motion see is a line segment, so a world boils down to
``World.segments``, an (M, 4) array of ``x1 y1 x2 y2`` rows (polygon edges, free
segments and, unless ``walls: false``, the four arena walls). The arena is
``[0, width] x [0, height]`` in metres; angles are radians, counter-clockwise from +x.

Two formats load:

* YAML (``.yaml``/``.yml``)::

      world: paper
      arena: [3.0, 2.0]              # width, height (m); walls around it unless walls: false
      obstacles:
        - {name: box, rect: [1.25, 0.5, 1.75, 1.5]}          # x0 y0 x1 y1
        - {name: wedge, polygon: [[0.2, 0.2], [0.4, 0.2], [0.3, 0.4]]}
        - {name: fence, segment: [2.0, 0.0, 2.0, 0.3]}
      starts: [[0.4, 1.0, 0.0]]      # x, y, theta; or {x:, y:, theta_deg:}
      goal: {at: [2.6, 1.0], tolerance: 0.15}
      map:                           # optional topological map
        nodes: {a: [0.5, 0.3], b: [1.5, 0.3]}
        edges: [[a, b], [b, c, 1.2]] # cost defaults to the distance

  A YAML world may also take its geometry from a lab file: ``wrl: path.wrl`` (and
  ``top: path.top``), adding starts and a goal, which ``.wrl`` files lack.
* The lab's ``.wrl`` files (``( dimensions NAME W H )``, ``( polygon KIND NAME x1 y1 ...)``)
  with an optional ``.top`` topological map (``( node I X Y )``, ``( connection I J COST )``)
  beside it or given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import networkx as nx
import numpy as np

from subsume.sim.geometry import points_segments_d2
from subsume.yamlio import SpecError, Where

WORLD_KEYS = {"world", "notes", "arena", "walls", "obstacles", "starts", "goal", "map", "wrl", "top"}
OBSTACLE_SHAPES = ("rect", "polygon", "segment")
DEFAULT_TOLERANCE = 0.10
MAX_POLYGON_VERTICES = 10_000  # one polygon: the self-intersection test is quadratic


@dataclass(frozen=True, eq=False)
class Obstacle:
    """One obstacle: a closed polygon, an open polyline segment, or an arena wall."""

    name: str
    kind: str  # "obstacle" for user polygons, "segment", "wall" (arena or lab wall)
    points: np.ndarray  # (n, 2) vertices
    closed: bool = True

    def edges(self) -> np.ndarray:
        p = self.points
        q = np.roll(p, -1, axis=0) if self.closed else p[1:]
        p = p if self.closed else p[:-1]
        return np.hstack([p, q])


@dataclass(frozen=True, eq=False)
class World:
    """A validated world: a value (frozen; change it with ``dataclasses.replace``).

    Build it with :func:`build_world` (plain data), :func:`load_world` (a file) or
    :func:`subsume.sim.lab.load_wrl` (the lab's files).
    """

    name: str
    size: tuple[float, float]
    obstacles: tuple[Obstacle, ...]
    starts: tuple[tuple[float, float, float], ...] = ()
    goal: tuple[float, float] | None = None
    goal_tolerance: float = DEFAULT_TOLERANCE
    topo: nx.Graph | None = None
    walls: bool = True
    notes: str = ""
    source: str | None = None
    warnings: tuple[str, ...] = ()
    # derived in __post_init__: every obstacle's edges (M, 4), and which obstacle owns each
    segments: np.ndarray = field(init=False, repr=False)
    segment_owner: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        object.__setattr__(self, "starts", tuple(tuple(float(v) for v in s) for s in self.starts))
        object.__setattr__(self, "warnings", tuple(self.warnings))
        rows, owner = [], []
        for k, ob in enumerate(self.obstacles):
            e = ob.edges()
            rows.append(e)
            owner.extend([k] * len(e))
        segs = np.vstack(rows) if rows else np.zeros((0, 4))
        keep = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1]) > 0
        segments = np.ascontiguousarray(segs[keep], dtype=np.float64)
        owners = np.asarray(owner, dtype=np.int64)[keep] if owner else np.zeros(0, np.int64)
        segments.flags.writeable = owners.flags.writeable = False
        object.__setattr__(self, "segments", segments)
        object.__setattr__(self, "segment_owner", owners)

    @cached_property
    def closed_boxes(self) -> tuple[tuple[Obstacle, ...], np.ndarray, np.ndarray]:
        """(the closed obstacles, their bounding boxes' (N, 2) lower and upper corners)."""
        closed = tuple(ob for ob in self.obstacles if ob.closed)
        lo = np.array([ob.points.min(axis=0) for ob in closed]).reshape(-1, 2)
        hi = np.array([ob.points.max(axis=0) for ob in closed]).reshape(-1, 2)
        lo.flags.writeable = hi.flags.writeable = False
        return closed, lo, hi

    @cached_property
    def segment_sides(self) -> np.ndarray:
        """Per segment, which side of its line is its polygon's inside (for culling back faces).

        +1: the inside lies to the left of x1 y1 -> x2 y2 (a counter-clockwise polygon), -1 to
        the right, 0: not the edge of a closed, simple polygon of non-zero area (nothing to cull).
        A ray from outside a polygon that meets an edge from its inside has entered the polygon
        through a nearer edge first: the laser need not test it (see ``chains._window``).
        """
        side = np.zeros(len(self.obstacles))
        for k, ob in enumerate(self.obstacles):
            p = ob.points
            if not ob.closed or len(p) < 3 or self_intersection(p) is not None:
                continue
            area = float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))
            side[k] = 1.0 if area > 0.0 else (-1.0 if area < 0.0 else 0.0)
        out = side[self.segment_owner] if len(self.segment_owner) else np.zeros(0)
        out.flags.writeable = False
        return out

    @property
    def width(self) -> float:
        return self.size[0]

    @property
    def height(self) -> float:
        return self.size[1]

    def in_arena(self, p: Any, margin: float = 0.0) -> bool:
        x, y = float(p[0]), float(p[1])
        return margin <= x <= self.width - margin and margin <= y <= self.height - margin

    def clearances(self, points: np.ndarray) -> np.ndarray:
        """Distance from each of (N, 2+) points to the nearest segment, in blocks of bounded memory."""
        pts = np.asarray(points, dtype=np.float64).reshape(len(points), -1)[:, :2]
        if not len(self.segments):
            return np.full(len(pts), math.inf)
        a, e = self.segments[:, :2], self.segments[:, 2:] - self.segments[:, :2]
        l2 = np.einsum("ij,ij->i", e, e)
        l2 = np.where(l2 > 0, l2, 1.0)
        out = np.empty(len(pts))
        step = max(1, 2_000_000 // len(self.segments))
        for i in range(0, len(pts), step):
            d = pts[i : i + step, None, :] - a[None]  # (n, M, 2)
            t = np.clip(np.einsum("nmj,mj->nm", d, e) / l2, 0.0, 1.0)
            r = d - t[..., None] * e[None]
            out[i : i + step] = np.sqrt(np.einsum("nmj,nmj->nm", r, r).min(axis=1))
        return out

    def clearance(self, p: Any) -> float:
        """Distance from a point to the nearest segment (walls included)."""
        return (
            float(
                np.sqrt(points_segments_d2(np.asarray(p[:2], float), self.segments[:, :2], self.segments[:, 2:]).min())
            )
            if len(self.segments)
            else math.inf
        )

    def inside_obstacle(self, p: Any) -> str | None:
        """The name of the closed obstacle containing the point, if any."""
        for ob in self.obstacles:
            if ob.closed and point_in_polygon(p, ob.points):
                return ob.name
        return None

    def summary(self) -> str:
        n_obs = sum(1 for o in self.obstacles if o.kind != "wall")
        goal = "none" if self.goal is None else f"({self.goal[0]:g}, {self.goal[1]:g}) ± {self.goal_tolerance:g}"
        topo = f"{self.topo.number_of_nodes()} nodes" if self.topo is not None else "none (built from obstacles)"
        return (
            f"world {self.name}: arena {self.width:g} x {self.height:g} m, {n_obs} obstacles, "
            f"{len(self.segments)} segments, {len(self.starts)} starts, goal {goal}, map {topo}"
        )


# -------------------------------------------------------------------------------------
# geometry helpers (numpy; the hot paths are in laser.py and sim.py)


def point_in_polygon(p: Any, poly: np.ndarray) -> bool:
    x, y = float(p[0]), float(p[1])
    inside = False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if x < xc:
                inside = not inside
    return inside


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
    return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


def segments_intersect(p1: np.ndarray, p2: np.ndarray, q1: np.ndarray, q2: np.ndarray) -> bool:
    """True when the closed segments share a point (touching counts)."""
    d1, d2 = _orient(q1, q2, p1), _orient(q1, q2, p2)
    d3, d4 = _orient(p1, p2, q1), _orient(p1, p2, q2)
    if ((d1 > 0) != (d2 > 0)) and d1 != 0 and d2 != 0 and ((d3 > 0) != (d4 > 0)) and d3 != 0 and d4 != 0:
        return True

    def on(a, b, c, d):  # c collinear with a-b and inside its box
        return d == 0 and min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])

    return on(q1, q2, p1, d1) or on(q1, q2, p2, d2) or on(p1, p2, q1, d3) or on(p1, p2, q2, d4)


def self_intersection(poly: np.ndarray) -> tuple[int, int] | None:
    """The first pair of non-adjacent edges of a closed polygon that meet, if any.

    The pairs are those of :func:`segments_intersect`, in the same order (edge ``i``
    ascending, then ``j``), with each edge tested against all later ones at once in numpy:
    a polygon of :data:`MAX_POLYGON_VERTICES` takes about a second, not minutes."""
    pts = np.asarray(poly, dtype=np.float64)
    n = len(pts)
    a, b = pts, np.roll(pts, -1, axis=0)  # edge k runs a[k] -> b[k]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    for i in range(n - 2):
        # later edges that do not share a vertex with edge i (edge n-1 shares one with edge 0)
        j = np.arange(i + 2, n - 1 if i == 0 else n)
        if not len(j):
            continue
        # boxes first: two segments that meet have overlapping boxes
        j = j[np.all((lo[j] <= hi[i]) & (lo[i] <= hi[j]), axis=1)]
        if not len(j):
            continue
        p1, p2, q1, q2 = a[i], b[i], a[j], b[j]
        d1, d2 = _orient_many(q1, q2, p1), _orient_many(q1, q2, p2)
        d3, d4 = _orient_many(p1[None], p2[None], q1), _orient_many(p1[None], p2[None], q2)
        proper = ((d1 > 0) != (d2 > 0)) & (d1 != 0) & (d2 != 0) & ((d3 > 0) != (d4 > 0)) & (d3 != 0) & (d4 != 0)
        touch = (
            _on_many(q1, q2, np.broadcast_to(p1, q1.shape), d1)
            | _on_many(q1, q2, np.broadcast_to(p2, q1.shape), d2)
            | _on_many(np.broadcast_to(p1, q1.shape), np.broadcast_to(p2, q1.shape), q1, d3)
            | _on_many(np.broadcast_to(p1, q1.shape), np.broadcast_to(p2, q1.shape), q2, d4)
        )
        hit = np.flatnonzero(proper | touch)
        if len(hit):
            return i, int(j[hit[0]])
    return None


def _orient_many(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """:func:`_orient` over rows (the same float operations, so the same values)."""
    a, b, c = np.broadcast_arrays(a, b, c)
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


def _on_many(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Rows where c is collinear with a-b (``d == 0``) and inside its box."""
    return (
        (d == 0)
        & (np.minimum(a[:, 0], b[:, 0]) <= c[:, 0])
        & (c[:, 0] <= np.maximum(a[:, 0], b[:, 0]))
        & (np.minimum(a[:, 1], b[:, 1]) <= c[:, 1])
        & (c[:, 1] <= np.maximum(a[:, 1], b[:, 1]))
    )


def arena_walls(width: float, height: float) -> list[Obstacle]:
    corners = [(0.0, 0.0), (width, 0.0), (width, height), (0.0, height)]
    names = ("wall_south", "wall_east", "wall_north", "wall_west")
    return [
        Obstacle(names[i], "wall", np.array([corners[i], corners[(i + 1) % 4]], float), closed=False) for i in range(4)
    ]


def check_obstacles(world: World, where_of: dict[str, Where], fallback: Where, errors: list[SpecError]) -> None:
    """Append to ``errors`` each obstacle that is not finite, too short, self-intersecting or repeats a vertex
    (at its place in ``where_of``, else at ``fallback``)."""
    for ob in world.obstacles:
        at = where_of.get(ob.name, fallback)
        if not np.all(np.isfinite(ob.points)):
            errors.append(at.error("obstacle has a NaN or infinite coordinate", ob.name))
            continue
        if ob.closed and len(ob.points) < 3:
            errors.append(at.error(f"a polygon needs at least 3 vertices, got {len(ob.points)}", ob.name))
            continue
        if len(ob.points) > MAX_POLYGON_VERTICES:
            errors.append(at.error(f"{len(ob.points)} vertices: at most {MAX_POLYGON_VERTICES} a polygon", ob.name))
            continue
        if not ob.closed and np.allclose(ob.points[0], ob.points[-1]):
            errors.append(at.error("segment has zero length", ob.name))
            continue
        if ob.closed:
            bad = self_intersection(ob.points)
            if bad:
                errors.append(at.error(f"self-intersecting polygon: edge {bad[0]} meets edge {bad[1]}", ob.name))
                continue
            e = ob.edges()
            if np.any(np.hypot(e[:, 2] - e[:, 0], e[:, 3] - e[:, 1]) == 0):
                errors.append(at.error("polygon repeats a vertex (zero-length edge)", ob.name))
