"""Write a stack's hardware out: Verilog and RTLIL of the top and of each layer, memory images.

``emit(stack, out_dir)`` writes::

    <top>.v  <top>.il             the whole stack (module <top>, ports in docs/hdl.md)
    <top>.ports.json              the port list (name, direction, width) and reset state
    layers/<layer>.v  .il         each layer alone, module layer_<layer>
    layers/<layer>.hex            its ROM for $readmemh, one word per line in address order
    layers/<layer>.mif            its ROM for Quartus (the paper's MAX II flow)

The Verilog is Amaranth's (through its bundled Yosys), with the ROM contents inline,
so it simulates and synthesizes on its own; the .hex/.mif files serve flows that load
memories from files.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from amaranth.back import rtlil, verilog

from subsume.atomic import atomic_write
from subsume.hdl.gateware.components import NodeHW, TableLayerHW
from subsume.hdl.gateware.top import StackTop, module_name, top_ports
from subsume.layer import TableLayer
from subsume.stack import Stack

__all__ = [
    "emit",
    "hex_image",
    "layer_module_name",
    "mif_image",
    "port_list",
    "register_map",
    "to_rtlil",
    "to_verilog",
    "top_name",
    "verilog_port_names",
]


def top_name(stack: Stack) -> str:
    return module_name(stack.name)


def layer_module_name(layer: str) -> str:
    return module_name("layer_" + layer)


def to_verilog(top, name: str) -> str:
    return verilog.convert(top, name=name, emit_src=False)


def to_rtlil(top, name: str) -> str:
    return rtlil.convert(top, name=name, emit_src=False)


# The images keep the stored word bits, as `subsume table --format hex` prints them. The
# Verilog's own ROM clears the data of a word whose valid bit is 0 (see rom_words), so a
# flow that loads an image into its own memory must treat data as zero when valid is 0.
INVALID_NOTE = "a word with valid 0 keeps its stored data bits: read its data as 0"


def hex_image(layer: TableLayer, words: Sequence[int] | np.ndarray | None = None) -> str:
    """The table as $readmemh text: one hex word per line, address 0 first, the stored word
    bits (the lines ``subsume table --format hex`` prints)."""
    w = layer.words if words is None else words
    digits = max(1, math.ceil(layer.word_bits / 4))
    head = (
        f"// {layer.name}: {layer.n_words} words x {layer.word_bits} bits, address = state[{layer.n_state_bits}]"
        f" || inputs[{layer.n_input_bits}], word = next_state || data"
        + (f" || valid; {INVALID_NOTE}" if layer.valid == "stored" else "")
        + "\n"
    )
    return head + "".join(f"{int(x):0{digits}x}\n" for x in w)


def mif_image(layer: TableLayer, words: Sequence[int] | np.ndarray | None = None) -> str:
    """The table as an Altera/Intel Memory Initialization File (stored word bits, as :func:`hex_image`)."""
    w = layer.words if words is None else words
    adigits = max(1, math.ceil(layer.n_address_bits / 4))
    ddigits = max(1, math.ceil(layer.word_bits / 4))
    lines = [
        f"-- {layer.name}: address = state || inputs, word = next_state || data"
        + (f" || valid; {INVALID_NOTE}" if layer.valid == "stored" else ""),
        f"WIDTH={layer.word_bits};",
        f"DEPTH={layer.n_words};",
        "ADDRESS_RADIX=HEX;",
        "DATA_RADIX=HEX;",
        "CONTENT BEGIN",
    ]
    lines += [f"    {a:0{adigits}X} : {int(x):0{ddigits}X};" for a, x in enumerate(w)]
    lines.append("END;")
    return "\n".join(lines) + "\n"


def verilog_port_names(verilog_text: str, module: str) -> dict[str, str]:
    """Port name -> the identifier as ``module``'s header in ``verilog_text`` writes it
    (``\\logic `` for a port named after a reserved word)."""
    m = re.search(r"^module\s+\\?" + re.escape(module) + r"\s*\((.*?)\);", verilog_text, re.S | re.M)
    if not m:
        raise RuntimeError(f"module {module} not found in the emitted Verilog")
    out = {}
    for tok in re.findall(r"\\\S+ |[A-Za-z_][\w$]*", m.group(1)):
        out[tok[1:-1] if tok.startswith("\\") else tok] = tok
    return out


def port_list(stack: Stack, verilog_text: str | None = None) -> dict:
    """The top's ports and reset state, as written to <top>.ports.json. With the emitted
    Verilog, each port also gets ``verilog``: its identifier as the Verilog spells it."""
    module = top_name(stack)
    spelled = verilog_port_names(verilog_text, module) if verilog_text is not None else {}
    return {
        "module": module,
        "ports": [
            {"name": n, "dir": d, "width": w, **({"verilog": spelled[n]} if n in spelled else {})}
            for n, (d, w) in top_ports(stack).items()
        ],
        "clock": "clk, rising edge; one edge = one tick of subsume.engine.Machine",
        "reset": "rst: synchronous, active high; every layer to state 0 with data 0 and valid 0, "
        "every hold counter to 0",
        "contract": "apply sensor inputs, one rising edge of clk, then the outputs equal Machine.step(inputs)",
    }


def _modules(text: str) -> dict[str, str]:
    """Verilog module name (escapes removed) -> its text."""
    out = {}
    for m in re.finditer(r"^module\s+\\?(\S+)\s*\(.*?^endmodule", text, re.S | re.M):
        out[m.group(1)] = m.group(0)
    return out


def _declared(module_text: str, name: str) -> str | None:
    m = re.search(r"^\s*(reg|wire)\s+(?:\[\d+:\d+\]\s+)?" + re.escape(name) + r"\b", module_text, re.M)
    return m.group(1) if m else None


def _register_for(module_text: str, name: str, inst: str) -> str:
    """The reg holding signal ``name``: itself, or the reg Yosys kept when it merged the two
    (``assign state = rd__addr;`` when the ROM address is the state alone)."""
    seen = [name]
    while _declared(module_text, name) != "reg":
        m = re.search(r"^\s*assign\s+" + re.escape(name) + r"\s*=\s*(\\?[\w$.]+)\s*;", module_text, re.M)
        if not m or m.group(1) in seen:
            raise RuntimeError(f"{inst}: register {seen[0]} not found in the emitted Verilog")
        name = m.group(1)
        seen.append(name)
    return name


def register_map(top: StackTop, verilog_text: str, name: str) -> dict:
    """Where a Verilog testbench finds each register of each layer and node.

    ``instances`` maps a layer or node to its Verilog instance name (its own name unless
    Amaranth had to rename it), ``deposit`` to {register: Verilog name}. ``read`` lists the
    observed signals (state/data/valid/count); a name missing there is a constant 0
    (a node with hold 0 has no counter).
    """
    mods = _modules(verilog_text)
    # instances in the top: "  \<top>.<part>[$N]  <instance> (" (Amaranth renames a
    # submodule whose name another signal of the top already uses)
    insts = {}
    for m in re.finditer(r"^\s+\\(\S+)\s+\\?(\S+)\s*\(", mods.get(name, ""), re.M):
        part = re.sub(r"\$\d+$", "", m.group(1)[len(name) + 1 :])
        insts[part] = (m.group(1), m.group(2))
    deposit: dict[str, dict[str, str]] = {}
    read: dict[str, dict[str, str | None]] = {}
    instances: dict[str, str] = {}
    parts: dict[str, TableLayerHW | NodeHW] = {**top.layer_hw, **top.node_hw}
    for inst, hw in parts.items():
        if inst not in insts:
            raise RuntimeError(f"no instance of {name}.{inst} found in the emitted Verilog")
        module, instances[inst] = insts[inst]
        text = mods[module]
        deposit[inst] = {}
        for reg, sig in hw.register_signals().items():
            deposit[inst][reg] = _register_for(text, sig.name, inst)
        sigs = ("state", "data", "valid") if inst in top.layer_hw else ("count",)
        read[inst] = {s: (s if _declared(text, s) else None) for s in sigs}
    return {"instances": instances, "deposit": deposit, "read": read}


def emit(
    stack: Stack,
    out_dir: str | os.PathLike,
    *,
    rom: str = "bram",
    tables: Mapping[str, Sequence[int] | np.ndarray] | None = None,
    pipeline: int = 0,
) -> dict[str, Path]:
    """Write the top and every layer; returns {what: path}. ``tables`` overrides tables in hardware only."""
    out = Path(out_dir)
    name = top_name(stack)
    files: dict[str, Path] = {}
    top = StackTop(stack, rom=rom, tables=tables, pipeline=pipeline)
    v = to_verilog(top, name)
    files["verilog"] = atomic_write(out / f"{name}.v", v)
    files["rtlil"] = atomic_write(
        out / f"{name}.il", to_rtlil(StackTop(stack, rom=rom, tables=tables, pipeline=pipeline), name)
    )
    ports = port_list(stack, v)
    if pipeline:
        ports["contract"] = (
            f"apply sensor inputs, one rising edge of clk: {pipeline} edges later the outputs "
            f"equal that Machine.step(inputs) (pipeline {pipeline}: latency {1 + pipeline} edges)"
        )
    files["ports"] = atomic_write(out / f"{name}.ports.json", json.dumps(ports, indent=2) + "\n")
    files["regmap"] = atomic_write(out / f"{name}.regmap.json", json.dumps(register_map(top, v, name), indent=2) + "\n")
    for lname, layer in stack.layers.items():
        words = (tables or {}).get(lname)
        mname = layer_module_name(lname)
        files[f"{lname}.v"] = atomic_write(
            out / "layers" / f"{lname}.v", to_verilog(TableLayerHW(layer, rom=rom, words=words), mname)
        )
        files[f"{lname}.il"] = atomic_write(
            out / "layers" / f"{lname}.il", to_rtlil(TableLayerHW(layer, rom=rom, words=words), mname)
        )
        files[f"{lname}.hex"] = atomic_write(out / "layers" / f"{lname}.hex", hex_image(layer, words))
        files[f"{lname}.mif"] = atomic_write(out / "layers" / f"{lname}.mif", mif_image(layer, words))
    return files
