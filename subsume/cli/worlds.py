"""``subsume worlds generate|show``: seeded world families and a contact sheet of them."""

from __future__ import annotations

import argparse
import glob
import sys
from pathlib import Path

from subsume.cli import args as types
from subsume.cli.args import Subcommands
from subsume.errors import UserError


def register(sub: Subcommands) -> None:
    p = sub.add_parser(
        "worlds",
        help="generate world families; draw a contact sheet of worlds",
        description="Seeded world families (clutter, baffles, doors, rooms, u-trap, maze), each "
        "world checked solvable for the robot's diameter before it is written.",
    )
    ws = p.add_subparsers(dest="worlds_command", metavar="{generate,show}")
    g = ws.add_parser(
        "generate",
        help="write N seeded worlds of one or more families",
        description="Write COUNT worlds to DIR as NNN-FAMILY.yaml; with several families (repeat "
        "--family; 'all' names the six families, 'hard' four of them at parameters today's navigator finds "
        "hard: doors of 0.22 m, clutter at density 0.25, mazes of 0.35 m cells, 5 x 5 m rooms with 0.3 m doors) "
        "they take turns.",
    )
    g.add_argument(
        "--family", action="append", help="family name, repeatable, or 'all' or 'hard' (needed unless --spec names it)"
    )
    g.add_argument("--count", type=types.int_range(1, 10_000), help="how many worlds (default: 10)")
    g.add_argument(
        "--seed", type=types.int_range(0, 2**31 - 1), help="set seed: world i uses seed*100003+i (default: 1)"
    )
    g.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="K=V",
        help="family parameter, e.g. density=0.2, size=4,3, gap=0.5 (repeatable); see --list",
    )
    g.add_argument("--spec", help="a YAML generator spec {family:, count:, seed:, params: {}} (flags override)")
    g.add_argument("--robot", help="robot file or preset whose diameter every world must admit (default 0.10 m)")
    g.add_argument("--list", action="store_true", help="print each family's parameters and defaults (and nothing else)")
    g.add_argument("-o", "--output", metavar="DIR", help="the folder to write the worlds to (a directory)")
    g.set_defaults(func=cmd_generate, extras=("sim",))
    s = ws.add_parser("show", help="draw worlds (a folder, files or globs) on one PNG")
    s.add_argument("worlds", nargs="+", help="folder(s), world files or globs")
    s.add_argument("-o", "--output", metavar="FILE.png", required=True, help="the contact sheet to write (a file)")
    s.add_argument("--columns", type=types.int_range(1, 100), default=6, help="panels per row")
    s.add_argument("--limit", type=types.int_range(1, 10_000), default=60, help="draw at most this many worlds")
    s.set_defaults(func=cmd_show, extras=("sim",))
    p.set_defaults(func=lambda a: _usage(p))


def _usage(parser: argparse.ArgumentParser) -> int:
    parser.print_help(sys.stderr)  # a bare ``subsume worlds`` is a mistake, as a bare ``subsume`` is
    return 2


def cmd_generate(args: argparse.Namespace) -> int:
    from subsume.sim import families as fam
    from subsume.sim.family_params import format_param

    if args.list:
        given = [
            flag
            for flag, v in (
                ("--family", args.family),
                ("--count", args.count),
                ("--seed", args.seed),
                ("--param", args.param),
                ("--spec", args.spec),
                ("--robot", args.robot),
                ("-o", args.output),
            )
            if v
        ]
        if given:
            raise UserError(f"--list only prints the families: drop {', '.join(given)}")
        for f in fam.FAMILIES:
            print(f"{f}: " + ", ".join(f"{k}={format_param(v)}" for k, v in fam.defaults(f).items()))
        return 0
    spec: dict = {}
    if args.spec:
        from subsume.yamlio import load_file

        doc = load_file(args.spec)
        if not isinstance(doc, dict):
            raise UserError(f"{args.spec}: a generator spec is a mapping {{family:, count:, seed:, params:}}")
        spec = {k: v for k, v in doc.items()}
    if args.family:
        spec["family"] = args.family if len(args.family) > 1 else args.family[0]
    if args.count is not None:
        spec["count"] = args.count
    if args.seed is not None:
        spec["seed"] = args.seed
    if args.param:
        spec["params"] = {**dict(spec.get("params") or {}), **fam.parse_params(args.param)}
    if args.robot:
        from subsume.sim.robot import load_robot

        spec["params"] = {**dict(spec.get("params") or {}), "diameter": load_robot(args.robot).diameter}
    if "family" not in spec:
        raise UserError("give --family NAME (repeatable, or all) or --spec FILE; --list shows the families")
    if not args.output:
        raise UserError("give -o DIR, the folder to write the worlds to")
    worlds = fam.from_spec(spec)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    for i, w in enumerate(worlds):
        fam.save_world(w, out / f"{i:03d}-{fam.family_of(w)}.yaml")
    counts: dict[str, int] = {}
    for w in worlds:
        counts[fam.family_of(w) or "?"] = counts.get(fam.family_of(w) or "?", 0) + 1
    print(
        f"wrote {len(worlds)} worlds to {out}/ ("
        + ", ".join(f"{k} {v}" for k, v in counts.items())
        + "), each solvable for its robot diameter"
    )
    return 0


def world_paths(items: list[str]) -> list[Path]:
    """World files named by folders, files or globs, sorted within each item."""
    out: list[Path] = []
    for item in items:
        p = Path(item)
        if p.is_dir():
            found = sorted(q for q in p.iterdir() if q.suffix.lower() in (".yaml", ".yml", ".wrl"))
        elif p.exists():
            found = [p]
        else:
            found = sorted(Path(q) for q in glob.glob(item))
        if not found:
            raise UserError(f"{item}: no world files there")
        out.extend(found)
    return out


def cmd_show(args: argparse.Namespace) -> int:
    from subsume.cli.outputs import output_file, require_viz
    from subsume.sim.world_spec import load_world

    output_file(args.output)
    require_viz("worlds show")
    from subsume.viz.sheet import contact_sheet  # after the check: it needs [viz]

    paths = world_paths(args.worlds)
    worlds = [load_world(p) for p in paths[: args.limit]]
    out = contact_sheet(worlds, args.output, columns=args.columns, limit=args.limit)
    more = f" (first {args.limit} of {len(paths)})" if len(paths) > args.limit else ""
    print(f"wrote {out}: {len(worlds)} worlds{more}")
    return 0
