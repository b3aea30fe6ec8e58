"""Emission: files, port names a plain Verilog testbench can use, memory images, CLI."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from subsume.cli.main import main
from subsume.engine import Machine
from subsume.hdl.build.emit import emit, hex_image, mif_image, top_name
from subsume.hdl.gateware.components import rom_words
from subsume.hdl.gateware.top import StackTop, top_ports
from subsume.hdl.verify.stacks import random_layer
from subsume.layer import unpack_fields
from subsume.stack_spec import load_stack, loads_stack
from subsume.yamlio import SpecError

ROOT = Path(__file__).resolve().parent.parent


def test_emit_writes_top_layers_and_images(tmp_path: Path) -> None:
    stack = load_stack(ROOT / "examples" / "three_layers.yaml")
    files = emit(stack, tmp_path)
    name = top_name(stack)
    assert name == "arrive_avoid_seek"
    verilog = (tmp_path / f"{name}.v").read_text()
    assert f"module {name}(" in verilog.replace(" (", "(")
    for layer in stack.layers:
        assert f"module \\{name}.{layer}" in verilog
        assert f"module layer_{layer}" in (tmp_path / "layers" / f"{layer}.v").read_text()
        assert (tmp_path / "layers" / f"{layer}.il").read_text().startswith(("attribute", "autoidx", "module", "\\"))
    assert (tmp_path / f"{name}.il").exists()
    ports = json.loads(files["ports"].read_text())
    assert [p["name"] for p in ports["ports"]] == [
        "clk",
        "rst",
        "LS",
        "RS",
        "GL",
        "GR",
        "AT",
        "motors_dir",
        "motors_mag",
        "motors_valid",
    ]


def test_memory_images_match_the_table() -> None:
    stack = load_stack(ROOT / "examples" / "avoid.yaml")
    lay = stack.layers["avoider"]  # 12 states -> 4 state bits, 2 inputs: 64 words x 10 bits
    hex_lines = [ln for ln in hex_image(lay).splitlines() if not ln.startswith("//")]
    assert len(hex_lines) == 64 and all(len(ln) == 3 for ln in hex_lines)
    assert [int(h, 16) for h in hex_lines] == [int(w) for w in lay.words]
    # the paper's Table I, state 0 inputs 00: next 0000, dir 00, magnitude 1111
    assert int(hex_lines[0], 16) == 0b0000_00_1111
    mif = mif_image(lay)
    assert "WIDTH=10;" in mif and "DEPTH=64;" in mif and "    01 : 040;" in mif  # 01 -> state 1, stop
    assert mif.rstrip().endswith("END;")


def test_hex_image_equals_subsume_table_hex(tmp_path: Path, capsys) -> None:
    """The .hex image keeps the stored word bits, data of invalid words included: the same
    lines as `subsume table --format hex`. Only the Verilog's ROM clears those data bits."""
    lay = random_layer("evolved", 3, [("a", 1), ("b", 2)], "stored", np.random.default_rng(2))
    words = np.asarray(lay.words)
    assert ((words & 1) == 0).any() and (words[(words & 1) == 0] >> 1 & 0x3F).any()  # invalid, with data
    path = lay.save(tmp_path / "evolved.yaml")
    assert main(["table", str(path), "--format", "hex"]) == 0
    printed = capsys.readouterr().out.split()
    image = [ln for ln in hex_image(lay).splitlines() if not ln.startswith("//")]
    assert image == printed and len(image) == lay.n_words
    assert "valid 0 keeps its stored data" in hex_image(lay).splitlines()[0]
    mif_words = [int(ln.split(":")[1].strip(" ;"), 16) for ln in mif_image(lay).splitlines() if " : " in ln]
    assert mif_words == [int(w) for w in words]
    rom = rom_words(lay)
    assert all(r == w if w & 1 else r == w & ~(0x3F << 1) for r, w in zip(rom, words))


def test_port_name_clash_is_a_spec_error() -> None:
    stack = loads_stack(
        """
sensors: {rst: 1}
actuators: {motors: motor}
layers:
  a: {states: 1, inputs: [x], table: {0: {any: {next: 0, dir: forward, mag: 1}}}}
wires: [rst -> a.x, a -> motors]
""",
        "clash.yaml",
    )
    with pytest.raises(SpecError, match="rst"):
        top_ports(stack)
    with pytest.raises(SpecError):
        StackTop(stack)


def test_plain_verilog_testbench_drives_the_top(tmp_path: Path) -> None:
    """A hand-written testbench that knows only the documented port names."""
    stack = load_stack(ROOT / "examples" / "avoid.yaml")
    emit(stack, tmp_path)
    seq = [(0, 0), (0, 1), (0, 0), (0, 0), (1, 1), (0, 0), (0, 0), (0, 0), (0, 0), (0, 0), (1, 0), (0, 0)]
    body = "\n".join(
        f'    LS = {ls}; RS = {rs}; #5 clk = 1; #5 $display("%0d %0d %0d", motors_dir, motors_mag, '
        f"motors_valid); clk = 0;"
        for ls, rs in seq
    )
    (tmp_path / "tb.v").write_text(f"""`timescale 1ns/1ps
module tb;
  reg clk = 0, rst = 1, LS = 0, RS = 0;
  wire [1:0] motors_dir; wire [3:0] motors_mag; wire motors_valid;
  paper_avoider dut(.clk(clk), .rst(rst), .LS(LS), .RS(RS),
                    .motors_dir(motors_dir), .motors_mag(motors_mag), .motors_valid(motors_valid));
  initial begin
    #5 clk = 1; #5 clk = 0; rst = 0;
{body}
    $finish;
  end
endmodule
""")
    iverilog = shutil.which("iverilog")
    assert iverilog, "Icarus Verilog (iverilog) is required"
    subprocess.run([iverilog, "-g2005", "-o", "tb.vvp", "tb.v", "paper_avoider.v"], cwd=tmp_path, check=True)
    out = subprocess.run(["vvp", "-n", "tb.vvp"], cwd=tmp_path, check=True, capture_output=True, text=True).stdout
    got = [tuple(map(int, ln.split())) for ln in out.splitlines() if ln and ln[0].isdigit()]
    m = Machine(stack)
    want = []
    for ls, rs in seq:
        msg = m.step({"LS": ls, "RS": rs})["motors"]
        f = unpack_fields(stack.actuators["motors"], msg.data)
        want.append((f["dir"], f["mag"], int(msg.valid)))
    assert got == want


def test_cli_hdl_with_check(tmp_path: Path, capsys) -> None:
    out = tmp_path / "build"
    assert main(["hdl", str(ROOT / "examples" / "avoid_over_wander.yaml"), "-o", str(out), "--check", "2000"]) == 0
    text = capsys.readouterr().out
    assert "amaranth sim vs Machine" in text and ": equal" in text
    assert (out / "avoid_over_wander.v").exists()
    for layer in ("wander", "avoid"):
        for ext in ("v", "il", "hex", "mif"):
            assert (out / "layers" / f"{layer}.{ext}").exists()


def test_cli_hdl_reports_spec_errors(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "sensors: {clk: 1}\nactuators: {motors: motor}\nlayers:\n"
        "  a: {states: 1, inputs: [x], table: {0: {any: {next: 0, dir: forward, mag: 1}}}}\n"
        "wires: [clk -> a.x, a -> motors]\n"
    )
    assert main(["hdl", str(bad), "-o", str(tmp_path / "b")]) == 2
    assert "clk" in capsys.readouterr().err
