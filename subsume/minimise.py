"""Minimisation of a table layer: unreachable states removed, equivalent states merged.

A layer is a Mealy machine clocked by the stack: from state ``s`` on inputs ``i`` it goes
to ``next(s, i)`` and registers the message ``(data, valid)`` of that word. Two states are
equivalent when every input sequence gives the same messages from either; the minimal
machine has one state per class of the reachable states (from reset state 0). Moore's
partition refinement finds the classes: split by the row of messages, then by the classes
of the next states, until nothing splits. Messages compare as the engine sees them: an
invalid message carries no data (its stored data bits are ignored).

Every state the state register can hold counts, including codes ``>= n_states`` (rows of
zeros: go to 0, no output) a table may jump to. The result keeps the inputs, fields and
valid mode; its states are numbered in breadth-first order from state 0, so it has the
same geometry or fewer state bits. Numpy only (this is the core).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from subsume.layer import TableLayer

__all__ = ["Minimised", "effective_states", "minimise", "reachable_states"]


@dataclass(frozen=True)
class Minimised:
    layer: TableLayer  # the minimal layer (same behaviour)
    original_states: int  # the layer's declared states
    reachable: int  # states reachable from state 0
    classes: tuple[tuple[int, ...], ...]  # original states of each new state, new state k = classes[k]

    @property
    def states(self) -> int:
        return len(self.classes)

    def summary(self) -> str:
        merged = self.reachable - self.states

        def n(k: int, what: str) -> str:
            return f"{k} {what}" + ("" if k == 1 else "s")

        return (
            f"{self.layer.name}: {n(self.original_states, 'state')} declared, {self.reachable} reachable from "
            f"state 0, {self.states} after merging {n(merged, 'equivalent state')}: "
            f"effective states {self.states}"
        )


def _rows(layer: TableLayer) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(next, data, valid) as (2^N_b, 2^N_i) arrays over every state code."""
    nxt, data, valid = layer.decoded()
    shape = (1 << layer.n_state_bits, 1 << layer.n_input_bits)
    return nxt.reshape(shape), data.reshape(shape), valid.reshape(shape)


def reachable_states(layer: TableLayer) -> list[int]:
    """States reachable from state 0 on any inputs, in breadth-first order."""
    nxt, _, _ = _rows(layer)
    order, seen = [0], {0}
    for s in order:  # the list grows while it is walked: a queue
        for t in dict.fromkeys(int(v) for v in nxt[s]):
            if t not in seen:
                seen.add(t)
                order.append(t)
    return order


def minimise(layer: TableLayer) -> Minimised:
    """The minimal layer with the same messages for every input sequence from reset."""
    nxt, data, valid = _rows(layer)
    order = reachable_states(layer)
    out = np.where(valid, data + 1, 0)  # one number per message: 0 = invalid
    # initial classes: the row of messages
    cls: dict[int, int] = {}
    keys: dict[tuple, int] = {}
    for s in order:
        cls[s] = keys.setdefault(tuple(out[s].tolist()), len(keys))
    while True:
        keys = {}
        new = {s: keys.setdefault((cls[s],) + tuple(cls[int(t)] for t in nxt[s]), len(keys)) for s in order}
        if len(keys) == len(set(cls.values())):
            break
        cls = new
    # number the classes in breadth-first order of their first member
    number: dict[int, int] = {}
    for s in order:
        number.setdefault(cls[s], len(number))
    members: list[list[int]] = [[] for _ in number]
    for s in order:
        members[number[cls[s]]].append(s)
    k = len(members)
    small = replace(layer, n_states=k, words=None)  # type: ignore[arg-type]  # None: zero words, the geometry for k states
    words = np.zeros(small.n_words, np.int64)
    low = (1 << layer.out_bits) - 1
    for c, group in enumerate(members):
        rep = group[0]
        for i in range(1 << layer.n_input_bits):
            w = int(layer.words[layer.address(rep, i)])
            words[small.address(c, i)] = (number[cls[int(nxt[rep, i])]] << layer.out_bits) | (w & low)
    return Minimised(small.with_words(words), layer.n_states, len(order), tuple(tuple(g) for g in members))


def effective_states(layer: TableLayer) -> int:
    """How many states the layer's behaviour needs: reachable ones, equivalent ones merged."""
    return minimise(layer).states
