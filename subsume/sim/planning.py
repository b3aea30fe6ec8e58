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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import networkx as nx
import numpy as np

from subsume.sim.world import World, closest_points, point_segments_d2

EPS1 = 1.0          # attraction gain
ETA = 0.0025        # repulsion gain: balances the attraction 1.4 m out at 0.12 m from a face
INFLUENCE = 0.25    # m, repulsion range
STEP = 0.02         # m, delta of eq. (3)
CLEARANCE = 0.25    # m, how far map nodes stand off the obstacles (>= INFLUENCE: no repulsion at a node)
ROBOT_RADIUS = 0.05


@dataclass
class FieldPath:
    path: np.ndarray      # (n, 2) positions, start first
    reached: bool
    stuck: bool           # stopped in a local minimum (oscillating or zero force)


def _owner_slices(world: World) -> list[slice]:
    own = world.segment_owner
    if len(own) == 0:
        return []
    cuts = np.flatnonzero(np.diff(own)) + 1
    bounds = np.concatenate([[0], cuts, [len(own)]])
    return [slice(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:])]


def force(world: World, q: np.ndarray, target: np.ndarray, *, eps1: float = EPS1, eta: float = ETA,
          influence: float | None = INFLUENCE, _slices: list[slice] | None = None) -> np.ndarray:
    """F(q) = F_attr + F_rep (paper eq. 1) toward ``target``."""
    q = np.asarray(q, float)
    f = -eps1 * (q - np.asarray(target, float))
    if len(world.segments) == 0:
        return f
    cps = closest_points(q, world.segments)
    d2 = np.einsum("ij,ij->i", q - cps, q - cps)
    for sl in _slices if _slices is not None else _owner_slices(world):
        k = sl.start + int(np.argmin(d2[sl]))
        d = math.sqrt(d2[k])
        if d == 0 or (influence is not None and d >= influence):
            continue
        f = f + eta * (q - cps[k]) / d ** 4
    return f


def potential_field_path(world: World, start: np.ndarray, goal: np.ndarray, *, eps1: float = EPS1, eta: float = ETA,
                         influence: float | None = INFLUENCE, step: float = STEP, tol: float | None = None,
                         max_steps: int = 4000, window: int = 60) -> FieldPath:
    """Follow unit gradient steps from ``start`` until within ``tol`` of ``goal`` (default one step).

    Stops as stuck when the force vanishes or the last ``window`` positions stay within
    two steps of their mean (the oscillation of Fig. 7).
    """
    q = np.asarray(start, float)[:2].copy()
    goal = np.asarray(goal, float)[:2]
    tol = step if tol is None else tol
    sl = _owner_slices(world)
    path = [q.copy()]
    for _ in range(max_steps):
        if np.hypot(*(q - goal)) <= tol:
            return FieldPath(np.array(path), True, False)
        f = force(world, q, goal, eps1=eps1, eta=eta, influence=influence, _slices=sl)
        n = math.hypot(f[0], f[1])
        if n == 0:
            return FieldPath(np.array(path), False, True)
        q = q + step * f / n
        path.append(q.copy())
        if len(path) > window:
            recent = np.array(path[-window:])
            if np.max(np.hypot(*(recent - recent.mean(axis=0)).T)) < 2 * step:
                return FieldPath(np.array(path), False, True)
    return FieldPath(np.array(path), False, False)


# -------------------------------------------------------------------------------------
# topological maps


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
    if point_segments_d2(a, segs).min() < lim or point_segments_d2(b, segs).min() < lim:
        return False
    one = np.array([[a[0], a[1], b[0], b[1]]])
    for c in (c1, c2):
        if min(point_segments_d2(pt, one)[0] for pt in c) < lim:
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
            sign = 1.0 if area > 0 else -1.0     # counter-clockwise polygons have outward normal (dy, -dx)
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


def build_map(world: World, clearance: float = CLEARANCE, robot_radius: float = ROBOT_RADIUS) -> nx.Graph:
    """A map from the obstacles: a node off each convex corner, edges between nodes that see each other.

    A node stands ``clearance`` off both edges of its corner; where that is too close to
    something else (a wall, another obstacle) the offset halves, down to 1.2 robot radii.
    """
    g = nx.Graph()
    for corner, direction in _corner_offsets(world):
        c_try = clearance
        while c_try >= 1.2 * robot_radius:
            c = corner + c_try * direction
            if world.in_arena(c, robot_radius) and world.inside_obstacle(c) is None and \
                    world.clearance(c) >= 0.999 * c_try:
                if all(np.hypot(*(c - np.array(g.nodes[m]["pos"]))) > 1e-6 for m in g.nodes):
                    g.add_node(len(g), pos=(float(c[0]), float(c[1])))
                break
            c_try /= 2
    nodes = list(g.nodes)
    for i, u in enumerate(nodes):
        for v in nodes[i + 1:]:
            pu, pv = np.array(g.nodes[u]["pos"]), np.array(g.nodes[v]["pos"])
            if visible(world, pu, pv, robot_radius):
                g.add_edge(u, v, weight=float(np.hypot(*(pu - pv))))
    return g


def topological_map(world: World) -> nx.Graph:
    """The world's own map when it has one, else one built from its obstacles."""
    return world.topo if world.topo is not None else build_map(world)


def dijkstra_waypoints(world: World, start: np.ndarray, goal: np.ndarray, graph: nx.Graph | None = None,
                       robot_radius: float = ROBOT_RADIUS) -> np.ndarray:
    """Start, the Dijkstra node sequence, goal: (k, 2).

    Start and goal join the map through every node they can see (the nearest node when
    they see none); a straight line is used when start sees the goal.
    """
    start, goal = np.asarray(start, float)[:2], np.asarray(goal, float)[:2]
    g = (graph if graph is not None else topological_map(world)).copy()
    for name, p in (("__start__", start), ("__goal__", goal)):
        pos = {n: np.asarray(d["pos"], float) for n, d in g.nodes(data=True) if not str(n).startswith("__")}
        g.add_node(name, pos=tuple(p))
        seen = [n for n, q in pos.items() if visible(world, p, q, robot_radius)]
        if not seen and pos:
            seen = [min(pos, key=lambda n: np.hypot(*(pos[n] - p)))]
        for n in seen:
            g.add_edge(name, n, weight=float(np.hypot(*(pos[n] - p))))
    if visible(world, start, goal, robot_radius):
        g.add_edge("__start__", "__goal__", weight=float(np.hypot(*(goal - start))))
    try:
        nodes = nx.dijkstra_path(g, "__start__", "__goal__", weight="weight")
    except nx.NetworkXNoPath:
        nodes = ["__start__", "__goal__"]
    return np.array([g.nodes[n]["pos"] for n in nodes], float)


def reference_path(world: World, start: np.ndarray, goal: np.ndarray | None = None, *, graph: nx.Graph | None = None,
                   step: float = STEP, robot_radius: float = ROBOT_RADIUS, **field) -> np.ndarray:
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
        if not leg.reached or (len(pts) and min(world.clearance(p) for p in pts) < robot_radius):
            n = max(int(np.ceil(np.hypot(*(wp - q)) / step)), 1)
            pts = np.array([q + (wp - q) * k / n for k in range(1, n)]).reshape(-1, 2)
        out.extend(pts)
        out.append(wp)
    return np.array(out)
