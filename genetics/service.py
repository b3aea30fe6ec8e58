"""``subsume evolve`` as a service: :func:`evolve` takes an :class:`EvolveRequest` and returns an
:class:`Outcome`; the command line only parses arguments into the request and prints.

Every input is checked before the run directory is changed: the config, the stack and layer,
the world(s) and robot, the ``--write`` targets and the extras the pictures need. Only then
does ``fresh`` clear an old run's state, so a refused run leaves the old directory as it was.
The run directory is locked for the whole call (:class:`~subsume.genetics.runlock.RunLock`).
"""

from __future__ import annotations

import json
import shlex
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from subsume.atomic import atomic_write
from subsume.errors import UserError, missing_extras
from subsume.genetics.checkpoint import HistoryRow, RunState
from subsume.genetics.config import load_config
from subsume.genetics.evolve import Evolution, EvolveResult
from subsume.genetics.outputs import WriteTargets, check_write_targets, write_into_stack, write_targets
from subsume.genetics.parallel import make_backend
from subsume.genetics.prepare import Prepared, prepare
from subsume.genetics.rundir import RunDir
from subsume.genetics.runlock import RunLock
from subsume.sim.evaluation import Case, Entry, Table, evaluate
from subsume.yamlio import SpecError

__all__ = ["EvolveRequest", "Outcome", "Plan", "evolve", "resume_command"]


@dataclass(frozen=True)
class EvolveRequest:
    """What ``subsume evolve`` was asked: a fresh run (stack, layer, config) or ``resume`` of one."""

    stack: str | None = None
    layer: str | None = None
    config: str | None = None
    seed: int | None = None  # default: the config's seed, else 1
    out: str | None = None  # the run directory (default runs/NAME-LAYER-seedSEED)
    resume: str | None = None  # a run directory to continue
    fresh: bool = False  # start afresh in a run directory that holds a run
    workers: int = 0
    dask: str | None = None
    write: bool = False  # write the evolved stack beside the input stack (or to write_to)
    write_to: str | None = None
    layers_dir: str | None = None
    force: bool = False  # --write may replace files that subsume evolve wrote before
    trials: int = 100  # noisy trials the champion is evaluated on (0: none)
    pictures: bool = True  # fitness.png, paths.png, best.rrd (the viz extra)


@dataclass(frozen=True)
class Plan:
    """A run about to start, every input checked: what it is and where it goes."""

    prep: Prepared
    seed: int
    run_dir: Path
    resumed: RunState | None = None  # the checkpoint a resume continues from
    took_over: str | None = None  # the holder of a lock the last run here left behind


@dataclass(frozen=True)
class Outcome:
    """A finished ``evolve``: the run, the champion's evaluation and what ``--write`` wrote."""

    plan: Plan
    result: EvolveResult
    evaluation: Table | None = None
    evaluated_on: str = ""  # "validation" (the validation set's worlds) or "world"
    written: WriteTargets | None = None
    pictures: tuple[Path, ...] = field(default_factory=tuple)


def resume_command(request: EvolveRequest, run_dir: Path) -> str:
    """The command that continues an interrupted run as it was asked for."""
    parts = ["subsume", "evolve", "--resume", str(run_dir)]
    if request.workers:
        parts += ["--workers", str(request.workers)]
    if request.dask:
        parts += ["--dask", request.dask]
    if request.trials != EvolveRequest.trials:
        parts += ["--trials", str(request.trials)]
    if not request.pictures:
        parts.append("--no-pictures")
    if request.write:
        parts += ["--write"] + ([request.write_to] if request.write_to else [])
    if request.layers_dir:
        parts += ["--layers-dir", request.layers_dir]
    if request.force:
        parts.append("--force")
    return shlex.join(parts)


def evolve(
    request: EvolveRequest,
    on_generation: Callable[[HistoryRow], None] | None = None,
    on_start: Callable[[Plan], None] | None = None,
) -> Outcome:
    """Run (or resume) one evolution; ``on_start`` sees the checked plan, ``on_generation`` each row."""
    if request.resume is None and not (request.stack and request.layer and request.config):
        raise SpecError("evolve needs STACK, --layer and --config (or --resume RUN_DIR)", key="evolve")
    if request.pictures and missing_extras(["viz"]):
        raise UserError(
            "the pictures (fitness.png, paths.png, best.rrd) need the 'viz' extra: "
            "pip install 'subsume-afsm[viz]', or pass --no-pictures"
        )
    lock: RunLock | None = None
    try:
        if request.resume is not None:
            run_dir = Path(request.resume)
            if not run_dir.is_dir():
                raise SpecError("not a run directory", str(run_dir), key="--resume")
            lock = RunLock(run_dir).acquire()
            stack_path, layer, config_path, seed = _resumed_inputs(request, run_dir)
            config = load_config(config_path)
        else:
            stack_path, layer, config_path = str(request.stack), str(request.layer), str(request.config)
            config = load_config(config_path)
            seed = request.seed if request.seed is not None else (config.seed if config.seed is not None else 1)
            run_dir = Path(request.out) if request.out else Path("runs") / f"{config.name}-{layer}-seed{seed}"
            if run_dir.exists() and not run_dir.is_dir():
                raise SpecError("is a file; --out names a run directory", str(run_dir), key="--out")
            lock = RunLock(run_dir).acquire()
            if RunDir(run_dir).holds_run() and not request.fresh:
                raise SpecError(
                    "the run directory already holds a run: continue it with --resume, or pass --fresh "
                    "to start afresh (or --out elsewhere)",
                    str(run_dir),
                    key="--out",
                )
        prep = prepare(stack_path, layer, config)
        targets = None
        if request.write:
            # refused now, not after the run: the layer library file may be another stack's
            targets = write_targets(prep, stack_path, request.layers_dir, request.write_to)
            check_write_targets(targets, stack_path, request.force)
        run = RunDir(run_dir)
        resumed = run.load()[0] if request.resume is not None and run.has_checkpoint() else None
        if request.fresh and request.resume is None:
            run.clear()  # every input is good: only now is the old run's state forgotten
        plan = Plan(prep=prep, seed=seed, run_dir=run_dir, resumed=resumed, took_over=lock.took_over)
        if on_start is not None:
            on_start(plan)
        backend = make_backend(request.workers, request.dask, config.chunk)
        try:
            evo = Evolution(prep, seed, run_dir, backend, on_generation, stack_path, config_path)
            result = evo.run(resume=request.resume is not None)
        finally:
            backend.close()
        pictures = _pictures(plan, result) if request.pictures else ()
        table, where = _evaluate(plan, result, request.trials)
        if targets is not None:
            write_into_stack(prep, result.layer, result.stack, run_dir.name, targets)
        return Outcome(
            plan=plan, result=result, evaluation=table, evaluated_on=where, written=targets, pictures=pictures
        )
    finally:
        if lock is not None:
            lock.release()


def _resumed_inputs(request: EvolveRequest, run_dir: Path) -> tuple[str, str, str, int]:
    """The stack, layer, config and seed of the run in ``run_dir`` (run.yaml), the request's where given."""
    info_path = run_dir / "run.yaml"
    if not info_path.exists():
        raise SpecError("not a run directory (no run.yaml)", str(run_dir), key="--resume")
    info = yaml.safe_load(info_path.read_text(encoding="utf-8"))
    layer = request.layer or info["layer"]
    seed = info["seed"] if request.seed is None else request.seed
    if layer != info["layer"] or seed != info["seed"]:
        raise SpecError(f"the run evolved layer {info['layer']} with seed {info['seed']}", str(info_path))
    return request.stack or info["stack"], layer, request.config or info["config"], seed


def _pictures(plan: Plan, result: EvolveResult) -> tuple[Path, ...]:
    from subsume.genetics.pictures import plot_fitness, show_best

    cfg, d = plan.prep.config, plan.run_dir
    plot_fitness(d / "fitness.png", result.history, f"{cfg.name}: layer {plan.prep.layer}, seed {plan.seed}")
    show_best(plan.prep, result.stack, plan.seed, png=d / "paths.png", rrd=d / "best.rrd")
    return d / "fitness.png", d / "paths.png", d / "best.rrd"


def _evaluate(plan: Plan, result: EvolveResult, trials: int) -> tuple[Table | None, str]:
    """The champion on fresh noisy trials: over the validation set's worlds (never trained on), else
    in the run's world; written to the run directory's evaluation.json."""
    if trials <= 0:
        return None, ""
    prep = plan.prep
    worlds = prep.training.validation_worlds() if prep.training is not None else []
    cases = [Case.of(w) for w in worlds] if worlds else [Case.of(prep.world)]
    per = max(1, round(trials / len(cases))) if worlds else trials
    table = evaluate(
        cases,
        [Entry(name=f"evolved {prep.layer}", robot=prep.robot, stack=result.stack)],
        per,
        seed=plan.seed + 1,
        noise=prep.config.noise,
        max_steps=prep.config.stages[-1].max_steps,
    )
    atomic_write(plan.run_dir / "evaluation.json", json.dumps(table.as_dict(), indent=2))
    return table, "validation" if worlds else "world"
