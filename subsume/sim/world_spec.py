"""World files: a world document (YAML or plain data) checked and turned into a :class:`World`.

:func:`build_world` validates plain data shaped like a world YAML file; :func:`load_world`
reads YAML (positions kept) or a lab ``.wrl`` (:mod:`subsume.sim.lab`). Every problem is
reported with its file position.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np

from subsume.sim.lab import load_wrl
from subsume.sim.world import (
    DEFAULT_TOLERANCE,
    OBSTACLE_SHAPES,
    WORLD_KEYS,
    Obstacle,
    World,
    arena_walls,
    check_obstacles,
)
from subsume.spec import as_spec, check_keys, finite, name_problem, numbers
from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, load_file

__all__ = ["build_world", "load_world", "parse_world"]


def load_world(path: str | os.PathLike, top: str | os.PathLike | None = None) -> World:
    """Load a YAML world or a lab ``.wrl`` (with ``top`` or a ``.top`` beside it); validates it."""
    path = Path(path)
    if path.suffix.lower() == ".wrl":
        return load_wrl(path, Path(top) if top else None)  # checks each polygon where it is read
    return parse_world(load_file(path), str(path))


def build_world(data: Any, file: str | None = None, base: str | os.PathLike | None = None) -> World:
    """A validated World from plain data shaped like a world YAML file (raises SpecErrors)."""
    return parse_world(as_spec(data, file), file, base)


def parse_world(doc: Any, file: str | None = None, base: str | os.PathLike | None = None) -> World:
    """Validate a parsed world document (YMap); raises SpecErrors listing every problem."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("a world file must be a mapping with keys: " + ", ".join(sorted(WORLD_KEYS)))])
    errors: list[SpecError] = []
    check_keys(doc, WORLD_KEYS, errors)
    base = Path(base) if base is not None else (Path(file).parent if file else Path.cwd())
    name = str(doc.get("world", Path(file).stem if file else "world"))
    problem = name_problem(name, "world name")
    if problem:
        errors.append(doc.at("world").error(problem, "world") if "world" in doc else top.error(problem))
        name = "world"
    where_of: dict[str, Where] = {}
    topo = None
    if "wrl" in doc:
        wrl = base / str(doc["wrl"])
        top_file = base / str(doc["top"]) if "top" in doc else None
        try:
            lab = load_wrl(wrl, top_file)
        except SpecError as exc:
            if exc.message == "file not found":
                exc = doc.at("wrl").error(f"world file not found: {doc['wrl']}", "wrl")
            raise SpecErrors([exc]) from None
        arena: tuple[float, float] | None = lab.size
        obstacles, walls, topo = list(lab.obstacles), False, lab.topo
        for key in ("arena", "obstacles", "walls"):
            if key in doc:
                errors.append(doc.key_at(key).error(f"'{key}' comes from the .wrl file; leave it out", key))
    else:
        arena = _parse_arena(doc, errors)
        walls = doc.get("walls", True)
        if not isinstance(walls, bool):
            errors.append(doc.at("walls").error("walls must be true or false", "walls"))
            walls = True
        obstacles = _parse_obstacles(doc.get("obstacles"), doc.at("obstacles"), errors, where_of)
        if walls and arena:
            obstacles = obstacles + arena_walls(*arena)
    if arena is None:
        raise SpecErrors(errors)
    size = arena
    starts = _parse_starts(doc.get("starts"), doc.at("starts"), errors)
    goal, tol = _parse_goal(doc, errors)
    if "map" in doc:
        topo = _parse_map(doc["map"], doc.at("map"), errors)
    world = World(
        name=name,
        size=size,
        obstacles=tuple(obstacles),
        starts=tuple(starts),
        goal=goal,
        goal_tolerance=tol,
        topo=topo,
        walls=bool(walls),
        notes=str(doc.get("notes", "") or ""),
        source=file,
    )
    if not errors:
        check_obstacles(world, where_of, doc.at("obstacles"), errors)
        _check_places(world, doc, errors)
    if errors:
        raise SpecErrors(errors)
    return world


def _parse_arena(doc: YMap, errors: list[SpecError]) -> tuple[float, float] | None:
    if "arena" not in doc:
        errors.append(Where(doc.where.file, 1, 1).error("missing key: arena: [width, height] in metres", "arena"))
        return None
    v = doc["arena"]
    if isinstance(v, YMap):
        v = [v.get("width"), v.get("height")]
    nums = numbers(v, 2, finite_only=False)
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
            nums = numbers(v, 4, finite_only=False)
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
            verts = [numbers(p, 2, finite_only=False) for p in v] if isinstance(v, list) else None
            if verts is None or any(p is None for p in verts):
                errors.append(entry.at(shape).error("polygon is a list of [x, y] vertices", name))
                continue
            out.append(Obstacle(name, "obstacle", np.array(verts, float).reshape(-1, 2), True))
        else:
            nums = numbers(v, 4, finite_only=False)
            if nums is None:
                errors.append(entry.at(shape).error("segment is [x1, y1, x2, y2]", name))
                continue
            out.append(Obstacle(name, "segment", np.array(nums, float).reshape(2, 2), False))
    return out


def _parse_pose(v: Any) -> tuple[float, float, float] | None:
    if isinstance(v, YMap):
        x, y = finite(v.get("x")), finite(v.get("y"))
        if "theta_deg" in v:
            th = finite(v.get("theta_deg"))
            th = None if th is None else math.radians(th)
        else:
            th = finite(v.get("theta", 0.0))
        if x is None or y is None or th is None:
            return None
        return x, y, th
    nums = numbers(v, finite_only=False)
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
            errors.append(
                spec.at(i).error("a start is [x, y, theta] (theta in radians) or {x:, y:, theta_deg:}", f"starts[{i}]")
            )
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
    xy = numbers(v, 2, finite_only=False)
    tol = finite(tol)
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
        if not isinstance(n, (str, int)) or isinstance(n, bool):
            # ``~`` is YAML's null, ``yes`` a bool: a node's name is text or a number
            errors.append(nodes.key_at(n).error(f"a map node's name is text or a number, not {n!r}", str(n)))
            continue
        xy = numbers(v, 2, finite_only=False)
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
            errors.append(edges.at(i).error("an edge is [A, B] or [A, B, COST] between declared nodes", f"edges[{i}]"))
            continue
        pa, pb = np.array(g.nodes[e[0]]["pos"]), np.array(g.nodes[e[1]]["pos"])
        cost = finite(e[2]) if len(e) == 3 else float(np.hypot(*(pb - pa)))
        if cost is None or not math.isfinite(cost) or cost < 0:
            errors.append(edges.at(i).error("edge cost must be a non-negative number", f"edges[{i}]"))
            continue
        g.add_edge(e[0], e[1], weight=cost)
    return g


def _check_places(world: World, doc: YMap, errors: list[SpecError]) -> None:
    starts = doc.get("starts") or []
    for i, pose in enumerate(world.starts):
        at = starts.at(i) if isinstance(starts, YList) else doc.where
        if not world.in_arena(pose):
            errors.append(
                at.error(
                    f"start ({pose[0]:g}, {pose[1]:g}) is outside the arena {world.width:g} x {world.height:g}",
                    f"starts[{i}]",
                )
            )
        elif (inside := world.inside_obstacle(pose)) is not None:
            errors.append(at.error(f"start ({pose[0]:g}, {pose[1]:g}) is inside obstacle {inside}", f"starts[{i}]"))
    if world.goal is not None:
        if not world.in_arena(world.goal):
            errors.append(
                doc.at("goal").error(
                    f"goal ({world.goal[0]:g}, {world.goal[1]:g}) is outside the arena "
                    f"{world.width:g} x {world.height:g}",
                    "goal",
                )
            )
        elif (inside := world.inside_obstacle(world.goal)) is not None:
            errors.append(doc.at("goal").error(f"goal is inside obstacle {inside}", "goal"))
