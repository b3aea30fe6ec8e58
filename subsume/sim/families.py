"""World families: seeded generators of test and training worlds (issue 8).

``generate(family, seed, **params)`` gives one :class:`~subsume.sim.world.World`; the same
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
* ``maze``: a perfect maze of ``cell``-metre cells (outside the issue's floors).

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
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.sim.layouts import LAYOUTS, Layout
from subsume.sim.planning import visible
from subsume.sim.solvable import solvable
from subsume.sim.world import World
from subsume.sim.world_spec import build_world
from subsume.sim.world_write import save_world, world_to_dict, world_yaml

__all__ = [
    "FAMILIES",
    "TEST_FAMILIES",
    "defaults",
    "family_of",
    "from_spec",
    "generate",
    "generate_set",
    "parse_params",
    "save_world",
    "set_seed",
    "world_from_dict",
    "world_to_dict",
    "world_yaml",
    "write_set",
]

COMMON = {
    "size": [3.0, 2.0],
    "starts": 5,
    "heading": "random",
    "tolerance": 0.15,
    "diameter": 0.10,
    "blocked": 0.9,
    "flip": True,
}
ATTEMPTS = 60


FAMILIES = tuple(LAYOUTS)
TEST_FAMILIES = ("clutter", "baffles", "doors", "rooms", "u-trap")  # the floors; maze is extra


def defaults(family: str) -> dict[str, Any]:
    """Every parameter of a family with its default value."""
    _check_family(family)
    return {**COMMON, **LAYOUTS[family][1]}


def _check_family(family: str) -> None:
    if family not in LAYOUTS:
        raise UserError(f"unknown world family {family!r} (one of {', '.join(FAMILIES)})")


def _params(family: str, params: dict[str, Any]) -> dict[str, Any]:
    p = defaults(family)
    for k, v in params.items():
        if k not in p:
            raise UserError(f"family {family} has no parameter {k!r} (it has {', '.join(sorted(p))})")
        d = p[k]
        if isinstance(d, list):
            if not isinstance(v, (list, tuple)) or len(v) != len(d):
                raise UserError(f"{family}: {k} is a list of {len(d)} numbers, got {v!r}")
            v = [type(x)(y) for x, y in zip(d, v)]
        elif isinstance(d, bool):
            if not isinstance(v, bool):
                raise UserError(f"{family}: {k} is true or false, got {v!r}")
        elif isinstance(d, (int, float)):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise UserError(f"{family}: {k} is a non-negative number, got {v!r}")
            v = type(d)(v) if isinstance(d, float) or float(v).is_integer() else v
        elif k == "heading" and v not in ("random", "goal"):
            raise UserError(f"{family}: heading is random or goal, got {v!r}")
        p[k] = v
    w, h = p["size"]
    if w < 1.2 or h < 1.0:
        raise UserError(f"{family}: size {w:g} x {h:g} m is too small (at least 1.2 x 1.0)")
    if p["starts"] < 1:
        raise UserError(f"{family}: starts must be at least 1")
    if not 0 <= p["blocked"] <= 1:
        raise UserError(f"{family}: blocked is a share between 0 and 1")
    if p["tolerance"] <= 0 or p["diameter"] <= 0:
        raise UserError(f"{family}: tolerance and diameter must be positive")
    return p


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


def _map_heading(k: int, th: float) -> float:
    c, s = math.cos(th), math.sin(th)
    vec = [(c, s), (-c, s), (c, -s), (-c, -s), (s, c), (-s, c), (s, -c), (-s, -c)][k]
    return math.atan2(vec[1], vec[0])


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
    doc = {"world": f"{family}-{seed}", "notes": "", "arena": [_r3(W), _r3(H)], "obstacles": obstacles}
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
        sw, sh = rng.uniform(*p["box"], 2)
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
        + [f"{k_}={_fmt(v)}" for k_, v in p.items()]
    )
    world = _world(doc)
    if any(world.clearance(s) < r + 0.01 or world.inside_obstacle(s) for s in starts):
        return None
    if not solvable(world, p["diameter"]):
        return None
    return world


def _fmt(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return ",".join(_fmt(x) for x in v)
    if isinstance(v, bool):
        return "true" if v else "false"
    return f"{v:g}" if isinstance(v, float) else str(v)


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


def generate(family: str, seed: int, **params: Any) -> World:
    """One world of ``family`` for ``seed`` (deterministic), checked solvable; see the module doc."""
    _check_family(family)
    p = _params(family, params)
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


def _family_list(family: str | Sequence[str]) -> list[str]:
    if isinstance(family, str):
        fams = list(TEST_FAMILIES) if family == "all" else [f.strip() for f in family.split(",") if f.strip()]
    else:
        fams = list(family)
    for f in fams:
        _check_family(f)
    if not fams:
        raise UserError("no world family given")
    return fams


def generate_set(family: str | Sequence[str], count: int, seed: int, **params: Any) -> list[World]:
    """``count`` worlds, families taken in turn (``"all"`` = the five test families)."""
    fams = _family_list(family)
    # with several families a parameter goes to those that have it (density to clutter only)
    for k in params:
        if not any(k in defaults(f) for f in fams):
            raise UserError(f"no family of {', '.join(fams)} has a parameter {k!r}")
    own = {f: {k: v for k, v in params.items() if k in defaults(f)} for f in fams}
    return [generate(fams[i % len(fams)], set_seed(seed, i), **own[fams[i % len(fams)]]) for i in range(int(count))]


def write_set(
    family: str | Sequence[str], count: int, seed: int, out_dir: str | os.PathLike, **params: Any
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


def parse_params(items: Iterable[str]) -> dict[str, Any]:
    """``k=v`` strings (the CLI's ``--param``) to values: numbers, lists ``a,b``, true/false, words."""
    out: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"--param wants k=v, got {item!r}")
        k, v = item.split("=", 1)
        vals = [_value(x) for x in v.split(",")]
        out[k.strip()] = vals if len(vals) > 1 else vals[0]
    return out


def _value(text: str) -> Any:
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return int(t)
    except ValueError:
        try:
            return float(t)
        except ValueError:
            return t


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
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise UserError(f"count must be a positive integer, got {count!r}")
    params = spec.get("params") or {}
    if not isinstance(params, dict):
        raise UserError("params is a mapping of family parameters")
    s = spec.get("seed", 1) if seed is None else seed
    return generate_set(spec["family"], count, int(s), **dict(params))
