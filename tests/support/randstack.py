"""Random valid stacks, for property tests, hardware equivalence checks and benchmarks.

Stacks are produced as plain data and built by :func:`subsume.stack_spec.build_stack`,
the same validation a stack file goes through.
"""

from __future__ import annotations

import numpy as np

from subsume.stack import Stack
from subsume.stack_spec import build_stack

FIELDS = {"a": 2, "b": 1}  # every random layer speaks the same 3-bit message so wires can connect freely
MSG_WIDTH = 3


def random_layer_doc(rng: np.random.Generator, n_states: int, inputs: list[tuple[str, int]], stored: bool) -> dict:
    ni = sum(w for _, w in inputs)
    table = {}
    for s in range(n_states):
        rows = {}
        for i in range(1 << ni):
            entry = {"next": int(rng.integers(n_states)), "a": int(rng.integers(4)), "b": int(rng.integers(2))}
            if stored:
                entry["valid"] = bool(rng.random() < 0.6)
            rows[format(i, f"0{ni}b") if ni else "any"] = entry
        table[s] = rows
    doc = {"states": n_states, "inputs": [{n: w} for n, w in inputs], "outputs": dict(FIELDS), "table": table}
    if stored:
        doc["valid"] = "stored"
    return doc


def random_stack_doc(
    rng: np.random.Generator,
    n_layers: int = 3,
    n_sensors: int = 3,
    n_nodes: int | None = None,
    max_hold: int = 3,
    max_states: int = 6,
) -> dict:
    sensors = {f"s{i}": int(rng.integers(1, 3)) for i in range(n_sensors)}
    layer_names = [f"L{i}" for i in range(n_layers)]
    layer_inputs = {
        n: [(f"i{j}", int(rng.choice([1, 2, MSG_WIDTH]))) for j in range(int(rng.integers(0, 3)))] for n in layer_names
    }
    widths: dict[str, int] = dict(sensors)
    widths.update({n: MSG_WIDTH for n in layer_names})
    nodes: dict[str, dict] = {}
    wires: list[str] = []
    n_nodes = n_layers - 1 + int(rng.integers(0, 2)) if n_nodes is None else n_nodes
    pool = list(layer_names)  # message sources a node may combine
    for k in range(n_nodes):
        name = f"n{k}"
        kind = "suppress" if rng.random() < 0.65 else "inhibit"
        candidates = [p for p in pool if widths[p] == MSG_WIDTH]
        src_in = (
            str(rng.choice(candidates)) if kind == "suppress" or rng.random() < 0.7 else str(rng.choice(list(sensors)))
        )
        others = [p for p in candidates if p != src_in] or candidates
        src_by = str(rng.choice(others)) if kind == "suppress" else str(rng.choice(list(widths)))
        nodes[name] = {"type": kind, "hold": int(rng.integers(0, max_hold + 1))}
        wires += [f"{src_in} -> {name}.in", f"{src_by} -> {name}.by"]
        widths[name] = widths[src_in]
        pool.append(name)
    for n in layer_names:
        for port, w in layer_inputs[n]:
            choices = [p for p, pw in widths.items() if pw == w] or list(sensors)
            if not any(widths[c] == w for c in choices):
                layer_inputs[n] = [(pp, widths[choices[0]] if pp == port else ww) for pp, ww in layer_inputs[n]]
            wires.append(
                f"{rng.choice([c for c in choices if widths[c] == dict(layer_inputs[n])[port]])} -> {n}.{port}"
            )
    msg_sources = [p for p in pool if widths[p] == MSG_WIDTH]
    driver = msg_sources[-1]
    wires.append(f"{driver} -> out")
    layers = {
        n: random_layer_doc(rng, int(rng.integers(1, max_states + 1)), layer_inputs[n], bool(rng.random() < 0.5))
        for n in layer_names
    }
    doc = {
        "stack": "random",
        "sensors": sensors,
        "actuators": {"out": dict(FIELDS)},
        "layers": layers,
        "nodes": nodes,
        "wires": wires,
    }
    return doc


def random_stack(rng: np.random.Generator, **kwargs) -> Stack:
    return build_stack(random_stack_doc(rng, **kwargs), file="<random>")


def random_sensor_stream(
    rng: np.random.Generator, stack: Stack, ticks: int, batch: int | None = None
) -> list[dict[str, np.ndarray]]:
    shape = () if batch is None else (batch,)
    return [{n: rng.integers(0, 1 << w, size=shape) for n, w in stack.sensors.items()} for _ in range(ticks)]
