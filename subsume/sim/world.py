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
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np

from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, load_file, read_text

WORLD_KEYS = {"world", "notes", "arena", "walls", "obstacles", "starts", "goal", "map", "wrl", "top"}
OBSTACLE_SHAPES = ("rect", "polygon", "segment")
DEFAULT_TOLERANCE = 0.10


@dataclass
class Obstacle:
    """One obstacle: a closed polygon, an open polyline segment, or an arena wall."""

    name: str
    kind: str              # "obstacle" for user polygons, "segment", "wall" (arena or lab wall)
    points: np.ndarray     # (n, 2) vertices
    closed: bool = True

    def edges(self) -> np.ndarray:
        p = self.points
        q = np.roll(p, -1, axis=0) if self.closed else p[1:]
        p = p if self.closed else p[:-1]
        return np.hstack([p, q])


@dataclass
class World:
    name: str
    size: tuple[float, float]
    obstacles: list[Obstacle]
    starts: list[tuple[float, float, float]] = field(default_factory=list)
    goal: tuple[float, float] | None = None
    goal_tolerance: float = DEFAULT_TOLERANCE
    topo: nx.Graph | None = None
    walls: bool = True
    notes: str = ""
    source: str | None = None
    warnings: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        rows, owner = [], []
        for k, ob in enumerate(self.obstacles):
            e = ob.edges()
            rows.append(e)
            owner.extend([k] * len(e))
        segs = np.vstack(rows) if rows else np.zeros((0, 4))
        keep = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1]) > 0
        self.segments = np.ascontiguousarray(segs[keep], dtype=np.float64)
        self.segment_owner = np.asarray(owner, dtype=np.int64)[keep] if owner else np.zeros(0, np.int64)

    @property
    def width(self) -> float:
        return self.size[0]

    @property
    def height(self) -> float:
        return self.size[1]

    def in_arena(self, p: Any, margin: float = 0.0) -> bool:
        x, y = float(p[0]), float(p[1])
        return margin <= x <= self.width - margin and margin <= y <= self.height - margin

    def clearance(self, p: Any) -> float:
        """Distance from a point to the nearest segment (walls included)."""
        return float(np.sqrt(point_segments_d2(np.asarray(p[:2], float), self.segments).min())) \
            if len(self.segments) else math.inf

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
        return (f"world {self.name}: arena {self.width:g} x {self.height:g} m, {n_obs} obstacles, "
                f"{len(self.segments)} segments, {len(self.starts)} starts, goal {goal}, map {topo}")


# -------------------------------------------------------------------------------------
# geometry helpers (numpy; the hot paths are in laser.py and sim.py)


def point_segments_d2(p: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """Squared distances from point p (2,) to each segment of an (M, 4) array."""
    a, b = segs[:, :2], segs[:, 2:]
    e = b - a
    l2 = np.einsum("ij,ij->i", e, e)
    t = np.clip(np.einsum("ij,ij->i", p - a, e) / np.where(l2 > 0, l2, 1.0), 0.0, 1.0)
    d = a + t[:, None] * e - p
    return np.einsum("ij,ij->i", d, d)


def closest_points(p: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """Closest point on each segment to p: (M, 2)."""
    a, b = segs[:, :2], segs[:, 2:]
    e = b - a
    l2 = np.einsum("ij,ij->i", e, e)
    t = np.clip(np.einsum("ij,ij->i", p - a, e) / np.where(l2 > 0, l2, 1.0), 0.0, 1.0)
    return a + t[:, None] * e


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
    """The first pair of non-adjacent edges of a closed polygon that meet, if any."""
    n = len(poly)
    for i in range(n):
        a1, a2 = poly[i], poly[(i + 1) % n]
        for j in range(i + 1, n):
            if j == i or (j + 1) % n == i or j == (i + 1) % n:
                continue  # adjacent edges share a vertex by construction
            if segments_intersect(a1, a2, poly[j], poly[(j + 1) % n]):
                return i, j
    return None


def arena_walls(width: float, height: float) -> list[Obstacle]:
    corners = [(0.0, 0.0), (width, 0.0), (width, height), (0.0, height)]
    names = ("wall_south", "wall_east", "wall_north", "wall_west")
    return [Obstacle(names[i], "wall", np.array([corners[i], corners[(i + 1) % 4]], float), closed=False)
            for i in range(4)]


# -------------------------------------------------------------------------------------
# loading


def load_world(path: str | os.PathLike, top: str | os.PathLike | None = None) -> World:
    """Load a YAML world or a lab ``.wrl`` (with ``top`` or a ``.top`` beside it); validates it."""
    path = Path(path)
    if path.suffix.lower() == ".wrl":
        return _load_wrl(path, Path(top) if top else None)  # checks each polygon where it is read
    return parse_world(load_file(path), str(path))


def parse_world(doc: Any, file: str | None = None) -> World:
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("a world file must be a mapping with keys: " + ", ".join(sorted(WORLD_KEYS)))])
    errors: list[SpecError] = []
    for key in doc:
        if key not in WORLD_KEYS:
            errors.append(doc.key_at(key).error(f"unknown key (expected one of {', '.join(sorted(WORLD_KEYS))})",
                                                str(key)))
    base = Path(file).parent if file else Path.cwd()
    name = str(doc.get("world", Path(file).stem if file else "world"))
    where_of: dict[str, Where] = {}
    topo = None
    if "wrl" in doc:
        wrl = base / str(doc["wrl"])
        top_file = base / str(doc["top"]) if "top" in doc else None
        try:
            lab = _load_wrl(wrl, top_file)
        except SpecError as exc:
            if exc.message == "file not found":
                exc = doc.at("wrl").error(f"world file not found: {doc['wrl']}", "wrl")
            raise SpecErrors([exc]) from None
        size, obstacles, walls, topo = lab.size, list(lab.obstacles), False, lab.topo
        for key in ("arena", "obstacles", "walls"):
            if key in doc:
                errors.append(doc.key_at(key).error(f"'{key}' comes from the .wrl file; leave it out", key))
    else:
        size = _parse_arena(doc, errors)
        walls = doc.get("walls", True)
        if not isinstance(walls, bool):
            errors.append(doc.at("walls").error("walls must be true or false", "walls"))
            walls = True
        obstacles = _parse_obstacles(doc.get("obstacles"), doc.at("obstacles"), errors, where_of)
        if walls and size:
            obstacles = obstacles + arena_walls(*size)
    if size is None:
        raise SpecErrors(errors)
    starts = _parse_starts(doc.get("starts"), doc.at("starts"), errors)
    goal, tol = _parse_goal(doc, errors)
    if "map" in doc:
        topo = _parse_map(doc["map"], doc.at("map"), errors)
    world = World(name, size, obstacles, starts, goal, tol, topo, bool(walls), str(doc.get("notes", "") or ""), file)
    if not errors:
        _check_obstacles(world, where_of, doc.at("obstacles"), errors)
        _check_places(world, doc, errors)
    if errors:
        raise SpecErrors(errors)
    return world


def _num(v: Any) -> float | None:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return None
    return float(v)


def _numbers(v: Any, n: int | None = None) -> list[float] | None:
    if not isinstance(v, (list, tuple)) or (n is not None and len(v) != n):
        return None
    out = [_num(x) for x in v]
    return None if any(x is None for x in out) else out  # type: ignore[return-value]


def _parse_arena(doc: YMap, errors: list[SpecError]) -> tuple[float, float] | None:
    if "arena" not in doc:
        errors.append(Where(doc.where.file, 1, 1).error("missing key: arena: [width, height] in metres", "arena"))
        return None
    v = doc["arena"]
    if isinstance(v, YMap):
        v = [v.get("width"), v.get("height")]
    nums = _numbers(v, 2)
    if nums is None or not all(math.isfinite(x) and x > 0 for x in nums):
        errors.append(doc.at("arena").error("arena must be [width, height], two positive finite numbers", "arena"))
        return None
    return nums[0], nums[1]


def _parse_obstacles(spec: Any, where: Where, errors: list[SpecError], where_of: dict) -> list[Obstacle]:
    if spec is None:
        return []
    if not isinstance(spec, YList):
        errors.append(where.error("obstacles must be a list of {name:, rect:|polygon:|segment:}", "obstacles"))
        return []
    out = []
    for i, entry in enumerate(spec):
        at = spec.at(i)
        if not isinstance(entry, YMap):
            errors.append(at.error("an obstacle is {name: NAME, rect|polygon|segment: ...}", f"obstacles[{i}]"))
            continue
        name = str(entry.get("name", f"obstacle{i}"))
        shapes = [k for k in OBSTACLE_SHAPES if k in entry]
        for k in entry:
            if k not in OBSTACLE_SHAPES and k != "name":
                errors.append(entry.key_at(k).error("unknown key (expected name, rect, polygon or segment)", str(k)))
        if len(shapes) != 1:
            errors.append(at.error("give exactly one of rect, polygon, segment", name))
            continue
        shape = shapes[0]
        v = entry[shape]
        where_of[name] = entry.at(shape)
        if shape == "rect":
            nums = _numbers(v, 4)
            if nums is None:
                errors.append(entry.at(shape).error("rect is [x0, y0, x1, y1]", name))
                continue
            x0, y0, x1, y1 = nums
            pts = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)
            if any(not math.isfinite(x) for x in nums):
                errors.append(entry.at(shape).error("rect has a NaN or infinite coordinate", name))
                continue
            if x1 <= x0 or y1 <= y0:
                errors.append(entry.at(shape).error("rect needs x1 > x0 and y1 > y0", name))
                continue
            out.append(Obstacle(name, "obstacle", pts, True))
        elif shape == "polygon":
            pts = [_numbers(p, 2) for p in v] if isinstance(v, list) else None
            if pts is None or any(p is None for p in pts):
                errors.append(entry.at(shape).error("polygon is a list of [x, y] vertices", name))
                continue
            out.append(Obstacle(name, "obstacle", np.array(pts, float).reshape(-1, 2), True))
        else:
            nums = _numbers(v, 4)
            if nums is None:
                errors.append(entry.at(shape).error("segment is [x1, y1, x2, y2]", name))
                continue
            out.append(Obstacle(name, "segment", np.array(nums, float).reshape(2, 2), False))
    return out


def _parse_pose(v: Any) -> tuple[float, float, float] | None:
    if isinstance(v, YMap):
        x, y = _num(v.get("x")), _num(v.get("y"))
        if "theta_deg" in v:
            th = _num(v.get("theta_deg"))
            th = None if th is None else math.radians(th)
        else:
            th = _num(v.get("theta", 0.0))
        if x is None or y is None or th is None:
            return None
        return x, y, th
    nums = _numbers(v)
    if nums is None or len(nums) not in (2, 3):
        return None
    return nums[0], nums[1], nums[2] if len(nums) == 3 else 0.0


def _parse_starts(spec: Any, where: Where, errors: list[SpecError]) -> list[tuple[float, float, float]]:
    if spec is None:
        return []
    if not isinstance(spec, YList):
        errors.append(where.error("starts must be a list of [x, y, theta] poses", "starts"))
        return []
    out = []
    for i, v in enumerate(spec):
        pose = _parse_pose(v)
        if pose is None:
            errors.append(spec.at(i).error("a start is [x, y, theta] (theta in radians) or {x:, y:, theta_deg:}",
                                           f"starts[{i}]"))
            continue
        if not all(math.isfinite(c) for c in pose):
            errors.append(spec.at(i).error("start has a NaN or infinite coordinate", f"starts[{i}]"))
            continue
        out.append(pose)
    return out


def _parse_goal(doc: YMap, errors: list[SpecError]) -> tuple[tuple[float, float] | None, float]:
    if "goal" not in doc:
        return None, DEFAULT_TOLERANCE
    v, at = doc["goal"], doc.at("goal")
    tol: Any = DEFAULT_TOLERANCE
    if isinstance(v, YMap):
        for k in v:
            if k not in ("at", "tolerance"):
                errors.append(v.key_at(k).error("unknown key (expected at, tolerance)", str(k)))
        tol = v.get("tolerance", DEFAULT_TOLERANCE)
        v = v.get("at")
    xy = _numbers(v, 2)
    tol = _num(tol)
    if xy is None or not all(math.isfinite(c) for c in xy):
        errors.append(at.error("goal is {at: [x, y], tolerance: METRES} with finite numbers", "goal"))
        return None, DEFAULT_TOLERANCE
    if tol is None or not math.isfinite(tol) or tol <= 0:
        errors.append(at.error("goal tolerance must be a positive number of metres", "goal"))
        tol = DEFAULT_TOLERANCE
    return (xy[0], xy[1]), tol


def _parse_map(spec: Any, where: Where, errors: list[SpecError]) -> nx.Graph | None:
    if not isinstance(spec, YMap) or not isinstance(spec.get("nodes"), YMap):
        errors.append(where.error("map is {nodes: {NAME: [x, y]}, edges: [[A, B], [A, B, COST]]}", "map"))
        return None
    g = nx.Graph()
    nodes = spec["nodes"]
    for n, v in nodes.items():
        xy = _numbers(v, 2)
        if xy is None or not all(math.isfinite(c) for c in xy):
            errors.append(nodes.at(n).error("a map node is [x, y] with finite numbers", str(n)))
            continue
        g.add_node(n, pos=(xy[0], xy[1]))
    edges = spec.get("edges", [])
    if not isinstance(edges, YList):
        errors.append(spec.at("edges").error("edges is a list of [A, B] or [A, B, COST]", "edges"))
        return g
    for i, e in enumerate(edges):
        if not isinstance(e, list) or len(e) not in (2, 3) or e[0] not in g or e[1] not in g:
            errors.append(edges.at(i).error("an edge is [A, B] or [A, B, COST] between declared nodes",
                                            f"edges[{i}]"))
            continue
        pa, pb = np.array(g.nodes[e[0]]["pos"]), np.array(g.nodes[e[1]]["pos"])
        cost = _num(e[2]) if len(e) == 3 else float(np.hypot(*(pb - pa)))
        if cost is None or not math.isfinite(cost) or cost < 0:
            errors.append(edges.at(i).error("edge cost must be a non-negative number", f"edges[{i}]"))
            continue
        g.add_edge(e[0], e[1], weight=cost)
    return g


def _check_obstacles(world: World, where_of: dict[str, Where], fallback: Where, errors: list[SpecError]) -> None:
    for ob in world.obstacles:
        at = where_of.get(ob.name, fallback)
        if not np.all(np.isfinite(ob.points)):
            errors.append(at.error("obstacle has a NaN or infinite coordinate", ob.name))
            continue
        if ob.closed and len(ob.points) < 3:
            errors.append(at.error(f"a polygon needs at least 3 vertices, got {len(ob.points)}", ob.name))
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


def _check_places(world: World, doc: YMap, errors: list[SpecError]) -> None:
    starts = doc.get("starts") or []
    for i, pose in enumerate(world.starts):
        at = starts.at(i) if isinstance(starts, YList) else doc.where
        if not world.in_arena(pose):
            errors.append(at.error(f"start ({pose[0]:g}, {pose[1]:g}) is outside the arena "
                                   f"{world.width:g} x {world.height:g}", f"starts[{i}]"))
        elif (inside := world.inside_obstacle(pose)) is not None:
            errors.append(at.error(f"start ({pose[0]:g}, {pose[1]:g}) is inside obstacle {inside}", f"starts[{i}]"))
    if world.goal is not None:
        if not world.in_arena(world.goal):
            errors.append(doc.at("goal").error(f"goal ({world.goal[0]:g}, {world.goal[1]:g}) is outside the arena "
                                               f"{world.width:g} x {world.height:g}", "goal"))
        elif (inside := world.inside_obstacle(world.goal)) is not None:
            errors.append(doc.at("goal").error(f"goal is inside obstacle {inside}", "goal"))


# -------------------------------------------------------------------------------------
# the lab's .wrl and .top files

_ENTRY_RE = re.compile(r"\(([^()]*)\)")


def _sexprs(text: str, file: str) -> list[tuple[list[str], Where]]:
    clean = "\n".join(line.split(";", 1)[0] for line in text.splitlines())
    out = []
    for m in _ENTRY_RE.finditer(clean):
        line = clean.count("\n", 0, m.start()) + 1
        col = m.start() - (clean.rfind("\n", 0, m.start()) + 1) + 1
        out.append((m.group(1).split(), Where(file, line, col)))
    return out


def _read(path: Path) -> str:
    return read_text(path, errors="replace")   # bounded: regular files only, size cap


def _load_wrl(path: Path, top: Path | None) -> World:
    file = str(path)
    errors: list[SpecError] = []
    size = None
    name = path.stem
    obstacles: list[Obstacle] = []
    warnings: list[str] = []
    for tok, at in _sexprs(_read(path), file):
        if not tok:
            continue
        if tok[0] == "dimensions":
            try:
                name, size = tok[1], (float(tok[2]), float(tok[3]))
            except (IndexError, ValueError):
                errors.append(at.error("dimensions is ( dimensions NAME WIDTH HEIGHT )", "dimensions"))
                continue
            if not all(math.isfinite(v) and v > 0 for v in size):
                errors.append(at.error("dimensions must be positive finite numbers", "dimensions"))
                size = None
        elif tok[0] == "polygon":
            if len(tok) < 3:
                errors.append(at.error("polygon is ( polygon KIND NAME x1 y1 x2 y2 ... )", "polygon"))
                continue
            kind, oname = tok[1], tok[2]
            try:
                nums = [float(v) for v in tok[3:]]
            except ValueError as exc:
                errors.append(at.error(f"polygon coordinate is not a number: {exc}", oname))
                continue
            if len(nums) % 2:
                errors.append(at.error("polygon has an odd number of coordinates", oname))
                continue
            ob = Obstacle(oname, "wall" if kind == "wall" else "obstacle", np.array(nums, float).reshape(-1, 2), True)
            sub: list[SpecError] = []
            _check_obstacles(World("x", (1.0, 1.0), [ob], walls=False), {oname: at}, at, sub)
            errors.extend(sub)
            if not sub:
                obstacles.append(ob)
        else:
            warnings.append(f"{at.file}:{at.line}: ignored entry '{tok[0]}'")
    if size is None and not errors:
        errors.append(Where(file, 1, 1).error("missing ( dimensions NAME WIDTH HEIGHT )", "dimensions"))
    if errors:
        raise SpecErrors(errors)
    if top is None and path.with_suffix(".top").exists():
        top = path.with_suffix(".top")
    topo = load_top(top) if top is not None else None
    if topo is not None and topo.number_of_nodes() == 0:
        topo = None  # the lab writes empty maps for worlds without one
    return World(name, size, obstacles, [], None, DEFAULT_TOLERANCE, topo, False, "", file, warnings)


def load_top(path: str | os.PathLike) -> nx.Graph:
    """A lab topological map: ``( node I X Y )`` and ``( connection I J COST )`` entries."""
    path = Path(path)
    file = str(path)
    g = nx.Graph()
    errors: list[SpecError] = []
    conns = []
    for tok, at in _sexprs(_read(path), file):
        if not tok:
            continue
        try:
            if tok[0] == "node":
                x, y = float(tok[2]), float(tok[3])
                if not (math.isfinite(x) and math.isfinite(y)):
                    raise ValueError("not finite")
                g.add_node(int(tok[1]), pos=(x, y))
            elif tok[0] == "connection":
                conns.append(((int(tok[1]), int(tok[2]), float(tok[3])), at))
        except (IndexError, ValueError):
            errors.append(at.error(f"malformed {tok[0]} entry", tok[0]))
    for (a, b, cost), at in conns:
        if a not in g or b not in g:
            errors.append(at.error(f"connection between unknown nodes {a} and {b}", "connection"))
            continue
        g.add_edge(a, b, weight=cost)
    if errors:
        raise SpecErrors(errors)
    return g
