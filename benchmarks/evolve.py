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
Floor: the whole paper experiment <= 60 s.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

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
from subsume.genetics.evolve import prepare, stage_scenarios
from subsume.sim.episodes import run_episodes
args = json.load(open(sys.argv[1]))
prep = prepare(args["stack"], args["layer"], args["config"])
_, sc = stage_scenarios(prep, args["stage"], args["seed"])
i = args["scenario"]
ep = run_episodes(prep.stack, prep.world, prep.robot, sc.starts[i:i + 1], sc.seeds[i:i + 1],
                  max_steps=sc.max_steps, tables={args["layer"]: np.array([args["words"]])}, noise=sc.noise)
json.dump({"reached": bool(ep.reached[0]), "steps": int(ep.n_steps[0])}, open(sys.argv[2], "w"))
"""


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

    from subsume.genetics.evolve import Evolution, prepare, stage_scenarios
    from subsume.genetics.parallel import InProcess, evaluate_words
    from subsume.sim.episodes import run_episodes

    stack = ROOT / "examples/paper/stack.yaml"
    tmp = Path(tempfile.mkdtemp(prefix="bench-evolve-"))
    if args.quick:
        config = tmp / "quick.yaml"
        config.write_text(QUICK.format(world=ROOT / "examples/paper/world_evolve.yaml"))
        args.sample, args.process_sample = min(args.sample, 6), min(args.process_sample, 1)
    else:
        config = ROOT / "examples/paper/evolve.yaml"

    t = time.perf_counter()
    prep = prepare(stack, "avoider", config)
    t_prepare = time.perf_counter() - t
    # compiled kernels load from numba's cache (or compile, the first time on a machine): not the GA's cost
    t = time.perf_counter()
    _, sc0 = stage_scenarios(prep, 0, args.seed)
    run_episodes(
        prep.stack,
        prep.world,
        prep.robot,
        sc0.starts[:1],
        sc0.seeds[:1],
        max_steps=2,
        tables={"avoider": np.zeros((1, prep.geometry.n_words), np.int64)},
    )
    t_warm = time.perf_counter() - t

    t = time.perf_counter()
    evo = Evolution(prep, args.seed, tmp / "run", InProcess(prep.config.chunk))
    res = evo.run()
    wall = time.perf_counter() - t
    tm = res.timing
    ga = wall - tm.sim_seconds - tm.fitness_seconds
    episodes = tm.episodes

    # references, on the last stage's scenarios and the final population's tables
    last = len(prep.config.stages) - 1
    world, sc = stage_scenarios(prep, last, args.seed)
    pop_words = prep.encoding.decode(evo_population(tmp / "run"))
    rng = np.random.default_rng(0)
    pairs = [(int(rng.integers(len(pop_words))), int(rng.integers(sc.size))) for _ in range(args.sample)]
    t = time.perf_counter()
    steps_ref = 0
    for ind, k in pairs:
        ep = run_episodes(
            prep.stack,
            world,
            prep.robot,
            sc.starts[k : k + 1],
            sc.seeds[k : k + 1],
            max_steps=sc.max_steps,
            tables={"avoider": pop_words[ind : ind + 1]},
            noise=sc.noise,
        )
        steps_ref += int(ep.n_steps[0])
    per_episode = (time.perf_counter() - t) / len(pairs)
    # the batched cost of one generation: the final population on the last stage, timed afresh
    ctx = evo.schedule.context(last)
    t = time.perf_counter()
    batch = evaluate_words(ctx, pop_words)
    t_batch_gen = time.perf_counter() - t
    gen_episodes = len(pop_words) * sc.size

    child = tmp / "child.py"
    child.write_text(CHILD)
    t = time.perf_counter()
    for ind, k in pairs[: args.process_sample]:
        job = tmp / f"job-{ind}-{k}.json"
        job.write_text(
            json.dumps(
                {
                    "stack": str(stack),
                    "layer": "avoider",
                    "config": str(config),
                    "stage": last,
                    "seed": args.seed,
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
    per_process = (time.perf_counter() - t) / max(args.process_sample, 1)

    print(
        f"paper GA experiment{' (quick)' if args.quick else ''}: {prep.config.name}, population "
        f"{prep.config.ga.population}, {res.generations} generations, stages "
        + ", ".join(f"{s.name} ({s.generations})" for s in prep.config.stages)
    )
    print(f"  prepare (load files)            {t_prepare:7.2f} s")
    print(f"  kernel warm-up (numba cache)     {t_warm:7.2f} s")
    print(f"  evolution wall time              {wall:7.2f} s   floor <= 60 s: {'OK' if wall <= 60 else 'MISSED'}")
    print(f"    simulation                     {tm.sim_seconds:7.2f} s  ({100 * tm.sim_seconds / wall:4.1f}%)")
    print(f"    fitness (terms, Path)          {tm.fitness_seconds:7.2f} s  ({100 * tm.fitness_seconds / wall:4.1f}%)")
    print(f"    GA bookkeeping + checkpoints   {ga:7.2f} s  ({100 * ga / wall:4.1f}%)")
    print(
        f"  episodes simulated {episodes}, robot-steps {tm.robot_steps}, "
        f"{tm.robot_steps / max(tm.sim_seconds, 1e-9):,.0f} robot-steps/s in simulation"
    )
    print(f"  best: fitness {res.best_fitness:.4f}, reached {res.terms['reached']:.0%} of the last stage's scenarios")
    print(
        f"one generation of the last stage ({len(pop_words)} tables x {sc.size} scenarios = {gen_episodes} episodes):"
    )
    print(
        f"  batched (this project)           {t_batch_gen:9.2f} s   "
        f"({batch.robot_steps / max(batch.sim_seconds, 1e-9):,.0f} robot-steps/s)"
    )
    ref_gen = per_episode * gen_episodes
    proc_gen = per_process * gen_episodes
    print(
        f"  per-episode run_episodes (B=1)   {ref_gen:9.2f} s   (sampled {len(pairs)} episodes)  "
        f"ratio {ref_gen / t_batch_gen:6.1f}x"
    )
    print(
        f"  process per episode + files      {proc_gen:9.2f} s   (sampled {args.process_sample})  "
        f"ratio {proc_gen / t_batch_gen:6.1f}x"
    )
    print(f"  whole experiment as process-per-episode: ~{per_process * episodes / 60:.1f} min vs {wall:.1f} s batched")
    if not args.no_dask:
        dask_generation(args.dask, ctx, pop_words, t_batch_gen)
    return 0


def dask_generation(address: str, ctx, words: np.ndarray, t_local: float) -> None:
    """The same generation on a 2-worker Dask cluster: first (shipping the context, warm-up), then warm."""
    try:
        from subsume.genetics.parallel import DaskBackend
    except ImportError:  # pragma: no cover - the [dask] extra is not installed
        print("  dask: not installed (pip install 'subsume-afsm[dask]')")
        return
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
    where = "2 local worker processes" if address == "local" else address
    print(f"  Dask, {n} workers ({where}): cluster up {t_up:6.2f} s")
    print(f"    first generation (ships the context) {t_first:9.2f} s   ratio vs in-process {t_first / t_local:6.2f}x")
    print(
        f"    next generation                      {t_warm:9.2f} s   ratio vs in-process {t_warm / t_local:6.2f}x  "
        f"({res.robot_steps:,} robot-steps)"
    )


def evo_population(run_dir: Path) -> np.ndarray:
    from subsume.genetics.evolve import load_checkpoint

    state, _ = load_checkpoint(run_dir / "checkpoint.npz")
    return state.ga.population


if __name__ == "__main__":
    sys.exit(main())
