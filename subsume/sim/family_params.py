"""The world families' parameters: defaults, ranges, checks, and the ``--param k=v`` text form.

Every parameter a family takes is listed by :func:`defaults`; :func:`validated` checks a
user's values (type, list length, :data:`RANGES`) the same way for spec files and the
command line, so no generator ever sees a value it cannot build from in bounded time.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from subsume.errors import UserError
from subsume.sim.layouts import LAYOUTS

__all__ = ["COMMON", "RANGES", "check_family", "defaults", "format_param", "parse_params", "validated"]

COMMON = {
    "size": [3.0, 2.0],
    "starts": 5,
    "heading": "random",
    "tolerance": 0.15,
    "diameter": 0.10,
    "blocked": 0.9,
    "flip": True,
}


# (lowest, highest) of every numeric parameter (each entry of a list); ints where the default is one
RANGES: dict[str, tuple[float, float]] = {
    "size": (1.0, 20.0),
    "starts": (1, 200),
    "tolerance": (0.01, 1.0),
    "diameter": (0.02, 1.0),
    "blocked": (0.0, 1.0),
    "density": (0.0, 0.6),
    "box": (0.05, 2.0),
    "count": (1, 20),
    "gap": (0.03, 5.0),
    "walls": (1, 20),
    "door": (0.03, 5.0),
    "grid": (1, 10),
    "extra": (0.0, 1.0),
    "width": (0.2, 5.0),
    "depth": (0.2, 5.0),
    "cell": (0.2, 5.0),
}


def defaults(family: str) -> dict[str, Any]:
    """Every parameter of a family with its default value."""
    check_family(family)
    return {**COMMON, **LAYOUTS[family][1]}


def check_family(family: str) -> None:
    if family not in LAYOUTS:
        raise UserError(f"unknown world family {family!r} (one of {', '.join(LAYOUTS)})")


def validated(family: str, params: dict[str, Any]) -> dict[str, Any]:
    """A family's parameters: the defaults with ``params`` over them, each checked (type, range)."""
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
        if k in RANGES:
            _check_range(family, k, v, d)
        p[k] = v
    if p.get("box") and p["box"][0] > p["box"][1]:
        raise UserError(f"{family}: box is [smallest, largest] side, got {format_param(p['box'])}")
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


def _check_range(family: str, k: str, v: Any, default: Any) -> None:
    lo, hi = RANGES[k]
    for x in v if isinstance(v, list) else [v]:
        integer = isinstance(default[0] if isinstance(default, list) else default, int)
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise UserError(f"{family}: {k} takes numbers, got {format_param(v)}")
        if integer and not float(x).is_integer():
            raise UserError(f"{family}: {k} takes whole numbers, got {format_param(v)}")
        if not lo <= x <= hi:
            raise UserError(f"{family}: {k} = {format_param(v)} is out of range ({lo:g} to {hi:g})")


def format_param(v: Any) -> str:
    """A family parameter's value as ``--param K=V`` takes it (``3,2``, ``true``, ``0.15``)."""
    if isinstance(v, (list, tuple)):
        return ",".join(format_param(x) for x in v)
    if isinstance(v, bool):
        return "true" if v else "false"
    return f"{v:g}" if isinstance(v, float) else str(v)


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
