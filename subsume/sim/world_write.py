"""Worlds as YAML files: plain data in the world format, one obstacle per line (generated sets)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from subsume.atomic import atomic_write
from subsume.sim.world import World

__all__ = ["save_world", "world_to_dict", "world_yaml"]


def _r3(v: float) -> float:
    return round(float(v), 3)


def world_to_dict(world: World) -> dict[str, Any]:
    """A world as plain data in the YAML world format (rect where a polygon is an axis-aligned box)."""
    obs = []
    for ob in world.obstacles:
        if ob.kind == "wall" and world.walls:
            continue  # the arena walls come back from walls: true
        pts = np.asarray(ob.points, float)
        if not ob.closed:
            obs.append({"name": ob.name, "segment": [_r3(v) for v in pts.ravel()[:4]]})
            continue
        xs, ys = sorted(set(pts[:, 0])), sorted(set(pts[:, 1]))
        if len(pts) == 4 and len(xs) == 2 and len(ys) == 2:
            obs.append({"name": ob.name, "rect": [_r3(xs[0]), _r3(ys[0]), _r3(xs[1]), _r3(ys[1])]})
        else:
            obs.append({"name": ob.name, "polygon": [[_r3(x), _r3(y)] for x, y in pts]})
    doc: dict[str, Any] = {"world": world.name}
    if world.notes:
        doc["notes"] = world.notes
    doc["arena"] = [_r3(world.width), _r3(world.height)]
    if not world.walls:
        doc["walls"] = False
    doc["obstacles"] = obs
    if world.starts:
        doc["starts"] = [[_r3(v) for v in s] for s in world.starts]
    if world.goal is not None:
        doc["goal"] = {"at": [_r3(world.goal[0]), _r3(world.goal[1])], "tolerance": _r3(world.goal_tolerance)}
    return doc


class _FlowDumper(yaml.SafeDumper):
    """Block style for the document, flow style for each obstacle, pose and coordinate list."""


def _repr_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=True)


def _repr_dict(dumper: yaml.SafeDumper, data: dict) -> yaml.Node:
    flow = "name" in data or "at" in data
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)


_FlowDumper.add_representer(list, _repr_list)
_FlowDumper.add_representer(dict, _repr_dict)


def world_yaml(doc: dict[str, Any]) -> str:
    """The YAML text of a world dict, one obstacle per line."""
    body = {k: v for k, v in doc.items() if k not in ("obstacles", "starts")}
    text = yaml.dump(body, Dumper=_FlowDumper, sort_keys=False, width=120)
    for key in ("obstacles", "starts"):
        if key in doc:
            items = doc[key]
            text += f"{key}:" + (
                " []\n"
                if not items
                else "\n"
                + "".join("  - " + yaml.dump(it, Dumper=_FlowDumper, width=1000).strip() + "\n" for it in items)
            )
    if "goal" in doc:  # keep the goal last, after the lists, as hand-written worlds have it
        lines = text.split("\n")
        goal = [ln for ln in lines if ln.startswith("goal:")]
        text = "\n".join(ln for ln in lines if not ln.startswith("goal:")).rstrip("\n") + "\n" + goal[0] + "\n"
    return text


def save_world(world: World, path: str | os.PathLike) -> Path:
    return atomic_write(path, world_yaml(world_to_dict(world)))
