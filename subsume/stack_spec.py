"""Stack files: a stack document (YAML or plain data) checked and turned into a :class:`Stack`.

:func:`build_stack` validates plain data shaped like a stack file; :func:`load_stack` is
YAML parsing (with positions) plus the same checks, so a stack built in Python and one
written by hand pass the same validation. :func:`dump_stack`/:func:`write_stack` are the
way back to a file.

Validation finds unknown keys and parts, unknown ports, width mismatches, undriven and
doubly driven inputs and combinational cycles, and reports each at its file position.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import networkx as nx
import yaml

from subsume.layer import MOTOR_FIELDS, Field, SpecDumper, TableLayer, fields_width
from subsume.layer_spec import parse_fields, parse_layer, parse_ports
from subsume.spec import MAX_HOLD, WIRE_RE, as_spec, check_keys, is_name
from subsume.stack import NODE_KINDS, Node, Stack, Wire
from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, atomic_write, load_file, load_text

__all__ = [
    "LAYER_ENTRY_KEYS",
    "NODE_KEYS",
    "STACK_KEYS",
    "build_stack",
    "dump_stack",
    "layer_refs_from",
    "load_stack",
    "loads_stack",
    "parse_stack",
    "robot_ref",
    "write_stack",
]

STACK_KEYS = {"stack", "notes", "robot", "sensors", "actuators", "layers", "nodes", "wires"}
LAYER_ENTRY_KEYS = {"file", "frozen"}
NODE_KEYS = {"type", "hold"}


def build_stack(data: Mapping[str, Any], *, file: str | None = None, base: str | os.PathLike | None = None) -> Stack:
    """A validated Stack from plain data shaped like a stack file.

    Parameters
    ----------
    data:
        ``{"stack": name, "sensors": {...}, "actuators": {...}, "layers": {...}, "nodes": {...},
        "wires": ["A -> B.p", ...]}``. A layer entry is a file path, ``{"file": PATH, "frozen": B}``,
        an inline layer mapping, a :class:`TableLayer`, or ``{"layer": TableLayer, "frozen": B,
        "file": PATH-or-None}`` (``file`` then only records where the table is stored).
    file:
        The file the data stands for, named in errors and used to resolve relative paths.
    base:
        The folder relative layer and robot paths start from (default: ``file``'s folder, or
        the working directory).

    Raises
    ------
    SpecErrors
        Every problem found, each with its position when the data came from YAML.
    """
    return parse_stack(as_spec(data, file), file, base)


def parse_stack(doc: Any, file: str | None = None, base: str | os.PathLike | None = None) -> Stack:
    """Validate a parsed stack document (YMap); raises SpecErrors listing every problem found."""
    top = Where(file, 1, 1)
    if not isinstance(doc, YMap):
        raise SpecErrors([top.error("a stack file must be a mapping with keys: " + ", ".join(sorted(STACK_KEYS)))])
    if not set(doc) & {"sensors", "actuators", "layers", "wires"}:
        # a whole file of unknown keys is usually the wrong kind of file: say which
        kinds = (
            (("table", "states"), "a layer file"),
            (("evolve", "ga", "curriculum"), "an evolve config"),
            (("arena", "world", "obstacles"), "a world file"),
            (("laser", "diameter"), "a robot file"),
        )
        kind = next((k for keys, k in kinds if set(keys) & set(doc)), None)
        if kind:
            raise SpecErrors([top.error(f"this is {kind}, not a stack file (a stack has sensors, layers, wires)")])
    errors: list[SpecError] = []
    check_keys(doc, STACK_KEYS, errors)
    base = Path(base) if base is not None else (Path(file).parent if file else Path.cwd())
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
    robot_path = (robot if is_name(robot) else str((base / robot).resolve())) if robot else None
    if not isinstance(name, str) or not name.strip():
        errors.append(doc.at("stack").error("the stack name must be a non-empty string", "stack"))
        name = "stack"
    if errors:
        raise SpecErrors(errors)

    stack = Stack(
        str(name),
        sensors,
        actuators,
        layers,
        nodes,
        wires,
        frozen,
        layer_files,
        robot_path,
        str(doc.get("notes", "") or ""),
        file,
    )
    _check_graph(stack, doc, errors)
    if errors:
        raise SpecErrors(errors)
    idle = [
        doc.at("layers").error("layer drives nothing", lname)
        for lname in layers
        if not any(w.source == lname for w in wires)
    ]
    return replace(stack, warnings=tuple(idle), graph=stack.graph) if idle else stack


def _parse_actuators(spec: Any, where: Where, errors: list[SpecError]) -> dict[str, tuple[Field, ...]]:
    if spec is None:
        errors.append(where.error("missing key: a stack needs at least one actuator", "actuators"))
        return {}
    if not isinstance(spec, YMap):
        errors.append(where.error("actuators must map a name to 'motor' or to its fields", "actuators"))
        return {}
    out = {}
    for name, fields in spec.items():
        if not is_name(name):
            errors.append(
                spec.key_at(name).error("actuator name must be an identifier (ASCII letters, digits, _)", str(name))
            )
            continue
        out[name] = MOTOR_FIELDS if fields in (None, "motor") else parse_fields(fields, spec.at(name), errors)
    return out


def _parse_layers(
    spec: Any, where: Where, base: Path, errors: list[SpecError]
) -> tuple[dict[str, TableLayer], dict[str, bool], dict[str, str | None]]:
    layers: dict[str, TableLayer] = {}
    frozen: dict[str, bool] = {}
    files: dict[str, str | None] = {}
    if not isinstance(spec, YMap) or not spec:
        errors.append(where.error("layers must map each layer name to {file: PATH} or an inline layer", "layers"))
        return layers, frozen, files
    for name, entry in spec.items():
        at = spec.at(name)
        if not is_name(name):
            errors.append(
                spec.key_at(name).error("layer name must be an identifier (ASCII letters, digits, _)", str(name))
            )
            continue
        if isinstance(entry, TableLayer) or (isinstance(entry, YMap) and isinstance(entry.get("layer"), TableLayer)):
            # built in Python: already a validated value
            given = entry if isinstance(entry, TableLayer) else entry["layer"]
            is_frozen = entry.get("frozen", True) if isinstance(entry, YMap) else True
            if not isinstance(is_frozen, bool):
                errors.append(at.error("frozen must be true or false", "frozen"))
                continue
            layers[name] = replace(given, name=name)
            frozen[name] = is_frozen
            files[name] = entry.get("file") if isinstance(entry, YMap) else None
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
        if not is_name(name):
            errors.append(
                spec.key_at(name).error("node name must be an identifier (ASCII letters, digits, _)", str(name))
            )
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
        if isinstance(hold, bool) or not isinstance(hold, int) or not 0 <= hold <= MAX_HOLD:
            errors.append(entry.at("hold").error(f"hold must be an integer number of ticks, 0 to {MAX_HOLD}", "hold"))
            continue
        nodes[name] = Node(name, kind, hold)
    return nodes


def _parse_wires(
    spec: Any, where: Where, sensors: dict, actuators: dict, layers: dict, nodes: dict, errors: list[SpecError]
) -> list[Wire]:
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


def _resolve_source(
    text: str, sensors: dict, layers: dict, nodes: dict, at: Where, errors: list[SpecError]
) -> str | None:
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


def _resolve_sink(
    text: str, actuators: dict, layers: dict, nodes: dict, at: Where, errors: list[SpecError]
) -> tuple[str, str] | None:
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
        errors.append(
            (first.where or doc.where).error(
                f"combinational cycle through suppress/inhibit nodes only: {loop} (put a registered layer in the loop)",
                "wires",
            )
        )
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
            errors.append(
                (w.where or doc.where).error(
                    f"width mismatch: {w.source} is {have} bits, {w.sink}{'.' + w.port if w.port else ''} takes {need}",
                    str(w),
                )
            )
    # the subordinate and dominant wires of a suppressor must carry the same data
    for nname, node in stack.nodes.items():
        if node.kind == "suppress":
            a, b = stack.width(stack.driver(nname, "in")), stack.width(stack.driver(nname, "by"))
            if a != b:
                w = next(w for w in stack.wires if (w.sink, w.port) == (nname, "by"))
                errors.append(
                    (w.where or doc.where).error(
                        f"width mismatch: suppressor {nname} replaces {a}-bit messages with {b}-bit ones", str(w)
                    )
                )


def load_stack(path: str | os.PathLike) -> Stack:
    """Load and validate a stack file; layer files are resolved relative to it."""
    return parse_stack(load_file(path), str(path))


def loads_stack(text: str, file: str | None = None) -> Stack:
    """Parse and validate stack YAML text (``file`` names it in errors and anchors relative paths)."""
    return parse_stack(load_text(text, file), file)


# -------------------------------------------------------------------------------------
# writing


def dump_stack(
    stack: Stack, layer_refs: Mapping[str, str | None] | None = None, robot: str | None = None, header: str = ""
) -> str:
    """The stack as YAML text in the house style; ``header`` lines become comments on top."""
    text = yaml.dump(stack.to_dict(layer_refs, robot), Dumper=SpecDumper, sort_keys=False, width=100)
    if header:
        text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
    return text


def robot_ref(stack: Stack, out_dir: str | os.PathLike) -> str | None:
    """How a stack written in ``out_dir`` names the stack's robot (a relative path, or a preset name)."""
    if not stack.robot:
        return None
    if is_name(stack.robot):
        return stack.robot
    return os.path.relpath(stack.robot, out_dir)


def layer_refs_from(
    stack: Stack, out_dir: str | os.PathLike, overrides: Mapping[str, str] | None = None
) -> dict[str, str | None]:
    """File references for a stack written into ``out_dir``: each layer's file, relative (None: inline)."""
    refs: dict[str, str | None] = {}
    for n in stack.layers:
        f = stack.layer_files.get(n)
        refs[n] = os.path.relpath(f, out_dir) if f else None
    refs.update(overrides or {})
    return refs


def write_stack(
    path: str | os.PathLike, stack: Stack, layer_refs: Mapping[str, str | None] | None = None, header: str = ""
) -> Path:
    """Write the stack as a YAML file (atomically); layer and robot paths are made relative to it."""
    path = Path(path)
    return atomic_write(path, dump_stack(stack, layer_refs, robot_ref(stack, path.parent), header))
