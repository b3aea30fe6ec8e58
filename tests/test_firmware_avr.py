"""The generated C on an ATmega328P at 16 MHz in simavr: every tick's actuator messages equal
Machine's, and the cycles per decision grow with the layers (the processor walks them in turn)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support.benchmarks import load_benchmark
from support.randstack import random_stack

from subsume.firmware.avr import run_avr
from subsume.hdl.verify.stacks import chain_stack


@pytest.mark.parametrize("seed", range(4))
def test_random_stacks_on_the_chip_equal_machine(seed: int, tmp_path: Path) -> None:
    rng = np.random.default_rng(2000 + seed)
    stack = random_stack(rng, n_layers=int(rng.integers(1, 6)), n_sensors=int(rng.integers(1, 4)))
    rep = run_avr(stack, tmp_path, ticks=150, seed=seed)
    assert rep.matches_model and rep.ticks == len(rep.cycles) == 150
    assert 0 < min(rep.cycles) and rep.flash_bytes > 0


def test_cycles_grow_with_the_layers_and_a_wrong_model_is_seen(tmp_path: Path) -> None:
    reps = {n: run_avr(chain_stack(n, seed=1), tmp_path / str(n), ticks=100) for n in (1, 4, 16)}
    assert all(r.matches_model for r in reps.values())
    one, four, sixteen = (reps[n].mean_cycles for n in (1, 4, 16))
    # each layer adds its address, its ROM read, its registers and a node: close to linear
    assert one < four < sixteen and sixteen > 8 * one
    assert reps[16].mean_ns == pytest.approx(sixteen * 62.5)
    other = run_avr(chain_stack(4, seed=1), tmp_path / "x", ticks=100, reference=chain_stack(4, seed=2))
    assert not other.matches_model


def test_the_sequential_benchmark_measures_and_fits(tmp_path: Path) -> None:
    bench = load_benchmark("sequential")
    res = bench.measure((1, 2, 4), seeds=1, ticks=30)
    assert [r.layers for r in res.rows] == [1, 2, 4] and all(r.matches_model for r in res.rows)
    assert res.rows[0].mean_cycles < res.rows[1].mean_cycles < res.rows[2].mean_cycles
    assert res.slope_cycles_per_layer > 50 and res.floors_met
    assert bench.main(["--quick", "--json", str(tmp_path / "rows.json")]) == 0
    assert (tmp_path / "rows.json").stat().st_size > 0
