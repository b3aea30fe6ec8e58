"""The formal specs checked against the engine, so that a proof means "equal to ``Machine``".

The proofs of :mod:`subsume.hdl.verify.formal` show the gateware equal to the specs of
:mod:`subsume.hdl.gateware.spec`. Those specs restate the model in Amaranth (the address
packing, the node order, the drivers of every port); a mistake made the same way in the
gateware and in a spec (say, the inputs packed in reverse order in both) would be proved.
:func:`check_spec_against_engine` closes that loop on Amaranth's simulator:

1. every layer's :class:`~subsume.hdl.gateware.spec.LayerSpec`, for every state and every
   input value, latches the word :class:`subsume.layer.TableLayer` names at
   ``address(state, pack_inputs(values))``;
2. the whole :class:`~subsume.hdl.gateware.spec.StackSpec`, from reset, over random
   sensor ticks (with resets among them), gives every actuator the message
   :meth:`subsume.engine.Machine.step` gives.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from amaranth import ClockDomain, Elaboratable, Module
from amaranth.sim import Simulator

from subsume.engine import Machine
from subsume.hdl.gateware.spec import LayerSpec, StackSpec
from subsume.stack import Stack

__all__ = ["SpecEngineReport", "check_spec_against_engine"]


@dataclass(frozen=True)
class SpecEngineReport:
    """What the check found: the first differences (empty when the specs are the engine's)."""

    addresses: int  # (layer, state, inputs) cases compared
    ticks: int  # whole-stack ticks compared
    differences: tuple[str, ...]

    @property
    def passed(self) -> bool:
        return not self.differences

    def summary(self) -> str:
        if self.passed:
            return f"specs equal the engine: {self.addresses} layer addresses, {self.ticks} stack ticks"
        return f"specs differ from the engine: {self.differences[0]}"


class _Clocked(Elaboratable):
    def __init__(self, dut: Elaboratable):
        self.dut, self.cd = dut, ClockDomain("sync")

    def elaborate(self, platform: object) -> Module:
        m = Module()
        m.domains.sync = self.cd
        m.submodules.dut = self.dut
        return m


def _layer_cases(spec: LayerSpec, limit: int) -> tuple[int, list[str]]:
    lay = spec.layer
    nxt, data, valid = (a.tolist() for a in lay.decoded())
    values = list(itertools.product(*[range(1 << w) for _, w in lay.inputs]))
    cases = [(s, v) for s in range(lay.n_states) for v in values]
    bench = _Clocked(spec)
    diffs: list[str] = []

    async def testbench(ctx) -> None:  # ctx: amaranth's simulator context (no public type)
        for state, vals in cases:
            ctx.set(spec.state, state)
            for (name, _), v in zip(lay.inputs, vals):
                ctx.set(spec.inputs[name], v)
            await ctx.tick()
            addr = lay.address(state, lay.pack_inputs(vals))
            got = (ctx.get(spec.state), ctx.get(spec.data), ctx.get(spec.valid))
            want = (nxt[addr], data[addr], int(valid[addr]))
            if got != want and len(diffs) < limit:
                diffs.append(f"layer {lay.name}: state {state}, inputs {list(vals)}: spec {got}, engine {want}")

    sim = Simulator(bench)
    sim.add_clock(1e-6, domain="sync")
    sim.add_testbench(testbench)
    sim.run()
    return len(cases), diffs


def _stack_ticks(stack: Stack, spec: StackSpec, ticks: int, seed: int, limit: int) -> list[str]:
    rng = np.random.default_rng(seed)
    model = Machine(stack)
    bench = _Clocked(spec)
    diffs: list[str] = []
    stream = [{s: int(rng.integers(0, 1 << w)) for s, w in stack.sensors.items()} for _ in range(ticks)]
    resets = {int(t) for t in rng.integers(1, max(ticks, 2), size=max(ticks // 150, 1))}

    async def testbench(ctx) -> None:  # ctx: amaranth's simulator context (no public type)
        for t, sensors in enumerate(stream):
            if t in resets:
                ctx.set(bench.cd.rst, 1)
                await ctx.tick()
                ctx.set(bench.cd.rst, 0)
                model.reset()
            for s, v in sensors.items():
                ctx.set(spec.sensors[s], v)
            await ctx.tick()
            want = model.step(sensors)
            for a, (data, valid) in spec.outputs.items():
                got = (ctx.get(data), bool(ctx.get(valid)))
                if got != (want[a].data, want[a].valid) and len(diffs) < limit:
                    diffs.append(f"tick {t}: actuator {a}: spec {got}, engine {tuple(want[a])}")

    sim = Simulator(bench)
    sim.add_clock(1e-6, domain="sync")
    sim.add_testbench(testbench)
    sim.run()
    return diffs


def check_spec_against_engine(
    stack: Stack, *, ticks: int = 400, seed: int = 0, spec: StackSpec | None = None, limit: int = 20
) -> SpecEngineReport:
    """Simulate ``stack``'s specs (``spec``: another StackSpec, e.g. a mutant) against the engine; see above."""
    spec = spec if spec is not None else StackSpec(stack)
    addresses, diffs = 0, []
    for layer_spec in spec.layers.values():
        # a fresh copy: an elaboratable belongs to one design, and the stack run below elaborates the originals
        fresh = type(layer_spec)(layer_spec.layer)
        n, found = _layer_cases(fresh, limit)
        addresses += n
        diffs += found
    diffs += _stack_ticks(stack, spec, ticks, seed, limit)
    return SpecEngineReport(addresses=addresses, ticks=ticks, differences=tuple(diffs[:limit]))
