"""``subsume evolve`` (and, through :mod:`subsume.genetics.evaluate_cmd`, ``subsume evaluate``)."""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path
from typing import Any

from subsume.cli import args as types


def register(sub: Any) -> None:
    p = sub.add_parser(
        "evolve",
        help="evolve one layer of a stack with the GA (others frozen)",
        description="Evolve one layer's table with the GA while every other layer stays frozen. "
        "Writes a run directory with history, checkpoints, the evolved layer, "
        "a fitness curve, the best paths and a rerun recording.",
    )
    p.add_argument("stack", nargs="?", help="the stack file (optional with --resume)")
    p.add_argument("--layer", help="the layer to evolve")
    p.add_argument("--config", help="the evolve config (YAML)")
    p.add_argument("--seed", type=types.seed, default=None, help="run seed (default: the config's seed, else 1)")
    p.add_argument("--out", help="run directory (default: runs/NAME-LAYER-seedSEED)")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue an interrupted run from its last checkpoint")
    p.add_argument("--force", action="store_true", help="start afresh even if the run directory has a checkpoint")
    p.add_argument("--workers", type=types.workers, default=0, help="local worker processes (default: in-process)")
    p.add_argument("--dask", metavar="local|tcp://HOST:PORT", help="evaluate on a Dask distributed cluster")
    p.add_argument(
        "--write",
        nargs="?",
        const=True,
        default=None,
        metavar="STACK_OUT",
        help="write the evolved layer into the layer library and point the stack file at it "
        "(in place, or a new stack file STACK_OUT)",
    )
    p.add_argument("--layers-dir", help="with --write: where the layer file goes (default: beside the current one)")
    p.add_argument(
        "--trials", type=types.trials_or_zero, default=100, help="noisy trials to evaluate the best on (0: skip)"
    )
    p.add_argument("--no-pictures", action="store_true", help="skip fitness.png, paths.png and best.rrd")
    p.add_argument("--quiet", action="store_true", help="no per-generation progress")
    p.set_defaults(func=cmd_evolve, extras=("sim", "viz"))

    from subsume.genetics.evaluate_cmd import register_evaluate

    register_evaluate(sub)


def _console() -> Any:
    import shutil

    from rich.console import Console

    # piped output (logs, CI) gets a width that fits a generation line instead of rich's 80
    width = None if sys.stdout.isatty() else max(120, shutil.get_terminal_size((120, 24)).columns)
    return Console(stderr=False, highlight=False, width=width)


def _sigterm_as_exit() -> None:
    # a terminated run unwinds (closing worker pools and Dask clusters); the checkpoint is already safe
    def handler(signum: int, frame: Any) -> None:
        raise SystemExit(128 + signum)

    signal.signal(signal.SIGTERM, handler)


def cmd_evolve(args: argparse.Namespace) -> int:
    from subsume.genetics.rundir import RunLock

    locks: list[RunLock] = []

    def hold(run_dir: Path) -> None:
        # before any file of the run directory is read for a decision or touched; released on any exit
        lock = RunLock(run_dir).acquire()
        locks.append(lock)
        if lock.took_over and not args.quiet:
            print(
                f"note: {run_dir}: the last run here ({lock.took_over}) ended without releasing it; taking it over",
                file=sys.stderr,
            )

    try:
        return _evolve(args, hold)
    finally:
        for lock in locks:
            lock.release()


def _evolve(args: argparse.Namespace, hold: Any) -> int:
    import yaml

    from subsume.genetics.config import load_config
    from subsume.genetics.evolve import Evolution, prepare
    from subsume.genetics.outputs import (
        plot_fitness,
        show_best,
        write_into_stack,
        write_targets,
    )
    from subsume.genetics.parallel import make_backend
    from subsume.genetics.rundir import RunDir
    from subsume.yamlio import SpecError

    resume_dir = Path(args.resume) if args.resume else None
    if resume_dir is not None:
        if not resume_dir.is_dir():
            raise SpecError("not a run directory", str(resume_dir), key="--resume")
        hold(resume_dir)
        info_path = resume_dir / "run.yaml"
        if not info_path.exists():
            raise SpecError("not a run directory (no run.yaml)", str(resume_dir), key="--resume")
        info = yaml.safe_load(info_path.read_text())
        stack_path = args.stack or info["stack"]
        layer = args.layer or info["layer"]
        config_path = args.config or info["config"]
        seed = info["seed"] if args.seed is None else args.seed
        if layer != info["layer"] or seed != info["seed"]:
            raise SpecError(f"the run evolved layer {info['layer']} with seed {info['seed']}", str(info_path))
        run_dir = resume_dir
    else:
        if not args.stack or not args.layer or not args.config:
            raise SpecError("evolve needs STACK, --layer and --config (or --resume RUN_DIR)", key="evolve")
        stack_path, layer, config_path = args.stack, args.layer, args.config
        seed = None
        run_dir = None
    config = load_config(config_path)
    if seed is None:
        seed = args.seed if args.seed is not None else (config.seed if config.seed is not None else 1)
    if run_dir is None:
        run_dir = Path(args.out) if args.out else Path("runs") / f"{config.name}-{layer}-seed{seed}"
        if run_dir.exists() and not run_dir.is_dir():
            raise SpecError("is a file; --out names a run directory", str(run_dir), key="--out")
        hold(run_dir)
        if RunDir(run_dir).holds_run() and not args.force:
            raise SpecError(
                "the run directory already holds a run: continue it with --resume, or pass --force "
                "to start afresh (or --out elsewhere)",
                str(run_dir),
                key="--out",
            )
        if args.force:
            RunDir(run_dir).clear()
    prep = prepare(stack_path, layer, config)
    if args.write:
        # refused now, not after the run: the layer library file may be another stack's
        target, _ = write_targets(prep, stack_path, args.layers_dir, None if args.write is True else args.write)
        if target.exists() and not args.force:
            raise SpecError(
                f"--write would replace {target}, which exists (another stack may use it): pass --force "
                "to replace it, or --layers-dir to write it elsewhere",
                str(target),
                key="--write",
            )
    console = _console()
    _sigterm_as_exit()

    if not args.quiet:
        console.print(f"[bold]evolve[/] layer [cyan]{layer}[/] of {prep.base.name}: {prep.geometry.describe()}")
        console.print(
            f"  chromosome {prep.encoding.describe()}; GA {config.ga.selection}, N={config.ga.population}, "
            f"Pc={config.ga.crossover}, Pm={config.ga.mutation}; seed {seed}; run {run_dir}"
        )
        console.print("  stages: " + ", ".join(f"{s.name} ({s.generations} gen)" for s in config.stages))

    bar = None
    if console.is_terminal and not args.quiet:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
        )

        bar = Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[fit]}"),
            TimeElapsedColumn(),
            console=console,
            transient=True,
        )
        task = bar.add_task("generations", total=config.total_generations, fit="")

    def progress(row: dict) -> None:
        if args.quiet:
            return
        if bar is not None:
            bar.update(task, completed=row["total_generation"], fit=f"best {row['best']:.3f}  mean {row['mean']:.3f}")
        console.print(
            f"  [dim]{row['stage_name']:>10}[/] gen {row['generation']:>3}  best [bold]{row['best']:.4f}[/]"
            f"  mean {row['mean']:.4f}  worst {row['worst']:.4f}  div {row['diversity']:.3f}"
            f"  best reached {row['best_reached']:.0%}"
            + (
                f"  validation {row['validation']:.4f} ({row['validation_reached']:.0%})"
                if row.get("validation") not in (None, "")
                else ""
            )
            + f"  new {row['new_evaluations']:>3}"
            f"  {row['wall_s']:.2f}s"
        )

    if resume_dir is not None and not args.quiet and (run_dir / "checkpoint.npz").exists():
        state, _ = RunDir(run_dir).load()
        if state.done:
            console.print("  the run had finished: writing its outputs again")
        else:
            console.print(
                f"  resuming: stage {config.stages[state.stage].name}, after generation {state.ga.generation}"
            )
    backend = make_backend(args.workers, args.dask, config.chunk)
    try:
        if bar is not None:
            bar.start()
        evo = Evolution(prep, seed, run_dir, backend, progress, stack_path, config_path)
        result = evo.run(resume=resume_dir is not None)
    finally:
        if bar is not None:
            bar.stop()
        backend.close()
    if not args.no_pictures:
        plot_fitness(run_dir / "fitness.png", result.history, f"{config.name}: layer {layer}, seed {seed}")
        show_best(prep, result, seed, png=run_dir / "paths.png", rrd=run_dir / "best.rrd")
    if not args.quiet:
        console.print(
            f"best fitness {result.best_fitness:.4f} after {result.generations} generations "
            f"({result.wall_seconds:.1f} s; simulation {result.timing.sim_seconds:.1f} s, fitness "
            f"{result.timing.fitness_seconds:.1f} s this session)"
        )
        console.print(f"layer written to {run_dir / 'layers' / (layer + '.yaml')}; stack {run_dir / 'stack.yaml'}")
        if result.validation:
            v = result.validation
            console.print(
                f"champion: generation {v['total_generation']} by the validation set (score "
                f"{v['score']:.4f}, reached {v['terms']['reached']:.0%} of its scenarios)"
            )
        if result.effective_states is not None:
            console.print(
                f"effective states of the champion: {result.effective_states} of {result.layer.n_states} "
                f"(reachable, inequivalent: subsume table --minimise)"
            )
    if args.trials > 0 and prep.training is not None and prep.training.validation_worlds():
        import numpy as np

        from subsume.genetics.worldeval import (
            WorldCase,
            evaluate_rows,
            family_name,
            format_rows,
        )

        # over many worlds the check is on the validation set (the run never trained on it)
        vworlds = prep.training.validation_worlds()
        cases = [
            WorldCase(w, w.source or w.name, family_name(w), np.asarray(w.starts, float).reshape(-1, 3))
            for w in vworlds
        ]
        per = max(1, round(args.trials / len(cases)))
        rows = evaluate_rows(
            [(f"evolved {layer}", result.stack, prep.robot, None)],
            cases,
            per,
            seed + 1,
            config.noise,
            config.stages[-1].max_steps,
        )
        console.print(f"{len(cases)} validation worlds x {per} trials:")
        console.print(format_rows(rows, cases))
        from subsume.yamlio import atomic_write

        atomic_write(run_dir / "evaluation.json", json.dumps([r.as_dict(cases) for r in rows], indent=2))
    elif args.trials > 0:
        from subsume.genetics.evaluate import evaluate_stacks, format_reports

        stage = config.stages[-1]
        reports = evaluate_stacks(
            [(f"evolved {layer}", result.stack, prep.robot)],
            prep.world,
            args.trials,
            seed=seed + 1,
            noise=config.noise,
            max_steps=stage.max_steps,
        )
        console.print(format_reports(reports))
        from subsume.yamlio import atomic_write

        atomic_write(run_dir / "evaluation.json", json.dumps([r.as_dict() for r in reports], indent=2))
    if args.write:
        out = None if args.write is True else args.write
        layer_path, stack_file = write_into_stack(prep, result, stack_path, args.layers_dir, out)
        console.print(f"wrote {layer_path} and pointed {stack_file} at it")
    return 0
