"""Layered evolution: one layer's table found by the GA, every other layer frozen — the loop.

The parts live apart and are tested alone: :mod:`subsume.genetics.cache` (a table is simulated
once per scoring context), :mod:`subsume.genetics.rundir` (the run directory: checkpoints,
history, result, resume checks), :mod:`subsume.genetics.schedule` (which scenarios score which
generation: curriculum stages, training-set resampling) and :mod:`subsume.genetics.outputs`
(the evolved layer and stack, pictures, ``--write``). This module prepares a run from
its inputs and drives the GA: one stop rule, :meth:`subsume.genetics.ga.GA.should_stop`.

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

from subsume.genetics.cache import FitnessCache, chromosome_key
from subsume.genetics.config import EvolveConfig, load_config
from subsume.genetics.encoding import Encoding
from subsume.genetics.ga import GA, diversity
from subsume.genetics.parallel import MAX_BATCH, Backend, InProcess, Timing
from subsume.genetics.rundir import (
    DETERMINISTIC_FIELDS,
    HISTORY_FIELDS,
    RunDir,
    RunState,
    bits_to_hex,
    hex_to_bits,
    input_digests,
    load_checkpoint,
    save_checkpoint,
    write_history,
)
from subsume.genetics.schedule import StageSchedule, stage_scenarios, stage_starts, stage_world
from subsume.layer import TableLayer
from subsume.stack import Stack
from subsume.stack_spec import dump_stack, load_stack, replace_layer
from subsume.yamlio import SpecError, SpecErrors

__all__ = [
    "DETERMINISTIC_FIELDS",
    "HISTORY_FIELDS",
    "Evolution",
    "EvolveResult",
    "Prepared",
    "RunState",
    "chromosome_key",
    "digest_text",
    "load_checkpoint",
    "prepare",
    "save_checkpoint",
    "stage_scenarios",
    "stage_starts",
    "stage_world",
    "wire_layer",
    "write_history",
]

GA_STREAM = 0x4741


def digest_text(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass
class Prepared:
    """Everything a run needs, built from the inputs."""

    config: EvolveConfig
    base: Stack  # the input stack
    stack: Stack  # the stack with the evolved layer's geometry wired in
    layer: str
    geometry: TableLayer
    encoding: Encoding
    world: Any
    robot: Any
    robot_name: str
    stack_digest: str
    env_digest: str = ""  # world file(s) + robot description
    training: Any = None  # subsume.genetics.worldsets.TrainingPlan, when the config names world sets
    inputs: dict = field(default_factory=dict)  # {file: digest} of every file read (rundir.input_digests)


def prepare(stack_path: str | os.PathLike, layer: str, config: EvolveConfig | str | os.PathLike) -> Prepared:
    from subsume.sim.world_spec import load_world

    cfg = config if isinstance(config, EvolveConfig) else load_config(config)
    base = load_stack(stack_path)
    if layer not in base.layers:
        raise SpecError(
            f"the stack has no layer {layer!r} (layers: {', '.join(base.layers)})", str(stack_path), key="--layer"
        )
    geometry = cfg.layer.build(base.layers[layer])
    try:
        constraints = cfg.layer.constraints(geometry)
    except ValueError as exc:
        raise SpecError(f"gene constraints: {exc}", cfg.source, key="layer") from None
    robot, robot_name = load_robot_for(cfg, base)
    _check_robot_inputs(robot, geometry, cfg)
    stack = wire_layer(base, layer, geometry.with_words(np.zeros(geometry.n_words, np.int64)), frozen=False)
    world = load_world(cfg.world) if cfg.world else None
    if world is not None:
        _check_stage_poses(cfg, world, robot)
    encoding = Encoding(geometry, constraints)
    text = dump_stack(stack)
    training = None
    world_text = Path(cfg.world).read_text(encoding="utf-8") if cfg.world and Path(cfg.world).exists() else ""
    if getattr(cfg, "train", None) is not None or getattr(cfg, "validation", None) is not None:
        from subsume.genetics.worldsets import TrainingPlan

        training = TrainingPlan.from_config(cfg, robot)
        world = world if world is not None else training.any_world()
        world_text += "\n" + training.digest_text()
    # what the fitness depends on besides the stack and config: a resume refuses if these changed
    env = digest_text(world_text + "\n" + repr(robot))
    return Prepared(
        cfg,
        base,
        stack,
        layer,
        geometry,
        encoding,
        world,
        robot,
        robot_name,
        digest_text(text),
        env,
        training,
        input_digests(base, cfg, robot, stack_path),
    )


def _check_stage_poses(cfg: EvolveConfig, world: Any, robot: Any) -> None:
    """Each curriculum stage's starts and goal fit its world: refused before any generation runs."""
    from subsume.sim.episodes import check_starts

    width, height = world.size
    for stage in cfg.stages:
        if stage.goal is not None:
            x, y = stage.goal[:2]
            if not (0 <= x <= width and 0 <= y <= height):
                raise SpecError(
                    f"curriculum stage {stage.name}: goal ({x:g}, {y:g}) is outside the arena {width:g} x {height:g}",
                    cfg.source,
                    key="goal",
                )
            if (inside := world.inside_obstacle((x, y))) is not None:
                raise SpecError(
                    f"curriculum stage {stage.name}: goal ({x:g}, {y:g}) is inside obstacle {inside}",
                    cfg.source,
                    key="goal",
                )
        starts = stage_starts(world, stage)
        if len(starts) * stage.noise_draws > MAX_BATCH:
            raise SpecError(
                f"curriculum stage {stage.name}: {len(starts)} starts x {stage.noise_draws} noise draws = "
                f"{len(starts) * stage.noise_draws:,} episodes per table is more than one batch "
                f"({MAX_BATCH:,}); use fewer",
                cfg.source,
                key="noise_draws",
            )
        for k, (x, y, _) in enumerate(starts):
            if not (0 <= x <= width and 0 <= y <= height):
                raise SpecError(
                    f"curriculum stage {stage.name}: start {k} ({x:g}, {y:g}) is outside the arena "
                    f"{width:g} x {height:g}",
                    cfg.source,
                    key="starts",
                )
        try:
            check_starts(stage_world(world, stage), robot, starts)
        except ValueError as exc:
            raise SpecError(f"curriculum stage {stage.name}: {exc}", cfg.source, key="starts") from None


def wire_layer(stack: Stack, name: str, layer: TableLayer, frozen: bool = False) -> Stack:
    """``stack`` with layer ``name`` replaced by ``layer`` of the evolved geometry, inputs wired from sensors
    (:func:`subsume.stack_spec.replace_layer`), mistakes said in the evolve config's terms."""
    old = stack.layers[name]
    if layer.data_bits != old.data_bits:
        raise SpecError(
            f"layer {name}: the evolved outputs are {layer.data_bits} bits, the stack wires "
            f"{old.data_bits}-bit messages from it",
            stack.source,
        )
    for port, width in layer.inputs:
        have = stack.sensors.get(port)
        if have is not None and have != width:
            raise SpecError(f"layer {name}: input {port} is {width} bits but sensor {port} is {have}", stack.source)
    try:
        return replace_layer(stack, name, layer, frozen=frozen)
    except SpecErrors as exc:
        raise SpecError(f"layer {name}: the stack with the evolved layer is not valid: {exc}", stack.source) from None


def load_robot_for(config: EvolveConfig, stack: Stack) -> tuple[Any, str]:
    """The run's robot by the one precedence (:func:`subsume.sim.robot.resolve_robot`): config, then stack."""
    from subsume.sim.robot import resolve_robot

    return resolve_robot(config=config.robot, stack=stack)


def _robot_inputs(robot: Any) -> dict[str, int] | None:
    for attr in ("inputs", "input_widths", "sensors"):
        v = getattr(robot, attr, None)
        if isinstance(v, dict):
            return {str(k): (int(w) if isinstance(w, int) else 1) for k, w in v.items()}
        if isinstance(v, (list, tuple)) and all(isinstance(x, str) for x in v):
            return {x: 1 for x in v}
    names = getattr(robot, "input_names", None)
    if callable(names):
        names = names()
    if isinstance(names, (list, tuple)):
        return {str(x): 1 for x in names}
    return None


def _check_robot_inputs(robot: Any, layer: TableLayer, cfg: EvolveConfig) -> None:
    have = _robot_inputs(robot)
    if have is None:
        return
    missing = [n for n, _ in layer.inputs if n not in have]
    if missing:
        raise SpecError(
            f"the robot has no input(s) {', '.join(missing)} (it has {', '.join(have)})", cfg.source, key="layer.inputs"
        )


# ------------------------------------------------------------------------------------------
# the run


@dataclass
class EvolveResult:
    run_dir: Path
    best: np.ndarray  # the champion's chromosome (validation champion, else the last best)
    best_fitness: float  # its training fitness under the last scoring context
    layer: TableLayer
    stack: Stack
    history: list[dict]
    stage_bests: list[dict]
    timing: Timing
    wall_seconds: float
    ga_seconds: float
    generations: int
    stopped_early: bool = False
    terms: dict = field(default_factory=dict)
    validation: dict | None = None  # the champion's validation score and terms
    effective_states: int | None = None


Progress = Callable[[dict], None]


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
        self.validator = prep.training.validator(prep, self.seed) if prep.training is not None else None
        self._since = time.perf_counter()

    # scoring ---------------------------------------------------------------------------
    def _use(self, stage: int, generation: int) -> None:
        key = self.schedule.key(stage, generation)
        if key != self.cache.key:
            self.cache.use(key, self.schedule.context(stage, generation))

    def meta(self) -> dict:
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
        row = {
            "stage": rs.stage,
            "stage_name": self.schedule.stage(rs.stage).name,
            "generation": g.generation,
            "total_generation": self.schedule.total_generation(rs.stage, g.generation),
            "best": float(g.fitness[0]),
            "mean": float(g.fitness.mean()),
            "worst": float(g.fitness[-1]),
            "diversity": round(diversity(g.population), 6),
            "best_reached": terms["reached"],
            "best_path": terms["path"],
        }
        if self.validator is not None:
            self._validate(rs, row)
        now = time.perf_counter()
        row.update(
            {
                "new_evaluations": self.cache.reset_counter(),
                "sim_s": round(self.timing.sim_seconds - sim0, 4),
                "fitness_s": round(self.timing.fitness_seconds - fit0, 4),
                "wall_s": round(now - t0, 4),
            }
        )
        rs.history.append(row)
        rs.elapsed += now - self._since
        self._since = now
        self.dir.save_generation(rs, self.meta())
        if self.progress:
            self.progress(row)

    def _validate(self, rs: RunState, row: dict) -> None:
        """Score this generation's best on the validation set; keep the champion (ties: the earlier)."""
        best = rs.ga.population[0]
        score, terms = self.validator.score(best)
        row["validation"], row["validation_reached"] = score, terms["reached"]
        if rs.champion is None or score > rs.champion["score"]:
            rs.champion = {
                "bits": bits_to_hex(best),
                "score": score,
                "terms": terms,
                "stage": rs.stage,
                "generation": rs.ga.generation,
                "total_generation": row["total_generation"],
            }
        row["champion_validation"] = rs.champion["score"]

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
                {
                    "stage": stage.name,
                    "generations": g,
                    "best": float(rs.ga.fitness[0]),
                    "stopped_early": g < stage.generations,
                    **self.cache.terms_of(rs.ga.population[0]),
                }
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
            return hex_to_bits(rs.champion["bits"], self.prep.encoding.length)
        return rs.ga.population[0]

    def _finish(self, rs: RunState) -> EvolveResult:
        from subsume.genetics.outputs import effective_states_of, write_run_outputs

        self._use(rs.stage, rs.ga.generation)
        best = self.champion(rs)
        terms = self.cache.terms_of(best)
        fitness = float(self.cache.evaluate(best[None, :])[0])
        layer, stack = write_run_outputs(self, rs, best, fitness, terms)
        wall = rs.elapsed
        ga_s = max(0.0, wall - self.timing.sim_seconds - self.timing.fitness_seconds)
        result = EvolveResult(
            self.run_dir,
            best,
            fitness,
            layer,
            stack,
            rs.history,
            rs.stage_bests,
            self.timing,
            wall,
            ga_s,
            sum(1 for r in rs.history if r["generation"] > 0),
            any(s.get("stopped_early") for s in rs.stage_bests),
            terms,
            rs.champion,
            effective_states_of(layer),
        )
        self.dir.write_result(
            {
                "best_fitness": fitness,
                "best_terms": terms,
                "best_chromosome_sha256": hashlib.sha256(np.packbits(best).tobytes()).hexdigest(),
                "champion": (
                    {k: v for k, v in rs.champion.items() if k != "bits"}
                    if rs.champion
                    else {"chosen_by": "last generation's best (no validation set)"}
                ),
                "effective_states": result.effective_states,
                "states": layer.n_states,
                "stage_bests": rs.stage_bests,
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
