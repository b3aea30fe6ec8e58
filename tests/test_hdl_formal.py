"""The formal proof: every layer, node and stack top equals its spec for all states (k-induction),
and a one-bit table mutant, a hold mutant and a swapped priority each fail with a VCD trace."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from subsume.hdl.gateware.components import NodeHW, TableLayerHW, rom_words
from subsume.hdl.gateware.spec import LayerCheck, NodeCheck
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.verify.formal import prove, prove_stack
from subsume.hdl.verify.stacks import chain_stack, random_stack
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parents[1]


def _only(results):
    assert len(results) == 1
    return results[0]


def _failed_with_trace(res) -> None:
    assert not res.passed and res.status == "FAIL", res.log[-2000:]
    assert res.vcd and all(p.stat().st_size > 0 for p in res.vcd)
    assert res.vcd[0].read_text().startswith("$")  # a VCD header


@pytest.mark.slow
@pytest.mark.parametrize("rom", ["bram", "lut"])
def test_three_layers_every_part_and_the_top_proved(tmp_path, rom):
    stack = load_stack(ROOT / "examples/three_layers.yaml")
    results = prove_stack(stack, tmp_path, rom=rom, parts=(rom == "bram"))
    assert [r.name for r in results][-1] == "stack"
    assert all(r.passed for r in results), [r.summary() for r in results]


@pytest.mark.parametrize(
    "make",
    [
        lambda: load_stack(ROOT / "examples/paper/stack.yaml"),
        lambda: chain_stack(4, seed=2, hold=3, n_states=4),
        lambda: random_stack(5),
        lambda: random_stack(11),
    ],
    ids=["paper", "chain4", "random5", "random11"],
)
@pytest.mark.slow
def test_stacks_proved(tmp_path, make):
    res = _only(prove_stack(make(), tmp_path, parts=False))
    assert res.passed, res.log[-2000:]


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["suppress", "inhibit"])
@pytest.mark.parametrize("hold", [0, 5])
def test_node_every_counter_value(tmp_path, kind, hold):
    assert prove(NodeCheck(kind, 3, hold), tmp_path, name="node", depth=hold + 3).passed


def test_mutant_table_bit_fails_with_vcd(tmp_path):
    stack = chain_stack(4, seed=1, hold=2, n_states=4)
    words = np.array(rom_words(stack.layers["l2"]))
    words[int(np.flatnonzero(words)[3])] ^= 1 << 2  # one data bit of one reachable word
    res = _only(prove_stack(stack, tmp_path, top=StackTop(stack, tables={"l2": words}), parts=False))
    _failed_with_trace(res)
    # the same mutant caught by the layer's own spec
    lay = stack.layers["l2"]
    _failed_with_trace(prove(LayerCheck(lay, TableLayerHW(lay, words=words)), tmp_path / "layer", name="layer"))


@pytest.mark.slow
def test_mutant_hold_fails_with_vcd(tmp_path):
    stack = chain_stack(4, seed=1, hold=2, n_states=4)
    node = stack.nodes["s2"]
    for hold in (3, 1):  # one tick too long and one too short: each caught from reset with a real trace
        wrong = dataclasses.replace(
            stack, nodes={**stack.nodes, "s2": dataclasses.replace(node, hold=hold)}, graph=None
        )
        res = _only(prove_stack(stack, tmp_path / str(hold), top=StackTop(wrong), parts=False))
        _failed_with_trace(res)
        assert res.from_reset
    _failed_with_trace(
        prove(NodeCheck("suppress", 6, 2, NodeHW("suppress", 6, 3)), tmp_path / "n", name="node", depth=6)
    )


@pytest.mark.slow
def test_mutant_swapped_priority_fails_with_vcd(tmp_path):
    # s2's two wires swapped: the layer below now dominates the one above
    stack = chain_stack(4, seed=4, hold=1, n_states=4)
    wires = tuple(
        dataclasses.replace(w, port={"in": "by", "by": "in"}[w.port]) if w.sink == "s2" else w for w in stack.wires
    )
    wrong = dataclasses.replace(stack, wires=wires, graph=None)
    _failed_with_trace(_only(prove_stack(stack, tmp_path, top=StackTop(wrong), parts=False)))


def test_a_pass_is_an_induction_proof(tmp_path):
    # a bounded check alone does not count: the induction step must have passed too
    res = prove(NodeCheck("inhibit", 2, 20), tmp_path, name="node", depth=3)
    assert res.passed and res.induction
    assert "returned pass for induction" in res.log and "successful proof by k-induction" in res.log


@pytest.mark.slow
def test_cli_prove(tmp_path, capsys):
    from subsume.cli.main import main

    assert main(["hdl", str(ROOT / "examples/avoid.yaml"), "--prove", "-o", str(tmp_path / "out")]) == 0
    text = capsys.readouterr().out
    assert "avoider: proved for all states" in text and "stack: proved for all states" in text
    assert (tmp_path / "out" / "proof" / "stack.sby").exists()


@pytest.mark.slow
@pytest.mark.parametrize("pipeline", [2])
def test_pipelined_top_proved_and_its_mutant_refused(tmp_path, pipeline):
    # the pipelined mode's contract: the default mode's outputs, `pipeline` edges later
    stack = chain_stack(5, seed=3, hold=2, n_states=4)
    res = _only(prove_stack(stack, tmp_path / "ok", top=StackTop(stack, pipeline=pipeline), parts=False))
    assert res.passed and res.induction and res.depth > pipeline, res.log[-2000:]
    words = np.array(rom_words(stack.layers["l3"]))
    words[int(np.flatnonzero(words)[2])] ^= 1 << 1
    _failed_with_trace(
        _only(
            prove_stack(
                stack, tmp_path / "bad", parts=False, top=StackTop(stack, pipeline=pipeline, tables={"l3": words})
            )
        )
    )
