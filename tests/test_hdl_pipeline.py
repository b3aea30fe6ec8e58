"""The S/I network's shapes against the Python Machine: the priority tree and the flat
AND-OR (default mode, 1 edge), and the pipelined mode, whose actuator ports show every
decision N edges later (latency 1 + N edges for any depth)."""

from __future__ import annotations

import pytest

from subsume.hdl.gateware.components import rom_words
from subsume.hdl.gateware.priority import pipeline_cuts
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.verify.check import decision_latency, run_amaranth
from subsume.hdl.verify.stacks import chain_stack, random_stack, stress_stack
from subsume.hdl.verify.vectors import exhaustive_vectors, random_vectors


@pytest.mark.parametrize("network", ["tree", "flat"])
@pytest.mark.parametrize(
    "make",
    [lambda: chain_stack(8, seed=2, hold=3), lambda: stress_stack("deep16", 3), lambda: stress_stack("chain", 2)],
    ids=["chain8", "deep16", "chain"],
)
@pytest.mark.slow
def test_networks_equal_machine(make, network: str) -> None:
    stack = make()
    vectors = exhaustive_vectors(stack) + random_vectors(stack, 1000, seed=1)
    assert not run_amaranth(StackTop(stack, network=network), vectors)


@pytest.mark.parametrize("pipeline", [1, 3])
@pytest.mark.parametrize(
    "make",
    [
        lambda: chain_stack(8, seed=2, hold=3),
        lambda: random_stack(3),
        lambda: stress_stack("loop", 1),
        lambda: stress_stack("deep16", 3),
    ],
    ids=["chain8", "random3", "loop", "deep16"],
)
@pytest.mark.slow
def test_pipeline_is_the_default_mode_later(make, pipeline: int) -> None:
    """random3 wires a sensor straight to an actuator; loop has nodes off any chain; deep16
    has a chain whose output a layer reads back."""
    stack = make()
    vectors = random_vectors(stack, 1500, seed=5, reset_rate=0.01)
    assert vectors.stats["resets"] > 5 and vectors.stats["held_ticks"] > 20
    assert not run_amaranth(StackTop(stack, pipeline=pipeline), vectors)


def test_pipeline_catches_a_flipped_bit() -> None:
    stack = chain_stack(4, seed=5, hold=3)
    vectors = random_vectors(stack, 2000, seed=2)
    words = rom_words(stack.layers["l3"])
    words[0] ^= 1 << 3  # state 0, inputs 0000: a data bit of the top layer
    assert run_amaranth(StackTop(stack, pipeline=2, tables={"l3": words}), vectors)


def test_pipeline_latency_is_constant() -> None:
    for n in (2, 8):
        stack = chain_stack(n, seed=1)
        assert decision_latency(stack, trials=12)["latency"] == 1
        assert decision_latency(stack, pipeline=3, trials=12)["latency"] == 4


def testpipeline_cuts() -> None:
    assert pipeline_cuts(4, 3) == [1, 1, 1, 1]
    assert pipeline_cuts(3, 1) == [1, 2]
    assert pipeline_cuts(1, 3) == [0, 0, 0, 1]
    assert sum(pipeline_cuts(5, 2)) == 5


def test_bad_pipeline_is_refused() -> None:
    with pytest.raises(ValueError, match="pipeline"):
        StackTop(chain_stack(2), pipeline=99)
