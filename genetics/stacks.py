"""Stacks the driver builds and writes: thin names over the core's stack API.

Evolving a layer may change its inputs (the paper's avoider has LS, RS; the evolved
one FL, FR, L, R). The core's :meth:`subsume.stack.Stack.replace_layer` swaps the layer,
wires each new input from the robot sensor of the same name and validates the result
from plain data (no YAML text round trip); writing is :func:`subsume.stack_spec.write_stack`.
"""

from __future__ import annotations

from typing import Mapping

from subsume.layer import TableLayer
from subsume.stack import Stack
from subsume.stack_spec import dump_stack, layer_refs_from, robot_ref, write_stack
from subsume.yamlio import SpecError, SpecErrors

__all__ = ["replace_layer", "stack_yaml", "write_stack", "layer_refs_from", "robot_ref"]

stack_yaml = dump_stack


def replace_layer(stack: Stack, name: str, layer: TableLayer, frozen: bool = False,
                  sensor_widths: Mapping[str, int] | None = None) -> Stack:
    """``stack`` with layer ``name`` replaced by ``layer`` (any geometry), inputs wired from sensors."""
    if name not in stack.layers:
        raise SpecError(f"the stack has no layer {name!r} (it has {', '.join(stack.layers)})", stack.source)
    old = stack.layers[name]
    if layer.data_bits != old.data_bits:
        # said in the evolve config's terms rather than as a wiring error of the rebuilt stack
        raise SpecError(f"layer {name}: the evolved outputs are {layer.data_bits} bits, the stack wires "
                        f"{old.data_bits}-bit messages from it", stack.source)
    for port, width in layer.inputs:
        have = stack.sensors.get(port)
        if have is not None and have != width:
            raise SpecError(f"layer {name}: input {port} is {width} bits but sensor {port} is {have}", stack.source)
    try:
        return stack.replace_layer(name, layer, frozen=frozen, sensor_widths=sensor_widths)
    except SpecErrors as exc:
        raise SpecError(f"layer {name}: the stack with the new layer is not valid: {exc}", stack.source) from None
