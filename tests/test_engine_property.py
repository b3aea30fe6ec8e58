"""The batched engine agrees with the single-robot reference on random stacks and streams."""

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from support.randstack import random_sensor_stream, random_stack

from subsume import BatchMachine, Machine, load_stack

ROOT = Path(__file__).resolve().parent.parent


def compare(stack, streams, tables=None):
    batch = len(next(iter(streams[0].values())))
    bm = BatchMachine(stack, batch, tables)
    singles = []
    for b in range(batch):
        s = stack
        for name, words in (tables or {}).items():
            s = s.with_layer(name, s.layers[name].with_words(words[b]))
        singles.append(Machine(s))
    for t, sensors in enumerate(streams):
        out = bm.step(sensors)
        for b, m in enumerate(singles):
            ref = m.step({n: int(v[b]) for n, v in sensors.items()})
            for act, msg in ref.items():
                assert (bool(out[act].valid[b]), int(out[act].data[b])) == (msg.valid, msg.data), (t, b, act)
            for n in stack.nodes:
                assert bm.won[n][b] == m.won[n] and bm.count[n][b] == m.count[n]
            for n in stack.layers:
                assert bm.state[n][b] == m.state[n]


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_layers=st.integers(1, 5), batch=st.integers(1, 6), ticks=st.integers(1, 40))
def test_batched_equals_single_on_random_stacks(seed, n_layers, batch, ticks):
    rng = np.random.default_rng(seed)
    stack = random_stack(rng, n_layers=n_layers)
    compare(stack, random_sensor_stream(rng, stack, ticks, batch))


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), batch=st.integers(1, 5))
def test_per_robot_tables(seed, batch):
    rng = np.random.default_rng(seed)
    stack = random_stack(rng, n_layers=3)
    name = sorted(stack.layers)[int(rng.integers(len(stack.layers)))]
    layer = stack.layers[name]
    words = np.tile(layer.words, (batch, 1))
    # each robot gets its own random but well-formed table for that layer
    for b in range(batch):
        for addr in layer.used_addresses():
            words[b, addr] = layer.make_word(
                int(rng.integers(layer.n_states)),
                {f.name: int(rng.integers(1 << f.width)) for f in layer.fields},
                bool(rng.integers(2)),
            )
    compare(stack, random_sensor_stream(rng, stack, 25, batch), {name: words})


def test_examples_batched_equals_single():
    rng = np.random.default_rng(7)
    for path in sorted((ROOT / "examples").glob("*.yaml")):
        stack = load_stack(path)
        compare(stack, random_sensor_stream(rng, stack, 60, 8))


def test_sensor_array_form_and_partial_reset():
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    bm = BatchMachine(stack, 3)
    arr = np.array([[1, 0, 0, 0, 0], [0, 1, 1, 0, 0], [0, 0, 0, 0, 1]])
    as_dict = {n: arr[:, i] for i, n in enumerate(stack.sensors)}
    a = bm.step(arr)["motors"]
    bm2 = BatchMachine(stack, 3)
    b = bm2.step(as_dict)["motors"]
    assert np.array_equal(a.data, b.data) and np.array_equal(a.valid, b.valid)
    bm.reset(np.array([True, False, False]))
    assert bm.state["avoid"][0] == 0 and not bm.valid["avoid"][0] and bm.count["s_avoid"][0] == 0
    assert bm.state["avoid"][1] == 1 and bm.valid["avoid"][1]  # robot 1 saw RS and is not reset
