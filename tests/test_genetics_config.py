"""The evolve config: what it accepts, and errors that name the file, line and key."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from subsume.genetics.config import load_config
from subsume.yamlio import SpecErrors

ROOT = Path(__file__).resolve().parent.parent


def write(tmp_path: Path, text: str) -> Path:
    (tmp_path / "world.yaml").write_text("arena: [1, 1]\nstarts: [[0.2, 0.5, 0]]\ngoal: {at: [0.8, 0.5]}\n")
    p = tmp_path / "evolve.yaml"
    p.write_text(text)
    return p


def test_paper_config_is_the_papers_experiment():
    cfg = load_config(ROOT / "examples/paper/evolve.yaml")
    assert cfg.ga.population == 100 and cfg.ga.crossover == 0.8 and cfg.ga.mutation == 0.01
    assert cfg.ga.selection == "vasconcelos"
    assert cfg.total_generations == 20
    assert cfg.layer.states == 8 and [n for n, _ in cfg.layer.inputs] == ["FL", "FR", "L", "R"]
    assert len(cfg.stages) >= 2 and cfg.stages[0].name == "straight"


def test_defaults_and_stages(tmp_path):
    cfg = load_config(
        write(
            tmp_path,
            """
evolve: t
world: world.yaml
layer: {states: 4, inputs: [FL, FR], directions: [forward, left, right], magnitude: [5, 15]}
ga: {population: 10, generations: 3, selection: tournament, stop: {epsilon: 0.01, patience: 2}}
fitness: {K1: 5, K5: 0, max_steps: 50, noise_draws: 2}
curriculum:
  - {name: a, generations: 2, starts: [[0.2, 0.5], [0.2, 0.4, 0.1]]}
  - {name: b, generations: 4, goal: [0.7, 0.5, 0.2], fitness: {K2: 3}, noise_draws: 1}
""",
        )
    )
    assert cfg.world == str((tmp_path / "world.yaml").resolve())
    assert cfg.stages[0].starts == ((0.2, 0.5, 0.0), (0.2, 0.4, 0.1))
    assert cfg.stages[0].noise_draws == 2 and cfg.stages[1].noise_draws == 1
    assert cfg.stages[1].weights.K1 == 5 and cfg.stages[1].weights.K2 == 3 and cfg.stages[1].weights.K5 == 0
    assert cfg.stages[0].epsilon == 0.01 and cfg.stages[0].patience == 2
    assert cfg.stages[1].goal == (0.7, 0.5, 0.2)
    assert cfg.total_generations == 6


def test_errors_name_file_line_and_key(tmp_path):
    p = write(
        tmp_path,
        """evolve: t
world: world.yaml
ga:
  population: 1
  selection: lottery
  crosover: 0.8
layer: {states: 8, directions: [forward, up]}
curriculum:
  - {name: a}
""",
    )
    with pytest.raises(SpecErrors) as ei:
        load_config(p)
    text = str(ei.value)
    assert f"{p}:4:" in text and "'population'" in text
    assert f"{p}:5:" in text and "selection must be one of vasconcelos, roulette, tournament" in text
    assert f"{p}:6:" in text and "'crosover'" in text and "unknown key" in text
    assert f"{p}:7:" in text and "unknown value 'up'" in text
    assert f"{p}:9:" in text and "needs generations" in text


def test_missing_world_is_reported(tmp_path):
    p = tmp_path / "evolve.yaml"
    p.write_text("evolve: t\nworld: nowhere.yaml\n")
    with pytest.raises(SpecErrors, match="world file not found: nowhere.yaml"):
        load_config(p)


def test_cli_prints_config_errors_without_traceback(tmp_path):
    p = write(tmp_path, "evolve: t\nworld: world.yaml\nga: {mutation: 2}\n")
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "subsume.cli.main",
            "evolve",
            str(ROOT / "examples/paper/stack.yaml"),
            "--layer",
            "avoider",
            "--config",
            str(p),
            "--out",
            str(tmp_path / "run"),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert f"{p}:3:" in r.stderr and "mutation must be a number from 0 to 1" in r.stderr
