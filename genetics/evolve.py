"""Layered evolution: one layer's table found by the GA, every other layer frozen.

A run goes through the config's curriculum stages in order; each stage has its own
scenario set (start poses × noise seeds) and generation budget, and starts from the
previous stage's final population, re-scored under the new scenarios. After every
generation the whole run state (population, fitness, RNG state, history) is written
atomically to ``checkpoint.npz``, so a run killed at any moment resumes from its last
finished generation and ends exactly as an uninterrupted run with the same seed.

Run directory::

    run.yaml            what was run: inputs (paths + digests), seed, layer, geometry
    config.yaml         the evolve config as given
    base_stack.yaml     the stack to evolve (new layer geometry wired in), self-contained
    checkpoint.npz      the run state after the last finished generation
    history.csv         stage, generation, best, mean, worst, diversity, ... per generation
    layers/LAYER.yaml   the best table, in the layers/ library form
    stack.yaml          the stack with the evolved layer (references layers/LAYER.yaml)
    result.json         best fitness, its terms, stage bests, timing
    fitness.png         best and mean fitness per generation (paper Fig. 11)
    paths.png           the best individual's paths from each start (Figs. 12-13)
    best.rrd            a rerun recording of those episodes
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from genetics.config import EvolveConfig, Stage, load_config
from genetics.encoding import Encoding
from genetics.fitness import TERMS, ScenarioSet, make_scenarios
from genetics.ga import GA, GAState, diversity
from genetics.parallel import Backend, EvalContext, InProcess, Timing
from genetics.stacks import layer_refs_from, replace_layer, stack_yaml, write_stack
from subsume.layer import TableLayer
from subsume.stack import Stack, load_stack
from subsume.yamlio import SpecError, atomic_write

CHECKPOINT_VERSION = 1
HISTORY_FIELDS = ("stage", "stage_name", "generation", "total_generation", "best", "mean", "worst", "diversity",
                  "best_reached", "best_path", "new_evaluations", "sim_s", "fitness_s", "wall_s")
# the columns that must agree between an interrupted-and-resumed run and an uninterrupted one
DETERMINISTIC_FIELDS = HISTORY_FIELDS[:10]
GA_STREAM, SCENARIO_STREAM, SHOW_STREAM, TRIAL_STREAM = 0x4741, 0x5343, 0x5348, 0x5452


def digest_text(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def chromosome_key(c: np.ndarray) -> bytes:
    return np.packbits(c).tobytes()


# ------------------------------------------------------------------------------------------
# preparing a run


@dataclass
class Prepared:
    """Everything a run needs, built from the inputs."""

    config: EvolveConfig
    base: Stack                 # the input stack
    stack: Stack                # the stack with the evolved layer's geometry wired in
    layer: str
    geometry: TableLayer
    encoding: Encoding
    world: Any
    robot: Any
    robot_name: str
    stack_digest: str
    env_digest: str = ""        # world file + robot description


def load_robot_for(config: EvolveConfig, stack: Stack) -> tuple[Any, str]:
    from subsume.sim.robot import load_robot

    name = config.robot or stack.robot or "paper"
    if stack.robot and not config.robot and not Path(stack.robot).exists():
        name = Path(stack.robot).name  # a preset name the stack parser read as a path
    return load_robot(name), str(name)


def prepare(stack_path: str | os.PathLike, layer: str, config: EvolveConfig | str | os.PathLike) -> Prepared:
    from subsume.sim.world import load_world

    cfg = config if isinstance(config, EvolveConfig) else load_config(config)
    base = load_stack(stack_path)
    if layer not in base.layers:
        raise SpecError(f"the stack has no layer {layer!r} (layers: {', '.join(base.layers)})", str(stack_path),
                        key="--layer")
    geometry = cfg.layer.build(base.layers[layer])
    try:
        constraints = cfg.layer.constraints(geometry)
    except ValueError as exc:
        raise SpecError(f"gene constraints: {exc}", cfg.source, key="layer") from None
    robot, robot_name = load_robot_for(cfg, base)
    _check_robot_inputs(robot, geometry, cfg)
    stack = replace_layer(base, layer, geometry.with_words(np.zeros(geometry.n_words, np.int64)), frozen=False)
    world = load_world(cfg.world)
    encoding = Encoding(geometry, constraints)
    text = stack_yaml(stack)
    # what the fitness depends on besides the stack and config: a resume refuses if these changed
    world_text = Path(cfg.world).read_text(encoding="utf-8") if Path(cfg.world).exists() else ""
    env = digest_text(world_text + "\n" + repr(robot))
    return Prepared(cfg, base, stack, layer, geometry, encoding, world, robot, robot_name, digest_text(text), env)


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
        raise SpecError(f"the robot has no input(s) {', '.join(missing)} (it has {', '.join(have)})", cfg.source,
                        key="layer.inputs")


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


def stage_scenarios(prep: Prepared, stage_index: int, seed: int) -> tuple[Any, ScenarioSet]:
    stage = prep.config.stages[stage_index]
    world = stage_world(prep.world, stage)
    sc = make_scenarios(world, stage_starts(world, stage), stage.noise_draws, [seed, SCENARIO_STREAM, stage_index],
                        stage.max_steps, prep.config.noise)
    return world, sc


# ------------------------------------------------------------------------------------------
# checkpoints


@dataclass
class RunState:
    stage: int
    ga: GAState
    history: list[dict] = field(default_factory=list)
    stage_bests: list[dict] = field(default_factory=list)
    done: bool = False
    elapsed: float = 0.0


def save_checkpoint(path: Path, rs: RunState, meta: dict) -> None:
    info = {"version": CHECKPOINT_VERSION, "stage": rs.stage, "generation": rs.ga.generation,
            "rng_state": rs.ga.rng_state, "best_history": rs.ga.best_history, "evaluations": rs.ga.evaluations,
            "history": rs.history, "stage_bests": rs.stage_bests, "done": rs.done, "elapsed": rs.elapsed, **meta}
    buf = io.BytesIO()
    np.savez_compressed(buf, population=np.packbits(rs.ga.population, axis=1), fitness=rs.ga.fitness,
                        length=np.array(rs.ga.population.shape[1]), info=np.array(json.dumps(info)))
    atomic_write(path, buf.getvalue())


def load_checkpoint(path: Path) -> tuple[RunState, dict]:
    with np.load(path, allow_pickle=False) as z:
        info = json.loads(str(z["info"]))
        length = int(z["length"])
        pop = np.unpackbits(z["population"], axis=1)[:, :length].astype(np.uint8)
        fit = z["fitness"].astype(np.float64)
    if info.get("version") != CHECKPOINT_VERSION:
        raise SpecError(f"checkpoint version {info.get('version')} is not {CHECKPOINT_VERSION}", str(path))
    ga = GAState(info["generation"], pop, fit, info["rng_state"], info["best_history"], info["evaluations"])
    rs = RunState(info["stage"], ga, info["history"], info["stage_bests"], info["done"], info["elapsed"])
    return rs, info


def write_history(path: Path, history: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=HISTORY_FIELDS, lineterminator="\n")
    w.writeheader()
    for row in history:
        w.writerow({k: row.get(k, "") for k in HISTORY_FIELDS})
    atomic_write(path, buf.getvalue())


# ------------------------------------------------------------------------------------------
# the run


@dataclass
class EvolveResult:
    run_dir: Path
    best: np.ndarray
    best_fitness: float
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


Progress = Callable[[dict], None]


class Evolution:
    """One run: prepare, then :meth:`run` (fresh or resumed from ``run_dir/checkpoint.npz``)."""

    def __init__(self, prep: Prepared, seed: int, run_dir: str | os.PathLike, backend: Backend | None = None,
                 progress: Progress | None = None, stack_path: str | None = None, config_path: str | None = None):
        self.prep = prep
        self.seed = int(seed)
        self.run_dir = Path(run_dir)
        self.backend = backend or InProcess(prep.config.chunk)
        self.progress = progress
        self.stack_path = stack_path
        self.config_path = config_path
        self.ga = GA(prep.config.ga, prep.encoding.length, prep.encoding.canonical, prep.encoding.segment_bits)
        self.timing = Timing()
        self._cache: dict[bytes, tuple[float, dict]] = {}
        self._stage_ctx: int | None = None
        self._gen_new = 0

    # the fitness callable the GA sees ------------------------------------------------------
    def _use_stage(self, stage_index: int) -> None:
        if self._stage_ctx == stage_index:
            return
        prep = self.prep
        world, sc = stage_scenarios(prep, stage_index, self.seed)
        token = f"{prep.stack_digest}-{self.seed}-{stage_index}"
        ctx = EvalContext(prep.stack, prep.layer, world, prep.robot, sc, prep.config.stages[stage_index].weights,
                          token)
        self.backend.set_context(ctx)
        self._cache = {}
        self._stage_ctx = stage_index
        self.scenarios = sc
        self.world = world

    def evaluate(self, population: np.ndarray) -> np.ndarray:
        keys = [chromosome_key(c) for c in population]
        todo: dict[bytes, int] = {}
        for i, k in enumerate(keys):
            if k not in self._cache and k not in todo:
                todo[k] = i
        if todo:
            idx = np.fromiter(todo.values(), dtype=np.int64)
            words = self.prep.encoding.decode(population[idx])
            res = self.backend.evaluate(words)
            self.timing.add(res, len(idx) * self.scenarios.size)
            for j, k in enumerate(todo):
                self._cache[k] = (float(res.fitness[j]), {t: float(res.terms[t][j]) for t in TERMS})
        self._gen_new += len(todo)
        return np.array([self._cache[k][0] for k in keys], dtype=np.float64)

    def terms_of(self, chromosome: np.ndarray) -> dict:
        k = chromosome_key(chromosome)
        if k not in self._cache:
            self.evaluate(chromosome[None, :])
        return self._cache[k][1]

    # bookkeeping ---------------------------------------------------------------------------
    def meta(self) -> dict:
        p = self.prep
        return {"seed": self.seed, "layer": p.layer, "stack_digest": p.stack_digest,
                "config_digest": p.config.digest(), "env_digest": p.env_digest, "length": p.encoding.length}

    def _row(self, rs: RunState, t_sim: float, t_fit: float, t_wall: float) -> dict:
        g = rs.ga
        terms = self.terms_of(g.population[0])
        stage = self.prep.config.stages[rs.stage]
        total = sum(s.generations for s in self.prep.config.stages[:rs.stage]) + g.generation
        return {"stage": rs.stage, "stage_name": stage.name, "generation": g.generation, "total_generation": total,
                "best": float(g.fitness[0]), "mean": float(g.fitness.mean()), "worst": float(g.fitness[-1]),
                "diversity": round(diversity(g.population), 6), "best_reached": terms["reached"],
                "best_path": terms["path"], "new_evaluations": self._gen_new,
                "sim_s": round(t_sim, 4), "fitness_s": round(t_fit, 4), "wall_s": round(t_wall, 4)}

    def _record(self, rs: RunState, t0: float, sim0: float, fit0: float, started: float) -> None:
        row = self._row(rs, self.timing.sim_seconds - sim0, self.timing.fitness_seconds - fit0,
                        time.perf_counter() - t0)
        rs.history.append(row)
        rs.elapsed += time.perf_counter() - started
        self._last_save = time.perf_counter()
        save_checkpoint(self.run_dir / "checkpoint.npz", rs, self.meta())
        write_history(self.run_dir / "history.csv", rs.history)
        if self.progress:
            self.progress(row)

    def write_inputs(self) -> None:
        """run.yaml, config.yaml and base_stack.yaml: what this run is, for people and for --resume."""
        p = self.prep
        info = {"layer": p.layer, "seed": self.seed,
                "stack": str(Path(self.stack_path).resolve()) if self.stack_path else p.base.source,
                "config": str(Path(self.config_path).resolve()) if self.config_path else p.config.source,
                "world": p.config.world, "robot": p.robot_name,
                "stack_digest": p.stack_digest, "config_digest": p.config.digest(),
                "geometry": p.geometry.describe(), "chromosome": p.encoding.describe(),
                "stages": [{"name": s.name, "generations": s.generations, "max_steps": s.max_steps,
                            "noise_draws": s.noise_draws} for s in p.config.stages],
                "ga": {k: getattr(p.config.ga, k) for k in p.config.ga.__dataclass_fields__}}
        atomic_write(self.run_dir / "run.yaml", yaml.safe_dump(info, sort_keys=False, width=100))
        atomic_write(self.run_dir / "config.yaml", p.config.text)
        atomic_write(self.run_dir / "base_stack.yaml",
                     stack_yaml(p.stack, header=f"the stack evolved by this run: layer {p.layer} with a fresh "
                                                f"table of the config's geometry"))

    # run ---------------------------------------------------------------------------------
    def run(self, resume: bool = False) -> EvolveResult:
        started = time.perf_counter()
        self.run_dir.mkdir(parents=True, exist_ok=True)
        ck = self.run_dir / "checkpoint.npz"
        cfg = self.prep.config
        if resume and ck.exists():
            rs, info = load_checkpoint(ck)
            for key in ("seed", "stack_digest", "config_digest", "env_digest", "length", "layer"):
                if info.get(key) != self.meta()[key]:
                    raise SpecError(f"cannot resume: {key} differs from the run's ({info.get(key)!r} vs "
                                    f"{self.meta()[key]!r}); the inputs changed since the run started",
                                    str(ck))
            self._use_stage(rs.stage)
        else:
            self.write_inputs()
            rs = self._fresh(started)
            started = self._last_save
        stopped_early = False
        while not rs.done:
            stage = cfg.stages[rs.stage]
            self._use_stage(rs.stage)
            if rs.ga.generation < stage.generations and not self._early(rs, stage):
                t0, sim0, fit0 = time.perf_counter(), self.timing.sim_seconds, self.timing.fitness_seconds
                self._gen_new = 0
                rs.ga = self.ga.step(rs.ga, self.evaluate)
                self._record(rs, t0, sim0, fit0, started)
                started = self._last_save
                continue
            if rs.ga.generation < stage.generations:
                stopped_early = True
            rs.stage_bests.append({"stage": stage.name, "generations": rs.ga.generation,
                                   "best": float(rs.ga.fitness[0]), **self.terms_of(rs.ga.population[0])})
            if rs.stage + 1 < len(cfg.stages):
                # the next stage starts from this population, scored on the next stage's scenarios
                t0, sim0, fit0 = time.perf_counter(), self.timing.sim_seconds, self.timing.fitness_seconds
                rs.stage += 1
                self._use_stage(rs.stage)
                self._gen_new = 0
                rs.ga = self.ga.restart(rs.ga, self.evaluate)
                self._record(rs, t0, sim0, fit0, started)
                started = self._last_save
            else:
                rs.done = True
                rs.elapsed += time.perf_counter() - started
                started = time.perf_counter()
                save_checkpoint(ck, rs, self.meta())
        return self._finish(rs, stopped_early)

    def _early(self, rs: RunState, stage: Stage) -> bool:
        e, pat = stage.epsilon, stage.patience
        h = rs.ga.best_history
        return e is not None and len(h) > pat and h[-1] - h[-1 - pat] < e

    def _fresh(self, started: float) -> RunState:
        cfg = self.prep.config
        rng = np.random.default_rng(np.random.SeedSequence([self.seed, GA_STREAM]))
        n = cfg.ga.population
        initial = self.prep.encoding.random(rng, n)
        if cfg.layer.init == "stack":
            current = self.prep.base.layers[self.prep.layer]
            try:
                initial[0] = self.prep.encoding.encode(current.words)
            except ValueError as exc:
                raise SpecError(f"init: stack: the stack's table does not fit the evolved geometry ({exc})",
                                cfg.source, key="layer.init") from None
        self._use_stage(0)
        t0 = time.perf_counter()
        self._gen_new = 0
        ga = self.ga.start(rng, initial, self.evaluate)
        rs = RunState(0, ga)
        self._record(rs, t0, 0.0, 0.0, started)
        return rs

    # outputs -----------------------------------------------------------------------------
    def _finish(self, rs: RunState, stopped_early: bool) -> EvolveResult:
        prep = self.prep
        best = rs.ga.population[0]
        self._use_stage(rs.stage)
        terms = self.terms_of(best)
        notes = (f"Evolved by `subsume evolve` (seed {self.seed}, config {prep.config.name}): "
                 f"{prep.config.ga.selection} GA, population {prep.config.ga.population}, "
                 f"stages {', '.join(f'{s.name} x{s.generations}' for s in prep.config.stages)}. "
                 f"Best fitness {float(rs.ga.fitness[0]):.6f}; reached the goal in "
                 f"{terms['reached']:.0%} of its last stage's scenarios.")
        layer = prep.encoding.decode_layer(best, prep.layer, notes)
        layer_path = self.run_dir / "layers" / f"{prep.layer}.yaml"
        layer.save(layer_path)
        stack = prep.stack.with_layer(prep.layer, layer)
        stack.layer_files = dict(prep.stack.layer_files)
        stack.frozen = {**prep.stack.frozen, prep.layer: True}   # evolved: frozen for whatever comes next
        stack.robot = prep.stack.robot
        refs = layer_refs_from(prep.stack, self.run_dir, {prep.layer: f"layers/{prep.layer}.yaml"})
        write_stack(self.run_dir / "stack.yaml", stack, refs,
                    header=f"{prep.base.name} with layer {prep.layer} evolved (run {self.run_dir.name})")
        stack.layer_files[prep.layer] = str(layer_path.resolve())
        wall = rs.elapsed
        ga_s = max(0.0, wall - self.timing.sim_seconds - self.timing.fitness_seconds)
        result = EvolveResult(self.run_dir, best, float(rs.ga.fitness[0]), layer, stack, rs.history,
                              rs.stage_bests, self.timing, wall, ga_s,
                              sum(1 for r in rs.history if r["generation"] > 0), stopped_early, terms)
        atomic_write(self.run_dir / "result.json", json.dumps({
            "best_fitness": result.best_fitness, "best_terms": terms,
            "best_chromosome_sha256": hashlib.sha256(np.packbits(best).tobytes()).hexdigest(),
            "stage_bests": rs.stage_bests, "generations": result.generations, "stopped_early": stopped_early,
            "seed": self.seed, "layer": prep.layer, "layer_file": f"layers/{prep.layer}.yaml",
            "evaluations": rs.ga.evaluations,
            "timing_this_session": {"sim_s": self.timing.sim_seconds, "fitness_s": self.timing.fitness_seconds,
                                    "robot_steps": self.timing.robot_steps},
            "wall_s_all_sessions": wall}, indent=2))
        return result


# ------------------------------------------------------------------------------------------
# pictures and recordings of a finished run


def plot_fitness(path: str | os.PathLike, history: list[dict], title: str = "") -> Path:
    """Best (-) and population mean (+) fitness per generation, stage boundaries marked (paper Fig. 11)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    stages = sorted({r["stage"] for r in history})
    for k in stages:
        # each stage scores on its own scenarios: its curve is not joined to the previous stage's
        rows = [r for r in history if r["stage"] == k]
        x = [r["total_generation"] for r in rows]
        ax.plot(x, [r["best"] for r in rows], "-", color="#1f4e9c", label="best" if k == stages[0] else None)
        ax.plot(x, [r["mean"] for r in rows], "+", color="#c0392b", markersize=7,
                label="population average" if k == stages[0] else None)
        if k != stages[0]:
            ax.axvline(x[0], color="0.6", lw=0.8, ls=":")
        ax.annotate(f"stage {rows[0]['stage_name']}", (x[0], 0.0), xycoords=("data", "axes fraction"),
                    xytext=(3, 5), textcoords="offset points", fontsize=8, color="0.35")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness")
    ax.set_title(title or "fitness of the best individual and the population average")
    ax.legend(loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return atomic_write(path, buf.getvalue())


def show_best(prep: Prepared, result: EvolveResult, seed: int, stage_index: int | None = None,
              png: str | os.PathLike | None = None, rrd: str | os.PathLike | None = None) -> Any:
    """Run the best table once from every start of a stage (noise on), then picture and record it."""
    from subsume.sim.episodes import run_episodes

    stage_index = len(prep.config.stages) - 1 if stage_index is None else stage_index
    stage = prep.config.stages[stage_index]
    world = stage_world(prep.world, stage)
    starts = stage_starts(world, stage)
    seeds = np.random.SeedSequence([seed, SHOW_STREAM]).generate_state(len(starts)).astype(np.int64)
    eps = run_episodes(result.stack, world, prep.robot, starts, seeds, max_steps=stage.max_steps,
                       noise=prep.config.noise, record=True)
    if png:
        from subsume.sim.planning import reference_path
        from subsume.viz.plot import plot_episodes

        refs = [np.asarray(reference_path(world, s[:2], np.asarray(world.goal)[:2])) for s in starts]
        plot_episodes(png, world, eps, reference=refs, robot=prep.robot,
                      title=f"best {prep.layer} of {prep.config.name} (seed {seed}), stage {stage.name}")
    if rrd:
        from subsume.sim.planning import reference_path
        from subsume.viz.record import record_episodes

        refs = [np.asarray(reference_path(world, s[:2], np.asarray(world.goal)[:2])) for s in starts]
        record_episodes(rrd, result.stack, world, prep.robot, eps, reference=refs)
    return eps


def write_into_stack(prep: Prepared, result: EvolveResult, stack_path: str | os.PathLike,
                     layers_dir: str | os.PathLike | None = None, out: str | os.PathLike | None = None
                     ) -> tuple[Path, Path]:
    """``--write``: the evolved layer into the layer library, the stack file pointed at it.

    The layer goes to ``LAYERS_DIR/<layer>_evolved.yaml`` (default: the folder of the layer's current
    file, else ``layers/`` next to the stack); the stack file is rewritten in place (or written to
    ``out``) with the new geometry's sensors and wires. Its leading comment block is kept, other
    comments are not.
    """
    source = Path(stack_path)
    stack_path = Path(out) if out else source
    current = prep.base.layer_files.get(prep.layer)
    folder = Path(layers_dir) if layers_dir else (Path(current).parent if current else stack_path.parent / "layers")
    layer_path = folder / f"{prep.layer}_evolved.yaml"
    result.layer.save(layer_path)
    stack = result.stack
    refs = layer_refs_from(prep.base, stack_path.parent, {prep.layer: os.path.relpath(layer_path, stack_path.parent)})
    refs = {n: refs.get(n) for n in stack.layers}
    header_lines = []
    if out:
        # a new file: the source's comments and notes describe the stack before evolution
        header_lines.append(f"{source.name} with layer {prep.layer} evolved by `subsume evolve` (run {result.run_dir.name}).")
        stack = replace(stack, notes=f"{prep.base.name} with layer {prep.layer} evolved: {result.layer.notes}",
                        graph=None)
        stack.layer_files, stack.robot = dict(result.stack.layer_files), result.stack.robot
    else:
        for line in source.read_text(encoding="utf-8").splitlines():
            if not line.startswith("#"):
                break
            header_lines.append(line[2:] if line.startswith("# ") else line[1:])
    note = f"layer {prep.layer}: evolved, see {os.path.relpath(layer_path, stack_path.parent)}"
    if note not in header_lines:   # writing again does not pile up notes
        header_lines.append(note)
    write_stack(stack_path, stack, refs, header="\n".join(header_lines))
    return layer_path, stack_path
