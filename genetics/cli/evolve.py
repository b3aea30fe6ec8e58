"""``subsume evolve``: the arguments as an :class:`~subsume.genetics.service.EvolveRequest`, the
run's progress and outcome printed."""

from __future__ import annotations

import argparse
import signal
import sys
from typing import TYPE_CHECKING, Any

from subsume.cli import args as types
from subsume.cli.args import Subcommands
from subsume.errors import UserError

if TYPE_CHECKING:
    from subsume.genetics.service import EvolveRequest, Outcome, Plan

__all__ = ["cmd_evolve", "register_evolve", "request_from"]


def register_evolve(sub: Subcommands) -> None:
    """Add ``evolve`` to the ``subsume`` parser."""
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
    p.add_argument(
        "-o",
        "--out",
        metavar="RUN_DIR",
        help="the run directory (a directory; needed unless --resume names one: nothing is written where it was "
        "not asked for)",
    )
    p.add_argument("--resume", metavar="RUN_DIR", help="continue an interrupted run from its last checkpoint")
    p.add_argument(
        "--fresh",
        action="store_true",
        help="start afresh in a run directory that holds a run (its state is cleared once every input "
        "is checked; default: refuse)",
    )
    p.add_argument("--workers", type=types.workers, default=0, help="local worker processes (default: in-process)")
    p.add_argument("--dask", metavar="local|tcp://HOST:PORT", help="evaluate on a Dask distributed cluster")
    p.add_argument(
        "--write",
        nargs="?",
        const=True,
        default=None,
        metavar="STACK_OUT",
        help="write the evolved layer into the layer library and a stack pointed at it: STACK_OUT, "
        "default <stack>_evolved.yaml beside the input stack (never over the input stack)",
    )
    p.add_argument(
        "--layers-dir",
        help="with --write: where <layer>_evolved.yaml goes (default: beside the layer's current file)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="with --write: replace files an earlier evolve --write wrote (default: refuse; a file evolve "
        "did not write is never replaced)",
    )
    p.add_argument(
        "--trials",
        type=types.trials_or_zero,
        default=100,
        help="noisy trials to evaluate the champion on (0: skip; default 100)",
    )
    p.add_argument("--no-pictures", action="store_true", help="skip fitness.png, paths.png and best.rrd")
    p.add_argument("--quiet", action="store_true", help="no per-generation progress")
    p.set_defaults(func=cmd_evolve, extras=("sim",))


def request_from(args: argparse.Namespace) -> EvolveRequest:
    """The request the arguments make; a flag that would do nothing in this combination is an error."""
    from subsume.genetics.service import EvolveRequest

    if args.write is None:
        for flag, given in (("--force", args.force), ("--layers-dir", args.layers_dir is not None)):
            if given:
                raise UserError(f"{flag} only applies with --write")
    if not args.resume and not args.out:
        raise UserError("give -o RUN_DIR, the run directory to write (or --resume RUN_DIR)")
    if args.resume and (args.fresh or args.out):
        raise UserError(
            f"{'--fresh' if args.fresh else '--out'} does not apply with --resume (the run keeps its directory)"
        )
    return EvolveRequest(
        stack=args.stack,
        layer=args.layer,
        config=args.config,
        seed=args.seed,
        out=args.out,
        resume=args.resume,
        fresh=args.fresh,
        workers=args.workers,
        dask=args.dask,
        write=args.write is not None,
        write_to=None if args.write in (None, True) else args.write,
        layers_dir=args.layers_dir,
        force=args.force,
        trials=args.trials,
        pictures=not args.no_pictures,
    )


def _sigterm_as_exit() -> None:
    # a terminated run unwinds (closing worker pools and Dask clusters); the checkpoint is already safe
    def handler(signum: int, frame: Any) -> None:
        raise SystemExit(128 + signum)

    signal.signal(signal.SIGTERM, handler)


def cmd_evolve(args: argparse.Namespace) -> int:
    from subsume.cli.console import console as make_console
    from subsume.cli.outputs import require_viz
    from subsume.genetics.service import evolve, resume_command

    request = request_from(args)
    if request.pictures:
        require_viz("evolve's pictures (fitness.png, paths.png, best.rrd; --no-pictures leaves them out)")
    console = make_console()
    show = _Show(console, args.quiet)
    _sigterm_as_exit()
    try:
        outcome = evolve(request, on_generation=show.generation, on_start=show.start)
    except KeyboardInterrupt:
        show.stop()
        if show.plan is None:
            raise
        print(
            f"interrupted: the run stopped after its last finished generation; continue it with:\n"
            f"  {resume_command(request, show.plan.run_dir)}",
            file=sys.stderr,
        )
        return 130
    finally:
        show.stop()
    if not args.quiet:
        _print_outcome(console, outcome)
    return 0


class _Show:
    """The run's header, one line per generation, and a progress bar on a terminal."""

    def __init__(self, console: Any, quiet: bool):
        self.console, self.quiet = console, quiet
        self.plan: Plan | None = None
        self.bar: Any = None
        self.task: Any = None

    def start(self, plan: Plan) -> None:
        self.plan = plan
        prep, cfg, c = plan.prep, plan.prep.config, self.console
        if plan.took_over and not self.quiet:
            print(
                f"note: {plan.run_dir}: the last run here ({plan.took_over}) ended without releasing it; "
                "taking it over",
                file=sys.stderr,
            )
        if self.quiet:
            return
        c.print(f"[bold]evolve[/] layer [cyan]{prep.layer}[/] of {prep.base.name}: {prep.geometry.describe()}")
        c.print(
            f"  chromosome {prep.encoding.describe()}; GA {cfg.ga.selection}, N={cfg.ga.population}, "
            f"Pc={cfg.ga.crossover}, Pm={cfg.ga.mutation}; seed {plan.seed}; run {plan.run_dir}"
        )
        c.print("  stages: " + ", ".join(f"{s.name} ({s.generations} gen)" for s in cfg.stages))
        if plan.resumed is not None:
            if plan.resumed.done:
                c.print("  the run had finished: writing its outputs again")
            else:
                c.print(
                    f"  resuming: stage {cfg.stages[plan.resumed.stage].name}, "
                    f"after generation {plan.resumed.ga.generation}"
                )
        if c.is_terminal:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            self.bar = Progress(
                TextColumn("[bold]{task.description}"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("{task.fields[fit]}"),
                TimeElapsedColumn(),
                console=c,
                transient=True,
            )
            self.task = self.bar.add_task("generations", total=cfg.total_generations, fit="")
            self.bar.start()

    def generation(self, row: Any) -> None:
        if self.quiet:
            return
        if self.bar is not None:
            self.bar.update(self.task, completed=row.total_generation, fit=f"best {row.best:.3f}  mean {row.mean:.3f}")
        validation = (
            f"  validation {row.validation:.4f} ({row.validation_reached:.0%})" if row.validation is not None else ""
        )
        self.console.print(
            f"  [dim]{row.stage_name:>10}[/] gen {row.generation:>3}  best [bold]{row.best:.4f}[/]"
            f"  mean {row.mean:.4f}  worst {row.worst:.4f}  div {row.diversity:.3f}"
            f"  best reached {row.best_reached:.0%}{validation}  new {row.new_evaluations:>3}  {row.wall_s:.2f}s"
        )

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()
            self.bar = None


def _print_outcome(c: Any, outcome: Outcome) -> None:
    from subsume.genetics.cli.evaluate import rich_table

    r, plan = outcome.result, outcome.plan
    layer = plan.prep.layer
    c.print(
        f"best fitness {r.best_fitness:.4f} after {r.generations} generations "
        f"({r.wall_seconds:.1f} s; simulation {r.timing.sim_seconds:.1f} s, fitness "
        f"{r.timing.fitness_seconds:.1f} s this session)"
    )
    c.print(f"layer written to {plan.run_dir / 'layers' / (layer + '.yaml')}; stack {plan.run_dir / 'stack.yaml'}")
    if r.validation:
        v = r.validation
        c.print(
            f"champion: generation {v.total_generation} by the validation set (score "
            f"{v.score:.4f}, reached {v.terms['reached']:.0%} of its scenarios)"
        )
    if r.effective_states is not None:
        c.print(
            f"effective states of the champion: {r.effective_states} of {r.layer.n_states} "
            f"(reachable, inequivalent: subsume table --minimise)"
        )
    if outcome.evaluation is not None:
        t = outcome.evaluation
        where = f"{len(t.cases)} validation worlds" if outcome.evaluated_on == "validation" else "the run's world"
        c.print(f"the champion on {t.trials} noisy trials per world in {where}:")
        c.print(rich_table(t))
    if outcome.written is not None:
        c.print(f"wrote {outcome.written.layer} and {outcome.written.stack} (pointed at it)")
