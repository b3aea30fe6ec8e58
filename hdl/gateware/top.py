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

import operator
from collections.abc import Mapping, Sequence

import numpy as np
from amaranth import Const, Module, Mux, Signal, Value
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from subsume.hdl.gateware.components import NodeHW, TableLayerHW
from subsume.hdl.gateware.names import safe_module_name
from subsume.hdl.gateware.priority import balanced, delayed, priority_tree, shadow_leaves
from subsume.layer import fields_width
from subsume.stack import Stack
from subsume.yamlio import SpecError

__all__ = [
    "MAX_PIPELINE",
    "NETWORKS",
    "RegisteredTop",
    "StackTop",
    "actuator_ports",
    "chain_free_values",
    "module_name",
    "node_chains",
    "top_ports",
]

RESERVED_PORTS = {"clk", "rst"}
MAX_PIPELINE = 8
# How a chain of suppressors/inhibitors is computed: "flat" (one AND-OR gated by the `by`
# valid bits and registered free flags), "tree" (priority_tree) or "auto": flat up to
# FLAT_MAX_NODES nodes, where it measured faster on UP5K, the tree beyond (fewer levels).
NETWORKS = ("auto", "tree", "flat")
FLAT_MAX_NODES = 3


def module_name(name: str) -> str:
    """A Verilog identifier from a stack or layer name ("paper-avoider" -> "paper_avoider",
    a reserved word such as "const" -> "const_")."""
    return safe_module_name(name)


def top_ports(stack: Stack) -> dict[str, tuple[str, int]]:
    """Port name -> (direction, width) of the stack's top, clk and rst first."""
    ports: dict[str, tuple[str, int]] = {"clk": ("in", 1), "rst": ("in", 1)}
    where = stack.source

    def add(name: str, direction: str, width: int) -> None:
        if name in ports:
            raise SpecError(
                f"port name {name!r} is used twice in the hardware top (clk and rst are reserved, "
                f"actuator ports are <actuator>_<field> and <actuator>_valid): rename a sensor, "
                f"actuator or field",
                where,
                key=name,
            )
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


def node_chains(stack: Stack) -> list[list[str]]:
    """Chains of S/I nodes, first to last, each at least three nodes long: a node whose
    output drives nothing but the ``in`` port of the next node belongs to that node's chain.

    The top computes a chain's last output in one flat AND-OR (each message gated by the
    later nodes' ``by`` valid bits and one registered ``free`` flag) instead of node by node.
    Two nodes are left alone: node by node they are already two LUT levels on iCE40, and
    the extra flags only add paths there.
    """
    consumers: dict[str, list[tuple[str, str]]] = {}
    for w in stack.wires:
        consumers.setdefault(w.source, []).append((w.sink, w.port))
    nxt = {}
    for n in stack.nodes:
        c = consumers.get(n, [])
        if len(c) == 1 and c[0][0] in stack.nodes and c[0][1] == "in":
            nxt[n] = c[0][0]
    heads = [n for n in stack.node_order() if n in nxt and n not in nxt.values()]
    chains = []
    for n in heads:
        chain = [n]
        while chain[-1] in nxt:
            chain.append(nxt[chain[-1]])
        if len(chain) >= 3:
            chains.append(chain)
    return chains


def chain_free_values(stack: Stack, count: Mapping[str, int]) -> dict[str, int]:
    """The ``free`` flag of every chained node for hold counters ``count``."""
    free = {}
    for chain in node_chains(stack):
        f = 1
        for n in reversed(chain):
            f &= int(count[n] == 0)
            free[n] = f
    return free


class StackTop(wiring.Component):
    """Hardware for a whole :class:`~subsume.stack.Stack`.

    ``rom`` is the ROM style of every layer ("bram" or "lut"); ``tables`` replaces
    layer tables in the hardware only (mutation tests). ``layer_hw`` and ``node_hw`` give
    the sub-components, so a testbench can read and deposit their registers.

    ``pipeline=N`` (0..MAX_PIPELINE) is the pipelined mode: every actuator port shows what
    the default mode shows, N edges later (decision latency 1 + N edges for any depth);
    the registers and their reset are unchanged. The default (N = 0) keeps the 1-edge
    latency. ``network`` chooses how chains are computed (see NETWORKS).
    """

    def __new__(cls, stack: Stack, *args, pipeline: int = 0, network: str = "auto", **kwargs):
        # Checked before the object exists: a design that cannot be built is never created,
        # so Amaranth has no unused elaboratable to warn about.
        if not 0 <= pipeline <= MAX_PIPELINE:
            raise ValueError(f"pipeline must be 0..{MAX_PIPELINE}")
        if network not in NETWORKS:
            raise ValueError(f"network must be one of {NETWORKS}")
        top_ports(stack)
        # src_loc_at=1: Amaranth's notes about this object name the caller's line, not this one
        return super().__new__(cls, stack, *args, pipeline=pipeline, network=network, src_loc_at=1, **kwargs)

    def __init__(
        self,
        stack: Stack,
        *,
        rom: str = "bram",
        tables: Mapping[str, Sequence[int] | np.ndarray] | None = None,
        pipeline: int = 0,
        network: str = "auto",
    ):
        self.stack = stack
        self.pipeline, self.network = pipeline, network
        ports = top_ports(stack)
        super().__init__(
            {name: (In if d == "in" else Out)(w) for name, (d, w) in ports.items() if name not in RESERVED_PORTS}
        )
        tables = dict(tables or {})
        unknown = set(tables) - set(stack.layers)
        if unknown:
            raise ValueError(f"tables for unknown layers: {sorted(unknown)}")
        self.layer_hw = {n: TableLayerHW(layer, rom=rom, words=tables.get(n)) for n, layer in stack.layers.items()}
        self.chains = node_chains(stack)
        chained = {n for c in self.chains for n in c}
        self.node_hw = {
            n: NodeHW(node.kind, stack.width(stack.driver(n, "in")), node.hold, chained=n in chained)
            for n, node in stack.nodes.items()
        }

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
        # Chains: the last node's output as one flat AND-OR, the same value as node by node
        # (an invalid message carries zero data, so "by if valid" is by_data). A message
        # entering at node i passes when no later node's `by` is valid and the registered
        # free flag of node i+1 says none of them holds: two LUT levels for 4 layers where
        # the node-by-node chain needs one per node.
        order = {n: i for i, n in enumerate(st.node_order())}
        piped: dict[str, tuple[Value, Value]] = {}
        for chain in sorted(self.chains, key=lambda c: order[c[-1]]):
            hws = [self.node_hw[n] for n in chain]
            for i, hw in enumerate(hws):
                # a balanced AND per node, not a chain through the nodes: a handful of
                # LUT levels from the `by` valid bits to the free flags for any length
                m.d.comb += hw.down_free_next.eq(
                    balanced(operator.and_, [h.own_free_next for h in hws[i + 1 :]], Const(1))
                )
            width = hws[-1].width
            by = [msgs[st.driver(n, "by")] for n in chain]
            in_d, in_v = msgs[st.driver(chain[0], "in")]
            leaves = [(in_d[:width], in_v, Const(1))]
            for hw, (bd, bv) in zip(hws, by):
                stop = bv | hw.held if hw.hold > 0 else bv
                leaves.append((bd[:width], bv, stop) if hw.kind == "suppress" else (Const(0, width), Const(0), stop))
            if self.network == "tree" or (self.network == "auto" and len(chain) > FLAT_MAX_NODES):
                msgs[chain[-1]] = priority_tree(m, leaves, keep=not self.pipeline)
                continue
            data_terms, valid_terms = [], []
            for i in range(len(chain) + 1):
                # the message entering at node i (i = len: the chain's `in`) passes when no
                # later node's `by` is valid and none of them holds
                if i == len(chain):
                    d, v = msgs[st.driver(chain[0], "in")]
                    later = range(len(chain))
                else:
                    if hws[i].kind != "suppress":
                        continue
                    d, v = by[i]
                    later = range(i + 1, len(chain))
                first = min(later, default=len(chain))
                g = balanced(
                    operator.and_,
                    [~by[j][1] for j in later] + ([hws[first].free] if first < len(chain) else []),
                    Const(1),
                )
                data_terms.append(d[:width] & g.replicate(width))
                valid_terms.append(v & g)
            msgs[chain[-1]] = (balanced(operator.or_, data_terms), balanced(operator.or_, valid_terms))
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
        if self.pipeline:
            piped = self._pipelined(m, msgs)
        for act, fields in st.actuators.items():
            src = st.driver(act)
            if not self.pipeline:
                d, v = msgs[src]
            elif src in piped:
                d, v = piped[src]
            else:
                d, v = (delayed(m, x, self.pipeline) for x in self._late[src])
            shift = fields_width(fields)
            for f in fields:
                shift -= f.width
                m.d.comb += getattr(self, f"{act}_{f.name}").eq(d[shift : shift + f.width])
            m.d.comb += getattr(self, f"{act}_valid").eq(v)
        return m

    def _pipelined(self, m: Module, live: dict[str, tuple[Value, Value]]) -> dict[str, tuple[Value, Value]]:
        """The actuators' messages one edge late (then ``pipeline - 1`` stages more).

        The late network is the live one evaluated on the same registers with the sensors
        of the last edge (registered), so between edges k and k+1 it shows exactly what the
        default mode's outputs showed after edge k. A chain on an actuator is the fast
        case: its leaves are registered and its tree pipelined (:func:`shadow_leaves`)."""
        st = self.stack
        late: dict[str, tuple[Value, Value]] = {}
        for n in st.sensors:
            r = Signal(st.sensors[n], reset_less=True, name=f"{n}_last")
            m.d.sync += r.eq(getattr(self, n))
            late[n] = (r, Const(1))
        for n in st.layers:
            late[n] = live[n]
        for n in st.node_order():
            hw = self.node_hw[n]
            (in_d, in_v), (by_d, by_v) = late[st.driver(n, "in")], late[st.driver(n, "by")]
            held = hw.held if hw.hold > 0 else Const(0)
            keep = (~by_v & ~held).replicate(hw.width)
            if hw.kind == "suppress":
                late[n] = (by_d[: hw.width] | (in_d[: hw.width] & keep), by_v | (~held & in_v))
            else:
                late[n] = (in_d[: hw.width] & keep, ~by_v & ~held & in_v)
        self._late = late
        piped = {}
        for chain in self.chains:
            if not any(st.driver(a) == chain[-1] for a in st.actuators):
                continue
            hws = [self.node_hw[n] for n in chain]
            width = hws[-1].width
            # payloads and `by` valid bits as the default mode saw them; the counters' own
            # copy is fed the live `by` valid bits, as the real counters are
            leaves = shadow_leaves(
                m,
                hws,
                late[st.driver(chain[0], "in")],
                [late[st.driver(n, "by")] for n in chain],
                [live[st.driver(n, "by")][1] for n in chain],
                width,
            )
            piped[chain[-1]] = priority_tree(m, leaves, self.pipeline - 1)
        return piped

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

    def __init__(self, stack: Stack, *, rom: str = "bram", tables=None, pipeline: int = 0, network: str = "auto"):
        self.top = StackTop(stack, rom=rom, tables=tables, pipeline=pipeline, network=network)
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
