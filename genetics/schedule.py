"""The stage schedule: which scenarios score the population at each point of a run.

A run goes through the config's curriculum stages in order; each stage has its own
scenario set (start poses × noise seeds) and generation budget. A scoring context is
named by a key ``(stage, epoch)``: the epoch changes when a stage's training set is
resampled (every K generations), so the fitness cache and the population's scores are
renewed exactly there. Every draw is seeded from the run seed, the stage and the epoch,
so a resumed run sees the very same scenarios.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from subsume.genetics.config import Stage
from subsume.genetics.fitness import ScenarioSet, make_scenarios
from subsume.genetics.parallel import EvalContext

__all__ = ["SCENARIO_STREAM", "StageSchedule", "stage_scenarios", "stage_starts", "stage_world"]

SCENARIO_STREAM = 0x5343


def stage_world(world: Any, stage: Stage) -> Any:
    """The world with the stage's goal, if it sets one."""
    if stage.goal is None:
        return world
    changes: dict[str, Any] = {"goal": tuple(stage.goal[:2])}
    if len(stage.goal) == 3:
        changes["goal_tolerance"] = stage.goal[2]
    return replace(world, **changes)


def stage_starts(world: Any, stage: Stage) -> np.ndarray:
    if stage.starts is not None:
        return np.asarray(stage.starts, dtype=np.float64)
    return np.asarray(world.starts, dtype=np.float64).reshape(-1, 3)


def stage_scenarios(prep: Any, stage_index: int, seed: int) -> tuple[Any, ScenarioSet]:
    """A single-world stage's world and scenarios (the paper's way)."""
    stage = prep.config.stages[stage_index]
    world = stage_world(prep.world, stage)
    sc = make_scenarios(
        world,
        stage_starts(world, stage),
        stage.noise_draws,
        [seed, SCENARIO_STREAM, stage_index],
        stage.max_steps,
        prep.config.noise,
    )
    return world, sc


class StageSchedule:
    """Scoring contexts of one run (``prep`` from :func:`subsume.genetics.evolve.prepare`, run ``seed``)."""

    def __init__(self, prep: Any, seed: int):
        self.prep = prep
        self.seed = int(seed)
        self.stages = prep.config.stages
        self._contexts: dict[tuple, EvalContext] = {}

    def __len__(self) -> int:
        return len(self.stages)

    def stage(self, index: int) -> Stage:
        return self.stages[index]

    def total_generation(self, stage: int, generation: int) -> int:
        return sum(s.generations for s in self.stages[:stage]) + generation

    def epoch(self, stage: int, generation: int) -> int:
        """Which resampling of the stage's training set scores generation ``generation``."""
        every = self._resample_every(stage)
        return generation // every if every else 0

    def key(self, stage: int, generation: int) -> tuple[int, int]:
        return stage, self.epoch(stage, generation)

    def context(self, stage: int, generation: int = 0) -> EvalContext:
        key = self.key(stage, generation)
        ctx = self._contexts.get(key)
        if ctx is None:
            self._contexts.clear()  # one at a time: a context holds worlds and reference paths
            ctx = self._build(*key)
            self._contexts[key] = ctx
        return ctx

    # building ---------------------------------------------------------------------------
    def _resample_every(self, stage: int) -> int:
        train = getattr(self.prep, "training", None)
        return train.resample_every(stage) if train is not None else 0

    def _build(self, stage_index: int, epoch: int) -> EvalContext:
        prep = self.prep
        stage = self.stages[stage_index]
        token = f"{prep.stack_digest}-{self.seed}-{stage_index}-{epoch}"
        train = getattr(prep, "training", None)
        if train is not None and train.applies(stage_index):
            return train.context(prep, stage, stage_index, epoch, self.seed, token)
        world, sc = stage_scenarios(prep, stage_index, self.seed)
        return EvalContext(prep.stack, prep.layer, world, prep.robot, sc, stage.weights, token)
