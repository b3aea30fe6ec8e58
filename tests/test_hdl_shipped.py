"""The shipped .v and .il files are proved equal to the design the proofs cover (Yosys
equivalence after memory_map), and one ROM bit flipped in a shipped .v is caught."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from subsume.hdl.build.emit import emit, layer_module_name, top_name
from subsume.hdl.gateware.components import TableLayerHW
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.verify.shipped import prove_files_equal
from subsume.stack_spec import load_stack

# end to end: left out by ./run test, run by ./run test --all and CI
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


def flip_first_rom_bit(text: str) -> str:
    """The first ROM entry of the text with its lowest bit flipped."""
    m = re.search(r"rom\[(\d+)\] = (\d+)'h([0-9a-f]+);", text)
    assert m, "no ROM initialiser in the Verilog"
    flipped = f"rom[{m.group(1)}] = {m.group(2)}'h{int(m.group(3), 16) ^ 1:x};"
    return text[: m.start()] + flipped + text[m.end() :]


@pytest.mark.parametrize("rom,pipeline", [("bram", 0), ("lut", 0), ("bram", 2)])
def test_shipped_files_equal_the_proved_design(rom: str, pipeline: int, tmp_path: Path) -> None:
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    files = emit(stack, tmp_path / "hw", rom=rom, pipeline=pipeline)
    name = top_name(stack)
    design = StackTop(stack, rom=rom, pipeline=pipeline)
    results = prove_files_equal(design, name, [files["verilog"], files["rtlil"]], tmp_path / "eq")
    assert [r.passed for r in results] == [True, True], results[0].log[-2000:]
    layer = next(iter(stack.layers))
    hw = TableLayerHW(stack.layers[layer], rom=rom)
    (lay,) = prove_files_equal(hw, layer_module_name(layer), [files[f"{layer}.v"]], tmp_path / "eq_layer")
    assert lay.passed


def test_a_rom_bit_flipped_in_the_shipped_verilog_is_caught(tmp_path: Path) -> None:
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    files = emit(stack, tmp_path / "hw")
    mutant = tmp_path / "mutant.v"
    mutant.write_text(flip_first_rom_bit(files["verilog"].read_text()))
    (res,) = prove_files_equal(StackTop(stack), top_name(stack), [mutant], tmp_path / "eq")
    assert not res.passed and "unproven" in res.log
