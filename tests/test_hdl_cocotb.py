"""The emitted Verilog under cocotb 2 on Icarus, against the same Machine vectors as the
Amaranth simulation; plus the mutation test on both simulators with one flipped bit."""

from __future__ import annotations

from pathlib import Path

import pytest

from subsume.hdl.gateware.components import rom_words
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.verify.check import run_amaranth
from subsume.hdl.verify.cosim import replay_verilog
from subsume.hdl.verify.stacks import random_stack
from subsume.hdl.verify.vectors import exhaustive_vectors, random_vectors
from subsume.stack_spec import load_stack

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("name,rom", [("three_layers", "bram"), ("avoid_over_wander", "lut"), ("avoid", "bram")])
def test_verilog_equals_machine(tmp_path: Path, name: str, rom: str) -> None:
    stack = load_stack(ROOT / "examples" / f"{name}.yaml")
    vectors = exhaustive_vectors(stack, rom) + random_vectors(stack, 10_000, rom, seed=3)
    res = replay_verilog(stack, vectors, tmp_path, rom=rom)
    assert res.passed, res.report.get("mismatches")
    assert res.report["ticks"] == len(vectors.ticks) >= 10_000


def test_generated_stack_verilog_equals_machine(tmp_path: Path) -> None:
    stack = random_stack(3)  # four layers, suppressors with holds 1, 3, 7 and an input inhibitor
    vectors = exhaustive_vectors(stack, "bram") + random_vectors(stack, 10_000, "bram", seed=5)
    assert vectors.stats["held_ticks"] > 100 and vectors.stats["missed"] == 0
    res = replay_verilog(stack, vectors, tmp_path)
    assert res.passed, res.report.get("mismatches")


def test_flipped_bit_fails_both_simulators(tmp_path: Path) -> None:
    stack = load_stack(ROOT / "examples" / "avoid_over_wander.yaml")
    words = rom_words(stack.layers["avoid"])
    words[5 << 2 | 1] ^= 1 << 4  # state 5, inputs 01: one bit of the magnitude
    tables = {"avoid": words}
    vectors = exhaustive_vectors(stack, "bram") + random_vectors(stack, 1000, "bram")
    # (a) Amaranth's simulator
    assert run_amaranth(StackTop(stack, tables=tables), vectors)
    # (b) the Verilog of the mutant on Icarus
    res = replay_verilog(stack, vectors, tmp_path / "mutant", tables=tables)
    assert res.tests == 1 and res.failed == 1
    assert any(m["what"] in ("avoid.data", "motors_mag") for m in res.report["mismatches"])
    # the same vectors pass on the unmutated Verilog, so the failure is the flipped bit
    assert replay_verilog(stack, vectors, tmp_path / "good").passed
