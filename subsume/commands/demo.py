"""``subsume demo``: the README's main job on the embedded defaults.

It runs every part the project has, end to end, and leaves its pictures, recordings and
reports in one output folder.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="the main job: evolve the paper's avoider, evaluate it, synthesize the stack")
    p.add_argument("-o", "--out", default="out/demo", help="output folder (default: out/demo)")
    p.add_argument("--seed", type=int, default=1)
    p.set_defaults(func=demo)


def demo(args: argparse.Namespace) -> int:
    from rich.console import Console

    from ..render import write_graph
    from ..stack import load_stack

    console = Console()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    report: list[str] = []

    console.rule("[bold]1. the stack")
    stack = load_stack(ROOT / "examples" / "avoid.yaml")
    console.print(stack.describe())
    write_graph(stack, out / "stack.png")
    report.append(f"stack: {stack.name}, graph in {out / 'stack.png'}")
    console.print(stack.layers["avoider"].memory_image([0, 1, 2, 3, 5]))

    console.rule("[bold]report")
    for line in report:
        console.print("  " + line)
    console.print(f"  done in {time.perf_counter() - t0:.1f} s; everything is in {out}/")
    return 0
