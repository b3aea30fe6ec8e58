"""Test vectors from the Python reference: what the hardware must do, tick by tick.

:class:`subsume.engine.Machine` is run on a stimulus and every tick is written down:
the sensor values, an optional *deposit* (register values forced into both the model and
the hardware before the tick, so that every ROM address can be reached, including states
no input sequence leads to), and what must be seen after the rising edge: the actuator
ports and every register (each layer's state, data and valid, each node's hold count).

The same vectors drive Amaranth's simulator (:mod:`subsume.hdl.check`) and the emitted Verilog
under cocotb on Icarus (:mod:`subsume.hdl.cocotb_benches.replay`), so both are checked against
one model run. The ROM style is needed only to translate a deposited Machine register
state into the hardware's flip-flops (a BRAM layer keeps one word register, a LUT layer
three).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from subsume.atomic import atomic_write
from subsume.engine import WON_BY, Machine, Message, Registers
from subsume.hdl.gateware.components import layer_register_values, node_register_values
from subsume.hdl.gateware.top import actuator_ports, chain_free_values
from subsume.layer import unpack_fields
from subsume.stack import Stack

__all__ = ["Recorder", "Vectors", "exhaustive_vectors", "random_sensors", "random_snapshot", "random_vectors"]


@dataclass
class Vectors:
    """Ticks to replay. ``regs`` names the observed registers as (instance, signal)."""

    inputs: list[str]
    outputs: list[str]
    regs: list[tuple[str, str]]
    ticks: list[dict[str, Any]] = field(default_factory=list)
    stats: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps(
            {
                "inputs": self.inputs,
                "outputs": self.outputs,
                "regs": self.regs,
                "ticks": self.ticks,
                "stats": self.stats,
            },
            separators=(",", ":"),
        )

    def save(self, path: str | os.PathLike) -> Path:
        return atomic_write(path, self.to_json())

    @classmethod
    def load(cls, path: str | os.PathLike) -> Vectors:
        d = json.loads(Path(path).read_text())
        return cls(d["inputs"], d["outputs"], [tuple(r) for r in d["regs"]], d["ticks"], d.get("stats", {}))

    def __add__(self, other: Vectors) -> Vectors:
        assert (self.inputs, self.outputs, self.regs) == (other.inputs, other.outputs, other.regs)
        stats = {
            k: self.stats.get(k, 0) + other.stats.get(k, 0)
            for k in set(self.stats) | set(other.stats)
            if isinstance(self.stats.get(k, 0), int) and isinstance(other.stats.get(k, 0), int)
        }
        return Vectors(
            inputs=self.inputs, outputs=self.outputs, regs=self.regs, ticks=self.ticks + other.ticks, stats=stats
        )


class Recorder:
    """Steps a Machine and records each tick as a vector for one hardware top."""

    def __init__(self, stack: Stack, rom: str = "bram"):
        self.stack, self.rom = stack, rom
        self.machine = Machine(stack)
        ports = actuator_ports(stack)
        self.vectors = Vectors(
            inputs=list(stack.sensors),
            outputs=[p for a in stack.actuators for p in ports[a]],
            regs=[(n, r) for n in stack.layers for r in ("state", "data", "valid")]
            + [(n, "count") for n in stack.nodes],
        )
        self.vectors.stats = {"ticks": 0, "resets": 0, "deposits": 0, "held_ticks": 0, "by_ticks": 0}

    def _expect_outputs(self, msgs: dict[str, Message]) -> list[int]:
        out: list[int] = []
        for a, fields in self.stack.actuators.items():
            m = msgs[a]
            out.extend(int(v) for v in unpack_fields(fields, int(m.data)).values())
            out.append(int(m.valid))
        return out

    def _expect_regs(self) -> list[int]:
        r = self.machine.registers()
        regs = []
        for n in self.stack.layers:
            regs += [int(r.state[n]), int(r.out[n].data), int(r.out[n].valid)]
        regs += [int(r.count[n]) for n in self.stack.nodes]
        return regs

    def deposit(self, state: dict[str, int], out: dict[str, Message], count: dict[str, int]) -> dict:
        """Put a register snapshot into the Machine; return the hardware's deposit for it."""
        self.machine.load_registers(Registers(state, out, count))
        dep: dict[str, dict[str, int]] = {}
        for n, lay in self.stack.layers.items():
            dep[n] = layer_register_values(lay, self.rom, int(state[n]), int(out[n].data), bool(out[n].valid))
        free = chain_free_values(self.stack, {n: int(c) for n, c in count.items()})
        for n, node in self.stack.nodes.items():
            regs = node_register_values(node.hold, int(count[n]), free.get(n))
            if regs:
                dep[n] = regs
        return dep

    def tick(self, sensors: dict[str, int], deposit: dict | None = None) -> None:
        out = self.machine.step(sensors)
        self._record(sensors, 0, deposit, out)

    def reset(self, sensors: dict[str, int]) -> None:
        """A clock edge with rst high: all registers to zero, outputs from the zero registers."""
        self.machine.reset()
        msgs = self.machine.network(sensors)  # the network on the reset registers, as after a reset edge
        out = {a: msgs[self.stack.driver(a)] for a in self.stack.actuators}
        self._record(sensors, 1, None, out)
        self.vectors.stats["resets"] += 1

    def _record(self, sensors: dict[str, int], rst: int, deposit: dict | None, out: dict[str, Message]) -> None:
        t = {
            "rst": rst,
            "in": [int(sensors[s]) for s in self.stack.sensors],
            "out": self._expect_outputs(out),
            "regs": self._expect_regs(),
        }
        if deposit is not None:
            t["dep"] = deposit
            self.vectors.stats["deposits"] += 1
        self.vectors.ticks.append(t)
        st = self.vectors.stats
        st["ticks"] += 1
        count = self.machine.registers().count
        for n in self.stack.nodes:
            # after the edge: a counter running while the dominant wire is silent is the hold at work
            if count[n] > 0 and self.machine.won[n] != WON_BY:
                st["held_ticks"] += 1
            if self.machine.won[n] == WON_BY:
                st["by_ticks"] += 1


def random_sensors(stack: Stack, rng: np.random.Generator) -> dict[str, int]:
    return {s: int(rng.integers(0, 1 << w)) for s, w in stack.sensors.items()}


def random_snapshot(stack: Stack, rng: np.random.Generator) -> tuple[dict, dict, dict]:
    """A register state the hardware can hold: any state code (also >= n_states), valid
    random for stored-valid layers and true for always-valid ones, any data if valid and
    zero data if not (the model's invariant), counters 0..hold."""
    state, out, count = {}, {}, {}
    for n, lay in stack.layers.items():
        state[n] = int(rng.integers(0, 1 << lay.n_state_bits))
        valid = bool(rng.integers(0, 2)) if lay.valid == "stored" else True
        out[n] = Message(int(rng.integers(0, 1 << lay.data_bits)) if valid else 0, valid)
    for n, node in stack.nodes.items():
        count[n] = int(rng.integers(0, node.hold + 1))
    return state, out, count


def exhaustive_vectors(stack: Stack, rom: str = "bram", seed: int = 0, tries: int = 400) -> Vectors:
    """One tick per ROM address of every layer, with a deposited register state.

    For address (state, inputs) of layer L: a random register snapshot with L in
    ``state`` is deposited, and sensors are chosen so L's inputs equal ``inputs`` (set
    directly where a sensor feeds the input, else searched at random through the S/I
    network). ``stats['missed']`` counts addresses no search reached.
    """
    rng = np.random.default_rng(seed)
    rec = Recorder(stack, rom)
    zero = {s: 0 for s in stack.sensors}
    rec.reset(zero)
    rec.tick(zero)  # one edge out of reset, so a BRAM layer's word register is live
    missed = 0
    for name, lay in stack.layers.items():
        ni = lay.n_input_bits
        for addr in range(lay.n_words):
            want_state, want_in = addr >> ni, addr & ((1 << ni) - 1)
            found = None
            for attempt in range(tries):
                state, out, count = random_snapshot(stack, rng)
                state[name] = want_state
                sensors = random_sensors(stack, rng)
                # every other attempt, steer: an input fed by a sensor (directly or down the
                # `in` side of S/I nodes) gets the wanted bits, and those nodes' counters 0
                shift = ni
                for port, width in lay.inputs:
                    shift -= width
                    src = stack.driver(name, port)
                    while attempt % 2 == 0 and src in stack.nodes:
                        count[src] = 0
                        src = stack.driver(src, "in")
                    if src in stack.sensors and attempt % 2 == 0:
                        sensors[src] = (want_in >> shift) & ((1 << width) - 1)
                saved = rec.machine.registers()
                rec.deposit(state, out, count)
                if rec.machine.layer_address(name, rec.machine.network(sensors)) == addr:
                    found = (state, out, count, sensors)
                    break
                rec.machine.load_registers(saved)
            if found is None:
                missed += 1
                continue
            state, out, count, sensors = found
            dep = rec.deposit(state, out, count)
            rec.tick(sensors, dep)
    rec.vectors.stats["missed"] = missed
    return rec.vectors


def random_vectors(
    stack: Stack, n_ticks: int, rom: str = "bram", seed: int = 0, reset_rate: float = 0.002, mean_hold: float = 3.0
) -> Vectors:
    """Random ticks from reset: each sensor keeps a value for a geometric number of ticks
    (so layers see patterns, not noise) and a reset edge comes now and then."""
    rng = np.random.default_rng(seed)
    rec = Recorder(stack, rom)
    sensors = random_sensors(stack, rng)
    rec.reset(sensors)
    p_change = 1.0 / mean_hold
    for _ in range(n_ticks):
        for s, w in stack.sensors.items():
            if rng.random() < p_change:
                sensors[s] = int(rng.integers(0, 1 << w))
        if rng.random() < reset_rate:
            rec.reset(sensors)
        else:
            rec.tick(sensors)
    return rec.vectors
