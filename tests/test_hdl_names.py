"""Generated names never collide with Verilog-2005 or SystemVerilog-2017 reserved words:
every reserved word as a sensor (a top port), some as stack, layer and node names; the
Verilog compiles with iverilog -g2005 and -g2012 and a plain bench drives it by the names
ports.json gives."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from subsume.hdl.build.emit import emit
from subsume.hdl.gateware.names import (
    RESERVED,
    SYSTEMVERILOG_2017,
    VERILOG_2005,
    safe_module_name,
    verilog_name,
)
from subsume.hdl.verify.plain import run_plain
from subsume.hdl.verify.vectors import random_vectors
from subsume.stack_spec import build_stack

WORDS = sorted(RESERVED)
CHUNKS = 4


def _stack(words: list[str], k: int):
    """Sensors named after ``words[3:]``, each wired to its own actuator; the stack and two
    layers named ``words[0..1]``, a suppressor named ``words[2]``."""
    stack_name, la, lb, node = words[0], words[1], words[2], words[3]
    sensors = words[4:]
    layer = {
        "states": 2,
        "inputs": ["x"],
        "outputs": {"v": 1},
        "valid": "stored",
        "table": {
            0: {"0": {"next": 1, "v": 1, "valid": True}, "1": {"next": 0, "v": 0, "valid": False}},
            1: {"any": {"next": 0, "v": 1, "valid": True}},
        },
    }
    doc = {
        "stack": stack_name,
        "sensors": {s: 1 for s in sensors},
        "actuators": {f"o{i}": {"v": 1} for i in range(len(sensors))} | {"out": {"v": 1}},
        "layers": {la: dict(layer), lb: dict(layer)},
        "nodes": {node: {"type": "suppress", "hold": 1}},
        "wires": [f"{s} -> o{i}" for i, s in enumerate(sensors)]
        + [
            f"{sensors[0]} -> {la}.x",
            f"{sensors[1]} -> {lb}.x",
            f"{la} -> {node}.in",
            f"{lb} -> {node}.by",
            f"{node} -> out",
        ],
    }
    return build_stack(doc, file=f"<keywords{k}>")


def test_the_lists_are_the_standards() -> None:
    assert len(VERILOG_2005) > 120 and {"uwire", "pulsestyle_ondetect", "showcancelled"} <= VERILOG_2005
    assert len(SYSTEMVERILOG_2017) > 120 and {"always_ff", "logic", "const", "nettype"} <= SYSTEMVERILOG_2017
    assert not VERILOG_2005 & SYSTEMVERILOG_2017
    assert safe_module_name("const") == "const_" and safe_module_name("paper-avoider") == "paper_avoider"
    assert verilog_name("logic") == "\\logic " and verilog_name("motors_dir") == "motors_dir"


@pytest.mark.slow
@pytest.mark.parametrize("k", range(CHUNKS))
def test_reserved_words_as_names_compile_and_run(tmp_path: Path, k: int) -> None:
    words = WORDS[k::CHUNKS]
    stack = _stack(words, k)
    files = emit(stack, tmp_path / "hdl")
    assert files["verilog"].name == f"{words[0]}_.v"  # the module is renamed, not escaped
    ports = json.loads(files["ports"].read_text())
    assert ports["module"] == f"{words[0]}_"
    spelled = {p["name"]: p["verilog"] for p in ports["ports"]}
    for s in stack.sensors:
        assert spelled[s] == f"\\{s} ", f"{s} is not escaped in the Verilog"
    for path in [files["verilog"], *(p for w, p in files.items() if w.endswith(".v") and w != "verilog")]:
        for gen in ("2005", "2012"):
            proc = subprocess.run(
                ["iverilog", f"-g{gen}", "-o", str(tmp_path / "a.out"), str(path)],
                capture_output=True,
                text=True,
                check=False,
            )
            assert proc.returncode == 0, f"{path.name} -g{gen}: {proc.stderr[:400]}"
    vectors = random_vectors(stack, 200, seed=k)
    for (style, gen), res in run_plain(stack, vectors, tmp_path / "bench").items():
        assert res.passed, f"{style} -g{gen}: {res.lines[:3]}"
