"""Defined after reset in every simulator: plain Verilog benches (no cocotb) on Icarus,
-g2005 and -g2012, both reset styles, BRAM and LUT ROMs, over stacks made to stress it.

Each bench compares every actuator port and every layer/node register with the Python
Machine tick for tick and counts any x/z bit on a port or register after reset (with
declaration initialisers: from time 0)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from subsume.hdl.build.emit import emit
from subsume.hdl.gateware.components import rom_words
from subsume.hdl.verify.plain import GENERATIONS, STYLES, bench_source, run_bench, run_plain
from subsume.hdl.verify.stacks import STRESS, stress_stack
from subsume.hdl.verify.vectors import random_vectors

TICKS = 1500


@pytest.mark.slow
@pytest.mark.parametrize("rom", ["bram", "lut"])
@pytest.mark.parametrize("kind", STRESS)
def test_plain_benches_see_no_x_and_equal_machine(tmp_path: Path, kind: str, rom: str) -> None:
    stack = stress_stack(kind, seed=4)
    vectors = random_vectors(stack, TICKS, rom, seed=7, reset_rate=0.005)
    assert vectors.stats["resets"] >= 2  # resets in the middle of a run, not only at the start
    results = run_plain(stack, vectors, tmp_path, rom=rom)
    assert set(results) == {(s, g) for s in STYLES for g in GENERATIONS}
    for (style, gen), res in results.items():
        assert res.passed, f"{style} -g{gen}: {res.errors} differences, {res.unknown} x/z: {res.lines[:3]}"
        assert res.ticks == len(vectors.ticks)


def test_stress_stacks_have_their_shapes() -> None:
    loop = stress_stack("loop")
    assert loop.driver("A", "b") == "B" and loop.driver("gate", "in") == "A" and loop.driver("B", "a") == "gate"
    assert loop.driver("quiet", "by") in loop.nodes  # an inhibitor driven by a node
    deep = stress_stack("deep16")
    assert len(deep.layers) == 16 and deep.driver("l0", "fb") == "n15"
    tiny = stress_stack("tiny")
    assert {n for n, lay in tiny.layers.items() if lay.n_states == 1} == {"const0", "one", "echo"}
    assert {n for n, lay in tiny.layers.items() if not lay.inputs} == {"const0", "osc"}


def test_plain_bench_catches_a_flipped_bit(tmp_path: Path) -> None:
    stack = stress_stack("loop", seed=4)
    vectors = random_vectors(stack, 600, "bram", seed=1)
    words = rom_words(stack.layers["B"])
    words[0] ^= 1 << 3  # state 0, input 0 (the first edge after a reset reads it): the next-state bit
    results = run_plain(stack, vectors, tmp_path, tables={"B": words}, styles=("assert",), generations=("2005",))
    res = results[("assert", "2005")]
    assert res.errors > 0 and res.unknown == 0 and any(line.startswith("DIFF") for line in res.lines)


def test_plain_bench_sees_an_uninitialised_register(tmp_path: Path) -> None:
    """The bug this suite exists for: a BRAM read register without an initial value. In a
    layer loop it is x before the first edge, which a bench with `reg rst = 1;` must see."""
    stack = stress_stack("loop", seed=4)
    vectors = random_vectors(stack, 50, "bram", seed=1)
    files = emit(stack, tmp_path / "hdl")
    text = files["verilog"].read_text()
    broken, n = re.subn(r"(reg \[\d+:0\] word) = \d+'h[0-9a-f]+;", r"\1;", text)
    assert n == 2  # the two layers' read registers
    files["verilog"].write_text(broken)
    ports = {p["name"]: (p["dir"], p["width"]) for p in json.loads(files["ports"].read_text())["ports"]}
    regmap = json.loads(files["regmap"].read_text())
    tb, vin, vexp = bench_source(stack, vectors, ports, regmap, "init", "vin.hex", "vexp.hex")
    for name, text in (("tb.v", tb), ("vin.hex", vin), ("vexp.hex", vexp)):
        (tmp_path / name).write_text(text)
    res = run_bench(tmp_path, files["verilog"], "2012")
    assert res.unknown > 0 and not res.passed
