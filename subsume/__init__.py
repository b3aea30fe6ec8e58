"""subsume: Brooks-style subsumption stacks of table-driven state machines.

Declare a stack in YAML (:func:`load_stack`), step it for one robot (:class:`Machine`)
or for a batch (:class:`BatchMachine`), simulate, evolve and synthesize it.
"""

from subsume.engine import BatchMachine, BatchMessages, Machine, Message
from subsume.layer import MOTOR_FIELDS, Field, TableLayer, load_layer, parse_layer
from subsume.stack import Node, Stack, Wire, load_stack, loads_stack, parse_stack
from subsume.yamlio import SpecError, SpecErrors

__all__ = [
    "BatchMachine", "BatchMessages", "Field", "MOTOR_FIELDS", "Machine", "Message", "Node", "SpecError",
    "SpecErrors", "Stack", "TableLayer", "Wire", "load_layer", "load_stack", "loads_stack", "parse_layer",
    "parse_stack",
]
__version__ = "0.1.0"
