"""The parts of a stack file: actuators, layers, nodes and wires, each checked on its own.

:func:`subsume.stack_spec.parse_stack` calls these in turn and then checks the whole graph.
Each appends what is wrong to ``errors`` (with its file position) and returns what it could
parse, so one pass reports every problem in a file.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from subsume.layer import MOTOR_FIELDS, Field, TableLayer
from subsume.layer_spec import parse_fields, parse_layer
from subsume.spec import MAX_HOLD, WIRE_RE, is_name
from subsume.stack import NODE_KINDS, Node, Wire
from subsume.yamlio import SpecError, SpecErrors, Where, YList, YMap, load_file

__all__ = ["LAYER_ENTRY_KEYS", "NODE_KEYS", "parse_actuators", "parse_layers", "parse_nodes", "parse_wires"]

LAYER_ENTRY_KEYS = {"file", "frozen"}
NODE_KEYS = {"type", "hold"}


def parse_actuators(spec: Any, where: Where, errors: list[SpecError]) -> dict[str, tuple[Field, ...]]:
    """The ``actuators`` mapping: each name to ``motor`` (the motor fields) or its own fields."""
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


def parse_layers(
    spec: Any, where: Where, base: Path, errors: list[SpecError]
) -> tuple[dict[str, TableLayer], dict[str, bool], dict[str, str | None]]:
    """The ``layers`` mapping: each layer (from its file, inline, or a ready :class:`TableLayer`),
    whether it is frozen, and the file it came from (None: inline). Paths start from ``base``."""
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


def parse_nodes(spec: Any, where: Where, errors: list[SpecError]) -> dict[str, Node]:
    """The ``nodes`` mapping: each suppressor or inhibitor with its hold time."""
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


def parse_wires(
    spec: Any, where: Where, sensors: dict, actuators: dict, layers: dict, nodes: dict, errors: list[SpecError]
) -> list[Wire]:
    """The ``wires`` list, each resolved against the parts; also reports every input driven zero or two times."""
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
