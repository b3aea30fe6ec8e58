"""Stack files: a stack document (YAML or plain data) checked and turned into a :class:`Stack`.

:func:`build_stack` validates plain data shaped like a stack file; :func:`load_stack` is
YAML parsing (with positions) plus the same checks, so a stack built in Python and one
written by hand pass the same validation. :func:`replace_layer` is a changed stack checked
the same way. :func:`dump_stack`/:func:`write_stack` are the way back to a file. The parts
(actuators, layers, nodes, wires) are parsed by :mod:`subsume.stack_parts`.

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

from subsume.atomic import atomic_write
from subsume.layer import SpecDumper, TableLayer, fields_width
from subsume.layer_spec import parse_ports
from subsume.spec import as_spec, check_keys, is_name, name_problem
from subsume.stack import Stack
from subsume.stack_parts import parse_actuators, parse_layers, parse_nodes, parse_wires
from subsume.yamlio import SpecError, SpecErrors, Where, YMap, load_file, load_text

__all__ = [
    "STACK_KEYS",
    "build_stack",
    "dump_stack",
    "layer_refs_from",
    "load_stack",
    "loads_stack",
    "parse_stack",
    "replace_layer",
    "robot_ref",
    "write_stack",
]

STACK_KEYS = {"stack", "notes", "robot", "sensors", "actuators", "layers", "nodes", "wires"}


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
    actuators = parse_actuators(doc.get("actuators"), doc.at("actuators"), errors)
    layers, frozen, layer_files = parse_layers(doc.get("layers"), doc.at("layers"), base, errors)
    nodes = parse_nodes(doc.get("nodes"), doc.at("nodes"), errors)

    # names are one namespace, since wires refer to parts by name alone
    seen: dict[str, str] = {}
    for kind, names in (("sensor", sensors), ("actuator", actuators), ("layer", layers), ("node", nodes)):
        for n in names:
            if n in seen:
                errors.append(doc.where.error(f"name used for both a {seen[n]} and a {kind}", n))
            seen[n] = kind

    wires = parse_wires(doc.get("wires"), doc.at("wires"), sensors, actuators, layers, nodes, errors)
    robot = doc.get("robot")
    if robot is not None and not isinstance(robot, str):
        errors.append(doc.at("robot").error("robot must be a path to a robot file", "robot"))
        robot = None
    # a bare name (``robot: paper``) names a robot preset; anything else is a path from this file
    robot_path = (robot if is_name(robot) else str((base / robot).resolve())) if robot else None
    problem = name_problem(name, "stack name")
    if problem:
        errors.append(doc.at("stack").error(problem, "stack"))
        name = "stack"
    if errors:
        raise SpecErrors(errors)

    stack = Stack(
        name=str(name),
        sensors=sensors,
        actuators=actuators,
        layers=layers,
        nodes=nodes,
        wires=tuple(wires),
        frozen=frozen,
        layer_files=layer_files,
        robot=robot_path,
        notes=str(doc.get("notes", "") or ""),
        source=file,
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


def replace_layer(
    stack: Stack,
    name: str,
    layer: TableLayer,
    *,
    frozen: bool | None = None,
    file: str | None = None,
    sensor_widths: Mapping[str, int] | None = None,
) -> Stack:
    """``stack`` with layer ``name`` replaced by ``layer`` of any geometry, validated anew.

    Inputs the new layer declares are wired from the robot sensor of the same name (the
    sensor is declared, with ``sensor_widths`` or the input's width, if the stack lacks
    it); sensors nothing reads any more are dropped. ``file`` records where the new
    table is stored (None: inline). Raises :class:`~subsume.yamlio.SpecErrors` if the
    result is not a valid stack (e.g. its output width no longer fits the wires).
    """
    if name not in stack.layers:
        raise SpecError(f"the stack has no layer {name!r} (it has {', '.join(stack.layers)})", stack.source)
    old = stack.layers[name]
    layer = replace(layer, name=name)
    doc = stack.to_dict()
    entry: dict[str, Any] = {
        "layer": layer,
        "frozen": stack.frozen.get(name, True) if frozen is None else frozen,
        "file": file,
    }
    doc["layers"] = {
        n: (
            entry
            if n == name
            else {"layer": stack.layers[n], "frozen": stack.frozen.get(n, True), "file": stack.layer_files.get(n)}
        )
        for n in stack.layers
    }
    if layer.inputs != old.inputs:
        sensors = dict(stack.sensors)
        first = next((i for i, w in enumerate(stack.wires) if w.sink == name), 0)
        kept = [str(w) for w in stack.wires if w.sink != name]
        before = sum(1 for w in stack.wires[:first] if w.sink != name)
        new_wires = []
        for port, width in layer.inputs:
            sensors.setdefault(port, (sensor_widths or {}).get(port, width))
            new_wires.append(f"{port} -> {name}.{port}")
        wires = kept[:before] + new_wires + kept[before:]
        used = {w.split("->")[0].strip() for w in wires}
        doc["sensors"] = {s: w for s, w in sensors.items() if s in used}
        doc["wires"] = wires
    return build_stack(doc, file=stack.source)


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
