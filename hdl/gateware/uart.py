"""A minimal 8N1 UART: :class:`UartRx` and :class:`UartTx`, ``divisor`` clock cycles per bit.

Enough for the table loader and nothing more: no parity, one stop bit, LSB first. The
receiver synchronizes ``rx`` through two flip-flops, waits half a bit after the falling
edge of the start bit, re-checks it (a glitch shorter than half a bit is ignored) and
samples each bit in its middle; a byte whose stop bit is 0 is dropped (framing error).
"""

from __future__ import annotations

from amaranth import Cat, Module, Signal
from amaranth.lib import wiring
from amaranth.lib.cdc import FFSynchronizer
from amaranth.lib.wiring import In, Out

__all__ = ["UartRx", "UartTx"]


def _check_divisor(divisor: int) -> int:
    if not isinstance(divisor, int) or divisor < 4:
        raise ValueError(f"divisor must be an int >= 4 clock cycles per bit, got {divisor!r}")
    return divisor


class UartRx(wiring.Component):
    """Ports: ``rx`` (the line, idle 1), ``data`` (8 bits) and ``valid`` (one cycle per byte)."""

    def __init__(self, divisor: int):
        self.divisor = _check_divisor(divisor)
        super().__init__({"rx": In(1, init=1), "data": Out(8), "valid": Out(1)})

    def elaborate(self, platform) -> Module:
        m = Module()
        rx = Signal(init=1)
        m.submodules.sync = FFSynchronizer(self.rx, rx, init=1)
        timer = Signal(range(self.divisor))
        bit = Signal(range(10))
        shift = Signal(8)
        m.d.sync += self.valid.eq(0)
        with m.FSM():
            with m.State("idle"), m.If(~rx):
                m.d.sync += timer.eq(self.divisor // 2 - 1)
                m.next = "start"
            with m.State("start"):
                with m.If(timer != 0):
                    m.d.sync += timer.eq(timer - 1)
                with m.Elif(rx):
                    m.next = "idle"  # a glitch, not a start bit
                with m.Else():
                    m.d.sync += [timer.eq(self.divisor - 1), bit.eq(0)]
                    m.next = "bits"
            with m.State("bits"):
                with m.If(timer != 0):
                    m.d.sync += timer.eq(timer - 1)
                with m.Elif(bit == 8):
                    # the stop bit's middle
                    m.d.sync += [self.data.eq(shift), self.valid.eq(rx)]
                    m.next = "idle"
                with m.Else():
                    m.d.sync += [shift.eq(Cat(shift[1:], rx)), bit.eq(bit + 1), timer.eq(self.divisor - 1)]
        return m


class UartTx(wiring.Component):
    """Ports: ``data`` and ``start`` (one cycle) in, ``tx`` (the line) and ``busy`` out."""

    def __init__(self, divisor: int):
        self.divisor = _check_divisor(divisor)
        super().__init__({"data": In(8), "start": In(1), "tx": Out(1, init=1), "busy": Out(1)})

    def elaborate(self, platform) -> Module:
        m = Module()
        timer = Signal(range(self.divisor))
        frame = Signal(10, init=0x3FF)  # stop ‖ data ‖ start, shifted out LSB first
        left = Signal(range(11))
        m.d.comb += [self.tx.eq(frame[0]), self.busy.eq(left != 0)]
        with m.If(left == 0):
            m.d.sync += timer.eq(self.divisor - 1)
            with m.If(self.start):
                m.d.sync += [frame.eq((1 << 9) | (self.data << 1)), left.eq(10)]
        with m.Elif(timer != 0):
            m.d.sync += timer.eq(timer - 1)
        with m.Else():
            m.d.sync += [frame.eq((1 << 9) | (frame >> 1)), left.eq(left - 1), timer.eq(self.divisor - 1)]
        return m
