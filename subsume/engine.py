"""The tick engine: one clock of every layer at once, as the hardware does it.

Registers are each layer's state and output message and each S/I node's hold
counter; the S/I network between them is combinational. One ``step``:

1. the sensor bits for this tick are applied and the network is evaluated on the
   registers as they stand;
2. the clock edge: every layer latches ``table[state ‖ inputs]`` (next state and
   output message), every node loads its counter with ``hold`` if its ``by`` wire
   carries a valid message, else counts down to zero;
3. the network is evaluated again on the new registers and the actuator messages
   are returned.

So a layer's reaction to the sensors of tick t is visible in what step t returns,
and a node's counter reflects the ``by`` messages of earlier ticks. A suppressor
passes ``by`` when it is valid, blocks ``in`` while its counter is non-zero, and
passes ``in`` otherwise; an inhibitor blocks ``in`` while ``by`` is valid or its
counter is non-zero. An invalid message always carries all-zero data (a layer word
whose stored valid bit is 0 outputs zero data), so it reads as zeros on a layer input
and on actuator ports.

:class:`Machine` is the plain per-robot reference (also the model the HDL is checked
against); :class:`BatchMachine` steps B robots with numpy and may give each robot
its own table for any layer (what the GA does).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import networkx as nx
import numpy as np

from subsume.layer import unpack_fields
from subsume.stack import Stack

__all__ = ["BatchMachine", "BatchMessages", "Machine", "Message", "Registers", "WON_BY", "WON_IN", "WON_NONE"]

# who drove a node's output in a tick, for recordings: the dominant/inhibiting side, the
# subordinate side, or nobody (blocked or both silent)
WON_BY, WON_IN, WON_NONE = 2, 1, 0


class Message(NamedTuple):
    data: int
    valid: bool


@dataclass
class BatchMessages:
    data: np.ndarray  # (B,) int64
    valid: np.ndarray  # (B,) bool

    def fields(self, stack: Stack, actuator: str) -> dict[str, np.ndarray]:
        return unpack_fields(stack.actuators[actuator], self.data)


def _node_out(kind: str, count: int, inp: Message, by: Message) -> tuple[Message, int]:
    if kind == "suppress":
        if by.valid:
            return by, WON_BY
        if count > 0:
            return Message(0, False), WON_NONE
        return inp, WON_IN if inp.valid else WON_NONE
    if by.valid or count > 0:
        return Message(0, False), WON_NONE
    return inp, WON_IN if inp.valid else WON_NONE


@dataclass(frozen=True)
class Registers:
    """Every register of a stack at one moment: what a clock edge writes and a reset clears.

    ``state[layer]`` and ``out[layer]`` are each layer's state and output message,
    ``count[node]`` each S/I node's hold counter. The hardware has exactly these registers,
    so a test can load the same values into both and compare what follows.
    """

    state: Mapping[str, int]
    out: Mapping[str, Message]
    count: Mapping[str, int]


class Machine:
    """One robot's stack, stepped in plain Python: the reference semantics.

    ``state``, ``out`` and ``count`` are the registers (read them; change them only through
    :meth:`reset` and :meth:`load_registers`); ``won`` says who drove each node's output in
    the last :meth:`step`.
    """

    def __init__(self, stack: Stack):
        self.stack = stack
        self._order = stack.node_order()
        self._drivers = {(w.sink, w.port): w.source for w in stack.wires}
        self._decoded = {n: tuple(map(np.ndarray.tolist, layer.decoded())) for n, layer in stack.layers.items()}
        self._feeds = {
            n: tuple(self._drivers[(n, port)] for port, _ in layer.inputs) for n, layer in stack.layers.items()
        }
        self.reset()

    def reset(self) -> None:
        """All registers to zero: state 0, no valid message, counters idle (as the hardware's reset)."""
        self.state = {n: 0 for n in self.stack.layers}
        self.out = {n: Message(0, False) for n in self.stack.layers}
        self.count = {n: 0 for n in self.stack.nodes}
        self.won = {n: WON_NONE for n in self.stack.nodes}

    def registers(self) -> Registers:
        """A snapshot of every register."""
        return Registers(dict(self.state), dict(self.out), dict(self.count))

    def load_registers(self, regs: Registers) -> None:
        """Set every register (e.g. from a hardware trace, or a snapshot to roll back to)."""
        if set(regs.state) != set(self.stack.layers) or set(regs.count) != set(self.stack.nodes):
            raise ValueError("registers do not belong to this stack")
        for n, layer in self.stack.layers.items():
            if not 0 <= int(regs.state[n]) < (1 << layer.n_state_bits):
                raise ValueError(f"layer {n}: state {regs.state[n]} does not fit {layer.n_state_bits} bits")
        self.state = {n: int(v) for n, v in regs.state.items()}
        self.out = {n: Message(int(m.data), bool(m.valid)) for n, m in regs.out.items()}
        self.count = {n: int(v) for n, v in regs.count.items()}

    def _evaluate(self, sensors: Mapping[str, int]) -> tuple[dict[str, Message], dict[str, int]]:
        msgs: dict[str, Message] = {n: Message(int(sensors[n]), True) for n in self.stack.sensors}
        msgs.update(self.out)
        won: dict[str, int] = {}
        for n in self._order:
            node = self.stack.nodes[n]
            msgs[n], won[n] = _node_out(
                node.kind, self.count[n], msgs[self._drivers[(n, "in")]], msgs[self._drivers[(n, "by")]]
            )
        return msgs, won

    def network(self, sensors: Mapping[str, int]) -> dict[str, Message]:
        """The message on every part's output as the network shows it now; changes nothing."""
        return self._evaluate(sensors)[0]

    def layer_address(self, layer: str, msgs: Mapping[str, Message]) -> int:
        """The memory address ``layer`` reads at the next edge, given the network's messages."""
        lay = self.stack.layers[layer]
        # an invalid message reads as zero on a layer input
        values = [m.data if m.valid else 0 for m in map(msgs.__getitem__, self._feeds[layer])]
        return lay.address(self.state[layer], lay.pack_inputs(values))

    def step(self, sensors: Mapping[str, int]) -> dict[str, Message]:
        """Apply this tick's sensor bits, one clock edge, and return the actuators' messages."""
        msgs, _ = self._evaluate(sensors)
        for n in self.stack.layers:
            addr = self.layer_address(n, msgs)
            nxt, data, valid = self._decoded[n]
            self.state[n] = nxt[addr]
            self.out[n] = Message(data[addr], valid[addr])
        for n, node in self.stack.nodes.items():
            by = msgs[self._drivers[(n, "by")]]
            self.count[n] = node.hold if by.valid else max(self.count[n] - 1, 0)
        msgs, self.won = self._evaluate(sensors)
        return {a: msgs[self._drivers[(a, "")]] for a in self.stack.actuators}


class BatchMachine:
    """B robots' stacks stepped together; ``tables`` gives robots their own words per layer.

    ``tables[name]`` is an int array of shape (W,) shared by all robots or (B, W), one
    table per robot, in the layer's word layout.
    """

    def __init__(self, stack: Stack, batch: int, tables: Mapping[str, np.ndarray] | None = None):
        self.stack = stack
        self.batch = batch
        self._order = stack.node_order()
        self._drivers = {(w.sink, w.port): w.source for w in stack.wires}
        self._rows = np.arange(batch)
        self._tables: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        for n, layer in stack.layers.items():
            self.set_table(n, layer.words)
        for n, words in (tables or {}).items():
            self.set_table(n, words)
        self._hold = {n: node.hold for n, node in stack.nodes.items()}
        self._suppress = {n: node.kind == "suppress" for n, node in stack.nodes.items()}
        self._ones = np.ones(batch, bool)
        reads_sensor = {
            n
            for n in stack.nodes
            if any(
                stack.kind(p) == "sensor"
                for p in nx.ancestors(stack.graph.subgraph(set(stack.nodes) | set(stack.sensors)), n)
            )
        }
        self._network_is_registered = not reads_sensor
        self._cached: dict | None = None
        self.reset()

    def set_table(self, layer: str, words: np.ndarray) -> None:
        words = np.asarray(words, dtype=np.int64)
        lay = self.stack.layers[layer]
        if words.shape not in ((lay.n_words,), (self.batch, lay.n_words)):
            raise ValueError(
                f"layer {layer}: table shape {words.shape}, expected ({lay.n_words},) or ({self.batch}, {lay.n_words})"
            )
        self._tables[layer] = lay.decoded(words)

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Reset every robot, or only those where ``mask`` is true."""
        self._cached = None
        if mask is None or not hasattr(self, "state"):
            b = self.batch
            self.state = {n: np.zeros(b, np.int64) for n in self.stack.layers}
            self.data = {n: np.zeros(b, np.int64) for n in self.stack.layers}
            self.valid = {n: np.zeros(b, bool) for n in self.stack.layers}
            self.count = {n: np.zeros(b, np.int64) for n in self.stack.nodes}
            self.won = {n: np.zeros(b, np.int64) for n in self.stack.nodes}
            if mask is None:
                return
        for d in (self.state, self.data, self.count, self.won):
            for arr in d.values():
                arr[mask] = 0
        for arr in self.valid.values():
            arr[mask] = False

    def _sensor_columns(self, sensors: Mapping[str, np.ndarray] | np.ndarray) -> dict[str, np.ndarray]:
        if isinstance(sensors, np.ndarray):
            if sensors.ndim != 2 or sensors.shape[1] != len(self.stack.sensors):
                raise ValueError(f"sensor array must be (B, {len(self.stack.sensors)}) in declared order")
            return {n: sensors[:, i].astype(np.int64) for i, n in enumerate(self.stack.sensors)}
        return {n: self._column(sensors[n]) for n in self.stack.sensors}

    def _column(self, values: Any) -> np.ndarray:
        # a (B,) int64 column as it is: broadcast_to costs ~8 us a call, a large share of a
        # small batch's step in the simulator
        col = np.asarray(values, dtype=np.int64)
        return col if col.shape == (self.batch,) else np.broadcast_to(col, (self.batch,))

    def _network(self, cols: dict[str, np.ndarray], post_edge: bool) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        if not post_edge and self._cached is not None:
            return {**self._cached, **{n: (v, self._ones) for n, v in cols.items()}}
        msgs: dict[str, tuple[np.ndarray, np.ndarray]] = {n: (v, self._ones) for n, v in cols.items()}
        for n in self.stack.layers:
            msgs[n] = (self.data[n], self.valid[n])
        for n in self._order:
            in_d, in_v = msgs[self._drivers[(n, "in")]]
            by_d, by_v = msgs[self._drivers[(n, "by")]]
            pass_in = ~by_v & (self.count[n] == 0)
            if self._suppress[n]:
                valid = by_v | (pass_in & in_v)
                data = np.where(by_v, by_d, np.where(pass_in, in_d, 0))
                if post_edge:
                    self.won[n] = np.where(by_v, WON_BY, np.where(pass_in & in_v, WON_IN, WON_NONE))
            else:
                valid = pass_in & in_v
                data = np.where(pass_in, in_d, 0)
                if post_edge:
                    self.won[n] = np.where(valid, WON_IN, WON_NONE)
            msgs[n] = (data, valid)
        # with no node reading a sensor, the network only changes at clock edges: the next
        # step's pre-edge view is this post-edge one
        self._cached = msgs if post_edge and self._network_is_registered else None
        return msgs

    def step(self, sensors: Mapping[str, np.ndarray] | np.ndarray) -> dict[str, BatchMessages]:
        """Apply one tick of sensor values (dict of (B,) arrays or a (B, n_sensors) array)."""
        cols = self._sensor_columns(sensors)
        msgs = self._network(cols, post_edge=False)
        for n, layer in self.stack.layers.items():
            # invalid messages carry zero data, so data alone is the input value
            addr = layer.address(
                self.state[n], layer.pack_inputs([msgs[self._drivers[(n, port)]][0] for port, _ in layer.inputs])
            )
            nxt, data, valid = self._tables[n]
            if nxt.ndim == 1:
                self.state[n], self.data[n], self.valid[n] = nxt[addr], data[addr], valid[addr]
            else:
                idx = (self._rows, addr)
                self.state[n], self.data[n], self.valid[n] = nxt[idx], data[idx], valid[idx]
        for n in self.stack.nodes:
            by_v = msgs[self._drivers[(n, "by")]][1]
            self.count[n] = np.where(by_v, self._hold[n], np.maximum(self.count[n] - 1, 0))
        msgs = self._network(cols, post_edge=True)
        return {a: BatchMessages(*msgs[self._drivers[(a, "")]]) for a in self.stack.actuators}
