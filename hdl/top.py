"""The top of a stack: every layer in parallel, the S/I network, sensors in, actuators out.

Ports (plain names so a hand-written Verilog testbench can drive it):

* ``clk``, ``rst`` (synchronous, active high) — Amaranth's ``sync`` domain;
* one input per stack sensor, named after it, as wide as the sensor;
* per actuator ``<name>_<field>`` for each field (motor: ``<name>_dir``, ``<name>_mag``)
  and ``<name>_valid``.

Actuator outputs are combinational from the registers (and from the sensors, if a sensor
is wired straight to an actuator), so the cycle contract of :class:`subsume.engine.Machine`
holds: apply the sensor inputs, one rising edge, then the outputs equal ``Machine.step``.
Reset: every layer in state 0 with data 0 and valid 0, every hold counter 0.
"""

from __future__ import annotations

import re
from typing import Mapping, Sequence

import numpy as np
from amaranth import Const, Module, Mux, Value
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from subsume.layer import fields_width
from subsume.stack import Stack
from subsume.yamlio import SpecError

from .components import NodeHW, TableLayerHW

RESERVED_PORTS = {"clk", "rst"}


def module_name(name: str) -> str:
    """A Verilog identifier from a stack or layer name ("paper-avoider" -> "paper_avoider")."""
    out = re.sub(r"\W", "_", name)
    return out if out and not out[0].isdigit() else "m_" + out


def top_ports(stack: Stack) -> dict[str, tuple[str, int]]:
    """Port name -> (direction, width) of the stack's top, clk and rst first."""
    ports: dict[str, tuple[str, int]] = {"clk": ("in", 1), "rst": ("in", 1)}
    where = stack.source

    def add(name: str, direction: str, width: int) -> None:
        if name in ports:
            raise SpecError(f"port name {name!r} is used twice in the hardware top (clk and rst are reserved, "
                            f"actuator ports are <actuator>_<field> and <actuator>_valid): rename a sensor, "
                            f"actuator or field", where, key=name)
        if not name.isidentifier() or hasattr(wiring.Component, name):
            raise SpecError(f"{name!r} cannot be a port name of the hardware top", where, key=name)
        ports[name] = (direction, width)

    for name, width in stack.sensors.items():
        add(name, "in", width)
    for act, fields in stack.actuators.items():
        for f in fields:
            add(f"{act}_{f.name}", "out", f.width)
        add(f"{act}_valid", "out", 1)
    return ports


class StackTop(wiring.Component):
    """Hardware for a whole :class:`~subsume.stack.Stack`.

    ``rom`` is the ROM style of every layer ("bram" or "lut"); ``tables`` replaces
    layer tables in the hardware only (mutation tests). ``layer_hw`` and ``node_hw`` give
    the sub-components, so a testbench can read and deposit their registers.
    """

    def __init__(self, stack: Stack, *, rom: str = "bram", tables: Mapping[str, Sequence[int] | np.ndarray] | None = None):
        self.stack = stack
        try:
            ports = top_ports(stack)
        except SpecError:
            self._MustUse__silence = True   # never built: no "created but never used" warning
            raise
        super().__init__({name: (In if d == "in" else Out)(w) for name, (d, w) in ports.items()
                          if name not in RESERVED_PORTS})
        tables = dict(tables or {})
        unknown = set(tables) - set(stack.layers)
        if unknown:
            raise ValueError(f"tables for unknown layers: {sorted(unknown)}")
        self.layer_hw = {n: TableLayerHW(layer, rom=rom, words=tables.get(n)) for n, layer in stack.layers.items()}
        self.node_hw = {n: NodeHW(node.kind, stack.width(stack.driver(n, "in")), node.hold)
                        for n, node in stack.nodes.items()}

    def elaborate(self, platform) -> Module:
        st = self.stack
        m = Module()
        msgs: dict[str, tuple[Value, Value]] = {n: (getattr(self, n), Const(1)) for n in st.sensors}
        for n, hw in self.layer_hw.items():
            m.submodules[n] = hw
            msgs[n] = (hw.data, hw.valid)
        for n, hw in self.node_hw.items():
            m.submodules[n] = hw
            msgs[n] = (hw.out_data, hw.out_valid)
        # Node inputs: nodes are combinational, so wiring them in any order is fine (the
        # stack validator has ruled out S/I-only cycles).
        for n, hw in self.node_hw.items():
            in_d, in_v = msgs[st.driver(n, "in")]
            by_d, by_v = msgs[st.driver(n, "by")]
            m.d.comb += [hw.in_data.eq(in_d), hw.in_valid.eq(in_v), hw.by_valid.eq(by_v)]
            if hw.kind == "suppress":
                m.d.comb += hw.by_data.eq(by_d)
        # Layer inputs: an invalid message reads as all-zero data.
        for n, hw in self.layer_hw.items():
            for port, width in st.layers[n].inputs:
                d, v = msgs[st.driver(n, port)]
                m.d.comb += getattr(hw, f"in_{port}").eq(Mux(v, d[:width], 0))
        for act, fields in st.actuators.items():
            d, v = msgs[st.driver(act)]
            shift = fields_width(fields)
            for f in fields:
                shift -= f.width
                m.d.comb += getattr(self, f"{act}_{f.name}").eq(d[shift:shift + f.width])
            m.d.comb += getattr(self, f"{act}_valid").eq(v)
        return m

    def actuator_ports(self) -> dict[str, list[str]]:
        return actuator_ports(self.stack)


def actuator_ports(stack: Stack) -> dict[str, list[str]]:
    """Actuator -> its output port names (fields then valid)."""
    return {a: [f"{a}_{f.name}" for f in fs] + [f"{a}_valid"] for a, fs in stack.actuators.items()}


class RegisteredTop(wiring.Component):
    """The synthesis harness: a :class:`StackTop` with its actuator outputs registered.

    Same ports as the top. The S/I network then ends in flip-flops, so the placer's Fmax
    covers the whole decision path (layer registers -> S/I network -> pins), as a board
    design that latches the command (the motor driver does) would see it. The price is
    one cycle: a decision reaches the pins two edges after its sensor inputs.
    """

    def __init__(self, stack: Stack, *, rom: str = "bram", tables=None):
        self.top = StackTop(stack, rom=rom, tables=tables)
        super().__init__(dict(self.top.signature.members))

    def elaborate(self, platform) -> Module:
        m = Module()
        m.submodules.top = self.top
        for name, member in self.signature.members.items():
            if member.flow == In:
                m.d.comb += getattr(self.top, name).eq(getattr(self, name))
            else:
                m.d.sync += getattr(self, name).eq(getattr(self.top, name))
        return m
