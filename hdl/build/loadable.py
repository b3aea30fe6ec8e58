"""Write the ``--rom ram`` design: the stack top with its tables loadable through a UART.

``emit_loadable`` writes what :func:`subsume.hdl.build.emit.emit` writes for the BRAM style (the
layers alone, their .hex/.mif images: the tables the design starts with), then replaces
the top with :class:`subsume.hdl.gateware.loader.LoadableTop` and its port list. There is no
register map: the registers of a loadable top sit one level deeper (``inner``).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from subsume.atomic import atomic_write
from subsume.errors import UserError
from subsume.hdl.build.emit import emit, port_list, to_rtlil, to_verilog, top_name
from subsume.hdl.gateware.loader import LoadableTop, divisor_for
from subsume.hdl.host import protocol
from subsume.stack import Stack

__all__ = ["emit_loadable", "loadable_ports"]


def loadable_ports(stack: Stack, clk_hz: float, baud: float) -> dict:
    ports = port_list(stack)
    ports["ports"] += [
        {"name": "uart_rx", "dir": "in", "width": 1},
        {"name": "uart_tx", "dir": "out", "width": 1},
        {"name": "loader_halt", "dir": "out", "width": 1},
    ]
    ports["loader"] = {
        "uart": f"8N1, {baud:g} baud at a {clk_hz / 1e6:g} MHz clk ({divisor_for(clk_hz, baud)} cycles per bit)",
        "frame": "layer id, address (2 bytes, big-endian), word (2 bytes, big-endian), CRC-8 (poly 0x07, init 0)",
        "answer": f"0x{protocol.ACK:02x} written, 0x{protocol.NAK:02x} refused (bad CRC, layer, address or word)",
        "control": f"layer 0x{protocol.CONTROL:02x} address 0: word 1 holds the stack in reset, word 0 runs it",
        "layers": [
            {"id": i, "name": g.name, "words": g.n_words, "word_bits": g.word_bits}
            for i, g in enumerate(protocol.geometry_of(stack))
        ],
    }
    return ports


def emit_loadable(
    stack: Stack, out_dir: str | os.PathLike, *, clk_hz: float = 12e6, baud: float = 115200
) -> dict[str, Path]:
    try:
        divisor = divisor_for(clk_hz, baud)
        protocol.geometry_of(stack)
    except ValueError as exc:
        raise UserError(f"--rom ram: {exc}") from None
    out = Path(out_dir)
    files = emit(stack, out, rom="bram")
    regmap = files.pop("regmap", None)
    if regmap is not None:
        Path(regmap).unlink(missing_ok=True)
    name = top_name(stack)
    files["verilog"] = atomic_write(out / f"{name}.v", to_verilog(LoadableTop(stack, divisor=divisor), name))
    files["rtlil"] = atomic_write(out / f"{name}.il", to_rtlil(LoadableTop(stack, divisor=divisor), name))
    files["ports"] = atomic_write(
        out / f"{name}.ports.json", json.dumps(loadable_ports(stack, clk_hz, baud), indent=2) + "\n"
    )
    return files
