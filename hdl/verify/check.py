"""Replay test vectors on Amaranth's simulator and list every difference from the model.

The cycle per tick: deposit registers (if the tick has a deposit), set the sensor
inputs and ``rst``, one rising clock edge, then read the actuator ports and all
registers and compare them with what :class:`subsume.engine.Machine` gave.

:func:`check_hardware` is the whole check behind ``subsume hdl --check``: every ROM
address and random ticks on the simulator, the pipelined top if asked, and the emitted
Verilog under cocotb + Icarus if asked; it returns a :class:`HardwareReport`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from amaranth import ClockDomain, Elaboratable, Module
from amaranth.sim import Simulator

from subsume.hdl.gateware.components import NodeHW, TableLayerHW, read_path
from subsume.hdl.gateware.top import RegisteredTop, StackTop, actuator_ports
from subsume.hdl.verify.vectors import Vectors, exhaustive_vectors, random_vectors
from subsume.stack import Stack

__all__ = ["CocotbReplay", "HardwareReport", "Mismatch", "check_hardware", "decision_latency", "run_amaranth"]


@dataclass(frozen=True)
class Mismatch:
    tick: int
    what: str
    expected: int
    got: int

    def __str__(self) -> str:
        return f"tick {self.tick}: {self.what} = {self.got}, model says {self.expected}"


@dataclass(frozen=True)
class CocotbReplay:
    """The same vectors replayed on the emitted Verilog under cocotb + Icarus."""

    ticks: int
    passed: bool
    first_failure: str | None  # the first mismatch the bench reported, or None
    results_xml: Path


@dataclass(frozen=True)
class HardwareReport:
    """What :func:`check_hardware` found; ``passed`` only when every part of it was equal."""

    rom: str  # the read path simulated
    ticks: int
    address_ticks: int  # ticks that deposit registers to reach every ROM address
    unreached: int  # ROM addresses no input wiring reaches (so no tick tests them)
    mismatches: tuple[Mismatch, ...]
    pipeline: int
    pipeline_ticks: int
    pipeline_mismatches: tuple[Mismatch, ...]  # the pipelined top, outputs ``pipeline`` ticks later
    cocotb: CocotbReplay | None

    @property
    def passed(self) -> bool:
        return not self.mismatches and not self.pipeline_mismatches and (self.cocotb is None or self.cocotb.passed)


def check_hardware(
    stack: Stack,
    *,
    rom: str = "bram",
    ticks: int = 0,
    pipeline: int = 0,
    cocotb_dir: str | os.PathLike | None = None,
) -> HardwareReport:
    """Simulate ``stack``'s top against :class:`subsume.engine.Machine`: every ROM address, then ``ticks`` random ticks.

    With ``pipeline`` N the pipelined top is replayed too (from reset, at least 100 ticks).
    With ``cocotb_dir`` the same vectors run on the emitted Verilog under cocotb + Icarus
    there. A later stage runs only when the earlier ones were equal. ``rom="ram"`` checks
    the block-RAM read path a loadable design has.
    """
    if cocotb_dir is not None and pipeline:
        raise ValueError("the cocotb replay is of the 1-edge design: check a pipelined top without it")
    style = read_path(rom)
    vectors = exhaustive_vectors(stack, style) + random_vectors(stack, ticks, style)
    mism = tuple(run_amaranth(StackTop(stack, rom=style), vectors))
    piped: tuple[Mismatch, ...] = ()
    piped_ticks = 0
    replay = None
    if pipeline and not mism:
        again = random_vectors(stack, max(ticks, 100), style)
        piped_ticks = again.stats["ticks"]
        piped = tuple(run_amaranth(StackTop(stack, rom=style, pipeline=pipeline), again))
    if cocotb_dir is not None and not mism:
        # cocotb is imported only when asked for: the simulator check needs Amaranth alone
        from subsume.hdl.verify.cosim import replay_verilog

        res = replay_verilog(stack, vectors, cocotb_dir, rom=style)
        bad = res.report.get("mismatches", [])
        replay = CocotbReplay(
            ticks=int(res.report.get("ticks", 0)),
            passed=res.passed,
            first_failure=str(bad[0]) if bad else None,
            results_xml=res.results_xml,
        )
    return HardwareReport(
        rom=style,
        ticks=vectors.stats["ticks"],
        address_ticks=vectors.stats["deposits"],
        unreached=vectors.stats.get("missed", 0),
        mismatches=mism,
        pipeline=pipeline,
        pipeline_ticks=piped_ticks,
        pipeline_mismatches=piped,
        cocotb=replay,
    )


class _Bench(Elaboratable):
    """The top with an explicit ``sync`` domain, so the testbench can drive its reset."""

    def __init__(self, top: Elaboratable):
        self.top = top
        self.cd = ClockDomain("sync")

    def elaborate(self, platform) -> Module:
        m = Module()
        m.domains.sync = self.cd
        m.submodules.top = self.top
        return m


def _observed(top: StackTop, vectors: Vectors) -> tuple[list, list, dict]:
    outs = [getattr(top, p) for p in vectors.outputs]
    regs = []
    for inst, sig in vectors.regs:
        hw = top.layer_hw.get(inst) or top.node_hw[inst]
        regs.append(getattr(hw, sig))
    parts: dict[str, TableLayerHW | NodeHW] = {**top.layer_hw, **top.node_hw}
    deposit_targets = {n: hw.register_signals() for n, hw in parts.items()}
    return outs, regs, deposit_targets


def run_amaranth(top: StackTop, vectors: Vectors, max_mismatches: int = 50) -> list[Mismatch]:
    """Simulate ``top`` through ``vectors``; returns the first ``max_mismatches`` differences.

    A top built with ``pipeline=N`` shows each tick's actuator values N edges later: its
    ports are compared with the vectors' outputs N ticks back (from tick N on); the
    registers are compared on their own tick as always. Such vectors must not deposit
    registers (the pipeline's copies would not follow)."""
    lag = getattr(top, "pipeline", 0)
    if lag and any("dep" in t for t in vectors.ticks):
        raise ValueError("a pipelined top replays vectors from reset only (no deposits)")
    bench = _Bench(top)
    ins = [getattr(top, s) for s in vectors.inputs]
    outs, regs, targets = _observed(top, vectors)
    mismatches: list[Mismatch] = []
    reg_names = [f"{i}.{s}" for i, s in vectors.regs]

    async def testbench(ctx) -> None:
        for k, t in enumerate(vectors.ticks):
            for inst, values in t.get("dep", {}).items():
                for reg, value in values.items():
                    ctx.set(targets[inst][reg], value)
            for sig, v in zip(ins, t["in"]):
                ctx.set(sig, v)
            ctx.set(bench.cd.rst, t["rst"])
            await ctx.tick()
            for name, sig, want in zip(vectors.outputs, outs, vectors.ticks[k - lag]["out"] if k >= lag else ()):
                got = ctx.get(sig)
                if got != want:
                    mismatches.append(Mismatch(k, name, want, got))
            for name, sig, want in zip(reg_names, regs, t["regs"]):
                got = ctx.get(sig)
                if got != want:
                    mismatches.append(Mismatch(k, name, want, got))
            if len(mismatches) >= max_mismatches:
                return

    sim = Simulator(bench)
    sim.add_clock(1e-6, domain="sync")
    sim.add_testbench(testbench)
    sim.run()
    return mismatches[:max_mismatches]


class _Pair(Elaboratable):
    """Two copies of a design on one clock, for the counterfactual latency measurement."""

    def __init__(self, a: Elaboratable, b: Elaboratable):
        self.a, self.b = a, b
        self.cd = ClockDomain("sync")

    def elaborate(self, platform) -> Module:
        m = Module()
        m.domains.sync = self.cd
        m.submodules.a = self.a
        m.submodules.b = self.b
        return m


def decision_latency(
    stack: Stack,
    *,
    rom: str = "bram",
    registered: bool = False,
    pipeline: int = 0,
    trials: int = 40,
    warmup: int = 6,
    horizon: int = 8,
    seed: int = 0,
) -> dict:
    """Clock edges from a sensor change to the first actuator change it causes, in simulation.

    Two copies of the design run in lock step from reset on the same sensor values; at
    some tick copy B's sensors change (and stay changed) while A's do not. The latency of
    a trial is the number of rising edges after which B's actuator ports first differ
    from A's (0 = a combinational path). The structural latency is the minimum over the
    trials where the change had an effect (a table can ignore inputs in some states).
    """
    make = RegisteredTop if registered else StackTop
    a, b = make(stack, rom=rom, pipeline=pipeline), make(stack, rom=rom, pipeline=pipeline)
    pair = _Pair(a, b)
    rng = np.random.default_rng(seed)
    outputs = [p for ps in actuator_ports(stack).values() for p in ps]
    found: list[int] = []

    def draw() -> dict[str, int]:
        return {s: int(rng.integers(0, 1 << w)) for s, w in stack.sensors.items()}

    async def bench(ctx) -> None:
        def apply(top, values):
            for s, v in values.items():
                ctx.set(getattr(top, s), v)

        def read(top):
            return [ctx.get(getattr(top, p)) for p in outputs]

        for _ in range(trials):
            c0, c1 = draw(), draw()
            if c0 == c1:
                continue
            ctx.set(pair.cd.rst, 1)
            await ctx.tick()
            ctx.set(pair.cd.rst, 0)
            for _ in range(warmup):
                apply(a, c0)
                apply(b, c0)
                await ctx.tick()
            apply(b, c1)
            for k in range(horizon + 1):
                if read(a) != read(b):
                    found.append(k)
                    break
                await ctx.tick()

    sim = Simulator(pair)
    sim.add_clock(1e-6, domain="sync")
    sim.add_testbench(bench)
    sim.run()
    return {
        "latency": min(found) if found else None,
        "trials": trials,
        "effective": len(found),
        "histogram": {int(k): found.count(k) for k in sorted(set(found))},
    }
