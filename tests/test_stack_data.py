"""Stacks, layers and worlds are values built from plain data; the engine's registers are public."""

from __future__ import annotations

import dataclasses
import pickle
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from subsume import BatchMachine, Machine, Registers, build_layer, build_stack, load_stack
from subsume.engine import Message
from subsume.layer_spec import load_layer
from subsume.stack_spec import dump_stack, loads_stack, replace_layer, write_stack
from subsume.yamlio import SpecErrors

ROOT = Path(__file__).resolve().parent.parent

SEEK = {
    "states": 1,
    "inputs": ["GL", "GR"],
    "table": {
        0: {
            "00": {"next": 0, "dir": "forward", "mag": 15},
            "01": {"next": 0, "dir": "right", "mag": 3},
            "10": {"next": 0, "dir": "left", "mag": 3},
            "11": {"next": 0, "dir": "forward", "mag": 15},
        }
    },
}


def data() -> dict:
    return {
        "stack": "seek-avoid",
        "sensors": {"GL": 1, "GR": 1, "LS": 1, "RS": 1},
        "actuators": {"motors": "motor"},
        "layers": {"seek": SEEK, "avoid": load_layer(ROOT / "layers" / "avoid.yaml")},
        "nodes": {"s": {"type": "suppress", "hold": 2}},
        "wires": [
            "GL -> seek.GL",
            "GR -> seek.GR",
            "LS -> avoid.LS",
            "RS -> avoid.RS",
            "seek -> s.in",
            "avoid -> s.by",
            "s -> motors",
        ],
    }


def test_a_stack_from_data_equals_the_same_stack_from_yaml(tmp_path):
    built = build_stack(data())
    path = write_stack(tmp_path / "s.yaml", built)
    loaded = load_stack(path)
    assert loaded == built  # same parts, wires, tables
    assert build_stack(loaded.to_dict()) == built  # and back through plain data
    # both step identically
    a, b = Machine(built), Machine(loaded)
    rng = np.random.default_rng(1)
    for _ in range(50):
        s = {n: int(rng.integers(2)) for n in built.sensors}
        assert a.step(s) == b.step(s)


def test_errors_in_plain_data_name_the_key_and_the_file():
    d = data()
    d["wires"] = d["wires"][:-1] + ["s -> wheels"]
    d["nodes"]["s"]["hold"] = -1
    with pytest.raises(SpecErrors) as exc:
        build_stack(d, file="made-in-python")
    text = str(exc.value)
    assert "made-in-python" in text and "'hold'" in text and "wheels" in text and "undriven actuator" in text


def test_models_are_frozen_and_copies_share_nothing_mutable():
    st = build_stack(data())
    with pytest.raises(TypeError):
        st.layers["seek"] = st.layers["avoid"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        st.name = "x"  # type: ignore[misc]  # the point: a frozen field
    with pytest.raises(ValueError):
        st.layers["seek"].words[0] = 1
    other = st.with_layer("seek", st.layers["seek"].with_words(np.zeros(st.layers["seek"].n_words, np.int64)))
    assert other.layer_files is not st.layer_files and other.layers is not st.layers
    assert np.array_equal(st.layers["seek"].words, build_stack(data()).layers["seek"].words)
    assert pickle.loads(pickle.dumps(st)) == st  # worker processes and Dask get it whole


def test_replace_layer_rewires_a_new_geometry_from_sensors():
    st = build_stack(data())
    four = build_layer(
        {
            "states": 2,
            "inputs": ["FL", "FR", "L", "R"],
            "table": {
                0: {"any": {"next": 1, "dir": "forward", "mag": 15}},
                1: {"any": {"next": 0, "dir": "left", "mag": 3}},
            },
        }
    )
    new = replace_layer(st, "avoid", four, frozen=False, file="/tmp/avoid4.yaml")
    assert [str(w) for w in new.wires if w.sink == "avoid"] == [
        "FL -> avoid.FL",
        "FR -> avoid.FR",
        "L -> avoid.L",
        "R -> avoid.R",
    ]
    assert "LS" not in new.sensors and new.sensors["FL"] == 1 and new.frozen["avoid"] is False
    assert new.layer_files["avoid"] == "/tmp/avoid4.yaml" and st.layers["avoid"].inputs == (("LS", 1), ("RS", 1))
    assert "avoid:" in dump_stack(new)
    wide = build_layer({"states": 1, "inputs": ["LS"], "outputs": {"x": 3}, "table": {0: {"any": {"next": 0, "x": 1}}}})
    with pytest.raises(SpecErrors, match="width mismatch"):
        replace_layer(st, "avoid", wide)


def test_registers_round_trip_and_network_is_pure():
    st = loads_stack(
        (ROOT / "examples" / "three_layers.yaml").read_text(), str(ROOT / "examples" / "three_layers.yaml")
    )
    m = Machine(st)
    rng = np.random.default_rng(3)
    sensors = [{n: int(rng.integers(2)) for n in st.sensors} for _ in range(40)]
    for s in sensors[:20]:
        m.step(s)
    snap = m.registers()
    before = m.network(sensors[20])
    assert m.registers() == snap and m.network(sensors[20]) == before  # looking changes nothing
    tail = [m.step(s) for s in sensors[20:]]
    m.reset()
    assert m.registers() == Registers(
        {n: 0 for n in st.layers}, {n: Message(0, False) for n in st.layers}, {n: 0 for n in st.nodes}
    )
    m.load_registers(snap)
    assert [m.step(s) for s in sensors[20:]] == tail
    # the address a layer reads is the one its table is indexed with
    msgs = m.network(sensors[0])
    for name, layer in st.layers.items():
        addr = m.layer_address(name, msgs)
        assert 0 <= addr < layer.n_words and addr >> layer.n_input_bits == m.state[name]
    with pytest.raises(ValueError):
        m.load_registers(replace(snap, count={}))


def test_batch_reset_mask_clears_every_register():
    st = load_stack(ROOT / "examples" / "three_layers.yaml")
    bm = BatchMachine(st, 4)
    rng = np.random.default_rng(5)
    for _ in range(10):
        bm.step({n: rng.integers(0, 2, 4) for n in st.sensors})
    mask = np.array([True, False, True, False])
    bm.reset(mask)
    for regs in (bm.state, bm.data, bm.count, bm.won):
        for arr in regs.values():
            assert not arr[mask].any()
    assert not any(v[mask].any() for v in bm.valid.values())
