"""The hardware against the Python tick engine in Amaranth's simulator: every ROM address
of every layer (deposited register states), >= 10,000 random ticks with S/I holds at work,
and a one-bit table mutation that must be caught."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support.randstack import random_stack as core_random_stack

from subsume.hdl.gateware.components import rom_words
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.verify.check import run_amaranth
from subsume.hdl.verify.stacks import chain_stack, random_stack
from subsume.hdl.verify.vectors import exhaustive_vectors, random_vectors
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.yaml"))
RANDOM_TICKS = 10_000


def _check(stack, rom: str, ticks: int = RANDOM_TICKS, seed: int = 1):
    vectors = exhaustive_vectors(stack, rom, seed=seed) + random_vectors(stack, ticks, rom, seed=seed)
    return vectors, run_amaranth(StackTop(stack, rom=rom), vectors)


@pytest.mark.slow
@pytest.mark.parametrize("rom", ["bram", "lut"])
@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_examples_equal_machine(path: Path, rom: str) -> None:
    stack = load_stack(path)
    vectors, mism = _check(stack, rom)
    assert not mism, "\n".join(map(str, mism[:10]))
    # every ROM address of every layer was read once with a deposited register state
    assert vectors.stats["missed"] == 0
    assert vectors.stats["deposits"] == sum(lay.n_words for lay in stack.layers.values())
    assert vectors.stats["ticks"] >= RANDOM_TICKS
    if stack.nodes and any(n.hold for n in stack.nodes.values()):
        assert vectors.stats["held_ticks"] > 100, "the random ticks must exercise the hold counters"


@pytest.mark.slow
@pytest.mark.parametrize("seed", [2, 3, 4, 7])
def test_generated_stacks_with_hold_times(seed: int) -> None:
    """Random motor stacks: suppressor/inhibitor chains with holds 0..7, an inhibitor on a
    layer input, sometimes a sensor wired straight to an actuator."""
    stack = random_stack(seed)
    assert len({n.hold for n in stack.nodes.values()}) >= 2 or len(stack.nodes) == 1
    vectors, mism = _check(stack, "bram" if seed % 2 else "lut", seed=seed)
    assert not mism, "\n".join(map(str, mism[:10]))
    assert vectors.stats["missed"] == 0
    assert vectors.stats["held_ticks"] > 100


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_core_random_stacks(seed: int) -> None:
    """subsume.randstack: layers fed by other layers and by S/I node outputs."""
    stack = core_random_stack(np.random.default_rng(seed))
    vectors, mism = _check(stack, "bram", ticks=4000, seed=seed)
    assert not mism, "\n".join(map(str, mism[:10]))


@pytest.mark.slow
def test_chain_stack_equal_machine() -> None:
    stack = chain_stack(4, seed=5, hold=3)
    vectors, mism = _check(stack, "bram", ticks=3000)
    assert not mism
    assert vectors.stats["missed"] == 0 and vectors.stats["by_ticks"] > 0


@pytest.mark.parametrize("rom", ["bram", "lut"])
def test_one_flipped_table_bit_is_caught(rom: str) -> None:
    """Flip one bit of one table word in the hardware only: the comparison must fail."""
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    vectors = exhaustive_vectors(stack, rom) + random_vectors(stack, 500, rom)
    rng = np.random.default_rng(11)
    for _ in range(6):
        name = str(rng.choice(list(stack.layers)))
        lay = stack.layers[name]
        words = rom_words(lay)
        addr, bit = int(rng.integers(0, lay.n_words)), int(rng.integers(0, lay.word_bits))
        words[addr] ^= 1 << bit
        mism = run_amaranth(StackTop(stack, rom=rom, tables={name: words}), vectors)
        assert mism, f"flipping bit {bit} of {name}[{addr}] went unnoticed"
    # and the unmutated design passes the very same vectors
    assert not run_amaranth(StackTop(stack, rom=rom), vectors)
