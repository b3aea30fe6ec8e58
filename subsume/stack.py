"""Behaviour stacks: sensors, table layers, suppress/inhibit nodes and actuators as one graph.

A stack names its parts and lists its wires as ``"SOURCE -> SINK"``. Sources are
sensors, layer outputs (``avoid`` or ``avoid.out``) and node outputs; sinks are layer
inputs (``avoid.LS``), node inputs (``s1.in``, ``s1.by``) and actuators. The graph is
kept in networkx so validation, ordering and drawing all read the same structure.

A :class:`Stack` is a value: frozen, with read-only mappings. It is built from plain data
by :func:`subsume.stack_spec.build_stack` (YAML loading is parsing plus ``build_stack``),
turned back into plain data by :meth:`Stack.to_dict`, and changed only by making a new
one (:meth:`Stack.with_layer`, or :func:`subsume.stack_spec.replace_layer` when the new
stack must be validated anew). This module knows nothing of parsing.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import networkx as nx

from subsume.layer import MOTOR_FIELDS, Field, TableLayer, fields_width
from subsume.yamlio import SpecError, Where

__all__ = ["FrozenMap", "NODE_KINDS", "Node", "Stack", "Wire", "build_graph", "fields_doc", "motor_actuator"]

NODE_KINDS = ("suppress", "inhibit")


class FrozenMap(dict):
    """A dict that refuses changes, so a frozen model cannot be edited through its mappings.

    A plain ``dict`` subclass (not ``MappingProxyType``) so models stay picklable for
    worker processes and Dask.
    """

    def _refuse(self, *args: Any, **kwargs: Any) -> None:
        raise TypeError("this mapping is part of a frozen model: build a new one instead")

    __setitem__ = __delitem__ = clear = pop = popitem = setdefault = update = _refuse  # type: ignore[assignment]  # frozen: mutators raise
    __ior__ = _refuse  # type: ignore[assignment]  # frozen: mutators raise

    def __reduce__(self) -> tuple:
        return FrozenMap, (dict(self),)

    def __copy__(self) -> FrozenMap:
        return self

    def __deepcopy__(self, memo: dict) -> FrozenMap:
        return self


@dataclass(frozen=True)
class Node:
    """A suppressor or inhibitor sitting on a wire, with its hold time in ticks."""

    name: str
    kind: str
    hold: int


@dataclass(frozen=True)
class Wire:
    source: str  # a part name: sensor, layer or node
    sink: str  # a part name: layer, node or actuator
    port: str  # the sink's port: a layer input, 'in', 'by', or '' for an actuator
    where: Where | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return f"{self.source} -> {self.sink}{'.' + self.port if self.port else ''}"


@dataclass(frozen=True)
class Stack:
    """A validated behaviour stack. Build it with :func:`subsume.stack_spec.build_stack` or a loader."""

    name: str
    sensors: Mapping[str, int]
    actuators: Mapping[str, tuple[Field, ...]]
    layers: Mapping[str, TableLayer]
    nodes: Mapping[str, Node]
    wires: tuple[Wire, ...]
    frozen: Mapping[str, bool] = field(default_factory=dict)
    # where things came from: not part of what a stack is, so two equal stacks may differ here
    layer_files: Mapping[str, str | None] = field(default_factory=dict, compare=False)
    robot: str | None = None
    notes: str = ""
    source: str | None = field(default=None, compare=False)
    warnings: tuple[SpecError, ...] = field(default=(), compare=False)
    graph: nx.DiGraph = field(default=None, repr=False, compare=False)  # None: built in __post_init__

    def __post_init__(self) -> None:
        for name in ("sensors", "actuators", "layers", "nodes", "frozen", "layer_files"):
            object.__setattr__(self, name, FrozenMap(getattr(self, name)))
        object.__setattr__(self, "wires", tuple(self.wires))
        object.__setattr__(self, "warnings", tuple(self.warnings))
        object.__setattr__(self, "_drivers", {(w.sink, w.port): w.source for w in self.wires})
        if self.graph is None:
            object.__setattr__(self, "graph", build_graph(self))

    # wiring queries -----------------------------------------------------------------
    def driver(self, sink: str, port: str = "") -> str:
        """The part that drives ``sink.port``."""
        return self._drivers[(sink, port)]  # type: ignore[attr-defined]  # set in __post_init__

    def node_order(self) -> list[str]:
        """S/I nodes in an order where every node comes after the nodes feeding it."""
        sub = self.graph.subgraph(self.nodes)
        index = {n: i for i, n in enumerate(self.nodes)}
        return list(nx.lexicographical_topological_sort(sub, key=index.__getitem__))

    def width(self, part: str) -> int:
        """The data width of a source part's output message."""
        if part in self.sensors:
            return self.sensors[part]
        if part in self.layers:
            return self.layers[part].data_bits
        if part in self.nodes:
            return self.width(self.driver(part, "in"))
        raise KeyError(part)

    def kind(self, part: str) -> str:
        return self.graph.nodes[part]["kind"]

    # new stacks from this one -------------------------------------------------------
    def with_layer(self, name: str, layer: TableLayer) -> Stack:
        """The same stack with one layer's table replaced (same geometry); no file behind it any more."""
        old = self.layers[name]
        if not old.same_geometry(layer):
            raise ValueError(f"layer {name}: replacement has a different geometry")
        layers = dict(self.layers)
        layers[name] = replace(layer, name=old.name)
        files = dict(self.layer_files)
        files[name] = None
        return replace(self, layers=layers, layer_files=files, graph=None)

    # plain data ---------------------------------------------------------------------
    def to_dict(self, layer_refs: Mapping[str, str | None] | None = None, robot: str | None = None) -> dict:
        """The stack as plain data in the stack-file shape (what :func:`build_stack` reads).

        ``layer_refs[name]`` is a file path to reference instead of the inline table;
        ``robot`` overrides how the robot is named (default: as the stack has it).
        """
        refs = layer_refs or {}
        doc: dict[str, Any] = {"stack": self.name}
        if self.notes:
            doc["notes"] = self.notes
        if robot or self.robot:
            doc["robot"] = robot or self.robot
        doc["sensors"] = dict(self.sensors)
        doc["actuators"] = {n: fields_doc(fs) for n, fs in self.actuators.items()}
        layers: dict[str, Any] = {}
        for name, layer in self.layers.items():
            ref = refs.get(name)
            frozen = self.frozen.get(name, True)
            if ref:
                layers[name] = {"file": ref} if frozen else {"file": ref, "frozen": False}
            else:
                d = layer.to_dict()
                d.pop("layer", None)
                if not frozen:
                    d["frozen"] = False
                layers[name] = d
        doc["layers"] = layers
        if self.nodes:
            doc["nodes"] = {n: {"type": node.kind, "hold": node.hold} for n, node in self.nodes.items()}
        doc["wires"] = [str(w) for w in self.wires]
        return doc

    def describe(self) -> str:
        lines = [f"stack {self.name}" + (f"  ({self.source})" if self.source else "")]
        lines.append("sensors:   " + ", ".join(f"{n}[{w}]" for n, w in self.sensors.items()))
        lines.append(
            "actuators: "
            + ", ".join(
                f"{n}(" + " ".join(f"{f.name}[{f.width}]" for f in fs) + ")" for n, fs in self.actuators.items()
            )
        )
        lines.append("layers:")
        total = 0
        for name, layer in self.layers.items():
            lines.append(
                f"  {layer.describe().replace(layer.name + ':', name + ':', 1)}"
                + ("" if self.frozen.get(name, True) else "  [evolvable]")
            )
            total += layer.memory_bits
        lines.append(f"  total table memory: {total} bits")
        if self.nodes:
            lines.append("nodes:")
            for name in self.node_order():
                n = self.nodes[name]
                lines.append(
                    f"  {name}: {n.kind} hold {n.hold}: {self.driver(name, 'by')} "
                    f"{'over' if n.kind == 'suppress' else 'inhibits'} {self.driver(name, 'in')}"
                )
        lines.append("wires:")
        for w in self.wires:
            lines.append(f"  {w.source} -> {w.sink}{'.' + w.port if w.port else ''}  [{self.width(w.source)} bits]")
        return "\n".join(lines)


def fields_doc(fields: tuple[Field, ...]) -> object:
    """Output fields as the stack/layer files write them: ``motor`` or name -> width | {width, values}."""
    if fields == MOTOR_FIELDS:
        return "motor"
    return {f.name: ({"width": f.width, "values": dict(f.values)} if f.values else f.width) for f in fields}


def motor_actuator(stack: Stack) -> str | None:
    """The actuator that drives the motors, or None: the one rule for the simulator and the board.

    A motor actuator has exactly the motor fields (``dir[2]`` + ``mag[4]``, type ``motor``).
    With several, the one named ``motors`` wins, else the first declared.
    """
    cands = [a for a, fs in stack.actuators.items() if fs == MOTOR_FIELDS]
    if not cands:
        return None
    return "motors" if "motors" in cands else cands[0]


def build_graph(stack: Stack) -> nx.DiGraph:
    g = nx.DiGraph(name=stack.name)
    for n, width in stack.sensors.items():
        g.add_node(n, kind="sensor", width=width)
    for n, layer in stack.layers.items():
        g.add_node(n, kind="layer", width=layer.data_bits, registered=True)
    for n, node in stack.nodes.items():
        g.add_node(n, kind=node.kind, hold=node.hold)
    for n, fs in stack.actuators.items():
        g.add_node(n, kind="actuator", width=fields_width(fs))
    for w in stack.wires:
        if g.has_edge(w.source, w.sink):
            g.edges[w.source, w.sink]["ports"].append(w.port)
        else:
            g.add_edge(w.source, w.sink, ports=[w.port])
    return g
