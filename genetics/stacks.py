"""Stacks the driver builds and writes: one layer swapped for a new geometry, saved as YAML.

Evolving a layer may change its inputs (the paper's avoider has LS, RS; the evolved
one FL, FR, L, R). :func:`replace_layer` swaps the layer, wires each new input from
the robot sensor of the same name (declaring the sensor if the stack lacks it) and
drops sensors nothing reads any more. The result is re-parsed from YAML, so it passes
the same validation as a file a user wrote.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping

import yaml

from subsume.layer import MOTOR_FIELDS, SpecDumper, TableLayer
from subsume.stack import Stack, loads_stack
from subsume.yamlio import SpecError, atomic_write


def _fields_doc(fields: tuple) -> object:
    if fields == MOTOR_FIELDS:
        return "motor"
    return {f.name: ({"width": f.width, "values": dict(f.values)} if f.values else f.width) for f in fields}


def stack_to_dict(stack: Stack, layer_refs: Mapping[str, str | None] | None = None, robot: str | None = None
                  ) -> dict:
    """The stack as a YAML document; ``layer_refs[name]`` is a file path to reference, or None to inline."""
    refs = layer_refs or {}
    doc: dict = {"stack": stack.name}
    if stack.notes:
        doc["notes"] = stack.notes
    if robot or stack.robot:
        doc["robot"] = robot or stack.robot
    doc["sensors"] = dict(stack.sensors)
    doc["actuators"] = {n: _fields_doc(fs) for n, fs in stack.actuators.items()}
    layers: dict = {}
    for name, layer in stack.layers.items():
        ref = refs.get(name)
        frozen = stack.frozen.get(name, True)
        if ref:
            layers[name] = {"file": ref} if frozen else {"file": ref, "frozen": False}
        else:
            d = layer.to_yaml_dict()
            d.pop("layer", None)
            if not frozen:
                d["frozen"] = False
            layers[name] = d
    doc["layers"] = layers
    if stack.nodes:
        doc["nodes"] = {n: {"type": node.kind, "hold": node.hold} for n, node in stack.nodes.items()}
    doc["wires"] = [str(w) for w in stack.wires]
    return doc


def stack_yaml(stack: Stack, layer_refs: Mapping[str, str | None] | None = None, robot: str | None = None,
               header: str = "") -> str:
    text = yaml.dump(stack_to_dict(stack, layer_refs, robot), Dumper=SpecDumper, sort_keys=False, width=100)
    if header:
        text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
    return text


def robot_ref(stack: Stack, out_dir: str | os.PathLike) -> str | None:
    """How a stack written in ``out_dir`` names the input stack's robot (a relative path, or a preset)."""
    if not stack.robot:
        return None
    p = Path(stack.robot)
    if p.exists():
        return os.path.relpath(p, out_dir)
    return p.name  # a preset name the stack parser resolved as a path


def replace_layer(stack: Stack, name: str, layer: TableLayer, frozen: bool = False,
                  sensor_widths: Mapping[str, int] | None = None) -> Stack:
    """``stack`` with layer ``name`` replaced by ``layer`` (any geometry), inputs wired from sensors."""
    if name not in stack.layers:
        raise SpecError(f"the stack has no layer {name!r} (it has {', '.join(stack.layers)})", stack.source)
    old = stack.layers[name]
    layer = TableLayer(name, layer.n_states, layer.inputs, layer.fields, layer.valid, layer.words, layer.notes)
    if layer.fields != old.fields or layer.valid != old.valid:
        if layer.data_bits != old.data_bits:
            raise SpecError(f"layer {name}: the evolved outputs are {layer.data_bits} bits, the stack wires "
                            f"{old.data_bits}-bit messages from it", stack.source)
    same_inputs = layer.inputs == old.inputs
    sensors = dict(stack.sensors)
    if same_inputs:
        wires = [str(w) for w in stack.wires]
    else:
        # the new input wires take the place of the old ones
        first = next((i for i, w in enumerate(stack.wires) if w.sink == name), 0)
        kept = [str(w) for w in stack.wires if w.sink != name]
        before = sum(1 for w in stack.wires[:first] if w.sink != name)
        new_wires = []
        for port, width in layer.inputs:
            have = sensors.get(port)
            if have is None:
                sensors[port] = (sensor_widths or {}).get(port, width)
            if sensors[port] != width:
                raise SpecError(f"layer {name}: input {port} is {width} bits but sensor {port} is "
                                f"{sensors[port]}", stack.source)
            new_wires.append(f"{port} -> {name}.{port}")
        wires = kept[:before] + new_wires + kept[before:]
        used = {w.split("->")[0].strip() for w in wires}
        sensors = {s: w for s, w in sensors.items() if s in used}
    layers = dict(stack.layers)
    layers[name] = layer
    frozen_map = dict(stack.frozen)
    frozen_map[name] = frozen
    draft = Stack(stack.name, sensors, stack.actuators, layers, stack.nodes, [], frozen_map, {},
                  None, stack.notes, stack.source)
    doc = stack_to_dict(draft)
    doc["wires"] = wires
    text = yaml.dump(doc, Dumper=SpecDumper, sort_keys=False, width=100)
    new = loads_stack(text, stack.source)
    new.robot = stack.robot
    new.layer_files = {n: (stack.layer_files.get(n) if n != name else None) for n in new.layers}
    return new


def write_stack(path: str | os.PathLike, stack: Stack, layer_refs: Mapping[str, str | None], header: str = ""
                ) -> Path:
    path = Path(path)
    return atomic_write(path, stack_yaml(stack, layer_refs, robot_ref(stack, path.parent), header))


def layer_refs_from(stack: Stack, out_dir: str | os.PathLike, overrides: Mapping[str, str] | None = None
                    ) -> dict[str, str | None]:
    """File references for a stack written into ``out_dir``: the original layer files, relative."""
    refs: dict[str, str | None] = {}
    for n in stack.layers:
        f = stack.layer_files.get(n)
        refs[n] = os.path.relpath(f, out_dir) if f else None
    refs.update(overrides or {})
    return refs
