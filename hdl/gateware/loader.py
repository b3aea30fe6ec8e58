"""Tables loadable at run time (``--rom ram``): layer memories written through a UART loader.

:class:`FrameLoader` decodes the frames of :mod:`subsume.hdl.host.protocol` (layer id, address,
word, CRC-8) from received bytes, writes a good frame's word into that layer's memory
and answers ``ACK``, or answers ``NAK`` and writes nothing. Its reference model is
:class:`subsume.hdl.host.protocol.LoaderModel`; the cocotb bench drives both with the same bytes.

:class:`Loadable` wraps any design whose layers are :class:`TableLayerHW` in BRAM style
(the stack top, or the board's paced stack): it adds a write port to each layer memory
(the read path is the ROM's, so the formal proof of the read path still applies), a
UART receiver and transmitter, and runs the design in a ``stack`` clock domain whose
reset is ``rst`` or the loader's halt flag, so the host can hold the stack in reset
while it loads and let it start from reset with the new tables. The write ports are in
their own ``load`` domain (same clock, no reset, no enable), so a clock enable the
design puts on ``sync`` (the board's decision pace) does not gate the loader's writes.
"""

from __future__ import annotations

from collections.abc import Sequence

from amaranth import (
    Cat,
    ClockDomain,
    ClockSignal,
    Const,
    DomainRenamer,
    Module,
    Mux,
    ResetSignal,
    Shape,
    Signal,
    Value,
)
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from subsume.hdl.gateware.components import TableLayerHW
from subsume.hdl.gateware.top import StackTop
from subsume.hdl.gateware.uart import UartRx, UartTx
from subsume.hdl.host.protocol import (
    ACK,
    CHECK,
    CONTROL,
    COUNT,
    FRAME_BYTES,
    GAP_BITS,
    NAK,
    POLY,
    LayerGeometry,
    geometry_of,
)
from subsume.stack import Stack
from subsume.yamlio import SpecError

__all__ = ["UART_PORTS", "FrameLoader", "Loadable", "LoadableTop", "crc8_step", "divisor_for"]

UART_PORTS = ("uart_rx", "uart_tx", "loader_halt")


def divisor_for(clk_hz: float, baud: float) -> int:
    """Clock cycles per UART bit; refuses a rate the clock cannot make within 2 %."""
    div = round(clk_hz / baud)
    if div < 4 or abs(clk_hz / div - baud) / baud > 0.02:
        raise ValueError(f"a {clk_hz / 1e6:g} MHz clock cannot make {baud:g} baud")
    return div


def crc8_step(m: Module, crc: Value, byte: Value) -> Value:
    """The CRC-8 (poly 0x07) of ``crc`` followed by ``byte``, as logic: eight shifts unrolled.

    Each shift is its own signal: as one expression, every step would copy the tree
    of the step before into both arms of its mux (2^8 copies).
    """
    c = crc ^ byte
    for i in range(8):
        step = Signal(8, name=f"crc_shift{i}")
        shifted = (c << 1)[:8]
        m.d.comb += step.eq(Mux(c[7], shifted ^ POLY, shifted))
        c = step
    return c


class FrameLoader(wiring.Component):
    """Frames in as bytes (``in_data``/``in_valid``), writes and answers out.

    ``wr_en`` has one bit per layer (a one-cycle pulse), ``wr_addr``/``wr_data`` the
    address and word; ``ack_data``/``ack_valid`` the answer byte; ``halt`` the run
    control. ``gap_cycles`` of silence inside a frame drop its bytes.
    """

    def __init__(self, layers: Sequence[LayerGeometry], gap_cycles: int):
        self.layers = list(layers)
        self.gap_cycles = int(gap_cycles)
        super().__init__(
            {
                "in_data": In(8),
                "in_valid": In(1),
                "ack_data": Out(8),
                "ack_valid": Out(1),
                "halt": Out(1),
                "wr_addr": Out(16),
                "wr_data": Out(16),
                "wr_en": Out(max(1, len(self.layers))),
            }
        )

    def elaborate(self, platform) -> Module:
        m = Module()
        idx = Signal(range(FRAME_BYTES))
        body = Signal(8 * (FRAME_BYTES - 1))  # layer ‖ address ‖ word, first byte on top
        crc = Signal(8)
        quiet = Signal(range(self.gap_cycles + 1))
        layer, address, word = body[32:40], body[16:32], body[0:16]
        m.d.sync += [self.wr_en.eq(0), self.ack_valid.eq(0)]
        with m.If(self.in_valid):
            m.d.sync += quiet.eq(0)
            with m.If(idx < FRAME_BYTES - 1):
                m.d.sync += [
                    body.eq((body << 8)[: len(body)] | self.in_data),
                    crc.eq(crc8_step(m, crc, self.in_data)),
                    idx.eq(idx + 1),
                ]
            with m.Else():
                good = crc == self.in_data
                ctrl = (layer == CONTROL) & (address == 0) & (word <= 1)
                fits = [(layer == i) & (address < g.n_words) & _holds(word, g) for i, g in enumerate(self.layers)]
                # a geometry question: answered, nothing written
                asks = (layer == CHECK) & (
                    ((address == COUNT) & (word == len(self.layers)))
                    | _any([(address == i) & (word == g.check_word) for i, g in enumerate(self.layers)])
                )
                ok = good & (ctrl | asks | _any(fits))
                m.d.sync += [
                    self.wr_addr.eq(address),
                    self.wr_data.eq(word),
                    self.wr_en.eq(Const(0) if not fits else _cat_bits([good & f for f in fits])),
                    self.ack_data.eq(Mux(ok, ACK, NAK)),
                    self.ack_valid.eq(1),
                    idx.eq(0),
                    crc.eq(0),
                    body.eq(0),
                ]
                with m.If(good & ctrl):
                    m.d.sync += self.halt.eq(word[0])
        with m.Elif(idx != 0):
            with m.If(quiet == self.gap_cycles):
                m.d.sync += [idx.eq(0), crc.eq(0), body.eq(0), quiet.eq(0)]
            with m.Else():
                m.d.sync += quiet.eq(quiet + 1)
        return m


def _holds(word: Value, g: LayerGeometry) -> Value:
    """:meth:`LayerGeometry.holds` as logic: in range, and valid, or invalid with zero data in a stored layer."""
    in_range = word < (1 << g.word_bits)
    if g.always_valid:
        return in_range & word[0]
    return in_range & (word[0] | (word[1 : 1 + g.data_bits] == 0))


def _any(terms: list[Value]) -> Value:
    out = Const(0)
    for t in terms:
        out = out | t
    return out


def _cat_bits(bits: list[Value]) -> Value:
    return Cat(*bits)


class Loadable(wiring.Component):
    """``inner`` with writable layer memories behind a UART loader.

    Ports: ``inner``'s, plus ``uart_rx`` (in, idle 1), ``uart_tx`` (out) and
    ``loader_halt`` (out: the stack is held in reset by the host). ``layer_hws`` are
    ``inner``'s layers in layer-id order; ``divisor`` is clock cycles per UART bit.
    """

    def __init__(
        self,
        inner: wiring.Component,
        layer_hws: Sequence[TableLayerHW],
        geometry: Sequence[LayerGeometry],
        *,
        divisor: int,
    ):
        members = dict(inner.signature.members)
        clash = set(UART_PORTS) & set(members)
        if clash:
            raise ValueError(f"port names {sorted(clash)} are the loader's: rename those sensors or actuators")
        for hw, g in zip(layer_hws, geometry, strict=True):
            # the BRAM style's memory: the table, then the zero half read in reset
            if hw.rom_style != "bram" or hw.rom.depth != 2 * g.n_words or Shape.cast(hw.rom.shape).width != g.word_bits:
                raise ValueError(
                    f"layer {g.name}: the loader needs a BRAM-style layer memory of "
                    f"{2 * g.n_words} x {g.word_bits} bits"
                )
        self.inner, self.divisor, self.geometry = inner, divisor, list(geometry)
        # the write ports exist before anything elaborates the memories
        self.write_ports = [hw.rom.write_port(domain="load") for hw in layer_hws]
        members.update(uart_rx=In(1, init=1), uart_tx=Out(1, init=1), loader_halt=Out(1))
        super().__init__(members)
        self.loader = FrameLoader(self.geometry, gap_cycles=GAP_BITS * divisor)

    def elaborate(self, platform) -> Module:
        m = Module()
        m.domains.stack = ClockDomain("stack", local=True)
        m.domains.load = ClockDomain("load", reset_less=True, local=True)
        m.submodules.rx = rx = UartRx(self.divisor)
        m.submodules.tx = tx = UartTx(self.divisor)
        m.submodules.loader = ld = self.loader
        m.d.comb += [
            ClockSignal("stack").eq(ClockSignal("sync")),
            ClockSignal("load").eq(ClockSignal("sync")),
            ResetSignal("stack").eq(ResetSignal("sync") | ld.halt),
            rx.rx.eq(self.uart_rx),
            ld.in_data.eq(rx.data),
            ld.in_valid.eq(rx.valid),
            tx.data.eq(ld.ack_data),
            tx.start.eq(ld.ack_valid),
            self.uart_tx.eq(tx.tx),
            self.loader_halt.eq(ld.halt),
        ]
        for i, (wp, _g) in enumerate(zip(self.write_ports, self.geometry)):
            m.d.comb += [
                wp.addr.eq(ld.wr_addr[: len(wp.addr) - 1]),
                wp.data.eq(ld.wr_data[: len(wp.data)]),
                wp.en.eq(ld.wr_en[i]),
            ]
        m.submodules.inner = DomainRenamer({"sync": "stack"})(self.inner)
        for name, member in self.inner.signature.members.items():
            if member.flow == In:
                m.d.comb += getattr(self.inner, name).eq(getattr(self, name))
            else:
                m.d.comb += getattr(self, name).eq(getattr(self.inner, name))
        return m


class LoadableTop(Loadable):
    """The stack top with tables loadable at run time: :class:`StackTop` ports + the UART's.

    ``tables`` sets the tables the design starts with (hardware only, like StackTop's).
    """

    def __init__(self, stack: Stack, *, divisor: int, tables=None):
        try:
            geometry = geometry_of(stack)
        except ValueError as exc:
            raise SpecError(str(exc), stack.source) from None
        self.top = StackTop(stack, rom="bram", tables=tables)
        self.stack = stack
        super().__init__(self.top, list(self.top.layer_hw.values()), geometry, divisor=divisor)
