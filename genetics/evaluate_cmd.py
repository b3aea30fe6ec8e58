"""``subsume evaluate``: stacks on the same noisy trials, in one world or across many."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import Any

from subsume.cli import args as types

__all__ = ["cmd_evaluate", "register_evaluate"]


def register_evaluate(sub: Any) -> None:
    e = sub.add_parser(
        "evaluate",
        help="success rate (95%% CI), steps, hits, backward moves of stacks",
        description="Run each stack on the same noisy trials and print success rate with a "
        "95% Wilson interval, mean steps, hits and backward moves.",
    )
    e.add_argument("stacks", nargs="*", help="stack files")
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
    e.add_argument("--trials", type=types.trials, default=100)
    e.add_argument("--seed", type=types.seed, default=0)
    e.add_argument("--noise", choices=("on", "off"), default="on", help="sensor and motion noise (default on)")
    e.add_argument("--max-steps", type=types.steps, default=200)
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
    e.set_defaults(func=cmd_evaluate, extras=("sim", "viz"))


def _console() -> Any:
    from subsume.genetics.cli import _console as console

    return console()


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
    from subsume.errors import UserError
    from subsume.genetics.evaluate import evaluate_stacks, format_reports
    from subsume.sim.world_spec import load_world

    if not args.stacks and not args.baseline:
        raise UserError("evaluate needs stack files (or --baseline NAME)")
    if bool(args.world) == bool(args.worlds):
        raise UserError("evaluate needs --world FILE or --worlds DIR|GLOB (one of them)")
    if args.worlds or args.baseline or args.perturb or args.goal:
        return _evaluate_worlds(args)
    types.check_budget(
        args.trials * (len(args.stacks) + len(args.random)), args.max_steps, "--trials x --max-steps over every stack"
    )
    save = _save_targets(args.save, args.force) if args.save else None
    world = load_world(args.world)
    entries = [(name, stack, robot) for name, stack, robot, _ in _stack_entries(args)]
    starts = _parse_starts(args.starts) if args.starts else None
    from subsume.genetics.worldeval import load_cases

    load_cases([args.world], None, starts)  # a goal, and starts outside every obstacle: said plainly
    from subsume.viz.progress import progress_bar

    with progress_bar() as report:
        reports = evaluate_stacks(
            entries,
            world,
            args.trials,
            args.seed,
            args.noise == "on",
            args.max_steps,
            starts,
            progress=lambda name, t, k: report(f"{name}: {args.trials} trials, ticks", t, k),
        )
    if save:
        from subsume.genetics.evaluate import markdown_table
        from subsume.yamlio import atomic_write_many

        json_path, md_path = save
        # both or neither: a failed write leaves the old pair, never a new JSON beside an old table
        atomic_write_many(
            {
                json_path: json.dumps([r.as_dict() for r in reports], indent=2) + "\n",
                md_path: f"{MD_MARK}{json_path.name} -->\n" + markdown_table(reports) + "\n",
            },
            make_parents=False,
        )
    if args.json:
        print(json.dumps([r.as_dict() for r in reports], indent=2))
    else:
        console = _console()
        console.print(
            f"{args.trials} trials in {args.world} (noise {args.noise}, seed {args.seed}, "
            f"at most {args.max_steps} steps); rate = reached the goal tolerance; 95% Wilson interval"
        )
        console.print(format_reports(reports))
    return 0


def _evaluate_worlds(args: argparse.Namespace) -> int:
    """``evaluate --worlds``: every row on the same trials of every world, per family."""
    from subsume.errors import UserError
    from subsume.genetics.worldeval import (
        evaluate_rows,
        format_rows,
        load_cases,
        markdown_rows,
        parse_perturb,
    )
    from subsume.genetics.worldsets import world_files
    from subsume.sim.baselines import BASELINES
    from subsume.sim.robot import resolve_robot

    perturb = parse_perturb(args.perturb) if args.perturb else None
    names = [b.strip() for item in args.baseline for b in item.split(",") if b.strip()]
    for b in names:
        if b not in BASELINES:
            raise UserError(f"--baseline {b}: one of {', '.join(BASELINES)}")
    paths = world_files(args.worlds, Path.cwd()) if args.worlds else [str(Path(args.world).resolve())]
    if not paths:
        raise UserError(f"--worlds {' '.join(args.worlds)}: no world files found")
    save = _save_targets(args.save, args.force) if args.save else None
    entries = _stack_entries(args)
    robot = entries[0][2] if entries else resolve_robot(flag=args.robot)[0]
    entries += [(b, None, robot, b) for b in names]
    types.check_budget(
        args.trials * len(paths) * len(entries), args.max_steps, "--trials x worlds x --max-steps over every row"
    )
    starts = _parse_starts(args.starts) if args.starts else None
    cases = load_cases(paths, args.goal, starts, robot.diameter)
    from subsume.viz.progress import progress_bar

    with progress_bar() as report:
        rows = evaluate_rows(
            entries,
            cases,
            args.trials,
            args.seed,
            args.noise == "on",
            args.max_steps,
            perturb,
            progress=lambda name, t, k: report(f"{len(entries)} rows x {args.trials} trials, {name}", t, k),
        )
    doc = {
        "worlds": len(cases),
        "trials_per_world": args.trials,
        "seed": args.seed,
        "noise": args.noise,
        "max_steps": args.max_steps,
        "perturb": args.perturb or None,
        "families": {f: sum(c.family == f for c in cases) for f in sorted({c.family for c in cases})},
        "rows": [r.as_dict(cases) for r in rows],
    }
    if save:
        from subsume.yamlio import atomic_write_many

        json_path, md_path = save
        atomic_write_many(
            {
                json_path: json.dumps(doc, indent=2) + "\n",
                md_path: f"{MD_MARK}{json_path.name} -->\n" + markdown_rows(rows, cases) + "\n",
            },
            make_parents=False,
        )
    if args.json:
        print(json.dumps(doc, indent=2))
    else:
        console = _console()
        console.print(
            f"{len(cases)} worlds x {args.trials} trials (noise {args.noise}, seed {args.seed}, at most "
            f"{args.max_steps} steps{', perturbed ' + args.perturb if args.perturb else ''}); rate = "
            f"reached the goal tolerance, 95% Wilson interval; last columns: rate per family"
        )
        console.print(format_rows(rows, cases))
    return 0


def _stack_entries(args: argparse.Namespace) -> list:
    """(name, stack, robot, None) for each stack file, plus --random tables of the last one."""
    import numpy as np

    from subsume.genetics.encoding import Encoding
    from subsume.sim.robot import resolve_robot
    from subsume.stack_spec import load_stack
    from subsume.yamlio import SpecError

    entries: list = []
    for path, name in zip(args.stacks, _short_names(args.stacks) if args.stacks else []):
        stack = load_stack(path)
        entries.append((name, stack, resolve_robot(flag=args.robot, stack=stack)[0], None))
    for layer in args.random:
        if not entries:
            raise SpecError("--random needs a stack", key="--random")
        _, stack, robot, _ = entries[-1]
        if layer not in stack.layers:
            raise SpecError(f"--random: the stack has no layer {layer!r}", args.stacks[-1], key="--random")
        enc = Encoding(stack.layers[layer])
        rng = np.random.default_rng(np.random.SeedSequence([args.seed, 0x524E]))
        words = enc.decode(enc.random(rng, 1))[0]
        entries.append(
            (f"random {layer} table", stack.with_layer(layer, stack.layers[layer].with_words(words)), robot, None)
        )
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
