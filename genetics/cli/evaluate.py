"""``subsume evaluate``: stacks and baselines on the same noisy trials, in one world or across many
(:func:`subsume.sim.evaluation.evaluate`), printed as a table or JSON."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from subsume.cli import args as types
from subsume.cli.args import Subcommands
from subsume.errors import UserError

if TYPE_CHECKING:
    from subsume.sim.evaluation import Entry, Table

__all__ = ["MD_MARK", "cmd_evaluate", "register_evaluate", "rich_table"]


def register_evaluate(sub: Subcommands) -> None:
    """Add ``evaluate`` to the ``subsume`` parser."""
    e = sub.add_parser(
        "evaluate",
        help="success rate (95%% CI), steps, hits, backward moves of stacks",
        description="Run each stack on the same noisy trials and print success rate with a "
        "95% Wilson interval, mean steps, hits and backward moves.",
    )
    e.add_argument("stacks", nargs="*", help="stack files (each a row; none with --baseline alone)")
    e.add_argument("--world", help="world file")
    e.add_argument(
        "--worlds",
        action="append",
        default=[],
        metavar="DIR|GLOB",
        help="evaluate across many worlds: a folder or glob of world files (repeatable); "
        "--trials is then per world, and rates are broken down per family",
    )
    e.add_argument(
        "--goal", nargs=2, type=types.finite_float, metavar=("X", "Y"), help="the goal, for worlds without one (.wrl)"
    )
    e.add_argument(
        "--baseline",
        action="append",
        default=[],
        metavar="potential-fields[+map]",
        help="also run a potential-field controller on the same trials (repeatable)",
    )
    e.add_argument(
        "--perturb",
        metavar="noise=2x,advance=+10%,...",
        help="run every row on a perturbed robot: noise, advance, turn (Nx or ±P%%), max_range, "
        "threshold (a number, Nx or ±P%%)",
    )
    e.add_argument("--trials", type=types.trials, default=100, help="noisy trials per world (default 100)")
    e.add_argument("--seed", type=types.seed, default=0, help="the trials' seed (default 0)")
    e.add_argument("--noise", choices=("on", "off"), default="on", help="sensor and motion noise (default on)")
    e.add_argument("--max-steps", type=types.steps, default=200, help="ticks per trial at most (default 200)")
    e.add_argument("--robot", help="robot preset or file for every stack (default: each stack's robot:, else paper)")
    e.add_argument(
        "--random",
        metavar="LAYER",
        action="append",
        default=[],
        help="also run the last stack with LAYER given a uniformly random table (repeatable)",
    )
    e.add_argument("--starts", help="start poses 'x,y,theta;x,y,theta' instead of the world's")
    e.add_argument("--json", action="store_true", help="print JSON instead of a table")
    e.add_argument("--save", metavar="FILE.json", help="also write the results as JSON (and FILE.md as a table)")
    e.add_argument("--force", action="store_true", help="with --save: replace a FILE.md that evaluate did not write")
    e.set_defaults(func=cmd_evaluate, extras=("sim",))


def _parse_starts(text: str) -> Any:
    import numpy as np

    from subsume.yamlio import SpecError

    try:
        rows = [[float(x) for x in part.split(",")] for part in text.split(";") if part.strip()]
        if not rows or any(len(r) != 3 for r in rows) or not np.isfinite(rows).all():
            raise ValueError
    except ValueError:
        raise SpecError("--starts must be 'x,y,theta;x,y,theta' with finite numbers", key="--starts") from None
    return np.array(rows)


def cmd_evaluate(args: argparse.Namespace) -> int:
    from subsume.atomic import atomic_write_many
    from subsume.cli.console import console, progress_bar
    from subsume.genetics.sets_config import world_files
    from subsume.sim.evaluation import evaluate, load_cases, markdown

    if not args.stacks and not args.baseline:
        raise UserError("evaluate needs stack files (or --baseline NAME)")
    if bool(args.world) == bool(args.worlds):
        raise UserError("evaluate needs --world FILE or --worlds DIR|GLOB (one of them)")
    if args.force and not args.save:
        raise UserError("--force only applies with --save")
    if args.perturb:
        from subsume.sim.evaluation import parse_perturb

        parse_perturb(args.perturb)  # said before anything is loaded
    paths = world_files(args.worlds, Path.cwd()) if args.worlds else [str(Path(args.world).resolve())]
    if not paths:
        raise UserError(f"--worlds {' '.join(args.worlds)}: no world files found")
    save = _save_targets(args.save, args.force) if args.save else None
    entries = _entries(args)
    types.check_budget(
        args.trials * len(paths) * len(entries), args.max_steps, "--trials x worlds x --max-steps over every row"
    )
    starts = _parse_starts(args.starts) if args.starts else None
    cases = load_cases(paths, args.goal, starts, entries[0].robot.diameter)
    with progress_bar() as report:
        table = evaluate(
            cases,
            entries,
            args.trials,
            seed=args.seed,
            noise=args.noise == "on",
            max_steps=args.max_steps,
            perturb=args.perturb,
            progress=lambda what, t, k: report(f"{what}: {args.trials} trials, ticks", t, k),
        )
    doc = table.as_dict()
    if save:
        json_path, md_path = save
        # both or neither: a failed write leaves the old pair, never a new JSON beside an old table
        atomic_write_many(
            {
                json_path: json.dumps(doc, indent=2, allow_nan=False) + "\n",
                md_path: f"{MD_MARK}{json_path.name} -->\n" + markdown(table) + "\n",
            },
            make_parents=False,
        )
    if args.json:
        print(json.dumps(doc, indent=2, allow_nan=False))
        return 0
    con = console()
    where = args.world if len(cases) == 1 else f"{len(cases)} worlds"
    con.print(
        f"{args.trials} trials {'in' if len(cases) == 1 else 'per world in'} {where} (noise {args.noise}, seed "
        f"{args.seed}, at most {args.max_steps} steps{', perturbed ' + args.perturb if args.perturb else ''}); "
        "rate = reached the goal tolerance, 95% Wilson interval"
        + ("; last columns: rate per family" if len(table.families) > 1 else "")
    )
    con.print(rich_table(table))
    return 0


def rich_table(table: Table) -> Any:
    """The evaluation as a rich Table (one row per entry)."""
    from rich.table import Table as RichTable

    from subsume.sim.evaluation import cells

    head, rows = cells(table)
    t = RichTable(show_header=True, header_style="bold")
    for i, col in enumerate(head):
        t.add_column(col, justify="left" if i == 0 else "right")
    for r in rows:
        t.add_row(*r)
    return t


def _entries(args: argparse.Namespace) -> list[Entry]:
    """One entry per stack file, per --random table of the last one, and per --baseline."""
    from subsume.genetics.encoding import random_layer
    from subsume.sim.baselines import BASELINES
    from subsume.sim.evaluation import Entry
    from subsume.sim.robot import resolve_robot
    from subsume.stack_spec import load_stack
    from subsume.yamlio import SpecError

    names = [b.strip() for item in args.baseline for b in item.split(",") if b.strip()]
    for b in names:
        if b not in BASELINES:
            raise UserError(f"--baseline {b}: one of {', '.join(BASELINES)}")
    entries: list[Entry] = []
    for path, name in zip(args.stacks, _short_names(args.stacks) if args.stacks else []):
        stack = load_stack(path)
        entries.append(Entry(name=name, robot=resolve_robot(flag=args.robot, stack=stack)[0], stack=stack))
    for layer in args.random:
        if not entries:
            raise SpecError("--random needs a stack", key="--random")
        last = entries[-1]
        assert last.stack is not None
        if layer not in last.stack.layers:
            raise SpecError(f"--random: the stack has no layer {layer!r}", args.stacks[-1], key="--random")
        table = random_layer(last.stack.layers[layer], args.seed)
        entries.append(Entry(name=f"random {layer} table", robot=last.robot, stack=last.stack.with_layer(layer, table)))
    robot = entries[0].robot if entries else resolve_robot(flag=args.robot)[0]
    entries += [Entry(name=b, robot=robot, baseline=b) for b in names]
    return entries


# first line of the table evaluate derives from --save: a FILE.md without it is the user's, not ours
MD_MARK = "<!-- written by subsume evaluate beside "


def _save_targets(save: str, force: bool) -> tuple[Path, Path]:
    """The JSON a user named and the table derived beside it; refused before any trial is run."""
    from subsume.errors import UserError

    json_path = Path(save)
    if json_path.suffix.lower() != ".json":
        raise UserError(f"--save {save}: name a .json file (the table goes beside it as .md)")
    md_path = json_path.with_suffix(".md")
    if md_path.is_dir() or json_path.is_dir():
        raise UserError(f"--save {save}: {md_path if md_path.is_dir() else json_path} is a directory")
    if md_path.exists() and not force:
        try:
            ours = md_path.read_text(encoding="utf-8", errors="replace")[: len(MD_MARK)] == MD_MARK
        except OSError:
            ours = False
        if not ours:
            raise UserError(
                f"--save {save}: {md_path} exists and evaluate did not write it; "
                "pass --force to replace it, or save elsewhere"
            )
    if not json_path.parent.is_dir():
        raise UserError(f"--save {save}: the directory {json_path.parent} does not exist")
    return json_path, md_path


def _short_names(paths: list[str]) -> list[str]:
    """Names that tell the stacks apart: the shortest tail of each path that is unique."""
    parts = [Path(p).resolve().parts for p in paths]
    for k in range(1, max(len(p) for p in parts) + 1):
        names = [os.path.join(*p[-k:]) for p in parts]
        if len(set(names)) == len(names):
            return names
    return list(paths)
