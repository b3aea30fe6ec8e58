"""How well a stack does its job: success rate with a 95% confidence interval, steps, hits,
backward moves — for any stack, and for several stacks on the very same noisy trials.

Trial t starts from the world's start pose ``t mod n_starts`` with noise seed t of a
sequence drawn from ``--seed``; every stack gets the same (start, seed) pairs, so
differences between stacks are the stacks', not the dice's. The interval is Wilson's
score interval, which stays inside [0, 1] and is sound at 95/100 where the normal
approximation is not.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

Z95 = 1.959963984540054  # the 0.975 quantile of the standard normal


def wilson(successes: int, trials: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion."""
    if trials <= 0:
        return 0.0, 1.0
    p = successes / trials
    denom = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denom
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denom
    # at k = 0 and k = n one end is exactly 0 or 1; say so rather than leave rounding dust
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == trials else min(1.0, centre + half)
    return lo, hi


@dataclass
class Report:
    name: str
    trials: int
    successes: int
    ci: tuple[float, float]
    mean_steps: float  # over the trials that reached the goal (nan if none did)
    mean_steps_all: float
    hits: float  # mean hits (nStuck) per trial
    backs: float  # mean backward moves per trial
    dist: float  # mean final distance to the goal (m)

    @property
    def rate(self) -> float:
        return self.successes / self.trials if self.trials else 0.0

    def as_dict(self) -> dict:
        return {
            "name": self.name,
            "trials": self.trials,
            "successes": self.successes,
            "rate": self.rate,
            "ci95": list(self.ci),
            "mean_steps_reached": self.mean_steps,
            "mean_steps": self.mean_steps_all,
            "hits_per_trial": self.hits,
            "backward_per_trial": self.backs,
            "final_dist_m": self.dist,
        }


def trial_set(starts: np.ndarray, trials: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(trials, 3) start poses cycling over ``starts`` and (trials,) noise seeds from ``seed``."""
    starts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    idx = np.arange(trials) % len(starts)
    seeds = np.random.SeedSequence([int(seed), 0x4556]).generate_state(trials, dtype=np.uint32).astype(np.int64)
    return starts[idx], seeds


def report_from(name: str, episodes: Any) -> Report:
    reached = np.asarray(episodes.reached, dtype=bool)
    steps = np.asarray(episodes.n_steps, dtype=np.float64)
    n, k = len(reached), int(reached.sum())
    return Report(
        name,
        n,
        k,
        wilson(k, n),
        float(steps[reached].mean()) if k else float("nan"),
        float(steps.mean()),
        float(np.mean(episodes.n_stuck)),
        float(np.mean(episodes.n_back)),
        float(np.mean(episodes.dist_dest)),
    )


def evaluate_stacks(
    stacks: Sequence[tuple[str, Any, Any]],
    world: Any,
    trials: int = 100,
    seed: int = 0,
    noise: bool = True,
    max_steps: int = 200,
    starts: np.ndarray | None = None,
    progress: Callable[[str, int, int], None] | None = None,
) -> list[Report]:
    """Run each ``(name, stack, robot)`` on the same ``trials`` noisy trials in ``world``.

    ``progress(name, tick, max_steps)`` is called after every tick of each stack's batch.
    """
    from subsume.sim.episodes import run_episodes

    pose, seeds = trial_set(world.starts if starts is None else starts, trials, seed)
    out = []
    for name, stack, robot in stacks:
        tick = None if progress is None else (lambda t, k, name=name: progress(name, t, k))
        eps = run_episodes(stack, world, robot, pose, seeds, max_steps=max_steps, noise=noise, progress=tick)
        out.append(report_from(name, eps))
    return out


def format_reports(reports: Sequence[Report]) -> Any:
    """A rich Table of the reports (one row per stack)."""
    from rich.table import Table

    t = Table(show_header=True, header_style="bold")
    for col, just in (
        ("stack", "left"),
        ("reached", "right"),
        ("rate [95% CI]", "right"),
        ("steps (reached)", "right"),
        ("hits/trial", "right"),
        ("backward/trial", "right"),
        ("final dist m", "right"),
    ):
        t.add_column(col, justify=just)  # type: ignore[arg-type]
    for r in reports:
        t.add_row(
            r.name,
            f"{r.successes}/{r.trials}",
            f"{r.rate:.2f} [{r.ci[0]:.2f}, {r.ci[1]:.2f}]",
            "-" if math.isnan(r.mean_steps) else f"{r.mean_steps:.1f}",
            f"{r.hits:.2f}",
            f"{r.backs:.2f}",
            f"{r.dist:.2f}",
        )
    return t


def markdown_table(reports: Sequence[Report]) -> str:
    lines = [
        "| stack | reached | rate [95% CI] | steps (reached) | hits/trial | backward/trial | final dist m |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in reports:
        steps = "-" if math.isnan(r.mean_steps) else f"{r.mean_steps:.1f}"
        lines.append(
            f"| {r.name} | {r.successes}/{r.trials} | {r.rate:.2f} [{r.ci[0]:.2f}, {r.ci[1]:.2f}] | "
            f"{steps} | {r.hits:.2f} | {r.backs:.2f} | {r.dist:.2f} |"
        )
    return "\n".join(lines)
