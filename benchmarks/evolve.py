"""Wall time of the paper's GA experiment, split into simulation, fitness and GA bookkeeping.

    python benchmarks/evolve.py            # the paper experiment (examples/paper/evolve.yaml, seed 1)
    python benchmarks/evolve.py --quick    # a tiny run (for the smoke test)

References measured in the same run, on a sample of the same episodes:

* per-episode: every episode its own ``run_episodes`` call (B = 1), in this process;
* process-per-episode: the lab's pipeline shape - a fresh Python process per episode that
  reads the table from a file and writes its metrics to a file.

Both are extrapolated to one generation (population x scenarios episodes) and compared
with the batched generation time. The same generation then runs on a Dask cluster of two
worker processes (``--dask ADDRESS`` for a running cluster, ``--no-dask`` to skip it).
Floor: the whole paper experiment <= 60 s. :func:`measure` returns the figures (:class:`EvolveFigures`),
:func:`report` prints them.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from subsume.genetics.scoring import Context

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

QUICK = """evolve: quick
world: {world}
layer: {{states: 4, inputs: [FL, FR, L, R], directions: [forward, left, right], fixed: {{mag: 15}}}}
ga: {{population: 12, crossover: 0.8, mutation: 0.02}}
fitness: {{K1: 10, K2: 200, K3: 3, K4: 0.5, K5: 1, max_steps: 40}}
curriculum:
  - {{name: straight, generations: 1, starts: [[0.4, 1.75, 0.0]]}}
  - {{name: obstacle, generations: 2, starts: [[0.4, 1.0, 0.0], [0.4, 1.4, 0.0]]}}
"""

CHILD = r"""
import json, sys, numpy as np
from subsume.genetics.prepare import prepare
from subsume.genetics.schedule import stage_scenarios
from subsume.sim.control import StackController
from subsume.sim.episodes import run_episodes
args = json.load(open(sys.argv[1]))
prep = prepare(args["stack"], args["layer"], args["config"])
_, sc = stage_scenarios(prep, args["stage"], args["seed"])
i = args["scenario"]
ep = run_episodes(StackController(prep.stack, {args["layer"]: np.array([args["words"]])}), prep.world, prep.robot,
                  sc.starts[i:i + 1], sc.seeds[i:i + 1], max_steps=sc.max_steps, noise=sc.noise)
json.dump({"reached": bool(ep.reached[0]), "steps": int(ep.n_steps[0])}, open(sys.argv[2], "w"))
"""


@dataclass(frozen=True)
class DaskFigures:
    """One generation on a Dask cluster."""

    workers: int
    where: str
    up_s: float
    first_s: float  # ships the context, warms the workers
    warm_s: float
    robot_steps: int
    fitness: np.ndarray  # the warm generation's fitness, table by table


@dataclass(frozen=True)
class EvolveFigures:
    """What one benchmark run measured, and the episodes it compared."""

    name: str
    quick: bool
    population: int
    generations: int
    stages: tuple[tuple[str, int], ...]
    prepare_s: float
    warm_s: float
    wall_s: float
    sim_s: float
    fitness_s: float
    ga_s: float
    episodes: int
    robot_steps: int
    best_fitness: float
    best_reached: float
    generation_tables: int
    generation_scenarios: int
    batched_s: float  # one generation of the last stage, batched
    batched_robot_steps: int
    batched_sim_s: float
    batched_fitness: np.ndarray  # that generation's fitness, table by table
    final_fitness: np.ndarray  # the GA's own fitness of the final population (its checkpoint)
    per_episode_s: float  # one run_episodes call per episode (B = 1)
    sampled: int
    sample_steps_alone: tuple[int, ...]  # the sampled episodes' n_steps, each run alone
    sample_steps_batched: tuple[int, ...]  # the same episodes, run as one batch
    per_process_s: float  # a fresh process per episode, files in and out
    process_sampled: int
    process_steps: tuple[int, ...]  # the steps those processes wrote
    dask: DaskFigures | None = None

    @property
    def episode_ratio(self) -> float:
        return self.per_episode_s * self.generation_tables * self.generation_scenarios / self.batched_s

    @property
    def process_ratio(self) -> float:
        return self.per_process_s * self.generation_tables * self.generation_scenarios / self.batched_s


def measure(
    quick: bool = False,
    seed: int = 1,
    sample: int = 40,
    process_sample: int = 3,
    dask: str | None = "local",
) -> EvolveFigures:
    """Run the experiment (or the quick one) and its references; ``dask=None`` skips the cluster."""
    from subsume.genetics.checkpoint import load_checkpoint
    from subsume.genetics.evolve import Evolution
    from subsume.genetics.parallel import InProcess
    from subsume.genetics.prepare import prepare
    from subsume.genetics.schedule import stage_scenarios
    from subsume.genetics.scoring import evaluate_words
    from subsume.sim.control import StackController
    from subsume.sim.episodes import run_episodes

    stack = ROOT / "examples/paper/stack.yaml"
    tmp = Path(tempfile.mkdtemp(prefix="bench-evolve-"))
    if quick:
        config = tmp / "quick.yaml"
        config.write_text(QUICK.format(world=ROOT / "examples/paper/world_evolve.yaml"))
        sample, process_sample = min(sample, 6), min(process_sample, 1)
    else:
        config = ROOT / "examples/paper/evolve.yaml"

    t = time.perf_counter()
    prep = prepare(stack, "avoider", config)
    t_prepare = time.perf_counter() - t
    # compiled kernels load from numba's cache (or compile, the first time on a machine): not the GA's cost
    t = time.perf_counter()
    _, sc0 = stage_scenarios(prep, 0, seed)
    run_episodes(
        StackController(prep.stack, {"avoider": np.zeros((1, prep.geometry.n_words), np.int64)}),
        prep.world,
        prep.robot,
        sc0.starts[:1],
        sc0.seeds[:1],
        max_steps=2,
    )
    t_warm = time.perf_counter() - t

    t = time.perf_counter()
    evo = Evolution(prep, seed, tmp / "run", InProcess(prep.config.chunk))
    res = evo.run()
    wall = time.perf_counter() - t
    tm = res.timing

    # references, on the last stage's scenarios and the final population's tables
    last = len(prep.config.stages) - 1
    world, sc = stage_scenarios(prep, last, seed)
    state, _ = load_checkpoint(tmp / "run" / "checkpoint.npz")
    pop_words = prep.encoding.decode(state.ga.population)
    rng = np.random.default_rng(0)
    pairs = [(int(rng.integers(len(pop_words))), int(rng.integers(sc.size))) for _ in range(sample)]
    t = time.perf_counter()
    alone = []
    for ind, k in pairs:
        ep = run_episodes(
            StackController(prep.stack, {"avoider": pop_words[ind : ind + 1]}),
            world,
            prep.robot,
            sc.starts[k : k + 1],
            sc.seeds[k : k + 1],
            max_steps=sc.max_steps,
            noise=sc.noise,
        )
        alone.append(int(ep.n_steps[0]))
    per_episode = (time.perf_counter() - t) / len(pairs)
    idx = np.array([k for _, k in pairs])
    together = run_episodes(
        StackController(prep.stack, {"avoider": pop_words[[i for i, _ in pairs]]}),
        world,
        prep.robot,
        sc.starts[idx],
        sc.seeds[idx],
        max_steps=sc.max_steps,
        noise=sc.noise,
    )
    # the batched cost of one generation: the final population on the last stage, timed afresh
    ctx = evo.schedule.context(last)
    t = time.perf_counter()
    batch = evaluate_words(ctx, pop_words)
    t_batch_gen = time.perf_counter() - t

    child = tmp / "child.py"
    child.write_text(CHILD)
    t = time.perf_counter()
    process_steps = []
    for ind, k in pairs[:process_sample]:
        job = tmp / f"job-{ind}-{k}.json"
        job.write_text(
            json.dumps(
                {
                    "stack": str(stack),
                    "layer": "avoider",
                    "config": str(config),
                    "stage": last,
                    "seed": seed,
                    "scenario": k,
                    "words": pop_words[ind].tolist(),
                }
            )
        )
        subprocess.run(
            [sys.executable, str(child), str(job), str(job.with_suffix(".out"))],
            check=True,
            cwd=ROOT,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
        )
        process_steps.append(int(json.loads(job.with_suffix(".out").read_text())["steps"]))
    per_process = (time.perf_counter() - t) / max(process_sample, 1)
    return EvolveFigures(
        name=prep.config.name,
        quick=quick,
        population=prep.config.ga.population,
        generations=res.generations,
        stages=tuple((s.name, s.generations) for s in prep.config.stages),
        prepare_s=t_prepare,
        warm_s=t_warm,
        wall_s=wall,
        sim_s=tm.sim_seconds,
        fitness_s=tm.fitness_seconds,
        ga_s=wall - tm.sim_seconds - tm.fitness_seconds,
        episodes=tm.episodes,
        robot_steps=tm.robot_steps,
        best_fitness=res.best_fitness,
        best_reached=res.terms["reached"],
        generation_tables=len(pop_words),
        generation_scenarios=sc.size,
        batched_s=t_batch_gen,
        batched_robot_steps=batch.robot_steps,
        batched_sim_s=batch.sim_seconds,
        batched_fitness=batch.fitness,
        final_fitness=state.ga.fitness,
        per_episode_s=per_episode,
        sampled=len(pairs),
        sample_steps_alone=tuple(alone),
        sample_steps_batched=tuple(int(x) for x in together.n_steps),
        per_process_s=per_process,
        process_sampled=process_sample,
        process_steps=tuple(process_steps),
        dask=dask_generation(dask, ctx, pop_words) if dask else None,
    )


def report(f: EvolveFigures) -> None:
    """The figures as the benchmark prints them."""
    print(
        f"paper GA experiment{' (quick)' if f.quick else ''}: {f.name}, population {f.population}, "
        f"{f.generations} generations, stages " + ", ".join(f"{n} ({g})" for n, g in f.stages)
    )
    wall = f.wall_s
    print(f"  prepare (load files)            {f.prepare_s:7.2f} s")
    print(f"  kernel warm-up (numba cache)     {f.warm_s:7.2f} s")
    print(f"  evolution wall time              {wall:7.2f} s   floor <= 60 s: {'OK' if wall <= 60 else 'MISSED'}")
    print(f"    simulation                     {f.sim_s:7.2f} s  ({100 * f.sim_s / wall:4.1f}%)")
    print(f"    fitness (terms, Path)          {f.fitness_s:7.2f} s  ({100 * f.fitness_s / wall:4.1f}%)")
    print(f"    GA bookkeeping + checkpoints   {f.ga_s:7.2f} s  ({100 * f.ga_s / wall:4.1f}%)")
    print(
        f"  episodes simulated {f.episodes}, robot-steps {f.robot_steps}, "
        f"{f.robot_steps / max(f.sim_s, 1e-9):,.0f} robot-steps/s in simulation"
    )
    print(f"  best: fitness {f.best_fitness:.4f}, reached {f.best_reached:.0%} of the last stage's scenarios")
    gen_episodes = f.generation_tables * f.generation_scenarios
    print(
        f"one generation of the last stage ({f.generation_tables} tables x {f.generation_scenarios} scenarios "
        f"= {gen_episodes} episodes):"
    )
    print(
        f"  batched (this project)           {f.batched_s:9.2f} s   "
        f"({f.batched_robot_steps / max(f.batched_sim_s, 1e-9):,.0f} robot-steps/s)"
    )
    print(
        f"  per-episode run_episodes (B=1)   {f.per_episode_s * gen_episodes:9.2f} s   (sampled {f.sampled} "
        f"episodes)  ratio {f.episode_ratio:6.1f}x"
    )
    print(
        f"  process per episode + files      {f.per_process_s * gen_episodes:9.2f} s   (sampled "
        f"{f.process_sampled})  ratio {f.process_ratio:6.1f}x"
    )
    print(
        f"  whole experiment as process-per-episode: ~{f.per_process_s * f.episodes / 60:.1f} min vs {wall:.1f} s "
        "batched"
    )
    d = f.dask
    if d is not None:
        print(f"  Dask, {d.workers} workers ({d.where}): cluster up {d.up_s:6.2f} s")
        print(
            f"    first generation (ships the context) {d.first_s:9.2f} s   ratio vs in-process "
            f"{d.first_s / f.batched_s:6.2f}x"
        )
        print(
            f"    next generation                      {d.warm_s:9.2f} s   ratio vs in-process "
            f"{d.warm_s / f.batched_s:6.2f}x  ({d.robot_steps:,} robot-steps)"
        )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a tiny run")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sample", type=int, default=40, help="episodes sampled for the per-episode reference")
    ap.add_argument("--process-sample", type=int, default=3, help="episodes run as separate processes")
    ap.add_argument(
        "--dask",
        metavar="local|tcp://HOST:PORT",
        default="local",
        help="the Dask cluster for the one-generation comparison (default: 2 local worker processes)",
    )
    ap.add_argument("--no-dask", action="store_true", help="skip the Dask comparison")
    args = ap.parse_args()
    dask = None if args.no_dask else args.dask
    report(measure(args.quick, args.seed, args.sample, args.process_sample, dask))
    return 0


def dask_generation(address: str, ctx: Context, words: np.ndarray) -> DaskFigures | None:
    """The same generation on a 2-worker Dask cluster: first (shipping the context, warm-up), then warm."""
    try:
        import distributed  # noqa: F401 - only whether the [dask] extra is there

        from subsume.genetics.dask_backend import DaskBackend
    except ImportError:  # pragma: no cover - the [dask] extra is not installed
        print("  dask: not installed (pip install 'subsume-afsm[dask]')")
        return None
    t = time.perf_counter()
    backend = DaskBackend(address, workers=2)
    t_up = time.perf_counter() - t
    try:
        t = time.perf_counter()
        backend.set_context(ctx)
        backend.evaluate(words)
        t_first = time.perf_counter() - t
        t = time.perf_counter()
        res = backend.evaluate(words)
        t_warm = time.perf_counter() - t
        n = backend.n_workers
    finally:
        backend.close()
    return DaskFigures(
        workers=n,
        where="2 local worker processes" if address == "local" else address,
        up_s=t_up,
        first_s=t_first,
        warm_s=t_warm,
        robot_steps=res.robot_steps,
        fitness=res.fitness,
    )


if __name__ == "__main__":
    sys.exit(main())
