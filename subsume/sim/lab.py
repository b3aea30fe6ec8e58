"""The lab's own files: ``.wrl`` worlds and ``.top`` topological maps.

``.wrl``: ``( dimensions NAME W H )`` and ``( polygon KIND NAME x1 y1 x2 y2 ... )``;
``.top``: ``( node I X Y )`` and ``( connection I J COST )``. ``;`` starts a comment.
Each polygon is checked where it is read, so an error names its line.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

import networkx as nx
import numpy as np

from subsume.sim.world import DEFAULT_TOLERANCE, Obstacle, World, check_obstacles
from subsume.yamlio import SpecError, SpecErrors, Where, read_text

__all__ = ["load_top", "load_wrl"]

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
    return read_text(path, errors="replace")  # bounded: regular files only, size cap


def load_wrl(path: Path, top: Path | None = None) -> World:
    """A World from a lab ``.wrl`` file, with the ``.top`` map given or found beside it."""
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
            check_obstacles(World("x", (1.0, 1.0), (ob,), walls=False), {oname: at}, at, sub)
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
    assert size is not None  # a missing size is an error above
    return World(
        name=name,
        size=size,
        obstacles=tuple(obstacles),
        goal_tolerance=DEFAULT_TOLERANCE,
        topo=topo,
        walls=False,
        source=file,
        warnings=tuple(warnings),
    )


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
