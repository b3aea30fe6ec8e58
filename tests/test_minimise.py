"""Minimisation: the minimal layer gives the same messages as the original on every input stream."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from subsume.cli.main import main
from subsume.engine import Machine
from subsume.layer import Field, TableLayer
from subsume.layer_spec import load_layer
from subsume.minimise import effective_states, minimise, reachable_states
from subsume.stack_spec import build_stack

FIELDS = (Field("a", 1), Field("b", 1))


def one_layer_stack(layer):
    ins = [n for n, _ in layer.inputs]
    return build_stack(
        {
            "stack": "one",
            "sensors": dict(layer.inputs),
            "actuators": {"out": {f.name: f.width for f in layer.fields}},
            "layers": {"L": layer},
            "wires": [f"{n} -> L.{n}" for n in ins] + ["L -> out"],
        }
    )


def random_layer(rng, n_states, n_inputs, stored, copies=1):
    """A random machine; with copies > 1 every state is duplicated (same row, next states to any copy)."""
    inputs = tuple((f"i{k}", 1) for k in range(n_inputs))
    base = TableLayer("L", n_states * copies, inputs, FIELDS, "stored" if stored else "always")
    rows = [
        [
            (
                int(rng.integers(n_states)),
                {"a": int(rng.integers(2)), "b": int(rng.integers(2))},
                bool(rng.random() < 0.7),
            )
            for _ in range(1 << n_inputs)
        ]
        for _ in range(n_states)
    ]
    words = np.zeros(base.n_words, np.int64)
    for s in range(n_states * copies):
        for i, (nxt, vals, valid) in enumerate(rows[s % n_states]):
            copy = int(rng.integers(copies))
            words[base.address(s, i)] = base.make_word(nxt + n_states * copy, vals, valid)
    return base.with_words(words)


def same_messages(a, b, rng, ticks=60):
    ma, mb = Machine(one_layer_stack(a)), Machine(one_layer_stack(b))
    names = [n for n, _ in a.inputs]
    for _ in range(ticks):
        sensors = {n: int(rng.integers(2)) for n in names}
        assert ma.step(sensors)["out"] == mb.step(sensors)["out"]


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_states=st.integers(1, 6),
    n_inputs=st.integers(0, 3),
    stored=st.booleans(),
    copies=st.integers(1, 3),
)
def test_minimal_layer_behaves_the_same(seed, n_states, n_inputs, stored, copies):
    rng = np.random.default_rng(seed)
    layer = random_layer(rng, n_states, n_inputs, stored, copies)
    m = minimise(layer)
    assert m.states <= min(m.reachable, n_states)  # copies always merge back
    assert m.layer.n_state_bits <= layer.n_state_bits and m.layer.n_states == m.states
    for _ in range(3):
        same_messages(layer, m.layer, rng)
    again = minimise(m.layer)
    assert again.states == m.states and again.reachable == m.states  # minimal is a fixed point
    assert effective_states(layer) == m.states


def test_unreachable_and_equivalent_states_of_the_paper_avoider(tmp_path, capsys):
    layer = load_layer("layers/avoider_paper.yaml")
    m = minimise(layer)
    assert m.reachable == 12 and m.states == 11
    assert (4, 11) in m.classes  # turn right then back to 0, twice
    out = tmp_path / "min.yaml"
    assert main(["table", "layers/avoider_paper.yaml", "--minimise", "-o", str(out)]) == 0
    assert "effective states 11" in capsys.readouterr().out
    written = load_layer(out)
    assert written.n_states == 11 and "minimised from" in written.notes
    same_messages(layer, written, np.random.default_rng(1), ticks=200)


def test_unreachable_states_go():
    base = TableLayer("L", 4, (("x", 1),), FIELDS, "always")
    words = np.zeros(base.n_words, np.int64)
    for s in range(4):  # 0 <-> 1 on x; 2 and 3 point at each other but nothing reaches them
        for i in range(2):
            words[base.address(s, i)] = base.make_word({0: i, 1: 0, 2: 3, 3: 2}[s], {"a": s & 1, "b": 0})
    layer = base.with_words(words)
    assert reachable_states(layer) == [0, 1]
    assert minimise(layer).states == 2 and minimise(layer).layer.n_state_bits == 1


def test_output_needs_minimise():
    assert main(["table", "layers/avoider_paper.yaml", "-o", "x.yaml"]) == 2
