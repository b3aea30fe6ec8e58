"""The formal specs equal the engine: every layer address exhaustively and random stack ticks
from reset, on Amaranth's simulator; a spec with its inputs packed in reverse is caught."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from amaranth import Array, Cat, Const, Module
from support.randstack import random_stack

from subsume.hdl.gateware.spec import LayerSpec, StackSpec
from subsume.hdl.verify.spec_engine import check_spec_against_engine
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent


class ReversedInputs(LayerSpec):
    """A mutant: the first input least significant (the gateware could carry the same mistake)."""

    def elaborate(self, platform: object) -> Module:
        lay = self.layer
        nxt, data, valid = (a.tolist() for a in lay.decoded())
        m = Module()
        packed = Cat(*[self.inputs[name] for name, _ in lay.inputs]) if lay.inputs else Const(0, 0)
        addr = Cat(packed, self.state)
        m.d.sync += [
            self.state.eq(Array(Const(int(x), lay.n_state_bits) for x in nxt)[addr]),
            self.data.eq(Array(Const(int(x), max(1, lay.data_bits)) for x in data)[addr]),
            self.valid.eq(Array(Const(int(x), 1) for x in valid)[addr]),
        ]
        return m


@pytest.mark.parametrize("name", ["three_layers.yaml", "avoid_over_wander.yaml"])
def test_example_specs_equal_the_engine(name: str) -> None:
    rep = check_spec_against_engine(load_stack(ROOT / "examples" / name), ticks=300)
    assert rep.passed, rep.summary()
    assert rep.addresses > 0 and rep.ticks == 300


@pytest.mark.parametrize("seed", range(3))
def test_random_stack_specs_equal_the_engine(seed: int) -> None:
    stack = random_stack(np.random.default_rng(300 + seed), n_layers=3)
    assert check_spec_against_engine(stack, ticks=300, seed=seed).passed


@pytest.mark.filterwarnings("ignore::amaranth.hdl.UnusedElaboratable")  # the replaced originals
def test_inputs_packed_in_reverse_are_caught() -> None:
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    spec = StackSpec(stack)
    for n, layer in stack.layers.items():
        if len(layer.inputs) > 1:
            spec.layers[n] = ReversedInputs(layer)
    rep = check_spec_against_engine(stack, ticks=300, spec=spec)
    assert not rep.passed and "spec" in rep.differences[0]
