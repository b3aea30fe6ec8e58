"""The stage schedule: which scenarios score the population at each point of a run.

A run goes through the config's curriculum stages in order; each stage has its own
scenario set (start poses × noise seeds) and generation budget. A scoring context is
named by a key ``(stage, epoch)``: the epoch changes when a stage's training set is
resampled (every K generations), so the fitness cache and the population's scores are
renewed exactly there. Every draw is seeded from the run seed, the stage and the epoch,
so a resumed run sees the very same scenarios.
"""

from __future__ import annotations

from subsume.genetics.fitness import ScenarioSet, make_scenarios
from subsume.genetics.model import Stage
from subsume.genetics.prepare import Prepared, stage_starts, stage_world
from subsume.genetics.scoring import Context, EvalContext
from subsume.sim.world import World

__all__ = ["SCENARIO_STREAM", "StageSchedule", "stage_scenarios"]

SCENARIO_STREAM = 0x5343


def stage_scenarios(prep: Prepared, stage_index: int, seed: int) -> tuple[World, ScenarioSet]:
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
    """Scoring contexts of one run (``prep`` from :func:`subsume.genetics.prepare.prepare`, run ``seed``)."""

    def __init__(self, prep: Prepared, seed: int):
        self.prep = prep
        self.seed = int(seed)
        self.stages = prep.config.stages
        self._contexts: dict[tuple[int, int], Context] = {}

    def __len__(self) -> int:
        return len(self.stages)

    def stage(self, index: int) -> Stage:
        return self.stages[index]

    def total_generation(self, stage: int, generation: int) -> int:
        """Generations since the run began (over every stage)."""
        return sum(s.generations for s in self.stages[:stage]) + generation

    def epoch(self, stage: int, generation: int) -> int:
        """Which resampling of the stage's training set scores generation ``generation``."""
        train = self.prep.training
        every = train.resample_every if train is not None else 0
        return generation // every if every else 0

    def key(self, stage: int, generation: int) -> tuple[int, int]:
        """The scoring context of a generation, by name: ``(stage, epoch)``."""
        return stage, self.epoch(stage, generation)

    def context(self, stage: int, generation: int = 0) -> Context:
        """The scoring context of a generation (built once, kept while it is current)."""
        key = self.key(stage, generation)
        ctx = self._contexts.get(key)
        if ctx is None:
            self._contexts.clear()  # one at a time: a context holds worlds and reference paths
            ctx = self._build(*key)
            self._contexts[key] = ctx
        return ctx

    def _build(self, stage_index: int, epoch: int) -> Context:
        prep = self.prep
        stage = self.stages[stage_index]
        token = f"{prep.stack_digest}-{self.seed}-{stage_index}-{epoch}"
        if prep.training is not None and prep.training.train is not None:
            return prep.training.context(prep.subject, stage, stage_index, epoch, self.seed, token)
        world, sc = stage_scenarios(prep, stage_index, self.seed)
        return EvalContext(
            stack=prep.stack,
            layer=prep.layer,
            world=world,
            robot=prep.robot,
            scenarios=sc,
            weights=stage.weights,
            token=token,
        )
