"""The hardware of a stack written as one set: :func:`write_hardware` behind ``subsume hdl``.

It picks the writer for the ROM style (:func:`subsume.hdl.build.emit.emit` for ``bram`` and
``lut``, :func:`subsume.hdl.build.loadable.emit_loadable` for ``ram``) and returns what it
wrote as a :class:`HardwareFiles`: the top module's name, every file and the top's ports.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path

from subsume.hdl.build.emit import emit, top_name
from subsume.hdl.build.loadable import emit_loadable
from subsume.stack import Stack

__all__ = ["HardwareFiles", "Port", "write_hardware"]


@dataclass(frozen=True)
class Port:
    """One port of the top, as ``<top>.ports.json`` lists it."""

    name: str
    dir: str  # in | out
    width: int


@dataclass(frozen=True)
class HardwareFiles:
    """A written hardware set: ``files`` maps what a file is (``verilog``, ``ports``, ``<layer>.hex``...) to it."""

    module: str
    rom: str
    pipeline: int  # register stages in the S/I network: latency 1 + pipeline edges
    files: Mapping[str, Path]
    ports: tuple[Port, ...]

    def moved(self, src: str | os.PathLike, dst: str | os.PathLike) -> HardwareFiles:
        """The same set after its folder ``src`` was moved to ``dst``."""
        return replace(self, files={k: Path(dst) / p.relative_to(src) for k, p in self.files.items()})


def write_hardware(
    stack: Stack,
    out_dir: str | os.PathLike,
    *,
    rom: str = "bram",
    pipeline: int = 0,
    clk_hz: float = 12e6,
    baud: float = 115200,
) -> HardwareFiles:
    """Write ``stack``'s top, each layer and their memory images into ``out_dir``.

    ``rom`` is ``bram``, ``lut`` or ``ram`` (tables writable through a UART loader at
    ``clk_hz`` and ``baud``; not built with a pipeline). ``pipeline`` N puts N register
    stages in the S/I network.
    """
    if rom == "ram":
        if pipeline:
            raise ValueError("a loadable (--rom ram) design is built without a pipeline")
        files = emit_loadable(stack, out_dir, clk_hz=clk_hz, baud=baud)
    else:
        files = emit(stack, out_dir, rom=rom, pipeline=pipeline)
    listed = json.loads(Path(files["ports"]).read_text())["ports"]
    return HardwareFiles(
        module=top_name(stack),
        rom=rom,
        pipeline=pipeline,
        files=dict(files),
        ports=tuple(Port(name=p["name"], dir=p["dir"], width=p["width"]) for p in listed),
    )
