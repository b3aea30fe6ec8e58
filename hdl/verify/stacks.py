"""Generated stacks for tests and benchmarks: random tables, several hold times.

Every stack goes through :func:`subsume.stack_spec.build_stack`, so it is validated like a
user's file. :func:`chain_stack` is the benchmark's shape: N copies of the paper's
8-state, 4-input layer (with random tables) joined by a suppressor chain.
"""

from __future__ import annotations

import numpy as np

from subsume.layer import MOTOR_FIELDS, Field, TableLayer
from subsume.stack import Stack
from subsume.stack_spec import build_stack

__all__ = ["PAPER_SENSORS", "STRESS", "chain_stack", "random_layer", "random_stack", "stress_stack"]

PAPER_SENSORS = {"F1": 1, "F2": 1, "L": 1, "R": 1}  # 2 front, left, right (paper §VI)


def random_layer(
    name: str,
    n_states: int,
    inputs: list[tuple[str, int]],
    valid: str,
    rng: np.random.Generator,
    fields: tuple[Field, ...] = MOTOR_FIELDS,
) -> TableLayer:
    """A layer with a random table: random next states (< n_states), data and valid bits."""
    lay = TableLayer(name, n_states, tuple(inputs), fields, valid)
    words = np.zeros(lay.n_words, dtype=np.int64)
    for addr in range(n_states << lay.n_input_bits):
        values = {f.name: int(rng.integers(0, 1 << f.width)) for f in fields}
        words[addr] = lay.make_word(int(rng.integers(0, n_states)), values, bool(rng.integers(0, 2)))
    return lay.with_words(words)


def chain_stack(n_layers: int, seed: int = 0, hold: int = 2, n_states: int = 8) -> Stack:
    """``n_layers`` paper-sized layers on the same four sensors; l0 always speaks, each
    higher layer has a stored valid bit and suppresses the chain below it (hold ticks)."""
    rng = np.random.default_rng(seed)
    inputs = list(PAPER_SENSORS.items())
    layers, nodes, wires = {}, {}, []
    for i in range(n_layers):
        name = f"l{i}"
        layers[name] = random_layer(name, n_states, inputs, "always" if i == 0 else "stored", rng)
        wires += [f"{s} -> {name}.{s}" for s in PAPER_SENSORS]
    below = "l0"
    for i in range(1, n_layers):
        nodes[f"s{i}"] = {"type": "suppress", "hold": hold}
        wires += [f"{below} -> s{i}.in", f"l{i} -> s{i}.by"]
        below = f"s{i}"
    wires.append(f"{below} -> motors")
    doc = {
        "stack": f"chain{n_layers}",
        "sensors": dict(PAPER_SENSORS),
        "actuators": {"motors": "motor"},
        "layers": layers,
        "nodes": nodes,
        "wires": wires,
    }
    return build_stack(doc, file=f"<chain{n_layers}>")


def random_stack(seed: int, holds: tuple[int, ...] = (0, 1, 2, 3, 5, 7)) -> Stack:
    """A random valid stack: 2-4 layers on 2-5 sensors (1-2 bits), a chain of suppressors
    and inhibitors with hold times from ``holds`` on the motor wire, sometimes an inhibitor
    on a layer's input wire (another layer inhibits it) and a sensor wired straight to a
    second actuator."""
    rng = np.random.default_rng(seed)
    sensors = {f"s{i}": int(rng.integers(1, 3)) for i in range(int(rng.integers(2, 6)))}
    names = list(sensors)
    n_layers = int(rng.integers(2, 5))
    layers, nodes, wires = {}, {}, []
    inhibited_input = None
    for i in range(n_layers):
        name = f"L{i}"
        k = int(rng.integers(0, min(3, len(names)) + 1))
        srcs = [str(s) for s in rng.choice(names, size=k, replace=False)]
        inputs = [(f"i{j}", sensors[s]) for j, s in enumerate(srcs)]
        n_states = int(rng.choice([1, 2, 3, 5, 8]))
        valid = "always" if i == 0 else "stored"
        layers[name] = random_layer(name, n_states, inputs, valid, rng)
        for j, s in enumerate(srcs):
            if i > 0 and j == 0 and inhibited_input is None and rng.random() < 0.6:
                inhibited_input = (name, f"i{j}", s)
                continue
            wires.append(f"{s} -> {name}.i{j}")
    order = [f"L{i}" for i in range(n_layers)]
    below = order[0]
    for i, upper in enumerate(order[1:], start=1):
        kind = "suppress" if rng.random() < 0.7 else "inhibit"
        node = f"n{i}"
        nodes[node] = {"type": kind, "hold": int(rng.choice(holds))}
        wires += [f"{below} -> {node}.in", f"{upper} -> {node}.by"]
        below = node
    wires.append(f"{below} -> motors")
    if inhibited_input is not None:
        lname, port, s = inhibited_input
        # the lowest layer inhibits a sensor wire of a higher one: an S/I node on an input
        by = [n for n in order[1:] if n != lname] or [order[0]]
        nodes["inh_in"] = {"type": "inhibit", "hold": int(rng.choice(holds))}
        wires += [f"{s} -> inh_in.in", f"{by[int(rng.integers(0, len(by)))]} -> inh_in.by", f"inh_in -> {lname}.{port}"]
    actuators: dict = {"motors": "motor"}
    if rng.random() < 0.5:
        s = names[0]
        actuators["aux"] = {"level": sensors[s]}
        wires.append(f"{s} -> aux")
    doc = {
        "stack": f"random{seed}",
        "sensors": sensors,
        "actuators": actuators,
        "layers": layers,
        "nodes": nodes,
        "wires": wires,
    }
    return build_stack(doc, file=f"<random{seed}>")


# ---------------------------------------------------------------------------------------
# stress stacks: the shapes where a register left undefined after reset would show

STRESS_FIELDS = (Field("m", 2),)  # a 2-bit message, so layers can read each other cheaply
STRESS = ("loop", "chain", "deep16", "tiny")


def _stress_doc(kind: str, rng: np.random.Generator) -> dict:
    msg = STRESS_FIELDS[0].width
    layers: dict = {}
    nodes: dict = {}
    wires: list[str] = []
    sensors = {"s0": 1, "s1": 1}
    actuators: dict = {"act": {"m": msg}}

    def layer(name: str, n_states: int, inputs: dict[str, tuple[str, int]], valid: str = "stored") -> None:
        lay = random_layer(name, n_states, [(p, w) for p, (_, w) in inputs.items()], valid, rng, STRESS_FIELDS)
        layers[name] = lay
        wires.extend(f"{src} -> {name}.{p}" for p, (src, _) in inputs.items())

    def node(name: str, kind_: str, hold: int, inp: str, by: str) -> None:
        nodes[name] = {"type": kind_, "hold": hold}
        wires.extend([f"{inp} -> {name}.in", f"{by} -> {name}.by"])

    if kind == "loop":
        # A and B read each other (a loop through registers); B reads A through an inhibitor
        # driven by a sensor; the output inhibitor's `by` is another node's output
        layer("A", 3, {"b": ("B", msg), "s": ("s0", 1)})
        layer("B", 2, {"a": ("gate", msg)})
        node("gate", "inhibit", 1, "A", "s1")
        node("sup", "suppress", 2, "B", "A")
        node("quiet", "inhibit", 3, "sup", "gate")
        wires.append("quiet -> act")
        actuators["raw"] = {"m": msg}
        wires.append("A -> raw")
    elif kind in ("chain", "deep16"):
        # a chain of suppressors (and inhibitors) whose output the lowest layer reads back
        n = 6 if kind == "chain" else 16
        layer("l0", 2, {"fb": ("n" + str(n - 1), msg), "s": ("s0", 1)}, valid="always")
        for i in range(1, n):
            layer(f"l{i}", 2, {"s": (("s1", "s0")[i % 2], 1)})
        below = "l0"
        for i in range(1, n):
            kind_ = "inhibit" if kind == "chain" and i % 3 == 2 else "suppress"
            node(f"n{i}", kind_, int(rng.integers(0, 4)), below, f"l{i}")
            below = f"n{i}"
        wires[wires.index(f"n{n - 1} -> l0.fb")] = f"{below} -> l0.fb"
        wires.append(f"{below} -> act")
    elif kind == "tiny":
        # 1-state layers and layers with no inputs (a constant and an oscillator)
        layer("const0", 1, {})
        layer("osc", 2, {})
        layer("one", 1, {"x": ("s0", 1)})
        layer("echo", 1, {"y": ("osc", msg)}, valid="always")
        node("n1", "suppress", 1, "const0", "osc")
        node("n2", "inhibit", 0, "n1", "one")
        node("n3", "suppress", 2, "n2", "echo")
        wires.append("n3 -> act")
    else:
        raise ValueError(f"unknown stress stack {kind!r} (one of {', '.join(STRESS)})")
    return {
        "stack": f"stress-{kind}",
        "sensors": sensors,
        "actuators": actuators,
        "layers": layers,
        "nodes": nodes,
        "wires": wires,
    }


def stress_stack(kind: str, seed: int = 0) -> Stack:
    """One of :data:`STRESS`: ``loop`` (layers reading each other, an inhibitor whose ``by``
    is a node, a node on a layer input), ``chain`` (six layers, suppressors and inhibitors,
    the chain's output read back by the lowest layer), ``deep16`` (the same with sixteen
    layers) and ``tiny`` (1-state and 0-input layers). Random tables from ``seed``."""
    doc = _stress_doc(kind, np.random.default_rng(seed))
    return build_stack(doc, file=f"<stress-{kind}>")
