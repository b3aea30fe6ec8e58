"""benchmarks/evolve.py runs (tiny size) and prints the time split and the references."""

from __future__ import annotations

import subprocess
import sys

from support.genetics_helpers import ROOT


def test_benchmark_quick_prints_the_split_and_ratios():
    r = subprocess.run([sys.executable, "benchmarks/evolve.py", "--quick"], capture_output=True, text=True, cwd=ROOT,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    for needle in ("evolution wall time", "simulation", "fitness (terms, Path)", "GA bookkeeping",
                   "robot-steps/s", "per-episode run_episodes (B=1)", "process per episode", "ratio"):
        assert needle in out, needle
