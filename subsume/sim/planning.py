"""Planning (paper §II-A): potential fields, topological maps and Dijkstra waypoints.

Potential fields, the paper's eqs. (1)-(3):

* attraction ``U_attr = 1/2 eps1 |q - q_dest|^2``, force ``-eps1 (q - q_dest)``;
* repulsion ``U_rep = 1/2 eta / |q - q_obs|^2`` per obstacle, ``q_obs`` the obstacle's
  closest point to ``q`` (each polygon, free segment and arena wall is one obstacle),
  force ``eta (q - q_obs) / |q - q_obs|^4``. Repulsion acts within ``influence`` of an
  obstacle (Khatib's distance of influence; the paper's eq. 2 has none, so without it
  the arena walls would push everywhere);
* unit-gradient steps ``q_{i+1} = q_i + delta F / |F|`` (eq. 3).

In front of a wide obstacle the two forces cancel and the path oscillates in a local
minimum (paper Fig. 7). A topological map (from the world file, or built here: nodes at
the obstacles' corners pushed ``clearance`` outward, edges between nodes that see each
other with a robot radius to spare) gives Dijkstra waypoints, and potential fields run
from waypoint to waypoint reach the goal (Fig. 8). :func:`reference_path` is that path,
the one the fitness's ``Path`` term compares the robot with.

Scale: the built map's visibility tests and the repulsion's nearby segments come from a
segment grid (:mod:`subsume.sim.roadmap`) with the answers of testing every segment; a
world's map and grids are built once, on first use, and kept while the world lives.
"""

from __future__ import annotations

import math
from typing import Any

import networkx as nx
import numpy as np

from subsume.errors import UserError
from subsume.sim.fields import EPS1, ETA, INFLUENCE, STEP, FieldPath, force, potential_field_path
from subsume.sim.geometry import SegmentGrid, points_segments_d2
from subsume.sim.roadmap import clear_from, clear_pairs
from subsume.sim.world import World
from subsume.sim.world_cache import LOCK, cached, disc_grid, lookup

__all__ = [
    "CLEARANCE",
    "EPS1",
    "ETA",
    "INFLUENCE",
    "ROBOT_RADIUS",
    "STEP",
    "FieldPath",
    "build_map",
    "built_map",
    "check_place",
    "dijkstra_waypoints",
    "force",
    "potential_field_path",
    "reference_path",
    "topological_map",
    "visible",
]

CLEARANCE = 0.25  # m, how far map nodes stand off the obstacles (>= INFLUENCE: no repulsion at a node)
ROBOT_RADIUS = 0.05


def visible(world: World, a: np.ndarray, b: np.ndarray, clearance: float = ROBOT_RADIUS) -> bool:
    """True when a disc of radius ``clearance`` can slide from a to b without touching a segment."""
    segs = world.segments
    if len(segs) == 0:
        return True
    a, b = np.asarray(a, float), np.asarray(b, float)
    # distance between segment a-b and every world segment: 0 if they cross, else end-point distances
    p = np.broadcast_to(a, (len(segs), 2))
    e = b - a
    c1, c2 = segs[:, :2], segs[:, 2:]

    def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    d1, d2 = cross(c2 - c1, p - c1), cross(c2 - c1, b - c1)
    d3, d4 = cross(e, c1 - p), cross(e, c2 - p)
    if np.any((d1 * d2 < 0) & (d3 * d4 < 0)):
        return False
    lim = clearance * clearance
    if points_segments_d2(a, c1, c2).min() < lim or points_segments_d2(b, c1, c2).min() < lim:
        return False
    # every segment end's distance to a-b
    for c in (c1, c2):
        if points_segments_d2(c, a, b).min() < lim:
            return False
    return True


def _corner_offsets(world: World) -> list[tuple[np.ndarray, np.ndarray]]:
    """(corner, unit offset direction scaled so that distance to both edges is 1) per convex corner."""
    out = []
    for ob in world.obstacles:
        p = ob.points
        if ob.closed:
            n = len(p)
            area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
            sign = 1.0 if area > 0 else -1.0  # counter-clockwise polygons have outward normal (dy, -dx)
            for i in range(n):
                prv, cur, nxt = p[i - 1], p[i], p[(i + 1) % n]
                e1, e2 = cur - prv, nxt - cur
                if sign * (e1[0] * e2[1] - e1[1] * e2[0]) <= 0:
                    continue  # reflex or flat corner: nothing to go around there
                n1 = sign * np.array([e1[1], -e1[0]]) / np.hypot(*e1)
                n2 = sign * np.array([e2[1], -e2[0]]) / np.hypot(*e2)
                out.append((cur, (n1 + n2) / (1 + n1 @ n2)))
        elif ob.kind == "segment":
            a, b = p[0], p[-1]
            t = (b - a) / np.hypot(*(b - a))
            nrm = np.array([-t[1], t[0]])
            for end, tout in ((a, -t), (b, t)):
                for s in (1, -1):
                    out.append((end, tout + s * nrm))
    return out


# one map and segment grids per world, built on first use and dropped with the world; a world
# is frozen and its segments read-only, so the segments array itself tells a world apart


def _closed_edges(world: World) -> tuple[np.ndarray, np.ndarray]:
    """(E, 4) edges of the closed obstacles as :func:`point_in_polygon` walks them, and their owners."""
    rows, own = [], []
    for k, ob in enumerate(world.obstacles):
        if ob.closed and len(ob.points):
            p = np.asarray(ob.points, float)
            rows.append(np.hstack([p, np.roll(p, -1, axis=0)]))
            own.extend([k] * len(p))
    if not rows:
        return np.zeros((0, 4)), np.zeros(0, np.int64)
    return np.vstack(rows), np.asarray(own, np.int64)


def _inside_any(edges: tuple[np.ndarray, np.ndarray], p: np.ndarray) -> bool:
    """``world.inside_obstacle(p) is not None``, with numpy over every edge (crossing parity per polygon)."""
    e, own = edges
    if len(e) == 0:
        return False
    x, y = float(p[0]), float(p[1])
    k = np.flatnonzero((e[:, 1] > y) != (e[:, 3] > y))  # edges spanning the point's height
    if len(k) == 0:
        return False
    x1, y1, x2, y2 = e[k, 0], e[k, 1], e[k, 2], e[k, 3]
    hits = own[k[x < x1 + (y - y1) * (x2 - x1) / (y2 - y1)]]
    return bool(len(hits)) and bool(np.any(np.bincount(hits) % 2))


def _clearance(world: World, grid: SegmentGrid, p: np.ndarray) -> float:
    """``world.clearance(p)`` where it is below the grid's radius, else at least that radius."""
    idx = grid.near(p)
    if len(idx) == 0:
        return math.inf
    segs = world.segments[idx]
    return float(np.sqrt(points_segments_d2(np.asarray(p, float), segs[:, :2], segs[:, 2:]).min()))


def build_map(world: World, clearance: float = CLEARANCE, robot_radius: float = ROBOT_RADIUS) -> nx.Graph:
    """A map from the obstacles: a node off each convex corner, edges between nodes that see each other.

    A node stands ``clearance`` off both edges of its corner; where that is too close to
    something else (a wall, another obstacle) the offset halves, down to 1.2 robot radii.
    Edges join every pair a disc of ``robot_radius`` slides between (the visibility graph of
    the nodes, so Dijkstra's paths are the shortest the nodes allow), tested through a
    segment grid: thousands of segments take about a second.
    """
    g = nx.Graph()
    edges = _closed_edges(world)
    wide = disc_grid(world, clearance)
    pts: list[tuple[float, float]] = []
    taken: dict[tuple[int, int], list[int]] = {}  # 1e-6 m buckets: a node is not added twice
    for corner, direction in _corner_offsets(world):
        c_try = clearance
        while c_try >= 1.2 * robot_radius:
            c = corner + c_try * direction
            if (
                world.in_arena(c, robot_radius)
                and not _inside_any(edges, c)
                and _clearance(world, wide, c) >= 0.999 * c_try
            ):
                bx, by = int(math.floor(c[0] * 1e6)), int(math.floor(c[1] * 1e6))
                near = [m for i in (-1, 0, 1) for j in (-1, 0, 1) for m in taken.get((bx + i, by + j), ())]
                if all(np.hypot(*(c - np.array(pts[m]))) > 1e-6 for m in near):
                    taken.setdefault((bx, by), []).append(len(pts))
                    g.add_node(len(pts), pos=(float(c[0]), float(c[1])))
                    pts.append((float(c[0]), float(c[1])))
                break
            c_try /= 2
    if len(pts) > 1:
        p = np.array(pts)
        pairs = clear_pairs(world.segments, robot_radius, p)
        u, v = pairs[:, 0], pairs[:, 1]
        w = np.hypot(p[u, 0] - p[v, 0], p[u, 1] - p[v, 1])
        g.add_weighted_edges_from(zip(u.tolist(), v.tolist(), w.tolist()))
    return g


def topological_map(world: World, robot_radius: float = ROBOT_RADIUS) -> nx.Graph:
    """The world's own map when it has one, else one built from its obstacles for a robot of
    ``robot_radius`` (once per world and radius).

    The built map is shared between calls: treat it as read-only.
    """
    if world.topo is not None:
        return world.topo
    return cached(world, ("map", float(robot_radius)), lambda: build_map(world, robot_radius=robot_radius))


def check_place(world: World, p: Any, what: str = "start", robot_radius: float = ROBOT_RADIUS) -> np.ndarray:
    """``p[:2]`` as a float array, or a :class:`UserError` saying why a robot cannot stand there:
    a NaN or infinite coordinate, outside the arena, inside an obstacle, or closer than its radius
    to one."""
    q = np.asarray(p, float).reshape(-1)
    shown = ", ".join(f"{v:g}" for v in q)
    if not np.all(np.isfinite(q)):
        raise UserError(f"{what} ({shown}) has a NaN or infinite coordinate")
    if not world.in_arena(q):
        raise UserError(f"{what} ({shown}) is outside the arena [0, {world.width:g}] x [0, {world.height:g}]")
    if (name := world.inside_obstacle(q)) is not None:
        raise UserError(f"{what} ({shown}) is inside obstacle {name}")
    if (c := world.clearance(q)) < robot_radius - 1e-9:
        raise UserError(
            f"{what} ({shown}) is {c:.3f} m from an obstacle: less than the robot's radius {robot_radius:g} m"
        )
    return q[:2].copy()


def dijkstra_waypoints(
    world: World, start: np.ndarray, goal: np.ndarray, graph: nx.Graph | None = None, robot_radius: float = ROBOT_RADIUS
) -> np.ndarray:
    """Start, the Dijkstra node sequence, goal: (k, 2).

    Start and goal join the map through every node they can see (the nearest node when
    they see none); a straight line is used when start sees the goal. With the built map
    (distances as costs) a start that sees the goal needs no map at all, and none is built.
    The built map is the one for a robot of ``robot_radius``. A start or goal inside an
    obstacle, off the arena or not finite is a :class:`UserError` (a path from there would
    cross a wall).
    """
    start = check_place(world, np.asarray(start, float)[:2], "start", 0.0)
    goal = check_place(world, np.asarray(goal, float)[:2], "goal", 0.0)
    direct = visible(world, start, goal, robot_radius)
    built = world.topo is None and (graph is None or graph is built_map(world, robot_radius))
    if built and direct:
        return np.array([start, goal])  # no path through nodes is shorter than the straight line
    base = graph if graph is not None else topological_map(world, robot_radius)
    # a given map is copied (as it always was); the built one is borrowed under the lock and
    # restored: copying a map of 10^5 edges per query would cost more than the query
    with LOCK:
        g = base if built else base.copy()
        try:
            for name, p in (("__start__", start), ("__goal__", goal)):
                names = [n for n in g.nodes if not str(n).startswith("__")]
                pos = np.array([g.nodes[n]["pos"] for n in names], float).reshape(-1, 2)
                g.add_node(name, pos=tuple(p))
                seen: list[int] = (
                    np.flatnonzero(clear_from(world.segments, robot_radius, p, pos)).tolist() if len(pos) else []
                )
                if not len(seen) and len(pos):
                    seen = [int(np.argmin(np.hypot(pos[:, 0] - p[0], pos[:, 1] - p[1])))]
                for i in seen:
                    g.add_edge(name, names[i], weight=float(np.hypot(*(pos[i] - p))))
            if direct:
                g.add_edge("__start__", "__goal__", weight=float(np.hypot(*(goal - start))))
            try:
                nodes = nx.dijkstra_path(g, "__start__", "__goal__", weight="weight")
            except nx.NetworkXNoPath:
                nodes = ["__start__", "__goal__"]
            return np.array([g.nodes[n]["pos"] for n in nodes], float)
        finally:
            if built:
                g.remove_nodes_from(["__start__", "__goal__"])


def reference_path(
    world: World,
    start: np.ndarray,
    goal: np.ndarray | None = None,
    *,
    graph: nx.Graph | None = None,
    step: float = STEP,
    robot_radius: float = ROBOT_RADIUS,
    **field,
) -> np.ndarray:
    """Potential fields between Dijkstra waypoints, start to goal: (m, 2), ending at the goal.

    A leg whose potential field gets stuck or comes closer than a robot radius to an
    obstacle is replaced by the straight line between its waypoints (they see each
    other); in the paper's world no leg needs that, in tight worlds (the lab's 1 m
    arenas with the default 0.25 m influence) some do.
    """
    goal = np.asarray(world.goal if goal is None else goal, float)
    wps = dijkstra_waypoints(world, start, goal, graph, robot_radius)
    out = [wps[0]]
    for q, wp in zip(wps[:-1], wps[1:]):
        leg = potential_field_path(world, q, wp, step=step, tol=1.5 * step, **field)
        pts = leg.path[1:]
        if not leg.reached or (
            len(pts) and min(_clearance(world, disc_grid(world, robot_radius), p) for p in pts) < robot_radius
        ):
            n = max(int(np.ceil(np.hypot(*(wp - q)) / step)), 1)
            pts = np.array([q + (wp - q) * k / n for k in range(1, n)]).reshape(-1, 2)
        out.extend(pts)
        out.append(wp)
    return np.array(out)


def built_map(world: World, robot_radius: float = ROBOT_RADIUS) -> nx.Graph | None:
    """The map :func:`topological_map` built for ``world``, if it has built one (nothing is built here)."""
    return lookup(world, ("map", float(robot_radius)))
