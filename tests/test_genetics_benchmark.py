"""benchmarks/evolve.py runs (tiny size); its figures are parsed and checked against each other."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from support.genetics_helpers import ROOT

NUM = r"([\d,]+(?:\.\d+)?)"


def number(pattern: str, text: str) -> float:
    m = re.search(pattern, text)
    assert m, f"{pattern!r} not in:\n{text}"
    return float(m.group(1).replace(",", ""))


def test_benchmark_quick_prints_the_split_and_ratios():
    r = subprocess.run(
        [sys.executable, "benchmarks/evolve.py", "--quick"], capture_output=True, text=True, cwd=ROOT, timeout=300
    )
    assert r.returncode == 0, r.stderr
    out = r.stdout
    wall = number(rf"evolution wall time\s+{NUM} s\s+floor <= 60 s: OK", out)  # the floor holds
    split = [
        re.search(rf"{label}\s+{NUM} s\s+\(\s*([\d.]+)%\)", out)
        for label in ("simulation", r"fitness \(terms, Path\)", r"GA bookkeeping \+ checkpoints")
    ]
    assert all(split), out
    shares = [float(m.group(1)) for m in split]
    percents = [float(m.group(2)) for m in split]
    assert sum(shares) == pytest.approx(wall, rel=0.05, abs=0.02) and sum(percents) == pytest.approx(100, abs=0.5)
    steps = number(rf"robot-steps {NUM}, ", out)
    rate = number(rf"{NUM} robot-steps/s in simulation", out)
    # the simulation time is printed to 0.01 s: the rate agrees with it within that rounding
    assert steps / (shares[0] + 0.006) <= rate <= steps / max(shares[0] - 0.006, 1e-3)
    batched = number(rf"batched \(this project\)\s+{NUM} s", out)
    for label in (r"per-episode run_episodes \(B=1\)", r"process per episode \+ files"):
        ref = number(rf"{label}\s+{NUM} s", out)
        ratio = number(rf"{label}\s+[\d.]+ s\s+\(sampled \d+(?: episodes)?\)\s+ratio\s+{NUM}x", out)
        assert ratio > 1 and ref > 0 and batched > 0  # the batched simulator beats both references
    first = number(rf"first generation \(ships the context\)\s+{NUM} s", out)
    warm = number(rf"next generation\s+{NUM} s", out)
    assert first > 0 and warm > 0
