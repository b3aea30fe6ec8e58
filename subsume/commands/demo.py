"""``subsume demo``: the README's main job on the embedded defaults.

Evolves the paper's avoider layer (8 states, 4 inputs) in the paper world, evaluates it
beside the hand-designed avoider and a random table on the same noisy trials, checks the
evolved stack's hardware against the model and synthesizes it for an iCE40 UP5K. Every
step is the same code path as its own ``subsume`` command; the output folder keeps the
pictures, recordings and reports.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
PAPER = Path(os.path.relpath(ROOT / "examples" / "paper"))   # relative, so the printed commands read well


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="the main job: evolve the paper's avoider, evaluate it, synthesize the stack",
                       description=__doc__.splitlines()[0])
    p.add_argument("-o", "--out", default="out/demo", help="output folder (default: out/demo)")
    p.add_argument("--seed", type=int, default=1, help="GA seed (default 1)")
    p.add_argument("--trials", type=int, default=100, help="noisy evaluation trials (default 100)")
    p.add_argument("--target", default="ice40-up5k", help="synthesis target (default ice40-up5k)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted evolution in OUT/evolve")
    p.set_defaults(func=demo)


def demo(args: argparse.Namespace) -> int:
    from rich.console import Console

    from ..cli import main as subsume
    from ..yamlio import SpecError, atomic_write

    import shutil
    import sys

    console = Console(highlight=False, width=None if sys.stdout.isatty() else max(
        110, shutil.get_terminal_size((110, 24)).columns))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # the GA experiment's world: the paper world's arena and obstacle, the goal where
    # "get around the obstacle and go on" leads (the evolved layer has no goal sense)
    stack_file, world_file = PAPER / "stack.yaml", PAPER / "world_evolve.yaml"
    run_dir = out / "evolve"
    timings: dict[str, float] = {}

    def step(title: str, argv: list[str]) -> None:
        console.rule(f"[bold]{title}")
        console.print("[dim]$ subsume " + " ".join(argv))
        t0 = time.perf_counter()
        rc = subsume(argv)
        timings[title] = time.perf_counter() - t0
        if rc != 0:
            raise SpecError(f"step '{title}' failed (exit status {rc})", key="demo")

    step("1/5 the hand-designed stack", ["graph", str(stack_file), "-o", str(out / "stack.png")])
    step("2/5 the hand-designed avoider in the paper world",
         ["run", str(stack_file), "--world", str(world_file), "--png", str(out / "hand.png"),
          "--rrd", str(out / "hand.rrd")])
    evolve = ["evolve", str(stack_file), "--layer", "avoider", "--config", str(PAPER / "evolve.yaml"),
              "--seed", str(args.seed), "--out", str(run_dir), "--trials", "0"]
    if args.resume and (run_dir / "checkpoint.npz").exists():
        evolve = ["evolve", "--resume", str(run_dir), "--trials", "0"]
    elif (run_dir / "checkpoint.npz").exists():
        evolve.append("--force")
    step("3/5 evolve the avoider layer (paper §VI: 8 states, 4 inputs, N=100, Pc=0.8, Pm=0.01)", evolve)
    evolved = run_dir / "stack.yaml"

    evaluation = out / "evaluation.json"
    step("4/5 hand-designed vs evolved vs random table, the same noisy trials",
         ["evaluate", str(stack_file), str(evolved), "--random", "avoider", "--world", str(world_file),
          "--trials", str(args.trials), "--seed", str(args.seed), "--max-steps", "100", "--save", str(evaluation)])
    reports = json.loads(evaluation.read_text())

    step("5/5 hardware: check against the model, then synthesize",
         ["hdl", str(evolved), "-o", str(out / "hdl"), "--check", "2000", "--cocotb"])
    synth_dir = out / "synth"
    step("5/5 synthesis", ["synth", str(evolved), "--target", args.target, "-o", str(synth_dir),
                           "--json", str(synth_dir / "report.json"), "--md", str(synth_dir / "report.md")])
    synth = json.loads((synth_dir / "report.json").read_text())

    console.rule("[bold]report")
    best = json.loads((run_dir / "result.json").read_text())
    lines = [f"evolved layer: {run_dir / 'layers' / 'avoider.yaml'}  (best fitness {best.get('best_fitness', float('nan')):.3f}, "
             f"{best.get('generations', '?')} generations, {timings[next(k for k in timings if k.startswith('3/5'))]:.0f} s)"]
    labels = ["hand-designed avoider", "evolved avoider", "random table"]
    for label, r in zip(labels, reports):
        lines.append(f"{label:>22}: reached {r['successes']}/{r['trials']}  (95% CI {r['ci95'][0]:.2f}-"
                     f"{r['ci95'][1]:.2f}), hits/trial {r['hits_per_trial']:.2f}, "
                     f"backward/trial {r['backward_per_trial']:.2f}")
    lines.append(_synth_line(synth))
    lines.append("pictures: " + ", ".join(str(p) for p in [out / "stack.png", out / "hand.png", run_dir / "fitness.png",
                                                             run_dir / "paths.png"]))
    lines.append(f"recordings: {out / 'hand.rrd'}, {run_dir / 'best.rrd'}   (view with: rerun FILE)")
    lines.append(f"reports: {evaluation.with_suffix('.md')}, {synth_dir / 'report.md'}")
    lines.append(f"total {sum(timings.values()):.0f} s")
    for line in lines:
        console.print("  " + line)
    atomic_write(out / "report.txt", "\n".join(lines) + "\n")
    return 0


def _synth_line(report: dict) -> str:
    total = report.get("total", report)
    parts = [f"{total[k]} {label}" for k, label in (("lcs", "LCs"), ("ffs", "FFs"), ("bram", "BRAM"))
             if total.get(k) is not None]
    fmax = total.get("fmax_mhz")
    return (f"synthesis ({report.get('target', '?')}): " + ", ".join(parts)
            + (f", Fmax {fmax:.1f} MHz" if isinstance(fmax, (int, float)) else ""))
