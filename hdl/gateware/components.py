"""Amaranth components for one behaviour stack: table layers, suppressors, inhibitors.

Each piece is an :class:`amaranth.lib.wiring.Component` with plain, flat ports so its
Verilog reads like a hand-written module. The cycle behaviour is the one of
:class:`subsume.engine.Machine`: layer state and output message are registers (reset:
state 0, data 0, valid 0), a node's hold counter is a register that loads ``hold`` in a
cycle where ``by`` is valid and otherwise counts down to zero, and the S/I muxes are
combinational.

Two ROM styles for a layer, chosen on purpose (see docs/hdl.md):

* ``rom="bram"`` (default): a synchronous-read :class:`~amaranth.lib.memory.Memory`
  port. Its read-data register *is* the layer's registered word (next state ‖ data ‖
  valid): the address is the word's own state bits ‖ the inputs, so one clock edge reads
  ``table[state ‖ inputs]`` into the register exactly as the paper's Fig. 5 latches
  it, and iCE40/ECP5 synthesis maps it onto block RAM with no logic between the RAM's
  data outputs and its address inputs. A block RAM's output register has no reset, so
  the reset is done through the address: ``rst`` is the top address bit and the upper
  half of the memory holds zero words, so a reset edge reads the reset state (state 0,
  data 0, valid 0) into the register. The hardware word therefore always stores a valid
  bit (1 in every table word of a ``valid: always`` layer). The paper's 8-state,
  4-input layer takes 256 x 10 bits: still one iCE40 4-kbit BRAM.
* ``rom="lut"``: an asynchronous-read port (the ROM becomes LUT logic) feeding ordinary
  resettable state/data/valid flip-flops.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from amaranth import Cat, Const, Module, Mux, ResetSignal, Signal
from amaranth.lib import wiring
from amaranth.lib.memory import Memory
from amaranth.lib.wiring import In, Out

from subsume.layer import TableLayer
from subsume.stack import NODE_KINDS

__all__ = [
    "ROM_STYLES",
    "ROM_WORD_ATTR",
    "NodeHW",
    "TableLayerHW",
    "bram_image",
    "layer_register_values",
    "node_register_values",
    "read_path",
    "rom_words",
]

ROM_STYLES = ("bram", "lut")


def read_path(rom: str) -> str:
    """The ROM style a design built with ``rom`` reads its tables through.

    A writable table (``ram``, behind the UART loader) has the block-RAM read path, so that
    is what a simulation or a proof of it runs; its contents are the loader's business.
    """
    return "bram" if rom == "ram" else rom


# attribute on a BRAM layer's read register: its initial value is for simulators only
ROM_WORD_ATTR = "subsume_rom_word"


def _bits_for(value: int) -> int:
    return max(1, int(value).bit_length())


def rom_words(layer: TableLayer) -> list[int]:
    """The ROM image of a layer: its words with the data of invalid entries cleared.

    The model says an invalid message carries zero data. Clearing those bits in the image
    (instead of masking the data port with the valid bit) costs no logic and leaves every
    ROM bit observable at the ports, so any one-bit change of the image shows.
    """
    w = np.asarray(layer.words, dtype=np.int64)
    if layer.valid == "stored":
        data_mask = ((1 << layer.data_bits) - 1) << 1
        w = np.where(w & 1, w, w & ~data_mask)
    return [int(x) for x in w]


def bram_image(layer: TableLayer, words: Sequence[int]) -> list[int]:
    """The BRAM-style memory: table words as (next ‖ data ‖ valid), then a zero half read in reset."""
    if layer.valid == "stored":
        table = [int(w) for w in words]
    else:
        table = [(int(w) << 1) | 1 for w in words]
    return table + [0] * len(table)


def layer_register_values(layer: TableLayer, rom: str, state: int, data: int, valid: bool) -> dict[str, int]:
    """Values to deposit into a layer's flip-flops so it holds (state, data, valid).

    Keys name registers: ``word`` (the BRAM read register, next ‖ data ‖ valid) or
    ``state``/``data``/``valid`` (LUT style).
    """
    if rom == "bram":
        return {"word": (((state << layer.data_bits) | data) << 1) | int(bool(valid))}
    return {"state": state, "data": data, "valid": int(bool(valid))}


def node_register_values(hold: int, count: int, free: int | None = None) -> dict[str, int]:
    """Values to deposit into a node's flip-flops for hold counter ``count``.

    ``free`` is the chain flag of a node in a suppressor/inhibitor chain (1 when this
    node's and every later chain node's counter is 0, see :func:`subsume.hdl.top.node_chains`);
    ``None`` for a node outside a chain.
    """
    regs = {} if hold == 0 else {"count": count, "held": int(count != 0)}
    if free is not None:
        regs["free"] = int(free)
    return regs


class TableLayerHW(wiring.Component):
    """One table layer: ROM addressed by ``state ‖ inputs`` with a registered word.

    Ports: ``in_<input>`` per declared layer input (first input = most significant
    address bits), ``state`` (N_b bits), ``data`` (the output fields, first field in the
    most significant bits) and ``valid``. The ROM holds :func:`rom_words`; ``words``
    replaces that image verbatim (used to build a deliberately wrong design for the
    mutation test).
    """

    def __init__(self, layer: TableLayer, *, rom: str = "bram", words: Sequence[int] | np.ndarray | None = None):
        if rom not in ROM_STYLES:
            raise ValueError(f"rom must be one of {ROM_STYLES}, got {rom!r}")
        self.layer = layer
        self.rom_style = rom
        table = np.asarray(rom_words(layer) if words is None else words, dtype=np.int64)
        if table.shape != (layer.n_words,):
            raise ValueError(f"layer {layer.name}: {table.shape} words, geometry needs ({layer.n_words},)")
        if int(table.max(initial=0)) >= 1 << layer.word_bits or int(table.min(initial=0)) < 0:
            raise ValueError(f"layer {layer.name}: a table word does not fit {layer.word_bits} bits")
        self.words = [int(w) for w in table]
        members = {f"in_{name}": In(width) for name, width in layer.inputs}
        members.update(state=Out(layer.n_state_bits), data=Out(layer.data_bits), valid=Out(1))
        super().__init__(members)
        # Built here, not in elaborate, so a testbench can reach the registers before elaboration.
        if rom == "bram":
            image = bram_image(layer, self.words)
            width = layer.n_state_bits + layer.data_bits + 1
            self.rom = Memory(shape=width, depth=len(image), init=image)
            self.rd = self.rom.read_port(domain="comb")
            # The read register, written out so it can have an initial value: a simulator
            # then never sees x, even before the first reset edge (Amaranth leaves a
            # synchronous read port's register undefined). Synthesis merges it into the
            # block RAM; a BRAM output register has no initial value, so the build drops
            # this one (ROM_WORD_ATTR marks it) and the hardware gets 0 from the reset edge.
            self.word = Signal(width, init=0, reset_less=True, attrs={ROM_WORD_ATTR: 1})
        else:
            # without the attribute Yosys folds the output flip-flops into the read port and
            # puts the "LUT" ROM into a block RAM after all
            self.rom = Memory(shape=layer.word_bits, depth=layer.n_words, init=self.words, attrs={"rom_style": "logic"})
            self.rd = self.rom.read_port(domain="comb")
            # reset by hand (see elaborate): no Verilog process that stays x at time 0
            self.state_r = Signal(layer.n_state_bits, init=0, reset_less=True)
            self.data_r = Signal(layer.data_bits, init=0, reset_less=True)
            self.valid_r = Signal(init=0, reset_less=True)

    @property
    def stored_valid(self) -> bool:
        return self.layer.valid == "stored"

    def input_bits(self) -> list[Signal]:
        """The address's input part, least significant first (for Cat)."""
        return [getattr(self, f"in_{name}") for name, _ in reversed(self.layer.inputs)]

    def elaborate(self, platform) -> Module:
        lay = self.layer
        m = Module()
        m.submodules.rom = self.rom
        v = 1 if self.stored_valid else 0
        ob = lay.out_bits
        if self.rom_style == "bram":
            word = self.word
            db = lay.data_bits
            rst = ResetSignal("sync")
            m.d.sync += word.eq(self.rd.data)
            m.d.comb += [
                # rst selects the zero half: a reset edge loads the reset state. The state
                # and input bits are gated too, so a reset edge reads one known word whatever
                # the inputs are doing (a testbench may leave its sensors x until reset ends).
                self.rd.addr.eq(
                    Cat(
                        *([Mux(rst, 0, Cat(*self.input_bits()))] if lay.inputs else []),
                        Mux(rst, 0, word[1 + db :]),
                        rst,
                    )
                ),
                self.state.eq(word[1 + db :]),
                self.data.eq(word[1 : 1 + db]),
                self.valid.eq(word[0]),
            ]
        else:
            # A register reset through Amaranth's domain becomes a Verilog `always @*` with
            # `if (rst)` that simulators may never run at time 0 (SystemVerilog semantics:
            # declaration initialisers raise no event); a mux on rst is a plain assign.
            rst = ResetSignal("sync")
            m.d.comb += self.rd.addr.eq(Cat(*self.input_bits(), self.state_r))
            m.d.sync += [
                self.state_r.eq(Mux(rst, 0, self.rd.data[ob:])),
                self.data_r.eq(Mux(rst, 0, self.rd.data[v:ob])),
                self.valid_r.eq(~rst & (self.rd.data[0] if self.stored_valid else 1)),
            ]
            m.d.comb += [self.state.eq(self.state_r), self.data.eq(self.data_r), self.valid.eq(self.valid_r)]
        return m

    # registers as Machine sees them -----------------------------------------------------
    def register_values(self, state: int, data: int, valid: bool) -> dict[str, int]:
        return layer_register_values(self.layer, self.rom_style, state, data, valid)

    def register_signals(self) -> dict[str, Signal]:
        if self.rom_style == "bram":
            return {"word": self.word}
        return {"state": self.state_r, "data": self.data_r, "valid": self.valid_r}


class NodeHW(wiring.Component):
    """A suppressor or inhibitor with its registered hold counter.

    Ports: ``in_data``/``in_valid`` (the subordinate/inhibited wire), ``by_valid`` (and
    ``by_data`` for a suppressor: it replaces the message), ``out_data``/``out_valid``
    and ``count`` (the hold counter, for observation). ``held`` is a flip-flop mirroring
    ``count != 0`` so the mux path reads one register instead of comparing a counter.

    ``chained=True`` (a node of a chain of three or more, see :func:`subsume.hdl.top.node_chains`)
    adds ``own_free_next`` (= ~held'), ``down_free_next`` (from the top: the later chain
    nodes' ``own_free_next`` ANDed) and the registered flag ``free`` (reset 1) = AND of
    ~held over this node and the later ones, which the top's flat chain mux reads.

    Suppressor: out = by if by is valid; nothing while held; else in.
    Inhibitor:  out = nothing while by is valid or held; else in.
    "Nothing" is valid 0 with data 0, and the inputs must keep that rule too (an invalid
    message carries zero data), which every layer, sensor and node here does.
    """

    def __init__(self, kind: str, width: int, hold: int, *, chained: bool = False):
        if kind not in NODE_KINDS:
            raise ValueError(f"kind must be one of {NODE_KINDS}")
        if not 0 <= hold <= 65535:
            raise ValueError("hold must be 0..65535")
        self.kind, self.width, self.hold, self.chained = kind, width, hold, chained
        members = {"in_data": In(width), "in_valid": In(1), "by_valid": In(1)}
        if kind == "suppress":
            members["by_data"] = In(width)
        members.update(out_data=Out(width), out_valid=Out(1), count=Out(_bits_for(hold)))
        if chained:
            members.update(down_free_next=In(1), own_free_next=Out(1), free=Out(1, init=1))
        super().__init__(members)
        # The registers, reset by hand (see _reset) so no Verilog process is left whose
        # value is x until an input changes. count and free are their copies on the ports.
        self.count_r = Signal(_bits_for(hold), init=0, reset_less=True, name="count_r")
        self.held = Signal(init=0, reset_less=True, name="held")
        self.free_r = Signal(init=1, reset_less=True, name="free_r") if chained else None
        # chained: 1 when this node and every later node of its chain are not holding
        # (the product of ~held along the chain), registered so the flattened chain mux
        # in the top reads one flip-flop per node instead of an AND of all held flags
        if not chained:
            self.free: Any = None  # a port of a chained node only

    def elaborate(self, platform) -> Module:
        m = Module()
        rst = ResetSignal("sync")
        m.d.comb += self.count.eq(self.count_r)
        if self.hold > 0:
            # count' = hold if by valid else max(count - 1, 0), held' = count' != 0. Written
            # without an enable (held is 1 exactly when count is non-zero, so count - held
            # is the saturating decrement): one LUT level from `by` to each flip-flop.
            m.d.sync += [
                self.count_r.eq(Mux(rst, 0, Mux(self.by_valid, self.hold, self.count_r - self.held))),
                self.held.eq(~rst & (self.by_valid | (self.count_r > 1))),
            ]
        if self.chained:
            # free' = ~held' & (AND of ~held' of the later chain nodes, from the top): the
            # same next values as held, so free always equals the AND of ~held over the
            # rest of the chain
            free_r = self.free_r
            assert free_r is not None  # a chained node has its free register
            own = ~(self.by_valid | (self.count_r > 1)) if self.hold > 0 else Const(1)
            m.d.comb += [self.own_free_next.eq(own), self.free.eq(free_r)]
            m.d.sync += free_r.eq(rst | (own & self.down_free_next))
        held = self.held if self.hold > 0 else Const(0)
        pass_in = ~self.by_valid & ~held
        # AND-OR form instead of muxes: an invalid message carries zero data (the model's
        # invariant, kept by every source), so "by if valid" is just by_data. A chain of
        # nodes then becomes the generate/propagate shape synthesis balances like a carry
        # look-ahead, instead of a mux chain as deep as the stack.
        keep_in = pass_in.replicate(self.width)
        if self.kind == "suppress":
            m.d.comb += [
                self.out_valid.eq(self.by_valid | (~held & self.in_valid)),
                self.out_data.eq(self.by_data | (self.in_data & keep_in)),
            ]
        else:
            m.d.comb += [
                self.out_valid.eq(pass_in & self.in_valid),
                self.out_data.eq(self.in_data & keep_in),
            ]
        return m

    def register_values(self, count: int, free: int | None = None) -> dict[str, int]:
        return node_register_values(self.hold, count, free if self.chained else None)

    def register_signals(self) -> dict[str, Signal]:
        regs = {} if self.hold == 0 else {"count": self.count_r, "held": self.held}
        if self.chained:
            regs["free"] = self.free_r
        return regs
