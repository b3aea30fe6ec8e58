"""Table layers: geometry, the paper's Table I bit for bit, and the YAML round trip."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from subsume.layer import MOTOR_FIELDS, TableLayer
from subsume.layer_spec import load_layer, parse_layer
from subsume.yamlio import load_text

ROOT = Path(__file__).resolve().parent.parent

# The paper's Table I: present state ABCD, inputs LS RS | next state ABCD, DIR, MAGNITUDE.
TABLE_I = """
0000 00 0000 00 1111
0000 01 0001 00 0000
0000 10 0011 00 0000
0000 11 0101 00 0000
0001 00 0010 11 1111
0001 01 0010 11 1111
0001 10 0010 11 1111
0001 11 0010 11 1111
0010 00 0000 10 0011
0010 01 0000 10 0011
0010 10 0000 10 0011
0010 11 0000 10 0011
0011 00 0100 11 1111
0011 01 0100 11 1111
0011 10 0100 11 1111
0011 11 0100 11 1111
0101 00 0110 11 1111
0101 01 0110 11 1111
0101 10 0110 11 1111
0101 11 0110 11 1111
"""


def test_table_i_bit_for_bit():
    layer = load_layer(ROOT / "layers" / "avoider_paper.yaml")
    rows = [line.split() for line in TABLE_I.strip().splitlines()]
    assert len(rows) == 20
    for state, inputs, nxt, d, mag in rows:
        address = int(state + inputs, 2)
        # the memory word is next state ‖ dir ‖ magnitude, exactly the paper's columns
        assert format(int(layer.words[address]), "010b") == nxt + d + mag, (state, inputs)
    image = layer.memory_image([0, 1, 2, 3, 5]).splitlines()[2:]
    for line, (state, inputs, nxt, d, mag) in zip(image, rows):
        assert line.replace(" ", "").replace("|", "") == state + inputs + nxt + d + mag


def test_paper_geometry():
    avoider = load_layer(ROOT / "layers" / "avoider_paper.yaml")
    assert (avoider.n_state_bits, avoider.n_input_bits, avoider.n_words) == (4, 2, 64)
    evolved = TableLayer("avoid", 8, (("FL", 1), ("FR", 1), ("L", 1), ("R", 1)))
    assert (evolved.n_words, evolved.word_bits) == (128, 9)  # the paper: 128 locations x 9 bits
    assert TableLayer("one", 1, ()).n_state_bits == 1


def test_completion_follows_the_lab_machine_mirrored():
    layer = load_layer(ROOT / "layers" / "avoider_paper.yaml")
    lab = load_layer(ROOT / "layers" / "avoider_lab.yaml")
    mirror = {0: 0, 1: 2, 2: 1, 3: 3}
    for state in range(12):
        for inputs in range(4):
            n1, v1, _ = layer.entry(state, inputs)
            n2, v2, _ = lab.entry(state, inputs)
            assert n1 == n2 and v1["mag"] == v2["mag"]
            assert v1["dir"] == mirror[v2["dir"]]
            if state > 0:  # states 1-11 ignore the inputs
                assert layer.entry(state, inputs) == layer.entry(state, 0)


@pytest.mark.parametrize("name", ["avoider_paper", "avoider_lab", "avoid", "wander", "seek", "arrive"])
def test_shipped_layers_round_trip(name):
    layer = load_layer(ROOT / "layers" / f"{name}.yaml")
    again = parse_layer(load_text(layer.to_yaml(), "again.yaml"), "again.yaml")
    assert np.array_equal(again.words, layer.words)
    assert (again.n_states, again.inputs, again.fields, again.valid, again.notes) == (
        layer.n_states,
        layer.inputs,
        layer.fields,
        layer.valid,
        layer.notes,
    )
    assert again.to_yaml() == layer.to_yaml()


@settings(max_examples=24, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_tables_round_trip(seed):
    # hypothesis draws a seed (shrinkable, replayed on failure); the table comes from it,
    # so an example costs one draw instead of one per table entry
    rng = np.random.default_rng(seed)
    n_states = int(rng.integers(1, 9))
    widths = [int(w) for w in rng.integers(1, 3, size=int(rng.integers(0, 4)))]
    stored = bool(rng.integers(2))
    layer = TableLayer(
        "t", n_states, tuple((f"i{k}", w) for k, w in enumerate(widths)), MOTOR_FIELDS, "stored" if stored else "always"
    )
    words = np.zeros(layer.n_words, np.int64)
    for addr in layer.used_addresses():
        nxt = int(rng.integers(0, n_states))
        values = {"dir": int(rng.integers(0, 4)), "mag": int(rng.integers(0, 16))}
        words[addr] = layer.make_word(nxt, values, bool(rng.integers(2)))
    layer = layer.with_words(words)
    again = parse_layer(load_text(layer.to_yaml()))
    assert np.array_equal(again.words, layer.words)


def test_patterns_with_wildcards():
    layer = parse_layer(
        load_text("""
states: 2
inputs: [a, b, c]
table:
  0:
    "1--": {next: 1, dir: left, mag: 1}
    "0-1": {next: 0, dir: right, mag: 2}
    "0-0": {next: 0, dir: forward, mag: 3}
  1: {any: {next: 0, dir: backward, mag: 4}}
""")
    )
    for i in range(8):
        nxt, values, _ = layer.entry(0, i)
        if i & 4:
            assert (nxt, values["dir"], values["mag"]) == (1, 1, 1)
        else:
            assert values["mag"] == (2 if i & 1 else 3)


def test_word_layout_and_decoding():
    layer = load_layer(ROOT / "layers" / "avoid.yaml")  # stored valid bit
    assert layer.word_bits == 4 + 6 + 1
    nxt, data, valid = layer.decoded()
    assert not valid[layer.address(0, 0)] and data[layer.address(0, 0)] == 0
    assert valid[layer.address(1, 0)] and nxt[layer.address(1, 0)] == 2
    assert layer.split_word(int(layer.words[layer.address(1, 3)])) == (2, {"dir": 3, "mag": 15}, True)
