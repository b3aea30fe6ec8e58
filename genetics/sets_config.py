"""The ``train:`` and ``validation:`` parts of an evolve config (see :mod:`subsume.genetics.worldsets`)."""

from __future__ import annotations

import glob
import os
from pathlib import Path
from typing import Any

from subsume.genetics.model import WorldSetSpec
from subsume.spec import check_keys, number
from subsume.yamlio import SpecError, Where, YMap

__all__ = ["SET_KEYS", "parse_world_set", "world_files"]

SET_KEYS = {"worlds", "generate", "sample", "resample", "starts", "noise_draws", "max_steps"}


def world_files(text: str | list[str], base: Path) -> list[str]:
    """World files named by a folder, a glob or a list, relative to ``base``; sorted, resolved."""
    items = text if isinstance(text, list) else [text]
    out: list[str] = []
    for item in items:
        p = Path(os.path.expanduser(str(item)))
        p = p if p.is_absolute() else base / p
        if p.is_dir():
            found = sorted(str(q) for q in p.iterdir() if q.suffix in (".yaml", ".yml", ".wrl"))
        else:
            found = sorted(glob.glob(str(p)))
        out.extend(str(Path(f).resolve()) for f in found)
    return out


def _freeze(v: Any) -> Any:
    # the inverse of subsume.genetics.model.thaw: a spec that can sit in a frozen, hashable record
    if isinstance(v, dict):
        return tuple(sorted((str(k), _freeze(x)) for k, x in v.items()))
    if isinstance(v, list):
        return ("__list__",) + tuple(_freeze(x) for x in v)
    return v


def parse_world_set(spec: Any, where: Where, base: Path, role: str, errors: list[SpecError]) -> WorldSetSpec | None:
    """``role`` (``train`` or ``validation``) of a config; problems go to ``errors``, at their line."""
    if not isinstance(spec, YMap):
        errors.append(
            where.error(f"{role} must be a mapping with worlds: (folder, glob, list) or generate: {{...}}", role)
        )
        return None
    check_keys(spec, SET_KEYS, errors, role)
    files: list[str] = []
    gen: Any = ()
    if ("worlds" in spec) == ("generate" in spec):
        errors.append(where.error(f"{role} needs exactly one of worlds: or generate:", role))
        return None
    if "worlds" in spec:
        v = spec["worlds"]
        if not (isinstance(v, str) or (isinstance(v, list) and v and all(isinstance(x, str) for x in v))):
            errors.append(spec.at("worlds").error("worlds is a folder, a glob or a list of world files", "worlds"))
            return None
        files = world_files(v, base)
        if not files:
            errors.append(spec.at("worlds").error(f"no world files found for {v!r}", "worlds"))
            return None
    else:
        g = spec["generate"]
        if not isinstance(g, dict) or "family" not in g:
            errors.append(
                spec.at("generate").error("generate is a spec {family:, count:, seed:, params: {}}", "generate")
            )
            return None
        gen = _freeze(g)
    return WorldSetSpec(
        role=role,
        files=tuple(files),
        generate=gen,
        sample=number(spec, "sample", errors, 0, integer=True, lo=0, hi=100000),
        resample=number(spec, "resample", errors, 0, integer=True, lo=0, hi=100000),
        starts=number(spec, "starts", errors, 0, integer=True, lo=0, hi=10000),
        noise_draws=number(spec, "noise_draws", errors, None, integer=True, lo=1, hi=10000, allow_none=True),
        max_steps=number(spec, "max_steps", errors, None, integer=True, lo=1, hi=1_000_000, allow_none=True),
    )
