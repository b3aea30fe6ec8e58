"""World families: seeded generators of test and training worlds.

``generate(family, seed, /, **params)`` gives one :class:`~subsume.sim.world.World`; the same
family, seed and parameters give the same world on every machine (numpy's PCG64). Each
family lays out its obstacles with the start area on the left and the goal area on the
right of a ``size`` arena; then the whole world is turned by one of the arena's
symmetries (``flip: true``, the default), so a set does not always ask for "go east".

Families and their parameters (``defaults(family)`` lists them with their values):

* ``clutter``: random boxes, ``density`` = fraction of the middle covered, sides in ``box``;
* ``baffles``: ``count`` walls across the arena, from alternate sides, each leaving a ``gap``;
* ``doors``: ``walls`` full-height walls, each with one door of width ``door``;
* ``rooms``: a ``grid`` of rooms, neighbours joined by doors of width ``door`` (a spanning
  tree of doors, plus each other wall with probability ``extra``); start and goal in
  different rooms;
* ``u-trap``: a U of inner ``width`` and ``depth`` that opens toward the start, between
  start and goal: heading straight for the goal drives into it;
* ``maze``: a perfect maze of ``cell``-metre cells.

``all`` names the six; ``hard`` is a preset of four that today's navigator finds hard, each
a family with harder parameters (:data:`HARD`): doors of 0.22 m, clutter at density 0.25,
mazes of 0.35 m cells, and 5 x 5 m rooms in a 3 x 3 grid with 0.3 m doors. Every numeric
parameter has a range (:data:`RANGES`), in spec files as on the command line.

Common parameters: ``size`` [w, h] (m), ``starts`` (how many start poses), ``heading``
(``random`` or ``goal``: the starts' headings), ``tolerance`` (goal radius), ``diameter``
(of the robot the world must admit), ``blocked`` (the share of worlds whose straight
start-goal corridor is blocked: the generator adds a box or redraws until it is),
``flip``. Every world is checked solvable for ``diameter`` by the grid search in
:mod:`subsume.sim.solvable` before it is returned; a draw that fails is redrawn.

The family and parameters are recorded in the world's ``notes`` as one line
``generated: family=NAME seed=S k=v ...`` (:func:`family_of` reads it back), so evaluation
can break results down per family from the files alone.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.sim.family_params import (
    RANGES,
    check_family,
    defaults,
    format_param,
    parse_params,
    validated,
)
from subsume.sim.layouts import LAYOUTS, Layout
from subsume.sim.planning import visible
from subsume.sim.solvable import solvable
from subsume.sim.world import World
from subsume.sim.world_spec import build_world
from subsume.sim.world_write import save_world, world_to_dict, world_yaml

__all__ = [
    "FAMILIES",
    "HARD",
    "MAX_WORLDS",
    "RANGES",
    "TEST_FAMILIES",
    "defaults",
    "family_of",
    "from_spec",
    "generate",
    "generate_set",
    "parse_params",
    "recipes",
    "save_world",
    "set_seed",
    "world_from_dict",
    "world_to_dict",
    "world_yaml",
    "write_set",
]

ATTEMPTS = 60
FAMILIES = tuple(LAYOUTS)
TEST_FAMILIES = FAMILIES  # what ``all`` names
# families at parameters that break today's navigator; ``hard`` names them, in this order
HARD: tuple[tuple[str, dict[str, Any]], ...] = (
    ("doors", {"door": 0.22}),
    ("clutter", {"density": 0.25}),
    ("maze", {"cell": 0.35}),
    ("rooms", {"size": [5.0, 5.0], "grid": [3, 3], "door": 0.30}),
)
MAX_WORLDS = 10_000  # in one set

# -------------------------------------------------------------------------------------
# the arena's symmetries: x' = ..., applied to points and boxes; 90-degree turns swap w and h


def _transform(k: int, w: float, h: float) -> tuple[Callable[[float, float], tuple[float, float]], float, float]:
    ops = [
        lambda x, y: (x, y),
        lambda x, y: (w - x, y),
        lambda x, y: (x, h - y),
        lambda x, y: (w - x, h - y),
        lambda x, y: (y, x),
        lambda x, y: (h - y, x),
        lambda x, y: (y, w - x),
        lambda x, y: (h - y, w - x),
    ]
    return ops[k], (w if k < 4 else h), (h if k < 4 else w)


def _r3(v: float) -> float:
    return round(float(v), 3)


def _build(family: str, seed: int, p: dict, rng: np.random.Generator, attempt: int) -> World | None:
    w, h = p["size"]
    L = Layout(w, h)
    LAYOUTS[family][0](L, rng, p)
    k = int(rng.integers(8)) if p["flip"] else 0
    f, W, H = _transform(k, w, h)

    def box(b):
        (ax, ay), (bx, by) = f(b[0], b[1]), f(b[2], b[3])
        return [min(ax, bx), min(ay, by), max(ax, bx), max(ay, by)]

    obstacles = [{"name": n, "rect": [_r3(v) for v in box(r)]} for n, r in L.rects]
    r = p["diameter"] / 2
    gb = box(L.goal_box)
    doc: dict[str, Any] = {"world": f"{family}-{seed}", "notes": "", "arena": [_r3(W), _r3(H)], "obstacles": obstacles}
    world = _world(doc)
    goal = _free_point(world, gb, r + 0.05, rng)
    if goal is None:
        return None
    sb = box(L.start_box)
    starts = []
    for _ in range(int(p["starts"])):
        s = _free_point(world, sb, r + 0.04, rng)
        if s is None:
            return None
        th = (
            math.atan2(goal[1] - s[1], goal[0] - s[0])
            if p["heading"] == "goal"
            else float(rng.uniform(-math.pi, math.pi))
        )
        starts.append([_r3(s[0]), _r3(s[1]), _r3(th)])
    want_blocked = rng.uniform() < p["blocked"]
    if want_blocked and visible(world, np.array(starts[0][:2]), np.array(goal), r):
        if family != "clutter":
            return None  # redraw: the family's own layout should block the line
        # clutter: stand a box across the middle of the line
        a, g = np.array(starts[0][:2]), np.array(goal)
        t = float(rng.uniform(0.35, 0.65))
        c = a + t * (g - a)
        box_lo, box_hi = p["box"]
        sw, sh = rng.uniform(box_lo, box_hi, 2)
        sw, sh = max(sw, 0.2), max(sh, 0.2)
        obstacles.append(
            {
                "name": "blocker",
                "rect": [_r3(c[0] - sw / 2), _r3(c[1] - sh / 2), _r3(c[0] + sw / 2), _r3(c[1] + sh / 2)],
            }
        )
        world = _world(doc)
    doc["starts"] = starts
    doc["goal"] = {"at": [_r3(goal[0]), _r3(goal[1])], "tolerance": _r3(p["tolerance"])}
    doc["notes"] = "generated: " + " ".join(
        [f"family={family}", f"seed={seed}", f"attempt={attempt}", f"symmetry={k}"]
        + [f"{k_}={format_param(v)}" for k_, v in p.items()]
    )
    world = _world(doc)
    if any(world.clearance(s) < r + 0.01 or world.inside_obstacle(s) for s in starts):
        return None
    if not solvable(world, p["diameter"]):
        return None
    return world


def _free_point(world: World, b: Sequence[float], clear: float, rng: np.random.Generator) -> tuple[float, float] | None:
    for _ in range(200):
        q = (float(rng.uniform(b[0], b[2])), float(rng.uniform(b[1], b[3])))
        if world.in_arena(q, clear) and world.clearance(q) >= clear and world.inside_obstacle(q) is None:
            return q
    return None


def world_from_dict(doc: dict, file: str | None = None) -> World:
    """A World from plain data in the YAML world format, validated as a file would be."""
    return build_world(doc, file)


_world = world_from_dict


def generate(family: str, seed: int, /, **params: Any) -> World:
    """One world of ``family`` for ``seed`` (deterministic), checked solvable; see the module doc."""
    check_family(family)
    p = validated(family, params)
    for attempt in range(ATTEMPTS):
        rng = np.random.default_rng([int(seed), attempt, FAMILIES.index(family)])
        world = _build(family, int(seed), p, rng, attempt)
        if world is not None:
            return world
    raise UserError(
        f"family {family} with {params or 'default parameters'}: no solvable world in {ATTEMPTS} "
        f"draws for seed {seed} (gaps too narrow for a {p['diameter']:g} m robot?)"
    )


def set_seed(seed: int, index: int) -> int:
    """The seed of world ``index`` of a set drawn with ``seed``: sets of different seeds share no world."""
    return int(seed) * 100003 + int(index)


def recipes(family: str | Sequence[str]) -> list[tuple[str, dict[str, Any]]]:
    """The (family, preset parameters) a set takes in turn: names, comma lists, ``all`` and ``hard``."""
    names = [f.strip() for f in family.split(",")] if isinstance(family, str) else [str(f) for f in family]
    out: list[tuple[str, dict[str, Any]]] = []
    for name in (n for n in names if n):
        if name == "all":
            out += [(f, {}) for f in TEST_FAMILIES]
        elif name == "hard":
            out += [(f, dict(p)) for f, p in HARD]
        else:
            check_family(name)
            out.append((name, {}))
    if not out:
        raise UserError("no world family given")
    return out


def generate_set(family: str | Sequence[str], count: int, seed: int, /, **params: Any) -> list[World]:
    """``count`` worlds, the :func:`recipes` of ``family`` taken in turn (``"all"``: the six families)."""
    if not 1 <= int(count) <= MAX_WORLDS:
        raise UserError(f"a set holds 1 to {MAX_WORLDS} worlds, not {count}")
    plan = recipes(family)
    fams = sorted({f for f, _ in plan})
    # with several families a parameter goes to those that have it (density to clutter only)
    for k in params:
        if not any(k in defaults(f) for f in fams):
            raise UserError(f"no family of {', '.join(fams)} has a parameter {k!r}")
    worlds = []
    for i in range(int(count)):
        f, preset = plan[i % len(plan)]
        own = {**preset, **{k: v for k, v in params.items() if k in defaults(f)}}
        worlds.append(generate(f, set_seed(seed, i), **own))
    return worlds


def write_set(
    family: str | Sequence[str], count: int, seed: int, out_dir: str | os.PathLike, /, **params: Any
) -> list[Path]:
    """Write ``generate_set(...)`` to ``out_dir`` as ``NNN-family.yaml``; returns the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for i, world in enumerate(generate_set(family, count, seed, **params)):
        paths.append(save_world(world, out / f"{i:03d}-{family_of(world)}.yaml"))
    return paths


def family_of(world: World) -> str | None:
    """The family recorded in a generated world's notes, None for any other world."""
    for line in (world.notes or "").splitlines():
        if line.startswith("generated:"):
            for tok in line.split()[1:]:
                if tok.startswith("family="):
                    return tok.split("=", 1)[1]
    return None


SPEC_KEYS = {"family", "count", "seed", "params"}


def from_spec(spec: Any, seed: int | None = None) -> list[World]:
    """Worlds from a generator spec ``{family: NAME | [NAMES] | all, count: N, seed: S, params: {k: v}}``.

    ``seed`` overrides the spec's (a trainer resampling every K generations passes its own).
    """
    if not isinstance(spec, dict):
        raise UserError("a world generator spec is {family:, count:, seed:, params: {}}")
    bad = set(spec) - SPEC_KEYS
    if bad:
        raise UserError(
            f"unknown key(s) in world generator spec: {', '.join(sorted(map(str, bad)))} "
            f"(expected {', '.join(sorted(SPEC_KEYS))})"
        )
    if "family" not in spec:
        raise UserError("a world generator spec needs family: (a name, a list, or all)")
    count = spec.get("count", 10)
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_WORLDS:
        raise UserError(f"count must be a whole number from 1 to {MAX_WORLDS}, got {count!r}")
    params = spec.get("params") or {}
    if not isinstance(params, dict):
        raise UserError("params is a mapping of family parameters")
    s = spec.get("seed", 1) if seed is None else seed
    if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**31:
        raise UserError(f"seed must be a whole number from 0 to 2^31 - 1, got {s!r}")
    return generate_set(spec["family"], count, int(s), **dict(params))
