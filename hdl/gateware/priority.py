"""Priority trees: how a chain of suppressors and inhibitors picks its message in hardware.

A chain's output is the message of its topmost node that stops the search (its ``by`` valid,
or holding), so it is a balanced tree of 2:1 muxes over the chain's leaves; the pipelined
top registers some of its levels (:func:`priority_tree`) and its leaves (:func:`shadow_leaves`).
"""

from __future__ import annotations

from amaranth import Const, Module, Mux, ResetSignal, Signal, Value

from subsume.hdl.gateware.components import NodeHW

__all__ = ["KEEP_TREE_LEVELS", "balanced", "delayed", "pipeline_cuts", "priority_tree", "shadow_leaves"]


def balanced(op, values: list, empty: Value | None = None) -> Value:
    """``op`` over ``values`` as a balanced tree (depth log2 n, not n)."""
    if not values:
        return empty
    while len(values) > 1:
        values = [op(values[i], values[i + 1]) if i + 1 < len(values) else values[i] for i in range(0, len(values), 2)]
    return values[0]


def pipeline_cuts(levels: int, stages: int) -> list[int]:
    """How many tree levels each of the ``stages + 1`` combinational segments gets: as even
    as possible, the first segments (which start at the far-away block RAMs) the lighter."""
    base, extra = divmod(levels, stages + 1)
    return [base + (1 if k >= stages + 1 - extra else 0) for k in range(stages + 1)]


# From this many tree levels on, every tree node is a kept wire (see _kept).
KEEP_TREE_LEVELS = 4


def _kept(m: Module, value: Value, name: str) -> Signal:
    """``value`` on a wire Yosys keeps: ABC then maps every tree node to its own LUT4
    (each has at most four inputs), so the tree is exactly log2(leaves) LUTs deep. Left
    to itself ABC re-balanced the 16-layer tree into five levels (UP5K, worst of 5 seeds:
    48.0 -> 56.6 MHz with the kept wires). At three levels it maps the tree well itself."""
    wire = Signal(len(value), name=name, attrs={"keep": 1})
    m.d.comb += wire.eq(value)
    return wire


def priority_tree(
    m: Module, leaves: list[tuple[Value, Value, Value]], stages: int = 0, keep: bool = True
) -> tuple[Value, Value]:
    """The message of the highest leaf whose ``stop`` is set, as a balanced mux tree.

    ``leaves`` run from the chain's ``in`` (stop 1) to its last node, each (data, valid,
    stop). A chain node stops the search when its ``by`` is valid or it holds; its
    message is then ``by`` (a suppressor; invalid and zero while it only holds) or
    nothing (an inhibitor). So the chain's output is the payload of the topmost stop:
    log2(leaves) levels of 2:1 muxes, each one LUT4 on iCE40 (the first level takes the
    stop terms, valid | held, straight from the registers).

    ``stages`` > 0 puts that many register stages into the tree (and plain delay stages
    once the tree has no level left): the output is the same value ``stages`` edges later.
    Without stages (and with ``keep``) a tree of KEEP_TREE_LEVELS levels or more has
    every node on a kept wire (:func:`_kept`). The pipelined tree is left to ABC, which
    maps its short segments well, and so is the live tree of a pipelined top: kept wires
    are never removed, and there it mostly drives nothing.
    """
    levels, n = 0, len(leaves)
    while n > 1:
        n, levels = (n + 1) // 2, levels + 1
    cuts = pipeline_cuts(levels, stages)
    nodes = list(leaves)
    for seg, count in enumerate(cuts):
        for _ in range(count):
            nxt = []
            for i in range(0, len(nodes), 2):
                if i + 1 == len(nodes):
                    nxt.append(nodes[i])
                    continue
                (ld, lv, ls), (ud, uv, us) = nodes[i], nodes[i + 1]
                node = (Mux(us, ud, ld), Mux(us, uv, lv), us | ls)
                if keep and not stages and levels >= KEEP_TREE_LEVELS:
                    node = tuple(_kept(m, x, f"tree_{part}") for x, part in zip(node, ("data", "valid", "stop")))
                nxt.append(node)
            nodes = nxt
        if seg < stages:
            # a register stage: every value of this level, not reset (the stream goes on
            # through a reset, the outputs simply lag the default mode by `stages` edges)
            regs = []
            for d, v, stop in nodes:
                rd = Signal(len(d), reset_less=True)
                rv, rs = Signal(reset_less=True), Signal(reset_less=True)
                m.d.sync += [rd.eq(d), rv.eq(v), rs.eq(stop)]
                regs.append((rd, rv, rs))
            nodes = regs
    d, v, _ = nodes[0]
    return d, v


def shadow_leaves(
    m: Module,
    hws: list[NodeHW],
    msg_in: tuple[Value, Value],
    by: list[tuple[Value, Value]],
    by_live: list[Value],
    width: int,
) -> list[tuple[Value, Value, Value]]:
    """A chain's tree leaves one edge late, for the pipeline: every incoming message goes
    straight from its block RAM into a register (no logic on that long route), and each
    hold counter is run again on the registered ``by`` valid bits. That copy equals the
    node's own counter one edge earlier, so the leaves are exactly the default mode's,
    delayed by one edge, while every register-to-register path is one LUT deep."""
    rst_d = Signal(reset_less=True)
    m.d.sync += rst_d.eq(ResetSignal("sync"))

    def reg(value: Value) -> Signal:
        r = Signal(len(value), reset_less=True)
        m.d.sync += r.eq(value)
        return r

    leaves = [(reg(msg_in[0][:width]), reg(msg_in[1]), Const(1))]
    for hw, (bd, bv), bv_live in zip(hws, by, by_live):
        bv_r = reg(bv)
        stop = bv_r
        if hw.hold > 0:
            count = Signal(len(hw.count_r), reset_less=True)
            held = Signal(reset_less=True)
            # the same recurrence as the node's counter, on its inputs one edge late
            bl = bv_r if bv_live is bv else reg(bv_live)
            # reset by masking, not a mux: Yosys turns "rst ? 0 : x" into a flip-flop's
            # synchronous-reset pin, whose routing is slower than one more LUT input
            keep = (~rst_d).replicate(len(count))
            # (count - 1 if count else 0): no `held` term, so a 2-bit counter is one LUT per bit
            m.d.sync += [
                count.eq(Mux(bl, hw.hold, Mux(count == 0, 0, count - 1)) & keep),
                held.eq(~rst_d & (bl | (count > 1))),
            ]
            stop = bv_r | held
        payload = (reg(bd[:width]), bv_r) if hw.kind == "suppress" else (Const(0, width), Const(0))
        leaves.append((*payload, stop))
    return leaves


def delayed(m: Module, value: Value, stages: int, name: str | None = None) -> Value:
    """``value`` through ``stages`` registers (not reset, like the pipeline's), named ``name0``... if given."""
    for i in range(stages):
        r = Signal(len(value), reset_less=True, name=None if name is None else f"{name}{i}")
        m.d.sync += r.eq(value)
        value = r
    return value
