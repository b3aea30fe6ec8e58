"""Layered evolution: one layer's table found by the GA, every other layer frozen — the loop.

The parts live apart and are tested alone: :mod:`subsume.genetics.cache` (a table is simulated
once per scoring context), :mod:`subsume.genetics.rundir` (the run directory: checkpoints,
history, result, resume checks), :mod:`subsume.genetics.schedule` (which scenarios score which
generation: curriculum stages, training-set resampling) and :mod:`subsume.genetics.outputs`
(the evolved layer and stack, pictures, ``--write``); :mod:`subsume.genetics.prepare` builds a
run from its inputs. This module drives the GA: one stop rule, :meth:`subsume.genetics.ga.GA.should_stop`;
:mod:`subsume.genetics.service` runs it for ``subsume evolve``.

A stage starts from the previous stage's final population, re-scored under the new
scenarios; a resampled training set re-scores the population the same way, keeping its
generation count. After every generation the whole run state is checkpointed, so a run
killed at any moment resumes from its last finished generation and ends exactly as an
uninterrupted run with the same seed. When the config names a validation set, every
generation's best is scored on it and the champion — the best validation score seen —
is the layer reported and written; otherwise it is the last generation's best.
"""

from __future__ import annotations

import hashlib
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from subsume.genetics.cache import FitnessCache
from subsume.genetics.checkpoint import Champion, HistoryRow, RunState, StageBest, bits_to_hex, hex_to_bits
from subsume.genetics.ga import GA, diversity
from subsume.genetics.outputs import effective_states_of, write_run_outputs
from subsume.genetics.parallel import Backend, InProcess
from subsume.genetics.prepare import Prepared
from subsume.genetics.rundir import RunDir
from subsume.genetics.schedule import StageSchedule
from subsume.genetics.scoring import Timing
from subsume.layer import TableLayer
from subsume.stack import Stack
from subsume.stack_spec import dump_stack
from subsume.yamlio import SpecError

__all__ = ["GA_STREAM", "Evolution", "EvolveResult", "Progress"]

GA_STREAM = 0x4741


# ------------------------------------------------------------------------------------------
# the run


@dataclass(frozen=True)
class EvolveResult:
    """A finished run: its champion, what it scored, how the run went, and where it is written."""

    run_dir: Path
    best: np.ndarray  # the champion's chromosome (validation champion, else the last best)
    best_fitness: float  # its training fitness under the last scoring context
    layer: TableLayer
    stack: Stack
    history: list[HistoryRow]
    stage_bests: list[StageBest]
    timing: Timing
    wall_seconds: float
    ga_seconds: float
    generations: int
    stopped_early: bool = False
    terms: dict[str, float] = field(default_factory=dict)
    validation: Champion | None = None  # the validation champion (None without a validation set)
    effective_states: int | None = None


Progress = Callable[[HistoryRow], None]


class Evolution:
    """One run: prepare, then :meth:`run` (fresh or resumed from ``run_dir/checkpoint.npz``)."""

    def __init__(
        self,
        prep: Prepared,
        seed: int,
        run_dir: str | os.PathLike,
        backend: Backend | None = None,
        progress: Progress | None = None,
        stack_path: str | None = None,
        config_path: str | None = None,
    ):
        self.prep = prep
        self.seed = int(seed)
        self.dir = RunDir(run_dir)
        self.run_dir = self.dir.path
        self.backend = backend or InProcess(prep.config.chunk)
        self.progress = progress
        self.stack_path = stack_path
        self.config_path = config_path
        self.ga = GA(prep.config.ga, prep.encoding.length, prep.encoding.canonical, prep.encoding.segment_bits)
        self.timing = Timing()
        self.schedule = StageSchedule(prep, self.seed)
        self.cache = FitnessCache(prep.encoding, self.backend, self.timing)
        self.validator = (
            prep.training.validator(
                prep.subject, prep.config.stages[-1], prep.encoding, f"{prep.stack_digest}-validation"
            )
            if prep.training is not None
            else None
        )
        self._since = time.perf_counter()

    # scoring ---------------------------------------------------------------------------
    def _use(self, stage: int, generation: int) -> None:
        key = self.schedule.key(stage, generation)
        if key != self.cache.key:
            self.cache.use(key, self.schedule.context(stage, generation))

    def meta(self) -> dict[str, Any]:
        """What the checkpoint records of the inputs, for a resume to compare."""
        p = self.prep
        return {
            "seed": self.seed,
            "layer": p.layer,
            "stack_digest": p.stack_digest,
            "config_digest": p.config.digest(),
            "env_digest": p.env_digest,
            "length": p.encoding.length,
            "inputs": p.inputs,
        }

    # recording -------------------------------------------------------------------------
    def _clock(self) -> tuple[float, float, float]:
        return time.perf_counter(), self.timing.sim_seconds, self.timing.fitness_seconds

    def _record(self, rs: RunState, clock: tuple[float, float, float]) -> None:
        t0, sim0, fit0 = clock
        g = rs.ga
        terms = self.cache.terms_of(g.population[0])
        total = self.schedule.total_generation(rs.stage, g.generation)
        validation = self._validate(rs, total) if self.validator is not None else None
        now = time.perf_counter()
        row = HistoryRow(
            stage=rs.stage,
            stage_name=self.schedule.stage(rs.stage).name,
            generation=g.generation,
            total_generation=total,
            best=float(g.fitness[0]),
            mean=float(g.fitness.mean()),
            worst=float(g.fitness[-1]),
            diversity=round(diversity(g.population), 6),
            best_reached=terms["reached"],
            best_path=terms["path"],
            validation=validation[0] if validation else None,
            validation_reached=validation[1] if validation else None,
            champion_validation=rs.champion.score if validation and rs.champion else None,
            new_evaluations=self.cache.reset_counter(),
            sim_s=round(self.timing.sim_seconds - sim0, 4),
            fitness_s=round(self.timing.fitness_seconds - fit0, 4),
            wall_s=round(now - t0, 4),
        )
        rs.history.append(row)
        rs.elapsed += now - self._since
        self._since = now
        self.dir.save_generation(rs, self.meta())
        if self.progress:
            self.progress(row)

    def _validate(self, rs: RunState, total_generation: int) -> tuple[float, float]:
        """Score this generation's best on the validation set; keep the champion (ties: the earlier)."""
        assert self.validator is not None
        best = rs.ga.population[0]
        score, terms = self.validator.score(best)
        if rs.champion is None or score > rs.champion.score:
            rs.champion = Champion(
                bits=bits_to_hex(best),
                score=score,
                terms=terms,
                stage=rs.stage,
                generation=rs.ga.generation,
                total_generation=total_generation,
            )
        return score, terms["reached"]

    def write_inputs(self) -> None:
        p = self.prep
        info = {
            "layer": p.layer,
            "seed": self.seed,
            "stack": str(Path(self.stack_path).resolve()) if self.stack_path else p.base.source,
            "config": str(Path(self.config_path).resolve()) if self.config_path else p.config.source,
            "world": p.config.world,
            "robot": p.robot_name,
            "stack_digest": p.stack_digest,
            "config_digest": p.config.digest(),
            "inputs": dict(p.inputs),
            "geometry": p.geometry.describe(),
            "chromosome": p.encoding.describe(),
            "stages": [
                {"name": s.name, "generations": s.generations, "max_steps": s.max_steps, "noise_draws": s.noise_draws}
                for s in p.config.stages
            ],
            "ga": {k: getattr(p.config.ga, k) for k in p.config.ga.__dataclass_fields__},
        }
        if p.training is not None:
            info["world_sets"] = p.training.describe()
        base = dump_stack(
            p.stack,
            header=f"the stack evolved by this run: layer {p.layer} with a fresh table of the config's geometry",
        )
        self.dir.write_inputs(info, p.config.text, base)

    # the loop --------------------------------------------------------------------------
    def run(self, resume: bool = False) -> EvolveResult:
        self._since = time.perf_counter()
        self.dir.create()
        if resume and self.dir.has_checkpoint():
            rs = self.dir.resume(self.meta())
        else:
            if resume:
                self.dir.check_restart()
            self.write_inputs()
            rs = self._fresh()
        while not rs.done:
            stage = self.schedule.stage(rs.stage)
            g = rs.ga.generation
            if not self.ga.should_stop(rs.ga, stage.generations, stage.epsilon, stage.patience):
                clock = self._clock()
                resampled = self.schedule.key(rs.stage, g + 1) != self.schedule.key(rs.stage, g)
                self._use(rs.stage, g + 1)
                if resampled:
                    # a new training sample: parents are re-scored so they compete fairly with children
                    rs.ga = self.ga.rescore(rs.ga, self.cache.evaluate)
                rs.ga = self.ga.step(rs.ga, self.cache.evaluate)
                self._record(rs, clock)
                continue
            self._use(rs.stage, g)
            rs.stage_bests.append(
                StageBest(
                    stage=stage.name,
                    generations=g,
                    best=float(rs.ga.fitness[0]),
                    stopped_early=g < stage.generations,
                    terms=self.cache.terms_of(rs.ga.population[0]),
                )
            )
            if rs.stage + 1 < len(self.schedule):
                # the next stage starts from this population, scored on the next stage's scenarios
                clock = self._clock()
                rs.stage += 1
                self._use(rs.stage, 0)
                rs.ga = self.ga.restart(rs.ga, self.cache.evaluate)
                self._record(rs, clock)
            else:
                rs.done = True
                now = time.perf_counter()
                rs.elapsed += now - self._since
                self._since = now
                self.dir.save(rs, self.meta())
        return self._finish(rs)

    def _fresh(self) -> RunState:
        cfg = self.prep.config
        rng = np.random.default_rng(np.random.SeedSequence([self.seed, GA_STREAM]))
        initial = self.prep.encoding.random(rng, cfg.ga.population)
        if cfg.layer.init == "stack":
            current = self.prep.base.layers[self.prep.layer]
            try:
                initial[0] = self.prep.encoding.encode(current.words)
            except ValueError as exc:
                raise SpecError(
                    f"init: stack: the stack's table does not fit the evolved geometry ({exc})",
                    cfg.source,
                    key="layer.init",
                ) from None
        clock = self._clock()
        self._use(0, 0)
        rs = RunState(0, self.ga.start(rng, initial, self.cache.evaluate))
        self._record(rs, clock)
        return rs

    def champion(self, rs: RunState) -> np.ndarray:
        if rs.champion is not None:
            return hex_to_bits(rs.champion.bits, self.prep.encoding.length)
        return rs.ga.population[0]

    def _finish(self, rs: RunState) -> EvolveResult:
        self._use(rs.stage, rs.ga.generation)
        best = self.champion(rs)
        terms = self.cache.terms_of(best)
        fitness = float(self.cache.evaluate(best[None, :])[0])
        layer, stack = write_run_outputs(self.prep, self.dir, self.seed, rs.champion, best, fitness, terms)
        wall = rs.elapsed
        ga_s = max(0.0, wall - self.timing.sim_seconds - self.timing.fitness_seconds)
        result = EvolveResult(
            run_dir=self.run_dir,
            best=best,
            best_fitness=fitness,
            layer=layer,
            stack=stack,
            history=rs.history,
            stage_bests=rs.stage_bests,
            timing=self.timing,
            wall_seconds=wall,
            ga_seconds=ga_s,
            generations=sum(1 for r in rs.history if r.generation > 0),
            stopped_early=any(s.stopped_early for s in rs.stage_bests),
            terms=terms,
            validation=rs.champion,
            effective_states=effective_states_of(layer),
        )
        self.dir.write_result(
            {
                "best_fitness": fitness,
                "best_terms": terms,
                "best_chromosome_sha256": hashlib.sha256(np.packbits(best).tobytes()).hexdigest(),
                "champion": (
                    {k: v for k, v in rs.champion.to_json().items() if k != "bits"}
                    if rs.champion
                    else {"chosen_by": "last generation's best (no validation set)"}
                ),
                "effective_states": result.effective_states,
                "states": layer.n_states,
                "stage_bests": [s.to_json() for s in rs.stage_bests],
                "generations": result.generations,
                "stopped_early": result.stopped_early,
                "seed": self.seed,
                "layer": self.prep.layer,
                "layer_file": f"layers/{self.prep.layer}.yaml",
                "evaluations": rs.ga.evaluations,
                "timing_this_session": {
                    "sim_s": self.timing.sim_seconds,
                    "fitness_s": self.timing.fitness_seconds,
                    "robot_steps": self.timing.robot_steps,
                },
                "wall_s_all_sessions": wall,
            }
        )
        return result
