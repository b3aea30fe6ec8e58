"""Encoding: layer table <-> bit chromosome, exact both ways, constraints honoured."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from subsume.genetics.encoding import Constraints, Encoding
from subsume.layer import MOTOR_FIELDS, Field, TableLayer
from subsume.layer_spec import load_layer


def paper_layer() -> TableLayer:
    return TableLayer("avoid", 8, (("FL", 1), ("FR", 1), ("L", 1), ("R", 1)))


def test_paper_geometry_is_128_words_of_9_bits():
    enc = Encoding(paper_layer())
    assert enc.n_segments == 128 and enc.segment_bits == 9 and enc.length == 1152


def test_unconstrained_segments_are_the_memory_words_msb_first():
    layer = load_layer("layers/avoider_paper.yaml")
    enc = Encoding(layer)
    chrom = enc.encode(layer.words)
    nb = layer.word_bits
    for addr in range(enc.n_segments):
        word = int(layer.words[addr])
        assert "".join(map(str, chrom[enc.segment_of(addr)])) == format(word, f"0{nb}b")
    # Table I, state 0 inputs 00: next 0000, dir 00, mag 1111
    assert "".join(map(str, chrom[:10])) == "0000001111"


def test_unreachable_states_decode_to_zero():
    layer = TableLayer("x", 12, (("LS", 1), ("RS", 1)))
    enc = Encoding(layer)
    words = enc.decode(np.ones(enc.length, np.uint8))
    assert words.shape == (64,)
    assert np.all(words[48:] == 0) and np.all(words[:48] != 0)


@st.composite
def geometry_and_constraints(draw):
    n_states = draw(st.integers(1, 12))
    n_inputs = draw(st.integers(0, 3))
    inputs = tuple((f"i{k}", draw(st.integers(1, 2))) for k in range(n_inputs))
    valid = draw(st.sampled_from(["always", "stored"]))
    custom = draw(st.booleans())
    fields = (Field("a", 3), Field("b", 1)) if custom else MOTOR_FIELDS
    layer = TableLayer("g", n_states, inputs, fields, valid)
    fixed, allowed, ranges = {}, {}, {}
    first, second = fields[0], fields[1]
    choice = draw(st.sampled_from(["none", "fixed", "allowed", "range", "mixed"]))
    if choice in ("fixed", "mixed"):
        fixed[second.name] = draw(st.integers(0, (1 << second.width) - 1))
    if choice in ("allowed", "mixed"):
        vals = draw(
            st.lists(st.integers(0, (1 << first.width) - 1), min_size=1, max_size=1 << first.width, unique=True)
        )
        allowed[first.name] = vals
    if choice == "range":
        lo = draw(st.integers(0, (1 << second.width) - 1))
        hi = draw(st.integers(lo, (1 << second.width) - 1))
        ranges[second.name] = [lo, hi]
    if valid == "stored" and draw(st.booleans()):
        fixed["valid"] = True
    return layer, Constraints.build(fields, valid == "stored", fixed, allowed, ranges)


@settings(max_examples=150, deadline=None)
@given(geometry_and_constraints(), st.integers(0, 2**32 - 1))
def test_round_trip_table_chromosome_table(gc, seed):
    layer, cons = gc
    enc = Encoding(layer, cons)
    rng = np.random.default_rng(seed)
    chrom = enc.random(rng, 3)
    words = enc.decode(chrom)
    # every decoded word honours the constraints, so encoding it is exact
    assert np.array_equal(enc.encode(words), chrom)
    assert np.array_equal(enc.decode(enc.encode(words)), words)
    for name, value in cons.fixed:
        shift = enc._slot_shift[name]
        assert np.all((words[:, : enc.n_segments] >> shift) & ((1 << enc._slot_width[name]) - 1) == value)
    for name, values in cons.allowed:
        shift = enc._slot_shift[name]
        got = (words[:, : enc.n_segments] >> shift) & ((1 << enc._slot_width[name]) - 1)
        assert set(np.unique(got)) <= set(values)
    nxt, _, _ = layer.decoded(words)
    assert np.all(nxt[:, : enc.n_segments] < layer.n_states)


@settings(max_examples=150, deadline=None)
@given(geometry_and_constraints(), st.integers(0, 2**32 - 1))
def test_round_trip_any_bits_through_canonical(gc, seed):
    layer, cons = gc
    enc = Encoding(layer, cons)
    bits = np.random.default_rng(seed).integers(0, 2, size=(4, enc.length)).astype(np.uint8)
    canon = enc.canonical(bits)
    assert np.array_equal(enc.decode(canon), enc.decode(bits))  # canonical changes no meaning
    assert np.array_equal(enc.encode(enc.decode(bits)), canon)  # and is what encoding gives back
    assert np.array_equal(enc.canonical(canon), canon)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_round_trip_layer_yaml(seed):
    # chromosome -> layer -> YAML -> layer -> chromosome, through the real layer parser
    from subsume.layer_spec import parse_layer
    from subsume.yamlio import load_text

    layer = paper_layer()
    enc = Encoding(layer)
    chrom = enc.random(np.random.default_rng(seed), 1)[0]
    text = enc.decode_layer(chrom).to_yaml()
    back = parse_layer(load_text(text))
    assert np.array_equal(enc.encode(back.words), chrom)


def test_constraints_shrink_the_chromosome():
    layer = paper_layer()
    cons = Constraints.build(
        layer.fields, False, allowed={"dir": ["forward", "left", "right"]}, ranges={"mag": [3, 15]}
    )
    enc = Encoding(layer, cons)
    assert enc.segment_bits == 3 + 2 + 4
    cons = Constraints.build(layer.fields, False, fixed={"mag": 15}, allowed={"dir": ["forward", "left"]})
    enc = Encoding(layer, cons)
    assert enc.segment_bits == 3 + 1
    words = enc.decode(enc.random(np.random.default_rng(0), 5))
    assert np.all(words[:, :128] & 0xF == 15)


def test_encode_rejects_tables_that_break_constraints():
    layer = load_layer("layers/avoider_paper.yaml")
    cons = Constraints.build(layer.fields, False, allowed={"dir": ["forward", "left", "right"]})
    with pytest.raises(ValueError, match="not among the allowed"):
        Encoding(layer, cons).encode(layer.words)  # the avoider backs up


def test_bad_constraints_are_reported():
    with pytest.raises(ValueError, match="no output field"):
        Constraints.build(MOTOR_FIELDS, False, fixed={"speed": 3})
    with pytest.raises(ValueError, match="unknown value"):
        Constraints.build(MOTOR_FIELDS, False, allowed={"dir": ["up"]})
    with pytest.raises(ValueError, match="both fixed"):
        Constraints.build(MOTOR_FIELDS, False, fixed={"mag": 1}, ranges={"mag": [0, 3]})
