"""How well controllers do their job, on the very same noisy trials: success rate with a 95 %
confidence interval, steps, hits, backward moves and final distance, overall and per world family.

One evaluator for one world or many (one world is a list of one). Trial k of world w starts
from the world's start pose ``k mod n_starts`` with noise seed k of a sequence drawn from
(``seed``, w) — from ``seed`` alone when there is one world — so every entry (a stack, a
potential-field baseline, a random table) gets the same (world, start, seed) triples and the
differences between rows are the controllers'. The interval is Wilson's score interval, which
stays inside [0, 1] and is sound at 95/100 where the normal approximation is not. A perturbed
robot (:func:`perturb_robot`, "pseudo-reality") moves in place of the nominal one; the
controller is not told.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from subsume.errors import UserError
from subsume.sim.baselines import baseline
from subsume.sim.episodes import run_episodes
from subsume.sim.families import family_of
from subsume.sim.robot import Robot
from subsume.sim.world import World
from subsume.sim.world_spec import load_world
from subsume.stack import Stack

__all__ = [
    "COLUMNS",
    "PERTURB_KEYS",
    "TRIAL_STREAM",
    "Case",
    "Entry",
    "Row",
    "Summary",
    "Table",
    "evaluate",
    "load_cases",
    "cells",
    "markdown",
    "parse_perturb",
    "perturb_robot",
    "trial_seeds",
    "wilson",
]

Z95 = 1.959963984540054  # the 0.975 quantile of the standard normal
TRIAL_STREAM = 0x4556
PERTURB_KEYS = ("noise", "advance", "turn", "max_range", "threshold")
_VALUE = re.compile(r"^\s*(?:(?P<x>[0-9.]+)x|(?P<pct>[+-][0-9.]+)%|(?P<abs>[0-9.]+))\s*$")


def wilson(successes: int, trials: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion."""
    if trials <= 0:
        return 0.0, 1.0
    p = successes / trials
    denom = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denom
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denom
    # at 0 or n successes the exact bound is 0 or 1: say so rather than leave rounding dust
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == trials else min(1.0, centre + half)
    return lo, hi


def trial_seeds(seed: int, trials: int, world_index: int | None = None) -> np.ndarray:
    """The noise seeds of ``trials`` trials: from (``seed``, world) — or ``seed`` alone for one world."""
    key = [int(seed), TRIAL_STREAM] + ([] if world_index is None else [int(world_index)])
    return np.random.SeedSequence(key).generate_state(trials, dtype=np.uint32).astype(np.int64)


# --------------------------------------------------------------------------------------------
# the robot that moves: nominal or perturbed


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


def perturb_robot(robot: Robot, perturb: dict[str, tuple[str, float]]) -> Robot:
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


# --------------------------------------------------------------------------------------------
# what is evaluated, where


@dataclass(frozen=True)
class Case:
    """A world to evaluate in, with its start poses (S, 3) and its family (``other`` if not generated)."""

    world: World
    path: str
    family: str
    starts: np.ndarray

    @classmethod
    def of(cls, world: World, path: str | None = None) -> Case:
        """A world with its own start poses."""
        return cls(
            world=world,
            path=path or world.source or world.name,
            family=family_of(world) or "other",
            starts=np.asarray(world.starts, dtype=np.float64).reshape(-1, 3),
        )


@dataclass(frozen=True)
class Entry:
    """One row of the evaluation: a stack, or a baseline controller by name, on a robot."""

    name: str
    robot: Robot
    stack: Stack | None = None
    baseline: str | None = None  # a subsume.sim.baselines name, when there is no stack


def load_cases(
    paths: Sequence[str], goal: Sequence[float] | None = None, starts: np.ndarray | None = None, diameter: float = 0.0
) -> list[Case]:
    """The worlds to evaluate on, each with its goal and starts checked (UserError, never a traceback)."""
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
        cases.append(Case(world=w, path=str(p), family=family_of(w) or "other", starts=s))
    if not cases:
        raise UserError("no worlds to evaluate on")
    return cases


# --------------------------------------------------------------------------------------------
# results


@dataclass(frozen=True)
class Summary:
    """An entry's results over some worlds' trials."""

    trials: int
    successes: int
    rate: float
    ci95: tuple[float, float]
    hits_per_trial: float  # mean hits (nStuck) per trial
    backward_per_trial: float  # mean backward moves per trial
    mean_steps: float
    mean_steps_reached: float  # over the trials that reached the goal (nan if none did)
    final_dist_m: float  # mean final distance to the goal

    def as_dict(self) -> dict[str, Any]:
        return {
            "trials": self.trials,
            "successes": self.successes,
            "rate": self.rate,
            "ci95": list(self.ci95),
            "hits_per_trial": self.hits_per_trial,
            "backward_per_trial": self.backward_per_trial,
            "mean_steps": self.mean_steps,
            # JSON has no NaN: no success means no mean
            "mean_steps_reached": None if math.isnan(self.mean_steps_reached) else self.mean_steps_reached,
            "final_dist_m": self.final_dist_m,
        }


@dataclass
class Row:
    """One entry's trials, per world."""

    name: str
    reached: list[np.ndarray] = field(default_factory=list)  # per world, (trials,) bool
    hits: list[np.ndarray] = field(default_factory=list)
    steps: list[np.ndarray] = field(default_factory=list)
    dist: list[np.ndarray] = field(default_factory=list)
    backs: list[np.ndarray] = field(default_factory=list)

    def summary(self, mask: Sequence[bool] | None = None) -> Summary:
        """Over every world, or the worlds where ``mask`` is true."""
        idx = [i for i in range(len(self.reached)) if mask is None or mask[i]]

        def cat(xs: list[np.ndarray]) -> np.ndarray:
            return np.concatenate([xs[i] for i in idx]) if idx else np.zeros(0)

        r, st = cat(self.reached).astype(bool), cat(self.steps)
        n, k = len(r), int(r.sum())
        return Summary(
            trials=n,
            successes=k,
            rate=k / n if n else 0.0,
            ci95=wilson(k, n),
            hits_per_trial=float(np.mean(cat(self.hits))) if n else 0.0,
            backward_per_trial=float(np.mean(cat(self.backs))) if n else 0.0,
            mean_steps=float(st.mean()) if n else float("nan"),
            mean_steps_reached=float(st[r].mean()) if k else float("nan"),
            final_dist_m=float(np.mean(cat(self.dist))) if n else float("nan"),
        )


@dataclass(frozen=True)
class Table:
    """Every entry on the same trials of every case: the evaluation's result."""

    cases: tuple[Case, ...]
    rows: tuple[Row, ...]
    trials: int  # per world
    seed: int
    noise: bool
    max_steps: int
    perturb: str | None = None

    @property
    def families(self) -> dict[str, int]:
        """Worlds per family."""
        return {f: sum(c.family == f for c in self.cases) for f in sorted({c.family for c in self.cases})}

    def row_dict(self, row: Row) -> dict[str, Any]:
        """One row as JSON: its summary and one per family."""
        return {
            "name": row.name,
            **row.summary().as_dict(),
            "families": {f: row.summary([c.family == f for c in self.cases]).as_dict() for f in self.families},
        }

    def as_dict(self) -> dict[str, Any]:
        """The whole table as JSON (``evaluate --json``, ``--save``, a run's evaluation.json)."""
        return {
            "worlds": len(self.cases),
            "trials_per_world": self.trials,
            "seed": self.seed,
            "noise": "on" if self.noise else "off",
            "max_steps": self.max_steps,
            "perturb": self.perturb,
            "families": self.families,
            "rows": [self.row_dict(r) for r in self.rows],
        }


def evaluate(
    cases: Sequence[Case],
    entries: Sequence[Entry],
    trials: int,
    *,
    seed: int = 0,
    noise: bool = True,
    max_steps: int = 200,
    perturb: str | None = None,
    progress: Callable[[str, int, int], None] | None = None,
) -> Table:
    """Every entry on ``trials`` trials of every case, the same trials for all entries.

    ``perturb`` (:func:`parse_perturb`'s text) changes the robot that moves; ``progress(what,
    tick, max_steps)`` is called after every tick of each entry's batch.
    """
    changes = parse_perturb(perturb) if perturb else None
    rows = [Row(e.name) for e in entries]
    for w, case in enumerate(cases):
        poses = case.starts[np.arange(trials) % len(case.starts)]
        seeds = trial_seeds(seed, trials, w if len(cases) > 1 else None)
        for row, e in zip(rows, entries):
            robot = perturb_robot(e.robot, changes) if changes else e.robot
            what = e.name if len(cases) == 1 else f"world {w + 1}/{len(cases)}: {e.name}"
            tick = None if progress is None else (lambda t, k, what=what: progress(what, t, k))
            controller = e.stack if e.stack is not None else baseline(e.baseline or "")
            eps = run_episodes(
                controller, case.world, robot, poses, seeds, max_steps=max_steps, noise=noise, progress=tick
            )
            row.reached.append(np.asarray(eps.reached, bool))
            row.hits.append(np.asarray(eps.n_stuck, np.float64))
            row.steps.append(np.asarray(eps.n_steps, np.float64))
            row.dist.append(np.asarray(eps.dist_dest, np.float64))
            row.backs.append(np.asarray(eps.n_back, np.float64))
    return Table(
        cases=tuple(cases),
        rows=tuple(rows),
        trials=trials,
        seed=seed,
        noise=noise,
        max_steps=max_steps,
        perturb=perturb,
    )


def _rate(s: Summary) -> str:
    return f"{s.rate:.2f} [{s.ci95[0]:.2f}, {s.ci95[1]:.2f}]"


COLUMNS = ("controller", "reached", "rate [95% CI]", "steps (reached)", "hits/trial", "backward/trial", "final dist m")


def cells(table: Table) -> tuple[list[str], list[list[str]]]:
    """The table's header and rows as text: the columns of :data:`COLUMNS`, then the rate per family
    when there are several families."""
    fams = list(table.families) if len(table.families) > 1 else []
    out = []
    for r in table.rows:
        s = r.summary()
        out.append(
            [
                r.name,
                f"{s.successes}/{s.trials}",
                _rate(s),
                "-" if math.isnan(s.mean_steps_reached) else f"{s.mean_steps_reached:.1f}",
                f"{s.hits_per_trial:.2f}",
                f"{s.backward_per_trial:.2f}",
                f"{s.final_dist_m:.2f}",
                *(f"{r.summary([c.family == f for c in table.cases]).rate:.2f}" for f in fams),
            ]
        )
    return [*COLUMNS, *fams], out


def markdown(table: Table) -> str:
    """The table in Markdown (numbers right-aligned)."""
    head, rows = cells(table)
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)
