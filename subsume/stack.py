"""Behaviour stacks: sensors, table layers, suppress/inhibit nodes and actuators as one graph.

A stack file names its parts and lists its wires as ``"SOURCE -> SINK"`` strings.
Sources are sensors, layer outputs (``avoid`` or ``avoid.out``) and node outputs;
sinks are layer inputs (``avoid.LS``), node inputs (``s1.in``, ``s1.by``) and
actuators. The graph is kept in networkx so validation, ordering and drawing
all read the same structure.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import networkx as nx

from subsume.layer import (
    MOTOR_FIELDS,
    Field,
    TableLayer,
    fields_width,
    parse_fields,
    parse_layer,
    parse_ports,
)
from subsume.yamlio import (
    SpecError,
    SpecErrors,
    Where,
    YList,
    YMap,
    load_file,
    load_text,
)

NODE_KINDS = ("suppress", "inhibit")
STACK_KEYS = {"stack", "notes", "robot", "sensors", "actuators", "layers", "nodes", "wires"}
LAYER_ENTRY_KEYS = {"file", "frozen"}
NODE_KEYS = {"type", "hold"}
WIRE_RE = re.compile(r"^\s*([A-Za-z_]\w*(?:\.[A-Za-z_]\w*)?)\s*->\s*([A-Za-z_]\w*(?:\.[A-Za-z_]\w*)?)\s*$")


@dataclass(frozen=True)
class Node:
    """A suppressor or inhibitor sitting on a wire, with its hold time in ticks."""

    name: str
    kind: str
    hold: int


@dataclass(frozen=True)
class Wire:
    source: str          # a part name: sensor, layer or node
    sink: str            # a part name: layer, node or actuator
    port: str            # the sink's port: a layer input, 'in', 'by', or '' for an actuator
    where: Where | None = None

    def __str__(self) -> str:
        return f"{self.source} -> {self.sink}{'.' + self.port if self.port else ''}"


@dataclass
class Stack:
    """A validated behaviour stack. Build it with :func:`load_stack` or :func:`parse_stack`."""

    name: str
    sensors: dict[str, int]
    actuators: dict[str, tuple[Field, ...]]
    layers: dict[str, TableLayer]
    nodes: dict[str, Node]
    wires: list[Wire]
    frozen: dict[str, bool] = field(default_factory=dict)
    layer_files: dict[str, str | None] = field(default_factory=dict)
    robot: str | None = None
    notes: str = ""
    source: str | None = None
    warnings: list[SpecError] = field(default_factory=list)
    graph: nx.DiGraph = field(default=None, repr=False)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        if self.graph is None:
            self.graph = build_graph(self)

    # wiring queries -----------------------------------------------------------------
    def driver(self, sink: str, port: str = "") -> str:
        """The part that drives ``sink.port``."""
        return self._drivers[(sink, port)]

    @property
    def _drivers(self) -> dict[tuple[str, str], str]:
        return {(w.sink, w.port): w.source for w in self.wires}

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

    def with_layer(self, name: str, layer: TableLayer) -> "Stack":
        """The same stack with one layer's table replaced (same geometry)."""
        old = self.layers[name]
        if (old.n_states, old.inputs, old.fields, old.valid) != (layer.n_states, layer.inputs, layer.fields,
                                                                  layer.valid):
            raise ValueError(f"layer {name}: replacement has a different geometry")
        layers = dict(self.layers)
        layers[name] = replace(layer, name=old.name)
        return replace(self, layers=layers, graph=None)

    def describe(self) -> str:
        lines = [f"stack {self.name}" + (f"  ({self.source})" if self.source else "")]
        lines.append("sensors:   " + ", ".join(f"{n}[{w}]" for n, w in self.sensors.items()))
        lines.append("actuators: " + ", ".join(
            f"{n}(" + " ".join(f"{f.name}[{f.width}]" for f in fs) + ")" for n, fs in self.actuators.items()))
        lines.append("layers:")
        total = 0
        for name, layer in self.layers.items():
            lines.append(f"  {layer.describe().replace(layer.name + ':', name + ':', 1)}"
                         + ("" if self.frozen.get(name, True) else "  [evolvable]"))
            total += layer.memory_bits
        lines.append(f"  total table memory: {total} bits")
        if self.nodes:
            lines.append("nodes:")
            for name in self.node_order():
                n = self.nodes[name]
                lines.append(f"  {name}: {n.kind} hold {n.hold}: {self.driver(name, 'by')} "
                             f"{'over' if n.kind == 'suppress' else 'inhibits'} {self.driver(name, 'in')}")
        lines.append("wires:")
        for w in self.wires:
            lines.append(f"  {w.source} -> {w.sink}{'.' + w.port if w.port else ''}  [{self.width(w.source)} bits]")
        return "\n".join(lines)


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
    for n, w in stack.sensors.items():
        g.add_node(n, kind="sensor", width=w)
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


# -------------------------------------------------------------------------------------
# parsing and validation


def parse_stack(doc: Any, file: str | None = None) -> Stack:
    """Validate a parsed stack document; raises SpecErrors listing every problem found."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("a stack file must be a mapping with keys: " + ", ".join(sorted(STACK_KEYS)))])
    if not set(doc) & {"sensors", "actuators", "layers", "wires"}:
        # a whole file of unknown keys is usually the wrong kind of file: say which
        kinds = ((("table", "states"), "a layer file"), (("evolve", "ga", "curriculum"), "an evolve config"),
                 (("arena", "world", "obstacles"), "a world file"), (("laser", "diameter"), "a robot file"))
        kind = next((k for keys, k in kinds if set(keys) & set(doc)), None)
        if kind:
            raise SpecErrors([top.error(f"this is {kind}, not a stack file (a stack has sensors, layers, wires)")])
    errors: list[SpecError] = []
    for key in doc:
        if key not in STACK_KEYS:
            errors.append(doc.key_at(key).error(f"unknown key (expected one of {', '.join(sorted(STACK_KEYS))})",
                                                str(key)))
    base = Path(file).parent if file else Path.cwd()
    name = doc.get("stack", Path(file).stem if file else "stack")
    sensors = dict(parse_ports(doc.get("sensors"), doc.at("sensors"), errors, "sensors"))
    if "sensors" not in doc:
        errors.append(top.error("missing key", "sensors"))
    actuators = _parse_actuators(doc.get("actuators"), doc.at("actuators"), errors)
    layers, frozen, layer_files = _parse_layers(doc.get("layers"), doc.at("layers"), base, errors)
    nodes = _parse_nodes(doc.get("nodes"), doc.at("nodes"), errors)

    # names are one namespace, since wires refer to parts by name alone
    seen: dict[str, str] = {}
    for kind, names in (("sensor", sensors), ("actuator", actuators), ("layer", layers), ("node", nodes)):
        for n in names:
            if n in seen:
                errors.append(doc.where.error(f"name used for both a {seen[n]} and a {kind}", n))
            seen[n] = kind

    wires = _parse_wires(doc.get("wires"), doc.at("wires"), sensors, actuators, layers, nodes, errors)
    robot = doc.get("robot")
    if robot is not None and not isinstance(robot, str):
        errors.append(doc.at("robot").error("robot must be a path to a robot file", "robot"))
        robot = None
    # a bare name (``robot: paper``) names a robot preset; anything else is a path from this file
    robot_path = (robot if robot.isidentifier() else str((base / robot).resolve())) if robot else None
    if errors:
        raise SpecErrors(errors)

    stack = Stack(str(name), sensors, actuators, layers, nodes, wires, frozen, layer_files, robot_path,
                  str(doc.get("notes", "") or ""), file)
    _check_graph(stack, doc, errors)
    if errors:
        raise SpecErrors(errors)
    for lname in layers:
        if not any(w.source == lname for w in wires):
            stack.warnings.append(doc.at("layers").error("layer drives nothing", lname))
    return stack


def _parse_actuators(spec: Any, where: Where, errors: list[SpecError]) -> dict[str, tuple[Field, ...]]:
    if spec is None:
        errors.append(where.error("missing key: a stack needs at least one actuator", "actuators"))
        return {}
    if not isinstance(spec, YMap):
        errors.append(where.error("actuators must map a name to 'motor' or to its fields", "actuators"))
        return {}
    out = {}
    for name, fields in spec.items():
        if not isinstance(name, str) or not name.isidentifier():
            errors.append(spec.key_at(name).error("actuator name must be an identifier", str(name)))
            continue
        out[name] = MOTOR_FIELDS if fields in (None, "motor") else parse_fields(fields, spec.at(name), errors)
    return out


def _parse_layers(spec: Any, where: Where, base: Path, errors: list[SpecError]
                  ) -> tuple[dict[str, TableLayer], dict[str, bool], dict[str, str | None]]:
    layers: dict[str, TableLayer] = {}
    frozen: dict[str, bool] = {}
    files: dict[str, str | None] = {}
    if not isinstance(spec, YMap) or not spec:
        errors.append(where.error("layers must map each layer name to {file: PATH} or an inline layer", "layers"))
        return layers, frozen, files
    for name, entry in spec.items():
        at = spec.at(name)
        if not isinstance(name, str) or not name.isidentifier():
            errors.append(spec.key_at(name).error("layer name must be an identifier", str(name)))
            continue
        if isinstance(entry, str):
            entry_file, inline = entry, None
        elif isinstance(entry, YMap) and "file" in entry:
            for k in entry:
                if k not in LAYER_ENTRY_KEYS:
                    errors.append(entry.key_at(k).error("unknown key (expected file, frozen)", str(k)))
            entry_file, inline = entry["file"], None
        elif isinstance(entry, YMap):
            entry_file, inline = None, entry
        else:
            errors.append(at.error("a layer is a path, {file: PATH, frozen: BOOL} or an inline layer", name))
            continue
        is_frozen = entry.get("frozen", True) if isinstance(entry, YMap) else True
        if not isinstance(is_frozen, bool):
            errors.append(entry.at("frozen").error("frozen must be true or false", "frozen"))
        try:
            if inline is not None:
                inline = _strip(inline, {"frozen"})
                layer = parse_layer(inline, at.file, name)
                files[name] = None
            else:
                path = (base / str(entry_file)).resolve()
                layer = parse_layer(load_file(path), str(path), name)
                files[name] = str(path)
        except SpecErrors as exc:
            errors.extend(exc.errors)
            continue
        except SpecError as exc:
            if exc.message == "file not found":
                exc = at.error(f"layer file not found: {entry_file}", name)
            errors.append(exc)
            continue
        layers[name] = replace(layer, name=name)
        frozen[name] = bool(is_frozen)
    return layers, frozen, files


def _strip(doc: YMap, keys: set) -> YMap:
    out = YMap({k: v for k, v in doc.items() if k not in keys})
    out.where, out.key_where, out.value_where = doc.where, doc.key_where, doc.value_where
    return out


def _parse_nodes(spec: Any, where: Where, errors: list[SpecError]) -> dict[str, Node]:
    if spec is None:
        return {}
    if not isinstance(spec, YMap):
        errors.append(where.error("nodes must map a node name to {type: suppress|inhibit, hold: T}", "nodes"))
        return {}
    nodes = {}
    for name, entry in spec.items():
        at = spec.at(name)
        if not isinstance(name, str) or not name.isidentifier():
            errors.append(spec.key_at(name).error("node name must be an identifier", str(name)))
            continue
        if not isinstance(entry, YMap):
            errors.append(at.error("a node is {type: suppress|inhibit, hold: T}", name))
            continue
        for k in entry:
            if k not in NODE_KEYS:
                errors.append(entry.key_at(k).error("unknown key (expected type, hold)", str(k)))
        kind = entry.get("type")
        if kind not in NODE_KINDS:
            errors.append(entry.at("type").error("type must be suppress or inhibit", "type"))
            continue
        hold = entry.get("hold", 0)
        if isinstance(hold, bool) or not isinstance(hold, int) or not 0 <= hold <= 65535:
            errors.append(entry.at("hold").error("hold must be an integer number of ticks, 0 to 65535", "hold"))
            continue
        nodes[name] = Node(name, kind, hold)
    return nodes


def _parse_wires(spec: Any, where: Where, sensors: dict, actuators: dict, layers: dict, nodes: dict,
                 errors: list[SpecError]) -> list[Wire]:
    if not isinstance(spec, YList):
        errors.append(where.error("wires must be a list of 'SOURCE -> SINK' strings", "wires"))
        return []
    wires: list[Wire] = []
    driven: dict[tuple[str, str], Where] = {}
    for i, text in enumerate(spec):
        at = spec.at(i)
        m = WIRE_RE.match(text) if isinstance(text, str) else None
        if not m:
            errors.append(at.error(f"a wire is 'SOURCE -> SINK', got {text!r}", "wires"))
            continue
        src, dst = m.group(1), m.group(2)
        source = _resolve_source(src, sensors, layers, nodes, at, errors)
        sink = _resolve_sink(dst, actuators, layers, nodes, at, errors)
        if source is None or sink is None:
            continue
        if sink in driven:
            errors.append(at.error(f"input driven twice (also at line {driven[sink].line})", dst))
            continue
        driven[sink] = at
        wires.append(Wire(source, sink[0], sink[1], at))
    # every sink must be driven exactly once
    for lname, layer in layers.items():
        for port, _ in layer.inputs:
            if (lname, port) not in driven:
                errors.append(where.error("undriven input", f"{lname}.{port}"))
    for nname in nodes:
        for port in ("in", "by"):
            if (nname, port) not in driven:
                errors.append(where.error("undriven input", f"{nname}.{port}"))
    for aname in actuators:
        if (aname, "") not in driven:
            errors.append(where.error("undriven actuator", aname))
    return wires


def _resolve_source(text: str, sensors: dict, layers: dict, nodes: dict, at: Where,
                    errors: list[SpecError]) -> str | None:
    part, _, port = text.partition(".")
    if part in sensors and not port:
        return part
    if part in layers or part in nodes:
        if port in ("", "out"):
            return part
        errors.append(at.error(f"unknown port: {part} has one output, '{part}' or '{part}.out'", text))
        return None
    kinds = "sensor, layer or node"
    errors.append(at.error(f"unknown source: no {kinds} named {part!r}", text))
    return None


def _resolve_sink(text: str, actuators: dict, layers: dict, nodes: dict, at: Where,
                  errors: list[SpecError]) -> tuple[str, str] | None:
    part, _, port = text.partition(".")
    if part in actuators and not port:
        return part, ""
    if part in layers:
        names = [n for n, _ in layers[part].inputs]
        if port in names:
            return part, port
        errors.append(at.error(f"unknown port: layer {part} has inputs {', '.join(names) or '(none)'}", text))
        return None
    if part in nodes:
        if port in ("in", "by"):
            return part, port
        errors.append(at.error(f"unknown port: node {part} has inputs {part}.in and {part}.by", text))
        return None
    errors.append(at.error(f"unknown sink: no layer input, node input or actuator named {text!r}", text))
    return None


def _check_graph(stack: Stack, doc: YMap, errors: list[SpecError]) -> None:
    comb = stack.graph.subgraph(stack.nodes)
    try:
        cycle = nx.find_cycle(comb)
    except nx.NetworkXNoCycle:
        cycle = None
    if cycle:
        # report from the cycle's first wire in the file, so the message is stable
        edges = [e[:2] for e in cycle]
        first = next(w for w in stack.wires if (w.source, w.sink) in edges)
        k = edges.index((first.source, first.sink))
        edges = edges[k:] + edges[:k]
        loop = " -> ".join([u for u, _ in edges] + [edges[0][0]])
        errors.append((first.where or doc.where).error(
            f"combinational cycle through suppress/inhibit nodes only: {loop} (put a registered layer in the loop)",
            "wires"))
        return
    for w in stack.wires:
        if w.port == "by":
            continue  # a dominant or inhibiting wire is read for its valid bit, any width is fine
        have = stack.width(w.source)
        if w.sink in stack.layers:
            need = dict(stack.layers[w.sink].inputs)[w.port]
        elif w.sink in stack.actuators:
            need = fields_width(stack.actuators[w.sink])
        else:
            continue  # node 'in': the node takes its width from it
        if have != need:
            errors.append((w.where or doc.where).error(
                f"width mismatch: {w.source} is {have} bits, {w.sink}{'.' + w.port if w.port else ''} takes {need}",
                str(w)))
    # the subordinate and dominant wires of a suppressor must carry the same data
    for nname, node in stack.nodes.items():
        if node.kind == "suppress":
            a, b = stack.width(stack.driver(nname, "in")), stack.width(stack.driver(nname, "by"))
            if a != b:
                w = next(w for w in stack.wires if (w.sink, w.port) == (nname, "by"))
                errors.append((w.where or doc.where).error(
                    f"width mismatch: suppressor {nname} replaces {a}-bit messages with {b}-bit ones", str(w)))


def load_stack(path: str | os.PathLike) -> Stack:
    """Load and validate a stack file; layer files are resolved relative to it."""
    return parse_stack(load_file(path), str(path))


def loads_stack(text: str, file: str | None = None) -> Stack:
    return parse_stack(load_text(text, file), file)
