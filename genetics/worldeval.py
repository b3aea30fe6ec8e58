"""Evaluation across many worlds: overall rate with a 95 % CI, a breakdown per family,
hits per trial, steps and final distance — stacks, baselines and perturbed robots on the
very same trials.

Trial k of world w starts from the world's start pose ``k mod n_starts`` with noise seed
k of a sequence drawn from (``seed``, w); every row (a stack, a potential-field baseline,
a random table) gets the same (world, start, seed) triples, so differences between rows
are the controllers'. ``--perturb`` changes the robot that moves ("pseudo-reality"): the
stack was evolved for the nominal model and now runs on another.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.genetics.evaluate import wilson

__all__ = [
    "PERTURB_KEYS",
    "Row",
    "WorldCase",
    "evaluate_rows",
    "family_name",
    "format_rows",
    "load_cases",
    "markdown_rows",
    "parse_perturb",
    "perturb_robot",
]

PERTURB_KEYS = ("noise", "advance", "turn", "max_range", "threshold")
_VALUE = re.compile(r"^\s*(?:(?P<x>[0-9.]+)x|(?P<pct>[+-][0-9.]+)%|(?P<abs>[0-9.]+))\s*$")


def parse_perturb(text: str) -> dict[str, tuple[str, float]]:
    """``noise=2x,advance=+10%,turn=-10%,max_range=2.0,threshold=+20%`` -> {key: (op, value)}.

    ``Nx`` multiplies, ``±P%`` scales by 1 ± P/100, a bare number sets (``max_range``,
    ``threshold`` in metres)."""
    out: dict[str, tuple[str, float]] = {}
    for item in [s for s in text.split(",") if s.strip()]:
        if "=" not in item:
            raise UserError(f"--perturb: {item!r} is not key=value (keys: {', '.join(PERTURB_KEYS)})")
        k, v = (s.strip() for s in item.split("=", 1))
        if k not in PERTURB_KEYS:
            raise UserError(f"--perturb: unknown key {k!r} (keys: {', '.join(PERTURB_KEYS)})")
        m = _VALUE.match(v)
        if not m:
            raise UserError(f"--perturb {k}={v}: a value is Nx (times N), +P% / -P% or a number")
        if m["x"] is not None:
            op, val = "x", float(m["x"])
        elif m["pct"] is not None:
            op, val = "x", 1.0 + float(m["pct"]) / 100.0
        else:
            if k in ("noise", "advance", "turn"):
                raise UserError(f"--perturb {k}={v}: {k} takes Nx or ±P%")
            op, val = "=", float(m["abs"])
        if not math.isfinite(val) or val < 0 or (k == "max_range" and val == 0):
            raise UserError(f"--perturb {k}={v}: out of range")
        out[k] = (op, val)
    return out


def perturb_robot(robot: Any, perturb: dict[str, tuple[str, float]]) -> Any:
    """The robot model with the perturbations applied (the controller is not told)."""

    def app(x: float, ov: tuple[str, float]) -> float:
        return x * ov[1] if ov[0] == "x" else ov[1]

    changes: dict[str, Any] = {}
    if "noise" in perturb:
        for name in ("range_noise", "advance_noise", "turn_noise"):
            spec = getattr(robot, name)
            changes[name] = replace(spec, scale=app(spec.scale, perturb["noise"]))
    if "advance" in perturb:
        changes["advance"] = tuple(app(a, perturb["advance"]) for a in robot.advance)
    if "turn" in perturb:
        changes["turn"] = tuple(app(a, perturb["turn"]) for a in robot.turn)
    if "max_range" in perturb:
        changes["max_range"] = app(robot.max_range, perturb["max_range"])
    if "threshold" in perturb:
        changes["inputs"] = tuple(
            replace(i, threshold=app(i.threshold, perturb["threshold"])) if i.kind == "region" else i
            for i in robot.inputs
        )
    return replace(robot, **changes)


def family_name(world: Any) -> str:
    from subsume.sim.families import family_of

    return family_of(world) or "other"


@dataclass
class WorldCase:
    world: Any
    path: str
    family: str
    starts: np.ndarray


def load_cases(
    paths: Sequence[str], goal: Sequence[float] | None = None, starts: np.ndarray | None = None, diameter: float = 0.0
) -> list[WorldCase]:
    """The worlds to evaluate on, each with its goal and starts checked (UserError, never a traceback)."""
    from subsume.sim.world_spec import load_world

    cases = []
    for p in paths:
        w = load_world(p)
        if goal is not None:
            w = replace(w, goal=(float(goal[0]), float(goal[1])))
        if w.goal is None:
            raise UserError(f"{p}: the world has no goal; give one with --goal X Y")
        s = np.asarray(starts if starts is not None else w.starts, dtype=np.float64).reshape(-1, 3)
        if len(s) == 0:
            raise UserError(f"{p}: the world has no start poses; give them with --starts 'x,y,theta;...'")
        for pose in s:
            inside = w.inside_obstacle(pose)
            if inside is not None:
                raise UserError(f"{p}: start ({pose[0]:g}, {pose[1]:g}) is inside obstacle {inside}")
            if not w.in_arena(pose, diameter / 2):
                raise UserError(
                    f"{p}: start ({pose[0]:g}, {pose[1]:g}) is outside the arena {w.width:g} x {w.height:g} m"
                )
        if not w.in_arena(w.goal):
            raise UserError(f"{p}: goal ({w.goal[0]:g}, {w.goal[1]:g}) is outside the arena")
        cases.append(WorldCase(w, str(p), family_name(w), s))
    if not cases:
        raise UserError("no worlds to evaluate on")
    return cases


@dataclass
class Row:
    """One controller's results over every world."""

    name: str
    reached: list[np.ndarray] = field(default_factory=list)  # per world, (trials,) bool
    hits: list[np.ndarray] = field(default_factory=list)
    steps: list[np.ndarray] = field(default_factory=list)
    dist: list[np.ndarray] = field(default_factory=list)
    backs: list[np.ndarray] = field(default_factory=list)

    def summary(self, mask: Sequence[bool] | None = None) -> dict:
        idx = [i for i in range(len(self.reached)) if mask is None or mask[i]]
        r = np.concatenate([self.reached[i] for i in idx]) if idx else np.zeros(0, bool)
        st = np.concatenate([self.steps[i] for i in idx]) if idx else np.zeros(0)
        n, k = len(r), int(r.sum())
        return {
            "trials": n,
            "successes": k,
            "rate": k / n if n else 0.0,
            "ci95": list(wilson(k, n)),
            "hits_per_trial": float(np.mean(np.concatenate([self.hits[i] for i in idx]))) if n else 0.0,
            "backward_per_trial": float(np.mean(np.concatenate([self.backs[i] for i in idx]))) if n else 0.0,
            "mean_steps": float(st.mean()) if n else float("nan"),
            "mean_steps_reached": float(st[r].mean()) if k else float("nan"),
            "final_dist_m": float(np.mean(np.concatenate([self.dist[i] for i in idx]))) if n else float("nan"),
        }

    def as_dict(self, cases: Sequence[WorldCase]) -> dict:
        fams = sorted({c.family for c in cases})
        out = {"name": self.name, **self.summary()}
        out["families"] = {f: self.summary([c.family == f for c in cases]) for f in fams}
        return out


Entry = tuple[str, Any, Any, Any]  # (name, stack or None, robot, controller name or None)


def evaluate_rows(
    entries: Sequence[Entry],
    cases: Sequence[WorldCase],
    trials: int,
    seed: int = 0,
    noise: bool = True,
    max_steps: int = 400,
    perturb: dict | None = None,
    progress: Callable[[str, int, int], None] | None = None,
) -> list[Row]:
    """Every entry on ``trials`` trials of every world, the same trials for all entries."""
    from subsume.sim.baselines import baseline
    from subsume.sim.episodes import run_episodes

    rows = [Row(e[0]) for e in entries]
    for w, case in enumerate(cases):
        idx = np.arange(trials) % len(case.starts)
        poses = case.starts[idx]
        seeds = np.random.SeedSequence([int(seed), 0x4556, w]).generate_state(trials, dtype=np.uint32)
        seeds = seeds.astype(np.int64)
        for row, (_name, stack, robot, ctrl) in zip(rows, entries):
            rb = perturb_robot(robot, perturb) if perturb else robot
            eps = run_episodes(
                stack,
                case.world,
                rb,
                poses,
                seeds,
                max_steps=max_steps,
                noise=noise,
                controller=baseline(ctrl) if ctrl else None,
            )
            row.reached.append(np.asarray(eps.reached, bool))
            row.hits.append(np.asarray(eps.n_stuck, np.float64))
            row.steps.append(np.asarray(eps.n_steps, np.float64))
            row.dist.append(np.asarray(eps.dist_dest, np.float64))
            row.backs.append(np.asarray(eps.n_back, np.float64))
        if progress:
            progress("worlds", w + 1, len(cases))
    return rows


def _fmt_rate(s: dict) -> str:
    return f"{s['rate']:.2f} [{s['ci95'][0]:.2f},{s['ci95'][1]:.2f}]"


def format_rows(rows: Sequence[Row], cases: Sequence[WorldCase]) -> Any:
    from rich.table import Table

    fams = sorted({c.family for c in cases})
    t = Table(show_header=True, header_style="bold")
    for col in ("controller", "reached", "rate [95% CI]", "hits/trial", "steps (reached)", "final dist m", *fams):
        t.add_column(col, justify="left" if col == "controller" else "right")
    for r in rows:
        d = r.as_dict(cases)
        steps = "-" if math.isnan(d["mean_steps_reached"]) else f"{d['mean_steps_reached']:.0f}"
        t.add_row(
            r.name,
            f"{d['successes']}/{d['trials']}",
            _fmt_rate(d),
            f"{d['hits_per_trial']:.2f}",
            steps,
            f"{d['final_dist_m']:.2f}",
            *(f"{d['families'][f]['rate']:.2f}" for f in fams),
        )
    return t


def markdown_rows(rows: Sequence[Row], cases: Sequence[WorldCase]) -> str:
    fams = sorted({c.family for c in cases})
    lines = [
        "| controller | reached | rate [95% CI] | hits/trial | steps (reached) | final dist m | "
        + " | ".join(fams)
        + " |",
        "|---|" + "---:|" * (5 + len(fams)),
    ]
    for r in rows:
        d = r.as_dict(cases)
        steps = "-" if math.isnan(d["mean_steps_reached"]) else f"{d['mean_steps_reached']:.0f}"
        lines.append(
            f"| {r.name} | {d['successes']}/{d['trials']} | {_fmt_rate(d)} | {d['hits_per_trial']:.2f} | "
            f"{steps} | {d['final_dist_m']:.2f} | " + " | ".join(f"{d['families'][f]['rate']:.2f}" for f in fams) + " |"
        )
    return "\n".join(lines)
