"""Formal specs of the gateware: the reference semantics written plainly in Amaranth, and
harnesses that assert a component equals its spec in every cycle from every state.

The specs are deliberately written another way than the components they check, so a
proof compares two formulations and not one twice:

* :class:`LayerSpec` reads the layer's table (``TableLayer.decoded()``, the Python
  model's own view of it) from a constant array into separate state/data/valid
  registers; the component keeps one BRAM read register or LUT ROM of the emitted image.
* :class:`NodeSpec` counts the *age* of the last valid ``by`` message upwards (the
  "within the last T ticks" of Brooks' definition); the component counts a hold
  counter down. The age register saturates at ``hold + 1`` ("none seen").
* :class:`StackSpec` wires nodes one after the other in ``node_order`` as a priority
  chain of ``If``/``Elif`` muxes; the top flattens chains into one AND-OR.

The harnesses (:class:`LayerCheck`, :class:`NodeCheck`, :class:`StackCheck`) leave every
input and the reset free; they ``Assume`` only the model's invariant that an invalid
message carries zero data (on free message inputs), and ``Assert`` the outputs equal plus
the register correspondence that makes the claim inductive (k-induction then proves it
for all states, not just the ones reached within a bound). :mod:`subsume.hdl.verify.formal`
runs them.
"""

from __future__ import annotations

from amaranth import (
    Array,
    Cat,
    Const,
    Elaboratable,
    Module,
    Mux,
    ResetSignal,
    Signal,
    Value,
)
from amaranth.hdl import Assert, Assume
from amaranth.lib import wiring
from amaranth.lib.wiring import In

from subsume.hdl.gateware.components import NodeHW, TableLayerHW
from subsume.hdl.gateware.priority import delayed
from subsume.hdl.gateware.top import StackTop
from subsume.layer import TableLayer, fields_width
from subsume.stack import Stack

__all__ = ["LayerCheck", "LayerSpec", "NodeCheck", "NodeSpec", "StackCheck", "StackSpec"]


class LayerSpec(Elaboratable):
    """A table layer as the model defines it: ``(state, data, valid) <= table[state ‖ inputs]``.

    Inputs are ``inputs[name]`` signals (set by the harness); reset gives state 0, data 0,
    valid 0 (the registers' init values, reset by the ``sync`` domain).
    """

    def __init__(self, layer: TableLayer):
        self.layer = layer
        self.inputs = {name: Signal(width, name=f"{layer.name}_spec_in_{name}") for name, width in layer.inputs}
        self.state = Signal(layer.n_state_bits, name=f"{layer.name}_spec_state")
        self.data = Signal(layer.data_bits, name=f"{layer.name}_spec_data")
        self.valid = Signal(name=f"{layer.name}_spec_valid")

    def elaborate(self, platform) -> Module:
        lay = self.layer
        nxt, data, valid = (a.tolist() for a in lay.decoded())
        m = Module()
        # the Python model's address: state << n_input_bits | inputs, first input most significant
        packed = Cat(*[self.inputs[name] for name, _ in reversed(lay.inputs)]) if lay.inputs else Const(0, 0)
        addr = Cat(packed, self.state)
        m.d.sync += [
            self.state.eq(Array(Const(int(x), lay.n_state_bits) for x in nxt)[addr]),
            self.data.eq(Array(Const(int(x), max(1, lay.data_bits)) for x in data)[addr]),
            self.valid.eq(Array(Const(int(x), 1) for x in valid)[addr]),
        ]
        return m


class NodeSpec(Elaboratable):
    """A suppressor or inhibitor by age: ``age`` edges since the last edge with a valid ``by``.

    Suppressor: ``by`` when it is valid, else nothing while ``age <= hold``, else ``in``.
    Inhibitor: nothing while ``by`` is valid or ``age <= hold``, else ``in``.
    """

    def __init__(self, kind: str, width: int, hold: int, name: str = "node"):
        self.kind, self.width, self.hold = kind, width, hold
        self.in_data = Signal(width, name=f"{name}_spec_in_data")
        self.in_valid = Signal(name=f"{name}_spec_in_valid")
        self.by_data = Signal(width, name=f"{name}_spec_by_data")
        self.by_valid = Signal(name=f"{name}_spec_by_valid")
        self.out_data = Signal(width, name=f"{name}_spec_out_data")
        self.out_valid = Signal(name=f"{name}_spec_out_valid")
        self.age = Signal(range(hold + 2), init=hold + 1, name=f"{name}_spec_age")

    @property
    def recent(self) -> Value:
        """A valid ``by`` came within the last ``hold`` edges."""
        return self.age <= self.hold

    def count(self) -> Value:
        """The model's hold counter this age stands for: ``hold + 1 - age`` while recent, else 0."""
        return Mux(self.recent, self.hold + 1 - self.age, 0)

    def elaborate(self, platform) -> Module:
        m = Module()
        with m.If(self.by_valid):
            m.d.sync += self.age.eq(1)
        with m.Elif(self.age <= self.hold):
            m.d.sync += self.age.eq(self.age + 1)
        if self.kind == "suppress":
            with m.If(self.by_valid):
                m.d.comb += [self.out_data.eq(self.by_data), self.out_valid.eq(1)]
            with m.Elif(self.recent):
                m.d.comb += [self.out_data.eq(0), self.out_valid.eq(0)]
            with m.Else():
                m.d.comb += [self.out_data.eq(self.in_data), self.out_valid.eq(self.in_valid)]
        else:
            with m.If(self.by_valid | self.recent):
                m.d.comb += [self.out_data.eq(0), self.out_valid.eq(0)]
            with m.Else():
                m.d.comb += [self.out_data.eq(self.in_data), self.out_valid.eq(self.in_valid)]
        return m


def _message_invariant(m: Module, data: Value, valid: Value) -> None:
    m.d.comb += Assume(valid | (data == 0))


def _after_reset(m: Module) -> Signal:
    """1 from the first clock edge on; the first cycle is a reset cycle.

    The claims are the design's contract "after reset, equal to the model": the initial
    step is assumed to be in reset and checked from the next one on, so a register
    whose power-up value is undefined (a block RAM's read register) still counts as
    reset by the first edge. The induction step starts anywhere, this flag included.
    """
    checking = Signal(init=0, reset_less=True, name="checking")
    m.d.sync += checking.eq(1)
    with m.If(~checking):
        m.d.comb += Assume(ResetSignal("sync"))
    return checking


class LayerCheck(wiring.Component):
    """:class:`~subsume.hdl.gateware.components.TableLayerHW` (``hw``) against :class:`LayerSpec` of ``layer``."""

    def __init__(self, layer: TableLayer, hw: TableLayerHW | None = None, *, rom: str = "bram"):
        self.layer = layer
        self.hw = hw if hw is not None else TableLayerHW(layer, rom=rom)
        super().__init__({f"in_{name}": In(width) for name, width in layer.inputs})
        self.spec = LayerSpec(layer)

    def elaborate(self, platform) -> Module:
        m = Module()
        m.submodules.hw, m.submodules.spec = self.hw, self.spec
        for name, _ in self.layer.inputs:
            m.d.comb += [
                getattr(self.hw, f"in_{name}").eq(getattr(self, f"in_{name}")),
                self.spec.inputs[name].eq(getattr(self, f"in_{name}")),
            ]
        with m.If(_after_reset(m)):
            m.d.comb += [
                Assert(self.hw.state == self.spec.state),
                Assert(self.hw.data == self.spec.data),
                Assert(self.hw.valid == self.spec.valid),
            ]
        return m


class NodeCheck(wiring.Component):
    """:class:`~subsume.hdl.gateware.components.NodeHW` (``hw``) against :class:`NodeSpec`, for every counter value."""

    def __init__(self, kind: str, width: int, hold: int, hw: NodeHW | None = None):
        self.kind, self.width, self.hold = kind, width, hold
        self.hw = hw if hw is not None else NodeHW(kind, width, hold)
        super().__init__({"in_data": In(width), "in_valid": In(1), "by_data": In(width), "by_valid": In(1)})
        self.spec = NodeSpec(kind, width, hold)

    def elaborate(self, platform) -> Module:
        m = Module()
        m.submodules.hw, m.submodules.spec = self.hw, self.spec
        _message_invariant(m, self.in_data, self.in_valid)
        _message_invariant(m, self.by_data, self.by_valid)
        for port in ("in_data", "in_valid", "by_valid"):
            m.d.comb += [
                getattr(self.hw, port).eq(getattr(self, port)),
                getattr(self.spec, port).eq(getattr(self, port)),
            ]
        m.d.comb += self.spec.by_data.eq(self.by_data)
        if self.kind == "suppress":
            m.d.comb += self.hw.by_data.eq(self.by_data)
        with m.If(_after_reset(m)):
            m.d.comb += [
                Assert(self.hw.out_valid == self.spec.out_valid),
                Assert(self.hw.out_data == self.spec.out_data),
            ]
            _node_registers(m, self.hw, self.spec)
        return m


def _node_registers(m: Module, hw: NodeHW, spec: NodeSpec, free: Value | None = None) -> None:
    """The node's registers (as ``register_signals`` names them) stand for the spec's age:
    ``count`` is the model's counter, ``held`` is count != 0, a chained node's ``free`` is
    ``free`` (no node from here to the chain's end holding)."""
    regs = hw.register_signals()
    if "count" in regs:
        m.d.comb += Assert(regs["count"] == spec.count())
    if "held" in regs:
        m.d.comb += Assert(regs["held"] == spec.recent)
    if "free" in regs and free is not None:
        m.d.comb += Assert(regs["free"] == free)


class StackSpec(Elaboratable):
    """A whole stack as the model defines it, node by node: sensors (always valid), layers,
    then the S/I nodes in ``node_order``, each a plain priority mux of its two wires."""

    def __init__(self, stack: Stack):
        self.stack = stack
        self.sensors = {s: Signal(w, name=f"spec_{s}") for s, w in stack.sensors.items()}
        self.layers = {n: LayerSpec(lay) for n, lay in stack.layers.items()}
        self.nodes = {
            n: NodeSpec(node.kind, stack.width(stack.driver(n, "in")), node.hold, name=n)
            for n, node in stack.nodes.items()
        }
        self.outputs = {
            a: (Signal(fields_width(fs), name=f"spec_{a}_data"), Signal(name=f"spec_{a}_valid"))
            for a, fs in stack.actuators.items()
        }

    def elaborate(self, platform) -> Module:
        st = self.stack
        m = Module()
        msgs: dict[str, tuple[Value, Value]] = {s: (sig, Const(1)) for s, sig in self.sensors.items()}
        for n, spec in self.layers.items():
            m.submodules[f"spec_{n}"] = spec
            msgs[n] = (spec.data, spec.valid)
        for n in st.node_order():
            spec = self.nodes[n]
            m.submodules[f"spec_{n}"] = spec
            (in_d, in_v), (by_d, by_v) = msgs[st.driver(n, "in")], msgs[st.driver(n, "by")]
            m.d.comb += [spec.in_data.eq(in_d), spec.in_valid.eq(in_v), spec.by_valid.eq(by_v)]
            if spec.kind == "suppress":
                m.d.comb += spec.by_data.eq(by_d)
            msgs[n] = (spec.out_data, spec.out_valid)
        for n, spec in self.layers.items():
            for port, width in st.layers[n].inputs:
                d, v = msgs[st.driver(n, port)]
                m.d.comb += spec.inputs[port].eq(Mux(v, d[:width], 0))
        for a, (data, valid) in self.outputs.items():
            d, v = msgs[st.driver(a)]
            m.d.comb += [data.eq(d), valid.eq(v)]
        return m


class StackCheck(wiring.Component):
    """A :class:`~subsume.hdl.gateware.top.StackTop` (``top``, built from any stack with the same
    part names, e.g. a mutant) against :class:`StackSpec` of ``stack``.

    Asserted every cycle: each actuator port equals the spec's message, every layer's
    state/data/valid equals the spec's, every node's counter (and ``held``, and a chained
    node's ``free`` flag) stands for the spec's age. A pipelined top (``top.pipeline`` =
    N > 0) is held to its documented contract: its actuator ports equal the spec's
    messages of N edges before, checked once N edges have passed since the start.
    """

    def __init__(self, stack: Stack, top: StackTop | None = None, *, rom: str = "bram"):
        self.stack = stack
        self.top = top if top is not None else StackTop(stack, rom=rom)
        super().__init__({s: In(w) for s, w in stack.sensors.items()})
        self.spec = StackSpec(stack)

    def elaborate(self, platform) -> Module:
        st = self.stack
        m = Module()
        m.submodules.dut, m.submodules.spec = self.top, self.spec
        for s in st.sensors:
            m.d.comb += [getattr(self.top, s).eq(getattr(self, s)), self.spec.sensors[s].eq(getattr(self, s))]
        lag = int(getattr(self.top, "pipeline", 0) or 0)
        # the spec's actuator messages `lag` edges late (reset-less, like the pipeline)
        late = {
            a: (delayed(m, d, lag, "spec_late"), delayed(m, v, lag, "spec_late"))
            for a, (d, v) in self.spec.outputs.items()
        }
        edges = Signal(range(lag + 2), init=0, reset_less=True)
        with m.If(edges <= lag):
            m.d.sync += edges.eq(edges + 1)
        checking = _after_reset(m)
        with m.If(checking & (edges > lag)):
            for a, fs in st.actuators.items():
                data, valid = late[a]
                shift = fields_width(fs)
                for f in fs:
                    shift -= f.width
                    m.d.comb += Assert(getattr(self.top, f"{a}_{f.name}") == data[shift : shift + f.width])
                m.d.comb += Assert(getattr(self.top, f"{a}_valid") == valid)
        with m.If(checking):
            for n, hw in self.top.layer_hw.items():
                spec = self.spec.layers[n]
                m.d.comb += [
                    Assert(hw.state == spec.state),
                    Assert(hw.data == spec.data),
                    Assert(hw.valid == spec.valid),
                ]
            free: dict[str, Value] = {}
            for chain in self.top.chains:
                for i, n in enumerate(chain):
                    f = Const(1)
                    for later in chain[i:]:
                        f = f & ~self.spec.nodes[later].recent
                    free[n] = f
            for n, hw in self.top.node_hw.items():
                _node_registers(m, hw, self.spec.nodes[n], free.get(n))
        return m
