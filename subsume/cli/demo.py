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
import shutil
import sys
import time
from pathlib import Path

from subsume.cli import args as types
from subsume.cli.args import Subcommands


def _paper_example() -> Path:
    """The paper experiment's files, as package data (so the demo runs from a wheel too)."""
    from subsume.examples import example

    path = example("paper")
    try:
        rel = Path(os.path.relpath(path))  # relative when it is near, so the printed commands read well
    except ValueError:
        return path
    return rel if not str(rel).startswith("../../..") else path


# the help's text: argparse shows it as it is, so it is plain (the module docstring is reST)
DESCRIPTION = (
    "The main job on the embedded defaults: evolve the paper's avoider layer (8 states, 4 inputs) in "
    "the paper world, evaluate it beside the hand-designed avoider and a random table on the same noisy "
    "trials, check the evolved stack's hardware against the model and synthesize it for an iCE40 UP5K. "
    "Every step is its own subsume command, printed before it runs."
)

PAPER = _paper_example()
# the GA experiment's world: the paper world's arena and obstacle, the goal where "get
# around the obstacle and go on" leads (the evolved layer has no goal sense)
STACK, WORLD, CONFIG = PAPER / "stack.yaml", PAPER / "world_evolve.yaml", PAPER / "evolve.yaml"


def register(sub: Subcommands) -> None:
    p = sub.add_parser(
        "demo",
        help="the main job: evolve the paper's avoider, evaluate it, synthesize the stack",
        description=DESCRIPTION,
    )
    p.add_argument(
        "-o",
        "--out",
        metavar="DIR",
        required=True,
        help="the folder for the demo's pictures, recordings and reports (a directory; ./run demo uses out/demo)",
    )
    p.add_argument("--seed", type=types.seed, default=1, help="GA seed")
    p.add_argument("--trials", type=types.trials, default=100, help="noisy evaluation trials")
    p.add_argument("--target", default="ice40-up5k", help="synthesis target")
    p.add_argument("--resume", action="store_true", help="continue an interrupted evolution in DIR/evolve")
    p.set_defaults(func=demo, extras=("sim", "viz", "hdl"))


class StepFailed(Exception):
    """A step's command returned a non-zero status (it has printed why)."""


class Demo:
    def __init__(self, args: argparse.Namespace):
        from rich.console import Console

        self.args = args
        self.out = Path(args.out)
        self.run_dir = self.out / "evolve"
        self.timings: dict[str, float] = {}
        self.console = Console(
            highlight=False,
            width=None if sys.stdout.isatty() else max(110, shutil.get_terminal_size((110, 24)).columns),
        )

    def step(self, title: str, argv: list[str]) -> None:
        from subsume.cli.main import main as subsume

        self.console.rule(f"[bold]{title}")
        self.console.print("[dim]$ subsume " + " ".join(argv))
        t0 = time.perf_counter()
        rc = subsume(argv)
        self.timings[title] = time.perf_counter() - t0
        if rc != 0:
            raise StepFailed(title, rc)

    def run(self) -> None:
        args, out, run_dir = self.args, self.out, self.run_dir
        out.mkdir(parents=True, exist_ok=True)
        self.step("1/5 the hand-designed stack", ["graph", str(STACK), "-o", str(out / "stack.png")])
        self.step(
            "2/5 the hand-designed avoider in the paper world",
            ["run", str(STACK), "--world", str(WORLD), "--png", str(out / "hand.png"), "--rrd", str(out / "hand.rrd")],
        )
        checkpoint = (run_dir / "checkpoint.npz").exists()
        if args.resume and checkpoint:
            evolve = ["evolve", "--resume", str(run_dir), "--trials", "0"]
        else:
            evolve = [
                "evolve",
                str(STACK),
                "--layer",
                "avoider",
                "--config",
                str(CONFIG),
                "--seed",
                str(args.seed),
                "--out",
                str(run_dir),
                "--trials",
                "0",
            ] + (["--fresh"] if checkpoint else [])
        self.step("3/5 evolve the avoider layer (paper §VI: 8 states, 4 inputs, N=100, Pc=0.8, Pm=0.01)", evolve)
        evolved = run_dir / "stack.yaml"
        evaluation = out / "evaluation.json"
        self.step(
            "4/5 hand-designed vs evolved vs random table, the same noisy trials",
            [
                "evaluate",
                str(STACK),
                str(evolved),
                "--random",
                "avoider",
                "--world",
                str(WORLD),
                "--trials",
                str(args.trials),
                "--seed",
                str(args.seed),
                "--max-steps",
                "100",
                "--save",
                str(evaluation),
            ],
        )
        self.step(
            "5/5 hardware: check against the model",
            ["hdl", str(evolved), "-o", str(out / "hdl"), "--check", "2000", "--cocotb"],
        )
        synth_dir = out / "synth"
        self.step(
            "5/5 hardware: synthesis",
            [
                "synth",
                str(evolved),
                "--target",
                args.target,
                "-o",
                str(synth_dir),
                "--json",
                str(synth_dir / "report.json"),
                "--md",
                str(synth_dir / "report.md"),
            ],
        )
        self.report(
            json.loads(evaluation.read_text())["rows"],
            json.loads((synth_dir / "report.json").read_text()),
            evaluation.with_suffix(".md"),
            synth_dir / "report.md",
        )

    def report(self, evaluation: list[dict], synth: dict, evaluation_md: Path, synth_md: Path) -> None:
        from subsume.atomic import atomic_write

        out, run_dir = self.out, self.run_dir
        best = json.loads((run_dir / "result.json").read_text())
        evolve_s = next(v for k, v in self.timings.items() if k.startswith("3/5"))
        lines = [
            f"evolved layer: {run_dir / 'layers' / 'avoider.yaml'}  (best fitness "
            f"{best.get('best_fitness', float('nan')):.3f}, {best.get('generations', '?')} generations, "
            f"{evolve_s:.0f} s)"
        ]
        for label, r in zip(["hand-designed avoider", "evolved avoider", "random table"], evaluation):
            lines.append(
                f"{label:>22}: reached {r['successes']}/{r['trials']}  (95% CI {r['ci95'][0]:.2f}-"
                f"{r['ci95'][1]:.2f}), hits/trial {r['hits_per_trial']:.2f}, "
                f"backward/trial {r['backward_per_trial']:.2f}"
            )
        lines.append(synth_line(synth))
        pictures = [out / "stack.png", out / "hand.png", run_dir / "fitness.png", run_dir / "paths.png"]
        lines.append("pictures: " + ", ".join(map(str, pictures)))
        lines.append(f"recordings: {out / 'hand.rrd'}, {run_dir / 'best.rrd'}   (view with: rerun FILE)")
        lines.append(f"reports: {evaluation_md}, {synth_md}")
        lines.append(f"total {sum(self.timings.values()):.0f} s")
        self.console.rule("[bold]report")
        for line in lines:
            self.console.print("  " + line)
        atomic_write(out / "report.txt", "\n".join(lines) + "\n")


def demo(args: argparse.Namespace) -> int:
    job = Demo(args)
    try:
        job.run()
    except StepFailed as stop:
        title, rc = stop.args
        hint = (
            f"; `subsume demo -o {job.out} --resume` continues the evolution from its last checkpoint"
            if (job.run_dir / "checkpoint.npz").exists()
            else ""
        )
        print(f"demo stopped in step '{title}' (exit status {rc}){hint}", file=sys.stderr)
        return rc
    return 0


def synth_line(report: dict) -> str:
    total = report.get("total", report)
    parts = [
        f"{total[k]} {label}"
        for k, label in (("lcs", "LCs"), ("ffs", "FFs"), ("bram", "BRAM"))
        if total.get(k) is not None
    ]
    fmax = total.get("fmax_mhz")
    return (
        f"synthesis ({report.get('target', '?')}): "
        + ", ".join(parts)
        + (f", Fmax {fmax:.1f} MHz" if isinstance(fmax, (int, float)) else "")
    )
