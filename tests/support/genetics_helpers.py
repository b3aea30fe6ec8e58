"""Small real experiments for the genetics tests: the paper world and stack, a tiny GA."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAPER_STACK = ROOT / "examples/paper/stack.yaml"
EVOLVE_WORLD = ROOT / "examples/paper/world_evolve.yaml"

TINY = """evolve: tiny
world: {world}
robot: paper
layer: {{states: 4, inputs: [FL, FR, L, R], directions: [forward, left, right], fixed: {{mag: 15}}}}
ga: {{population: {population}, crossover: 0.8, mutation: 0.02}}
fitness: {{K1: 10, K2: 200, K3: 3, K4: 0.5, K5: 1, max_steps: {max_steps}}}
curriculum:
  - {{name: straight, generations: 2, starts: [[0.4, 1.75, 0.0]]}}
  - {{name: obstacle, generations: {generations}, starts: [[0.4, 1.0, 0.0], [0.4, 1.4, 0.0], [0.4, 0.6, 0.0]],
     noise_draws: 2}}
"""


def tiny_config(
    tmp: Path, population: int = 16, generations: int = 4, max_steps: int = 40, name: str = "tiny.yaml"
) -> Path:
    p = tmp / name
    p.write_text(TINY.format(world=EVOLVE_WORLD, population=population, generations=generations, max_steps=max_steps))
    return p


def cli(*args: str, check: bool = True, **kw) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    r = subprocess.run(
        [sys.executable, "-m", "subsume.cli.main", *args], capture_output=True, text=True, cwd=ROOT, env=env, **kw
    )
    if check and r.returncode != 0:
        raise AssertionError(f"subsume {' '.join(args)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return r


def deterministic_history(run_dir: Path) -> list[tuple]:
    from subsume.genetics.checkpoint import DETERMINISTIC_FIELDS

    with open(run_dir / "history.csv") as fh:
        return [tuple(row[k] for k in DETERMINISTIC_FIELDS) for row in csv.DictReader(fh)]


def result(run_dir: Path) -> dict:
    return json.loads((run_dir / "result.json").read_text())
