"""The generated C99, built with the system compiler (every warning an error) and called
through ctypes, equals Machine tick for tick on random stacks (loops between layers, hold
times, layers without inputs), a 16-layer chain and the example stacks; a wrong table word is seen."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support.randstack import random_sensor_stream, random_stack

from subsume.engine import Machine
from subsume.firmware import c_name, c_sources
from subsume.firmware.native import NativeStack
from subsume.hdl.verify.stacks import chain_stack
from subsume.stack import Stack
from subsume.stack_spec import load_stack

ROOT = Path(__file__).resolve().parent.parent


def same_run(stack: Stack, work: Path, ticks: int, seed: int) -> int:
    """Drive Machine and the C with one sensor stream, with resets on the way; returns ticks compared."""
    rng = np.random.default_rng(seed)
    model, native = Machine(stack), NativeStack(stack, work)
    for t, sensors in enumerate(random_sensor_stream(rng, stack, ticks)):
        if t % 97 == 50:
            model.reset()
            native.reset()
        values = {n: int(v) for n, v in sensors.items()}
        assert native.step(values) == model.step(values), f"tick {t}"
    return ticks


@pytest.mark.parametrize("seed", range(12))
def test_random_stacks_equal_machine(seed: int, tmp_path: Path) -> None:
    rng = np.random.default_rng(1000 + seed)
    stack = random_stack(rng, n_layers=int(rng.integers(1, 6)), n_sensors=int(rng.integers(1, 4)))
    assert same_run(stack, tmp_path, 400, seed) == 400


def test_a_16_layer_chain_equals_machine(tmp_path: Path) -> None:
    assert same_run(chain_stack(16, seed=5, hold=3), tmp_path, 500, 5) == 500


def test_example_stacks_equal_machine(tmp_path: Path) -> None:
    stacks = [load_stack(ROOT / "examples" / f) for f in ("three_layers.yaml", "avoid_over_wander.yaml")]
    stacks.append(load_stack(ROOT / "examples" / "navigate" / "stack.yaml"))
    for i, stack in enumerate(stacks):
        same_run(stack, tmp_path / str(i), 300, i)


def test_a_wrong_table_word_is_seen(tmp_path: Path) -> None:
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    bad = stack
    for name, layer in stack.layers.items():  # the lowest data bit of every word of every layer
        bad = bad.with_layer(name, layer.with_words(layer.words ^ (2 if layer.valid == "stored" else 1)))
    rng = np.random.default_rng(0)
    model, native = Machine(stack), NativeStack(bad, tmp_path)
    stream = [{n: int(v) for n, v in s.items()} for s in random_sensor_stream(rng, stack, 200)]
    assert any(native.step(s) != model.step(s) for s in stream)


def test_names_become_c_identifiers() -> None:
    assert c_name("avoid-over-wander") == "avoid_over_wander"
    assert c_name("3x") == "s_3x" and c_name("int") == "s_int" and c_name("") == "stack"
    src = c_sources(load_stack(ROOT / "examples" / "three_layers.yaml"))
    assert "malloc" not in src.source and "static const" in src.source
    assert set(src.files) == {f"{src.prefix}.h", f"{src.prefix}.c"}
